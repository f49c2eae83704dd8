"""The structured annulus: periodic without a seam, curved P2 geometry, boundary circles."""

import math

import numpy as np
import pytest
from skfem import Basis, ElementTriP1, ElementTriP2, MeshTri1, MeshTri2, Functional

from fem import BoundaryPressures, FaceGeometry, Fluid, MeshOptions, solve_film
from fem.mesh import annulus_mesh, boundary_circles, interpolate_on_grid

R_I, R_O = 0.0315, 0.0375


@Functional
def one(w):
    return 1.0 + 0.0 * w.x[0]


def _area(mesh):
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
    assert _area(mesh) == pytest.approx(polygon, rel=1e-12)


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


FACE = FaceGeometry(R_I, R_O, 3.43e-6, coning=1.5e-4)
FLUID = Fluid(viscosity=0.03, cavitation_pressure=None)
PRESSURES = BoundaryPressures(1e5, 5e5)


@pytest.mark.parametrize("mesh_order, options, cell_type", [
    (2, None, "triangle6"), (1, None, "triangle"),
    (1, MeshOptions(order=2), "triangle6"), (2, MeshOptions(order=1), "triangle"),
])
def test_element_order_follows_the_mesh_unless_the_options_say_otherwise(mesh_order, options,
                                                                         cell_type):
    annulus = annulus_mesh(R_I, R_O, MeshOptions(2, 12, order=mesh_order))
    result = solve_film(FACE, FLUID, PRESSURES, 10.0, mesh=options, annulus=annulus)
    assert result.cell_type == cell_type
    assert result.cells.shape[1] == (6 if cell_type == "triangle6" else 3)
    assert result.unknowns == result.points.shape[0] == result.pressure.size
