"""Coefficients of a solved film: load, centre of pressure, stiffness, damping, leakage, friction.

Stiffness and damping differentiate the discrete equations ``R(p, θ; h0, ḣ) = 0`` with the
cavitated set held fixed: back-substitutions on the factorisation the solve ended with. The
Reynolds condition is the case θ ≡ 1 with the cavitated nodes at p = p_cav.
"""

from __future__ import annotations

import math
import weakref
from typing import Callable

import numpy as np
from skfem import ElementQuad1, asm

from ..parameters import ParameterError
from . import forms
from .assembly import QuadCells, ReynoldsSystem, conductance_action, interpolate
from .roughness import shear_stress_factors
from .transport import UpwindedTransport, galerkin_transport


def opening_force(system: ReynoldsSystem, pressure: np.ndarray) -> float:
    """W = ∫ p dA, N."""
    return float(system.area @ pressure)


#: The film's generalised coordinates (physics.md section 6): the relative axial gap z (m) and
#: the relative tilts γ_y, γ_z (rad) of the stationary face to the rotating one, in this order
#: the rows (forces F, M_y, M_z) and columns of the film's stiffness and damping matrices.
COORDINATES = ("z", "ay", "az")

#: SI units of the generalised force of each coordinate and of the coordinate itself.
FORCE_UNITS = {"z": "N", "ay": "N m", "az": "N m"}
COORDINATE_UNITS = {"z": "m", "ay": "rad", "az": "rad"}


def gap_shape(coordinate: str, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """∂h/∂q at the points (x, y) of the face (m), for q = ``coordinate`` of COORDINATES.

    The gap of the tilted face is h = h0(r, θ) + z + r (γ_y sin θ − γ_z cos θ) with θ measured
    from the face's x axis towards its y axis (the rotation's sense for a positive speed), so
    that a positive γ_y opens the gap along +y: ∂h/∂z = 1, ∂h/∂γ_y = y, ∂h/∂γ_z = −x. The
    generalised forces Q_j = ∫ p ∂h/∂q_j dA are the load F and the moments M_y, M_z.
    """
    row = _index(coordinate)
    return (np.ones(np.shape(x)), np.array(y, dtype=float), -np.array(x, dtype=float))[row]


def _index(coordinate: str) -> int:
    """The row of ``coordinate`` in COORDINATES; ParameterError ``coordinate`` if none."""
    if coordinate not in COORDINATES:
        raise ParameterError("coordinate", coordinate,
                             f"coordinate must be one of {COORDINATES}, got {coordinate!r}")
    return COORDINATES.index(coordinate)


def tilt_gap_change(z: float = 0.0, ay: float = 0.0, az: float = 0.0):
    """The gap change δh(x, y) = z + γ_y y − γ_z x (m) of a relative axial displacement ``z``
    (m) and tilts ``ay``, ``az`` (rad), for ``fem.film.assembly.assemble_reynolds(gap_change=)``."""
    amounts = {"z": z, "ay": ay, "az": az}
    return lambda x, y: sum(amount * gap_shape(name, x, y)
                            for name, amount in amounts.items() if amount != 0.0)


def _shapes(system: ReynoldsSystem, coordinates) -> list[np.ndarray]:
    x, y = np.asarray(system.basis.global_coordinates())
    return [gap_shape(name, x, y) for name in coordinates]


#: The weights of a basis, by basis: they depend on it alone, so a model assembles them once
#: for all its speeds and gaps (kept while the basis lives).
_WEIGHTS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def generalized_weights(system: ReynoldsSystem,
                        coordinates: tuple[str, ...] = COORDINATES) -> np.ndarray:
    """g_j,i = ∫ φ_i ∂h/∂q_j dA (rows: ``coordinates``), m² per unit of q_j's gap change (z:
    ``system.area``): Q_j = g_j·p, and the squeeze source of a rate q̇_j is q̇_j g_j."""
    rows = [_index(name) for name in coordinates]
    if system.basis not in _WEIGHTS:
        _WEIGHTS[system.basis] = np.array([asm(forms.weighted_source, system.basis, weight=shape)
                                           for shape in _shapes(system, COORDINATES)])
    return _WEIGHTS[system.basis][rows]


def interior_weights(system: ReynoldsSystem,
                     coordinates: tuple[str, ...] = COORDINATES) -> np.ndarray:
    """``generalized_weights`` on the interior nodes (coordinates × interior), m² per unit q."""
    return generalized_weights(system, coordinates)[:, system.interior_dofs]


def generalized_forces(system: ReynoldsSystem, pressure: np.ndarray) -> np.ndarray:
    """(F, M_y, M_z) = ∫ p ∂h/∂q dA: N, N m, N m (F = ``opening_force``)."""
    return generalized_weights(system) @ pressure


def center_of_pressure(system: ReynoldsSystem, pressure: np.ndarray) -> np.ndarray:
    """(∫ p x dA, ∫ p y dA) / W = (−M_z, M_y) / F, m; NaN where F = 0, which has no centre."""
    load, moment_y, moment_z = generalized_forces(system, pressure)
    if load == 0.0:
        return np.full(2, np.nan)
    return np.array([-moment_z, moment_y]) / load


#: A stiffness below this fraction of its two parts (conductance, transport), or of the film's
#: own scale W/h̄, is round-off: parallel faces have k_e = 0 exactly. (Their parts do not cancel:
#: each is round-off itself, about 1e-13 of W/h̄, since a uniform gap puts neither a Couette
#: source nor ∂A/∂h0 p on the interior equations; hence the film's scale beside the parts.)
ROUND_OFF = 1e-9

#: ∂(L θ)/∂q for a gap change of shape ∂h/∂q given at the quadrature points, m²/s per unit q
#: at every node (``couette_sensitivity``, ``content_sensitivity``).
TransportSensitivity = Callable[[np.ndarray], np.ndarray]


def film_stiffness_matrix(system: ReynoldsSystem, pressure: np.ndarray,
                          transport_sensitivity: TransportSensitivity,
                          solve_pressure_change: Callable[[np.ndarray], np.ndarray],
                          rows: tuple[str, ...] = COORDINATES,
                          columns: tuple[str, ...] = COORDINATES) -> np.ndarray:
    """K_ij = −∂Q_i/∂q_j for the forces of ``rows`` and the coordinates of ``columns`` (SI: N/m,
    N/rad, N m/m, N m/rad), any cavitation model, with the cavitated set held fixed.

    With R = A p − L θ (Reynolds: θ ≡ 1, L θ the Couette flow), a gap change of shape
    s_j = ∂h/∂q_j gives ∂R/∂q_j = (∂A/∂q_j) p − ∂(L θ)/∂q_j, ∂A/∂q_j the operator of conductance
    3h² s_j/(12μ), and ``transport_sensitivity`` (s_j ↦ ∂(L θ)/∂q_j at every node, m²/s). With
    ``solve_pressure_change`` (r ↦ δp on the interior nodes of the linearised film), the pressure
    change is δp_j = −J⁻¹ ∂R/∂q_j, and K_ij = g_i·J⁻¹ ∂R/∂q_j (g_i: ``generalized_weights``).
    Each entry is taken part by part, so that one within ROUND_OFF of the parts' size or of the
    film's own scale W ℓ_i ℓ_j/h̄ (W = ∫ p dA, h̄ the mean gap, ℓ the largest |s| on the face:
    1 for z, r_o for a tilt) comes out 0: the stiffness of parallel faces, the z–γ coupling of
    an axisymmetric film. k_e (``film_stiffness``) is the (z, z) entry.
    """
    row_shapes, shapes = _shapes(system, rows), _shapes(system, columns)
    weights = interior_weights(system, rows)

    def lever(shape):
        return float(np.max(np.abs(shape)))

    film_scale = (abs(opening_force(system, pressure)) / float(np.mean(system.film_thickness))
                  * np.outer([lever(shape) for shape in row_shapes],
                             [lever(shape) for shape in shapes]))
    # the two parts of every column as right-hand sides of one solve
    parts = solve_pressure_change(_source_parts(system, pressure, transport_sensitivity, shapes))
    conduction, transport = weights @ parts[:, 0::2], weights @ parts[:, 1::2]
    entries = conduction - transport
    scale = np.abs(conduction) + np.abs(transport) + film_scale
    return np.where(np.abs(entries) <= ROUND_OFF * scale, 0.0, entries)


def _source_parts(system, pressure, transport_sensitivity, shapes) -> np.ndarray:
    """(∂A/∂q_j) p and ∂(L θ)/∂q_j on the interior nodes, column by column (interior × 2 per
    shape s_j = ∂h/∂q_j at the quadrature points), m³/s per unit q_j."""
    conduction_parts = conductance_action(
        system.basis, np.array([_conductance_change(system, shape) for shape in shapes]),
        pressure)
    return np.column_stack([part[system.interior_dofs]
                            for shape, conduction_part in zip(shapes, conduction_parts)
                            for part in (conduction_part, transport_sensitivity(shape))])


def _conductance_change(system: ReynoldsSystem, shape: np.ndarray) -> np.ndarray:
    """∂k/∂q of the conductance at the quadrature points for a gap change of shape s: 3h² s/(12μ),
    or with rough faces the tensor's dK/dh s (``fem.film.assembly.RoughFilm``)."""
    if system.flow is None:
        return system.film_thickness ** 2 * shape / (4.0 * system.viscosity)
    return system.flow.conductance_slope * shape


def _dragged_change(system: ReynoldsSystem, shape: np.ndarray | None) -> np.ndarray:
    """The change of the transport gap for a gap change of shape s (None: 1): s, or with rough
    faces (φ_c + σ φ_s′) s."""
    shape = np.ones_like(system.film_thickness) if shape is None else shape
    return shape if system.flow is None else system.flow.transport_slope * shape


def stiffness_sources(system: ReynoldsSystem, pressure: np.ndarray,
                      transport_sensitivity: TransportSensitivity,
                      columns: tuple[str, ...] = COORDINATES) -> np.ndarray:
    """∂R/∂q_j = (∂A/∂q_j) p − ∂(L θ)/∂q_j on the interior nodes (interior × columns, m³/s per
    unit q_j): the right-hand sides of the stiffness (``film_stiffness_matrix``) and of the
    film's impedance (``fem.film.impedance``)."""
    parts = _source_parts(system, pressure, transport_sensitivity, _shapes(system, columns))
    return parts[:, 0::2] - parts[:, 1::2]


def film_stiffness(system: ReynoldsSystem, pressure: np.ndarray,
                   transport_sensitivity: np.ndarray,
                   solve_pressure_change: Callable[[np.ndarray], np.ndarray]) -> float:
    """k_e = −∂W/∂h0, N/m, for a uniform change of the gap (∂h/∂h0 = 1), any cavitation model:
    the (z, z) entry of ``film_stiffness_matrix``, with ``transport_sensitivity`` the
    ∂(L θ)/∂h0 of a unit gap change at every node, m²/s (Reynolds: ``couette_sensitivity``;
    JFO: ``content_sensitivity``)."""
    return float(film_stiffness_matrix(system, pressure, lambda shape: transport_sensitivity,
                                       solve_pressure_change, ("z",), ("z",))[0, 0])


def couette_sensitivity(system: ReynoldsSystem, shape: np.ndarray | None = None) -> np.ndarray:
    """∂(Couette flow)/∂q = ∫ (s/2) U·∇φ_i dA, m²/s per unit q, for a gap change of shape
    s = ∂h/∂q at the quadrature points (None: 1, a uniform change of h0): the transport
    sensitivity of a full film."""
    return asm(forms.couette_flow, system.basis, film_thickness=_dragged_change(system, shape),
               sliding_velocity=system.sliding_velocity)


def content_sensitivity(system: ReynoldsSystem, transport: UpwindedTransport,
                        film_fraction: np.ndarray, shape: np.ndarray | None = None
                        ) -> np.ndarray:
    """∂(L θ)/∂q, m²/s per unit q, of the upwinded transport L = T + D (``fem.film.transport``) for
    a gap change of shape s = ∂h/∂q at the quadrature points (None: 1, a uniform change of h0):
    T of the gap s, and D following the upwinding pattern of T. On the polar grid's vertex rule
    the entry T_ij of a gap is read at node j alone, so T(s) = T(h) diag(s/h) with s and h at
    the nodes: a scaling of the film's own T instead of an assembly."""
    gap = _dragged_change(system, shape)
    if isinstance(system.basis.elem, ElementQuad1):
        cells = QuadCells.of(system.basis)
        pattern = transport.pattern
        ratio = cells.nodal(gap) / cells.nodal(system.transport_gap)
        change = pattern.matrix(pattern.data(transport.galerkin) * ratio[pattern.indices])
    else:
        change = galerkin_transport(system.basis, gap, system.sliding_velocity)
    return transport.derivative(change) @ film_fraction


def film_damping_matrix(system: ReynoldsSystem,
                        solve_free: Callable[[np.ndarray], np.ndarray],
                        coordinates: tuple[str, ...] = COORDINATES) -> np.ndarray:
    """C_ij = −∂Q_i/∂q̇_j over ``coordinates`` (SI: N s/m, N s/rad, N m s/m, N m s/rad): a rate
    q̇_j is the squeeze source q̇_j g_j (``generalized_weights``; rough faces: ``squeeze_weights``),
    so C_ij = g_iᵀ A_FF⁻¹ g_j, ``solve_free`` the solve on the nodes whose pressure is free (the
    cavitated set held; JFO: with its content frozen,
    ``fem.film.jfo.MassConservingSolution.solve_full_film``). Symmetric for smooth faces.
    c_e (``squeeze_damping``) is the (z, z) entry."""
    weights = interior_weights(system, coordinates)
    return weights @ solve_free(np.ascontiguousarray(squeeze_weights(system, coordinates).T))


def squeeze_weights(system: ReynoldsSystem,
                    coordinates: tuple[str, ...] = COORDINATES) -> np.ndarray:
    """The squeeze source per unit rate q̇_j on the interior nodes (coordinates × interior, m²):
    ``interior_weights``, or with rough faces ∫ φ_i φ_c ∂h/∂q_j dA (the mean gap's rate is φ_c ḣ,
    so C is no longer symmetric)."""
    if system.flow is None:
        return interior_weights(system, coordinates)
    contact = system.flow.factors.contact
    if isinstance(system.basis.elem, ElementQuad1):
        cells = QuadCells.of(system.basis)
        weights = [cells.load(contact * shape, values=True) for shape in _shapes(system, coordinates)]
    else:
        weights = [asm(forms.weighted_source, system.basis, weight=contact * shape)
                   for shape in _shapes(system, coordinates)]
    return np.array(weights)[:, system.interior_dofs]


def squeeze_damping(system: ReynoldsSystem,
                    solve_free: Callable[[np.ndarray], np.ndarray]) -> float:
    """c_e = −∂W/∂ḣ, N s/m: ∂R/∂ḣ = ∫ v dA, so c_e = aᵀ A_FF⁻¹ a with a = ∫ φ_i dA, the (z, z)
    entry of ``film_damping_matrix``."""
    return float(film_damping_matrix(system, solve_free, ("z",))[0, 0])


def leakage(system: ReynoldsSystem, pressure: np.ndarray) -> tuple[float, float]:
    """(flow leaving through r_i, flow entering through r_o), m³/s, positive radially inwards.

    The residual R_i = (A p − b)_i of a Dirichlet node is −∮ φ_i q·n ds with the flux
    q = hU/2 − h³∇p/(12μ) and n the outward normal of the annulus (∇·q = −ḣ); summed over a
    circle it is the conservative (consistent) flux through it, exact for the discrete solution.
    """
    residual = system.operator @ pressure - system.rhs
    return -float(residual[system.inner_dofs].sum()), float(residual[system.outer_dofs].sum())


def friction_torque(system: ReynoldsSystem, speed: float, pressure: np.ndarray,
                    film_fraction: np.ndarray | None = None) -> tuple[float, float]:
    """(Couette part, pressure-gradient part) of the moment on the rotating face, N m.

    With the rotating face at z = h over the stationary one, u = U z/h + (z² − z h) ∇p/(2μ), and
    the shear on the rotating face is μU/h + (h/2)∇p; rough faces scale the two by their shear
    stress factors (``shear_factors``). Its moment against the rotation is
    T = ∫ θ μ|ω| r²/h dA + sign(ω) ∫ (h/2) ∂p/∂θ dA (the stationary face feels the same Couette part
    and the pressure part with the opposite sign), θ the film fraction: the gas of a cavity
    carries no shear. ``film_fraction`` None (the Reynolds condition, which has none) takes the
    cavitated zone as full of liquid, an upper bound. ∇p = 0 in a cavity: no pressure part there.
    """
    fraction = (np.ones(system.basis.N) if film_fraction is None else film_fraction)
    sliding, pressure_flow = shear_factors(system)
    couette = asm(forms.partial_film_couette_torque, system.basis, viscosity=system.viscosity,
                  speed=speed, film_thickness=system.film_thickness,
                  film_fraction=interpolate(system.basis, fraction), shear_factor=sliding)
    poiseuille = asm(forms.poiseuille_torque, system.basis,
                     pressure=interpolate(system.basis, pressure),
                     film_thickness=system.film_thickness, shear_factor=pressure_flow)
    return float(couette), float(np.sign(speed) * poiseuille)


def shear_factors(system: ReynoldsSystem) -> tuple[np.ndarray, np.ndarray]:
    """The shear stress's factors at the quadrature points (Patir & Cheng 1979): of the sliding
    part, φ_f + φ_fs, and of the pressure part, φ_fp; ones for smooth faces. φ_fs takes the sign
    of the rotating face's excess of roughness (``fem.film.roughness``; 0 for faces alike)."""
    if system.flow is None:
        ones = np.ones_like(system.film_thickness)
        return ones, ones
    return shear_stress_factors(system.flow.roughness, system.film_thickness)


def mass_conserving_leakage(system: ReynoldsSystem, transport: UpwindedTransport,
                            pressure: np.ndarray, film_fraction: np.ndarray
                            ) -> tuple[float, float]:
    """(flow leaving through r_i, flow entering through r_o), m³/s, positive radially inwards, of
    the mass-conserving film: as ``leakage``, with the residual R = A p − L θ of the boundary
    nodes. 1ᵀA = 1ᵀL = 0, so the two agree to solver round-off in steady state."""
    residual = system.operator @ pressure - transport.matrix @ film_fraction
    return -float(residual[system.inner_dofs].sum()), float(residual[system.outer_dofs].sum())


def cavitation_fraction(system: ReynoldsSystem, cavitated: np.ndarray) -> float:
    """∫ I_h(χ) dA / ∫ dA: χ the indicator of the cavitated nodes, I_h the FE interpolant."""
    return float(system.area @ cavitated / system.area.sum())


def combined_stiffness(film: float, contact: float) -> float:
    """k_nx3 = (1/k_e + 1/k_c)⁻¹ = k_e k_c / (k_e + k_c) (paper eq. 12), N/m: film and contact
    springs in series.

    k_e = 0 (parallel faces) gives 0. A film with k_e < 0 (a gap diverging towards the sealed side)
    pushes the faces together as they close: the series spring is then negative (and infinite at
    k_e = -k_c), and is reported as such rather than hidden; the dynamic model rejects it.
    """
    if film == 0.0:
        return 0.0
    total = film + contact
    return math.copysign(math.inf, film) if total == 0.0 else film * contact / total
