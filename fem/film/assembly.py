"""The discrete Reynolds system on one mesh: basis, coefficients at the quadrature points, and the
assembled operator and right-hand sides (full size, Dirichlet nodes included)."""

from __future__ import annotations

import weakref
from dataclasses import dataclass
from functools import cached_property
from typing import Callable

import numpy as np
from scipy.sparse import csr_matrix
from skfem import Basis, ElementQuad1, ElementTriP1, ElementTriP2, MeshQuad1, asm
from skfem.element import DiscreteField
from skfem.mapping import MappingIsoparametric
from skfem.mesh import Mesh

from ..parameters import FaceGeometry, Fluid, ParameterError
from . import forms
from .mesh import boundary_circles, boundary_vertices
from .pattern import Pattern
from .roughness import FlowFactors, factors_of
from .thickness import film_thickness

ELEMENTS = {1: ElementTriP1, 2: ElementTriP2}

#: μ(x, y) in Pa s at points (m) of the face: the film's viscosity as a field (e.g. following the
#: face temperature); None in the functions that take one means ``fluid.viscosity`` everywhere.
ViscosityField = Callable[[np.ndarray, np.ndarray], np.ndarray]
#: δh(x, y) in m at points (m) of the face, added to the gap of the face geometry: a thermal
#: deformation of the rings, a tilt of a face.
GapChange = Callable[[np.ndarray, np.ndarray], np.ndarray]


@dataclass(frozen=True, eq=False)
class ReynoldsSystem:
    """The Reynolds equation assembled on a basis, for one face, fluid and speed.

    operator: ∫ h³/(12μ) ∇φ_j·∇φ_i dA, m³/(Pa s). rhs: ∫ (h/2) U·∇φ_i dA − ḣ ∫ φ_i dA, m³/s.
    area: ∫ φ_i dA, m² (the squeeze source per unit ḣ and the load per unit nodal pressure).
    film_thickness: h at the quadrature points, m; sliding_velocity: U = ω(−y, x) there, m/s;
    viscosity: μ there, Pa s: the one place every term that has μ (conductance, shear, the
    stiffness's ∂k/∂h) reads it.
    inner_dofs / outer_dofs: nodes on the circles r_i / r_o; interior_dofs: the rest.
    flow: the average flow model's terms at the quadrature points (`RoughFilm`) of rough faces
    (``face.roughness``); None: the smooth film, whose terms are h itself.
    """

    basis: Basis
    operator: csr_matrix
    rhs: np.ndarray
    area: np.ndarray
    film_thickness: np.ndarray
    sliding_velocity: np.ndarray
    viscosity: np.ndarray
    inner_dofs: np.ndarray
    outer_dofs: np.ndarray
    interior_dofs: np.ndarray
    flow: RoughFilm | None = None

    @property
    def transport_gap(self) -> np.ndarray:
        """The gap the sliding face drags the liquid through, m: h, or h̄_T + σ φ_s."""
        return self.film_thickness if self.flow is None else self.flow.transport_gap

    @property
    def mean_viscosity(self) -> float:
        """The area-weighted mean of μ over the face, Pa s."""
        weights = self.basis.dx
        return float(np.sum(self.viscosity * weights) / np.sum(weights))


@dataclass(frozen=True, eq=False)
class RoughFilm:
    """The average flow model's terms at the quadrature points (``fem.film.roughness``):
    ``roughness`` (the faces' `Roughness`), ``factors`` (`FlowFactors` of the nominal gap),
    and from them the conductance's derivative
    along h, d(φ_p h³)/dh /(12μ) (m²/(Pa s)), the transport gap h̄_T + σ φ_s and its derivative
    φ_c + σ φ_s′ (m, 1): what the stiffness, the damping and the impedance linearise."""

    roughness: object
    factors: FlowFactors
    conductance: np.ndarray
    conductance_slope: np.ndarray
    transport_gap: np.ndarray
    transport_slope: np.ndarray

    @classmethod
    def of(cls, roughness, gap: np.ndarray, viscosity: np.ndarray, x: np.ndarray,
           y: np.ndarray) -> RoughFilm:
        factors = factors_of(roughness, gap)
        scale = gap**3 / (12.0 * viscosity)
        dragged = factors.mean_gap + roughness.rms * factors.shear
        dragged_slope = factors.contact + roughness.rms * factors.shear_slope
        if roughness.orientation == 1.0:  # φ_r = φ_θ: the tensor is a scalar, and costs one
            return cls(roughness, factors, factors.radial * scale,
                       (factors.radial_slope * gap + 3.0 * factors.radial) * gap**2
                       / (12.0 * viscosity), dragged, dragged_slope)
        radius = np.hypot(x, y)
        radial, circumferential = np.array([x, y]) / radius, np.array([-y, x]) / radius
        along_r = radial[:, None] * radial[None, :]
        along_theta = circumferential[:, None] * circumferential[None, :]
        conductance = scale * (factors.radial * along_r + factors.circumferential * along_theta)
        slope = ((factors.radial_slope * gap + 3.0 * factors.radial) * along_r
                 + (factors.circumferential_slope * gap + 3.0 * factors.circumferential)
                 * along_theta) * gap**2 / (12.0 * viscosity)
        return cls(roughness, factors, conductance, slope, dragged, dragged_slope)


#: The vertex (trapezoidal) rule on the reference square: each cell corner, weight 1/4.
VERTEX_QUADRATURE = (np.array([[0.0, 1.0, 1.0, 0.0], [0.0, 0.0, 1.0, 1.0]]), np.full(4, 0.25))


def film_basis(mesh: Mesh, order: int = 1) -> Basis:
    """The basis of the film on ``mesh``.

    Triangles: Lagrange P1/P2 (``order``) on the mesh's own, possibly curved, geometry, with a
    quadrature of degree 2·order, which keeps the optimal convergence order with the smooth
    coefficient h³.

    The quadrilaterals of the polar grid (``fem.film.mesh.polar_grid``): Q1 with the vertex rule,
    which turns every form into the conservative finite-volume scheme of the grid: the Reynolds
    operator has the five-point stencil for any cell aspect ratio (up to diagonal couplings of
    order Δθ of the largest entry, from the cells' trapezoid shape where h varies across them:
    measured below 1e-3), and the Couette transport of the mass-conserving film couples only the
    neighbours on one circle (below 1e-13 across circles), so its upwinding adds no diffusion
    across the sliding direction. (P1 triangles have a diagonal in
    every cell; their upwinded transport diffuses the film content radially and converges only
    as the radial cell size: 9 % too much load on the default face at 32 × 384 cells.) Integrals
    are trapezoidal: second order. The diagonal couplings are kept: on the default face at
    1600 r/min they are 3e-6 (48 × 768 cells) and 7e-7 (96 × 1536) of the largest entry, and
    dropping them (into the diagonal, rows still summing to zero) changes the discrete problem —
    the load by 3e-6 and 7e-7, the pressure by up to 4e2 and 1e2 Pa, far above the solver's
    tolerance though below the discretisation error — while the LU of the five-point matrix
    fills 9 % less and factorises no faster (measured). The polar grid's forms are summed cell
    by cell by ``QuadCells``.
    """
    if isinstance(mesh, MeshQuad1):
        return Basis(mesh, ElementQuad1(), quadrature=VERTEX_QUADRATURE,
                     mapping=_OnceInvertedMapping(mesh, ElementQuad1(), mesh.bndelem))
    return Basis(mesh, ELEMENTS[order](), intorder=2 * order)


class _OnceInvertedMapping(MappingIsoparametric):
    """scikit-fem's isoparametric mapping with the inverse Jacobian at the last points asked
    for kept: a basis asks for it once per basis function at the same points (four times on a
    quadrilateral), which was half of building the basis of a large polar grid (measured)."""

    _kept = None

    def invDF(self, X, tind=None):
        key = (X.shape, X.tobytes(), None if tind is None else np.asarray(tind).tobytes())
        if self._kept is None or self._kept[0] != key:
            self._kept = (key, super().invDF(X, tind))
        return self._kept[1]


def assemble_reynolds(face: FaceGeometry, fluid: Fluid, speed: float, basis: Basis,
                      squeeze_rate: float = 0.0,
                      viscosity: ViscosityField | None = None,
                      gap_change: GapChange | None = None) -> ReynoldsSystem:
    """Assemble the Reynolds operator and sources on ``basis`` at angular speed ``speed`` (rad/s)
    and a uniform rate of change of the gap ``squeeze_rate`` ḣ (m/s), with the film's
    ``viscosity`` field (None: ``fluid.viscosity`` everywhere) and the gap of ``face`` plus
    ``gap_change`` (None: the face's own gap). ParameterError ``gap_change`` if the gap closes
    at a quadrature point."""
    x, y = np.asarray(basis.global_coordinates())
    gap = film_thickness(face, x, y)
    if gap_change is not None:
        gap = gap + np.broadcast_to(np.asarray(gap_change(x, y), dtype=float), gap.shape)
        if not np.all(np.isfinite(gap) & (gap > 0.0)):
            raise ParameterError("gap_change", float(np.min(gap)),
                                 "gap_change: the gap with its change must stay open, got a "
                                 f"smallest gap of {float(np.min(gap))!r} m")
    mu = viscosity_at(fluid, viscosity, x, y)
    velocity = speed * np.array([-y, x])
    conductance = gap ** 3 / (12.0 * mu)
    flow = RoughFilm.of(face.roughness, gap, mu, x, y) if face.roughness.rough else None
    # rough faces: the conductance tensor, the mean flow h̄_T + σ φ_s dragged, the mean gap's
    # rate φ_c ḣ
    dragged, squeezed = gap, np.ones_like(gap)
    if flow is not None:
        conductance = flow.conductance
        dragged, squeezed = flow.transport_gap, flow.factors.contact
    if isinstance(basis.elem, ElementQuad1):
        cells = QuadCells.of(basis)
        inner_dofs, outer_dofs = cells.boundary(face.inner_radius, face.outer_radius)
        operator = cells.stiffness(conductance)
        area = cells.area
        couette = cells.load(0.5 * dragged * velocity)
        squeeze = area if flow is None else cells.load(squeezed, values=True)
    else:
        inner_facets, outer_facets = boundary_circles(basis.mesh, face.inner_radius,
                                                      face.outer_radius)
        inner_dofs = basis.get_dofs(inner_facets).all()
        outer_dofs = basis.get_dofs(outer_facets).all()
        operator = asm(forms.film_conductance if conductance.ndim == 2
                       else forms.film_conductance_tensor, basis, conductance=conductance).tocsr()
        area = nodal_area(basis)
        couette = asm(forms.couette_flow, basis, film_thickness=dragged, sliding_velocity=velocity)
        squeeze = area if flow is None else asm(forms.weighted_source, basis, weight=squeezed)
    interior = np.ones(basis.N, dtype=bool)
    interior[inner_dofs] = interior[outer_dofs] = False
    return ReynoldsSystem(
        basis=basis,
        operator=operator,
        rhs=couette - squeeze_rate * squeeze,
        area=area,
        film_thickness=gap,
        sliding_velocity=velocity,
        viscosity=mu,
        inner_dofs=inner_dofs,
        outer_dofs=outer_dofs,
        interior_dofs=np.flatnonzero(interior),
        flow=flow,
    )


class QuadCells:
    """The forms of the film on the polar grid's Q1 basis (``film_basis``: vertex rule) summed
    cell by cell with numpy, the same sums as scikit-fem's ``asm`` of ``fem.film.forms``: what that
    needs beyond the quadrature data (where each cell's 4 × 4 entries land in the CSR pattern of
    the node pairs that share a cell, the nodes on the circles) is built once per basis
    (``QuadCells.of``), so an assembly costs a few array operations (the thermal film assembles
    tens of times per speed).
    """

    _of_basis: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()

    def __init__(self, basis: Basis):
        self.basis = basis
        self.pattern = Pattern.of(basis)
        self._position = self.pattern.cell_positions(basis.element_dofs).ravel()
        self._gradients = np.array([field[0].grad for field in basis.basis])
        self._values = np.array([np.asarray(field[0]) for field in basis.basis])
        self._boundary = {}

    @classmethod
    def of(cls, basis: Basis) -> QuadCells:
        """The cells of ``basis``, built on first use and kept as long as the basis."""
        cells = cls._of_basis.get(basis)
        if cells is None:
            cells = cls._of_basis[basis] = cls(basis)
        return cells

    def boundary(self, inner_radius: float, outer_radius: float):
        """The nodes on the inner and on the outer circle (``fem.film.mesh.boundary_vertices``)."""
        key = (inner_radius, outer_radius)
        if key not in self._boundary:
            vertices = boundary_vertices(self.basis.mesh, inner_radius, outer_radius)
            self._boundary[key] = tuple(self.basis.nodal_dofs[0][side] for side in vertices)
        return self._boundary[key]

    @cached_property
    def area(self) -> np.ndarray:
        """∫ φ_i dA per node, m² (``forms.unit_source``)."""
        area = self.load(np.ones_like(self.basis.dx), values=True)
        area.flags.writeable = False
        return area

    def nodal(self, at_points: np.ndarray) -> np.ndarray:
        """The nodal values of a continuous field given at the quadrature points (cells,
        points): with the vertex rule the points of a cell are its corners."""
        values = np.empty(self.basis.N)
        values[self.basis.element_dofs.T] = at_points
        return values

    def matrix(self, local: np.ndarray) -> csr_matrix:
        """Σ over cells of the cell matrices ``local`` (4, 4, cells): (test, trial, cell)."""
        return self.pattern.matrix(np.bincount(self._position, local.reshape(-1),
                                               self.pattern.nnz))

    # einsum's plain loops: its optimised paths (transposes and batched products) cost two to
    # three times more at the default mesh's 3 072 cells (measured)
    def stiffness(self, conductance: np.ndarray) -> csr_matrix:
        """∫ k ∇φ_j·∇φ_i dA with k at the quadrature points (``forms.film_conductance``), or
        ∫ ∇φ_i·K ∇φ_j dA with a tensor K (2, 2, cells, points) (``film_conductance_tensor``)."""
        if conductance.ndim == 4:
            return self.matrix(np.einsum("ideq,dfeq,jfeq->ije", self._gradients,
                                         conductance * self.basis.dx, self._gradients))
        return self.matrix(np.einsum("ideq,jdeq,eq->ije", self._gradients, self._gradients,
                                     conductance * self.basis.dx))

    def stiffness_action(self, conductance: np.ndarray, values: np.ndarray) -> np.ndarray:
        """``stiffness(conductance) @ values`` without the matrix: ∫ k ∇v·∇φ_i dA, v the field
        of the nodal ``values``; for conductances stacked (k, cells, points), one row each; with
        tensors (2, 2, cells, points), or stacked (k, 2, 2, cells, points), ∫ ∇φ_i·K ∇v dA."""
        gradient = self.interpolate(values).grad
        if conductance.ndim in (4, 5):
            parts = conductance if conductance.ndim == 5 else conductance[None]
            rows = np.array([self._summed(np.einsum("ideq,dfeq,feq->ie", self._gradients,
                                                    part * self.basis.dx, gradient))
                             for part in parts])
            return rows if conductance.ndim == 5 else rows[0]
        tested = np.einsum("ideq,deq->ieq", self._gradients, gradient)
        if conductance.ndim == 2:
            return self._summed((tested * (conductance * self.basis.dx)).sum(axis=2))
        return np.array([self._summed((tested * (part * self.basis.dx)).sum(axis=2))
                         for part in conductance])

    def interpolate(self, values: np.ndarray) -> DiscreteField:
        """The field of the nodal ``values`` and its gradient at the quadrature points
        (``Basis.interpolate``)."""
        corners = values[self.basis.element_dofs]
        return DiscreteField(np.einsum("jeq,je->eq", self._values, corners),
                             np.einsum("jdeq,je->deq", self._gradients, corners))

    def transport(self, flux: np.ndarray) -> csr_matrix:
        """∫ φ_j w·∇φ_i dA with the flux w (2, cells, points) at the quadrature points
        (``forms.content_transport``, w = (h/2) U)."""
        return self.matrix(np.einsum("ieq,jeq,eq->ije", self._along(flux), self._values,
                                     self.basis.dx))

    def load(self, field: np.ndarray, values: bool = False) -> np.ndarray:
        """∫ w·∇φ_i dA for a vector field w (2, cells, points) (``forms.couette_flow``), or with
        ``values`` ∫ w φ_i dA for a scalar w (``forms.unit_source``: w = 1)."""
        tested = self._values * field if values else self._along(field)
        return self._summed((tested * self.basis.dx).sum(axis=2))

    def _summed(self, local: np.ndarray) -> np.ndarray:
        """Σ over cells of the cell vectors ``local`` (4, cells), per node."""
        return np.bincount(self.basis.element_dofs.ravel(), local.ravel(), self.basis.N)

    def _along(self, field: np.ndarray) -> np.ndarray:
        """w·∇φ_i at the quadrature points, (4, cells, points)."""
        return np.einsum("ideq,deq->ieq", self._gradients, field)


def conductance_action(basis: Basis, conductance: np.ndarray, pressure: np.ndarray
                       ) -> np.ndarray:
    """∫ k ∇p·∇φ_i dA per node i, with k at the quadrature points and p at the nodes
    (``forms.conductance_action``; on the polar grid by ``QuadCells``); for conductances
    stacked (k, cells, points), one row each (the gradient of p interpolated once); a tensor K
    (2, 2, cells, points) or stacked tensors: ∫ ∇φ_i·K ∇p dA."""
    if isinstance(basis.elem, ElementQuad1):
        return QuadCells.of(basis).stiffness_action(conductance, pressure)
    if np.ndim(conductance) in (3, 5):
        return np.array([conductance_action(basis, part, pressure) for part in conductance])
    if np.ndim(conductance) == 4:
        return asm(forms.conductance_tensor_action, basis, pressure=interpolate(basis, pressure),
                   conductance=conductance)
    return asm(forms.conductance_action, basis, pressure=pressure, conductance=conductance)


def interpolate(basis: Basis, values: np.ndarray) -> DiscreteField:
    """The field of the nodal ``values`` (and its gradient) at the quadrature points of
    ``basis``, for a form's coefficients (on the polar grid by ``QuadCells``)."""
    if isinstance(basis.elem, ElementQuad1):
        return QuadCells.of(basis).interpolate(values)
    return basis.interpolate(values)


def nodal_area(basis: Basis) -> np.ndarray:
    """∫ φ_i dA per node of ``basis``, m² (``forms.unit_source``; on the polar grid kept by
    ``QuadCells``)."""
    if isinstance(basis.elem, ElementQuad1):
        return QuadCells.of(basis).area
    return asm(forms.unit_source, basis)


def viscosity_at(fluid: Fluid, viscosity: ViscosityField | None, x: np.ndarray,
                 y: np.ndarray) -> np.ndarray:
    """μ (Pa s) at the points (x, y) (m): ``fluid.viscosity`` if ``viscosity`` is None, else the
    field's values, which must be finite and positive (ParameterError naming ``viscosity``)."""
    if viscosity is None:
        return np.full(np.shape(x), fluid.viscosity)
    mu = np.broadcast_to(np.asarray(viscosity(x, y), dtype=float), np.shape(x))
    if not np.all(np.isfinite(mu) & (mu > 0.0)):
        raise ParameterError("viscosity", float(np.min(mu)),
                             "viscosity: the film's field must be finite and positive, got a "
                             f"smallest value of {float(np.min(mu))!r} Pa s")
    return mu
