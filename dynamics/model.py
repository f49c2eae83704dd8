"""Assembly of the 11-DOF seal model of one speed: M, C and K from the parameters, the shaft's
bending matrix and the film coefficients of that speed.

* K from the declared spring network of `params.preset` (`dynamics.network`);
* M diagonal: each ring's and the shaft's mass on its x, y, z; the polar inertias of the rotating
  ring and the shaft on theta1 and theta2;
* C = the film dashpot c_e between x1 and x2 plus modal damping of ratio zeta on every undamped
  mode: C_modal = M Phi diag(2 zeta omega_n) Phi^T M with mass-normalised Phi, which gives each
  undamped mode exactly zeta when c_e = 0 (and is the same matrix whichever basis a pair of
  repeated frequencies gets).
"""

from __future__ import annotations

import numpy as np

from dynamics.modes import undamped_modes
from dynamics.network import damping_matrix, film_dashpot, seal_springs, stiffness_matrix
from dynamics.parameters import SealParameters
from dynamics.shaft import condensed_stiffness
from dynamics.system import DOF, LinearModel
from dynamics.validation import non_negative


def mass_matrix(params: SealParameters) -> np.ndarray:
    """Diagonal M (kg, kg m^2) over `DOF`."""
    m1, m2, m3 = params.mass_stationary_ring, params.mass_rotating_ring, params.mass_shaft
    return np.diag([m1, m1, m1, m2, m2, m2, params.inertia_rotating_ring,
                    m3, m3, m3, params.inertia_shaft])


def modal_damping(M: np.ndarray, K: np.ndarray, damping_ratio: float) -> np.ndarray:
    """C (N s/m) giving every undamped mode of (M, K) the damping ratio `damping_ratio` (1)."""
    omega, shapes = undamped_modes(M, K)
    left = M @ shapes
    return left @ np.diag(2.0 * damping_ratio * omega) @ left.T


def build_model(params: SealParameters, shaft_stiffness, film_stiffness: float,
                film_damping: float) -> LinearModel:
    """The `LinearModel` of one speed.

    params -- `SealParameters` (masses, springs, preset, modal damping ratio);
    shaft_stiffness -- 2x2 lateral bending stiffness (N/m) at the (stationary, rotating) ring
    positions, e.g. `dynamics.shaft.shaft_stiffness(shaft)`; it enters y3/z3 through
    `dynamics.shaft.condensed_stiffness` (see there for the mapping);
    film_stiffness -- k_nx3 (N/m), the film in series with the face contact at this speed;
    film_damping -- c_e (N s/m), the film's squeeze damping at this speed.
    """
    if not isinstance(params, SealParameters):
        raise ValueError(f"params must be a SealParameters, got {type(params).__name__}")
    film_stiffness = non_negative("film_stiffness", film_stiffness)
    film_damping = non_negative("film_damping", film_damping)
    springs = seal_springs(params, condensed_stiffness(shaft_stiffness), film_stiffness)
    M = mass_matrix(params)
    K = stiffness_matrix(DOF, springs)
    C = damping_matrix(DOF, [film_dashpot(film_damping)])
    if params.damping_ratio > 0.0:
        C = C + modal_damping(M, K, params.damping_ratio)
    return LinearModel(dof=DOF, M=M, C=C, K=K, film_stiffness=film_stiffness,
                       film_damping=film_damping, springs=springs)
