"""Frozen inputs of the film problem: face geometry, fluid, boundary pressures, mesh options.

Every dataclass checks its values in ``__post_init__`` and raises a ``ParameterError`` (a
``ValueError``) that names the parameter and the offending value, so that a bad input fails
before any mesh or matrix is built. SI units throughout (m, rad, Pa, Pa s).
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass


class ParameterError(ValueError):
    """A bad input value. `parameter` names the dataclass field or argument the message is about
    (for a condition between fields: the first of them), `value` is what was given; callers such
    as the config layer map `parameter` to their own names instead of parsing the message."""

    def __init__(self, parameter: str, value, message: str):
        super().__init__(message)
        self.parameter = parameter
        self.value = value


def finite_number(name: str, value) -> float:
    """``value`` as a float, or a ParameterError naming ``name`` if it is not a finite real number."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ParameterError(name, value, f"{name} must be a real number, got {value!r}")
    if not math.isfinite(value):
        raise ParameterError(name, value, f"{name} must be finite, got {value!r}")
    return float(value)


def positive_number(name: str, value) -> float:
    """``value`` as a float, or a ParameterError naming ``name`` unless it is finite and > 0."""
    number = finite_number(name, value)
    if number <= 0.0:
        raise ParameterError(name, value, f"{name} must be positive, got {value!r}")
    return number


def whole_number(name: str, value, minimum: int) -> int:
    """``value`` as an int, or a ParameterError naming ``name`` unless it is an integer >= minimum."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise ParameterError(name, value, f"{name} must be an integer, got {value!r}")
    if value < minimum:
        raise ParameterError(name, value, f"{name} must be at least {minimum}, got {value!r}")
    return int(value)


def check_radii(inner_radius, outer_radius) -> tuple[float, float]:
    """The two radii of the annulus (m) as floats, validated: 0 < inner < outer."""
    inner = positive_number("inner_radius", inner_radius)
    outer = positive_number("outer_radius", outer_radius)
    if inner >= outer:
        raise ParameterError(
            "inner_radius", inner_radius,
            f"inner_radius must be smaller than outer_radius, got inner_radius={inner_radius!r}, "
            f"outer_radius={outer_radius!r}")
    return inner, outer


#: How the film treats the faces' roughness (config ``roughness.model``).
ROUGHNESS_MODELS = ("smooth", "patir_cheng")
#: Peklenik numbers of Patir & Cheng's tables (``fem.film.roughness``).
ORIENTATIONS = (1 / 9, 1 / 6, 1 / 3, 1.0, 3.0, 6.0, 9.0)


@dataclass(frozen=True)
class Roughness:
    """The faces' roughness as the film sees it (config ``roughness``; the flow factors:
    ``fem.film.roughness``).

    model: ``smooth`` (the smooth-film Reynolds equation, bit for bit) or ``patir_cheng``;
    rms: σ, the combined RMS height of both faces, m; orientation: γ = λ_θ/λ_r (1: isotropic,
    > 1 a circumferential lay), within [1/9, 9]; rotating_share: σ_rot²/σ², the rotating face's
    share of the roughness (0.5: both alike, no shear flow).
    """

    model: str = "smooth"
    rms: float = 0.3e-6
    orientation: float = 1.0
    rotating_share: float = 0.5

    def __post_init__(self):
        if self.model not in ROUGHNESS_MODELS:
            raise ParameterError("model", self.model, f"roughness model must be one of "
                                 f"{', '.join(ROUGHNESS_MODELS)}, got {self.model!r}")
        positive_number("rms", self.rms)
        gamma = positive_number("orientation", self.orientation)
        if not ORIENTATIONS[0] * (1 - 1e-12) <= gamma <= ORIENTATIONS[-1] * (1 + 1e-12):
            raise ParameterError("orientation", self.orientation,
                                 "orientation (Peklenik gamma) must lie in [1/9, 9], where "
                                 f"Patir & Cheng's fits are given, got {self.orientation!r}")
        share = finite_number("rotating_share", self.rotating_share)
        if not 0.0 <= share <= 1.0:
            raise ParameterError("rotating_share", self.rotating_share,
                                 f"rotating_share must lie in [0, 1], got {self.rotating_share!r}")

    @property
    def rough(self) -> bool:
        """The film takes the flow factors (not the smooth film)."""
        return self.model != "smooth"


@dataclass(frozen=True)
class FaceGeometry:
    """The contact annulus r_i <= r <= r_o and its gap h(r, θ) = h0 + β (r − r_i) + a cos(N θ).

    inner_radius, outer_radius: m. film_thickness: h0, the gap at r_i where cos(Nθ) = 0, m.
    coning: β, radial slope of the gap (rad, i.e. m/m; positive opens towards r_o).
    waviness_amplitude: a, m (>= 0). waviness_count: N, waves per revolution (>= 0).
    roughness: the faces' `Roughness` (smooth by default); with it h is the nominal separation
    of the faces' mean planes. A gap that closes anywhere on the annulus is contact, not a film,
    and is rejected.
    """

    inner_radius: float
    outer_radius: float
    film_thickness: float
    coning: float = 0.0
    waviness_amplitude: float = 0.0
    waviness_count: int = 0
    roughness: Roughness = Roughness()

    def __post_init__(self):
        check_radii(self.inner_radius, self.outer_radius)
        positive_number("film_thickness", self.film_thickness)
        finite_number("coning", self.coning)
        if finite_number("waviness_amplitude", self.waviness_amplitude) < 0.0:
            raise ParameterError("waviness_amplitude", self.waviness_amplitude,
                                 f"waviness_amplitude must be >= 0, got {self.waviness_amplitude!r}")
        whole_number("waviness_count", self.waviness_count, minimum=0)
        if not isinstance(self.roughness, Roughness):
            raise ParameterError("roughness", self.roughness,
                                 f"roughness must be a Roughness, got {self.roughness!r}")
        gap, radius, angle = self.minimum_gap()
        if gap <= 0.0:
            raise ParameterError(
                "film_thickness", self.film_thickness,
                f"the film gap closes: minimum gap h = {gap:.6g} m at r = {radius:.6g} m, "
                f"theta = {angle:.6g} rad (h = film_thickness + coning (r - inner_radius) "
                f"+ waviness_amplitude cos(waviness_count theta)); contact is not a film")

    def minimum_gap(self) -> tuple[float, float, float]:
        """(h_min in m, r in m, θ in rad) of the smallest gap on the annulus, exactly.

        h is linear in r, so its minimum lies on a circle; cos(Nθ) is smallest (−1) at θ = π/N,
        or is 1 everywhere when N = 0.
        """
        radius = self.inner_radius if self.coning >= 0.0 else self.outer_radius
        if self.waviness_count == 0:
            angle, waviness = 0.0, self.waviness_amplitude
        else:
            angle, waviness = math.pi / self.waviness_count, -self.waviness_amplitude
        gap = self.film_thickness + self.coning * (radius - self.inner_radius) + waviness
        return gap, radius, angle


#: Cavitation models: "jfo", mass-conserving (Jakobsson–Floberg–Olsson / Elrod–Adams: pressure
#: and film fraction, fem.film.jfo); "reynolds", the Swift–Stieber condition p >= p_cav alone
#: (fem.film.cavitation), which does not conserve mass in the cavitated zone.
CAVITATION_MODELS = ("jfo", "reynolds")


@dataclass(frozen=True)
class Fluid:
    """viscosity: μ, Pa s (> 0). cavitation_pressure: p_cav, Pa absolute; None switches
    cavitation off (the film then carries any pressure). cavitation_model: one of
    ``CAVITATION_MODELS``."""

    viscosity: float
    cavitation_pressure: float | None = 0.0
    cavitation_model: str = "jfo"

    def __post_init__(self):
        positive_number("viscosity", self.viscosity)
        if self.cavitation_pressure is not None:
            finite_number("cavitation_pressure", self.cavitation_pressure)
        if self.cavitation_model not in CAVITATION_MODELS:
            raise ParameterError("cavitation_model", self.cavitation_model,
                                 f"cavitation_model must be one of {CAVITATION_MODELS}, "
                                 f"got {self.cavitation_model!r}")

    @property
    def mass_conserving(self) -> bool:
        """True when the film cavitates and conserves mass in doing so (JFO)."""
        return self.cavitation_pressure is not None and self.cavitation_model == "jfo"


@dataclass(frozen=True)
class BoundaryPressures:
    """Absolute pressures (Pa) held on the inner circle r = r_i and the outer circle r = r_o."""

    inner: float
    outer: float

    def __post_init__(self):
        finite_number("inner", self.inner)
        finite_number("outer", self.outer)


@dataclass(frozen=True)
class MeshOptions:
    """Structured annulus mesh: ``radial`` elements across the face width, ``circumferential``
    elements around (>= 3), Lagrange ``order`` 1 (P1) or 2 (P2, curved isoparametric cells)."""

    radial: int = 16
    circumferential: int = 192
    order: int = 2

    def __post_init__(self):
        whole_number("radial", self.radial, minimum=1)
        whole_number("circumferential", self.circumferential, minimum=3)
        if whole_number("order", self.order, minimum=1) not in (1, 2):
            raise ParameterError("order", self.order, f"order must be 1 or 2, got {self.order!r}")


def check_cavitation_bound(fluid: Fluid, pressures: BoundaryPressures) -> None:
    """Both boundary pressures at or above the cavitation pressure (Pa): a film cannot hold a
    pressure below it. ParameterError naming cavitation_pressure and the pressure otherwise."""
    bound = fluid.cavitation_pressure
    if bound is None:
        return
    for name, value in (("inner", pressures.inner), ("outer", pressures.outer)):
        if value < bound:
            raise ParameterError(
                "cavitation_pressure", bound,
                f"cavitation_pressure {bound!r} Pa is above the {name} pressure {value!r} Pa: "
                f"a film cannot hold a pressure below its cavitation pressure")
