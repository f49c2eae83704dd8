"""Nested iteration: a first guess of the cavitating film from coarser structured P1 films.

From a cold start the active-set solver moves the edge of the cavitated zone by about one cell
layer per iteration, so on a fine mesh it costs dozens of factorisations. Solving first on
structured P1 meshes that halve the resolution level by level, each started from the pressure of
the level below, leaves every level — the fine one included — an edge to correct by a cell or
two. The guess only changes the iteration count: the bound-constrained problem has one solution.
``nested_fields`` runs the same levels for any level solver, e.g. the mass-conserving film with
its pressure and film fraction (``fem.film.jfo``), which also has exactly one discrete solution.
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from ..parameters import BoundaryPressures, FaceGeometry, Fluid, MeshOptions
from .assembly import GapChange, ViscosityField, assemble_reynolds, film_basis
from .mesh import annulus_mesh, interpolate_on_grid
from .pressure import solve_pressure

# the coarsest level still resolving a few waves and the face width
_COARSEST_RADIAL = 4
_COARSEST_CIRCUMFERENTIAL = 24


def coarse_levels(options: MeshOptions) -> list[MeshOptions]:
    """P1 levels from coarsest to finest below ``options``: the same vertices for a P2 mesh
    (P1 there has a quarter of the unknowns), then halving both counts."""
    radial, circumferential = options.radial, options.circumferential
    if options.order == 1:
        radial, circumferential = radial // 2, circumferential // 2
    levels = []
    while radial >= _COARSEST_RADIAL and circumferential >= _COARSEST_CIRCUMFERENTIAL:
        levels.append(MeshOptions(radial, circumferential, order=1))
        radial, circumferential = radial // 2, circumferential // 2
    return levels[::-1]


def coarse_pressure(face: FaceGeometry, fluid: Fluid, pressures: BoundaryPressures,
                    speed: float, squeeze_rate: float, options: MeshOptions,
                    x: np.ndarray, y: np.ndarray, viscosity: ViscosityField | None = None,
                    gap_change: GapChange | None = None) -> np.ndarray | None:
    """Reynolds pressure (Pa) of the finest coarse level at the points (x, y) (m), at ``speed``
    (rad/s) and ``squeeze_rate`` (m/s) with the ``viscosity`` field and the ``gap_change`` of the
    fine film, or None if ``options`` is too coarse to have a level below it."""
    def solve_level(level, guess):
        mesh = annulus_mesh(face.inner_radius, face.outer_radius, level)
        system = assemble_reynolds(face, fluid, speed, film_basis(mesh, 1), squeeze_rate,
                                   viscosity, gap_change)
        nodes = system.basis.doflocs[:, system.interior_dofs]
        pressure, _ = solve_pressure(system, fluid, pressures,
                                     None if guess is None else guess(*nodes)[0])
        return pressure[None]

    fields = nested_fields(face, options, solve_level, x, y)
    return None if fields is None else fields[0]


def nested_fields(face: FaceGeometry, options: MeshOptions,
                  solve_level: Callable[[MeshOptions, Callable | None], np.ndarray],
                  x: np.ndarray, y: np.ndarray) -> np.ndarray | None:
    """Nodal fields of the finest coarse level below ``options`` at the points (x, y) (m), shape
    (fields, points), or None if ``options`` is too coarse to have a level below it.

    ``solve_level(level, guess)`` solves the structured mesh of ``level`` (``MeshOptions``; P1
    triangles of ``annulus_mesh`` or the polar grid ``fem.film.mesh.polar_grid``, on the same
    vertices) and returns its fields at the vertices, shape (fields, vertices); ``guess`` is None
    on the coarsest level, else the fields of the level below as a function of the points (x, y).
    """
    guess = None
    for level in coarse_levels(options):
        guess = _fields_interpolant(solve_level(level, guess), face, level)
    return None if guess is None else guess(x, y)


def _fields_interpolant(vertex_fields: np.ndarray, face: FaceGeometry, level: MeshOptions):
    def at(x, y):
        return np.array([interpolate_on_grid(field, face.inner_radius, face.outer_radius, level,
                                             x, y) for field in vertex_fields])
    return at
