"""The linear time-invariant system of one shaft speed: coordinates and the M, C, K matrices.

The model builder (`dynamics.model`) produces it; the time response, the modes and the writers
consume it, so none of them needs to know how the matrices were assembled.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Generalized coordinates of the paper's eq. (1), in this order: stationary ring (1), rotating
#: ring (2), shaft (3); x axial (normal to the seal face, pointing from the stationary ring to the
#: rotating ring), y and z radial, theta1/theta2 torsion of rotating ring and shaft.
DOF = ("x1", "y1", "z1", "x2", "y2", "z2", "theta1", "x3", "y3", "z3", "theta2")


@dataclass(frozen=True)
class LinearModel:
    """M q'' + C q' + K q = f(t) for the coordinates `dof`.

    M in kg or kg m^2, C in N s/m (N m s/rad), K in N/m (N m/rad). `film_stiffness` (k_nx3, N/m)
    and `film_damping` (c_e, N s/m) are the axial film coefficients between x1 and x2, kept so
    that the opening force can be reconstructed: with the gap change dh = q[x2] - q[x1],
    F_open = W0 - film_stiffness * dh - film_damping * d(dh)/dt.
    """

    dof: tuple[str, ...]
    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    film_stiffness: float
    film_damping: float
    springs: tuple = ()

    def index(self, name: str) -> int:
        """Position of coordinate `name` in `dof`; ValueError naming it if unknown."""
        try:
            return self.dof.index(name)
        except ValueError:
            raise ValueError(f"unknown coordinate {name!r}; known: {', '.join(self.dof)}") from None
