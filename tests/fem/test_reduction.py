"""Vector fitting of a sampled transfer matrix and its real state-space realisation: known rational
functions recovered at their true order (poles, values between the samples), a non-rational one
fitted to a tolerance on held-out frequencies, realness, stability, ω = 0, the weights, the
constant term, the reported error against an independent recomputation and the input errors.

The reference values come from the closed forms here. Where an error is recomputed, the
realisation is evaluated independently as C (iωI − A)^-1 B + D by explicit inverses, not by
``StateSpace.__call__`` (which is checked against the closed forms).
"""

import numpy as np
import pytest

from fem.film.reduction import StateSpace, fit_to_tolerance, vector_fit

# 1 × 1: two lightly damped pairs and a real pole (1/s), residues (1/s: H dimensionless)
SCALAR_POLES = np.array([-80.0, -20.0 - 300.0j, -20.0 + 300.0j, -5.0 - 50.0j, -5.0 + 50.0j])
SCALAR_RESIDUES = {-80.0: 40.0, -20.0 + 300.0j: -3.0 + 1.0j, -5.0 + 50.0j: 1.0 + 2.0j}


def rational(omega, poles, residues, constant=0.0):
    """Σ R/(iω − p) (+ the conjugate term of a pair) + D at iω: (m, r, r)."""
    s = 1j * np.asarray(omega, dtype=float)[:, None, None]
    total = constant + 0 * s
    for pole, residue in zip(poles, residues, strict=True):
        total = total + residue / (s - pole)
        if pole.imag != 0:
            total = total + np.conj(residue) / (s - np.conj(pole))
    return total


def scalar(omega):
    return rational(omega, list(SCALAR_RESIDUES), list(SCALAR_RESIDUES.values()))


# 3 × 3 with common poles, real residue for the real pole, complex ones for the pairs
RNG = np.random.default_rng(7)
MATRIX_POLES = [-10.0, -3.0 + 40.0j, -30.0 + 200.0j]
MATRIX_RESIDUES = [RNG.standard_normal((3, 3))] + [
    RNG.standard_normal((3, 3)) + 1j * RNG.standard_normal((3, 3)) for _ in range(2)]


def matrix(omega):
    return rational(omega, MATRIX_POLES, MATRIX_RESIDUES)


# a smooth non-rational memory term: a branch point at s = −a and a delay-like averaging over
# τ, with entries of different magnitudes
A_BRANCH, TAU = 30.0, 0.01
M_BRANCH = 1e6 * np.array([[2.0, 0.3, 0.1], [0.3, 0.5, 0.0], [0.2, 0.1, 1.0]])
M_DELAY = 3e5 * np.array([[1.0, -0.2, 0.0], [0.4, 0.1, 0.3], [0.0, 0.2, -0.5]])


def non_rational(omega):
    s = 1j * np.asarray(omega, dtype=float)[:, None, None]
    delay = np.ones_like(s)
    moving = s != 0
    delay[moving] = (1 - np.exp(-s[moving] * TAU)) / (s[moving] * TAU)
    return M_BRANCH / np.sqrt(1 + s / A_BRANCH) + M_DELAY * delay


OMEGA = np.linspace(0.0, 3000.0, 100)
BETWEEN = 0.5 * (OMEGA[1:] + OMEGA[:-1])


def independent(realization: StateSpace, omega):
    """C (iωI − A)^-1 B + D by explicit inverses, one frequency at a time."""
    a, b, c, d = (realization.internal, realization.inputs, realization.output,
                  realization.feedthrough)
    eye = np.eye(a.shape[0])
    return np.array([c @ np.linalg.inv(1j * w * eye - a) @ b + d for w in omega])


def largest_error(values, samples, scale):
    return max(np.linalg.norm(v - h, 2) / k
               for v, h, k in zip(values, samples, scale, strict=True))


def distinct_poles(realization, copies):
    """Every pole once: a fit's realisation holds each pole once per input."""
    return np.sort_complex(realization.poles)[::copies]


def relative_pole_error(found, expected):
    return np.max(np.abs(found - np.sort_complex(expected)) / np.abs(np.sort_complex(expected)))


@pytest.fixture(scope="module")
def film_fit():
    return fit_to_tolerance(OMEGA, non_rational(OMEGA), 1e-2,
                            check=(BETWEEN, non_rational(BETWEEN)))


def test_a_rational_scalar_is_recovered_at_its_order():
    omega = np.geomspace(1.0, 3000.0, 100)
    fit = vector_fit(omega, scalar(omega), 5)
    assert fit.order == 5 and fit.realization.order == 5
    assert relative_pole_error(fit.realization.poles, SCALAR_POLES) < 1e-6
    assert fit.error < 1e-10


def test_a_rational_matrix_with_common_poles_is_recovered_between_the_samples():
    omega = np.geomspace(0.5, 2000.0, 90)
    fit = vector_fit(omega, matrix(omega), 5)
    expected = [p for pole in MATRIX_POLES for p in ([pole] if pole.imag == 0
                                                     else [pole, np.conj(pole)])]
    assert fit.realization.order == 15  # 5 poles × 3 inputs
    assert relative_pole_error(distinct_poles(fit.realization, 3), expected) < 1e-6
    between = np.sqrt(omega[1:] * omega[:-1])
    reference = matrix(between)
    largest = np.max(np.linalg.norm(matrix(omega), 2, axis=(1, 2)))
    assert largest_error(independent(fit.realization, between), reference,
                         np.full(between.size, largest)) < 1e-8
    assert np.allclose(fit.realization(1j * between), reference, rtol=0, atol=1e-8 * largest)


def test_a_non_rational_film_term_meets_the_tolerance_on_held_out_frequencies(film_fit):
    largest = np.max(np.linalg.norm(non_rational(OMEGA), 2, axis=(1, 2)))
    scale = np.full(BETWEEN.size, largest)
    held_out = largest_error(independent(film_fit.realization, BETWEEN), non_rational(BETWEEN),
                             scale)
    assert film_fit.error <= 1e-2 and held_out <= 1e-2
    assert np.all(np.linalg.eigvals(film_fit.realization.internal).real < 0)
    # the first order that meets it: two poles fewer do not, on the samples or between them
    fewer = vector_fit(OMEGA, non_rational(OMEGA), film_fit.order - 2)
    assert max(fewer.error, largest_error(fewer.realization(1j * BETWEEN), non_rational(BETWEEN),
                                          scale)) > 1e-2


def test_the_realisation_is_real_and_conjugate_symmetric(film_fit):
    realization = film_fit.realization
    for array in (realization.internal, realization.inputs, realization.output,
                  realization.feedthrough):
        assert np.isrealobj(array)
    # A is block diagonal with 1 × 1 blocks and 2 × 2 blocks [[a, b], [−b, a]]
    internal = realization.internal
    assert np.all(np.triu(internal, 2) == 0) and np.all(np.tril(internal, -2) == 0)
    assert np.array_equal(np.diag(internal, 1), -np.diag(internal, -1))
    omega = np.geomspace(0.1, 1e4, 30)
    upper = realization(1j * omega)
    assert np.allclose(realization(-1j * omega), np.conj(upper), rtol=0,
                       atol=1e-12 * np.abs(upper).max())
    assert realization(1j * 100.0).shape == (3, 3) and upper.shape == (30, 3, 3)


def test_samples_from_omega_zero_give_a_real_static_value():
    omega = np.linspace(0.0, 1000.0, 60)
    fit = vector_fit(omega, matrix(omega), 5)
    assert fit.error < 1e-10
    static = fit.realization(0.0)
    assert np.allclose(static.imag, 0, atol=1e-12) and np.allclose(static, matrix([0.0])[0])


def test_the_reported_error_is_recomputed_from_the_realisation():
    samples = non_rational(OMEGA)
    scale = np.linalg.norm(samples, 2, axis=(1, 2))  # relative error at every frequency
    fit = vector_fit(OMEGA, samples, 6, scale=scale)
    assert fit.error == pytest.approx(
        largest_error(independent(fit.realization, OMEGA), samples, scale), rel=1e-9)
    # with held-out samples the error is the larger of the two sets'; a tolerance out of reach
    # gives the best of the orders tried, no exception, its error above the tolerance
    held = non_rational(BETWEEN)
    held_scale = np.linalg.norm(held, 2, axis=(1, 2))
    checked = fit_to_tolerance(OMEGA, samples, 1e-12, scale=scale, max_order=4,
                               check=(BETWEEN, held, held_scale))

    def both(realization):
        return max(largest_error(independent(realization, OMEGA), samples, scale),
                   largest_error(independent(realization, BETWEEN), held, held_scale))

    assert checked.error == pytest.approx(both(checked.realization), rel=1e-9)
    tried = [both(vector_fit(OMEGA, samples, order, scale=scale).realization) for order in (2, 4)]
    assert checked.error == pytest.approx(min(tried), rel=1e-9) and checked.error > 1e-12


def test_the_weights_are_what_the_fit_minimises():
    # the branch term alone over four decades: its magnitude falls thirty-fold
    omega = np.geomspace(1.0, 3e4, 80)
    samples = M_BRANCH / np.sqrt(1 + 1j * omega[:, None, None] / A_BRANCH)
    relative = np.linalg.norm(samples, 2, axis=(1, 2))
    absolute = np.full(omega.size, relative.max())
    weighted = vector_fit(omega, samples, 6, scale=relative)
    plain = vector_fit(omega, samples, 6)
    # each fit is the better one in its own measure
    assert weighted.error < 0.5 * largest_error(plain.realization(1j * omega), samples, relative)
    assert plain.error < 0.5 * largest_error(weighted.realization(1j * omega), samples, absolute)
    # with the starting poles kept, the residues alone: weighted least squares is optimal in the
    # weighted sum of squares
    def weighted_squares(fit):
        return np.sum(np.abs(fit.realization(1j * omega) - samples) ** 2
                      / relative[:, None, None] ** 2)

    assert weighted_squares(vector_fit(omega, samples, 6, scale=relative, iterations=0)) \
        < 0.5 * weighted_squares(vector_fit(omega, samples, 6, iterations=0))


def test_data_of_an_unstable_system_give_a_stable_fit():
    omega = np.geomspace(1.0, 1000.0, 50)
    samples = rational(omega, [5.0, -2.0 + 60.0j], [3.0, 1.0 - 1.0j])
    fit = vector_fit(omega, samples, 3)
    assert np.all(fit.realization.poles.real < 0)
    # the reflected pole leaves a phase error; the error says so
    assert fit.error > 1e-3


def test_a_constant_term_is_fitted_when_asked():
    omega = np.geomspace(1.0, 3000.0, 80)
    feedthrough = np.array([[2.0, -1.0, 0.5], [0.0, 1.5, 0.3], [0.2, 0.1, -0.7]])
    samples = rational(omega, MATRIX_POLES, MATRIX_RESIDUES, feedthrough)
    fit = vector_fit(omega, samples, 5, constant=True)
    assert fit.error < 1e-10
    assert np.allclose(fit.realization.feedthrough, feedthrough, atol=1e-8)
    assert np.all(vector_fit(omega, matrix(omega), 5).realization.feedthrough == 0)


GOOD = dict(omega=OMEGA[:10], samples=matrix(OMEGA[:10]))


@pytest.mark.parametrize("change, message", [
    (dict(omega=OMEGA[:10][::-1]), r"omega must be strictly increasing.*omega\[0\] = 272"),
    (dict(omega=OMEGA[:10] - 50.0), r"omega must be >= 0 rad/s, got omega\[0\] = -50"),
    (dict(samples=matrix(OMEGA[:9])), r"samples must hold one matrix per frequency.*\(9, 3, 3\)"),
    (dict(samples=np.ones((10, 3, 2))), r"samples must have shape \(m, r, r\).*\(10, 3, 2\)"),
    (dict(samples=np.where(np.arange(10)[:, None, None] == 4, np.nan, matrix(OMEGA[:10]))),
     r"samples must be finite, got samples\[\(4, 0, 0\)\] = \(?nan"),
    (dict(order=0), r"order must be an integer >= 1, got order=0"),
    (dict(order=40), r"order=40 is too high for the 10 frequencies in omega"),
    (dict(scale=-np.ones(10)), r"scale must be positive and finite, got scale\[0\] = -1"),
    (dict(scale=np.ones(3)), r"scale must have shape \(10,\).*\(3,\)"),
])
def test_bad_input_names_the_argument_and_the_value(change, message):
    arguments = dict(GOOD, order=2) | change
    with pytest.raises(ValueError, match=message):
        vector_fit(arguments.pop("omega"), arguments.pop("samples"), arguments.pop("order"),
                   **arguments)


@pytest.mark.parametrize("change, message", [
    (dict(tolerance=0.0), r"tolerance must be a positive number, got tolerance=0.0"),
    (dict(tolerance=-1e-3), r"tolerance must be a positive number, got tolerance=-0.001"),
    (dict(check=(OMEGA[:5], matrix(OMEGA[:4]))), r"check\[1\] must hold one matrix per "
                                                 r"frequency of check\[0\]"),
    (dict(check=(-OMEGA[1:5], matrix(OMEGA[:4]))), r"check\[0\] must be >= 0 rad/s"),
])
def test_bad_input_to_the_tolerance_fit_names_the_argument(change, message):
    arguments = dict(GOOD, tolerance=1e-2) | change
    with pytest.raises(ValueError, match=message):
        fit_to_tolerance(arguments.pop("omega"), arguments.pop("samples"),
                         arguments.pop("tolerance"), **arguments)
