"""Natural modes of a `LinearModel`: the state-space eigenproblem with the film element's internal
state, classified and reported the way API 684 stability reports read (damped frequency, damping
ratio, log decrement, an unstable flag), beside the undamped modes of the conservative model.

Rows of `Modes` (the ``mode`` dimension):

* one row per undamped mode of the conservative model (M, K + k_el g g^T: dashpots removed, the
  film element at its static stiffness, `LinearModel.static_stiffness`), sorted by undamped
  frequency. Each row holds the two state-space roots that belong to it: a conjugate pair
  (an oscillating mode) or two real roots (overdamped, or a static instability);
* then one row per internal state of the film element (a series element with c_e > 0): its
  real root, the *creep* pole of the film (``internal_pole`` True, ``dominant_dof`` ``"xi"``).

Which roots belong to which undamped mode: the displacement part x of each state-space
eigenvector is compared with the undamped shapes phi (mass-weighted modal assurance criterion
MAC = |phi^T M x|^2 / (phi^T M phi x^H M x)), weighted by (1 - iota), where
iota = |u|^2 / (|u|^2 + |g^T x|^2) is the share of the film's internal compression u in the
element's motion (iota > 1/2 for the creep pole, < 1/2 for a structural mode whenever k_e > 0);
conjugate pairs go to modes first (one pair per mode, optimal assignment), then the real roots
fill the remaining modes two by two and the internal rows one by one (optimal assignment again).

Per row, with lambda the least stable root (largest real part):

* ``damped_frequency`` = |Im lambda| / 2 pi (0 for real roots);
* ``damping_ratio``: -Re lambda / |lambda| for a pair; for two real roots of one mode the
  quadratic's zeta = -(l1 + l2) / (2 sqrt(l1 l2)) (> 1, overdamped); -Re lambda / |lambda| = +-1
  for a single real root (internal pole) and for a real pair with a positive root (-1);
* ``log_decrement`` = 2 pi zeta / sqrt(1 - zeta^2) (API 684's delta): +inf for zeta >= 1
  (non-oscillating decay), -inf for zeta <= -1 (divergence), < 0 for a growing oscillation;
* ``decay_rate`` = -Re lambda (1/s): negative when the row grows;
* ``kind``: ``oscillating``, ``overdamped``, ``creep`` (internal pole), ``rigid body`` (a zero
  root), ``statically unstable`` (a positive real root: divergence, e.g. a negative film
  stiffness), ``dynamically unstable`` (a growing oscillation);
* ``unstable``: a root with Re lambda > ``UNSTABLE_TOLERANCE`` |lambda| + 64 eps rho, rho the
  spectral radius of the row's coordinate group (round-off of an undamped model is not growth);
  a root with |lambda| <= ``ZERO_ROOT`` omega_max (the group's highest undamped frequency) is a
  zero (rigid-body) root, neutral, whatever its sign or imaginary part.

The seal's springs never join different directions, so the coordinates fall apart into
independent groups (axial x, radial y, radial z, torsion). Modes are computed group by group:
the y and z groups are identical, and solving them together would return arbitrary mixtures of
the two degenerate partners instead of a pure y mode and a pure z mode.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg
from scipy.sparse.csgraph import connected_components

from dynamics.film import INTERNAL
from dynamics.quantities import Quantities, quantity
from dynamics.system import LinearModel
from dynamics.validation import ParameterError

#: A root grows when Re lambda exceeds this fraction of |lambda| (plus a round-off floor).
UNSTABLE_TOLERANCE = 1e-9
#: A root is zero (rigid body) when |lambda| is below this fraction of its group's highest undamped
#: frequency. Round-off moves a zero eigenvalue of K by eps |K|, so a zero root by sqrt(eps) omega_max
#: (1.5e-8 omega_max), real or imaginary, of either sign, as the BLAS happens to round: 8x that.
#: Not the state-space spectral radius: a film damper's fast real root inflates it by 1e4.
ZERO_ROOT = 8 * math.sqrt(np.finfo(float).eps)

KINDS = ("oscillating", "overdamped", "creep", "rigid body", "statically unstable",
         "dynamically unstable")


def coordinate_groups(M: np.ndarray, C: np.ndarray, K: np.ndarray,
                      gap: np.ndarray | None = None) -> list[np.ndarray]:
    """Index arrays of the groups of coordinates that M, C, K (and the film element's gap
    vector `gap`, which joins its two coordinates) leave uncoupled."""
    coupled = (M != 0) | (C != 0) | (K != 0)
    if gap is not None:
        coupled = coupled | (np.outer(gap, gap) != 0)
    count, label = connected_components(coupled, directed=False)
    return [np.flatnonzero(label == group) for group in range(count)]


def undamped_modes(M: np.ndarray, K: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Natural angular frequencies (rad/s, ascending) and mass-normalised shapes (dof x mode,
    Phi^T M Phi = I) of K phi = omega^2 M phi, solved per uncoupled group; a negative
    omega^2 (a statically unstable mode) gives omega = 0."""
    omega, shapes = _undamped_by_group(M, K, coordinate_groups(M, np.zeros_like(M), K))
    order = np.argsort(omega, kind="stable")
    return omega[order], shapes[:, order]


def _undamped_by_group(M, K, groups):
    n = M.shape[0]
    omega = np.empty(n)
    shapes = np.zeros((n, n))
    column = 0
    for group in groups:
        block = np.ix_(group, group)
        eigenvalues, vectors = scipy.linalg.eigh(K[block], M[block])
        # a rigid-body mode comes out as a tiny negative round-off eigenvalue
        width = len(group)
        omega[column:column + width] = np.sqrt(np.clip(eigenvalues, 0.0, None))
        shapes[group, column:column + width] = vectors
        column += width
    return omega, shapes


@dataclass(frozen=True, eq=False)
class Modes(Quantities):
    """Natural modes of one model (module docstring): undamped rows sorted by undamped
    frequency, then the film element's internal poles."""

    dof: tuple[str, ...] = quantity("-", "generalized coordinates", ("dof",))
    undamped_frequency: np.ndarray = quantity(
        "Hz", "undamped natural frequency of the conservative model (film element at its static "
        "stiffness; nan for an internal pole)", ("mode",))
    damped_frequency: np.ndarray = quantity(
        "Hz", "damped natural frequency |Im lambda|/2pi (0: a non-oscillating row)", ("mode",))
    damping_ratio: np.ndarray = quantity(
        "1", "damping ratio (> 1 overdamped, < 0 growing, nan rigid body)", ("mode",))
    log_decrement: np.ndarray = quantity(
        "1", "logarithmic decrement 2 pi zeta / sqrt(1 - zeta^2) (inf: no oscillation; "
        "< 0: unstable)", ("mode",))
    decay_rate: np.ndarray = quantity(
        "1/s", "-Re lambda of the least stable root (negative: growing)", ("mode",))
    kind: tuple[str, ...] = quantity(
        "-", "oscillating, overdamped, creep, rigid body, statically unstable or dynamically "
        "unstable", ("mode",))
    unstable: np.ndarray = quantity("1", "a root of the row grows", ("mode",))
    internal_pole: np.ndarray = quantity(
        "1", "the row is the film element's internal (creep) pole", ("mode",))
    shapes: np.ndarray = quantity(
        "m/sqrt(kg) or rad/sqrt(kg m^2)", "mass-normalised undamped mode shape (an internal "
        "pole: the displacement part of its eigenvector)", ("dof", "mode"))
    damped_shapes: np.ndarray = quantity(
        "1", "displacement part of the state-space eigenvector of the least stable root, "
        "largest component 1", ("dof", "mode"))
    energy_fraction: np.ndarray = quantity(
        "1", "each coordinate's share of the mode's kinetic energy", ("dof", "mode"))
    dominant_dof: tuple[str, ...] = quantity(
        "-", "coordinate with the largest share of the mode's kinetic energy (xi: the film "
        "element's internal pole)", ("mode",))
    eigenvalues: np.ndarray = quantity(
        "1/s", "the state-space roots of the row, least stable first (an internal pole: the "
        "root and nan)", ("mode", "root"))

    @property
    def torsional(self) -> np.ndarray:
        """Boolean (mode,): modes dominated by a torsion coordinate (theta1, theta2)."""
        return np.array([name.startswith("theta") for name in self.dominant_dof])

    @property
    def roots(self) -> np.ndarray:
        """Every state-space root (1/s), flat, without the nan padding of internal rows."""
        flat = np.ravel(self.eigenvalues)
        return flat[~np.isnan(flat)]

    @property
    def stable(self) -> bool:
        """No root grows."""
        return not bool(np.any(self.unstable))

    @property
    def statically_unstable(self) -> bool:
        """A positive real root (divergence without oscillation)."""
        return "statically unstable" in self.kind

    @property
    def dynamically_unstable(self) -> bool:
        """A growing oscillation (negative log decrement)."""
        return "dynamically unstable" in self.kind

    def least_stable(self, oscillating_only: bool = False) -> int:
        """Row with the smallest decay rate (of the oscillating rows only if asked; -1 if none)."""
        rows = [k for k in range(len(self.kind))
                if not oscillating_only or self.kind[k] in ("oscillating", "dynamically unstable")]
        if not rows:
            return -1
        return min(rows, key=lambda k: self.decay_rate[k])

    def stability_message(self, speed: float | None = None) -> str:
        """One sentence for a log or a report: "statically unstable at 1200 r/min: ...",
        "dynamically unstable ..." or "stable ..., least damped ..."; `speed` in rad/s."""
        at = "" if speed is None else f" at {float(speed) * 30.0 / math.pi:.6g} r/min"
        unstable = [k for k in range(len(self.kind)) if self.unstable[k]]
        if unstable:
            kinds = sorted({self.kind[k] for k in unstable}, key=KINDS.index)
            details = "; ".join(self._describe(k) for k in unstable)
            return f"{' and '.join(kinds)}{at}: {details}"
        k = self.least_stable(oscillating_only=True)
        least = "" if k < 0 else f"; least damped: {self._describe(k)}"
        return f"stable{at}{least}"

    def _describe(self, k: int) -> str:
        root = self.eigenvalues[k, 0]
        where = ("the film element's creep pole" if self.internal_pole[k]
                 else f"mode {k + 1} ({self.dominant_dof[k]})")
        if self.damped_frequency[k] > 0:
            return (f"{where} at {self.damped_frequency[k]:.6g} Hz, log decrement "
                    f"{self.log_decrement[k]:.3g} (damping ratio {self.damping_ratio[k]:.3g})")
        return f"{where}, real root {root.real:+.4g} 1/s"

    def to_table(self) -> list[dict]:
        """One row per mode: frequencies (Hz), damping ratio, log decrement, kind, unstable,
        dominant coordinate and its share."""
        return [{"mode": k + 1,
                 "undamped_frequency_hz": float(self.undamped_frequency[k]),
                 "damped_frequency_hz": float(self.damped_frequency[k]),
                 "damping_ratio": float(self.damping_ratio[k]),
                 "log_decrement": float(self.log_decrement[k]),
                 "decay_rate_per_s": float(self.decay_rate[k]),
                 "kind": self.kind[k],
                 "unstable": bool(self.unstable[k]),
                 "dominant_dof": self.dominant_dof[k],
                 "dominant_energy_fraction": float(self.energy_fraction[:, k].max())}
                for k in range(len(self.kind))]

    def plot(self, ax=None):
        """Kinetic-energy share of each coordinate (rows) in each mode (columns, labelled by
        frequency), `dynamics.figures.mode_energy`; draws into `ax` if given. Returns the axes."""
        from dynamics import figures

        if ax is not None:
            return figures.draw_mode_energy(ax, self)
        return figures.mode_energy(self).axes[0]


def natural_modes(model: LinearModel) -> Modes:
    """Undamped and damped natural modes of `model` (see `Modes` and the module docstring);
    ValueError unless M is symmetric positive definite and K, C are symmetric."""
    M, C, K = (np.asarray(matrix, dtype=float) for matrix in (model.M, model.C, model.K))
    for name, matrix in (("M", M), ("C", C), ("K", K)):
        if not np.allclose(matrix, matrix.T, rtol=1e-10, atol=1e-12 * np.abs(matrix).max()):
            raise ParameterError(f"model.{name} must be symmetric, got {matrix.tolist()!r}",
                                 name, matrix)
    if np.linalg.eigvalsh(M).min() <= 0.0:
        raise ParameterError(f"model.M must be positive definite, got {M.tolist()!r}", "M", M)
    n, s = len(model.dof), model.internal_states
    gap = model.gap
    static = model.static_stiffness
    A, _ = model.state_matrices()
    groups = coordinate_groups(M, C, K, gap)

    # (undamped omega, undamped shape, roots, their displacement parts, internal?, rho, zero root)
    rows = []
    for group in groups:
        block = np.ix_(group, group)
        eigenvalues, vectors = scipy.linalg.eigh(static[block], M[block])
        omega = np.sqrt(np.clip(eigenvalues, 0.0, None))
        shapes = np.zeros((n, len(group)))
        shapes[group] = vectors
        internal = s == 1 and bool(np.any(gap[group] != 0))
        states = np.concatenate([group, n + group, [2 * n] if internal else []]).astype(int)
        roots, eigenvectors = scipy.linalg.eig(A[np.ix_(states, states)])
        rho = float(np.abs(roots).max(initial=0.0))
        zero_root = ZERO_ROOT * float(omega.max(initial=0.0)) + 64 * np.finfo(float).eps * rho
        m = len(group)
        displacement = np.zeros((n, roots.size), dtype=complex)
        displacement[group] = eigenvectors[:m]
        internal_part = eigenvectors[2 * m] if internal else np.zeros(roots.size)
        assigned = _assign(roots, displacement, internal_part, shapes, M, gap, internal)
        for k, indices in enumerate(assigned):
            is_internal = k == m
            rows.append((math.nan if is_internal else omega[k],
                         None if is_internal else shapes[:, k],
                         roots[indices], displacement[:, indices], is_internal, rho, zero_root))

    structural = sorted((r for r in rows if not r[4]), key=lambda r: r[0])
    rows = structural + [r for r in rows if r[4]]
    return _modes(model.dof, M, rows)


def _assign(roots, displacement, internal_part, shapes, M, gap, internal):
    """Root indices per undamped mode (two each) and, if `internal`, per internal row (one)."""
    from scipy.optimize import linear_sum_assignment  # here, not at the top: slow to import

    m = shapes.shape[1]
    overlap = np.abs(shapes.T @ M @ displacement) ** 2
    norms = np.real(np.einsum("ik,ij,jk->k", displacement.conj(), M, displacement))
    mac = overlap / np.where(norms > 0, norms, 1.0)
    if internal:
        film = np.abs(internal_part) ** 2
        element = np.abs(gap @ displacement) ** 2
        iota = film / np.where(film + element > 0, film + element, 1.0)
    else:
        iota = np.zeros(roots.size)
    structural_score = (1.0 - iota) * mac  # (mode, root)

    upper = np.flatnonzero(roots.imag > 0)
    real = np.flatnonzero(roots.imag == 0)
    conjugate = {}
    for i in upper:  # LAPACK returns a pair as exact conjugates, adjacent
        j = int(np.argmin(np.abs(roots - np.conj(roots[i])) + np.where(roots.imag < 0, 0, np.inf)))
        conjugate[i] = j
    assigned = {k: [] for k in range(m + int(internal))}
    taken = np.zeros(m, dtype=bool)
    if upper.size:
        modes_of, pairs_of = linear_sum_assignment(-structural_score[:, upper])
        for mode, pair in zip(modes_of, pairs_of):
            i = upper[pair]
            assigned[mode] = [i, conjugate[i]]
            taken[mode] = True
    free = np.flatnonzero(~taken)
    slots = [(mode, structural_score[mode]) for mode in free for _ in range(2)]
    if internal:
        slots.append((m, iota))
    if real.size:
        score = np.array([row[real] for _, row in slots])
        slot_of, root_of = linear_sum_assignment(-score)
        for slot, root in zip(slot_of, root_of):
            assigned[slots[slot][0]].append(real[root])
    return [np.array(assigned[k], dtype=int) for k in range(m + int(internal))]


def _row_numbers(roots: np.ndarray, internal: bool, rho: float, zero_root: float):
    """kind, damped frequency (rad/s), zeta, log decrement, decay rate, unstable, and the order
    of `roots` that puts the least stable (of a pair: the upper member) first."""
    order = np.argsort(-roots.real, kind="stable")  # least stable first
    if roots.size == 2 and roots[order[0]].imag < 0:  # the upper member of a pair first
        order = order[::-1]
    roots = roots[order]
    lead = roots[0]
    zero = np.abs(roots) <= zero_root
    round_off = UNSTABLE_TOLERANCE * np.abs(roots) + 64 * np.finfo(float).eps * rho
    growing = (roots.real > round_off) & ~zero
    unstable = bool(growing.any())
    # zero roots first: round-off turns a rigid body's double zero into +-1e-14 i as often as not
    oscillating = roots.size == 2 and not zero.any() and abs(roots[0].imag) > round_off[0]
    if oscillating:
        # an undamped pair comes out with a real part of either sign at round-off level
        zeta = 0.0 if abs(lead.real) <= round_off[0] else -lead.real / abs(lead)
        kind = "dynamically unstable" if unstable else "oscillating"
        frequency = abs(lead.imag)
    else:
        frequency = 0.0
        if unstable:
            kind, zeta = "statically unstable", -1.0
        elif zero.any():
            kind, zeta = "rigid body", math.nan
        elif internal:
            kind, zeta = "creep", 1.0
        else:
            kind = "overdamped"
            product = abs(roots[0] * roots[1])
            zeta = float(-np.real(roots.sum()) / (2 * np.sqrt(product)))
    if math.isnan(zeta):
        delta = math.nan
    elif zeta >= 1.0:
        delta = math.inf
    elif zeta <= -1.0:
        delta = -math.inf
    else:
        delta = 2 * math.pi * zeta / math.sqrt(1 - zeta**2)
    decay = 0.0 if zero[0] else -float(lead.real)
    return kind, frequency, float(zeta), delta, decay, unstable, order


def _modes(dof, M, rows) -> Modes:
    n, count = len(dof), len(rows)
    undamped = np.empty(count)
    shapes = np.zeros((n, count))
    damped_shapes = np.zeros((n, count), dtype=complex)
    eigenvalues = np.full((count, 2), np.nan, dtype=complex)
    numbers = []
    for k, (omega, shape, roots, vectors, internal, rho, zero_root) in enumerate(rows):
        kind, frequency, zeta, delta, decay, unstable, order = _row_numbers(roots, internal, rho,
                                                                            zero_root)
        numbers.append((kind, frequency, zeta, delta, decay, unstable, internal))
        eigenvalues[k, :roots.size] = roots[order]
        vector = vectors[:, order[0]]
        largest = vector[np.argmax(np.abs(vector))]
        damped_shapes[:, k] = vector / largest if largest != 0 else vector
        undamped[k] = omega / (2 * np.pi)
        if shape is None:  # internal pole: its (real) displacement part, mass-normalised
            real = np.real(damped_shapes[:, k])
            norm = math.sqrt(max(real @ M @ real, 0.0))
            shape = real / norm if norm > 0 else real
        shapes[:, k] = shape
    energy = shapes * (M @ shapes)
    dominant = tuple(INTERNAL if numbers[k][6] else dof[i]
                     for k, i in enumerate(np.argmax(energy, axis=0)))
    kinds, frequency, zeta, delta, decay, unstable, internal = (zip(*numbers) if numbers
                                                                else ((),) * 7)
    return Modes(dof=tuple(dof), undamped_frequency=undamped,
                 damped_frequency=np.array(frequency, dtype=float) / (2 * np.pi),
                 damping_ratio=np.array(zeta, dtype=float),
                 log_decrement=np.array(delta, dtype=float),
                 decay_rate=np.array(decay, dtype=float), kind=tuple(kinds),
                 unstable=np.array(unstable, dtype=bool),
                 internal_pole=np.array(internal, dtype=bool),
                 shapes=shapes, damped_shapes=damped_shapes, energy_fraction=energy,
                 dominant_dof=dominant, eigenvalues=eigenvalues)
