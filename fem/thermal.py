"""The film at its own temperature: the heat it makes, where that heat goes, and the film, the heat
balance and the force balance converged together.

Heat made in the film, per unit face area (physics.md section 5):

    Φ = θ μ U²/h + (h³/(12μ)) |∇p|² + f p_c U,        U = |ω| r,

the shear of the liquid share θ of the gap, the pressure flow's dissipation, the asperity friction.
Its integral is the rotating face's friction power plus the leakage's pressure work,
∫ Φ dA = ω T + (p_o − p_i) Q (``film_heat``: the identity is discrete on the Reynolds film).
The heat leaves through the rings (a ``HeatPath``: ``GlobalConductance`` one conductance H, W/K;
``fem.rings`` the meridian sections of both rings) and with the leakage, which enters at the
sealed liquid's temperature T_s and leaves at the film's: ρ c_p Q (T_exit − T_s).

The face temperature T_f(r) (radial only: the rotating ring turns far faster than heat diffuses)
sets μ(T_f(r)), which sets the film, its gap and its heat: a fixed point on the temperatures at
the heat path's radii, solved by Anderson-accelerated Picard iteration (plain Picard locks into a
two-state cycle at 3000 r/min on the default seal), each film warm-started from the last, until
the temperature changes by less than ``TEMPERATURE_TOLERANCE``. No fixed point below
``LARGEST_RISE`` above T_s (the heat grows faster with T than the rings remove it) is a thermal
runaway: a ``fem.operating.NoEquilibrium`` with remedy "thermal".

The dynamic coefficients of the film are those of the last film, at the equilibrium temperature
held fixed (thermal time constants are seconds, vibration periods milliseconds);
``ThermalState.quasi_static_stiffness`` is −dW/dh0 with the temperature following the gap.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, replace
from typing import Callable

import numpy as np

from . import contact as asperity
from .operating import NoEquilibrium
from .parameters import ParameterError, finite_number, positive_number
from .quantities import quantity
from .result import NODE, FilmResult
from .thickness import film_thickness
from .viscosity import ViscosityLaw

#: K: the thermal iteration ends when no face temperature changes by more than this.
TEMPERATURE_TOLERANCE = 1e-4

#: K above the sealed liquid beyond which the iteration calls the seal a thermal runaway: no
#: liquid film survives 500 K of heating (oils crack, water boils long before).
LARGEST_RISE = 500.0

#: Thermal iterations before the seal is called without a thermal equilibrium.
MAX_THERMAL_ITERATIONS = 60

#: Anderson acceleration: the last this many residual differences, and the Picard mixing.
ANDERSON_DEPTH = 5
MIXING = 0.7

#: Relative gap step of the quasi-static stiffness (central difference at h0 (1 ± step)).
QUASI_STATIC_STEP = 1e-2

THERMAL_MODELS = ("isothermal", "global", "rings")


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


def _convection(name, value):
    if value == "becker":
        return
    if isinstance(value, str):
        raise ParameterError(name, value, f"{name} must be a number (W/(m^2 K)) or 'becker', "
                             f"got {value!r}")
    if finite_number(name, value) < 0.0:
        raise ParameterError(name, value, f"{name} must be >= 0 W/(m^2 K), got {value!r}")


@dataclass(frozen=True)
class ThermalOptions:
    """How the film's temperature is found.

    model: "isothermal" (the film at sealed_temperature), "global" (one face temperature, heat
    to the sealed liquid through ``conductance``) or "rings" (the rings' meridian sections).
    sealed_temperature: T_s, K. conductance: H, W/K (> 0), or "auto" (from the rings' response to
    a uniform face flux). convection_rotating / convection_stationary: h_c on the wetted surfaces
    of each ring, W/(m² K) (>= 0), or "becker" (Becker 1963). deformation: the rings'
    thermoelastic displacement joins the gap (model "rings").
    """

    model: str = "isothermal"
    sealed_temperature: float = 313.15
    conductance: float | str = "auto"
    convection_rotating: float | str = "becker"
    convection_stationary: float | str = "becker"
    deformation: bool = False

    def __post_init__(self):
        if self.model not in THERMAL_MODELS:
            raise ParameterError("model", self.model,
                                 f"model must be one of {THERMAL_MODELS}, got {self.model!r}")
        positive_number("sealed_temperature", self.sealed_temperature)
        if self.conductance != "auto":
            if isinstance(self.conductance, str):
                raise ParameterError("conductance", self.conductance,
                                     f"conductance must be a number (W/K) or 'auto', got "
                                     f"{self.conductance!r}")
            positive_number("conductance", self.conductance)
        _convection("convection_rotating", self.convection_rotating)
        _convection("convection_stationary", self.convection_stationary)
        if not isinstance(self.deformation, bool):
            raise ParameterError("deformation", self.deformation,
                                 f"deformation must be true or false, got {self.deformation!r}")
        if self.deformation and self.model != "rings":
            raise ParameterError("deformation", self.deformation,
                                 "deformation needs model 'rings' (the rings' displacement), got "
                                 f"model {self.model!r}")


@dataclass(frozen=True)
class FilmHeat:
    """The heat the film makes, at the quadrature points of its basis.

    radius: r there, m; heat: Φ dA there, W (summing to ``total``); couette, poiseuille, contact:
    the integrals of the three parts, W.
    """

    radius: np.ndarray
    heat: np.ndarray
    couette: float
    poiseuille: float
    contact: float

    @property
    def total(self) -> float:
        """∫ Φ dA, W."""
        return self.couette + self.poiseuille + self.contact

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


def film_heat(model, film: FilmResult, viscosity: Callable | None = None) -> FilmHeat:
    """Φ dA of a solved ``film`` of ``model`` (a ``fem.FilmModel``) at the quadrature points of
    its basis, with the viscosity field the film was solved with (None: ``fluid.viscosity``).

    The parts use the same quadrature as the film's operator and torque: on the Reynolds film
    ∫ Φ_viscous dA = ω T_viscous + p_o Q_o − p_i Q_i holds to round-off (pᵀ(A p − b) summed
    over the Dirichlet nodes), the discrete form of ω T + (p_o − p_i) Q.
    The asperity part is f p_c(h) |ω| r at each point (the reported contact torque takes the
    contact load at the mean radius, f F_c r_m: the two differ by the spread of p_c r).
    """
    basis = model.basis
    x, y = np.asarray(basis.global_coordinates())
    radius = np.hypot(x, y)
    face = replace(model.face, film_thickness=film.gap)
    gap = film_thickness(face, x, y)
    mu = (np.full(x.shape, model.fluid.viscosity) if viscosity is None
          else np.broadcast_to(np.asarray(viscosity(x, y), dtype=float), x.shape))
    weights = np.asarray(basis.dx)
    speed = abs(film.speed)
    fraction = np.asarray(basis.interpolate(film.film_fraction))
    pressure_gradient = np.asarray(basis.interpolate(film.pressure).grad)
    couette = fraction * mu * (speed * radius) ** 2 / gap * weights
    poiseuille = gap ** 3 / (12.0 * mu) * np.sum(pressure_gradient ** 2, axis=0) * weights
    if model.asperities is not None:
        contact = (model.contact.friction_coefficient
                   * asperity.contact_pressure(model.contact, gap) * speed * radius * weights)
    else:
        contact = np.zeros_like(weights)
    return FilmHeat(radius=radius, heat=couette + poiseuille + contact,
                    couette=float(couette.sum()), poiseuille=float(poiseuille.sum()),
                    contact=float(contact.sum()))


def leakage_sink(radii: np.ndarray, temperature: np.ndarray, sealed_temperature: float,
                 capacity_flow: float) -> np.ndarray:
    """The heat (W) the leakage takes up at each node of ``radii``: it enters at T_s on the
    side it comes from and takes the film temperature node by node (upwind), so the loads sum to
    ρ c_p Q (T_exit − T_s). ``capacity_flow``: ρ c_p Q, W/K, Q positive radially inwards."""
    flow = abs(capacity_flow)
    upstream = np.empty_like(temperature)
    if capacity_flow >= 0.0:  # in at r_o, out at r_i
        upstream[:-1], upstream[-1] = temperature[1:], sealed_temperature
    else:
        upstream[1:], upstream[0] = temperature[:-1], sealed_temperature
    return flow * (temperature - upstream)


class GlobalConductance:
    """One face temperature: T = T_s + (heat into the rings) / H at every radius.

    radii: the two edges of the face, m. conductance: H, W/K. rotating_share: the share of the
    heat the rotating ring takes (from the rings model with ``auto``; None: not known).
    """

    def __init__(self, inner_radius: float, outer_radius: float, conductance: float,
                 sealed_temperature: float, rotating_share: float | None = None):
        self.radii = np.array([inner_radius, outer_radius])
        self.conductance = positive_number("conductance", conductance)
        self.sealed_temperature = sealed_temperature
        self.rotating_share = rotating_share

    def face_temperature(self, loads: np.ndarray) -> np.ndarray:
        """T_f (K) at ``radii`` for heat loads (W) into the rings there."""
        return np.full(len(self.radii),
                       self.sealed_temperature + float(np.sum(loads)) / self.conductance)

    def ring_heat(self, loads: np.ndarray) -> tuple[float, float]:
        """(into the rotating ring, into the stationary ring), W; NaN without a known share."""
        total = float(np.sum(loads))
        share = math.nan if self.rotating_share is None else self.rotating_share
        return share * total, (1.0 - share) * total


class Anderson:
    """Anderson acceleration (type II) of the fixed point x = g(x), with Picard mixing β:
    x⁺ = x + β f − (ΔX + β ΔF) γ, γ the least-squares fit of f by the last residual differences
    ΔF (f = g(x) − x)."""

    def __init__(self, depth: int = ANDERSON_DEPTH, mixing: float = MIXING):
        self.depth, self.mixing = depth, mixing
        self.points: list[np.ndarray] = []
        self.residuals: list[np.ndarray] = []

    def step(self, point: np.ndarray, residual: np.ndarray) -> np.ndarray:
        self.points.append(point.copy())
        self.residuals.append(residual.copy())
        del self.points[:-self.depth - 1], self.residuals[:-self.depth - 1]
        step = point + self.mixing * residual
        if len(self.points) > 1:
            delta_x = np.diff(np.array(self.points), axis=0).T
            delta_f = np.diff(np.array(self.residuals), axis=0).T
            gamma = np.linalg.lstsq(delta_f, residual, rcond=None)[0]
            step = step - (delta_x + self.mixing * delta_f) @ gamma
        return step


@dataclass(eq=False)
class ThermalState:
    """The film's temperature and heat balance (declared once: the film file writes these)."""

    temperature: np.ndarray = quantity("K", "face temperature T_f(r) at the film's nodes", NODE)
    viscosity: np.ndarray = quantity("Pa s", "film viscosity mu(T_f) at the nodes", NODE)
    temperature_max: float = quantity("K", "highest face temperature")
    temperature_mean: float = quantity("K", "area-weighted mean face temperature over the strip")
    heat_generated: float = quantity(
        "W", "heat made in the film, integral of Phi dA (viscous + asperity)")
    heat_rotating_ring: float = quantity("W", "heat into the rotating ring (nan: not split)")
    heat_stationary_ring: float = quantity("W", "heat into the stationary ring (nan: not split)")
    heat_leakage: float = quantity(
        "W", "heat carried away by the leakage, rho c_p Q (T_exit - T_s)")
    coning_change: float = quantity(
        "rad", "coning change from the rings' thermal deformation (0 without it)")
    quasi_static_stiffness: float = quantity(
        "N/m", "-dW/dh0 with the temperature following the gap (nan: isothermal)")
    thermal_iterations: int = quantity("1", "film solves of the thermal fixed point")


def heat_path(options: ThermalOptions, face, liquid: Liquid, rings=None):
    """The heat path of ``options``: a ``GlobalConductance`` for "global" (H given, or from the
    ``rings`` model's uniform-flux conductance with "auto"), the ``rings`` model for "rings"."""
    if options.model == "global":
        if options.conductance == "auto":
            if rings is None:
                raise ParameterError("conductance", "auto",
                                     "conductance 'auto' needs the rings (their sections)")
            conductance, share = rings.uniform_flux_conductance()
            return GlobalConductance(face.inner_radius, face.outer_radius, conductance,
                                     options.sealed_temperature, share)
        return GlobalConductance(face.inner_radius, face.outer_radius, options.conductance,
                                 options.sealed_temperature)
    if options.model == "rings":
        if rings is None:
            raise ParameterError("model", "rings", "model 'rings' needs the rings model")
        return rings
    raise ParameterError("model", options.model, "the isothermal film has no heat path")


class ThermalFilm:
    """The film of a ``fem.FilmModel`` at its thermal equilibrium.

    model: the film (its fluid's viscosity is not used where the law applies); law: μ(T)
    (``fem.viscosity``); liquid: ρ, c_p; options: ``ThermalOptions`` (model "global" or
    "rings"); path: the heat path (``heat_path``).
    """

    def __init__(self, model, law: ViscosityLaw, liquid: Liquid, options: ThermalOptions,
                 path):
        if options.model == "isothermal":
            raise ParameterError("model", options.model,
                                 "ThermalFilm needs model 'global' or 'rings'")
        self.model, self.law, self.liquid, self.options, self.path = (model, law, liquid,
                                                                      options, path)

    def viscosity_field(self, temperature: np.ndarray) -> Callable:
        """μ(x, y) = μ(T_f(r)) for face temperatures at the path's radii (K)."""
        radii = self.path.radii
        return lambda x, y: self.law(np.interp(np.hypot(x, y), radii, temperature))

    def balance(self, speed: float, closing_force: float, warm=None):
        """(film, state) at the gap balanced at the thermal equilibrium, ``speed`` in rad/s,
        ``closing_force`` in N; ``warm``: (film, state) of this model, e.g. the last speed's.
        The state's quasi_static_stiffness is −dW/dh0 of the imposed-gap equilibria at
        h0 (1 ± QUASI_STATIC_STEP) (central difference)."""
        def film_at(temperature, last):
            return self.model.balance(speed, closing_force, warm=last,
                                      viscosity=self.viscosity_field(temperature))
        film, state = self._equilibrium(film_at, warm)
        loads = []
        for sign in (1.0, -1.0):
            imposed, _ = self.solve(speed, film.gap * (1.0 + sign * QUASI_STATIC_STEP),
                                    warm=(film, state))
            loads.append(imposed.load)
        state.quasi_static_stiffness = (loads[1] - loads[0]) / (2.0 * QUASI_STATIC_STEP
                                                                 * film.gap)
        return film, state

    def solve(self, speed: float, gap: float | None = None, warm=None):
        """(film, state) at the imposed ``gap`` (m; default face.film_thickness) at the thermal
        equilibrium; ``warm`` as in ``balance``."""
        def film_at(temperature, last):
            return self.model.solve(speed, gap, warm=last,
                                    viscosity=self.viscosity_field(temperature))
        return self._equilibrium(film_at, warm)

    def _fixed_point(self, film_at, temperature, film):
        """Iterate T → film(μ(T)) → heat → rings → T until converged: (film, T_next, loads,
        sink, heat, iterations)."""
        sealed = self.options.sealed_temperature
        radii = self.path.radii
        accelerate = Anderson()
        for iteration in range(1, MAX_THERMAL_ITERATIONS + 1):
            try:
                film = film_at(temperature, film)
            except NoEquilibrium as error:
                if temperature.max() > sealed + 0.5 * LARGEST_RISE:
                    raise self._runaway(temperature, film, f"the film fails: {error}") from None
                raise
            heat = film_heat(self.model, film, self.viscosity_field(temperature))
            sink = leakage_sink(radii, temperature, sealed,
                                self.liquid.heat_capacity * film.leakage_inner)
            loads = heat.radial_loads(radii) - sink
            following = self.path.face_temperature(loads)
            change = following - temperature
            if np.max(np.abs(change)) <= TEMPERATURE_TOLERANCE:
                return film, following, loads, sink, heat, iteration
            temperature = accelerate.step(temperature, change)
            if temperature.max() > sealed + LARGEST_RISE:
                raise self._runaway(temperature, film, "the face temperature passes "
                                    f"T_s + {LARGEST_RISE:g} K")
            # below T_s no viscosity law is asked for: the faces are heated, never cooled
            temperature = np.maximum(temperature, sealed)
        raise self._runaway(temperature, film, f"no thermal equilibrium in "
                            f"{MAX_THERMAL_ITERATIONS} iterations")

    def _runaway(self, temperature, film, reason) -> NoEquilibrium:
        heat = "" if film is None else f" (last film: {film.friction_power:.4g} W at h0 = " \
                                       f"{film.gap:.4g} m)"
        return NoEquilibrium(
            f"thermal runaway: {reason}, face up to {float(np.max(temperature)):.6g} K{heat}: "
            "the film makes heat faster than the rings remove it; raise the conductance or the "
            "convection, or cool the sealed liquid", remedy="thermal")

    def _equilibrium(self, film_at, warm):
        sealed = self.options.sealed_temperature
        radii = self.path.radii
        if warm is None:
            temperature, film = np.full(len(radii), sealed), None
        else:
            film, state = warm
            temperature = np.interp(radii, np.hypot(*film.points.T[:2]), state.temperature)
        film, temperature, loads, sink, heat, iterations = self._fixed_point(
            film_at, temperature, film)
        note = self.law.out_of_range(temperature)
        if note is not None:
            warnings.warn(note, stacklevel=3)
        return film, self._state(film, temperature, loads, sink, heat, iterations)

    def _state(self, film, temperature, loads, sink, heat, iterations) -> ThermalState:
        radius = np.hypot(film.points[:, 0], film.points[:, 1])
        nodal = np.interp(radius, self.path.radii, temperature)
        rotating, stationary = self.path.ring_heat(loads)
        return ThermalState(
            temperature=nodal, viscosity=np.asarray(self.law(nodal), dtype=float),
            temperature_max=float(np.max(temperature)),
            temperature_mean=strip_mean(self.path.radii, temperature),
            heat_generated=heat.total, heat_rotating_ring=rotating,
            heat_stationary_ring=stationary, heat_leakage=float(np.sum(sink)),
            coning_change=0.0, quasi_static_stiffness=math.nan,
            thermal_iterations=iterations)


def strip_mean(radii: np.ndarray, temperature: np.ndarray) -> float:
    """∫ T 2πr dr / ∫ 2πr dr over the strip, T piecewise linear on ``radii`` (m): exact."""
    r0, r1 = radii[:-1], radii[1:]
    t0, t1 = temperature[:-1], temperature[1:]
    integral = np.sum((r1 - r0) / 6.0 * (t0 * (2.0 * r0 + r1) + t1 * (r0 + 2.0 * r1)))
    return float(integral / (0.5 * (radii[-1] ** 2 - radii[0] ** 2)))
