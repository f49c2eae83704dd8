"""The film's dynamic impedance Z(s) (fem.film.impedance, physics.md section 7): its limits
against the coefficients the solver reports, the half-frequency identity with its convergence
on the grid, a time integration of the linearised film, and the reduced element.

The wavy face of the default study at 1600 r/min (a cavitated film, two thirds of the face), on
coarse polar grids; the time integration is built here from the film's own operators, not from
the module under test.
"""

import numpy as np
import pytest
from scipy.sparse import diags
from scipy.sparse.linalg import splu

from fem import BoundaryPressures, FaceGeometry, Fluid, FilmModel, MeshOptions, ParameterError
from fem.film import coefficients
from fem.film.impedance import ImpedanceOptions, forward_whirl, reduce
from fem.film.thickness import film_thickness

FACE = FaceGeometry(inner_radius=0.0315, outer_radius=0.0375, film_thickness=1.55e-6,
                    coning=1.5e-4, waviness_amplitude=0.5e-6, waviness_count=3)
JFO = Fluid(viscosity=0.015, cavitation_pressure=0.0, cavitation_model="jfo")
PRESSURES = BoundaryPressures(1.0e5, 5.0e5)
SPEED = 1600 * 2 * np.pi / 60  # rad/s


def solved(radial=8, circumferential=96, fluid=JFO, face=FACE, speed=SPEED):
    model = FilmModel(face, fluid, PRESSURES, MeshOptions(radial, circumferential))
    film = model._solved(speed, None, 0.0, None, None, coefficients.COORDINATES)
    K, C = film.stiffness_matrix(), film.damping_matrix()
    return model, film, film.impedance(K, C), K, C


@pytest.fixture(scope="module")
def cavitated():
    return solved()


def test_z_at_rest_is_the_stiffness_and_its_slope_the_damping(cavitated):
    _, film, Z, K, C = cavitated
    assert film.cavitated.mean() > 0.3 and Z.memory
    np.testing.assert_allclose(Z(0.0).real, K, rtol=0, atol=1e-10 * np.abs(K).max())
    assert np.abs(Z(0.0).imag).max() == 0.0
    # Z − K_∞ − iωC falls as 1/ω: the damping is the slope, K_∞ the constant left
    remainders = [np.abs(Z(1j * w) - Z.high_frequency_stiffness - 1j * w * C).max()
                  for w in (1e6, 1e7)]
    assert remainders[1] == pytest.approx(remainders[0] / 10, rel=0.05)
    assert remainders[1] < 1e-4 * np.abs(Z.high_frequency_stiffness).max()
    # the cavity's memory: the content frozen, the axial film is an order of magnitude stiffer
    assert Z.high_frequency_stiffness[0, 0] > 10 * K[0, 0]


def test_a_full_film_is_k_plus_i_omega_c_exactly():
    # no waviness, no coning against the sealed pressure: nothing cavitates
    face = FaceGeometry(inner_radius=0.0315, outer_radius=0.0375, film_thickness=3e-6,
                        coning=5e-4)
    for fluid in (JFO, Fluid(viscosity=0.015, cavitation_pressure=0.0,
                             cavitation_model="reynolds")):
        _, film, Z, K, C = solved(face=face, fluid=fluid)
        assert not film.cavitated.any() and not Z.memory
        omega = 2 * np.pi * np.array([0.0, 10.0, 1e3])
        np.testing.assert_array_equal(Z(1j * omega), K[None] + 1j * omega[:, None, None] * C)


def test_the_forward_impedance_is_nearly_real_at_half_speed_on_every_grid():
    """A tilt wave turning at Ω/2 moves with the Couette transport of the content, so the film
    answers it nearly quasi-statically: the crossing of Im Z_F is at ω ≈ Ω/2 (the half-frequency
    whirl). Exactly so only for an axisymmetric base film: the face's waves, fixed while the
    wave turns, leave a remainder that does not vanish as the grid is refined (measured 0.6 %
    of |Z_F| from 16 x 192 to 64 x 768 here, 2.5 % for a full film of a shallower wavy face:
    physics.md section 7 states the identity for every steady film, docs/model.md says where it
    holds). K + iωC puts the crossing elsewhere."""
    ratios = []
    for radial, circumferential in ((8, 96), (16, 192), (32, 384)):
        _, _, Z, K, C = solved(radial, circumferential)
        whirl = forward_whirl(Z(0.5j * SPEED))
        ratios.append(abs(whirl.imag) / abs(whirl))
    assert max(ratios) < 0.01
    assert abs(ratios[2] - ratios[1]) < 0.2 * ratios[2]  # converged: a property of the film
    frozen = forward_whirl(K + 0.5j * SPEED * C)
    assert abs(frozen.imag) / abs(frozen) > 0.3


def test_a_time_integration_of_the_linearised_film_gives_z(cavitated):
    """Crank–Nicolson on the descriptor system M_h x' + J_C x = −(∂R/∂q q + G_θ q'), q = cos ωt,
    run to its periodic state: the force −g_F·δp is Re(Z(iω) e^{iωt})."""
    model, film, Z, _, _ = cavitated
    system, transport = film.system, film.transport
    interior = system.interior_dofs
    cavity = film.cavitated[interior]
    conductance = system.operator[interior][:, interior]
    convection = transport.matrix[interior][:, interior]
    jacobian = (conductance @ diags((~cavity).astype(float))
                - convection @ diags(cavity.astype(float))).tocsc()
    nodes = system.basis.doflocs[:, interior]
    content = diags(np.where(cavity, system.area[interior] * film_thickness(FACE, *nodes), 0.0))
    sensitivity = lambda shape: coefficients.content_sensitivity(  # noqa: E731
        system, transport, film.film_fraction, shape)
    source = coefficients.stiffness_sources(system, film.pressure, sensitivity, ("z",))[:, 0]
    weight = coefficients.interior_weights(system, ("z",))[0]
    squeeze = weight * film.film_fraction[interior]
    frequency = 50.0
    omega, steps_per_period, periods = 2 * np.pi * frequency, 400, 40
    dt = 1.0 / (frequency * steps_per_period)
    step = splu((content / dt + 0.5 * jacobian).tocsc())
    behind = (content / dt - 0.5 * jacobian).tocsr()
    x = np.zeros(len(interior))
    times = dt * np.arange(steps_per_period * periods + 1)
    q = np.cos(omega * times)
    force = np.zeros(len(times))
    for n in range(len(times) - 1):
        rhs = (behind @ x - source * 0.5 * (q[n + 1] + q[n])
               - squeeze * (q[n + 1] - q[n]) / dt)
        x = step.solve(rhs)
        force[n + 1] = -(weight * ~cavity) @ x
    last = slice(-steps_per_period * 4, None)  # four periods, the transient long gone
    basis = np.column_stack((np.cos(omega * times[last]), -np.sin(omega * times[last])))
    real, imag = np.linalg.lstsq(basis, force[last], rcond=None)[0]
    exact = Z(1j * omega)[0, 0]
    assert abs(complex(real, imag) - exact) / abs(exact) < 2e-3


def test_the_reduced_element_is_stable_and_within_tolerance_between_its_samples(cavitated):
    _, _, Z, _, _ = cavitated
    options = ImpedanceOptions(tolerance=0.01)
    reduced, frequencies, samples = reduce(Z, options, SPEED, FACE.outer_radius)
    assert 0 < reduced.order <= 60 and reduced.error <= options.tolerance
    assert np.all(np.linalg.eigvals(reduced.internal).real < 0)
    np.testing.assert_array_equal(samples, Z(2j * np.pi * frequencies))
    weight = np.diag([1.0, 1 / FACE.outer_radius, 1 / FACE.outer_radius])
    # the error it reports is the returned element's, recomputed here over every frequency
    recomputed = (np.linalg.norm(weight @ (reduced(2j * np.pi * frequencies) - samples) @ weight,
                                 2, axis=(1, 2))
                  / np.linalg.norm(weight @ samples @ weight, 2, axis=(1, 2)))
    assert recomputed.max() == pytest.approx(reduced.error, rel=1e-9)
    # three waves keep z and the tilts apart: so do the element's states
    axial = reduced.inputs[:, 0] != 0
    assert axial.any() and not np.any(reduced.inputs[axial, 1:]) and not np.any(
        reduced.output[1:, axial]) and not np.any(reduced.inputs[~axial, 0])
    # frequencies neither the fit nor its check used: within twice the tolerance
    elsewhere = np.random.default_rng(7).uniform(0.0, options.max_frequency, 12)
    exact, fitted = Z(2j * np.pi * elsewhere), reduced(2j * np.pi * elsewhere)
    errors = (np.linalg.norm(weight @ (fitted - exact) @ weight, 2, axis=(1, 2))
              / np.linalg.norm(weight @ exact @ weight, 2, axis=(1, 2)))
    assert errors.max() < 2 * options.tolerance


def test_the_film_result_holds_the_impedance_when_asked_for():
    model = FilmModel(FACE, JFO, PRESSURES, MeshOptions(8, 96))
    plain = model.solve(SPEED)
    assert plain.impedance_frequency.size == 0 and np.isnan(plain.impedance_error)
    options = ImpedanceOptions(frequencies=(26.7, 1234.5))
    film = model.solve(SPEED, impedance=options)
    assert {26.7, 1234.5} <= set(film.impedance_frequency)
    at_rest = film.film_impedance_real[film.impedance_frequency == 0.0][0]
    np.testing.assert_allclose(at_rest, film.film_stiffness_matrix,
                               atol=1e-10 * np.abs(film.film_stiffness_matrix).max())
    assert film.impedance_internal.shape[0] == film.impedance_output.shape[1] > 0
    assert film.impedance_error <= options.tolerance


def test_a_reduced_element_that_misses_its_tolerance_is_reported(cavitated):
    _, _, Z, _, _ = cavitated
    with pytest.warns(UserWarning, match="impedance.tolerance"):
        reduced, _, _ = reduce(Z, ImpedanceOptions(samples=6, tolerance=1e-6), SPEED,
                               FACE.outer_radius)
    assert reduced.error > 1e-6


@pytest.mark.parametrize("field, value", [("max_frequency", 0.0), ("tolerance", -0.01),
                                          ("frequencies", (10.0, -1.0)), ("samples", 2)])
def test_bad_impedance_options_name_the_field(field, value):
    with pytest.raises(ParameterError) as error:
        ImpedanceOptions(**{field: value})
    assert error.value.parameter == field


def test_the_film_result_holds_the_exact_impedance_at_1x_and_2x(cavitated):
    # the harmonic response's: Z at k Omega, the exact linearisation (not the reduced element)
    _, _, Z, K, C = cavitated
    model = FilmModel(FACE, JFO, PRESSURES, MeshOptions(8, 96))
    film = model.solve(SPEED, impedance=ImpedanceOptions())
    np.testing.assert_allclose(film.harmonic_impedance_frequency,
                               [SPEED / (2 * np.pi), SPEED / np.pi], rtol=1e-15)
    for k, order in enumerate((1, 2)):
        expected = Z(1j * order * SPEED)
        np.testing.assert_allclose(
            film.harmonic_impedance_real[k] + 1j * film.harmonic_impedance_imag[k], expected,
            rtol=1e-9, atol=1e-9 * np.abs(expected).max())
    # without the impedance asked for, the film as its coefficients: K + i k Omega C
    plain = model.solve(SPEED)
    np.testing.assert_allclose(plain.harmonic_impedance_imag[1],
                               2 * SPEED * plain.film_damping_matrix, rtol=1e-15)
    np.testing.assert_array_equal(plain.harmonic_impedance_real[0], plain.film_stiffness_matrix)
