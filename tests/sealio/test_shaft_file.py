"""sealio.shaft_file: the shaft stiffness written, read back and opened in xarray."""

import numpy as np
import pytest
import xarray as xr

from dynamics.shaft import (angular_flexibility, beam_fe_flexibility, condensed_stiffness,
                            paper_comparison,
                            paper_shaft, shaft_flexibility, shaft_stiffness,
                            shaft_stiffness_with_slope)
from sealio import shaft_file


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    shaft = paper_shaft()
    flexibility, stiffness = shaft_flexibility(shaft), shaft_stiffness(shaft)
    beam = beam_fe_flexibility(shaft, 6)
    path = tmp_path_factory.mktemp("shaft") / "shaft.h5"
    shaft_file.write(path, shaft, flexibility, stiffness, beam, 6, paper_comparison(shaft),
                     condensed_stiffness(stiffness), shaft_stiffness_with_slope(shaft),
                     {"shaft": {"diameter": shaft.diameter}})
    return path, flexibility, stiffness, beam


def test_the_matrices_are_stored_beside_the_paper_s(written):
    path, flexibility, stiffness, beam = written
    content = shaft_file.read(path)
    np.testing.assert_array_equal(content["flexibility"], flexibility)
    np.testing.assert_array_equal(content["stiffness"], stiffness)
    np.testing.assert_array_equal(content["flexibility_beam_fe"], beam)
    assert content["beam_fe_difference"] == pytest.approx(
        np.abs(beam - flexibility).max() / np.abs(flexibility).max(), rel=1e-15)
    assert content["paper_stiffness"][0, 0] == -6.1078e9
    # what y3/z3 see: the rotating-ring point with the stationary-ring point force-free
    assert content["condensed_stiffness"] == pytest.approx(1.0 / flexibility[1, 1], rel=1e-12)
    assert content["provenance"]["config"] == {"shaft": {"diameter": 0.057}}
    # the tilt model's: the slope at the rotating ring beside the deflections, its 2x2 the
    # deflections' with the slope moment-free
    with_slope = shaft_file.model_stiffness(path)
    np.testing.assert_allclose(np.linalg.inv(np.linalg.inv(with_slope)[:2, :2]), stiffness,
                               rtol=1e-10)
    assert content["angular_stiffness"] == pytest.approx(
        1 / angular_flexibility(paper_shaft()), rel=1e-12)


def test_every_dataset_has_units_and_opens_in_xarray(written):
    path = written[0]
    with xr.open_dataset(path, engine="h5netcdf") as dataset:
        assert dataset["stiffness"].dims == ("ring", "ring_j")
        assert list(dataset["ring"].values) == ["stationary", "rotating"]
        for name in dataset.variables:
            assert dataset[name].attrs["units"] and dataset[name].attrs["description"]
