"""Campbell table: natural frequencies against shaft speed beside the excitation orders, and the
speeds where an excitation comes close to a natural frequency.

An order k excites at f = k * speed / (2 pi). Near resonance at a speed means
|f_exc - f_n| < margin * f_n for some natural frequency f_n of that speed's model (each speed has
its own film, so its own k_nx3 and its own frequencies). Modes are numbered by ascending
frequency at each speed; they are not tracked across speeds (a crossing swaps numbers).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from dynamics.modes import natural_modes
from dynamics.validation import non_negative, positive


@dataclass(frozen=True)
class CampbellTable:
    """``speed`` (speed,) rad/s; ``natural_frequency`` (speed x mode) Hz, undamped;
    ``dominant_dof`` (speed x mode) coordinate names; ``orders`` (order,) multiples of the speed;
    ``margin`` (1); ``excitation_frequency`` (speed x order) Hz; ``near_resonance``
    (speed x order x mode) bool: |excitation - natural| < margin * natural."""

    speed: np.ndarray
    natural_frequency: np.ndarray
    dominant_dof: tuple[tuple[str, ...], ...]
    orders: np.ndarray
    margin: float
    excitation_frequency: np.ndarray
    near_resonance: np.ndarray

    units: ClassVar[dict] = {"speed": "rad/s", "natural_frequency": "Hz", "orders": "1",
                             "margin": "1", "excitation_frequency": "Hz", "near_resonance": "1"}

    def to_table(self) -> list[dict]:
        """One row per (speed, order, mode) with the excitation / natural frequency ratio."""
        rows = []
        for s, speed in enumerate(self.speed):
            for o, order in enumerate(self.orders):
                for m, natural in enumerate(self.natural_frequency[s]):
                    rows.append({"speed_rad_s": float(speed), "order": float(order),
                                 "mode": m + 1, "dominant_dof": self.dominant_dof[s][m],
                                 "natural_frequency_hz": float(natural),
                                 "excitation_frequency_hz": float(self.excitation_frequency[s, o]),
                                 "frequency_ratio": float(self.excitation_frequency[s, o] / natural),
                                 "near_resonance": bool(self.near_resonance[s, o, m])})
        return rows

    def plot(self, ax=None, max_frequency: float | None = None):
        """Campbell diagram: natural frequencies (markers) and order lines against speed, flagged
        speeds circled in red; `max_frequency` (Hz) crops the frequency axis. Returns the axes."""
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(7, 5))
        for m in range(self.natural_frequency.shape[1]):
            ax.plot(self.speed, self.natural_frequency[:, m], "o-", color="0.4", markersize=3)
        speed_line = np.linspace(0.0, self.speed.max(), 50)
        for order in self.orders:
            ax.plot(speed_line, order * speed_line / (2 * np.pi), "--", label=f"{order:g}x")
        flagged_speed, _, flagged_mode = np.nonzero(self.near_resonance)
        ax.plot(self.speed[flagged_speed], self.natural_frequency[flagged_speed, flagged_mode],
                "o", markerfacecolor="none", markeredgecolor="red", markersize=10,
                label=f"within {self.margin:.0%}")
        ax.set_xlabel("shaft speed (rad/s)")
        ax.set_ylabel("frequency (Hz)")
        if max_frequency is not None:
            ax.set_ylim(0.0, max_frequency)
        ax.legend()
        return ax


def campbell(speeds_rad_s, models_per_speed, orders, margin: float) -> CampbellTable:
    """Campbell table of the `models_per_speed` (one `LinearModel` per entry of `speeds_rad_s`,
    rad/s, >= 0) for the excitation `orders` (> 0) with the relative `margin` (0 < margin < 1)."""
    speeds = np.array([non_negative("speeds_rad_s", s) for s in np.ravel(speeds_rad_s)])
    orders = np.array([positive("orders", k) for k in np.ravel(orders)])
    margin = positive("margin", margin)
    if margin >= 1.0:
        raise ValueError(f"margin must be < 1 (a fraction of the natural frequency), got {margin!r}")
    models = list(models_per_speed)
    if len(speeds) == 0 or len(models) != len(speeds):
        raise ValueError(f"models_per_speed must hold one model per speed: {len(models)} models "
                         f"for {len(speeds)} speeds")
    modes = [natural_modes(model) for model in models]
    if len({len(m.undamped_frequency) for m in modes}) != 1:
        raise ValueError("models_per_speed must all have the same coordinates")
    natural = np.array([m.undamped_frequency for m in modes])
    excitation = speeds[:, None] * orders[None, :] / (2 * np.pi)
    near = np.abs(excitation[:, :, None] - natural[:, None, :]) < margin * natural[:, None, :]
    return CampbellTable(speed=speeds, natural_frequency=natural,
                         dominant_dof=tuple(m.dominant_dof for m in modes), orders=orders,
                         margin=margin, excitation_frequency=excitation, near_resonance=near)
