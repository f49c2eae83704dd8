"""Flow factors of a surface by homogenisation (fem.film.homogenisation): the series and
parallel closed forms of a one-dimensional roughness, Patir & Cheng's fit on generated Gaussian
patches where it holds and the independent measurement below it (physics notes section 9), the
sign of the orientation effect, and bad input."""

import numpy as np
import pytest

from fem import ParameterError
from fem.film.homogenisation import gaussian_surface, pressure_flow_factors, shear_flow_factor
from fem.film.roughness import pressure_flow, shear_flow

SIGMA = 1.0e-6


def test_a_roughness_along_the_flow_is_a_series_resistance_and_across_it_a_parallel_one():
    # g(x) = h + a sin(2 pi x / L): the flow along x meets the gaps in series,
    # phi_x = 1 / (h^3 <g^-3>); along the ridges they carry it side by side, phi_y = <g^3>/h^3
    n, h = 64, 1.0e-6
    gap = h + 0.4e-6 * np.sin(2 * np.pi * np.arange(n) / n)
    patch = np.tile(gap - h, (n, 1))
    along, across = pressure_flow_factors(patch, h)
    assert along == pytest.approx(1.0 / (h**3 * np.mean(gap**-3)), rel=1e-9)
    assert across == pytest.approx(np.mean(gap**3) / h**3, rel=1e-9)
    assert pressure_flow_factors(np.zeros((16, 16)), h) == pytest.approx((1.0, 1.0), rel=1e-10)


@pytest.fixture(scope="module")
def isotropic():
    """Six generated isotropic Gaussian patches of 128 x 128 pixels, correlation length 4."""
    return [gaussian_surface(128, 1.0, SIGMA, 4.0, 4.0, seed) for seed in range(6)]


def _factor(patches, H):
    return float(np.mean([pressure_flow_factors(patch, H * SIGMA) for patch in patches]))


def test_gaussian_patches_follow_patir_and_cheng_where_their_fit_holds(isotropic):
    for H in (3.0, 6.0):
        assert _factor(isotropic, H) == pytest.approx(pressure_flow(H, 1.0), rel=0.05)


def test_gaussian_patches_sit_above_the_fit_at_low_separation(isotropic):
    # physics notes section 9, measured independently: 0.581 +- 0.023 at H = 1 (the fit 0.486)
    found = _factor(isotropic, 1.0)
    assert found > 1.1 * pressure_flow(1.0, 1.0)
    assert found == pytest.approx(0.581, abs=0.05)


def test_a_lay_favours_the_flow_along_it():
    lay = [gaussian_surface(128, 1.0, SIGMA, 12.0, 4.0, seed) for seed in range(3)]
    along, across = np.mean([pressure_flow_factors(patch, 2 * SIGMA) for patch in lay], axis=0)
    assert along > 1.05 * across
    # and Patir & Cheng's sign: gamma = 3 along, 1/3 across
    assert pressure_flow(2.0, 3.0) > pressure_flow(2.0, 1 / 3)


def test_a_sliding_rough_face_drags_more_than_its_mean_gap_as_patir_and_cheng_say():
    # transverse ridges on the sliding face: sigma phi_s = <g> - <g^-2>/<g^-3> > 0 (the steady
    # problem in the sliding face's frame); on the pixels exactly its discrete form
    n, h = 256, 1.0e-6
    gap = h + 0.4e-6 * np.sin(2 * np.pi * np.arange(n) / n)
    patch = np.tile(gap - h, (n, 1))
    sigma = patch.std()
    faces = 2 * gap**3 * np.roll(gap, -1) ** 3 / (gap**3 + np.roll(gap, -1) ** 3)
    middle = 0.5 * (gap + np.roll(gap, -1))
    discrete = (gap.mean() - np.sum(middle / faces) / np.sum(1 / faces)) / sigma
    continuous = (gap.mean() - np.mean(gap**-2) / np.mean(gap**-3)) / sigma
    found = shear_flow_factor(patch, h, sigma)
    assert found == pytest.approx(discrete, rel=1e-8)
    assert found == pytest.approx(continuous, rel=1e-3) and found > 0


def test_gaussian_sliding_faces_have_the_shear_flow_factors_sign_and_size(isotropic):
    # Patir & Cheng's Phi_s > 0 for the moving face rough; the patches give 10-20 % less
    for H in (1.0, 2.0):
        found = np.mean([shear_flow_factor(patch, H * SIGMA, SIGMA) for patch in isotropic[:3]])
        assert 0.7 * shear_flow(H, 1.0) < found < shear_flow(H, 1.0)


def test_the_generated_surface_has_its_rms_and_no_mean():
    patch = gaussian_surface(64, 0.5e-6, 0.3e-6, 2e-6, 4e-6, seed=3)
    assert patch.std() == pytest.approx(0.3e-6, rel=1e-12)
    assert abs(patch.mean()) < 1e-12 * 0.3e-6   # zero to the round-off of its heights


@pytest.mark.parametrize("call, field", [
    (lambda: pressure_flow_factors(np.zeros((4, 5)), 1e-6), "heights"),
    (lambda: pressure_flow_factors(np.full((4, 4), np.nan), 1e-6), "heights"),
    (lambda: pressure_flow_factors(np.zeros((4, 4)), 0.0), "separation"),
    (lambda: gaussian_surface(8, 0.0, 1e-6, 1.0, 1.0), "pixel"),
    (lambda: shear_flow_factor(np.zeros((4, 4)), 1e-6, 0.0), "rms"),
])
def test_bad_input_names_the_field(call, field):
    with pytest.raises(ParameterError) as error:
        call()
    assert error.value.parameter == field
