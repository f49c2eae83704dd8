"""The Reynolds (Swift–Stieber) cavitation condition: the bound-constrained solver, and a wavy
cavitating face solved with ``cavitation_model="reynolds"`` on curved P2 triangles."""

import itertools
from dataclasses import replace

import numpy as np
import pytest
from scipy.sparse import csr_matrix
from skfem import Basis, BilinearForm, ElementTriP2, LinearForm
from skfem.helpers import dot, grad

from samples import PRESSURES, WAVY, mirror_permutation

from fem import Fluid, MeshOptions, solve_film
from fem.film.assembly import assemble_reynolds, film_basis
from fem.film.cavitation import solve_bounded
from fem.film.mesh import annulus_mesh
from fem.film.pressure import solve_pressure
from sealio.speeds import speed_rad_s

FLUID = Fluid(viscosity=0.03, cavitation_pressure=0.0, cavitation_model="reynolds")
SPEED = speed_rad_s(1600)
MESH = MeshOptions(radial=8, circumferential=96, order=2)


def _enumerated_minimiser(matrix, rhs, lower):
    """The KKT point found by trying every active set: an independent reference for small n."""
    for mask in itertools.product([False, True], repeat=rhs.size):
        active = np.array(mask)
        free = ~active
        x = lower.copy()
        if free.any():
            x[free] = np.linalg.solve(matrix[np.ix_(free, free)],
                                      rhs[free] - matrix[np.ix_(free, active)] @ lower[active])
        multiplier = matrix @ x - rhs
        if np.all(x >= lower - 1e-12) and np.all(multiplier[active] >= -1e-12):
            return x
    raise AssertionError("no KKT point: the matrix is not positive definite")


def test_bounded_solver_matches_enumeration_on_spd_matrices_that_are_not_m_matrices():
    rng = np.random.default_rng(0)
    fallbacks = 0
    for _ in range(300):
        factor = rng.standard_normal((6, 6))
        matrix = factor @ factor.T + 0.05 * np.eye(6)
        rhs, lower = rng.standard_normal(6), rng.standard_normal(6) * 0.1
        solution = solve_bounded(csr_matrix(matrix), rhs, lower, tolerance=1e-10)
        np.testing.assert_allclose(solution.x, _enumerated_minimiser(matrix, rhs, lower),
                                   atol=1e-9)
        assert solution.residual <= 1e-10
        np.testing.assert_array_equal(solution.active, solution.x <= lower)
        fallbacks += solution.newton_iterations > 0
    # the energy safeguard rejects PDAS on some of these, so projected Newton is exercised too
    assert fallbacks >= 5


def test_bounded_solver_solve_free_holds_the_active_set():
    rng = np.random.default_rng(1)
    factor = rng.standard_normal((8, 8))
    matrix = factor @ factor.T + 0.1 * np.eye(8)
    solution = solve_bounded(csr_matrix(matrix), rng.standard_normal(8), np.zeros(8), 1e-10)
    free = ~solution.active
    assert solution.active.any() and free.any()
    residual = rng.standard_normal(8)
    expected = np.zeros(8)
    expected[free] = np.linalg.solve(matrix[np.ix_(free, free)], residual[free])
    np.testing.assert_allclose(solution.solve_free(residual), expected, rtol=1e-10, atol=1e-12)


def test_bounded_solver_raises_with_numbers_when_it_cannot_finish():
    rng = np.random.default_rng(2)
    factor = rng.standard_normal((40, 40))
    matrix = csr_matrix(factor @ factor.T + 0.05 * np.eye(40))
    with pytest.raises(RuntimeError, match=r"NCP residual \d"):
        solve_bounded(matrix, rng.standard_normal(40), np.zeros(40), tolerance=1e-12,
                      max_iterations=1)


@pytest.fixture(scope="module")
def wavy():
    mesh = annulus_mesh(WAVY.inner_radius, WAVY.outer_radius, MESH)
    return mesh, solve_film(WAVY, FLUID, PRESSURES, SPEED, mesh_options=MESH, annulus=mesh)


def _independent_system(mesh):
    """Reynolds operator and Couette source assembled here from the formulas, not from fem."""
    basis = Basis(mesh, ElementTriP2(), intorder=4)

    def gap(x, y):
        return (WAVY.film_thickness + WAVY.coning * (np.hypot(x, y) - WAVY.inner_radius)
                + WAVY.waviness_amplitude * np.cos(3 * np.arctan2(y, x)))

    @BilinearForm
    def operator(p, v, w):
        return gap(*w.x) ** 3 / (12 * FLUID.viscosity) * dot(grad(p), grad(v))

    @LinearForm
    def source(v, w):
        x, y = w.x
        return 0.5 * gap(x, y) * SPEED * (-y * grad(v)[0] + x * grad(v)[1])

    return basis, operator.assemble(basis).tocsr(), source.assemble(basis)


def test_wavy_face_satisfies_the_complementarity_conditions(wavy):
    mesh, result = wavy
    basis, operator, source = _independent_system(mesh)
    np.testing.assert_allclose(basis.doflocs.T, result.points, rtol=0, atol=0)
    radius = np.hypot(*result.points.T)
    interior = ((radius > WAVY.inner_radius * (1 + 1e-12))
                & (radius < WAVY.outer_radius * (1 - 1e-12)))
    pressure = result.pressure
    multiplier = (operator @ pressure - source) / operator.diagonal()  # Pa
    scale = PRESSURES.outer
    assert np.all(pressure >= -1e-12 * scale)
    cavitated = result.cavitated
    assert not np.any(cavitated & ~interior)
    np.testing.assert_array_equal(pressure[cavitated], 0.0)
    assert np.all(multiplier[cavitated] >= -1e-9 * scale)
    assert np.max(np.abs(multiplier[interior & ~cavitated])) <= 1e-9 * scale
    assert result.complementarity_residual <= 1e-9 * scale
    # a real cavitated zone, and hydrodynamic lift above the sealed pressure elsewhere
    assert 0.1 < result.cavitation_fraction < 0.5
    assert 0.1 < cavitated[interior].mean() < 0.5
    assert pressure.max() > 2 * PRESSURES.outer
    assert result.active_set_iterations >= 1


def test_wavy_face_coefficients_match_central_differences_of_the_nonlinear_solve(wavy):
    _, result = wavy
    step = 1e-4 * WAVY.film_thickness

    def load(film_thickness=WAVY.film_thickness, squeeze_rate=0.0):
        face = replace(WAVY, film_thickness=film_thickness)
        return solve_film(face, FLUID, PRESSURES, SPEED, mesh_options=MESH,
                          squeeze_rate=squeeze_rate).load

    stiffness = -(load(WAVY.film_thickness + step) - load(WAVY.film_thickness - step)) / (2 * step)
    rate = 1e-4 * WAVY.film_thickness * SPEED
    damping = -(load(squeeze_rate=rate) - load(squeeze_rate=-rate)) / (2 * rate)
    assert result.stiffness == pytest.approx(stiffness, rel=1e-6)
    assert result.damping == pytest.approx(damping, rel=1e-6)


def test_reversing_the_rotation_mirrors_the_field_and_keeps_the_coefficients(wavy):
    mesh, forward = wavy
    backward = solve_film(WAVY, FLUID, PRESSURES, -SPEED, mesh_options=MESH, annulus=mesh)
    mirror = mirror_permutation(forward.points)
    np.testing.assert_allclose(backward.pressure, forward.pressure[mirror], rtol=0,
                               atol=1e-9 * PRESSURES.outer)
    np.testing.assert_array_equal(backward.cavitated, forward.cavitated[mirror])
    for name in ("load", "stiffness", "damping", "friction_torque", "leakage_inner",
                 "leakage_outer", "cavitation_fraction"):
        assert getattr(backward, name) == pytest.approx(getattr(forward, name), rel=1e-9,
                                                         abs=0.0), name
    assert backward.center_of_pressure[0] == pytest.approx(forward.center_of_pressure[0],
                                                           abs=1e-12)
    assert backward.center_of_pressure[1] == pytest.approx(-forward.center_of_pressure[1],
                                                           abs=1e-12)


def test_leakages_balance_when_nothing_cavitates():
    result = solve_film(WAVY, replace(FLUID, cavitation_pressure=None), PRESSURES, SPEED,
                        mesh_options=MESH)
    assert result.active_set_iterations == 0 and not result.cavitated.any()
    assert result.pressure.min() < 0.0  # without the condition this film would pull tension
    assert result.leakage_outer == pytest.approx(result.leakage_inner, rel=1e-9, abs=0.0)
    slow = solve_film(WAVY, FLUID, PRESSURES, 1.0, mesh_options=MESH)  # cavitation on, but none occurs
    assert not slow.cavitated.any()
    assert slow.leakage_outer == pytest.approx(slow.leakage_inner, rel=1e-9, abs=0.0)


def test_nested_start_gives_the_cold_start_solution_in_fewer_iterations(wavy):
    mesh, result = wavy
    system = assemble_reynolds(WAVY, FLUID, SPEED, film_basis(mesh, 2))
    cold, solution = solve_pressure(system, FLUID, PRESSURES, initial_guess=None)
    np.testing.assert_allclose(result.pressure, cold, rtol=0, atol=1e-9 * PRESSURES.outer)
    assert result.active_set_iterations < solution.iterations
