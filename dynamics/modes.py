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

Whirl (``whirl``): of a row's least stable root lambda = sigma + i w (w > 0) with displacement
part x, each body's lateral pair (radial y, z and tilt y, z; `dynamics.coordinates`) moves as
Re(x e^{lambda t}); its complex coordinate y + i z = ((x_y + i x_z) e^{lambda t} +
conj(x_y - i x_z) e^{conj lambda t}) / 2 splits into a forward circle (turning from y to z, the
direction of a positive shaft speed) of size |x_y + i x_z| and a backward one of size
|x_y - i x_z|. Summed over the pairs (squared), the larger one names the whirl; ``none`` for a
planar motion (equal to ``WHIRL_TOLERANCE``), a real root or a row whose lateral pairs hold
less than ``LATERAL_SHARE`` of its kinetic energy.

Circulatory and gyroscopic terms. With tilt the film's moments are cross-coupled (K_yz = -K_zy)
and the rotating ring is gyroscopic (C skew-symmetric): the state-space roots take both exactly;
the undamped reference that numbers the modes is the symmetric part of the static stiffness
(`LinearModel.conservative_stiffness`) with M.

The seal's springs never join different directions, so the coordinates fall apart into
independent groups (axial x, radial y, radial z, torsion; the tilts of both rings, joined by
the film and, at speed, by the gyroscope). Modes are computed group by group:
the y and z groups are identical, and solving them together would return arbitrary mixtures of
the two degenerate partners instead of a pure y mode and a pure z mode.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg

from dynamics.coordinates import has_direction, lateral_pairs
from dynamics.film import INTERNAL
from dynamics.quantities import Quantities, quantity
from dynamics.system import LinearModel
from dynamics.validation import to_rpm

EPS = float(np.finfo(float).eps)

#: A root grows when Re lambda exceeds this fraction of |lambda| (plus a round-off floor).
UNSTABLE_TOLERANCE = 1e-9
#: A root is zero (rigid body) when |lambda| is below this fraction of its group's highest undamped
#: frequency. Round-off moves a zero eigenvalue of K by eps |K|, so a zero root by sqrt(eps) omega_max
#: (1.5e-8 omega_max), real or imaginary, of either sign, as the BLAS happens to round: 8x that.
#: Not the state-space spectral radius: a film damper's fast real root inflates it by 1e4.
ZERO_ROOT = 8 * math.sqrt(EPS)

KINDS = ("oscillating", "overdamped", "creep", "rigid body", "statically unstable",
         "dynamically unstable")


#: A whirl is ``none`` when forward and backward circles differ by less than this fraction.
WHIRL_TOLERANCE = 1e-6

#: A mode whose lateral (radial, tilt) pairs hold less than this share of its kinetic energy
#: does not whirl (an axial mode with a trace of tilt).
LATERAL_SHARE = 0.01


def _connected(pattern: np.ndarray) -> list[np.ndarray]:
    """The connected components of a symmetric boolean pattern, each ascending, in the order of
    their first node (a search over a few tens of nodes: scipy's graph checks cost more)."""
    pattern = np.asarray(pattern, dtype=bool)
    pattern = pattern | pattern.T
    unseen = np.ones(pattern.shape[0], dtype=bool)
    groups = []
    for start in range(pattern.shape[0]):
        if not unseen[start]:
            continue
        members = np.zeros_like(unseen)
        members[start] = True
        while True:
            grown = members | pattern[members].any(axis=0)
            if np.array_equal(grown, members):
                break
            members = grown
        unseen &= ~members
        groups.append(np.flatnonzero(members))
    return groups


def _links(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Boolean pattern of the product of the patterns of a and b."""
    return ((a != 0).astype(int) @ (b != 0).astype(int)) > 0


def coordinate_groups(M: np.ndarray, C: np.ndarray, K: np.ndarray, element=None) -> list[np.ndarray]:
    """Index arrays of the groups of coordinates (0 .. n-1) and internal states (n .. n+s-1)
    that M, C, K and the element (`dynamics.film.Realization`, joining its coordinates and its
    internal states) leave uncoupled."""
    coupled = (M != 0) | (C != 0) | (K != 0)
    if element is None or element.rows == 0:
        return _connected(coupled)
    G, n, s = element.coupling, M.shape[0], element.states
    pattern = np.zeros((n + s, n + s), dtype=bool)
    own = (element.static != 0) | (element.stiffness != 0) | (element.damping != 0)
    pattern[:n, :n] = coupled | _links(G.T, _links(own, G))
    if s:
        pattern[:n, n:] = _links(G.T, element.output)
        pattern[n:, :n] = _links(element.input, G)
        pattern[n:, n:] = element.internal != 0
    return _connected(pattern | pattern.T)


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


def whirl_direction(vector: np.ndarray, root: complex, pairs, mass: np.ndarray) -> str:
    """forward, backward or none (module docstring) of the displacement part `vector` of the
    root `root`, over the (y, z) index `pairs` (an array, one row per pair); none too when the
    pairs hold less than `LATERAL_SHARE` of the motion's kinetic energy (M the mass matrix)."""
    pairs = np.asarray(pairs, dtype=int).reshape(-1, 2)
    if not pairs.size or root.imag == 0.0 or not np.any(vector[pairs]):
        return "none"
    if root.imag < 0:  # the conjugate root's motion, read as that of the upper one
        vector = np.conj(vector)
    energy = np.real(np.conj(vector) * (mass @ vector))
    if energy[pairs].sum() <= LATERAL_SHARE * energy.sum():
        return "none"
    y, z = vector[pairs[:, 0]], vector[pairs[:, 1]]
    forward = float(np.sum(np.abs(y + 1j * z) ** 2))
    backward = float(np.sum(np.abs(y - 1j * z) ** 2))
    if abs(forward - backward) <= WHIRL_TOLERANCE * (forward + backward):
        return "none"
    return "forward" if forward > backward else "backward"


@dataclass(frozen=True)
class _Row:
    """One row of `Modes` before numbering: the undamped mode (nan and None for an internal
    pole) and the state-space roots that belong to it with their displacement parts."""

    omega: float
    shape: np.ndarray | None
    roots: np.ndarray
    vectors: np.ndarray
    internal: bool
    rho: float
    zero_root: float


@dataclass(frozen=True)
class _Numbers:
    """What `_row_numbers` reads off a row's roots."""

    kind: str
    frequency: float
    zeta: float
    log_decrement: float
    decay: float
    unstable: bool
    order: np.ndarray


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
        "-", "coordinate with the largest share of the mode's kinetic energy, a y/z pair's "
        "shares together and the pair named by its y coordinate (xi: the film element's "
        "internal pole)", ("mode",))
    eigenvalues: np.ndarray = quantity(
        "1/s", "the state-space roots of the row, least stable first (an internal pole: the "
        "root and nan)", ("mode", "root"))
    whirl: tuple[str, ...] = quantity(
        "-", "whirl of the lateral (radial, tilt) motion: forward (with a positive shaft speed), "
        "backward or none (planar, no oscillation or no lateral motion)", ("mode",),
        default=None)

    def __post_init__(self):
        if self.whirl is None:  # a file written before the whirl was recorded
            object.__setattr__(self, "whirl", ("none",) * len(self.kind))

    @property
    def torsional(self) -> np.ndarray:
        """Boolean (mode,): modes dominated by a torsion coordinate (theta1, theta2)."""
        return np.array([has_direction(name, "torsion") for name in self.dominant_dof])

    @property
    def tilting(self) -> np.ndarray:
        """Boolean (mode,): modes dominated by a tilt coordinate (ay1, az1, ay2, az2)."""
        return np.array([has_direction(name, "tilt y", "tilt z") for name in self.dominant_dof])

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
        unstable = [k for k in range(len(self.kind)) if self.unstable[k]]
        k = self.least_stable(oscillating_only=True)
        return stability_sentence(speed, [self.kind[k] for k in unstable],
                                  [self._describe(k) for k in unstable],
                                  None if k < 0 else self._describe(k))

    def _describe(self, k: int) -> str:
        where = ("the film element's creep pole" if self.internal_pole[k]
                 else f"mode {k + 1} ({self.dominant_dof[k]})")
        return describe_root(where, self.damped_frequency[k], self.log_decrement[k],
                             self.damping_ratio[k], self.eigenvalues[k, 0], self.whirl[k])

    def to_table(self) -> list[dict]:
        """One row per mode: frequencies (Hz), damping ratio, log decrement, kind, whirl,
        unstable, dominant coordinate and its share."""
        return [{"mode": k + 1,
                 "undamped_frequency_hz": float(self.undamped_frequency[k]),
                 "damped_frequency_hz": float(self.damped_frequency[k]),
                 "damping_ratio": float(self.damping_ratio[k]),
                 "log_decrement": float(self.log_decrement[k]),
                 "decay_rate_per_s": float(self.decay_rate[k]),
                 "kind": self.kind[k], "whirl": self.whirl[k],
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


def stability_sentence(speed: float | None, kinds, growing, least_damped: str | None) -> str:
    """The stability sentence of one speed (rad/s or None): the `kinds` of the growing rows in
    `KINDS` order with their descriptions `growing`, else "stable" with the least damped one."""
    at = "" if speed is None else f" at {to_rpm(float(speed)):.6g} r/min"
    if growing:
        ordered = sorted(set(kinds), key=KINDS.index)
        return f"{' and '.join(ordered)}{at}: {'; '.join(growing)}"
    least = "" if least_damped is None else f"; least damped: {least_damped}"
    return f"stable{at}{least}"


def describe_root(where: str, damped_frequency: float, log_decrement: float,
                  damping_ratio: float, root: complex, whirl: str = "none") -> str:
    """"mode 4 (x3) at 1059 Hz, log decrement 0.125 (damping ratio 0.02)" or "..., real root
    -3.2 1/s"; a whirl other than none is named."""
    if damped_frequency > 0:
        turning = "" if whirl == "none" else f", {whirl} whirl"
        return (f"{where} at {damped_frequency:.6g} Hz{turning}, log decrement "
                f"{log_decrement:.3g} (damping ratio {damping_ratio:.3g})")
    return f"{where}, real root {root.real:+.4g} 1/s"


def natural_modes(model: LinearModel) -> Modes:
    """Undamped and damped natural modes of `model` (see `Modes` and the module docstring);
    ValueError unless M is symmetric positive definite."""
    model.mass_factor()
    M, C, K = (np.asarray(matrix, dtype=float) for matrix in (model.M, model.C, model.K))
    n = len(model.dof)
    G = model.element_coupling
    conservative = model.conservative_stiffness
    A, _ = model.state_matrices()
    rows = []
    for nodes in coordinate_groups(M, C, K, model.element):
        group, internal = nodes[nodes < n], nodes[nodes >= n] - n
        block = np.ix_(group, group)
        eigenvalues, vectors = scipy.linalg.eigh(conservative[block], M[block])
        omega = np.sqrt(np.clip(eigenvalues, 0.0, None))
        shapes = np.zeros((n, len(group)))
        shapes[group] = vectors
        states = np.concatenate([group, n + group, 2 * n + internal]).astype(int)
        roots, eigenvectors = scipy.linalg.eig(A[np.ix_(states, states)])
        rho = float(np.abs(roots).max(initial=0.0))
        zero_root = ZERO_ROOT * float(omega.max(initial=0.0)) + 64 * EPS * rho
        m = len(group)
        displacement = np.zeros((n, roots.size), dtype=complex)
        displacement[group] = eigenvectors[:m]
        internal_part = eigenvectors[2 * m:]
        assigned = _assign(roots, displacement, internal_part, shapes, M, G)
        for k, indices in enumerate(assigned):
            is_internal = k >= m
            rows.append(_Row(math.nan if is_internal else omega[k],
                             None if is_internal else shapes[:, k],
                             roots[indices], displacement[:, indices], is_internal, rho,
                             zero_root))

    structural = sorted((r for r in rows if not r.internal), key=lambda r: r.omega)
    return _modes(model.dof, M, structural + [r for r in rows if r.internal])


def _assign(roots, displacement, internal_part, shapes, M, G):
    """Root indices per undamped mode (two each), then per internal state (one each).

    Conjugate pairs go first, to the undamped modes and (two internal states each) to the
    internal rows, by an optimal assignment on the scores; the real roots then fill what is
    left, two per mode and one per internal row."""
    from scipy.optimize import linear_sum_assignment  # here, not at the top: slow to import

    m, internal = shapes.shape[1], internal_part.shape[0]
    overlap = np.abs(shapes.T @ M @ displacement) ** 2
    norms = np.real(np.einsum("ik,ij,jk->k", displacement.conj(), M, displacement))
    mac = overlap / np.where(norms > 0, norms, 1.0)
    if internal:
        film = np.sum(np.abs(internal_part) ** 2, axis=0)
        element = np.sum(np.abs(G @ displacement) ** 2, axis=0)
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
    assigned = {k: [] for k in range(m + internal)}
    taken = np.zeros(m + internal, dtype=bool)
    if upper.size:
        pair_slots = internal // 2  # internal rows (2 m, 2 m + 1), ... as pairs
        score = np.vstack([structural_score[:, upper]] + [iota[upper]] * pair_slots)
        slots_of, pairs_of = linear_sum_assignment(-score)
        for slot, pair in zip(slots_of, pairs_of):
            i = upper[pair]
            if slot < m:
                assigned[slot] = [i, conjugate[i]]
                taken[slot] = True
            else:
                first = m + 2 * (slot - m)
                assigned[first], assigned[first + 1] = [i], [conjugate[i]]
                taken[first:first + 2] = True
    slots = [(mode, structural_score[mode]) for mode in np.flatnonzero(~taken[:m])
             for _ in range(2)]
    slots += [(row, iota) for row in range(m, m + internal) if not taken[row]]
    if real.size:
        score = np.array([row[real] for _, row in slots])
        slot_of, root_of = linear_sum_assignment(-score)
        for slot, root in zip(slot_of, root_of):
            assigned[slots[slot][0]].append(real[root])
    return [np.array(assigned[k], dtype=int) for k in range(m + internal)]


def _row_numbers(roots: np.ndarray, internal: bool, rho: float, zero_root: float) -> _Numbers:
    """kind, damped frequency (rad/s), zeta, log decrement, decay rate, unstable, and the order
    of `roots` that puts the least stable (of a pair: the upper member) first."""
    order = np.argsort(-roots.real, kind="stable")  # least stable first
    if roots.size == 2 and roots[order[0]].imag < 0:  # the upper member of a pair first
        order = order[::-1]
    roots = roots[order]
    lead = roots[0]
    zero = np.abs(roots) <= zero_root
    round_off = UNSTABLE_TOLERANCE * np.abs(roots) + 64 * EPS * rho
    growing = (roots.real > round_off) & ~zero
    unstable = bool(growing.any())
    # zero roots first: round-off turns a rigid body's double zero into +-1e-14 i as often as not
    oscillating = roots.size == 2 and not zero.any() and abs(roots[0].imag) > round_off[0]
    if oscillating:
        # an undamped pair comes out with a real part of either sign at round-off level
        zeta = 0.0 if abs(lead.real) <= round_off[0] else -lead.real / abs(lead)
        kind = "dynamically unstable" if unstable else "oscillating"
        frequency = abs(lead.imag)
    elif internal:
        # an internal pole: real, or one of a complex pair of the film's cross-coupled states
        frequency = abs(lead.imag)
        kind = "dynamically unstable" if unstable and frequency else (
            "statically unstable" if unstable else "creep")
        zeta = -lead.real / abs(lead)
    else:
        frequency = 0.0
        if unstable:
            kind, zeta = "statically unstable", -1.0
        elif zero.any():
            kind, zeta = "rigid body", math.nan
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
    return _Numbers(kind, frequency, float(zeta), delta, decay, unstable, order)


def dominant_coordinates(energy: np.ndarray, pairs) -> np.ndarray:
    """Per mode (column of ``energy``, the coordinates' shares of its kinetic energy), the index
    of the coordinate with the largest share, each lateral pair (``pairs``: (y index, z index),
    ``lateral_pairs``) counted as one, at its y index. A pair's y and z whirl together, and
    where they share a frequency (an axisymmetric ring's two tilts) the eigensolver returns any
    basis of their space, so the split between them, and a label by the larger, would be its
    round-off's."""
    pooled = np.array(energy, dtype=float)
    for y, z in pairs:
        pooled[y] += pooled[z]
        pooled[z] = -np.inf
    return np.argmax(pooled, axis=0)


def _modes(dof, M, rows: list[_Row]) -> Modes:
    n, count = len(dof), len(rows)
    undamped = np.empty(count)
    shapes = np.zeros((n, count))
    damped_shapes = np.zeros((n, count), dtype=complex)
    eigenvalues = np.full((count, 2), np.nan, dtype=complex)
    numbers, whirl = [], []
    pairs = np.array(lateral_pairs(dof), dtype=int).reshape(-1, 2)
    for k, row in enumerate(rows):
        found = _row_numbers(row.roots, row.internal, row.rho, row.zero_root)
        numbers.append(found)
        eigenvalues[k, :row.roots.size] = row.roots[found.order]
        vector = row.vectors[:, found.order[0]]
        whirl.append(whirl_direction(vector, eigenvalues[k, 0], pairs, M) if found.frequency
                     else "none")
        largest = vector[np.argmax(np.abs(vector))]
        damped_shapes[:, k] = vector / largest if largest != 0 else vector
        undamped[k] = row.omega / (2 * np.pi)
        shape = row.shape
        if shape is None:  # internal pole: its (real) displacement part, mass-normalised
            real = np.real(damped_shapes[:, k])
            norm = math.sqrt(max(real @ M @ real, 0.0))
            shape = real / norm if norm > 0 else real
        shapes[:, k] = shape
    energy = shapes * (M @ shapes)
    dominant = tuple(INTERNAL if rows[k].internal else dof[i]
                     for k, i in enumerate(dominant_coordinates(energy, pairs)))

    def column(name, dtype=float):
        return np.array([getattr(x, name) for x in numbers], dtype=dtype)

    return Modes(dof=tuple(dof), undamped_frequency=undamped,
                 damped_frequency=column("frequency") / (2 * np.pi),
                 damping_ratio=column("zeta"), log_decrement=column("log_decrement"),
                 decay_rate=column("decay"), kind=tuple(x.kind for x in numbers),
                 unstable=column("unstable", bool),
                 internal_pole=np.array([r.internal for r in rows], dtype=bool),
                 shapes=shapes, damped_shapes=damped_shapes, energy_fraction=energy,
                 dominant_dof=dominant, eigenvalues=eigenvalues, whirl=tuple(whirl))
