"""Coefficients of a solved film: load, centre of pressure, stiffness, damping, leakage, friction.

Stiffness and damping differentiate the discrete equations ``R(p, θ; h0, ḣ) = 0`` with the
cavitated set held fixed: back-substitutions on the factorisation the solve ended with. The
Reynolds condition is the case θ ≡ 1 with the cavitated nodes at p = p_cav.
"""

from __future__ import annotations

import math
from typing import Callable

import numpy as np
from skfem import asm

from . import forms
from .assembly import ReynoldsSystem
from .transport import UpwindedTransport, galerkin_transport


def opening_force(system: ReynoldsSystem, pressure: np.ndarray) -> float:
    """W = ∫ p dA, N."""
    return float(system.area @ pressure)


def center_of_pressure(system: ReynoldsSystem, pressure: np.ndarray) -> np.ndarray:
    """(∫ p x dA, ∫ p y dA) / W, m; NaN where W = 0, which has no centre."""
    load = opening_force(system, pressure)
    if load == 0.0:
        return np.full(2, np.nan)
    field = system.basis.interpolate(pressure)
    moments = [asm(forms.pressure_moment, system.basis, pressure=field, axis=axis)
               for axis in (0, 1)]
    return np.array(moments) / load


#: A stiffness below this fraction of its two parts (conductance, transport), or of the film's
#: own scale W/h̄, is round-off: parallel faces have k_e = 0 exactly. (Their parts do not cancel:
#: each is round-off itself, about 1e-13 of W/h̄, since a uniform gap puts neither a Couette
#: source nor ∂A/∂h0 p on the interior equations; hence the film's scale beside the parts.)
ROUND_OFF = 1e-9


def film_stiffness(system: ReynoldsSystem, pressure: np.ndarray,
                   transport_sensitivity: np.ndarray,
                   solve_pressure_change: Callable[[np.ndarray], np.ndarray]) -> float:
    """k_e = −∂W/∂h0, N/m, for a uniform change of the gap (∂h/∂h0 = 1), any cavitation model.

    With R = A p − L θ (Reynolds: θ ≡ 1, L θ the Couette flow), ∂R/∂h0 = (∂A/∂h0) p − ∂(L θ)/∂h0,
    ∂A/∂h0 the operator of conductance 3h²/(12μ). ``transport_sensitivity``: ∂(L θ)/∂h0 at every
    node, m²/s (Reynolds: the Couette flow of a unit gap; JFO: ∂L θ with the upwinding pattern
    held). ``solve_pressure_change``: r ↦ δp on the interior nodes of the linearised film with the
    cavitated set held fixed. k_e = ∫ δp dA of δp solving for ∂R/∂h0, taken part by part so
    that a stiffness within ROUND_OFF of the parts' size or of W/h̄ (W = ∫ p dA, h̄ the mean
    gap) — a parallel face — comes out 0.
    """
    interior = system.interior_dofs
    conductance = asm(forms.conductance_action, system.basis, pressure=pressure,
                      conductance=system.film_thickness ** 2 / (4.0 * system.viscosity))
    parts = [float(system.area[interior] @ solve_pressure_change(part[interior]))
             for part in (conductance, transport_sensitivity)]
    stiffness = parts[0] - parts[1]
    scale = (abs(parts[0]) + abs(parts[1])
             + abs(opening_force(system, pressure)) / float(np.mean(system.film_thickness)))
    return 0.0 if abs(stiffness) <= ROUND_OFF * scale else stiffness


def couette_sensitivity(system: ReynoldsSystem) -> np.ndarray:
    """∂(Couette flow)/∂h0 = ∫ (1/2) U·∇φ_i dA, m²/s: the transport sensitivity of a full film."""
    return asm(forms.couette_flow, system.basis, film_thickness=np.ones_like(system.film_thickness),
               sliding_velocity=system.sliding_velocity)


def content_sensitivity(system: ReynoldsSystem, transport: UpwindedTransport,
                        film_fraction: np.ndarray) -> np.ndarray:
    """∂(L θ)/∂h0, m²/s, of the upwinded transport L = T + D (``fem.transport``): T of a unit
    gap, and D following the upwinding pattern of T."""
    unit_gap = galerkin_transport(system.basis, np.ones_like(system.film_thickness),
                                  system.sliding_velocity)
    return transport.derivative(unit_gap) @ film_fraction


def squeeze_damping(system: ReynoldsSystem,
                    solve_free: Callable[[np.ndarray], np.ndarray]) -> float:
    """c_e = −∂W/∂ḣ, N s/m: ∂R/∂ḣ = ∫ v dA, so c_e = aᵀ A_FF⁻¹ a with a = ∫ φ_i dA."""
    area = system.area[system.interior_dofs]
    return float(area @ solve_free(area))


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
    the shear on the rotating face is μU/h + (h/2)∇p. Its moment against the rotation is
    T = ∫ θ μ|ω| r²/h dA + sign(ω) ∫ (h/2) ∂p/∂θ dA (the stationary face feels the same Couette part
    and the pressure part with the opposite sign), θ the film fraction: the gas of a cavity
    carries no shear. ``film_fraction`` None (the Reynolds condition, which has none) takes the
    cavitated zone as full of liquid, an upper bound. ∇p = 0 in a cavity: no pressure part there.
    """
    fraction = (np.ones(system.basis.N) if film_fraction is None else film_fraction)
    couette = asm(forms.partial_film_couette_torque, system.basis, viscosity=system.viscosity,
                  speed=speed, film_thickness=system.film_thickness,
                  film_fraction=system.basis.interpolate(fraction))
    poiseuille = asm(forms.poiseuille_torque, system.basis,
                     pressure=system.basis.interpolate(pressure),
                     film_thickness=system.film_thickness)
    return float(couette), float(np.sign(speed) * poiseuille)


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
