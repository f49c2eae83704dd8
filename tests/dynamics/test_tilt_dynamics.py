"""Ring tilt: the flexibly mounted stator against its closed forms (roots of the complex
quadratic, the onset speed Omega_cr = 2 omega_n (1 + D_s/D), the steady runout and misalignment
response), the gyroscopic rotor, the series angular contact, the ring inertias by quadrature,
the time response with runout against an independent integration, the paper model unchanged by
a film with moments, and bad input."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import linear_sum_assignment

from dynamics import (DOF, FilmElement, LinearModel, Load, ParameterError, Runout,
                      TiltParameters, build_model, harmonic_response, model_dof, natural_modes,
                      paper_parameters, paper_shaft, shaft_stiffness_with_slope, simulate,
                      stability_onset,
                      tilt_loads, tilted_minimum_gap)
from dynamics.film import interpolate

SHAFT_K = shaft_stiffness_with_slope(paper_shaft())

# A flexibly mounted stator (physics notes section 6): full film about an axisymmetric state
I_T, K_S, D_S = 4.6e-3, 2.0e3, 2.0          # kg m^2, N m/rad, N m s/rad
S, D = 3.0e4, 40.0                          # N m/rad, N m s/rad
K_ZZ, C_ZZ, MASS, K_X = 2.5e8, 2.0e5, 7.92, 9.2e6
OMEGA_N = math.sqrt((K_S + S) / I_T)
ONSET = 2 * OMEGA_N * (1 + D_S / D)


def full_film(speed, k_zz=K_ZZ, s=S, d=D):
    """The full film's matrices at `speed` rad/s: K_yz = -K_zy = speed D / 2."""
    kappa = speed * d / 2
    K = [[k_zz, 0.0, 0.0], [0.0, s, kappa], [0.0, -kappa, s]]
    C = np.diag([C_ZZ, d, d])
    return FilmElement("parallel", k_zz, C_ZZ, 0.0, film_stiffness_matrix=K,
                       film_damping_matrix=C)


def stator(element):
    """The stator's axial and tilt coordinates on its mount; the rotor rigid (absent: ground)."""
    dof = ("x1", "ay1", "az1")
    return LinearModel(dof, np.diag([MASS, I_T, I_T]), np.diag([0.0, D_S, D_S]),
                       np.diag([K_X, K_S, K_S]), film=element)


def stator_at(element, speed):
    return stator(element)


def assert_same_roots(found, expected, rel):
    found, expected = np.ravel(found), np.ravel(expected)
    assert len(found) == len(expected)
    rows, columns = linear_sum_assignment(np.abs(found[:, None] - expected[None, :]))
    assert np.all(np.abs(found[rows] - expected[columns]) <= rel * np.abs(expected[columns]))


@pytest.mark.parametrize("speed", [0.0, 300.0, 0.8 * ONSET, 1.3 * ONSET])
def test_stator_roots_are_those_of_the_complex_quadratic(speed):
    # I_t s^2 + (D_s + D) s + (K_s + S - i kappa) = 0 (Gamma = gamma_y + i gamma_z) and its
    # conjugate (the real system's other two roots); the axial row is m s^2 + c s + k = 0
    kappa = speed * D / 2
    tilt = np.concatenate([np.roots([I_T, D_S + D, K_S + S - 1j * kappa]),
                           np.roots([I_T, D_S + D, K_S + S + 1j * kappa])])
    axial = np.roots([MASS, C_ZZ, K_X + K_ZZ])
    modes = natural_modes(stator(full_film(speed)))
    assert_same_roots(modes.roots, np.concatenate([tilt, axial]), rel=1e-8)
    assert modes.stable == (speed < ONSET)
    if speed > 0:  # the forward root is the least damped, and it whirls forward
        forward = tilt[np.argmax(tilt.real)]
        k = int(np.argmax(-modes.decay_rate))
        assert modes.eigenvalues[k, 0] == pytest.approx(
            forward if forward.imag > 0 else np.conj(forward), rel=1e-8)
        assert modes.whirl[k] == "forward" and modes.tilting[k]
        backward = [w for w, t in zip(modes.whirl, modes.tilting) if t and w == "backward"]
        assert len(backward) == 1
    else:
        assert set(modes.whirl) == {"none"}


def test_onset_speed_is_twice_the_natural_frequency_times_one_plus_the_damping_ratio():
    speeds = np.linspace(0.0, 3 * ONSET, 13)
    elements = [full_film(w) for w in speeds]
    onset = stability_onset(speeds, elements, stator_at)
    assert onset.speed == pytest.approx(ONSET, rel=1e-6)
    assert onset.whirl == "forward" and onset.dominant_dof in ("ay1", "az1")
    # a forward whirl at omega_n = Omega_cr / (2 (1 + D_s/D))
    assert onset.damped_frequency == pytest.approx(OMEGA_N / (2 * math.pi), rel=1e-6)
    assert not onset.unstable_from_start
    # stable over the whole map: no onset; unstable from the first speed: none either, said so
    assert math.isnan(stability_onset(speeds[:5], elements[:5], stator_at).speed)
    late = stability_onset(speeds[8:], elements[8:], stator_at)
    assert math.isnan(late.speed) and late.unstable_from_start


def test_a_narrow_unstable_window_is_found_at_both_ends_and_a_second_counted():
    """The stator goes unstable where the cross-coupling kappa exceeds omega_n (D_s + D): a film
    whose kappa rises and falls over the map (linear between its speeds, as the search
    interpolates it) opens a window one map step wide at each end; a second window is counted."""
    critical = OMEGA_N * (D_S + D)
    speeds = np.arange(1.0, 8.0) * 100.0
    factors = [0.5, 0.9, 1.2, 0.9, 0.6, 1.1, 0.8]

    def film(speed, factor):
        element = full_film(speed)
        K = np.array(element.film_stiffness_matrix)
        K[1, 2], K[2, 1] = factor * critical, -factor * critical
        return FilmElement("parallel", K_ZZ, C_ZZ, 0.0, film_stiffness_matrix=K,
                           film_damping_matrix=element.film_damping_matrix)

    onset = stability_onset(speeds, [film(w, f) for w, f in zip(speeds, factors)], stator_at)
    step = speeds[1] - speeds[0]
    # kappa = critical a third of the way from 0.9 to 1.2, and two thirds from 1.2 back to 0.9
    assert onset.speed == pytest.approx(speeds[1] + step / 3, rel=1e-6)
    assert onset.stable_again_speed == pytest.approx(speeds[2] + 2 * step / 3, rel=1e-6)
    assert onset.windows == 2 and onset.whirl == "forward"


def test_the_interpolated_element_is_linear_in_speed():
    a, b = full_film(100.0), full_film(300.0)
    middle = interpolate(a, b, 0.25)
    np.testing.assert_allclose(middle.film_stiffness_matrix, full_film(150.0).film_stiffness_matrix,
                               rtol=1e-14)
    with pytest.raises(ParameterError, match="share arrangement"):
        interpolate(a, FilmElement("series", K_ZZ, C_ZZ, 4.32e8), 0.5)


def test_steady_runout_and_misalignment_response_is_the_closed_form():
    speed, runout, misalignment = 0.6 * ONSET, 1.0e-4, 3.0e-5
    kappa = speed * D / 2
    model = stator(full_film(speed))
    loads = [Runout("r", runout), Load("m", ("ay1",), K_S * misalignment, 0)]
    response = harmonic_response([speed], model, loads)
    # I_t G'' + (D_s + D) G' + (K_s + S - i kappa) G = (S - i kappa + i Omega D) g_r e^{i Omega t}
    #                                                  + K_s g_si
    rotating = ((S - 1j * kappa + 1j * speed * D) * runout
                / (K_S + S - 1j * kappa - I_T * speed**2 + 1j * speed * (D_S + D)))
    static = K_S * misalignment / (K_S + S - 1j * kappa)
    order = list(response.order)
    ay1, az1 = model.dof.index("ay1"), model.dof.index("az1")
    X = response.displacement[0]
    assert X[order.index(1.0), ay1] == pytest.approx(rotating, rel=1e-12)
    assert X[order.index(1.0), az1] == pytest.approx(-1j * rotating, rel=1e-12)
    assert X[order.index(0.0), ay1] + 1j * X[order.index(0.0), az1] == pytest.approx(static,
                                                                                     rel=1e-12)
    # the relative tilt gamma = runout - stator: a circle of radius |g_r - G| about -G_static
    gamma = response.relative_tilt[0, order.index(1.0)]
    assert gamma == pytest.approx([runout - rotating, -1j * (runout - rotating)], rel=1e-12)
    alone = harmonic_response([speed], model, loads[:1])
    assert alone.misalignment_amplitude()[0] == pytest.approx(abs(runout - rotating), rel=1e-12)
    assert alone.misalignment_ratio()[0] == pytest.approx(abs(runout - rotating) / runout,
                                                          rel=1e-12)
    both = response.misalignment_amplitude()[0]
    assert both == pytest.approx(abs(runout - rotating) + abs(static), rel=1e-6)
    # the axial row: no tilt-axial coupling, no opening-force fluctuation from the runout
    assert abs(X[order.index(1.0), model.dof.index("x1")]) == 0.0


def test_time_response_with_runout_against_an_independent_integration():
    speed, runout = 0.5 * ONSET, 1.0e-4
    kappa = speed * D / 2
    model = stator(full_film(speed))
    duration, rate = 0.05, 20000.0
    response = simulate(model, [Runout("r", runout, phase=0.4)], speed, duration, rate)
    K = np.array([[S, kappa], [-kappa, S]])

    def rhs(t, state):
        a, v = state[:2], state[2:]
        e = runout * np.array([math.cos(speed * t + 0.4), math.sin(speed * t + 0.4)])
        de = runout * speed * np.array([-math.sin(speed * t + 0.4), math.cos(speed * t + 0.4)])
        moment = K @ (e - a) + D * (de - v) - K_S * a - D_S * v
        return np.concatenate([v, moment / I_T])

    reference = solve_ivp(rhs, (0.0, duration), np.zeros(4), method="DOP853", rtol=1e-11,
                          atol=1e-16, t_eval=response.time)
    tilt = response.q[:, 1:3]
    assert np.abs(tilt - reference.y[:2].T).max() <= 1e-7 * np.abs(reference.y[:2]).max()
    assert np.all(response.q[:, 0] == 0.0) and np.all(response.opening_force == 0.0)


def test_gyroscopic_rotor_whirls_forward_and_backward_at_the_closed_form_frequencies():
    # a free rotor on its angular mount: I_t s^2 - i I_p Omega s + K_r = 0 (and the conjugate)
    I_t, I_p, K_r, speed = 1.7e-3, 0.0154, 5.0e4, 300.0
    C = np.array([[0.0, I_p * speed], [-I_p * speed, 0.0]])
    model = LinearModel(("ay2", "az2"), np.eye(2) * I_t, C, np.eye(2) * K_r)
    modes = natural_modes(model)
    forward = (I_p * speed + math.sqrt((I_p * speed) ** 2 + 4 * I_t * K_r)) / (2 * I_t)
    backward = (-I_p * speed + math.sqrt((I_p * speed) ** 2 + 4 * I_t * K_r)) / (2 * I_t)
    found = {w: f for w, f in zip(modes.whirl, modes.damped_frequency * 2 * math.pi)}
    assert found["forward"] == pytest.approx(forward, rel=1e-10)
    assert found["backward"] == pytest.approx(backward, rel=1e-10)
    # the tilt model's gyroscope is this matrix (the rotating ring's own I_p), its seat's
    # dashpot on the square shaft in the stationary frame a plain one
    still = TiltParameters(shaft_slope=False, mount_rotating_damping_frame="stationary")
    tilt = build_model(paper_parameters(), SHAFT_K, None, tilt=still, speed=speed)
    i, j = tilt.dof.index("ay2"), tilt.dof.index("az2")
    polar = still.rotating_ring.polar_inertia
    assert tilt.C[i, j] == pytest.approx(polar * speed, rel=1e-15) and tilt.C[j, i] == -tilt.C[i, j]
    assert tilt.C[i, i] == still.mount_rotating_damping


def test_series_tilt_element_is_k_c_in_series_with_the_film_block():
    # the Hertz contact's angular stiffness as the film solve reports it (fem.HertzContact)
    k_c, k_gamma = 4.32e8, 4.32e8 * (0.0375**2 + 0.0315**2) / 4
    K_f = np.array([[2.5e8, 1e3, 0.0], [2e3, S, 900.0], [0.0, -900.0, S]])
    C_f = np.array([[2e7, 0.0, 10.0], [0.0, D, 0.0], [5.0, 0.0, D]])
    element = FilmElement("series", 2.5e8, 2e7, k_c, film_stiffness_matrix=K_f,
                          film_damping_matrix=C_f, angular_contact_stiffness=k_gamma)
    realization = element.realization(model_dof("tilt"))
    K_c = np.diag([k_c, k_gamma, k_gamma])
    for omega in (0.0, 37.0, 2e3, -500.0):
        film = K_f + 1j * omega * C_f
        expected = K_c @ np.linalg.solve(K_c + film, film)
        np.testing.assert_allclose(realization.dynamic(omega), expected, rtol=1e-9,
                                   atol=1e-12 * np.abs(expected).max())
    assert realization.states == 3
    np.testing.assert_allclose(realization.static, K_c @ np.linalg.solve(K_c + K_f, K_f),
                               rtol=1e-12)


def test_paper_model_is_unchanged_by_a_film_with_moments_and_by_the_tilt_coordinates():
    scalar = FilmElement("series", 2.5e8, 2.0e7, 4.32e8, film_load=700.0)
    K_f = np.array([[2.5e8, 0.0, 0.0], [0.0, S, 900.0], [0.0, -900.0, S]])
    tilted = FilmElement("series", 2.5e8, 2.0e7, 4.32e8, film_load=700.0,
                         film_stiffness_matrix=K_f, film_damping_matrix=np.diag([2.0e7, D, D]),
                         angular_contact_stiffness=2.6e5)
    params = paper_parameters(damping_ratio=0.0)
    paper = build_model(params, SHAFT_K, scalar)
    same = build_model(params, SHAFT_K, tilted)
    assert paper.dof == same.dof == DOF and same.internal_states == 1
    for a, b in zip(paper.state_matrices(), same.state_matrices()):
        np.testing.assert_array_equal(a, b)
    loads = [Load("F1x", ("x2",), 189.3, 1), Load("F2", ("y3", "z3"), 191.6, 1)]
    r1, r2 = (simulate(m, loads, 125.66, 0.05, 20000.0) for m in (paper, same))
    np.testing.assert_array_equal(r1.q, r2.q)
    # the tilt model holds the paper model's 11 coordinates unchanged beside the tilts: with no
    # z-gamma coupling in the film, a seat on a square shaft and the ring's mass centre at its
    # face, its non-tilt modes are the paper model's (the shaft's slope and the offset couple
    # them: test_ring_bodies)
    apart = TiltParameters(shaft_slope=False, mass_centre_offset_rotating=0.0)
    tilt = build_model(params, SHAFT_K, tilted, tilt=apart, speed=125.66)
    assert tilt.dof == DOF + ("ay1", "az1", "ay2", "az2")
    np.testing.assert_array_equal(tilt.K[:11, :11], paper.K)
    np.testing.assert_array_equal(tilt.M[:11, :11], paper.M)
    modes, reference = natural_modes(tilt), natural_modes(paper)
    plain = ~modes.tilting & ~modes.internal_pole
    np.testing.assert_allclose(np.sort(modes.damped_frequency[plain]),
                               np.sort(reference.damped_frequency[~reference.internal_pole]),
                               rtol=1e-10)
    assert modes.tilting.sum() == 4 and modes.internal_pole.sum() == 3


def test_tilt_model_stability_and_runout_response_at_the_default_mounts():
    tilt = TiltParameters()
    element = full_film(200.0, s=S, d=D)
    model = build_model(paper_parameters(damping_ratio=0.02), SHAFT_K, element, tilt=tilt,
                        speed=200.0)
    modes = natural_modes(model)
    assert modes.stable and set(np.array(modes.whirl)[modes.tilting]) <= {"forward", "backward"}
    response = harmonic_response([200.0], model, tilt_loads(tilt))
    assert response.runout == tilt.runout and 0 < response.misalignment_ratio()[0] < 2


def test_bad_tilt_input_names_the_field():
    for field in ("mount_stationary_stiffness", "mount_rotating_damping", "runout"):
        with pytest.raises(ParameterError) as error:
            TiltParameters(**{field: -1.0})
        assert error.value.parameter == field
    for field in ("inertia_transverse_stationary", "inertia_transverse_rotating"):
        with pytest.raises(ParameterError) as error:
            TiltParameters(**{field: -1e-3})
        assert error.value.parameter == field and "positive" in str(error.value)
    with pytest.raises(ParameterError, match="3x3") as error:
        FilmElement("parallel", 1.0, 0.0, 0.0, film_stiffness_matrix=np.eye(2),
                    film_damping_matrix=np.eye(3))
    assert error.value.parameter == "film_stiffness_matrix"
    with pytest.raises(ParameterError, match="must equal the axial"):
        FilmElement("parallel", 1.0, 0.0, 0.0, film_stiffness_matrix=2 * np.eye(3),
                    film_damping_matrix=np.zeros((3, 3)))
    with pytest.raises(ParameterError, match="angular_contact_stiffness"):
        FilmElement("series", 1.0, 1.0, 4e8, film_stiffness_matrix=np.eye(3),
                    film_damping_matrix=np.eye(3))
    with pytest.raises(ParameterError, match="needs the tilt model"):
        harmonic_response([100.0], build_model(paper_parameters(), SHAFT_K, None),
                          [Runout("r", 1e-4)])


def test_a_runout_larger_than_the_gap_allows_is_reported_not_raised():
    # h_min 2 um, r_o 37.5 mm: a relative tilt above 5.3e-5 rad closes the gap at the rim
    speed = 0.5 * ONSET
    response = harmonic_response([speed], stator(full_film(speed)), [Runout("r", 1.0e-3)])
    amplitude = response.misalignment_amplitude()
    gap = tilted_minimum_gap(2.0e-6, 0.0375, amplitude)
    assert gap[0] == pytest.approx(2.0e-6 - 0.0375 * amplitude[0]) and gap[0] < 0
    assert tilted_minimum_gap(2.0e-6, 0.0375, [1e-5])[0] > 0
    # at rest the runout is a static tilt: the stator takes S / (K_s + S) of it
    rest = harmonic_response([0.0], stator(full_film(0.0)), [Runout("r", 1.0e-4)])
    assert rest.misalignment_amplitude()[0] == pytest.approx(1.0e-4 * K_S / (K_S + S), rel=1e-12)


def test_series_tilt_element_time_response_with_runout_against_an_independent_integration():
    # the stator on a series element: K_c (y - u) = K_f u + C_f u', y = runout - a (per axis pair)
    speed, runout, k_gamma = 0.5 * ONSET, 1.0e-4, 5.0e4
    kappa = speed * D / 2
    K_f = np.array([[K_ZZ, 0, 0], [0, S, kappa], [0, -kappa, S]])
    element = FilmElement("series", K_ZZ, C_ZZ, 4.32e8, film_stiffness_matrix=K_f,
                          film_damping_matrix=np.diag([C_ZZ, D, D]),
                          angular_contact_stiffness=k_gamma)
    model = stator(element)
    assert model.internal_states == 3
    duration, rate = 0.05, 20000.0
    response = simulate(model, [Runout("r", runout, phase=0.4)], speed, duration, rate)
    K_t = K_f[1:, 1:]

    def rhs(t, state):
        a, v, u = state[:2], state[2:4], state[4:]
        y = runout * np.array([math.cos(speed * t + 0.4), math.sin(speed * t + 0.4)]) - a
        force = k_gamma * (y - u)
        du = (k_gamma * y - (k_gamma * np.eye(2) + K_t) @ u) / D
        return np.concatenate([v, (force - K_S * a - D_S * v) / I_T, du])

    reference = solve_ivp(rhs, (0.0, duration), np.zeros(6), method="DOP853", rtol=1e-11,
                          atol=1e-16, t_eval=response.time)
    tilt = response.q[:, 1:3]
    assert np.abs(tilt - reference.y[:2].T).max() <= 1e-7 * np.abs(reference.y[:2]).max()
    assert np.all(response.q[:, 0] == 0.0)
    # and the steady state it reaches is the harmonic response's
    steady = harmonic_response([speed], model, [Runout("r", runout, phase=0.4)])
    late = response.time > duration - 2 * math.pi / speed
    expected = steady.periodic("ay1", response.time[late], 0)
    decay = natural_modes(model).decay_rate[natural_modes(model).tilting].min()
    assert math.exp(-decay * (duration - 2 * math.pi / speed)) < 1e-2  # the transient is gone
    assert np.abs(response.coordinate("ay1")[late] - expected).max() <= 2e-2 * np.abs(expected).max()


def test_round_off_couplings_of_a_film_solve_are_zero_and_a_real_one_is_kept():
    # what a film solve of an axisymmetric face gives: ~1e-16 of the scale in the z-gamma entries
    K_f = np.array([[2.5e8, 0, 0], [0, 4.0e6, 4.2e6], [0, -4.2e6, 4.0e6]])
    C_f = np.array([[2.5e7, 2.5e-10, 1.2e-10], [2.7e-10, 1.5e4, -6e-12], [1.3e-10, -6e-12, 1.5e4]])
    noisy = FilmElement("parallel", 2.5e8, 2.5e7, 0.0, film_stiffness_matrix=K_f,
                        film_damping_matrix=C_f)
    assert np.array(noisy.film_damping_matrix)[0, 1:].tolist() == [0.0, 0.0]
    assert np.array(noisy.film_damping_matrix)[1, 2] == 0.0
    model = build_model(paper_parameters(damping_ratio=0.02), SHAFT_K, noisy, tilt=TiltParameters(),
                        speed=167.6)
    modes = natural_modes(model)
    axial = [k for k, name in enumerate(modes.dominant_dof) if name.startswith("x")]
    assert axial and all(modes.whirl[k] == "none" for k in axial)
    assert {modes.whirl[k] for k in np.flatnonzero(modes.tilting)} == {"forward", "backward"}
    coupled = C_f.copy()
    coupled[0, 1] = 1e-3 * math.sqrt(2.5e7 * 1.5e4)
    kept = FilmElement("parallel", 2.5e8, 2.5e7, 0.0, film_stiffness_matrix=K_f,
                       film_damping_matrix=coupled)
    assert np.array(kept.film_damping_matrix)[0, 1] == coupled[0, 1]


def test_the_campbell_diagram_marks_forward_and_backward_whirl():
    import matplotlib
    matplotlib.use("Agg")
    from dynamics import campbell_from_modes
    from dynamics.figures import campbell_diagram

    speeds = np.linspace(0.0, 0.9 * ONSET, 6)
    modes = [natural_modes(stator(full_film(w))) for w in speeds]
    table = campbell_from_modes(speeds, modes, stator(full_film(0.0)).M, [1], 0.05)
    assert set(table.whirl[0]) == {"none"} and {"forward", "backward"} <= set(table.whirl[-1])
    labels = campbell_diagram(table).axes[0].get_legend_handles_labels()[1]
    assert "forward whirl" in labels and "backward whirl" in labels
    row = table.stability_table()[-1]
    assert row["whirl"] in ("forward", "backward", "none") and row["speed_rpm"] == pytest.approx(
        speeds[-1] * 30 / math.pi)


def test_the_paper_model_both_ways_the_scalar_zener_written_out_and_the_element_interface():
    # the equations of the 11-coordinate model before the element interface, written out here:
    #   M q'' + C q' + (K + k_c g g^T) q - k_c g u = f,   c_e u' + (k_c + k_e) u - k_c g^T q = 0
    k_e, c_e, k_c = 2.5e8, 2.0e7, 4.32e8
    model = build_model(paper_parameters(damping_ratio=0.02), SHAFT_K,
                        FilmElement("series", k_e, c_e, k_c, film_load=700.0))
    n = len(DOF)
    g = np.zeros(n)
    g[DOF.index("x2")], g[DOF.index("x1")] = 1.0, -1.0
    inverse_mass = np.linalg.inv(model.M)
    A = np.zeros((2 * n + 1, 2 * n + 1))
    A[:n, n:2 * n] = np.eye(n)
    A[n:2 * n, :n] = -inverse_mass @ (model.K + k_c * np.outer(g, g))
    A[n:2 * n, n:2 * n] = -inverse_mass @ model.C
    A[n:2 * n, 2 * n] = inverse_mass @ (k_c * g)
    A[2 * n, :n] = k_c * g / c_e
    A[2 * n, 2 * n] = -(k_c + k_e) / c_e
    np.testing.assert_allclose(model.state_matrices()[0], A, rtol=1e-15, atol=0)
    np.testing.assert_array_equal(model.static_stiffness,
                                  model.K + k_e * k_c / (k_e + k_c) * np.outer(g, g))
    for omega in (0.0, 125.66, 3e3):
        Z = k_c * (k_e + 1j * omega * c_e) / (k_c + k_e + 1j * omega * c_e)
        expected = model.K - omega**2 * model.M + 1j * omega * model.C + Z * np.outer(g, g)
        np.testing.assert_allclose(model.dynamic_stiffness(omega), expected, rtol=1e-15,
                                   atol=1e-15 * np.abs(expected).max())
