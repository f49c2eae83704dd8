"""The operating point of the seal: the gap h0 at which the faces balance.

In a face seal the gap is not imposed: the spring and the sealed pressure on the balanced area push
the faces together with F_close, the film (W) and the asperities in contact (F_c) push them apart,
and h0 is whatever makes F_open(h0) = W(h0) + F_c(h0) equal to F_close (Lebeck, Principles and
Design of Mechanical Face Seals, 1991; Lebeck 1999; Minet, Brunetière & Tournerie 2011).
Film and contact act in parallel: the axial stiffness there is k_e + k_asp.

``balance_gap`` solves it for any film h0 ↦ (W, k_e) and contact h0 ↦ (F_c, k_asp) by Newton
safeguarded by a bracket; ``fem.solve.FilmModel.balance`` wires it to the film of one mesh. The
rest are the numbers a seal designer reads at the operating point.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

from .parameters import (BoundaryPressures, FaceGeometry, ParameterError, finite_number,
                         positive_number)

#: m, the smallest local gap the search allows: 10 nm, far below the roughness of lapped faces,
#: keeps the Reynolds film defined everywhere (at h = 0 it has no meaning); with lapped-face GW
#: values the asperity pressure there is hundreds of MPa, far above any closing pressure.
SMALLEST_GAP = 1e-8

#: m, the largest h0 the search allows: liquid face seals run at 0.5–5 µm; a seal that needs
#: 50 µm to carry its closing force has blown open (its leakage, ∝ h³, is 10³–10⁶ times larger).
LARGEST_GAP = 50e-6

#: |F_open − F_close| <= RELATIVE_TOLERANCE · F_close ends the iteration.
RELATIVE_TOLERANCE = 1e-8

#: Until the root is bracketed the gap above the lower bound grows or shrinks by at most this
#: factor per step, and a Newton step is taken only within that reach.
EXPANSION = 4.0

#: Fraction of the search interval below which the downward search goes to the lower bound itself
#: (and the smallest upward step from there).
SMALLEST_STEP = 1e-3

MAX_ITERATIONS = 50


class NoEquilibrium(ValueError):
    """No gap in the allowed range balances the faces, or the film solver failed on the way.

    ``remedy``: "raise" (the faces blow open: raise the balance ratio or the spring pressure),
    "lower" (the faces close: lower them) or None (the solver failed or did not converge), for a
    caller that adds its own names for those inputs.
    """

    def __init__(self, message: str, remedy: str | None = None):
        super().__init__(message)
        self.remedy = remedy


@dataclass(frozen=True)
class ClosingForce:
    """What closes the faces. balance_ratio: B, the share of the face area the sealed pressure
    pushes on from behind, 1 (> 0; < 1 for a balanced seal). spring_pressure: p_sp = spring
    force / face area, Pa (>= 0)."""

    balance_ratio: float
    spring_pressure: float

    def __post_init__(self):
        positive_number("balance_ratio", self.balance_ratio)
        if finite_number("spring_pressure", self.spring_pressure) < 0.0:
            raise ParameterError("spring_pressure", self.spring_pressure,
                                 f"spring_pressure must be >= 0, got {self.spring_pressure!r}")


def face_area(face: FaceGeometry) -> float:
    """A = π (r_o² − r_i²), m²."""
    return math.pi * (face.outer_radius ** 2 - face.inner_radius ** 2)


def mean_radius(face: FaceGeometry) -> float:
    """r_m = (r_i + r_o)/2, m."""
    return 0.5 * (face.inner_radius + face.outer_radius)


def closing_force(closing: ClosingForce, face: FaceGeometry,
                  pressures: BoundaryPressures) -> float:
    """F_close, N, from absolute pressures (Pa), the balance ratio acting from the sealed side.

    Pressurised at r_o (p_o >= p_i): F_close = A [p_i + B (p_o − p_i) + p_sp].
    Pressurised at r_i (p_i > p_o): F_close = A [p_o + B (p_i − p_o) + p_sp]: the hydraulic load
    then acts from r_i, B being (r_b² − r_i²)/(r_o² − r_i²) for the balance radius r_b instead of
    (r_o² − r_b²)/(r_o² − r_i²) (Lebeck 1991). Both are A [p_low + B (p_high − p_low) + p_sp]
    and meet at p_i = p_o.
    """
    low, high = sorted((pressures.inner, pressures.outer))
    force = face_area(face) * (low + closing.balance_ratio * (high - low)
                               + closing.spring_pressure)
    if force <= 0.0:
        raise ValueError(
            f"the closing force is {force:.6g} N <= 0 (pressures {pressures.inner!r} and "
            f"{pressures.outer!r} Pa must be absolute)")
    return force


def gap_bounds(face: FaceGeometry, smallest_gap: float = SMALLEST_GAP,
               largest_gap: float = LARGEST_GAP) -> tuple[float, float]:
    """(lower, upper) for h0, m: at ``lower`` the smallest local gap of ``face`` is
    ``smallest_gap`` (the coning and waviness of the face decide where); ``upper`` is
    ``largest_gap``."""
    smallest = positive_number("smallest_gap", smallest_gap)
    largest = positive_number("largest_gap", largest_gap)
    lower = face.film_thickness - face.minimum_gap()[0] + smallest
    if lower >= largest:
        raise ValueError(
            f"largest_gap {largest_gap!r} m is below the h0 = {lower:.6g} m at which the face's "
            f"smallest gap is smallest_gap {smallest_gap!r} m")
    return lower, largest


@dataclass(frozen=True)
class OperatingPoint:
    """The balanced faces at one speed.

    gap: h0, m. closing_force: F_close, N. film_load: W, N; contact_load: F_c, N.
    film_stiffness: k_e = −dW/dh0, N/m; contact_stiffness: k_asp = −dF_c/dh0, N/m.
    residual: F_open − F_close at ``gap``, N. iterations: steps of h0 taken from the start (film
    solves = iterations + 1). steps: how each was chosen, "newton", "expansion" (growing or
    shrinking the gap before a bracket is known) or "bisection" (Newton left the bracket or
    stalled).
    """

    gap: float
    closing_force: float
    film_load: float
    contact_load: float
    film_stiffness: float
    contact_stiffness: float
    residual: float
    iterations: int
    steps: tuple[str, ...]

    @property
    def opening_force(self) -> float:
        """F_open = W + F_c, N."""
        return self.film_load + self.contact_load

    @property
    def film_share(self) -> float:
        """W / F_open, 1."""
        return self.film_load / self.opening_force

    @property
    def contact_share(self) -> float:
        """F_c / F_open, 1."""
        return self.contact_load / self.opening_force

    @property
    def total_stiffness(self) -> float:
        """k_e + k_asp, N/m: film and asperities in parallel."""
        return self.film_stiffness + self.contact_stiffness


Response = Callable[[float], tuple[float, float]]


@dataclass(frozen=True)
class BalanceState:
    """F_open and its parts at one trial gap (m, N, N/m); residual = F_open − F_close."""

    gap: float
    film_load: float
    film_stiffness: float
    contact_load: float
    contact_stiffness: float
    residual: float

    def newton(self) -> float:
        """The Newton gap for ln F_open = ln F_close, NaN without slope.

        d ln F_open/dh0 = −(k_e + k_asp)/F_open, so the step is ln(F_open/F_close) F_open/k.
        The film falls off like a power of h0 and the asperities faster: on such convex curves
        this overshoots less from above and undershoots less from below than Newton on
        F_open − F_close (measured: 4 to 5 film solves instead of 4 to 6 on the default face,
        5 instead of 8 on contact-dominated parallel faces); near the root they agree.
        """
        stiffness = self.film_stiffness + self.contact_stiffness
        if stiffness == 0.0:
            return math.nan
        opening = self.film_load + self.contact_load
        if opening <= 0.0:  # no logarithm: plain Newton
            return self.gap + self.residual / stiffness
        closing = opening - self.residual
        return self.gap + math.log(opening / closing) * opening / stiffness


def balance_gap(film: Response, closing_force: float, start: float, lower: float, upper: float,
                contact: Response | None = None, tolerance: float = RELATIVE_TOLERANCE,
                max_iterations: int = MAX_ITERATIONS) -> OperatingPoint:
    """Solve W(h0) + F_c(h0) = F_close for h0 in [lower, upper] (m), from ``start``.

    film: h0 ↦ (W in N, k_e in N/m); contact: h0 ↦ (F_c in N, k_asp in N/m), or None for none.
    closing_force: F_close, N. Ends when |F_open − F_close| <= tolerance · F_close; the gap
    returned is the last one evaluated, so a film callable that keeps its last solve has the
    film of the operating point in hand.

    Newton with the total stiffness k_e + k_asp (on ln F_open, see ``BalanceState.newton``),
    safeguarded: until a sign change of R = F_open − F_close is found the gap moves the way R
    says (R > 0: the faces are pushed apart, open the gap), by Newton within a reach of
    EXPANSION times the distance to ``lower``, else by that geometric step; the limit itself is
    tried last, and a limit with the same sign is a NoEquilibrium. Once bracketed, a Newton step
    is taken when it stays strictly inside the bracket and the previous Newton step at least
    halved |R|, else the bracket is bisected. The sign rule finds a root where F_open falls
    through F_close as h0 grows: a statically stable operating point.
    """
    closing_force = positive_number("closing_force", closing_force)
    lower = positive_number("lower", lower)
    upper = positive_number("upper", upper)
    if lower >= upper:
        raise ValueError(f"lower must be smaller than upper, got lower={lower!r}, upper={upper!r}")
    if not lower <= finite_number("start", start) <= upper:
        raise ValueError(f"start must lie in [lower, upper] = [{lower!r}, {upper!r}] m, "
                         f"got {start!r}")
    tolerance = positive_number("tolerance", tolerance)

    def evaluate(gap: float) -> BalanceState:
        return balance_state(film, contact, closing_force, gap)

    state = evaluate(float(start))
    pushed = pulled = previous = None  # latest states with R > 0 / R < 0; the state before
    steps: list[str] = []
    while abs(state.residual) > tolerance * closing_force:
        if len(steps) == max_iterations:
            raise NoEquilibrium(
                f"no balance in {max_iterations} iterations: F_open - F_close = "
                f"{state.residual:.3g} N at h0 = {state.gap:.9g} m (tolerance "
                f"{tolerance * closing_force:.3g} N)")
        if state.residual > 0.0:
            pushed = state
        else:
            pulled = state
        if pushed is None or pulled is None:
            gap, kind = _search_step(state, lower, upper, closing_force)
        else:
            newton_halved = (not steps or steps[-1] != "newton"
                             or abs(state.residual) <= 0.5 * abs(previous.residual))
            gap, kind = _bracketed_step(state, pushed, pulled, newton_halved)
        previous, state = state, evaluate(gap)
        steps.append(kind)
    return OperatingPoint(
        gap=state.gap, closing_force=closing_force, film_load=state.film_load,
        contact_load=state.contact_load, film_stiffness=state.film_stiffness,
        contact_stiffness=state.contact_stiffness, residual=state.residual,
        iterations=len(steps), steps=tuple(steps))


def balance_state(film: Response, contact: Response | None, closing_force: float,
                  gap: float) -> BalanceState:
    """The balance's state at ``gap`` (m): the film's and the contact's load (N) and stiffness
    (N/m) there and F_open − F_close, whose ``newton`` is the balance's next step; a film that
    fails or gives a non-finite force is a NoEquilibrium naming the gap."""
    try:
        film_load, film_stiffness = film(gap)
    except (ValueError, RuntimeError, ArithmeticError) as error:
        reason = " ".join(str(error).split())
        raise NoEquilibrium(f"the film solver failed at h0 = {gap:.9g} m: {reason}") from error
    contact_load, contact_stiffness = contact(gap) if contact is not None else (0.0, 0.0)
    values = (film_load, film_stiffness, contact_load, contact_stiffness)
    if not all(math.isfinite(value) for value in values):
        raise NoEquilibrium(
            f"the opening force is not finite at h0 = {gap:.9g} m: W = {film_load!r} N, "
            f"k_e = {film_stiffness!r} N/m, F_c = {contact_load!r} N, "
            f"k_asp = {contact_stiffness!r} N/m")
    residual = film_load + contact_load - closing_force
    return BalanceState(gap, float(film_load), float(film_stiffness), float(contact_load),
                  float(contact_stiffness), float(residual))


def _search_step(state: BalanceState, lower: float, upper: float,
                 closing_force: float) -> tuple[float, str]:
    """The next gap before a sign change is known (see ``balance_gap``); NoEquilibrium at a
    limit that still has the sign of the start."""
    newton = state.newton()
    above = state.gap - lower
    smallest = SMALLEST_STEP * (upper - lower)
    if state.residual > 0.0:
        if state.gap >= upper:
            raise NoEquilibrium(
                f"the faces blow open: the film carries W = {state.film_load:.6g} N and the "
                f"asperity contact F_c = {state.contact_load:.6g} N, more than F_close = "
                f"{closing_force:.6g} N, at every gap tried up to the largest allowed, "
                f"h0 = {upper:.6g} m; raise the balance ratio or the spring pressure",
                remedy="raise")
        reach = min(upper, lower + max(EXPANSION * above, smallest))
        if state.gap < newton <= reach:
            return newton, "newton"
        return reach, "expansion"
    if state.gap <= lower:
        raise NoEquilibrium(
            f"the faces close: at the smallest allowed gap, h0 = {lower:.6g} m, the film "
            f"W = {state.film_load:.6g} N and the asperity contact F_c = "
            f"{state.contact_load:.6g} N carry F_open = {state.film_load + state.contact_load:.6g}"
            f" N < F_close = {closing_force:.6g} N; lower the balance ratio or the spring "
            f"pressure", remedy="lower")
    reach = lower + above / EXPANSION
    if reach - lower < smallest:
        reach = lower
    if reach <= newton < state.gap:
        return newton, "newton"
    return reach, "expansion"


def _bracketed_step(state: BalanceState, pushed: BalanceState, pulled: BalanceState,
                    newton_halved: bool) -> tuple[float, str]:
    low, high = sorted((pushed.gap, pulled.gap))
    newton = state.newton()
    if newton_halved and low < newton < high:
        return newton, "newton"
    return 0.5 * (low + high), "bisection"


def face_friction_coefficient(torque: float, face_load: float, face: FaceGeometry) -> float:
    """f = T / (W r_m), 1: the friction torque (N m) as a force at the mean radius, per unit net
    face load W (N; F_close at the operating point, F_open = W + F_c at an imposed gap)."""
    return finite_number("torque", torque) / (positive_number("face_load", face_load)
                                              * mean_radius(face))


def duty_parameter(viscosity: float, speed: float, face_load: float,
                   face: FaceGeometry) -> float:
    """Lebeck's duty parameter G = μ V b / W, 1 (Lebeck 1991), the abscissa of a seal's Stribeck
    curve: μ the viscosity (Pa s), V = |ω| r_m the mean sliding speed (m/s, ω = ``speed`` in
    rad/s), b = r_o − r_i the face width (m), W the net face load (N; F_close at the operating
    point). As A = 2π r_m b, G = μ|ω| / (2π p_f) with p_f = W/A the mean face pressure; the
    μω/p_f some authors use is 2π G."""
    width = face.outer_radius - face.inner_radius
    sliding = abs(finite_number("speed", speed)) * mean_radius(face)
    return (positive_number("viscosity", viscosity) * sliding * width
            / positive_number("face_load", face_load))
