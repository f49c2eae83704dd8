"""The speed where the seal loses stability, by root bracketing between the speeds of a map.

A map gives the modes at its speeds only: a threshold between two speeds is seen as "stable
here, unstable there". `stability_onset` finds where the least stable root crosses the
imaginary axis: the growth rate g(w) = max Re lambda over the rows that are neither rigid bodies nor neutral
within round-off (`growth_rate`) is negative at the last stable map speed and positive at the next one, and
`scipy.optimize.brentq` finds its zero between them, re-solving the modes at each intermediate
speed. There the film is not known: its element is interpolated linearly in speed between the
two map speeds' elements (`dynamics.film.interpolate`) and the model rebuilt at that speed (the
gyroscopic term follows the speed exactly). The onset is then exact for coefficients linear in
speed (the full film's cross-coupling k = w D / 2, checked against Omega_cr = 2 omega_n (1 +
D_s/D)) and otherwise as good as the linear interpolation of the film between map speeds: a
denser map near the onset refines it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from dynamics.film import interpolate
from dynamics.modes import UNSTABLE_TOLERANCE, Modes, natural_modes
from dynamics.quantities import Quantities, quantity
from dynamics.validation import ParameterError, finite


@dataclass(frozen=True, eq=False)
class StabilityOnset(Quantities):
    """Where the least stable mode of a map first crosses into growth (nan: stable over the map,
    or unstable from its first speed on: `unstable_from_start`)."""

    speed: float = quantity("rad/s", "onset speed: the least stable root's real part is zero "
                            "(nan: none on the map)")
    damped_frequency: float = quantity("Hz", "damped frequency of the mode that loses "
                                       "stability, at the onset")
    whirl: str = quantity("-", "whirl of that mode: forward, backward or none ('' if no onset)")
    dominant_dof: str = quantity("-", "dominant coordinate of that mode ('' if no onset)")
    unstable_from_start: bool = quantity("1", "the map's first speed is already unstable")
    stable_again_speed: float = quantity(
        "rad/s", "where the first unstable window ends: the least stable root's real part is "
        "zero again (nan: unstable to the map's end, or no onset)", default=math.nan)
    windows: int = quantity("1", "unstable windows over the map (sign changes of the growth "
                            "rate from stable to unstable, each bracketed)", default=0)


def growth_rate(modes: Modes) -> tuple[float, int]:
    """(max Re lambda (1/s), its row) over the rows that are neither rigid bodies nor neutral
    (|Re lambda| within `dynamics.modes.UNSTABLE_TOLERANCE` |lambda|: an undamped mode's
    round-off, of either sign, is no growth); (-inf, -1) if none."""
    lead = modes.eigenvalues[:, 0]
    rows = [k for k, kind in enumerate(modes.kind) if kind != "rigid body"
            and abs(lead[k].real) > UNSTABLE_TOLERANCE * abs(lead[k])]
    if not rows:
        return -math.inf, -1
    k = max(rows, key=lambda k: lead[k].real)
    return float(lead[k].real), k


def stability_onset(speeds_rad_s, elements, model_at, modes_per_speed=None,
                    tolerance: float = 1e-12) -> StabilityOnset:
    """The onset speed (module docstring) of the map at `speeds_rad_s` (rad/s, ascending), whose
    film elements are `elements` (one `FilmElement` per speed) and whose model at a speed is
    `model_at(element, speed)` (a `LinearModel`); `modes_per_speed` are the map's modes if in
    hand. `tolerance` is brentq's relative tolerance on the speed."""
    speeds = np.array([finite("speeds_rad_s", s) for s in np.ravel(speeds_rad_s)])
    elements = list(elements)
    if speeds.size == 0 or len(elements) != speeds.size:
        raise ParameterError(f"elements must hold one film element per speed: {len(elements)} "
                             f"for {speeds.size} speeds", "elements", elements)
    if np.any(np.diff(speeds) <= 0):
        raise ParameterError("speeds_rad_s must be ascending", "speeds_rad_s", speeds_rad_s)
    if modes_per_speed is None:
        modes_per_speed = [natural_modes(model_at(e, w)) for e, w in zip(elements, speeds)]
    growth = [growth_rate(modes)[0] for modes in modes_per_speed]
    unstable = [bool(modes.unstable.any()) for modes in modes_per_speed]
    # every change between stable and unstable map speeds is a bracket: the windows' edges
    rising = [i for i in range(speeds.size - 1) if not unstable[i] and unstable[i + 1]]
    falling = [i for i in range(speeds.size - 1) if unstable[i] and not unstable[i + 1]]
    if unstable[0] or not rising:
        return StabilityOnset(math.nan, math.nan, "", "", unstable[0], windows=len(rising))
    first = rising[0]
    onset = _crossing(speeds, elements, model_at, growth, first, tolerance)
    modes = _modes_between(speeds, elements, model_at, first, onset)
    _, k = growth_rate(modes)
    after = [i for i in falling if i > first]
    again = (_crossing(speeds, elements, model_at, growth, after[0], tolerance) if after
             else math.nan)
    return StabilityOnset(float(onset), float(modes.damped_frequency[k]), modes.whirl[k],
                          modes.dominant_dof[k], False, float(again), len(rising))


def _modes_between(speeds, elements, model_at, i, speed) -> Modes:
    """The modes at `speed` between map speeds i and i + 1, the film interpolated there."""
    t = (speed - speeds[i]) / (speeds[i + 1] - speeds[i])
    return natural_modes(model_at(interpolate(elements[i], elements[i + 1], t), speed))


def _crossing(speeds, elements, model_at, growth, i, tolerance) -> float:
    """The speed between map speeds i and i + 1 (one stable, one not) where the growth rate
    crosses zero; the stable speed itself where it is neutral within round-off there."""
    stable = i if growth[i] < growth[i + 1] else i + 1
    if growth[stable] >= 0.0:
        return float(speeds[stable])
    from scipy.optimize import brentq  # here, not at the top: slow to import

    return brentq(lambda w: growth_rate(_modes_between(speeds, elements, model_at, i, w))[0],
                  speeds[i], speeds[i + 1], xtol=tolerance * abs(speeds[i + 1]),
                  rtol=max(tolerance, 4e-16))
