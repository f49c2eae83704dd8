"""The output families of `fem.outputs` give every declared field of FilmResult exactly once."""

import pytest

from fem import BoundaryPressures, FaceGeometry, FilmModel, Fluid, MeshOptions, outputs

FACE = FaceGeometry(inner_radius=0.0315, outer_radius=0.0375, film_thickness=3.43e-6)
MODEL = FilmModel(FACE, Fluid(viscosity=0.03), BoundaryPressures(inner=1.0e5, outer=5.0e5),
                  MeshOptions(2, 24, order=1))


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
