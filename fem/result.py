"""FilmResult: everything one film solve at one speed returns (SI units).

Each field declares its units, description and dimensions once (`fem.quantities.quantity`); the
film file, the study tables and the docs are written from these declarations.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np

from .contact import SMOOTH_FILM_LIMIT
from .film.coefficients import COORDINATE_UNITS, COORDINATES, FORCE_UNITS
from .quantities import quantity

NODE = ("node",)
#: Rows (generalised forces F, M_y, M_z) and columns (coordinates z, ay, az) of the film's
#: stiffness and damping matrices, labelled by ``fem.film.coefficients.COORDINATES``.
MATRIX = ("generalized_force", "generalized_coordinate")
#: The units the per-entry tables of a mixed-unit array point to.
PER_ENTRY = "SI per entry (attribute entry_units)"


def _entry_units(rate: bool) -> tuple[tuple[str, ...], ...]:
    """Units of K_ij = -dQ_i/dq_j (rate: C_ij = -dQ_i/d(dq_j/dt)) over (z, ay, az)."""
    per = " s/" if rate else "/"
    return tuple(tuple(f"{FORCE_UNITS[force]}{per}{COORDINATE_UNITS[coordinate]}"
                       for coordinate in COORDINATES) for force in COORDINATES)


@dataclass(frozen=True, eq=False)
class FilmResult:
    """The film at one speed and gap: nodal fields on the mesh and the coefficients.

    Nodes: P2, the vertices then the edge midpoints; the polar grid of the mass-conserving film,
    its vertices. Stiffness and damping linearise the film with the cavitated set held fixed.
    With the Reynolds (Swift–Stieber) condition the two leakages differ by the liquid it creates
    or destroys in the cavitated zone; the mass-conserving (JFO) film balances them. The friction
    torque is the moment on the rotating face against its rotation, positive either way.
    """

    speed: float = quantity("rad/s", "angular speed of the rotating face (sign = direction)")
    points: np.ndarray = quantity("m", "node coordinates", ("node", "coordinate"))
    cells: np.ndarray = quantity("1", "node indices of each cell, meshio ordering",
                                 ("cell", "cell_node"))
    cell_type: str = quantity(
        "-", 'meshio cell type: "triangle" (P1), "triangle6" (P2), "quad" (polar grid)')
    cavitation_model: str = quantity(
        "-", '"jfo" (mass-conserving), "reynolds" (Swift-Stieber) or "none" (no cavitation)')
    contact_model: str = quantity(
        "-", '"asperity" (Greenwood-Williamson, parallel to the film) or "hertz_series" '
             '(k_c in series with the film, paper eq. 12)')
    operating_gap: str = quantity(
        "-", '"balanced" (gap from the force balance) or "imposed" (face.film_thickness)')
    pressure: np.ndarray = quantity("Pa", "absolute film pressure", NODE)
    film_thickness: np.ndarray = quantity("m", "local gap h", NODE)
    film_fraction: np.ndarray = quantity(
        "1", "liquid share of the gap theta, 1 = full film (Reynolds condition: 1 everywhere)",
        NODE)
    cavitated: np.ndarray = quantity(
        "1", "1 where the node is cavitated (p = p_cav; JFO: theta < 1)", NODE)
    contact_pressure: np.ndarray = quantity("Pa", "asperity contact pressure p_c(h)", NODE)
    gap: float = quantity("m", "nominal gap h0 (at r_i where cos(N theta) = 0), used or found")
    minimum_gap: float = quantity("m", "smallest local gap h_min on the face")
    load: float = quantity("N", "film load W = integral of p dA over the face")
    contact_load: float = quantity("N", "asperity contact load F_c = integral of p_c dA")
    opening_force: float = quantity("N", "opening force F_open = W + F_c")
    closing_force: float = quantity(
        "N", "closing force F_close = A [p_low + B (p_high - p_low) + p_sp] (nan: not given)")
    contact_share: float = quantity("1", "share of the opening force the asperities carry")
    balance_residual: float = quantity("N", "F_open - F_close at the gap (nan: no closing force)")
    balance_iterations: int = quantity(
        "1", "gap steps of the force balance (0: an imposed gap, or a start already balanced)")
    center_of_pressure: np.ndarray = quantity("m", "centre of pressure of the film load",
                                              ("coordinate",))
    film_moment: np.ndarray = quantity(
        "N m", "static moments (M_y, M_z) of the film pressure, integrals of p r sin(theta) dA "
               "and -p r cos(theta) dA (theta from the face's x axis towards y)", ("tilt_axis",))
    stiffness: float = quantity("N/m", "axial film stiffness k_e = -dW/dh0")
    damping: float = quantity(
        "N s/m", "axial squeeze-film damping c_e = -dW/d(dh/dt) (JFO: cavity content frozen)")
    film_stiffness_matrix: np.ndarray = quantity(
        PER_ENTRY, "film stiffness K_ij = -dQ_i/dq_j of the load and moments Q = (F, M_y, M_z) "
                   "over the relative gap and tilts q = (z, ay, az), gap h0 + z + "
                   "r (ay sin(theta) - az cos(theta)) (JFO: cavitated set held)", MATRIX,
        entry_units=_entry_units(rate=False))
    film_damping_matrix: np.ndarray = quantity(
        PER_ENTRY, "film damping C_ij = -dQ_i/d(dq_j/dt), the squeeze response (JFO: cavity "
                   "content frozen, the high-frequency limit)", MATRIX,
        entry_units=_entry_units(rate=True))
    impedance_frequency: np.ndarray = quantity(
        "Hz", "frequencies at which the film's impedance Z(i 2 pi f) is given exactly (empty: not "
              "asked for, config impedance)", ("frequency",))
    film_impedance_real: np.ndarray = quantity(
        PER_ENTRY, "real part of the film's impedance Z_ij(i omega) = -dQ_i/dq_j for a harmonic "
                   "motion q e^(i omega t) over (z, ay, az) (JFO: the cavity's content follows "
                   "with its transport; Z(0) = the stiffness matrix)",
        ("frequency", *MATRIX), entry_units=_entry_units(rate=False))
    film_impedance_imag: np.ndarray = quantity(
        PER_ENTRY, "imaginary part of the film's impedance (omega times the damping where the "
                   "film has no memory)", ("frequency", *MATRIX),
        entry_units=_entry_units(rate=False))
    harmonic_impedance_frequency: np.ndarray = quantity(
        "Hz", "1x and 2x the rotation frequency: where the film's impedance is also given as "
              "harmonic_impedance_*, for the harmonic response of the runout and the unbalance",
        ("harmonic_order",))
    harmonic_impedance_real: np.ndarray = quantity(
        PER_ENTRY, "real part of the film's exact impedance Z(i k Omega) at k = 1, 2 (K + i k "
                   "Omega C where the film has no memory or the impedance is not asked for)",
        ("harmonic_order", *MATRIX), entry_units=_entry_units(rate=False))
    harmonic_impedance_imag: np.ndarray = quantity(
        PER_ENTRY, "imaginary part of the film's exact impedance at 1x and 2x the shaft speed",
        ("harmonic_order", *MATRIX), entry_units=_entry_units(rate=False))
    film_stiffness_high_frequency: np.ndarray = quantity(
        PER_ENTRY, "K_inf = lim Z(i omega) - i omega C: the stiffness the film shows once its "
                   "cavity's content no longer follows (nan: impedance not asked for)", MATRIX,
        entry_units=_entry_units(rate=False))
    impedance_internal: np.ndarray = quantity(
        "1/s", "reduced element: Z_r(s) = K_inf + s C + output (s I - internal)^-1 input, the "
               "state matrix of the memory's internal states (vector fitting)", ("state", "state_j"))
    impedance_input: np.ndarray = quantity(
        "SI per unit coordinate (m, rad) and second", "reduced element: input matrix of the "
        "internal states over (z, ay, az)", ("state", "generalized_coordinate"))
    impedance_output: np.ndarray = quantity(
        "SI force per state (N, N m)", "reduced element: output matrix, rows (F, M_y, M_z)",
        ("generalized_force", "state"))
    impedance_band: float = quantity(
        "Hz", "reduced element: the band [0, impedance_band] it was fitted and judged over "
              "(impedance.max_frequency; nan: none)")
    impedance_order: int = quantity(
        "1", "reduced element: number of internal states (0: no memory, Z = K_inf + s C)")
    impedance_error: float = quantity(
        "1", "reduced element's largest relative error over the band: max over the sampled "
             "frequencies of |W (Z_r - Z) W| / |W Z W|, W = diag(1, 1/r_o, 1/r_o) (nan: none)")
    contact_stiffness: float = quantity(
        "N/m", "contact stiffness: k_c in series (hertz_series) or -dF_c/dh0 in parallel (asperity)")
    angular_contact_stiffness: float = quantity(
        "N m/rad", "contact stiffness per tilt axis, -dM/dgamma: k_c (r_o^2 + r_i^2)/4 in series "
                   "(hertz_series, k_c spread evenly over the face) or -int p_c'(h) r^2/2 dA in "
                   "parallel (asperity)")
    contact_stiffness_combined: float = quantity(
        "N/m", "axial stiffness of film and contact, k_nx3: (1/k_e + 1/k_c)^-1 in series, "
               "k_e + k_asp in parallel")
    leakage_inner: float = quantity(
        "m3/s", "volume flow leaving the film through r = r_i, positive radially inwards")
    leakage_outer: float = quantity(
        "m3/s", "volume flow entering the film through r = r_o, positive radially inwards")
    leakage_imbalance: float = quantity(
        "1", "|leakage_inner - leakage_outer| / max(|leakage_inner|, |leakage_outer|)")
    friction_torque: float = quantity(
        "N m", "friction torque on the rotating face: viscous (Couette + pressure) + asperity")
    friction_torque_couette: float = quantity(
        "N m", "Couette (shear) part, the liquid share theta of the gap shearing")
    friction_torque_pressure: float = quantity("N m", "pressure-gradient part")
    friction_torque_contact: float = quantity(
        "N m", "asperity part mu_c F_c r_m, r_m the mean radius")
    friction_power: float = quantity("W", "friction torque times |speed|")
    friction_coefficient: float = quantity("1", "face friction coefficient T / (F_open r_m)")
    duty_parameter: float = quantity(
        "1", "Lebeck's duty parameter G = mu V b / F_open, V = |omega| r_m, b the face width")
    mean_gap: float = quantity(
        "m", "face mean of the mean local gap h_T (Patir & Cheng; smooth faces: of h)")
    film_parameter_min: float = quantity(
        "1", "h_min / sigma, the smallest separation over the film's combined RMS roughness "
             "(roughness.rms; nan for smooth faces): the average flow model's fits hold above 0.5")
    flow_factor_pressure_radial: np.ndarray = quantity(
        "1", "pressure flow factor phi_r at each node (1: smooth)", ("node",))
    flow_factor_pressure_circumferential: np.ndarray = quantity(
        "1", "pressure flow factor phi_theta at each node (1: smooth)", ("node",))
    flow_factor_shear: np.ndarray = quantity(
        "1", "shear flow factor phi_s at each node (0: smooth or faces alike)", ("node",))
    gap_to_roughness: float = quantity(
        "1", "h_min / sigma_s (asperity contact; the smooth film holds above about "
             f"{SMOOTH_FILM_LIMIT:g})")
    cavitation_fraction: float = quantity("1", "cavitated area / face area")
    active_set_iterations: int = quantity(
        "1", "factorisations of the cavitation (complementarity) solver at the final gap")
    complementarity_residual: float = quantity(
        "Pa", "max violation of the complementarity conditions")
    unknowns: int = quantity("1", "number of pressure unknowns (nodes)")
    temperature: np.ndarray = quantity(
        "K", "face (film) temperature T_f(r) (nan: a film solved without a temperature)", NODE)
    viscosity: np.ndarray = quantity("Pa s", "film viscosity mu(T_f) (nan: as temperature)",
                                     NODE)
    temperature_max: float = quantity("K", "highest face temperature")
    temperature_mean: float = quantity("K", "face temperature, area-weighted over the strip")
    heat_generated: float = quantity(
        "W", "heat made in the film, integral of Phi dA (viscous + asperity)")
    heat_rotating_ring: float = quantity("W", "heat into the rotating ring (nan: not known)")
    heat_stationary_ring: float = quantity("W", "heat into the stationary ring (nan: not known)")
    heat_leakage: float = quantity(
        "W", "heat carried away by the leakage, rho c_p Q (T_exit - T_s)")
    convection_rotating: float = quantity(
        "W/(m^2 K)", "h_c used on the rotating ring's wetted surfaces, to the sealed liquid at "
                     "T_s, the seal chamber's temperature (nan: no rings model)")
    convection_stationary: float = quantity(
        "W/(m^2 K)", "h_c used on the stationary ring's wetted surfaces (nan: no rings model)")
    coning_change: float = quantity(
        "rad", "coning change from the rings' thermal deformation (0 without it)")
    quasi_static_stiffness: float = quantity(
        "N/m", "-dW/dh0 with the temperature following the gap (nan: not computed)")
    thermal_iterations: int = quantity(
        "1", "steps of the thermal fixed point, one film each (a full force balance "
        "where the gap is searched; 0: no thermal model)")
    timings: dict = quantity("s", "wall-clock time of the solver stages "
                             "(mesh, assembly, solve, coefficients)", default_factory=dict)

    @property
    def units(self) -> dict[str, str]:
        """Field name -> units, from the declarations (``film.units["load"] == "N"``)."""
        return {item.name: item.metadata["units"] for item in fields(self)}

    @property
    def speed_rpm(self) -> float:
        """The speed in r/min, for the user's edge (titles, tables)."""
        return self.speed * 30.0 / math.pi

    def to_table(self) -> list[dict]:
        """One row per node: its coordinates ``x``, ``y`` (m) and every nodal field (the
        fields declared with dims ("node",): pressure, film thickness, ...), under the field's
        name; the units are ``units`` of the same names. The scalars are the fields themselves."""
        nodal = [item.name for item in fields(self) if item.metadata["dims"] == NODE]
        columns = {"x": self.points[:, 0], "y": self.points[:, 1],
                   **{name: np.asarray(getattr(self, name)) for name in nodal}}
        return [{name: column[node].item() for name, column in columns.items()}
                for node in range(self.points.shape[0])]

    def plot(self):
        """The pressure map with the cavitated zone, and the film fraction of a
        mass-conserving film (`fem.figures.pressure_map`): a matplotlib Figure, neither shown
        nor saved."""
        from . import figures

        return figures.pressure_map(self)
