"""The thermal film's files: the film file's thermal fields and its rings group, the ring
sections for ParaView, and the one-line message of a thermal runaway."""

import math

import h5py
import meshio
import numpy as np
import pytest

from fem import NoEquilibrium
from fem.export import write_rings
from sealio import film_file, stages
from sealio.errors import no_equilibrium_message
from sealio.params import film_params
from samples import small_config


@pytest.fixture(scope="module")
def thermal_film():
    cfg = small_config()
    assert cfg["thermal"]["model"] == "rings" and cfg["thermal"]["deformation"]
    film, rings = stages.thermal_film_at(cfg, stages.film_model(cfg), 1600)
    return cfg, film, rings


def test_the_film_file_holds_the_thermal_fields_and_the_rings(tmp_path, thermal_film):
    cfg, film, rings = thermal_film
    path = tmp_path / "1600rpm.h5"
    film_file.write(film, path, film_params(cfg), rings=rings)
    back = film_file.read_result(path)
    np.testing.assert_array_equal(back.temperature, film.temperature)
    assert back.heat_rotating_ring == film.heat_rotating_ring
    assert back.coning_change == film.coning_change != 0.0
    with h5py.File(path, "r") as h5file:
        group = h5file["rings"]
        assert group["rotating_temperature"].attrs["units"] == "K"
        np.testing.assert_array_equal(group["stationary_temperature"][()],
                                      rings.temperature.stationary_temperature)
        assert group["rotating_displacement"].shape == (len(group["rotating_points"]), 2)
        assert group["coning_change"][()] == pytest.approx(film.coning_change, rel=1e-3)
        assert all("description" in item.attrs for item in group.values())


def test_the_ring_sections_for_paraview(tmp_path, thermal_film):
    _, film, rings = thermal_film
    back = meshio.read(write_rings(rings, tmp_path / "rings.vtu"))
    temperature = rings.temperature
    nodes = len(temperature.rotating_points) + len(temperature.stationary_points)
    assert back.points.shape == (nodes, 3)
    assert len(back.cells_dict["quad9"]) == (len(temperature.rotating_cells)
                                             + len(temperature.stationary_cells))
    assert back.point_data["temperature"].max() == pytest.approx(
        max(temperature.rotating_temperature.max(), temperature.stationary_temperature.max()))
    assert back.point_data["displacement"].shape == (nodes, 3)
    # the face's nodes carry the film temperature in both rings
    assert back.point_data["temperature"].max() >= film.temperature_max - 1e-9


def test_a_thermal_runaway_names_the_thermal_keys():
    cfg = small_config()
    message = no_equilibrium_message(NoEquilibrium("thermal runaway: ...", "thermal"), cfg)
    assert message.startswith("config keys thermal.model = 'rings', thermal.conductance = ")
    assert "thermal.convection" in message and "\n" not in message
    assert "closing.balance_ratio" in no_equilibrium_message(NoEquilibrium("x", "raise"), cfg)


def test_the_thermal_films_heat_is_its_friction_power(thermal_film):
    """With thermal coning the heat is made in the deformed gap: it is the friction power the
    torque gives (the leakage's pressure work and the asperities' r against r_m aside: 1 %)."""
    _, film, _ = thermal_film
    assert film.heat_generated == pytest.approx(film.friction_power, rel=1e-2)
