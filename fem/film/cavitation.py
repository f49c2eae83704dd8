"""The Reynolds cavitation condition as a bound-constrained quadratic problem.

With the Dirichlet nodes eliminated, the discrete film is ``A p = b`` with ``A`` symmetric positive
definite. The Reynolds (Swift–Stieber) condition ``p >= p_cav`` turns it into

    minimise J(p) = ½ pᵀA p − bᵀp   subject to   p >= l,

whose KKT conditions are the complementarity problem ``λ = A p − b >= 0``, ``p − l >= 0``,
``λ (p − l) = 0``. We measure a point by the NCP residual ``max |min(p − l, λ / diag(A))|``, in the
units of ``p`` (Pa): zero exactly at the solution.

Method, and what its convergence rests on:

1. Primal-dual active set (PDAS, a semismooth Newton method; Hintermüller, Ito & Kunisch 2002):
   given the active set, solve the equations on the free nodes with ``p = l`` on the active ones,
   then take as the next active set ``{λ_i − diag(A)_i (p_i − l_i) > 0}``. When the set repeats,
   the iterate satisfies the KKT conditions exactly. PDAS is proven globally convergent for
   M-matrices only; a P2 stiffness matrix, or P1 on obtuse cells, is not one.
2. So each PDAS step is accepted only if it strictly lowers J at the feasible projection
   ``max(p, l)`` of its iterate. An iterate depends only on its active set, so under this test no
   active set can recur: the PDAS phase ends after finitely many steps, either solved or rejected.
3. After a rejected step, the projected Newton method of Bertsekas (1982, "Projected Newton
   methods for optimization problems with simple constraints", SIAM J. Control Optim. 20) takes
   over from the best feasible point: Newton steps on the free variables, scaled gradient steps on
   the nearly binding ones, Armijo search along the projection arc. For a strictly convex
   quadratic with bounds it converges to the unique minimiser from any start; under strict
   complementarity it identifies the active set in finitely many steps, and on a quadratic the
   Newton step after that is exact. Convergence brings the NCP residual under the tolerance in
   finitely many steps; the point is then re-solved exactly on its active set and checked again.

Both phases factorise the free block once per iteration (SuperLU); the factorisation of the final
free set is kept so that linearised problems with the cavitated set held fixed cost a
back-substitution each.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np
from scipy.sparse import csc_matrix, csr_matrix
from scipy.sparse.linalg import splu

# Armijo parameters of the projected Newton phase (Bertsekas' σ and β)
_SUFFICIENT_DECREASE = 1e-4
_STEP_REDUCTION = 0.5
_SMALLEST_STEP = 1e-12


@dataclass(frozen=True, eq=False)
class BoundedSolution:
    """Minimiser of ½ xᵀA x − bᵀx subject to x >= l, with its certificate.

    x: the solution. active: bool mask of the entries held on the bound.
    pdas_iterations / newton_iterations: active sets solved for by PDAS (the unconstrained start
    included) and projected Newton iterations after a rejected PDAS step (0 if none).
    residual: NCP residual max |min(x − l, λ / diag(A))| at x, units of x.
    solve_free: r ↦ y with A_FF y_F = r_F on the free set F and y = 0 on the active set, from the
    final factorisation (the linearised problem with the active set held fixed).
    """

    x: np.ndarray
    active: np.ndarray
    pdas_iterations: int
    newton_iterations: int
    residual: float
    solve_free: Callable[[np.ndarray], np.ndarray]

    @property
    def iterations(self) -> int:
        """All factorisations of the free block the solve took."""
        return self.pdas_iterations + self.newton_iterations


def ncp_residual(matrix: csr_matrix, rhs: np.ndarray, lower: np.ndarray, x: np.ndarray) -> float:
    """max |min(x − l, (A x − b) / diag(A))|: zero iff x solves the bound-constrained problem."""
    multiplier = (matrix @ x - rhs) / matrix.diagonal()
    return float(np.max(np.abs(np.minimum(x - lower, multiplier)), initial=0.0))


def _energy(matrix, rhs, x) -> float:
    return float(0.5 * x @ (matrix @ x) - rhs @ x)


class _FreeBlockSolver:
    """SuperLU factorisation of A_FF for one free set F, applied to full-length vectors."""

    def __init__(self, matrix: csr_matrix, free: np.ndarray):
        self.free = free.copy()
        block = matrix[free][:, free]
        # symmetric matrix: a minimum-degree ordering of AᵀA + A suits it better than COLAMD
        self._lu = splu(csc_matrix(block), permc_spec="MMD_AT_PLUS_A")

    def __call__(self, residual: np.ndarray) -> np.ndarray:
        solution = np.zeros_like(residual)
        solution[self.free] = self._lu.solve(residual[self.free])
        return solution


def _solve_on_free_set(matrix, rhs, lower, active):
    """x = l on ``active``, A_FF x_F = b_F − A_FA l_A on the rest, and the factorisation used."""
    solver = _FreeBlockSolver(matrix, ~active)
    x = np.where(active, lower, 0.0)
    x = x + solver(rhs - matrix @ x)
    return x, solver


def solve_unbounded(matrix: csr_matrix, rhs: np.ndarray) -> BoundedSolution:
    """A x = b without a bound (cavitation switched off), as a BoundedSolution with no active
    entries and no iterations, so that the coefficients use one code path."""
    no_bound = np.zeros(rhs.shape, dtype=bool)
    x, solver = _solve_on_free_set(csr_matrix(matrix), rhs, np.zeros(rhs.shape), no_bound)
    return BoundedSolution(x, no_bound, 0, 0, 0.0, solver)


def solve_bounded(matrix: csr_matrix, rhs: np.ndarray, lower: np.ndarray, tolerance: float,
                  initial_guess: np.ndarray | None = None,
                  max_iterations: int = 50) -> BoundedSolution:
    """Minimise ½ xᵀA x − bᵀx subject to x >= lower for a sparse SPD ``matrix``.

    PDAS from the active set that its own update rule gives at ``initial_guess`` (e.g. a coarse
    solution prolongated; None: start from the unconstrained solution), safeguarded by the
    energy, then projected Newton if a PDAS step is rejected (see the module docstring).
    ``tolerance``: NCP residual, in the units of x, at which the projected Newton phase stops.
    Raises RuntimeError with the iteration count and the residual if neither phase converges
    within ``max_iterations`` factorisations each.
    """
    matrix = csr_matrix(matrix)
    scale = matrix.diagonal()
    active = np.zeros(rhs.shape, dtype=bool)
    if initial_guess is not None:
        guess = np.maximum(initial_guess, lower)
        active = (matrix @ guess - rhs) - scale * (guess - lower) > 0.0
    best, best_energy = None, np.inf
    for pdas_iterations in range(1, max_iterations + 1):
        x, solver = _solve_on_free_set(matrix, rhs, lower, active)
        multiplier = matrix @ x - rhs
        next_active = multiplier - scale * (x - lower) > 0.0
        if np.array_equal(next_active, active):
            return BoundedSolution(x, active, pdas_iterations, 0,
                                   ncp_residual(matrix, rhs, lower, x), solver)
        feasible = np.maximum(x, lower)
        energy = _energy(matrix, rhs, feasible)
        if energy >= best_energy:
            return _projected_newton(matrix, rhs, lower, best, tolerance, max_iterations,
                                     pdas_iterations)
        best, best_energy, active = feasible, energy, next_active
    return _projected_newton(matrix, rhs, lower, best, tolerance, max_iterations, pdas_iterations)


def _projected_newton(matrix, rhs, lower, x, tolerance, max_iterations,
                      pdas_iterations) -> BoundedSolution:
    """Bertsekas' projected Newton method from the feasible point x (see the module docstring)."""
    scale = matrix.diagonal()
    # ε of Bertsekas' ε-active set, in the units of x
    margin = max(np.max(np.abs(x - lower)), tolerance)
    solver = None
    for iteration in range(1, max_iterations + 1):
        gradient = matrix @ x - rhs
        residual = ncp_residual(matrix, rhs, lower, x)
        if residual <= tolerance:
            return _certified(matrix, rhs, lower, x, solver, pdas_iterations, iteration - 1,
                              tolerance)
        binding = (x - lower <= min(margin, residual)) & (gradient > 0.0)
        solver = _FreeBlockSolver(matrix, ~binding)
        direction = np.where(binding, -gradient / scale, -solver(gradient))
        energy = _energy(matrix, rhs, x)
        step = 1.0
        while True:
            trial = np.maximum(x + step * direction, lower)
            promised = (-step * gradient[~binding] @ direction[~binding]
                        + gradient[binding] @ (x - trial)[binding])
            if energy - _energy(matrix, rhs, trial) >= _SUFFICIENT_DECREASE * promised:
                break
            step *= _STEP_REDUCTION
            if step < _SMALLEST_STEP:
                raise RuntimeError(
                    f"cavitation: projected Newton line search failed at iteration {iteration} "
                    f"(after {pdas_iterations} PDAS iterations), NCP residual {residual:.3e}")
        x = trial
    raise RuntimeError(
        f"cavitation: no convergence after {pdas_iterations} PDAS and {max_iterations} projected "
        f"Newton iterations: NCP residual {ncp_residual(matrix, rhs, lower, x):.3e} > "
        f"tolerance {tolerance:.3e}")


def _certified(matrix, rhs, lower, x, solver, pdas_iterations, newton_iterations, tolerance):
    """The converged point, re-solved exactly on its active set if the last factorisation was of
    another free set, so that ``solve_free`` holds the final active set fixed."""
    active = x <= lower
    if solver is None or not np.array_equal(solver.free, ~active):
        x, solver = _solve_on_free_set(matrix, rhs, lower, active)
        newton_iterations += 1
    residual = ncp_residual(matrix, rhs, lower, x)
    if residual > tolerance:
        raise RuntimeError(
            f"cavitation: the active set found after {pdas_iterations} PDAS and "
            f"{newton_iterations} projected Newton iterations leaves an NCP residual "
            f"{residual:.3e} > tolerance {tolerance:.3e}")
    return BoundedSolution(x, active, pdas_iterations, newton_iterations, residual, solver)
