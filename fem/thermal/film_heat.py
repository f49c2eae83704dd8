"""The heat the film makes, per unit face area (physics.md section 5):

    Φ = θ μ U²/h + (h³/(12μ)) |∇p|² + f p_c U,        U = |ω| r,

the shear of the liquid share θ of the gap, the pressure flow's dissipation, the asperity friction.
Its viscous part integrates to the rotating face's friction power plus the leakage's pressure
work, ∫ Φ dA = ω T + (p_o − p_i) Q; ``film_heat`` makes that identity discrete on every film
(the mass-conserving one with the reformation work of its discrete transport, a first-order
term), to round-off. ``FilmHeat.radial_loads`` hands it to a heat path (``fem.thermal.heat_path``)
as loads on the hat functions of the thermal radii.
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass, replace
from typing import Callable

import numpy as np
from skfem import ElementQuad1

from .. import contact as asperity
from ..film.assembly import interpolate, nodal_area
from ..film.roughness import shear_stress_factors
from ..film.thickness import film_thickness
from ..film.transport import content_transport
from ..result import FilmResult


@dataclass(frozen=True)
class FilmHeat:
    """The heat the film makes, at the quadrature points of its basis.

    radius: where each point's heat is put, m (the point's radius; on the polar grid's vertex
    rule, the radial middle of the quarter cell the corner stands for, ``heat_radius``); heat:
    Φ dA there, W (summing to ``total``); couette, poiseuille, reformation, contact: the
    integrals of the four parts, W (``film_heat``).
    """

    radius: np.ndarray
    heat: np.ndarray
    couette: float
    poiseuille: float
    reformation: float
    contact: float

    @property
    def total(self) -> float:
        """∫ Φ dA, W."""
        return self.couette + self.poiseuille + self.reformation + self.contact

    def radial_loads(self, radii: np.ndarray) -> np.ndarray:
        """The heat as loads (W) on the hat functions of ``radii`` (m, ascending, covering the
        face): ∫ Φ ψ_k(r) dA. They sum to ``total``: the transfer conserves heat exactly."""
        return hat_loads(radii, self.radius, self.heat)


def hat_loads(radii: np.ndarray, radius: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """Σ_q w_q ψ_k(r_q) for the piecewise-linear hat functions ψ_k of the nodes ``radii``
    (ascending): the loads of point weights ``weights`` at ``radius`` (clipped to the nodes)."""
    radius = np.clip(np.ravel(radius), radii[0], radii[-1])
    weights = np.ravel(weights)
    cell = np.clip(np.searchsorted(radii, radius, side="right") - 1, 0, len(radii) - 2)
    share = (radius - radii[cell]) / (radii[cell + 1] - radii[cell])
    return (np.bincount(cell, weights * (1.0 - share), len(radii))
            + np.bincount(cell + 1, weights * share, len(radii)))


_POINT_RADII: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _point_radii(basis) -> tuple[np.ndarray, np.ndarray]:
    """(the radius of each quadrature point of ``basis``, where its heat is put: ``heat_radius``),
    m, made once per basis (the thermal iteration makes a film's heat tens of times a speed)."""
    radii = _POINT_RADII.get(basis)
    if radii is None:
        x, y = np.asarray(basis.global_coordinates())
        radius = np.hypot(x, y)
        radii = _POINT_RADII[basis] = radius, heat_radius(basis, radius)
        for values in radii:
            values.flags.writeable = False
    return radii


def heat_radius(basis, radius: np.ndarray) -> np.ndarray:
    """Where the heat of the quadrature points at ``radius`` (m, (cells, points)) is put, m.

    Gauss points (triangles) are inside their cells: their own radius. The polar grid's vertex
    rule (``fem.film.assembly.film_basis``) has its points on the grid's circles only, and its
    weight at a corner stands for the quarter of the cell at that corner: put at the radius of that
    quarter's middle, r + (r' − r)/4 with r' the cell's other circle. On hats at the circles and
    half-way between them (the thermal radii, 2R + 1) this is the heat spread evenly over the
    quarter, exactly (the hats are linear over it); at the corners themselves it loaded every
    other hat only, and the flux the hats' loads are of alternated in sign from radius to radius.
    """
    if not isinstance(basis.elem, ElementQuad1):
        return radius
    other = radius.min(axis=-1, keepdims=True) + radius.max(axis=-1, keepdims=True) - radius
    return 0.75 * radius + 0.25 * other


def film_heat(model, film: FilmResult, viscosity: Callable | None = None) -> FilmHeat:
    """Φ dA of a solved ``film`` of ``model`` (a ``fem.FilmModel``, its gap change included) at
    the quadrature points of its basis, with the viscosity field the film was solved with (None:
    ``fluid.viscosity``): the shear θ μ U²/h, the pressure flow's h³|∇p|²/(12μ), the reformation
    work Φ_r of the mass-conserving film (``reformation_heat``), the asperity friction f p_c U.

    The viscous parts make the energy identity discrete, to round-off, on every film:

        ∫ Φ_viscous dA = |ω| T_viscous + (p_o − p_cav) Q_o − (p_i − p_cav) Q_i,

    T_viscous the torque the film reports (Couette + pressure part) and Q its leakages (the
    mass-conserving film's Q_o = Q_i = Q: (p_o − p_i) Q; no cavitation pressure: p_cav = 0).
    With A the conductance operator, L θ the Couette flow (``fem.film.transport``; Reynolds: the
    right-hand side b = T 1) and the residual R = A p − L θ zero on every node whose pressure is
    free, pᵀR = pᵀA p − pᵀL θ is the pressure work of what the held nodes exchange: p_o Q_o −
    p_i Q_i on the circles, and p_cav (Q_i − Q_o) on the Reynolds film's cavitated nodes, the
    liquid the Swift–Stieber condition creates there (1ᵀR = 0). The shear part is |ω| T_Couette
    (the torque's quadrature), the pressure flow's part is pᵀA p (the operator's conductance and
    quadrature), and the pressure torque's power |ω| T_pressure = ∫ (h/2) U·∇p dA = pᵀT 1 =
    pᵀL 1 (L 1 = T 1: the reported torque is the one the transport counts), so

        ∫ Φ_viscous dA − |ω| T_viscous − pᵀR = Φ_r − pᵀL (1 − θ),

    and Φ_r = pᵀL (1 − θ) closes the identity: zero on a full film and on the Reynolds film
    (θ ≡ 1). tests/fem/test_thermal_identity.py: below 1e-13 of the pressure terms measured.
    (The torque's pressure part taken as pᵀL θ/|ω| would close it with no Φ_r, but converges at
    first order where the reported torque converges at second: docs/model.md.)
    The asperity part is f p_c(h) |ω| r at each point (the reported contact torque takes the
    contact load at the mean radius, f F_c r_m: the two differ by the spread of p_c r).
    """
    basis = model.basis
    x, y = np.asarray(basis.global_coordinates())
    radius, put = _point_radii(basis)
    # a solved film (fem.outputs.SolvedFilm) carries its system: the gap and μ it was solved with
    system = getattr(film, "system", None)
    if system is not None:
        gap, mu = system.film_thickness, system.viscosity
    else:
        face = replace(model.face, film_thickness=film.gap)
        gap = film_thickness(face, x, y)
        if model.gap_change is not None:
            gap = gap + model.gap_change(x, y)
        mu = (np.full(x.shape, model.fluid.viscosity) if viscosity is None
              else np.broadcast_to(np.asarray(viscosity(x, y), dtype=float), x.shape))
    weights = np.asarray(basis.dx)
    speed = abs(film.speed)
    fraction = np.asarray(interpolate(basis, film.film_fraction))
    pressure_gradient = np.asarray(interpolate(basis, film.pressure).grad)
    couette = fraction * mu * (speed * radius) ** 2 / gap * weights
    poiseuille = gap ** 3 / (12.0 * mu) * np.sum(pressure_gradient ** 2, axis=0) * weights
    flow = getattr(system, "flow", None)
    if flow is not None:  # rough faces: the sliding shear's φ_f + φ_fs, the pressure flow's ∇p·K∇p
        couette = couette * shear_stress_factors(flow.roughness, gap)[0]
        poiseuille = (np.einsum("deq,dfeq,feq->eq", pressure_gradient, flow.conductance,
                                pressure_gradient) if flow.conductance.ndim == 4
                      else flow.conductance * np.sum(pressure_gradient ** 2, axis=0)) * weights
    reformation = reformation_heat(model, film, gap)
    if model.asperities is not None:
        contact = (model.contact.friction_coefficient
                   * asperity.contact_pressure(model.contact, gap) * speed * radius * weights)
    else:
        contact = np.zeros_like(weights)
    return FilmHeat(radius=put,
                    heat=couette + poiseuille + reformation + contact,
                    couette=float(couette.sum()), poiseuille=float(poiseuille.sum()),
                    reformation=float(reformation.sum()), contact=float(contact.sum()))


def reformation_heat(model, film: FilmResult, gap: np.ndarray) -> np.ndarray:
    """Φ_r dA (W) at the quadrature points of the mass-conserving ``film`` of ``model``, the gap
    ``gap`` (m) there: the pressure work of the void the film's transport carries into its full
    film, pᵀL (1 − θ) in all (zero on a film without a cavity, and on the Reynolds film).

    L (``fem.film.transport``, the film's own: the gap and sliding velocity at the same points) has
    zero column sums, so pᵀL (1 − θ) = Σ_i (p_i − p_cav) [L (1 − θ)]_i, and only full nodes i
    (p_i > p_cav, θ_i = 1) contribute: Σ_j L_ij (1 − θ_j) is the gas (void) volume flow that
    the upwinded transport brings into i from the cavitated nodes j (L_ij >= 0 for j ≠ i), and
    p_i − p_cav the pressure it is collapsed against there: each term is >= 0. It is a
    discretisation term (the continuous film reforms at p_cav and does no such work): of first
    order in the cell size (tests/fem/test_thermal_identity.py). Each node's work is spread over
    its hat function, (W_i / ∫ φ_i dA) φ_i, at the quadrature points (P1 and Q1 hats are >= 0).
    """
    basis = model.basis
    if not model.fluid.mass_conserving or np.all(film.film_fraction == 1.0):
        return np.zeros(np.shape(gap))
    # a solved film (fem.outputs.SolvedFilm) carries its transport; a FilmResult's is made again
    transport = getattr(film, "transport", None)
    if transport is None:
        x, y = np.asarray(basis.global_coordinates())
        transport = content_transport(basis, gap, film.speed * np.array([-y, x]))
    work = ((film.pressure - model.fluid.cavitation_pressure)
            * (transport.matrix @ (1.0 - film.film_fraction)))
    return np.asarray(interpolate(basis, work / nodal_area(basis))) * np.asarray(basis.dx)
