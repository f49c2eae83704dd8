"""The film against closed forms: parallel faces, the squeeze film, coned faces; measured orders.

Reference values come from the formulas (and scipy.integrate.quad of them), never from the solver.
"""

import math

import numpy as np
import pytest
from scipy.integrate import quad
from skfem import Basis, ElementTriP1, ElementTriP2

from samples import (CONED, CONING, H0, MU, P_I, P_O, PARALLEL, PRESSURES, R_I, R_O,
                     coned_integral, coned_load, coned_pressure, relative_l2_error)

from fem import BoundaryPressures, Fluid, MeshOptions, solve_film
from fem.film.mesh import annulus_mesh

NO_CAVITATION = Fluid(viscosity=MU, cavitation_pressure=None)


def parallel_pressure(r):
    return P_I + (P_O - P_I) * np.log(r / R_I) / math.log(R_O / R_I)


@pytest.mark.parametrize("h0", [H0, 1.0e-6])
def test_coned_antiderivative_matches_quadrature(h0):
    def h(s):
        return h0 + CONING * (s - R_I)
    for r in (R_I + 1e-3, 0.5 * (R_I + R_O), R_O):
        by_quad = quad(lambda s: 1.0 / (s * h(s) ** 3), R_I, r, epsabs=0.0, epsrel=1e-13)[0]
        assert coned_integral(r, h0) == pytest.approx(by_quad, abs=0.0, rel=1e-10)


def _solve(face, order, radial, circumferential, speed=0.0, fluid=NO_CAVITATION,
           pressures=PRESSURES):
    options = MeshOptions(radial=radial, circumferential=circumferential, order=order)
    mesh = annulus_mesh(R_I, R_O, options)
    return mesh, solve_film(face, fluid, pressures, speed=speed, mesh_options=options,
                            annulus=mesh)


def _l2_error(mesh, order, pressure, exact):
    basis = Basis(mesh, (ElementTriP1 if order == 1 else ElementTriP2)(), intorder=6)
    return relative_l2_error(basis, pressure, exact)


def _slope(sizes, errors):
    return np.polyfit(np.log(sizes), np.log(errors), 1)[0]


# meshes and relative tolerances, about 3x the errors measured on them (the orders are asserted
# separately below)
P1_MESH, P2_MESH = (16, 192), (8, 96)


@pytest.mark.parametrize("order, radial, circumferential, tolerance", [
    (1, *P1_MESH, {"pressure": 5e-6, "leakage": 3e-4, "load": 1e-3}),
    (2, *P2_MESH, {"pressure": 1e-5, "leakage": 2e-7, "load": 1e-6}),
])
def test_parallel_faces_pressure_leakage_load_and_zero_stiffness(order, radial, circumferential,
                                                                  tolerance):
    _, result = _solve(PARALLEL, order, radial, circumferential)
    radius = np.hypot(*result.points.T)
    pressure_error = np.max(np.abs(result.pressure - parallel_pressure(radius)))
    assert pressure_error < tolerance["pressure"] * (P_O - P_I)
    leakage = math.pi * H0 ** 3 * (P_O - P_I) / (6.0 * MU * math.log(R_O / R_I))
    assert result.leakage_inner == pytest.approx(leakage, rel=tolerance["leakage"], abs=0.0)
    assert result.leakage_outer == pytest.approx(result.leakage_inner, rel=1e-10, abs=0.0)
    load = quad(lambda r: 2.0 * math.pi * r * parallel_pressure(r), R_I, R_O,
                epsabs=0.0, epsrel=1e-13)[0]
    assert result.load == pytest.approx(load, rel=tolerance["load"])
    # a uniform change of a parallel gap scales the flow, not the pressure: k_e = 0
    assert abs(result.stiffness) < 1e-9 * result.load / H0
    assert result.stiffness == 0.0 and result.contact_stiffness_combined == 0.0
    np.testing.assert_allclose(result.center_of_pressure, 0.0, atol=1e-12 * R_O)


@pytest.mark.parametrize("model", ["reynolds", "jfo"])
@pytest.mark.parametrize("speed", [0.0, 125.7, -125.7])
def test_parallel_faces_have_exactly_zero_stiffness(model, speed):
    """k_e of a parallel face is 0, not round-off of either sign: the series spring k_nx3 of a
    film with k_e = ±1e-7 N/m would be a tiny negative or positive stiffness (P2 triangles for
    the Reynolds condition, the polar grid for the mass-conserving film; cavitation on, none
    occurs)."""
    result = solve_film(PARALLEL, Fluid(MU, 0.0, model), PRESSURES, speed,
                        mesh_options=MeshOptions(8, 96))
    assert result.cavitation_fraction == 0.0
    assert result.stiffness == 0.0
    assert result.contact_stiffness_combined == 0.0


def test_parallel_faces_do_not_depend_on_speed():
    _, at_rest = _solve(PARALLEL, 2, 4, 48, speed=0.0)
    _, running = _solve(PARALLEL, 2, 4, 48, speed=300.0)
    np.testing.assert_allclose(running.pressure, at_rest.pressure, rtol=0.0,
                               atol=1e-9 * (P_O - P_I))
    assert running.load == pytest.approx(at_rest.load, rel=1e-12)
    assert running.damping == pytest.approx(at_rest.damping, rel=1e-12)
    assert running.leakage_inner == pytest.approx(at_rest.leakage_inner, rel=1e-8, abs=0.0)


def test_parallel_faces_couette_friction():
    speed = 200.0
    _, result = _solve(PARALLEL, 2, 4, 96, speed=speed)
    couette = math.pi * MU * speed * (R_O ** 4 - R_I ** 4) / (2.0 * H0)
    assert result.friction_torque_couette == pytest.approx(couette, rel=1e-6)
    assert abs(result.friction_torque_pressure) < 1e-9 * couette
    assert result.friction_power == pytest.approx(result.friction_torque * speed, rel=1e-14)


def squeeze_damping_closed_form():
    return (3.0 * math.pi * MU / (2.0 * H0 ** 3)
            * (R_O ** 4 - R_I ** 4 - (R_O ** 2 - R_I ** 2) ** 2 / math.log(R_O / R_I)))


@pytest.mark.parametrize("order, radial, circumferential, tolerance", [
    (1, *P1_MESH, 1e-2), (2, *P2_MESH, 1e-6)])
def test_squeeze_film_damping(order, radial, circumferential, tolerance):
    _, result = _solve(PARALLEL, order, radial, circumferential,
                       pressures=BoundaryPressures(0.0, 0.0))
    assert result.damping == pytest.approx(squeeze_damping_closed_form(), rel=tolerance)




@pytest.mark.parametrize("order, radial, circumferential, tolerance", [
    (1, *P1_MESH, {"pressure": 1.5e-3, "load": 1.5e-3, "leakage": 2e-4, "stiffness": 1e-2}),
    (2, *P2_MESH, {"pressure": 6e-5, "load": 2e-6, "leakage": 1e-6, "stiffness": 6e-5}),
])
def test_coned_faces_pressure_load_leakage_stiffness(order, radial, circumferential, tolerance):
    mesh, result = _solve(CONED, order, radial, circumferential, speed=150.0)
    assert _l2_error(mesh, order, result.pressure, coned_pressure) < tolerance["pressure"]
    assert result.load == pytest.approx(coned_load(H0), rel=tolerance["load"])
    # r h³ dp/dr is constant, so the leakage is 2π/(12μ) (p_o − p_i)/I(r_o)
    leakage = 2.0 * math.pi * (P_O - P_I) / (12.0 * MU * coned_integral(R_O))
    assert result.leakage_inner == pytest.approx(leakage, rel=tolerance["leakage"], abs=0.0)
    assert result.leakage_outer == pytest.approx(result.leakage_inner, rel=1e-10, abs=0.0)
    # k_e = −dW/dh0 of the quadrature load, by a central difference (error ~ 1e-7 relative)
    step = 1e-3 * H0
    stiffness = -(coned_load(H0 + step) - coned_load(H0 - step)) / (2.0 * step)
    assert result.stiffness > 0.0
    assert result.stiffness == pytest.approx(stiffness, rel=tolerance["stiffness"])


def test_convergence_order_p1_is_two():
    sizes, errors = [], []
    for radial in (4, 8, 16):
        mesh, result = _solve(CONED, 1, radial, 12 * radial)
        sizes.append(1.0 / radial)
        errors.append(_l2_error(mesh, 1, result.pressure, coned_pressure))
    assert _slope(sizes, errors) == pytest.approx(2.0, abs=0.15)


def test_convergence_order_curved_p2_is_three():
    sizes, errors, load_errors = [], [], []
    for radial in (2, 4, 8):
        mesh, result = _solve(CONED, 2, radial, 12 * radial)
        sizes.append(1.0 / radial)
        errors.append(_l2_error(mesh, 2, result.pressure, coned_pressure))
        load_errors.append(abs(result.load / coned_load(H0) - 1.0))
    assert _slope(sizes, errors) == pytest.approx(3.0, abs=0.2)
    assert _slope(sizes, load_errors) > 3.0


def test_squeeze_damping_convergence_order_p1():
    sizes, errors = [], []
    for radial in (4, 8, 16):
        _, result = _solve(PARALLEL, 1, radial, 12 * radial,
                           pressures=BoundaryPressures(0.0, 0.0))
        sizes.append(1.0 / radial)
        errors.append(abs(result.damping / squeeze_damping_closed_form() - 1.0))
    assert _slope(sizes, errors) == pytest.approx(2.0, abs=0.2)


def test_straight_edged_p2_is_held_to_second_order():
    """P2 on the polygonal annulus: the geometry error caps the order, hence the curved mesh."""
    sizes, errors = [], []
    for radial in (2, 4, 8):
        options = MeshOptions(radial, 12 * radial, order=2)
        polygonal = annulus_mesh(R_I, R_O, MeshOptions(radial, 12 * radial, order=1))
        result = solve_film(CONED, NO_CAVITATION, PRESSURES, 0.0, mesh_options=options,
                            annulus=polygonal)
        sizes.append(1.0 / radial)
        errors.append(_l2_error(polygonal, 2, result.pressure, coned_pressure))
    assert _slope(sizes, errors) == pytest.approx(2.0, abs=0.2)
