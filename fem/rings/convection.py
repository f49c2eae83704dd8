"""Convection from a seal ring to the sealed liquid: Becker's rotating-cylinder correlation.

Becker (1963), a cylinder rotating in a liquid at rest:
    Nu = h_c D / k_f = 0.133 Re^(2/3) Pr^(1/3),   Re = ω D² / (2 ν),   Pr = ν ρ c_p / k_f,
D the cylinder's outer diameter. SI inputs throughout.
"""

from __future__ import annotations

from ..parameters import finite_number, positive_number


def becker_convection(speed: float, diameter: float, kinematic_viscosity: float, density: float,
                      specific_heat: float, thermal_conductivity: float) -> float:
    """h_c in W/(m² K) of a cylinder of outer ``diameter`` (m) turning at ``speed`` (rad/s, sign =
    direction) in a liquid of ``kinematic_viscosity`` ν (m²/s), ``density`` (kg/m³),
    ``specific_heat`` (J/(kg K)) and ``thermal_conductivity`` k_f (W/(m K)). 0 at rest (the
    correlation has no natural-convection floor)."""
    omega = abs(finite_number("speed", speed))
    diameter = positive_number("diameter", diameter)
    nu = positive_number("kinematic_viscosity", kinematic_viscosity)
    conductivity = positive_number("thermal_conductivity", thermal_conductivity)
    prandtl = (nu * positive_number("density", density)
               * positive_number("specific_heat", specific_heat) / conductivity)
    reynolds = omega * diameter ** 2 / (2.0 * nu)
    return 0.133 * reynolds ** (2.0 / 3.0) * prandtl ** (1.0 / 3.0) * conductivity / diameter
