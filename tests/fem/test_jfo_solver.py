"""The mass-conserving complementarity solver and the upwinded transport, on small algebraic
problems checked against dense computations and against enumeration of every cavitated set; the
structure of the polar grid's finite-volume operators against that of P1 triangles."""

import itertools
import math

import numpy as np
import pytest
from scipy.sparse import csr_matrix

from samples import PARALLEL, R_I, R_O, WAVY

from fem import BoundaryPressures, Fluid, MeshOptions
from fem.film.assembly import assemble_reynolds, film_basis
from fem.film import jfo
from fem.film.jfo import solve_complementarity, solve_mass_conserving
from fem.film.mesh import annulus_mesh, polar_grid
from fem.film.pattern import Pattern
from fem.film.transport import cell_pattern, film_content_transport, upwind

NODES = 10  # the first and the last are boundary nodes


def _random_problem(rng):
    """A graph Laplacian A (an M-matrix) and a conservative transport T (zero column sums) that
    carries content from each node to higher-numbered ones, with a divergence part of either
    sign, on a path 0 - 1 - … - 9 plus random chords; boundary pressures >= p_cav = 0."""
    edges = {(i, i + 1) for i in range(NODES - 1)}
    for _ in range(NODES):
        i, j = sorted(rng.choice(NODES, 2, replace=False))
        edges.add((int(i), int(j)))
    edges = np.array(sorted(edges)).T
    conductance = np.zeros((NODES, NODES))
    transport = np.zeros((NODES, NODES))
    for i, j in edges.T:
        weight = rng.uniform(0.2, 1.0)
        conductance[[i, j], [j, i]] -= weight
        conductance[[i, j], [i, j]] += weight
        flow = rng.uniform(0.5, 3.0)
        transport[j, i] = flow * (1.0 + 0.3 * rng.standard_normal())
        transport[i, j] = -flow * (1.0 + 0.3 * rng.standard_normal())
    transport[np.diag_indices(NODES)] = -transport.sum(axis=0)
    return conductance, transport, edges, rng.uniform(0.0, 1.0, NODES)


def _dense_upwinding(transport):
    """Kuzmin's low-order operator written out entry by entry."""
    diffusion = np.zeros_like(transport)
    for i, j in itertools.permutations(range(transport.shape[0]), 2):
        if transport[i, j] != 0.0 or transport[j, i] != 0.0:
            diffusion[i, j] = max(0.0, -transport[i, j], -transport[j, i])
    diffusion[np.diag_indices_from(diffusion)] = -diffusion.sum(axis=1)
    return transport + diffusion


def _enumerated_solutions(conductance, transport, boundary_pressure):
    """Every cavitated set C whose linear solution is feasible (p >= 0 off C, θ <= 1 on C)."""
    interior = np.arange(1, NODES - 1)
    boundary = np.array([0, NODES - 1])
    a_ii, l_ii = conductance[np.ix_(interior, interior)], transport[np.ix_(interior, interior)]
    source = (transport[np.ix_(interior, boundary)].sum(axis=1)
              - conductance[np.ix_(interior, boundary)] @ boundary_pressure[boundary])
    solutions = []
    for mask in itertools.product([False, True], repeat=interior.size):
        cavitated = np.array(mask)
        matrix = np.where(cavitated, -l_ii, a_ii)  # column j from −L if j is cavitated
        fraction_known = (~cavitated).astype(float)
        unknown = np.linalg.solve(matrix, source + l_ii @ fraction_known)
        pressure = np.where(cavitated, 0.0, unknown)
        film_fraction = np.where(cavitated, unknown, 1.0)
        if np.all(pressure >= -1e-12) and np.all(film_fraction <= 1.0 + 1e-12):
            solutions.append((pressure, film_fraction, cavitated))
    return solutions


def test_upwinding_matches_the_entrywise_definition_and_conserves():
    rng = np.random.default_rng(3)
    for _ in range(20):
        _, transport, edges, _ = _random_problem(rng)
        upwinded = upwind(csr_matrix(transport), Pattern(NODES, edges))
        low_order = upwinded.matrix.toarray()
        np.testing.assert_allclose(low_order, _dense_upwinding(transport), atol=1e-14)
        off_diagonal = low_order[~np.eye(NODES, dtype=bool)]
        assert off_diagonal.min() >= 0.0
        np.testing.assert_allclose(low_order.sum(axis=0), 0.0, atol=1e-13)
        np.testing.assert_allclose(low_order.sum(axis=1), transport.sum(axis=1), atol=1e-13)


def test_upwinding_derivative_is_the_derivative_along_the_same_pattern():
    rng = np.random.default_rng(4)
    _, transport, edges, _ = _random_problem(rng)
    change = np.where(transport != 0.0, rng.standard_normal(transport.shape), 0.0)
    change[np.diag_indices(NODES)] = 0.0
    change[np.diag_indices(NODES)] = -change.sum(axis=0)
    step = 1e-7
    derivative = upwind(csr_matrix(transport), Pattern(NODES, edges)).derivative(csr_matrix(change)).toarray()
    difference = (_dense_upwinding(transport + step * change)
                  - _dense_upwinding(transport - step * change)) / (2 * step)
    np.testing.assert_allclose(derivative, difference, atol=1e-7)


@pytest.mark.parametrize("stalls", [jfo.MERIT_STALLS, 0])
def test_solver_matches_the_unique_enumerated_solution(stalls, monkeypatch):
    # with no stall of the merit allowed and the full film given as a guess (its merit then
    # the first to beat), the Fischer–Burmeister phase takes over more often
    monkeypatch.setattr(jfo, "MERIT_STALLS", stalls)
    full_film = None if stalls else (np.ones(NODES - 2), np.ones(NODES - 2))
    rng = np.random.default_rng(0)
    interior = np.arange(1, NODES - 1)
    fallbacks, sizes = 0, set()
    for _ in range(150):
        conductance, transport, edges, boundary_pressure = _random_problem(rng)
        low_order = upwind(csr_matrix(transport), Pattern(NODES, edges)).matrix
        enumerated = _enumerated_solutions(conductance, low_order.toarray(), boundary_pressure)
        # the column W property: exactly one cavitated set solves the problem
        assert len(enumerated) == 1
        pressure, film_fraction, cavitated = enumerated[0]
        solution = solve_complementarity(csr_matrix(conductance), low_order, interior,
                                         boundary_pressure, 0.0, 1.0, tolerance=1e-12,
                                         initial_guess=full_film)
        np.testing.assert_allclose(solution.pressure[interior], pressure, atol=1e-10)
        np.testing.assert_allclose(solution.film_fraction[interior], film_fraction, atol=1e-10)
        np.testing.assert_array_equal(solution.cavitated[interior], cavitated)
        assert solution.complementarity_residual <= 1e-12
        assert solution.mass_residual <= 1e-12
        assert solution.film_fraction.min() >= 0.0
        fallbacks += solution.newton_iterations > 0
        sizes.add(int(cavitated.sum()))
    # cavities of many sizes, and the Fischer–Burmeister phase is exercised too
    assert len(sizes) >= interior.size - 1
    if stalls == 0:
        assert fallbacks >= 3


def _partly_cavitated_solution(rng):
    """The first random problem whose film cavitates in part: (solution, cavitated set, A_II,
    the mixed matrix J_C of that set), interior nodes."""
    interior = np.arange(1, NODES - 1)
    for _ in range(50):
        conductance, transport, edges, boundary_pressure = _random_problem(rng)
        low_order = upwind(csr_matrix(transport), Pattern(NODES, edges)).matrix
        solution = solve_complementarity(csr_matrix(conductance), low_order, interior,
                                         boundary_pressure, 0.0, 1.0, tolerance=1e-12)
        cavitated = solution.cavitated[interior]
        if not (cavitated.all() or not cavitated.any()):
            a_ii = conductance[np.ix_(interior, interior)]
            matrix = np.where(cavitated, -low_order.toarray()[np.ix_(interior, interior)], a_ii)
            return solution, cavitated, a_ii, matrix
    raise AssertionError("no problem with a partly cavitated film")


@pytest.mark.parametrize("columns", [None, 3])
def test_linearisations_hold_the_cavitated_set(columns):
    # one right-hand side, or a block of columns (the tilt coefficients' three shapes)
    rng = np.random.default_rng(5)
    solution, cavitated, a_ii, matrix = _partly_cavitated_solution(rng)
    shape = (cavitated.size,) if columns is None else (cavitated.size, columns)
    held = cavitated if columns is None else cavitated[:, None]
    residual = rng.standard_normal(shape)
    expected = np.linalg.solve(matrix, residual)
    pressure_part, content_part = solution.solve_linearised(residual)
    np.testing.assert_allclose(pressure_part, np.where(held, 0.0, expected), atol=1e-10)
    np.testing.assert_allclose(content_part, np.where(held, expected, 0.0), atol=1e-10)
    full = ~cavitated
    expected_full = np.zeros(shape)
    expected_full[full] = np.linalg.solve(a_ii[np.ix_(full, full)], residual[full])
    np.testing.assert_allclose(solution.solve_full_film(residual), expected_full, atol=1e-10)


def test_updated_set_solves_are_the_dense_solves_of_their_matrices():
    """A base LU and sets switched from it in a few nodes (each switch a column of A or of −L):
    the Sherman–Morrison–Woodbury solves against dense solves of each set's own matrix."""
    rng = np.random.default_rng(3)
    interior = np.arange(1, NODES - 1)
    conductance, transport, edges, boundary_pressure = _random_problem(rng)
    low_order = upwind(csr_matrix(transport), Pattern(NODES, edges)).matrix
    problem = jfo._Problem(csr_matrix(conductance), low_order, interior, boundary_pressure, 0.0,
                           1.0, ordered=False)
    sets = jfo._SetSolver(problem)
    a_ii = conductance[np.ix_(interior, interior)]
    l_ii = low_order.toarray()[np.ix_(interior, interior)]
    cavitated = np.zeros(interior.size, dtype=bool)
    for switch in ([], [2], [2, 5], [5], [0, 3, 6]):
        cavitated = cavitated.copy()
        cavitated[switch] = ~cavitated[switch]
        solved = sets.solve_set(cavitated)
        matrix = np.where(cavitated, -l_ii, a_ii)
        rhs = rng.standard_normal((interior.size, 3))
        np.testing.assert_allclose(solved.solve(rhs), np.linalg.solve(matrix, rhs), atol=1e-12)
    assert sets.factorisations == 1



@pytest.mark.parametrize("grid", [annulus_mesh, polar_grid])
def test_non_convergence_raises_with_the_residual(grid):
    face = WAVY
    fluid = Fluid(viscosity=0.03, cavitation_pressure=0.0)
    mesh = grid(face.inner_radius, face.outer_radius, MeshOptions(8, 96, order=1))
    system = assemble_reynolds(face, fluid, 2 * math.pi * 20, film_basis(mesh, 1))
    with pytest.raises(RuntimeError, match=r"complementarity residual \d\.\d+e[+-]\d+ Pa"):
        solve_mass_conserving(system, film_content_transport(system), fluid,
                              BoundaryPressures(1e5, 5e5), max_iterations=1)


def test_upwinding_needs_p1():
    face = PARALLEL
    mesh = annulus_mesh(face.inner_radius, face.outer_radius, MeshOptions(2, 24, order=2))
    with pytest.raises(ValueError, match="P1"):
        cell_pattern(film_basis(mesh, 2))


# -- the polar grid: finite volumes ------------------------------------------------------------

FLUID = Fluid(viscosity=0.03, cavitation_pressure=0.0)
GRID = MeshOptions(4, 24, order=1)


def _split(matrix, circumferential=GRID.circumferential):
    """The stored entries (i, j) of ``matrix`` (COO), whether i and j lie on different circles,
    and how many circumferential steps apart they are (vertices numbered circle by circle)."""
    matrix = matrix.tocoo()
    ring_i, ring_j = matrix.row // circumferential, matrix.col // circumferential
    k_i, k_j = matrix.row % circumferential, matrix.col % circumferential
    step = np.minimum((k_i - k_j) % circumferential, (k_j - k_i) % circumferential)
    return matrix, ring_i != ring_j, step


@pytest.mark.parametrize("grid", [annulus_mesh, polar_grid])
def test_only_the_polar_grid_transport_stays_on_its_circle(grid):
    """The Couette flow U = ω(−y, x) is tangential. With the vertex rule on the polar cells the
    Galerkin transport couples a node to its two neighbours on the same circle only (the radial
    couplings of the two cells beside a radial edge cancel), so the upwinding adds no radial
    diffusion; on P1 triangles every cell diagonal crosses the flow and the upwinded transport
    couples the circles with a quarter of its largest entry."""
    system = assemble_reynolds(WAVY, FLUID, 125.0, film_basis(grid(R_I, R_O, GRID)))
    transport = film_content_transport(system)
    for matrix in (transport.galerkin, transport.matrix):
        matrix, across, step = _split(matrix)
        largest = np.abs(matrix.data).max()
        crossing = np.abs(matrix.data[across & (matrix.row != matrix.col)]).max()
        if grid is polar_grid:
            assert crossing <= 1e-13 * largest
            assert step[~across].max() == 1  # neighbours on the circle, nothing further
        else:
            assert crossing >= 0.1 * largest
    # both: conservative (zero column sums) and monotone (non-negative off-diagonal entries)
    low_order = transport.matrix.toarray()
    scale = np.abs(low_order).max()
    np.testing.assert_allclose(low_order.sum(axis=0), 0.0, atol=1e-13 * scale)
    assert low_order[~np.eye(len(low_order), dtype=bool)].min() >= 0.0


def test_polar_grid_operator_is_the_five_point_stencil_for_a_uniform_conductance():
    """Parallel faces (h uniform): the vertex rule on the trapezoidal cells couples each node to
    its two radial and two circumferential neighbours only, with negative weights (an M-matrix),
    and symmetrically; rows sum to zero (a constant carries no flux). With h varying over a
    cell the corner rule leaves diagonal couplings of about tan(Δθ/2) Δh³/(48 μ): measured
    below 1e-3 of the largest entry on the wavy face at 24 cells around."""
    for face, bound in ((PARALLEL, 1e-13), (WAVY, 1e-3)):
        system = assemble_reynolds(face, FLUID, 125.0, film_basis(polar_grid(R_I, R_O, GRID)))
        operator, across, step = _split(system.operator)
        largest = np.abs(operator.data).max()
        off = operator.row != operator.col
        diagonal_pairs = off & across & (step > 0)
        assert np.abs(operator.data[diagonal_pairs]).max() <= bound * largest
        assert np.all(operator.data[off & ~diagonal_pairs] < 0.0)
        dense = system.operator.toarray()
        np.testing.assert_allclose(dense, dense.T, rtol=0.0, atol=1e-14 * largest)
        np.testing.assert_allclose(dense.sum(axis=1), 0.0, atol=1e-13 * largest)
