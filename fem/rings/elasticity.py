"""Axisymmetric linear thermoelasticity of one seal ring in its meridian section (r, z).

Displacement (u_r, u_z), engineering strains ε = (∂r u_r, u_r/r, ∂z u_z, ∂z u_r + ∂r u_z) (radial,
hoop, axial, shear), stress σ = C (ε − α θ (1, 1, 1, 0)) with θ = T − T_s the rise above the sealed
liquid (the rings are stress-free at T_s) and C isotropic (Lamé λ, μ). Weak form, r-weighted:

    ∫ [λ tr ε(u) tr ε(v) + 2μ (ε_rr ε_rr + ε_θθ ε_θθ + ε_zz ε_zz + ½ γ γ)] r dA
        = ∫ (3λ + 2μ) α θ tr ε(v) r dA,

traction-free everywhere. The only axisymmetric rigid motion is an axial translation; it is
removed at the ring's back: the r-weighted mean of u_z over the back is 0. Q2 on the same mesh as
the temperature (``fem.rings.mesh``), the vector dofs interleaved (2i: u_r, 2i + 1: u_z of scalar
dof i). The stiffness does not depend on the temperature: factorised once per ring.
"""

from __future__ import annotations

import numpy as np
from scipy.sparse.linalg import splu
from skfem import BilinearForm, ElementQuad2, ElementVector, asm
from skfem.helpers import grad

from .mesh import back_substitution, edge_integrals


def strains(u, radius):
    """(ε_rr, ε_θθ, ε_zz, γ_rz) of an axisymmetric displacement field u = (u_r, u_z)."""
    gradient = grad(u)
    return (gradient[0][0], u[0] / radius, gradient[1][1], gradient[0][1] + gradient[1][0])


@BilinearForm
def axisymmetric_elasticity(u, v, w):
    """∫ σ(u):ε(v) r dA (2π left out); w.lame_first λ, w.shear_modulus μ in Pa."""
    radius = w.x[0]
    eu, ev = strains(u, radius), strains(v, radius)
    normal = sum(eu[k] * ev[k] for k in range(3)) + 0.5 * eu[3] * ev[3]
    return (w.lame_first * (eu[0] + eu[1] + eu[2]) * (ev[0] + ev[1] + ev[2])
            + 2.0 * w.shear_modulus * normal) * radius


@BilinearForm
def thermal_expansion(theta, v, w):
    """∫ (3λ + 2μ) α θ tr ε(v) r dA: the load of a rise θ (trial, scalar) on the test
    displacement v; w.thermal_modulus = (3λ + 2μ) α in Pa/K."""
    radius = w.x[0]
    ev = strains(v, radius)
    return w.thermal_modulus * theta * (ev[0] + ev[1] + ev[2]) * radius


def lame_constants(youngs_modulus: float, poisson_ratio: float) -> tuple[float, float]:
    """(λ, μ) in Pa."""
    shear = youngs_modulus / (2.0 * (1.0 + poisson_ratio))
    return 2.0 * shear * poisson_ratio / (1.0 - 2.0 * poisson_ratio), shear


class RingElasticity:
    """One ring's thermoelastic stiffness on the rings' mesh, factorised.

    ``displacement(rise)``: the displacement (vector dofs of the whole mesh, zero off the ring)
    of a rise θ given at the scalar Q2 dofs (K), with the back's mean axial displacement 0."""

    def __init__(self, rings, ring: str, section):
        lame, shear = lame_constants(section.youngs_modulus, section.poisson_ratio)
        vector = rings.basis(ElementVector(ElementQuad2()), ring=ring)
        scalar = rings.basis(ring=ring)
        stiffness = asm(axisymmetric_elasticity, vector, lame_first=lame, shear_modulus=shear)
        self.coupling = asm(thermal_expansion, scalar, vector,
                            thermal_modulus=(3.0 * lame + 2.0 * shear) * section.expansion)
        weight = edge_integrals(rings.mesh, scalar, rings.back_facets[ring])[1]
        #: the r-weighted mean over the back of a scalar field at the dofs: back_mean @ field
        self.back_mean = weight / weight.sum()
        dofs = np.unique(vector.element_dofs)
        # the rigid translation pinned at one back node (u_z), then shifted to a zero back mean
        pinned = 2 * int(np.flatnonzero(weight)[0]) + 1
        self.free = dofs[dofs != pinned]
        self.size = vector.N
        # symmetric: a symmetric fill-reducing ordering (half the fill of the default COLAMD)
        self.factor = splu(stiffness[self.free][:, self.free].tocsc(), permc_spec="MMD_AT_PLUS_A")

    def displacement(self, rise: np.ndarray) -> np.ndarray:
        """(u_r, u_z) interleaved at the vector dofs (m) for θ at the scalar dofs (K); θ may have
        columns (several rises at once)."""
        load = self.coupling @ rise
        displacement = np.zeros((self.size,) + load.shape[1:])
        displacement[self.free] = back_substitution(self.factor, load[self.free])
        displacement[1::2] -= self.back_mean @ displacement[1::2]
        return displacement

    def face_influence(self, dofs: np.ndarray) -> np.ndarray:
        """Lᵀ (scalar dofs × len(dofs)): the axial displacement u_z (m) at the scalar ``dofs``
        (back mean removed) is L @ θ for a rise θ at the scalar dofs (K). By the adjoint: one
        solve per output dof, none per rise (the stiffness is symmetric)."""
        columns = np.arange(len(dofs))
        # row j of L: (e_j − back mean) · u_z, u_z = K⁻¹ coupling θ
        selection = -np.repeat(self.back_mean[:, None], len(dofs), axis=1)
        selection[dofs, columns] += 1.0
        source = np.zeros((self.size, len(dofs)))
        source[1::2] = selection
        adjoint = np.zeros_like(source)
        adjoint[self.free] = back_substitution(self.factor, source[self.free])
        return self.coupling.T @ adjoint
