"""The film's fields beside the face geometry: the viscosity μ(x, y) (the constant field is the
constant fluid; a radially varying μ on parallel faces against the closed forms of the leakage
and the Couette torque, r h³/(12μ) dp/dr constant, with measured orders on both film models) and
a gap change δh(x, y) (the changed face's gap)."""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from samples import H0, MU, P_I, P_O, PARALLEL, PRESSURES, R_I, R_O, WAVY

from fem import FaceGeometry, FilmModel, Fluid, MeshOptions, ParameterError
from sealio.speeds import speed_rad_s

SPEED = speed_rad_s(1200)
FLUIDS = {"reynolds": Fluid(viscosity=MU, cavitation_pressure=None),
          "jfo": Fluid(viscosity=MU, cavitation_pressure=0.0, cavitation_model="jfo")}


def hot_inside(x, y):
    """μ falling threefold from r_i to r_o: the faces hotter outside, as a seal runs."""
    return MU * np.exp(-math.log(3.0) * (np.hypot(x, y) - R_I) / (R_O - R_I))


def exact_leakage():
    """Q = π h³ (p_o − p_i) / (6 ∫ μ(r)/r dr), radially inwards."""
    resistance = quad(lambda r: hot_inside(r, 0.0) / r, R_I, R_O)[0]
    return math.pi * H0 ** 3 * (P_O - P_I) / (6.0 * resistance)


def exact_couette_torque():
    """∫ μ ω r² / h dA = (2π ω / h) ∫ μ r³ dr."""
    return 2 * math.pi * SPEED / H0 * quad(lambda r: hot_inside(r, 0.0) * r ** 3, R_I, R_O)[0]


@pytest.mark.parametrize("model", ["reynolds", "jfo"])
def test_a_constant_field_is_the_constant_fluid(model):
    film = FilmModel(WAVY, FLUIDS[model], PRESSURES, MeshOptions(8, 96, order=1))
    plain = film.solve(SPEED)
    field = film.solve(SPEED, viscosity=lambda x, y: np.full_like(x, MU))
    for name in ("load", "stiffness", "damping", "leakage_inner", "friction_torque"):
        assert getattr(field, name) == pytest.approx(getattr(plain, name), rel=1e-12), name
    np.testing.assert_allclose(field.pressure, plain.pressure, rtol=1e-12, atol=1e-12 * P_O)


@pytest.mark.parametrize("model, order", [("reynolds", 2), ("jfo", 1)])
def test_radial_viscosity_on_parallel_faces_converges_to_the_closed_forms(model, order):
    sizes, leakage_errors, torque_errors = [], [], []
    for radial in (4, 8, 16):
        film = FilmModel(PARALLEL, FLUIDS[model], PRESSURES,
                         MeshOptions(radial, 24 * radial, order=order))
        result = film.solve(SPEED, viscosity=hot_inside)
        sizes.append(1.0 / radial)
        leakage_errors.append(abs(result.leakage_inner / exact_leakage() - 1))
        torque_errors.append(abs(result.friction_torque_couette / exact_couette_torque() - 1))
    # P2 curved triangles: third order or better on these smooth fields; the polar grid's
    # trapezoidal finite volumes: second order
    expected = 3.0 if order == 2 else 2.0
    for errors in (leakage_errors, torque_errors):
        slope = np.polyfit(np.log(sizes), np.log(errors), 1)[0]
        assert slope > expected - 0.3, (errors, slope)
        assert errors[-1] < 2e-3


def test_a_non_positive_viscosity_field_is_refused_naming_it():
    film = FilmModel(PARALLEL, FLUIDS["reynolds"], PRESSURES, MeshOptions(4, 48, order=1))
    with pytest.raises(ParameterError, match="viscosity") as error:
        film.solve(SPEED, viscosity=lambda x, y: MU - 2 * MU * (np.hypot(x, y) > 0.035))
    assert error.value.parameter == "viscosity"


def test_a_gap_change_is_the_gap_of_the_changed_face():
    from fem.film.assembly import assemble_reynolds, film_basis
    from fem.film.mesh import polar_grid

    basis = film_basis(polar_grid(R_I, R_O, MeshOptions(4, 48)))
    coned = FaceGeometry(R_I, R_O, H0, coning=1.5e-4)
    reference = assemble_reynolds(coned, FLUIDS["jfo"], SPEED, basis)
    changed = assemble_reynolds(PARALLEL, FLUIDS["jfo"], SPEED, basis,
                                gap_change=lambda x, y: 1.5e-4 * (np.hypot(x, y) - R_I))
    np.testing.assert_allclose(changed.film_thickness, reference.film_thickness, rtol=1e-12)
    assert abs(changed.operator - reference.operator).max() <= 1e-12 * abs(reference.operator).max()
    np.testing.assert_allclose(changed.rhs, reference.rhs, rtol=1e-12, atol=1e-12 * abs(reference.rhs).max())
    with pytest.raises(ParameterError, match="gap") as error:
        assemble_reynolds(PARALLEL, FLUIDS["jfo"], SPEED, basis, gap_change=lambda x, y: -2 * H0)
    assert error.value.parameter == "gap_change"
