"""Physics checks of a config that neither the JSON schema nor the packages' dataclasses make.

A schema bounds one value at a time and lets NaN through (every comparison with NaN is false);
the radius order and the closing gap are `fem.FaceGeometry`'s checks. What is left: finiteness
everywhere, samples that resolve the fastest load at the highest speed (a relation between
sections), and an external mesh file that exists. Each raises a ConfigError naming the key and
the value.
"""

from __future__ import annotations

import math
from pathlib import Path

from sealio.errors import ConfigError, key_path
from sealio.inputs import speed_rad_s


def check_finite(value, path=()) -> None:
    """Every number in the (nested) config is finite: no NaN (YAML `.nan`) and no infinity."""
    if isinstance(value, dict):
        for key, item in value.items():
            check_finite(item, (*path, key))
    elif isinstance(value, list):
        for index, item in enumerate(value):
            check_finite(item, (*path, index))
    elif isinstance(value, float) and not math.isfinite(value):
        raise ConfigError(key_path(path), value, "must be a finite number")


def check_sample_rate(cfg: dict, loads) -> None:
    """dynamics.sample_rate at least twice the highest load frequency at the highest speed."""
    sample_rate = cfg["dynamics"]["sample_rate"]
    top_rpm = max(cfg["speeds_rpm"])
    fastest = max(loads, key=lambda load: load.frequency(speed_rad_s(top_rpm)), default=None)
    if fastest is None:
        return
    frequency = fastest.frequency(speed_rad_s(top_rpm))
    if sample_rate < 2.0 * frequency:
        raise ConfigError(
            "dynamics.sample_rate",
            sample_rate,
            f"below twice the highest load frequency: load {fastest.name!r} (order "
            f"{fastest.order:g}) at {top_rpm} rpm is {frequency:.6g} Hz, so at least "
            f"{2.0 * frequency:.6g} Hz is needed",
        )


def check_mesh_file(cfg: dict) -> None:
    """mesh.file, when given, names an existing file."""
    path = cfg["mesh"].get("file")
    if path is not None and not Path(path).is_file():
        raise ConfigError("mesh.file", path, f"no such file (looked in {Path.cwd()})")
