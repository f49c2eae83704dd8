"""The film with Patir & Cheng's flow factors (physics notes section 9): the smooth film as its
limit, a flat face at rest leaking exactly φ_x(H) times the smooth film, mass kept under
cavitation, and the linearisations (stiffness, damping, impedance) against finite differences
of the rough film itself."""

from dataclasses import replace

import numpy as np
import pytest

from fem import BoundaryPressures, FaceGeometry, Fluid, FilmModel, MeshOptions, ParameterError
from fem.film.roughness import Roughness, mean_gap, pressure_flow, shear_stress

PRESSURES = BoundaryPressures(1.0e5, 5.0e5)
FACE = FaceGeometry(inner_radius=0.0315, outer_radius=0.0375, film_thickness=1.2e-6,
                    coning=1.5e-4, waviness_amplitude=0.5e-6, waviness_count=3)
JFO = Fluid(viscosity=0.03, cavitation_pressure=0.0, cavitation_model="jfo")
REYNOLDS = Fluid(viscosity=0.03, cavitation_pressure=None, cavitation_model="reynolds")
SPEED = 1600 * 2 * np.pi / 60
ROUGH = Roughness("patir_cheng", 0.4e-6, 1.0, 1.0)


def film(face, fluid, speed=SPEED, mesh=MeshOptions(8, 96), **keywords):
    return FilmModel(face, fluid, PRESSURES, mesh).solve(speed, **keywords)


def rough(face=FACE, roughness=ROUGH):
    return replace(face, roughness=roughness)


def test_smooth_faces_are_todays_film_bit_for_bit():
    for fluid in (JFO, REYNOLDS):
        a = film(FACE, fluid)
        b = film(replace(FACE, roughness=Roughness()), fluid)
        assert a.load == b.load and a.stiffness == b.stiffness
        np.testing.assert_array_equal(a.pressure, b.pressure)


@pytest.mark.parametrize("fluid", [JFO, REYNOLDS])
def test_the_smooth_film_is_the_limit_of_a_fine_roughness(fluid):
    # sigma = h_min / 40: the flow factors' tails (phi_x(40) - 1 ~ 2e-10; h_T = h) leave the
    # smooth film, with the shear flow factor's A2 e^(-H/4) = 5e-5 sigma on the dragged gap
    smooth, fine = film(FACE, fluid), film(rough(roughness=replace(ROUGH, rms=0.7e-6 / 40)), fluid)
    assert fine.load == pytest.approx(smooth.load, rel=1e-6)
    assert fine.stiffness == pytest.approx(smooth.stiffness, rel=1e-5)
    assert fine.leakage_inner == pytest.approx(smooth.leakage_inner, rel=1e-5)


@pytest.mark.parametrize("fluid", [JFO, REYNOLDS])
def test_a_flat_face_at_rest_leaks_phi_x_times_the_smooth_film(fluid):
    flat = FaceGeometry(0.0315, 0.0375, 1.0e-6)
    for sigma in (0.25e-6, 0.5e-6, 1.0e-6):
        H = 1.0e-6 / sigma
        smooth = film(flat, fluid, speed=0.0)
        rough_film = film(rough(flat, replace(ROUGH, rms=sigma)), fluid, speed=0.0)
        assert rough_film.leakage_inner == pytest.approx(
            pressure_flow(H, 1.0) * smooth.leakage_inner, rel=1e-12)


def test_mass_is_kept_under_cavitation_with_flow_factors():
    film_ = film(rough(), JFO)
    assert film_.cavitation_fraction > 0.1
    assert abs(film_.leakage_inner - film_.leakage_outer) <= 1e-9 * abs(film_.leakage_inner)


@pytest.mark.parametrize("fluid", [JFO, REYNOLDS])
def test_the_stiffness_is_the_rough_films_own_load_derivative(fluid):
    # -dW/dh0 by central differences of the rough film: the flow factors' slopes along h are in
    # the linearisation. A full film (no cavity: 30 to 35 bar, 20 rad/s) keeps the set fixed.
    pressures, speed = BoundaryPressures(3.0e6, 3.5e6), 20.0
    face = rough(replace(FACE, waviness_amplitude=0.2e-6))
    model = FilmModel(face, fluid, pressures, MeshOptions(8, 96))
    solved = model.solve(speed)
    assert solved.cavitation_fraction == 0.0
    step = 1e-4 * face.film_thickness
    above = model.solve(speed, gap=face.film_thickness + step).load
    below = model.solve(speed, gap=face.film_thickness - step).load
    assert solved.stiffness == pytest.approx(-(above - below) / (2 * step), rel=1e-6)


def test_the_damping_is_the_rough_films_own_squeeze_derivative():
    # the Reynolds film's squeeze state: -dW/dh' by central differences of squeeze_rate
    pressures = BoundaryPressures(3.0e6, 3.5e6)
    face = rough(replace(FACE, waviness_amplitude=0.2e-6))
    model = FilmModel(face, REYNOLDS, pressures, MeshOptions(8, 96))
    solved = model.solve(SPEED)
    rate = 1e-6
    faster = model.solve(SPEED, squeeze_rate=rate).load
    slower = model.solve(SPEED, squeeze_rate=-rate).load
    assert solved.damping == pytest.approx(-(faster - slower) / (2 * rate), rel=1e-9)
    # the flow factors' smaller conductance (phi_x < 1) holds the squeezed liquid longer than
    # the mean gap's slower rate (phi_c < 1, here ~1) lets it go: more damping than smooth
    assert solved.damping > FilmModel(replace(face, roughness=Roughness()), REYNOLDS, pressures,
                                      MeshOptions(8, 96)).solve(SPEED).damping


@pytest.mark.parametrize("fluid", [JFO, REYNOLDS])
def test_an_oriented_roughness_leaks_phi_r_times_the_smooth_film(fluid):
    # a flat face at rest has a radial pressure flow only: a circumferential lay (gamma 3) leaks
    # phi_y(H, 3) = phi_x(H, 1/3) times the smooth film, a radial one phi_x(H, 3)
    flat = FaceGeometry(0.0315, 0.0375, 1.0e-6)
    smooth = film(flat, fluid, speed=0.0)
    for gamma in (3.0, 1 / 3):
        oriented = film(rough(flat, replace(ROUGH, rms=0.5e-6, orientation=gamma)), fluid, speed=0.0)
        assert oriented.leakage_inner == pytest.approx(
            pressure_flow(2.0, 1 / gamma) * smooth.leakage_inner, rel=1e-12)


def test_an_oriented_roughness_keeps_the_linearisation_exact():
    # the conductance tensor's derivative: the stiffness of a cavitated film with a
    # circumferential lay against its own central differences, the set held
    face = rough(roughness=replace(ROUGH, orientation=6.0))
    model = FilmModel(face, JFO, PRESSURES, MeshOptions(8, 96))
    solved = model.solve(SPEED)
    step = 1e-5 * face.film_thickness
    above = model.solve(SPEED, gap=face.film_thickness + step)
    below = model.solve(SPEED, gap=face.film_thickness - step)
    assert np.array_equal(above.cavitated, solved.cavitated)
    assert np.array_equal(below.cavitated, solved.cavitated)
    assert solved.stiffness == pytest.approx(-(above.load - below.load) / (2 * step), rel=1e-7)
    np.testing.assert_array_equal(solved.flow_factor_pressure_circumferential
                                  > solved.flow_factor_pressure_radial, True)


def test_the_cavitated_films_stiffness_is_its_own_load_derivative_with_the_set_held():
    # a step of 1e-5 h0 switches no node of the cavitated set: the derivative the linearisation
    # (content transport of theta (h_T + sigma phi_s), its slope phi_c + sigma phi_s') gives
    face = rough()
    model = FilmModel(face, JFO, PRESSURES, MeshOptions(8, 96))
    solved = model.solve(SPEED)
    step = 1e-5 * face.film_thickness
    above = model.solve(SPEED, gap=face.film_thickness + step)
    below = model.solve(SPEED, gap=face.film_thickness - step)
    assert solved.cavitation_fraction > 0.1
    assert np.array_equal(above.cavitated, solved.cavitated)
    assert np.array_equal(below.cavitated, solved.cavitated)
    assert solved.stiffness == pytest.approx(-(above.load - below.load) / (2 * step), rel=1e-7)


def test_the_rough_films_impedance_starts_at_its_stiffness_and_ends_on_its_damping():
    from fem.film import coefficients

    model = FilmModel(rough(), JFO, PRESSURES, MeshOptions(8, 96))
    solved = model._solved(SPEED, None, 0.0, None, None, coefficients.COORDINATES)
    K, C = solved.stiffness_matrix(), solved.damping_matrix()
    Z = solved.impedance(K, C)
    np.testing.assert_allclose(Z(0.0).real, K, rtol=1e-8, atol=1e-8 * np.abs(K).max())
    omega = 1e7  # rad/s: Z - i omega C -> K_inf, so (Z(2w) - Z(w)) / (i w) -> C
    slope = (Z(2j * omega) - Z(1j * omega)) / (1j * omega)
    np.testing.assert_allclose(slope.real, C, rtol=1e-3, atol=1e-3 * np.abs(C).max())


@pytest.mark.parametrize("sigma", [0.25e-6, 0.5e-6])
def test_a_flat_face_shears_phi_f_times_the_smooth_film(sigma):
    # uniform H: the Couette torque scales by phi_f(H) (+ phi_fs, 0 for faces alike) exactly,
    # and an axisymmetric pressure has no circumferential gradient to shear
    flat = FaceGeometry(0.0315, 0.0375, 1.0e-6)
    smooth = film(flat, JFO)
    alike = film(rough(flat, replace(ROUGH, rms=sigma, rotating_share=0.5)), JFO)
    assert alike.friction_torque_couette == pytest.approx(
        shear_stress(1.0e-6 / sigma) * smooth.friction_torque_couette, rel=1e-12)
    assert abs(alike.friction_torque_pressure) <= 1e-12 * alike.friction_torque_couette
    assert alike.mean_gap == pytest.approx(sigma * float(mean_gap(1e-6 / sigma)), rel=1e-12)
    assert alike.film_parameter_min == pytest.approx(1e-6 / sigma, rel=1e-12)
    np.testing.assert_array_equal(alike.flow_factor_shear, 0.0)
