"""The map files of a study, ``results/<study>/map/<film>/batch<i>.h5``: the film of a batch of
speeds, every scalar of `fem.FilmResult` over the dimension ``speed`` (rpm), and its small
per-speed arrays (the tilt coefficients' 3x3 matrices and the moments, where the film has them)
over (speed, ...).

The study job joins the batches of a film (`read`) and builds the stability map and the
harmonic response from them; the batches are the unit of work, not of reading.
"""

from __future__ import annotations

from types import SimpleNamespace

import h5py
import numpy as np

from fem import FilmResult
from sealio.film_file import write_coefficient_scales
from sealio.hdf5 import (atomic_h5, declarations, provenance, read_dataset, read_provenance,
                         write_declared_values, write_scale)

#: The scalar fields of FilmResult a map keeps (not the nodal fields, not the timings; the speed
#: is the scale, in rpm).
SCALARS = tuple(name for name, declared in declarations(FilmResult).items()
                if not declared["dims"] and name not in ("timings", "cell_type", "speed"))
#: The per-speed arrays a map keeps: the film's generalized-force matrices and moments, and its
#: impedance at 1x and 2x the speed.
SMALL_DIMS = ("generalized_force", "generalized_coordinate", "tilt_axis", "harmonic_order")
ARRAYS = tuple(name for name, declared in declarations(FilmResult).items()
               if declared["dims"] and set(declared["dims"]) <= set(SMALL_DIMS))
#: The reduced element of the film's impedance: its state arrays, of `impedance_order` states
#: at each speed, padded with zeros to the batch's largest order (a map file holds arrays over
#: speed); `read` gives each speed its own states back.
STATE_ARRAYS = ("impedance_internal", "impedance_input", "impedance_output")
STATE_DIMS = {"state", "state_j"}


def _padded(value: np.ndarray, dims, order: int) -> np.ndarray:
    width = [(0, order - size if dim in STATE_DIMS else 0) for dim, size in zip(dims, value.shape)]
    return np.pad(value, width)


def _unpadded(value: np.ndarray, dims, order: int) -> np.ndarray:
    return value[tuple(slice(0, order) if dim in STATE_DIMS else slice(None) for dim in dims)]


def write(path, speeds_rpm, films, params: dict, source=None) -> None:
    """Write the films (fem.FilmResult, one per speed of `speeds_rpm`) of one batch atomically;
    `params`: the film config of the map (provenance, with the git revision of `source`)."""
    if len(films) != len(speeds_rpm) or not films:
        raise ValueError(f"need one film per speed: {len(films)} films, {len(speeds_rpm)} speeds")
    declared = declarations(FilmResult)
    with atomic_h5(path) as h5file:
        h5file.attrs.update(provenance(params, source))
        write_scale(h5file, "speed", speeds_rpm, "rpm", "shaft speed")
        write_coefficient_scales(h5file)
        for name in SCALARS + ARRAYS:
            write_declared_values(h5file, name, np.stack([getattr(film, name) for film in films]),
                                  declared[name], leading=("speed",))
        order = max(film.impedance_order for film in films)
        for name in STATE_ARRAYS:
            dims = declared[name]["dims"]
            write_declared_values(h5file, name, np.stack([
                _padded(np.asarray(getattr(film, name)), dims, order) for film in films]),
                declared[name], leading=("speed",))


def read(paths) -> tuple[np.ndarray, dict, list]:
    """The batches `paths` joined: (speeds in rpm, ascending; name -> array over speed;
    one row per speed with the scalars as attributes, as
    `sealio.film_element.FilmOverrides.element` reads a film), and the provenance of the first batch under the name ``provenance``."""
    columns: dict[str, list] = {}
    speeds = []
    provenance = None
    for path in paths:
        with h5py.File(path, "r") as h5file:
            speeds.extend(np.atleast_1d(h5file["speed"][()]))
            for name in SCALARS:
                columns.setdefault(name, []).extend(np.atleast_1d(read_dataset(h5file[name])))
            for name in ARRAYS:
                columns.setdefault(name, []).extend(read_dataset(h5file[name]))
            orders = np.atleast_1d(read_dataset(h5file["impedance_order"]))
            for name in STATE_ARRAYS:
                dims = declarations(FilmResult)[name]["dims"]
                columns.setdefault(name, []).extend(
                    _unpadded(value, dims, int(order))
                    for value, order in zip(read_dataset(h5file[name]), orders))
            provenance = provenance or read_provenance(h5file)
    order = np.argsort(speeds, kind="stable")
    table = {name: (np.asarray(values)[order] if name not in STATE_ARRAYS
                    else [values[i] for i in order]) for name, values in columns.items()}
    rows = [SimpleNamespace(**{name: table[name][i] for name in table}) for i in range(len(order))]
    table["provenance"] = provenance
    return np.asarray(speeds)[order], table, rows
