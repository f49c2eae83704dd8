"""Greenwood–Williamson asperity contact of the seal faces, summed on the film's mesh.

Greenwood & Williamson (1966), summit heights normal with standard deviation σ (m), η summits per
m², each a sphere of radius R in Hertz contact with the combined modulus E′: at a local gap h the
contact pressure is

    p_c(h) = (4/3) E′ R^½ η ∫_h^∞ (z − h)^{3/2} φ(z) dz = (4/3) E′ √R η σ^{3/2} F_{3/2}(h/σ),

    F_n(t) = ∫_t^∞ (s − t)^n φ*(s) ds = Γ(n + 1) e^{−t²/4} D_{−n−1}(t) / √(2π),

φ* the standard normal density and D the parabolic cylinder function (insert φ* and the integral
representation D_{−ν}(t) = e^{−t²/4}/Γ(ν) ∫_0^∞ x^{ν−1} e^{−tx − x²/2} dx). Differentiating under
the integral, dF_{3/2}/dt = −(3/2) F_{1/2}(t), so dp_c/dh = −2 E′ √R η σ^{1/2} F_{1/2}(h/σ).

The gap is the local one, h(r, θ) = h0 + β (r − r_i) + a cos(Nθ): a coned or wavy face touches
only near its smallest gap. The load F_c = ∫ p_c dA and the asperity stiffness
k_asp = −dF_c/dh0 = −∫ dp_c/dh dA are summed with the quadrature of the film's basis, so that the
contact lives on the film's mesh and its nodal pressure on the film's nodes.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
from scipy.special import pbdv
from skfem import Basis

from .film.thickness import film_thickness
from .parameters import FaceGeometry, ParameterError, finite_number, positive_number

#: Below this h_min / σ_s the smooth-film Reynolds equation loses validity: the asperities shape
#: the flow (flow factors, Patir & Cheng 1978, are not modelled).
SMOOTH_FILM_LIMIT = 3.0

#: Above t = h/σ = 40 both F_{1/2} and F_{3/2} are below the smallest double (≈ 1e-350): they are
#: set to 0 there without calling pbdv, which also spares the work on the far, open part of a face.
UNDERFLOW = 40.0

#: Below t = −50 pbdv overflows (D_{−ν}(t) grows like e^{t²/4}); a gap of −50 σ would put the
#: faces fifty roughnesses into each other, which the GW model (separate asperities) never means.
DEEPEST_OVERLAP = -50.0


def asperity_integral(order: float, t):
    """F_n(t) = ∫_t^∞ (s − t)^n φ*(s) ds, 1, for n = ``order`` > −1 and t >= −50 (array or scalar).

    Through pbdv; measured against scipy.integrate.quad its relative error is below 4e-9, worst
    for 5 < t < 6: pbdv's series loses digits there (a 1-ulp change of t moves it by up to 1e-9)
    and switches to its asymptotic expansion at t = 5.8 (a step of 3e-9); 1e-11 elsewhere.
    """
    if finite_number("order", order) <= -1.0:
        raise ValueError(f"order must be > -1, got {order!r}")
    t = np.asarray(t, dtype=float)
    if not np.all(t >= DEEPEST_OVERLAP):  # also catches NaN
        worst = float(t[~(t >= DEEPEST_OVERLAP)].flat[0])
        raise ValueError(
            f"gap over roughness t = {worst!r} is outside the GW range t >= {DEEPEST_OVERLAP}")
    value = np.zeros_like(t)
    near = t < UNDERFLOW
    parabolic, _ = pbdv(-order - 1.0, t[near])
    with np.errstate(under="ignore"):  # a vanishing contact is 0, not a floating-point error
        value[near] = (math.gamma(order + 1.0) * np.exp(-0.25 * t[near] ** 2) * parabolic
                       / math.sqrt(2.0 * math.pi))
    return value[()]


@dataclass(frozen=True)
class HertzContact:
    """The paper's eq. 12: the faces touch through a Hertz contact of stiffness k_c = ``stiffness``
    (N/m) in series with the film, k_nx3 = (1/k_e + 1/k_c)⁻¹. It carries no load of its own (the
    film carries the faces)."""

    stiffness: float

    def __post_init__(self):
        positive_number("stiffness", self.stiffness)

    def angular_stiffness(self, face: FaceGeometry) -> float:
        """k_c (r_o² + r_i²)/4, N m/rad per tilt axis: k_c read as springs spread evenly over
        the annulus (k_c/A per unit area, A = π (r_o² − r_i²)); a tilt γ about y compresses them
        by γ r sin θ, whose moment is k_c/A ∫ r² sin²θ dA."""
        return self.stiffness * (face.outer_radius ** 2 + face.inner_radius ** 2) / 4.0


#: The paper's Table 3 contact stiffness, N/m.
PAPER_HERTZ_CONTACT = HertzContact(4.32e8)


@dataclass(frozen=True)
class AsperityContact:
    """Greenwood–Williamson contact of the two faces.

    roughness: σ_s, standard deviation of the summit heights of the combined (sum) surface, m.
    asperity_density: η, summits per unit area, 1/m². asperity_radius: R, summit radius, m.
    modulus: E′, combined modulus, 1/E′ = (1 − ν₁²)/E₁ + (1 − ν₂²)/E₂ (``combined_modulus``), Pa.
    friction_coefficient: μ_c, Coulomb friction of the asperities in contact, 1.
    """

    roughness: float
    asperity_density: float
    asperity_radius: float
    modulus: float
    friction_coefficient: float

    def __post_init__(self):
        for name in ("roughness", "asperity_density", "asperity_radius", "modulus"):
            positive_number(name, getattr(self, name))
        if finite_number("friction_coefficient", self.friction_coefficient) < 0.0:
            raise ParameterError(
                "friction_coefficient", self.friction_coefficient,
                f"friction_coefficient must be >= 0, got {self.friction_coefficient!r}")

    @property
    def pressure_scale(self) -> float:
        """(4/3) E′ √R η σ^{3/2}, Pa: p_c = pressure_scale · F_{3/2}(h/σ)."""
        return (4.0 / 3.0 * self.modulus * math.sqrt(self.asperity_radius)
                * self.asperity_density * self.roughness ** 1.5)


def combined_modulus(modulus_1: float, poisson_1: float, modulus_2: float,
                     poisson_2: float) -> float:
    """E′ (Pa) of two faces of Young's moduli E₁, E₂ (Pa) and Poisson ratios ν₁, ν₂:
    1/E′ = (1 − ν₁²)/E₁ + (1 − ν₂²)/E₂ (the Hertz form GW use)."""
    compliance = 0.0
    for index, (modulus, poisson) in enumerate(((modulus_1, poisson_1), (modulus_2, poisson_2)),
                                               start=1):
        modulus = positive_number(f"modulus_{index}", modulus)
        poisson = finite_number(f"poisson_{index}", poisson)
        if not -1.0 < poisson < 0.5:
            raise ValueError(f"poisson_{index} must lie in (-1, 0.5), got {poisson!r}")
        compliance += (1.0 - poisson ** 2) / modulus
    return 1.0 / compliance


#: Spacing of the table of ln F_n that the face sums interpolate (pbdv costs about 2 µs a point,
#: tens of ms a face): the cubic Hermite interpolant of the smooth ln F_n at this step, with its
#: exact slopes, is within 1e-10 of it.
TABLE_STEP = 0.01


@functools.lru_cache(maxsize=None)
def _log_table(order: float) -> tuple[np.ndarray, np.ndarray]:
    """ln F_n and its slope d ln F_n / dt on the table's points from DEEPEST_OVERLAP on."""
    # each point at DEEPEST_OVERLAP + k TABLE_STEP to the last bit, where the interpolation puts
    # it (np.arange's points drift from that: 1e-11 at t = 20, a 2e-10 error of ln F_n)
    t = DEEPEST_OVERLAP + TABLE_STEP * np.arange(round((UNDERFLOW - DEEPEST_OVERLAP)
                                                       / TABLE_STEP) + 1)
    with np.errstate(under="ignore"):
        parabolic, parabolic_slope = pbdv(-order - 1.0, t)
    # ln F_n = ln Γ(n+1) − t²/4 + ln D_{−n−1}(t) − ln √(2π): D stays well inside double range
    log = (math.lgamma(order + 1.0) - 0.25 * t ** 2 + np.log(parabolic)
           - 0.5 * math.log(2.0 * math.pi))
    return log, -0.5 * t + parabolic_slope / parabolic


def tabulated_integral(order: float, t) -> np.ndarray:
    """F_n(t) as ``asperity_integral`` gives it, interpolated on the table of ln F_n (within 1e-10
    of it, relative, where pbdv itself is good to 1e-11; within pbdv's own 4e-9 for 5 < t < 6.5;
    0 beyond t = 40), for the many points of a face."""
    t = np.asarray(t, dtype=float)
    if not np.all(t >= DEEPEST_OVERLAP):
        asperity_integral(order, t)  # raises with the offending value
    value = np.zeros_like(t)
    near = t < UNDERFLOW
    log, slope = _log_table(float(order))
    # cubic Hermite on the cell [t_k, t_k+1] that holds each point, s in [0, 1] across it (a
    # spline would need scipy.interpolate, 0.3 s to import in every film job)
    position = (t[near] - DEEPEST_OVERLAP) / TABLE_STEP
    cell = np.minimum(position.astype(int), len(log) - 2)
    s = position - cell
    interpolated = ((1.0 + 2.0 * s) * (1.0 - s) ** 2 * log[cell]
                    + s * (1.0 - s) ** 2 * TABLE_STEP * slope[cell]
                    + s ** 2 * (3.0 - 2.0 * s) * log[cell + 1]
                    - s ** 2 * (1.0 - s) * TABLE_STEP * slope[cell + 1])
    with np.errstate(under="ignore"):
        value[near] = np.exp(interpolated)
    return value


def contact_pressure(contact: AsperityContact, gap):
    """p_c(h), Pa, at local gaps h (m, array or scalar)."""
    return contact.pressure_scale * tabulated_integral(1.5, np.asarray(gap) / contact.roughness)


def contact_pressure_slope(contact: AsperityContact, gap):
    """dp_c/dh, Pa/m (<= 0), at local gaps h (m): −(3/2) pressure_scale F_{1/2}(h/σ) / σ."""
    return (-1.5 * contact.pressure_scale / contact.roughness
            * tabulated_integral(0.5, np.asarray(gap) / contact.roughness))


@dataclass(frozen=True, eq=False)
class FaceContact:
    """The asperity contact of one face on the film's basis, for any nominal gap h0.

    contact: the GW parameters. gap_shape: h − h0 = β (r − r_i) + a cos(Nθ) at the quadrature
    points of the basis, (cells, points), m. weights: their quadrature weights times the Jacobian,
    m² (they sum to the face area). node_gap_shape: h − h0 at the basis nodes (the order of
    ``FilmResult.points`` for the same mesh and order), m. radius: r at the quadrature points, m.
    """

    contact: AsperityContact
    gap_shape: np.ndarray
    weights: np.ndarray
    node_gap_shape: np.ndarray
    radius: np.ndarray

    @classmethod
    def on_basis(cls, contact: AsperityContact, face: FaceGeometry, basis: Basis) -> FaceContact:
        """The contact of ``face`` on ``basis`` (that of the film,
        ``fem.film.assembly.film_basis``); only the shape of the gap is kept, h0 =
        face.film_thickness is replaced at each call."""
        if not isinstance(contact, AsperityContact):
            raise ValueError(f"contact must be an AsperityContact, got {contact!r}")
        x, y = np.asarray(basis.global_coordinates())
        node_x, node_y = basis.doflocs
        return cls(
            contact=contact,
            gap_shape=film_thickness(face, x, y) - face.film_thickness,
            # basis.dx is what a skfem Functional sums over: weight × |det J| per point
            weights=np.asarray(basis.dx),
            node_gap_shape=film_thickness(face, node_x, node_y) - face.film_thickness,
            radius=np.hypot(x, y),
        )

    def __call__(self, gap: float) -> tuple[float, float]:
        """(F_c in N, k_asp = −dF_c/dh0 in N/m) at the nominal gap h0 = ``gap`` (m)."""
        local = gap + self.gap_shape
        load = np.sum(contact_pressure(self.contact, local) * self.weights)
        stiffness = -np.sum(contact_pressure_slope(self.contact, local) * self.weights)
        return float(load), float(stiffness)

    def angular_stiffness(self, gap: float) -> float:
        """−dM/dγ per tilt axis at the nominal gap h0 = ``gap`` (m), N m/rad: a tilt γ_y changes
        the gap by γ_y y, so K_yy = −∫ p_c′(h) y² dA and K_zz = −∫ p_c′(h) x² dA; their mean,
        −∫ p_c′(h) r²/2 dA. Each axis has it exactly, and the contact couples neither the tilts
        nor a tilt with z, where the gap is axisymmetric or has 3 or more waves (the products of
        its harmonics kN with sin θ, cos θ, sin 2θ integrate to 0 round the face); with 1 or 2
        waves it is the mean of the two axes, without their couplings."""
        slope = contact_pressure_slope(self.contact, gap + self.gap_shape)
        return float(-np.sum(slope * self.weights * self.radius ** 2) / 2.0)

    def pressure(self, gap: float) -> np.ndarray:
        """Nodal contact pressure p_c (Pa) at the nominal gap h0 = ``gap`` (m)."""
        return contact_pressure(self.contact, gap + self.node_gap_shape)
