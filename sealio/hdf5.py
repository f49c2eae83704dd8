"""HDF5 building blocks of every result file: atomic writing, self-describing arrays, provenance.

Every dataset carries ``units`` ("1" for dimensionless, "-" for labels) and ``description``;
every dimension is an HDF5 dimension scale in the same group, named after the dimension, so that
``xarray.open_dataset(path, group=..., engine="h5netcdf")`` shows named dimensions with
coordinates. A dimension without natural coordinate values (a node, a mode) gets an index scale.
"""

from __future__ import annotations

import contextlib
import dataclasses
import datetime
import importlib.metadata
import json
import platform
import subprocess
from pathlib import Path

import h5py
import numpy as np

from sealio.atomic import staged_outputs

#: Arrays with more elements than this are chunked and compressed (gzip after byte shuffling).
COMPRESS_ABOVE = 10_000

#: Packages whose versions each file records beside sealdyn's own.
_RECORDED_PACKAGES = ("sealdyn", "numpy", "scipy", "scikit-fem", "h5py")


@contextlib.contextmanager
def atomic_h5(path):
    """Open a new HDF5 file that appears at `path` only once it is complete.

    Written in a hidden staging folder beside `path` and renamed over it on success
    (`sealio.atomic.staged_outputs`); on any exception an existing file at `path` is left
    untouched, and what a killed writer left behind is cleared by the next write.
    """
    with staged_outputs(path) as (temporary,), h5py.File(temporary, "x") as h5file:
        yield h5file


def _storable(name: str, data) -> np.ndarray:
    array = np.asarray(data)
    if array.dtype.kind in "US" or (
        array.dtype.kind == "O" and all(isinstance(v, str) for v in array.flat)
    ):
        return np.array(array.tolist(), dtype=h5py.string_dtype())
    if array.dtype.kind == "b":
        # netCDF (and so xarray's h5netcdf engine) has no boolean type
        return array.astype(np.uint8)
    if array.dtype.kind not in "iuf":
        raise ValueError(
            f"{name}: cannot store data of dtype {array.dtype} (numbers, bools or strings only)"
        )
    return array


def _create(group: h5py.Group, name: str, data, units: str, description: str) -> h5py.Dataset:
    for label, text in (("units", units), ("description", description)):
        if not isinstance(text, str) or not text:
            raise ValueError(f"{name}: {label} must be a non-empty string, got {text!r}")
    array = _storable(name, data)
    options = {}
    if array.size > COMPRESS_ABOVE:
        options = {"chunks": True, "compression": "gzip", "shuffle": True}
    dataset = group.create_dataset(name, data=array, **options)
    dataset.attrs["units"] = units
    dataset.attrs["description"] = description
    return dataset


def write_scale(group: h5py.Group, name: str, values, units: str, description: str) -> h5py.Dataset:
    """The coordinate of dimension `name` in `group`: a 1-D dimension scale holding `values`."""
    values = np.asarray(values)
    if values.ndim != 1:
        raise ValueError(f"{name}: a dimension scale must be 1-D, got shape {values.shape}")
    dataset = _create(group, name, values, units, description)
    dataset.make_scale(name)
    return dataset


def write_array(
    group: h5py.Group, name: str, data, units: str, description: str, dims=()
) -> h5py.Dataset:
    """Dataset `name` in `group` with `units`, `description` and one named dimension per axis.

    dims: dimension names, one per axis of `data` (none for a scalar, stored 0-d). Each is the
    scale of that name in `group` (`write_scale`); where there is none yet, an index scale
    0, 1, ... is created. A scale whose length differs from the axis is a ValueError.
    """
    shape = np.shape(data)
    dims = tuple(dims)
    if len(dims) != len(shape):
        raise ValueError(
            f"{name}: dims {dims} name {len(dims)} axes, but the data has shape {shape}"
        )
    if name in dims:
        raise ValueError(f"{name}: a coordinate of its own dimension is written with write_scale")
    scales = []
    for dim, length in zip(dims, shape, strict=True):
        scale = group.get(dim)
        if scale is None:
            scale = write_scale(group, dim, np.arange(length), "1", f"index along {dim}")
        if scale.shape != (length,):
            raise ValueError(
                f"{name}: dimension {dim!r} has {scale.shape[0]} values in {group.name}, the data {length}"
            )
        scales.append(scale)
    dataset = _create(group, name, data, units, description)
    for axis, scale in enumerate(scales):
        dataset.dims[axis].attach_scale(scale)
    return dataset


def declarations(result_type) -> dict[str, dict]:
    """Field name -> {"units", "description", "dims"} of a result dataclass (type or instance),
    as its package declares them (``quantity(...)`` field metadata); undeclared fields are left
    out."""
    return {field.name: dict(field.metadata) for field in dataclasses.fields(result_type)
            if "units" in field.metadata}


def write_declared(group: h5py.Group, result, field: str, name: str | None = None,
                   description: str | None = None) -> None:
    """Field `field` of the result dataclass `result` as dataset `name` (default: the field's
    name) of `group`, with the units, description and dimensions its declaration gives
    (`description` replaces the declared one where a file needs more context). A complex field
    (netCDF has no complex type) becomes `<name>_amplitude` (its units) and `<name>_phase`
    (rad). A declaration with per-entry units (``entry_units``) puts them on the dataset as the
    attribute ``entry_units``, an array of strings shaped like the data."""
    declared = declarations(result)[field]
    name, value = name or field, getattr(result, field)
    description = description or declared["description"]
    if np.iscomplexobj(value):
        write_array(group, f"{name}_amplitude", np.abs(value), declared["units"],
                    f"{description}: amplitude", declared["dims"])
        write_array(group, f"{name}_phase", np.angle(value), "rad",
                    f"{description}: phase", declared["dims"])
        return
    write_declared_values(group, name, value, declared, description=description)


def write_declared_values(group: h5py.Group, name: str, values, declared: dict,
                          leading=(), description: str | None = None) -> h5py.Dataset:
    """`values` as dataset `name` of `group` with the units, description (or `description`),
    dimensions and per-entry units of the declaration `declared` (`declarations(...)[field]`),
    the dimensions `leading` first: ``("speed",)`` for a field tabulated over speed."""
    dataset = write_array(group, name, values, declared["units"],
                          description or declared["description"],
                          (*leading, *declared["dims"]))
    if "entry_units" in declared:
        dataset.attrs["entry_units"] = np.array(declared["entry_units"], dtype=h5py.string_dtype())
    return dataset


def read_declared(group: h5py.Group, result_type, **given):
    """A result dataclass `result_type` rebuilt from the datasets of `group` that
    `write_declared` wrote (a complex field from its `_amplitude` and `_phase`); `given`
    supplies the fields the group does not hold as such (e.g. a speed stored as a scale in
    other units)."""
    values = dict(given)
    for name in declarations(result_type):
        if name in values:
            continue
        if name in group and isinstance(group[name], h5py.Dataset):
            values[name] = read_dataset(group[name])
        elif f"{name}_amplitude" in group:
            values[name] = (read_dataset(group[f"{name}_amplitude"])
                            * np.exp(1j * read_dataset(group[f"{name}_phase"])))
    return result_type(**values)


def read_dataset(dataset: h5py.Dataset):
    """A dataset's values: a float/int/str for 0-d data, else a numpy array (str arrays decoded)."""
    if h5py.check_string_dtype(dataset.dtype) is not None:
        values = dataset.asstr()[()]
        return values if isinstance(values, str) else np.asarray(values, dtype=str)
    values = dataset[()]
    return values.item() if dataset.ndim == 0 else values


def read_group(group: h5py.Group) -> dict:
    """The datasets and subgroups of `group` as a nested dict (external links are not followed)."""
    content = {}
    for name in group:
        if isinstance(group.get(name, getlink=True), h5py.ExternalLink):
            continue
        item = group[name]
        content[name] = read_group(item) if isinstance(item, h5py.Group) else read_dataset(item)
    return content


def _git(folder: Path, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run(["git", "-C", str(folder), *args], capture_output=True, text=True,
                          timeout=10)


def git_revision(source) -> str:
    """HEAD commit of the git checkout that holds the folder `source` (the workflow that ran),
    with "-dirty" appended when tracked files differ from it; "unknown" for None or a folder
    outside a git checkout."""
    if source is None or not Path(source).is_dir():
        return "unknown"
    try:
        head = _git(Path(source), "rev-parse", "HEAD")
        changed = _git(Path(source), "diff", "--quiet", "HEAD")
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    if head.returncode != 0 or not head.stdout.strip():
        return "unknown"
    return head.stdout.strip() + ("-dirty" if changed.returncode == 1 else "")


def _versions() -> dict:
    versions = {"python": platform.python_version()}
    for package in _RECORDED_PACKAGES:
        try:
            versions[package] = importlib.metadata.version(package)
        except importlib.metadata.PackageNotFoundError:
            versions[package] = "unknown"
    return versions


def _jsonable(value):
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    raise TypeError(f"provenance: {type(value).__name__} {value!r} is not JSON serialisable")


def provenance(params: dict, source=None) -> dict:
    """Root attributes recording what produced a file.

    sealdyn_version (installed package), git_revision (`git_revision` of the folder `source`,
    e.g. the workflow's scripts folder; the installed packages do not know where their source
    lives), config (the config values
    used, as JSON with sorted keys), software (JSON: versions of Python and the numerical
    packages), created_utc (ISO 8601).
    """
    if not isinstance(params, dict):
        raise ValueError(
            f"params must be a dict of the config values used, got {type(params).__name__}"
        )
    versions = _versions()
    return {
        "sealdyn_version": versions.pop("sealdyn"),
        "git_revision": git_revision(source),
        "config": json.dumps(params, sort_keys=True, default=_jsonable),
        "software": json.dumps(versions, sort_keys=True),
        "created_utc": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
    }


def read_provenance(h5file: h5py.File) -> dict:
    """The provenance attributes of a file, with `config` and `software` parsed back from JSON."""
    attributes = {
        key: (value.decode() if isinstance(value, bytes) else str(value))
        for key, value in h5file.attrs.items()
    }
    for key in ("config", "software"):
        if key in attributes:
            attributes[key] = json.loads(attributes[key])
    return attributes
