"""Shaft speeds at the user's edge: rpm (the config, file names, study tables) to rad/s (inside
every package) and back, and the speed as it appears in file names. The one place the
conversion is written."""

from __future__ import annotations

import math

import numpy as np


def to_rad_s(rpm):
    """rad/s of a speed or an array of speeds in rpm: omega = 2 pi n / 60 (a float for a
    scalar, else an array)."""
    value = 2.0 * math.pi * np.asarray(rpm, dtype=float) / 60.0
    return value.item() if value.ndim == 0 else value


def to_rpm(speed):
    """rpm of a speed or an array of speeds in rad/s: n = 30 omega / pi."""
    value = np.asarray(speed, dtype=float) * 30.0 / math.pi
    return value.item() if value.ndim == 0 else value


def speed_rad_s(rpm) -> float:
    """Angular speed (rad/s) of one shaft speed in rpm, which must be a finite number."""
    if isinstance(rpm, (bool, np.bool_)) or not isinstance(rpm, (int, float, np.integer,
                                                                  np.floating)) \
            or not math.isfinite(rpm):
        raise ValueError(f"rpm must be a finite number, got {rpm!r}")
    return to_rad_s(rpm)


def speed_label(rpm) -> str:
    """The speed as it appears in file names: 1200 and 1200.0 -> '1200', 1200.5 -> '1200.5'."""
    speed_rad_s(rpm)
    return str(int(rpm)) if float(rpm).is_integer() else repr(float(rpm))
