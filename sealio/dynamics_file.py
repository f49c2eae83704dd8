"""The dynamics file of one speed, ``results/<study>/dynamics/<n>rpm.h5``.

Layout (units, descriptions and dimensions from the declarations of the `dynamics` result types)::

    /   time (time) s, dof (dof) names, dof_j (dof_j) the same names, mode (mode) 1, 2, ...
        q, force (time, dof); opening_force, film_internal_displacement (time); dof_units (dof)
        envelope_lower, envelope_upper (envelope_time, dof): per-revolution min/max of q
        M, C, K (dof, dof_j): the structure without the film element (xarray cannot select on a
        repeated dimension)
        natural_frequency, damped_frequency, damping_ratio, log_decrement, decay_rate, kind,
        unstable, internal_pole, dominant_dof, whirl (mode); mode_shape, energy_fraction (dof, mode)
        stable, stability: the stability verdict of the speed
        summary scalars (opening_force_amplitude, max_axial_displacement_rotating_ring, ...) and
        the steady (periodic) amplitudes of the harmonic response (steady_*)
        speed (rad/s), speed_rpm, sample_rate, film_load
    /film_element   arrangement, film_stiffness, film_damping, contact_stiffness, film_load,
                    coordinates (side): the element the model is M, C, K plus; with tilt also
                    film_stiffness_matrix, film_damping_matrix (generalized_force,
                    generalized_coordinate), angular_contact_stiffness, tilt_coordinates
                    (tilt_side)
    /spectrum   frequency (frequency) Hz, amplitude (frequency) N, peak (peak), peak_frequency,
                peak_amplitude, peak_floor (peak); attributes window, signal_units

At a speed where the model is unstable the time histories are empty (zero samples) and the
summary scalars NaN: no response from rest is bounded there; the modes say why.
Open it with ``xarray.open_dataset(path, engine="h5netcdf")`` (``group="spectrum"``,
``"film_element"``).
"""

from __future__ import annotations

import math

import h5py
import numpy as np

from dynamics import (DOF, FilmElement, LinearModel, ResponseSummary, Spectrum, TimeResponse,
                      coordinate_unit)
from dynamics.film import ROWS
from dynamics.response import Envelope
from sealio.hdf5 import (atomic_h5, declarations, provenance, read_dataset, read_declared,
                         read_group, read_provenance, write_array, write_declared, write_scale)

#: Fields of `dynamics.Modes` stored per mode, under their file name.
MODE_FIELDS = {"undamped_frequency": "natural_frequency", "damped_frequency": None,
               "damping_ratio": None, "log_decrement": None, "decay_rate": None, "kind": None,
               "unstable": None, "internal_pole": None, "dominant_dof": None,
               "shapes": "mode_shape", "energy_fraction": None, "whirl": None}
#: The steady (periodic) amplitudes of the harmonic response: (name, coordinate, description).
STEADY = (
    ("steady_opening_force_amplitude", "opening_force",
     "steady opening-force fluctuation, half its peak-to-peak (harmonic response)"),
    ("steady_axial_amplitude_stationary_ring", "x1", "steady amplitude of x1 (harmonic response)"),
    ("steady_axial_amplitude_rotating_ring", "x2", "steady amplitude of x2 (harmonic response)"),
    ("steady_radial_amplitude_rotating_ring", "y2", "steady amplitude of y2 (harmonic response)"),
    ("steady_radial_amplitude_shaft", "y3", "steady amplitude of y3 (harmonic response)"),
)
MATRICES = (("M", "kg or kg m^2", "mass matrix"),
            ("C", "N s/m or N m s/rad", "damping matrix of the structure (the film element apart)"),
            ("K", "N/m or N m/rad", "stiffness matrix of the structure (the film element apart)"))


def write(path, model, modes, response, summary, harmonic, bodies, params: dict,
          source=None) -> None:
    """Write one speed's dynamics atomically to `path`.

    model: dynamics.LinearModel (structure + film element); modes: its dynamics.Modes;
    response: the dynamics.TimeResponse from rest, or None where the model is unstable;
    summary: response.summary(...) (its spectrum is stored), None with no response;
    harmonic: dynamics.HarmonicResponse of this speed (its steady amplitudes are stored);
    bodies: the tilt model's rings as bodies (`dynamics.TiltParameters.bodies()`: stationary,
    rotating), None for the paper model;
    params: the config values used (`sealio.params.dynamics_params(cfg)`), recorded as
    provenance with the git revision of the folder `source`.
    """
    dof = tuple(model.dof)
    if tuple(modes.dof) != dof or (response is not None and tuple(response.dof) != dof):
        raise ValueError(f"model, modes and response must share one dof order, got {dof}, "
                         f"{tuple(modes.dof)}, {None if response is None else response.dof}")
    if response is None:
        response, summary = _no_response(model, harmonic)
    envelope = response.envelope() if response.time.size else _no_envelope(dof)
    with atomic_h5(path) as h5file:
        h5file.attrs.update(provenance(params, source))
        write_scale(h5file, "time", response.time, "s", "sample times from rest")
        write_scale(h5file, "dof", list(dof), "-", "generalized coordinates (paper eq. 1)")
        write_scale(h5file, "dof_j", list(dof), "-", "the same coordinates: columns of M, C, K")
        write_scale(h5file, "mode", np.arange(1, len(modes.kind) + 1), "1",
                    "mode number: undamped modes by ascending frequency, then the film "
                    "element's internal pole")
        write_scale(h5file, "envelope_time", envelope.time, "s",
                    "start of each shaft revolution over which the envelope is taken")
        write_array(h5file, "dof_units", [coordinate_unit(name) for name in dof], "-",
                    "unit of each coordinate", ("dof",))
        for name in ("q", "force", "opening_force", "speed", "sample_rate", "film_load",
                     "film_internal_displacement"):
            if getattr(response, name) is not None:
                write_declared(h5file, response, name)
        for name, units, description in MATRICES:
            write_array(h5file, name, getattr(model, name), units, description, ("dof", "dof_j"))
        for field, stored in MODE_FIELDS.items():
            write_declared(h5file, modes, field, stored)
        write_array(h5file, "stable", modes.stable, "1", "1: no root of the model grows")
        write_array(h5file, "stability", modes.stability_message(response.speed), "-",
                    "stability verdict: the growing roots, or the least damped mode")
        for field in ("lower", "upper"):
            write_declared(h5file, envelope, field, f"envelope_{field}")
        for field in declarations(ResponseSummary):
            write_declared(h5file, summary, field)
        for name, coordinate, description in STEADY:
            write_array(h5file, name, harmonic.steady_amplitude(coordinate)[0],
                        harmonic.unit(coordinate), description)
        write_array(h5file, "speed_rpm", response.speed_rpm, "rpm", "shaft speed")
        if bodies is not None:
            _write_ring_bodies(h5file, bodies)
        _write_film_element(h5file.create_group("film_element"), model.film)
        _write_spectrum(h5file.create_group("spectrum"), summary.opening_force_spectrum)


def _write_ring_bodies(h5file: h5py.File, bodies) -> None:
    """The rings as the bodies that tilt, rotating first (interface: dimension ``ring``)."""
    stationary, rotating = bodies
    write_scale(h5file, "ring", ["rotating", "stationary"], "-", "the seal's two rings")
    for field, name, units, description in (
            ("mass", "ring_mass", "kg", "the ring's own mass (section and density; its seat "
             "is in the translational masses m1, m2 only)"),
            ("polar_inertia", "ring_polar_inertia", "kg m^2", "polar inertia about the ring's "
             "axis (the rotating ring's gyroscopic I_p)"),
            ("transverse_inertia", "ring_transverse_inertia", "kg m^2", "transverse inertia "
             "about a diameter through the mass centre"),
            ("offset", "ring_mass_centre_offset", "m", "the mass centre behind the face")):
        write_array(h5file, name, [getattr(rotating, field), getattr(stationary, field)], units,
                    description, ("ring",))


def _no_response(model: LinearModel, harmonic) -> tuple[TimeResponse, ResponseSummary]:
    """An empty run (zero samples, NaN figures) for a speed whose model is unstable."""
    n = len(model.dof)
    empty = np.zeros((0, n))
    response = TimeResponse(time=np.zeros(0), dof=tuple(model.dof), q=empty, velocity=None,
                            force=empty, opening_force=np.zeros(0),
                            speed=float(harmonic.speed[0]), sample_rate=math.nan,
                            film_load=float(harmonic.film_load[0]))
    spectrum = Spectrum(frequency=np.zeros(0), amplitude=np.zeros(0),
                        peak_frequency=np.zeros(0), peak_amplitude=np.zeros(0), window="hann",
                        sample_rate=math.nan, peak_floor=np.zeros(0), signal_units="N")
    nan = {field: math.nan for field in declarations(ResponseSummary)}
    return response, ResponseSummary(**nan, opening_force_spectrum=spectrum)


def _no_envelope(dof) -> Envelope:
    return Envelope(time=np.zeros(0), lower=np.zeros((0, len(dof))),
                    upper=np.zeros((0, len(dof))), period=math.nan)


def _write_film_element(group: h5py.Group, element: FilmElement) -> None:
    group.attrs["description"] = ("the film with the face contact between the rings (axial; with "
                                  "tilt its 3x3 force-and-moment matrices): the model is M, C, K "
                                  "plus this element")
    write_scale(group, "side", ["stationary", "rotating"], "-",
                "the two ends of the element, stationary side first")
    stored = element.to_dict()
    if element.has_tilt or element.film_stiffness_high_frequency is not None:
        for dim in ("generalized_force", "generalized_coordinate"):
            write_scale(group, dim, list(ROWS), "-", "the film's generalized coordinates "
                        "(z, ay, az): relative gap and tilts; as forces (F, M_y, M_z)")
    if element.has_tilt:
        write_scale(group, "tilt_side", ["stationary y", "stationary z", "rotating y",
                                         "rotating z"], "-", "the tilt coordinates joined")
    if element.harmonic_frequency is not None:
        write_scale(group, "harmonic", np.arange(1, len(element.harmonic_frequency) + 1), "1",
                    "the frequencies at which the film's exact impedance is given")
    for field in declarations(element):
        if field in stored:
            write_declared(group, element, field)


def _write_spectrum(group: h5py.Group, spectrum: Spectrum) -> None:
    group.attrs["description"] = "one-sided amplitude spectrum of the opening force"
    group.attrs["window"] = spectrum.window
    group.attrs["signal_units"] = spectrum.signal_units
    write_scale(group, "frequency", spectrum.frequency, "Hz", "bin frequency")
    write_scale(group, "peak", np.arange(1, len(spectrum.peak_frequency) + 1), "1",
                "peak rank, largest first")
    units = spectrum.units
    for field, dims in declarations(spectrum).items():
        if dims["dims"] and field != "frequency":
            write_array(group, field, getattr(spectrum, field), units[field],
                        dims["description"], dims["dims"])


def read(path) -> dict:
    """Everything in a dynamics file: name -> value (`spectrum`, `film_element` dicts), plus
    `provenance`."""
    with h5py.File(path, "r") as h5file:
        content = read_group(h5file)
        content["spectrum"]["window"] = str(h5file["spectrum"].attrs["window"])
        content["provenance"] = read_provenance(h5file)
    return content


def read_model(path) -> LinearModel:
    """The linear model of the run in a dynamics file: M, C, K and the film element (not the
    time histories)."""
    with h5py.File(path, "r") as h5file:
        matrices = {name: read_dataset(h5file[name]) for name in ("M", "C", "K")}
        element = read_declared(h5file["film_element"], FilmElement)
        return LinearModel(dof=tuple(read_dataset(h5file["dof"])), film=element, **matrices)


def read_response(path) -> TimeResponse:
    """The time response a dynamics file holds (no velocities: the file does not keep them)."""
    with h5py.File(path, "r") as h5file:
        values = {name: read_dataset(h5file[name]) for name in
                  ("time", "q", "force", "opening_force", "speed", "sample_rate", "film_load")}
        internal = (read_dataset(h5file["film_internal_displacement"])
                    if "film_internal_displacement" in h5file else None)
        return TimeResponse(dof=tuple(read_dataset(h5file["dof"])), velocity=None,
                            film_internal_displacement=internal, **values)


def read_spectrum(path) -> Spectrum:
    """The opening-force spectrum a dynamics file holds."""
    with h5py.File(path, "r") as h5file:
        group = h5file["spectrum"]
        values = {name: np.atleast_1d(read_dataset(group[name])) for name in
                  ("frequency", "amplitude", "peak_frequency", "peak_amplitude", "peak_floor")}
        return Spectrum(**values, window=str(group.attrs["window"]),
                        sample_rate=float(h5file["sample_rate"][()]),
                        signal_units=str(group.attrs["signal_units"]))


__all__ = ["write", "read", "read_model", "read_response", "read_spectrum", "DOF"]
