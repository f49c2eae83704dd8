"""Coefficients of a solved film: load, centre of pressure, stiffness, damping, leakage, friction.

Stiffness and damping differentiate the discrete equations ``R(p, h0, ḣ) = 0`` on the free nodes
with the cavitated set held fixed: ``A_FF p' = −∂R/∂(h0 or ḣ)``, one back-substitution each on the
factorisation the pressure solve ended with (``solve_free``).
"""

from __future__ import annotations

import math
from typing import Callable

import numpy as np
from skfem import asm

from . import forms
from .assembly import ReynoldsSystem
from .parameters import Fluid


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


def film_stiffness(system: ReynoldsSystem, fluid: Fluid, pressure: np.ndarray,
                   solve_free: Callable[[np.ndarray], np.ndarray]) -> float:
    """k_e = −∂W/∂h0, N/m, for a uniform change of the gap (∂h/∂h0 = 1).

    ∂R/∂h0 = ∫ 3h²/(12μ) ∇p·∇v − ∫ (1/2) U·∇v; p' = −A_FF⁻¹ ∂R/∂h0; k_e = −∫ p' dA.
    """
    interior = system.interior_dofs
    sensitivity = (
        asm(forms.conductance_action, system.basis, pressure=pressure,
            conductance=system.film_thickness ** 2 / (4.0 * fluid.viscosity))
        - asm(forms.couette_flow, system.basis, film_thickness=np.ones_like(system.film_thickness),
              sliding_velocity=system.sliding_velocity))
    return float(system.area[interior] @ solve_free(sensitivity[interior]))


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


def friction_torque(system: ReynoldsSystem, fluid: Fluid, speed: float,
                    pressure: np.ndarray) -> tuple[float, float]:
    """(Couette part, pressure-gradient part) of the moment on the rotating face, N m.

    With the rotating face at z = h over the stationary one, u = U z/h + (z² − z h) ∇p/(2μ), and
    the shear on the rotating face is μU/h + (h/2)∇p. Its moment against the rotation is
    T = ∫ μ|ω| r²/h dA + sign(ω) ∫ (h/2) ∂p/∂θ dA (the stationary face feels the same Couette part
    and the pressure part with the opposite sign). The cavitated zone is taken as full of liquid
    for the Couette shear (an upper bound; ∇p = 0 there, so it adds no pressure part).
    """
    couette = asm(forms.couette_torque, system.basis, viscosity=fluid.viscosity, speed=speed,
                  film_thickness=system.film_thickness)
    poiseuille = asm(forms.poiseuille_torque, system.basis,
                     pressure=system.basis.interpolate(pressure),
                     film_thickness=system.film_thickness)
    return float(couette), float(np.sign(speed) * poiseuille)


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
