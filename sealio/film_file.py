"""The film file of one speed, ``results/<study>/film/<n>rpm.h5``: mesh, nodal fields, coefficients.

Layout (root group; every dataset has ``units`` and ``description``)::

    points (node, coordinate)      m      node coordinates (P2: vertices, then edge midpoints)
    cells (cell, cell_node)        1      node indices, meshio ordering; attribute cell_type
    pressure, film_thickness, cavitated (node)
    center_of_pressure (coordinate)
    load, stiffness, damping, leakage_inner, leakage_outer, friction_torque, ... (0-d)
    speed (rad/s), speed_rpm (rpm)
    timings/mesh, timings/assembly, timings/solve, timings/coefficients (s)

Open it with ``xarray.open_dataset(path, engine="h5netcdf")`` (and ``group="timings"``).
"""

from __future__ import annotations

import math

import h5py

from sealio.hdf5 import atomic_h5, provenance, read_group, read_provenance, write_array, write_scale

#: Fields of fem.FilmResult stored under their own name: (name, units, dims, description).
FIELDS = (
    ("points", "m", ("node", "coordinate"), "node coordinates (P2: vertices, then edge midpoints)"),
    ("cells", "1", ("cell", "cell_node"), "node indices of each triangle, meshio ordering"),
    ("pressure", "Pa", ("node",), "absolute film pressure"),
    ("film_thickness", "m", ("node",), "film gap h"),
    ("cavitated", "1", ("node",), "1 where the node is on the cavitation bound p = p_cav"),
    ("center_of_pressure", "m", ("coordinate",), "centre of pressure of the opening force"),
    ("load", "N", (), "opening force W = integral of p dA over the face"),
    ("stiffness", "N/m", (), "axial film stiffness k_e = -dW/dh0"),
    ("damping", "N s/m", (), "axial squeeze-film damping c_e = -dW/d(dh/dt)"),
    ("leakage_inner", "m3/s", (),
     "volume flow leaving the film through r = r_i, positive radially inwards"),
    ("leakage_outer", "m3/s", (),
     "volume flow entering the film through r = r_o, positive radially inwards"),
    ("friction_torque", "N m", (),
     "viscous torque of the film on the rotating face (Couette + pressure parts)"),
    ("friction_torque_couette", "N m", (), "Couette (shear) part of the friction torque"),
    ("friction_torque_pressure", "N m", (), "pressure-gradient part of the friction torque"),
    ("friction_power", "W", (), "friction torque times |speed|"),
    ("cavitation_fraction", "1", (), "cavitated area / face area"),
    ("contact_stiffness", "N/m", (), "Hertz contact stiffness k_c of the faces"),
    ("contact_stiffness_combined", "N/m", (),
     "k_nx3 = (1/k_e + 1/k_c)^-1, film and contact in series (0 when k_e <= 0)"),
    ("active_set_iterations", "1", (),
     "iterations of the cavitation (complementarity) solver, 0 without cavitation"),
    ("complementarity_residual", "Pa", (), "max violation of the complementarity conditions"),
    ("unknowns", "1", (), "number of pressure unknowns (nodes)"),
    ("speed", "rad/s", (), "angular speed of the rotating face (sign = direction)"),
)


def write(result, path, params: dict) -> None:
    """Write a `fem.FilmResult` to `path` atomically, with `params` (the config values used,
    e.g. `sealio.config.film_params(cfg)`) as provenance."""
    with atomic_h5(path) as h5file:
        h5file.attrs.update(provenance(params))
        write_scale(h5file, "coordinate", ["x", "y"], "-", "Cartesian axis in the plane of the face")
        for name, units, dims, description in FIELDS:
            write_array(h5file, name, getattr(result, name), units, description, dims)
        h5file["cells"].attrs["cell_type"] = result.cell_type
        write_array(h5file, "speed_rpm", result.speed * 30.0 / math.pi, "rpm", "shaft speed")
        timings = h5file.create_group("timings")
        timings.attrs["description"] = "wall-clock time of the solver stages"
        for stage, seconds in result.timings.items():
            write_array(timings, stage, seconds, "s", f"wall-clock time of the {stage} stage")


def read(path) -> dict:
    """Everything in a film file: name -> value (arrays, floats; `timings` a dict), plus
    `cell_type` and `provenance` (root attributes, config parsed)."""
    with h5py.File(path, "r") as h5file:
        content = read_group(h5file)
        content["cell_type"] = str(h5file["cells"].attrs["cell_type"])
        content["provenance"] = read_provenance(h5file)
    return content
