"""The film's dynamic impedance Z(s): its force-and-moment answer to a harmonic motion of the
faces, the exact linearisation of the solved film about its state (physics.md section 7).

A mass-conserving film has memory: in the cavity the liquid content θh is carried round the face
by the Couette flow, so a change of the gap changes the content, and that change reaches the
reformation boundary later. About the solved state, with the cavitated set C held (δp on the
full-film nodes F, δθ on C), every control volume's mass balance gains the content rate
s m_i (h_i δθ_i + θ_i δh_i) (m_i its area; on F, where θ = 1 and δθ = 0, the squeeze s m_i δh_i):

    [A_IF | −L_IC + s M_h] [δp_F; δθ_C] = −(∂R/∂q + s G_θ) q̂,     Q̂ = g_Fᵀ δp_F,

with A the conductance and L the upwinded transport (``fem.film.jfo``'s own Jacobian blocks),
M_h = diag(m h) on C, ∂R/∂q the residual's change per unit gap coordinate (the stiffness's
right-hand sides, ``fem.film.coefficients.stiffness_sources``), G_θ = θ g and g the
generalised-force weights ∫ φ_i ∂h/∂q_j dA (``fem.film.coefficients.generalized_weights``). Then

    Z(s) = −∂Q̂/∂q̂ = g_Fᵀ (J_C + s M_h)⁻¹ (∂R/∂q + s G_θ),

a descriptor system with one pole per cavitated node, evaluated here by one complex sparse LU per
frequency. Z(0) is the quasi-static stiffness K (the content free to follow), Z(s) − sC → K_∞ as
s → ∞ with C the damping of the frozen content, and K_∞ ≠ K; on a full film (C empty) Z(s) is
K + sC exactly. The Reynolds (Swift–Stieber) film has no content: its Z is K + sC.

The asymptote, from x = s a + b + O(1/s) in the two row blocks: a_C = 0, a_F = A_FF⁻¹ g_F (C =
g_Fᵀ a_F), b_C = M_h⁻¹ (G_θ,C − A_CF a_F), b_F = A_FF⁻¹ (r_F + L_FC b_C), K_∞ = g_Fᵀ b_F.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, replace
from typing import Callable

import numpy as np
from scipy.sparse import csc_matrix, diags
from scipy.sparse.linalg import splu

from ..parameters import ParameterError, finite_number, positive_number, whole_number
from .coefficients import ROUND_OFF
from .jfo import BandLU
from .reduction import StateSpace, balanced_truncation, relative_error, vector_fit


@dataclass(frozen=True, eq=False)
class FilmImpedance:
    """Z(s) of one solved film over the coordinates (z, ay, az) (``coefficients.COORDINATES``;
    SI per entry as the stiffness matrix: N/m, N/rad, N m/m, N m/rad).

    stiffness: K = Z(0); damping: C; high_frequency_stiffness: K_∞ (3×3 real). ``memory``:
    whether Z has internal dynamics (a cavitated mass-conserving film); without, Z(s) = K + sC
    and no factorisation is made. ``__call__(s)`` gives Z at a complex s (rad/s) or at a 1-D
    array of them, (3, 3) or (n, 3, 3)."""

    stiffness: np.ndarray
    damping: np.ndarray
    high_frequency_stiffness: np.ndarray
    _evaluate: Callable[[complex], np.ndarray] | None = None

    @property
    def memory(self) -> bool:
        return self._evaluate is not None

    def __call__(self, s) -> np.ndarray:
        points = np.atleast_1d(np.asarray(s, dtype=complex))
        if self._evaluate is None:
            values = self.stiffness[None] + points[:, None, None] * self.damping[None]
        else:
            values = np.array([self._evaluate(point) for point in points])
        return values if np.ndim(s) else values[0]


def forward_whirl(Z: np.ndarray) -> np.ndarray:
    """Z_F = (Z_yy + Z_zz)/2 + i (Z_zy − Z_yz)/2 (N m/rad) of (..., 3, 3) impedances: what the
    film answers a forward tilt whirl γ_y + i γ_z with (physics.md section 7)."""
    return 0.5 * (Z[..., 1, 1] + Z[..., 2, 2]) + 0.5j * (Z[..., 2, 1] - Z[..., 1, 2])


def full_film_impedance(stiffness: np.ndarray, damping: np.ndarray) -> FilmImpedance:
    """Z(s) = K + sC: a film without content (the Reynolds film, or no cavitated node)."""
    return FilmImpedance(stiffness, damping, stiffness)


def mass_conserving_impedance(conductance: csc_matrix, transport: csc_matrix,
                              cavitated: np.ndarray, film_fraction: np.ndarray,
                              nodal_area: np.ndarray, nodal_gap: np.ndarray,
                              sources: np.ndarray, weights: np.ndarray,
                              stiffness: np.ndarray, damping: np.ndarray,
                              solve_full_film: Callable[[np.ndarray], np.ndarray],
                              ordering: np.ndarray | None = None,
                              banded: bool = False,
                              squeeze_weights: np.ndarray | None = None) -> FilmImpedance:
    """The descriptor system of a solved mass-conserving film, all over its interior nodes:
    ``conductance`` A_II and ``transport`` L_II (m³/(Pa s), m³/s), ``cavitated`` C (bool),
    ``film_fraction`` θ, ``nodal_area`` m_i (m²) and ``nodal_gap`` h_i (m) there, ``sources``
    ∂R/∂q (interior × 3, m³/s per unit q), ``weights`` g (3 × interior, m² per unit q),
    ``stiffness`` K and ``damping`` C as the film reports them, ``solve_full_film`` r ↦ A_FF⁻¹ r_F
    (zero on C; ``fem.film.jfo.MassConservingSolution``). ``ordering``: a fill-reducing order of
    the interior nodes kept by every complex factorisation (None: SuperLU's own); ``banded``: it
    is a band order, factorised as a dense band (``fem.film.jfo.BandLU``), as the film's own.
    Rough faces: ``nodal_gap`` the mean gap h̄_T, ``squeeze_weights`` the mean gap's rate per
    unit q̇ (``fem.film.coefficients.squeeze_weights``; None: ``weights``)."""
    free = ~cavitated
    if not cavitated.any():
        return full_film_impedance(stiffness, damping)
    content = np.where(cavitated, nodal_area * nodal_gap, 0.0)
    squeeze = ((weights if squeeze_weights is None else squeeze_weights)
               * film_fraction[None, :]).T
    full_film = (conductance @ diags(free.astype(float))
                 - transport @ diags(cavitated.astype(float))).tocsc()
    # K_∞ from the two leading orders of the response in 1/s (the module's docstring)
    leading = solve_full_film(squeeze)
    following = np.zeros_like(sources)
    following[cavitated] = ((squeeze - conductance @ leading)[cavitated]
                            / content[cavitated, None])
    constant = solve_full_film(sources + transport @ following)
    high_frequency = weights @ constant
    # where K and C have no z–γ coupling (symmetry: the coefficients report it as 0), K_∞'s is
    # the same round-off
    coupling = np.zeros((3, 3), dtype=bool)
    coupling[0, 1:] = coupling[1:, 0] = True
    if not np.any(stiffness[coupling]):
        high_frequency[coupling] = 0.0
    # every frequency's matrix in the fill-reducing order, kept by its factorisation
    order = np.arange(len(free)) if ordering is None else np.asarray(ordering)
    base, rate = full_film[order][:, order].tocsc(), diags(content[order])
    sources_in_order, squeeze_in_order = sources[order], squeeze[order]
    output = (weights * free[None, :])[:, order]

    def evaluate(s: complex) -> np.ndarray:
        # structurally symmetric and, like J_C, diagonally dominant by columns: the diagonal
        # pivots of the symmetric ordering pass (``fem.film.jfo._Problem.factorised``)
        matrix = (base + s * rate).tocsc()
        factor = BandLU(matrix) if banded else splu(
            matrix, permc_spec="MMD_AT_PLUS_A" if ordering is None else "NATURAL",
            diag_pivot_thresh=0.1, options={"SymmetricMode": True})
        return output @ factor.solve((sources_in_order + s * squeeze_in_order).astype(complex))

    return FilmImpedance(stiffness, damping, high_frequency, evaluate)


@dataclass(frozen=True)
class ImpedanceOptions:
    """How the film's impedance is sampled and reduced (config ``impedance``).

    max_frequency: Hz, the band [0, max_frequency] sampled and fitted by the reduced element;
    frequencies: Hz, extra frequencies at which Z is also given exactly; tolerance: the reduced
    element's largest relative error over the band (``ReducedImpedance.error``); samples: the
    frequencies of the fit (0 and a geometric series from ``LOWEST_FRACTION`` of the speed's
    frequency to max_frequency), with as many again between them to check it."""

    max_frequency: float = 5000.0
    frequencies: tuple[float, ...] = ()
    tolerance: float = 0.01
    samples: int = 48

    def __post_init__(self):
        positive_number("max_frequency", self.max_frequency)
        object.__setattr__(self, "frequencies", tuple(self.frequencies))
        for value in self.frequencies:
            if finite_number("frequencies", value) < 0.0:
                raise ParameterError("frequencies", value,
                                     f"frequencies must be >= 0 Hz, got {value!r}")
        positive_number("tolerance", self.tolerance)
        whole_number("samples", self.samples, minimum=4)

    def fit_frequencies(self, speed: float) -> np.ndarray:
        """The fit's frequencies (Hz) at ``speed`` (rad/s): 0, then geometric from
        LOWEST_FRACTION of the rotation frequency (the content's transport sets the scale: the
        memory's structure lies about Ω/2) to max_frequency."""
        rotation = abs(speed) / (2.0 * np.pi)
        lowest = (min(LOWEST_FRACTION * rotation, 1e-2 * self.max_frequency) if rotation > 0
                  else self.max_frequency * 1e-4)
        return np.concatenate(([0.0], np.geomspace(lowest, self.max_frequency,
                                                   self.samples - 1)))

    def check_frequencies(self, speed: float) -> np.ndarray:
        """Frequencies (Hz) not used by the fit that judge it: between the fit's (geometric
        means), the runout's and the unbalance's 1x and 2x the rotation frequency (the harmonic
        response's) and the extra ``frequencies``, those within the band."""
        fit = self.fit_frequencies(speed)[1:]
        rotation = abs(speed) / (2.0 * np.pi)
        extra = np.array([rotation, 2.0 * rotation, *self.frequencies])
        extra = extra[(extra > 0.0) & (extra <= self.max_frequency)]
        # every other interval: a fit that holds there holds between its neighbours (tested
        # at frequencies it never saw), for a third fewer factorisations
        between = np.sqrt(fit[:-1] * fit[1:])[::CHECK_STRIDE]
        return np.setdiff1d(np.concatenate((between, extra)), fit)


#: The fit's lowest positive frequency as a fraction of the rotation frequency Ω/(2π).
LOWEST_FRACTION = 0.02
#: The check's frequencies lie in every CHECK_STRIDE-th interval of the fit's.
CHECK_STRIDE = 2
#: Poles of the vector fits tried in turn (the first whose error is within FIT_MARGIN of the
#: tolerance is truncated to the fewest states the tolerance needs).
FIT_ORDERS = (12, 20, 30)
FIT_MARGIN = 0.25


@dataclass(frozen=True)
class ReducedImpedance:
    """Z_r(s) = K_∞ + sC + output (sI − internal)⁻¹ inputs: the reduced element (SI per entry,
    states in the film's scaled coordinates' units). ``error``: max over the fit's and the check
    frequencies of ‖W (Z_r − Z) W‖₂ / ‖W Z W‖₂, W = diag(1, 1/r_o, 1/r_o) (every entry in N/m);
    ``order``: the number of internal states."""

    high_frequency_stiffness: np.ndarray
    damping: np.ndarray
    internal: np.ndarray
    inputs: np.ndarray
    output: np.ndarray
    error: float

    @property
    def order(self) -> int:
        return self.internal.shape[0]

    def __call__(self, s) -> np.ndarray:
        points = np.atleast_1d(np.asarray(s, dtype=complex))
        values = self.high_frequency_stiffness[None] + points[:, None, None] * self.damping[None]
        if self.order:
            values = values + StateSpace(self.internal, self.inputs, self.output,
                                         np.zeros((3, 3)))(points)
        return values if np.ndim(s) else values[0]


def reduce(impedance: FilmImpedance, options: ImpedanceOptions, speed: float,
           lever: float) -> tuple[ReducedImpedance, np.ndarray, np.ndarray]:
    """(the reduced element, the frequencies in Hz, Z there) of ``impedance`` at ``speed``
    (rad/s): Z sampled at the fit's, the check's and ``options.frequencies``; its memory part
    fitted by vector fitting (``fem.film.reduction``) and cut by balanced truncation to
    ``options.tolerance`` on the fit's and the check's frequencies, in the coordinates
    (z, lever ay, lever az) (``lever``: m, the face's outer radius), which give every entry one
    unit. Where the film's matrices leave z and the tilts uncoupled (an axisymmetric face, or
    one with two or more waves: ``decoupled``) each block is fitted on its own, so that the
    element keeps them apart too. A film without memory is exact with no state. A fit that
    misses the tolerance is returned with its error, and warned about."""
    fit, check = options.fit_frequencies(speed), options.check_frequencies(speed)
    frequencies = np.unique(np.concatenate((fit, check, options.frequencies)))
    samples = impedance(2j * np.pi * frequencies)
    none = np.zeros((0, 0)), np.zeros((0, 3)), np.zeros((3, 0))
    if not impedance.memory:
        return (ReducedImpedance(impedance.high_frequency_stiffness, impedance.damping, *none,
                                 0.0), frequencies, samples)
    scaling = np.array([1.0, 1.0 / lever, 1.0 / lever])
    weight = np.outer(scaling, scaling)
    omega = 2 * np.pi * frequencies
    # H = Z − K_∞ − sC, the strictly proper part the reduced element fits
    memory = (samples - impedance.high_frequency_stiffness
              - 1j * omega[:, None, None] * impedance.damping) * weight
    norms = np.linalg.norm(samples * weight, 2, axis=(1, 2))
    at = {value: index for index, value in enumerate(frequencies)}
    fit_rows = [at[value] for value in fit]
    judged = sorted({at[value] for value in np.concatenate((fit, check))})
    blocks = [[0], [1, 2]] if decoupled(impedance) else [[0, 1, 2]]
    parts = [(block, _fitted(omega, memory[np.ix_(range(len(frequencies)), block, block)],
                             norms, fit_rows, judged, options.tolerance)[0]) for block in blocks]
    internal, inputs, output = _assembled(parts)
    reduced = ReducedImpedance(impedance.high_frequency_stiffness, impedance.damping, internal,
                               inputs / scaling[None, :], output / scaling[:, None], 0.0)
    # the assembled element's own error, in the coordinates the blocks were judged in
    error = relative_error(reduced(1j * omega[judged]) * weight, samples[judged] * weight,
                           norms[judged])
    if error > options.tolerance:
        warnings.warn(f"the film's reduced impedance misses impedance.tolerance "
                      f"{options.tolerance:g}: {error:.3g} with {reduced.order} states at "
                      f"{speed:.6g} rad/s (more impedance.samples, or a larger tolerance)",
                      stacklevel=2)
    return replace(reduced, error=error), frequencies, samples


def decoupled(impedance: FilmImpedance) -> bool:
    """The axial and the tilt coordinates uncoupled in K, C and K_∞: their z–γ entries within
    ``coefficients.ROUND_OFF`` of their rows' and columns' diagonals (symmetry makes them 0 on
    an axisymmetric face or one with two or more waves): Z is block diagonal then too."""
    for matrix in (impedance.stiffness, impedance.damping, impedance.high_frequency_stiffness):
        diagonal = np.sqrt(np.abs(np.outer(np.diag(matrix), np.diag(matrix))))
        floor = ROUND_OFF * diagonal
        if np.any(np.abs(matrix[0, 1:]) > floor[0, 1:]) or np.any(
                np.abs(matrix[1:, 0]) > floor[1:, 0]):
            return False
    return True


def _fitted(omega, memory, norms, fit_rows, judged, tolerance):
    """(the fewest-state realisation of the sampled ``memory`` block, its error): a generous
    vector fit first, 12 poles, then 20 or 30 until one is within FIT_MARGIN of the tolerance
    (no more poles than the fit's frequencies fix, with a margin), then balanced truncation."""
    state, error = None, np.inf
    largest = len(fit_rows) - 1
    for order in sorted({min(order, largest) for order in FIT_ORDERS}):
        candidate = vector_fit(omega[fit_rows], memory[fit_rows], order,
                               scale=norms[fit_rows]).realization
        candidate_error = relative_error(candidate(1j * omega[judged]), memory[judged],
                                         norms[judged])
        if candidate_error < error:
            state, error = candidate, candidate_error
        if error <= FIT_MARGIN * tolerance:
            break
    return balanced_truncation(state, omega[judged], memory[judged], tolerance,
                               scale=norms[judged])


def _assembled(parts):
    """The blocks' realisations as one over (z, ay, az): block-diagonal states."""
    total = sum(part.order for _, part in parts)
    internal, inputs, output = np.zeros((total, total)), np.zeros((total, 3)), np.zeros((3, total))
    first = 0
    for block, part in parts:
        states = slice(first, first + part.order)
        internal[states, states] = part.internal
        inputs[states, block] = part.inputs
        output[block, states] = part.output
        first += part.order
    return internal, inputs, output
