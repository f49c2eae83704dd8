"""Steady heat conduction in the two seal rings, fed by the film's dissipation on the contact
strip, and their thermoelastic deformation (``fem.rings.elasticity``).

The meridian sections (r, z) of both rings, axisymmetric (the rotating ring is rotor-averaged: it
turns far faster than heat diffuses), each ring of its own conductivity k_s:

    (1/r) ∂r(r k_s ∂r T) + ∂z(k_s ∂z T) = 0,     weak form  ∫ k_s ∇T·∇v r dr dz (r-weighted).

The rotating ring lies below the contact plane (z ≤ 0), the stationary ring above (z ≥ 0); they
touch on the contact strip r_i ≤ r ≤ r_o, z = 0 (``fem.rings.mesh``). One temperature field over
both sections, continuous across the strip, so that both faces are at the film temperature T_f(r);
the circumferentially averaged film dissipation Φ̄(r) (W/m²) enters as a line source on the strip,
so the heat into the rotating and the stationary face adds up to Φ̄ at every radius. Boundaries:

- wetted by the sealed liquid (the high-pressure side: each ring's outer cylinder and its face
  beyond the strip at r > r_o; for a seal pressurised at its bore, ``wetted="inner"``, the
  bores and the faces inside r_i): −k_s ∂T/∂n = h_c (T − T_s), one h_c per ring;
- every other surface (the other side's cylinders and faces, the backs): adiabatic.

The problem is linear in the rise θ = T − T_s: θ = K⁻¹ B Φ̄. ``RingConduction`` factorises K once
per pair of convection coefficients; ``face_response`` returns the dense map from the flux at a
film's radial nodes to the face temperature there, T_f = T_s + A Φ̄, so that a film ↔ rings
iteration costs one matrix-vector product. The flux is taken piecewise linear between the given
radii (constant from r_i to the first and from the last to r_o) and integrated exactly against
the quadratic trace of the ring mesh on the strip.

Use::

    model = RingsModel(0.0315, 0.0375)                 # paper Table 1 rings, 8 cells on the strip
    rings = model.conduction(h_rotating, h_stationary)  # W/(m² K); factorised once
    other = rings.at(h_rotating_2, h_stationary_2)      # other convection: no new factorisation
    A = rings.face_response(radii)                     # K per W/m²: T_f = T_s + A @ flux
    state = rings.solve(radii, flux, sealed_temperature)   # RingTemperature
    H = rings.uniform_flux_conductance()               # W/K, face → sealed liquid
    S, c = rings.deformation_response(radii)           # m and rad per W/m²: δ = S @ flux
    shape = model.deformation(state)                   # RingDeformation (fem.rings.elasticity)

Heat into each ring is the reaction of that ring alone on the strip nodes (the residual of its own
rows), so heat into rotating + stationary = ∫ Φ̄ 2πr dr to round-off.

The face separation δ(r) = u_z,stationary − u_z,rotating on the strip opens the gap when positive;
its constant part depends on the backs being held (zero mean axial displacement), which the
balanced gap absorbs: a film adds δ(r) − δ(r_i) to h(r). Its least-squares slope is the coning
change (rad, > 0 opening towards r_o like ``FaceGeometry.coning``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from scipy.linalg import lu_factor, lu_solve
from scipy.sparse.linalg import splu
from skfem import BilinearForm, asm
from skfem.helpers import dot, grad

from ..parameters import ParameterError, check_radii, finite_number, positive_number, whole_number
from ..quantities import quantity
from .elasticity import RingElasticity
from .mesh import RINGS, StripTrace, back_substitution, edge_integrals, rings_mesh


@dataclass(frozen=True)
class RingSection:
    """One ring's meridian section and material. Radii and axial ``length``: m; ``conductivity``
    k_s: W/(m K); ``expansion`` α: 1/K; ``youngs_modulus`` E: Pa; ``poisson_ratio`` ν: 1 (−1 < ν
    < 1/2). Names as the config's ``rings.rotating`` / ``rings.stationary`` keys."""

    inner_radius: float
    outer_radius: float
    length: float
    conductivity: float
    expansion: float
    youngs_modulus: float
    poisson_ratio: float

    def __post_init__(self):
        check_radii(self.inner_radius, self.outer_radius)
        positive_number("length", self.length)
        positive_number("conductivity", self.conductivity)
        finite_number("expansion", self.expansion)
        positive_number("youngs_modulus", self.youngs_modulus)
        if not -1.0 < finite_number("poisson_ratio", self.poisson_ratio) < 0.5:
            raise ParameterError("poisson_ratio", self.poisson_ratio,
                                 f"poisson_ratio must lie between -1 and 0.5, "
                                 f"got {self.poisson_ratio!r}")


#: Paper Table 1 rotating ring, ID 63 / OD 80 mm × 30 mm, carbon-graphite.
ROTATING_RING = RingSection(inner_radius=0.0315, outer_radius=0.040, length=0.030,
                            conductivity=10.0, expansion=4.9e-6, youngs_modulus=1.3e10,
                            poisson_ratio=0.2)
#: Paper Table 1 stationary ring, ID 60 / OD 75 mm × 10 mm, silicon carbide.
STATIONARY_RING = RingSection(inner_radius=0.030, outer_radius=0.0375, length=0.010,
                              conductivity=120.0, expansion=4.3e-6, youngs_modulus=4.1e11,
                              poisson_ratio=0.15)


@BilinearForm
def ring_conduction(u, v, w):
    """∫ k_s ∇u·∇v r dr dz, k_s = w.conductivity: axisymmetric conduction (2π left out)."""
    return w.conductivity * dot(grad(u), grad(v)) * w.x[0]


RADIUS = ("radius",)


@dataclass(frozen=True, eq=False)
class RingTemperature:
    """Steady temperature of both rings for one face flux. Ring nodes are the Q2 nodes of each
    ring's section (the vertices, edge midpoints and cell centres of meshio "quad9" cells); the
    strip's nodes belong to both rings."""

    radii: np.ndarray = quantity("m", "radii of the face temperature (the flux's radii)", RADIUS)
    face_flux: np.ndarray = quantity(
        "W/m^2", "circumferentially averaged film dissipation entering the faces", RADIUS)
    face_temperature: np.ndarray = quantity("K", "film (face) temperature T_f", RADIUS)
    sealed_temperature: float = quantity("K", "sealed liquid temperature T_s")
    temperature_mean: float = quantity("K", "face temperature, area-weighted over the strip")
    temperature_max: float = quantity(
        "K", "highest ring temperature: at the ring nodes and the face temperature's radii")
    heat_into_faces: float = quantity(
        "W", "heat entering the faces (the film's, less what the leakage carries), integral of "
             "flux 2 pi r dr")
    heat_rotating_ring: float = quantity("W", "heat into the rotating ring (to the liquid)")
    heat_stationary_ring: float = quantity("W", "heat into the stationary ring (to the liquid)")
    rotating_points: np.ndarray = quantity(
        "m", "rotating ring nodes (r, z)", ("rotating_node", "coordinate"))
    rotating_cells: np.ndarray = quantity(
        "1", "rotating ring quad9 cells, meshio ordering", ("rotating_cell", "cell_node"))
    rotating_temperature: np.ndarray = quantity(
        "K", "rotating ring temperature", ("rotating_node",))
    stationary_points: np.ndarray = quantity(
        "m", "stationary ring nodes (r, z)", ("stationary_node", "coordinate"))
    stationary_cells: np.ndarray = quantity(
        "1", "stationary ring quad9 cells, meshio ordering", ("stationary_cell", "cell_node"))
    stationary_temperature: np.ndarray = quantity(
        "K", "stationary ring temperature", ("stationary_node",))


@dataclass(frozen=True, eq=False)
class RingDeformation:
    """The rings' thermoelastic displacement (stress-free at the sealed liquid's temperature, each
    ring's back at zero mean axial displacement) and what it does to the gap. Ring nodes as in
    RingTemperature. The face separation δ(r) = u_z,stationary(r, 0) − u_z,rotating(r, 0): the
    stationary ring lies above the contact plane, so δ > 0 opens the gap."""

    radii: np.ndarray = quantity("m", "radii of the face separation", RADIUS)
    face_separation: np.ndarray = quantity(
        "m", "relative axial displacement of the faces, > 0 opening the gap", RADIUS)
    coning_change: float = quantity(
        "rad", "least-squares slope of the face separation over the strip, > 0 opening "
               "towards r_o")
    rotating_displacement: np.ndarray = quantity(
        "m", "rotating ring displacement (u_r, u_z)", ("rotating_node", "component"))
    stationary_displacement: np.ndarray = quantity(
        "m", "stationary ring displacement (u_r, u_z)", ("stationary_node", "component"))


#: The side of the rings the sealed liquid wets: the high-pressure one (``fem.rings.mesh``).
WETTED_SIDES = ("outer", "inner")


class RingsModel:
    """The two rings meshed once around the contact strip ``inner_radius`` … ``outer_radius``
    (m, the face annulus): ``cells`` equal Q2 cells across the strip, no larger elsewhere, halved
    ``corner_levels`` times towards the strip's ends (``fem.rings.mesh``).

    ``rotating``, ``stationary``: RingSection; each must cover the strip (inner radius ≤ r_i,
    outer radius ≥ r_o), else a ParameterError naming e.g. ``rotating.inner_radius``.
    ``wetted``: where the sealed liquid is, ``"outer"`` (pressurised outside, the default) or
    ``"inner"`` (at the bore): its surfaces are the cooled ones (`WETTED_SIDES`)."""

    def __init__(self, inner_radius: float, outer_radius: float,
                 rotating: RingSection = ROTATING_RING,
                 stationary: RingSection = STATIONARY_RING, cells: int = 8,
                 corner_levels: int = 6, wetted: str = "outer"):
        self.inner_radius, self.outer_radius = check_radii(inner_radius, outer_radius)
        if wetted not in WETTED_SIDES:
            raise ParameterError("wetted", wetted, f"wetted must be one of {WETTED_SIDES}, got "
                                 f"{wetted!r}")
        self.wetted_side = wetted
        self.sections = {"rotating": rotating, "stationary": stationary}
        for ring, section in self.sections.items():
            if not isinstance(section, RingSection):
                raise ParameterError(ring, section, f"{ring} must be a RingSection, "
                                                    f"got {section!r}")
            if section.inner_radius > self.inner_radius:
                raise ParameterError(
                    f"{ring}.inner_radius", section.inner_radius,
                    f"{ring}.inner_radius {section.inner_radius!r} m is above the contact "
                    f"strip's inner radius {self.inner_radius!r} m: the ring must cover the strip")
            if section.outer_radius < self.outer_radius:
                raise ParameterError(
                    f"{ring}.outer_radius", section.outer_radius,
                    f"{ring}.outer_radius {section.outer_radius!r} m is below the contact "
                    f"strip's outer radius {self.outer_radius!r} m: the ring must cover the strip")
        self.cells = whole_number("cells", cells, minimum=1)
        self.corner_levels = whole_number("corner_levels", corner_levels, minimum=0)
        self.rings = rings_mesh(self.inner_radius, self.outer_radius, rotating, stationary,
                                self.cells, self.corner_levels, wetted)
        self.basis = self.rings.basis()
        self.trace = StripTrace(self.rings, self.basis)
        self.conductivity = {
            ring: asm(ring_conduction, self.rings.basis(ring=ring),
                      conductivity=self.sections[ring].conductivity) for ring in RINGS}
        self.exchange = {
            ring: edge_integrals(self.rings.mesh, self.basis,
                                 self.rings.convection_facets[ring])[0]
            for ring in RINGS}
        self.nodes, self.quad9 = {}, {}
        for ring in RINGS:
            dofs = self.basis.element_dofs[:, self.rings.cells[ring]]
            self.nodes[ring] = np.unique(dofs)
            self.quad9[ring] = np.searchsorted(self.nodes[ring], dofs).T
        #: the dofs on the wetted surfaces of either ring: where the convection enters K
        self.wetted = np.unique(np.concatenate([self.exchange[ring].tocoo().row
                                                for ring in RINGS]))
        self._elasticity = {}
        points, weights = self.trace.quadrature()
        offset = points - 0.5 * (self.inner_radius + self.outer_radius)
        #: the least-squares slope over the strip of a field at the dofs: slope @ field
        self.slope = (weights * offset) @ self.trace.evaluation(points) / (weights @ offset ** 2)

    def elasticity(self, ring: str) -> RingElasticity:
        """One ring's thermoelastic stiffness, assembled and factorised on first use."""
        if ring not in self._elasticity:
            self._elasticity[ring] = RingElasticity(self.rings, ring, self.sections[ring])
        return self._elasticity[ring]

    @cached_property
    def separation_influence(self) -> np.ndarray:
        """(dofs × strip trace nodes): the face separation δ (m) at the strip's dofs is
        separation_influence.T @ θ for a rise θ at the dofs (K); elastic solves once per model."""
        dofs = self.trace.dofs
        return (self.elasticity("stationary").face_influence(dofs)
                - self.elasticity("rotating").face_influence(dofs))

    def separation(self, rise: np.ndarray) -> tuple[dict, np.ndarray]:
        """Displacements (vector dofs, m) of each ring and the face separation δ at the scalar
        dofs (m, where both faces have nodes: the strip) for a rise θ at the scalar dofs (K,
        columns allowed)."""
        displacement = {ring: self.elasticity(ring).displacement(rise) for ring in RINGS}
        return displacement, displacement["stationary"][1::2] - displacement["rotating"][1::2]

    def deformation(self, temperature: RingTemperature) -> RingDeformation:
        """The thermoelastic deformation of both rings at ``temperature``, at its radii."""
        rise = np.zeros(self.basis.N)
        for ring in RINGS:
            rise[self.nodes[ring]] = (getattr(temperature, f"{ring}_temperature")
                                      - temperature.sealed_temperature)
        return self.deformation_of(rise, temperature.radii)

    def deformation_of(self, rise, radii) -> RingDeformation:
        """The deformation for a rise θ = T − T_s (K): an array at the Q2 dofs of the mesh
        (``basis.doflocs``), or a function θ(r, z) of arrays in m interpolated there; the face
        separation at ``radii`` (m, increasing, on the strip)."""
        radii = self.check_radii(radii)
        rise = np.asarray(rise(*self.basis.doflocs) if callable(rise) else rise, dtype=float)
        if rise.shape != (self.basis.N,) or not np.all(np.isfinite(rise)):
            raise ParameterError("rise", rise, f"rise must hold one finite value (K) per dof "
                                               f"({self.basis.N}), got shape {rise.shape}")
        displacement, separation = self.separation(rise)
        fields = {f"{ring}_displacement": displacement[ring].reshape(-1, 2)[self.nodes[ring]]
                  for ring in RINGS}
        return RingDeformation(radii=radii,
                               face_separation=self.trace.evaluation(radii) @ separation,
                               coning_change=float(self.slope @ separation), **fields)

    def points(self, ring: str) -> np.ndarray:
        """(node, 2) coordinates (r, z) in m of one ring's Q2 nodes."""
        return self.basis.doflocs[:, self.nodes[ring]].T

    def conduction(self, convection_rotating: float,
                   convection_stationary: float) -> "RingConduction":
        """The conduction problem with h_c (W/(m² K), ≥ 0, not both 0) on each ring's wetted
        surfaces, assembled and factorised."""
        return RingConduction(self, convection_rotating, convection_stationary)

    def check_radii(self, radii) -> np.ndarray:
        """``radii`` (m) as a float array, or a ParameterError: increasing, on the strip."""
        radii = np.asarray(radii, dtype=float)
        tolerance = 1e-9 * (self.outer_radius - self.inner_radius)
        if (radii.ndim != 1 or radii.size < 1 or not np.all(np.isfinite(radii))
                or np.any(np.diff(radii) <= 0.0)
                or radii[0] < self.inner_radius - tolerance
                or radii[-1] > self.outer_radius + tolerance):
            raise ParameterError(
                "radii", radii,
                f"radii must increase within the contact strip {self.inner_radius!r} … "
                f"{self.outer_radius!r} m, got {radii!r}")
        return np.clip(radii, self.inner_radius, self.outer_radius)

    def flux_load(self, radii: np.ndarray):
        """(B, g): B (dofs × radii) the load of a flux piecewise linear between ``radii`` with
        unit value at one of them, ∫ φ_j ψ_i r dr (2π left out); g (radii) its heat 2π ∫ φ_j r dr
        in W per W/m²."""
        points, weights = self.trace.quadrature(radii)
        hats = _hat_functions(radii, points)
        weighted = hats * (weights * points)[:, None]
        return self.trace.evaluation(points).T @ weighted, 2 * math.pi * weighted.sum(axis=0)


def _thin_product(influence: np.ndarray, rise: np.ndarray) -> np.ndarray:
    """influenceᵀ @ rise of two tall thin arrays (dofs × a, dofs × b)."""
    # einsum's own loop, not BLAS: this thin product (41 × 8e3 × 41) took 0.26 s instead of
    # 0.01 s in multithreaded BLAS on 2 busy cores, once per speed of a map
    return np.einsum("ij,ik->jk", influence, rise)


def _unit_loads(size: int, dofs: np.ndarray) -> np.ndarray:
    """(size × dofs) the unit load vectors of ``dofs``, as columns."""
    unit = np.zeros((size, dofs.size))
    unit[dofs, np.arange(dofs.size)] = 1.0
    return unit


def _hat_functions(radii: np.ndarray, points: np.ndarray) -> np.ndarray:
    """(points × radii) values of the piecewise-linear hat functions on ``radii``, constant
    beyond the first and the last radius."""
    if radii.size == 1:
        return np.ones((points.size, 1))
    interval = np.clip(np.searchsorted(radii, points) - 1, 0, radii.size - 2)
    s = np.clip((points - radii[interval]) / (radii[interval + 1] - radii[interval]), 0.0, 1.0)
    hats = np.zeros((points.size, radii.size))
    rows = np.arange(points.size)
    hats[rows, interval] = 1.0 - s
    hats[rows, interval + 1] = s
    return hats


class RingConduction:
    """The rings' conduction at given convection coefficients, factorised (see the module), or,
    made by ``at`` from another one, solved through that one's factorisation."""

    def __init__(self, model: RingsModel, convection_rotating: float,
                 convection_stationary: float, base: RingConduction | None = None):
        self.model = model
        self.convection = {}
        for ring, value in zip(RINGS, (convection_rotating, convection_stationary)):
            name = f"convection_{ring}"
            if finite_number(name, value) < 0.0:
                raise ParameterError(name, value, f"{name} must be >= 0, got {value!r}")
            self.convection[ring] = float(value)
        if not any(self.convection.values()):
            raise ParameterError(
                "convection_rotating", convection_rotating,
                "convection_rotating and convection_stationary are both 0: the rings lose no "
                "heat and have no steady temperature")
        #: each ring's own rows (conduction + convection): its reaction on the strip
        self.ring_matrices = {ring: (model.conductivity[ring]
                                     + self.convection[ring] * model.exchange[ring]).tocsr()
                              for ring in RINGS}
        self._base = base
        if base is None:
            matrix = (self.ring_matrices["rotating"] + self.ring_matrices["stationary"]).tocsc()
            # symmetric: a symmetric fill-reducing ordering (half the fill of the default COLAMD)
            self.factor = splu(matrix, permc_spec="MMD_AT_PLUS_A")
            return
        # K = K_base + U Δ Uᵀ, U the unit columns of the wetted dofs W (only the convection
        # differs): K⁻¹ b = y − Z (I + Δ Z_W)⁻¹ Δ y_W, y = K_base⁻¹ b, Z = K_base⁻¹ U (Woodbury)
        wetted = model.wetted
        self._change = sum((self.convection[ring] - base.convection[ring])
                           * model.exchange[ring] for ring in RINGS)[wetted][:, wetted].toarray()
        self._capacitance = lu_factor(np.eye(wetted.size)
                                      + self._change @ base.wetted_rise[wetted])

    def at(self, convection_rotating: float, convection_stationary: float) -> RingConduction:
        """The same rings at other convection coefficients (W/(m² K)), solved through this
        conduction's factorisation by a low-rank change on the wetted dofs (exact; a speed map's
        next speed, whose Becker coefficients differ): a few dense operations of the wetted
        dofs' size instead of a factorisation and the strip's back-substitutions."""
        base = self if self._base is None else self._base
        return RingConduction(self.model, convection_rotating, convection_stationary, base)

    @cached_property
    def wetted_rise(self) -> np.ndarray:
        """(dofs × wetted dofs) the rise θ (K) for a unit load at each wetted dof: Z of ``at``,
        once per factorised conduction."""
        return self.rise(_unit_loads(self.model.basis.N, self.model.wetted))

    @cached_property
    def wetted_separation(self) -> np.ndarray:
        """(strip trace nodes × wetted dofs) the face separation δ (m) at the strip's dofs for
        a unit load at each wetted dof."""
        return _thin_product(self.model.separation_influence, self.wetted_rise)

    def _changed(self, based: np.ndarray) -> np.ndarray:
        """C⁻¹ Δ y_W of K⁻¹ b = y − Z C⁻¹ Δ y_W (``at``), from y = K_base⁻¹ b (``based``; a
        vector or columns)."""
        return lu_solve(self._capacitance, self._change @ based[self.model.wetted])

    def rise(self, load: np.ndarray) -> np.ndarray:
        """θ = T − T_s (K) at the dofs for a load vector (or columns of them): one
        back-substitution each."""
        if self._base is None:
            return back_substitution(self.factor, load)
        based = self._base.rise(load)
        return based - self._base.wetted_rise @ self._changed(based)

    @cached_property
    def strip_rise(self) -> np.ndarray:
        """(dofs × strip trace nodes) the rise θ (K) for a unit load at each of the strip's
        dofs: every face flux loads only those, so the responses below cost these few
        back-substitutions once, whatever the radii."""
        return self.rise(_unit_loads(self.model.basis.N, self.model.trace.dofs))

    @cached_property
    def _strip_change(self) -> np.ndarray:
        """C⁻¹ Δ (K_base⁻¹ at the strip's unit loads)_W: what ``at`` changes in the strip's
        responses below, through the base's own (no rise of every dof)."""
        return self._changed(self._base.strip_rise)

    @cached_property
    def strip_temperature(self) -> np.ndarray:
        """(strip trace nodes × strip trace nodes) the rise θ (K) at the strip's dofs for a
        unit load at each of them."""
        strip = self.model.trace.dofs
        if self._base is None:
            return self.strip_rise[strip]
        return (self._base.strip_temperature
                - self._base.wetted_rise[strip] @ self._strip_change)

    @cached_property
    def strip_separation(self) -> np.ndarray:
        """(strip trace nodes × strip trace nodes) the face separation δ (m) at the strip's
        dofs for a unit load at each of them (the rings' thermoelasticity)."""
        if self._base is None:
            return _thin_product(self.model.separation_influence, self.strip_rise)
        return (self._base.strip_separation
                - self._base.wetted_separation @ self._strip_change)

    def _strip_load(self, radii):
        radii = self.model.check_radii(radii)
        return radii, self.model.flux_load(radii)[0][self.model.trace.dofs]

    def face_response(self, radii) -> np.ndarray:
        """A (radii × radii), K per W/m²: T_f(radii) = T_s + A @ flux(radii), the flux piecewise
        linear between ``radii`` (m, increasing, on the strip; constant beyond the ends)."""
        radii, load = self._strip_load(radii)
        strip = self.model.trace.dofs
        return self.model.trace.evaluation(radii)[:, strip] @ self.strip_temperature @ load

    def deformation_response(self, radii) -> tuple[np.ndarray, np.ndarray]:
        """(S, c): S (radii × radii, m per W/m²) the face separation δ(radii) = S @ flux and c
        (radii, rad per W/m²) the coning change c @ flux of the thermoelastic rings, for a flux
        piecewise linear between ``radii``."""
        radii, load = self._strip_load(radii)
        strip = self.model.trace.dofs
        separation = self.strip_separation @ load
        return (self.model.trace.evaluation(radii)[:, strip] @ separation,
                self.model.slope[strip] @ separation)

    def solve(self, radii, flux, sealed_temperature: float) -> RingTemperature:
        """The rings' temperature for the face ``flux`` (W/m², at ``radii``, piecewise linear
        between them) with the sealed liquid at ``sealed_temperature`` (K)."""
        model = self.model
        radii = model.check_radii(radii)
        flux = np.asarray(flux, dtype=float)
        if flux.shape != radii.shape or not np.all(np.isfinite(flux)):
            raise ParameterError("flux", flux, f"flux must hold one finite value per radius "
                                               f"({radii.size}), got {flux!r}")
        sealed = positive_number("sealed_temperature", sealed_temperature)
        load, heat = model.flux_load(radii)
        theta = self.rise(load @ flux)
        return self._temperature(radii, flux, sealed, theta, float(heat @ flux))

    def _temperature(self, radii, flux, sealed, theta, heat) -> RingTemperature:
        model, trace = self.model, self.model.trace
        strip = trace.dofs
        reaction = {ring: 2 * math.pi * float(np.sum((self.ring_matrices[ring] @ theta)[strip]))
                    for ring in RINGS}
        points, weights = trace.quadrature()
        area = math.pi * (model.outer_radius ** 2 - model.inner_radius ** 2)
        mean = 2 * math.pi * float((weights * points) @ (trace.evaluation(points) @ theta)) / area
        face = sealed + trace.evaluation(radii) @ theta
        fields = {}
        for ring in RINGS:
            fields[f"{ring}_points"] = model.points(ring)
            fields[f"{ring}_cells"] = model.quad9[ring]
            fields[f"{ring}_temperature"] = sealed + theta[model.nodes[ring]]
        return RingTemperature(
            radii=radii, face_flux=flux, face_temperature=face,
            sealed_temperature=sealed, temperature_mean=sealed + mean,
            temperature_max=max(sealed + float(theta.max()), float(face.max())),
            heat_into_faces=heat,
            heat_rotating_ring=reaction["rotating"], heat_stationary_ring=reaction["stationary"],
            **fields)

    def uniform_flux_conductance(self) -> float:
        """H (W/K): the heat of a uniform face flux over the area-weighted mean rise of the face
        temperature it causes (face → sealed liquid; the global model's ``conductance: auto``)."""
        state = self.solve([self.model.inner_radius], [1.0], 1.0)
        return state.heat_into_faces / (state.temperature_mean - 1.0)
