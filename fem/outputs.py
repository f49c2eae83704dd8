"""What a film solve reports, by family: each family is one function of the solved film that
returns some of `FilmResult`'s fields by name; `film_result` merges them into the result.

How a new output is added (a scalar or a nodal field):

1. declare it once, as a field of `fem.result.FilmResult` with ``quantity(units, description,
   dims)`` (the HDF5 file, the study tables, ``seal-results`` and the docs read it from there);
2. compute it in one function ``family(film: Film, found: Mapping[str, object]) -> dict`` here
   that returns ``{"field_name": value}`` (``found``: the fields the families before it
   returned, e.g. ``found["opening_force"]``), and append the function to `FAMILIES`, after the
   families it reads. An output of an existing family is one more key of that family's dict.

What the solvers know that a family needs goes into `SolvedFilm` (filled by
``FilmModel._reynolds`` / ``FilmModel._mass_conserving`` in `fem.solve`); what the model knows
(face, contact, cavitation model) is ``film.model``. `film_result` refuses a field that no family
or two families return, so a declaration without its function (or the reverse) fails at the
first solve. ``timings`` is the one field `film_result` fills itself (the families' own cost is
its "coefficients" entry).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, fields
from typing import Protocol

import numpy as np

from .film import coefficients
from .film.assembly import ReynoldsSystem
from .film.impedance import FilmImpedance, ImpedanceOptions
from .film.impedance import reduce as reduce_impedance
from .film.roughness import factors_of
from .film.thickness import film_thickness
from .operating import duty_parameter, face_friction_coefficient, mean_radius
from .parameters import FaceGeometry
from .result import FilmResult

#: meshio cell type by nodes per cell: P1, P2 triangles, the polar grid's quadrilaterals
_CELL_TYPES = {3: "triangle", 6: "triangle6", 4: "quad"}


@dataclass(frozen=True, eq=False)
class SolvedFilm:
    """A film solved at one gap: its state, its stiffness (N/m), the solver's iterations and
    residual, and the coefficients that cost a solve or an assembly, evaluated on demand:
    ``stiffness_matrix()`` and ``damping_matrix()`` the film's 3×3 K and C over the generalised
    coordinates (z, ay, az) (``fem.film.coefficients.film_stiffness_matrix``,
    ``film_damping_matrix``; K[0, 0] is ``stiffness``, C[0, 0] c_e), ``leakage()`` (inner, outer)
    (m³/s), ``torque()`` (Couette, pressure) parts of the viscous friction torque (N m).
    ``transport``: the mass-conserving film's upwinded transport L (``fem.film.transport``; None for
    the Reynolds film). ``impedance(K, C)``: the film's ``fem.film.impedance.FilmImpedance`` with
    its stiffness and damping matrices. ``timings``: seconds by solver stage."""

    system: ReynoldsSystem
    face: FaceGeometry
    speed: float
    pressure: np.ndarray
    film_fraction: np.ndarray
    cavitated: np.ndarray
    stiffness: float
    iterations: int
    residual: float
    stiffness_matrix: Callable[[], np.ndarray]
    damping_matrix: Callable[[], np.ndarray]
    leakage: Callable[[], tuple[float, float]]
    torque: Callable[[], tuple[float, float]]
    impedance: Callable[[np.ndarray, np.ndarray], FilmImpedance]
    transport: object = None
    timings: dict = field(default_factory=dict)

    @property
    def load(self) -> float:
        """W = ∫ p dA, N."""
        return coefficients.opening_force(self.system, self.pressure)

    @property
    def gap(self) -> float:
        """h0, m."""
        return self.face.film_thickness


class SolvedOn(Protocol):
    """What the families read of the model a film was solved on (``fem.solve.FilmModel``, which
    calls them: a protocol here, so that the outputs need not import their caller)."""

    face: FaceGeometry
    cavitation_model: str
    contact: object         # fem.contact.HertzContact or AsperityContact
    asperities: object      # fem.contact.FaceContact, None for a Hertz contact
    basis: object           # the skfem basis of the film
    gap_change: Callable | None


@dataclass(frozen=True, eq=False)
class Film:
    """What the families read: the solved film, the model it was solved on, the closing force
    (N; None: not given), the gap steps of the balance (None: the gap was imposed) and how its
    impedance is sampled and reduced (None: not asked for; its fields come out empty)."""

    solved: SolvedFilm
    model: SolvedOn
    closing_force: float | None = None
    balance_iterations: int | None = None
    impedance: ImpedanceOptions | None = None


def film_on_mesh(film: Film, found: Mapping[str, object]) -> dict:
    """The mesh, the nodal fields and the gap."""
    solved = film.solved
    basis = solved.system.basis
    points = basis.doflocs.T.copy()
    cells = basis.element_dofs.T.copy()
    gap = film_thickness(solved.face, points[:, 0], points[:, 1])
    change = film.model.gap_change
    if change is not None:
        gap = gap + change(points[:, 0], points[:, 1])
    return {
        "speed": solved.speed, "points": points, "cells": cells,
        "cell_type": _CELL_TYPES[cells.shape[1]],
        "cavitation_model": film.model.cavitation_model,
        "operating_gap": "imposed" if film.balance_iterations is None else "balanced",
        "pressure": solved.pressure,
        "film_thickness": gap,
        "film_fraction": solved.film_fraction, "cavitated": solved.cavitated,
        "gap": solved.face.film_thickness,
        "minimum_gap": (solved.face.minimum_gap()[0] if change is None
                        else float(np.min(gap))),
        "cavitation_fraction": coefficients.cavitation_fraction(solved.system, solved.cavitated),
    }


def load_and_contact(film: Film, found: Mapping[str, object]) -> dict:
    """The film load, the asperity contact (GW, in parallel) or the Hertz contact (in series),
    and the force balance."""
    solved, model = film.solved, film.model
    if model.asperities is None:
        contact = {
            "contact_model": "hertz_series", "contact_load": 0.0,
            "contact_stiffness": model.contact.stiffness,
            "angular_contact_stiffness": model.contact.angular_stiffness(model.face),
            "contact_stiffness_combined": coefficients.combined_stiffness(
                solved.stiffness, model.contact.stiffness),
            "contact_pressure": np.zeros(model.basis.N), "gap_to_roughness": math.nan}
    else:
        gap = solved.gap
        load, stiffness = model.asperities(gap)
        minimum = (gap - model.face.film_thickness + model.face.minimum_gap()[0]
                   if model.gap_change is None else found["minimum_gap"])
        contact = {
            "contact_model": "asperity", "contact_load": load, "contact_stiffness": stiffness,
            "angular_contact_stiffness": model.asperities.angular_stiffness(gap),
            "contact_stiffness_combined": solved.stiffness + stiffness,
            "contact_pressure": model.asperities.pressure(gap),
            "gap_to_roughness": minimum / model.contact.roughness}
    load = solved.load
    opening = load + contact["contact_load"]
    closing = math.nan if film.closing_force is None else float(film.closing_force)
    return contact | {
        "load": load, "opening_force": opening, "closing_force": closing,
        "contact_share": contact["contact_load"] / opening if opening else math.nan,
        "balance_residual": opening - closing,
        "balance_iterations": film.balance_iterations or 0,
        "center_of_pressure": coefficients.center_of_pressure(solved.system, solved.pressure),
        "film_moment": coefficients.generalized_forces(solved.system, solved.pressure)[1:],
    }


def film_coefficients(film: Film, found: Mapping[str, object]) -> dict:
    """The film's stiffness and damping: axial (k_e, c_e), and the 3×3 matrices of the load and
    moments over the axial gap and the tilts, whose (z, z) entries k_e and c_e are."""
    damping = film.solved.damping_matrix()
    return {"stiffness": film.solved.stiffness, "damping": float(damping[0, 0]),
            "film_stiffness_matrix": film.solved.stiffness_matrix(),
            "film_damping_matrix": damping}


def _sampled_at(frequency, frequencies, samples, exact) -> np.ndarray:
    """Z at ``frequency`` (Hz): the sample there (the check frequencies hold 1x and 2x the
    rotation within the band), else solved."""
    match = np.flatnonzero(np.isclose(frequencies, frequency, rtol=1e-12, atol=0.0))
    return samples[match[0]] if match.size else exact(2j * math.pi * frequency)


#: The multiples of the shaft speed at which the film's impedance is given exactly for the
#: harmonic response (the runout and the unbalance turn at 1x; 2x for the second harmonics).
HARMONIC_ORDERS = (1, 2)


def impedance(film: Film, found: Mapping[str, object]) -> dict:
    """The film's dynamic impedance Z(iω) at the sampled frequencies, its high-frequency
    stiffness K_∞ and the reduced element of its memory (``fem.film.impedance``), with the
    stiffness and damping matrices of `film_coefficients`, and Z exactly at ``HARMONIC_ORDERS``
    times the shaft speed (K + ikΩC without ``film.impedance``: the film as its coefficients)."""
    K, C = found["film_stiffness_matrix"], found["film_damping_matrix"]
    harmonic = np.array(HARMONIC_ORDERS) * abs(film.solved.speed)
    harmonic_frequency = harmonic / (2.0 * math.pi)
    if film.impedance is None:
        at_orders = K[None] + 1j * harmonic[:, None, None] * C[None]
        return {"impedance_frequency": np.zeros(0), "film_impedance_real": np.zeros((0, 3, 3)),
                "film_impedance_imag": np.zeros((0, 3, 3)),
                "harmonic_impedance_frequency": harmonic_frequency,
                "harmonic_impedance_real": at_orders.real,
                "harmonic_impedance_imag": at_orders.imag,
                "film_stiffness_high_frequency": np.full((3, 3), math.nan),
                "impedance_internal": np.zeros((0, 0)), "impedance_input": np.zeros((0, 3)),
                "impedance_output": np.zeros((3, 0)), "impedance_order": 0,
                "impedance_band": math.nan, "impedance_error": math.nan}
    exact = film.solved.impedance(K, C)
    reduced, frequencies, samples = reduce_impedance(exact, film.impedance, film.solved.speed,
                                                     film.solved.face.outer_radius)
    at_orders = np.array([_sampled_at(f, frequencies, samples, exact)
                          for f in harmonic_frequency])
    return {"impedance_frequency": frequencies, "film_impedance_real": samples.real,
            "film_impedance_imag": samples.imag,
            "harmonic_impedance_frequency": harmonic_frequency,
            "harmonic_impedance_real": at_orders.real, "harmonic_impedance_imag": at_orders.imag,
            "film_stiffness_high_frequency": reduced.high_frequency_stiffness,
            "impedance_internal": reduced.internal, "impedance_input": reduced.inputs,
            "impedance_output": reduced.output, "impedance_order": reduced.order,
            "impedance_band": film.impedance.max_frequency, "impedance_error": reduced.error}


def leakage(film: Film, found: Mapping[str, object]) -> dict:
    """The volume flows through the two edges and their imbalance."""
    inner, outer = film.solved.leakage()
    scale = max(abs(inner), abs(outer))
    return {"leakage_inner": inner, "leakage_outer": outer,
            "leakage_imbalance": abs(inner - outer) / scale if scale > 0.0 else 0.0}


def friction(film: Film, found: Mapping[str, object]) -> dict:
    """The friction torque by part, its power, and the face's friction coefficient and duty
    parameter (reads the opening and contact loads of `load_and_contact`)."""
    solved, face = film.solved, film.solved.face
    couette, pressure_part = solved.torque()
    opening = found["opening_force"]
    contact_torque = (film.model.contact.friction_coefficient * found["contact_load"]
                      * mean_radius(face) if found["contact_model"] == "asperity" else 0.0)
    torque = couette + pressure_part + contact_torque
    return {
        "friction_torque": torque, "friction_torque_couette": couette,
        "friction_torque_pressure": pressure_part, "friction_torque_contact": contact_torque,
        "friction_power": torque * abs(solved.speed),
        "friction_coefficient": (face_friction_coefficient(torque, opening, face)
                                 if opening > 0.0 else math.nan),
        "duty_parameter": (duty_parameter(solved.system.mean_viscosity, solved.speed, opening,
                                          face) if opening > 0.0 else math.nan),
    }


def roughness(film: Film, found: Mapping[str, object]) -> dict:
    """The average flow model at the nodes (reads the nodal gap of `film_on_mesh`): its flow
    factors, the face mean of the mean gap h̄_T and the smallest h/σ."""
    face, gap = film.solved.face, np.asarray(found["film_thickness"])
    area = film.solved.system.area
    if not face.roughness.rough:
        return {"mean_gap": float(area @ gap / area.sum()), "film_parameter_min": math.nan,
                "flow_factor_pressure_radial": np.ones_like(gap),
                "flow_factor_pressure_circumferential": np.ones_like(gap),
                "flow_factor_shear": np.zeros_like(gap)}
    factors = factors_of(face.roughness, gap)
    return {"mean_gap": float(area @ factors.mean_gap / area.sum()),
            "film_parameter_min": float(found["minimum_gap"]) / face.roughness.rms,
            "flow_factor_pressure_radial": factors.radial,
            "flow_factor_pressure_circumferential": factors.circumferential,
            "flow_factor_shear": factors.shear}


def solver_report(film: Film, found: Mapping[str, object]) -> dict:
    """How the cavitation solver did."""
    return {"active_set_iterations": film.solved.iterations,
            "complementarity_residual": film.solved.residual,
            "unknowns": int(film.solved.system.basis.N)}


def temperature(film: Film, found: Mapping[str, object]) -> dict:
    """The film's temperature and heat balance: not known to a film solved on its own (nan;
    ``fem.thermal.iteration`` fills them at the thermal equilibrium), but the heat it makes."""
    nodes = film.model.basis.N
    return {
        "temperature": np.full(nodes, math.nan), "viscosity": np.full(nodes, math.nan),
        "temperature_max": math.nan, "temperature_mean": math.nan, "heat_generated": math.nan,
        "heat_rotating_ring": math.nan, "heat_stationary_ring": math.nan,
        "heat_leakage": math.nan, "convection_rotating": math.nan,
        "convection_stationary": math.nan, "coning_change": 0.0,
        "quasi_static_stiffness": math.nan, "thermal_iterations": 0,
    }


#: The output families, in the order they run (a family reads what those before it returned).
FAMILIES: tuple[Callable[[Film, Mapping[str, object]], dict], ...] = (
    film_on_mesh, load_and_contact, film_coefficients, impedance, leakage, friction, roughness,
    solver_report, temperature)

#: The field `film_result` fills itself.
_OWN_FIELDS = frozenset({"timings"})


def film_result(film: Film) -> FilmResult:
    """The `FilmResult` of ``film``: the fields of every family in `FAMILIES`, and the timings
    (the solver's stages, and the families' cost as "coefficients", s)."""
    started = time.perf_counter()
    found: dict[str, object] = {}
    for family in FAMILIES:
        part = family(film, found)
        twice = found.keys() & part.keys()
        if twice:
            raise RuntimeError(f"{family.__name__} returns {sorted(twice)}, "
                               "which an earlier output family already returned")
        found.update(part)
    declared = {f.name for f in fields(FilmResult)} - _OWN_FIELDS
    if found.keys() != declared:
        raise RuntimeError(
            "the output families and FilmResult's declarations differ: "
            f"declared but not returned {sorted(declared - found.keys())}, "
            f"returned but not declared {sorted(found.keys() - declared)}")
    timings = dict(film.solved.timings)
    timings["coefficients"] = timings.get("coefficients", 0.0) + time.perf_counter() - started
    return FilmResult(**found, timings=timings)
