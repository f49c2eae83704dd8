"""The discrete Reynolds system on one mesh: basis, coefficients at the quadrature points, and the
assembled operator and right-hand sides (full size, Dirichlet nodes included)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np
from scipy.sparse import csr_matrix
from skfem import Basis, ElementQuad1, ElementTriP1, ElementTriP2, MeshQuad1, asm
from skfem.mesh import Mesh

from . import forms
from .mesh import boundary_circles
from .parameters import FaceGeometry, Fluid, ParameterError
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

    @property
    def mean_viscosity(self) -> float:
        """The area-weighted mean of μ over the face, Pa s."""
        weights = self.basis.dx
        return float(np.sum(self.viscosity * weights) / np.sum(weights))


#: The vertex (trapezoidal) rule on the reference square: each cell corner, weight 1/4.
VERTEX_QUADRATURE = (np.array([[0.0, 1.0, 1.0, 0.0], [0.0, 0.0, 1.0, 1.0]]), np.full(4, 0.25))


def film_basis(mesh: Mesh, order: int = 1) -> Basis:
    """The basis of the film on ``mesh``.

    Triangles: Lagrange P1/P2 (``order``) on the mesh's own, possibly curved, geometry, with a
    quadrature of degree 2·order, which keeps the optimal convergence order with the smooth
    coefficient h³.

    The quadrilaterals of the polar grid (``fem.mesh.polar_grid``): Q1 with the vertex rule,
    which turns every form into the conservative finite-volume scheme of the grid: the Reynolds
    operator has the five-point stencil for any cell aspect ratio (up to diagonal couplings of
    order Δθ of the largest entry, from the cells' trapezoid shape where h varies across them:
    measured below 1e-3), and the Couette transport of the mass-conserving film couples only the
    neighbours on one circle (below 1e-13 across circles), so its upwinding adds no diffusion
    across the sliding direction. (P1 triangles have a diagonal in
    every cell; their upwinded transport diffuses the film content radially and converges only
    as the radial cell size: 9 % too much load on the default face at 32 × 384 cells.) Integrals
    are trapezoidal: second order.
    """
    if isinstance(mesh, MeshQuad1):
        return Basis(mesh, ElementQuad1(), quadrature=VERTEX_QUADRATURE)
    return Basis(mesh, ELEMENTS[order](), intorder=2 * order)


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
    inner_facets, outer_facets = boundary_circles(basis.mesh, face.inner_radius,
                                                  face.outer_radius)
    inner_dofs = basis.get_dofs(inner_facets).all()
    outer_dofs = basis.get_dofs(outer_facets).all()
    interior = np.ones(basis.N, dtype=bool)
    interior[inner_dofs] = interior[outer_dofs] = False
    area = asm(forms.unit_source, basis)
    return ReynoldsSystem(
        basis=basis,
        operator=asm(forms.film_conductance, basis,
                     conductance=gap ** 3 / (12.0 * mu)).tocsr(),
        rhs=(asm(forms.couette_flow, basis, film_thickness=gap, sliding_velocity=velocity)
             - squeeze_rate * area),
        area=area,
        film_thickness=gap,
        sliding_velocity=velocity,
        viscosity=mu,
        inner_dofs=inner_dofs,
        outer_dofs=outer_dofs,
        interior_dofs=np.flatnonzero(interior),
    )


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
