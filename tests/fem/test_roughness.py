"""Patir & Cheng's average flow factors (fem.film.roughness): their limits, the values physics
notes section 9 quotes, the rows against an independent fit and against their own continuity,
the mean gap and the shear-stress factor against quadrature, and bad input."""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from fem import ParameterError
from fem.film.roughness import (ORIENTATIONS, PRESSURE_FLOW, SHEAR_FLOW, Roughness, factors_of,
                                contact_factor, mean_gap, pressure_flow, shear_flow,
                                shear_stress, shear_stress_factors)


def test_the_values_the_physics_notes_quote():
    # phi_x(10, 1) = 0.99667 and phi_f(10) = 1.0103; phi_x(1, 1) = 0.486 (section 9)
    assert pressure_flow(10.0, 1.0) == pytest.approx(0.99667, abs=5e-6)
    assert shear_stress(10.0) == pytest.approx(1.0103, abs=5e-5)
    assert pressure_flow(1.0, 1.0) == pytest.approx(0.486, abs=5e-4)


def test_the_smooth_film_is_the_limit_of_a_large_separation():
    H = np.array([10.0, 30.0, 100.0])
    assert np.all(np.abs(mean_gap(H) - H) <= 1e-15 * H)     # e^(-H^2/2): round-off at H = 10
    np.testing.assert_array_equal(contact_factor(H), 1.0)
    rough_rotor = Roughness("patir_cheng", 0.3e-6, 1.0, 1.0)
    factors = factors_of(rough_rotor, H * 0.3e-6)
    assert np.all(np.diff(np.abs(1.0 - factors.radial)) < 0)
    assert abs(1.0 - factors.radial[-1]) < 1e-20 and abs(factors.shear[-1]) < 2e-11
    sliding, pressure = shear_stress_factors(rough_rotor, H * 0.3e-6)
    assert abs(sliding[-1] - 1.0) < 1e-3 and abs(pressure[-1] - 1.0) < 1e-20
    np.testing.assert_allclose(sliding[1:], shear_stress(H[1:]), rtol=1e-14)  # phi_fs 0 above 7


def test_isotropic_roughness_flows_alike_both_ways_and_a_lay_favours_its_direction():
    H = np.linspace(0.5, 8.0, 16)
    isotropic = factors_of(Roughness("patir_cheng", 1e-6, 1.0), H * 1e-6)
    np.testing.assert_array_equal(isotropic.radial, isotropic.circumferential)
    lay = factors_of(Roughness("patir_cheng", 1e-6, 3.0), H * 1e-6)
    assert np.all(lay.circumferential > lay.radial)
    # phi_y(H, gamma) = phi_x(H, 1/gamma): the radial factor of a lay is the other's circumferential
    across = factors_of(Roughness("patir_cheng", 1e-6, 1 / 3), H * 1e-6)
    np.testing.assert_array_equal(lay.radial, across.circumferential)


def test_equal_roughness_on_both_faces_cancels_the_shear_terms():
    alike = Roughness("patir_cheng", 1e-6, 3.0, 0.5)
    gaps = np.linspace(0.5, 6, 8) * 1e-6
    assert np.all(factors_of(alike, gaps).shear == 0.0)
    np.testing.assert_allclose(shear_stress_factors(alike, gaps)[0], shear_stress(gaps / 1e-6),
                               rtol=1e-14)
    rough_rotor = factors_of(Roughness("patir_cheng", 1e-6, 3.0, 1.0), [2e-6])
    rough_stator = factors_of(Roughness("patir_cheng", 1e-6, 3.0, 0.0), [2e-6])
    assert rough_rotor.shear[0] == -rough_stator.shear[0] > 0


@pytest.mark.parametrize("k", range(len(ORIENTATIONS)))
def test_each_shear_flow_row_joins_its_two_branches_at_h_5(k):
    # A1 H^a1 exp(-a2 H + a3 H^2) and A2 exp(-H/4) are tabulated separately: a mistyped entry
    # would break their meeting at H = 5
    a1, alpha1, alpha2, alpha3, a2 = SHEAR_FLOW[k]
    below = a1 * 5.0**alpha1 * math.exp(-5 * alpha2 + 25 * alpha3)
    assert below == pytest.approx(a2 * math.exp(-1.25), rel=2e-3)
    gamma = ORIENTATIONS[k]
    assert shear_flow(5.0 - 1e-9, gamma) == pytest.approx(shear_flow(5.0 + 1e-9, gamma), rel=2e-3)


@pytest.mark.parametrize("k", range(len(ORIENTATIONS)))
def test_the_pressure_flow_rows_follow_an_independent_fit_of_them(k):
    # R. Boman's EHD code (github rboman/progs, apps/EHD/EHD/ehd_flow_factors.c) fits C and r
    # over gamma: C = 0.89679 - 0.26591 ln(gamma), r = 0.43006 - 0.10828 gamma + 0.23821
    # gamma^2 for gamma < 1; C = -0.10667 + 0.1075 gamma, r = 1.5 above
    gamma = ORIENTATIONS[k]
    if gamma < 1.0:
        c, r = 0.89679 - 0.26591 * math.log(gamma), 0.43006 - 0.10828 * gamma + 0.23821 * gamma**2
    elif gamma > 1.0:
        c, r = -0.10667 + 0.1075 * gamma, 1.5
    else:
        c, r = 0.89679, 0.43006 - 0.10828 + 0.23821
    assert PRESSURE_FLOW[k][0] == pytest.approx(c, rel=0.05)
    assert PRESSURE_FLOW[k][1] == pytest.approx(r, rel=0.01)


def test_the_mean_gap_and_the_contact_factor_against_quadrature():
    for H in (0.3, 1.0, 2.5, 4.0):
        expected = quad(lambda d: max(H + d, 0.0) * math.exp(-d * d / 2) / math.sqrt(2 * math.pi),
                        -H, 12.0, epsabs=0.0, epsrel=1e-13)[0]
        assert mean_gap(H) == pytest.approx(expected, rel=1e-11)
        step = 1e-5
        assert contact_factor(H) == pytest.approx(
            (mean_gap(H + step) - mean_gap(H - step)) / (2 * step), rel=1e-8)


def test_the_shear_stress_factor_is_the_mean_inverse_gap_of_the_polynomial_heights():
    # phi_f = E[h / h_T] with Patir & Cheng's f(d) = 35/96 (1 - d^2/9)^3 on |d| <= 3 (units of
    # sigma); for H > 3 the gap never closes and the mean is exact
    density = lambda d: 35 / 96 * (1 - d * d / 9) ** 3  # noqa: E731
    for H in (3.5, 5.0, 8.9, 9.1, 30.0, 100.0):
        expected = quad(lambda d: H / (H + d) * density(d), -3.0, 3.0, epsabs=0.0,
                        epsrel=1e-13)[0]
        assert shear_stress(H) == pytest.approx(expected, rel=1e-12)
    # and its two branches meet at H = 3 (the series takes over at H = 9, as exact)
    assert shear_stress(3.0 - 1e-9) == pytest.approx(shear_stress(3.0 + 1e-9), rel=1e-7)


def test_the_slopes_along_the_gap_are_the_fits_derivatives():
    sigma = 0.4e-6
    H = np.array([0.8, 1.7, 3.2, 6.0])
    factors = factors_of(Roughness("patir_cheng", sigma, 1.0, 1.0), H * sigma)
    np.testing.assert_allclose(factors.radial_slope, 0.90 * 0.56 * np.exp(-0.56 * H) / sigma,
                               rtol=1e-6)
    np.testing.assert_allclose(factors.contact_slope,
                               np.exp(-H * H / 2) / (math.sqrt(2 * math.pi) * sigma), rtol=1e-12)


@pytest.mark.parametrize("values, field", [
    ({"model": "rough"}, "model"),
    ({"rms": 0.0}, "rms"),
    ({"rms": -1e-7}, "rms"),
    ({"orientation": 0.0}, "orientation"),
    ({"orientation": 10.0}, "orientation"),
    ({"orientation": 0.1}, "orientation"),
    ({"rotating_share": 1.5}, "rotating_share"),
    ({"rotating_share": float("nan")}, "rotating_share"),
])
def test_bad_roughness_is_refused_naming_the_field(values, field):
    with pytest.raises(ParameterError) as error:
        Roughness(**{"model": "patir_cheng", **values})
    assert error.value.parameter == field
