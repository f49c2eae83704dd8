"""The film file of one speed, ``results/<study>/film/<n>rpm.h5``: mesh, nodal fields, coefficients.

Layout (root group; every dataset has ``units`` and ``description``)::

    points (node, coordinate)      m      node coordinates (P2: vertices, then edge midpoints)
    cells (cell, cell_node)        1      node indices, meshio ordering; attribute cell_type
    pressure, film_thickness, cavitated (node)
    center_of_pressure (coordinate)
    film_moment (tilt_axis)        N m    static moments M_y, M_z of the film pressure
    film_stiffness_matrix, film_damping_matrix (generalized_force, generalized_coordinate)
                                          3×3 over (z, ay, az); SI units per entry in the
                                          attribute entry_units (N/m, N/rad, N m/m, N m/rad, ...)
    load, stiffness, damping, leakage_inner, leakage_outer, friction_torque, ... (0-d)
    speed (rad/s), speed_rpm (rpm)
    timings/mesh, timings/assembly, timings/solve, timings/coefficients (s)
    rings/ (thermal.model rings)   each ring's nodes (r, z), quad9 cells, temperature, and
                                   with thermal coning its displacement and the face separation

Open it with ``xarray.open_dataset(path, engine="h5netcdf")`` (and ``group="timings"``).
"""

from __future__ import annotations

import h5py

from fem import FilmResult
from fem.film.coefficients import COORDINATES
from fem.outputs import HARMONIC_ORDERS

from sealio.speeds import to_rpm
from sealio.hdf5 import (atomic_h5, declarations, provenance, read_group, read_provenance,
                         write_array, write_declared, write_scale)

#: FilmResult fields that are not a dataset of their own: an attribute of `cells`, a group.
_NOT_DATASETS = ("cell_type", "timings")


def write(result, path, params: dict, source=None, rings=None) -> None:
    """Write a `fem.FilmResult` to `path` atomically: every declared field under its own name
    (units, description and dimensions from `fem.FilmResult`'s declarations), with `params` (the
    config values used, e.g. `sealio.params.film_params(cfg)`) and the git revision of the
    folder `source` (the workflow that ran) as provenance. `rings` (a `fem.thermal.RingsState`,
    thermal.model rings): group ``rings`` with each ring's mesh and temperature, and its
    displacement with thermal coning (every field of `fem.rings.RingTemperature` and
    `fem.rings.RingDeformation` as declared there)."""
    declared = declarations(result)
    with atomic_h5(path) as h5file:
        h5file.attrs.update(provenance(params, source))
        write_scale(h5file, "coordinate", ["x", "y"], "-", "Cartesian axis in the plane of the face")
        write_coefficient_scales(h5file)
        for name in declared:
            if name not in _NOT_DATASETS:
                write_declared(h5file, result, name)
        h5file["cells"].attrs["cell_type"] = result.cell_type
        if rings is not None:
            _write_rings(h5file.create_group("rings"), rings)
        write_array(h5file, "speed_rpm", to_rpm(result.speed), "rpm", "shaft speed")
        timings = h5file.create_group("timings")
        timings.attrs["description"] = declared["timings"]["description"]
        for stage, seconds in result.timings.items():
            write_array(timings, stage, seconds, declared["timings"]["units"],
                        f"wall-clock time of the {stage} stage")


def write_coefficient_scales(group: h5py.Group) -> None:
    """The labelled dimensions of the film's tilt coefficients and moments in `group` (the film
    file, and the map and study files that tabulate them over speed)."""
    write_scale(group, "generalized_force", list(COORDINATES), "-",
                "the generalised force of each coordinate: F (z), M_y (ay), M_z (az)")
    write_scale(group, "generalized_coordinate", list(COORDINATES), "-",
                "relative axial gap z (m) and tilts ay, az (rad) of the stationary face")
    write_scale(group, "tilt_axis", ["y", "z"], "-",
                "axis of the relative tilt and of its moment: M_y (ay), M_z (az)")
    write_scale(group, "harmonic_order", list(HARMONIC_ORDERS), "1",
                "multiple of the shaft speed at which the film's impedance is given exactly")


def _write_rings(group, rings) -> None:
    group.attrs["description"] = ("the rings' meridian sections (r, z) at the thermal "
                                  "equilibrium: temperature and thermoelastic displacement")
    write_scale(group, "coordinate", ["r", "z"], "-", "axis of the meridian section")
    write_scale(group, "component", ["r", "z"], "-", "displacement component")
    for name in declarations(rings.temperature):
        write_declared(group, rings.temperature, name)
    if rings.deformation is not None:
        for name in declarations(rings.deformation):
            if name != "radii":  # the temperature's radii
                write_declared(group, rings.deformation, name)


def read(path) -> dict:
    """Everything in a film file: name -> value (arrays, floats; `timings` a dict), plus
    `cell_type` and `provenance` (root attributes, config parsed)."""
    with h5py.File(path, "r") as h5file:
        content = read_group(h5file)
        content["cell_type"] = str(h5file["cells"].attrs["cell_type"])
        content["provenance"] = read_provenance(h5file)
    return content


def read_result(path) -> FilmResult:
    """The `fem.FilmResult` a film file holds (every declared field, as written)."""
    content = read(path)
    return FilmResult(**{name: content[name] for name in declarations(FilmResult)})
