"""Coefficients of a cavitating film against independent integrals of its pressure field."""

import math
from dataclasses import replace

import numpy as np
import pytest
from skfem import Basis, ElementTriP2, Functional

from samples import PRESSURES, WAVY

from fem import Fluid, MeshOptions, solve_film
from fem.film.coefficients import combined_stiffness
from fem.film.mesh import annulus_mesh
from sealio.speeds import speed_rad_s

# one wave: the pressure field has no rotational symmetry, so its centre is off the axis
FACE = replace(WAVY, waviness_count=1)
FLUID = Fluid(viscosity=0.03, cavitation_pressure=0.0, cavitation_model="reynolds")
SPEED = speed_rad_s(1600)


def _film(radial):
    options = MeshOptions(radial, 12 * radial, order=2)
    mesh = annulus_mesh(FACE.inner_radius, FACE.outer_radius, options)
    result = solve_film(FACE, FLUID, PRESSURES, SPEED, mesh_options=options, annulus=mesh)
    basis = Basis(mesh, ElementTriP2(), intorder=8)
    return result, basis, basis.interpolate(result.pressure)


@Functional
def torque_by_parts(w):
    """−½ p ∂h/∂θ: ½∫ h ∂p/∂θ dA integrated by parts in the periodic θ."""
    theta = np.arctan2(w.x[1], w.x[0])
    slope = -FACE.waviness_amplitude * FACE.waviness_count * np.sin(FACE.waviness_count * theta)
    return -0.5 * w.p * slope


@Functional
def moment_x(w):
    return w.p * w.x[0]


@Functional
def moment_y(w):
    return w.p * w.x[1]


@Functional
def cavitated_area(w):
    return 1.0 * (w.p <= 1e-6 * PRESSURES.outer)


@Functional
def area(w):
    return 1.0 + 0.0 * w.p


def test_pressure_torque_and_centre_of_pressure_match_independent_integrals():
    result, basis, pressure = _film(8)
    assert abs(result.friction_torque_pressure) > 1e-5 * result.friction_torque
    assert result.friction_torque_pressure == pytest.approx(
        torque_by_parts.assemble(basis, p=pressure), rel=1e-8, abs=0.0)
    centre = np.array([moment_x.assemble(basis, p=pressure),
                       moment_y.assemble(basis, p=pressure)]) / result.load
    assert np.hypot(*centre) > 0.01 * FACE.inner_radius
    np.testing.assert_allclose(result.center_of_pressure, centre, rtol=1e-8)
    assert result.friction_torque == pytest.approx(
        result.friction_torque_couette + result.friction_torque_pressure, rel=1e-15)


def test_cavitated_fraction_approaches_the_cavitated_area_of_the_field():
    gaps = []
    for radial in (4, 8, 16):
        result, basis, pressure = _film(radial)
        measured = cavitated_area.assemble(basis, p=pressure) / area.assemble(basis, p=pressure)
        gaps.append(abs(result.cavitation_fraction - measured))
    assert gaps[0] > gaps[1] > gaps[2]
    assert gaps[2] < 0.02


def test_combined_stiffness_is_the_series_spring():
    film, contact = 7.64e8, 4.32e8
    assert combined_stiffness(film, contact) == pytest.approx(film * contact / (film + contact),
                                                              rel=1e-15)
    assert combined_stiffness(0.0, contact) == 0.0
    # a film that opens as the faces close makes the series spring negative, not zero
    assert combined_stiffness(-1e6, contact) == pytest.approx(-1e6 * contact / (contact - 1e6),
                                                              rel=1e-15)
    assert combined_stiffness(-contact, contact) == -math.inf
    result, _, _ = _film(4)
    assert result.contact_stiffness == 4.32e8
    assert result.contact_stiffness_combined == pytest.approx(
        1.0 / (1.0 / result.stiffness + 1.0 / result.contact_stiffness), rel=1e-14)


@pytest.mark.parametrize("speed", [167.5, -167.5])
def test_friction_power_balances_dissipation_and_flow_work(speed):
    # Energy of the film: what the torque puts in, T |omega|, plus the flow work of the liquid
    # entering at p_o and leaving at p_i, is dissipated by shear, mu U^2 / h + h^3 |grad p|^2 / (12 mu).
    # A wrong sign or factor of either torque part, or of a leakage, breaks the balance.
    face = replace(WAVY, waviness_amplitude=0.8e-6)
    viscosity, pressures = 0.03, PRESSURES
    options = MeshOptions(8, 96, 2)
    mesh = annulus_mesh(face.inner_radius, face.outer_radius, options)
    result = solve_film(face, Fluid(viscosity, None), pressures, speed, options, annulus=mesh)
    basis = Basis(mesh, ElementTriP2(), intorder=6)

    @Functional
    def dissipation(w):
        x, y = w.x
        gap = (face.film_thickness + face.coning * (np.hypot(x, y) - face.inner_radius)
               + face.waviness_amplitude * np.cos(face.waviness_count * np.arctan2(y, x)))
        return (viscosity * speed**2 * (x**2 + y**2) / gap
                + gap**3 * (w.p.grad[0]**2 + w.p.grad[1]**2) / (12 * viscosity))

    dissipated = dissipation.assemble(basis, p=basis.interpolate(result.pressure))
    flow_work = pressures.outer * result.leakage_outer - pressures.inner * result.leakage_inner
    assert abs(result.friction_torque_pressure) > 1e-3 * result.friction_torque
    assert result.friction_power == pytest.approx(result.friction_torque * abs(speed), rel=1e-15)
    assert result.friction_power + flow_work == pytest.approx(dissipated, rel=1e-8)
