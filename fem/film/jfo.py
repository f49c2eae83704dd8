"""Mass-conserving cavitation (JFO, Elrod–Adams) as a complementarity problem, on nodal values
at the vertices (the polar grid's finite volumes, or P1 triangles).

Unknowns per node: the pressure p (Pa) and the film fraction θ (1 in a full film). With the
Reynolds operator A (``fem.film.assembly``) and the upwinded transport L of the content θh
(``fem.film.transport``), the interior nodes satisfy R(p, θ) = A p − L θ = 0 (m³/s per node) and
min(p − p_cav, c (1 − θ)) = 0, c a pressure scale (Pa); the nodes on r_i and r_o hold their
pressure and θ = 1. On a cavitated set C (p = p_cav) and its complement F (θ = 1) the equations
are linear in (p_F, θ_C), with the mixed matrix J_C = [A_{I,F} | −L_{I,C}], a non-singular
M-matrix: the discrete problem has exactly one solution.

Solver: semismooth Newton on the min function (primal-dual active set), safeguarded by a
Fischer–Burmeister merit (the phase ends after ``MERIT_STALLS`` sets that do not lower the best
one, or at a repeated set), with damped Newton on the Fischer–Burmeister equations from the best
set as the fallback. On a large grid each next set is first settled on a band about the nodes it
switches, the rest held (``SETTLED_BAND``). Consecutive sets differ in a few columns of J_C: one
LU serves the next sets through low-rank (Sherman–Morrison–Woodbury) corrections while few nodes
have switched (``_SetSolver``). The discretisation, the uniqueness proof and the convergence
argument: docs/model.md, "The mass-conserving film: discrete problem and solver".
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from functools import cached_property, lru_cache
from typing import Callable

import numpy as np
from scipy.linalg import lu_factor, lu_solve
from scipy.linalg.lapack import dgbtrf, dgbtrs, zgbtrf, zgbtrs
from scipy.sparse import csc_matrix, csr_matrix
from scipy.sparse.linalg import splu

from ..parameters import BoundaryPressures, FaceGeometry, Fluid, MeshOptions, ParameterError
from .assembly import GapChange, ReynoldsSystem, ViscosityField, assemble_reynolds, film_basis
from .mesh import elimination_order, polar_grid
from .pattern import Pattern
from .transport import UpwindedTransport, film_content_transport

# complementarity residual accepted, relative to the pressure scale c (as fem.film.pressure)
RELATIVE_TOLERANCE = 1e-9

# Armijo parameters of the Fischer–Burmeister phase
_SUFFICIENT_DECREASE = 1e-4
_STEP_REDUCTION = 0.5
_SMALLEST_STEP = 1e-12
# an element of the generalised Jacobian of φ at the kink a = b = 0
_KINK_SLOPE = 1.0 - 1.0 / np.sqrt(2.0)

#: A cavitated set is solved with the LU of an earlier set's matrix and a low-rank correction
#: while it needs at most this many new back-substitutions (one per node switched since that
#: factorisation) and differs from it in at most SWITCH_LIMIT nodes; else it is factorised. On
#: one BLAS thread (``fem.serial``) a block of 48 back-substitutions costs 0.75 of a
#: factorisation at 3e3 nodes and 0.9 at 1.5e5 (one alone 1/20); with 48 rather than 16 the
#: solve at 3.8e4 nodes took 20 % less (measured).
UPDATE_LIMIT = 48
SWITCH_LIMIT = 160

#: The first set from a guess also holds the nodes where the guess's film fraction is below
#: 1 − STARTING_PARTIAL_FILM: a coarse grid's pressure interpolated next to r_i or r_o takes
#: half the boundary's pressure across the coarse cell, which hides the thin partial film
#: (θ 0.94–0.99) the fine grid has there, and the semismooth Newton sets then grow that cavity
#: by one node per wave each (measured on the default mesh over 4 faces, 2 sealed pressures,
#: 800–3000 r/min: 2–6 sets on the fine grid instead of 4–17; 0.1 finds no more than
#: ``cavitated_set`` alone, 1e-3 overshoots and takes more sets).
STARTING_PARTIAL_FILM = 0.01
#: The semismooth Newton phase goes on past a set whose merit is no lower than the best one's
#: up to this many times (the best set starts the Fischer–Burmeister phase), and stops at a set
#: it has solved before: a set that overshoots is corrected by the next (the same sweep: the
#: Fischer–Burmeister phase, one factorisation per step, taken 0 instead of 8–19 times).
MERIT_STALLS = 3

#: The nodes a semismooth Newton step switches lie along the free boundary, which a coarse
#: grid's guess puts a cell or two off: each step on the whole fine grid then costs a
#: factorisation (at 1.5e5 nodes 1 641, then 252 nodes switched; at 1e6 4 386, 1 135, 79),
#: and a tail of sets grows a cavity's tip by a node per wave each. So on a grid of at least
#: SETTLED_NODES interior nodes the next set is first decided by the complementarity problem
#: on the nodes within SETTLED_BAND graph steps of those the step switches, every other node
#: held at the state just solved (``_settled_set``), while that band is at most SETTLED_SHARE
#: of the nodes. Its far field is the fine film of the last set, so it is close (a coarse
#: film interpolated as the held field put the band's boundary hundreds of nodes off on a deep
#: two-wave face). Measured over 3 faces x 800/1600/3000 r/min at 1.5e5 nodes: 2 fine
#: factorisations and 3 sets instead of 3–4 and 4–8, the solve 9 % faster in all; at 1e6 nodes
#: 3 and 5 instead of 4 and 14, 42.5 s instead of 65.2 s; at 3.8e4 nodes slower (0.84–0.92
#: against 0.70–0.86 s: the first band is over SETTLED_SHARE, and a factorisation of the whole
#: costs little more than a band's). A band's problem that takes more than SETTLED_ITERATIONS
#: iterations proposes nothing (measured: 1–7 at 1.5e5 and 1e6 nodes).
SETTLED_BAND = 6
SETTLED_SHARE = 0.3
SETTLED_NODES = 100_000
SETTLED_ITERATIONS = 20

#: A solve started from a nearby film reuses that film's final factorisation (of the matrix at
#: the other gap, speed or viscosity) by iterative refinement on the exact matrix while the
#: residual falls below REFINED of the right-hand side within REFINEMENT_STEPS steps, each at
#: least halving it; else it factorises. A Newton step of the force balance moves the matrix by
#: 1e-3 to 1e-2: 4 to 8 steps, a few back-substitutions instead of a factorisation.
REFINED = 1e-13
REFINEMENT_STEPS = 12
#: ... or once a step no longer halves the residual, if it is below REFINED_FLOOR of the
#: right-hand side: then it is at its own round-off, which an exact factorisation's solve
#: leaves too (the tilt stiffness's right-hand sides stop at 1e-12 at 1.5e5 nodes, measured).
REFINED_FLOOR = 1e-10
#: The linearisations of a film solved on a reused operator (the coefficients' right-hand
#: sides, each refined) stay on it only if its state took at most this many refinement steps
#: (a force balance's last Newton steps: 2–3); else the final set is factorised first (a 1 %
#: speed step takes 6–7: the warm solve costs 30 % less at 3e3 and 4e4 nodes, the same at
#: 1.5e5, measured).
LINEARISED_REFINEMENT = 3


@dataclass(frozen=True, eq=False)
class MassConservingSolution:
    """The discrete JFO film on one system, with its certificate and linearisations.

    pressure: p at every node, Pa. film_fraction: θ at every node (1 on the boundary circles).
    cavitated: bool per node, the set C held at p = p_cav (interior nodes only).
    active_set_iterations: cavitated sets solved by the semismooth Newton phase;
    newton_iterations: steps of the Fischer–Burmeister phase and its final exact re-solve (0 if
    not needed). factorisations: sparse LU factorisations the solve took (the other sets were
    low-rank corrections of one, ``UPDATE_LIMIT``).
    complementarity_residual: max over interior nodes of |min(p − p_cav, c (1 − θ))|, Pa.
    mass_residual: max over interior nodes of |(A p − L θ)_i|, m³/s.
    solve_linearised: r ↦ (x_p, x_θ), interior vectors (or arrays of them as columns, shape
    (interior nodes, k)): J_C (x_p on F, x_θ on C) = r with x_p = 0 on C and x_θ = 0 on F: the
    linearised film with the cavitated set held fixed (r in m³/s).
    solve_full_film: r ↦ x, interior vectors (or columns, as above): A_FF x_F = r_F and x = 0 on
    C. It is the instantaneous response of the film to a uniform squeeze ḣ with the content θh
    of the cavity frozen (the liquid is incompressible, so an opening gap fills the cavity with
    gas rather than changing θh there at once): A_FF δp_F = −ḣ a_F, c_e = a_Fᵀ A_FF⁻¹ a_F
    (``fem.film.coefficients.squeeze_damping``). Factorised on first call.
    reusable: the final set's solution operator (its ``reusable`` the factorisation it ends on,
    its own once a linearisation has factorised it), in the solver's order of the interior nodes,
    for a later solve of the same mesh to start from (``solve_complementarity``'s ``reuse``).
    """

    pressure: np.ndarray
    film_fraction: np.ndarray
    cavitated: np.ndarray
    active_set_iterations: int
    newton_iterations: int
    factorisations: int
    complementarity_residual: float
    mass_residual: float
    solve_linearised: Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]]
    solve_full_film: Callable[[np.ndarray], np.ndarray]
    reusable: object = field(default=None, repr=False)

    @property
    def iterations(self) -> int:
        """All cavitated sets and Newton steps the solve took."""
        return self.active_set_iterations + self.newton_iterations


class _Problem:
    """The interior equations A_II p − L_II θ = q with the boundary values moved to q, and what a
    solution over all nodes is made of: the context every phase of the solver shares.

    The interior nodes are numbered in the order of ``interior``; ``ordered``: that order is a
    fill-reducing one (e.g. ``fem.film.mesh.nested_dissection``) and every factorisation keeps it,
    else SuperLU orders each matrix by minimum degree; ``banded``: it is a band order
    (``fem.film.mesh.folded_band``) and every matrix is factorised as a dense band (``BandLU``);
    keep_block: the pattern keeps this order's block (``fem.film.pattern.Pattern.block``).
    The nodes that are not interior hold ``boundary_pressure`` and ``boundary_fraction`` (θ = 1
    where None: the circles r_i and r_o; a settled set's band holds the rest of the film).
    """

    def __init__(self, conductance, transport, interior, boundary_pressure,
                 cavitation_pressure, pressure_scale, ordered, pattern=None, banded=False,
                 boundary_fraction=None, keep_block=True):
        pattern = Pattern.covering(conductance, transport) if pattern is None else pattern
        values = (pattern.data(conductance), pattern.data(transport))
        block = pattern.block(interior, keep_block)
        self.nodes = pattern.size
        self.interior = interior
        self.boundary_pressure = boundary_pressure
        self.boundary_fraction = (np.ones(pattern.size) if boundary_fraction is None
                                  else boundary_fraction)
        coupled, held = block.coupling, block.coupling_columns
        self.source = np.bincount(block.coupling_rows,
                                  values[1][coupled] * self.boundary_fraction[held]
                                  - values[0][coupled] * boundary_pressure[held], block.size)
        self._pattern = block
        self._values = tuple(value[block.positions] for value in values)
        self.conductance, self.transport = (
            csc_matrix((value, block.indices, block.indptr), shape=(block.size, block.size))
            for value in self._values)
        self.bound = cavitation_pressure
        self.scale = pressure_scale
        self.ordered, self.banded = ordered, banded
        # m³/s per unit of the scaled residual: the diagonal of either column kind
        self.row_scale = (pressure_scale * self._values[0][block.diagonal]
                          + abs(self._values[1][block.diagonal]))
        # a node the sliding face carries no content through (none at standstill) cannot hold a
        # cavity: its column of L is zero, and its θ would be undetermined
        self.transported = np.bincount(block.column_of_entry, abs(self._values[1]),
                                       block.size) > 0.0
        self._column_of_entry = block.column_of_entry

    @property
    def size(self) -> int:
        return self._pattern.size

    @cached_property
    def graph(self) -> csc_matrix:
        """The interior nodes' graph (a node its own neighbour), entries 1."""
        return csc_matrix((np.ones(self._pattern.indices.size), self._pattern.indices,
                           self._pattern.indptr), shape=(self.size, self.size))

    def residual(self, pressure, film_fraction):
        return self.conductance @ pressure - self.transport @ film_fraction - self.source

    def complementarity(self, pressure, film_fraction):
        return np.minimum(pressure - self.bound, self.scale * (1.0 - film_fraction))

    def fischer_burmeister(self, pressure, film_fraction):
        """φ(a, b) and its partial derivatives (∂φ/∂a, ∂φ/∂b), a = (p − p_cav)/c, b = 1 − θ."""
        a = (pressure - self.bound) / self.scale
        b = 1.0 - film_fraction
        norm = np.hypot(a, b)
        kink = norm == 0.0
        safe = np.where(kink, 1.0, norm)
        slope_a = np.where(kink, _KINK_SLOPE, 1.0 - a / safe)
        slope_b = np.where(kink, _KINK_SLOPE, 1.0 - b / safe)
        return a + b - norm, slope_a, slope_b

    def cavitated_set(self, pressure, film_fraction):
        """The semismooth Newton choice: C = {i: c (1 − θ_i) > p_i − p_cav}, among the nodes
        that carry content."""
        return (self.scale * (1.0 - film_fraction) > pressure - self.bound) & self.transported

    def starting_set(self, pressure, film_fraction):
        """The first set from a guess (p, θ) of another film (a coarser grid's, interpolated,
        or a nearby film's): ``cavitated_set``, and every node the guess has in a partial film,
        θ < 1 − STARTING_PARTIAL_FILM."""
        return self.cavitated_set(pressure, film_fraction) | (
            (film_fraction < 1.0 - STARTING_PARTIAL_FILM) & self.transported)

    def merit(self, pressure, film_fraction):
        """Ψ = ½‖R/s‖² + ½‖φ‖², dimensionless."""
        scaled = self.residual(pressure, film_fraction) / self.row_scale
        phi = self.fischer_burmeister(pressure, film_fraction)[0]
        return 0.5 * float(scaled @ scaled + phi @ phi)

    def mixed_matrix(self, pressure_weight, content_weight) -> csc_matrix:
        """A_II diag(u) − L_II diag(v): the columns of a piece (u, v in {0, 1}) or of a
        Fischer–Burmeister Newton matrix (u, v >= 0)."""
        column = self._column_of_entry
        conductance, transport = self._values
        values = conductance * pressure_weight[column] - transport * content_weight[column]
        return csc_matrix((values, self._pattern.indices, self._pattern.indptr),
                          shape=(self.size, self.size))

    def mixed_product(self, pressure_weight, content_weight, vector):
        """(A_II diag(u) − L_II diag(v)) x, for x one vector or columns of vectors."""
        if vector.ndim == 2:
            pressure_weight, content_weight = pressure_weight[:, None], content_weight[:, None]
        return (self.conductance @ (pressure_weight * vector)
                - self.transport @ (content_weight * vector))

    def column_change(self, nodes, joins_full_film):
        """The columns ±(c A_II + L_II)[:, j] by which the scaled mixed matrix J_C D_C of a set
        (``unknown_scale``) changes when the ``nodes`` j switch (+ for a node that joins the full
        film), dense (size, len(nodes))."""
        change = np.zeros((self.size, len(nodes)), order="F")
        pattern = self._pattern
        sign = np.where(joins_full_film, 1.0, -1.0)
        for position, (node, direction) in enumerate(zip(nodes, sign)):
            entries = slice(pattern.indptr[node], pattern.indptr[node + 1])
            change[pattern.indices[entries], position] = direction * (
                self.scale * self._values[0][entries] + self._values[1][entries])
        return change

    def unknown_scale(self, cavitated):
        """D_C: c on the full-film nodes (unknown p), 1 on the cavitated ones (unknown θ), which
        gives the columns of J_C D_C one size (m³/s): a set's factorisation and its low-rank
        corrections are of J_C D_C, in the unknowns D_C⁻¹ (p_F, θ_C)."""
        return np.where(cavitated, 1.0, self.scale)

    def full_film_block(self, cavitated) -> csc_matrix:
        """A_FF: A_II on the full-film nodes F = not ``cavitated``, in their order here (the
        elimination order restricted to F), gathered from the pattern's entries. Factorised on
        its own, it fills less than A_II with the columns of C reduced to their diagonal (the
        same solution on F): 2.8 against 8.5 ms at 3e3 nodes, 0.30 against 0.49 s at 1.5e5
        (measured)."""
        free = ~cavitated
        number = np.cumsum(free) - 1
        rows, columns = self._pattern.indices, self._column_of_entry
        kept = np.flatnonzero(free[rows] & free[columns])
        size = int(free.sum())
        indptr = np.concatenate(([0], np.cumsum(np.bincount(number[columns[kept]],
                                                            minlength=size))))
        return csc_matrix((self._values[0][kept], number[rows[kept]], indptr),
                          shape=(size, size))

    def set_source(self, cavitated):
        """b of a set's equations J_C (p_F, θ_C) = b: −R of p = p_cav on C, 0 on F, and θ = 1
        on F, 0 on C."""
        return -self.residual(np.where(cavitated, self.bound, 0.0), (~cavitated).astype(float))

    def scaled_mixed_matrix(self, cavitated):
        """J_C D_C (``unknown_scale``)."""
        return self.mixed_matrix(self.scale * (~cavitated), cavitated.astype(float))

    def factorised(self, matrix: csc_matrix):
        if self.banded:
            return BandLU(matrix)
        # the matrices are structurally symmetric (the mesh graph) and diagonally dominant by
        # columns, so the diagonal pivots of a symmetric ordering pass the threshold and the
        # ordering's fill is kept (COLAMD with partial pivoting fills about 2.6 times more)
        return splu(matrix, permc_spec="NATURAL" if self.ordered else "MMD_AT_PLUS_A",
                    diag_pivot_thresh=0.1, options={"SymmetricMode": True})


class BandLU:
    """The LU of a sparse matrix in a band order, as a dense band (LAPACK's dgbtrf, or zgbtrf
    for a complex one: the film's impedance; partial pivoting), with SuperLU's ``solve``: on a
    thin polar grid in its folded band order (``fem.film.mesh.elimination_order``) it
    factorises several times faster than SuperLU in the nested dissection order, for
    back-substitutions as fast."""

    def __init__(self, matrix: csc_matrix):
        size = matrix.shape[0]
        rows = matrix.indices
        columns = np.repeat(np.arange(size), np.diff(matrix.indptr))
        self._lower = max(int(np.max(rows - columns, initial=0)), 0)
        self._upper = max(int(np.max(columns - rows, initial=0)), 0)
        # LAPACK's band storage, with room for the fill of the row interchanges
        band = np.zeros((2 * self._lower + self._upper + 1, size), dtype=matrix.dtype, order="F")
        band[self._lower + self._upper + rows - columns, columns] = matrix.data
        complex_band = np.iscomplexobj(band)
        factorise = zgbtrf if complex_band else dgbtrf
        self._substitute = zgbtrs if complex_band else dgbtrs
        self._factor, self._pivots, info = factorise(band, self._lower, self._upper,
                                                     overwrite_ab=True)
        if info > 0:
            raise RuntimeError(f"band LU: the matrix is singular (zero pivot {info})")

    def solve(self, rhs: np.ndarray) -> np.ndarray:
        solution, _ = self._substitute(self._factor, self._lower, self._upper, rhs, self._pivots)
        return solution


class _SetSolver:
    """J_C⁻¹ for the cavitated sets C the semismooth Newton phase visits.

    Consecutive sets differ in few nodes, and J_C only in their columns. The LU of one set's
    scaled matrix B = J_0 D_0 (the base; ``_Problem.unknown_scale``) serves a later set C through
    the Sherman–Morrison–Woodbury formula: J_C D_C = B + U E_Sᵀ, S the nodes whose kind differs
    from the base's, U = ±(c A + L)[:, S] (``_Problem.column_change``), so (J_C D_C)⁻¹ b =
    y − Z (I + Z_S)⁻¹ y_S with y = B⁻¹ b and Z = B⁻¹ U: one back-substitution per switched node,
    kept for the later sets. Every corrected solve takes a step of iterative refinement on the
    exact J_C. With ``reuse`` (an earlier film's final ``_SetSolution``) the base is that film's
    operator, the inverse of a nearby matrix, and the solves refine until converged.
    """

    def __init__(self, problem: _Problem, reuse=None):
        self.problem = problem
        self.factorisations = 0
        self._base = None
        self._base_cavitated = None
        self._solutions = None  # Z, a column per node switched since the base (Fortran order)
        self._column = {}       # node -> its column of Z
        self._exact = True
        if reuse is not None and reuse.cavitated.size == problem.size:
            self._start_base(_ReusedBase(reuse), reuse.cavitated, exact=False)

    def _start_base(self, base, cavitated, exact):
        self._base, self._base_cavitated, self._exact = base, cavitated.copy(), exact
        # a new array per base: the sets solved on the last one keep theirs
        self._solutions = np.empty((self.problem.size, SWITCH_LIMIT + UPDATE_LIMIT), order="F")
        self._column = {}

    def solve_set(self, cavitated: np.ndarray) -> _SetSolution:
        """The solution operator and the state of the set ``cavitated``."""
        if self._base is not None:
            switched = np.flatnonzero(cavitated != self._base_cavitated)
            new = [node for node in switched if node not in self._column]
            if not (len(new) > UPDATE_LIMIT or switched.size > SWITCH_LIMIT
                    or len(self._column) + len(new) > self._solutions.shape[1]):
                try:
                    return self._corrected_set(cavitated, switched, new)
                except _NotRefined:
                    pass
        self._start_base(self.problem.factorised(self.problem.scaled_mixed_matrix(cavitated)),
                         cavitated, exact=True)
        self.factorisations += 1
        return self._corrected_set(cavitated, np.zeros(0, dtype=int), [])

    def _corrected_set(self, cavitated, switched, new):
        problem = self.problem
        rhs = problem.set_source(cavitated)
        # the new columns of Z and y = B⁻¹ b of the state in one back-substitution
        solved = self._base.solve(np.asfortranarray(np.column_stack((
            problem.column_change(np.array(new, dtype=int), ~cavitated[new]), rhs))))
        if new:
            first = len(self._column)
            self._solutions[:, first:first + len(new)] = solved[:, :-1]
            self._column.update((node, first + offset) for offset, node in enumerate(new))
        return _SetSolution(problem, cavitated, self._base, switched,
                            self._solutions[:, :len(self._column)],
                            np.array([self._column[node] for node in switched], dtype=int),
                            self._exact, rhs, solved[:, -1])


class _NotRefined(Exception):
    """Iterative refinement on an inexact base did not reach ``REFINED``."""


class _ReusedBase:
    """An earlier film's final operator as a base: B⁻¹ b = D⁻¹ J⁻¹ b in its unknowns' scale,
    without that operator's own refinement step (the solves on this base refine on the new
    matrix until converged, which takes its round-off too)."""

    def __init__(self, solution: _SetSolution):
        self.solution = solution
        self._scale = solution.problem.unknown_scale(solution.cavitated)

    def solve(self, rhs):
        unknown = self.solution._corrected(rhs)
        return unknown / (self._scale if unknown.ndim == 1 else self._scale[:, None])


class _SetSolution:
    """J_C⁻¹ for one cavitated set: a base operator (the LU of a set's matrix, exact, or an
    earlier film's final operator), corrected on the ``switched`` nodes by their ``columns`` of
    ``solutions`` (Z, see ``_SetSolver``), refined on the exact J_C, and the state it gives.

    reusable: the operator a later solve may start from: this one if its base is exact, else
    that base (so that reuse never nests). The linearisations (``__call__``) on a reused base
    factorise this set first when its state took more than ``LINEARISED_REFINEMENT`` steps.
    On an exact base the state is left without its step of iterative refinement (the low-rank
    correction's round-off, far below the solver tolerance) until ``refine``: a set that does
    not solve the problem only decides the next one. ``source``: the right-hand side b of the
    state (``_Problem.set_source``) and ``based``: B⁻¹ b, when already in hand.
    """

    def __init__(self, problem: _Problem, cavitated, base, switched, solutions, columns,
                 exact=True, source=None, based=None):
        self.problem = problem
        self.cavitated = cavitated.copy()
        self._full_weight = (~cavitated).astype(float)
        self._scale = problem.unknown_scale(cavitated)
        self._base = base
        self._switched = switched
        self._exact = exact
        if switched.size:
            self._solutions, self._columns = solutions, columns
            # finite by construction: scipy's finiteness checks cost more than these small LUs
            self._capacitance = lu_factor(np.eye(switched.size)
                                          + solutions[switched][:, columns], check_finite=False)
        self._rhs = problem.set_source(cavitated) if source is None else source
        if exact:
            self._state(self._corrected(self._rhs, based))
            self.refined, self._state_steps = not switched.size, 0
        else:
            self._state(self.solve(self._rhs, based))
            self.refined, self._state_steps = True, self._steps

    @property
    def reusable(self) -> _SetSolution:
        """This set's operator if its base is exact (its own LU since ``_factorise``), else
        that base's."""
        return self if self._exact else self._base.solution

    def _state(self, unknown):
        self._unknown = unknown
        # p = p_cav on C and θ = 1 on F; the unknowns enter through J_C
        self.pressure = np.where(self.cavitated, self.problem.bound, unknown)
        self.film_fraction = np.where(self.cavitated, unknown, 1.0)

    def refine(self) -> None:
        """The state after its step of iterative refinement on J_C (once)."""
        if not self.refined:
            self._state(self._unknown + self._corrected(self._residual(self._rhs,
                                                                       self._unknown)))
            self.refined = True

    def solve(self, rhs: np.ndarray, based: np.ndarray | None = None) -> np.ndarray:
        """x with J_C x = rhs (a vector, or vectors as columns; ``based``: B⁻¹ rhs, when
        already in hand)."""
        solution = self._corrected(rhs, based)
        self._steps = 0
        if self._exact:
            if self._switched.size:  # the low-rank correction's round-off
                solution += self._corrected(self._residual(rhs, solution))
            return solution
        scale = np.max(np.abs(rhs), initial=0.0)
        residual = self._residual(rhs, solution)
        size, accepted = np.max(np.abs(residual), initial=0.0), REFINED
        for self._steps in range(REFINEMENT_STEPS):
            if size <= REFINED * scale:
                return solution
            solution += self._corrected(residual)
            residual = self._residual(rhs, solution)
            size, last = np.max(np.abs(residual)), size
            if size > 0.5 * last:
                accepted = REFINED_FLOOR
                break
        if size <= accepted * scale:
            return solution
        raise _NotRefined

    def _residual(self, rhs, solution):
        return rhs - self.problem.mixed_product(self._full_weight, self.cavitated.astype(float),
                                                solution)

    def _corrected(self, rhs, based=None):
        """D_C (B + U E_Sᵀ)⁻¹ rhs (``based``: B⁻¹ rhs, when already in hand)."""
        solution = self._base.solve(np.asfortranarray(rhs)) if based is None else based
        if self._switched.size:
            weights = np.zeros((self._solutions.shape[1],) + solution.shape[1:])
            weights[self._columns] = lu_solve(self._capacitance, solution[self._switched],
                                              check_finite=False)
            solution -= self._solutions @ weights
        return solution * (self._scale if solution.ndim == 1 else self._scale[:, None])

    def __call__(self, residual: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        if not self._exact and self._state_steps > LINEARISED_REFINEMENT:
            self._factorise()
        try:
            unknown = self.solve(residual)
        except _NotRefined:  # a right-hand side the reused factorisation does not refine
            self._factorise()
            unknown = self.solve(residual)
        cavitated = self.cavitated if unknown.ndim == 1 else self.cavitated[:, None]
        return np.where(cavitated, 0.0, unknown), np.where(cavitated, unknown, 0.0)

    def _factorise(self):
        """This set's own LU as the base, for the solves from now on."""
        self._base = self.problem.factorised(self.problem.scaled_mixed_matrix(self.cavitated))
        self._switched, self._exact = np.zeros(0, dtype=int), True


class _FullFilmSolver:
    """A_FF⁻¹ on the full-film set, factorised when first needed
    (``_Problem.full_film_block``)."""

    def __init__(self, problem: _Problem, cavitated: np.ndarray):
        self._problem = problem
        self._cavitated = cavitated
        self._lu = None

    def __call__(self, residual: np.ndarray) -> np.ndarray:
        if self._lu is None:
            self._lu = self._problem.factorised(self._problem.full_film_block(self._cavitated))
        free = ~self._cavitated
        solution = np.zeros(residual.shape)
        solution[free] = self._lu.solve(np.asfortranarray(residual[free]))
        return solution


def solve_complementarity(conductance: csr_matrix, transport: csr_matrix, interior: np.ndarray,
                          boundary_pressure: np.ndarray, cavitation_pressure: float,
                          pressure_scale: float, tolerance: float,
                          initial_guess: tuple[np.ndarray, np.ndarray] | None = None,
                          max_iterations: int = 50, ordered: bool = False,
                          reuse: MassConservingSolution | None = None,
                          pattern: Pattern | None = None,
                          banded: bool = False,
                          boundary_fraction: np.ndarray | None = None,
                          band: bool = False) -> MassConservingSolution:
    """The discrete JFO film A p − L θ = 0 on ``interior`` with complementarity (docs/model.md).

    conductance: A, m³/(Pa s); transport: L (upwinded, ``fem.film.transport``), m³/s; both over all
    nodes. boundary_pressure: Pa at every node, read on the non-interior ones (θ = 1 there, or
    ``boundary_fraction`` at every node, read on the same).
    pressure_scale: c, Pa. tolerance: complementarity residual accepted, Pa.
    initial_guess: (p, θ) at the interior nodes, in the order of ``interior`` (e.g. a coarse
    film interpolated), which sets the first cavitated set (``_Problem.starting_set``); None:
    start from the full film, whose merit the next sets need not beat.
    ordered: ``interior`` lists the nodes in a fill-reducing elimination order, which every
    factorisation keeps (else each is ordered by minimum degree); banded: that order is a band
    order, and every matrix is factorised as a dense band. The interior vectors of the
    solution's ``solve_linearised`` and ``solve_full_film`` are in the order of ``interior``.
    reuse: a solution of a nearby problem on the same nodes in the same order (another gap,
    speed or viscosity): its final factorisation serves this problem's sets while iterative
    refinement on the exact matrices converges (``REFINED``), else they are factorised; the
    solution is the same either way. pattern: a ``fem.film.pattern.Pattern`` that holds the entries
    of both matrices, whose interior block in this order is kept for the next solve (e.g. the
    basis's); None: one covering the two matrices, for this solve only. On a grid of
    SETTLED_NODES or more (not banded), each next set is settled on a band first
    (``_settled_set``); the solution is the same either way. ``factorisations`` counts those of
    the whole interior (a band's are of its nodes alone). band: this problem is such a band:
    no bands of its own, and its order is not kept in ``pattern``.
    Raises RuntimeError with the iteration counts and the complementarity residual if neither
    phase converges within ``max_iterations`` iterations each.
    """
    pattern = Pattern.covering(conductance, transport) if pattern is None else pattern
    problem = _Problem(conductance, transport, np.asarray(interior), boundary_pressure,
                       float(cavitation_pressure), float(pressure_scale), ordered, pattern,
                       banded, boundary_fraction, keep_block=not band)
    sets = _SetSolver(problem, None if reuse is None else reuse.reusable.reusable)
    settle = not (band or banded) and problem.size >= SETTLED_NODES
    cavitated = np.zeros(problem.size, dtype=bool)
    if initial_guess is not None:
        cavitated = problem.starting_set(*initial_guess)
    best, best_merit, stalls, visited = None, np.inf, 0, set()
    for iteration in range(1, max_iterations + 1):
        visited.add(np.packbits(cavitated).tobytes())
        solved = sets.solve_set(cavitated)
        if _solves(problem, solved, tolerance):
            return _solution(problem, solved, iteration, 0, sets.factorisations)
        # the full film (no guess) is no baseline: its merit is below that of the sets its
        # negative pressures lead to
        merit = (problem.merit(solved.pressure, solved.film_fraction)
                 if initial_guess is not None or iteration > 1 else np.inf)
        if merit < best_merit or best is None:
            best, best_merit = solved, merit
        else:
            stalls += 1
            if stalls > MERIT_STALLS:
                break
        cavitated = problem.cavitated_set(solved.pressure, solved.film_fraction)
        if settle:
            settled = _settled_set(problem, solved, cavitated, conductance, transport, pattern,
                                   tolerance)
            # a settled set seen before is no cycle of the semismooth Newton step's own
            if np.packbits(settled).tobytes() not in visited:
                cavitated = settled
        if np.packbits(cavitated).tobytes() in visited:  # a cycle of sets
            break
    return _fischer_burmeister_newton(problem, sets, best, iteration, tolerance, max_iterations)


def _settled_set(problem, solved, proposed, conductance, transport, pattern, tolerance):
    """The next set after the state of the set ``solved``: ``proposed`` (the semismooth Newton
    choice), re-decided on the nodes within SETTLED_BAND steps of those it switches by the
    complementarity problem on them alone, every other node held at the state; ``proposed``
    itself where that band is more than SETTLED_SHARE of the nodes or its problem does not
    converge within SETTLED_ITERATIONS iterations (it only proposes: the whole problem
    decides)."""
    band = proposed != solved.cavitated
    if not band.any():
        return proposed
    for _ in range(SETTLED_BAND):
        band = problem.graph @ band.astype(float) > 0.0
    if band.sum() > SETTLED_SHARE * problem.size:
        return proposed
    held_pressure = np.array(problem.boundary_pressure, dtype=float)
    held_pressure[problem.interior] = solved.pressure
    held_fraction = np.array(problem.boundary_fraction, dtype=float)
    held_fraction[problem.interior] = solved.film_fraction
    nodes = problem.interior[band]
    try:
        settled = solve_complementarity(
            conductance, transport, nodes, held_pressure, problem.bound, problem.scale,
            tolerance, (solved.pressure[band], solved.film_fraction[band]), SETTLED_ITERATIONS,
            ordered=problem.ordered, pattern=pattern, boundary_fraction=held_fraction,
            band=True)
    except RuntimeError:
        return proposed
    result = proposed.copy()
    result[band] = settled.cavitated[nodes]
    return result


def _fischer_burmeister_newton(problem, sets, start, active_set_iterations, tolerance,
                               max_iterations):
    """Damped Newton on (R/s, φ) = 0 from the state of ``start`` (docs/model.md, step 3)."""
    pressure, film_fraction = start.pressure, start.film_fraction
    merit = problem.merit(pressure, film_fraction)
    for iteration in range(1, max_iterations + 1):
        residual = _max_abs(problem.complementarity(pressure, film_fraction))
        mass = problem.scale * _max_abs(problem.residual(pressure, film_fraction)
                                        / problem.row_scale)
        if max(residual, mass) <= tolerance:
            solved = sets.solve_set(problem.cavitated_set(pressure, film_fraction))
            if not _solves(problem, solved, tolerance):
                certified = _max_abs(problem.complementarity(solved.pressure,
                                                             solved.film_fraction))
                raise RuntimeError(
                    f"mass-conserving cavitation: the cavitated set found after "
                    f"{active_set_iterations} active-set and {iteration} Fischer–Burmeister "
                    f"iterations leaves a complementarity residual {certified:.3e} Pa > "
                    f"tolerance {tolerance:.3e} Pa")
            return _solution(problem, solved, active_set_iterations, iteration,
                             sets.factorisations + iteration - 1)
        direction = _newton_direction(problem, pressure, film_fraction)
        step = 1.0
        while True:
            trial = (pressure + step * direction[0], film_fraction + step * direction[1])
            trial_merit = problem.merit(*trial)
            if trial_merit <= (1.0 - 2.0 * _SUFFICIENT_DECREASE * step) * merit:
                break
            step *= _STEP_REDUCTION
            if step < _SMALLEST_STEP:
                raise RuntimeError(
                    f"mass-conserving cavitation: Fischer–Burmeister line search failed at "
                    f"iteration {iteration} (after {active_set_iterations} active-set "
                    f"iterations), complementarity residual {residual:.3e} Pa")
        (pressure, film_fraction), merit = trial, trial_merit
    raise RuntimeError(
        f"mass-conserving cavitation: no convergence after {active_set_iterations} active-set "
        f"and {max_iterations} Fischer–Burmeister iterations: complementarity residual "
        f"{_max_abs(problem.complementarity(pressure, film_fraction)):.3e} Pa > tolerance "
        f"{tolerance:.3e} Pa")


def _solves(problem, solved, tolerance) -> bool:
    """Whether the state of the set ``solved`` solves the problem (complementarity residual
    within ``tolerance``, Pa), refined first if it does (``_SetSolution.refine``)."""
    def within():
        return _max_abs(problem.complementarity(solved.pressure,
                                                solved.film_fraction)) <= tolerance
    if not within():
        return False
    solved.refine()
    return within()


def _newton_direction(problem, pressure, film_fraction):
    """(δp, δθ) solving A δp − L δθ = −R, (∂φ/∂a) δp/c − (∂φ/∂b) δθ = −φ.

    Each node keeps as unknown the variable whose coefficient in its φ row is the larger (δp
    where ∂φ/∂b >= ∂φ/∂a, δθ elsewhere; both >= 1 − 1/√2 there) and eliminates the other, which
    leaves the M-matrix A diag(u) − L diag(v), u, v >= 0.
    """
    scale = problem.scale
    phi, slope_a, slope_b = problem.fischer_burmeister(pressure, film_fraction)
    by_pressure = slope_b >= slope_a
    pressure_slope = np.where(by_pressure, slope_b, 1.0)   # ∂φ/∂b where δp is kept, else 1
    content_slope = np.where(by_pressure, 1.0, slope_a)    # ∂φ/∂a where δθ is kept, else 1
    # the φ row solved for the eliminated variable: δθ = fraction_offset + fraction_per_pressure
    # δp where δp is kept, δp = pressure_offset + pressure_per_fraction δθ where δθ is kept
    fraction_offset = np.where(by_pressure, phi / pressure_slope, 0.0)
    fraction_per_pressure = np.where(by_pressure, slope_a / (scale * pressure_slope), 0.0)
    pressure_offset = np.where(by_pressure, 0.0, -scale * phi / content_slope)
    pressure_per_fraction = np.where(by_pressure, 0.0, scale * slope_b / content_slope)
    pressure_weight = np.where(by_pressure, 1.0, pressure_per_fraction)
    content_weight = np.where(by_pressure, fraction_per_pressure, 1.0)
    rhs = (-problem.residual(pressure, film_fraction) - problem.conductance @ pressure_offset
           + problem.transport @ fraction_offset)
    kept = problem.factorised(problem.mixed_matrix(pressure_weight, content_weight)).solve(rhs)
    return (np.where(by_pressure, kept, pressure_offset + pressure_per_fraction * kept),
            np.where(by_pressure, fraction_offset + fraction_per_pressure * kept, kept))


def _solution(problem, solved, active_set_iterations, newton_iterations, factorisations):
    pressure = np.array(problem.boundary_pressure, dtype=float)
    film_fraction = np.array(problem.boundary_fraction, dtype=float)
    cavitated = np.zeros(problem.nodes, dtype=bool)
    pressure[problem.interior] = solved.pressure
    film_fraction[problem.interior] = solved.film_fraction
    cavitated[problem.interior] = solved.cavitated
    return MassConservingSolution(
        pressure=pressure,
        film_fraction=film_fraction,
        cavitated=cavitated,
        active_set_iterations=active_set_iterations,
        newton_iterations=newton_iterations,
        factorisations=factorisations,
        complementarity_residual=_max_abs(problem.complementarity(solved.pressure,
                                                                  solved.film_fraction)),
        mass_residual=_max_abs(problem.residual(solved.pressure, solved.film_fraction)),
        solve_linearised=solved,
        solve_full_film=_FullFilmSolver(problem, solved.cavitated),
        reusable=solved,
    )


def _max_abs(values: np.ndarray) -> float:
    return float(np.max(np.abs(values), initial=0.0))


def solve_mass_conserving(system: ReynoldsSystem, transport: UpwindedTransport, fluid: Fluid,
                          pressures: BoundaryPressures,
                          initial_guess: tuple[np.ndarray, np.ndarray] | None = None,
                          max_iterations: int = 50,
                          ordering: np.ndarray | None = None,
                          reuse: MassConservingSolution | None = None,
                          banded: bool = False) -> MassConservingSolution:
    """The JFO film of an assembled P1 ``system`` (steady: its squeeze term is not used) with the
    upwinded ``transport`` of its film (``fem.film.transport.film_content_transport``).

    p = pressures.inner / .outer and θ = 1 on the circles; p_cav = fluid.cavitation_pressure
    (required). The pressure scale c is the largest of |p_i|, |p_o|, |p_cav| and 1 Pa, the
    tolerance ``RELATIVE_TOLERANCE`` times c. ``initial_guess``: (p in Pa, θ) at the interior
    nodes. ``ordering``: a fill-reducing elimination order of the interior nodes (positions in
    ``system.interior_dofs``; ``fem.film.mesh.elimination_order`` on the polar grid), computed once
    per mesh; None: minimum degree at every factorisation. ``banded``: ``ordering`` is a band
    order, factorised as a dense band (``fem.film.mesh.folded_band``). The interior vectors of the
    solution's linearisations are in the order of ``system.interior_dofs`` either way. ``reuse``: a
    solution of a nearby film on the same mesh and ``ordering`` (``solve_complementarity``).
    RuntimeError if the solver does not converge (``solve_complementarity``).
    """
    if fluid.cavitation_pressure is None:
        raise ParameterError("cavitation_pressure", None,
                             "mass-conserving cavitation needs a cavitation_pressure, got None")
    bound = float(fluid.cavitation_pressure)
    scale = max(abs(pressures.inner), abs(pressures.outer), abs(bound), 1.0)
    boundary_pressure = np.zeros(system.basis.N)
    boundary_pressure[system.inner_dofs] = pressures.inner
    boundary_pressure[system.outer_dofs] = pressures.outer
    if ordering is None:
        return solve_complementarity(system.operator, transport.matrix, system.interior_dofs,
                                     boundary_pressure, bound, scale, RELATIVE_TOLERANCE * scale,
                                     initial_guess, max_iterations, reuse=reuse,
                                     pattern=transport.pattern)
    guess = None if initial_guess is None else tuple(np.asarray(field)[ordering]
                                                     for field in initial_guess)
    solution = solve_complementarity(system.operator, transport.matrix,
                                     system.interior_dofs[ordering], boundary_pressure, bound,
                                     scale, RELATIVE_TOLERANCE * scale, guess, max_iterations,
                                     ordered=True, reuse=reuse, pattern=transport.pattern,
                                     banded=banded)
    return replace(solution,
                   solve_linearised=_Reordered(solution.solve_linearised, ordering),
                   solve_full_film=_Reordered(solution.solve_full_film, ordering))


class _Reordered:
    """An interior solve in the ``ordering`` of its nodes, taking and giving vectors (or
    columns) in the natural order."""

    def __init__(self, solve, ordering):
        self._solve, self._ordering = solve, ordering

    def __call__(self, rhs):
        solved = self._solve(np.asarray(rhs)[self._ordering])
        return (tuple(self._natural(part) for part in solved) if isinstance(solved, tuple)
                else self._natural(solved))

    def _natural(self, values):
        natural = np.empty_like(values)
        natural[self._ordering] = values
        return natural


def level_solver(face: FaceGeometry, fluid: Fluid, pressures: BoundaryPressures,
                 speed: float, viscosity: ViscosityField | None = None,
                 gap_change: GapChange | None = None
                 ) -> Callable[[MeshOptions, Callable | None], np.ndarray]:
    """``solve_level`` for ``fem.film.nested.nested_fields``: the JFO film of one coarse level's
    polar grid (``fem.film.mesh.polar_grid``) with the ``viscosity`` field and the ``gap_change`` of
    the fine film, returned as (p in Pa, θ) at its vertices, shape (2, vertices).

    The coarsest level starts from the full film (``solve_complementarity`` without a guess):
    over the faces and speeds of ``STARTING_PARTIAL_FILM`` one set and one factorisation more
    (the full film's) than from the Reynolds (Swift–Stieber) film, without that film's own
    active-set solve, which cost more (measured).
    """
    def solve_level(level, guess):
        basis, (ordering, banded) = _polar_level(face.inner_radius, face.outer_radius, level)
        system = assemble_reynolds(face, fluid, float(speed), basis, 0.0, viscosity, gap_change)
        transport = film_content_transport(system)
        start = (None if guess is None
                 else tuple(guess(*system.basis.doflocs[:, system.interior_dofs])))
        solution = solve_mass_conserving(system, transport, fluid, pressures, start,
                                         ordering=ordering, banded=banded)
        return np.vstack((solution.pressure, solution.film_fraction))
    return solve_level


@lru_cache(maxsize=16)
def _polar_level(inner_radius: float, outer_radius: float, level: MeshOptions):
    """The basis and elimination order (``fem.film.mesh.elimination_order``: the order, and whether
    it is a band order) of a coarse level's polar grid: the same for every solve
    of a face (a balance, a speed map, a thermal iteration), so built once (with the basis, its
    ``fem.film.pattern.Pattern`` and the solver's interior block in that order)."""
    return film_basis(polar_grid(inner_radius, outer_radius, level)), elimination_order(level)
