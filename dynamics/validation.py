"""Input checks shared by the dynamics dataclasses: each raises a ValueError naming the parameter
and the offending value, so that a bad config stops before any matrix is assembled."""

from __future__ import annotations

import math


def _as_float(name: str, value) -> float:
    # bool is an int in Python; a True stiffness is a config typo, not a number. Text is refused
    # too (as fem does): "1e7" from a YAML file is the config reader's to convert, with its hint.
    if isinstance(value, (bool, str, bytes)):
        raise ValueError(f"{name} must be a number, got {value!r}")
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {value!r}") from None
    if not math.isfinite(number):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return number


def positive(name: str, value) -> float:
    """`value` as a float if it is finite and > 0, else ValueError naming `name`."""
    number = _as_float(name, value)
    if number <= 0.0:
        raise ValueError(f"{name} must be positive, got {value!r}")
    return number


def non_negative(name: str, value) -> float:
    """`value` as a float if it is finite and >= 0, else ValueError naming `name`."""
    number = _as_float(name, value)
    if number < 0.0:
        raise ValueError(f"{name} must be non-negative, got {value!r}")
    return number
