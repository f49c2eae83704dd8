"""Figures of a study, drawn from its result files (headless: no display).

One presentation path: each function rebuilds the result object a file holds and hands it to the
package that draws it (`fem.figures`, `dynamics.figures`); only the study-level figures of
quantities over speed and the sweep are drawn here. Each returns a `matplotlib.figure.Figure`;
`save` writes it. Axes are in engineering units; the files stay in SI.
"""

from __future__ import annotations

import math

import h5py
import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import NullFormatter

from dynamics import CampbellTable, HarmonicResponse
from dynamics import figures as dynamics_figures
from fem import figures as fem_figures
from fem.contact import SMOOTH_FILM_LIMIT
from sealio import dynamics_file, film_file
from sealio.hdf5 import read_dataset, read_declared
from sealio.speeds import to_rad_s

save = dynamics_figures.save

#: m³/s -> mL/min, the unit seal leakage is quoted in.
ML_PER_MINUTE = 6.0e7


def pressure_map(film_path) -> Figure:
    """Film pressure (and film fraction) of one film file: `fem.figures.pressure_map`."""
    return fem_figures.pressure_map(film_file.read_result(film_path))


def response_histories(dynamics_path) -> Figure:
    """Time histories of one dynamics file: `dynamics.figures.response_histories`; at a speed
    without a response (an unstable model) the file's stability verdict instead."""
    response = dynamics_file.read_response(dynamics_path)
    if response.time.size:
        return dynamics_figures.response_histories(response)
    return _verdict(dynamics_path, "no response from rest")


def opening_force_spectrum(dynamics_path) -> Figure:
    """Opening-force spectrum of one dynamics file: `dynamics.figures.opening_force_spectrum`."""
    spectrum = dynamics_file.read_spectrum(dynamics_path)
    if not spectrum.frequency.size:
        return _verdict(dynamics_path, "no spectrum")
    with h5py.File(dynamics_path, "r") as file:
        speed, film_load = float(file["speed"][()]), float(file["film_load"][()])
    return dynamics_figures.opening_force_spectrum(spectrum, speed, film_load)


def _verdict(dynamics_path, what: str) -> Figure:
    with h5py.File(dynamics_path, "r") as file:
        verdict = read_dataset(file["stability"])
    figure = Figure(figsize=(8.0, 3.0), layout="constrained")
    ax = figure.subplots()
    ax.axis("off")
    ax.text(0.5, 0.5, f"{what}: the model is {verdict}", ha="center", va="center",
            wrap=True, fontsize="medium", color="C3")
    return figure


def campbell_table(study_path) -> CampbellTable:
    """The tracked modes and stability over the map speeds of a study file."""
    with h5py.File(study_path, "r") as file:
        group = file["campbell"]
        speed = to_rad_s(group["speed"][()])
        eigenvalue = -group["decay_rate"][()] + 2j * math.pi * group["damped_frequency"][()]
        return read_declared(group, CampbellTable, speed=speed, eigenvalue=eigenvalue,
                             orders=np.atleast_1d(group["order"][()]))


def harmonic(study_path) -> HarmonicResponse:
    """The steady harmonic response over the map speeds of a study file."""
    with h5py.File(study_path, "r") as file:
        group = file["harmonic"]
        return read_declared(group, HarmonicResponse, speed=to_rad_s(group["speed"][()]),
                             order=np.atleast_1d(group["order"][()]),
                             dof=tuple(read_dataset(group["dof"])))


def campbell_diagram(study_path) -> Figure:
    """Campbell diagram with damping over the map speeds: `dynamics.figures.campbell_diagram`."""
    return dynamics_figures.campbell_diagram(campbell_table(study_path))


def harmonic_bode(study_path) -> Figure:
    """Bode figure of the steady harmonic response: `dynamics.figures.harmonic_bode`."""
    return dynamics_figures.harmonic_bode(harmonic(study_path))


def operating_curve(study_path) -> Figure:
    """The seal's operating curve over the map speeds: gap and h_min/σ, leakage, friction
    torque by part, the share of the load the asperities carry with the axial stiffness, the
    face temperature (highest and mean) with the heat made and its ways out."""
    with h5py.File(study_path, "r") as file:
        table = {name: file["operating"][name][()] for name in file["operating"]}
    rpm = table["speed"]
    figure = Figure(figsize=(10.0, 10.0), layout="constrained")
    (gap, leak), (torque, share), (temperature, heat) = figure.subplots(3, 2, sharex=True)
    gap.plot(rpm, table["gap"] * 1e6, label="h0")
    gap.plot(rpm, table["minimum_gap"] * 1e6, "--", label="h_min")
    gap.set_ylabel("gap [µm]")
    if np.isfinite(table["gap_to_roughness"]).any():
        ratio = gap.twinx()
        ratio.plot(rpm, table["gap_to_roughness"], ":", color="C3", label="h_min / σ")
        ratio.axhline(SMOOTH_FILM_LIMIT, color="C3", lw=0.6, alpha=0.5)
        ratio.set_ylabel(f"h_min / σ_s (smooth film above ≈ {SMOOTH_FILM_LIMIT:g})", color="C3")
    gap.legend(loc="upper left", fontsize="small")
    gap.set_title("gap from the force balance", loc="left", fontsize="medium")
    leak.plot(rpm, table["leakage_inner"] * ML_PER_MINUTE, label="through r_i")
    leak.plot(rpm, table["leakage_outer"] * ML_PER_MINUTE, "--", label="through r_o")
    leak.set_ylabel("leakage [mL/min]")
    leak.legend(fontsize="small")
    leak.set_title("leakage (positive radially inwards)", loc="left", fontsize="medium")
    viscous = table["friction_torque_couette"] + table["friction_torque_pressure"]
    torque.plot(rpm, table["friction_torque"], color="black", label="total")
    torque.plot(rpm, viscous, "--", label="viscous")
    torque.plot(rpm, table["friction_torque_contact"], ":", label="asperity contact")
    torque.set_ylabel("friction torque [N m]")
    torque.legend(fontsize="small")
    share.plot(rpm, 100.0 * table["contact_share"], color="C2")
    share.set_ylabel("load carried by the asperities [%]", color="C2")
    stiffness = share.twinx()
    stiffness.semilogy(rpm, np.abs(table["stiffness"]), "--", color="C0", label="|k_e|")
    stiffness.semilogy(rpm, np.abs(table["contact_stiffness_combined"]), ":", color="C1",
                       label="|k_nx3|")
    stiffness.set_ylabel("axial stiffness [N/m]")
    stiffness.legend(loc="center right", fontsize="small")
    _temperature_panels(rpm, table, temperature, heat)
    for ax in (temperature, heat):
        ax.set_xlabel("shaft speed [r/min]")
    for ax in (gap, leak, torque, share, temperature, heat):
        ax.grid(True, alpha=0.3)
    figure.suptitle("Operating curve")
    return figure


def stribeck_curve(study_path) -> Figure:
    """The seal's Stribeck curve over the map speeds: the face friction coefficient against
    Lebeck's duty parameter G = μ ω r_m b / F_open (log), its asperity part (mixed friction at
    low G), and the share of the load the asperities carry with h_min/σ beside."""
    with h5py.File(study_path, "r") as file:
        table = {name: file["operating"][name][()] for name in file["operating"]}
    duty, friction = table["duty_parameter"], table["friction_coefficient"]
    moving = np.isfinite(duty) & (duty > 0) & np.isfinite(friction)
    asperity = friction * table["friction_torque_contact"] / table["friction_torque"]
    figure = Figure(figsize=(10.0, 4.5), layout="constrained")
    curve, share = figure.subplots(1, 2, sharex=True)
    curve.loglog(duty[moving], friction[moving], "o-", ms=3, color="black", label="face")
    curve.loglog(duty[moving], asperity[moving], ":", color="C3", label="its asperity part")
    curve.set_xlabel("duty parameter G = μ ω r_m b / F_open")
    curve.set_ylabel("friction coefficient T / (F_open r_m)")
    curve.legend(fontsize="small")
    curve.set_title("Stribeck curve: mixed friction at low G, viscous at high G", loc="left",
                    fontsize="medium")
    share.semilogx(duty[moving], 100.0 * table["contact_share"][moving], color="C2")
    share.set_ylabel("load carried by the asperities [%]", color="C2")
    share.set_xlabel("duty parameter G")
    ratio = share.twinx()
    parameter = table.get("film_parameter_min")
    shown = parameter if parameter is not None and np.isfinite(parameter).any() else \
        table["gap_to_roughness"]
    ratio.semilogx(duty[moving], shown[moving], ":", color="C3")
    ratio.set_ylabel("h_min / σ", color="C3")
    for ax in (curve, share):
        ax.grid(True, which="both", alpha=0.3)
        ax.xaxis.set_minor_formatter(NullFormatter())  # the decades alone: no crowded labels
    return figure


def _temperature_panels(rpm, table, temperature, heat) -> None:
    """The face temperature over speed (°C), and the heat the film makes with where it goes."""
    temperature.plot(rpm, table["temperature_max"] - 273.15, label="highest")
    temperature.plot(rpm, table["temperature_mean"] - 273.15, "--", label="mean over the strip")
    temperature.set_ylabel("face temperature [°C]")
    temperature.legend(fontsize="small")
    temperature.set_title("film temperature (thermal.model)", loc="left", fontsize="medium")
    heat.plot(rpm, table["heat_generated"], color="black", label="made in the film")
    heat.plot(rpm, table["heat_rotating_ring"], "--", label="into the rotating ring")
    heat.plot(rpm, table["heat_stationary_ring"], ":", label="into the stationary ring")
    heat.set_ylabel("heat [W]")
    heat.legend(fontsize="small")
    heat.set_title(f"heat (leakage carries {np.nanmax(table['heat_leakage']):.2g} W at most)",
                   loc="left", fontsize="medium")


#: The swept quantities an envelope figure shows: (dataset, label, scale to the axis unit).
ENVELOPE = (("leakage_inner", "leakage [mL/min]", ML_PER_MINUTE), ("gap", "gap h0 [µm]", 1e6),
            ("contact_stiffness_combined", "axial stiffness k_nx3 [N/m]", 1.0),
            ("lowest_log_decrement", "lowest log decrement", 1.0))


def _unit_suffix(units: str) -> str:
    """The label suffix of a value in `units` (" Pa"); none for a dimensionless one."""
    return "" if units in ("1", "-") else f" {units}"


def sweep_envelope(study_path) -> Figure:
    """The operating envelope of a swept study: leakage, gap, axial stiffness and the lowest
    log decrement over speed, one line per combination of the swept keys."""
    with h5py.File(study_path, "r") as file:
        group = file["sweep"]
        rpm = group["speed"][()]
        names = [dimension[0].name.rsplit("/", 1)[-1] for dimension in group["gap"].dims][:-1]
        axes_values = [group[name][()] for name in names]
        units = [_unit_suffix(group[name].attrs.get("units", "1")) for name in names]
        data = {name: group[name][()] for name, _, _ in ENVELOPE}
    figure = Figure(figsize=(10.0, 7.5), layout="constrained")
    panels = figure.subplots(2, 2, sharex=True).ravel()
    for index in np.ndindex(*(len(values) for values in axes_values)):
        label = ", ".join(f"{name} {values[i]:.4g}{unit}"
                          for name, values, unit, i in zip(names, axes_values, units, index))
        for ax, (name, _, scale) in zip(panels, ENVELOPE):
            ax.plot(rpm, data[name][index] * scale, label=label, lw=1.0)
    for ax, (_, ylabel, _) in zip(panels, ENVELOPE):
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
    panels[-1].axhline(0.0, color="red", lw=0.8)
    for ax in panels[2:]:
        ax.set_xlabel("shaft speed [r/min]")
    panels[0].legend(fontsize="x-small")
    figure.suptitle("Operating envelope over the swept keys")
    return figure
