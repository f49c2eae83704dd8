"""The rings as bodies (issue 27): their mass and inertias from section and density against
quadrature, the rigid-body limits refused, the mass centre behind the face against Newton-Euler,
the seat's dashpot turning with the shaft against the Jeffcott rotor with internal damping, and
the seat on the bending shaft against the beam's slope and its series angular stiffness."""

import math

import numpy as np
import pytest
from scipy.integrate import quad, tplquad
from scipy.optimize import brentq

from dynamics import (LinearModel, ParameterError, RingBody, RotatingDashpot, TiltParameters,
                      build_model, natural_modes, paper_parameters, paper_shaft, shaft_stiffness,
                      shaft_stiffness_with_slope)
from dynamics.network import circulatory_stiffness, damping_matrix, station_map
from dynamics.shaft import angular_flexibility, point_load_deflection, shaft_flexibility_with_slope
from dynamics.stability import growth_rate

SHAFT = paper_shaft()
SHAFT_3 = shaft_stiffness_with_slope(SHAFT)
RING = RingBody(0.0315, 0.040, 0.030, 1850.0)


def test_ring_mass_and_inertias_by_quadrature():
    a, b, half = RING.inner_radius, RING.outer_radius, RING.length / 2
    rho = RING.density

    def integral(integrand):  # over r, phi, x of the ring, dV = r dr dphi dx
        return rho * tplquad(lambda x, phi, r: integrand(r, phi, x) * r, a, b, 0.0, 2 * math.pi,
                             -half, half)[0]

    assert RING.mass == pytest.approx(integral(lambda r, phi, x: 1.0), rel=1e-10)
    assert RING.polar_inertia == pytest.approx(integral(lambda r, phi, x: r**2), rel=1e-10)
    # about the diameter along y: (z^2 + x^2), x axial
    assert RING.transverse_inertia == pytest.approx(
        integral(lambda r, phi, x: (r * math.sin(phi)) ** 2 + x**2), rel=1e-10)


def test_thin_disc_has_polar_inertia_twice_the_transverse():
    disc = RingBody(1e-9, 0.040, 1e-9, 7800.0)
    assert disc.polar_inertia == pytest.approx(2 * disc.transverse_inertia, rel=1e-12)
    # any ring: I_t = I_p / 2 + m L^2 / 12, so a thick one stays below I_p = 2 I_t
    assert RING.transverse_inertia == pytest.approx(
        RING.polar_inertia / 2 + RING.mass * RING.length**2 / 12, rel=1e-14)


def test_default_rings_are_the_paper_sections_in_carbon_and_sic():
    stationary, rotating = TiltParameters().bodies()
    assert rotating.mass == pytest.approx(1850.0 * math.pi * (0.040**2 - 0.0315**2) * 0.030)
    assert stationary.mass == pytest.approx(3100.0 * math.pi * (0.0375**2 - 0.030**2) * 0.010)
    assert rotating.polar_inertia <= 2 * rotating.transverse_inertia
    assert rotating.offset == 0.015 and stationary.offset == 0.0


@pytest.mark.parametrize("values, key", [
    ({"inertia_transverse_rotating": 1e-5}, "inertia_transverse_rotating"),
    ({"inertia_transverse_stationary": 1e-6}, "inertia_transverse_stationary"),
    ({"inertia_polar_rotating": 1e-5}, "inertia_polar_rotating"),
    # the paper's Table 4 polar inertia on the ring's own transverse one: I_p/I_t = 200
    ({"inertia_polar_rotating": 0.0154}, "inertia_polar_rotating"),
    ({"inertia_transverse_rotating": 8e-5, "inertia_polar_rotating": 0.0154},
     "inertia_polar_rotating"),
    ({"mass_centre_offset_rotating": 0.031}, "mass_centre_offset_rotating"),
    ({"mass_centre_offset_rotating": -0.001}, "mass_centre_offset_rotating"),
    ({"mount_rotating_damping_frame": "spinning"}, "mount_rotating_damping_frame"),
    ({"shaft_slope": "yes"}, "shaft_slope"),
])
def test_inertias_no_rigid_body_can_have_are_refused_with_the_key(values, key):
    with pytest.raises(ParameterError) as error:
        TiltParameters(**values)
    assert error.value.parameter == key


def test_table_4_polar_inertia_with_a_consistent_transverse_one_is_accepted():
    tilt = TiltParameters(inertia_polar_rotating=0.0154, inertia_transverse_rotating=0.0077)
    assert tilt.bodies()[1].polar_inertia == 0.0154


def test_a_seat_lighter_than_nothing_is_refused():
    light = paper_parameters()
    light = type(light)(**{**light.__dict__, "mass_rotating_ring": 0.05})
    with pytest.raises(ParameterError) as error:
        build_model(light, SHAFT_3, None, tilt=TiltParameters())
    assert error.value.parameter == "mass_rotating_ring"


def test_seat_on_the_slope_needs_the_shafts_slope_stiffness():
    with pytest.raises(ParameterError) as error:
        build_model(paper_parameters(), shaft_stiffness(SHAFT), None, tilt=TiltParameters())
    assert error.value.parameter == "shaft_stiffness"


def test_mass_centre_behind_the_face_answers_a_face_force_as_newton_euler():
    # a free ring (no seat, no springs) pushed radially at its face centre by F along y: its
    # mass centre accelerates F/m, and it turns at -d F / I_c about z (the force acts at -d
    # along x from the mass centre), so the face accelerates F/m + d^2 F / I_c
    body = TiltParameters().bodies()[1]
    m, d, I_c = body.mass, body.offset, body.transverse_inertia
    params = paper_parameters()
    params = type(params)(**{**params.__dict__, "mass_rotating_ring": m})
    M = build_model(params, SHAFT_3, None, tilt=TiltParameters()).M
    dof = build_model(params, SHAFT_3, None, tilt=TiltParameters()).dof
    pick = [dof.index(c) for c in ("y2", "az2", "z2", "ay2")]
    accelerations = np.linalg.solve(M[np.ix_(pick, pick)], [1.0, 0.0, 0.0, 0.0])
    np.testing.assert_allclose(accelerations, [1 / m + d**2 / I_c, -d / I_c, 0.0, 0.0],
                               rtol=1e-12, atol=1e-12 / m)
    # and a push along z turns it about y the other way (z_c = z - d ay)
    accelerations = np.linalg.solve(M[np.ix_(pick, pick)], [0.0, 0.0, 1.0, 0.0])
    np.testing.assert_allclose(accelerations, [0.0, 0.0, 1 / m + d**2 / I_c, d / I_c],
                               rtol=1e-12, atol=1e-12 / m)


# --- the dashpot that turns: the Jeffcott rotor with internal damping --------------------------

MASS, STIFFNESS, EXTERNAL, INTERNAL = 3.0, 4.0e6, 30.0, 12.0   # kg, N/m, N s/m, N s/m


def jeffcott(speed):
    dof = ("y2", "z2")  # a rotor's radial pair, so that the modes tell its whirl
    dashpots = (RotatingDashpot("internal", dof, None, INTERNAL),)
    C = damping_matrix(dof, dashpots) + EXTERNAL * np.eye(2)
    K = STIFFNESS * np.eye(2) + circulatory_stiffness(dof, dashpots, speed)
    return LinearModel(dof, MASS * np.eye(2), C, K)


def test_rotating_dashpot_destabilises_forward_whirl_at_the_classical_onset():
    # m r'' + (c_s + c_r) r' + (k - i Omega c_r) r = 0: r = e^{i w t} with w = w_n at
    # Omega = w_n (1 + c_s / c_r)
    omega_n = math.sqrt(STIFFNESS / MASS)
    expected = omega_n * (1 + EXTERNAL / INTERNAL)
    onset = brentq(lambda speed: growth_rate(natural_modes(jeffcott(speed)))[0],
                   0.5 * expected, 2.0 * expected, xtol=1e-12 * expected)
    assert onset == pytest.approx(expected, rel=1e-6)
    modes = natural_modes(jeffcott(1.01 * expected))
    assert modes.whirl[modes.least_stable()] == "forward"
    # turning the other way, it destabilises the whirl that goes with it: backward
    modes = natural_modes(jeffcott(-1.01 * expected))
    assert modes.whirl[modes.least_stable()] == "backward" and not modes.stable


def test_rotating_dashpot_at_rest_is_two_plain_ones():
    np.testing.assert_array_equal(jeffcott(0.0).K, STIFFNESS * np.eye(2))
    np.testing.assert_array_equal(jeffcott(0.0).C, (EXTERNAL + INTERNAL) * np.eye(2))


def test_seat_dashpot_turns_with_the_shaft_in_the_tilt_model():
    still = TiltParameters(mount_rotating_damping_frame="stationary", shaft_slope=False)
    turning = TiltParameters(mount_rotating_damping_frame="rotating", shaft_slope=False)
    speed = 314.0
    a = build_model(paper_parameters(), SHAFT_3, None, tilt=still, speed=speed)
    b = build_model(paper_parameters(), SHAFT_3, None, tilt=turning, speed=speed)
    np.testing.assert_array_equal(a.C, b.C)
    i, j = b.dof.index("ay2"), b.dof.index("az2")
    skew = b.K - a.K
    expected = np.zeros_like(skew)
    expected[i, j], expected[j, i] = speed * still.mount_rotating_damping, -speed * still.mount_rotating_damping
    np.testing.assert_allclose(skew, expected, rtol=1e-14, atol=1e-9)


# --- the seat on the bending shaft ---------------------------------------------------------------

def test_shaft_flexibility_with_slope_against_the_unit_load_integrals():
    # delta_ij = integral of m_i m_j / EI over the span, m_i the moment line of unit load i
    L, EI = SHAFT.length, SHAFT.bending_rigidity
    a_s, a_r = SHAFT.ring_positions

    def force_line(a):
        return lambda x: (L - a) * x / L if x <= a else a * (L - x) / L

    def moment_line(x):  # the unit couple at a_r whose work is C v'(a_r): a jump of +1 there
        return -x / L if x <= a_r else 1.0 - x / L

    lines = (force_line(a_s), force_line(a_r), moment_line)
    expected = np.array([[quad(lambda x: f(x) * g(x) / EI, 0.0, L, points=(a_s, a_r),
                               epsabs=0.0, epsrel=1e-13)[0] for g in lines] for f in lines])
    np.testing.assert_allclose(shaft_flexibility_with_slope(SHAFT), expected, rtol=1e-10)
    assert angular_flexibility(SHAFT) == pytest.approx(
        (a_r**3 + (L - a_r) ** 3) / (3 * EI * L**2), rel=1e-15)
    # 4.7e5 N m/rad at the rotating ring (physics notes section 8)
    assert 1 / angular_flexibility(SHAFT) == pytest.approx(4.70e5, rel=0.01)


def test_paper_model_is_the_same_with_the_shafts_slope_condensed_out():
    film = None
    with_slope = build_model(paper_parameters(damping_ratio=0.02), SHAFT_3, film)
    without = build_model(paper_parameters(damping_ratio=0.02), shaft_stiffness(SHAFT), film)
    for name in ("M", "C", "K"):
        np.testing.assert_allclose(getattr(with_slope, name), getattr(without, name), rtol=1e-9,
                                   atol=1e-9 * np.abs(getattr(without, name)).max())


def test_ring_tilts_with_the_shafts_slope_under_a_static_shaft_load():
    # nothing but its seat acts on the ring's tilt, so at rest the seat is relaxed and the ring
    # tilts as the shaft's slope at its station; the slope is that of the beam under the loads
    # it carries, here read off the deflection curve by a central difference
    model = build_model(paper_parameters(), SHAFT_3, None, tilt=TiltParameters())
    for axis, tilt, sign in (("y", "az2", 1.0), ("z", "ay2", -1.0)):
        load = np.zeros(len(model.dof))
        load[model.dof.index(f"{axis}3")] = 190.0
        q = np.linalg.solve(model.K, load)
        full, P = station_map(model.dof, model.springs)
        stations = P @ q
        w = np.array([stations[full.index(f"{axis}3_stationary")], q[model.dof.index(f"{axis}3")]])
        forces = shaft_stiffness(SHAFT) @ w          # moment-free: the seat is relaxed
        x, h = SHAFT.rotating_ring_position, 1e-5
        slope = sum(f * (point_load_deflection(SHAFT, a, x + h) - point_load_deflection(SHAFT, a, x - h))
                    / (2 * h) for f, a in zip(forces, SHAFT.ring_positions))
        assert sign * q[model.dof.index(tilt)] == pytest.approx(slope, rel=1e-7)
        assert abs(slope) > 1e-7


def test_seat_in_series_with_the_shafts_angular_stiffness():
    # rings free of each other and of the housing radially, so the beam's stations carry no
    # force: a moment on the ring's tilt meets the seat and the shaft's (a^3 + b^3)/(3 E I L^2)
    params = paper_parameters()
    params = type(params)(**{**params.__dict__, "k_ey3": 0.0, "k_ez3": 0.0, "k_ty3": 0.0,
                             "k_tz3": 0.0})
    tilt = TiltParameters()
    model = build_model(params, SHAFT_3, None, tilt=tilt)
    for coordinate in ("ay2", "az2"):
        load = np.zeros(len(model.dof))
        load[model.dof.index(coordinate)] = 1.0
        rotation = np.linalg.solve(model.K, load)[model.dof.index(coordinate)]
        expected = 1 / tilt.mount_rotating_stiffness + angular_flexibility(SHAFT)
        assert rotation == pytest.approx(expected, rel=1e-9)


def test_internal_damping_does_not_damp_the_synchronous_whirl():
    # an unbalance F e^{i Omega t} drives r = F / (k - m Omega^2 + i c_s Omega): the rotating
    # dashpot sees the synchronous whirl standing still (Omega - Omega = 0), so c_r drops out --
    # in the harmonic response and in the time response from rest once the transient is gone
    from dynamics import Load, harmonic_response, simulate

    speed = 0.6 * math.sqrt(STIFFNESS / MASS)
    model = jeffcott(speed)
    unbalance = [Load("unbalance", ("y2", "z2"), 50.0, 1)]
    expected = 50.0 / abs(STIFFNESS - MASS * speed**2 + 1j * EXTERNAL * speed)
    harmonic = harmonic_response([speed], model, unbalance)
    assert harmonic.steady_amplitude("y2")[0] == pytest.approx(expected, rel=1e-12)
    decay = (EXTERNAL + INTERNAL) / (2 * MASS)           # 1/s, the slowest root's order
    response = simulate(model, unbalance, speed, 12 / decay, 40 * speed / (2 * math.pi))
    late = response.time > 10 / decay
    radius = np.hypot(response.q[late, 0], response.q[late, 1])
    np.testing.assert_allclose(radius, expected, rtol=1e-3)


def test_the_tilt_model_is_axisymmetric():
    # turning every lateral pair by 90 degrees about the shaft (y -> z, z -> -y; ay -> az,
    # az -> -ay) leaves M, C and K as they are: the seat's dashpot on the shaft's slope, the
    # z plane's slope sign, the mass centre's coupling and the gyroscope all agree with it
    model = build_model(paper_parameters(damping_ratio=0.0), SHAFT_3, None,
                        tilt=TiltParameters(), speed=314.0)
    dof = model.dof
    R = np.eye(len(dof))
    for a, b in (("y1", "z1"), ("y2", "z2"), ("y3", "z3"), ("ay1", "az1"), ("ay2", "az2")):
        i, j = dof.index(a), dof.index(b)
        R[i, i] = R[j, j] = 0.0
        R[i, j], R[j, i] = -1.0, 1.0
    for name in ("M", "C", "K"):
        matrix = getattr(model, name)
        np.testing.assert_allclose(R @ matrix @ R.T, matrix, rtol=0,
                                   atol=1e-12 * np.abs(matrix).max())
    # and the seat's dashpot turning with the shaft is what makes K skew there
    i, j = dof.index("ay2"), dof.index("az2")
    assert model.K[i, j] == pytest.approx(-model.K[j, i]) and model.K[i, j] > 0
