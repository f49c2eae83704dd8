"""Fill the generated blocks of the README and the docs from the schema and the result files.

    snakemake -j2 && snakemake -j2 --configfile config/paper.yaml    # the two studies
    snakemake -j2 --configfile config/isothermal.yaml   # the default study held isothermal
    python docs/render.py                     # results/example, results/paper, results/isothermal
    python docs/render.py --check             # exit 1 if a doc is not what rendering gives

A block is the text between ``<!-- BEGIN name -->`` and ``<!-- END name -->`` in README.md or a
Markdown file of docs/; everything outside the markers is written by hand. Blocks whose source
files do not exist (a study not yet run) are left as they are, and say so. The figures the
README shows are copied from the default study into docs/figures/.
"""

from __future__ import annotations

import argparse
import copy
import re
import shutil
import sys
from pathlib import Path

import h5py
import numpy as np
import yaml

from sealio.browse import summary_table
from sealio.reference import config_reference, file_reference

DOCS = Path(__file__).resolve().parent
REPOSITORY = DOCS.parent
SCHEMA = REPOSITORY / "workflow" / "schemas" / "config.schema.yaml"
#: Figures of the default study the README shows.
FIGURES = ("pressure_1200rpm.png", "operating.png", "campbell.png", "stribeck.png")

#: The paper's reported results (its Figs. 6-11; physics notes section 3), per 800/1200/1600 r/min.
PAPER = {
    "opening-force fluctuation, half peak-to-peak (Fig. 6), N":
        ("20 / 25 / 30", "opening_force_amplitude", "steady_opening_force_amplitude", 1.0),
    "max axial displacement, rotating ring x2 (Fig. 7), µm":
        ("6 / 6.5 / 7", "max_axial_displacement_rotating_ring",
         "steady_axial_amplitude_rotating_ring", 1e6),
    "max axial displacement, stationary ring x1 (Fig. 8), µm":
        ("0.5 / 0.65 / 0.8", "max_axial_displacement_stationary_ring",
         "steady_axial_amplitude_stationary_ring", 1e6),
    "max radial displacement, shaft (Fig. 9), µm":
        ("27.5 / 52.5 / 83", "max_radial_displacement_shaft", "steady_radial_amplitude_shaft",
         1e6),
    "radial displacement, rotating ring (Fig. 10), µm":
        ("≈1.5 / ≈1.5 / —", "max_radial_displacement_rotating_ring",
         "steady_radial_amplitude_rotating_ring", 1e6),
}

#: Result files whose layout docs/results.md shows, relative to a study folder.
FILE_BLOCKS = {
    "film-file": "film/{rpm}rpm.h5",
    "dynamics-file": "dynamics/{rpm}rpm.h5",
    "shaft-file": "shaft.h5",
    "study-file": "study.h5",
}

_BLOCK = re.compile(r"(<!-- BEGIN (?P<name>[\w-]+) -->\n)(?P<body>.*?)(<!-- END (?P=name) -->)",
                    re.DOTALL)


def _first_speed(study: Path) -> str | None:
    films = sorted((study / "film").glob("*rpm.h5"))
    return films[0].name.removesuffix("rpm.h5") if films else None


def _per_speed(study: Path, name: str, scale: float) -> str:
    values = []
    for path in sorted((study / "dynamics").glob("*rpm.h5"), key=lambda p: int(p.name[:-6])):
        with h5py.File(path, "r") as file:
            values.append(f"{float(file[name][()]) * scale:.3g}")
    return " / ".join(values)


def paper_table(paper: Path) -> str:
    """The paper's figures beside the paper study's: maximum over the run from rest, and the
    steady (periodic) amplitude of the harmonic response."""
    lines = ["| quantity | paper 800 / 1200 / 1600 r/min | ours: max from rest | ours: steady |",
             "| --- | --- | --- | --- |"]
    for quantity, (reported, maximum, steady, scale) in PAPER.items():
        lines.append(f"| {quantity} | {reported} | {_per_speed(paper, maximum, scale)} | "
                     f"{_per_speed(paper, steady, scale)} |")
    peaks = []
    for path in sorted((paper / "dynamics").glob("*rpm.h5"), key=lambda p: int(p.name[:-6])):
        with h5py.File(path, "r") as file:
            peaks.append(", ".join(f"{f:.1f}" for f in np.atleast_1d(
                file["spectrum/peak_frequency"][()])))
    lines.append("| opening-force spectrum peaks (Fig. 11), Hz | 119.4, 293.5 / 144.3, 268.7, "
                 f"417.9 / 114.4, 343.3, 422.9, 457.7 | {' / '.join(peaks)} | |")
    return "\n".join(lines) + "\n"


#: Map speeds (rpm) the operating-curve table of the docs shows.
OPERATING_SPEEDS = (0, 100, 200, 400, 800, 1200, 1600, 2000, 3000)


def _operating_curve(study: Path, columns) -> dict[str, np.ndarray]:
    """The `operating` group of a study file: its speeds (rpm) and the datasets of `columns`."""
    with h5py.File(study / "study.h5", "r") as file:
        group = file["operating"]
        return {name: group[name][()] for name in ("speed", *(column[0] for column in columns))}


def _cell(name: str, value: float, scale: float, style: str) -> str:
    """One table value: a temperature (K) in °C, anything else times its scale."""
    value = value - 273.15 if name.startswith("temperature") else value * scale
    return f"{value:{style}}"


def _speed_table(study: Path, columns, speeds) -> str:
    """A Markdown table of the operating curve of `study` at those of `speeds` (rpm) on its map:
    `columns` of (dataset, header, scale, format)."""
    curve = _operating_curve(study, columns)
    rows = ["| speed [r/min] | " + " | ".join(header for _, header, _, _ in columns) + " |",
            "|" + "---|" * (len(columns) + 1)]
    for speed in speeds:
        hits = np.flatnonzero(np.isclose(curve["speed"], speed))
        if hits.size:
            rows.append(f"| {speed:g} | " + " | ".join(
                _cell(name, curve[name][hits[0]], scale, style)
                for name, _, scale, style in columns) + " |")
    return "\n".join(rows) + "\n"


#: The operating curve's columns: (dataset, header, scale, format).
OPERATING_COLUMNS = (("gap", "h0 [µm]", 1e6, ".3g"), ("gap_to_roughness", "h_min/σ_s", 1.0, ".3g"),
                     ("contact_share", "asperity share", 1.0, ".2g"),
                     ("leakage_inner", "leakage [mL/min]", 6.0e7, ".3g"),
                     ("friction_torque", "torque [N m]", 1.0, ".3g"),
                     ("friction_coefficient", "friction coeff.", 1.0, ".2g"),
                     ("stiffness", "k_e [N/m]", 1.0, ".3g"), ("damping", "c_e [N s/m]", 1.0, ".3g"))


def operating_table(study: Path) -> str:
    """The operating curve of a study at OPERATING_SPEEDS (those on its map)."""
    return _speed_table(study, OPERATING_COLUMNS, OPERATING_SPEEDS)


#: The speeds (rpm) and quantities of the isothermal-against-thermal table: (dataset, header,
#: scale, format); temperatures in °C.
THERMAL_SPEEDS = (800, 1200, 1600, 3000)
THERMAL_COLUMNS = (("gap", "h0 [µm]", 1e6, ".3g"),
                   ("leakage_inner", "leakage [mL/min]", 6.0e7, ".3g"),
                   ("friction_torque", "torque [N m]", 1.0, ".3g"),
                   ("stiffness", "k_e [N/m]", 1.0, ".3g"),
                   ("temperature_max", "T_max [°C]", 1.0, ".1f"))


def thermal_table(thermal: Path, isothermal: Path) -> str:
    """The operating curves of the isothermal and the thermal study side by side at
    THERMAL_SPEEDS: each quantity as isothermal / thermal."""
    return _side_by_side((isothermal, thermal), ("iso", "thermal"), THERMAL_COLUMNS,
                         THERMAL_SPEEDS)


#: The smooth-against-average-flow table: the thermal table's speeds, its quantities and the
#: friction coefficient.
ROUGHNESS_COLUMNS = (*THERMAL_COLUMNS[:4],
                     ("friction_coefficient", "friction coeff.", 1.0, ".3g"),
                     ("contact_share", "asperity share", 1.0, ".3g"))


def roughness_table(average: Path, smooth: Path) -> str:
    """The operating curves of the smooth-faced and the default (average flow) study side by side
    at THERMAL_SPEEDS: each quantity as smooth / average flow."""
    from fem.film.roughness import pressure_flow

    with h5py.File(average / "study.h5", "r") as file:
        rpm, H = file["operating"]["speed"][()], file["operating"]["film_parameter_min"][()]
    running = H[(rpm >= THERMAL_SPEEDS[0]) & np.isfinite(H)]
    low, high = float(running.min()), float(running.max())
    return (_side_by_side((smooth, average), ("smooth", "average"), ROUGHNESS_COLUMNS,
                          THERMAL_SPEEDS)
            + f"\n- h_min/σ of the average-flow film from {THERMAL_SPEEDS[0]:g} r/min up: "
              f"{low:.2f}–{high:.2f}, where Patir & Cheng's pressure flow factor is "
              f"{pressure_flow(low, 1.0):.2f}–{pressure_flow(high, 1.0):.2f}\n")


def _side_by_side(studies, labels, columns, speeds) -> str:
    """Two studies' operating curves at `speeds`: each quantity as first / second."""
    curves = [_operating_curve(study, columns) for study in studies]
    pair = " / ".join(labels)
    rows = ["| speed [r/min] | " + " | ".join(f"{header} {pair}" for _, header, _, _ in columns)
            + " |", "|" + "---|" * (len(columns) + 1)]
    for speed in speeds:
        hits = [np.flatnonzero(np.isclose(curve["speed"], speed)) for curve in curves]
        if all(hit.size for hit in hits):
            cells = [" / ".join(_cell(name, curve[name][hit[0]], scale, style)
                                for curve, hit in zip(curves, hits))
                     for name, _, scale, style in columns]
            rows.append(f"| {speed:g} | " + " | ".join(cells) + " |")
    return "\n".join(rows) + "\n"


#: The thermal study's heat balance and its film's two stiffnesses at THERMAL_SPEEDS.
HEAT_COLUMNS = (("temperature_mean", "T_mean [°C]", 1.0, ".1f"),
                ("heat_generated", "heat [W]", 1.0, ".4g"),
                ("heat_rotating_ring", "rotating ring [W]", 1.0, ".4g"),
                ("heat_stationary_ring", "stationary ring [W]", 1.0, ".4g"),
                ("heat_leakage", "leakage [W]", 1.0, ".2g"),
                ("coning_change", "coning change [rad]", 1.0, ".2e"),
                ("stiffness", "k_e frozen [N/m]", 1.0, ".3g"),
                ("quasi_static_stiffness", "k quasi-static [N/m]", 1.0, ".3g"))


def heat_table(study: Path) -> str:
    """The heat balance of a thermal study at THERMAL_SPEEDS (its operating group)."""
    return _speed_table(study, HEAT_COLUMNS, THERMAL_SPEEDS)


def resonance_note(study: Path) -> str:
    """Where the Campbell table of a study flags a near-resonance, mode by mode and order."""
    with h5py.File(study / "study.h5", "r") as file:
        group = file["campbell"]
        rpm, orders = group["speed"][()], np.atleast_1d(group["order"][()])
        near = group["near_resonance"][()].astype(bool)
        damped, dominant = group["damped_frequency"][()], group["dominant_dof"].asstr()[()]
        margin = float(group["margin"][()])
    lines = []
    for k, order in enumerate(orders):
        for mode in np.flatnonzero(near[:, k, :].any(axis=0)):
            # the mode's frequency where it is near: over the whole map it may sweep far
            flagged = near[:, k, mode]
            speeds, frequency = rpm[flagged], damped[flagged, mode]
            first = int(np.flatnonzero(flagged)[0])
            lines.append(f"- {order:g}× within {margin:.0%} of mode {mode + 1} "
                         f"({dominant[first, mode]}, {_span(frequency, '.1f')} Hz there) at "
                         f"{_span(speeds, 'g')} r/min ({speeds.size} map speed{'s' if speeds.size > 1 else ''})")
    return "\n".join(lines or ["- no near-resonance over the map"]) + "\n"


def _span(values: np.ndarray, spec: str) -> str:
    """"a–b" of the smallest and largest value, or "a" where they print alike."""
    low, high = format(float(np.nanmin(values)), spec), format(float(np.nanmax(values)), spec)
    return low if low == high else f"{low}–{high}"


def tilt_note(study: Path) -> str:
    """The rings' tilting modes over the map (frequencies and whirl at its first and last speed,
    the smallest log decrement), the stability onset or the margin, and the relative
    misalignment the runout leaves (the tilt model's study file)."""
    with h5py.File(study / "study.h5", "r") as file:
        campbell, harmonic = file["campbell"], file["harmonic"]
        if "whirl" not in campbell:
            return "- the study runs the paper model: no tilt\n"
        rpm = campbell["speed"][()]
        dominant, whirl = campbell["dominant_dof"].asstr()[()], campbell["whirl"].asstr()[()]
        damped, delta = campbell["damped_frequency"][()], campbell["log_decrement"][()]
        onset = float(campbell["stability_onset_speed"][()])
        misalignment = harmonic["misalignment_amplitude"][()]
        ratio, runout = harmonic["misalignment_ratio"][()], float(harmonic["runout"][()])
        clearance = harmonic["tilted_minimum_gap"][()]
    tilting = [m for m in range(dominant.shape[1])
               if any(name.startswith(("ay", "az")) for name in dominant[:, m])]
    rows = [f"| mode | dominant | f at {rpm[0]:g} / {rpm[-1]:g} r/min [Hz] | whirl at "
            f"{rpm[-1]:g} r/min | smallest log decrement |", "|---|---|---|---|---|"]
    for m in tilting:
        rows.append(f"| {m + 1} | {dominant[-1, m]} | {damped[0, m]:.1f} / {damped[-1, m]:.1f} | "
                    f"{whirl[-1, m]} | {np.nanmin(delta[:, m]):.3g} |")
    least = min(tilting, key=lambda m: np.nanmin(delta[:, m]))
    stability = (f"- stable over the whole map ({rpm[0]:g}–{rpm[-1]:g} r/min): no onset; the least "
                 f"damped tilting mode ({least + 1}, {dominant[-1, least]}) keeps a log decrement "
                 f"of {np.nanmin(delta[:, least]):.3g} or more" if np.isnan(onset) else
                 f"- stability onset at {onset:.0f} r/min (root bracketing between the map speeds)")
    return ("\n".join(rows) + "\n\n" + stability + "\n"
            f"- relative misalignment {np.nanmin(misalignment):.3g}–{np.nanmax(misalignment):.3g} rad "
            f"over the map for a runout of {runout:.3g} rad: at most {np.nanmax(ratio):.3g} × the "
            "runout (the flexibly mounted stator follows the rotating face's wobble)\n"
            f"- smallest gap of the tilted faces {np.nanmin(clearance) * 1e6:.3g} µm\n")


def _reduced(file: h5py.File):
    """Z_r(s) of a film file's reduced element."""
    K_inf, C = file["film_stiffness_high_frequency"][()], file["film_damping_matrix"][()]
    A, B, E = (file[name][()] for name in ("impedance_internal", "impedance_input",
                                           "impedance_output"))
    return lambda s: K_inf + s * C + E @ np.linalg.solve(s * np.eye(len(A)) - A, B)


def impedance_table(study: Path) -> str:
    """What the impedance changes, per detailed speed: the axial stiffness at rest, at 100 Hz
    and once the content no longer follows; where Im Z_F of the forward tilt whirl crosses 0
    (as a fraction of Ω) with the impedance and with K + iωC; Z_F at the runout's 1x."""
    from scipy.optimize import brentq

    from fem.film.impedance import forward_whirl as _forward

    rows = ["| speed [rpm] | k_e = Z_zz(0) [N/m] | Re Z_zz(100 Hz) [N/m] | K_inf,zz [N/m] | "
            "Im Z_F = 0 at ω/Ω: impedance / K + iωC | Z_F(iΩ) [N m/rad]: impedance / K + iΩC | "
            "states, error |", "|---|---|---|---|---|---|---|"]
    for path in sorted((study / "film").glob("*rpm.h5"), key=lambda p: int(p.stem[:-3])):
        with h5py.File(path, "r") as file:
            speed, K = float(file["speed"][()]), file["film_stiffness_matrix"][()]
            C = file["film_damping_matrix"][()]
            Z, order = _reduced(file), int(file["impedance_order"][()])
            error, K_inf = float(file["impedance_error"][()]), file["film_stiffness_high_frequency"][()]
        crossing = brentq(lambda w: _forward(Z(1j * w)).imag, 0.05 * speed, 0.95 * speed)
        frozen = _forward(K).imag / (-_forward(C).real) / speed  # K_F + iωC_F: Im = 0 there
        exact, coefficients = _forward(Z(1j * speed)), _forward(K + 1j * speed * C)
        rows.append(f"| {path.stem[:-3]} | {K[0, 0]:.3g} | {Z(2j * np.pi * 100.0)[0, 0].real:.3g} "
                    f"| {K_inf[0, 0]:.3g} | {crossing / speed:.3f} / {frozen:.2f} | "
                    f"{exact.real:.3g} {exact.imag:+.3g} i / {coefficients.real:.3g} "
                    f"{coefficients.imag:+.3g} i | {order}, {error:.2g} |")
    return "\n".join(rows) + "\n\n" + _misalignment_note(study)


def _misalignment_note(study: Path) -> str:
    """The runout's relative misalignment over the map with the impedance (the study file) and
    with K + iωC (the same map files, the dynamics again with dynamics.film_element
    coefficients), and the least damped structural mode of each."""
    from sealio import map_file, shaft_file, stages
    from sealio.hdf5 import read_provenance

    with h5py.File(study / "study.h5", "r") as file:
        cfg = read_provenance(file)["config"]  # the study job's keys: dynamics, shaft, map
    # the study's own map: its newest film folder (a changed film key leaves the old one)
    folder = max((study / "map").iterdir(), key=lambda path: path.stat().st_mtime)
    speeds, operating, rows = map_file.read(sorted(folder.glob("batch*.h5"),
                                                   key=lambda path: int(path.stem[5:])))
    shaft = shaft_file.model_stiffness(study / "shaft.h5")
    found = {}
    for element in ("impedance", "coefficients"):
        cfg["dynamics"]["film_element"] = element
        results = stages.map_dynamics(cfg, speeds, rows, operating, shaft)
        found[element] = (results.harmonic.misalignment_amplitude(),
                          np.nanmin(results.lowest_log_decrement))
    (exact, delta), (frozen, frozen_delta) = found["impedance"], found["coefficients"]
    return (f"- relative misalignment over the map ({speeds[0]:g}–{speeds[-1]:g} r/min): "
            f"{np.nanmin(exact):.3g}–{np.nanmax(exact):.3g} rad with the impedance, "
            f"{np.nanmin(frozen):.3g}–{np.nanmax(frozen):.3g} rad with K + iωC\n"
            f"- lowest log decrement of the structural modes: {delta:.3g} with the impedance, "
            f"{frozen_delta:.3g} with K + iωC\n")


#: The rings of the tilt model three ways (`ring_bodies_table`): the dynamics keys each changes.
RING_VARIANTS = (
    ("Table 4's polar inertias, I_t = I_p / 2 (a ring and seat that tilt together)",
     {"inertia_polar_rotating": 0.0154, "inertia_transverse_rotating": 0.0077,
      "inertia_transverse_stationary": 0.1283}),
    ("the rings' own bodies on a square shaft, the seat's dashpot standing still",
     {"shaft_slope": False, "mass_centre_offset_rotating": 0.0,
      "mount": {"rotating_damping_frame": "stationary"}}),
    ("the rings' own bodies, the seat on the shaft's slope, its dashpot turning (default)", {}),
)


def ring_bodies_table(study: Path) -> str:
    """The default study's map dynamics with the rings three ways (`RING_VARIANTS`) on the same
    map files: the least damped tilting mode (with and without the assumed modal damping; the
    map's modes are numbered alike in both), the map's lowest log decrement, the onset and the
    relative misalignment."""
    from sealio import map_file, shaft_file, stages
    from sealio.hdf5 import read_provenance

    with h5py.File(study / "study.h5", "r") as file:
        cfg = read_provenance(file)["config"]
    folder = max((study / "map").iterdir(), key=lambda path: path.stat().st_mtime)
    speeds, operating, films = map_file.read(sorted(folder.glob("batch*.h5"),
                                                    key=lambda path: int(path.stem[5:])))
    shaft = shaft_file.model_stiffness(study / "shaft.h5")
    rows = [f"| rings | least damped tilting mode (at {speeds[-1]:g} r/min) | its smallest log "
            "decrement, with / without the modal damping | lowest log decrement of the map | "
            "onset [r/min] | misalignment / runout |", "| --- | --- | --- | --- | --- | --- |"]
    for label, keys in RING_VARIANTS:
        variant = copy.deepcopy(cfg)
        mount = keys.get("mount", {})
        variant["dynamics"].update({key: value for key, value in keys.items() if key != "mount"})
        variant["dynamics"]["mount"].update(mount)
        results = stages.map_dynamics(variant, speeds, films, operating, shaft)
        table, bare = results.campbell, results.campbell_no_modal_damping
        tilting = [m for m in range(table.dominant_dof.shape[1])
                   if str(table.dominant_dof[-1, m]).startswith(("ay", "az"))
                   and not table.internal_pole[m]]
        least = min(tilting, key=lambda m: np.nanmin(table.log_decrement[:, m]))
        onset = results.onset.speed
        onset = "none" if np.isnan(onset) else f"{onset * 60 / (2 * np.pi):.0f}"
        rows.append(f"| {label} | {table.dominant_dof[-1, least]}, "
                    f"{table.damped_frequency[-1, least]:.1f} Hz {table.whirl[-1, least]} | "
                    f"{np.nanmin(table.log_decrement[:, least]):.3g} / "
                    f"{np.nanmin(bare.log_decrement[:, least]):.3g} | "
                    f"{np.nanmin(results.lowest_log_decrement):.3g} | {onset} | "
                    f"{np.nanmax(results.harmonic.misalignment_ratio()):.3g} |")
    return "\n".join(rows) + "\n"


def cavitation_table() -> str:
    """Reynolds (Swift–Stieber) against mass-conserving cavitation on the default face at its
    imposed 3.43 µm and 1200 r/min, isothermal at 0.03 Pa s, both on the default mesh (the JFO
    film on the polar grid)."""

    from sealio import stages
    from sealio.config import load_config

    base = yaml.safe_load((REPOSITORY / "config" / "config.yaml").read_text())
    rows = ["| cavitation model | W [N] | k_e [N/m] | leakage in / out [m³/s] | cavitated [1] | "
            "friction torque [N m] |", "| --- | --- | --- | --- | --- | --- |"]
    for model in ("reynolds", "jfo"):
        cfg = {**base, "fluid": {**base["fluid"], "cavitation_model": model,
                                 "viscosity_law": "constant"},
               "operating": {"gap": "imposed"},
               "thermal": {"model": "isothermal", "deformation": False}}
        cfg = load_config(cfg, SCHEMA)
        film = stages.film_at(cfg, stages.film_model(cfg), 1200)
        rows.append(f"| {model} | {film.load:.4g} | {film.stiffness:.3g} | "
                    f"{film.leakage_inner:.3g} / {film.leakage_outer:.3g} | "
                    f"{film.cavitation_fraction:.2f} | {film.friction_torque:.3g} |")
    return "\n".join(rows) + "\n"


def station_table() -> str:
    """The two readings of the shaft stations side by side (paper preset, Table 4)."""
    from dynamics import paper_parameters, paper_shaft, shaft_station_comparison, shaft_stiffness

    comparison = shaft_station_comparison(paper_parameters(), shaft_stiffness(paper_shaft()))
    rows = ["| reading | lowest radial modes [Hz] | static y3 / y1 / y2 under F2 [µm] |",
            "| --- | --- | --- |"]
    for r, name in enumerate(comparison.reading):
        frequencies = ", ".join(f"{f:.1f}" for f in comparison.radial_frequency[r][:3])
        rows.append(f"| {name} | {frequencies} | {comparison.static_y3[r] * 1e6:.3g} / "
                    f"{comparison.static_y1[r] * 1e6:.3g} / {comparison.static_y2[r] * 1e6:.3g} |")
    return "\n".join(rows) + "\n"


def _number(value: float) -> str:
    """A table value as the paper prints it: 7.92, 0.0154, 6.6e5."""
    if abs(value) < 1e4:
        return f"{value:g}"
    mantissa, exponent = f"{value:.6e}".split("e")
    return f"{mantissa.rstrip('0').rstrip('.')}e{int(exponent)}"


def table_4() -> str:
    """The Table-4 reading, row for row from its data (`dynamics.TABLE_4`): a key in backticks
    is a `dynamics.parameters` field; an ambiguous value is bold, with both readings."""
    from dataclasses import fields

    from dynamics import TABLE_4, SealParameters

    parameters = {field.name for field in fields(SealParameters)}
    rows = ["| key | value | unit | between | status |", "| --- | --- | --- | --- | --- |"]
    for entry in TABLE_4:
        key = f"`{entry.symbol}`" if entry.symbol in parameters else entry.symbol
        value, status = _number(entry.value), entry.status
        if status == "ambiguous":
            value, status = f"**{value}**", f"**{status}**"
        status += f": {entry.note}" if entry.note else ""
        rows.append(f"| {key} | {value} | {entry.unit} | {entry.between} | {status} |")
    return "\n".join(rows) + "\n"


def blocks(study: Path, paper: Path | None = None,
           isothermal: Path | None = None, smooth: Path | None = None) -> dict[str, str]:
    """Block name -> its Markdown, for every block whose sources exist."""
    study_config = yaml.safe_load((REPOSITORY / "config" / "config.yaml").read_text())
    rendered = {"config-reference": config_reference(SCHEMA, study_config)}
    rpm = _first_speed(study)
    for name, pattern in FILE_BLOCKS.items():
        path = study / pattern.format(rpm=rpm)
        if rpm is not None and path.is_file():
            rendered[name] = file_reference(path)
    if (study / "study.h5").is_file():
        rendered["summary"] = summary_table(study / "study.h5", style="markdown")
        rendered["default-resonance"] = resonance_note(study)
        rendered["operating-curve"] = operating_table(study)
        rendered["thermal-heat"] = heat_table(study)
        rendered["default-tilt"] = tilt_note(study)
        rendered["impedance-effect"] = impedance_table(study)
        rendered["ring-bodies"] = ring_bodies_table(study)
    if (isothermal is not None and (isothermal / "study.h5").is_file()
            and (study / "study.h5").is_file()):
        rendered["thermal-comparison"] = thermal_table(study, isothermal)
    if (smooth is not None and (smooth / "study.h5").is_file()
            and (study / "study.h5").is_file()):
        rendered["roughness-comparison"] = roughness_table(study, smooth)
    if paper is not None and (paper / "study.h5").is_file():
        rendered["paper-table"] = paper_table(paper)
        rendered["paper-summary"] = summary_table(paper / "study.h5", style="markdown")
        rendered["paper-resonance"] = resonance_note(paper)
    return rendered


def computed_blocks() -> dict[str, str]:
    """The blocks the packages compute directly (seconds): no study needed."""
    return {"cavitation-models": cavitation_table(), "shaft-stations": station_table(),
            "table-4": table_4()}


def render(text: str, rendered: dict[str, str]) -> str:
    """`text` with the body of every block named in `rendered` replaced."""
    def replace(match):
        body = rendered.get(match["name"], match["body"])
        return match[1] + body + match[4]
    return _BLOCK.sub(replace, text)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--study", type=Path, default=REPOSITORY / "results" / "example")
    parser.add_argument("--paper", type=Path, default=REPOSITORY / "results" / "paper")
    parser.add_argument("--isothermal", type=Path, default=REPOSITORY / "results" / "isothermal",
                        help="the default study held isothermal (config/isothermal.yaml)")
    parser.add_argument("--smooth", type=Path, default=REPOSITORY / "results" / "smooth",
                        help="the default study with smooth faces (config/smooth.yaml)")
    parser.add_argument("--check", action="store_true", help="only report out-of-date docs")
    args = parser.parse_args(argv)
    rendered = {**blocks(args.study, args.paper, args.isothermal, args.smooth),
                **computed_blocks()}
    if not args.check:
        (DOCS / "figures").mkdir(exist_ok=True)
        for name in FIGURES:
            if (args.study / "figures" / name).is_file():
                shutil.copy(args.study / "figures" / name, DOCS / "figures" / name)
    stale = []
    for path in [REPOSITORY / "README.md", *sorted(DOCS.glob("*.md"))]:
        text = path.read_text(encoding="utf-8")
        new = render(text, rendered)
        missing = {m["name"] for m in _BLOCK.finditer(text)} - set(rendered)
        for name in sorted(missing):
            print(f"{path.name}: block {name!r} kept: its source is not in {args.study}",
                  file=sys.stderr)
        if new != text:
            stale.append(path.name)
            if not args.check:
                path.write_text(new, encoding="utf-8")
    verb = "out of date" if args.check else "rendered"
    print(f"{verb}: {', '.join(stale) or 'nothing'}")
    return 1 if args.check and stale else 0


if __name__ == "__main__":
    sys.exit(main())
