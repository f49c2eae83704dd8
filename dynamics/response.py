"""Exact time response of the linear model from rest, and its post-processing.

M q'' + C q' + K q + (film element) = f(t), q(0) = q'(0) = 0 (and the film's internal state
u(0) = 0), where f is a sum of steps and harmonics (see `dynamics.loads`). Each load frequency W
gets a two-state oscillator (cos W t, sin W t) and the steps one constant state, so that plant,
film element and load generators together form one autonomous system z' = A z. Its samples are
z_k = Phi^k z_0 with Phi = expm(A dt): exact whatever the stiffness (the stiff torsion modes,
23 and 48 kHz in the paper's model, need no small step), at exact resonance (the t sin W t term
comes out of the matrix exponential by itself) and for repeated eigenvalues, without
diagonalising.

Rather than 1e5 Python steps, the powers Phi^j (j < B, B ~ sqrt(samples)) and the block-start
states z_{iB} = (Phi^B)^i z_0 are formed once; then every sample z_{iB+j} = Phi^j z_{iB} comes out of a
single matrix product.

Stability first. `simulate` computes the model's roots (`dynamics.modes.natural_modes`) before
integrating and raises `UnstableModelError` (a RuntimeError) for a model with a growing root --
a negative film stiffness that makes the faces diverge, say -- instead of returning a response
that overflows; ``allow_unstable=True`` integrates anyway (for a short look at the growth). A
workflow job checks ``natural_modes(model).stable`` first and writes the modes and
``stability_message`` of an unstable speed without a time response.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np
from scipy.linalg import expm

from dynamics.coordinates import PER_COORDINATE, coordinate_unit
from dynamics.loads import Harmonics, element_rows, harmonics, split_loads
from dynamics.modes import Modes, natural_modes
from dynamics.quantities import Quantities, quantity
from dynamics.spectrum import Spectrum, amplitude_spectrum
from dynamics.system import LinearModel
from dynamics.validation import ParameterError, finite, non_negative, positive, to_rpm

__all__ = ["ResponseSummary", "Envelope", "TimeResponse", "UnstableModelError", "simulate",
           "coordinate_unit"]

#: A mode counts as excited when its modal force is above this fraction of the largest one.
EXCITATION_THRESHOLD = 1e-6


class UnstableModelError(RuntimeError):
    """`simulate` refused a model with a growing root; `modes` holds its `Modes` and
    `modes.stability_message(speed)` says which root grows."""

    def __init__(self, message: str, modes: Modes):
        super().__init__(message)
        self.modes = modes


@dataclass(frozen=True, eq=False)
class ResponseSummary(Quantities):
    """The paper's figure quantities (Figs. 6-11) of one run.

    Displacement maxima are over the whole run (the paper's figures start at rest), in m; NaN
    when the model lacks the coordinates. The opening-force fluctuation amplitude is half its
    peak-to-peak (N), over the window after `transient` (s) and over the whole run; its
    spectrum (Fig. 11) is taken over the window after `transient`.
    """

    transient: float = quantity("s", "start of the steady window of the opening-force amplitude")
    opening_force_mean: float = quantity("N", "mean opening force over the steady window")
    opening_force_amplitude: float = quantity(
        "N", "opening-force fluctuation amplitude, half its peak-to-peak over the steady window")
    opening_force_amplitude_total: float = quantity(
        "N", "opening-force fluctuation amplitude, half its peak-to-peak over the whole run")
    max_axial_displacement_stationary_ring: float = quantity("m", "max |x1| over the run")
    max_axial_displacement_rotating_ring: float = quantity("m", "max |x2| over the run")
    max_radial_displacement_rotating_ring: float = quantity(
        "m", "max sqrt(y2^2 + z2^2) over the run")
    max_radial_displacement_shaft: float = quantity("m", "max sqrt(y3^2 + z3^2) over the run")
    #: the `Spectrum` of the opening force over the steady window (its own fields declare theirs)
    opening_force_spectrum: Spectrum


@dataclass(frozen=True, eq=False)
class Envelope(Quantities):
    """Lower and upper envelope of every coordinate, one value per window of `period` s."""

    time: np.ndarray = quantity("s", "start of each shaft revolution over which the envelope is "
                                "taken", ("envelope_time",))
    lower: np.ndarray = quantity(PER_COORDINATE, "displacement envelope: minimum of each "
                                 "coordinate over each shaft revolution", ("envelope_time", "dof"))
    upper: np.ndarray = quantity(PER_COORDINATE, "displacement envelope: maximum of each "
                                 "coordinate over each shaft revolution", ("envelope_time", "dof"))
    period: float = quantity("s", "window length (one shaft revolution)")


@dataclass(frozen=True, eq=False)
class TimeResponse(Quantities):
    """Sampled response of one run; arrays are read-only.

    Constructible from plain arrays (e.g. rebuilt from a dynamics file): `velocity` and
    `film_internal_displacement` may be None where the file does not hold them. Per-coordinate
    units: `coordinate_unit` of each name.
    """

    time: np.ndarray = quantity("s", "sample times from rest", ("time",))
    dof: tuple[str, ...] = quantity("-", "generalized coordinates (paper eq. 1)", ("dof",))
    q: np.ndarray = quantity(PER_COORDINATE, "displacement from rest", ("time", "dof"))
    velocity: np.ndarray | None = quantity("m/s or rad/s (see dof_units)", "velocity",
                                           ("time", "dof"))
    force: np.ndarray = quantity("N or N m (theta)", "load that drove the run",
                                 ("time", "dof"))
    opening_force: np.ndarray = quantity(
        "N", "film force on the face, W0 - F_el (F_el: the film element's force, positive when "
        "the gap x2 - x1 opens)", ("time",))
    speed: float = quantity("rad/s", "shaft speed")
    sample_rate: float = quantity("Hz", "sample rate of the time histories")
    film_load: float = quantity("N", "steady opening force W0 of the film")
    film_internal_displacement: np.ndarray | None = quantity(
        "m", "internal coordinate xi of the series film element (None: no series element)",
        ("time",), default=None)

    @property
    def speed_rpm(self) -> float:
        """Shaft speed in r/min."""
        return to_rpm(self.speed)

    def coordinate(self, name: str) -> np.ndarray:
        """Time history of coordinate `name` (m or rad); ValueError if unknown."""
        if name not in self.dof:
            raise ParameterError(f"unknown coordinate {name!r}; known: {', '.join(self.dof)}",
                                 "coordinate", name)
        return self.q[:, self.dof.index(name)]

    def _largest(self, *names: str) -> float:
        if not all(n in self.dof for n in names):
            return math.nan
        return float(np.sqrt(sum(self.coordinate(n) ** 2 for n in names)).max())

    def summary(self, transient: float | None = None, window: str = "hann",
                peaks: int = 5, **peak_options) -> ResponseSummary:
        """The figure quantities; `transient` (s, default half the run) starts the steady window;
        `window`, `peaks` and `peak_options` go to `amplitude_spectrum`."""
        duration = float(self.time[-1])
        transient = duration / 2 if transient is None else non_negative("transient", transient)
        steady = self.opening_force[self.time >= transient]
        if steady.size < 4:  # the spectrum needs a few samples
            raise ParameterError(f"transient must leave at least 4 samples before the end "
                                 f"{duration} s, got {transient!r}", "transient", transient)
        return ResponseSummary(
            transient=float(transient),
            opening_force_mean=float(steady.mean()),
            opening_force_amplitude=float(np.ptp(steady) / 2),
            opening_force_amplitude_total=float(np.ptp(self.opening_force) / 2),
            max_axial_displacement_stationary_ring=self._largest("x1"),
            max_axial_displacement_rotating_ring=self._largest("x2"),
            max_radial_displacement_rotating_ring=self._largest("y2", "z2"),
            max_radial_displacement_shaft=self._largest("y3", "z3"),
            opening_force_spectrum=amplitude_spectrum(steady, self.sample_rate, window=window,
                                                      peaks=peaks, signal_units="N",
                                                      **peak_options),
        )

    def envelope(self, period: float | None = None) -> Envelope:
        """Min and max of every coordinate over consecutive windows of `period` s (default one
        shaft revolution, 2 pi / |speed|; at zero speed a hundredth of the run); the last window
        may be shorter."""
        if period is None:
            period = (2 * math.pi / abs(self.speed) if self.speed else float(self.time[-1]) / 100)
        period = positive("period", period)
        per_window = max(1, round(period * self.sample_rate))
        starts = np.arange(0, self.time.size, per_window)
        return Envelope(time=self.time[starts],
                        lower=np.minimum.reduceat(self.q, starts, axis=0),
                        upper=np.maximum.reduceat(self.q, starts, axis=0), period=float(period))

    def to_table(self) -> list[dict]:
        """One row per sample (the convention of every result's table): time (s), each
        coordinate (m or rad), opening_force (N) and, with a series film element,
        film_internal_displacement (m)."""
        columns = {"time": self.time, **{n: self.q[:, i] for i, n in enumerate(self.dof)},
                   "opening_force": self.opening_force}
        if self.film_internal_displacement is not None:
            columns["film_internal_displacement"] = self.film_internal_displacement
        names = list(columns)
        return [dict(zip(names, map(float, values))) for values in zip(*columns.values())]

    def plot(self, coordinates=None):
        """Time histories of `coordinates` (default all) in µm or µrad, and the opening force
        (`dynamics.figures.coordinate_histories`). Returns a matplotlib Figure (not shown, not
        saved: the caller decides)."""
        from dynamics import figures

        return figures.coordinate_histories(self, coordinates)


def simulate(model: LinearModel, loads, speed: float, duration: float, sample_rate: float,
             film_load: float | None = None, allow_unstable: bool = False) -> TimeResponse:
    """Exact response of `model` from rest to `loads` at shaft speed `speed` (rad/s).

    duration: s, > 0; sample_rate: Hz, >= 2 x the highest load frequency; film_load: W0 (N),
    default the film element's `film_load` (0 without an element). Samples at
    t = 0, 1/sample_rate, ... up to `duration`. The opening force is W0 - F_el
    (`LinearModel.element_force`; `dynamics.film` for the sign convention). Raises
    `UnstableModelError` before integrating a model with a growing root unless
    `allow_unstable`; warns when modes excited by the loads lie above the Nyquist frequency
    (their oscillation then aliases in the samples, which remain exact values); RuntimeError if
    the response is not finite.
    """
    speed = finite("speed", speed)
    duration = positive("duration", duration)
    sample_rate = positive("sample_rate", sample_rate)
    if film_load is None:
        film_load = 0.0 if model.film is None else model.film.film_load
    film_load = finite("film_load", film_load)
    lower = model.mass_factor()
    n = len(model.dof)
    forces, runouts = split_loads(loads)
    rows = element_rows(model.element_coupling.shape[0], runouts)
    # forces on the coordinates, then the runout's input on the element's rows: one generator set
    load = harmonics(forces + runouts, tuple(model.dof) + rows, speed)
    highest = max((l.frequency(speed) for l in forces + runouts), default=0.0)
    if sample_rate < 2 * highest:
        raise ParameterError(f"sample_rate {sample_rate} Hz is below twice the highest load "
                             f"frequency {highest:.6g} Hz", "sample_rate", sample_rate)
    steps = math.floor(duration * sample_rate * (1 + 1e-12))
    if steps < 1:
        raise ParameterError(f"duration {duration} s is shorter than one sample period "
                             f"1/{sample_rate} s", "duration", duration)
    modes = natural_modes(model)
    if not modes.stable and not allow_unstable:
        raise UnstableModelError(
            f"the model is {modes.stability_message(speed)}. Its response from rest grows "
            "without bound (not finite over a long run), so simulate refuses it; check "
            "natural_modes(model).stable first, or pass allow_unstable=True", modes)

    A, z0, back, internal_rows = _augmented_system(model, lower, load)
    fast = internal_rows[0] if len(internal_rows) == 1 else None
    with np.errstate(over="ignore", invalid="ignore"):  # an unstable model: reported just below
        states = _sample_powers(_step_matrix(A, 1.0 / sample_rate, fast), z0, steps + 1, back)
    if not np.all(np.isfinite(states)):
        raise RuntimeError("the response is not finite: the model is unstable (check the signs "
                           "of K and C)")

    forcing, _ = _forcing_columns(load, n)
    _warn_above_nyquist(modes, forcing, sample_rate)
    time = np.arange(steps + 1) / sample_rate
    q, velocity = states[:, :n], states[:, n:2 * n]
    u = states[:, internal_rows] if internal_rows else None
    applied = load.evaluate(time)
    opening_force = film_load - model.element_force(q, velocity, u, applied[:, n:] if rows
                                                    else None)
    internal = model.internal_displacement(q, u)
    arrays = [time, q, velocity, np.ascontiguousarray(applied[:, :n]), opening_force]
    if internal is not None:
        arrays.append(internal)
    for array in arrays:
        array.flags.writeable = False
    return TimeResponse(time=arrays[0], dof=tuple(model.dof), q=arrays[1], velocity=arrays[2],
                        force=arrays[3], opening_force=arrays[4], speed=speed,
                        sample_rate=sample_rate, film_load=film_load,
                        film_internal_displacement=internal)


def _augmented_system(model: LinearModel, lower: np.ndarray, load: Harmonics):
    """A, z0 of the autonomous plant + film + load-generator system, `back` with
    (q, q', u) = back z, and the rows of u in that output (empty without internal states).

    The plant works in mass-normalised coordinates p = L^T q (M = L L^T) with the state
    (p, p'/s), s the fastest rate of the model, so that every block of A is of order s: the
    matrix exponential is then accurate to round-off for the slow modes as well as the stiff
    ones. Each internal state u_j is scaled by sigma_j = sqrt(s / c_j), c_j the damping behind
    it, for the same reason. The element's equations are `LinearModel.state_matrices`' (its
    `Realization`), written in these scaled variables; a runout enters through the element's
    input e (`dynamics.system`). (A triangular inverse is accurate; explicit, it also spares
    LAPACK's multi-right-hand-side solves, which are slow for small matrices when BLAS threads
    compete for the cores.)
    """
    n, internal = len(model.dof), model.internal_states
    inverse_lower = np.linalg.inv(lower)
    C, K = model.plant_matrices()
    stiffness = inverse_lower @ K @ inverse_lower.T
    damping = inverse_lower @ C @ inverse_lower.T
    rate = max(math.sqrt(np.linalg.norm(stiffness, 2)), np.linalg.norm(damping, 2)) or 1.0
    generators = _generators(load)
    forcing, element_input = _forcing_columns(load, n)
    element = model.element
    if element is not None and element_input.size:
        # f - G^T (K_d e + C_d e'), with e' = e A_gen
        forcing = forcing - element.coupling.T @ (element.stiffness @ element_input
                                                  + element.damping @ element_input @ generators)
    size = 2 * n + internal
    total = size + generators.shape[0]
    A = np.zeros((total, total))
    A[:n, n:2 * n] = rate * np.eye(n)
    A[n:2 * n, :n] = -stiffness / rate
    A[n:2 * n, n:2 * n] = -damping
    A[n:2 * n, size:] = inverse_lower @ forcing / rate
    A[size:, size:] = generators
    back = np.zeros((size, total))
    back[:n, :n] = inverse_lower.T
    back[n:2 * n, n:2 * n] = rate * inverse_lower.T
    if internal:
        sigma = np.sqrt(rate / element.scale)
        coupling = element.coupling @ inverse_lower.T   # y = G q = G L^-T p
        A[n:2 * n, 2 * n:size] = -(inverse_lower @ element.coupling.T @ element.output) * sigma / rate
        A[2 * n:size, :n] = (element.input @ coupling) / sigma[:, None]
        A[2 * n:size, 2 * n:size] = element.internal * sigma[None, :] / sigma[:, None]
        if element_input.size:
            A[2 * n:size, size:] = (element.input @ element_input) / sigma[:, None]
        back[2 * n:size, 2 * n:size] = np.diag(sigma)
    z0 = np.concatenate([np.zeros(size), _generator_start(load)])
    return A, z0, back, list(range(2 * n, size))


#: Decouple the film's internal state before the matrix exponential when its rate exceeds the
#: rest of the system's (1-norm) by this factor.
FAST_STATE_RATIO = 100.0


def _step_matrix(A: np.ndarray, dt: float, fast: int | None) -> np.ndarray:
    """expm(A dt), with the state `fast` (the film's internal state) split off first when it is
    much faster than the rest.

    A small c_e makes the internal rate a = -(k_c + k_e)/c_e huge; scaling and squaring then
    needs log2(|a| dt) squarings, each doubling the relative error of the slow part (2^33 eps
    = 2e-6 at c_e = 1e-6 N s/m). Instead, with A = [[B, b], [c, a]] (the fast state last), the
    similarity T = [[I, 0], [l, 1]], l solving c + a l - l B - l b l = 0 (a fixed point that
    contracts like ||B|| / |a|), makes T^-1 A T = [[B + b l, b], [0, a - l b]], block upper
    triangular; its exponential is [[F, G], [0, f]] with F = expm((B + b l) dt), f = exp((a - l
    b) dt) and G = (B + b l - (a - l b) I)^-1 (F b - b f). Exact to round-off either way.
    """
    if fast is None:
        return expm(A * dt)
    order = np.r_[np.delete(np.arange(A.shape[0]), fast), fast]
    P = A[np.ix_(order, order)]
    B, b, c, a = P[:-1, :-1], P[:-1, -1], P[-1, :-1], P[-1, -1]
    if abs(a) < FAST_STATE_RATIO * max(np.linalg.norm(B, 1), 1.0 / dt):
        return expm(A * dt)
    l = -c / a
    for _ in range(200):
        updated = (l @ B + (l @ b) * l - c) / a
        converged = np.linalg.norm(updated - l) <= 4 * np.finfo(float).eps * np.linalg.norm(updated)
        l = updated
        if converged:
            break
    else:
        return expm(A * dt)
    slow = B + np.outer(b, l)
    rate = a - l @ b
    F = expm(slow * dt)
    f = math.exp(rate * dt)
    G = np.linalg.solve(slow - rate * np.eye(slow.shape[0]), F @ b - b * f)
    n = slow.shape[0]
    E = np.zeros_like(A)
    E[:n, :n] = F - np.outer(G, l)          # T [[F, G], [0, f]] T^-1, T = [[I, 0], [l, 1]]
    E[:n, n] = G
    E[n, :n] = l @ F - (l @ G + f) * l
    E[n, n] = l @ G + f
    step = np.empty_like(A)
    step[np.ix_(order, order)] = E
    return step


def _generators(load: Harmonics) -> np.ndarray:
    """Generator block: one constant state, then (cos W t, sin W t) pairs: c' = -W s, s' = W c."""
    m = load.frequency.size
    block = np.zeros((1 + 2 * m, 1 + 2 * m))
    for i, omega in enumerate(load.frequency):
        block[1 + 2 * i, 2 + 2 * i] = -omega
        block[2 + 2 * i, 1 + 2 * i] = omega
    return block


def _generator_start(load: Harmonics) -> np.ndarray:
    """Generator states at t = 0: 1, then cos 0 = 1, sin 0 = 0 per frequency."""
    return np.concatenate([[1.0], np.tile([1.0, 0.0], load.frequency.size)])


def _forcing_columns(load: Harmonics, n: int) -> tuple[np.ndarray, np.ndarray]:
    """(f, e) = (F, E) g for the generator states g (columns constant, then cosine, sine per
    frequency): the forces on the n coordinates and the input on the element's rows after them."""
    columns = [load.constant]
    for cosine, sine in zip(load.cosine, load.sine):
        columns += [cosine, sine]
    matrix = np.column_stack(columns)
    return matrix[:n], matrix[n:]


def _sample_powers(step: np.ndarray, z0: np.ndarray, samples: int, back: np.ndarray) -> np.ndarray:
    """back @ step^k @ z0 for k = 0 .. samples-1, shape (samples, rows of back)."""
    block = max(1, math.isqrt(samples - 1) + 1)
    powers = np.empty((block,) + step.shape)
    powers[0] = np.eye(step.shape[0])
    for j in range(1, block):
        powers[j] = powers[j - 1] @ step
    stride = powers[-1] @ step
    starts = np.empty((-(-samples // block), z0.size))
    starts[0] = z0
    for i in range(1, starts.shape[0]):
        starts[i] = stride @ starts[i - 1]
    rows = np.einsum("ra,jab->jrb", back, powers)
    states = np.tensordot(starts, rows, axes=([1], [2]))
    return states.reshape(-1, back.shape[0])[:samples]


def _warn_above_nyquist(modes: Modes, forcing: np.ndarray, sample_rate: float) -> None:
    """Warn if an oscillating mode that the loads excite has its damped frequency above the
    Nyquist frequency (modal force: the load patterns projected on the mode's damped shape)."""
    modal_force = np.abs(modes.damped_shapes.conj().T @ forcing).max(axis=1)
    excited = modal_force > EXCITATION_THRESHOLD * max(modal_force.max(initial=0.0),
                                                       np.finfo(float).tiny)
    frequency = modes.damped_frequency
    above = np.unique(frequency[excited & (frequency > sample_rate / 2)])
    if above.size:
        listed = ", ".join(f"{f:.1f}" for f in above)
        warnings.warn(
            f"modes at {listed} Hz are excited by the loads but lie above the Nyquist frequency "
            f"{sample_rate / 2:.1f} Hz of sample_rate {sample_rate:.1f} Hz: the samples are exact "
            f"but these oscillations alias; use sample_rate > {2 * above.max():.0f} Hz to resolve them",
            stacklevel=3)
