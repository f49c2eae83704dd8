"""Figures of the dynamics results, drawn from the result objects (headless: no pyplot, no
display; each function returns a `matplotlib.figure.Figure`, Agg-safe).

This is the only module of `dynamics` that imports matplotlib, and nothing imports it at package
import: the ``.plot()`` methods of the result types import it when called. `sealio` rebuilds the
result objects from the files (they are constructible from plain arrays) and calls these
functions, so that every figure is drawn one way. Fields each figure reads:

| function | reads |
| --- | --- |
| `response_histories`, `coordinate_histories` | TimeResponse: time, dof, q, opening_force, speed |
| `opening_force_spectrum` | Spectrum: frequency, amplitude, peak_frequency, peak_amplitude; plus speed (rad/s) and film_load (N) |
| `campbell_diagram` | CampbellTable: speed, damped_frequency, log_decrement, unstable, kind, dominant_dof, whirl (forward ^, backward v), orders, margin, near_resonance |
| `mode_energy` | Modes: dof, energy_fraction, undamped_frequency, damped_frequency, internal_pole |
| `harmonic_bode` | HarmonicResponse: speed, order, dof, displacement, internal_displacement, opening_force, stable |

Axes are in engineering units (µm, µrad, N, Hz, r/min); the objects stay in SI.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.colors import LogNorm
from matplotlib.figure import Figure

from dynamics.coordinates import coordinate_unit
from dynamics.validation import ParameterError, to_rpm

MICRO = 1e6  # m -> um

#: Below this fraction of the steady opening force a spectrum is round-off, not a fluctuation.
ROUND_OFF = 1e-9

#: Revolutions of the shaft shown in the close-up column of the time histories.
CLOSE_UP_REVOLUTIONS = 5

#: Markers of the forward and backward whirling points in the Campbell diagram.
WHIRL_MARKERS = {"forward": "^", "backward": "v"}

#: Log decrements drawn in the Campbell diagram's colour scale (clipped to this range).
LOG_DECREMENT_RANGE = (1e-4, 1.0)


def save(figure: Figure, path, dpi: int = 150) -> None:
    """Write `figure` to `path` (format from the suffix, e.g. .png), creating its folder."""
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    FigureCanvasAgg(figure)
    figure.savefig(path, dpi=dpi)


def _rpm(speed_rad_s):
    return to_rpm(np.asarray(speed_rad_s, dtype=float))


def _unit_label(name: str) -> str:
    return "µrad" if coordinate_unit(name) == "rad" else "µm"


# --- time histories -------------------------------------------------------------------------------


def coordinate_histories(response, coordinates=None) -> Figure:
    """Time histories of `coordinates` (default all) in µm or µrad, and the opening force."""
    names = list(response.dof if coordinates is None else coordinates)
    for name in names:
        response.coordinate(name)  # ValueError naming an unknown coordinate
    figure = Figure(figsize=(8, 1.6 * (len(names) + 1)), layout="constrained")
    axes = figure.subplots(len(names) + 1, 1, sharex=True, squeeze=False)[:, 0]
    for ax, name in zip(axes, names):
        ax.plot(response.time, response.coordinate(name) * MICRO, lw=0.6)
        ax.set_ylabel(f"{name} [{_unit_label(name)}]")
    axes[-1].plot(response.time, response.opening_force, lw=0.6, color="C3")
    axes[-1].set_ylabel("opening force [N]")
    axes[-1].set_xlabel("time [s]")
    figure.suptitle(f"response at {_rpm(response.speed):.0f} r/min")
    return figure


def _history_panels(time, q, dof, opening_force):
    """(title, y label, [(label, values, style)]) of the four time-history panels, values in N or um."""
    def coordinate(name):
        return q[:, dof.index(name)] * MICRO if name in dof else np.full(time.shape, np.nan)

    panels = [("opening force on the seal face (Fig. 6)", "opening force [N]",
               [("F_open", opening_force, {"color": "C3"})]),
              # dashed: the rings often move together, and x1 would hide x2
              ("axial displacement of the rings (Figs. 7, 8)", "axial displacement [µm]",
               [("rotating ring x2", coordinate("x2"), {}),
                ("stationary ring x1", coordinate("x1"), {"ls": "--"})])]
    for label, y, z, number in (("shaft", "y3", "z3", 9), ("rotating ring", "y2", "z2", 10)):
        panels.append((f"radial displacement, {label} (Fig. {number})", "radial displacement [µm]",
                       [(y, coordinate(y), {}), (z, coordinate(z), {}),
                        (f"√({y}² + {z}²)", np.hypot(coordinate(y), coordinate(z)),
                         {"color": "black"})]))
    return panels


def response_histories(response) -> Figure:
    """Opening force and axial/radial displacements over time, the whole run beside a close-up of
    its last revolutions (the paper's Figs. 6-10)."""
    time = np.asarray(response.time)
    dof = list(response.dof)
    rpm = float(_rpm(response.speed))
    # a run of many revolutions draws as a solid band: the close-up shows the waveform
    span = CLOSE_UP_REVOLUTIONS * 60.0 / abs(rpm) if rpm else time[-1] / 10
    close_up = time >= time[-1] - span
    figure = Figure(figsize=(11.0, 9.5), layout="constrained")
    axes = figure.subplots(4, 2, sharex="col", sharey="row", width_ratios=[2.2, 1])
    panels = _history_panels(time, np.asarray(response.q), dof, np.asarray(response.opening_force))
    for row, (title, ylabel, lines) in zip(axes, panels):
        for label, values, style in lines:
            row[0].plot(time, values, lw=0.5, label=label, **style)
            row[1].plot(time[close_up], values[close_up], lw=0.8, **style)
        row[0].set_title(title, fontsize="medium", loc="left")
        row[0].set_ylabel(ylabel)
        if len(lines) > 1:
            row[0].legend(loc="upper right", fontsize="small", ncols=len(lines))
        for ax in row:
            ax.grid(True, alpha=0.3)
    axes[0, 1].set_title(f"last {CLOSE_UP_REVOLUTIONS} revolutions", fontsize="medium", loc="left")
    axes[-1, 0].set_xlim(time[0], time[-1])
    axes[-1, 1].set_xlim(time[close_up][0], time[-1])
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
    figure.suptitle(f"Response from rest at {rpm:.0f} r/min")
    return figure


# --- spectrum -------------------------------------------------------------------------------------


def opening_force_spectrum(spectrum, speed: float, film_load: float = 0.0) -> Figure:
    """Amplitude spectrum of the opening force with its peaks marked (the paper's Fig. 11);
    `speed` (rad/s) marks the 1x line, `film_load` (W0, N) sets what counts as round-off."""
    frequency = np.asarray(spectrum.frequency)
    amplitude = np.asarray(spectrum.amplitude)
    peak_frequency = np.atleast_1d(spectrum.peak_frequency)
    peak_amplitude = np.atleast_1d(spectrum.peak_amplitude)
    rpm = float(_rpm(speed))
    shaft_frequency = abs(rpm) / 60.0
    figure = Figure(figsize=(8.0, 4.2), layout="constrained")
    ax = figure.subplots()
    ax.plot(frequency, amplitude, lw=0.8)
    ax.axvline(shaft_frequency, color="grey", ls=":", lw=1.0,
               label=f"1× shaft speed, {shaft_frequency:.1f} Hz")
    # A force that does not fluctuate leaves only round-off in its spectrum: its "peaks" mean nothing.
    fluctuates = amplitude.max(initial=0.0) > ROUND_OFF * max(abs(film_load), 1.0)
    if fluctuates and peak_frequency.size:
        ax.plot(peak_frequency, peak_amplitude, "v", color="C3", label="peaks")
        for rank, (f, a) in enumerate(zip(peak_frequency, peak_amplitude)):
            ax.annotate(f"{f:.1f} Hz", (f, a), textcoords="offset points",
                        xytext=(4, 6 + 11 * (rank % 2)), fontsize="small")
    elif not fluctuates:
        ax.text(0.5, 0.5, "no fluctuation above round-off:\nthe loads do not move the seal faces axially",
                transform=ax.transAxes, ha="center", va="center", fontsize="medium", color="0.3")
    # the spectrum runs to the Nyquist frequency; the peaks and the shaft orders sit far below it
    highest = max([shaft_frequency, *(peak_frequency if fluctuates else [])])
    ax.set_xlim(0.0, min(frequency[-1], max(1.3 * highest, 20.0 * shaft_frequency)))
    if fluctuates:
        # a logarithmic axis shows the small peaks (free vibration at natural frequencies) beside the 1x one
        ax.set_yscale("log")
        ax.set_ylim(amplitude.max() * 1e-7, amplitude.max() * 3.0)
    else:
        ax.set_ylim(bottom=0.0)
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("opening-force amplitude [N]")
    ax.set_title(f"Opening-force spectrum at {rpm:.0f} r/min (Fig. 11)")
    ax.grid(True, alpha=0.3)
    figure.legend(loc="outside lower center", ncols=2, fontsize="small")  # clear of the peak labels
    return figure


# --- Campbell / stability -------------------------------------------------------------------------


def _mode_labels(frequencies, dominant, tolerance: float = 0.02,
                 spacing: float = 0.08) -> list[tuple[float, float, str]]:
    """(frequency, label height, "y3, z3") per cluster of modes within `tolerance` of each other.

    Close modes share one label, each coordinate named once (a y/z pair's two modes have one
    dominant coordinate, ``dynamics.modes.dominant_coordinates``); label heights are
    pushed apart to at least `spacing` decades, so that close modes do not overprint.
    """
    clusters: list[tuple[float, list[str]]] = []
    for frequency, name in sorted((f, n) for f, n in zip(frequencies, dominant)
                                  if np.isfinite(f) and f > 0):
        if clusters and frequency < clusters[-1][0] * (1.0 + tolerance):
            if name not in clusters[-1][1]:  # a y/z pair's two modes share one name
                clusters[-1][1].append(name)
        else:
            clusters.append((frequency, [name]))
    labels, height = [], -np.inf
    for frequency, names in clusters:
        height = max(np.log10(frequency), height + spacing)
        labels.append((frequency, 10.0 ** height, ", ".join(names)))
    return labels


def _speed_axis(table, speed_unit: str):
    if speed_unit == "r/min":
        return _rpm(table.speed), "shaft speed [r/min]", 60.0
    if speed_unit == "rad/s":
        return np.asarray(table.speed, dtype=float), "shaft speed (rad/s)", 2 * math.pi
    raise ParameterError(f"speed_unit must be 'r/min' or 'rad/s', got {speed_unit!r}",
                         "speed_unit", speed_unit)


def draw_campbell(ax, table, max_frequency: float | None = None, speed_unit: str = "r/min",
                  colorbar: bool = True):
    """The frequency panel of the Campbell diagram into `ax`: damped frequencies of the tracked
    modes coloured by log decrement, unstable modes crossed in red, order lines,
    near-resonances circled. Returns `ax`."""
    speed, label, per_hz = _speed_axis(table, speed_unit)
    damped = np.where(table.damped_frequency > 0, table.damped_frequency, np.nan)
    delta = np.clip(np.nan_to_num(table.log_decrement, nan=LOG_DECREMENT_RANGE[1],
                                  posinf=LOG_DECREMENT_RANGE[1]), *LOG_DECREMENT_RANGE)
    norm = LogNorm(*LOG_DECREMENT_RANGE)
    for mode in range(damped.shape[1]):
        ax.plot(speed, damped[:, mode], "-", color="0.6", lw=0.8, zorder=1)
    points = ax.scatter(np.repeat(speed, damped.shape[1]), damped.ravel(), c=delta.ravel(),
                        cmap="viridis_r", norm=norm, s=16, zorder=2, label="damped frequency")
    if colorbar:
        ax.figure.colorbar(points, ax=ax, label="log decrement (1)", extend="both")
    for whirl, marker in WHIRL_MARKERS.items():
        turning = (table.whirl == whirl) & np.isfinite(damped)
        if turning.any():
            rows, modes = np.nonzero(turning)
            ax.scatter(speed[rows], damped[rows, modes], marker=marker, s=42, facecolors="none",
                       edgecolors="k", linewidths=0.7, zorder=3, label=f"{whirl} whirl")
    unstable = table.unstable & np.isfinite(damped)
    if unstable.any():
        rows, modes = np.nonzero(unstable)
        ax.plot(speed[rows], damped[rows, modes], "x", color="red", ms=9, mew=2,
                label="unstable (log dec < 0)", zorder=3)
    top = max(speed.max() * 1.25, 1e-12)
    line_speed = np.linspace(0.0, top, 50)[1:]
    for index, order in enumerate(table.orders):
        ax.plot(line_speed, order * line_speed / per_hz, "--", lw=1.0, color=f"C{index + 1}",
                label=f"{order:g}× shaft speed")
    hits = np.argwhere(table.near_resonance)
    if hits.size:
        ax.plot(speed[hits[:, 0]], damped[hits[:, 0], hits[:, 2]], "o", ms=11, mfc="none",
                mec="red", mew=1.5, label=f"near-resonance (within {table.margin:.0%})")
    finite = damped[np.isfinite(damped)]
    if max_frequency is not None:
        ax.set_yscale("linear")
        ax.set_ylim(0.0, max_frequency)
    elif finite.size:
        ax.set_yscale("log")
    for frequency, height, names in _mode_labels(damped[-1], table.dominant_dof[-1]):
        if max_frequency is None or frequency <= max_frequency:
            ax.annotate(names, (speed[-1], frequency),
                        xytext=(1.04 * speed[-1], height if max_frequency is None else frequency),
                        fontsize="x-small", color="0.3", va="center",
                        arrowprops={"arrowstyle": "-", "lw": 0.5, "color": "0.5"})
    ax.set_xlim(0.0, top)
    ax.set_xlabel(label)
    ax.set_ylabel("frequency (Hz)" if speed_unit == "rad/s" else "frequency [Hz]")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(loc="best", fontsize="small")
    return ax


def campbell_diagram(table, max_frequency: float | None = None,
                     speed_unit: str = "r/min") -> Figure:
    """Campbell diagram with damping: the tracked damped frequencies (coloured by log
    decrement) over speed with the excitation orders and near-resonances above, the log
    decrement of every oscillating mode below (unstable below 0, shaded); statically unstable
    speeds (a positive real root) shaded red in both panels."""
    speed, label, _ = _speed_axis(table, speed_unit)
    figure = Figure(figsize=(8.0, 8.0), layout="constrained")
    top, bottom = figure.subplots(2, 1, sharex=True, height_ratios=[2.2, 1])
    draw_campbell(top, table, max_frequency=max_frequency, speed_unit=speed_unit)
    oscillating = table.damped_frequency > 0
    for mode in range(table.log_decrement.shape[1]):
        values = np.where(oscillating[:, mode], table.log_decrement[:, mode], np.nan)
        if np.isfinite(values).any():
            bottom.plot(speed, values, "o-", ms=3, lw=0.8,
                        label=f"mode {mode + 1} ({table.dominant_dof[-1, mode]})")
    bottom.axhline(0.0, color="red", lw=1.0)
    bottom.axhspan(-1e9, 0.0, color="red", alpha=0.08)
    bottom.set_yscale("symlog", linthresh=1e-3)
    finite = table.log_decrement[oscillating & np.isfinite(table.log_decrement)]
    low = min(-1e-3, finite.min() * 1.5 if finite.size else 0.0)
    high = max(1.0, finite.max() * 1.5 if finite.size else 1.0)
    bottom.set_ylim(low, high)
    bottom.set_ylabel("log decrement (1)")
    bottom.set_xlabel(label)
    bottom.grid(True, which="both", alpha=0.3)
    static = np.array(["statically unstable" in row for row in
                       (set(map(str, kinds)) for kinds in table.kind)])
    for ax in (top, bottom):
        for s in np.flatnonzero(static):
            ax.axvline(speed[s], color="red", lw=6, alpha=0.25)
    top.set_title(_campbell_title(table, speed, "r/min" if speed_unit == "r/min" else "rad/s"),
                  fontsize="medium", wrap=True)
    return figure


def _speeds_text(values, unit: str) -> str:
    values = sorted(set(float(v) for v in values))
    if len(values) > 3:
        return f"{values[0]:.0f}-{values[-1]:.0f} {unit} ({len(values)} speeds)"
    return ", ".join(f"{v:.0f}" for v in values) + f" {unit}"


def _campbell_title(table, speed, unit: str) -> str:
    """Near-resonances grouped by (order, mode) and the unstable speeds grouped by kind."""
    groups: dict[tuple[int, int], list[float]] = {}
    for i, k, m in np.argwhere(table.near_resonance):
        groups.setdefault((int(k), int(m)), []).append(speed[i])
    parts = [f"{table.orders[k]:g}× near mode {m + 1} ({table.dominant_dof[-1, m]}, "
             f"{np.nanmedian(table.damped_frequency[:, m]):.0f} Hz) at {_speeds_text(s, unit)}"
             for (k, m), s in groups.items()]
    title = "Campbell diagram: " + ("; ".join(parts) if parts else "no near-resonance")
    kinds: dict[str, list[float]] = {}
    for s, m in np.argwhere(table.unstable):
        kinds.setdefault(str(table.kind[s, m]), []).append(speed[s])
    for kind, speeds in kinds.items():
        title += f"\n{kind} at {_speeds_text(speeds, unit)}"
    return title


# --- modes ------------------------------------------------------------------------------------------


def draw_mode_energy(ax, modes):
    """The kinetic-energy share of each coordinate (rows) in each mode (columns, labelled by
    frequency) into `ax`; returns `ax`."""
    image = ax.imshow(modes.energy_fraction, vmin=0.0, vmax=1.0, cmap="viridis", aspect="auto")
    ax.set_yticks(range(len(modes.dof)), modes.dof)
    labels = []
    for f, d, internal in zip(modes.undamped_frequency, modes.damped_frequency,
                              modes.internal_pole):
        label = "creep" if internal else f"{f:.4g}"
        if not internal and d > 0 and abs(d - f) > 0.01 * f:
            label += f"\n({d:.4g})"
        labels.append(label)
    ax.set_xticks(range(len(labels)), labels, rotation=60)
    ax.set_xlabel("undamped natural frequency (Hz)")
    ax.set_title("(damped frequency in brackets where it differs by more than 1 %)",
                 fontsize="small")
    ax.figure.colorbar(image, ax=ax, label="kinetic energy fraction (1)")
    return ax


def mode_energy(modes, ax=None) -> Figure:
    """Figure of `draw_mode_energy` (a new one unless `ax` is given)."""
    if ax is not None:
        draw_mode_energy(ax, modes)
        return ax.figure
    figure = Figure(figsize=(8, 4), layout="constrained")
    draw_mode_energy(figure.subplots(), modes)
    return figure


# --- harmonic response --------------------------------------------------------------------------------


def harmonic_bode(harmonic, coordinates=None, order=None) -> Figure:
    """Bode figure of the steady harmonic response: amplitude (log) and phase (deg) over speed
    (r/min) of `coordinates` (default x1, x2, y3 and the opening force, those present) for one
    load `order` (default the lowest nonzero one); unstable speeds are marked."""
    orders = np.asarray(harmonic.order, dtype=float)
    if order is None:
        nonzero = orders[orders > 0]
        order = float(nonzero.min() if nonzero.size else orders.min())
    matches = np.flatnonzero(np.isclose(orders, order))
    if not matches.size:
        raise ParameterError(f"order {order!r} is not among the response's orders "
                             f"{orders.tolist()}", "order", order)
    k = int(matches[0])
    if coordinates is None:
        coordinates = [c for c in ("x1", "x2", "y3") if c in harmonic.dof] + ["opening_force"]
    rpm = _rpm(harmonic.speed)
    figure = Figure(figsize=(8.0, 6.0), layout="constrained")
    amplitude_ax, phase_ax = figure.subplots(2, 1, sharex=True, height_ratios=[2, 1])
    force_ax = None
    for index, name in enumerate(coordinates):
        values = harmonic.coordinate(name)[:, k]
        style = {"color": f"C{index}", "label": name}
        if name == "opening_force":
            force_ax = force_ax or amplitude_ax.twinx()
            force_ax.plot(rpm, np.abs(values), lw=1.2, ls="--", **style)
            force_ax.set_ylabel("opening-force amplitude [N]")
            force_ax.set_yscale("log")
        else:
            amplitude_ax.plot(rpm, np.abs(values) * MICRO, "-", lw=1.2, **style)
        phase_ax.plot(rpm, np.degrees(np.angle(values)), "-", lw=1.0, **style)
    amplitude_ax.set_yscale("log")
    amplitude_ax.set_ylabel("amplitude [µm or µrad]")
    phase_ax.set_ylabel("phase [deg]")
    phase_ax.set_yticks([-180, -90, 0, 90, 180])
    phase_ax.set_xlabel("shaft speed [r/min]")
    for ax in (amplitude_ax, phase_ax):
        ax.grid(True, which="both", alpha=0.3)
        for s in np.flatnonzero(~np.asarray(harmonic.stable, dtype=bool)):
            ax.axvline(rpm[s], color="red", lw=6, alpha=0.2)
    handles, labels = amplitude_ax.get_legend_handles_labels()
    if force_ax is not None:
        more = force_ax.get_legend_handles_labels()
        handles, labels = handles + more[0], labels + more[1]
    amplitude_ax.legend(handles, labels, loc="best", fontsize="small")
    amplitude_ax.set_title(f"Steady harmonic response, order {order:g}"
                           + (" (red: unstable speeds, no steady state)"
                              if not np.all(harmonic.stable) else ""), fontsize="medium")
    return figure
