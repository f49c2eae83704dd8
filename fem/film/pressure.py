"""The film pressure on one assembled system: Dirichlet values on the circles, and the interior
from the linear Reynolds equation or, with cavitation, the bound-constrained problem."""

from __future__ import annotations

import numpy as np

from ..parameters import BoundaryPressures, Fluid
from .assembly import ReynoldsSystem
from .cavitation import BoundedSolution, solve_bounded, solve_unbounded

# NCP residual accepted from the cavitation solver, relative to the pressure scale of the problem
RELATIVE_TOLERANCE = 1e-9


def solve_pressure(system: ReynoldsSystem, fluid: Fluid, pressures: BoundaryPressures,
                   initial_guess: np.ndarray | None = None
                   ) -> tuple[np.ndarray, BoundedSolution]:
    """Nodal pressure (Pa) and the interior solve behind it (its ``solve_free`` acts on interior
    vectors). ``initial_guess``: a pressure (Pa) at the interior nodes for the cavitation solver
    to start from (None: the unconstrained solution)."""
    pressure = np.zeros(system.basis.N)
    pressure[system.inner_dofs] = pressures.inner
    pressure[system.outer_dofs] = pressures.outer
    interior = system.interior_dofs
    operator = system.operator[interior][:, interior]
    rhs = (system.rhs - system.operator @ pressure)[interior]
    if fluid.cavitation_pressure is None:
        solution = solve_unbounded(operator, rhs)
    else:
        bound = float(fluid.cavitation_pressure)
        scale = max(abs(pressures.inner), abs(pressures.outer), abs(bound), 1.0)
        solution = solve_bounded(operator, rhs, np.full(interior.size, bound),
                                 tolerance=RELATIVE_TOLERANCE * scale,
                                 initial_guess=initial_guess)
    pressure[interior] = solution.x
    return pressure, solution
