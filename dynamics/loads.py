"""External loads on the seal model, declared as data: forces (`Load`) and the rotating face's
runout (`Runout`, a kinematic excitation of the film element).

The paper's Table 2 gives four load magnitudes and never says how they vary in time. A pump's loads
are harmonics of the shaft speed, so a load here is one harmonic of order k:

- on one coordinate ``a``:         F_a(t) = A(w) cos(k w t + phase)
- on two coordinates ``(a, b)``:   F_a(t) = A(w) cos(k w t + phase),  F_b(t) = A(w) sin(k w t + phase)

that is, a force of constant magnitude A rotating in the (a, b) plane with the shaft (for w > 0 it
turns from a towards b). Order 0 is a constant load switched on at t = 0 (a step): A cos(phase) on
a, A sin(phase) on b. w is the signed shaft speed in rad/s; the amplitude scales with speed as
A(w) = amplitude * (|w| / reference_speed) ** speed_exponent (exponent 2 for unbalance, 0 for a
load independent of speed).

Tilt (`tilt_loads`). The rotating face's runout is a tilt of the face relative to its ring and
the shaft axis, turning with the shaft: the film sees the relative tilt
gamma = (ay2 - ay1, az2 - az1) + gamma_r (cos(w t + p), sin(w t + p)). It is no force on a
coordinate but an input e(t) of the film element's own coordinates (its rows ``ay``, ``az``;
`dynamics.system` for the equations), written like a rotating load on them. The stationary
ring's initial misalignment gamma_si is the tilt of its seat about y: through the mount
stiffness K_s it is the constant moment K_s gamma_si on ay1 (a `Load` of order 0).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from dynamics.coordinates import TABLE
from dynamics.film import ROWS
from dynamics.parameters import TiltParameters
from dynamics.validation import ParameterError, finite, non_negative, positive

#: rad/s: the speed at which a load has its nominal amplitude, 1200 r/min. The paper gives the
#: Table 2 magnitudes for all its speeds (800, 1200, 1600 r/min); taking them at the middle speed
#: keeps a speed-scaled load closest to the paper's values over that range.
REFERENCE_SPEED = 2.0 * math.pi * 1200.0 / 60.0


@dataclass(frozen=True)
class Load:
    """One harmonic load of order `order` of the shaft speed (see the module docstring).

    name: label (e.g. "F1"); dofs: one coordinate name, or two for a load rotating in that
    plane (a list is accepted, as read from the config); amplitude: N on x, y, z and N m on a
    theta coordinate; order: multiple of the shaft speed, >= 0 (0: constant from t = 0);
    phase: rad; speed_exponent: 1; reference_speed: rad/s, > 0.
    """

    name: str
    dofs: tuple[str, ...]
    amplitude: float
    order: float
    phase: float = 0.0
    speed_exponent: float = 0.0
    reference_speed: float = REFERENCE_SPEED

    def __post_init__(self):
        if not isinstance(self.name, str) or not self.name:
            raise ParameterError(f"load name must be a non-empty string, got {self.name!r}",
                                 "name", self.name)
        try:
            dofs = (self.dofs,) if isinstance(self.dofs, str) else tuple(self.dofs)
        except TypeError:
            raise ParameterError(f"load {self.name!r}: dofs must name one or two coordinates, "
                                 f"got {self.dofs!r}", "dofs", self.dofs) from None
        label = f"load {self.name!r}"
        if not 1 <= len(dofs) <= 2:
            raise ParameterError(f"{label}: dofs must name one or two coordinates, got {list(dofs)}",
                                 "dofs", self.dofs)
        for dof in dofs:
            if dof not in TABLE:
                raise ParameterError(f"{label}: unknown coordinate {dof!r} in dofs; known: "
                                     f"{', '.join(TABLE)}", "dofs", self.dofs)
        if len(dofs) == 2 and dofs[0] == dofs[1]:
            raise ParameterError(f"{label}: the two dofs of a rotating load must differ, got "
                                 f"{list(dofs)}", "dofs", self.dofs)
        object.__setattr__(self, "dofs", dofs)
        for name, check in (("amplitude", finite), ("order", non_negative), ("phase", finite),
                            ("speed_exponent", finite), ("reference_speed", positive)):
            object.__setattr__(self, name, check(f"{label}: {name}", getattr(self, name), name))

    def amplitude_at(self, speed: float) -> float:
        """Amplitude A(w) (N or N m) at the shaft speed `speed` (rad/s)."""
        if self.speed_exponent == 0.0:
            return self.amplitude
        ratio = abs(speed) / self.reference_speed
        if ratio == 0.0 and self.speed_exponent < 0:
            raise ParameterError(
                f"load {self.name!r}: speed_exponent {self.speed_exponent} < 0 is infinite at speed 0",
                "speed_exponent", self.speed_exponent)
        return self.amplitude * ratio**self.speed_exponent

    def angular_frequency(self, speed: float) -> float:
        """Signed angular frequency k w (rad/s) of the load at shaft speed `speed` (rad/s)."""
        return self.order * speed

    def frequency(self, speed: float) -> float:
        """Frequency |k w| / 2 pi (Hz) of the load at shaft speed `speed` (rad/s)."""
        return abs(self.angular_frequency(speed)) / (2.0 * math.pi)


@dataclass(frozen=True)
class Runout:
    """The rotating face's tilt to the shaft axis, `amplitude` rad, turning at `order` x the shaft
    speed with `phase` rad (module docstring): an input of the film element's tilt rows, read
    like a load rotating on them (`dofs`, `amplitude_at`, ...)."""

    name: str
    amplitude: float
    order: float = 1.0
    phase: float = 0.0

    def __post_init__(self):
        label = f"runout {self.name!r}"
        for name, check in (("amplitude", non_negative), ("order", non_negative),
                            ("phase", finite)):
            object.__setattr__(self, name, check(f"{label}: {name}", getattr(self, name), name))

    @property
    def dofs(self) -> tuple[str, str]:
        """The element rows it moves: the relative tilts about y and z."""
        return ROWS[1:]

    def amplitude_at(self, speed: float) -> float:
        """The runout (rad), whatever the speed."""
        return self.amplitude

    angular_frequency = Load.angular_frequency
    frequency = Load.frequency


def tilt_loads(tilt: TiltParameters) -> tuple:
    """The tilt model's loads of `tilt`: the runout (when nonzero) and the initial misalignment's
    moment K_s gamma_si on ay1 (when nonzero)."""
    loads = []
    if tilt.runout:
        loads.append(Runout("runout", tilt.runout))
    if tilt.initial_misalignment:
        loads.append(Load("initial misalignment", ("ay1",),
                          tilt.mount_stationary_stiffness * tilt.initial_misalignment, 0))
    return tuple(loads)


def split_loads(loads) -> tuple[tuple[Load, ...], tuple[Runout, ...]]:
    """(forces, runouts) of `loads`; ParameterError for anything else."""
    loads = tuple(loads)
    for load in loads:
        if not isinstance(load, (Load, Runout)):
            raise ParameterError(f"loads must be Load or Runout objects, got "
                                 f"{type(load).__name__}", "loads", load)
    return (tuple(l for l in loads if isinstance(l, Load)),
            tuple(l for l in loads if isinstance(l, Runout)))


def element_rows(model_rows: int, runouts) -> tuple[str, ...]:
    """The element row names the `runouts` move in a model whose element has `model_rows` rows
    (none without a runout); ParameterError when a runout meets a model without tilt."""
    if not runouts:
        return ()
    if model_rows < len(ROWS):
        raise ParameterError(f"runout {runouts[0].name!r} needs the tilt model (a film element "
                             "with moments and the tilt coordinates)", "runout", runouts[0])
    return ROWS[:model_rows]


def check_coordinates(load, dof) -> None:
    """ParameterError if `load` names a coordinate that `dof` lacks."""
    missing = [d for d in load.dofs if d not in dof]
    if missing:
        raise ParameterError(
            f"load {load.name!r}: coordinate {missing[0]!r} is not in the model's dof {list(dof)}",
            "dofs", load.dofs)


def default_loads() -> tuple[Load, ...]:
    """The paper's Table 2 loads: F1, F2 once per revolution, M1, M2 start-up torques.

    The paper's eqs. (3) and (5) apply F1 (fluid excitation, rotating ring) and F2 (shaft) in x,
    y and z, but Table 2 gives one magnitude each and no time dependence. Our reading: each
    component has that amplitude and the shaft frequency (1x). Radially, F1 = 189.3 N on
    (y2, z2) and F2 = 191.6 N on (y3, z3) rotate (unbalance-like); axially, F1x on x2 and F2x
    on x3 pulsate (face runout, impeller thrust). Without the axial parts the axial coordinates
    never move and the opening force could not fluctuate, as the paper's Fig. 6 shows it does.
    Amplitudes are independent of speed, as in the paper. M1 = 64.43 N m on theta1 and
    M2 = 79.57 N m on theta2 are constant from t = 0.
    """
    return (
        Load("F1", ("y2", "z2"), 189.3, 1),
        Load("F1x", ("x2",), 189.3, 1),
        Load("F2", ("y3", "z3"), 191.6, 1),
        Load("F2x", ("x3",), 191.6, 1),
        Load("M1", ("theta1",), 64.43, 0),
        Load("M2", ("theta2",), 79.57, 0),
    )


@dataclass(frozen=True)
class Harmonics:
    """The loads of one speed as constant + harmonic parts on the model's coordinates.

    f(t) = constant + sum_m (cosine[m] cos(frequency[m] t) + sine[m] sin(frequency[m] t))
    for t >= 0 (zero before). frequency: distinct angular frequencies > 0 (rad/s), shape (m,);
    constant: (dof,); cosine, sine: (m, dof); forces in N or N m.
    """

    frequency: np.ndarray
    constant: np.ndarray
    cosine: np.ndarray
    sine: np.ndarray

    def evaluate(self, time: np.ndarray) -> np.ndarray:
        """The load f(t) at the times `time` (s), shape (time, dof)."""
        time = np.asarray(time, dtype=float)
        phase = np.multiply.outer(time, self.frequency)
        return (self.constant + np.einsum("tm,md->td", np.cos(phase), self.cosine)
                + np.einsum("tm,md->td", np.sin(phase), self.sine))


def harmonics(loads, dof: tuple[str, ...], speed: float) -> Harmonics:
    """Collect `loads` at shaft speed `speed` (rad/s) on the coordinates `dof`.

    Loads of equal |k w| share one frequency; a load whose frequency is zero (order 0, or speed
    0) is constant. ParameterError if a load names a coordinate that `dof` lacks.
    """
    speed = finite("speed", speed)
    n = len(dof)
    constant = np.zeros(n)
    by_frequency: dict[float, tuple[np.ndarray, np.ndarray]] = {}
    for load in loads:
        check_coordinates(load, dof)
        amplitude = load.amplitude_at(speed)
        omega = load.angular_frequency(speed)
        # A cos(w t + p) = A cos p cos|w|t - s A sin p sin|w|t, and
        # A sin(w t + p) = A sin p cos|w|t + s A cos p sin|w|t, with s = sign(w).
        sign = 1.0 if omega >= 0 else -1.0
        cos_part = np.zeros(n)
        sin_part = np.zeros(n)
        a = dof.index(load.dofs[0])
        cos_part[a] += amplitude * math.cos(load.phase)
        sin_part[a] -= sign * amplitude * math.sin(load.phase)
        if len(load.dofs) == 2:
            b = dof.index(load.dofs[1])
            cos_part[b] += amplitude * math.sin(load.phase)
            sin_part[b] += sign * amplitude * math.cos(load.phase)
        if omega == 0.0:
            constant += cos_part
        else:
            cosine, sine = by_frequency.setdefault(abs(omega), (np.zeros(n), np.zeros(n)))
            cosine += cos_part
            sine += sin_part
    frequency = np.array(sorted(by_frequency))
    return Harmonics(
        frequency=frequency,
        constant=constant,
        cosine=np.array([by_frequency[f][0] for f in frequency]).reshape(-1, n),
        sine=np.array([by_frequency[f][1] for f in frequency]).reshape(-1, n),
    )
