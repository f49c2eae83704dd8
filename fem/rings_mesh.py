"""The meridian sections (r, z) of the two seal rings as one quadrilateral mesh, and the contact
strip's trace.

The rotating ring lies below the contact plane (−L_rot ≤ z ≤ 0), the stationary ring above it
(0 ≤ z ≤ L_stat). Each ring is a structured grid of rectangles on common radial grid lines, and
the two grids share their nodes on the contact strip r_i ≤ r ≤ r_o, z = 0, and nowhere else:
the temperature is one continuous field over the union, continuous across the strip (both faces
at the film temperature), while beyond the strip the faces are separate boundaries.

``StripTrace`` is the trace of the biquadratic (Q2) space on the strip: on each strip edge the
1D quadratic Lagrange polynomial through the edge's two vertex dofs and its midpoint dof. The
film's face flux and face temperature are handled on it exactly (a film's radial nodes need not
be mesh nodes).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.sparse import csr_matrix
from skfem import Basis, ElementQuad2, MeshQuad

#: Names of the two rings, in the order the mesh stores their cells.
RINGS = ("rotating", "stationary")


@dataclass(frozen=True, eq=False)
class RingsMesh:
    """The union of both ring sections. Coordinates (r, z) in m.

    mesh: the skfem MeshQuad of both rings. cells: ring name → its cell indices.
    strip_facets: the interior facets on the contact strip, by increasing r.
    convection_facets: ring name → its wetted boundary facets (outer cylinder; the face beyond
    the strip on the outer, high-pressure side). back_facets: ring name → the facets of its back
    (the end opposite the contact: z = −L_rot, z = L_stat).
    """

    mesh: MeshQuad
    cells: dict
    strip_facets: np.ndarray
    convection_facets: dict
    back_facets: dict

    def basis(self, element=None, ring: str | None = None) -> Basis:
        """A CellBasis of ``element`` (default scalar Q2) on one ring or, ring None, both."""
        element = ElementQuad2() if element is None else element
        if ring is None:
            return Basis(self.mesh, element, intorder=4)
        return Basis(self.mesh, element, intorder=4, elements=self.cells[ring])

    def ring_vertices(self, ring: str) -> np.ndarray:
        """Indices of the mesh vertices of one ring (sorted)."""
        return np.unique(self.mesh.t[:, self.cells[ring]])


def _divisions(start: float, stop: float, size: float) -> np.ndarray:
    """Points from start to stop (inclusive) at a spacing of at most ``size``, uniform."""
    count = max(1, math.ceil((stop - start) / size - 1e-9))
    return np.linspace(start, stop, count + 1)


def _grid_lines(breakpoints, size: float) -> np.ndarray:
    points = sorted(set(breakpoints))
    return np.unique(np.concatenate([_divisions(a, b, size) for a, b in zip(points, points[1:])]))


def rings_mesh(inner_radius: float, outer_radius: float, rotating, stationary,
               cells: int) -> RingsMesh:
    """The two rings meshed with ``cells`` equal cells across the contact strip r_i … r_o (m)
    and cells of at most the same size elsewhere. ``rotating``, ``stationary``: RingSection
    (validated by the caller, radii covering the strip)."""
    size = (outer_radius - inner_radius) / cells
    radial = _grid_lines([inner_radius, outer_radius, rotating.inner_radius,
                          rotating.outer_radius, stationary.inner_radius,
                          stationary.outer_radius], size)
    tolerance = 1e-9 * size
    points, quads, owner = [], [], []
    strip_node: dict[int, int] = {}   # radial grid line → the rotating face's node on it
    offset = 0
    for k, (section, axial) in enumerate((
            (rotating, _divisions(-rotating.length, 0.0, size)),
            (stationary, _divisions(0.0, stationary.length, size)))):
        lines = np.flatnonzero((radial >= section.inner_radius - tolerance)
                               & (radial <= section.outer_radius + tolerance))
        line, height = np.meshgrid(lines, axial, indexing="ij")
        index = np.arange(line.size).reshape(line.shape) + offset
        on_strip = ((np.abs(height) <= tolerance) & (radial[line] >= inner_radius - tolerance)
                    & (radial[line] <= outer_radius + tolerance))
        if k == 0:
            strip_node = dict(zip(line[on_strip], index[on_strip]))
        else:
            # the stationary face's strip nodes are the rotating face's: one field across
            index[on_strip] = [strip_node[i] for i in line[on_strip]]
        points.append(np.vstack([radial[line].ravel(), height.ravel()]))
        quads.append(np.vstack([index[:-1, :-1].ravel(), index[1:, :-1].ravel(),
                                index[1:, 1:].ravel(), index[:-1, 1:].ravel()]))
        owner.append(np.full(quads[-1].shape[1], k))
        offset += line.size
    points, quads = np.hstack(points), np.hstack(quads)
    used = np.unique(quads)
    renumber = np.zeros(offset, dtype=np.int64)
    renumber[used] = np.arange(used.size)
    mesh = MeshQuad(np.ascontiguousarray(points[:, used]), renumber[quads])
    owner = np.concatenate(owner)
    cells = {ring: np.flatnonzero(owner == k) for k, ring in enumerate(RINGS)}

    r_mid, z_mid = mesh.p[:, mesh.facets].mean(axis=1)
    first, second = mesh.f2t
    boundary = second < 0
    strip = np.flatnonzero(~boundary)
    strip = strip[(np.abs(z_mid[strip]) <= tolerance)]
    strip = strip[np.argsort(r_mid[strip])]
    if strip.size != cells_on_strip(radial, inner_radius, outer_radius, tolerance):
        raise AssertionError("the two ring meshes must share exactly the strip's edges")
    convection, back = {}, {}
    for k, (ring, section) in enumerate(zip(RINGS, (rotating, stationary))):
        own = boundary & (owner[first] == k)
        outer_cylinder = np.abs(r_mid - section.outer_radius) <= tolerance
        outer_face = (np.abs(z_mid) <= tolerance) & (r_mid > outer_radius)
        convection[ring] = np.flatnonzero(own & (outer_cylinder | outer_face))
        back_z = -section.length if ring == "rotating" else section.length
        back[ring] = np.flatnonzero(own & (np.abs(z_mid - back_z) <= tolerance))
    return RingsMesh(mesh, cells, strip, convection, back)


def cells_on_strip(radial, inner_radius, outer_radius, tolerance) -> int:
    """How many radial grid intervals lie on the strip."""
    inside = (radial >= inner_radius - tolerance) & (radial <= outer_radius + tolerance)
    return int(np.count_nonzero(inside)) - 1


class StripTrace:
    """The Q2 temperature's trace on the contact strip: on strip edge e = [a, b] with midpoint m,
    the quadratic through the dofs at a, m, b. ``radii`` holds the 2n + 1 trace nodes by
    increasing r, ``dofs`` their global dofs of ``basis``."""

    def __init__(self, rings: RingsMesh, basis: Basis):
        mesh, facets = rings.mesh, rings.strip_facets
        r_ends = mesh.p[0, mesh.facets[:, facets]]
        low = np.argmin(r_ends, axis=0)
        columns = np.arange(facets.size)
        start = mesh.facets[low, facets]
        stop = mesh.facets[1 - low, facets]
        self.edges = np.vstack([r_ends[low, columns], r_ends[1 - low, columns]])
        nodal, middle = basis.nodal_dofs[0], basis.facet_dofs[0]
        self.edge_dofs = np.vstack([nodal[start], middle[facets], nodal[stop]])
        self.radii = np.append(np.vstack([self.edges[0], self.edges.mean(axis=0)]).T.ravel(),
                               self.edges[1, -1])
        self.dofs = np.append(self.edge_dofs[:2].T.ravel(), self.edge_dofs[2, -1])
        self.size = basis.N

    def shape(self, radii: np.ndarray):
        """(edge index, 3 shape values) of the trace at ``radii`` (m, within the strip)."""
        a, b = self.edges
        edge = np.clip(np.searchsorted(b, radii), 0, b.size - 1)
        s = (radii - a[edge]) / (b[edge] - a[edge])
        return edge, np.vstack([(1 - s) * (1 - 2 * s), 4 * s * (1 - s), s * (2 * s - 1)])

    def evaluation(self, radii: np.ndarray) -> csr_matrix:
        """E (len(radii) × dofs, sparse): the trace at ``radii`` is E @ field."""
        edge, values = self.shape(radii)
        rows = np.tile(np.arange(radii.size), 3)
        return csr_matrix((values.ravel(), (rows, self.edge_dofs[:, edge].ravel())),
                          shape=(radii.size, self.size))

    def quadrature(self, breakpoints: np.ndarray = np.empty(0)):
        """Gauss points and weights (3 per piece) on the strip, pieces split at the trace's edges
        and at ``breakpoints``: exact for piecewise polynomials of degree ≤ 5 between those."""
        cuts = np.unique(np.concatenate([self.edges[0], self.edges[1, -1:], breakpoints]))
        nodes, weights = np.polynomial.legendre.leggauss(3)
        half = 0.5 * np.diff(cuts)
        centre = 0.5 * (cuts[1:] + cuts[:-1])
        points = (centre[:, None] + half[:, None] * nodes).ravel()
        return points, (half[:, None] * weights).ravel()
