"""FilmResult: everything one film solve at one speed returns (SI units)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True, eq=False)
class FilmResult:
    """The film at one speed: nodal fields on the mesh and the coefficients.

    speed: rad/s. points: (n, 2) node coordinates, m (P2: vertices, then edge midpoints).
    cells: (n_cells, 3 or 6) node indices in meshio ordering; cell_type "triangle" or "triangle6".
    pressure: absolute film pressure, Pa. film_thickness: gap h, m. cavitated: node on p = p_cav.
    load: opening force W = ∫ p dA, N. center_of_pressure: (x, y), m.
    stiffness: k_e = −∂W/∂h0, N/m. damping: c_e = −∂W/∂ḣ, N s/m (cavitated set held fixed).
    leakage_inner: flow leaving through r = r_i; leakage_outer: flow entering through r = r_o;
    both m³/s and positive radially inwards. In a cavitating film they differ by the liquid the
    non-mass-conserving Reynolds condition creates or destroys in the cavitated zone.
    friction_torque = friction_torque_couette + friction_torque_pressure, N m: the viscous moment
    the film exerts on the rotating face against its rotation (positive for either direction);
    friction_power = friction_torque·|speed|, W.
    cavitation_fraction: cavitated area / face area. contact_stiffness: k_c, N/m;
    contact_stiffness_combined: k_nx3 = (1/k_e + 1/k_c)⁻¹, N/m, 0 when k_e <= 0.
    active_set_iterations: factorisations of the cavitation solver (0 without cavitation).
    complementarity_residual: its NCP residual, Pa. unknowns: pressure nodes.
    timings: wall time in s of the stages "mesh", "assembly", "solve", "coefficients".
    """

    speed: float
    points: np.ndarray
    cells: np.ndarray
    cell_type: str
    pressure: np.ndarray
    film_thickness: np.ndarray
    cavitated: np.ndarray
    load: float
    center_of_pressure: np.ndarray
    stiffness: float
    damping: float
    leakage_inner: float
    leakage_outer: float
    friction_torque: float
    friction_torque_couette: float
    friction_torque_pressure: float
    friction_power: float
    cavitation_fraction: float
    contact_stiffness: float
    contact_stiffness_combined: float
    active_set_iterations: int
    complementarity_residual: float
    unknowns: int
    timings: dict = field(default_factory=dict)
