"""The sealed liquid: its viscosity as a function of temperature, μ(T), the range each law is
trusted in, and its heat properties (``Liquid``).

Three frozen laws, each called as ``law(T)`` with T in K (scalar or array), returning μ in Pa s:

- ``ConstantViscosity``: μ the same at every temperature (the isothermal film of before).
- ``WaltherViscosity``: Walther / ASTM D341 from an oil datasheet's two kinematic viscosities,
  log10 log10(ν + 0.7) = A − B log10 T (ν in mm²/s, T in K), A and B through ν(313.15 K) and
  ν(373.15 K); μ = ρ ν with a constant density ρ.
- ``VogelViscosity``: μ = a exp(b / (T − c)) (Vogel 1921), e.g. water or an oil's own fit.

``temperature_range`` is where a law is trusted: a thermal run that visits temperatures outside
it says so (``out_of_range``). ``slope`` is dμ/dT (Pa s/K), for monotonicity checks and a
Newton step on the temperature.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .parameters import ParameterError, finite_number, positive_number

#: K: the datasheet temperatures of ASTM D341 (40 °C and 100 °C).
DATASHEET_TEMPERATURES = (313.15, 373.15)

#: mm²/s: the Walther form with the constant 0.7 holds down to this kinematic viscosity (ASTM
#: D341: the simple form is within its repeatability for ν >= 2 mm²/s); a face hotter than the
#: temperature where the oil thins to it is extrapolation.
WALTHER_SMALLEST_KINEMATIC = 2.0

#: K: below the freezing point of water the datasheet law of a lubricating oil is extrapolated
#: too far from its 40 °C point to be trusted (pour points of ISO VG oils lie around 240-260 K).
WALTHER_LOWEST_TEMPERATURE = 273.15


class ViscosityLaw:
    """μ(T): ``__call__(temperature)`` in Pa s, ``slope(temperature)`` dμ/dT in Pa s/K,
    ``temperature_range`` (lowest, highest) K where the law is trusted."""

    temperature_range: tuple[float, float] = (0.0, math.inf)

    def __call__(self, temperature):
        raise NotImplementedError

    def slope(self, temperature):
        raise NotImplementedError

    def out_of_range(self, temperatures) -> str | None:
        """A one-line note when some of ``temperatures`` (K) lie outside ``temperature_range``,
        else None."""
        values = np.asarray(temperatures, dtype=float)
        low, high = self.temperature_range
        if values.size == 0 or (values.min() >= low and values.max() <= high):
            return None
        return (f"the film's temperatures {values.min():.6g} to {values.max():.6g} K leave the "
                f"range of the {self.name} viscosity law, {low:.6g} to {high:.6g} K: "
                f"the viscosity there is extrapolated")

    @property
    def name(self) -> str:
        raise NotImplementedError


@dataclass(frozen=True)
class ConstantViscosity(ViscosityLaw):
    """viscosity: μ, Pa s, at every temperature."""

    viscosity: float

    def __post_init__(self):
        positive_number("viscosity", self.viscosity)

    def __call__(self, temperature):
        return np.full(np.shape(temperature), self.viscosity)[()]

    def slope(self, temperature):
        return np.zeros(np.shape(temperature))[()]

    @property
    def name(self) -> str:
        return "constant"


@dataclass(frozen=True)
class WaltherViscosity(ViscosityLaw):
    """ASTM D341 through ``kinematic_viscosity_40C`` and ``kinematic_viscosity_100C`` (m²/s, at
    313.15 and 373.15 K; the 100 °C one smaller), μ = ``density`` (kg/m³) × ν."""

    kinematic_viscosity_40C: float
    kinematic_viscosity_100C: float
    density: float

    def __post_init__(self):
        cold = positive_number("kinematic_viscosity_40C", self.kinematic_viscosity_40C)
        hot = positive_number("kinematic_viscosity_100C", self.kinematic_viscosity_100C)
        positive_number("density", self.density)
        if hot >= cold:
            raise ParameterError(
                "kinematic_viscosity_100C", self.kinematic_viscosity_100C,
                f"kinematic_viscosity_100C ({hot!r} m^2/s) must be smaller than "
                f"kinematic_viscosity_40C ({cold!r} m^2/s): a liquid thins as it warms")
        if hot * 1e6 <= 1.0 - 0.7:
            raise ParameterError(
                "kinematic_viscosity_100C", self.kinematic_viscosity_100C,
                f"kinematic_viscosity_100C must exceed 3e-7 m^2/s for ASTM D341 "
                f"(log log (nu + 0.7), nu in mm^2/s), got {hot!r}")

    @property
    def coefficients(self) -> tuple[float, float]:
        """(A, B) of log10 log10(ν + 0.7) = A − B log10 T, ν in mm²/s, T in K."""
        points = [math.log10(math.log10(nu * 1e6 + 0.7))
                  for nu in (self.kinematic_viscosity_40C, self.kinematic_viscosity_100C)]
        logs = [math.log10(t) for t in DATASHEET_TEMPERATURES]
        slope = (points[0] - points[1]) / (logs[1] - logs[0])
        return points[0] + slope * logs[0], slope

    def kinematic(self, temperature):
        """ν(T), m²/s."""
        intercept, slope = self.coefficients
        t = np.asarray(temperature, dtype=float)
        return ((10.0 ** (10.0 ** (intercept - slope * np.log10(t))) - 0.7) * 1e-6)[()]

    def __call__(self, temperature):
        return self.density * self.kinematic(temperature)

    def slope(self, temperature):
        # d/dT of 10^(10^z) with z = A − B log10 T: 10^(10^z) ln10 · 10^z ln10 · (−B/(T ln10))
        intercept, slope = self.coefficients
        t = np.asarray(temperature, dtype=float)
        inner = 10.0 ** (intercept - slope * np.log10(t))
        return (-self.density * 1e-6 * 10.0 ** inner * math.log(10.0) * inner * slope / t)[()]

    @property
    def temperature_range(self) -> tuple[float, float]:
        """(273.15 K, the temperature where ν falls to 2 mm²/s)."""
        intercept, slope = self.coefficients
        z = math.log10(math.log10(WALTHER_SMALLEST_KINEMATIC + 0.7))
        return WALTHER_LOWEST_TEMPERATURE, 10.0 ** ((intercept - z) / slope)

    @property
    def name(self) -> str:
        return "walther"


@dataclass(frozen=True)
class VogelViscosity(ViscosityLaw):
    """μ = a exp(b / (T − c)): a in Pa s (> 0), b in K (> 0), c in K (>= 0); defined for T > c."""

    a: float
    b: float
    c: float

    def __post_init__(self):
        positive_number("a", self.a)
        positive_number("b", self.b)
        if finite_number("c", self.c) < 0.0:
            raise ParameterError("c", self.c, f"c must be >= 0 K, got {self.c!r}")

    def _excess(self, temperature):
        t = np.asarray(temperature, dtype=float)
        if not np.all(t > self.c):
            raise ParameterError(
                "temperature", float(np.min(t)),
                f"the Vogel law mu = a exp(b / (T - c)) needs T > c = {self.c!r} K, got "
                f"T = {float(np.min(t))!r} K")
        return t - self.c

    def __call__(self, temperature):
        return (self.a * np.exp(self.b / self._excess(temperature)))[()]

    def slope(self, temperature):
        excess = self._excess(temperature)
        return (-self.a * self.b * np.exp(self.b / excess) / excess ** 2)[()]

    @property
    def temperature_range(self) -> tuple[float, float]:
        """(c + b/10, ∞): within b/10 of c the viscosity grows by e^10 and more, far beyond any
        liquid (a glass)."""
        return self.c + 0.1 * self.b, math.inf

    @property
    def name(self) -> str:
        return "vogel"


@dataclass(frozen=True)
class Liquid:
    """Heat properties of the sealed liquid: density (kg/m³), specific_heat (J/(kg K)),
    thermal_conductivity (W/(m K)); ISO VG 32 by default."""

    density: float = 870.0
    specific_heat: float = 1950.0
    thermal_conductivity: float = 0.13

    def __post_init__(self):
        for name in ("density", "specific_heat", "thermal_conductivity"):
            positive_number(name, getattr(self, name))

    @property
    def heat_capacity(self) -> float:
        """ρ c_p, J/(m³ K)."""
        return self.density * self.specific_heat
