"""Campbell and stability table over speed: every mode tracked across the speeds by its shape,
with its damped frequency, damping ratio and log decrement (API 684-style stability reporting),
beside the excitation orders and the speeds where an excitation comes close to a mode.

Tracking. Each speed has its own film, so its own model and modes. Modes are numbered at the
first speed (`dynamics.modes.Modes` order: undamped frequency, then the film's internal pole)
and followed from one speed to the next by the mass-weighted modal assurance criterion of their
undamped shapes, MAC = |phi_a^T M phi_b|^2 (shapes mass-normalised), with an optimal assignment:
a crossing of two modes keeps each mode's number, where sorting by frequency would swap them.
The film element's internal pole is its own track. ``tracking_mac`` records the MAC of each
step (1 at the first speed): a value far below 1 says two speeds are too far apart to follow
that mode with confidence.

Near resonance (API 684): an order k excites at f = k * speed / (2 pi); it is flagged for an
oscillating mode when |f_exc - f_d| < margin * f_d (f_d the mode's damped frequency at that
speed), the mode could respond (amplification factor AF = 1/(2 zeta) >= ``AMPLIFICATION``: a
mode damped beyond zeta = 0.2 is critically damped in API 684's sense), and the whirl can be
excited: the 1x loads (runout, unbalance) turn forward, so a backward whirl is not flagged at
order 1 (an isotropic rotor's backward mode is orthogonal to a forward load). The film's
internal poles are no resonance.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from dynamics.modes import Modes, describe_root, stability_sentence
from dynamics.quantities import Quantities, quantity
from dynamics.validation import ParameterError, non_negative, positive, to_rpm


#: API 684: a mode responds to a load near its frequency where 1/(2 zeta) reaches this.
AMPLIFICATION = 2.5

@dataclass(frozen=True, eq=False)
class CampbellTable(Quantities):
    """Tracked modes over speed (module docstring); every array carries its dims."""

    speed: np.ndarray = quantity("rad/s", "shaft speed", ("speed",))
    natural_frequency: np.ndarray = quantity(
        "Hz", "undamped natural frequency of the conservative model (nan: internal pole or a "
        "mode absent at that speed)", ("speed", "mode"))
    dominant_dof: np.ndarray = quantity("-", "coordinate with the largest share of the mode's "
                                        "kinetic energy, a y/z pair's shares together and the "
                                        "pair named by its y coordinate (xi: the film's "
                                        "internal pole)", ("speed", "mode"))
    orders: np.ndarray = quantity("1", "excitation orders, multiples of the shaft speed",
                                  ("order",))
    margin: float = quantity("1", "near-resonance margin, a fraction of the damped frequency")
    excitation_frequency: np.ndarray = quantity("Hz", "frequency of each order",
                                                ("speed", "order"))
    near_resonance: np.ndarray = quantity(
        "1", "API 684: |excitation - damped frequency| < margin * damped frequency, amplification "
             "factor >= 2.5, and a whirl the order excites (no backward mode at 1x)",
        ("speed", "order", "mode"))
    damped_frequency: np.ndarray = quantity("Hz", "damped natural frequency (0: no oscillation)",
                                            ("speed", "mode"))
    damping_ratio: np.ndarray = quantity("1", "damping ratio", ("speed", "mode"))
    amplification_factor: np.ndarray = quantity(
        "1", "API 684 amplification factor 1/(2 zeta) (inf: undamped)", ("speed", "mode"))
    log_decrement: np.ndarray = quantity("1", "logarithmic decrement (< 0: unstable; inf: no "
                                         "oscillation)", ("speed", "mode"))
    decay_rate: np.ndarray = quantity("1/s", "-Re lambda of the least stable root",
                                      ("speed", "mode"))
    eigenvalue: np.ndarray = quantity("1/s", "least stable state-space root of the mode",
                                      ("speed", "mode"))
    kind: np.ndarray = quantity("-", "oscillating, overdamped, creep, rigid body, statically "
                                "unstable, dynamically unstable ('' where absent)",
                                ("speed", "mode"))
    unstable: np.ndarray = quantity("1", "a root of the mode grows", ("speed", "mode"))
    internal_pole: np.ndarray = quantity("1", "the track is the film element's internal pole",
                                         ("mode",))
    tracking_mac: np.ndarray = quantity("1", "MAC of the mode's shape with the previous speed's "
                                        "(1 at the first speed)", ("speed", "mode"))
    whirl: np.ndarray | None = quantity("-", "whirl of the mode: forward, backward or none ('' "
                                        "where absent)", ("speed", "mode"), default=None)

    def __post_init__(self):
        if self.whirl is None:  # a file written before the whirl was recorded
            object.__setattr__(self, "whirl", np.where(self.kind == "", "", "none"))

    @property
    def speed_rpm(self) -> np.ndarray:
        """(speed,) r/min."""
        return to_rpm(self.speed)

    @property
    def stable(self) -> np.ndarray:
        """(speed,) bool: no mode grows at that speed."""
        return ~self.unstable.any(axis=1)

    def stability_messages(self) -> list[str]:
        """One line per speed: "stable at 800 r/min ..." or "statically unstable at 1200 r/min:
        ..." (the kinds and modes that grow), the sentence of `Modes.stability_message`."""
        lines = []
        for s, speed in enumerate(self.speed):
            growing = np.flatnonzero(self.unstable[s])
            described = [describe_root(f"mode {m + 1} ({self.dominant_dof[s, m]})",
                                       self.damped_frequency[s, m], self.log_decrement[s, m],
                                       self.damping_ratio[s, m], self.eigenvalue[s, m],
                                       str(self.whirl[s, m])) for m in growing]
            lines.append(stability_sentence(speed, [str(self.kind[s, m]) for m in growing],
                                            described, None))
        return lines

    def to_table(self) -> list[dict]:
        """One row per (speed, order, mode): speed (r/min), order, mode, dominant coordinate,
        natural, damped and excitation frequency (Hz), their ratio, near resonance."""
        rows = []
        for s, rpm in enumerate(self.speed_rpm):
            for o, order in enumerate(self.orders):
                for m in range(self.natural_frequency.shape[1]):
                    damped = self.damped_frequency[s, m]
                    ratio = (self.excitation_frequency[s, o] / damped if damped > 0 else math.nan)
                    rows.append({"speed_rpm": float(rpm), "order": float(order),
                                 "mode": m + 1, "dominant_dof": str(self.dominant_dof[s, m]),
                                 "natural_frequency_hz": float(self.natural_frequency[s, m]),
                                 "damped_frequency_hz": float(damped),
                                 "excitation_frequency_hz": float(self.excitation_frequency[s, o]),
                                 "frequency_ratio": float(ratio),
                                 "near_resonance": bool(self.near_resonance[s, o, m])})
        return rows

    def stability_table(self) -> list[dict]:
        """One row per (speed, mode), API 684 style: speed (r/min), mode, dominant coordinate,
        kind, whirl, damped frequency (Hz), damping ratio, log decrement, unstable."""
        return [{"speed_rpm": float(self.speed_rpm[s]), "mode": m + 1,
                 "dominant_dof": str(self.dominant_dof[s, m]), "kind": str(self.kind[s, m]),
                 "whirl": str(self.whirl[s, m]),
                 "damped_frequency_hz": float(self.damped_frequency[s, m]),
                 "damping_ratio": float(self.damping_ratio[s, m]),
                 "log_decrement": float(self.log_decrement[s, m]),
                 "unstable": bool(self.unstable[s, m])}
                for s in range(self.speed.size) for m in range(self.kind.shape[1])]

    def plot(self, ax=None, max_frequency: float | None = None, speed_unit: str = "rad/s"):
        """Campbell diagram (`dynamics.figures.campbell_diagram`) in the table's own speed unit
        by default; draws only the frequency panel into `ax` if given. Returns the frequency
        axes (its ``.figure`` is the whole figure)."""
        from dynamics import figures

        if ax is not None:
            figures.draw_campbell(ax, self, max_frequency=max_frequency, speed_unit=speed_unit)
            return ax
        return figures.campbell_diagram(self, max_frequency=max_frequency,
                                        speed_unit=speed_unit).axes[0]


def track_modes(modes_per_speed, mass: np.ndarray):
    """Slot of every mode at every speed: (speed x slot) indices into each speed's modes (-1:
    absent) and the MAC of each step; slots are the first speed's rows (structural rows first,
    then the internal poles, extended if a later speed has more).

    The MAC compares the damped shapes (complex, mass-weighted, |aᴴ M b|² of unit shapes): a
    ring's forward and backward tilt whirl share one undamped shape pair, whose basis the
    eigensolver picks at will, but their damped shapes (y + i z and y − i z) are orthogonal."""
    from scipy.optimize import linear_sum_assignment  # here, not at the top: slow to import

    structural = max(int((~m.internal_pole).sum()) for m in modes_per_speed)
    internal = max(int(m.internal_pole.sum()) for m in modes_per_speed)
    slots = structural + internal
    index = np.full((len(modes_per_speed), slots), -1, dtype=int)
    mac = np.full((len(modes_per_speed), slots), np.nan)
    previous = None  # slot -> shape (mass-normalised), last seen
    for s, modes in enumerate(modes_per_speed):
        rows = np.flatnonzero(~modes.internal_pole)
        poles = np.flatnonzero(modes.internal_pole)
        index[s, structural:structural + poles.size] = poles
        mac[s, structural:structural + poles.size] = 1.0
        if previous is None:
            index[s, :rows.size] = rows
            mac[s, :rows.size] = 1.0
            previous = {slot: _unit(modes.damped_shapes[:, row], mass)
                        for slot, row in enumerate(rows)}
            continue
        known = sorted(previous)
        reference = np.column_stack([previous[slot] for slot in known])
        candidates = np.column_stack([_unit(modes.damped_shapes[:, row], mass) for row in rows])
        score = np.abs(reference.conj().T @ mass @ candidates) ** 2  # (known, rows)
        slot_of, row_of = linear_sum_assignment(-score)
        placed = set()
        for a, b in zip(slot_of, row_of):
            index[s, known[a]] = rows[b]
            mac[s, known[a]] = score[a, b]
            previous[known[a]] = candidates[:, b]
            placed.add(b)
        free = [slot for slot in range(structural) if slot not in previous]
        for b in (b for b in range(rows.size) if b not in placed):
            slot = free.pop(0)
            index[s, slot] = rows[b]
            mac[s, slot] = np.nan
            previous[slot] = candidates[:, b]
    _order_repeated_roots(index, mac, modes_per_speed, structural)
    return index, mac


def _unit(shape: np.ndarray, mass: np.ndarray) -> np.ndarray:
    """``shape`` scaled to xᴴ M x = 1 (a zero shape as it is)."""
    norm = math.sqrt(max(float(np.real(shape.conj() @ mass @ shape)), 0.0))
    return shape / norm if norm > 0.0 else shape


#: Two rows whose undamped frequencies differ by less than this, relative, are one repeated root.
REPEATED = 1e-6


def _order_repeated_roots(index, mac, modes_per_speed, structural) -> None:
    """Number the slots of a repeated root at the first speed (e.g. the two tilts of a ring at
    rest) by their frequencies where speed splits them, lower first, in place: the eigensolver
    returns any basis of a repeated root's space, so that numbering is otherwise round-off's.
    ``index`` and ``mac`` as ``track_modes`` returns them."""
    def frequencies(field):
        values = np.full(index.shape, np.nan)
        for s, modes in enumerate(modes_per_speed):
            present = index[s] >= 0
            values[s, present] = getattr(modes, field)[index[s, present]]
        return values

    undamped, damped = frequencies("undamped_frequency"), frequencies("damped_frequency")
    for a in range(structural - 1):
        b = a + 1
        scale = max(undamped[0, a], undamped[0, b])
        if not scale > 0.0 or abs(undamped[0, a] - undamped[0, b]) > REPEATED * scale:
            continue
        apart = np.flatnonzero(np.abs(damped[:, a] - damped[:, b]) > REPEATED * scale)
        if apart.size and damped[apart[0], a] > damped[apart[0], b]:
            index[:, [a, b]] = index[:, [b, a]]
            mac[:, [a, b]] = mac[:, [b, a]]


def campbell_from_modes(speeds_rad_s, modes_per_speed: list[Modes], mass: np.ndarray, orders,
                        margin: float) -> CampbellTable:
    """Campbell and stability table of the modes of each of `speeds_rad_s` (rad/s, >= 0; one
    `Modes` per speed, all of the same coordinates, e.g. `natural_modes` of each speed's model)
    with the mass matrix `mass` they share, for the excitation `orders` (> 0) with the relative
    `margin` (0 < margin < 1)."""
    speeds = np.array([non_negative("speeds_rad_s", s) for s in np.ravel(speeds_rad_s)])
    orders = np.array([positive("orders", k) for k in np.ravel(orders)])
    margin = positive("margin", margin)
    if margin >= 1.0:
        raise ParameterError(f"margin must be < 1 (a fraction of the natural frequency), got "
                             f"{margin!r}", "margin", margin)
    modes_per_speed = list(modes_per_speed)
    if len(speeds) == 0 or len(modes_per_speed) != len(speeds):
        raise ParameterError(f"modes_per_speed must hold the Modes of one model per speed: "
                             f"{len(modes_per_speed)} for {len(speeds)} speeds",
                             "modes_per_speed", modes_per_speed)
    if not all(isinstance(m, Modes) for m in modes_per_speed) or len(
            {tuple(m.dof) for m in modes_per_speed}) != 1:
        raise ParameterError("modes_per_speed must all be Modes of the same coordinates",
                             "modes_per_speed", modes_per_speed)
    mass = np.asarray(mass, dtype=float)
    n = len(modes_per_speed[0].dof)
    if mass.shape != (n, n):
        raise ParameterError(f"mass must be {n}x{n} for {n} coordinates, got shape {mass.shape}",
                             "mass", mass)
    index, mac = track_modes(modes_per_speed, mass)
    present = index >= 0

    def gather(field, fill, dtype=None):
        out = np.full(index.shape, fill, dtype=dtype)
        for s, modes in enumerate(modes_per_speed):
            values = np.asarray(getattr(modes, field))
            out[s, present[s]] = values[index[s, present[s]]]
        return out

    damped = gather("damped_frequency", np.nan)
    eigenvalue = np.full(index.shape, np.nan, dtype=complex)
    for s, modes in enumerate(modes_per_speed):
        eigenvalue[s, present[s]] = modes.eigenvalues[index[s, present[s]], 0]
    internal = np.zeros(index.shape[1], dtype=bool)
    for s, modes in enumerate(modes_per_speed):
        internal[present[s]] |= modes.internal_pole[index[s, present[s]]]
    excitation = speeds[:, None] * orders[None, :] / (2 * np.pi)
    zeta = gather("damping_ratio", np.nan)
    whirl = gather("whirl", "", dtype=object).astype(str)
    with np.errstate(invalid="ignore", divide="ignore"):
        amplification = np.where(zeta > 0, 1.0 / (2.0 * zeta), np.inf)
        responds = (damped > 0) & (amplification >= AMPLIFICATION) & ~internal[None, :]
        excitable = ~((orders[None, :, None] == 1) & (whirl[:, None, :] == "backward"))
        near = (responds[:, None, :] & excitable
                & (np.abs(excitation[:, :, None] - damped[:, None, :]) < margin * damped[:, None, :]))
    return CampbellTable(
        speed=speeds, natural_frequency=gather("undamped_frequency", np.nan),
        dominant_dof=gather("dominant_dof", "", dtype=object).astype(str), orders=orders,
        margin=float(margin), excitation_frequency=excitation, near_resonance=near,
        damped_frequency=damped, damping_ratio=zeta, amplification_factor=amplification,
        log_decrement=gather("log_decrement", np.nan), decay_rate=gather("decay_rate", np.nan),
        eigenvalue=eigenvalue, kind=gather("kind", "", dtype=object).astype(str),
        unstable=gather("unstable", False, dtype=bool), internal_pole=internal,
        tracking_mac=mac, whirl=whirl)
