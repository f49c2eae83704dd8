"""Exact time response of the linear model from rest, and its post-processing.

M q'' + C q' + K q = f(t), q(0) = q'(0) = 0, where f is a sum of steps and harmonics (see
`dynamics.loads`). Each load frequency W gets a two-state oscillator (cos W t, sin W t) and the
steps one constant state, so that plant and load generators together form one autonomous system
z' = A z. Its samples are z_k = Phi^k z_0 with Phi = expm(A dt): exact whatever the stiffness
(the stiff torsion modes, 23 and 48 kHz in the paper's model, need no small step), at exact resonance (the t sin W t term comes out
of the matrix exponential by itself) and for repeated eigenvalues, without diagonalising.

Rather than 1e5 Python steps, the powers Phi^j (j < B, B ~ sqrt(samples)) and the block-start
states z_{iB} = (Phi^B)^i z_0 are formed once; then every sample z_{iB+j} = Phi^j z_{iB} comes out of a
single matrix product.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field

import numpy as np
from scipy.linalg import cholesky, eigh, expm

from dynamics.loads import Harmonics, harmonics
from dynamics.spectrum import Spectrum, amplitude_spectrum
from dynamics.system import LinearModel
from dynamics.validation import _as_float as finite
from dynamics.validation import non_negative, positive

#: A mode counts as excited when its modal force is above this fraction of the largest one.
EXCITATION_THRESHOLD = 1e-6


def coordinate_unit(name: str) -> str:
    """Unit of coordinate `name`: rad for the torsion angles theta*, m otherwise."""
    return "rad" if name.startswith("theta") else "m"


@dataclass(frozen=True, eq=False)
class ResponseSummary:
    """The paper's figure quantities (Figs. 6-11) of one run.

    Displacement maxima are over the whole run (the paper's figures start at rest), in m; NaN
    when the model lacks the coordinates. The opening-force fluctuation amplitude is half its
    peak-to-peak (N), over the window after `transient` (s) and over the whole run; its
    spectrum (Fig. 11) is taken over the window after `transient`.
    """

    transient: float
    opening_force_mean: float
    opening_force_amplitude: float
    opening_force_amplitude_total: float
    max_axial_displacement_stationary_ring: float
    max_axial_displacement_rotating_ring: float
    max_radial_displacement_rotating_ring: float
    max_radial_displacement_shaft: float
    opening_force_spectrum: Spectrum


@dataclass(frozen=True, eq=False)
class Envelope:
    """Lower and upper envelope of every coordinate, one value per window of `period` s.

    time: (window,) start of each window, s; lower, upper: (window, dof) min and max of each
    coordinate over its window, m or rad; period: window length, s (one shaft revolution).
    """

    time: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    period: float


@dataclass(frozen=True, eq=False)
class TimeResponse:
    """Sampled response of one run; arrays are read-only.

    time: (time,) s; dof: coordinate names; q: (time, dof) displacement, m or rad; velocity:
    (time, dof) m/s or rad/s; force: (time, dof) the load that drove the run, N or N m;
    opening_force: (time,) N; speed: shaft speed, rad/s; sample_rate: Hz; film_load: W0, N;
    units: field name -> unit text (per-coordinate units: `coordinate_unit`).
    """

    time: np.ndarray
    dof: tuple[str, ...]
    q: np.ndarray
    velocity: np.ndarray
    force: np.ndarray
    opening_force: np.ndarray
    speed: float
    sample_rate: float
    film_load: float
    units: dict = field(default_factory=lambda: {
        "time": "s", "q": "m (x, y, z), rad (theta)", "velocity": "m/s (x, y, z), rad/s (theta)",
        "force": "N (x, y, z), N m (theta)", "opening_force": "N", "speed": "rad/s",
        "sample_rate": "Hz", "film_load": "N",
    })

    def coordinate(self, name: str) -> np.ndarray:
        """Time history of coordinate `name` (m or rad); ValueError if unknown."""
        if name not in self.dof:
            raise ValueError(f"unknown coordinate {name!r}; known: {', '.join(self.dof)}")
        return self.q[:, self.dof.index(name)]

    def _largest(self, *names: str) -> float:
        if not all(n in self.dof for n in names):
            return math.nan
        return float(np.sqrt(sum(self.coordinate(n) ** 2 for n in names)).max())

    def summary(self, transient: float | None = None, window: str = "hann",
                peaks: int = 5) -> ResponseSummary:
        """The figure quantities; `transient` (s, default half the run) starts the steady window."""
        duration = float(self.time[-1])
        transient = duration / 2 if transient is None else non_negative("transient", transient)
        steady = self.opening_force[self.time >= transient]
        if steady.size < 4:  # the spectrum needs a few samples
            raise ValueError(f"transient must leave at least 4 samples before the end {duration} s, "
                             f"got {transient!r}")
        return ResponseSummary(
            transient=float(transient),
            opening_force_mean=float(steady.mean()),
            opening_force_amplitude=float(np.ptp(steady) / 2),
            opening_force_amplitude_total=float(np.ptp(self.opening_force) / 2),
            max_axial_displacement_stationary_ring=self._largest("x1"),
            max_axial_displacement_rotating_ring=self._largest("x2"),
            max_radial_displacement_rotating_ring=self._largest("y2", "z2"),
            max_radial_displacement_shaft=self._largest("y3", "z3"),
            opening_force_spectrum=amplitude_spectrum(steady, self.sample_rate, window=window, peaks=peaks),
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

    def to_table(self) -> dict[str, np.ndarray]:
        """Columns for a table or a DataFrame: time (s), each coordinate (m or rad), opening_force (N)."""
        return {"time": self.time, **{n: self.q[:, i] for i, n in enumerate(self.dof)},
                "opening_force": self.opening_force}

    def plot(self, coordinates=None):
        """Time histories of `coordinates` (default all) in µm or µrad, and the opening force.

        Returns a matplotlib Figure (not shown, not saved: the caller decides).
        """
        from matplotlib.figure import Figure

        names = list(self.dof if coordinates is None else coordinates)
        for name in names:
            self.coordinate(name)
        figure = Figure(figsize=(8, 1.6 * (len(names) + 1)), layout="constrained")
        axes = figure.subplots(len(names) + 1, 1, sharex=True, squeeze=False)[:, 0]
        for ax, name in zip(axes, names):
            ax.plot(self.time, self.coordinate(name) * 1e6, lw=0.6)
            ax.set_ylabel(f"{name} [{'µrad' if coordinate_unit(name) == 'rad' else 'µm'}]")
        axes[-1].plot(self.time, self.opening_force, lw=0.6, color="C3")
        axes[-1].set_ylabel("opening force [N]")
        axes[-1].set_xlabel("time [s]")
        figure.suptitle(f"response at {self.speed * 30 / math.pi:.0f} r/min")
        return figure


def simulate(model: LinearModel, loads, speed: float, duration: float, sample_rate: float,
             film_load: float = 0.0) -> TimeResponse:
    """Exact response of `model` from rest to `loads` at shaft speed `speed` (rad/s).

    duration: s, > 0; sample_rate: Hz, >= 2 x the highest load frequency; film_load: W0, the
    steady opening force (N). Samples at t = 0, 1/sample_rate, ... up to `duration`. The opening
    force is W0 - k dh - c d(dh)/dt with dh = x2 - x1 (a coordinate absent from the model is a
    rigid, fixed part: 0), k = model.film_stiffness, c = model.film_damping. Warns when modes
    excited by the loads lie above the Nyquist frequency (their oscillation then aliases in the
    samples, which remain exact values); RuntimeError if the response is not finite (an
    unstable model).
    """
    speed = finite("speed", speed)
    duration = positive("duration", duration)
    sample_rate = positive("sample_rate", sample_rate)
    film_load = finite("film_load", film_load)
    loads = tuple(loads)
    lower = _mass_factor(model)
    n = len(model.dof)
    load = harmonics(loads, model.dof, speed)
    highest = max((l.frequency(speed) for l in loads), default=0.0)
    if sample_rate < 2 * highest:
        raise ValueError(f"sample_rate {sample_rate} Hz is below twice the highest load frequency "
                         f"{highest:.6g} Hz")
    steps = math.floor(duration * sample_rate * (1 + 1e-12))
    if steps < 1:
        raise ValueError(f"duration {duration} s is shorter than one sample period 1/{sample_rate} s")

    inverse_lower, stiffness, damping = _mass_normalised(model, lower)
    A, z0, back = _augmented_system(inverse_lower, stiffness, damping, load)
    with np.errstate(over="ignore", invalid="ignore"):  # an unstable model: reported just below
        states = _sample_powers(expm(A / sample_rate), z0, steps + 1, back)
    if not np.all(np.isfinite(states)):
        raise RuntimeError("the response is not finite: the model is unstable (check the signs of K and C)")

    _warn_above_nyquist(inverse_lower, stiffness, load, sample_rate)
    time = np.arange(steps + 1) / sample_rate
    q, velocity = states[:, :n], states[:, n:]
    opening_force = (film_load - model.film_stiffness * _gap(model.dof, q)
                     - model.film_damping * _gap(model.dof, velocity))
    arrays = [time, q, velocity, load.evaluate(time), opening_force]
    for array in arrays:
        array.flags.writeable = False
    return TimeResponse(time=arrays[0], dof=tuple(model.dof), q=arrays[1], velocity=arrays[2],
                        force=arrays[3], opening_force=arrays[4], speed=speed,
                        sample_rate=sample_rate, film_load=film_load)


def _mass_normalised(model: LinearModel, lower: np.ndarray):
    """L^-1, L^-1 K L^-T and L^-1 C L^-T for M = L L^T: the model in coordinates u = L^T q.

    (A triangular inverse is accurate; explicit, it also spares LAPACK's multi-right-hand-side
    solves, which are slow for small matrices when BLAS threads compete for the cores.)
    """
    inverse_lower = np.linalg.inv(lower)
    return (inverse_lower, inverse_lower @ model.K @ inverse_lower.T,
            inverse_lower @ model.C @ inverse_lower.T)


def _augmented_system(inverse_lower, stiffness, damping, load: Harmonics):
    """A, z0 of the autonomous plant + load-generator system, and `back` with (q, q') = back z.

    The plant state is (u, u'/s) with the fastest rate s of the model, so that every block of A
    is of order s: the matrix exponential is then accurate to round-off for the slow modes as
    well as the stiff ones.
    """
    n = stiffness.shape[0]
    rate = max(math.sqrt(np.linalg.norm(stiffness, 2)), np.linalg.norm(damping, 2)) or 1.0
    generators = _generators(load)
    g = generators.shape[0]
    A = np.zeros((2 * n + g, 2 * n + g))
    A[:n, n:2 * n] = rate * np.eye(n)
    A[n:2 * n, :n] = -stiffness / rate
    A[n:2 * n, n:2 * n] = -damping
    A[n:2 * n, 2 * n:] = inverse_lower @ _forcing_columns(load) / rate
    A[2 * n:, 2 * n:] = generators
    z0 = np.concatenate([np.zeros(2 * n), _generator_start(load)])
    back = np.zeros((2 * n, 2 * n + g))
    back[:n, :n] = inverse_lower.T
    back[n:, n:2 * n] = rate * inverse_lower.T
    return A, z0, back


def _mass_factor(model: LinearModel) -> np.ndarray:
    """Check the model's matrices; return L of M = L L^T (ValueError naming what is wrong)."""
    n = len(model.dof)
    for name in ("M", "C", "K"):
        matrix = np.asarray(getattr(model, name))
        if matrix.shape != (n, n):
            raise ValueError(f"model.{name} must be {n}x{n} for {n} coordinates, got shape {matrix.shape}")
        if not np.all(np.isfinite(matrix)):
            raise ValueError(f"model.{name} must be finite")
    for name in ("film_stiffness", "film_damping"):
        finite(f"model.{name}", getattr(model, name))
    if not np.allclose(model.M, model.M.T, rtol=1e-12, atol=0):
        raise ValueError("model.M must be symmetric")
    try:
        return cholesky(model.M, lower=True)
    except np.linalg.LinAlgError:
        raise ValueError("model.M must be positive definite") from None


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


def _forcing_columns(load: Harmonics) -> np.ndarray:
    """f = G g for the generator states g: columns constant, then cosine, sine per frequency."""
    columns = [load.constant]
    for cosine, sine in zip(load.cosine, load.sine):
        columns += [cosine, sine]
    return np.column_stack(columns)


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


def _gap(dof: tuple[str, ...], values: np.ndarray) -> np.ndarray:
    """x2 - x1 of `values` (..., dof); an absent coordinate counts as 0."""
    gap = np.zeros(values.shape[0])
    if "x2" in dof:
        gap += values[:, dof.index("x2")]
    if "x1" in dof:
        gap -= values[:, dof.index("x1")]
    return gap


def _warn_above_nyquist(inverse_lower: np.ndarray, stiffness: np.ndarray, load: Harmonics,
                        sample_rate: float) -> None:
    """Warn if a mode of the mass-normalised `stiffness` that the loads excite aliases."""
    # Undamped modes of the symmetric part: the frequencies that matter here, whatever C is.
    eigenvalues, shapes = eigh((stiffness + stiffness.T) / 2)
    frequency = np.sqrt(np.clip(eigenvalues, 0, None)) / (2 * math.pi)
    modal_force = np.abs(shapes.T @ inverse_lower @ _forcing_columns(load)).max(axis=1)
    excited = modal_force > EXCITATION_THRESHOLD * max(modal_force.max(), np.finfo(float).tiny)
    above = frequency[excited & (frequency > sample_rate / 2)]
    if above.size:
        listed = ", ".join(f"{f:.1f}" for f in above)
        warnings.warn(
            f"modes at {listed} Hz are excited by the loads but lie above the Nyquist frequency "
            f"{sample_rate / 2:.1f} Hz of sample_rate {sample_rate:.1f} Hz: the samples are exact "
            f"but these oscillations alias; use sample_rate > {2 * above.max():.0f} Hz to resolve them",
            stacklevel=3)
