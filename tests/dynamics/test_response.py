"""Exact time response: closed forms, invariants, an independent integrator, warnings, bad input."""

import math
import warnings

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from samples import load_history

from dynamics.film import FilmElement
from dynamics.loads import Load
from dynamics.response import simulate
from dynamics.system import DOF, LinearModel
from sealio.speeds import speed_rad_s


def oscillator(mass, damping, stiffness):
    """1-DOF rotating ring x2 on the film (k || c) against a rigid stationary ring (dh = x2):
    the film element joins x2 to x1, which the model lacks (a fixed part)."""
    return LinearModel(("x2",), np.array([[mass]]), np.zeros((1, 1)), np.zeros((1, 1)),
                       film=FilmElement("parallel", stiffness, damping, 0.0))


def harmonic_from_rest(mass, damping, stiffness, amplitude, omega, phase, t):
    """Closed-form x(t), x'(t) of m x'' + c x' + k x = F cos(W t + phase), x(0) = x'(0) = 0, c > 0."""
    wn = math.sqrt(stiffness / mass)
    zeta = damping / (2 * math.sqrt(stiffness * mass))
    wd = wn * math.sqrt(1 - zeta**2)
    X = amplitude / math.hypot(stiffness - mass * omega**2, damping * omega)
    lag = math.atan2(damping * omega, stiffness - mass * omega**2)
    a = -X * math.cos(phase - lag)
    b = (X * omega * math.sin(phase - lag) + zeta * wn * a) / wd
    decay = np.exp(-zeta * wn * t)
    x = X * np.cos(omega * t + phase - lag) + decay * (a * np.cos(wd * t) + b * np.sin(wd * t))
    v = (-X * omega * np.sin(omega * t + phase - lag)
         + decay * ((-zeta * wn * a + wd * b) * np.cos(wd * t) + (-zeta * wn * b - wd * a) * np.sin(wd * t)))
    return x, v


def random_model(seed, rayleigh=(0.0, 0.0), film_damping=0.0):
    """11-DOF spring network with random masses and springs: M, K SPD, K symmetric by construction."""
    rng = np.random.default_rng(seed)
    n = len(DOF)
    mass = np.where([d.startswith("theta") for d in DOF], rng.uniform(0.01, 0.02, n), rng.uniform(1, 10, n))
    K = np.diag(10 ** rng.uniform(5, 7, n))
    for _ in range(15):
        i, j = rng.choice(n, 2, replace=False)
        k = 10 ** rng.uniform(5, 7)
        K[[i, j], [i, j]] += k
        K[i, j] -= k
        K[j, i] -= k
    gap = np.zeros(n)
    gap[DOF.index("x2")], gap[DOF.index("x1")] = 1.0, -1.0
    M = np.diag(mass)
    C = rayleigh[0] * M + rayleigh[1] * K + film_damping * np.outer(gap, gap)
    return LinearModel(DOF, M, C, K)


# --- closed forms -------------------------------------------------------------------------------


def test_step_response_of_a_damped_oscillator_and_its_opening_force():
    m, c, k, F, W0 = 2.0, 40.0, 8.0e4, 10.0, 500.0
    r = simulate(oscillator(m, c, k), [Load("F", "x2", F, 0)], speed=0.0, duration=2.0,
                 sample_rate=4000.0, film_load=W0)
    wn, zeta = math.sqrt(k / m), c / (2 * math.sqrt(k * m))
    wd, t = wn * math.sqrt(1 - zeta**2), r.time
    x = F / k * (1 - np.exp(-zeta * wn * t) * (np.cos(wd * t) + zeta / math.sqrt(1 - zeta**2) * np.sin(wd * t)))
    v = F / k * wn / math.sqrt(1 - zeta**2) * np.exp(-zeta * wn * t) * np.sin(wd * t)
    np.testing.assert_allclose(r.q[:, 0], x, rtol=0, atol=1e-12 * F / k)
    np.testing.assert_allclose(r.velocity[:, 0], v, rtol=0, atol=1e-12 * np.abs(v).max())
    np.testing.assert_allclose(r.opening_force, W0 - k * x - c * v, rtol=0, atol=1e-10 * F)
    assert r.opening_force[-1] == pytest.approx(W0 - F, abs=1e-6 * F)  # settled: dh = F / k
    assert r.time.size == 8001 and r.time[-1] == pytest.approx(2.0)


@pytest.mark.parametrize("phase", [0.0, 1.1])
@pytest.mark.parametrize("ratio", [0.37, 1.0, 2.6])  # forcing / natural frequency
def test_harmonic_response_of_a_damped_oscillator(ratio, phase):
    m, c, k, F = 1.5, 6.0, 6.0e4, 3.0
    omega = ratio * math.sqrt(k / m)
    r = simulate(oscillator(m, c, k), [Load("F", "x2", F, 2, phase=phase)], speed=omega / 2,
                 duration=0.4, sample_rate=5000.0)
    x, v = harmonic_from_rest(m, c, k, F, omega, phase, r.time)
    np.testing.assert_allclose(r.q[:, 0], x, rtol=0, atol=1e-11 * np.abs(x).max())
    np.testing.assert_allclose(r.velocity[:, 0], v, rtol=0, atol=1e-11 * np.abs(v).max())
    np.testing.assert_allclose(r.force[:, 0], F * np.cos(omega * r.time + phase), atol=1e-12 * F)


def test_undamped_oscillator_off_resonance():
    m, k, F, omega = 2.0, 5.0e4, 4.0, 90.0
    r = simulate(oscillator(m, 0.0, k), [Load("F", "x2", F, 1)], omega, 1.0, 2000.0)
    wn = math.sqrt(k / m)
    x = F / (k - m * omega**2) * (np.cos(omega * r.time) - np.cos(wn * r.time))
    np.testing.assert_allclose(r.q[:, 0], x, rtol=0, atol=1e-11 * np.abs(x).max())


@pytest.mark.parametrize("phase", [0.0, -math.pi / 2])  # F cos(w t) and F sin(w t)
def test_undamped_oscillator_at_exact_resonance_grows_secularly(phase):
    m, k, F = 2.0, 8.0e4, 10.0
    wn = math.sqrt(k / m)
    r = simulate(oscillator(m, 0.0, k), [Load("F", "x2", F, 1, phase=phase)], wn, 2.0, 2000.0)
    t = r.time
    if phase == 0.0:
        x = F / (2 * m * wn) * t * np.sin(wn * t)
    else:
        x = F / (2 * k) * (np.sin(wn * t) - wn * t * np.cos(wn * t))
    np.testing.assert_allclose(r.q[:, 0], x, rtol=0, atol=1e-11 * np.abs(x).max())
    assert np.abs(x[t > 1.9]).max() > 10 * np.abs(x[t < 0.2]).max()  # the secular term is there


def test_isotropic_ring_at_resonance_with_a_rotating_load():
    # y and z share one frequency (a repeated eigenvalue) and F1 rotates at exactly that frequency.
    m, k, F = 2.4, 6.4e8, 189.3
    wn = math.sqrt(k / m)
    model = LinearModel(("y2", "z2"), m * np.eye(2), np.zeros((2, 2)), k * np.eye(2))
    r = simulate(model, [Load("F1", ("y2", "z2"), F, 1)], wn, 0.01, 200000.0)
    t = r.time
    y = F / (2 * m * wn) * t * np.sin(wn * t)
    z = F / (2 * k) * (np.sin(wn * t) - wn * t * np.cos(wn * t))
    np.testing.assert_allclose(r.q, np.column_stack([y, z]), rtol=0, atol=1e-10 * np.abs(y).max())


def test_two_mass_chain_step_against_its_modes_in_closed_form():
    # ground -k1- x1 -k2- x2, the film spring k2 between the rings; step force F on x2.
    m1, m2, k1, k2, F, W0 = 7.92, 2.4, 6.63e7, 6.6e5, 189.3, 2000.0
    M, K = np.diag([m1, m2]), np.array([[k1 + k2, -k2], [-k2, k2]])
    structure = np.array([[k1, 0.0], [0.0, 0.0]])  # the film k2 is the model's element
    model = LinearModel(("x1", "x2"), M, np.zeros((2, 2)), structure,
                        film=FilmElement("parallel", k2, 0.0, 0.0))
    r = simulate(model, [Load("F", "x2", F, 0)], 0.0, 0.5, 20000.0, film_load=W0)
    # det(K - lam M) = 0: m1 m2 lam^2 - (m1 k2 + m2 (k1 + k2)) lam + k1 k2 = 0
    b, disc = m1 * k2 + m2 * (k1 + k2), math.sqrt((m1 * k2 + m2 * (k1 + k2)) ** 2 - 4 * m1 * m2 * k1 * k2)
    q = np.zeros((r.time.size, 2))
    for lam in ((b - disc) / (2 * m1 * m2), (b + disc) / (2 * m1 * m2)):
        shape = np.array([k2, k1 + k2 - lam * m1])
        shape /= math.sqrt(shape @ M @ shape)
        q += np.outer(1 - np.cos(math.sqrt(lam) * r.time), shape * shape[1] * F / lam)
    np.testing.assert_allclose(r.q, q, rtol=0, atol=1e-11 * np.abs(q).max())
    static_gap = F / k2
    np.testing.assert_allclose(r.opening_force, W0 - k2 * (q[:, 1] - q[:, 0]), rtol=0, atol=1e-9 * F)
    assert np.mean(q[:, 1] - q[:, 0]) == pytest.approx(static_gap, rel=1e-2)


# --- invariants on the 11-DOF system ------------------------------------------------------------


def test_constant_loads_with_damping_settle_to_the_static_deflection():
    model = random_model(1, rayleigh=(300.0, 2e-4), film_damping=50.0)
    loads = [Load("M1", "theta1", 64.43, 0), Load("P", ("y2", "x3"), 189.3, 0, phase=0.7)]
    r = simulate(model, loads, speed=100.0, duration=1.0, sample_rate=5000.0)
    static = np.linalg.solve(model.K, r.force[-1])
    np.testing.assert_allclose(r.q[-1], static, rtol=0, atol=1e-9 * np.abs(static).max())
    assert np.abs(r.velocity[-1]).max() < 1e-9 * np.abs(static).max() * 1e3


def test_undamped_vibration_about_a_step_conserves_energy_to_round_off():
    model = random_model(2)
    loads = [Load("M2", "theta2", 79.57, 0), Load("P", ("x1", "z3"), 191.6, 0, phase=-0.4)]
    r = simulate(model, loads, speed=0.0, duration=0.5, sample_rate=20000.0)
    F = r.force[-1]
    energy = (0.5 * np.einsum("ti,ij,tj->t", r.velocity, model.M, r.velocity)
              + 0.5 * np.einsum("ti,ij,tj->t", r.q, model.K, r.q) - r.q @ F)
    scale = 0.5 * F @ np.linalg.solve(model.K, F)
    assert np.abs(energy).max() < 1e-11 * scale
    assert np.abs(r.q).max() > 1.5 * np.abs(np.linalg.solve(model.K, F)).max()  # it does vibrate


def test_samples_do_not_depend_on_the_sample_rate():
    # No step-size error: a coarse run (its fast modes above Nyquist) hits the fine run's values.
    model = random_model(5, rayleigh=(2.0, 0.0), film_damping=10.0)
    loads = [Load("F1", ("y2", "z2"), 189.3, 1), Load("M1", "theta1", 64.43, 0)]
    fine = simulate(model, loads, 150.0, 0.2, 40000.0)
    with pytest.warns(UserWarning, match="Nyquist"):
        coarse = simulate(model, loads, 150.0, 0.2, 400.0)
    np.testing.assert_allclose(coarse.q, fine.q[::100], rtol=0, atol=1e-10 * np.abs(fine.q).max())


def test_agrees_with_an_independent_integrator():
    model = random_model(3, rayleigh=(5.0, 1e-6), film_damping=20.0)
    speed, loads = 2 * math.pi * 25.0, [
        Load("F1", ("y2", "z2"), 189.3, 1, phase=0.2),
        Load("B", "x2", 30.0, 2.5, phase=-1.0),
        Load("M1", "theta1", 64.43, 0),
    ]
    duration = 0.05
    r = simulate(model, loads, speed, duration, sample_rate=20000.0)
    inverse_mass = np.linalg.inv(model.M)

    load = load_history(loads, speed, DOF)

    def rate(t, y):
        q, v = y[:11], y[11:]
        return np.concatenate([v, inverse_mass @ (load(t) - model.C @ v - model.K @ q)])

    def reference(rtol):
        scale = np.concatenate([np.full(11, 1e-5), np.full(11, 1e-2)])
        sol = solve_ivp(rate, (0, duration), np.zeros(22), method="DOP853", t_eval=r.time,
                        rtol=rtol, atol=1e-6 * rtol * scale)
        assert sol.success
        return sol.y[:11].T

    fine, finer = reference(1e-10), reference(5e-11)
    size = np.abs(finer).max(axis=0)  # per coordinate
    assert (np.abs(fine - finer).max(axis=0) / size).max() < 2e-9  # the reference has converged
    # 1e-8 of each coordinate's range: the reference's own error (5e-10 measured) with a margin
    np.testing.assert_array_less(np.abs(r.q - finer).max(axis=0), 1e-8 * size)
    np.testing.assert_allclose(r.force, np.array([load(t) for t in r.time]), rtol=0, atol=1e-11)


# --- warnings and bad input ---------------------------------------------------------------------


def test_warns_when_an_excited_mode_is_above_nyquist():
    k, m = (2 * math.pi * 3000.0) ** 2 * 0.5, 0.5
    with pytest.warns(UserWarning, match=r"3000\.0 Hz .*Nyquist frequency 1000\.0 Hz"):
        simulate(oscillator(m, 1.0, k), [Load("F", "x2", 1.0, 0)], 0.0, 0.1, 2000.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        simulate(oscillator(m, 1.0, k), [Load("F", "x2", 1.0, 0)], 0.0, 0.01, 8000.0)


def test_no_warning_for_a_fast_mode_the_loads_do_not_excite():
    fast = (2 * math.pi * 3000.0) ** 2
    model = LinearModel(("x1", "x2"), np.eye(2), np.zeros((2, 2)), np.diag([fast, 1.0e4]))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        simulate(model, [Load("F", "x2", 1.0, 0)], 0.0, 0.1, 2000.0)


BASE = {"speed": 10.0, "duration": 0.1, "sample_rate": 1000.0, "film_load": 0.0}


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"duration": 0.0}, "duration must be positive"),
        ({"duration": -1.0}, "duration must be positive"),
        ({"duration": math.nan}, "duration must be finite"),
        ({"duration": "long"}, "duration must be a number"),
        ({"duration": 1e-4}, "shorter than one sample period"),
        ({"sample_rate": 0.0}, "sample_rate must be positive"),
        ({"sample_rate": math.inf}, "sample_rate must be finite"),
        ({"sample_rate": 7.0}, r"sample_rate 7.0 Hz is below twice the highest load frequency 4.77"),
        ({"speed": math.nan}, "speed must be finite"),
        ({"film_load": math.inf}, "film_load must be finite"),
    ],
)
def test_bad_run_input_is_named(change, message):
    load = Load("F", "x2", 1.0, 3)  # 3 x 10 rad/s = 4.77 Hz
    with pytest.raises(ValueError, match=message):
        simulate(oscillator(1.0, 1.0, 100.0), [load], **(BASE | change))


def test_load_on_a_coordinate_absent_from_the_model():
    with pytest.raises(ValueError, match="'y2' is not in the model's dof"):
        simulate(oscillator(1.0, 1.0, 100.0), [Load("F", ("y2", "z2"), 1.0, 1)], **BASE)


@pytest.mark.parametrize(
    ("M", "message"),
    [(np.array([[-1.0]]), "model.M must be positive definite"),
     (np.eye(2), r"model.M must be 1x1"),
     (np.array([[math.nan]]), "model.M must be finite")],
)
def test_bad_model_is_named(M, message):
    model = LinearModel(("x2",), M, np.zeros((1, 1)), np.ones((1, 1)))
    with pytest.raises(ValueError, match=message):
        simulate(model, [Load("F", "x2", 1.0, 0)], **BASE)


def test_unstable_model_raises_instead_of_returning_overflow():
    model = LinearModel(("x2",), np.eye(1), np.zeros((1, 1)), np.array([[-1.0e6]]))
    with pytest.raises(RuntimeError, match="not finite"):
        simulate(model, [Load("F", "x2", 1.0, 0)], 0.0, 2.0, 1000.0)


# --- the result object --------------------------------------------------------------------------


def test_summary_of_a_steady_rotating_load_matches_the_closed_form():
    # Isotropic rotating ring (x2, y2, z2 alike), F1 rotating in y-z and a harmonic axial force.
    m, c, k, F, Fx, W0 = 2.4, 60.0, 9.0e5, 189.3, 20.0, 1500.0
    radial = np.diag([0.0, 1.0, 1.0])  # x2 on the film element (k || c), y2 and z2 on the structure
    model = LinearModel(("x2", "y2", "z2"), m * np.eye(3), c * radial, k * radial,
                        film=FilmElement("parallel", k, c, 0.0))
    omega = 2 * math.pi * 40.0
    loads = [Load("F1", ("y2", "z2"), F, 1), Load("A", "x2", Fx, 1, phase=0.5)]
    r = simulate(model, loads, omega, duration=2.0, sample_rate=20000.0, film_load=W0)
    s = r.summary(transient=1.0)
    x, v = harmonic_from_rest(m, c, k, Fx, omega, 0.5, r.time)
    y, _ = harmonic_from_rest(m, c, k, F, omega, 0.0, r.time)
    z, _ = harmonic_from_rest(m, c, k, F, omega, -math.pi / 2, r.time)
    assert s.max_radial_displacement_rotating_ring == pytest.approx(np.hypot(y, z).max(), rel=1e-10)
    assert s.max_axial_displacement_rotating_ring == pytest.approx(np.abs(x).max(), rel=1e-10)
    assert math.isnan(s.max_axial_displacement_stationary_ring) and math.isnan(s.max_radial_displacement_shaft)
    # steady state: dh = X cos(w t + ...), F_open - W0 = -(k dh + c dh') of amplitude X |k + i c w|
    X = Fx / math.hypot(k - m * omega**2, c * omega)
    fluctuation = X * math.hypot(k, c * omega)
    assert s.opening_force_amplitude == pytest.approx(fluctuation, rel=2e-5)
    assert s.opening_force_amplitude_total >= s.opening_force_amplitude
    assert s.opening_force_mean == pytest.approx(W0, abs=1e-4 * fluctuation)
    peaks = s.opening_force_spectrum
    assert peaks.peak_frequency[0] == pytest.approx(40.0, abs=1e-4)
    assert peaks.peak_amplitude[0] == pytest.approx(fluctuation, rel=1e-4)


def test_result_arrays_table_units_and_plot():
    model = random_model(4, rayleigh=(10.0, 0.0))
    r = simulate(model, [Load("F2", ("y3", "z3"), 191.6, 1)], 100.0, 0.02, 10000.0, film_load=10.0)
    assert r.q.shape == r.force.shape == r.velocity.shape == (201, 11) and r.dof == DOF
    with pytest.raises(ValueError):
        r.q[0, 0] = 1.0
    table = r.to_table()
    assert len(table) == r.time.size and list(table[0]) == ["time", *DOF, "opening_force"]
    np.testing.assert_array_equal([row["y3"] for row in table], r.coordinate("y3"))
    assert r.units["opening_force"] == "N" and r.units["time"] == "s"
    figure = r.plot(["x2", "theta1"])
    assert len(figure.axes) == 3 and figure.axes[1].get_ylabel() == "theta1 [µrad]"
    with pytest.raises(ValueError, match="unknown coordinate 'x9'"):
        r.plot(["x9"])
    with pytest.raises(ValueError, match="transient must leave at least 4 samples"):
        r.summary(transient=0.5)
    with pytest.raises(ValueError, match="transient must be non-negative"):
        r.summary(transient=-1.0)


def test_the_seal_model_under_the_papers_loads():
    # The contract with dynamics.model: its torsion modes (tens of kHz) alias at the default 20 kHz.
    from dynamics.loads import default_loads
    from dynamics.model import build_model
    from dynamics.parameters import paper_parameters
    from dynamics.shaft import paper_shaft, shaft_stiffness

    model = build_model(paper_parameters(damping_ratio=0.02), shaft_stiffness(paper_shaft()),
                        FilmElement("parallel", 6.6e5, 0.0, 0.0))
    speed = speed_rad_s(1200)
    with pytest.warns(UserWarning, match="Nyquist frequency 10000.0 Hz"):
        r = simulate(model, default_loads(), speed, 0.05, 20000.0, film_load=1000.0)
    np.testing.assert_allclose(r.force[:, DOF.index("y2")], 189.3 * np.cos(speed * r.time), atol=1e-11)
    np.testing.assert_allclose(r.force[:, DOF.index("theta2")], 79.57)
    assert np.all(np.isfinite(r.q)) and np.abs(r.q[:, DOF.index("y3")]).max() > 0


def test_the_envelope_brackets_each_revolution():
    # 1-DOF undamped oscillator under a constant load from rest: q = (F/k)(1 - cos wn t), whose
    # extremes over a window are known in closed form; the windows here are whole periods of wn
    mass, stiffness, force = 2.0, 800.0, 3.0
    omega_n = math.sqrt(stiffness / mass)
    model = LinearModel(dof=("x2",), M=np.array([[mass]]), C=np.zeros((1, 1)),
                        K=np.array([[stiffness]]))
    period = 2 * math.pi / omega_n
    response = simulate(model, [Load("F", ("x2",), force, 0)], speed=omega_n,
                        duration=10.5 * period, sample_rate=400 / period)
    envelope = response.envelope()
    assert envelope.period == pytest.approx(period, rel=1e-12)
    assert envelope.time.size == 11 and envelope.time[1] == pytest.approx(period, rel=1e-6)
    np.testing.assert_allclose(envelope.lower[:, 0], 0.0, atol=1e-12 * force / stiffness)
    np.testing.assert_allclose(envelope.upper[:, 0], 2 * force / stiffness, rtol=1e-9)
    with pytest.raises(ValueError, match="period"):
        response.envelope(period=-1.0)
