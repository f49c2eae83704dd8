"""The meridian sections (r, z) of the two seal rings as one quadrilateral mesh, and the contact
strip's trace.

The rotating ring lies below the contact plane (−L_rot ≤ z ≤ 0), the stationary ring above it
(0 ≤ z ≤ L_stat). Each ring is a structured grid of rectangles on common radial grid lines, and
the two grids share their nodes on the contact strip r_i ≤ r ≤ r_o, z = 0, and nowhere else:
the temperature is one continuous field over the union, continuous across the strip (both faces
at the film temperature), while beyond the strip the faces are separate boundaries.

Where the strip ends, at r_i and r_o, the two sections meet in re-entrant corners (T ~ ρ^0.52):
the grid lines are halved ``corner_levels`` times towards them (in r on both sides of r_i and r_o,
in z on both sides of the contact plane), which takes the error of a uniform mesh's first order
down by about an order of magnitude at a doubling of the nodes.

On a straight edge the biquadratic (Q2) space's trace is the 1D quadratic Lagrange polynomial
through the edge's two vertex dofs and its midpoint dof: boundary integrals are done on it exactly
(``edge_integrals``: no inversion of the cell mapping, which skfem's FacetBasis does by a Newton
iteration that cannot reach its tolerance on cells much smaller than their distance from the
axis). ``StripTrace`` is that trace on the contact strip: the film's face flux and face
temperature are handled on it exactly (a film's radial nodes need not be mesh nodes).
``back_substitution`` is the solve with a SuperLU factor both ring problems use.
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
    convection_facets: ring name → its wetted boundary facets (the cylinder and the face beyond
    the strip on the high-pressure side: outer, or inner for a seal pressurised at its bore).
    back_facets: ring name → the facets of its back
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


def _grid_lines(breakpoints, size: float, corners, levels: int) -> np.ndarray:
    """Grid lines through ``breakpoints`` at a spacing of at most ``size``, uniform between
    them, plus lines at ``size`` / 2^k (k = 1 … levels) on both sides of each corner."""
    points = sorted(set(breakpoints))
    lines = [np.linspace(a, b, max(1, math.ceil((b - a) / size - 1e-9)) + 1)
             for a, b in zip(points, points[1:])]
    lines = np.unique(np.concatenate(lines))
    smallest = size / 2 ** levels
    for offset in size / 2.0 ** np.arange(1, levels + 1):
        for line in np.concatenate([np.asarray(corners) - offset, np.asarray(corners) + offset]):
            if lines[0] < line < lines[-1] and np.min(np.abs(lines - line)) > 0.5 * smallest:
                lines = np.sort(np.append(lines, line))
    return lines


def rings_mesh(inner_radius: float, outer_radius: float, rotating, stationary, cells: int,
               corner_levels: int, wetted: str = "outer") -> RingsMesh:
    """The two rings meshed with ``cells`` equal cells across the contact strip r_i … r_o (m),
    cells of at most the same size elsewhere, halved ``corner_levels`` times towards the strip's
    ends. ``rotating``, ``stationary``: RingSection (validated by the caller, covering the
    strip). ``wetted``: the side the sealed liquid is on, ``"outer"`` or ``"inner"`` (bore)."""
    size = (outer_radius - inner_radius) / cells
    radial = _grid_lines([inner_radius, outer_radius, rotating.inner_radius,
                          rotating.outer_radius, stationary.inner_radius,
                          stationary.outer_radius], size, [inner_radius, outer_radius],
                         corner_levels)
    tolerance = 1e-9 * size / 2 ** corner_levels
    points, quads, owner = [], [], []
    strip_node: dict[int, int] = {}   # radial grid line → the rotating face's node on it
    offset = 0
    for k, (section, axial) in enumerate((
            (rotating, _grid_lines([-rotating.length, 0.0], size, [0.0], corner_levels)),
            (stationary, _grid_lines([0.0, stationary.length], size, [0.0], corner_levels)))):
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
    on_strip = (radial >= inner_radius - tolerance) & (radial <= outer_radius + tolerance)
    assert strip.size == np.count_nonzero(on_strip) - 1, "the rings share exactly the strip"
    convection, back = {}, {}
    for k, (ring, section) in enumerate(zip(RINGS, (rotating, stationary))):
        own = boundary & (owner[first] == k)
        if wetted == "outer":
            cylinder = np.abs(r_mid - section.outer_radius) <= tolerance
            face = (np.abs(z_mid) <= tolerance) & (r_mid > outer_radius)
        else:
            cylinder = np.abs(r_mid - section.inner_radius) <= tolerance
            face = (np.abs(z_mid) <= tolerance) & (r_mid < inner_radius)
        convection[ring] = np.flatnonzero(own & (cylinder | face))
        back_z = -section.length if ring == "rotating" else section.length
        back[ring] = np.flatnonzero(own & (np.abs(z_mid - back_z) <= tolerance))
    return RingsMesh(mesh, cells, strip, convection, back)


def _edge_shapes(s: np.ndarray) -> np.ndarray:
    """(3, points): the quadratic Lagrange shapes at s ∈ [0, 1] of an edge's start vertex,
    midpoint and stop vertex."""
    return np.vstack([(1 - s) * (1 - 2 * s), 4 * s * (1 - s), s * (2 * s - 1)])


def _edge_dofs(mesh: MeshQuad, basis: Basis, facets: np.ndarray):
    """(dofs (3, edges): start vertex, midpoint, stop vertex; their vertex coordinates (2, 2,
    edges): start, stop)."""
    start, stop = mesh.facets[:, facets]
    dofs = np.vstack([basis.nodal_dofs[0, start], basis.facet_dofs[0, facets],
                      basis.nodal_dofs[0, stop]])
    return dofs, np.stack([mesh.p[:, start], mesh.p[:, stop]])


#: 3-point Gauss on [0, 1]: exact to degree 5 (two quadratic traces and the weight r)
GAUSS_POINTS = 0.5 * (1.0 + np.polynomial.legendre.leggauss(3)[0])
GAUSS_WEIGHTS = 0.5 * np.polynomial.legendre.leggauss(3)[1]


def edge_integrals(mesh: MeshQuad, basis: Basis, facets: np.ndarray):
    """(M, w) over the straight edges ``facets`` of ``mesh`` (coordinates (r, z)): M_ij =
    ∫ ψ_i ψ_j r ds (sparse, dofs × dofs) and w_i = ∫ ψ_i r ds (dofs) of the Q2 ``basis``,
    exactly (2π left out)."""
    dofs, (start, stop) = _edge_dofs(mesh, basis, facets)
    length = np.hypot(*(stop - start))
    shapes = _edge_shapes(GAUSS_POINTS)                               # (3, points)
    radius = start[0][:, None] + (stop[0] - start[0])[:, None] * GAUSS_POINTS   # (edges, points)
    weight = length[:, None] * GAUSS_WEIGHTS * radius                 # (edges, points)
    local = np.einsum("ep,ip,jp->eij", weight, shapes, shapes)
    rows = np.repeat(dofs.T, 3, axis=1).ravel()
    columns = np.tile(dofs.T, (1, 3)).ravel()
    mass = csr_matrix((local.ravel(), (rows, columns)), shape=(basis.N, basis.N))
    return mass, np.bincount(dofs.T.ravel(), weights=(weight @ shapes.T).ravel(),
                             minlength=basis.N)


class StripTrace:
    """The Q2 temperature's trace on the contact strip: on strip edge e = [a, b] with midpoint m,
    the quadratic through the dofs at a, m, b. ``radii`` holds the 2n + 1 trace nodes by
    increasing r, ``dofs`` their global dofs of ``basis``."""

    def __init__(self, rings: RingsMesh, basis: Basis):
        dofs, (start, stop) = _edge_dofs(rings.mesh, basis, rings.strip_facets)
        flip = start[0] > stop[0]
        dofs[:, flip] = dofs[::-1, flip]
        self.edges = np.vstack([np.where(flip, stop[0], start[0]),
                                np.where(flip, start[0], stop[0])])
        self.edge_dofs = dofs
        self.radii = np.append(np.vstack([self.edges[0], self.edges.mean(axis=0)]).T.ravel(),
                               self.edges[1, -1])
        self.dofs = np.append(self.edge_dofs[:2].T.ravel(), self.edge_dofs[2, -1])
        self.size = basis.N

    def shape(self, radii: np.ndarray):
        """(edge index, 3 shape values) of the trace at ``radii`` (m, within the strip)."""
        a, b = self.edges
        edge = np.clip(np.searchsorted(b, radii), 0, b.size - 1)
        return edge, _edge_shapes((radii - a[edge]) / (b[edge] - a[edge]))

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
        width = np.diff(cuts)
        points = (cuts[:-1, None] + width[:, None] * GAUSS_POINTS).ravel()
        return points, (width[:, None] * GAUSS_WEIGHTS).ravel()


def back_substitution(factor, load: np.ndarray) -> np.ndarray:
    """factor⁻¹ load, column by column: SuperLU's many-column solve was measured 2–4× slower
    than its single-column solves in a loop (scipy 1.17, 2 busy cores)."""
    load = np.asarray(load, dtype=float)
    if load.ndim == 1:
        return factor.solve(load)
    return np.column_stack([factor.solve(np.ascontiguousarray(column)) for column in load.T])
