"""The structured annulus: periodic without a seam, curved P2 geometry, boundary circles; the
polar grid of the mass-conserving film on the same vertices; which mesh each model solves on."""

import math

import numpy as np
import pytest
from skfem import Basis, ElementQuad1, ElementTriP1, ElementTriP2, Functional, MeshQuad1, MeshTri1, MeshTri2

from samples import CONED as FACE, PRESSURES, R_I, R_O, WAVY

from fem import Fluid, MeshOptions, ParameterError, solve_film
from fem.film.assembly import film_basis
from fem.film.mesh import annulus_mesh, boundary_circles, interpolate_on_grid, polar_grid



@Functional
def one(w):
    return 1.0 + 0.0 * w.x[0]


def _area(mesh):
    if isinstance(mesh, MeshQuad1):
        return one.assemble(Basis(mesh, ElementQuad1(), intorder=6))
    element = ElementTriP2() if isinstance(mesh, MeshTri2) else ElementTriP1()
    return one.assemble(Basis(mesh, element, intorder=6))


@pytest.mark.parametrize("radial, circumferential", [(1, 3), (3, 16), (5, 40)])
def test_p1_annulus_is_periodic_without_seam_or_duplicates(radial, circumferential):
    mesh = annulus_mesh(R_I, R_O, MeshOptions(radial, circumferential, order=1))
    assert isinstance(mesh, MeshTri1)
    assert mesh.nvertices == (radial + 1) * circumferential
    assert mesh.nelements == 2 * radial * circumferential
    assert len(np.unique(np.round(mesh.p / 1e-12), axis=1).T) == mesh.nvertices
    # an annulus has Euler characteristic 0, and only the two circles are boundary
    assert mesh.nvertices - mesh.nfacets + mesh.nelements == 0
    assert mesh.boundary_facets().size == 2 * circumferential
    inner, outer = boundary_circles(mesh, R_I, R_O)
    assert inner.size == outer.size == circumferential
    # the polygonal annulus, cell by cell
    polygon = 0.5 * circumferential * math.sin(2 * math.pi / circumferential) * (R_O**2 - R_I**2)
    assert _area(mesh) == pytest.approx(polygon, abs=0.0, rel=1e-12)


def test_p2_annulus_has_its_edge_nodes_on_the_true_circles():
    options = MeshOptions(3, 16, order=2)
    mesh = annulus_mesh(R_I, R_O, options)
    assert isinstance(mesh, MeshTri2)
    linear = annulus_mesh(R_I, R_O, MeshOptions(3, 16, order=1))
    assert mesh.doflocs.shape[1] == linear.nvertices + linear.nfacets
    np.testing.assert_array_equal(mesh.doflocs[:, :linear.nvertices], linear.p)
    basis = Basis(mesh, ElementTriP2())
    inner, outer = boundary_circles(mesh, R_I, R_O)
    for facets, radius in ((inner, R_I), (outer, R_O)):
        dofs = basis.get_dofs(facets).all()
        assert dofs.size == 2 * options.circumferential
        np.testing.assert_allclose(np.hypot(*basis.doflocs[:, dofs]), radius, rtol=1e-14)


def test_curved_p2_area_converges_at_fourth_order():
    sizes, errors = [], []
    exact = math.pi * (R_O ** 2 - R_I ** 2)
    for circumferential in (6, 12, 24):
        mesh = annulus_mesh(R_I, R_O, MeshOptions(1, circumferential, order=2))
        sizes.append(1.0 / circumferential)
        errors.append(abs(_area(mesh) / exact - 1.0))
    assert np.polyfit(np.log(sizes), np.log(errors), 1)[0] == pytest.approx(4.0, abs=0.2)


@pytest.mark.parametrize("order", [1, 2])
def test_even_annulus_is_its_own_mirror_image(order):
    mesh = annulus_mesh(R_I, R_O, MeshOptions(3, 12, order=order))
    points = {tuple(p) for p in np.round(mesh.doflocs.T / 1e-12).astype(int)}
    mirrored = {(x, -y) for x, y in points}
    assert points == mirrored


def test_grid_interpolation_reproduces_vertices_and_wraps_around():
    options = MeshOptions(2, 8, order=1)
    mesh = annulus_mesh(R_I, R_O, options)
    radius, angle = np.hypot(*mesh.p), np.arctan2(mesh.p[1], mesh.p[0])
    values = 3.0 + 100.0 * radius + np.cos(angle)
    np.testing.assert_allclose(interpolate_on_grid(values, R_I, R_O, options, *mesh.p), values,
                               rtol=1e-13)
    # halfway between the last column (θ = 7π/4) and the first (θ = 0), at the mid radius
    r, theta = 0.5 * (R_I + R_O), -math.pi / 8
    between = interpolate_on_grid(values, R_I, R_O, options,
                                  np.array([r * math.cos(theta)]), np.array([r * math.sin(theta)]))
    expected = 3.0 + 100.0 * r + 0.5 * (math.cos(7 * math.pi / 4) + 1.0)
    assert between[0] == pytest.approx(expected, rel=1e-13)


FLUID = Fluid(viscosity=0.03, cavitation_pressure=None)


@pytest.mark.parametrize("mesh_order, options, cell_type", [
    (2, None, "triangle6"), (1, None, "triangle"),
    (1, MeshOptions(order=2), "triangle6"), (2, MeshOptions(order=1), "triangle"),
])
def test_element_order_follows_the_mesh_unless_the_options_say_otherwise(mesh_order, options,
                                                                         cell_type):
    annulus = annulus_mesh(R_I, R_O, MeshOptions(2, 12, order=mesh_order))
    result = solve_film(FACE, FLUID, PRESSURES, 10.0, mesh_options=options, annulus=annulus)
    assert result.cell_type == cell_type
    assert result.cells.shape[1] == (6 if cell_type == "triangle6" else 3)
    assert result.unknowns == result.points.shape[0] == result.pressure.size


# -- the polar grid ----------------------------------------------------------------------------

@pytest.mark.parametrize("radial, circumferential", [(1, 3), (3, 16), (5, 40)])
def test_polar_grid_has_the_vertices_of_the_annulus_and_one_cell_per_polar_step(
        radial, circumferential):
    options = MeshOptions(radial, circumferential, order=1)
    grid = polar_grid(R_I, R_O, options)
    assert isinstance(grid, MeshQuad1)
    np.testing.assert_array_equal(grid.p, annulus_mesh(R_I, R_O, options).p)
    assert grid.nelements == radial * circumferential
    # periodic without a seam: an annulus has Euler characteristic 0, only the circles are
    # boundary
    assert grid.nvertices - grid.nfacets + grid.nelements == 0
    assert grid.boundary_facets().size == 2 * circumferential
    inner, outer = boundary_circles(grid, R_I, R_O)
    assert inner.size == outer.size == circumferential
    # every cell spans one radial and one circumferential step, corners counter-clockwise
    radius = np.hypot(*grid.p)[grid.t]
    angle = np.unwrap(np.arctan2(grid.p[1], grid.p[0])[grid.t], axis=0)
    step = (R_O - R_I) / radial
    np.testing.assert_allclose(radius[1] - radius[0], step, rtol=1e-9)
    np.testing.assert_allclose(radius[2] - radius[3], step, rtol=1e-9)
    np.testing.assert_allclose(angle[3] - angle[0], 2 * math.pi / circumferential, rtol=1e-9)
    np.testing.assert_allclose(angle[2] - angle[1], 2 * math.pi / circumferential, rtol=1e-9)
    corners = grid.p[:, grid.t]
    a, b, d = corners[:, 0], corners[:, 1], corners[:, 3]
    assert np.all((b - a)[0] * (d - a)[1] - (b - a)[1] * (d - a)[0] > 0.0)
    polygon = 0.5 * circumferential * math.sin(2 * math.pi / circumferential) * (R_O**2 - R_I**2)
    assert _area(grid) == pytest.approx(polygon, abs=0.0, rel=1e-12)


@pytest.mark.parametrize("circumferential", [12, 13])
def test_polar_grid_is_its_own_mirror_image(circumferential):
    """The node map (x, y) -> (x, −y) exists and takes cells to cells: reversing the rotation
    mirrors the discrete film. (The polar grid needs no even count: it has no diagonals.)"""
    grid = polar_grid(R_I, R_O, MeshOptions(3, circumferential))
    key = np.round(grid.p.T / 1e-12).astype(np.int64)
    index = {tuple(point): i for i, point in enumerate(key)}
    mirror = np.array([index[(x, -y)] for x, y in key])
    cells = {frozenset(cell) for cell in grid.t.T}
    assert {frozenset(mirror[cell]) for cell in grid.t.T} == cells


def test_film_basis_of_the_polar_grid_is_q1_with_the_vertex_rule():
    grid = polar_grid(R_I, R_O, MeshOptions(2, 12))
    basis = film_basis(grid)
    assert isinstance(basis.elem, ElementQuad1)
    # the quadrature points are the cell corners
    np.testing.assert_allclose(np.asarray(basis.global_coordinates()),
                               grid.p[:, grid.t].transpose(0, 2, 1), rtol=0.0, atol=1e-15)


@pytest.mark.parametrize("model, annulus_order, cell_type", [
    ("jfo", None, "quad"), ("reynolds", None, "triangle6"),
    ("jfo", 1, "triangle"), ("jfo", 2, "triangle")])
def test_each_model_solves_on_its_mesh(model, annulus_order, cell_type):
    """The mass-conserving film: the polar grid, or an external triangle annulus on its vertices
    (P2 reduced to P1); the Reynolds film: curved P2 triangles by default."""
    options = MeshOptions(2, 24)
    annulus = (None if annulus_order is None else
               annulus_mesh(R_I, R_O, MeshOptions(2, 24, order=annulus_order)))
    result = solve_film(WAVY, Fluid(0.03, 0.0, model), PRESSURES, 100.0, mesh_options=options,
                        annulus=annulus)
    assert result.cell_type == cell_type and result.cavitation_model == model
    vertices = annulus_mesh(R_I, R_O, MeshOptions(2, 24, order=1)).p.T
    if model == "jfo":
        np.testing.assert_allclose(result.points, vertices, rtol=0.0, atol=1e-15)
    assert result.unknowns == result.points.shape[0] == result.pressure.size


def test_the_reynolds_film_refuses_the_polar_grid():
    with pytest.raises(ParameterError, match="polar grid") as error:
        solve_film(FACE, Fluid(0.03, 0.0, "reynolds"), PRESSURES, 10.0,
                   annulus=polar_grid(R_I, R_O, MeshOptions(2, 12)))
    assert error.value.parameter == "annulus"
