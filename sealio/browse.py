"""``seal-results``: look into the result files from a terminal.

    seal-results results/example/film/800rpm.h5        the tree: shapes, dtypes, units, descriptions
    seal-results results/example/study.h5 --summary    the per-speed summary table
    seal-results results/example                       the same table (a study folder)
    seal-results results/example --markdown            the table as Markdown

A missing or unreadable file is a one-line message and exit code 2.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import h5py
import numpy as np

from sealio.hdf5 import read_dataset, read_provenance
from sealio.study_file import read_summary

#: Summary columns: (symbol, group, dataset) of the study file; the units shown beside each
#: symbol are the dataset's own (declared once, with the result field).
COLUMNS = (
    ("h0", "film", "gap"),
    ("W", "film", "load"),
    ("F_c", "film", "contact_load"),
    ("k_e", "film", "stiffness"),
    ("c_e", "film", "damping"),
    ("k_nx3", "film", "contact_stiffness_combined"),
    ("Q_in", "film", "leakage_inner"),
    ("Q_out", "film", "leakage_outer"),
    ("torque", "film", "friction_torque"),
    ("cavitated", "film", "cavitation_fraction"),
    ("T_max", "film", "temperature_max"),
    ("heat", "film", "heat_generated"),
    ("F_open amp", "dynamics", "opening_force_amplitude"),
    ("steady amp", "dynamics", "steady_opening_force_amplitude"),
)
#: How many of the lowest natural frequencies the summary shows.
LOWEST_MODES = 3


def _attribute(item, name: str) -> str:
    value = item.attrs.get(name, "")
    return value.decode() if isinstance(value, bytes) else str(value)


def _describe(name: str, dataset: h5py.Dataset) -> str:
    units = _attribute(dataset, "units")
    if dataset.ndim == 0:
        value = read_dataset(dataset)
        shown = f"= {value:.6g}" if isinstance(value, float) else f"= {value}"
    elif dataset.is_scale:
        shown = f"({name.rsplit('/', 1)[-1]}={dataset.shape[0]}) scale"
    else:
        # a file written elsewhere may have axes without a scale: "?"
        dims = [dataset.dims[axis][0].name.rsplit("/", 1)[-1] if len(dataset.dims[axis]) else "?"
                for axis in range(dataset.ndim)]
        sizes = zip(dims, dataset.shape, strict=True)
        shown = "(" + ", ".join(f"{dim}={length}" for dim, length in sizes) + ")"
    dtype = "str" if h5py.check_string_dtype(dataset.dtype) is not None else str(dataset.dtype)
    return f"{name:<46} {shown:<28} {dtype:<8} [{units}]  {_attribute(dataset, 'description')}"


def _tree_lines(group: h5py.Group, prefix: str = "/") -> list[str]:
    lines, groups = [], []
    for name in group:
        link = group.get(name, getlink=True)
        if isinstance(link, h5py.ExternalLink):
            target = f"{link.filename}:{link.path}"
            lines.append(f"  {prefix + name:<46} -> {target}  (external link, not followed)")
            continue
        item = group[name]
        if isinstance(item, h5py.Group):
            groups.append((name, item))
        else:
            lines.append("  " + _describe(prefix + name, item))
    for name, item in groups:
        description = _attribute(item, "description")
        lines.append(f"{prefix}{name}/" + (f"  {description}" if description else ""))
        lines.extend(_tree_lines(item, f"{prefix}{name}/"))
    return lines


def tree(path) -> str:
    """The tree of an HDF5 result file: provenance, then every dataset with its shape (named
    dimensions) or scalar value, dtype, units and description."""
    with h5py.File(path, "r") as h5file:
        meta = read_provenance(h5file)
        config = str(h5file.attrs.get("config", ""))
        revision = meta.get("git_revision", "?")[:12]
        lines = [
            str(path),
            f"  sealdyn {meta.get('sealdyn_version', '?')}, git {revision}, "
            f"created {meta.get('created_utc', '?')}",
            "  config: " + (config if len(config) <= 100 else config[:97] + "..."),
            "/",
            *_tree_lines(h5file),
        ]
    return "\n".join(lines)


def summary_table(path, style: str = "text") -> str:
    """The per-speed table of a study file (or of the study.h5 in a study folder).

    Columns: speed (rpm), gap, film and asperity load, k_e, c_e, k_nx3, leakages, friction
    torque, cavitated fraction, opening-force amplitude from rest and steady, the lowest natural
    frequencies; then a line per stability finding of the speeds and of the map (``stability
    notes``). style: "text" (aligned columns) or "markdown".
    """
    if style not in ("text", "markdown"):
        raise ValueError(f"style must be 'text' or 'markdown', got {style!r}")
    path = Path(path)
    summary = read_summary(path / "study.h5" if path.is_dir() else path)
    units = summary["units"]
    headers = ["speed [rpm]",
               *(f"{symbol} [{units[f'{group}/{name}']}]" for symbol, group, name in COLUMNS),
               f"lowest f_n [{units['dynamics/natural_frequency']}]"]
    rows = []
    for index, rpm in enumerate(summary["speed_rpm"]):
        frequencies = np.asarray(summary["dynamics"]["natural_frequency"][index])[:LOWEST_MODES]
        rows.append([
            f"{rpm:g}",
            *(f"{summary[group][name][index]:.4g}" for _, group, name in COLUMNS),
            ", ".join(f"{f:.1f}" for f in frequencies),
        ])
    notes = "".join(f"{'- ' if style == 'markdown' else ''}{note}\n"
                    for note in stability_notes(summary))
    if style == "markdown":
        lines = ["| " + " | ".join(headers) + " |", "|" + "|".join("---" for _ in headers) + "|"]
        lines += ["| " + " | ".join(row) + " |" for row in rows]
        return "\n".join(lines) + "\n\n" + notes
    widths = [max(len(cell) for cell in column) for column in zip(headers, *rows, strict=True)]
    lines = ["  ".join(cell.rjust(width) for cell, width in zip(row, widths, strict=True))
             for row in (headers, *rows)]
    return "\n".join(lines) + "\n\n" + notes


def _least_damped(campbell: dict, name: str, structural: np.ndarray):
    """(speed index, mode index, its log decrement as text) of the least damped oscillating
    structural mode in the log decrements ``campbell[name]``; None if no mode oscillates."""
    delta = np.where((np.atleast_2d(campbell["damped_frequency"]) > 0) & structural,
                     np.atleast_2d(campbell[name]), np.nan)
    if not np.isfinite(delta).any():
        return None
    s, m = np.unravel_index(np.nanargmin(delta), delta.shape)
    return s, m, f"{delta[s, m]:.3g}" + (" (undamped)" if delta[s, m] == 0 else "")


def _without_modal_damping(campbell: dict, structural: np.ndarray, rpm: np.ndarray) -> list[str]:
    """The map's margin without the assumed modal damping (dynamics.damping_ratio 0), where the
    study file holds it."""
    if "log_decrement_no_modal_damping" not in campbell:
        return []
    found = _least_damped(campbell, "log_decrement_no_modal_damping", structural)
    if found is None:
        return []
    s, m, lowest = found
    onset = float(campbell["stability_onset_speed_no_modal_damping"])
    where = "no onset on the map" if np.isnan(onset) else f"onset at {onset:.5g} r/min"
    return [f"without the assumed modal damping (dynamics.damping_ratio 0): lowest log "
            f"decrement {lowest}, mode {m + 1} "
            f"({np.atleast_2d(campbell['dominant_dof'])[s, m]}) at {rpm[s]:g} r/min; {where}"]


def stability_notes(summary: dict) -> list[str]:
    """What the study says about stability: every speed whose model is unstable ("statically
    unstable at 1200 r/min: ..."), and over the map its unstable speeds by kind or, if none,
    the lowest log decrement of an oscillating mode and where; the stability onset between map
    speeds; with tilt the relative misalignment, its ratio to the runout and where the tilted
    faces would touch."""
    notes = [str(verdict) for verdict in np.atleast_1d(summary["dynamics"]["stability"])
             if not str(verdict).startswith("stable")]
    campbell = summary["campbell"]
    rpm = np.atleast_1d(campbell["speed"])
    unstable = np.atleast_2d(campbell["unstable"]).astype(bool)
    span = f"{rpm.min():g}-{rpm.max():g} r/min, {rpm.size} speeds"
    for kind in ("statically unstable", "dynamically unstable"):
        where = rpm[(unstable & (np.atleast_2d(campbell["kind"]) == kind)).any(axis=1)]
        if where.size:
            notes.append(f"map ({span}): {kind} at {', '.join(f'{n:g}' for n in where)} r/min")
    if not unstable.any():
        # the film's internal poles (its memory) are no margin of the rotor's while stable
        # (here nothing is unstable: the branch is the stable map's)
        structural = ~np.atleast_1d(campbell["internal_pole"]).astype(bool)[None, :]
        found = _least_damped(campbell, "log_decrement", structural)
        if found is not None:
            s, m, lowest = found
            frequency = np.atleast_2d(campbell["damped_frequency"])[s, m]
            notes.append(f"map ({span}): stable; lowest log decrement {lowest}, mode {m + 1} "
                         f"({np.atleast_2d(campbell['dominant_dof'])[s, m]}) at "
                         f"{frequency:.4g} Hz, {rpm[s]:g} r/min")
            notes.extend(_without_modal_damping(campbell, structural, rpm))
        else:
            notes.append(f"map ({span}): stable; no oscillating mode")
    onset = campbell.get("stability_onset_speed")
    if onset is not None and np.isfinite(onset):
        end = float(campbell.get("stability_window_end_speed", math.nan))
        notes.append(f"stability onset (root bracketing between map speeds): {float(onset):.5g} "
                     f"r/min, {campbell['stability_onset_whirl']} whirl of "
                     f"{campbell['stability_onset_dominant_dof']} at "
                     f"{float(campbell['stability_onset_damped_frequency']):.4g} Hz"
                     + (f", stable again from {end:.5g} r/min" if np.isfinite(end) else ""))
    harmonic = summary["harmonic"]
    if "misalignment_ratio" in harmonic:
        ratio = np.atleast_1d(harmonic["misalignment_ratio"])
        amplitude = np.atleast_1d(harmonic["misalignment_amplitude"])
        notes.append(f"relative misalignment {np.nanmin(amplitude):.3g}-{np.nanmax(amplitude):.3g} "
                     f"rad over the map, {np.nanmin(ratio):.3g}-{np.nanmax(ratio):.3g} x the runout")
        gap = np.atleast_1d(harmonic["tilted_minimum_gap"])
        if np.any(gap <= 0):
            notes.append("the tilted faces would touch (minimum gap - r_o x misalignment <= 0) at "
                         f"{', '.join(f'{n:g}' for n in rpm[gap <= 0])} r/min: the linear film "
                         "does not hold there")
    return notes


def main(argv=None) -> int:
    """The `seal-results` command; returns the exit code (0, or 2 for a bad path or file)."""
    parser = argparse.ArgumentParser(
        prog="seal-results",
        description="Show the tree of a seal result file (HDF5), or the per-speed summary of a study.",
    )
    parser.add_argument("path", help="a result file (.h5), or a study folder for its summary")
    parser.add_argument("--summary", action="store_true", help="the per-speed table of a study")
    parser.add_argument("--markdown", action="store_true", help="the summary table as Markdown")
    args = parser.parse_args(argv)
    path = Path(args.path)
    summary = args.summary or args.markdown or path.is_dir()
    target = path / "study.h5" if path.is_dir() else path
    if not target.is_file():
        print(f"seal-results: no such file: {target}", file=sys.stderr)
        return 2
    if not h5py.is_hdf5(target):
        print(f"seal-results: not an HDF5 file: {target}", file=sys.stderr)
        return 2
    try:
        if summary:
            text = summary_table(target, "markdown" if args.markdown else "text")
        else:
            text = tree(target)
    except (OSError, ValueError) as error:
        print(f"seal-results: {error}", file=sys.stderr)
        return 2
    print(text, end="" if text.endswith("\n") else "\n")
    return 0
