"""Input checks shared by the dynamics dataclasses and functions.

Every check raises a `ParameterError` (a ValueError) whose message names the parameter and the
offending value, and whose attributes carry them as data: ``error.parameter`` is the dataclass
field or argument name the message is about (e.g. ``"amplitude"`` for ``load 'F1': amplitude
must be finite``), ``error.value`` the value as given. The config layer maps ``parameter`` to a
config key; the message stays for people.
"""

from __future__ import annotations

import math


class ParameterError(ValueError):
    """A bad input value: `parameter` (field or argument name) and `value` (as given)."""

    def __init__(self, message: str, parameter: str, value=None):
        super().__init__(message)
        self.parameter = parameter
        self.value = value

    def __reduce__(self):  # picklable with its attributes (multiprocessing, Snakemake)
        return (type(self), (str(self), self.parameter, self.value))


def _as_float(name: str, value, parameter: str | None = None) -> float:
    """`value` as a finite float; `name` is the label in the message, `parameter` (default
    `name`) the field or argument name the error carries."""
    parameter = name if parameter is None else parameter
    # bool is an int in Python; a True stiffness is a config typo, not a number. Text is refused
    # too (as fem does): "1e7" from a YAML file is the config reader's to convert, with its hint.
    if isinstance(value, (bool, str, bytes)):
        raise ParameterError(f"{name} must be a number, got {value!r}", parameter, value)
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise ParameterError(f"{name} must be a number, got {value!r}", parameter, value) from None
    if not math.isfinite(number):
        raise ParameterError(f"{name} must be finite, got {value!r}", parameter, value)
    return number


finite = _as_float


def positive(name: str, value, parameter: str | None = None) -> float:
    """`value` as a float if it is finite and > 0, else ParameterError naming `name`."""
    number = _as_float(name, value, parameter)
    if number <= 0.0:
        raise ParameterError(f"{name} must be positive, got {value!r}",
                             name if parameter is None else parameter, value)
    return number


def non_negative(name: str, value, parameter: str | None = None) -> float:
    """`value` as a float if it is finite and >= 0, else ParameterError naming `name`."""
    number = _as_float(name, value, parameter)
    if number < 0.0:
        raise ParameterError(f"{name} must be non-negative, got {value!r}",
                             name if parameter is None else parameter, value)
    return number


def one_of(name: str, value, choices, parameter: str | None = None):
    """`value` if it is one of `choices`, else ParameterError naming `name` and the choices."""
    if isinstance(value, str) and value in choices:
        return value
    raise ParameterError(f"{name} must be one of {tuple(choices)}, got {value!r}",
                         name if parameter is None else parameter, value)


def to_rpm(speed):
    """r/min of a speed in rad/s (rpm is only for people: messages, tables, figures)."""
    return speed * 30.0 / math.pi
