"""The film of one face on one mesh, solved at any speed and gap: `FilmModel`, `solve_film` (the
gap imposed) and `solve_operating_point` (the gap from the force balance).

A solve ends in a `fem.outputs.SolvedFilm`; the output families of `fem.outputs` turn it into the
`FilmResult`. A new output is one function there plus one declaration in `fem.result` (the
recipe: the docstring of `fem.outputs`).
"""

from __future__ import annotations

import copy
import time
import warnings
from dataclasses import replace
from functools import partial

import numpy as np
from skfem import MeshQuad1, MeshTri1, MeshTri2
from skfem.mesh import Mesh

from .contact import PAPER_HERTZ_CONTACT, AsperityContact, FaceContact, HertzContact
from .film import coefficients
from .film.assembly import GapChange, ViscosityField, assemble_reynolds, film_basis
from .film.impedance import ImpedanceOptions, full_film_impedance, mass_conserving_impedance
from .film.jfo import level_solver, solve_mass_conserving
from .film.mesh import elimination_order, film_mesh, is_polar_grid
from .film.nested import coarse_pressure, nested_fields
from .film.pressure import solve_pressure
from .film.thickness import film_thickness
from .film.roughness import mean_gap
from .film.transport import film_content_transport
from .operating import SMALLEST_GAP, NoEquilibrium, OperatingPoint, balance_gap, gap_bounds
from .outputs import Film, SolvedFilm, film_result
from .parameters import (BoundaryPressures, FaceGeometry, Fluid, MeshOptions, ParameterError,
                         check_cavitation_bound, finite_number, positive_number)
from .result import FilmResult
from .serial import one_blas_thread

#: A film starts the next solve of a balance (instead of the coarse levels) when the gap moves by
#: at most this fraction (measured: a 30 % first step costs 30 active-set iterations warm at
#: 32 x 384 cells, against 6 from the coarse levels).
WARM_STEP = 0.05

#: A warm solve reuses the model's last factorisation (iterative refinement on it instead of a
#: new LU, ``fem.film.jfo``) on meshes of at least this many nodes only: below, a fresh LU costs
#: less. Measured per speed of an isothermal speed map, the film warm from the last speed: 2.5e3 and
#: 9.6e3 nodes 10–15 % slower with the reuse, 3.8e4 4–8 % slower, 8.4e4 5 % and 1.5e5 20 % faster.
REUSE_NODES = 60_000

#: Fewer cells than this per wave of the waviness and the load is wrong by percents, the
#: cavitated area by tens of percents (60 waves: 192 cells give 3 % less load than 768).
CELLS_PER_WAVE = 8

#: The coarse model of `FilmModel.coarser`: this many times coarser, if it keeps at least
#: COARSE_RADIAL x COARSE_CIRCUMFERENTIAL cells (the default face's gap is within 0.3 % there).
COARSENING = 4
COARSE_RADIAL = 8
COARSE_CIRCUMFERENTIAL = 96


class FilmModel:
    """The film of ``face`` between the ``pressures`` (Pa) with ``fluid``, on one mesh, ready to be
    solved at any speed (rad/s) and nominal gap h0 (m; default ``face.film_thickness``).

    The mesh: ``annulus`` (a scikit-fem mesh of this face, e.g. from ``fem.export.read_mesh``) if
    given, else built from ``mesh_options`` (default ``MeshOptions()``): with mass-conserving
    cavitation the polar grid (``fem.film.mesh.polar_grid``, finite volumes), else the curved P2 (or
    P1) triangles of ``fem.film.mesh.annulus_mesh``. The mass-conserving film keeps nodal values at
    the vertices only: on a P2 ``annulus`` it is solved on the corner nodes (P1). The Reynolds film
    on an ``annulus`` takes ``mesh_options.order`` when given, else the order of the mesh.
    ``contact``: ``HertzContact`` (k_c in series with the film, the paper's eq. 12) or
    ``AsperityContact`` (Greenwood–Williamson, in parallel, on this mesh).
    Raises ParameterError for bad input before any work.
    """

    def __init__(self, face: FaceGeometry, fluid: Fluid, pressures: BoundaryPressures,
                 mesh_options: MeshOptions | None = None, contact=PAPER_HERTZ_CONTACT,
                 annulus: Mesh | None = None):
        _check_inputs(face, fluid, pressures, mesh_options, contact, annulus)
        if mesh_options is not None:
            _warn_if_waves_unresolved(face, mesh_options)
        started = time.perf_counter()
        self.face, self.fluid, self.pressures, self.contact = face, fluid, pressures, contact
        self.options = mesh_options if mesh_options is not None else MeshOptions()
        mesh, order = self._mesh(annulus, mesh_options)
        self.basis = film_basis(mesh, order)
        self.asperities = (FaceContact.on_basis(contact, face, self.basis)
                           if isinstance(contact, AsperityContact) else None)
        # the polar grid (built here, or read back from its file) has a fill-reducing order
        self._ordering, self._banded = (
            elimination_order(self.options) if fluid.mass_conserving and (
                annulus is None or is_polar_grid(mesh, face.inner_radius, face.outer_radius,
                                                 self.options)) else (None, False))
        self._last_film = None
        self.gap_change: GapChange | None = None
        self.mesh_time = time.perf_counter() - started

    def with_gap_change(self, gap_change: GapChange | None) -> FilmModel:
        """This film (the same mesh and basis) with ``gap_change`` δh(x, y) (m, e.g. the rings'
        thermal deformation) added to the face's gap everywhere: in the Reynolds system, the
        asperity contact's local gap, the nodal film thickness, the minimum gap and the lower
        bound of the force balance's h0 (``fem.film.assembly.GapChange``; None: the face's own)."""
        changed = copy.copy(self)
        changed.gap_change = gap_change
        if self.asperities is not None:
            plain = FaceContact.on_basis(self.contact, self.face, self.basis)
            if gap_change is not None:
                x, y = np.asarray(self.basis.global_coordinates())
                plain = replace(plain, gap_shape=plain.gap_shape + gap_change(x, y),
                                node_gap_shape=plain.node_gap_shape
                                + gap_change(*self.basis.doflocs))
            changed.asperities = plain
        return changed

    def gap_bounds(self) -> tuple[float, float]:
        """(lower, upper) for h0, m (``fem.operating.gap_bounds``), the lower one where the
        smallest local gap, the gap change included (at the quadrature points), is
        ``fem.operating.SMALLEST_GAP``."""
        lower, upper = gap_bounds(self.face)
        if self.gap_change is None:
            return lower, upper
        x, y = np.asarray(self.basis.global_coordinates())
        shape = film_thickness(self.face, x, y) - self.face.film_thickness + self.gap_change(x, y)
        return max(lower, SMALLEST_GAP - float(np.min(shape))), upper

    @property
    def cavitation_model(self) -> str:
        """"jfo", "reynolds" or "none" (cavitation off)."""
        if self.fluid.cavitation_pressure is None:
            return "none"
        return self.fluid.cavitation_model

    def _mesh(self, annulus, mesh_options):
        mass_conserving = self.fluid.mass_conserving
        if annulus is None:
            mesh = film_mesh(self.face.inner_radius, self.face.outer_radius, self.options,
                             mass_conserving)
            return mesh, 1 if mass_conserving else self.options.order
        if mass_conserving:
            return (MeshTri1(annulus.p, annulus.t) if isinstance(annulus, MeshTri2) else annulus), 1
        order = mesh_options.order if mesh_options is not None else (
            2 if isinstance(annulus, MeshTri2) else 1)
        return annulus, order

    def solve(self, speed: float, gap: float | None = None, squeeze_rate: float = 0.0,
              warm: FilmResult | None = None, closing_force: float | None = None,
              viscosity: ViscosityField | None = None,
              impedance: ImpedanceOptions | None = None) -> FilmResult:
        """The film at angular speed ``speed`` (rad/s, sign = direction of rotation of the
        rotating face) and nominal gap ``gap`` h0 (m), with the gap imposed.

        ``squeeze_rate``: uniform ∂h/∂t (m/s) of the state solved for, Reynolds condition only (0
        is the steady film about which stiffness and damping linearise). ``warm``: a film solved
        on this model, whose pressure (and film fraction) start the cavitation solver instead of
        the coarse levels. ``closing_force``: F_close (N), reported with the imbalance.
        ``viscosity``: μ(x, y) (Pa s) of the film (``fem.film.assembly.ViscosityField``; None:
        ``fluid.viscosity`` everywhere). ``impedance``: how the film's impedance is sampled and
        reduced (``fem.film.impedance.ImpedanceOptions``; None: not at all). Raises RuntimeError
        if the cavitation solver does not converge.
        """
        finite_number("speed", speed)
        finite_number("squeeze_rate", squeeze_rate)
        if squeeze_rate != 0.0 and self.fluid.mass_conserving:
            raise ParameterError("squeeze_rate", squeeze_rate,
                                 "the mass-conserving film is solved steady: squeeze_rate must be "
                                 f"0 (its damping is the linearised response), got {squeeze_rate!r}")
        with one_blas_thread():
            # the result has the whole stiffness matrix: its columns in one solve
            solved = self._solved(float(speed), gap, float(squeeze_rate), warm, viscosity,
                                  coefficients.COORDINATES)
            return film_result(Film(solved, self, closing_force, impedance=impedance))

    def _solved(self, speed, gap, squeeze_rate, warm, viscosity,
                stiffness_columns=("z",)) -> SolvedFilm:
        """The film solved at one gap, with its stiffness (the ``stiffness_columns`` of its
        matrix at once, ``_stiffness``); the other coefficients on demand."""
        face = self.face if gap is None else replace(self.face, film_thickness=gap)
        timings = {"mesh": self.mesh_time}
        started = time.perf_counter()
        system = assemble_reynolds(face, self.fluid, speed, self.basis, squeeze_rate, viscosity,
                                   self.gap_change)
        timings["assembly"] = time.perf_counter() - started
        started = time.perf_counter()
        solver = self._mass_conserving if self.fluid.mass_conserving else self._reynolds
        solved = solver(system, face, speed, squeeze_rate, warm, viscosity, stiffness_columns)
        timings["solve"] = time.perf_counter() - started
        return replace(solved, timings=timings)

    def _reynolds(self, system, face, speed, squeeze_rate, warm, viscosity,
                  stiffness_columns) -> SolvedFilm:
        interior = system.interior_dofs
        if warm is not None:
            guess = warm.pressure[interior]
        elif self.fluid.cavitation_pressure is not None:
            # an external mesh gets its guess from the structured levels below the options
            guess = coarse_pressure(face, self.fluid, self.pressures, speed, squeeze_rate,
                                    self.options, *system.basis.doflocs[:, interior], viscosity,
                                    self.gap_change)
        else:
            guess = None
        pressure, solution = solve_pressure(system, self.fluid, self.pressures, guess)
        cavitated = np.zeros(system.basis.N, dtype=bool)
        cavitated[interior] = solution.active
        stiffness, stiffness_matrix = _stiffness(
            system, pressure, partial(coefficients.couette_sensitivity, system),
            solution.solve_free, stiffness_columns)

        def damping_matrix():
            return coefficients.film_damping_matrix(system, solution.solve_free)
        return SolvedFilm(
            system, face, speed, pressure, np.ones(system.basis.N), cavitated,
            stiffness=stiffness, stiffness_matrix=stiffness_matrix,
            iterations=solution.iterations, residual=solution.residual,
            damping_matrix=damping_matrix,
            leakage=lambda: coefficients.leakage(system, pressure),
            torque=lambda: coefficients.friction_torque(system, speed, pressure),
            impedance=full_film_impedance)  # no content: Z(s) = K + sC exactly

    def _mass_conserving(self, system, face, speed, squeeze_rate, warm, viscosity,
                         stiffness_columns) -> SolvedFilm:
        interior = system.interior_dofs
        transport = film_content_transport(system)
        if warm is not None:
            guess = (warm.pressure[interior], warm.film_fraction[interior])
        else:
            fields = nested_fields(face, replace(self.options, order=1),
                                   level_solver(face, self.fluid, self.pressures, speed,
                                                viscosity, self.gap_change),
                                   *system.basis.doflocs[:, interior])
            guess = None if fields is None else tuple(fields)
        # a warm film is a nearby one: on a large mesh the last solve's factorisation serves it
        # while it refines
        reuse = warm is not None and system.basis.N >= REUSE_NODES
        solution = solve_mass_conserving(system, transport, self.fluid, self.pressures, guess,
                                         ordering=self._ordering, banded=self._banded,
                                         reuse=self._last_film if reuse else None)
        self._last_film = solution
        pressure, fraction = solution.pressure, solution.film_fraction
        # the stiffness linearises at the solved state with the cavitated set held; the
        # damping is the squeeze response with the cavity's content frozen (docs/model.md)
        sensitivity = partial(coefficients.content_sensitivity, system, transport, fraction)
        stiffness, stiffness_matrix = _stiffness(
            system, pressure, sensitivity,
            lambda residual: solution.solve_linearised(residual)[0], stiffness_columns)

        def damping_matrix():
            return coefficients.film_damping_matrix(system, solution.solve_full_film)

        def impedance(stiffness_matrix, damping_matrix):
            nodes = system.basis.doflocs[:, interior]
            gap = film_thickness(face, *nodes)
            if self.gap_change is not None:
                gap = gap + self.gap_change(*nodes)
            if face.roughness.rough:  # the content is θ h̄_T
                gap = face.roughness.rms * mean_gap(gap / face.roughness.rms)
            return mass_conserving_impedance(
                system.operator[interior][:, interior], transport.matrix[interior][:, interior],
                solution.cavitated[interior], fraction[interior], system.area[interior], gap,
                coefficients.stiffness_sources(system, pressure, sensitivity),
                coefficients.interior_weights(system), stiffness_matrix, damping_matrix,
                solution.solve_full_film, self._ordering, self._banded,
                coefficients.squeeze_weights(system))
        return SolvedFilm(
            system, face, speed, pressure, fraction, solution.cavitated,
            stiffness=stiffness, stiffness_matrix=stiffness_matrix,
            iterations=solution.iterations, residual=solution.complementarity_residual,
            damping_matrix=damping_matrix,
            leakage=lambda: coefficients.mass_conserving_leakage(system, transport, pressure,
                                                                 fraction),
            torque=lambda: coefficients.friction_torque(system, speed, pressure, fraction),
            transport=transport, impedance=impedance)

    def balance(self, speed: float, closing_force: float, start: float | None = None,
                warm: FilmResult | None = None,
                viscosity: ViscosityField | None = None,
                impedance: ImpedanceOptions | None = None) -> FilmResult:
        """The film at the gap where W(h0) + F_c(h0) = F_close (N), at ``speed`` (rad/s).

        Newton with the stiffness the solve gives, safeguarded by a bracket
        (``fem.operating.balance_gap``; |F_open − F_close| <= 1e-8 F_close), from ``start`` (m;
        default: ``warm``'s gap, else the balanced gap of a coarser mesh, else
        face.film_thickness), each solve started from the last;
        the coefficients beyond load and stiffness are evaluated at the final gap only.
        ``viscosity``: the film's μ(x, y) field, ``impedance`` its options, as in ``solve``.
        Raises ``fem.operating.NoEquilibrium`` when no gap in ``fem.operating.gap_bounds``
        balances the faces (its ``remedy`` says which way to change the closing force).
        """
        speed = finite_number("speed", speed)
        closing_force = positive_number("closing_force", closing_force)
        solved, point = self.balanced(speed, closing_force, start, warm, viscosity)
        with one_blas_thread():
            return film_result(Film(solved, self, closing_force, point.iterations, impedance))

    def balanced(self, speed: float, closing_force: float, start: float | None = None,
                 warm: FilmResult | SolvedFilm | None = None,
                 viscosity: ViscosityField | None = None) -> tuple[SolvedFilm, OperatingPoint]:
        """(the solved film, its ``fem.operating.OperatingPoint``) of ``balance``, before the
        outputs (for an iteration that needs only the load and the state; ``warm`` may be a
        ``SolvedFilm``); the film's timings are summed over the balance's solves."""
        lower, upper = self.gap_bounds()
        solves = BalanceSolves(self, speed, warm, viscosity)
        if start is None:
            start = (warm.gap if warm is not None
                     else self.start_gap(speed, closing_force, viscosity))
        with one_blas_thread():
            point = balance_gap(solves, closing_force, min(max(start, lower), upper), lower,
                                upper, self.asperities)
        return replace(solves.last, timings=solves.timings), point

    def coarser(self) -> FilmModel | None:
        """The same film (face, fluid, contact, gap change) on the structured mesh COARSENING
        times coarser both ways, or None where that mesh would no longer resolve the film
        (fewer than COARSE_RADIAL x COARSE_CIRCUMFERENTIAL cells): a start for a fine model's
        iterations (``start_gap``, the thermal film's cold start)."""
        radial, circumferential = (self.options.radial // COARSENING,
                                   self.options.circumferential // COARSENING)
        if radial < COARSE_RADIAL or circumferential < COARSE_CIRCUMFERENTIAL:
            return None
        return FilmModel(self.face, self.fluid, self.pressures,
                         replace(self.options, radial=radial, circumferential=circumferential),
                         self.contact).with_gap_change(self.gap_change)

    def start_gap(self, speed: float, closing_force: float,
                  viscosity: ViscosityField | None = None) -> float:
        """A start for the balance of a fine model: the balanced gap of the same film on the
        ``coarser`` mesh (within a fraction of a per cent of the fine one: the fine balance
        then takes small, warm-started steps), when there is one; else face.film_thickness."""
        coarse = self.coarser()
        if coarse is None:
            return self.face.film_thickness
        try:
            return coarse.balance(speed, closing_force, start=self.face.film_thickness,
                                  viscosity=viscosity).gap
        except NoEquilibrium:  # the fine film gives the verdict, with its own numbers
            return self.face.film_thickness


class BalanceSolves:
    """The film load (N) and stiffness (N/m) at each gap a balance tries (``fem.operating.
    balance_gap`` calls it), keeping the last film and the stage timings summed over the solves."""

    def __init__(self, model: FilmModel, speed: float, warm: FilmResult | None,
                 viscosity: ViscosityField | None, stiffness_columns=("z",)):
        self.model, self.speed, self.viscosity = model, speed, viscosity
        self.stiffness_columns = stiffness_columns  # () : the load alone, k_e NaN
        self.last: FilmResult | SolvedFilm | None = warm
        self.timings = {"mesh": model.mesh_time}

    def __call__(self, gap: float) -> tuple[float, float]:
        # the last film starts the next only when the gap barely moved: after a large step its
        # cavitated set is far off, and the coarse levels get there in fewer solves
        near = self.last is not None and abs(gap - self.last.gap) <= WARM_STEP * gap
        solved = self.model._solved(self.speed, gap, 0.0, self.last if near else None,
                                    self.viscosity, self.stiffness_columns)
        for stage in ("assembly", "solve"):
            self.timings[stage] = self.timings.get(stage, 0.0) + solved.timings[stage]
        self.last = solved
        return solved.load, solved.stiffness


def _stiffness(system, pressure, transport_sensitivity, solve_pressure_change, columns):
    """(k_e, the film's stiffness matrix on demand) of a solved film: the ``columns`` (z first;
    ``fem.film.coefficients.COORDINATES``) are taken with k_e, the others when the matrix is asked
    for (``fem.film.coefficients.film_stiffness_matrix``): a balance needs only k_e, and the matrix
    at its final gap; an imposed solve takes them all in one solve."""
    arguments = (system, pressure, transport_sensitivity, solve_pressure_change)
    if not columns:  # the load alone is wanted (fem.thermal's quasi-static equilibria): NaN

        def every_column():
            return coefficients.film_stiffness_matrix(*arguments)
        return float("nan"), every_column
    first = coefficients.film_stiffness_matrix(*arguments, columns=columns)
    rest = coefficients.COORDINATES[len(columns):]

    def matrix():
        if not rest:
            return first
        return np.hstack((first, coefficients.film_stiffness_matrix(*arguments, columns=rest)))
    return float(first[0, 0]), matrix


def solve_film(face: FaceGeometry, fluid: Fluid, pressures: BoundaryPressures, speed: float,
               mesh_options: MeshOptions | None = None, contact=PAPER_HERTZ_CONTACT,
               annulus: Mesh | None = None, squeeze_rate: float = 0.0,
               closing_force: float | None = None) -> FilmResult:
    """The film of ``face`` at angular speed ``speed`` (rad/s) and its imposed gap
    ``face.film_thickness``: ``FilmModel(...).solve`` (see there for the arguments)."""
    return FilmModel(face, fluid, pressures, mesh_options, contact, annulus).solve(
        speed, squeeze_rate=squeeze_rate, closing_force=closing_force)


def solve_operating_point(face: FaceGeometry, fluid: Fluid, pressures: BoundaryPressures,
                          speed: float, closing_force: float,
                          mesh_options: MeshOptions | None = None, contact=PAPER_HERTZ_CONTACT,
                          annulus: Mesh | None = None, start: float | None = None) -> FilmResult:
    """The film of ``face`` at angular speed ``speed`` (rad/s) at the gap the force balance with
    ``closing_force`` (N) gives: ``FilmModel(...).balance`` (see there)."""
    return FilmModel(face, fluid, pressures, mesh_options, contact, annulus).balance(
        speed, closing_force, start)


def _check_inputs(face, fluid, pressures, mesh_options, contact, annulus):
    """Types and the conditions that involve more than one input, before any work."""
    for name, value, kind in (("face", face, FaceGeometry), ("fluid", fluid, Fluid),
                              ("pressures", pressures, BoundaryPressures)):
        if not isinstance(value, kind):
            raise ParameterError(name, value, f"{name} must be a {kind.__name__}, got {value!r}")
    if mesh_options is not None and not isinstance(mesh_options, MeshOptions):
        raise ParameterError("mesh_options", mesh_options,
                             f"mesh_options must be a MeshOptions or None, got {mesh_options!r}")
    if not isinstance(contact, (HertzContact, AsperityContact)):
        raise ParameterError("contact", contact, "contact must be a HertzContact or an "
                             f"AsperityContact, got {contact!r}")
    if annulus is not None and not isinstance(annulus, (MeshTri1, MeshTri2, MeshQuad1)):
        raise ParameterError("annulus", annulus, "annulus must be a skfem MeshTri1, MeshTri2 or "
                             f"MeshQuad1, got {annulus!r}")
    if isinstance(annulus, MeshQuad1) and not fluid.mass_conserving:
        raise ParameterError("annulus", annulus, "the polar grid (MeshQuad1) is the mesh of the "
                             "mass-conserving film; the Reynolds film needs triangles")
    check_cavitation_bound(fluid, pressures)


def _warn_if_waves_unresolved(face: FaceGeometry, mesh: MeshOptions) -> None:
    if face.waviness_amplitude == 0.0 or face.waviness_count == 0:
        return
    per_wave = mesh.circumferential / face.waviness_count
    if per_wave < CELLS_PER_WAVE:
        warnings.warn(
            f"the mesh has {per_wave:.3g} circumferential cells per wave of the waviness "
            f"(waviness_count {face.waviness_count}, circumferential {mesh.circumferential}); "
            f"use at least {CELLS_PER_WAVE * face.waviness_count} for a resolved film",
            stacklevel=3)
