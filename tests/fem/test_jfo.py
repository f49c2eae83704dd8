"""The mass-conserving (JFO) film on the annulus: the Reynolds film where nothing cavitates, the
coned closed form and its order, mirror symmetry, stiffness and damping against central
differences of nonlinear solves, the warm start and the friction of a partial film.

The film is solved on the polar grid (``fem.film.mesh.polar_grid``, Q1 with the vertex rule: finite
volumes), as ``solve_film`` does by default under JFO; what is specific to P1 triangles on a
triangle annulus is checked there too. The independent pieces (the Reynolds film on the same
grid, the operators behind the residuals) are assembled here from ``fem.film.assembly``,
``fem.film.transport`` and ``fem.film.pressure``, not taken from the result under test.
"""

import math
from dataclasses import replace

import numpy as np
import pytest
from skfem import Basis, ElementQuad1, Functional

from samples import (CONED, H0, MU, P_I, P_O, PRESSURES, R_I, R_O, WAVY, coned_integral,
                     coned_load, coned_pressure, mirror_permutation, relative_l2_error)

from fem import FilmModel, Fluid, MeshOptions, solve_film
from fem.film import coefficients
from fem.film.assembly import assemble_reynolds, film_basis
from fem.film.cavitation import solve_bounded
from fem.film.jfo import solve_mass_conserving
from fem.film.mesh import annulus_mesh, polar_grid
from fem.film.nested import coarse_levels
from fem.film.pressure import solve_pressure
from fem.film.transport import film_content_transport
from sealio.speeds import speed_rad_s

FLUID = Fluid(viscosity=MU, cavitation_pressure=0.0, cavitation_model="jfo")
NO_CAVITATION = Fluid(viscosity=MU, cavitation_pressure=None)
SPEED = speed_rad_s(1200)
SMALL = MeshOptions(8, 96)


def _mesh(kind, options):
    """The polar grid of ``options`` ("polar") or P1 triangles on its vertices ("triangles")."""
    if kind == "polar":
        return polar_grid(R_I, R_O, options)
    return annulus_mesh(R_I, R_O, replace(options, order=1))


def _system(face, options, speed=SPEED, fluid=FLUID, kind="polar"):
    """The Reynolds system and the upwinded transport on the polar grid of ``options`` (or on
    the P1 triangles of its vertices)."""
    system = assemble_reynolds(face, fluid, speed, film_basis(_mesh(kind, options)))
    return system, film_content_transport(system)


def _reynolds_on(system, speed=SPEED):
    """The cavitation-free Reynolds film of an assembled ``system`` and its coefficients, by
    fem.film.pressure and fem.film.coefficients (the Reynolds path, no transport, no film
    fraction)."""
    pressure, solution = solve_pressure(system, NO_CAVITATION, PRESSURES)
    inner, outer = coefficients.leakage(system, pressure)
    couette, poiseuille = coefficients.friction_torque(system, speed, pressure)
    return {
        "friction_torque_couette": couette, "friction_torque_pressure": poiseuille,
        "pressure": pressure,
        "load": coefficients.opening_force(system, pressure),
        "stiffness": coefficients.film_stiffness(system, pressure,
                                                 coefficients.couette_sensitivity(system),
                                                 solution.solve_free),
        "damping": coefficients.squeeze_damping(system, solution.solve_free),
        "leakage_inner": inner, "leakage_outer": outer,
    }


def _same_film(jfo, reynolds):
    """The JFO film equals the Reynolds film of the same nodes to round-off."""
    np.testing.assert_allclose(jfo.pressure, reynolds["pressure"], rtol=0, atol=1e-9 * P_O)
    np.testing.assert_array_equal(jfo.film_fraction, 1.0)
    assert not jfo.cavitated.any() and jfo.cavitation_fraction == 0.0
    assert jfo.leakage_imbalance <= 1e-12
    for name in ("load", "stiffness", "damping", "leakage_inner", "leakage_outer"):
        assert getattr(jfo, name) == pytest.approx(reynolds[name], rel=1e-9, abs=0.0), name
    assert jfo.friction_torque_couette == pytest.approx(reynolds["friction_torque_couette"],
                                                        rel=1e-12)
    assert jfo.friction_torque_pressure == pytest.approx(reynolds["friction_torque_pressure"],
                                                         rel=1e-9, abs=1e-15)


def _grid_and_reference(kind, face, options, speed):
    """(annulus for solve_film, the Reynolds film of the same nodes) for the polar grid or for
    P1 triangles on the same vertices."""
    if kind == "polar":
        system, _ = _system(face, options, speed)
        return None, _reynolds_on(system, speed)
    triangles = annulus_mesh(R_I, R_O, replace(options, order=1))
    reynolds = solve_film(face, NO_CAVITATION, PRESSURES, speed,
                          mesh_options=replace(options, order=1), annulus=triangles)
    assert reynolds.cell_type == "triangle"
    return triangles, {name: getattr(reynolds, name) for name in (
        "pressure", "load", "stiffness", "damping", "leakage_inner", "leakage_outer",
        "friction_torque_couette", "friction_torque_pressure")}


@pytest.mark.parametrize("kind", ["polar", "triangles"])
def test_coned_face_without_cavitation_is_the_reynolds_film(kind):
    options = MeshOptions(16, 192)
    annulus, reynolds = _grid_and_reference(kind, CONED, options, 150.0)
    jfo = solve_film(CONED, FLUID, PRESSURES, 150.0, mesh_options=options, annulus=annulus)
    assert jfo.cell_type == ("quad" if kind == "polar" else "triangle")
    _same_film(jfo, reynolds)
    assert jfo.active_set_iterations == 1


def _l2_error(options, pressure):
    """Relative L2 error of the bilinear interpolant of the nodal pressure on the polar grid."""
    basis = Basis(polar_grid(R_I, R_O, options), ElementQuad1(), intorder=6)
    return relative_l2_error(basis, pressure, coned_pressure)


def _coned_errors(options):
    jfo = solve_film(CONED, FLUID, PRESSURES, 150.0, mesh_options=options)
    assert jfo.cell_type == "quad" and jfo.cavitation_fraction == 0.0
    leakage = 2.0 * math.pi * (P_O - P_I) / (12.0 * MU * coned_integral(R_O))
    step = 1e-3 * H0
    stiffness = -(coned_load(H0 + step) - coned_load(H0 - step)) / (2.0 * step)
    return np.array([_l2_error(options, jfo.pressure), abs(jfo.load / coned_load(H0) - 1.0),
                     abs(jfo.leakage_inner / leakage - 1.0),
                     abs(jfo.stiffness / stiffness - 1.0)])


def test_coned_face_on_the_polar_grid_converges_at_second_order_to_the_closed_form():
    """r h³ dp/dr constant: p, W, Q and k_e by quadrature. Measured relative errors (L2 of p, W,
    Q, k_e): 6.1e-3, 6.4e-3, 8.6e-3, 7.8e-2 on 4×48 down to 9.4e-5, 1.0e-4, 1.3e-4, 1.2e-3 on
    32×384: slopes 2.01, 2.00, 2.00, 1.99 (trapezoidal integrals, finite-volume fluxes)."""
    sizes, errors = [], []
    for radial in (4, 8, 16, 32):
        sizes.append(1.0 / radial)
        errors.append(_coned_errors(MeshOptions(radial, 12 * radial)))
    errors = np.array(errors)
    slopes = [np.polyfit(np.log(sizes), np.log(errors[:, k]), 1)[0] for k in range(4)]
    for name, slope in zip(("pressure", "load", "leakage", "stiffness"), slopes):
        assert slope == pytest.approx(2.0, abs=0.1), name
    # the P1 tolerances of tests/fem/test_closed_forms.py (L2 1.5e-3, W 1.5e-3, Q 2e-4,
    # k_e 1e-2), met on 32×384
    assert np.all(errors[-1] < [1.5e-3, 1.5e-3, 2e-4, 1e-2])


@pytest.mark.parametrize("kind", ["polar", "triangles"])
def test_wavy_face_with_an_unreachable_cavitation_pressure_is_the_reynolds_film(kind):
    annulus, reynolds = _grid_and_reference(kind, WAVY, SMALL, SPEED)
    assert reynolds["pressure"].min() < 0.0  # the film without the condition pulls tension
    jfo = solve_film(WAVY, replace(FLUID, cavitation_pressure=-1e12), PRESSURES, SPEED,
                     mesh_options=SMALL, annulus=annulus)
    _same_film(jfo, reynolds)


def _annulus(kind):
    """What solve_film is given: nothing for the polar grid, else the external triangles."""
    return None if kind == "polar" else _mesh(kind, SMALL)


@pytest.fixture(scope="module", params=["polar", "triangles"])
def kind(request):
    return request.param


@pytest.fixture(scope="module")
def wavy(kind):
    """The cavitating wavy face on the polar grid and on P1 triangles of the same vertices."""
    film = solve_film(WAVY, FLUID, PRESSURES, SPEED, mesh_options=SMALL, annulus=_annulus(kind))
    assert film.cell_type == ("quad" if kind == "polar" else "triangle")
    return film


def test_wavy_face_is_a_cavitating_monotone_solution(wavy, kind):
    assert wavy.cavitation_model == "jfo"
    assert 0.3 < wavy.cavitation_fraction < 0.6
    fraction, pressure, cavitated = wavy.film_fraction, wavy.pressure, wavy.cavitated
    assert fraction.min() >= 0.0 and fraction.max() <= 1.0
    assert fraction[cavitated].max() < 1.0 and np.all(fraction[~cavitated] == 1.0)
    np.testing.assert_array_equal(pressure[cavitated], FLUID.cavitation_pressure)
    assert pressure[~cavitated].min() >= FLUID.cavitation_pressure
    assert wavy.complementarity_residual <= 1e-9 * P_O
    # the discrete mass balance A p − L θ = 0 at every interior node, with the operators
    # assembled here, and the complementarity computed from the fields
    system, transport = _system(WAVY, SMALL, kind=kind)
    residual = system.operator @ pressure - transport.matrix @ fraction
    assert np.max(np.abs(residual[system.interior_dofs])) <= 1e-12 * abs(wavy.leakage_inner)
    interior = system.interior_dofs
    complementarity = np.minimum(pressure - 0.0, P_O * (1.0 - fraction))[interior]
    assert np.max(np.abs(complementarity)) <= 1e-9 * P_O
    # the circles hold the supply: full film at the boundary pressures
    boundary = np.setdiff1d(np.arange(pressure.size), interior)
    np.testing.assert_array_equal(fraction[boundary], 1.0)


def test_reversing_the_rotation_mirrors_the_fields_and_keeps_the_coefficients(wavy, kind):
    backward = solve_film(WAVY, FLUID, PRESSURES, -SPEED, mesh_options=SMALL,
                          annulus=_annulus(kind))
    mirror = mirror_permutation(wavy.points)
    np.testing.assert_allclose(backward.pressure, wavy.pressure[mirror], rtol=0,
                               atol=1e-9 * P_O)
    np.testing.assert_allclose(backward.film_fraction, wavy.film_fraction[mirror], rtol=0,
                               atol=1e-12)
    np.testing.assert_array_equal(backward.cavitated, wavy.cavitated[mirror])
    for name in ("load", "stiffness", "damping", "leakage_inner", "leakage_outer",
                 "friction_torque_couette", "friction_torque_pressure", "cavitation_fraction"):
        assert getattr(backward, name) == pytest.approx(getattr(wavy, name), rel=1e-9,
                                                        abs=0.0), name
    assert backward.center_of_pressure[1] == pytest.approx(-wavy.center_of_pressure[1],
                                                           abs=1e-12)


def test_stiffness_matches_central_differences_of_nonlinear_solves(wavy, kind):
    """k_e (cavitated set held) against −ΔW/Δh0 of two full JFO solves at h0 ± 1e-4 h0 (neither
    moves a node across the edge of the cavity on this grid: measured agreement 1.3e-7)."""
    step = 1e-4 * H0
    model = FilmModel(WAVY, FLUID, PRESSURES, SMALL, annulus=_annulus(kind))

    def load(film_thickness):
        return model.solve(SPEED, gap=film_thickness).load

    stiffness = -(load(H0 + step) - load(H0 - step)) / (2.0 * step)
    assert wavy.stiffness > 0.0
    assert wavy.stiffness == pytest.approx(stiffness, rel=1e-6)


def test_damping_matches_central_differences_of_the_frozen_cavity_squeeze(wavy, kind):
    """The instantaneous film at a uniform ḣ with θ frozen: p = p_cav where θ < 1, and on the
    full film the Reynolds condition (it may rupture at once, never refill at once), solved here
    by the bound-constrained Reynolds solver of fem.film.cavitation. (A steady JFO solve at ḣ ≠ 0 is
    refused, see tests/fem/test_parameters.py: the damping is this linearised response.)"""
    system, transport = _system(WAVY, SMALL, kind=kind)
    cavitated = wavy.cavitated
    full = system.interior_dofs[~cavitated[system.interior_dofs]]
    operator = system.operator[full][:, full]
    frozen = wavy.pressure.copy()
    frozen[full] = 0.0
    content_flow = transport.matrix @ wavy.film_fraction - system.operator @ frozen

    def load(squeeze_rate):
        rhs = (content_flow - squeeze_rate * system.area)[full]
        pressure = frozen.copy()
        pressure[full] = solve_bounded(operator, rhs, np.full(full.size, 0.0),
                                       tolerance=1e-9 * P_O).x
        return system.area @ pressure

    assert load(0.0) == pytest.approx(wavy.load, rel=1e-12)
    rate = 1e-3 * wavy.load / wavy.damping  # a pressure change of about 0.1 %
    damping = -(load(rate) - load(-rate)) / (2.0 * rate)
    assert wavy.damping == pytest.approx(damping, rel=1e-8)
    # and the cavity matters: the full-film Reynolds damping of this face is larger
    assert wavy.damping < 0.9 * _reynolds_on(system)["damping"]


def test_warm_start_gives_the_cold_start_solution_in_fewer_iterations():
    """The nested start (two coarser polar grids) and a warm start from a neighbouring speed
    each give the cold-start solution, in fewer iterations than from the full film; measured
    on 16×192: cold 10 sets and 8 factorisations (24 before ``fem.film.jfo.MERIT_STALLS``: 2 sets,
    22 Fischer–Burmeister steps), nested 3 sets (8 before ``fem.film.jfo.STARTING_PARTIAL_FILM``),
    warm from 1150 r/min 3."""
    options = MeshOptions(16, 192)
    assert [(level.radial, level.circumferential)
            for level in coarse_levels(replace(options, order=1))] == [(4, 48), (8, 96)]
    model = FilmModel(WAVY, FLUID, PRESSURES, options)
    nested = model.solve(SPEED)
    system, transport = _system(WAVY, options)
    cold = solve_mass_conserving(system, transport, FLUID, PRESSURES)
    np.testing.assert_allclose(nested.pressure, cold.pressure, rtol=0, atol=1e-9 * P_O)
    np.testing.assert_allclose(nested.film_fraction, cold.film_fraction, rtol=0, atol=1e-12)
    assert nested.active_set_iterations < cold.iterations
    warm = model.solve(SPEED, warm=model.solve(speed_rad_s(1150)))
    np.testing.assert_allclose(warm.pressure, cold.pressure, rtol=0, atol=1e-9 * P_O)
    np.testing.assert_allclose(warm.film_fraction, cold.film_fraction, rtol=0, atol=1e-12)
    assert warm.active_set_iterations <= nested.active_set_iterations < cold.iterations


def test_partial_film_shears_only_its_liquid(wavy, kind):
    basis = film_basis(_mesh(kind, SMALL))

    @Functional
    def liquid_couette(w):
        return w.theta * MU * SPEED * (w.x[0] ** 2 + w.x[1] ** 2) / w.h

    x, y = basis.global_coordinates()
    h = (WAVY.film_thickness + WAVY.coning * (np.hypot(x, y) - R_I)
         + WAVY.waviness_amplitude * np.cos(3 * np.arctan2(y, x)))
    expected = liquid_couette.assemble(basis, theta=basis.interpolate(wavy.film_fraction), h=h)
    assert wavy.friction_torque_couette == pytest.approx(expected, rel=1e-12)
    full_film = liquid_couette.assemble(basis, theta=basis.interpolate(np.ones(basis.N)), h=h)
    assert wavy.friction_torque_couette < 0.99 * full_film
    # the Reynolds condition has no film fraction: its Couette torque is the full-film one
    reynolds = solve_film(WAVY, replace(FLUID, cavitation_model="reynolds"), PRESSURES, SPEED,
                          mesh_options=replace(SMALL, order=1))
    assert reynolds.friction_torque_couette > full_film * (1 - 1e-3)
