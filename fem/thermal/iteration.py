"""The film at its own temperature: the film, the heat balance and the force balance converged
together.

The film makes its heat (``fem.thermal.film_heat``); it leaves through the rings or one conductance
and with the leakage (``fem.thermal.heat_path``). With thermal coning the rings' face separation
joins the gap (``fem.FilmModel.with_gap_change``) inside the same iteration.

The face temperature T_f(r) (radial only: the rotating ring turns far faster than heat diffuses)
sets μ(T_f(r)), which sets the film, its gap and its heat: a fixed point on the temperatures at
the heat path's radii, solved by Picard iteration relaxed by a fitted scalar model of the heat's
viscosity dependence (``ThermalFilm._step``; plain Picard locks into a two-state cycle at
3000 r/min on the default seal), each film warm-started from the last, until
the temperature changes by less than ``TEMPERATURE_TOLERANCE``. A balanced gap converges with
the temperature (``_BalancedGap``): one film per thermal step and a Newton step of h0 on the
force balance, to the balance's own tolerance, a full balance only where Newton is not to be
trusted. No fixed point below
``LARGEST_RISE`` above T_s (the heat grows faster with T than the rings remove it) is a thermal
runaway: a ``fem.operating.NoEquilibrium`` with remedy "thermal"; an iteration that neither
settles nor runs away (its rise bounded, not growing) is a NoEquilibrium without a remedy, told
apart: a numerical failure, not a physical verdict.

The dynamic coefficients of the film are those of the last film, at the equilibrium temperature
held fixed (thermal time constants are seconds, vibration periods milliseconds);
``FilmResult.quasi_static_stiffness`` is −dW/dh0 with the temperature following the gap.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, replace
from typing import Callable, NamedTuple

import numpy as np

from ..film.impedance import ImpedanceOptions
from ..film.thickness import film_thickness
from ..liquid import Liquid, ViscosityLaw
from ..operating import RELATIVE_TOLERANCE, NoEquilibrium
from ..operating import balance_state
from ..outputs import Film, film_result
from ..parameters import ParameterError, finite_number, positive_number
from ..result import FilmResult
from ..rings.convection import becker_convection
from ..serial import one_blas_thread
from ..solve import BalanceSolves
from .film_heat import FilmHeat, film_heat
from .heat_path import GlobalConductance, RingsPath, leakage_sink, strip_mean

#: K: the thermal iteration ends when no face temperature changes by more than this.
TEMPERATURE_TOLERANCE = 1e-4

#: K above the sealed liquid beyond which the iteration calls the seal a thermal runaway: no
#: liquid film survives 500 K of heating (oils crack, water boils long before).
LARGEST_RISE = 500.0

#: Thermal iterations before the seal is called without a thermal equilibrium.
MAX_THERMAL_ITERATIONS = 60

#: m: with thermal coning, the iteration also waits until the face separation changes by less
#: than this anywhere (the force balance's own resolution is ~1e-8 of the gap, 2e-14 m).
GAP_TOLERANCE = 1e-12

#: Films of the coupled iteration without a balanced one before the full balance takes over.
COUPLED_STEPS = 20

#: Relative gap step of the quasi-static stiffness (central difference at h0 (1 ± step)).
QUASI_STATIC_STEP = 1e-2

#: The imposed-gap equilibria of the quasi-static stiffness also end once the load's remaining
#: change is below this fraction of the frozen difference k_e 2 QUASI_STATIC_STEP h0 (a share of
#: k_qs's error): the remaining change is dW/dT̄ times the mean temperature change the next
#: step would make, dW/dT̄ the secant of two films of the iteration (or of the other side, or
#: of the last speed's), and the load is taken with it. Measured against the equilibria at
#: 1e-7 K (default seal, 1600 r/min cold and a 1000–1180 r/min map): k_qs within 2.5e-4 (1e-4
#: and below for the most), 10–14 films from cold where a 1e-3 K temperature tolerance took
#: 12–15 for the same accuracy (1.9e-4), and 1e-4 of the load (2–5e-5) 12–15.
QUASI_STATIC_LOAD = 1e-3

#: K: the secant dW/dT̄ of two films is refitted only where their mean temperatures differ by
#: more than this (below, the balance's own 1e-8 of W is a noticeable part of the difference).
RESOLVED_MEAN = 1e-3

THERMAL_MODELS = ("isothermal", "global", "rings")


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
    of each ring, W/(m² K) (>= 0), or "becker" (Becker 1963). convection_stationary_swirl:
    the stationary ring's Becker correlation taken at this fraction of the shaft speed (0..1):
    the liquid that cools it only swirls past, its core turning at about half the rotor's
    (Daily & Nece, J. Basic Eng. 82 (1960) 217: 0.4–0.5 between a rotor and a stator); 1, the
    full speed as before. deformation: the rings' thermoelastic displacement joins the gap
    (model "rings").
    """

    model: str = "isothermal"
    sealed_temperature: float = 313.15
    conductance: float | str = "auto"
    convection_rotating: float | str = "becker"
    convection_stationary: float | str = "becker"
    convection_stationary_swirl: float = 0.5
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
        swirl = finite_number("convection_stationary_swirl", self.convection_stationary_swirl)
        if not 0.0 <= swirl <= 1.0:
            raise ParameterError("convection_stationary_swirl", self.convection_stationary_swirl,
                                 "convection_stationary_swirl must lie in [0, 1] (a fraction of "
                                 f"the shaft speed), got {self.convection_stationary_swirl!r}")
        if not isinstance(self.deformation, bool):
            raise ParameterError("deformation", self.deformation,
                                 f"deformation must be true or false, got {self.deformation!r}")
        if self.deformation and self.model != "rings":
            raise ParameterError("deformation", self.deformation,
                                 "deformation needs model 'rings' (the rings' displacement), got "
                                 f"model {self.model!r}")


class RingsState(NamedTuple):
    """The rings at the thermal equilibrium: their temperature (``fem.rings.RingTemperature``)
    and, with thermal coning, their deformation (``fem.rings.RingDeformation``, else None)."""

    temperature: object
    deformation: object


class _Equilibrium(NamedTuple):
    """A converged thermal iteration: the last film (``fem.outputs.SolvedFilm``) and the model
    (with the gap change) it was solved on, the temperature (K) and face separation (m) at the
    radii it was solved at, the temperature they give (K), the heat loads into the rings (W),
    the leakage's sink (W), the film's heat (``FilmHeat``) and the iterations taken."""

    film: object
    model: object
    temperature: np.ndarray
    separation: np.ndarray
    following: np.ndarray
    loads: np.ndarray
    sink: np.ndarray
    heat: FilmHeat
    iterations: int


class _Converged(NamedTuple):
    """What a solved speed leaves for the next (``ThermalFilm._predicted``): its speed (rad/s),
    gap h0 (m), the temperature (K) and face separation (m) at ``ThermalFilm.radii`` its last
    film was solved at, and its quasi-static equilibria at h0 (1 ± QUASI_STATIC_STEP), each as
    its (temperature, separation) changes from these (None: not solved)."""

    speed: float
    gap: float
    temperature: np.ndarray
    separation: np.ndarray
    sides: tuple | None


class _ImposedGap:
    """The gap of an imposed-gap iteration: every film at ``gap`` (m), warm-started from the
    last; ``loads``: W (N) of each film solved (the last one corrected as the iteration ends
    by its load, ``load_settled``). ``load_tolerance``: N, or None (the temperature and
    separation tolerances alone end it); ``slope``: dW/dT̄ (N/K) to start from, or None."""

    #: how the final film's impedance is sampled (``fem.film.impedance.ImpedanceOptions``; None:
    #: not asked for, as for the quasi-static equilibria's films)
    impedance = None

    def __init__(self, speed: float, gap: float, exponent: float = 1.0,
                 load_tolerance: float | None = None, slope: float | None = None):
        self.speed, self.gap, self.loads, self.means = speed, gap, [], []
        # the quasi-static equilibria (a load tolerance) need the films' loads alone, not k_e
        self._columns = ("z",) if load_tolerance is None else ()
        self.exact, self.exponent = True, exponent
        self.tolerances = (TEMPERATURE_TOLERANCE, GAP_TOLERANCE)
        self.load_tolerance, self.slope = load_tolerance, slope

    def film(self, model, viscosity, last):
        solves = BalanceSolves(model, self.speed, last, viscosity, self._columns)
        solves(self.gap)
        self.loads.append(solves.last.load)
        return replace(solves.last, timings=solves.timings)

    def balanced(self, model, held: bool) -> bool:
        return True

    def anticipate(self, viscosity: float, following: float) -> None:
        pass

    def load_settled(self, mean: float, following: float) -> bool:
        """Whether the load of the last film, solved at the mean temperature ``mean`` (K), is
        within ``load_tolerance`` of the equilibrium's, the next step going to ``following``
        (K): then the last load takes the change dW/dT̄ (following − mean)."""
        self.means.append(mean)
        if len(self.means) > 1 and abs(self.means[-1] - self.means[-2]) > RESOLVED_MEAN:
            self.slope = ((self.loads[-1] - self.loads[-2])
                          / (self.means[-1] - self.means[-2]))
        if self.load_tolerance is None or self.slope is None:
            return False
        change = self.slope * (following - mean)
        if abs(change) > self.load_tolerance:
            return False
        self.loads[-1] += change
        return True

    def result(self, solved, model) -> Film:
        return Film(solved, model, impedance=self.impedance)


class _BalancedGap:
    """The gap of a balanced iteration, converged together with the temperature: one film per
    thermal step at the current h0, then the force balance's own Newton step of h0 (on
    ln F_open with k_e + k_asp, ``fem.operating``) for the next, until |F_open − F_close| <=
    RELATIVE_TOLERANCE · F_close, from ``start`` (m: the last map speed's gap, or from cold
    ``FilmModel.start_gap``). A full balance (``FilmModel.balanced``: the bracketed search,
    which also finds a seal that blows open or closes) instead where the Newton step leaves the
    gap bounds, where it failed to halve the imbalance at an unchanged temperature, or after
    COUPLED_STEPS films without a balanced one (a safeguard: 6–11 from cold on the default seal).

    From cold this takes 7 films to the balance at the thermal equilibrium on the default seal
    at 1600 r/min where the full isothermal balance first took 7 and the coupled iteration 5
    more (measured); at 20 r/min, contact-dominated, the first Newton step leaves the bounds
    and the full balance takes over: 2 films more than before."""

    impedance = None  # as _ImposedGap's

    def __init__(self, speed: float, closing_force: float, start: float,
                 exponent: float = 1.0, slope: float | None = None):
        self.speed, self.closing_force, self.gap = speed, closing_force, start
        self.exact = False
        self.steps = -1  # gap steps: films solved − 1
        self.state = self.compare = None
        self.unbalanced = 0  # films since the last balanced one
        self.levels = []  # (the film's balance state, ln of its mean viscosity) per step
        #: the heat's viscosity exponent of ``ThermalFilm._step`` and s of ``anticipate``, so
        #: far (the last speed's to start a map speed)
        self.exponent, self.slope = exponent, slope
        self.tolerances = (TEMPERATURE_TOLERANCE, GAP_TOLERANCE)

    def film(self, model, viscosity, last):
        if not self.exact:  # the separation moved since the step was taken: its bounds too
            lower, upper = model.gap_bounds()
            self.exact = not lower < self.gap < upper
        if self.exact:
            solved, point = model.balanced(self.speed, self.closing_force, self.gap, last,
                                           viscosity)
            self.steps += point.iterations + 1
            self.compare, self.unbalanced = None, 0
            self.state = balance_state(lambda gap: (solved.load, solved.stiffness),
                                         model.asperities, self.closing_force, solved.gap)
            return solved
        # a film that fails is a NoEquilibrium naming the gap, as in the balance
        solves = BalanceSolves(model, self.speed, last, viscosity)
        self.state = balance_state(solves, model.asperities, self.closing_force, self.gap)
        self.steps += 1
        return replace(solves.last, timings=solves.timings)

    def balanced(self, model, held: bool) -> bool:
        """Whether the last film balances the faces; if not, the next film's gap is set.
        ``held``: the next film has the same temperature and face separation."""
        residual, self.bounds = self.state.residual, model.gap_bounds()
        if abs(residual) <= RELATIVE_TOLERANCE * self.closing_force:
            self.gap, self.exact, self.compare = self.state.gap, False, None
            self.unbalanced = 0
            return True
        newton = self.state.newton()
        self.unbalanced += 1
        stalled = ((self.compare is not None and abs(residual) > 0.5 * abs(self.compare))
                   or self.unbalanced > COUPLED_STEPS)
        self.exact = stalled or not self.bounds[0] < newton < self.bounds[1]
        self.gap = self.state.gap if self.exact else newton
        self.compare = residual if held and not self.exact else None
        return False

    def load_settled(self, mean: float, following: float) -> bool:
        return False

    def anticipate(self, viscosity: float, following: float) -> None:
        """Move the next gap by what the next temperature does to the balance: the mean
        viscosity goes from ``viscosity`` to ``following`` (Pa s), and F_open by
        s ln(following/viscosity), s = ∂ln F_open/∂ln μ at a fixed gap, the secant of the
        last two films once they differ in μ (the part of Δln F_open that their gaps'
        difference, −k/F_open Δh0, does not explain; before that the last speed's s, or
        none: then the next film finds it)."""
        self.levels.append((self.state, math.log(viscosity)))
        if len(self.levels) >= 2 and self.levels[-2][1] != self.levels[-1][1]:
            (one, level_one), (two, level_two) = self.levels[-2:]
            stiffness = (one.film_stiffness + one.contact_stiffness + two.film_stiffness
                         + two.contact_stiffness)
            opening = [state.film_load + state.contact_load for state in (one, two)]
            explained = -stiffness / (opening[0] + opening[1]) * (two.gap - one.gap)
            slope = (math.log(opening[1] / opening[0]) - explained) / (level_two - level_one)
            self.slope = min(max(slope, 0.0), 1.0)  # a load at most ∝ μ: the hydrodynamic film
        if self.exact or self.slope is None:
            return
        state = self.state
        shift = (self.slope * math.log(following / viscosity)
                 * (state.film_load + state.contact_load)
                 / (state.film_stiffness + state.contact_stiffness))
        if self.bounds[0] < self.gap + shift < self.bounds[1]:
            self.gap += shift

    def result(self, solved, model) -> Film:
        return Film(solved, model, self.closing_force, self.steps, self.impedance)


def isothermal(model, film: FilmResult, sealed_temperature: float) -> FilmResult:
    """``film`` (solved on ``model`` with ``fluid.viscosity``) with the thermal fields of the
    isothermal film: at the sealed temperature everywhere, its heat all into the rings (split
    not known), none carried by the leakage."""
    nodes = len(film.points)
    return replace(film, temperature=np.full(nodes, float(sealed_temperature)),
                   viscosity=np.full(nodes, model.fluid.viscosity),
                   temperature_max=float(sealed_temperature),
                   temperature_mean=float(sealed_temperature),
                   heat_generated=film_heat(model, film).total, heat_leakage=0.0)


class ThermalFilm:
    """The film of a ``fem.FilmModel`` at its thermal equilibrium.

    model: the film; law: μ(T) (``fem.liquid``; the fluid's own viscosity is not read);
    liquid: ρ, c_p, k_f; options: ``ThermalOptions`` (model "global" or "rings"); rings: the
    ``fem.rings.RingsModel`` of the two rings (needed by "rings" and by conductance "auto").
    ``balance`` and ``solve`` return (FilmResult with its thermal fields, the rings'
    ``fem.rings.RingTemperature`` or None).
    """

    def __init__(self, model, law: ViscosityLaw, liquid: Liquid, options: ThermalOptions,
                 rings=None):
        if options.model == "isothermal":
            raise ParameterError("model", options.model,
                                 "ThermalFilm needs model 'global' or 'rings'")
        if rings is None and (options.model == "rings" or options.conductance == "auto"):
            raise ParameterError("rings", None, f"thermal model {options.model!r} with "
                                 f"conductance {options.conductance!r} needs the rings model")
        self.model, self.law, self.liquid, self.options, self.rings = (model, law, liquid,
                                                                       options, rings)
        self.radii = np.linspace(model.face.inner_radius, model.face.outer_radius,
                                 2 * model.options.radial + 1)
        # the last speed's (convection coefficients, heat path); the rings' conduction
        self._path = self._conduction = None
        self._sensitivities = (1.0, None)  # (exponent, slope) of the last balance's iteration
        self._history: list[_Converged] = []  # the last two speeds' equilibria, oldest first
        # and of the quasi-static stiffness's imposed gaps, with their load's dW/dT̄ (N/K)
        self._imposed_exponent, self._load_slope = 1.0, None

    def convection(self, speed: float) -> tuple[float, float]:
        """(h_c rotating, h_c stationary), W/(m² K): as given, or Becker's correlation in the
        liquid at the sealed temperature, on each ring's own outer diameter, at ``speed``
        (rad/s) for the rotating ring and at its ``convection_stationary_swirl`` for the
        stationary ring (the liquid the rotor swirls past it)."""
        values = []
        for ring, value, turning in (
                ("rotating", self.options.convection_rotating, speed),
                ("stationary", self.options.convection_stationary,
                 self.options.convection_stationary_swirl * speed)):
            if value == "becker":
                sealed = self.options.sealed_temperature
                value = becker_convection(
                    turning, 2.0 * self.rings.sections[ring].outer_radius,
                    float(self.law(sealed)) / self.liquid.density, self.liquid.density,
                    self.liquid.specific_heat, self.liquid.thermal_conductivity)
            values.append(float(value))
        return values[0], values[1]

    def path(self, speed: float):
        """The heat path at ``speed`` (rad/s): ``GlobalConductance`` or ``RingsPath``, made
        again only where the convection coefficients differ from the last speed's."""
        convection = None if self.rings is None else self.convection(speed)
        if self._path is None or convection != self._path[0]:
            self._path = convection, self._new_path(convection)
        return self._path[1]

    def _new_path(self, convection):
        sealed = self.options.sealed_temperature
        if self.options.model == "global" and self.options.conductance != "auto":
            return GlobalConductance(self.options.conductance, sealed)
        # a map's next speed (Becker's coefficients change with it) through the first
        # speed's factorisation (``fem.rings.RingConduction.at``)
        if self._conduction is None:
            self._conduction = self.rings.conduction(*convection)
        elif tuple(self._conduction.convection.values()) != convection:
            self._conduction = self._conduction.at(*convection)
        if self.options.model == "rings":
            return RingsPath(self._conduction, self.radii, sealed)
        uniform = self._conduction.solve(self.radii[[0, -1]], [1.0, 1.0], sealed)
        return GlobalConductance(
            uniform.heat_into_faces / (uniform.temperature_mean - sealed), sealed,
            uniform.heat_rotating_ring / uniform.heat_into_faces)

    def viscosity_field(self, temperature: np.ndarray) -> Callable:
        """μ(x, y) = μ(T_f(r)) for face temperatures (K) at ``radii``."""
        radii = self.radii
        return lambda x, y: self.law(np.interp(np.hypot(x, y), radii, temperature))

    def balance(self, speed: float, closing_force: float, warm: FilmResult | None = None,
                impedance: ImpedanceOptions | None = None):
        """(film, rings) at the gap balanced at the thermal equilibrium, ``speed`` in rad/s,
        ``closing_force`` in N; ``warm``: a thermal film of this model (e.g. the last speed's),
        whose gap, temperature and face separation start the iteration. The gap converges with
        the temperature (``_BalancedGap``); the film's quasi_static_stiffness is −dW/dh0 with
        the temperature (and the thermal coning) following the gap (``_quasi_static``).
        ``impedance``: the film's impedance options (``fem.FilmModel.solve``), with the
        temperature frozen at its equilibrium (thermal time constants are seconds)."""
        start = self._predicted(speed, warm)
        if start is None:
            coarse = self._coarse(speed, lambda coarse: coarse.balance(speed, closing_force))
            if coarse is not None:  # its state and its balance's sensitivities start this one
                start = self._start_from(coarse)
                self._sensitivities = coarse._sensitivities
                self._imposed_exponent = coarse._imposed_exponent
                self._load_slope = coarse._load_slope
        if start is None:
            gap = _BalancedGap(speed, closing_force, self.model.start_gap(
                speed, closing_force, self.viscosity_field(
                    np.full(len(self.radii), self.options.sealed_temperature))))
        else:  # a map's next speed: the last balance's sensitivities start this one
            gap = _BalancedGap(speed, closing_force, start.gap, *self._sensitivities)
        gap.impedance = impedance
        # the films and the rings' solves are many small BLAS calls (fem.serial)
        with one_blas_thread():
            film, rings, state = self._equilibrium(speed, gap, start, warm)
            self._sensitivities = gap.exponent, gap.slope
            if state is None:
                return replace(film, quasi_static_stiffness=film.stiffness), rings
            stiffness, sides = self._quasi_static(speed, state, start)
        self._remember(speed, state, sides)
        return replace(film, quasi_static_stiffness=stiffness), rings

    def solve(self, speed: float, gap: float | None = None, warm: FilmResult | None = None,
              impedance: ImpedanceOptions | None = None):
        """(film, rings) at the imposed ``gap`` (m; default face.film_thickness) at the thermal
        equilibrium; ``warm`` and ``impedance`` as in ``balance``."""
        imposed = _ImposedGap(speed, self.model.face.film_thickness if gap is None else gap)
        imposed.impedance = impedance
        start = self._predicted(speed, warm)
        if start is None:
            coarse = self._coarse(speed, lambda coarse: coarse.solve(speed, imposed.gap))
            start = None if coarse is None else self._start_from(coarse)
        with one_blas_thread():
            film, rings, state = self._equilibrium(speed, imposed, start, warm)
        if state is not None:
            self._remember(speed, state, None)
        return film, rings

    def _predicted(self, speed: float, warm: FilmResult | None) -> _Converged | None:
        """Where the iteration at ``speed`` (rad/s) starts: None from cold; with ``warm`` the
        last speed's equilibrium, extrapolated linearly in speed through the one before (the
        gap, the temperature and the face separation at ``radii``, the quasi-static
        equilibria's changes from it) when ``warm`` is the last speed solved and this speed's
        step from it goes the same way as the step before and is at most twice as long; else
        ``warm``'s own fields.

        A map steps the speed evenly, and the fields are smooth in it: the extrapolation lands
        within ~1e-2 K where the last speed is ~0.4 K away (20 r/min steps on the default
        seal), which saves the iteration films and the quasi-static equilibria most of theirs
        (measured in docs/performance.md). It only moves the start: the equilibrium is the one
        the iteration's tolerances define either way."""
        if warm is None:
            self._history = []
            return None
        history = self._history
        if not history or history[-1].speed != warm.speed or history[-1].gap != warm.gap:
            self._history = []
            temperature, separation = self._start(warm)
            return _Converged(warm.speed, warm.gap, temperature, separation, None)
        last = history[-1]
        if len(history) < 2:
            return last
        before = history[-2]
        step, last_step = speed - last.speed, last.speed - before.speed
        if last_step == 0.0 or not 0.0 < step / last_step <= 2.0:
            return last
        share = step / last_step

        def ahead(now, then):
            return now + share * (now - then)
        sides = None
        if last.sides is not None and before.sides is not None:
            sides = tuple(tuple(ahead(now, then) for now, then in zip(one, two))
                          for one, two in zip(last.sides, before.sides))
        return _Converged(speed, ahead(last.gap, before.gap),
                          np.maximum(ahead(last.temperature, before.temperature),
                                     self.options.sealed_temperature),
                          ahead(last.separation, before.separation), sides)

    def _coarse(self, speed: float, equilibrium) -> ThermalFilm | None:
        """This thermal film on the ``fem.FilmModel.coarser`` model, solved at ``speed``
        (rad/s) by ``equilibrium(coarse)``, to start a cold iteration from (``_start_from``);
        None at rest, where there is no coarser model, or where the coarse film fails (the fine
        film gives the verdict). The coarse film starts the same way from its own coarser
        model, down to the least mesh ``coarser`` keeps.

        The coarse fixed point lands within a fraction of a per cent of the fine one (the gap
        within 0.2 %, T_max within 0.03 K on the default seal at 1.5e5 nodes, 1600 r/min), so
        the fine films only correct the mesh: there 6–9 fine films instead of 10–16, about half
        the time (docs/performance.md). It only moves the start, as ``_predicted`` does."""
        model = None if speed == 0.0 else self.model.coarser()
        if model is None:
            return None
        coarse = ThermalFilm(model, self.law, self.liquid, self.options, self.rings)
        coarse._conduction = self._conduction  # the rings' factorisation, shared both ways
        try:
            # the fine film warns of its own temperatures, not of the coarse film's
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                equilibrium(coarse)
        except (NoEquilibrium, RuntimeError, ValueError, ArithmeticError):
            return None
        finally:
            self._conduction = coarse._conduction
        return coarse

    def _start_from(self, coarse: ThermalFilm) -> _Converged:
        """The last equilibrium of the thermal film ``coarse`` (``_coarse``) at ``radii``: its
        gap, temperature, face separation and quasi-static equilibria."""
        last = coarse._history[-1]

        def here(values):
            return np.interp(self.radii, coarse.radii, values)
        sides = (None if last.sides is None
                 else tuple(tuple(here(change) for change in side) for side in last.sides))
        return _Converged(last.speed, last.gap, here(last.temperature), here(last.separation),
                          sides)

    def _remember(self, speed: float, state: _Equilibrium, sides) -> None:
        self._history = [*self._history[-1:], _Converged(
            speed, state.film.gap, state.temperature, state.separation, sides)]

    def deformed(self, separation: np.ndarray):
        """The film model with the rings' face separation δ(r) − δ(r_i) (m, at ``radii``,
        piecewise linear between them) added to the gap (``FilmModel.with_gap_change``), on
        top of the model's own gap change if it has one."""
        if not np.any(separation):
            return self.model
        radii, own = self.radii, self.model.gap_change

        def change(x, y):
            thermal = np.interp(np.hypot(x, y), radii, separation)
            return thermal if own is None else own(x, y) + thermal
        return self.model.with_gap_change(change)

    def _radial(self, film: FilmResult, values: np.ndarray) -> np.ndarray:
        """An axisymmetric nodal field of ``film`` at ``radii``, linear between the nodes' radii."""
        radius = np.hypot(film.points[:, 0], film.points[:, 1])
        order = np.argsort(radius, kind="stable")
        return np.interp(self.radii, radius[order], np.asarray(values)[order])

    def _start(self, warm: FilmResult):
        """(temperature, separation) at ``radii`` of the film ``warm`` (its face separation is
        its film thickness less the face's own at its gap), or the sealed temperature and none
        if it has no temperature (an isothermal film)."""
        sealed = self.options.sealed_temperature
        temperature, separation = np.full(len(self.radii), sealed), np.zeros(len(self.radii))
        if np.all(np.isfinite(warm.temperature)):
            temperature = self._radial(warm, warm.temperature)
            if self.options.deformation:
                face = replace(self.model.face, film_thickness=warm.gap)
                own = film_thickness(face, warm.points[:, 0], warm.points[:, 1])
                separation = self._radial(warm, warm.film_thickness - own)
                separation = separation - separation[0]
        return temperature, separation

    def _equilibrium(self, speed, gap, start, warm):
        """(film, rings, the converged ``_Equilibrium`` or None at rest) with ``gap`` (an
        ``_ImposedGap`` or a ``_BalancedGap``), started from ``start`` (``_predicted``) and the
        film ``warm``."""
        sealed = self.options.sealed_temperature
        if speed == 0.0:  # no sliding, no heat: the faces sit at the sealed temperature
            temperature = np.full(len(self.radii), sealed)
            viscosity = self.viscosity_field(temperature)
            gap.exact = True
            solved = gap.film(self.model, viscosity, warm)
            heat = film_heat(self.model, solved, viscosity)
            none = np.zeros(len(self.radii))
            film = film_result(gap.result(solved, self.model))
            return self._thermal(film, temperature, none, none, heat, 1, None, 0.0), None, None
        path = self.path(speed)
        if start is None:
            start = _Converged(speed, gap.gap, np.full(len(self.radii), sealed),
                               np.zeros(len(self.radii)), None)
        state = self._fixed_point(path, gap, start.temperature, start.separation, warm)
        note = self.law.out_of_range(state.following)
        if note is not None:
            warnings.warn(note, stacklevel=3)
        rings = None
        if isinstance(path, RingsPath):
            rings_temperature = path.rings(state.loads)
            rings = RingsState(rings_temperature, self.rings.deformation(rings_temperature)
                               if self.options.deformation else None)
        coning = path.coning_change(state.loads) if self.options.deformation else 0.0
        film = film_result(gap.result(state.film, state.model))
        return (self._thermal(film, state.following, state.loads, state.sink, state.heat,
                              state.iterations, rings, coning), rings, state)

    def _quasi_static(self, speed: float, state: _Equilibrium, start: _Converged | None):
        """(−dW/dh0 in N/m with the temperature and the face separation following the gap, the
        two equilibria's (temperature, separation) changes from ``state``'s): the central
        difference of the imposed-gap equilibria at h0 (1 ± QUASI_STATIC_STEP), each from the
        converged film, with the heat's viscosity exponent and the load's secant dW/dT̄ of the
        one before, each converged to QUASI_STATIC_LOAD (``_ImposedGap.load_settled``). Each
        starts from ``state``'s temperature and separation plus the change ``start`` predicts
        for it (``_predicted``), else the first from ``state``'s own and the second from the
        first's change reversed (one film fewer). A one-sided difference from the converged
        film's exact k_e plus the thermal part was measured 2–6 % off (its O(step) error is in
        a strongly curved thermal part), the central one within 1e-4 of its step → 0 limit."""
        path, loads, sides = self.path(speed), [], []
        predicted = None if start is None else start.sides
        change = (np.zeros_like(state.temperature), np.zeros_like(state.separation))
        tolerance = (QUASI_STATIC_LOAD * abs(state.film.stiffness) * 2.0 * QUASI_STATIC_STEP
                     * state.film.gap)
        for index, sign in enumerate((1.0, -1.0)):
            if predicted is not None:
                change = predicted[index]
            imposed = _ImposedGap(speed, state.film.gap * (1.0 + sign * QUASI_STATIC_STEP),
                                  self._imposed_exponent, tolerance, self._load_slope)
            side = self._fixed_point(path, imposed, state.temperature + change[0],
                                     state.separation + change[1], state.film)
            loads.append(imposed.loads[-1])
            self._imposed_exponent, self._load_slope = imposed.exponent, imposed.slope
            sides.append((side.temperature - state.temperature,
                          side.separation - state.separation))
            change = (-sides[-1][0], -sides[-1][1])
        stiffness = (loads[1] - loads[0]) / (2.0 * QUASI_STATIC_STEP * state.film.gap)
        return stiffness, tuple(sides)

    def _fixed_point(self, path, gap, temperature, separation, film) -> _Equilibrium:
        """Iterate T → film(μ(T), δ, h0) → heat → path → T (and the face separation δ, and h0
        by ``gap``) until converged. Each temperature step is ``_step``; δ, linear in the heat,
        is scaled as the rise is. The temperature and δ are held once they are converged while
        the gap still moves (a balance to 1e-8 of F_close sees changes of μ far below the
        temperature tolerance)."""
        sealed = self.options.sealed_temperature
        history, heat, deformed = [], None, None
        for iteration in range(1, MAX_THERMAL_ITERATIONS + 1):
            if deformed is None or not np.array_equal(separation, deformed[0]):
                # held while the gap finishes: the same deformed model (its contact and bounds)
                deformed = separation, self.deformed(separation)
            model = deformed[1]
            viscosity = self.viscosity_field(temperature)
            try:
                film = gap.film(model, viscosity, film)
            except NoEquilibrium as error:
                if temperature.max() > sealed + 0.5 * LARGEST_RISE:
                    raise self._runaway(temperature, heat, f"the film fails: {error}") from None
                raise
            except ParameterError as error:
                if error.parameter != "gap_change":
                    raise
                # an imposed gap has no force balance to open it: the hot rings close the faces
                raise NoEquilibrium(f"the rings' thermal deformation closes the gap: {error}; "
                                    "the faces touch at this imposed h0", remedy="thermal") from None
            heat = film_heat(model, film, viscosity)
            sink = leakage_sink(self.radii, temperature, sealed,
                                self.liquid.heat_capacity * film.leakage()[0])
            loads = heat.radial_loads(self.radii) - sink
            following = path.face_temperature(loads)
            following_separation = (path.separation(loads) if self.options.deformation
                                    else separation)
            settled = (np.max(np.abs(following - temperature)) <= gap.tolerances[0]
                       and np.max(np.abs(following_separation - separation))
                       <= gap.tolerances[1])
            if gap.balanced(model, held=settled) and settled:
                return _Equilibrium(film, model, temperature, separation, following, loads,
                                    sink, heat, iteration)
            if settled:
                continue
            # the heat, mostly shear ∝ 1/h, at the gap the next film has: the step then sees
            # the rise of the balanced film (a gap that lags the temperature slows the secant)
            opening = film.gap / gap.gap
            solved_at = temperature, separation
            following = sealed + (following - sealed) * opening
            history.append((float(self.law(np.mean(temperature))),
                            float(np.mean(following)) - sealed))
            temperature, gap.exponent = self._step(following, history, gap.exponent)
            gap.anticipate(history[-1][0], float(self.law(np.mean(temperature))))
            rise = history[-1][1]
            scale = (float(np.mean(temperature)) - sealed) / rise if rise > 0.0 else 0.0
            if gap.load_settled(float(np.mean(solved_at[0])), float(np.mean(temperature))):
                return _Equilibrium(film, model, *solved_at, following, loads, sink, heat,
                                    iteration)
            separation = following_separation * opening * scale
        rises = [rise for _, rise in history]
        # heating beyond what a film survives, or on without slowing down, is a runaway;
        # anything else (a cycle, a slow creep within bounds) is the iteration failing
        accelerating = len(rises) >= 3 and rises[-1] - rises[-2] >= rises[-2] - rises[-3] > 0.0
        if accelerating or max(rises[-3:], default=0.0) > 0.5 * LARGEST_RISE:
            raise self._runaway(temperature, heat, f"no thermal equilibrium in "
                                f"{MAX_THERMAL_ITERATIONS} iterations, the face heating faster "
                                "and faster")
        raise self._not_converged(temperature, rises)

    def _step(self, following, history, exponent: float = 1.0) -> tuple[np.ndarray, float]:
        """The next temperatures: the rise the path gives, ``following`` − T_s, rescaled to the
        root of the scalar model rise(T) = R_k (μ(T)/μ_k)^n, R_k the mean rise the path gives
        at the mean viscosity μ_k of this iterate, n fitted through the last two iterates
        (a secant on ln rise against ln μ; at the first, ``exponent``: 1, the shear heat at a
        fixed gap, or the last speed's n). Returns (the temperatures, n).
        Plain Picard (T = following) overshoots by the slope of that model, −2 and more at
        3000 r/min, and cycles; the model's root absorbs the steep viscosity law."""
        sealed = self.options.sealed_temperature
        viscosity, rise = history[-1]
        if rise <= 0.0:
            return np.full_like(following, sealed), exponent
        # two iterates a few tolerances apart differ in rise by the gap's steps as much as by μ
        if (len(history) > 1 and history[-2][1] > 0.0
                and abs(math.log(viscosity / history[-2][0])) > self._resolved(following)):
            exponent = math.log(rise / history[-2][1]) / math.log(viscosity / history[-2][0])
            exponent = min(max(exponent, 0.0), 2.0)

        def excess(t):
            return t - sealed - rise * (float(self.law(t)) / viscosity) ** exponent

        hottest = sealed + LARGEST_RISE
        if excess(hottest) < 0.0:
            raise self._runaway(following, None, "the heat, extrapolated, outgrows the rings' "
                                f"removal up to T_s + {LARGEST_RISE:g} K")
        # scipy.optimize costs 0.2 s to import, in every process that only validates a config
        from scipy.optimize import brentq

        target = brentq(excess, sealed, hottest, xtol=1e-3 * TEMPERATURE_TOLERANCE)
        return sealed + (following - sealed) * (target - sealed) / rise, exponent

    def _resolved(self, temperature: np.ndarray) -> float:
        """|Δ ln μ| of a mean temperature change of 10 TEMPERATURE_TOLERANCE at ``temperature``
        (K): below it the secant of ``_step`` fits noise."""
        mean = float(np.mean(temperature))
        step = 10.0 * TEMPERATURE_TOLERANCE
        return abs(math.log(float(self.law(mean + step)) / float(self.law(mean))))

    def _not_converged(self, temperature, rises) -> NoEquilibrium:
        """The iteration neither settled nor ran away (its rise bounded and not growing): a
        numerical failure, told apart from a thermal runaway (remedy None: no seal key to
        change)."""
        spread = (max(rises[-3:]) - min(rises[-3:])) if rises else math.nan
        return NoEquilibrium(
            f"the thermal iteration did not converge in {MAX_THERMAL_ITERATIONS} iterations: "
            f"the face stays below {float(np.max(temperature)):.6g} K, its mean rise over the "
            f"last iterations within {spread:.3g} K, so this is the iteration failing, not a "
            "thermal runaway; please report it with the config")

    def _runaway(self, temperature, heat, reason) -> NoEquilibrium:
        last = "" if heat is None else f" (last film: {heat.total:.4g} W of heat)"
        return NoEquilibrium(
            f"thermal runaway: {reason}, face up to {float(np.max(temperature)):.6g} K{last}: "
            "the film makes heat faster than the rings remove it; raise the conductance or the "
            "convection, or cool the sealed liquid", remedy="thermal")

    def _thermal(self, film, temperature, loads, sink, heat, iterations, rings,
                 coning) -> FilmResult:
        """``film`` with its thermal fields."""
        nodal = np.interp(np.hypot(film.points[:, 0], film.points[:, 1]), self.radii,
                          temperature)
        if rings is not None:
            rotating = rings.temperature.heat_rotating_ring
            stationary = rings.temperature.heat_stationary_ring
        elif np.any(loads):
            rotating, stationary = self.path(film.speed).ring_heat(loads)
        else:
            rotating = stationary = 0.0
        h_rotating, h_stationary = ((math.nan, math.nan) if self.rings is None
                                    else self.convection(film.speed))
        return replace(
            film, temperature=nodal, viscosity=np.asarray(self.law(nodal), dtype=float),
            convection_rotating=h_rotating, convection_stationary=h_stationary,
            temperature_max=float(np.max(temperature)),
            temperature_mean=strip_mean(self.radii, temperature),
            heat_generated=heat.total, heat_rotating_ring=rotating,
            heat_stationary_ring=stationary, heat_leakage=float(np.sum(sink)),
            coning_change=coning, thermal_iterations=iterations)
