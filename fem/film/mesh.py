"""The annulus mesh: structured, periodic in θ by construction, P1 or curved P2 triangles, or the
polar grid of quadrilaterals of the mass-conserving film.

Vertices sit on ``radial + 1`` circles at ``circumferential`` equally spaced angles; the last
column of cells connects back to the first, so there is no seam and no duplicated node. Each polar
cell is split along a diagonal whose direction alternates like a chessboard: with an even
``circumferential`` the mesh is then its own mirror image in the x axis, so reversing the rotation
mirrors the discrete field exactly.

For P2 the mesh is a scikit-fem ``MeshTri2`` whose edge midpoints are the images of the polar
midpoints, so boundary edges are arcs of the true circles (isoparametric geometry): a
straight-edged P2 annulus would cap the L2 error at second order.

``polar_grid`` keeps the same vertices as quadrilateral cells (``MeshQuad1``), each spanning one
radial and one circumferential step: with the vertex quadrature of ``fem.film.assembly.film_basis``
it is the finite-volume scheme of the mass-conserving film (no cell diagonal crosses the sliding
direction).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from skfem import MeshQuad1, MeshTri1, MeshTri2
from skfem.mesh import Mesh

from ..parameters import MeshOptions, check_radii

#: Blocks of at most this many nodes are not split further (measured at 1.5e5 nodes: 16 fills
#: 10 % less than 64 and factorises 1.5 times faster).
_DISSECTION_LEAF = 16


def _grid(inner_radius: float, outer_radius: float, options: MeshOptions):
    """Vertices (2, n) on ``radial + 1`` circles of ``circumferential`` angles (radius-major),
    their radii and angles, the circle and angle indices (j, k) of every polar cell, and its
    corners (``_polar_cells``)."""
    inner, outer = check_radii(inner_radius, outer_radius)
    n_r, n_theta = options.radial, options.circumferential
    ring = np.arange(n_theta)
    radius = np.repeat(np.linspace(inner, outer, n_r + 1), n_theta)
    angle = np.tile(2.0 * np.pi * ring / n_theta, n_r + 1)
    vertices = np.vstack((radius * np.cos(angle), radius * np.sin(angle)))
    j, k = np.meshgrid(np.arange(n_r), ring, indexing="ij")
    return vertices, radius, angle, (j, k), _polar_cells(n_r, n_theta)


def polar_grid(inner_radius: float, outer_radius: float, options: MeshOptions) -> MeshQuad1:
    """The structured annulus as ``MeshQuad1`` cells, one radial by one circumferential step
    each, with the vertices of ``annulus_mesh`` (m); corners counter-clockwise a, b, c, d."""
    vertices, _, _, _, corners = _grid(inner_radius, outer_radius, options)
    return MeshQuad1(vertices, corners)


def _polar_cells(radial: int, circumferential: int) -> np.ndarray:
    """The corners of every polar cell (j, k), circle-major, (4, cells): a at (j, k), b one
    step out, c one step out and on, d one step on (counter-clockwise a, b, c, d)."""
    j, k = np.meshgrid(np.arange(radial), np.arange(circumferential), indexing="ij")
    a = j * circumferential + k
    following = j * circumferential + (k + 1) % circumferential
    return np.vstack([corner.ravel() for corner in (a, a + circumferential,
                                                    following + circumferential, following)])


def polar_shape(mesh: Mesh) -> tuple[int, int] | None:
    """(radial, circumferential) if the cells of ``mesh`` are those of a polar grid
    (``polar_grid``: its numbering and corners, whatever the vertices' positions), else None:
    the node pairs that share a cell then follow from the two counts (``fem.film.pattern``)."""
    if not isinstance(mesh, MeshQuad1) or mesh.t.shape[1] == 0:
        return None
    circumferential = int(mesh.t[1, 0] - mesh.t[0, 0])
    if circumferential < 3 or mesh.nvertices % circumferential:
        return None
    radial = mesh.nvertices // circumferential - 1
    if radial < 1 or mesh.t.shape[1] != radial * circumferential:
        return None
    if not np.array_equal(mesh.t, _polar_cells(radial, circumferential)):
        return None
    return radial, circumferential


@lru_cache(maxsize=32)
def nested_dissection(options: MeshOptions) -> np.ndarray:
    """A fill-reducing elimination order of the interior nodes of the polar grid of ``options``
    (circles 1 … radial − 1, numbered circle by circle as in ``fem.film.assembly`` interior_dofs):
    positions into that numbering, for ``fem.film.jfo.solve_mass_conserving``.

    Geometric nested dissection (George 1973): a radial line of nodes cuts the ring open, then
    every block of the grid is split by the line of nodes across its longer side, both halves
    ordered first and the line last, down to blocks of at most ``_DISSECTION_LEAF`` nodes. On the
    grid's five- or nine-point graph the LU of a matrix in this order fills O(n log n) and costs
    O(n^1.5); the order is the grid's, so it is computed once per mesh (cached).
    """
    rows, columns = options.radial - 1, options.circumferential
    # the ring cut open at column 0, which goes last
    row, column = _dissected_block(rows, columns - 1)
    row = np.concatenate((row, np.arange(rows)))
    column = np.concatenate((column + 1, np.zeros(rows, dtype=int)))
    ordering = row * columns + column
    ordering.flags.writeable = False
    return ordering


#: A polar grid of at most this many radial cells is factorised in its folded band order
#: (``folded_band``) as a dense band (LAPACK), above in the nested dissection order by SuperLU.
#: Measured on the default face's final mixed matrices (one BLAS thread): 16 × 192 cells, the
#: band LU 1.4 ms against 5.6 ms, a solve 0.18 against 0.20 ms; 8 × 96, 0.28 against 1.4 ms;
#: 24 × 384, 16 against 32 ms with solves 1.3 times slower; 48 × 768, 70 against 137 ms but
#: solves 2.5–3 times slower (and the band's storage grows as radial² × circumferential).
BAND_RADIAL = 24


def elimination_order(options: MeshOptions) -> tuple[np.ndarray, bool]:
    """(an elimination order of the interior nodes of the polar grid of ``options``, whether
    it is a band order to factorise as a dense band): ``folded_band`` up to ``BAND_RADIAL``
    radial cells, else ``nested_dissection`` (``fem.film.jfo.solve_mass_conserving``)."""
    if options.radial <= BAND_RADIAL:
        return folded_band(options), True
    return nested_dissection(options), False


@lru_cache(maxsize=32)
def folded_band(options: MeshOptions) -> np.ndarray:
    """The interior nodes of the polar grid of ``options`` angle by angle, the ring folded
    (angles 0, C − 1, 1, C − 2, ...) so that neighbouring angles, the last and the first
    included, are at most two apart: the nine-point matrices have half-bandwidths of at most
    2 (radial − 1) + 1 in this order. Positions into the interior numbering (as
    ``nested_dissection``), cached."""
    rows, columns = options.radial - 1, options.circumferential
    half = np.arange((columns + 1) // 2)
    folded = np.column_stack((half, columns - 1 - half)).ravel()[:columns]
    ordering = (np.arange(rows)[None, :] * columns + folded[:, None]).ravel()
    ordering.flags.writeable = False
    return ordering


@lru_cache(maxsize=256)
def _dissected_block(height: int, width: int) -> tuple[np.ndarray, np.ndarray]:
    """(row, column) within a ``height`` x ``width`` block of the grid, in nested dissection
    order. Blocks of one shape recur at every level, so each shape is dissected once."""
    if height * width <= _DISSECTION_LEAF:
        row, column = np.meshgrid(np.arange(height), np.arange(width), indexing="ij")
        return row.ravel(), column.ravel()
    if width >= height:
        middle = width // 2
        first, second = _dissected_block(height, middle), _dissected_block(height,
                                                                          width - middle - 1)
        return (np.concatenate((first[0], second[0], np.arange(height))),
                np.concatenate((first[1], second[1] + middle + 1, np.full(height, middle))))
    middle = height // 2
    first, second = _dissected_block(middle, width), _dissected_block(height - middle - 1, width)
    return (np.concatenate((first[0], second[0] + middle + 1, np.full(width, middle))),
            np.concatenate((first[1], second[1], np.arange(width))))


def is_polar_grid(mesh: Mesh, inner_radius: float, outer_radius: float,
                  options: MeshOptions) -> bool:
    """Whether ``mesh`` is ``polar_grid(inner_radius, outer_radius, options)`` node for node and
    cell for cell (e.g. read back from the file ``fem.export`` wrote of it), vertices within
    1e-9 of the outer radius: its structure (``nested_dissection``) then holds."""
    if not isinstance(mesh, MeshQuad1):
        return False
    vertices, _, _, _, cells = _grid(inner_radius, outer_radius, options)
    return (mesh.p.shape == vertices.shape and mesh.t.shape == cells.shape
            and np.array_equal(mesh.t, cells)
            and np.allclose(mesh.p, vertices, rtol=0.0, atol=1e-9 * outer_radius))


def film_mesh(inner_radius: float, outer_radius: float, options: MeshOptions,
              mass_conserving: bool) -> Mesh:
    """The structured mesh a film is solved on: the polar grid for the mass-conserving film,
    the P1/P2 triangles of ``annulus_mesh`` otherwise (see ``fem.film.assembly.film_basis``)."""
    grid = polar_grid if mass_conserving else annulus_mesh
    return grid(inner_radius, outer_radius, options)


def annulus_mesh(inner_radius: float, outer_radius: float,
                 options: MeshOptions) -> MeshTri1 | MeshTri2:
    """Structured annulus inner_radius <= r <= outer_radius (m): ``MeshTri1`` for order 1,
    curved ``MeshTri2`` for order 2."""
    vertices, radius, angle, (j, k), corners = _grid(inner_radius, outer_radius, options)
    along_ac = ((j + k) % 2 == 0).ravel()
    a, b, c, d = corners
    triangles = np.hstack((
        np.where(along_ac, [a, b, c], [a, b, d]),
        np.where(along_ac, [a, c, d], [b, c, d]),
    ))
    linear = MeshTri1(vertices, triangles)
    if options.order == 1:
        return linear
    return _curved(linear, radius, angle)


def _curved(linear: MeshTri1, radius: np.ndarray, angle: np.ndarray) -> MeshTri2:
    """The P2 mesh of ``linear`` with every edge midpoint at the polar midpoint of its edge."""
    quadratic = MeshTri2.from_mesh(linear)
    first, second = linear.facets
    mid_radius = 0.5 * (radius[first] + radius[second])
    # the shorter way round, so the edge closing the ring does not average 0 and 2π
    turn = np.mod(angle[second] - angle[first] + np.pi, 2.0 * np.pi) - np.pi
    mid_angle = angle[first] + 0.5 * turn
    doflocs = quadratic.doflocs.copy()
    # MeshTri2 numbers the vertices first, then the edge nodes in facet order
    doflocs[:, :linear.nvertices] = linear.p
    doflocs[:, linear.nvertices:] = mid_radius * np.vstack((np.cos(mid_angle), np.sin(mid_angle)))
    return MeshTri2(doflocs, quadratic.t)


def boundary_circles(mesh: Mesh, inner_radius: float, outer_radius: float
                     ) -> tuple[np.ndarray, np.ndarray]:
    """Boundary facet indices on the inner and on the outer circle.

    Facets are told apart by the radius of their end vertices against the mid-radius, not by a
    test |r − r_i| < tol at facet midpoints: those of a polygonal circle lie inside it. A boundary
    vertex far from both circles means the mesh is not this face's annulus.
    """
    facets = mesh.boundary_facets()
    on_inner = _on_inner_circle(mesh.p, mesh.facets[:, facets], inner_radius, outer_radius)
    return facets[on_inner], facets[~on_inner]


def boundary_vertices(mesh: MeshQuad1, inner_radius: float, outer_radius: float
                      ) -> tuple[np.ndarray, np.ndarray]:
    """Vertex indices on the inner and on the outer circle of a quadrilateral mesh, as
    ``boundary_circles`` tells its facets apart, with the same check: from the cell edges that
    only one cell has (on a polar grid, ``polar_shape``, its first and last circle), without
    scikit-fem's facet structures (cheap on a large polar grid)."""
    shape = polar_shape(mesh)
    if shape is not None:  # the first and the last circle of a polar grid, edge by edge
        radial, circumferential = shape
        ring = np.arange(circumferential)
        edges = np.hstack([np.vstack((circle * circumferential + ring,
                                      circle * circumferential + (ring + 1) % circumferential))
                           for circle in (0, radial)])
    else:
        corners = mesh.t
        ends = np.sort(np.stack((corners, np.roll(corners, -1, axis=0))), axis=0).reshape(2, -1)
        keys, count = distinct(ends[0].astype(np.int64) * mesh.nvertices + ends[1],
                               counts=True)
        edges = np.vstack(np.divmod(keys[count == 1], mesh.nvertices))
    on_inner = _on_inner_circle(mesh.p, edges, inner_radius, outer_radius)
    return distinct(edges[:, on_inner].ravel()), distinct(edges[:, ~on_inner].ravel())


def distinct(keys: np.ndarray, counts: bool = False):
    """The sorted distinct values of an integer array (and how often each occurs): np.unique by
    a sort, which for int64 keys is many times faster than the hash table np.unique uses."""
    ordered = np.sort(keys, axis=None)
    first = np.concatenate(([True], ordered[1:] != ordered[:-1])) if ordered.size else (
        np.zeros(0, dtype=bool))
    values = ordered[first]
    if not counts:
        return values
    return values, np.diff(np.append(np.flatnonzero(first), ordered.size))


def _on_inner_circle(points: np.ndarray, edges: np.ndarray, inner_radius: float,
                     outer_radius: float) -> np.ndarray:
    """Per boundary edge (its end vertices, (2, edges)), whether it lies on the inner circle;
    ValueError if an end vertex lies on neither circle."""
    ends = points[:, edges]
    vertex_radius = np.hypot(ends[0], ends[1])
    width = outer_radius - inner_radius
    off_circle = np.minimum(abs(vertex_radius - inner_radius), abs(vertex_radius - outer_radius))
    worst = np.unravel_index(np.argmax(off_circle), off_circle.shape)
    if off_circle[worst] > 1e-6 * width:
        raise ValueError(
            f"annulus: boundary vertex at r = {vertex_radius[worst]:.9g} m lies on neither "
            f"circle r = {inner_radius:.9g} m nor r = {outer_radius:.9g} m: the mesh does not "
            f"fit the face")
    return vertex_radius.mean(axis=0) < 0.5 * (inner_radius + outer_radius)


def interpolate_on_grid(vertex_values: np.ndarray, inner_radius: float, outer_radius: float,
                        options: MeshOptions, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Values given at the vertices of ``annulus_mesh(inner_radius, outer_radius, options)``,
    interpolated bilinearly in (r, θ) — periodic in θ — at the points (x, y) in m."""
    n_r, n_theta = options.radial, options.circumferential
    s = np.clip((np.hypot(x, y) - inner_radius) / (outer_radius - inner_radius) * n_r, 0.0, n_r)
    t = np.mod(np.arctan2(y, x), 2.0 * np.pi) / (2.0 * np.pi) * n_theta
    j = np.minimum(np.floor(s).astype(int), n_r - 1)
    k = np.floor(t).astype(int) % n_theta
    s, t = s - j, t - np.floor(t)
    grid = vertex_values.reshape(n_r + 1, n_theta)
    k_next = (k + 1) % n_theta
    return ((1 - s) * ((1 - t) * grid[j, k] + t * grid[j, k_next])
            + s * ((1 - t) * grid[j + 1, k] + t * grid[j + 1, k_next]))
