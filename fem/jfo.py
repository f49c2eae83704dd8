"""Mass-conserving cavitation (JFO, Elrod–Adams) as a complementarity problem, on nodal values
at the vertices (the polar grid's finite volumes, or P1 triangles).

Unknowns per node: the pressure p (Pa) and the film fraction θ (the share of the gap filled with
liquid, 1 in a full film). With k = h³/(12μ) and w = hU/2 the steady mass balance and Giacopini's
complementarity conditions (Giacopini, Fowell, Dini & Strozzi 2010) are

    ∇·(−k∇p + θ w) = 0,    p − p_cav >= 0,   1 − θ >= 0,   (p − p_cav)(1 − θ) = 0.

Discretisation, in flux form. With the Reynolds operator A_ij = ∫ k ∇φ_j·∇φ_i dA
(``fem.assembly``) and the upwinded transport L = T + D of the content θh (``fem.transport``),

    R(p, θ) = A p − L θ        (m³/s per node),

and R_i = 0 at every interior node; the nodes on r_i and r_o hold their pressure and θ = 1 (liquid
supply). 1ᵀA = 1ᵀL = 0 over all nodes, so the residuals of the boundary nodes sum to zero: the
leakage through r_i equals the leakage through r_o to solver round-off. L·1 = T·1 is the Couette
right-hand side, so a film that does not cavitate is exactly the P1 Reynolds film. The transient
term −∂(θh)/∂t is left out: this is the steady film (see ``MassConservingSolution.solve_full_film``
for the squeeze term of the damping). Vertex values only (``fem.transport``): P2 cannot be kept
monotone.

Complementarity at an interior node: min(p_i − p_cav, c (1 − θ_i)) = 0, c a pressure scale (Pa).
On a cavitated set C (p = p_cav, θ unknown) and its complement F (θ = 1, p unknown) the equations
are linear in the unknowns z = (p_F, θ_C), with the mixed matrix

    J_C = [A_{I,F} | −L_{I,C}]    (rows: the interior nodes I).

Every such matrix is a Z-matrix whose columns sum to >= 0 over I: A has non-positive
off-diagonal entries on a non-obtuse P1 mesh and on the polar grid (up to couplings of order Δθ
of its largest entry across the cells' diagonals, `fem.assembly.film_basis`), L non-negative
ones by the upwinding, and the boundary rows take the rest of the zero column sums. It is a
non-singular M-matrix as long as the content of every cavitated node can reach a full-film or
boundary node (downstream, or by the upwind diffusion): a cavity closed on itself would leave its
θ undetermined, and its factorisation would fail. So every piece of the problem is invertible
with a positive determinant (the column W
property of the pair (A, −L)): the discrete problem has exactly one solution for any data
(Sznajder & Gowda 1995, horizontal LCP), and with J_C⁻¹ >= 0 and non-negative inflow into a cavity,
0 <= θ <= 1 there.

Solver, and what its convergence rests on:

1. Semismooth Newton on the min function (primal-dual active set): solve J_C z = rhs, then take
   C = {i: c (1 − θ_i) > p_i − p_cav}. Each iterate satisfies R = 0 exactly; a repeated set is the
   exact solution. Unlike the obstacle problem (second matrix the identity, where Hintermüller, Ito
   & Kunisch 2002 prove monotone convergence for M-matrices), the switched columns here carry A + L,
   which has no sign, so no monotonicity proof is available.
2. Safeguard: an iterate depends only on its cavitated set, and it is accepted only if it strictly
   lowers the Fischer–Burmeister merit Ψ = ½‖R/s‖² + ½‖φ‖² (φ below; s_i = c A_ii + |L_ii|, m³/s,
   puts R in units of c). No set can recur, so this phase ends after finitely many solves, solved
   or rejected. From the nested warm start it ends solved in 4 to 7 solves per level on the seal
   faces of the tests; on random problems of the same structure the fallback takes over in a few
   per cent of the cases (tests/fem/test_jfo_solver.py).
3. After a rejection, damped Newton on the Fischer–Burmeister equations from the best iterate
   (De Luca, Facchinei & Kanzow 1996, Math. Programming 75; the FBNS of Woloszynski et al. 2015):
   φ_i = a_i + b_i − √(a_i² + b_i²), a = (p − p_cav)/c, b = 1 − θ; Ψ is C¹, the Newton direction
   d has ∇Ψᵀd = −2Ψ, and an Armijo search along it converges to a stationary point of Ψ. A
   stationary point is a solution, because every element of the generalised Jacobian is
   non-singular: eliminating the complementarity row of each node leaves a matrix whose columns
   are non-negative combinations of those of A and −L, again an M-matrix. Locally the convergence
   is quadratic (R is linear, φ strongly semismooth). The point found is then re-solved exactly
   on its cavitated set and checked.

Each step is one sparse LU (SuperLU) of an M-matrix with the sparsity of the mesh graph, in a
symmetric minimum-degree ordering whose diagonal pivots diagonal dominance by columns keeps. The
factorisation of the final set is kept: the linearised problem with the cavitated set held fixed
(stiffness) is one back-substitution.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np
from scipy.sparse import csc_matrix, csr_matrix, diags
from scipy.sparse.linalg import splu
from skfem.mesh import Mesh

from .assembly import ReynoldsSystem, ViscosityField, assemble_reynolds, film_basis
from .parameters import BoundaryPressures, FaceGeometry, Fluid, ParameterError
from .transport import UpwindedTransport, film_content_transport

# complementarity residual accepted, relative to the pressure scale c (as fem.pressure)
RELATIVE_TOLERANCE = 1e-9

# Armijo parameters of the Fischer–Burmeister phase
_SUFFICIENT_DECREASE = 1e-4
_STEP_REDUCTION = 0.5
_SMALLEST_STEP = 1e-12
# an element of the generalised Jacobian of φ at the kink a = b = 0
_KINK_SLOPE = 1.0 - 1.0 / np.sqrt(2.0)


@dataclass(frozen=True, eq=False)
class MassConservingSolution:
    """The discrete JFO film on one system, with its certificate and linearisations.

    pressure: p at every node, Pa. film_fraction: θ at every node (1 on the boundary circles).
    cavitated: bool per node, the set C held at p = p_cav (interior nodes only).
    active_set_iterations: factorisations of the semismooth Newton phase; newton_iterations:
    those of the Fischer–Burmeister phase and its final exact re-solve (0 if not needed).
    complementarity_residual: max over interior nodes of |min(p − p_cav, c (1 − θ))|, Pa.
    mass_residual: max over interior nodes of |(A p − L θ)_i|, m³/s.
    solve_linearised: r ↦ (x_p, x_θ), interior vectors: J_C (x_p on F, x_θ on C) = r with x_p = 0
    on C and x_θ = 0 on F: the linearised film with the cavitated set held fixed (r in m³/s).
    solve_full_film: r ↦ x, interior vectors: A_FF x_F = r_F and x = 0 on C. It is the
    instantaneous response of the film to a uniform squeeze ḣ with the content θh of the cavity
    frozen (the liquid is incompressible, so an opening gap fills the cavity with gas rather than
    changing θh there at once): A_FF δp_F = −ḣ a_F, c_e = a_Fᵀ A_FF⁻¹ a_F
    (``fem.coefficients.squeeze_damping``). Factorised on first call.
    """

    pressure: np.ndarray
    film_fraction: np.ndarray
    cavitated: np.ndarray
    active_set_iterations: int
    newton_iterations: int
    complementarity_residual: float
    mass_residual: float
    solve_linearised: Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]]
    solve_full_film: Callable[[np.ndarray], np.ndarray]

    @property
    def iterations(self) -> int:
        """All factorisations the solve took."""
        return self.active_set_iterations + self.newton_iterations


def _factorised(matrix: csr_matrix):
    # the matrices are structurally symmetric (the mesh graph) and diagonally dominant by
    # columns, so the diagonal pivots of a symmetric minimum-degree ordering pass the threshold
    # and the ordering's fill is kept (COLAMD with partial pivoting fills about 2.6 times more)
    return splu(csc_matrix(matrix), permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.1,
                options={"SymmetricMode": True})


class _Problem:
    """The interior equations A_II p − L_II θ = q with the boundary values moved to q."""

    def __init__(self, conductance, transport, interior, boundary_pressure,
                 cavitation_pressure, pressure_scale):
        conductance, transport = csr_matrix(conductance), csr_matrix(transport)
        boundary = np.ones(conductance.shape[0], dtype=bool)
        boundary[interior] = False
        self.conductance = conductance[interior][:, interior]
        self.transport = transport[interior][:, interior]
        rows = conductance[interior]
        self.source = (transport[interior][:, boundary] @ np.ones(boundary.sum())
                       - rows[:, boundary] @ boundary_pressure[boundary])
        self.bound = cavitation_pressure
        self.scale = pressure_scale
        # m³/s per unit of the scaled residual: the diagonal of either column kind
        self.row_scale = pressure_scale * self.conductance.diagonal() + abs(
            self.transport.diagonal())
        # a node the sliding face carries no content through (none at standstill) cannot hold a
        # cavity: its column of L is zero, and its θ would be undetermined
        self.transported = np.asarray(abs(self.transport).sum(axis=0)).ravel() > 0.0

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

    def merit(self, pressure, film_fraction):
        """Ψ = ½‖R/s‖² + ½‖φ‖², dimensionless."""
        scaled = self.residual(pressure, film_fraction) / self.row_scale
        phi = self.fischer_burmeister(pressure, film_fraction)[0]
        return 0.5 * float(scaled @ scaled + phi @ phi)

    def mixed_matrix(self, pressure_weight, content_weight):
        """A_II diag(u) − L_II diag(v): the columns of a piece (u, v in {0, 1}) or of a
        Fischer–Burmeister Newton matrix (u, v >= 0)."""
        return self.conductance @ diags(pressure_weight) - self.transport @ diags(content_weight)


class _MixedSolver:
    """LU of J_C = [A_{I,F} | −L_{I,C}] for one cavitated set C, and the state it gives."""

    def __init__(self, problem: _Problem, cavitated: np.ndarray):
        self.cavitated = cavitated.copy()
        full = ~cavitated
        self._lu = _factorised(problem.mixed_matrix(full.astype(float),
                                                    cavitated.astype(float)))
        # p = p_cav on C and θ = 1 on F; the unknowns enter through J_C
        known_pressure = np.where(cavitated, problem.bound, 0.0)
        known_fraction = full.astype(float)
        unknown = self._lu.solve(-problem.residual(known_pressure, known_fraction))
        self.pressure = np.where(cavitated, problem.bound, unknown)
        self.film_fraction = np.where(cavitated, unknown, 1.0)

    def __call__(self, residual: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        unknown = self._lu.solve(residual)
        return np.where(self.cavitated, 0.0, unknown), np.where(self.cavitated, unknown, 0.0)


class _FullFilmSolver:
    """A_FF⁻¹ on the full-film set, factorised when first needed."""

    def __init__(self, problem: _Problem, cavitated: np.ndarray):
        self._conductance = problem.conductance
        self._full = ~cavitated
        self._lu = None

    def __call__(self, residual: np.ndarray) -> np.ndarray:
        if self._lu is None:
            self._lu = _factorised(self._conductance[self._full][:, self._full])
        solution = np.zeros_like(residual)
        solution[self._full] = self._lu.solve(residual[self._full])
        return solution


def solve_complementarity(conductance: csr_matrix, transport: csr_matrix, interior: np.ndarray,
                          boundary_pressure: np.ndarray, cavitation_pressure: float,
                          pressure_scale: float, tolerance: float,
                          initial_guess: tuple[np.ndarray, np.ndarray] | None = None,
                          max_iterations: int = 50) -> MassConservingSolution:
    """The discrete JFO film A p − L θ = 0 on ``interior`` with complementarity (module docstring).

    conductance: A, m³/(Pa s); transport: L (upwinded, ``fem.transport``), m³/s; both over all
    nodes. boundary_pressure: Pa at every node, read on the non-interior ones (θ = 1 there).
    pressure_scale: c, Pa. tolerance: complementarity residual accepted, Pa.
    initial_guess: (p, θ) at the interior nodes (e.g. a coarse film interpolated), which sets the
    first cavitated set; None: start from the full film.
    Raises RuntimeError with the iteration counts and the complementarity residual if neither
    phase converges within ``max_iterations`` factorisations each.
    """
    problem = _Problem(conductance, transport, np.asarray(interior), boundary_pressure,
                       float(cavitation_pressure), float(pressure_scale))
    size = problem.source.size
    cavitated = np.zeros(size, dtype=bool)
    if initial_guess is not None:
        cavitated = problem.cavitated_set(*initial_guess)
    best, best_merit = None, np.inf
    for iteration in range(1, max_iterations + 1):
        solver = _MixedSolver(problem, cavitated)
        residual = _max_abs(problem.complementarity(solver.pressure, solver.film_fraction))
        if residual <= tolerance:
            return _solution(problem, conductance, interior, boundary_pressure, solver,
                             iteration, 0)
        merit = problem.merit(solver.pressure, solver.film_fraction)
        if merit >= best_merit:
            break
        best, best_merit = solver, merit
        cavitated = problem.cavitated_set(solver.pressure, solver.film_fraction)
    return _fischer_burmeister_newton(problem, conductance, interior, boundary_pressure, best,
                                      iteration, tolerance, max_iterations)


def _fischer_burmeister_newton(problem, conductance, interior, boundary_pressure, start,
                               active_set_iterations, tolerance, max_iterations):
    """Damped Newton on (R/s, φ) = 0 from the state of ``start`` (module docstring, step 3)."""
    pressure, film_fraction = start.pressure, start.film_fraction
    merit = problem.merit(pressure, film_fraction)
    for iteration in range(1, max_iterations + 1):
        residual = _max_abs(problem.complementarity(pressure, film_fraction))
        mass = problem.scale * _max_abs(problem.residual(pressure, film_fraction)
                                        / problem.row_scale)
        if max(residual, mass) <= tolerance:
            solver = _MixedSolver(problem, problem.cavitated_set(pressure, film_fraction))
            certified = _max_abs(problem.complementarity(solver.pressure, solver.film_fraction))
            if certified > tolerance:
                raise RuntimeError(
                    f"mass-conserving cavitation: the cavitated set found after "
                    f"{active_set_iterations} active-set and {iteration} Fischer–Burmeister "
                    f"iterations leaves a complementarity residual {certified:.3e} Pa > "
                    f"tolerance {tolerance:.3e} Pa")
            return _solution(problem, conductance, interior, boundary_pressure, solver,
                             active_set_iterations, iteration)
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


def _newton_direction(problem, pressure, film_fraction):
    """(δp, δθ) solving A δp − L δθ = −R, (∂φ/∂a) δp/c − (∂φ/∂b) δθ = −φ.

    Each node keeps as unknown the variable whose coefficient in its φ row is the larger (δp
    where ∂φ/∂b >= ∂φ/∂a, δθ elsewhere; both >= 1 − 1/√2 there) and eliminates the other, which
    leaves the M-matrix A diag(u) − L diag(v), u, v >= 0.
    """
    scale = problem.scale
    phi, slope_a, slope_b = problem.fischer_burmeister(pressure, film_fraction)
    by_pressure = slope_b >= slope_a
    # δθ = g + m δp on the pressure nodes, δp = e + n δθ on the others
    g = np.where(by_pressure, phi / np.where(by_pressure, slope_b, 1.0), 0.0)
    m = np.where(by_pressure, slope_a / (scale * np.where(by_pressure, slope_b, 1.0)), 0.0)
    e = np.where(by_pressure, 0.0, -scale * phi / np.where(by_pressure, 1.0, slope_a))
    n = np.where(by_pressure, 0.0, scale * slope_b / np.where(by_pressure, 1.0, slope_a))
    pressure_weight = np.where(by_pressure, 1.0, n)
    content_weight = np.where(by_pressure, m, 1.0)
    rhs = (-problem.residual(pressure, film_fraction) - problem.conductance @ e
           + problem.transport @ g)
    unknown = _factorised(problem.mixed_matrix(pressure_weight, content_weight)).solve(rhs)
    return (np.where(by_pressure, unknown, e + n * unknown),
            np.where(by_pressure, g + m * unknown, unknown))


def _solution(problem, conductance, interior, boundary_pressure, solver, active_set_iterations,
              newton_iterations):
    size = conductance.shape[0]
    pressure = np.array(boundary_pressure, dtype=float)
    film_fraction = np.ones(size)
    cavitated = np.zeros(size, dtype=bool)
    pressure[interior] = solver.pressure
    film_fraction[interior] = solver.film_fraction
    cavitated[interior] = solver.cavitated
    return MassConservingSolution(
        pressure=pressure,
        film_fraction=film_fraction,
        cavitated=cavitated,
        active_set_iterations=active_set_iterations,
        newton_iterations=newton_iterations,
        complementarity_residual=_max_abs(problem.complementarity(solver.pressure,
                                                                  solver.film_fraction)),
        mass_residual=_max_abs(problem.residual(solver.pressure, solver.film_fraction)),
        solve_linearised=solver,
        solve_full_film=_FullFilmSolver(problem, solver.cavitated),
    )


def _max_abs(values: np.ndarray) -> float:
    return float(np.max(np.abs(values), initial=0.0))


def solve_mass_conserving(system: ReynoldsSystem, transport: UpwindedTransport, fluid: Fluid,
                          pressures: BoundaryPressures,
                          initial_guess: tuple[np.ndarray, np.ndarray] | None = None,
                          max_iterations: int = 50) -> MassConservingSolution:
    """The JFO film of an assembled P1 ``system`` (steady: its squeeze term is not used) with the
    upwinded ``transport`` of its film (``fem.transport.film_content_transport``).

    p = pressures.inner / .outer and θ = 1 on the circles; p_cav = fluid.cavitation_pressure
    (required). The pressure scale c is the largest of |p_i|, |p_o|, |p_cav| and 1 Pa, the
    tolerance ``RELATIVE_TOLERANCE`` times c. ``initial_guess``: (p in Pa, θ) at the interior
    nodes. RuntimeError if the solver does not converge (``solve_complementarity``).
    """
    if fluid.cavitation_pressure is None:
        raise ParameterError("cavitation_pressure", None,
                             "mass-conserving cavitation needs a cavitation_pressure, got None")
    bound = float(fluid.cavitation_pressure)
    scale = max(abs(pressures.inner), abs(pressures.outer), abs(bound), 1.0)
    boundary_pressure = np.zeros(system.basis.N)
    boundary_pressure[system.inner_dofs] = pressures.inner
    boundary_pressure[system.outer_dofs] = pressures.outer
    return solve_complementarity(system.operator, transport.matrix, system.interior_dofs,
                                 boundary_pressure, bound, scale, RELATIVE_TOLERANCE * scale,
                                 initial_guess, max_iterations)


def level_solver(face: FaceGeometry, fluid: Fluid, pressures: BoundaryPressures,
                 speed: float, viscosity: ViscosityField | None = None
                 ) -> Callable[[Mesh, Callable | None], np.ndarray]:
    """``solve_level`` for ``fem.nested.nested_fields``: the JFO film of one coarse structured
    level (the polar grid, ``fem.mesh.polar_grid``) with the ``viscosity`` field, returned as
    (p in Pa, θ) at its vertices, shape (2, vertices)."""
    def solve_level(mesh, guess):
        system = assemble_reynolds(face, fluid, float(speed), film_basis(mesh), 0.0, viscosity)
        transport = film_content_transport(system)
        nodes = system.basis.doflocs[:, system.interior_dofs]
        solution = solve_mass_conserving(system, transport, fluid, pressures,
                                         None if guess is None else tuple(guess(*nodes)))
        return np.vstack((solution.pressure, solution.film_fraction))
    return solve_level
