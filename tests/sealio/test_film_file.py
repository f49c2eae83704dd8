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
    assert set(provenance["config"]) == {"face", "roughness", "fluid", "pressure", "contact", "mesh",
                                         "operating", "closing", "thermal", "rings", "impedance"}


def test_the_file_gives_back_the_film_result(study):
    back = film_file.read_result(study.film_files[0])
    film = study.films[0]
    for field in dataclasses.fields(FilmResult):
        stored, original = getattr(back, field.name), getattr(film, field.name)
        if isinstance(original, (dict, str)):
            assert stored == original, field.name
        else:
            np.testing.assert_array_equal(stored, original, err_msg=field.name)


def test_the_tilt_matrices_are_written_with_labelled_dimensions_and_units_per_entry(tmp_path):
    from fem import BoundaryPressures, FaceGeometry, Fluid, MeshOptions, solve_film

    face = FaceGeometry(0.0315, 0.0375, 3.43e-6, coning=1.5e-4, waviness_amplitude=0.5e-6,
                        waviness_count=1)
    film = solve_film(face, Fluid(0.03, 0.0, "jfo"), BoundaryPressures(1e5, 5e5), 167.5,
                      MeshOptions(4, 48, order=1))
    path = tmp_path / "film.h5"
    film_file.write(film, path, {"face": {}})
    with xr.open_dataset(path, engine="h5netcdf") as ds:
        stiffness = ds["film_stiffness_matrix"]
        assert stiffness.dims == ("generalized_force", "generalized_coordinate")
        assert list(ds["generalized_force"].values) == ["z", "ay", "az"]
        assert list(ds["generalized_coordinate"].values) == ["z", "ay", "az"]
        assert float(stiffness.sel(generalized_force="z", generalized_coordinate="z")) == \
            film.stiffness
        assert float(stiffness.sel(generalized_force="az", generalized_coordinate="ay")) == \
            film.film_stiffness_matrix[2, 1]
        np.testing.assert_array_equal(ds["film_damping_matrix"].values, film.film_damping_matrix)
        units = np.asarray(stiffness.attrs["entry_units"])
        assert units.shape == (3, 3)
        assert (units[0, 0], units[0, 1], units[1, 0], units[2, 2]) == (
            "N/m", "N/rad", "N m/m", "N m/rad")
        damping_units = np.asarray(ds["film_damping_matrix"].attrs["entry_units"])
        assert (damping_units[0, 0], damping_units[1, 1]) == ("N s/m", "N m s/rad")
        moment = ds["film_moment"]
        assert moment.dims == ("tilt_axis",) and list(ds["tilt_axis"].values) == ["y", "z"]
        assert moment.attrs["units"] == "N m"
        np.testing.assert_array_equal(moment.values, film.film_moment)
        assert np.all(np.abs(film.film_moment) > 0.0)
    back = film_file.read_result(path)
    np.testing.assert_array_equal(back.film_stiffness_matrix, film.film_stiffness_matrix)
