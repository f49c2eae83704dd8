"""sealio.hdf5: atomic writes, self-describing arrays that xarray reads, provenance."""

import datetime
import json
import platform
import re
import subprocess

import h5py
import numpy as np
import pytest
import xarray as xr

from sealio.hdf5 import (
    COMPRESS_ABOVE,
    atomic_h5,
    provenance,
    read_group,
    read_provenance,
    write_array,
    write_scale,
)


def _leftovers(folder):
    return sorted(p.name for p in folder.iterdir() if p.name.startswith("."))


def test_atomic_write_replaces_the_file_on_success(tmp_path):
    path = tmp_path / "out.h5"
    with atomic_h5(path) as h5file:
        write_array(h5file, "load", 1.0, "N", "first")
    with atomic_h5(path) as h5file:
        write_array(h5file, "load", 2.0, "N", "second")
    with h5py.File(path, "r") as h5file:
        assert h5file["load"][()] == 2.0
    assert _leftovers(tmp_path) == []


def test_atomic_write_leaves_the_old_file_when_the_writer_raises(tmp_path):
    path = tmp_path / "out.h5"
    with atomic_h5(path) as h5file:
        write_array(h5file, "load", 1.0, "N", "the good one")
    before = path.read_bytes()
    with pytest.raises(RuntimeError, match="midway"):
        with atomic_h5(path) as h5file:
            write_array(h5file, "load", 99.0, "N", "half written")
            raise RuntimeError("writer failed midway")
    assert path.read_bytes() == before
    assert _leftovers(tmp_path) == []


def test_atomic_write_creates_nothing_when_the_first_write_fails(tmp_path):
    path = tmp_path / "sub" / "new.h5"
    with pytest.raises(ValueError, match="units"):
        with atomic_h5(path) as h5file:
            write_array(h5file, "load", 1.0, "", "no units")
    assert not path.exists()
    assert _leftovers(path.parent) == []


def test_the_next_write_clears_what_a_killed_writer_left(tmp_path):
    path = tmp_path / "out.h5"
    # a writer killed with SIGKILL runs no cleanup: its half-written file stays where it was staged
    staging = tmp_path / ".out.h5.partial"
    staging.mkdir()
    (staging / "out.h5").write_bytes(b"truncated")
    with atomic_h5(path) as h5file:
        write_array(h5file, "load", 1.0, "N", "complete")
    with h5py.File(path, "r") as h5file:
        assert h5file["load"][()] == 1.0
    assert _leftovers(tmp_path) == []


def _sample_file(path):
    time = np.linspace(0.0, 1.0, 5)
    with atomic_h5(path) as h5file:
        h5file.attrs.update(provenance({"face": {"inner_radius": 0.0315}}))
        write_scale(h5file, "time", time, "s", "sample times")
        write_scale(h5file, "dof", ["x1", "y1", "theta1"], "-", "coordinate names")
        write_array(
            h5file,
            "q",
            np.outer(time, [1.0, 2.0, 3.0]),
            "m or rad",
            "displacement",
            ("time", "dof"),
        )
        write_array(h5file, "natural_frequency", [10.0, 20.0], "Hz", "undamped", ("mode",))
        write_array(h5file, "load", 3.5, "N", "opening force")
        write_array(
            h5file, "cavitated", np.array([True, False, True]), "1", "on the bound", ("dof",)
        )
        group = h5file.create_group("spectrum")
        write_scale(group, "frequency", [0.0, 1.0, 2.0], "Hz", "bin frequency")
        write_array(
            group, "amplitude", [0.5, 1.5, 0.25], "N", "one-sided amplitude", ("frequency",)
        )
    return time


def test_every_dataset_has_units_and_description(tmp_path):
    path = tmp_path / "a.h5"
    _sample_file(path)
    seen = []
    with h5py.File(path, "r") as h5file:
        h5file.visititems(
            lambda name, item: (
                seen.append((name, dict(item.attrs))) if isinstance(item, h5py.Dataset) else None
            )
        )
    assert {name for name, _ in seen} == {
        "time",
        "dof",
        "q",
        "mode",
        "natural_frequency",
        "load",
        "cavitated",
        "spectrum/frequency",
        "spectrum/amplitude",
    }
    for name, attrs in seen:
        assert attrs["units"] and attrs["description"], name


def test_xarray_sees_named_dimensions_and_coordinates(tmp_path):
    path = tmp_path / "a.h5"
    time = _sample_file(path)
    with xr.open_dataset(path, engine="h5netcdf") as root:
        assert root["q"].dims == ("time", "dof")
        np.testing.assert_array_equal(root["time"].values, time)
        assert list(root["dof"].values) == ["x1", "y1", "theta1"]
        assert root["q"].sel(dof="theta1").values[-1] == 3.0
        # the index scale of a dimension without coordinate values
        np.testing.assert_array_equal(root["mode"].values, [0, 1])
        assert root["load"].dims == () and float(root["load"]) == 3.5
        assert root["load"].attrs["units"] == "N"
        assert root["time"].attrs["units"] == "s"
        assert root["time"].dtype == np.float64  # "s" must not be decoded as a timedelta
        np.testing.assert_array_equal(root["cavitated"].values, [1, 0, 1])
        assert json.loads(root.attrs["config"]) == {"face": {"inner_radius": 0.0315}}
    with xr.open_dataset(path, group="spectrum", engine="h5netcdf") as spectrum:
        assert spectrum["amplitude"].dims == ("frequency",)
        assert float(spectrum["amplitude"].sel(frequency=1.0)) == 1.5
        assert spectrum["frequency"].attrs["units"] == "Hz"


def test_large_arrays_are_chunked_and_compressed_small_ones_are_not(tmp_path):
    with atomic_h5(tmp_path / "c.h5") as h5file:
        big = write_array(h5file, "big", np.zeros(COMPRESS_ABOVE + 1), "1", "large", ("n_big",))
        small = write_array(h5file, "small", np.zeros(10), "1", "small", ("n_small",))
        assert big.compression == "gzip" and big.shuffle and big.chunks is not None
        assert small.compression is None and small.chunks is None


def test_read_group_round_trip(tmp_path):
    path = tmp_path / "a.h5"
    time = _sample_file(path)
    with h5py.File(path, "r") as h5file:
        content = read_group(h5file)
        meta = read_provenance(h5file)
    np.testing.assert_array_equal(content["time"], time)
    assert content["load"] == 3.5 and isinstance(content["load"], float)
    assert list(content["dof"]) == ["x1", "y1", "theta1"]
    np.testing.assert_array_equal(content["spectrum"]["amplitude"], [0.5, 1.5, 0.25])
    assert meta["config"] == {"face": {"inner_radius": 0.0315}}
    assert "numpy" in meta["software"]


def test_provenance_attributes():
    attributes = provenance(
        {"speeds_rpm": [800, np.float64(1200.0)], "mesh": {"order": np.int64(2)}}
    )
    assert json.loads(attributes["config"]) == {"mesh": {"order": 2}, "speeds_rpm": [800, 1200.0]}
    created = datetime.datetime.fromisoformat(attributes["created_utc"])
    assert created.utcoffset() == datetime.timedelta(0)
    assert attributes["sealdyn_version"] == "0.1.0"
    assert re.fullmatch(r"[0-9a-f]{40}(-dirty)?|unknown", attributes["git_revision"])
    software = json.loads(attributes["software"])
    assert software["numpy"] == np.__version__ and software["h5py"] == h5py.__version__
    assert software["python"] == platform.python_version()


def test_the_revision_is_that_of_the_source_folder_given(tmp_path):
    from samples import REPOSITORY

    head = subprocess.run(["git", "-C", str(REPOSITORY), "rev-parse", "HEAD"],
                          capture_output=True, text=True, check=True).stdout.strip()
    recorded = provenance({}, source=REPOSITORY / "workflow" / "scripts")["git_revision"]
    assert recorded.removesuffix("-dirty") == head
    assert provenance({})["git_revision"] == "unknown"
    assert provenance({}, source=tmp_path)["git_revision"] == "unknown"


@pytest.mark.parametrize(
    "call, match",
    [
        (
            lambda g: write_array(g, "q", np.zeros((2, 3)), "m", "d", ("time",)),
            r"q: dims \('time',\) name 1 axes",
        ),
        (lambda g: write_array(g, "q", np.zeros(3), "m", "", ("time",)), "q: description"),
        (lambda g: write_array(g, "q", np.zeros(3), "m", "d", ("q",)), "q: a coordinate"),
        (lambda g: write_array(g, "q", {"a": 1}, "m", "d"), "q: cannot store"),
        (
            lambda g: write_scale(g, "t", np.zeros((2, 2)), "s", "d"),
            "t: a dimension scale must be 1-D",
        ),
    ],
)
def test_bad_arrays_are_rejected_naming_the_dataset(tmp_path, call, match):
    with h5py.File(tmp_path / "bad.h5", "w") as h5file:
        with pytest.raises(ValueError, match=match):
            call(h5file)


def test_a_scale_of_another_length_is_rejected(tmp_path):
    with h5py.File(tmp_path / "bad.h5", "w") as h5file:
        write_scale(h5file, "time", np.arange(4.0), "s", "t")
        with pytest.raises(ValueError, match="q: dimension 'time' has 4 values"):
            write_array(h5file, "q", np.zeros(5), "m", "d", ("time",))


def test_provenance_needs_a_dict():
    with pytest.raises(ValueError, match="params must be a dict"):
        provenance([1, 2])
