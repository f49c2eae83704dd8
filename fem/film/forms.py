"""The terms of the weak Reynolds equation as scikit-fem forms.

    ∫ h³/(12μ) ∇p·∇v dA  =  ∫ (h/2) U·∇v dA  −  ∫ ḣ v dA ,      U = ω (−y, x)

Coefficients come in as arrays at the quadrature points (``conductance`` = h³/(12μ),
``film_thickness``, ``sliding_velocity``), computed once, rather than evaluating h in each form.
"""

from skfem import BilinearForm, Functional, LinearForm
from skfem.helpers import dot, grad, mul


@BilinearForm
def film_conductance(p, v, w):
    """∫ k ∇p·∇v dA with k = w.conductance: the Reynolds (Poiseuille) operator."""
    return w.conductance * dot(grad(p), grad(v))


@BilinearForm
def film_conductance_tensor(p, v, w):
    """∫ ∇v·K ∇p dA with the conductance tensor K = w.conductance (2, 2, ...): the operator of
    an oriented flow factor (rough faces: K = h³/(12μ) (φ_r r̂r̂ᵀ + φ_θ θ̂θ̂ᵀ))."""
    return dot(mul(w.conductance, grad(p)), grad(v))


@LinearForm
def conductance_tensor_action(v, w):
    """∫ ∇v·K ∇p dA for a given pressure field w.pressure and the tensor K = w.conductance."""
    return dot(mul(w.conductance, grad(w.pressure)), grad(v))


@LinearForm
def conductance_action(v, w):
    """∫ k ∇p·∇v dA for a given pressure field w.pressure: the operator with conductance k applied
    to p, as a vector (the derivative of the operator with respect to h0 acting on p)."""
    return w.conductance * dot(grad(w.pressure), grad(v))


@BilinearForm
def content_transport(u, v, w):
    """∫ θ (h/2) U·∇v dA with θ = u: the Couette flow of the film content θh (mass-conserving
    cavitation), T_ij = ∫ φ_j (h/2) U·∇φ_i dA, so that T·1 is ``couette_flow``."""
    return 0.5 * w.film_thickness * u * dot(w.sliding_velocity, grad(v))


@LinearForm
def couette_flow(v, w):
    """∫ (h/2) U·∇v dA: the flow dragged by the sliding face."""
    return 0.5 * w.film_thickness * dot(w.sliding_velocity, grad(v))


@LinearForm
def unit_source(v, w):
    """∫ v dA: the squeeze term per unit ḣ, and the load per unit pressure."""
    return v


@LinearForm
def weighted_source(v, w):
    """∫ g v dA, g = w.weight: the generalised force per unit nodal pressure of a gap change of
    shape g = ∂h/∂q (1: the load, ``unit_source``; r sin θ, −r cos θ: the moments of a tilt), and
    the squeeze source per unit rate q̇."""
    return w.weight * v


@Functional
def partial_film_couette_torque(w):
    """∫ θ φ μ |ω| r² / h dA: the shear torque of a partial film, θ = w.film_fraction the share
    of the gap filled with liquid (1 in a full film), φ = w.shear_factor (1 for smooth faces,
    φ_f + φ_fs for rough ones)."""
    return (w.film_fraction * w.shear_factor * w.viscosity * abs(w.speed) * dot(w.x, w.x)
            / w.film_thickness)


@Functional
def poiseuille_torque(w):
    """∫ φ (h/2) ∂p/∂θ dA = ∫ φ (h/2) (x ∂p/∂y − y ∂p/∂x) dA: the shear torque of the pressure
    flow, φ = w.shear_factor (1 for smooth faces, φ_fp for rough ones)."""
    x, y = w.x
    p_x, p_y = grad(w.pressure)
    return 0.5 * w.shear_factor * w.film_thickness * (x * p_y - y * p_x)
