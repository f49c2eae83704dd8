"""The output families of `fem.outputs` give every declared field of FilmResult exactly once;
the result's units, node table and figure."""

import dataclasses
import math

import pytest

from samples import PARALLEL, PRESSURES

from fem import FilmModel, FilmResult, Fluid, MeshOptions, outputs
from sealio.speeds import speed_rad_s

MODEL = FilmModel(PARALLEL, Fluid(viscosity=0.03), PRESSURES, MeshOptions(2, 24, order=1))


def test_a_declared_field_no_family_returns_is_refused(monkeypatch):
    monkeypatch.setattr(outputs, "FAMILIES", tuple(
        family for family in outputs.FAMILIES if family is not outputs.leakage))
    with pytest.raises(RuntimeError, match=r"declared but not returned \['leakage_imbalance', "
                                           r"'leakage_inner', 'leakage_outer'\]"):
        MODEL.solve(100.0)


def test_a_field_two_families_return_is_refused(monkeypatch):
    monkeypatch.setattr(outputs, "FAMILIES", outputs.FAMILIES + (outputs.leakage,))
    with pytest.raises(RuntimeError, match=r"leakage returns \['leakage_imbalance'"):
        MODEL.solve(100.0)


def test_an_undeclared_output_is_refused(monkeypatch):
    monkeypatch.setattr(outputs, "FAMILIES", outputs.FAMILIES + (
        lambda film, found: {"film_temperature": 0.0},))
    with pytest.raises(RuntimeError, match=r"returned but not declared \['film_temperature'\]"):
        MODEL.solve(100.0)


def test_the_result_gives_its_units_a_table_of_its_nodes_and_its_figure():
    film = MODEL.solve(speed_rad_s(1200))
    assert film.speed_rpm == pytest.approx(1200.0, abs=0.0, rel=1e-15)
    assert film.units["load"] == "N" and film.units["pressure"] == "Pa"
    assert list(film.units) == [item.name for item in dataclasses.fields(FilmResult)]
    rows = film.to_table()
    assert len(rows) == film.unknowns == len(film.points)
    assert list(rows[0]) == ["x", "y", "pressure", "film_thickness", "film_fraction",
                             "cavitated", "contact_pressure", "flow_factor_pressure_radial",
                             "flow_factor_pressure_circumferential", "flow_factor_shear",
                             "temperature", "viscosity"]
    node = len(rows) // 2
    radius = math.hypot(rows[node]["x"], rows[node]["y"])
    assert PARALLEL.inner_radius - 1e-15 <= radius <= PARALLEL.outer_radius + 1e-15
    # the parallel face: h = h0 at every node
    assert {row["film_thickness"] for row in rows} == {PARALLEL.film_thickness}
    assert [row["pressure"] for row in rows] == film.pressure.tolist()
    figure = film.plot()
    assert "1200 r/min" in figure.axes[0].get_title()
