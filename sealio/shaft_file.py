"""The shaft file of a study, ``results/<study>/shaft.h5``: the lateral bending stiffness at the
two ring positions, ours beside the paper's.

Layout (root group; every dataset has ``units`` and ``description``)::

    ring, ring_j (2)                      the two ring positions: stationary (L1), rotating (L1 + L2)
    position (ring)                       m
    flexibility, flexibility_beam_fe (ring, ring_j)      m/N   superposition; Hermite beam FE
    stiffness, paper_stiffness (ring, ring_j)            N/m   ours (inverse flexibility); the paper's
    station_dof (3); stiffness_with_slope (station_dof, station_dof_j)   the deflections at both
                                          rings and the slope at the rotating one (N/m, N/rad, N m/rad)
    angular_stiffness                     N m/rad  the slope's, both stations force-free
    beam_fe_difference, condensed_stiffness, sign_flip_*, reproducing_* (0-d or ring)

Open it with ``xarray.open_dataset(path, engine="h5netcdf")``.
"""

from __future__ import annotations

import h5py
import numpy as np

from sealio.hdf5 import atomic_h5, provenance, read_group, read_provenance, write_array, write_scale

MATRIX = ("ring", "ring_j")


def write(path, shaft, flexibility, stiffness, beam_flexibility, beam_elements: int, comparison,
          condensed_stiffness: float, stiffness_with_slope, params: dict, source=None) -> None:
    """Write the shaft stiffness atomically to `path`.

    shaft: dynamics.ShaftParameters; flexibility (m/N), stiffness (N/m): 2x2 by superposition;
    beam_flexibility (m/N): 2x2 from `beam_elements` Hermite beam elements; comparison:
    dynamics.shaft.paper_comparison(shaft); condensed_stiffness (N/m): what y3/z3 see;
    stiffness_with_slope: the 3x3 with the slope at the rotating ring
    (`dynamics.shaft.shaft_stiffness_with_slope`, what the tilt model's seat sits on); params:
    the config values used (`sealio.params.shaft_params(cfg)`), recorded as provenance with the
    git revision of the folder `source`.
    """
    difference = np.abs(beam_flexibility - flexibility).max() / np.abs(flexibility).max()
    with atomic_h5(path) as file:
        file.attrs.update(provenance(params, source))
        for dim in MATRIX:
            write_scale(file, dim, ["stationary", "rotating"], "-",
                        "ring position on the shaft: stationary ring (L1), rotating ring (L1 + L2)")
        write_array(file, "position", shaft.ring_positions, "m",
                    "distance of the ring from the left support", dims=("ring",))
        write_array(file, "flexibility", flexibility, "m/N",
                    "lateral flexibility, superposition of point-load deflections (eq. 7)",
                    dims=MATRIX)
        write_array(file, "stiffness", stiffness, "N/m",
                    "lateral stiffness, inverse of the flexibility (eq. 8)", dims=MATRIX)
        write_array(file, "flexibility_beam_fe", beam_flexibility, "m/N",
                    f"lateral flexibility from {beam_elements} Hermite beam elements "
                    "(independent check)", dims=MATRIX)
        write_array(file, "beam_fe_difference", difference, "1",
                    "max |beam FE - superposition| / max |superposition| of the flexibility")
        write_array(file, "paper_stiffness", comparison.paper, "N/m",
                    "the paper's printed stiffness matrix (negative diagonal: no stable beam)",
                    dims=MATRIX)
        write_array(file, "condensed_stiffness", condensed_stiffness, "N/m",
                    "stiffness of the shaft coordinate y3/z3: deflection at the rotating ring, "
                    "stationary-ring point force-free (1/delta22)")
        stations = ["deflection_stationary", "deflection_rotating", "slope_rotating"]
        write_scale(file, "station_dof", stations, "-", "the shaft at the rings: deflection (m) "
                    "at each, slope (rad) at the rotating ring")
        write_scale(file, "station_dof_j", stations, "-", "as station_dof")
        write_array(file, "stiffness_with_slope", stiffness_with_slope, "N/m; N/rad; N m/rad",
                    "stiffness over the deflections at both rings and the slope at the rotating "
                    "ring (deflection rows/columns N/m, mixed N/rad, slope N m/rad)",
                    dims=("station_dof", "station_dof_j"))
        write_array(file, "angular_stiffness", 1.0 / np.linalg.inv(stiffness_with_slope)[2, 2],
                    "N m/rad", "moment per rotation of the shaft at the rotating ring, both "
                    "stations force-free: 3 E I L^2 / (a^3 + b^3)")
        write_array(file, "sign_flip_youngs_modulus", comparison.sign_flip_youngs_modulus, "Pa",
                    "E bringing our matrix closest to minus the paper's (least squares)")
        write_array(file, "sign_flip_residual", comparison.sign_flip_residual, "1",
                    "relative misfit left at that E (0: the paper's matrix reproduced)")
        write_array(file, "reproducing_position", np.array(comparison.reproducing_positions), "m",
                    "load points at which minus the paper's matrix is a simply supported beam's "
                    "stiffness", dims=("ring",))
        write_array(file, "reproducing_youngs_modulus", comparison.reproducing_youngs_modulus,
                    "Pa", "E that those load points need with this diameter")


def read(path) -> dict:
    """Everything in a shaft file: name -> value, plus `provenance` (root attributes)."""
    with h5py.File(path, "r") as h5file:
        content = read_group(h5file)
        content["provenance"] = read_provenance(h5file)
    return content


def model_stiffness(path) -> np.ndarray:
    """The shaft stiffness the dynamics model takes from the file at `path`: the 3x3 with the
    slope at the rotating ring (N/m, N/rad, N m/rad)."""
    return read(path)["stiffness_with_slope"]
