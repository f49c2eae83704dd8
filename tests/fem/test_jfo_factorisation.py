"""What makes the mass-conserving film cheap, checked against the plain computation it replaces:
the polar grid assembled cell by cell against scikit-fem's assembly of the same forms, its
boundary nodes against the facets' (`fem.film.mesh.boundary_circles`), the nested dissection order
against SuperLU's own ordering, the low-rank updates of the cavitated sets against a
factorisation per set (the algebraic checks of both: tests/fem/test_jfo_solver.py)."""

from dataclasses import replace

import numpy as np
import pytest
from scipy.sparse import csc_matrix, csr_matrix
from skfem import MeshQuad1, asm
from threadpoolctl import ThreadpoolController

from fem import BoundaryPressures, FaceGeometry, Fluid, MeshOptions
from fem.film import jfo
from fem.film import forms
from fem.film.assembly import (QuadCells, assemble_reynolds, conductance_action, film_basis,
                          interpolate)
from fem.film.jfo import solve_mass_conserving
from fem.film.mesh import (BAND_RADIAL, annulus_mesh, boundary_circles, boundary_vertices, distinct,
                      elimination_order, folded_band, is_polar_grid, nested_dissection,
                      polar_grid, polar_shape)
from fem.export import read_mesh
from fem.film.nested import nested_fields
from fem.film.pattern import Pattern
from fem.serial import one_blas_thread
from fem.film.transport import film_content_transport, galerkin_transport
from sealio.speeds import speed_rad_s

R_I, R_O = 0.0315, 0.0375
WAVY = FaceGeometry(R_I, R_O, 3.43e-6, coning=1.5e-4, waviness_amplitude=0.5e-6,
                    waviness_count=3)
FLUID = Fluid(viscosity=0.03, cavitation_pressure=0.0)
PRESSURES = BoundaryPressures(1e5, 5e5)
SPEED = speed_rad_s(1600)


def _radial_viscosity(x, y):
    return 0.03 * (1.0 + 5.0 * (np.hypot(x, y) - R_I))


def test_polar_grid_assembly_is_the_scikit_fem_assembly_of_the_forms():
    basis = film_basis(polar_grid(R_I, R_O, MeshOptions(6, 48)))
    system = assemble_reynolds(WAVY, FLUID, SPEED, basis, 1e-4, _radial_viscosity)
    gap, velocity = system.film_thickness, system.sliding_velocity
    operator = asm(forms.film_conductance, basis,
                   conductance=gap ** 3 / (12.0 * _radial_viscosity(*basis.global_coordinates())))
    area = asm(forms.unit_source, basis)
    rhs = asm(forms.couette_flow, basis, film_thickness=gap, sliding_velocity=velocity) - 1e-4 * area
    transport = asm(forms.content_transport, basis, film_thickness=gap, sliding_velocity=velocity)
    for mine, reference in ((system.operator, operator),
                            (galerkin_transport(basis, gap, velocity), transport)):
        scale = abs(reference).max()
        assert abs(csr_matrix(mine) - reference).max() <= 1e-13 * scale
    np.testing.assert_allclose(system.area, area, rtol=1e-13)
    np.testing.assert_allclose(system.rhs, rhs, rtol=0.0, atol=1e-12 * np.abs(rhs).max())
    # the action of an operator on a pressure, and a nodal field at the quadrature points
    pressure = np.cos(3.0 * np.arctan2(*basis.doflocs[::-1])) * np.hypot(*basis.doflocs)
    action = asm(forms.conductance_action, basis, pressure=pressure, conductance=gap)
    np.testing.assert_allclose(conductance_action(basis, gap, pressure), action, rtol=0.0,
                               atol=1e-13 * np.abs(action).max())
    mine, reference = interpolate(basis, pressure), basis.interpolate(pressure)
    np.testing.assert_allclose(np.asarray(mine), np.asarray(reference), rtol=1e-13)
    np.testing.assert_allclose(mine.grad, reference.grad, rtol=0.0,
                               atol=1e-13 * np.abs(reference.grad).max())
    # built once per basis
    assert QuadCells.of(basis) is QuadCells.of(basis)


def test_pattern_blocks_are_the_sliced_matrices():
    """The solver's interior block in an elimination order and its coupling to the boundary,
    gathered by the pattern's positions, against scipy's slicing of the same matrix."""
    basis = film_basis(polar_grid(R_I, R_O, MeshOptions(4, 24)))
    system = assemble_reynolds(WAVY, FLUID, SPEED, basis)
    pattern = Pattern.of(basis)
    assert pattern is Pattern.of(basis) and pattern.nnz == system.operator.nnz
    interior = system.interior_dofs[nested_dissection(MeshOptions(4, 24))]
    block = pattern.block(interior)
    assert pattern.block(interior.copy()) is block
    data = pattern.data(system.operator)
    gathered = csc_matrix((data[block.positions], block.indices, block.indptr))
    sliced = system.operator[interior][:, interior]
    assert abs(gathered - sliced).max() == 0.0
    np.testing.assert_array_equal(gathered.diagonal(), data[block.positions][block.diagonal])
    boundary = np.setdiff1d(np.arange(basis.N), interior)
    coupling = np.zeros((interior.size, basis.N))
    np.add.at(coupling, (block.coupling_rows, block.coupling_columns), data[block.coupling])
    np.testing.assert_array_equal(coupling[:, boundary],
                                  system.operator[interior][:, boundary].toarray())
    # a matrix off the pattern's order reads the same; one off its pairs is refused
    np.testing.assert_array_equal(pattern.data(system.operator.tocoo()), data)
    far = csr_matrix(([1.0], ([0], [basis.N // 2])), shape=system.operator.shape)
    with pytest.raises(ValueError, match="outside the pattern"):
        pattern.data(far)
    # a passing order (the band of a settled set) is gathered the same way but not kept: a
    # film's own order outlives any number of them
    for count in range(1, 8):
        assert pattern.block(interior) is block
        passing = interior[:-count]
        band = pattern.block(passing, keep=False)
        assert abs(csc_matrix((data[band.positions], band.indices, band.indptr))
                   - system.operator[passing][:, passing]).max() == 0.0
    assert pattern.block(interior) is block


@pytest.mark.parametrize("options", [MeshOptions(1, 3), MeshOptions(2, 4), MeshOptions(3, 24),
                                     MeshOptions(16, 192)])
def test_polar_pattern_is_the_pattern_of_the_cells_node_pairs(options):
    """The pattern a polar grid's structure gives (``Pattern.polar``) against the one of the
    node pairs that share a cell, sorted (the general path), entry for entry, and where the
    cell matrices land."""
    mesh = polar_grid(R_I, R_O, options)
    assert polar_shape(mesh) == (options.radial, options.circumferential)
    cells = mesh.t
    pairs = np.hstack([np.sort(cells[[i, j]], axis=0) for i in range(4) for j in range(i + 1, 4)])
    keys = distinct(pairs[0].astype(np.int64) * mesh.nvertices + pairs[1])
    general = Pattern(mesh.nvertices, np.vstack(np.divmod(keys, mesh.nvertices)))
    polar = Pattern.polar(options.radial, options.circumferential)
    for name in ("indices", "indptr", "rows", "forward", "backward", "diagonal", "edges"):
        mine, reference = getattr(polar, name), getattr(general, name)
        assert mine.dtype == reference.dtype
        np.testing.assert_array_equal(mine, reference)
    np.testing.assert_array_equal(polar.cell_positions(cells), general.cell_positions(cells))
    assert Pattern.of(film_basis(mesh)).cell_positions(cells).shape == (16, cells.shape[1])
    with pytest.raises(ValueError, match="the grid's own"):
        polar.cell_positions(cells[:, 1:])


def test_polar_shape_is_none_for_other_cells():
    mesh = polar_grid(R_I, R_O, MeshOptions(3, 24))
    renumbered = MeshQuad1(mesh.p, mesh.t[:, ::-1])
    assert polar_shape(renumbered) is None and polar_shape(annulus_mesh(R_I, R_O,
                                                                        MeshOptions(3, 24))) is None
    # the general path on those cells: the same pattern, boundary and assembly
    assert Pattern.of(film_basis(renumbered)).nnz == Pattern.of(film_basis(mesh)).nnz
    for mine, reference in zip(boundary_vertices(renumbered, R_I, R_O),
                               boundary_vertices(mesh, R_I, R_O)):
        np.testing.assert_array_equal(mine, reference)
    operators = [assemble_reynolds(WAVY, FLUID, SPEED, film_basis(grid)).operator
                 for grid in (renumbered, mesh)]
    assert abs(operators[0] - operators[1]).max() <= 1e-13 * abs(operators[1]).max()


def test_one_blas_thread_holds_the_blas_libraries_to_one_thread_and_restores_them():
    controller = ThreadpoolController()
    before = [pool.num_threads for pool in controller.select(user_api="blas").lib_controllers]
    with one_blas_thread():
        inside = ThreadpoolController().select(user_api="blas").lib_controllers
        assert inside and all(pool.num_threads == 1 for pool in inside)
    after = ThreadpoolController().select(user_api="blas").lib_controllers
    assert [pool.num_threads for pool in after] == before


def test_boundary_vertices_are_the_nodes_of_the_boundary_facets():
    mesh = polar_grid(R_I, R_O, MeshOptions(3, 24))
    basis = film_basis(mesh)
    inner, outer = boundary_vertices(mesh, R_I, R_O)
    facets = boundary_circles(mesh, R_I, R_O)
    for mine, side in zip((inner, outer), facets):
        np.testing.assert_array_equal(mine, np.sort(basis.get_dofs(side).all()))
    with pytest.raises(ValueError, match="lies on neither circle"):
        boundary_vertices(mesh, R_I, 0.9 * R_O)


def test_distinct_is_numpy_unique():
    keys = np.random.default_rng(1).integers(0, 40, 500)
    values, counts = distinct(keys, counts=True)
    expected, expected_counts = np.unique(keys, return_counts=True)
    np.testing.assert_array_equal(values, expected)
    np.testing.assert_array_equal(counts, expected_counts)


@pytest.mark.parametrize("options", [MeshOptions(2, 12), MeshOptions(5, 40), MeshOptions(16, 192)])
def test_nested_dissection_orders_every_interior_node_once_with_the_cut_last(options):
    ordering = nested_dissection(options)
    rows = options.radial - 1
    np.testing.assert_array_equal(np.sort(ordering), np.arange(rows * options.circumferential))
    # the radial line that cuts the ring open goes last: every other separator is eliminated
    # before it
    np.testing.assert_array_equal(ordering[-rows:], np.arange(rows) * options.circumferential)


@pytest.mark.parametrize("options", [MeshOptions(2, 3), MeshOptions(3, 5), MeshOptions(16, 192)])
def test_folded_band_orders_every_interior_node_once_within_its_bandwidth(options):
    ordering = folded_band(options)
    rows = options.radial - 1
    np.testing.assert_array_equal(np.sort(ordering), np.arange(rows * options.circumferential))
    basis = film_basis(polar_grid(R_I, R_O, options))
    system = assemble_reynolds(WAVY, FLUID, SPEED, basis)
    interior = system.interior_dofs[ordering]
    block = system.operator[interior][:, interior].tocoo()
    assert np.max(np.abs(block.row - block.col)) <= 2 * rows + 1
    assert elimination_order(options)[1] == (options.radial <= BAND_RADIAL)


def test_band_factorisation_solves_as_superlu_does():
    """The dense band LU (LAPACK) of a mixed matrix in the folded band order against SuperLU's
    of the same matrix, one right-hand side and a block of them."""
    options = MeshOptions(8, 96)
    basis = film_basis(polar_grid(R_I, R_O, options))
    system = assemble_reynolds(WAVY, FLUID, SPEED, basis)
    transport = film_content_transport(system)
    interior = system.interior_dofs[folded_band(options)]
    banded = jfo._Problem(system.operator, transport.matrix, interior, np.zeros(basis.N), 0.0,
                          5e5, ordered=True, banded=True)
    plain = jfo._Problem(system.operator, transport.matrix, interior, np.zeros(basis.N), 0.0,
                         5e5, ordered=False)
    cavitated = np.random.default_rng(3).random(interior.size) < 0.4
    matrix = banded.scaled_mixed_matrix(cavitated)
    rhs = np.random.default_rng(4).standard_normal((interior.size, 3))
    for right in (rhs[:, 0], np.asfortranarray(rhs)):
        expected = plain.factorised(matrix).solve(right)
        np.testing.assert_allclose(banded.factorised(matrix).solve(right), expected, rtol=0.0,
                                   atol=1e-10 * np.abs(expected).max())
    singular = matrix.copy()
    singular.data[:] = 0.0
    with pytest.raises(RuntimeError, match="singular"):
        banded.factorised(singular)


def _fine_problem(options=MeshOptions(16, 192, order=1)):
    """The system of ``options``' polar grid and the guess of its coarse levels (as FilmModel)."""
    basis = film_basis(polar_grid(R_I, R_O, options))
    system = assemble_reynolds(WAVY, FLUID, SPEED, basis)
    transport = film_content_transport(system)
    nodes = basis.doflocs[:, system.interior_dofs]
    guess = tuple(nested_fields(WAVY, options, jfo.level_solver(WAVY, FLUID, PRESSURES, SPEED),
                                *nodes))
    return system, transport, guess


def test_nested_dissection_gives_the_minimum_degree_solution_with_less_fill():
    options = MeshOptions(16, 192, order=1)
    system, transport, guess = _fine_problem(options)
    ordered = solve_mass_conserving(system, transport, FLUID, PRESSURES, guess,
                                    ordering=nested_dissection(options))
    plain = solve_mass_conserving(system, transport, FLUID, PRESSURES, guess)
    np.testing.assert_array_equal(ordered.cavitated, plain.cavitated)
    np.testing.assert_allclose(ordered.pressure, plain.pressure, rtol=0.0, atol=1e-9 * 5e5)
    np.testing.assert_allclose(ordered.film_fraction, plain.film_fraction, rtol=0.0, atol=1e-9)
    # the linearisations come back in the natural order of the interior nodes
    residual = system.area[system.interior_dofs]
    for mine, reference in ((ordered.solve_linearised(residual)[0],
                             plain.solve_linearised(residual)[0]),
                            (ordered.solve_full_film(residual), plain.solve_full_film(residual))):
        np.testing.assert_allclose(mine, reference, rtol=1e-9, atol=1e-12 * np.abs(reference).max())
    # and take columns of right-hand sides in that order too
    columns = np.column_stack((residual, np.roll(residual, 7), -2.0 * residual))
    for solve in (lambda r: ordered.solve_linearised(r)[1], ordered.solve_full_film):
        together = solve(columns)
        for column in range(columns.shape[1]):
            np.testing.assert_allclose(together[:, column], solve(columns[:, column]),
                                       rtol=1e-12, atol=1e-14 * np.abs(together).max())
    # the order's fill beside SuperLU's minimum degree on the final mixed matrix
    interior = system.interior_dofs[nested_dissection(options)]
    problem = jfo._Problem(system.operator, transport.matrix, interior, ordered.pressure, 0.0,
                           5e5, ordered=True)
    cavitated = ordered.cavitated[interior]
    matrix = problem.mixed_matrix((~cavitated).astype(float), cavitated.astype(float))
    dissected = problem.factorised(matrix)
    problem.ordered = False
    minimum_degree = problem.factorised(matrix)
    assert dissected.L.nnz + dissected.U.nnz < minimum_degree.L.nnz + minimum_degree.U.nnz


def test_low_rank_updates_give_the_solution_of_a_factorisation_per_set(monkeypatch):
    system, transport, guess = _fine_problem()
    # the first set from the guess's cavitated set alone, without its partial film: a long
    # tail of sets that grow a cavity by a node per wave each
    monkeypatch.setattr(jfo, "STARTING_PARTIAL_FILM", 1.0)
    updated = solve_mass_conserving(system, transport, FLUID, PRESSURES, guess)
    monkeypatch.setattr(jfo, "UPDATE_LIMIT", -1)
    factorised = solve_mass_conserving(system, transport, FLUID, PRESSURES, guess)
    assert factorised.factorisations == factorised.active_set_iterations
    # the tail of the semismooth Newton phase moves a few nodes per step: corrections, not LUs
    assert updated.active_set_iterations == factorised.active_set_iterations
    assert updated.factorisations <= updated.active_set_iterations - 3
    np.testing.assert_array_equal(updated.cavitated, factorised.cavitated)
    np.testing.assert_allclose(updated.pressure, factorised.pressure, rtol=0.0, atol=1e-9 * 5e5)
    np.testing.assert_allclose(updated.film_fraction, factorised.film_fraction, rtol=0.0,
                               atol=1e-9)
    assert updated.mass_residual <= 1e-9 * np.abs(system.rhs).max()


def test_nodes_held_at_the_film_give_the_film_on_the_others():
    # the whole film, then the complementarity problem on the half annulus y > 0 alone with
    # every other node held at its pressure and film fraction (the cavities of both halves
    # cross the cut): the held film fraction enters the source as the circles' θ = 1 does
    options = MeshOptions(16, 192, order=1)
    system, transport, guess = _fine_problem(options)
    whole = solve_mass_conserving(system, transport, FLUID, PRESSURES, guess)
    interior = system.interior_dofs
    upper = system.basis.doflocs[1, interior] > 0.0
    assert (~upper & whole.cavitated[interior]).sum() > 50
    assert (upper & whole.cavitated[interior]).sum() > 50
    scale = 5e5
    half = jfo.solve_complementarity(
        system.operator, transport.matrix, interior[upper], whole.pressure, 0.0, scale,
        jfo.RELATIVE_TOLERANCE * scale, pattern=transport.pattern,
        boundary_fraction=whole.film_fraction)
    np.testing.assert_array_equal(half.cavitated, whole.cavitated & np.isin(
        np.arange(system.basis.N), interior[upper]))
    np.testing.assert_allclose(half.pressure, whole.pressure, rtol=0.0, atol=1e-9 * scale)
    np.testing.assert_allclose(half.film_fraction, whole.film_fraction, rtol=0.0, atol=1e-9)
    # held at θ = 1 instead (the circles' value), the upper half is another film
    full = jfo.solve_complementarity(
        system.operator, transport.matrix, interior[upper], whole.pressure, 0.0, scale,
        jfo.RELATIVE_TOLERANCE * scale, pattern=transport.pattern)
    assert np.abs(full.pressure - whole.pressure).max() > 1e-3 * scale


@pytest.mark.parametrize("face", [WAVY, FaceGeometry(R_I, R_O, 2e-6, coning=5e-5,
                                                     waviness_amplitude=1.2e-6,
                                                     waviness_count=2)],
                         ids=["default face", "deep two-wave face"])
def test_settled_sets_give_the_same_film_with_fewer_factorisations(monkeypatch, face):
    # 31 x 384 interior nodes in the nested dissection order (not banded), below
    # SETTLED_NODES, and bands over SETTLED_SHARE of them: both lifted here to settle them
    # (measured: 3 sets and 2 factorisations of the whole grid against 4 and 3 on both faces;
    # the bands' own, of 7 521 and 858 nodes on the default face, are not counted: what that
    # saves is the benchmark's question, docs/performance.md)
    monkeypatch.setattr(jfo, "SETTLED_SHARE", 1.0)
    options = MeshOptions(32, 384, order=1)
    basis = film_basis(polar_grid(R_I, R_O, options))
    system = assemble_reynolds(face, FLUID, SPEED, basis)
    transport = film_content_transport(system)
    guess = tuple(nested_fields(face, options, jfo.level_solver(face, FLUID, PRESSURES, SPEED),
                                *basis.doflocs[:, system.interior_dofs]))
    ordering = nested_dissection(options)
    monkeypatch.setattr(jfo, "SETTLED_NODES", np.inf)
    plain = solve_mass_conserving(system, transport, FLUID, PRESSURES, guess, ordering=ordering)
    monkeypatch.setattr(jfo, "SETTLED_NODES", 0)
    settled = solve_mass_conserving(system, transport, FLUID, PRESSURES, guess,
                                    ordering=ordering)
    assert settled.factorisations < plain.factorisations
    assert settled.active_set_iterations < plain.active_set_iterations
    np.testing.assert_array_equal(settled.cavitated, plain.cavitated)
    np.testing.assert_allclose(settled.pressure, plain.pressure, rtol=0.0, atol=1e-9 * 5e5)
    np.testing.assert_allclose(settled.film_fraction, plain.film_fraction, rtol=0.0,
                               atol=1e-9)
    assert settled.mass_residual <= 1e-9 * np.abs(system.rhs).max()


def test_a_polar_grid_read_back_keeps_its_order_and_another_mesh_does_not(tmp_path):
    from fem.export import write_mesh

    options = MeshOptions(4, 24)
    grid = polar_grid(R_I, R_O, options)
    path = tmp_path / "face.vtu"
    write_mesh(grid, path)
    assert is_polar_grid(read_mesh(path), R_I, R_O, options)
    assert not is_polar_grid(grid, R_I, R_O, MeshOptions(4, 48))
    assert not is_polar_grid(annulus_mesh(R_I, R_O, options), R_I, R_O, options)
    moved = grid.p.copy()
    moved[:, 30] *= 1.0 + 1e-6
    assert not is_polar_grid(type(grid)(moved, grid.t), R_I, R_O, options)


def test_a_nearby_film_reuses_the_factorisation_and_gives_the_same_solution():
    options = MeshOptions(16, 192, order=1)
    ordering = nested_dissection(options)
    system, transport, guess = _fine_problem(options)
    first = solve_mass_conserving(system, transport, FLUID, PRESSURES, guess, ordering=ordering)
    interior = system.interior_dofs
    warm = (first.pressure[interior], first.film_fraction[interior])
    # the gap 0.1 % wider: the same cavitated set or nearly, a matrix 0.3 % away
    basis = system.basis
    nearby = assemble_reynolds(replace(WAVY, film_thickness=1.001 * WAVY.film_thickness), FLUID,
                               SPEED, basis)
    nearby_transport = film_content_transport(nearby)
    reused = solve_mass_conserving(nearby, nearby_transport, FLUID, PRESSURES, warm,
                                   ordering=ordering, reuse=first)
    fresh = solve_mass_conserving(nearby, nearby_transport, FLUID, PRESSURES, warm,
                                  ordering=ordering)
    assert reused.factorisations == 0 < fresh.factorisations
    np.testing.assert_array_equal(reused.cavitated, fresh.cavitated)
    np.testing.assert_allclose(reused.pressure, fresh.pressure, rtol=0.0, atol=1e-9 * 5e5)
    np.testing.assert_allclose(reused.film_fraction, fresh.film_fraction, rtol=0.0, atol=1e-9)
    assert reused.mass_residual <= 1e-12 * np.abs(nearby.rhs).max()
    residual = nearby.area[interior]
    np.testing.assert_allclose(reused.solve_linearised(residual)[0],
                               fresh.solve_linearised(residual)[0], rtol=1e-9,
                               atol=1e-12 * np.abs(fresh.solve_linearised(residual)[0]).max())
    # far away (twice the speed) the refinement does not converge: factorised, same solution
    far = assemble_reynolds(WAVY, FLUID, 2.0 * SPEED, basis)
    far_transport = film_content_transport(far)
    refactorised = solve_mass_conserving(far, far_transport, FLUID, PRESSURES, warm,
                                         ordering=ordering, reuse=first)
    plain = solve_mass_conserving(far, far_transport, FLUID, PRESSURES, warm, ordering=ordering)
    assert refactorised.factorisations >= 1
    np.testing.assert_allclose(refactorised.pressure, plain.pressure, rtol=0.0, atol=1e-9 * 5e5)


def test_content_sensitivity_on_the_polar_grid_is_that_of_the_assembled_transport():
    """∂(L θ)/∂q of a tilt's gap shape by scaling the film's own T (the vertex rule) against the
    assembled Galerkin transport of that shape, upwinded the film's way."""
    from fem.film.coefficients import content_sensitivity, gap_shape

    basis = film_basis(polar_grid(R_I, R_O, MeshOptions(6, 48)))
    system = assemble_reynolds(WAVY, FLUID, SPEED, basis)
    transport = film_content_transport(system)
    fraction = 0.5 + 0.5 * np.cos(np.arctan2(*basis.doflocs[::-1])) ** 2
    x, y = np.asarray(basis.global_coordinates())
    for shape in (None, gap_shape("ay", x, y), gap_shape("az", x, y)):
        gap = np.ones_like(x) if shape is None else shape
        assembled = transport.derivative(galerkin_transport(basis, gap, system.sliding_velocity))
        expected = assembled @ fraction
        np.testing.assert_allclose(content_sensitivity(system, transport, fraction, shape),
                                   expected, rtol=0.0, atol=1e-13 * np.abs(expected).max())


def test_the_band_order_gives_the_film_of_the_nested_dissection_order():
    options = MeshOptions(16, 192, order=1)
    system, transport, guess = _fine_problem(options)
    banded = solve_mass_conserving(system, transport, FLUID, PRESSURES, guess,
                                   ordering=folded_band(options), banded=True)
    dissected = solve_mass_conserving(system, transport, FLUID, PRESSURES, guess,
                                      ordering=nested_dissection(options))
    np.testing.assert_array_equal(banded.cavitated, dissected.cavitated)
    np.testing.assert_allclose(banded.pressure, dissected.pressure, rtol=0.0, atol=1e-9 * 5e5)
    np.testing.assert_allclose(banded.film_fraction, dissected.film_fraction, rtol=0.0,
                               atol=1e-9)
    residual = system.area[system.interior_dofs]
    for mine, reference in ((banded.solve_linearised(residual)[0],
                             dissected.solve_linearised(residual)[0]),
                            (banded.solve_full_film(residual), dissected.solve_full_film(residual))):
        np.testing.assert_allclose(mine, reference, rtol=1e-9, atol=1e-12 * np.abs(reference).max())
