"""Lateral bending of the shaft at the two ring positions (paper section 3.3, eqs. 7-8).

The shaft is a simply supported Euler-Bernoulli beam (supports at x = 0 and x = length). The
stationary ring's force acts at ``stationary_ring_position`` (the paper's L1 = 0.2 m), the rotating
ring's at ``rotating_ring_position`` (L1 + L2 = 0.35 m). Matrices are ordered (stationary ring,
rotating ring).

Three computations of the same thing:

* `point_load_deflection` -- the textbook deflection of a simply supported beam under a point load
  (e.g. Roark, Table 8.1 case 1e); `shaft_flexibility` superposes it at the two points (eq. 7) and
  `shaft_stiffness` inverts it (eq. 8). The paper's printed eq. (7) terms are this formula written
  in L1, L2, L3 (checked in the tests), with deflection counted negative along the force.
* `beam_fe_flexibility` -- an independent finite-element model (scikit-fem cubic Hermite beam
  elements) with nodes at the ring positions. Hermite elements reproduce the piecewise-cubic
  point-load solution exactly, so the two agree to round-off; `hermite_beam_flexibility` on a mesh
  *without* nodes there converges at third order instead (measured in the tests).
* `paper_comparison` -- ours beside the paper's printed matrix ``PAPER_SHAFT_STIFFNESS``, with the
  reading that would be needed to reproduce it.

The model keeps both stations of the 2x2 matrix (`dynamics.network`, shaft model
``"two_station"``: the stationary-ring station is a massless coordinate condensed out exactly).
`condensed_stiffness` is the earlier one-station reading (``"rotating_station"``), kept for
comparison (`dynamics.model.shaft_station_comparison`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

from dynamics.quantities import Quantities, quantity
from dynamics.validation import ParameterError, positive

#: The paper's printed lateral stiffness matrix of the shaft (N/m), (stationary, rotating) order.
#: Its diagonal is negative: no stable elastic structure has that (see `paper_comparison`).
PAPER_SHAFT_STIFFNESS = np.array([[-6.1078e9, 5.1937e9], [5.1937e9, -4.6551e9]])
PAPER_SHAFT_STIFFNESS.flags.writeable = False


@dataclass(frozen=True)
class ShaftParameters:
    """Simply supported solid round shaft (paper Table 1; `youngs_modulus` is not in the paper).

    diameter (m), length (m, between the supports), youngs_modulus (Pa), and the ring positions
    (m from the left support, strictly between the supports and distinct). Field names are the
    config keys under ``shaft``.
    """

    diameter: float
    length: float
    youngs_modulus: float
    stationary_ring_position: float
    rotating_ring_position: float

    def __post_init__(self):
        for name in ("diameter", "length", "youngs_modulus",
                     "stationary_ring_position", "rotating_ring_position"):
            object.__setattr__(self, name, positive(name, getattr(self, name)))
        for name in ("stationary_ring_position", "rotating_ring_position"):
            if getattr(self, name) >= self.length:
                raise ParameterError(f"{name} must lie between the supports (< length = "
                                     f"{self.length} m), got {getattr(self, name)!r}", name,
                                     getattr(self, name))
        if self.stationary_ring_position == self.rotating_ring_position:
            raise ParameterError("stationary_ring_position and rotating_ring_position must "
                                 f"differ, both are {self.rotating_ring_position!r}",
                                 "rotating_ring_position", self.rotating_ring_position)

    @property
    def second_moment_of_area(self) -> float:
        """I = pi d^4 / 64 (m^4), the solid circle about a diameter."""
        return np.pi * self.diameter**4 / 64.0

    @property
    def bending_rigidity(self) -> float:
        """E I (N m^2)."""
        return self.youngs_modulus * self.second_moment_of_area

    @property
    def ring_positions(self) -> np.ndarray:
        """(stationary, rotating) ring positions (m)."""
        return np.array([self.stationary_ring_position, self.rotating_ring_position])


def paper_shaft(youngs_modulus: float = 2.1e11) -> ShaftParameters:
    """Table 1: d = 57 mm, L = 1.5 m, rings at L1 = 0.2 m and L1 + L2 = 0.35 m; steel E assumed."""
    return ShaftParameters(diameter=0.057, length=1.5, youngs_modulus=youngs_modulus,
                           stationary_ring_position=0.2, rotating_ring_position=0.35)


def point_load_deflection(shaft: ShaftParameters, load_position: float, x) -> np.ndarray:
    """Deflection (m/N, along the load) at `x` (m) of the simply supported shaft per unit point
    load at `load_position` (m): with b = L - a,

        v(x) = b x (L^2 - b^2 - x^2) / (6 E I L)                     for x <= a,
        v(x) = [b x (L^2 - b^2 - x^2) + L (x - a)^3] / (6 E I L)     for x >= a.
    """
    return _point_load_deflection(shaft.bending_rigidity, shaft.length, load_position,
                                  np.asarray(x, dtype=float))


def _point_load_deflection(bending_rigidity, length, load_position, x):
    b = length - load_position
    beyond = np.clip(x - load_position, 0.0, None)
    return (b * x * (length**2 - b**2 - x**2) + length * beyond**3) / (
        6.0 * bending_rigidity * length)


def _flexibility(bending_rigidity: float, length: float, positions) -> np.ndarray:
    """Superposition (eq. 7): column j = deflections at `positions` under a unit load at j."""
    positions = np.asarray(positions, dtype=float)
    return np.column_stack([_point_load_deflection(bending_rigidity, length, a, positions)
                            for a in positions])


def shaft_flexibility(shaft: ShaftParameters) -> np.ndarray:
    """2x2 flexibility (m/N) at the (stationary, rotating) ring positions, eq. (7)."""
    return _flexibility(shaft.bending_rigidity, shaft.length, shaft.ring_positions)


def shaft_stiffness(shaft: ShaftParameters) -> np.ndarray:
    """2x2 lateral stiffness (N/m) at the ring positions, the inverse of the flexibility (eq. 8)."""
    return np.linalg.inv(shaft_flexibility(shaft))


def point_load_slope(shaft: ShaftParameters, load_position: float, x) -> np.ndarray:
    """Slope dv/dx (rad/N) at `x` (m) per unit point load at `load_position`: the derivative of
    `point_load_deflection`, [b (L^2 - b^2 - 3 x^2) + 3 L <x - a>^2] / (6 E I L)."""
    x = np.asarray(x, dtype=float)
    b = shaft.length - load_position
    beyond = np.clip(x - load_position, 0.0, None)
    return (b * (shaft.length**2 - b**2 - 3 * x**2) + 3 * shaft.length * beyond**2) / (
        6.0 * shaft.bending_rigidity * shaft.length)


def angular_flexibility(shaft: ShaftParameters) -> float:
    """Rotation (rad) at the rotating ring's station per unit moment (N m) there, both stations
    otherwise free: (a^3 + b^3) / (3 E I L^2) with b = L - a (the unit-load integral of the
    moment line x/L, (L - x)/L)."""
    a = shaft.rotating_ring_position
    b = shaft.length - a
    return (a**3 + b**3) / (3.0 * shaft.bending_rigidity * shaft.length**2)


def shaft_flexibility_with_slope(shaft: ShaftParameters) -> np.ndarray:
    """3x3 flexibility of the shaft over (force at the stationary ring, force at the rotating
    ring, moment at the rotating ring) -> (deflection, deflection, slope there): m/N, m/(N m),
    rad/N, rad/(N m). The slope column is the slope row by Maxwell's reciprocity."""
    flexibility = np.zeros((3, 3))
    flexibility[:2, :2] = shaft_flexibility(shaft)
    slope = [point_load_slope(shaft, a, shaft.rotating_ring_position) for a in shaft.ring_positions]
    flexibility[2, :2] = flexibility[:2, 2] = slope
    flexibility[2, 2] = angular_flexibility(shaft)
    return flexibility


def shaft_stiffness_with_slope(shaft: ShaftParameters) -> np.ndarray:
    """3x3 stiffness over (deflection at the stationary ring, deflection at the rotating ring,
    slope at the rotating ring) (N/m, N/rad, N m/rad): what the tilt model's rotating-ring seat
    sits on. Its slope condensed out moment-free is `shaft_stiffness`."""
    return np.linalg.inv(shaft_flexibility_with_slope(shaft))


def check_shaft_stiffness(stiffness) -> np.ndarray:
    """`stiffness` as a float array if it is a finite, symmetric and positive definite 2x2
    (deflections at the two ring stations) or 3x3 (and the slope at the rotating ring,
    `shaft_stiffness_with_slope`) matrix: a stable elastic shaft; else ParameterError naming
    ``shaft_stiffness`` -- the paper's printed matrix (negative diagonal) is rejected here."""
    try:
        matrix = np.array(stiffness, dtype=float)
    except (TypeError, ValueError):
        matrix = np.full((0,), np.nan)
    if matrix.shape not in ((2, 2), (3, 3)) or not np.all(np.isfinite(matrix)):
        raise ParameterError(f"shaft_stiffness must be a finite 2x2 or 3x3 matrix (N/m, with the "
                             f"slope N/rad, N m/rad), got {stiffness!r}", "shaft_stiffness",
                             stiffness)
    if not np.allclose(matrix, matrix.T, rtol=1e-9, atol=0.0):
        raise ParameterError(f"shaft_stiffness must be symmetric, got {matrix.tolist()!r}",
                             "shaft_stiffness", stiffness)
    if np.any(np.linalg.eigvalsh((matrix + matrix.T) / 2) <= 0.0):
        raise ParameterError("shaft_stiffness must be positive definite (a stable elastic "
                             f"shaft), got {matrix.tolist()!r}", "shaft_stiffness", stiffness)
    return matrix


def condensed_stiffness(stiffness: np.ndarray) -> float:
    """Lateral stiffness (N/m) of the shaft at the rotating ring with the stationary-ring
    station force-free: static condensation of the 2x2 matrix onto its second entry,

        k = K22 - K12^2 / K11 = 1 / delta22.

    This is the earlier one-station reading of the model (shaft model ``"rotating_station"``):
    one lateral shaft coordinate y3 at the rotating ring, k_ey2 lumped there too. It is exact
    for a static load applied at the rotating ring alone. The default model keeps both stations
    instead (`dynamics.network`), where k_ey2 acts at the stationary-ring station.

    ParameterError unless `stiffness` is a finite, symmetric, positive definite 2x2 (or, with
    the slope, 3x3) matrix.
    """
    return float(1.0 / np.linalg.inv(check_shaft_stiffness(stiffness))[1, 1])


def hermite_beam_flexibility(shaft: ShaftParameters, nodes, points) -> np.ndarray:
    """Flexibility (m/N) between `points` (m) of the shaft modelled by cubic Hermite beam elements
    (scikit-fem ``ElementLineHermite``) on the mesh `nodes` (m, must include 0 and the length).

    Stiffness a(u, v) = integral of E I u'' v'' dx; simply supported = deflection (not slope)
    zero at both ends. A unit point load at p is the load vector of the basis values at p, and
    the deflection at q is the FE solution's value there (both from ``Basis.probes``).
    """
    # scikit-fem serves only this check: importing it here keeps `import dynamics` light
    from skfem import Basis, BilinearForm, ElementLineHermite, MeshLine
    from skfem.helpers import dd, ddot

    nodes = np.unique(np.asarray(nodes, dtype=float))
    if nodes[0] != 0.0 or nodes[-1] != shaft.length:
        raise ParameterError(f"nodes must span the shaft from 0 to {shaft.length} m, "
                         f"got [{nodes[0]!r}, {nodes[-1]!r}]", "nodes", nodes)

    @BilinearForm
    def bending(u, v, _):
        return ddot(dd(u), dd(v))

    basis = Basis(MeshLine(nodes), ElementLineHermite())
    stiffness = shaft.bending_rigidity * bending.assemble(basis)
    unit_loads = basis.probes(np.atleast_2d(np.asarray(points, dtype=float))).toarray().T
    supported = basis.get_dofs().nodal["u"]
    free = np.setdiff1d(np.arange(stiffness.shape[0]), supported)
    loads = unit_loads[free]
    deflections = scipy.linalg.solve(stiffness[free][:, free].toarray(), loads, assume_a="pos")
    return loads.T @ deflections


def beam_fe_flexibility(shaft: ShaftParameters, elements: int) -> np.ndarray:
    """2x2 flexibility (m/N) at the ring positions by `hermite_beam_flexibility` on a mesh of
    about `elements` elements with nodes at both ring positions.

    Each of the three spans gets a share of the elements proportional to its length, so no
    element is much shorter than the others (a sliver would only add round-off).
    """
    if isinstance(elements, bool) or not isinstance(elements, (int, np.integer)) or elements < 3:
        raise ParameterError(f"elements must be an integer >= 3, got {elements!r}", "elements",
                             elements)
    breaks = np.concatenate([[0.0], np.sort(shaft.ring_positions), [shaft.length]])
    pieces = [np.linspace(left, right, max(1, round(elements * (right - left) / shaft.length)) + 1)
              for left, right in zip(breaks[:-1], breaks[1:])]
    return hermite_beam_flexibility(shaft, np.concatenate(pieces), shaft.ring_positions)


@dataclass(frozen=True, eq=False)
class ShaftComparison(Quantities):
    """Our shaft stiffness beside the paper's printed one, and what would reproduce the paper's.

    ``sign_flip_youngs_modulus`` is the E that brings ours closest to -paper (least squares)
    with Table 1's geometry, ``sign_flip_residual`` the relative misfit left (0 = reproduced);
    ``reproducing_positions`` are load points on the same simply supported span at which -paper
    *is* the inverse of a beam flexibility, ``reproducing_youngs_modulus`` the E it then needs
    (with this diameter) and ``reproducing_residual`` the relative misfit of that fit.
    """

    ours: np.ndarray = quantity("N/m", "lateral stiffness at the ring stations (inverse "
                                "flexibility, eq. 8)", ("ring", "ring_j"))
    paper: np.ndarray = quantity("N/m", "the paper's printed stiffness matrix", ("ring", "ring_j"))
    ours_eigenvalues: np.ndarray = quantity("N/m", "eigenvalues of ours", ("ring",))
    paper_eigenvalues: np.ndarray = quantity("N/m", "eigenvalues of the paper's", ("ring",))
    sign_flip_youngs_modulus: float = quantity("Pa", "E bringing ours closest to minus the "
                                               "paper's (least squares)")
    sign_flip_residual: float = quantity("1", "relative misfit left at that E")
    reproducing_positions: tuple[float, float] = quantity(
        "m", "load points at which minus the paper's matrix is a simply supported beam's "
        "stiffness", ("ring",))
    reproducing_youngs_modulus: float = quantity("Pa", "E those load points need with this "
                                                 "diameter")
    reproducing_residual: float = quantity("1", "relative misfit of that fit")

    def to_table(self) -> list[dict]:
        """Rows {quantity, ours, paper, unit} for the docs / a report."""
        rows = [{"quantity": f"K{i + 1}{j + 1}", "ours": float(self.ours[i, j]),
                 "paper": float(self.paper[i, j]), "unit": "N/m"}
                for i in range(2) for j in range(i, 2)]
        rows += [{"quantity": f"eigenvalue {k + 1}", "ours": float(self.ours_eigenvalues[k]),
                  "paper": float(self.paper_eigenvalues[k]), "unit": "N/m"} for k in range(2)]
        return rows


def paper_comparison(shaft: ShaftParameters) -> ShaftComparison:
    """Compare `shaft_stiffness(shaft)` with ``PAPER_SHAFT_STIFFNESS`` and search for a reading
    that reproduces the paper's matrix.

    The paper's matrix is negative definite (both eigenvalues negative), while a stable beam's
    stiffness is positive definite. Its signs are those of the inverse of the *signed*
    deflections of eq. (7) (deflection negative along the force), i.e. a sign slip. The
    sign-flipped matrix is positive definite, but no Young's modulus turns ours into it: the
    shape (ratios of the entries) depends only on where the loads act, and Table 1's positions
    give another shape. Fitting the positions instead finds load points at which -paper is a
    simply supported beam's stiffness -- for Table 1's shaft 0.469 m and 0.656 m with
    E = 3.1e13 Pa, neither Table 1's positions nor a steel -- so we compute the matrix from
    Table 1 and treat the paper's as unexplained.
    """
    from scipy.optimize import least_squares  # here, not at the top: slow to import

    ours = shaft_stiffness(shaft)
    target = -PAPER_SHAFT_STIFFNESS

    def best_modulus(positions):
        # stiffness is linear in E: the matrix at E = 1 Pa, scaled, is the least-squares fit
        shape = np.linalg.inv(_flexibility(shaft.second_moment_of_area, shaft.length, positions))
        modulus = np.sum(shape * target) / np.sum(shape * shape)
        residual = np.linalg.norm(modulus * shape - target) / np.linalg.norm(target)
        return modulus, residual

    target_flexibility = np.linalg.inv(target)
    target_ratios = target_flexibility[[0, 1], [1, 1]] / target_flexibility[0, 0]

    def ratio_misfit(positions):
        flexibility = _flexibility(1.0, shaft.length, positions)
        return flexibility[[0, 1], [1, 1]] / flexibility[0, 0] - target_ratios

    span = shaft.length
    fit = least_squares(ratio_misfit, shaft.ring_positions, bounds=(0.01 * span, 0.99 * span),
                        xtol=1e-14, ftol=1e-14, gtol=1e-14)
    sign_flip_modulus, sign_flip_residual = best_modulus(shaft.ring_positions)
    reproducing_modulus, reproducing_residual = best_modulus(fit.x)
    return ShaftComparison(
        ours=ours, paper=PAPER_SHAFT_STIFFNESS.copy(),
        ours_eigenvalues=np.linalg.eigvalsh(ours),
        paper_eigenvalues=np.linalg.eigvalsh(PAPER_SHAFT_STIFFNESS),
        sign_flip_youngs_modulus=float(sign_flip_modulus),
        sign_flip_residual=float(sign_flip_residual),
        reproducing_positions=(float(fit.x[0]), float(fit.x[1])),
        reproducing_youngs_modulus=float(reproducing_modulus),
        reproducing_residual=float(reproducing_residual))
