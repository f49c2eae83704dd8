"""The film's impedance as the dynamics' element (fem → sealio.film_element → dynamics): a
flexibly mounted stator on a cavitated film loses its stability where the sampled impedance says
it does, and the element of a full film is K + iωC.

A flexibly mounted stator (rotor rigid, physics.md section 6) of transverse inertia I_t on a
mount K_s, D_s, forward whirl Γ = γ_y + i γ_z: neutral stability at s = iω is
−I_t ω² + K_s + iωD_s + Z_F(iω) = 0 with Z_F the film's forward-whirl impedance. At one film
(one speed) the mount damping D_s* that makes the stator neutral follows from the sampled
impedance alone: ω* from the real part, D_s* = −Im Z_F(iω*)/ω*; the model with the reduced
element must go unstable at the same D_s.
"""

import numpy as np
import pytest
from scipy.optimize import brentq

from dynamics import LinearModel
from fem import AsperityContact, BoundaryPressures, FaceGeometry, FilmModel, Fluid, MeshOptions
from fem.film.impedance import ImpedanceOptions, forward_whirl as forward
from sealio.film_element import FilmOverrides

FACE = FaceGeometry(inner_radius=0.0315, outer_radius=0.0375, film_thickness=1.55e-6,
                    coning=1.5e-4, waviness_amplitude=0.5e-6, waviness_count=3)
SPEED = 1600 * 2 * np.pi / 60  # rad/s
K_S = 2.0e3  # N m/rad


@pytest.fixture(scope="module")
def cavitated():
    model = FilmModel(FACE, Fluid(viscosity=0.015, cavitation_pressure=0.0), BoundaryPressures(
        1.0e5, 5.0e5), MeshOptions(8, 96), AsperityContact(3e-7, 6.667e9, 2e-5, 2.45e10, 0.1))
    options = ImpedanceOptions(tolerance=2e-4)  # the onset is as exact as the element
    film = model.solve(SPEED, impedance=options)
    exact = model._solved(SPEED, None, 0.0, None, None, ("z", "ay", "az"))
    Z = exact.impedance(film.film_stiffness_matrix, film.film_damping_matrix)
    return film, Z


def stator(element, inertia, damping):
    return LinearModel(("x1", "ay1", "az1"), np.diag([7.92, inertia, inertia]),
                       np.diag([0.0, damping, damping]), np.diag([9.2e6, K_S, K_S]),
                       film=element)


def least_stable(element, inertia, damping) -> float:
    A, _ = stator(element, inertia, damping).state_matrices()
    return float(np.linalg.eigvals(A).real.max())


def test_the_stator_onset_from_the_modes_is_the_sampled_impedance_s(cavitated):
    film, Z = cavitated
    element = FilmOverrides().element(film, tilt=True)
    assert element.has_memory
    # a stator whirling well below Ω/2, where the cavitated film feeds the forward whirl
    whirl = 0.3 * SPEED
    inertia = (K_S + forward(Z(1j * whirl)).real) / whirl ** 2
    omega = brentq(lambda w: -inertia * w ** 2 + K_S + forward(Z(1j * w)).real,
                   0.1 * SPEED, 0.49 * SPEED, xtol=1e-12)
    sampled = -forward(Z(1j * omega)).imag / omega
    assert sampled > 0  # below Ω/2 the film's forward damping is negative
    from_modes = brentq(lambda d: least_stable(element, inertia, d), 0.0, 10 * sampled,
                        xtol=1e-12 * sampled)
    assert from_modes == pytest.approx(sampled, rel=1e-3)
    # K + iωC (the coefficients element) puts it elsewhere
    coefficients = FilmOverrides(film_element="coefficients").element(film, tilt=True)
    assert not coefficients.has_memory
    frozen = brentq(lambda d: least_stable(coefficients, inertia, d), 0.0, 100 * sampled)
    assert abs(frozen / sampled - 1) > 0.3  # measured: 0.58 of it


def test_a_reynolds_film_has_no_memory_and_keeps_its_element():
    model = FilmModel(FACE, Fluid(viscosity=0.015, cavitation_pressure=0.0,
                                  cavitation_model="reynolds"),
                      BoundaryPressures(1.0e5, 5.0e5), MeshOptions(4, 48))
    film = model.solve(SPEED, impedance=ImpedanceOptions())
    assert film.impedance_order == 0
    omega = 2 * np.pi * film.impedance_frequency
    expected = film.film_stiffness_matrix + 1j * omega[:, None, None] * film.film_damping_matrix
    np.testing.assert_array_equal(film.film_impedance_real + 1j * film.film_impedance_imag,
                                  expected)
    assert (FilmOverrides().element(film, tilt=True)
            == FilmOverrides(film_element="coefficients").element(film, tilt=True))


def test_modes_above_the_fitted_band_are_warned_about_with_the_key():
    from samples import dynamics_at, film_at, small_config

    cfg = small_config()
    cfg["impedance"]["max_frequency"] = 50.0  # below the axial mode of the rings (97 Hz)
    film = film_at(cfg, 1600)
    assert film.impedance_order > 0
    with pytest.warns(UserWarning, match="impedance.max_frequency 50 Hz"):
        dynamics_at(cfg, 1600, film)
