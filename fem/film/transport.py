"""The Couette transport of the film content θh, made monotone by discrete upwinding.

The content of a partial film is carried by the sliding face: its flux is θ w with w = hU/2 (m²/s),
U = ω(−y, x). Tested with the P1 functions φ_i, the Galerkin transport is

    T_ij = ∫ φ_j w·∇φ_i dA    (m³/s per unit film fraction),   (T θ)_i = ∫ θ_h w·∇φ_i dA,

so that T·1 is the Couette right-hand side of the Reynolds equation. In a cavity, where the
pressure is constant, θh is purely advected, and the Galerkin T has off-diagonal entries of both
signs: θ oscillates and leaves [0, 1]. Discrete upwinding (Kuzmin's low-order operator of algebraic
flux correction; Kuzmin & Möller 2005, "Algebraic flux correction I", in *Flux-Corrected
Transport*, Springer) adds the artificial diffusion

    d_ij = max(0, −t_ij, −t_ji)  (i ≠ j),    d_ii = −Σ_{j≠i} d_ij,    L = T + D.

D is symmetric with zero row and column sums, hence:

- L has non-negative off-diagonal entries: a node receives content from its upwind neighbours,
  never a negative amount, which is what keeps θ in [0, 1] (a local extremum diminishing scheme);
- 1ᵀL = 1ᵀT = 0 over all nodes: the scheme is in flux form and conserves mass exactly;
- L·1 = T·1: a film that stays full (θ ≡ 1) sees no added diffusion at all, so it is exactly the
  P1 Reynolds film.

The price is first-order accuracy of θ where θ varies (the cavity and its edges); the order is
measured in ``tests/fem/test_jfo_strip.py``.

Only nodal values at the vertices (P1 triangles, or Q1 with the vertex rule on the polar grid:
``fem.film.assembly.film_basis``) keep this structure: the upwinding acts on pairs of nodes that
share a cell, and a P2 transport cannot be made monotone this way. On the polar grid the transport
couples only the neighbours on one circle, and the upwinding is the first-order upwind flux of
finite volumes; on P1 triangles it also diffuses across the sliding direction.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.sparse import csr_matrix
from skfem import Basis, ElementQuad1, ElementTriP1, asm

from . import forms
from .assembly import QuadCells, ReynoldsSystem
from .pattern import Pattern

# which of 0, −t_ij, −t_ji sets d_ij (branch 0: no diffusion on that edge)
_FORWARD, _BACKWARD = 1, 2


@dataclass(frozen=True, eq=False)
class UpwindedTransport:
    """L = T + D on one P1 basis, and the pattern of D needed to differentiate it.

    galerkin: T, m³/s. matrix: L = T + D, m³/s, both on ``pattern`` (the node pairs i < j that
    share a cell, ``fem.film.pattern.Pattern``). branch: per edge of the pattern, which of 0, −t_ij,
    −t_ji is the largest and so equals d_ij.
    """

    galerkin: csr_matrix
    matrix: csr_matrix
    pattern: Pattern
    branch: np.ndarray

    def derivative(self, galerkin_derivative: csr_matrix) -> csr_matrix:
        """∂L for a change ∂T of the Galerkin transport with the upwinding pattern held (the
        derivative of L wherever no d_ij is at a tie of its maximum), m³/s per unit parameter."""
        change = self.pattern.data(galerkin_derivative)
        return self.pattern.matrix(change + _diffusion(self.pattern, change, self.branch))


def galerkin_transport(basis: Basis, film_thickness: np.ndarray,
                       sliding_velocity: np.ndarray) -> csr_matrix:
    """T_ij = ∫ φ_j (h/2) U·∇φ_i dA with h (m) and U (m/s) given at the quadrature points."""
    if isinstance(basis.elem, ElementQuad1):
        return QuadCells.of(basis).transport(0.5 * film_thickness * sliding_velocity)
    return asm(forms.content_transport, basis, film_thickness=film_thickness,
               sliding_velocity=sliding_velocity).tocsr()


def cell_pattern(basis: Basis) -> Pattern:
    """The pattern of the node pairs that share a cell of the P1 or Q1 ``basis`` (the pairs
    where the transport can have entries; ``Pattern.of``)."""
    if not isinstance(basis.elem, (ElementTriP1, ElementQuad1)):
        raise ValueError("discrete upwinding needs nodal values at the vertices (ElementTriP1 "
                         f"or ElementQuad1), got {type(basis.elem).__name__}")
    return Pattern.of(basis)


def upwind(galerkin: csr_matrix, pattern: Pattern) -> UpwindedTransport:
    """Discrete upwinding of a transport matrix ``galerkin`` (zero column sums) whose
    off-diagonal entries lie on the node pairs of ``pattern``."""
    values = pattern.data(galerkin)
    branch = np.argmax(np.vstack((np.zeros(pattern.forward.size), -values[pattern.forward],
                                  -values[pattern.backward])), axis=0)
    return UpwindedTransport(galerkin=pattern.matrix(values),
                             matrix=pattern.matrix(values + _diffusion(pattern, values, branch)),
                             pattern=pattern, branch=branch)


def _diffusion(pattern: Pattern, galerkin: np.ndarray, branch: np.ndarray) -> np.ndarray:
    """D on ``pattern``: the symmetric, zero-row-sum matrix whose off-diagonal entries d_ij are
    those of the given branches evaluated on the Galerkin entries ``galerkin`` (linear in them
    once the branch is fixed)."""
    coefficient = -galerkin[np.where(branch == _BACKWARD, pattern.backward, pattern.forward)]
    coefficient[branch == 0] = 0.0
    first, second = pattern.edges
    diffusion = np.zeros(pattern.nnz)
    diffusion[pattern.forward] = diffusion[pattern.backward] = coefficient
    diffusion[pattern.diagonal] = -(np.bincount(first, coefficient, pattern.size)
                                    + np.bincount(second, coefficient, pattern.size))
    return diffusion


def content_transport(basis: Basis, film_thickness: np.ndarray,
                      sliding_velocity: np.ndarray) -> UpwindedTransport:
    """The upwinded Couette transport of a film on the P1 or Q1 ``basis`` with h (m) and U (m/s)
    at its quadrature points."""
    return upwind(galerkin_transport(basis, film_thickness, sliding_velocity),
                  cell_pattern(basis))


def film_content_transport(system: ReynoldsSystem) -> UpwindedTransport:
    """The upwinded Couette transport of the film of an assembled Reynolds ``system`` (P1 or the
    polar grid's Q1)."""
    return content_transport(system.basis, system.transport_gap, system.sliding_velocity)
