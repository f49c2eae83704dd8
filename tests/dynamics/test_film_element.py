"""The film element: a mass on a Zener element against its closed forms, the 11-DOF time response
against an independent integration with the internal coordinate, the parallel and the series
spring as limits, the model rebuilt from the data a file holds, zero and negative film
stiffness."""

import dataclasses
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import linear_sum_assignment

from samples import load_history

from dynamics import (DOF, FilmElement, LinearModel, Load, ParameterError, UnstableModelError,
                      build_model, film_element, harmonic_response,
                      natural_modes, paper_parameters, paper_shaft, shaft_stiffness, simulate)
from sealio.speeds import speed_rad_s

K_C, K_E, C_E, W0 = 4.32e8, 3.7e8, 1.4e7, 2100.0   # the default study at 800 r/min
SHAFT_K = shaft_stiffness(paper_shaft())


def assert_same_roots(found, expected, rel):
    """Equal as multisets: pair them up by an optimal assignment, then compare."""
    found, expected = np.ravel(found), np.ravel(expected)
    assert len(found) == len(expected)
    rows, columns = linear_sum_assignment(np.abs(found[:, None] - expected[None, :]))
    assert np.all(np.abs(found[rows] - expected[columns]) <= rel * np.abs(expected[columns]))


def zener_mass(mass=2.4, k_c=K_C, k_e=K_E, c_e=C_E, film_load=0.0):
    """The rotating ring x2 on the film element against a fixed stationary ring."""
    return LinearModel(("x2",), np.array([[mass]]), np.zeros((1, 1)), np.zeros((1, 1)),
                       film=FilmElement("series", k_e, c_e, k_c, film_load=film_load))


def seal(film, damping_ratio=0.0, preset="paper"):
    return build_model(paper_parameters(preset, damping_ratio), SHAFT_K, film)


# --- a mass on a Zener element ------------------------------------------------------------------


def test_zener_mass_roots_are_those_of_its_characteristic_cubic():
    # m s^2 + k_c (k_e + s c_e)/(k_c + k_e + s c_e) = 0, i.e.
    # m c_e s^3 + m (k_c + k_e) s^2 + k_c c_e s + k_c k_e = 0
    m = 2.4
    modes = natural_modes(zener_mass(m))
    cubic = np.roots([m * C_E, m * (K_C + K_E), K_C * C_E, K_C * K_E])
    assert_same_roots(modes.roots, cubic, rel=1e-11)
    assert modes.kind == ("oscillating", "creep")
    assert modes.internal_pole.tolist() == [False, True] and modes.dominant_dof[1] == "xi"
    pair, creep = modes.eigenvalues[0], modes.eigenvalues[1, 0]
    zeta = -pair[0].real / abs(pair[0])
    assert modes.damping_ratio[0] == pytest.approx(zeta, rel=1e-12)
    assert modes.log_decrement[0] == pytest.approx(2 * math.pi * zeta / math.sqrt(1 - zeta**2),
                                                   rel=1e-12)
    assert modes.damped_frequency[0] == pytest.approx(pair[0].imag / (2 * math.pi), rel=1e-12)
    assert creep.imag == 0 and creep.real < 0 and modes.decay_rate[1] == -creep.real
    assert modes.damped_frequency[1] == 0 and modes.log_decrement[1] == math.inf
    assert modes.stable and "stable" in modes.stability_message()


def test_zener_mass_frequency_response_is_the_closed_form_complex_stiffness():
    m, F = 2.4, 189.3
    omega = 2 * math.pi * np.array([0.0, 7.0, 600.0, 2135.0, 2200.0, 9000.0])
    model = zener_mass(m, film_load=W0)
    response = harmonic_response(omega, model, [Load("F", "x2", F, 1, phase=0.3)])
    for s, w in enumerate(omega):
        Z = K_C * (K_E + 1j * w * C_E) / (K_C + K_E + 1j * w * C_E)   # written out
        assert model.film.complex_stiffness(w) == pytest.approx(Z, rel=1e-14)
        X = F * np.exp(0.3j) / (Z - m * w**2)
        assert response.displacement[s, 0, 0] == pytest.approx(X, rel=1e-12)
        # the internal coordinate from its own equation k_c xi = (k_e + i w c_e)(x2 - xi)
        xi = (K_E + 1j * w * C_E) * X / (K_C + K_E + 1j * w * C_E)
        assert response.internal_displacement[s, 0] == pytest.approx(xi, rel=1e-12)
        assert response.opening_force[s, 0] == pytest.approx(-K_C * xi, rel=1e-12)
    assert response.film_load.tolist() == [W0] * omega.size and response.stable.all()


def test_time_response_against_an_independent_integration_with_the_internal_coordinate():
    # 11 coordinates + the film's internal coordinate xi, integrated with xi itself as the
    # state (k_c (xi - x1) = k_e (x2 - xi) + c_e (x2' - xi')), not the model's u = x2 - xi
    film = FilmElement("series", K_E, C_E, K_C, film_load=W0)
    model = seal(film, damping_ratio=0.02)
    speed, duration = 2 * math.pi * 25.0, 0.04
    loads = [Load("F1x", "x2", 189.3, 1), Load("F2", ("y3", "z3"), 191.6, 1),
             Load("S", "x3", 50.0, 0), Load("B", "x1", 20.0, 3, phase=0.4)]
    response = simulate(model, loads, speed, duration, sample_rate=20000.0)
    index = {d: i for i, d in enumerate(DOF)}
    i1, i2 = index["x1"], index["x2"]
    inverse_mass = np.linalg.inv(model.M)

    load = load_history(loads, speed, DOF)

    def rate(t, y):
        q, v, xi = y[:11], y[11:22], y[22]
        element = K_C * (xi - q[i1])                 # force in the element, stretched > 0
        f = load(t) - model.C @ v - model.K @ q
        f[i1] += element
        f[i2] -= element
        xi_rate = v[i2] + (K_E * (q[i2] - xi) - element) / C_E
        return np.concatenate([v, inverse_mass @ f, [xi_rate]])

    def reference(rtol):
        scale = np.concatenate([np.full(11, 1e-6), np.full(11, 1e-3), [1e-6]])
        sol = solve_ivp(rate, (0, duration), np.zeros(23), method="DOP853", t_eval=response.time,
                        rtol=rtol, atol=1e-6 * rtol * scale)
        assert sol.success
        return sol.y.T

    fine, finer = reference(1e-10), reference(3e-11)
    states = np.column_stack([response.q, response.film_internal_displacement])
    size = np.abs(finer[:, list(range(11)) + [22]]).max(axis=0)
    moving = size > 0                                 # torsion is not loaded: it stays at 0
    reference_error = np.abs(fine - finer)[:, list(range(11)) + [22]].max(axis=0)
    assert (reference_error[moving] / size[moving]).max() < 1e-8   # the reference has converged
    error = np.abs(states - finer[:, list(range(11)) + [22]]).max(axis=0)
    # 1e-8 of each coordinate's range: the reference's own error (1.5e-10 measured) with a margin
    np.testing.assert_array_less(error[moving], 1e-8 * size[moving])
    assert np.all(error[~moving] == 0)
    opening = W0 - K_C * (finer[:, 22] - finer[:, i1])
    np.testing.assert_allclose(response.opening_force, opening, rtol=0,
                               atol=1e-8 * np.ptp(opening))


def test_the_opening_force_falls_as_the_gap_opens():
    # a constant force pushing the rotating ring away (+x) opens the gap: the element is
    # stretched and, once settled, carries the force, so F_open = W0 - F
    model = LinearModel(("x2",), np.array([[2.4]]), np.array([[4.0e3]]), np.zeros((1, 1)),
                        film=FilmElement("series", K_E, C_E, K_C, film_load=W0))
    r = simulate(model, [Load("F", "x2", 100.0, 0)], 0.0, 1.0, 5000.0)
    k_nx3 = K_E * K_C / (K_E + K_C)
    assert r.q[-1, 0] == pytest.approx(100.0 / k_nx3, rel=1e-9)
    assert r.opening_force[-1] == pytest.approx(W0 - 100.0, rel=1e-9)
    assert r.film_internal_displacement[-1] == pytest.approx(100.0 / K_C, rel=1e-9)


# --- limits -------------------------------------------------------------------------------------


def test_parallel_element_is_the_limit_of_a_stiff_contact():
    parallel = natural_modes(seal(FilmElement("parallel", K_E, 1.0e5, 0.0)))
    errors = []
    for k_c in (1e11, 1e12, 1e13):
        series = FilmElement("series", K_E, 1.0e5, k_c)
        # the element itself: Z = k_p - k_p^2 / (k_c + k_p), k_p = k_e + i w c_e
        w = 2 * math.pi * 500.0
        k_p = K_E + 1j * w * 1.0e5
        assert abs(series.complex_stiffness(w) - k_p) == pytest.approx(abs(k_p**2 / (k_c + k_p)),
                                                                        rel=1e-6)
        modes = natural_modes(seal(series))
        structural = modes.roots[np.abs(modes.roots) < 1e6]   # the creep pole ~ -k_c/c_e goes away
        assert modes.roots.size == parallel.roots.size + 1
        rows, columns = linear_sum_assignment(np.abs(structural[:, None] - parallel.roots[None, :]))
        errors.append(np.max(np.abs(structural[rows] - parallel.roots[columns])
                             / np.abs(parallel.roots[columns])))
    # first order in 1/k_c
    assert errors[0] / errors[1] == pytest.approx(10, rel=0.2)
    assert errors[1] / errors[2] == pytest.approx(10, rel=0.2)
    assert errors[-1] < 1e-3   # 5e-4 measured at k_c = 1e13 N/m


def test_zero_film_damping_is_the_series_spring_exactly():
    series = FilmElement("series", K_E, 0.0, K_C)
    k_nx3 = K_E * K_C / (K_E + K_C)
    assert not series.has_internal_state and series.combined_stiffness == k_nx3
    assert series.complex_stiffness(np.array([0.0, 1e3, 1e6])).tolist() == [k_nx3] * 3
    model = seal(series, damping_ratio=0.02)
    spring = seal(FilmElement("parallel", k_nx3, 0.0, 0.0), damping_ratio=0.02)
    assert model.state_matrices()[0].shape == (22, 22) and model.internal_states == 0
    for a, b in zip(model.second_order(), spring.second_order()):
        assert np.array_equal(a, b)
    assert np.array_equal(natural_modes(model).eigenvalues, natural_modes(spring).eigenvalues)
    r = simulate(model, [Load("F1x", "x2", 189.3, 1)], 125.0, 0.01, 20000.0)
    assert np.all(np.isfinite(r.film_internal_displacement))   # xi = (k_c x1 + k_e x2)/(k_c + k_e)
    x1, x2 = r.coordinate("x1"), r.coordinate("x2")
    np.testing.assert_allclose(r.film_internal_displacement, (K_C * x1 + K_E * x2) / (K_C + K_E),
                               rtol=1e-12, atol=0)


def test_vanishing_film_damping_approaches_the_series_spring():
    reference = natural_modes(seal(FilmElement("series", K_E, 0.0, K_C)))
    errors = []
    for c_e in (1e1, 1e0, 1e-1):
        modes = natural_modes(seal(FilmElement("series", K_E, c_e, K_C)))
        assert modes.stable and modes.internal_pole.sum() == 1
        assert modes.decay_rate[-1] == pytest.approx((K_C + K_E) / c_e, rel=1e-3)  # fast creep
        structural = modes.eigenvalues[:-1]
        errors.append(np.max(np.abs(structural - reference.eigenvalues) / np.abs(reference.eigenvalues)))
    assert errors[0] / errors[1] == pytest.approx(10, rel=0.2)
    assert errors[-1] < 1e-6   # 6.6e-7 measured at c_e = 0.1 N s/m
    # the time response too, down to a film damping whose creep rate (k_c + k_e)/c_e = 8e17 1/s
    # would cost plain scaling and squaring 2^44 eps (the fast state is split off first)
    loads = [Load("F1x", "x2", 189.3, 1)]
    spring = simulate(seal(FilmElement("series", K_E, 0.0, K_C), 0.02), loads, 125.0, 0.05, 20000.0)
    misfit = []
    for c_e in (1e-3, 1e-6, 1e-9):
        r = simulate(seal(FilmElement("series", K_E, c_e, K_C), 0.02), loads, 125.0, 0.05, 20000.0)
        misfit.append(np.abs(r.opening_force - spring.opening_force).max()
                      / np.ptp(spring.opening_force))
    assert misfit[0] / misfit[1] == pytest.approx(1e3, rel=0.05)   # first order in c_e
    assert misfit[2] < 1e-12


# --- the model from the data a file holds ---------------------------------------------------------


def test_a_model_rebuilt_from_its_matrices_and_element_is_the_same_model():
    film = FilmElement("series", K_E, C_E, K_C, film_load=W0)
    model = seal(film, damping_ratio=0.02)
    # what the dynamics file holds: M, C, K (without the film) and the group film_element,
    # as plain arrays and lists (a file gives back a list of names and numpy scalars)
    stored = {"dof": list(model.dof), "M": model.M.copy(), "C": model.C.copy(), "K": model.K.copy(),
              "film_element": {key: (list(value) if isinstance(value, tuple) else np.float64(value)
                                     if not isinstance(value, str) else value)
                               for key, value in film.to_dict().items()}}
    assert set(stored["film_element"]) == {"arrangement", "film_stiffness", "film_damping",
                                           "contact_stiffness", "coordinates", "film_load"}
    rebuilt = LinearModel(stored["dof"], stored["M"], stored["C"], stored["K"],
                          film=FilmElement(**stored["film_element"]))
    assert rebuilt.film == film
    a, b = natural_modes(model), natural_modes(rebuilt)
    assert np.array_equal(a.eigenvalues, b.eigenvalues, equal_nan=True)
    assert a.kind == b.kind and np.array_equal(a.damped_frequency, b.damped_frequency)
    loads = [Load("F1x", "x2", 189.3, 1)]
    np.testing.assert_array_equal(simulate(model, loads, 125.0, 0.01, 20000.0).opening_force,
                                  simulate(rebuilt, loads, 125.0, 0.01, 20000.0).opening_force)


def test_elements_of_the_contact_models():
    element = film_element("hertz_series", K_E, C_E, K_C, W0)
    assert element == FilmElement("series", K_E, C_E, K_C, ("x1", "x2"), W0)
    asperity = film_element("asperity", K_E, C_E, 2.0e7, W0)
    assert asperity.arrangement == "parallel" and asperity.combined_stiffness == K_E + 2.0e7
    assert element.units["film_stiffness"] == "N/m" and element.units["film_damping"] == "N s/m"


@pytest.mark.parametrize("arguments, parameter", [
    (dict(arrangement="glued"), "arrangement"),
    (dict(film_stiffness=math.nan), "film_stiffness"),
    (dict(film_damping=-1.0), "film_damping"),
    (dict(contact_stiffness=0.0), "contact_stiffness"),        # series needs k_c > 0
    (dict(film_stiffness=-K_C), "film_stiffness"),              # infinitely stiff statically
    (dict(coordinates=("x1", "x1")), "coordinates"),
    (dict(film_load="2 kN"), "film_load"),
])
def test_bad_film_elements_are_refused_naming_the_field(arguments, parameter):
    values = dict(arrangement="series", film_stiffness=K_E, film_damping=C_E, contact_stiffness=K_C)
    values.update(arguments)
    with pytest.raises(ParameterError) as error:
        FilmElement(**values)
    assert error.value.parameter == parameter and parameter in str(error.value)
    with pytest.raises(ParameterError, match="contact_model"):
        film_element("glue", K_E, C_E, K_C)
    with pytest.raises(ParameterError, match="not in the model's dof"):
        LinearModel(("y2",), np.eye(1), np.zeros((1, 1)), np.ones((1, 1)),
                    film=FilmElement("series", K_E, C_E, K_C))


# --- zero and negative film stiffness -------------------------------------------------------------


@pytest.mark.parametrize("round_off", [-1e-7, 1e-7, -0.01, 0.01])
def test_a_flat_face_round_off_film_stiffness_is_zero(round_off):
    # |k_e| <= 1e-9 x c_e x 1 rad/s = 0.014 N/m is the film's round-off (its own scale)
    film = FilmElement("series", round_off, C_E, K_C, film_load=W0)
    assert film.film_stiffness == 0.0
    model = seal(film, damping_ratio=0.02)
    modes = natural_modes(model)
    assert modes.stable
    r = simulate(model, [Load("F1x", "x2", 189.3, 1)], 125.0, 0.02, 20000.0)
    assert np.all(np.isfinite(r.opening_force))
    assert FilmElement("series", -0.02, C_E, K_C).film_stiffness == -0.02  # above it: kept
    assert FilmElement("parallel", 1e-3, C_E, 0.0).film_stiffness == 0.0  # scale c_e x 1 rad/s


def test_a_negative_film_stiffness_is_a_reported_static_instability():
    speed = speed_rad_s(1200)
    # divergent faces, k_e < -k_c: the element's static stiffness k_e k_c/(k_e + k_c) > 0 but
    # its internal state diverges on its own (c_e u' = -(k_c + k_e) u + ...)
    model = seal(FilmElement("series", -5.0e8, C_E, K_C, film_load=W0), damping_ratio=0.02)
    modes = natural_modes(model)
    positive = np.linalg.eigvals(model.state_matrices()[0]).real.max()
    assert positive > 0
    assert not modes.stable and modes.statically_unstable and not modes.dynamically_unstable
    k = int(np.flatnonzero(modes.unstable)[0])
    assert modes.kind[k] == "statically unstable" and modes.eigenvalues[k, 0].imag == 0
    assert modes.eigenvalues[k, 0].real == pytest.approx(positive, rel=1e-9)
    assert modes.log_decrement[k] == -math.inf and modes.decay_rate[k] < 0
    assert modes.stability_message(speed).startswith("statically unstable at 1200 r/min")
    with pytest.raises(UnstableModelError, match="statically unstable at 1200 r/min") as error:
        simulate(model, [Load("F1x", "x2", 189.3, 1)], speed, 1.0, 20000.0)
    assert isinstance(error.value, RuntimeError) and error.value.modes.statically_unstable
    # asked for, a short run shows the growth instead
    r = simulate(model, [Load("F1x", "x2", 189.3, 1)], speed, 0.2, 6000.0, allow_unstable=True)
    assert np.all(np.isfinite(r.q)) and np.abs(r.film_internal_displacement[-1]) > 0
    # a negative film stiffness stronger than the structure holding the gap (k_nx4 / 2 here)
    # in parallel: the ring-to-ring mode itself diverges
    parallel = natural_modes(seal(FilmElement("parallel", -5.0e7, C_E, 0.0)))
    assert parallel.statically_unstable
    assert parallel.dominant_dof[int(np.flatnonzero(parallel.unstable)[0])] in ("x1", "x2")
    # and a small negative one is held by the structure: stable
    assert natural_modes(seal(FilmElement("series", -1.0e5, C_E, K_C))).stable


# --- the film's memory: its impedance as internal states ------------------------------------

#: A memory of one real and one complex pair of poles (1/s), its inputs and outputs over
#: (z, gamma_y, gamma_z): a stand-in for a reduced film impedance with the same structure.
MEMORY_POLES = np.array([[-300.0, 0.0, 0.0], [0.0, -80.0, 150.0], [0.0, -150.0, -80.0]])
MEMORY_INPUT = np.array([[1.0, 0.2, 0.0], [0.0, 1.0, 0.3], [0.5, 0.0, 1.0]])
MEMORY_OUTPUT = np.array([[-2.0e12, 0.0, 1.0e10], [0.0, -3.0e7, 1.0e7], [1.0e8, -1.0e7, -2.0e7]])
K_INF = np.array([[7.9e9, 0.0, 0.0], [0.0, 5.0e6, 2.0e6], [0.0, -2.0e6, 5.0e6]])
K_TILT = np.array([[5.3e8, 0.0, 0.0], [0.0, 4.0e5, 1.5e6], [0.0, -1.5e6, 4.0e5]])
C_TILT = np.diag([2.2e7, 1.1e3, 1.1e3])


def with_memory(arrangement="parallel", A=MEMORY_POLES, B=MEMORY_INPUT, E=MEMORY_OUTPUT):
    return FilmElement(arrangement, K_TILT[0, 0], C_TILT[0, 0], K_C, film_load=W0,
                       film_stiffness_matrix=K_TILT, film_damping_matrix=C_TILT,
                       angular_contact_stiffness=1.2e6, film_stiffness_high_frequency=K_INF,
                       memory_internal=A, memory_input=B, memory_output=E)


def film_impedance(omega, rows):
    """Z_f(iω) = K_inf + iωC + E (iωI − A)⁻¹ B over `rows`, from the arrays themselves."""
    Z = (K_INF + 1j * omega * C_TILT
         + MEMORY_OUTPUT @ np.linalg.solve(1j * omega * np.eye(3) - MEMORY_POLES, MEMORY_INPUT))
    return Z[np.ix_(rows, rows)]


@pytest.mark.parametrize("dof, rows", [(("x1", "x2", "ay1", "az1", "ay2", "az2"), [0, 1, 2]),
                                       (("x1", "x2"), [0])])
def test_a_film_with_memory_is_its_impedance_beside_or_behind_the_contact(dof, rows):
    contact = np.diag([K_C, 1.2e6, 1.2e6])[np.ix_(rows, rows)]
    for omega in (0.0, 37.0, 2.0e3):
        Z_f = film_impedance(omega, rows)
        beside = with_memory().realization(dof).dynamic(omega)
        np.testing.assert_allclose(beside, Z_f + contact, rtol=1e-12, atol=0)
        behind = with_memory("series").realization(dof).dynamic(omega)
        np.testing.assert_allclose(behind, contact @ np.linalg.solve(contact + Z_f, Z_f),
                                   rtol=1e-9, atol=1e-9 * np.abs(behind).max())
    assert np.allclose(with_memory().realization(dof).static, film_impedance(0.0, rows).real
                       + contact, rtol=1e-12)


def test_a_mass_on_a_memory_has_the_roots_of_its_characteristic_polynomial():
    # one state: Z(s) = k + c s + e b / (s − a); m s² + Z(s) = 0 is the cubic
    # (m s² + c s + k)(s − a) + e b = 0
    m, a, b, e = 2.4, -400.0, 1.0, -3.0e11
    element = FilmElement("parallel", K_E, C_E, K_C, film_stiffness_high_frequency=np.diag(
        [K_E, 0.0, 0.0]), memory_internal=[[a]], memory_input=[[b, 0.0, 0.0]],
        memory_output=[[e], [0.0], [0.0]])
    model = LinearModel(("x2",), np.array([[m]]), np.zeros((1, 1)), np.zeros((1, 1)),
                        film=element)
    k = K_E + K_C
    expected = np.roots(np.polymul([m, C_E, k], [1.0, -a]) + np.array([0, 0, 0, e * b]))
    roots = np.ravel(natural_modes(model).eigenvalues)
    assert_same_roots(roots[np.isfinite(roots)], expected, rel=1e-9)


def test_elements_with_memory_interpolate_as_impedances():
    from dynamics.film import interpolate

    slower = with_memory(B=0.5 * MEMORY_INPUT)
    mixed = interpolate(slower, with_memory(), 0.25)
    dof = ("x1", "x2", "ay1", "az1", "ay2", "az2")
    for omega in (0.0, 120.0):
        expected = (0.75 * slower.realization(dof).dynamic(omega)
                    + 0.25 * with_memory().realization(dof).dynamic(omega))
        np.testing.assert_allclose(mixed.realization(dof).dynamic(omega), expected, rtol=1e-12)


@pytest.mark.parametrize("change, field", [
    ({"A": np.diag([-1.0, 2.0, -3.0])}, "memory_internal"),
    ({"B": np.ones((2, 3))}, "memory_internal"),
    ({"E": np.full((3, 3), np.nan)}, "memory_internal"),
])
def test_a_bad_memory_is_refused_naming_the_field(change, field):
    with pytest.raises(ParameterError) as error:
        with_memory(**change)
    assert error.value.parameter == field


def test_a_memory_needs_all_its_parts():
    with pytest.raises(ParameterError) as error:
        FilmElement("parallel", K_E, C_E, K_C, memory_internal=MEMORY_POLES)
    assert error.value.parameter == "film_stiffness_high_frequency"


def test_a_rigid_contact_leaves_the_film_its_own_stiffness():
    # contact.stiffness 1e20 to look at the film alone: the film's k_e and K_yz are no round-off
    K = np.array([[5.2e8, 0.0, 0.0], [0.0, 3.0e5, 8.9e6], [0.0, -8.9e6, 3.0e5]])
    C = np.diag([1.4e7, 9.0e2, 9.0e2])
    for arrangement in ("series", "parallel"):
        element = FilmElement(arrangement, 5.2e8, 1.4e7, 1e20, film_stiffness_matrix=K,
                              film_damping_matrix=C, angular_contact_stiffness=1e20)
        assert element.film_stiffness == 5.2e8
        np.testing.assert_array_equal(np.array(element.film_stiffness_matrix), K)
    # a round-off k_e on the film's own scale (c_e x 1 rad/s) is still zero
    assert FilmElement("parallel", 1e-7, 1.4e7, 1e20).film_stiffness == 0.0


def test_a_film_with_memory_interpolates_with_one_without():
    # a map whose films turn full between two speeds: the memoryless one is K + sC, no state
    from dynamics.film import interpolate

    plain = FilmElement("parallel", K_TILT[0, 0], C_TILT[0, 0], K_C, film_load=W0,
                        film_stiffness_matrix=K_TILT, film_damping_matrix=C_TILT,
                        angular_contact_stiffness=1.2e6)
    mixed = interpolate(with_memory(), plain, 0.5)
    dof = ("x1", "x2", "ay1", "az1", "ay2", "az2")
    for omega in (0.0, 120.0):
        expected = 0.5 * (with_memory().realization(dof).dynamic(omega)
                          + plain.realization(dof).dynamic(omega))
        np.testing.assert_allclose(mixed.realization(dof).dynamic(omega), expected, rtol=1e-12)


# --- the film's exact impedance at the harmonic frequencies -----------------------------------

#: 1x and 2x of 125 rad/s, and a film's exact impedance there: the reduced element's, off by a
#: few per cent (what a fit within its tolerance leaves), so that the two can be told apart
HARMONIC = np.array([125.0, 250.0])
EXACT = np.array([film_impedance(w, [0, 1, 2]) * (1.03 + 0.02j) for w in HARMONIC])


def with_exact(arrangement="parallel"):
    return dataclasses.replace(with_memory(arrangement), harmonic_frequency=HARMONIC,
                               harmonic_impedance_real=EXACT.real,
                               harmonic_impedance_imag=EXACT.imag)


@pytest.mark.parametrize("arrangement", ["parallel", "series"])
@pytest.mark.parametrize("dof, rows", [(("x1", "x2", "ay1", "az1", "ay2", "az2"), [0, 1, 2]),
                                       (("x1", "x2"), [0])])
def test_the_harmonic_response_takes_the_films_exact_impedance_where_it_has_one(
        arrangement, dof, rows):
    contact = np.diag([K_C, 1.2e6, 1.2e6])[np.ix_(rows, rows)]
    realization = with_exact(arrangement).realization(dof)
    reduced = with_memory(arrangement).realization(dof)
    for omega, Z_f in zip((125.0, -250.0), (EXACT[0], np.conj(EXACT[1]))):
        Z_f = Z_f[np.ix_(rows, rows)]
        expected = (Z_f + contact if arrangement == "parallel"
                    else contact @ np.linalg.solve(contact + Z_f, Z_f))
        np.testing.assert_allclose(realization.harmonic(omega), expected, rtol=1e-12,
                                   atol=1e-12 * np.abs(expected).max())
        # the modes and the time response keep the reduced element
        np.testing.assert_array_equal(realization.dynamic(omega), reduced.dynamic(omega))
    # elsewhere the exact element is the reduced one
    np.testing.assert_allclose(realization.harmonic(80.0), reduced.dynamic(80.0), rtol=1e-10,
                               atol=1e-10 * np.abs(reduced.dynamic(80.0)).max())


def test_the_harmonic_response_at_1x_is_the_direct_solve_with_the_exact_impedance():
    from dynamics import Load, harmonic_response

    dof = ("x1", "x2", "ay1", "az1", "ay2", "az2")
    M = np.diag([7.92, 2.4, 3e-5, 3e-5, 1e-4, 1e-4])
    K = np.diag([6.6e7, 6.6e7, 2e3, 2e3, 5e4, 5e4])
    C = np.diag([0.0, 0.0, 2.0, 2.0, 5.0, 5.0])
    model = LinearModel(dof, M, C, K, film=with_exact())
    load = [Load("shake", ("x2",), 100.0, 1)]
    response = harmonic_response([125.0], model, load)
    G = model.element_coupling
    Z = EXACT[0] + np.diag([K_C, 1.2e6, 1.2e6])
    D = K - 125.0**2 * M + 125.0j * C + G.T @ Z @ G
    F = np.zeros(len(dof), dtype=complex)
    F[1] = 100.0
    order = list(response.order).index(1)
    np.testing.assert_allclose(response.displacement[0, order], np.linalg.solve(D, F),
                               rtol=1e-10)


def test_exact_impedance_samples_come_together_and_survive_the_file_fields():
    with pytest.raises(ParameterError) as error:
        dataclasses.replace(with_memory(), harmonic_frequency=HARMONIC)
    assert error.value.parameter == "harmonic_frequency"
    element = with_exact()
    assert FilmElement(**element.to_dict()) == element
    # an element interpolated between two speeds has no exact samples at its own speed
    from dynamics.film import interpolate
    assert interpolate(element, element, 0.5).harmonic_frequency is None
