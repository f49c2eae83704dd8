"""A sampled transfer matrix as a few internal states: vector fitting and a real realisation.

Given samples H(iω_k) (r × r, complex) of a strictly proper transfer matrix that is real in the
time domain, H(−iω) = conj H(iω), vector fitting (VF) finds common poles p_j and residue matrices
R_j with

    H(s) ≈ Σ_j R_j / (s − p_j)  (+ D),

and realises that as H_r(s) = C (sI − A)^-1 B (+ D) with A, B, C, D real and A stable. Here H is
the memory part of the film's impedance: whatever is left after K_∞ + s·C_damping.

Method (Gustavsen & Semlyen 1999, "Rational approximation of frequency domain responses by vector
fitting", IEEE Trans. Power Delivery 14(3)):

1. Pole relocation. With the current poles p_j as basis, a scalar σ(s) = d̃ + Σ_j c̃_j φ_j(s) and
   every entry of σH as Σ_j c_ej φ_j(s) (+ d_e) are found by one linear least-squares problem,
   (σH)_e(iω_k) = σ(iω_k) H_e(iω_k); the zeros of σ, the eigenvalues of A − b c̃ᵀ / d̃, are the
   next poles. The constant d̃ is free, fixed instead by Re Σ_k σ(iω_k) = m (the relaxed
   non-triviality constraint of Gustavsen 2006, IEEE Trans. Power Delivery 21(3)), which
   converges faster and from worse starting poles than d̃ = 1; d̃ = 1 is the fallback when the
   relaxed d̃ is degenerate. σ is common to all r² entries, so the poles are; each entry's own
   unknowns are eliminated by a QR factorisation of its block, and only the reduced rows of σ are
   stacked (fast VF, Deschrijver et al. 2008, IEEE Microw. Wireless Compon. Lett. 18(6)).
2. Stability. A zero in the right half-plane is reflected into the left one (and one within
   10⁻¹⁰ ω_max of the imaginary axis moved that far off it).
3. Residues. With the poles fixed, the residue matrices are one linear least-squares problem.

Steps 1–2 repeat; the poles whose residue fit has the smallest error at the samples are kept
(for a function that is not rational the iteration need not settle).

Realness is exact by construction: a complex pair p, p* shares the real basis functions
1/(s − p) + 1/(s − p*) and i/(s − p) − i/(s − p*), with real coefficients, and every row is split
into its real and imaginary part. Every least-squares row k is divided by scale[k]: the fit
minimises the sum over k of ||H_r − H||_F² / scale[k]², the misfit whose largest
||H_r − H||_2 / scale[k] is reported.

Realisation: n = N·r states for N poles (one copy of every pole per input): for a real pole a
with residue R the states of input l have A = a, B = e_lᵀ, C = R[:, l]; for a pair a ± ib with
residue R₁ + iR₂ they have A = [[a, b], [−b, a]], B = [2 e_lᵀ; 0], C = [R₁[:, l], R₂[:, l]]. A is
block diagonal with 1 × 1 and 2 × 2 blocks. This is not minimal where a residue matrix is rank
deficient; the film's residue matrices are full rank in general, so a rank-revealing factorisation
would save nothing there.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from scipy.linalg import block_diag, solve_continuous_lyapunov

# Starting poles −α β ± iβ: lightly damped, as Gustavsen & Semlyen recommend (α = 0.01)
_STARTING_DAMPING = 0.01
# |d̃| of the relaxed σ outside these bounds: its zeros are meaningless, use d̃ = 1 (vectfit3)
_RELAXED_BOUNDS = (1e-8, 1e8)
# relative change of every pole below which the relocation has converged
_CONVERGED = 1e-12
# least |Re p| / ω_max of a pole: a pole on the imaginary axis would be marginally stable
_LEAST_DAMPING = 1e-10
# Hankel singular values below this fraction of the largest are round-off: never kept
_HANKEL_FLOOR = 1e-13
# complex entries (sI − A) held at once while a realisation is evaluated (32 MB)
_CHUNK_ENTRIES = 2**21


@dataclass(frozen=True)
class StateSpace:
    """H_r(s) = output @ (s I − internal)^-1 @ inputs (+ feedthrough).

    internal: A, (n, n) real, 1/s. inputs: B, (n, r) real. output: C, (r, n) real, units of H
    times 1/s. feedthrough: D, (r, r) real, units of H (zeros unless fitted).
    """

    internal: np.ndarray
    inputs: np.ndarray
    output: np.ndarray
    feedthrough: np.ndarray

    def __call__(self, s) -> np.ndarray:
        """H_r at complex frequencies ``s`` (rad/s; s = iω on the frequency axis): a scalar gives
        (r, r), a 1-D array (len(s), r, r)."""
        points = np.atleast_1d(np.asarray(s, dtype=complex))
        n = self.order
        values = np.empty((points.size, *self.feedthrough.shape), dtype=complex)
        chunk = max(1, _CHUNK_ENTRIES // max(n * n, 1))
        for start in range(0, points.size, chunk):
            part = points[start:start + chunk, None, None]
            states = np.linalg.solve(part * np.eye(n) - self.internal, self.inputs)
            values[start:start + chunk] = self.output @ states + self.feedthrough
        return values[0] if np.ndim(s) == 0 else values

    @property
    def order(self) -> int:
        """Number of states n."""
        return self.internal.shape[0]

    @property
    def poles(self) -> np.ndarray:
        """Eigenvalues of A, 1/s, sorted by real then imaginary part. A realisation from
        ``vector_fit`` holds every pole of the fit r times."""
        return np.sort_complex(np.linalg.eigvals(self.internal))


@dataclass(frozen=True)
class Fit:
    """A rational fit of sampled H.

    realization: the stable real state space. error: max over the samples it was judged on of
    ||H_r(iω_k) − H(iω_k)||_2 / scale_k (dimensionless for the default scale), recomputed from
    ``realization``. order: number of poles N (a complex pair counts two; n = N·r states).
    iterations: pole relocations behind the poles returned.
    """

    realization: StateSpace
    error: float
    order: int
    iterations: int


def vector_fit(omega, samples, order: int, *, scale=None, iterations: int = 20,
               constant: bool = False) -> Fit:
    """Fit ``order`` common stable poles and real residue matrices to samples of H(iω).

    omega: (m,) rad/s, >= 0, strictly increasing (ω = 0 allowed: H(0) real). samples: (m, r, r)
    complex, H(iω_k). scale: (m,) positive, the error at sample k is ||H_r − H||_2 / scale[k] and
    least-squares row k is weighted by 1 / scale[k]; default max_k ||H(iω_k)||_2. iterations: at
    most this many pole relocations (fewer once the poles stop moving). constant: fit a real
    constant term D too (off: H_r strictly proper).

    Starting poles: order // 2 pairs −α β ± iβ with β log-spaced over the positive sampled band,
    and a real pole at minus its geometric mean if ``order`` is odd.
    """
    omega, samples = _frequencies(omega, "omega"), _samples(samples, "samples")
    _match(omega, samples, "omega", "samples")
    scale = _scale(scale, samples, "scale")
    _integer(order, "order", 1)
    limit = _largest_order(omega, constant)
    if order > limit:
        raise ValueError(f"order={order} is too high for the {omega.size} frequencies in omega: "
                         f"their real equations fix at most {limit} poles")
    _integer(iterations, "iterations", 0)
    s, weights = 1j * omega, 1.0 / scale
    floor = _LEAST_DAMPING * omega[-1]
    poles, best = _starting_poles(omega, order), None
    for iteration in range(iterations + 1):
        coefficients, error = _residues(s, weights, samples, poles, constant)
        if best is None or error < best[0]:
            best = (error, poles, coefficients, iteration)
        if iteration == iterations:
            break
        relocated = _relocate(s, weights, samples, poles, constant, floor)
        if relocated.shape == poles.shape and np.allclose(relocated, poles, rtol=_CONVERGED,
                                                          atol=0.0):
            break
        poles = relocated
    _, poles, coefficients, iteration = best
    realization = _realize(poles, coefficients, samples.shape[1], constant)
    return Fit(realization, relative_error(realization(s), samples, scale), order, iteration)


def fit_to_tolerance(omega, samples, tolerance: float, *, scale=None, max_order: int = 30,
                     check=None, constant: bool = False) -> Fit:
    """The ``vector_fit`` of lowest even order 2, 4, ... <= max_order whose error is at most
    ``tolerance`` on the samples and, if given, on ``check``; if none is, the one of smallest
    error (its ``error`` then exceeds ``tolerance``: no exception, the caller reports the miss).

    check: held-out samples (omega_check, samples_check) or (omega_check, samples_check,
    scale_check), same units and rules as omega, samples, scale; scale_check defaults to
    ``scale`` interpolated linearly in ω (the default constant scale stays that constant). With
    ``check`` the returned ``error`` is the larger of the two sets' errors. Orders that the
    number of frequencies cannot fix are not tried. constant: as for ``vector_fit``.
    """
    if not np.isfinite(tolerance) or tolerance <= 0:
        raise ValueError(f"tolerance must be a positive number, got tolerance={tolerance!r}")
    omega, samples = _frequencies(omega, "omega"), _samples(samples, "samples")
    _match(omega, samples, "omega", "samples")
    scale = _scale(scale, samples, "scale")
    _integer(max_order, "max_order", 2)
    if check is not None:
        if len(check) not in (2, 3):
            raise ValueError(f"check must be (omega, samples) or (omega, samples, scale), got "
                             f"{len(check)} items")
        held_omega = _frequencies(check[0], "check[0]")
        held = _samples(check[1], "check[1]")
        _match(held_omega, held, "check[0]", "check[1]")
        if held.shape[1:] != samples.shape[1:]:
            raise ValueError(f"check[1] must hold {samples.shape[1:]} matrices like samples, got "
                             f"{held.shape[1:]}")
        held_scale = _scale(check[2] if len(check) == 3 else np.interp(held_omega, omega, scale),
                            held, "check[2]")
    best = None
    for order in range(2, min(max_order, _largest_order(omega, constant)) + 1, 2):
        fit = vector_fit(omega, samples, order, scale=scale, constant=constant)
        if check is not None:
            held_error = relative_error(fit.realization(1j * held_omega), held, held_scale)
            fit = replace(fit, error=max(fit.error, held_error))
        if fit.error <= tolerance:
            return fit
        if best is None or fit.error < best.error:
            best = fit
    return best


def balanced_truncation(realization: StateSpace, omega, samples, tolerance: float, *,
                        scale=None) -> tuple[StateSpace, float]:
    """(the realisation of fewest states whose error on the samples is at most ``tolerance``,
    its error): square-root balanced truncation of the stable ``realization`` (Moore 1981;
    Laub et al. 1987). A vector fit holds every pole r times and a pole whose residue matrix is
    nearly singular, or one that hardly matters over the band, still takes states: the
    truncation keeps the directions that are both reachable and observable, ordered by their
    Hankel singular values; the first order that meets the tolerance is returned (the untruncated
    one if none does: its error then says so). omega, samples, scale as for ``vector_fit``."""
    omega, samples = _frequencies(omega, "omega"), _samples(samples, "samples")
    _match(omega, samples, "omega", "samples")
    scale = _scale(scale, samples, "scale")
    A, B, C, D = (realization.internal, realization.inputs, realization.output,
                  realization.feedthrough)
    s = 1j * omega
    full_error = relative_error(realization(s), samples, scale)
    if realization.order == 0:
        return realization, full_error
    reachable = _gramian_factor(solve_continuous_lyapunov(A, -B @ B.T))
    observable = _gramian_factor(solve_continuous_lyapunov(A.T, -C.T @ C))
    left, hankel, right = np.linalg.svd(observable.T @ reachable)
    kept = int(np.sum(hankel > _HANKEL_FLOOR * hankel[0]))
    for order in range(1, kept + 1):
        root = 1.0 / np.sqrt(hankel[:order])
        to_balanced = (observable @ left[:, :order]) * root          # T_l: (n, k)
        from_balanced = (reachable @ right[:order].T) * root         # T_r: (n, k)
        truncated = StateSpace(to_balanced.T @ A @ from_balanced, to_balanced.T @ B,
                               C @ from_balanced, D)
        error = relative_error(truncated(s), samples, scale)
        if error <= tolerance and np.all(np.linalg.eigvals(truncated.internal).real < 0.0):
            return truncated, error
    return realization, full_error


def _gramian_factor(gramian: np.ndarray) -> np.ndarray:
    """S with S Sᵀ = the symmetric positive semi-definite ``gramian`` (its eigenvalues below
    round-off taken as 0)."""
    values, vectors = np.linalg.eigh(0.5 * (gramian + gramian.T))
    return vectors * np.sqrt(np.clip(values, 0.0, None))


def _integer(value, name, least):
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < least:
        raise ValueError(f"{name} must be an integer >= {least}, got {name}={value!r}")


def _frequencies(omega, name):
    omega = np.asarray(omega, dtype=float)
    if omega.ndim != 1 or omega.size < 2:
        raise ValueError(f"{name} must be a 1-D array of at least 2 frequencies (rad/s), got "
                         f"shape {omega.shape}")
    if not np.all(np.isfinite(omega)):
        k = int(np.argmin(np.isfinite(omega)))
        raise ValueError(f"{name} must be finite, got {name}[{k}] = {omega[k]}")
    if omega[0] < 0:
        raise ValueError(f"{name} must be >= 0 rad/s, got {name}[0] = {omega[0]}")
    if np.any(np.diff(omega) <= 0):
        k = int(np.argmax(np.diff(omega) <= 0))
        raise ValueError(f"{name} must be strictly increasing, got {name}[{k}] = {omega[k]} and "
                         f"{name}[{k + 1}] = {omega[k + 1]}")
    if omega[-1] == 0:
        raise ValueError(f"{name} must hold a positive frequency, got only {name}[0] = 0")
    return omega


def _samples(samples, name):
    samples = np.asarray(samples, dtype=complex)
    if samples.ndim != 3 or samples.shape[1] != samples.shape[2] or samples.shape[1] < 1:
        raise ValueError(f"{name} must have shape (m, r, r), got shape {samples.shape}")
    if not np.all(np.isfinite(samples)):
        k = tuple(int(i) for i in np.argwhere(~np.isfinite(samples))[0])
        raise ValueError(f"{name} must be finite, got {name}[{k}] = {samples[k]}")
    return samples


def _match(omega, samples, omega_name, samples_name):
    if samples.shape[0] != omega.size:
        raise ValueError(f"{samples_name} must hold one matrix per frequency of {omega_name}: "
                         f"got shape {samples.shape} for {omega.size} frequencies")


def _scale(scale, samples, name):
    """The per-sample error scale, (m,) positive; None: the largest ||H(iω_k)||_2."""
    if scale is None:
        largest = float(np.max(np.linalg.norm(samples, ord=2, axis=(1, 2))))
        if largest == 0:
            raise ValueError(f"samples are all zero: pass {name} explicitly")
        return np.full(samples.shape[0], largest)
    scale = np.asarray(scale, dtype=float)
    if scale.shape != samples.shape[:1]:
        raise ValueError(f"{name} must have shape ({samples.shape[0]},) like the samples, got "
                         f"shape {scale.shape}")
    if not np.all(np.isfinite(scale) & (scale > 0)):
        k = int(np.argmin(np.isfinite(scale) & (scale > 0)))
        raise ValueError(f"{name} must be positive and finite, got {name}[{k}] = {scale[k]}")
    return scale


def _largest_order(omega, constant):
    """Most poles the residue fit can fix: its real equations per entry (H(0) gives one)."""
    return 2 * omega.size - int(omega[0] == 0) - int(constant)


def _starting_poles(omega, order):
    """Starting poles: the real ones and the upper member of each pair (the form used here)."""
    positive = omega[omega > 0]
    band = np.geomspace(positive[0], positive[-1], order // 2)
    poles = -_STARTING_DAMPING * band + 1j * band
    if order % 2:
        poles = np.append(poles, -np.sqrt(positive[0] * positive[-1]))
    return np.sort_complex(poles)


def _basis(s, poles):
    """Real-coefficient basis at s, (len(s), N): 1/(s − a) for a real pole a, the two columns
    1/(s − p) + 1/(s − p*) and i/(s − p) − i/(s − p*) for a pair."""
    columns = []
    for p in poles:
        if p.imag == 0:
            columns.append(1 / (s - p.real))
        else:
            upper, lower = 1 / (s - p), 1 / (s - np.conj(p))
            columns += [upper + lower, 1j * (upper - lower)]
    return np.stack(columns, axis=1)


def _pole_blocks(poles):
    """The 1 × 1 and 2 × 2 real blocks of A and the matching columns b with
    Σ c_j φ_j(s) = cᵀ (sI − A)^-1 b for the basis of ``_basis``."""
    blocks = [np.array([[p.real]]) if p.imag == 0
              else np.array([[p.real, p.imag], [-p.imag, p.real]]) for p in poles]
    columns = [np.array([1.0]) if p.imag == 0 else np.array([2.0, 0.0]) for p in poles]
    return blocks, columns


def _real_rows(matrix):
    """Complex equations as real ones: real parts, then imaginary parts."""
    return np.concatenate([matrix.real, matrix.imag])


def _least_squares(matrix, rhs):
    # unit columns: the basis of poles far apart differ by orders of magnitude
    norms = np.linalg.norm(matrix, axis=0)
    return (np.linalg.lstsq(matrix / norms, rhs, rcond=None)[0].T / norms).T


def _relocate(s, weights, samples, poles, constant, floor):
    """The zeros of σ fitted with the current poles (step 1), reflected into the left half-plane
    with |Re| >= floor (step 2)."""
    entries = samples.reshape(s.size, -1)
    phi = _basis(s, poles)
    m, size = phi.shape
    own = np.hstack([phi, np.ones((m, 1))]) if constant else phi
    shared = np.hstack([phi, np.ones((m, 1))])
    k = own.shape[1]
    # per entry, R of the QR of [own | −H_e·shared]: its rows below the entry's own unknowns
    # are the entry's equations in σ's unknowns [c̃, d̃] alone (homogeneous)
    reduced = [np.linalg.qr(_real_rows(np.hstack([own, -values[:, None] * shared])
                                       * weights[:, None]), mode="r")[k:, k:]
               for values in entries.T]
    # relaxed: plus the row, scaled like the data, that makes the mean of Re σ(iω_k) one
    # (Gustavsen 2006; as in his vectfit3)
    data = np.sqrt(np.sum(np.abs(entries * weights[:, None]) ** 2)) / m
    matrix = np.vstack(reduced + [data * np.sum(shared.real, axis=0)[None, :]])
    rhs = np.zeros(matrix.shape[0])
    rhs[-1] = data * m
    solution = _least_squares(matrix, rhs)
    c, d = solution[:size], solution[size]
    if not _RELAXED_BOUNDS[0] <= abs(d) <= _RELAXED_BOUNDS[1]:
        # d̃ = 1: the rows of c̃ alone, the d̃ column (Q2ᵀ (−H_e)) moved to the right-hand side
        c = _least_squares(np.vstack([r[:size, :size] for r in reduced]),
                           -np.concatenate([r[:size, size] for r in reduced]))
        d = 1.0
    blocks, columns = _pole_blocks(poles)
    zeros = np.linalg.eigvals(block_diag(*blocks) - np.outer(np.concatenate(columns), c) / d)
    # eigvals of a real matrix: real zeros have imag exactly 0, pairs are exact conjugates
    zeros = -np.maximum(np.abs(zeros.real), floor) + 1j * zeros.imag
    return np.sort_complex(zeros[zeros.imag >= 0])


def _residues(s, weights, samples, poles, constant):
    """Real coefficients (N (+1), r²) of the basis (and D) for all entries with the poles fixed
    (step 3), and the error max_k ||H_r − H||_2 · weights[k] at the samples."""
    entries = samples.reshape(s.size, -1)
    phi = _basis(s, poles)
    if constant:
        phi = np.hstack([phi, np.ones((s.size, 1))])
    coefficients = _least_squares(_real_rows(phi * weights[:, None]),
                                  _real_rows(entries * weights[:, None]))
    misfit = (phi @ coefficients).reshape(samples.shape) - samples
    return coefficients, float(np.max(np.linalg.norm(misfit, ord=2, axis=(1, 2)) * weights))


def _realize(poles, coefficients, r, constant):
    """A, B, C, D with one copy of each pole per input (see the module docstring)."""
    blocks, columns = _pole_blocks(poles)
    eye = np.eye(r)
    internal = block_diag(*(np.kron(eye, block) for block in blocks))
    inputs = np.vstack([np.kron(eye, column[:, None]) for column in columns])
    residues = coefficients[:sum(c.size for c in columns)].reshape(-1, r, r)
    output, start = [], 0
    for column in columns:
        # state 2l + q (q = 0, 1 for the pair's two basis functions) of input l: column l of the
        # q-th coefficient matrix
        output.append(np.transpose(residues[start:start + column.size], (1, 2, 0))
                      .reshape(r, -1))
        start += column.size
    feedthrough = coefficients[-1].reshape(r, r) if constant else np.zeros((r, r))
    return StateSpace(internal, inputs, np.hstack(output), feedthrough)


def relative_error(values, samples, scale) -> float:
    """max_k ||values_k − samples_k||_2 / scale_k over stacked (m, r, r) matrices."""
    return float(np.max(np.linalg.norm(values - samples, ord=2, axis=(1, 2)) / scale))
