"""Physics checks of a config that neither the JSON schema nor the packages' dataclasses make.

A schema bounds one value at a time and lets NaN through (every comparison with NaN is false);
the radius order and the closing gap are `fem.FaceGeometry`'s checks. What is left: finiteness
everywhere, whole speeds (they name files), samples that resolve the fastest load at the highest
speed (a relation between sections), a run of bounded size, an external mesh file that
exists, and no imposed axial k_nx3 under the tilt model. Each raises a ConfigError naming the key and
the value.
"""

from __future__ import annotations

import math
from pathlib import Path

from sealio.errors import ConfigError, key_path
from sealio.speeds import speed_rad_s
from sealio.sweep import map_speeds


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


#: Bounds on the size of a run, so that a typo (duration: 1.0e+6) stops at once instead of filling
#: the memory: samples of a time response (about 0.5 kB each in memory), cells of the face mesh.
MIN_SAMPLES = 8
MAX_SAMPLES = 2_000_000
MAX_MESH_CELLS = 500_000


def check_run_size(cfg: dict) -> None:
    """A time response of MIN_SAMPLES..MAX_SAMPLES samples and a face mesh of at most
    MAX_MESH_CELLS quadrilaterals (radial x circumferential)."""
    dynamics = cfg["dynamics"]
    samples = dynamics["duration"] * dynamics["sample_rate"]
    if not MIN_SAMPLES <= samples <= MAX_SAMPLES:
        raise ConfigError(
            "dynamics.duration", dynamics["duration"],
            f"gives {samples:.6g} samples at dynamics.sample_rate {dynamics['sample_rate']!r} Hz; "
            f"a run needs {MIN_SAMPLES} to {MAX_SAMPLES:.0e}")
    mesh = cfg["mesh"]
    cells = mesh["radial"] * mesh["circumferential"]
    if cells > MAX_MESH_CELLS:
        raise ConfigError(
            "mesh.circumferential", mesh["circumferential"],
            f"with mesh.radial {mesh['radial']} gives {cells} cells, more than {MAX_MESH_CELLS}")


#: Film solves a study may ask for (map speeds x sweep combinations): a typo in a range stops here.
MAX_MAP_POINTS = 50_000


def check_map_size(cfg: dict, combinations: int) -> None:
    """At most MAX_MAP_POINTS map speeds times sweep combinations; the error names the sweep
    when there is one, else the key the map speeds come from."""
    speeds = len(map_speeds(cfg))
    if speeds * combinations > MAX_MAP_POINTS:
        if combinations > 1:
            key, value = "sweep", cfg["sweep"]
        elif cfg["map"].get("speeds_rpm") is not None:
            key, value = "map.speeds_rpm", cfg["map"]["speeds_rpm"]
        else:
            key, value = "speeds_rpm", cfg["speeds_rpm"]
        raise ConfigError(key, value, f"{speeds} map speeds x {combinations} sweep combinations "
                          f"= {speeds * combinations} film solves, more than {MAX_MAP_POINTS}")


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


def check_whole_speeds(cfg: dict) -> None:
    """Every entry of speeds_rpm a whole number of rpm: it names the per-speed result files."""
    for index, speed in enumerate(cfg["speeds_rpm"]):
        if not float(speed).is_integer():
            raise ConfigError(f"speeds_rpm.{index}", speed,
                              "must be a whole number of rpm (it names the per-speed result files)")


def check_mesh_file(cfg: dict) -> None:
    """mesh.file, when given, names an existing file that holds a triangle or quadrilateral mesh
    of the face's annulus (every boundary vertex on one of its two circles)."""
    path = cfg["mesh"].get("file")
    if path is None:
        return
    if not Path(path).is_file():
        raise ConfigError("mesh.file", path, f"no such file (looked in {Path.cwd()})")
    from fem.export import read_mesh  # meshio: only when a mesh file is named
    from fem.film.mesh import boundary_circles

    try:
        boundary_circles(read_mesh(path), cfg["face"]["inner_radius"], cfg["face"]["outer_radius"])
    except Exception as error:  # meshio raises its own types for unreadable files
        reason = " ".join(str(error).split())
        raise ConfigError("mesh.file", path, f"not a mesh of the face: {reason}") from None


def check_film_element(cfg: dict) -> None:
    """The impedance element needs the films' impedance: dynamics.film_element impedance with
    impedance.enabled false would run the dynamics on K + iωC under the impedance's name."""
    if cfg["dynamics"].get("film_element") == "impedance" and not cfg["impedance"]["enabled"]:
        raise ConfigError("impedance.enabled", False,
                          "dynamics.film_element impedance needs the films' impedance: set "
                          "impedance.enabled true, or dynamics.film_element coefficients")


def check_tilt_overrides(cfg: dict) -> None:
    """No imposed axial k_nx3 with the tilt model: the paper's k_nx3 lumps film and contact into
    one axial spring, so it says nothing of the contact's share of the tilt rows, and the film's
    angular block would lose its contact in series (10x too stiff on the hertz_series face)."""
    dynamics = cfg["dynamics"]
    if dynamics.get("model") == "tilt" and dynamics.get("axial_film_stiffness") is not None:
        raise ConfigError("dynamics.axial_film_stiffness", dynamics["axial_film_stiffness"],
                          "an imposed k_nx3 is the paper's axial spring of film and contact "
                          "together; with dynamics.model tilt the film's 3x3 matrices and the "
                          "contact come from the film solve: set it to null, or use model paper")
