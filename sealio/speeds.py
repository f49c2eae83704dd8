"""Shaft speeds at the user's edge: rpm (the config, file names, study tables) to rad/s (inside
every package), and the speed as it appears in file names."""

from __future__ import annotations

import math

import numpy as np


def speed_rad_s(rpm) -> float:
    """Angular speed (rad/s) of a shaft speed in rpm: omega = 2 pi n / 60."""
    if isinstance(rpm, (bool, np.bool_)) or not isinstance(rpm, (int, float, np.integer,
                                                                  np.floating)) \
            or not math.isfinite(rpm):
        raise ValueError(f"rpm must be a finite number, got {rpm!r}")
    return 2.0 * math.pi * rpm / 60.0


def speed_label(rpm) -> str:
    """The speed as it appears in file names: 1200 and 1200.0 -> '1200', 1200.5 -> '1200.5'."""
    speed_rad_s(rpm)
    return str(int(rpm)) if float(rpm).is_integer() else repr(float(rpm))
