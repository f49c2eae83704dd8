"""The study file ``results/<study>/study.h5``: the results tabulated over speed (and the sweep).

Layout: each group has its own ``speed`` scale (rpm), since xarray shows a coordinate only from
the group's own scale::

    /film       every scalar of the film files over (speed): the speeds with full results
                (speeds_rpm), center_of_pressure (speed, coordinate), file (speed)
    /dynamics   every scalar of the dynamics files over (speed), the per-mode tables
                (speed, mode), file (speed)
    /operating  the operating curve over the map speeds: every film scalar (gap, leakage,
                friction torque, load share, k_e, c_e, ...) over (speed)
    /campbell   modes tracked over the map speeds: natural and damped frequency, damping ratio,
                log decrement, kind, whirl (forward / backward / none), unstable (speed, mode);
                excitation_frequency (speed, order), near_resonance (speed, order, mode), margin;
                stability_onset_speed (rpm, NaN if none on the map: root bracketing between the
                map speeds) with the frequency, whirl and dominant coordinate of that mode
    /harmonic   steady harmonic response over the map speeds: displacement_amplitude/_phase
                (speed, order, dof), opening_force_amplitude/_phase, internal_displacement_*
                (speed, order), stable (speed); with tilt relative_tilt_* (speed, order,
                tilt_axis), misalignment_amplitude, misalignment_ratio (to the runout) and
                tilted_minimum_gap (<= 0: the faces would touch) over (speed)
    /sweep      (with a sweep) one dimension per swept key, named after its last part, beside
                speed: the operating quantities, the lowest log decrement, stable, the steady
                opening-force amplitude over (<key>, ..., speed); the stability onset speed over
                (<key>, ...)
    /files/film/<n>rpm, /files/dynamics/<n>rpm   HDF5 external links to the per-speed files

The tables are self-contained: xarray does not follow external links. To open a per-speed file,
join its ``file`` entry to this file's folder::

    table = xarray.open_dataset("results/example/study.h5", group="film", engine="h5netcdf")
    film = xarray.open_dataset(Path("results/example") / str(table.file.sel(speed=1200).item()),
                               engine="h5netcdf")

(h5py follows the links: ``h5py.File("study.h5")["files/film/1200rpm/pressure"]``.)
"""

from __future__ import annotations

import contextlib
import math
import os
from pathlib import Path
from typing import NamedTuple

import h5py
import numpy as np

from fem import FilmResult
from sealio.hdf5 import (
    atomic_h5,
    declarations,
    provenance,
    read_dataset,
    read_group,
    read_provenance,
    write_array,
    write_declared,
    write_declared_values,
    write_scale,
)
from sealio.film_file import write_coefficient_scales
from sealio.map_file import STATE_ARRAYS
from sealio.speeds import speed_label, speed_rad_s, to_rpm

#: Dimensions, besides speed, that a tabulated dataset may have.
_TABLE_DIMS = ("coordinate", "mode")
#: Per-speed datasets not tabulated: the speed itself is the coordinate.
_SKIPPED = ("speed", "speed_rpm")
#: The groups of tables every study file has.
_GROUPS = ("film", "dynamics", "operating", "campbell", "harmonic")
#: The film scalars and map quantities a sweep tabulates: (name, where it comes from).
SWEPT = ("gap", "load", "contact_load", "contact_share", "stiffness", "damping",
         "contact_stiffness_combined", "leakage_inner", "friction_torque", "friction_coefficient",
         "cavitation_fraction", "gap_to_roughness", "temperature_max", "heat_generated")


class SweepAxis(NamedTuple):
    """One swept config key: its dotted path, the dimension name, its values and their units."""

    key: str
    name: str
    values: list
    units: str


def _dims(dataset: h5py.Dataset) -> tuple[str, ...]:
    return tuple(dataset.dims[axis][0].name.rsplit("/", 1)[-1] for axis in range(dataset.ndim))


def _tabulated(h5file: h5py.File) -> list[str]:
    """Names of the root datasets of a per-speed file that the study tabulates over speed."""
    return [
        name
        for name, item in h5file.items()
        if isinstance(item, h5py.Dataset)
        and not item.is_scale
        and name not in _SKIPPED
        and all(dim in _TABLE_DIMS for dim in _dims(item))
    ]


def _check_speed(path: Path, h5file: h5py.File, rpm) -> None:
    stored = float(h5file["speed"][()])
    if not math.isclose(stored, speed_rad_s(rpm), rel_tol=1e-9):
        raise ValueError(f"{path} holds speed {to_rpm(stored):.6g} rpm, "
                         f"but its entry in speeds_rpm is {rpm!r}")


def _copy_scale(group: h5py.Group, scale: h5py.Dataset, name: str) -> None:
    write_scale(group, name, read_dataset(scale), scale.attrs["units"], scale.attrs["description"])


def _write_table(group: h5py.Group, speeds_rpm, paths: list[Path], study_folder: Path) -> None:
    """Tabulate the datasets of the per-speed files `paths` over the speed scale of `group`."""
    with contextlib.ExitStack() as stack:
        files = [stack.enter_context(h5py.File(path, "r")) for path in paths]
        for h5file, path, rpm in zip(files, paths, speeds_rpm, strict=True):
            _check_speed(path, h5file, rpm)
        # the modes of a film element with memory number with its reduced order, which may
        # differ between speeds: the table runs to the longest, the rest padded (NaN, "")
        first = max(files, key=lambda h5file: h5file["mode"].size if "mode" in h5file else 0)
        for dim in _TABLE_DIMS:
            if dim in first:
                _copy_scale(group, first[dim], dim)
        for name in _tabulated(first):
            lacking = [str(path) for h5file, path in zip(files, paths, strict=True) if name not in h5file]
            if lacking:
                raise ValueError(f"{name!r} is in {paths[0]} but not in {', '.join(lacking)}")
            values = _stacked([np.asarray(read_dataset(h5file[name])) for h5file in files])
            attrs = first[name].attrs
            write_array(group, name, values, attrs["units"], attrs["description"],
                        ("speed", *_dims(first[name])))
    relative = [os.path.relpath(path.resolve(), study_folder) for path in paths]
    write_array(group, "file", relative, "-", "per-speed file, relative to the study file's folder",
                ("speed",))


def _stacked(values: list[np.ndarray]) -> np.ndarray:
    """The per-speed arrays stacked over speed, each padded at its end to the largest shape
    (NaN for numbers, "" for text)."""
    if len({value.shape for value in values}) == 1:
        return np.stack(values)
    shape = np.max([value.shape for value in values], axis=0)
    padded = []
    for value in values:
        width = [(0, int(n - m)) for n, m in zip(shape, value.shape)]
        if value.dtype.kind in "OUS":
            padded.append(np.pad(value.astype(str), width, constant_values=""))
        else:
            padded.append(np.pad(value.astype(complex if value.dtype.kind == "c" else float),
                                 width, constant_values=np.nan))
    return np.stack(padded)


def _write_operating(group: h5py.Group, operating: dict) -> None:
    declared = declarations(FilmResult)
    write_coefficient_scales(group)
    for name, values in operating.items():
        # the reduced elements' states (an order per speed) stay in the map files
        if name in declared and name not in STATE_ARRAYS:
            write_declared_values(group, name, values, declared[name], leading=("speed",))


def _write_campbell(group: h5py.Group, results) -> None:
    """The tracked modes, the onset and the margins without the assumed modal damping of a
    `sealio.stages.MapResults`."""
    table, onset = results.campbell, results.onset
    bare_table, bare_onset = results.campbell_no_modal_damping, results.onset_no_modal_damping
    write_scale(group, "order", table.orders, "1", "excitation order, multiple of the shaft speed")
    write_scale(group, "mode", np.arange(1, table.natural_frequency.shape[1] + 1), "1",
                "mode number, tracked over speed by its shape (MAC) from the first speed")
    for field in declarations(table):
        # the speed is the group's scale (rpm); the root is amplitude/phase-less: decay rate and
        # damped frequency say it
        if field not in ("speed", "orders", "eigenvalue"):
            write_declared(group, table, field)
    write_array(group, "stability_onset_speed", to_rpm(onset.speed), "rpm",
                "speed where the least stable mode's real part crosses zero, by root bracketing "
                "between the map speeds (NaN: none on the map)")
    for field in ("damped_frequency", "whirl", "dominant_dof", "unstable_from_start", "windows"):
        write_declared(group, onset, field, f"stability_onset_{field}")
    write_array(group, "stability_window_end_speed", to_rpm(onset.stable_again_speed), "rpm",
                "where the first unstable window ends, by root bracketing (NaN: unstable to the "
                "map's end, or no onset)")
    # the margins without the assumed modal damping (dynamics.damping_ratio 0), beside them
    write_array(group, "log_decrement_no_modal_damping", bare_table.log_decrement, "1",
                "log decrement of each tracked mode with dynamics.damping_ratio 0: the margin "
                "the explicit dampers and the film give, without the assumed modal damping",
                ("speed", "mode"))
    write_array(group, "stability_onset_speed_no_modal_damping", to_rpm(bare_onset.speed),
                "rpm", "stability_onset_speed with dynamics.damping_ratio 0 (NaN: none on the "
                "map)")


def _write_harmonic(group: h5py.Group, harmonic, tilted_minimum_gap) -> None:
    write_scale(group, "order", harmonic.order, "1", "load order, multiple of the shaft speed")
    write_scale(group, "dof", list(harmonic.dof), "-", "generalized coordinates")
    if harmonic.relative_tilt is not None:
        write_scale(group, "tilt_axis", ["y", "z"], "-", "axis of the relative tilt")
    for field in declarations(harmonic):
        if field not in ("speed", "order", "dof") and getattr(harmonic, field) is not None:
            write_declared(group, harmonic, field)
    if harmonic.relative_tilt is None:
        return
    write_array(group, "misalignment_amplitude", harmonic.misalignment_amplitude(), "rad",
                "relative misalignment: largest magnitude of the faces' relative tilt over a "
                "period (runout and initial misalignment)", ("speed",))
    write_array(group, "misalignment_ratio", harmonic.misalignment_ratio(), "1",
                "relative misalignment over the runout (nan: no runout)", ("speed",))
    write_array(group, "tilted_minimum_gap", tilted_minimum_gap, "m",
                "minimum gap less r_o x the relative misalignment (<= 0: the faces would touch; "
                "the linear film does not hold there)", ("speed",))


def _write_sweep(group: h5py.Group, axes: list[SweepAxis], grid: dict) -> None:
    """`grid`: index tuple (one index per axis) -> stages.MapResults."""
    group.attrs["description"] = "the map of every combination of the swept keys: " + ", ".join(
        f"{axis.name} = {axis.key}" for axis in axes)
    for axis in axes:
        write_scale(group, axis.name, axis.values, axis.units, f"swept config key {axis.key}")
    shape = tuple(len(axis.values) for axis in axes)
    dims = (*(axis.name for axis in axes), "speed")
    declared = declarations(FilmResult)

    def stacked(value_of):
        return np.array([value_of(grid[index]) for index in np.ndindex(shape)]).reshape(
            *shape, -1)

    for name in SWEPT:
        write_array(group, name, stacked(lambda results: results.operating[name]),
                    declared[name]["units"], declared[name]["description"], dims)
    write_array(group, "lowest_log_decrement", stacked(lambda results: results.lowest_log_decrement),
                "1", "smallest log decrement of the oscillating modes (negative: unstable)", dims)
    write_array(group, "stable", stacked(lambda results: results.campbell.stable), "1",
                "1: no mode grows at that speed", dims)
    write_array(group, "steady_opening_force_amplitude",
                stacked(lambda results: results.harmonic.steady_amplitude("opening_force")), "N",
                "steady opening-force fluctuation, half its peak-to-peak (harmonic response)",
                dims)
    write_array(group, "stability_onset_speed",
                stacked(lambda results: [to_rpm(results.onset.speed)]).reshape(shape), "rpm",
                "speed where the least stable mode's real part crosses zero, by root bracketing "
                "between the map speeds (NaN: none on the map)", dims[:-1])


def _write_links(group: h5py.Group, labels, paths: list[Path], study_folder: Path) -> None:
    for label, target in zip(labels, paths, strict=True):
        group[f"{label}rpm"] = h5py.ExternalLink(os.path.relpath(target.resolve(), study_folder), "/")


def write(path, speeds_rpm, film_files, dynamics_files, base, params: dict, sweep=None,
          source=None) -> None:
    """Write the study file atomically to `path`.

    speeds_rpm: the speeds with full results (rpm), in the order of `film_files` and
    `dynamics_files` (paths of the per-speed files, each checked against its speed); base: the
    `sealio.stages.MapResults` of the study's config over the map speeds; sweep: None, or
    (axes, grid): the `SweepAxis` list and index tuple -> MapResults of every combination;
    params: the config values used (`sealio.params.study_params(cfg)`), recorded as provenance
    with the git revision of the folder `source`.
    """
    speeds_rpm = list(speeds_rpm)
    film_files = [Path(p) for p in film_files]
    dynamics_files = [Path(p) for p in dynamics_files]
    if not speeds_rpm or not len(speeds_rpm) == len(film_files) == len(dynamics_files):
        raise ValueError(f"need one film and one dynamics file per speed: {len(speeds_rpm)} speeds, "
                         f"{len(film_files)} film files, {len(dynamics_files)} dynamics files")
    expected = [speed_rad_s(rpm) for rpm in base.speeds_rpm]
    if not np.allclose(base.campbell.speed, expected, rtol=1e-9, atol=0.0):
        raise ValueError(f"campbell speeds {list(base.campbell.speed)} rad/s are not the map "
                         f"speeds {list(base.speeds_rpm)} rpm")
    labels = [speed_label(rpm) for rpm in speeds_rpm]
    folder = Path(path).resolve().parent
    with atomic_h5(path) as h5file:
        h5file.attrs.update(provenance(params, source))
        groups = {name: h5file.create_group(name) for name in _GROUPS}
        for group in (h5file, groups["film"], groups["dynamics"]):
            write_scale(group, "speed", speeds_rpm, "rpm", "shaft speed")
        for name in ("operating", "campbell", "harmonic"):
            write_scale(groups[name], "speed", base.speeds_rpm, "rpm", "shaft speed of the map")
        _write_table(groups["film"], speeds_rpm, film_files, folder)
        _write_table(groups["dynamics"], speeds_rpm, dynamics_files, folder)
        _write_operating(groups["operating"], base.operating)
        _write_campbell(groups["campbell"], base)
        _write_harmonic(groups["harmonic"], base.harmonic, base.tilted_minimum_gap)
        if sweep is not None:
            group = h5file.create_group("sweep")
            write_scale(group, "speed", base.speeds_rpm, "rpm", "shaft speed of the map")
            _write_sweep(group, *sweep)
        links = h5file.create_group("files")
        links.attrs["description"] = (
            "external links to the per-speed files (relative paths); xarray does not follow them: "
            "open the file named in film/file or dynamics/file instead"
        )
        _write_links(links.create_group("film"), labels, film_files, folder)
        _write_links(links.create_group("dynamics"), labels, dynamics_files, folder)


def read_summary(path) -> dict:
    """The study tables: ``speed_rpm`` (array), one dict per group (name -> array over speed),
    ``units`` ("film/load" -> "N", ...) and ``provenance``. ValueError for a file that is not a
    study file."""
    with h5py.File(path, "r") as h5file:
        missing = [name for name in _GROUPS if name not in h5file]
        if missing:
            raise ValueError(f"{path} is not a study file: it lacks the group(s) {', '.join(missing)}")
        summary = {"speed_rpm": h5file["speed"][()], "units": {}, "provenance": read_provenance(h5file)}
        for name in (*_GROUPS, *(("sweep",) if "sweep" in h5file else ())):
            summary[name] = read_group(h5file[name])
            summary["units"].update({f"{name}/{key}": str(item.attrs["units"])
                                     for key, item in h5file[name].items()
                                     if isinstance(item, h5py.Dataset)})
    return summary
