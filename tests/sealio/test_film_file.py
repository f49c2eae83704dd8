"""sealio.film_file: a real (coarse) film solve written, read back and opened in xarray."""

import dataclasses
import math

import h5py
import numpy as np
import xarray as xr

from fem import FilmResult
from sealio import film_file


def test_every_film_result_field_is_in_the_file(study):
    content = film_file.read(study.film_files[0])
    film = study.films[0]
    for field in dataclasses.fields(FilmResult):
        assert field.name in content, field.name
        stored, original = content[field.name], getattr(film, field.name)
        if isinstance(original, dict):
            assert stored == original
        elif isinstance(original, str):
            assert stored == original
        else:
            np.testing.assert_array_equal(stored, original, err_msg=field.name)
    assert isinstance(content["speed_rpm"], float)
    assert math.isclose(content["speed_rpm"], 800.0, rel_tol=1e-14)


def test_every_dataset_has_units_and_a_description(study):
    with h5py.File(study.film_files[0], "r") as h5file:
        datasets = []
        h5file.visititems(
            lambda name, item: datasets.append(item) if isinstance(item, h5py.Dataset) else None
        )
        for dataset in datasets:
            assert dataset.attrs["units"] and dataset.attrs["description"], dataset.name
        assert (
            h5file["pressure"].attrs["units"] == "Pa"
            and h5file["stiffness"].attrs["units"] == "N/m"
        )


def test_the_film_file_opens_in_xarray_with_named_dimensions(study):
    film = study.films[0]
    with xr.open_dataset(study.film_files[0], engine="h5netcdf") as ds:
        assert ds["points"].dims == ("node", "coordinate")
        assert list(ds["coordinate"].values) == ["x", "y"]
        assert (
            ds["cells"].dims == ("cell", "cell_node")
            and ds.sizes["cell_node"] == film.cells.shape[1]
        )
        assert ds["pressure"].dims == ("node",) and ds.sizes["node"] == len(film.pressure)
        np.testing.assert_array_equal(ds["points"].sel(coordinate="y").values, film.points[:, 1])
        assert float(ds["load"]) == film.load and ds["load"].attrs["units"] == "N"
        assert float(ds["center_of_pressure"].sel(coordinate="x")) == film.center_of_pressure[0]
        assert ds.attrs["git_revision"] and "face" in ds.attrs["config"]
    with xr.open_dataset(study.film_files[0], group="timings", engine="h5netcdf") as timings:
        assert set(timings.data_vars) == set(film.timings)
        assert all(timings[name].attrs["units"] == "s" for name in timings.data_vars)


def test_provenance_records_the_film_config(study):
    provenance = film_file.read(study.film_files[0])["provenance"]
    assert provenance["config"]["face"] == study.cfg["face"]
    assert set(provenance["config"]) == {"face", "fluid", "pressure", "contact", "mesh",
                                         "operating", "closing", "thermal", "rings"}


def test_the_file_gives_back_the_film_result(study):
    back = film_file.read_result(study.film_files[0])
    film = study.films[0]
    for field in dataclasses.fields(FilmResult):
        stored, original = getattr(back, field.name), getattr(film, field.name)
        if isinstance(original, (dict, str)):
            assert stored == original, field.name
        else:
            np.testing.assert_array_equal(stored, original, err_msg=field.name)
