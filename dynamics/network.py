"""The seal as a declared network of springs, and the matrices it assembles to.

Each `Spring` joins two coordinates (``b`` a name) or one coordinate and ground (``b=None``).
A spring of stiffness k between a and b adds k to K[a, a] and K[b, b] and -k to K[a, b] and
K[b, a], so K is symmetric and positive semi-definite by construction, and every connection is
visible as data. The paper's printed equations (2)-(6) are not symmetric (e.g. the x3 row couples
to x1 and x2 through k_nx4 but carries one k_nx4 on its diagonal), so the model is built from this
reading of their off-diagonal terms instead (physics notes section 3). The paper's torsion
equations (4) and (6) also multiply inertias and stiffnesses by lengths (L2^2, L1 L2, ...), which
no torsion spring does: here torsion uses the polar inertias (kg m^2) and the N m/rad stiffnesses
as they are.

Preset ``"paper"`` -- the reproduction of the paper's reading:

| direction | spring | joins | what it is |
| --- | --- | --- | --- |
| axial | k_nx3 | x1 - x2 | film in series with the face contact (per speed, from the film solver) |
| axial | k_nx4 | x1 - x3 | stationary ring to shaft (the paper's eq. 2 uses k_nx4 here) |
| axial | k_nx4 | x2 - x3 | rotating ring to shaft: its seat and compensation spring |
| axial | k_nx2 | x3 - ground | shaft thrust support |
| radial y | k_ty3 | y1 - y2 | ring to ring, tangential contact of the faces |
| radial y | k_ey2 | y1 - y3 | stationary ring to shaft |
| radial y | k_ey4 | y2 - y3 | rotating ring to shaft |
| radial y | k_ey3 | y1 - ground | stationary ring to its housing |
| radial y | shaft bending | y3 - ground | `dynamics.shaft.condensed_stiffness` of the 2x2 bending matrix |
| radial z | k_tz3, k_ez2, k_ez4, k_ez3, shaft bending | as y | |
| torsion | k_theta1 | theta1 - ground | rotating ring torsion |
| torsion | k_theta12 | theta1 - theta2 | rotating ring to shaft |
| torsion | k_theta2 | theta2 - ground | shaft torsion |

Preset ``"seated"`` -- physically consistent axially: a stationary ring sits in its seat in the
housing and does not touch the shaft, so x1 - x3 (k_nx4) is replaced by x1 - ground (k_ex3, the
seat); all other springs as in ``"paper"``. (Radially a real stationary ring also clears the
shaft; both presets keep the paper's k_ey2 there.) Table 4's k_ex2 is used by neither preset.

The film's damping is a dashpot x1 - x2 (`film_dashpot`), assembled the same way, in parallel with
k_nx3 as the design prescribes. Strictly, the squeeze film (k_e with c_e) is in series with the
contact k_c; the parallel dashpot overstates the damping wherever omega c_e > k_c, i.e. above
k_c / (2 pi c_e), about 5 Hz for the default face (c_e ~ 1.4e7 N s/m): its ring-to-ring axial
mode comes out overdamped (zeta ~ 300) where the series arrangement would leave it to k_c. A
series model needs one more (massless) coordinate between film and contact.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dynamics.parameters import SealParameters
from dynamics.validation import non_negative


@dataclass(frozen=True)
class Spring:
    """A linear spring `name` of `stiffness` (N/m, or N m/rad between torsion coordinates)
    between coordinate `a` and coordinate `b` (``None`` = ground)."""

    name: str
    a: str
    b: str | None
    stiffness: float

    def __post_init__(self):
        object.__setattr__(self, "stiffness", non_negative(f"stiffness of spring {self.name!r}",
                                                           self.stiffness))
        if self.a == self.b:
            raise ValueError(f"spring {self.name!r} joins coordinate {self.a!r} to itself")


@dataclass(frozen=True)
class Dashpot:
    """A linear viscous damper `name` of `damping` (N s/m) between `a` and `b` (``None`` = ground)."""

    name: str
    a: str
    b: str | None
    damping: float

    def __post_init__(self):
        object.__setattr__(self, "damping", non_negative(f"damping of dashpot {self.name!r}",
                                                         self.damping))
        if self.a == self.b:
            raise ValueError(f"dashpot {self.name!r} joins coordinate {self.a!r} to itself")


def _assemble(dof: tuple[str, ...], links) -> np.ndarray:
    """Sum of c (e_a - e_b)(e_a - e_b)^T over the (name, a, b, c) links."""
    index = {name: i for i, name in enumerate(dof)}
    matrix = np.zeros((len(dof), len(dof)))
    for name, a, b, coefficient in links:
        for end in (a, b):
            if end is not None and end not in index:
                raise ValueError(f"{name!r} names unknown coordinate {end!r}; "
                                 f"known: {', '.join(dof)}")
        i = index[a]
        matrix[i, i] += coefficient
        if b is not None:
            j = index[b]
            matrix[j, j] += coefficient
            matrix[i, j] -= coefficient
            matrix[j, i] -= coefficient
    return matrix


def stiffness_matrix(dof: tuple[str, ...], springs) -> np.ndarray:
    """K (N/m, N m/rad) of the `springs` over the coordinates `dof`; ValueError naming a spring's
    unknown coordinate."""
    return _assemble(dof, ((s.name, s.a, s.b, s.stiffness) for s in springs))


def damping_matrix(dof: tuple[str, ...], dashpots) -> np.ndarray:
    """C (N s/m) of the `dashpots` over the coordinates `dof`."""
    return _assemble(dof, ((d.name, d.a, d.b, d.damping) for d in dashpots))


def film_dashpot(film_damping: float) -> Dashpot:
    """The squeeze-film damping c_e (N s/m) between the two ring faces, x1 - x2."""
    return Dashpot("c_e", "x1", "x2", film_damping)


def _common_springs(params: SealParameters, shaft_lateral: float, film_stiffness: float):
    """Springs both presets share: everything except the stationary ring's axial support."""
    p = params
    return (
        Spring("k_nx3", "x1", "x2", film_stiffness),
        Spring("k_nx4 (rotating ring - shaft)", "x2", "x3", p.k_nx4),
        Spring("k_nx2", "x3", None, p.k_nx2),
        Spring("k_ty3", "y1", "y2", p.k_ty3),
        Spring("k_ey2", "y1", "y3", p.k_ey2),
        Spring("k_ey4", "y2", "y3", p.k_ey4),
        Spring("k_ey3", "y1", None, p.k_ey3),
        Spring("shaft bending y", "y3", None, shaft_lateral),
        Spring("k_tz3", "z1", "z2", p.k_tz3),
        Spring("k_ez2", "z1", "z3", p.k_ez2),
        Spring("k_ez4", "z2", "z3", p.k_ez4),
        Spring("k_ez3", "z1", None, p.k_ez3),
        Spring("shaft bending z", "z3", None, shaft_lateral),
        Spring("k_theta1", "theta1", None, p.k_theta1),
        Spring("k_theta12", "theta1", "theta2", p.k_theta12),
        Spring("k_theta2", "theta2", None, p.k_theta2),
    )


def seal_springs(params: SealParameters, shaft_lateral: float, film_stiffness: float):
    """The spring network of `params.preset` (module docstring) as a tuple of `Spring`.

    `shaft_lateral` (N/m) is the shaft's bending stiffness at y3/z3, `film_stiffness` (N/m) the
    axial film-plus-contact stiffness k_nx3 of the speed at hand.
    """
    stationary_axial = {
        "paper": Spring("k_nx4 (stationary ring - shaft)", "x1", "x3", params.k_nx4),
        "seated": Spring("k_ex3", "x1", None, params.k_ex3),
    }[params.preset]
    return (stationary_axial, *_common_springs(params, shaft_lateral, film_stiffness))
