"""Greenwood–Williamson contact: the integrals F_n against quadrature, the pressure against the
dimensional GW integral, and the face sums against quadrature over r (and θ) of the local gap.

References come from scipy.integrate.quad/dblquad of the defining integrals, never from the code.
"""

import math
from dataclasses import replace

import numpy as np
import pytest
from scipy.integrate import dblquad, quad

from samples import CONED, CONING, R_I, R_O, WAVY

from fem import BoundaryPressures, FaceGeometry, Fluid, MeshOptions, solve_film
from fem.film.assembly import film_basis
from fem import ParameterError
from fem.contact import (PAPER_HERTZ_CONTACT, AsperityContact,
                         FaceContact, HertzContact, asperity_integral, combined_modulus,
                         contact_pressure, contact_pressure_slope, tabulated_integral)
from fem.film.mesh import annulus_mesh, polar_grid

AREA = math.pi * (R_O ** 2 - R_I ** 2)
# the values interface.md gives for the project's checks
CONTACT = AsperityContact(roughness=0.4e-6, asperity_density=1e10, asperity_radius=2e-5,
                          modulus=1e11, friction_coefficient=0.1)
SIGMA = CONTACT.roughness


def integral_by_quad(order, t):
    """∫_t^∞ (s − t)^n φ*(s) ds. For t > 0 the factor e^{−t²/2} is taken out of the integrand
    (φ*(u + t) = φ*(t) e^{−ut − u²/2}), so that the quadrature keeps its relative accuracy where
    the value underflows a plain integrand."""
    if t <= 0.0:  # the integrand peaks at u = −t and is below e^{−800} beyond u = −t + 40
        value = quad(lambda u: u ** order * math.exp(-0.5 * (u + t) ** 2), 0.0, 40.0 - t,
                     epsabs=0.0, epsrel=1e-13, limit=200, points=[-t])[0]
        return value / math.sqrt(2.0 * math.pi)
    value = quad(lambda u: u ** order * math.exp(-u * t - 0.5 * u * u), 0.0, math.inf,
                 epsabs=0.0, epsrel=1e-13, limit=200)[0]
    return value * math.exp(-0.5 * t * t) / math.sqrt(2.0 * math.pi)


T_VALUES = [-50.0, -20.0, -5.0, -1.0, 0.0, 0.3, 1.0, 2.0, 3.0, 4.0, 5.0, 5.8, 5.9, 6.5, 8.0,
            12.0, 20.0, 30.0, 37.0]


@pytest.mark.parametrize("order", [0.5, 1.5])
def test_asperity_integrals_match_quadrature(order):
    # measured worst: 3.4e-9 just above t = 5.8, where scipy's pbdv switches to its asymptotic
    # expansion; 1e-11 elsewhere
    for t in T_VALUES:
        assert asperity_integral(order, t) == pytest.approx(integral_by_quad(order, t),
                                                            abs=0.0, rel=1e-8), t


@pytest.mark.parametrize("order", [0.5, 1.5])
def test_asperity_integrals_at_zero_gap_closed_form(order):
    # ∫_0^∞ s^n φ*(s) ds = 2^{n/2} Γ((n + 1)/2) / (2 √π)
    exact = 2.0 ** (order / 2.0) * math.gamma((order + 1.0) / 2.0) / (2.0 * math.sqrt(math.pi))
    assert asperity_integral(order, 0.0) == pytest.approx(exact, abs=0.0, rel=1e-13)


def test_asperity_integrals_underflow_to_zero_without_nan():
    t = np.array([37.0, 38.5, 39.9, 40.0, 45.0, 1e3, 1e6])
    for order in (0.5, 1.5):
        with np.errstate(all="raise"):  # no overflow, invalid value or underflow error
            value = asperity_integral(order, t)
        assert np.all(np.isfinite(value)) and np.all(value >= 0.0)
        assert np.all(np.diff(value) <= 0.0)
        assert value[0] > 0.0
        np.testing.assert_array_equal(value[3:], 0.0)
        # at most the bound Γ(n+1) φ*(t) / t^{n+1} (e^{−u t − u²/2} <= e^{−u t})
        with np.errstate(under="ignore"):
            bound = math.gamma(order + 1.0) * np.exp(-0.5 * t ** 2) / (
                math.sqrt(2.0 * math.pi) * t ** (order + 1.0))
        assert np.all(value <= bound)


def test_asperity_integral_keeps_the_shape_and_rejects_nan_and_deep_overlap():
    assert asperity_integral(1.5, np.zeros((3, 4))).shape == (3, 4)
    assert np.ndim(asperity_integral(1.5, 2.0)) == 0
    for bad in (math.nan, -50.5):
        with pytest.raises(ValueError, match="outside the GW range"):
            asperity_integral(1.5, [1.0, bad])
    with pytest.raises(ValueError, match="order"):
        asperity_integral(-1.0, 1.0)


@pytest.mark.parametrize("order", [0.5, 1.5])
def test_table_of_the_face_sums_is_within_1e_10_of_the_integral(order):
    # off the table's points and on them, over the whole GW range, where F_n is a normal double;
    # pbdv's own 4e-9 where its series gives way to its asymptotic expansion (5 < |t| < 6.5)
    t = np.concatenate((np.random.default_rng(7).uniform(-50.0, 40.0, 40_000),
                        np.linspace(-50.0, 37.0, 8701)))
    exact = asperity_integral(order, t)
    tabulated = tabulated_integral(order, t)
    normal = exact > 1e-290
    error = np.abs(tabulated[normal] / exact[normal] - 1.0)
    series_switch = (np.abs(t[normal]) > 5.0) & (np.abs(t[normal]) < 6.5)
    assert error[~series_switch].max() < 1e-10
    assert error[series_switch].max() < 4e-9
    assert np.all(tabulated[t >= 40.0] == 0.0) and tabulated.shape == t.shape


def test_slope_of_f_three_halves_is_minus_three_halves_f_half():
    for t in (-3.0, 0.0, 1.0, 2.5, 4.0, 7.0, 10.0, 20.0):
        # the error of the difference grows as (step t)²: measured below 4e-9
        step = 1e-4 / max(1.0, abs(t))
        difference = (asperity_integral(1.5, t + step) - asperity_integral(1.5, t - step)) / (
            2.0 * step)
        assert difference == pytest.approx(-1.5 * asperity_integral(0.5, t), abs=0.0,
                                           rel=2e-8), t


def gw_pressure_by_quad(gap):
    """(4/3) E′ R^½ η ∫_h^∞ (z − h)^{3/2} φ(z) dz, φ normal with standard deviation σ, in metres."""
    def integrand(u):  # u = z − h
        density = math.exp(-0.5 * ((u + gap) / SIGMA) ** 2) / (SIGMA * math.sqrt(2 * math.pi))
        return u ** 1.5 * density
    # beyond u = 40 σ the integrand is below e^{−800}
    integral = quad(integrand, 0.0, 40.0 * SIGMA, epsabs=0.0, epsrel=1e-12, limit=200,
                    points=[SIGMA])[0]
    return (4.0 / 3.0 * CONTACT.modulus * math.sqrt(CONTACT.asperity_radius)
            * CONTACT.asperity_density * integral)


def test_contact_pressure_is_the_dimensional_gw_integral():
    for gap in (0.0, 0.1e-6, 0.5e-6, 1.0e-6, 1.6e-6, 2.4e-6):
        assert contact_pressure(CONTACT, gap) == pytest.approx(gw_pressure_by_quad(gap),
                                                               abs=0.0, rel=1e-8), gap


def test_contact_pressure_slope_matches_central_difference():
    for gap in (0.05e-6, 0.4e-6, 1.0e-6, 2.0e-6):
        step = 1e-4 * SIGMA
        difference = (contact_pressure(CONTACT, gap + step)
                      - contact_pressure(CONTACT, gap - step)) / (2.0 * step)
        slope = contact_pressure_slope(CONTACT, gap)
        assert slope < 0.0
        assert slope == pytest.approx(difference, abs=0.0, rel=1e-7), gap


@pytest.mark.parametrize("field, value", [
    ("roughness", 0.0), ("roughness", -1e-7), ("roughness", math.nan),
    ("asperity_density", 0.0), ("asperity_density", math.inf), ("asperity_radius", -2e-5),
    ("asperity_radius", "2e-5"), ("modulus", 0.0), ("modulus", True),
    ("friction_coefficient", -0.1), ("friction_coefficient", math.nan),
])
def test_asperity_contact_rejects(field, value):
    with pytest.raises(ParameterError, match=field) as error:
        replace(CONTACT, **{field: value})
    assert error.value.parameter == field
    assert repr(value) in str(error.value)


def test_paper_hertz_contact_is_the_papers_table_3_stiffness():
    assert PAPER_HERTZ_CONTACT == HertzContact(4.32e8)


def test_asperity_contact_allows_frictionless_asperities():
    assert replace(CONTACT, friction_coefficient=0.0).friction_coefficient == 0.0


def test_combined_modulus():
    # two equal faces: 1/E′ = 2 (1 − ν²)/E
    assert combined_modulus(200e9, 0.3, 200e9, 0.3) == pytest.approx(200e9 / (2 * 0.91),
                                                                      abs=0.0, rel=1e-14)
    # a rigid partner leaves the soft face: E′ → E/(1 − ν²)
    assert combined_modulus(25e9, 0.2, 1e30, 0.2) == pytest.approx(25e9 / 0.96, abs=0.0, rel=1e-12)
    with pytest.raises(ValueError, match="poisson_2"):
        combined_modulus(25e9, 0.2, 415e9, 0.5)
    with pytest.raises(ValueError, match="modulus_1"):
        combined_modulus(0.0, 0.2, 415e9, 0.16)


# -- on the face -------------------------------------------------------------------------------

def _face_contact(face, radial, circumferential, order=2):
    options = MeshOptions(radial=radial, circumferential=circumferential, order=order)
    basis = film_basis(annulus_mesh(R_I, R_O, options), order)
    return FaceContact.on_basis(CONTACT, face, basis), options


def test_parallel_face_carries_area_times_local_pressure():
    face = FaceGeometry(R_I, R_O, 1.0e-6)
    contact, _ = _face_contact(face, 4, 48)
    # curved P2 cells: the mesh area is short by 6e-7 on this mesh (fourth order in the cell size)
    assert contact.weights.sum() == pytest.approx(AREA, abs=0.0, rel=2e-6)
    for gap in (0.5e-6, 1.2e-6):
        load, stiffness = contact(gap)
        assert load == pytest.approx(AREA * gw_pressure_by_quad(gap), abs=0.0, rel=2e-6)
        assert stiffness == pytest.approx(-AREA * contact_pressure_slope(CONTACT, gap), abs=0.0,
                                          rel=2e-6)


def coned_contact_by_quad(gap, coning=CONING):
    return quad(lambda r: 2.0 * math.pi * r * contact_pressure(CONTACT, gap + coning * (r - R_I)),
                R_I, R_O, epsabs=0.0, epsrel=1e-12)[0]


def test_coned_face_contact_converges_to_radial_quadrature():
    face = CONED
    gap = 0.8e-6
    exact = coned_contact_by_quad(gap)
    errors = []
    for radial in (4, 8, 16):
        contact, _ = _face_contact(face, radial, 12 * radial)
        errors.append(abs(contact(gap)[0] / exact - 1.0))
    # measured 9.4e-6, 6.5e-7, 4.2e-8: fourth order, as the area of the curved cells
    assert errors[1] < 2e-6
    assert np.polyfit(np.log([1 / 4, 1 / 8, 1 / 16]), np.log(errors), 1)[0] == pytest.approx(
        4.0, abs=0.3)


def test_hertz_angular_stiffness_is_k_c_spread_evenly_by_quadrature():
    # k_c / A per unit area resisting the tilt's compression r sin(theta) gamma
    moment, _ = dblquad(lambda theta, r: PAPER_HERTZ_CONTACT.stiffness / AREA
                        * (r * math.sin(theta)) ** 2 * r, R_I, R_O, 0.0, 2 * math.pi)
    assert PAPER_HERTZ_CONTACT.angular_stiffness(CONED) == pytest.approx(moment, rel=1e-10)


def test_parallel_face_angular_contact_stiffness_is_the_uniform_spread():
    contact, _ = _face_contact(FaceGeometry(R_I, R_O, 1.0e-6), 4, 48)
    gap = 0.8e-6
    # a uniform local stiffness -p_c' spread over the face: k_asp (r_o^2 + r_i^2)/4 per axis
    assert contact.angular_stiffness(gap) == pytest.approx(
        contact(gap)[1] * (R_O ** 2 + R_I ** 2) / 4.0, abs=0.0, rel=2e-6)


def test_coned_face_angular_contact_stiffness_converges_to_radial_quadrature():
    # -dM_y/dgamma_y = -int p_c'(h(r)) r^2 sin^2(theta) dA = -pi int p_c'(h(r)) r^3 dr
    gap = 0.8e-6
    exact = quad(lambda r: -math.pi * r ** 3 * contact_pressure_slope(
        CONTACT, gap + CONING * (r - R_I)), R_I, R_O, epsabs=0.0, epsrel=1e-12)[0]
    errors = []
    for radial in (4, 8, 16):
        contact, _ = _face_contact(CONED, radial, 12 * radial)
        errors.append(abs(contact.angular_stiffness(gap) / exact - 1.0))
    assert errors[1] < 2e-6
    assert np.polyfit(np.log([1 / 4, 1 / 8, 1 / 16]), np.log(errors), 1)[0] == pytest.approx(
        4.0, abs=0.3)
    # the coned face touches at r_i, where r^2 is smallest: below the uniform spread
    stiffness = contact(gap)[1]
    assert exact < 0.95 * stiffness * (R_O ** 2 + R_I ** 2) / 4.0


def test_wavy_face_angular_contact_stiffness_matches_a_tensor_rule_per_axis():
    # three waves: K_yy = K_zz and the contact couples no tilt with z or with the other tilt.
    # Independent rule: Gauss-Legendre in r, the periodic trapezoid (spectral) in theta
    gap = 1.0e-6
    nodes, weights = np.polynomial.legendre.leggauss(60)
    r = R_I + (R_O - R_I) * (nodes + 1.0) / 2.0
    theta = np.linspace(0.0, 2.0 * math.pi, 720, endpoint=False)
    r, theta = np.meshgrid(r, theta, indexing="ij")
    local = gap + CONING * (r - R_I) + WAVY.waviness_amplitude * np.cos(3 * theta)
    density = (-contact_pressure_slope(CONTACT, local) * r * weights[:, None]
               * (R_O - R_I) / 2.0 * (2.0 * math.pi / theta.shape[1]))
    x, y = r * np.cos(theta), r * np.sin(theta)
    about_y, about_z = np.sum(density * y ** 2), np.sum(density * x ** 2)
    assert about_y == pytest.approx(about_z, rel=1e-10)
    for coupling in (y, x * y):
        assert abs(np.sum(density * coupling)) < 1e-10 * about_y
    contact, _ = _face_contact(WAVY, 8, 96)
    assert contact.angular_stiffness(gap) == pytest.approx(about_y, abs=0.0, rel=2e-6)


def _wavy_contact_load(gap):
    """F_c (N) of the wavy face at h0 = `gap` by double quadrature of p_c over one wave (2π/3,
    a third of the load)."""

    def pressure(theta, r):
        local = gap + CONING * (r - R_I) + WAVY.waviness_amplitude * math.cos(3 * theta)
        return float(contact_pressure(CONTACT, local)) * r

    return 3.0 * dblquad(pressure, R_I, R_O, 0.0, 2.0 * math.pi / 3.0, epsabs=0.0,
                         epsrel=1e-9)[0]


def test_wavy_face_contact_matches_double_quadrature():
    # at h0 = 1 µm the smallest gap (0.5 µm, at r_i and θ = π/3 + 2πk/3) touches, the rest barely
    gap = 1.0e-6
    exact = _wavy_contact_load(gap)
    contact, _ = _face_contact(WAVY, 8, 96)
    load, _ = contact(gap)
    assert load == pytest.approx(exact, abs=0.0, rel=2e-6)  # measured 5.8e-7
    # a parallel face at the smallest gap would carry 27 times more: only the valleys touch
    assert load < 0.1 * AREA * float(contact_pressure(CONTACT, gap - 0.5e-6))


def test_face_stiffness_is_minus_the_slope_of_the_face_load():
    contact, _ = _face_contact(WAVY, 4, 48)
    gap, step = 1.0e-6, 1e-4 * SIGMA
    difference = -(contact(gap + step)[0] - contact(gap - step)[0]) / (2.0 * step)
    assert contact(gap)[1] == pytest.approx(difference, abs=0.0, rel=1e-7)


def test_nodal_contact_pressure_lies_on_the_film_nodes():
    contact, options = _face_contact(WAVY, 2, 24)
    gap = 1.0e-6
    film = solve_film(replace(WAVY, film_thickness=gap), Fluid(0.03, None),
                      BoundaryPressures(1e5, 5e5), speed=0.0, mesh_options=options)
    np.testing.assert_allclose(gap + contact.node_gap_shape, film.film_thickness,
                               rtol=0.0, atol=1e-20)
    # pbdv moves by up to 1e-11 for a change of the gap in its last bit (rounding of h − h0)
    np.testing.assert_allclose(contact.pressure(gap),
                               contact_pressure(CONTACT, film.film_thickness), rtol=1e-10)


def test_face_contact_needs_an_asperity_contact():
    options = MeshOptions(radial=1, circumferential=12, order=1)
    basis = film_basis(annulus_mesh(R_I, R_O, options), 1)
    with pytest.raises(ValueError, match="AsperityContact"):
        FaceContact.on_basis({"roughness": 0.4e-6}, WAVY, basis)


# -- on the polar grid of the mass-conserving film ----------------------------------------------

def _polygon_area(circumferential):
    """The annulus between the two regular polygons of ``circumferential`` sides."""
    return (0.5 * circumferential * math.sin(2.0 * math.pi / circumferential)
            * (R_O ** 2 - R_I ** 2))


def test_polar_grid_contact_sums_the_vertex_rule():
    """On the polar grid the contact is summed with the film's vertex (trapezoidal) rule: the
    weights add up to the area of the polygonal annulus (the bilinear cells are trapezoids, whose
    corner rule is exact for their area), and a parallel face carries that area times p_c(h0)."""
    options = MeshOptions(radial=3, circumferential=36)
    basis = film_basis(polar_grid(R_I, R_O, options))
    parallel = FaceContact.on_basis(CONTACT, FaceGeometry(R_I, R_O, 1.0e-6), basis)
    assert parallel.weights.sum() == pytest.approx(_polygon_area(36), abs=0.0, rel=1e-13)
    for gap in (0.5e-6, 1.2e-6):
        load, stiffness = parallel(gap)
        assert load == pytest.approx(_polygon_area(36) * gw_pressure_by_quad(gap), abs=0.0,
                                     rel=1e-8)
        assert stiffness == pytest.approx(-_polygon_area(36) * contact_pressure_slope(CONTACT, gap),
                                          abs=0.0, rel=1e-12)


def test_polar_grid_contact_converges_at_second_order_on_a_wavy_face():
    """The vertex rule is second order: errors against the double quadrature of the wavy face
    fall fourfold per halving of both cell sizes. Measured 1.5e-1, 3.9e-2, 9.8e-3 (slope 1.99):
    large on coarse grids, because p_c(h) falls by orders of magnitude within one σ of the
    smallest gap (σ/β = 2.7 mm radially, a fraction of a wave around), which cells of 1.5 mm
    resolve poorly; the curved P2 sum above is fourth order."""
    gap = 1.0e-6
    exact = _wavy_contact_load(gap)
    sizes, errors = [], []
    for radial in (4, 8, 16):
        basis = film_basis(polar_grid(R_I, R_O, MeshOptions(radial, 24 * radial)))
        load, _ = FaceContact.on_basis(CONTACT, WAVY, basis)(gap)
        sizes.append(1.0 / radial)
        errors.append(abs(load / exact - 1.0))
    slope = np.polyfit(np.log(sizes), np.log(errors), 1)[0]
    assert slope == pytest.approx(2.0, abs=0.1)
    assert errors[-1] < 1.2e-2


def test_contact_pressure_of_the_mass_conserving_film_lies_on_its_nodes():
    options = MeshOptions(radial=2, circumferential=24)
    gap = 1.0e-6
    face = replace(WAVY, film_thickness=gap)
    film = solve_film(face, Fluid(0.03, 0.0), BoundaryPressures(1e5, 5e5), speed=100.0,
                      mesh_options=options, contact=CONTACT)
    assert film.cell_type == "quad" and film.contact_model == "asperity"
    np.testing.assert_allclose(film.contact_pressure,
                               contact_pressure(CONTACT, film.film_thickness), rtol=1e-10)
    contact = FaceContact.on_basis(CONTACT, face, film_basis(polar_grid(R_I, R_O, options)))
    load, stiffness = contact(gap)
    assert film.contact_load == pytest.approx(load, abs=0.0, rel=1e-14)
    assert film.contact_stiffness == pytest.approx(stiffness, abs=0.0, rel=1e-14)
    assert film.opening_force == pytest.approx(film.load + film.contact_load, abs=0.0, rel=1e-15)
    # film and asperities in parallel
    assert film.contact_stiffness_combined == pytest.approx(film.stiffness + stiffness, abs=0.0,
                                                            rel=1e-15)
    # h_min / σ: the smallest gap, 0.5 µm at r_i, over σ = 0.4 µm
    assert film.gap_to_roughness == pytest.approx(0.5e-6 / SIGMA, abs=0.0, rel=1e-12)
    assert film.minimum_gap == pytest.approx(0.5e-6, abs=0.0, rel=1e-12)
    # the asperities' friction at the mean radius, μ_c F_c r_m, and the film's Couette part
    mean = 0.5 * (R_I + R_O)
    assert film.friction_torque_contact == pytest.approx(
        CONTACT.friction_coefficient * film.contact_load * mean, abs=0.0, rel=1e-14)
    assert film.friction_torque == pytest.approx(
        film.friction_torque_couette + film.friction_torque_pressure
        + film.friction_torque_contact, abs=0.0, rel=1e-14)


def test_hertz_contact_is_in_series_and_carries_no_load():
    options = MeshOptions(radial=2, circumferential=24)
    film = solve_film(WAVY, Fluid(0.03, 0.0), BoundaryPressures(1e5, 5e5), speed=100.0,
                      mesh_options=options, contact=HertzContact(2.0e8))
    assert film.contact_model == "hertz_series"
    assert film.contact_load == 0.0 and film.friction_torque_contact == 0.0
    np.testing.assert_array_equal(film.contact_pressure, 0.0)
    assert film.contact_stiffness == 2.0e8
    assert film.contact_stiffness_combined == pytest.approx(
        film.stiffness * 2.0e8 / (film.stiffness + 2.0e8), abs=0.0, rel=1e-14)
    assert math.isnan(film.gap_to_roughness)
