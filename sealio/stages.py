"""What one stage computes from a validated config, for the workflow's jobs, the tests and
notebooks alike: the film of one speed, the dynamics of one speed, the map of a batch of speeds.

Each function builds the packages' inputs from the config (`sealio.inputs`) and calls them; none
reads or writes a file.
"""

from __future__ import annotations

import warnings
from dataclasses import replace
from typing import NamedTuple

import numpy as np

from dynamics import (CampbellTable, HarmonicResponse, LinearModel, Modes, ResponseSummary,
                      StabilityOnset, TimeResponse, build_model, campbell_from_modes,
                      harmonic_response, natural_modes, simulate, stability_onset,
                      tilted_minimum_gap)
from fem import FilmModel, FilmResult, NoEquilibrium
from fem.thermal import ThermalFilm, isothermal
from sealio.inputs import dynamics_inputs, film_inputs, rings_model, thermal_inputs
from sealio.speeds import speed_rad_s


def film_model(cfg: dict, annulus=None) -> FilmModel:
    """The film of the config's face on `annulus` (a mesh, e.g. the study's face mesh read
    back; None: the structured mesh of mesh.*), ready to be solved at any speed."""
    inputs = film_inputs(cfg)
    return FilmModel(inputs.face, inputs.fluid, inputs.pressures, inputs.mesh, inputs.contact,
                     annulus)


def film_at(cfg: dict, model: FilmModel, rpm, warm: FilmResult | None = None,
            solver: ThermalFilm | None = None) -> FilmResult:
    """The film at `rpm`: at the balanced gap (operating.gap: balanced) or the imposed one, at
    the temperature of thermal.model, started from `warm` (a film of the same model, e.g. the
    previous speed's) when given; `solver`: the `thermal_solver` of `model` (None: a new one).
    Raises fem.NoEquilibrium for a seal without a balanced gap or without a thermal
    equilibrium."""
    return thermal_film_at(cfg, model, rpm, warm, solver)[0]


def thermal_solver(cfg: dict, model: FilmModel) -> ThermalFilm | None:
    """The thermal film of thermal.model on `model` (None: isothermal); one solver for the
    speeds of a map keeps the rings' factorisations and the last speed's sensitivities."""
    thermal = thermal_inputs(cfg)
    if thermal.options.model == "isothermal":
        return None
    needs_rings = thermal.options.model == "rings" or thermal.options.conductance == "auto"
    return ThermalFilm(model, thermal.law, thermal.liquid, thermal.options,
                       rings_model(cfg) if needs_rings else None)


def thermal_film_at(cfg: dict, model: FilmModel, rpm, warm: FilmResult | None = None,
                    solver: ThermalFilm | None = None):
    """(film, rings) at `rpm` as `film_at` gives the film; rings: the rings' temperature
    (`fem.rings.RingTemperature`) of thermal.model rings, else None."""
    inputs, thermal = film_inputs(cfg), thermal_inputs(cfg)
    speed = speed_rad_s(rpm)
    balanced = inputs.operating_gap == "balanced"
    try:
        impedance = inputs.impedance
        if thermal.options.model == "isothermal":
            film = (model.balance(speed, inputs.closing_force, warm=warm, impedance=impedance)
                    if balanced else model.solve(speed, warm=warm, impedance=impedance,
                                                 closing_force=inputs.closing_force))
            return isothermal(model, film, thermal.options.sealed_temperature), None
        if solver is None:
            solver = thermal_solver(cfg, model)
        if balanced:
            return solver.balance(speed, inputs.closing_force, warm=warm, impedance=impedance)
        film, rings = solver.solve(speed, warm=warm, impedance=impedance)
        return replace(film, closing_force=inputs.closing_force,
                       balance_residual=film.opening_force - inputs.closing_force), rings
    except NoEquilibrium as error:
        raise NoEquilibrium(f"no equilibrium at {rpm:g} rpm: {error}", error.remedy) from None


def map_films(cfg: dict, speeds_rpm, annulus=None, on_film=None) -> list[FilmResult]:
    """The films of a batch of speeds (rpm) on one model (and one thermal solver), each
    started from the one before; `on_film(rpm, film)` is called after each (progress)."""
    model = film_model(cfg, annulus)
    solver = thermal_solver(cfg, model)
    films, warm = [], None
    for rpm in speeds_rpm:
        warm = film_at(cfg, model, rpm, warm, solver)
        films.append(warm)
        if on_film is not None:
            on_film(rpm, warm)
    return films


class Dynamics(NamedTuple):
    """The dynamics of one speed: the model, its modes, the response from rest and its summary
    (None where the model is unstable: no response from rest is bounded), the steady harmonic
    response; and, in the tilt model, the rings as the bodies that tilt (`TiltParameters.bodies`:
    stationary, rotating; None in the paper model)."""

    model: LinearModel
    modes: Modes
    response: TimeResponse | None
    summary: ResponseSummary | None
    harmonic: HarmonicResponse
    bodies: tuple | None = None


def _model(inputs, film, shaft_stiffness, speed: float) -> LinearModel:
    """The model of `inputs` (`sealio.inputs.DynamicsInputs`: 11 coordinates, or 15 with tilt)
    with the film element of `film` (a FilmResult, or the film file's content as one; the
    config's dynamics.axial_film_* overrides applied), the lateral `shaft_stiffness` (N/m; 3x3 with the slope)
    and the gyroscopic coupling at `speed` (rad/s)."""
    return _model_of(inputs, shaft_stiffness)(inputs.overrides.element(film, tilt=inputs.face_radii is not None),
                                              speed)


def _model_of(inputs, shaft_stiffness):
    """model(element, speed, explicit=None): the inputs' model with a given film element (the
    stability onset rebuilds it between map speeds); ``explicit``: its modes without the modal
    damping, where in hand (`dynamics.build_model`)."""
    def model(element, speed, explicit=None):
        return build_model(inputs.parameters, shaft_stiffness, element, tilt=inputs.tilt,
                           speed=speed, explicit=explicit)
    return model


def dynamics_at(cfg: dict, film, shaft_stiffness, rpm) -> Dynamics:
    """Model, modes, response from rest (if stable) with its summary, and the steady harmonic
    response at `rpm`."""
    inputs = dynamics_inputs(cfg)
    speed = speed_rad_s(rpm)
    model = _model(inputs, film, shaft_stiffness, speed)
    modes = natural_modes(model)
    _warn_if_band_too_narrow(model, modes, film)
    response = summary = None
    if modes.stable:
        spectrum = cfg["dynamics"]["spectrum"]
        response = simulate(model, inputs.loads, speed, inputs.duration, inputs.sample_rate)
        summary = response.summary(window=spectrum["window"], peaks=spectrum["peaks"])
    harmonic = harmonic_response([speed], model, inputs.loads, [modes])
    return Dynamics(model, modes, response, summary, harmonic,
                    None if inputs.tilt is None else inputs.tilt.bodies())


def _warn_if_band_too_narrow(model: LinearModel, modes: Modes, film) -> None:
    """A mode of the film's coordinates above the band its impedance was fitted over sees the
    reduced element outside its fit: say so, with the key that widens the band."""
    if model.film is None or not model.film.has_memory:
        return
    band = float(film.impedance_band)
    joined = set(model.film.coordinates) | set(model.film.tilt_coordinates)
    above = [(frequency, name) for frequency, name, internal in zip(
        modes.damped_frequency, modes.dominant_dof, modes.internal_pole)
        if not internal and name in joined and frequency > band]
    if above:
        listed = ", ".join(f"{frequency:.5g} Hz ({name})" for frequency, name in above)
        warnings.warn(f"modes of the film's coordinates above impedance.max_frequency {band:g} "
                      f"Hz, where its reduced element was not fitted: {listed}; widen the band",
                      stacklevel=2)


class MapResults(NamedTuple):
    """The map of one film and dynamics config: its speeds (rpm), the film scalars over them
    (name -> array, `sealio.map_file.read`), the tracked modes and stability over them
    (dynamics.CampbellTable), the steady harmonic response (dynamics.HarmonicResponse) and the
    stability onset between the map speeds (dynamics.StabilityOnset)."""

    speeds_rpm: np.ndarray
    operating: dict
    campbell: CampbellTable
    harmonic: HarmonicResponse
    onset: StabilityOnset
    tilted_minimum_gap: np.ndarray  # (speed,) m: minimum_gap - r_o x misalignment (nan: paper)
    #: the same map's modes and onset with dynamics.damping_ratio 0: the margins the seal has
    #: without the assumed modal damping (the same objects where the ratio is 0)
    campbell_no_modal_damping: CampbellTable | None = None
    onset_no_modal_damping: StabilityOnset | None = None

    @property
    def lowest_log_decrement(self) -> np.ndarray:
        """(speed,) the smallest log decrement of the oscillating modes (API 684's stability
        figure; negative: unstable), NaN where no mode oscillates; the film's internal poles (its
        memory's decay) are no margin of the rotor's and are left out while they are stable."""
        return _lowest_log_decrement(self.campbell)

    @property
    def lowest_log_decrement_no_modal_damping(self) -> np.ndarray:
        """(speed,) `lowest_log_decrement` with dynamics.damping_ratio 0."""
        return _lowest_log_decrement(self.campbell_no_modal_damping)


def _lowest_log_decrement(table: CampbellTable) -> np.ndarray:
    counted = ~table.internal_pole[None, :] | table.unstable
    oscillating = (table.damped_frequency > 0) & counted
    lowest = np.where(oscillating, table.log_decrement, np.inf).min(axis=1)
    return np.where(np.isinf(lowest), np.nan, lowest)


def map_dynamics(cfg: dict, speeds_rpm, films, operating: dict, shaft_stiffness) -> MapResults:
    """Models of the map speeds (rpm) from their films (rows with the film scalars as
    attributes, `sealio.map_file.read`), their modes tracked over speed with the stability
    table, the steady harmonic response, the onset speed between map speeds and, with tilt, the
    smallest gap of the tilted faces (`dynamics.tilted_minimum_gap`: <= 0 where they would
    touch, reported in the study, not raised)."""
    inputs = dynamics_inputs(cfg)
    campbell_options = cfg["dynamics"]["campbell"]
    speeds = [speed_rad_s(rpm) for rpm in speeds_rpm]
    elements = [inputs.overrides.element(film, tilt=inputs.face_radii is not None) for film in films]
    model_at = _model_of(inputs, shaft_stiffness)
    bare_model_at = _model_of(inputs._replace(parameters=replace(
        inputs.parameters, damping_ratio=0.0)), shaft_stiffness)
    # the modes without the assumed damping: a margin of their own, and what it tops up
    models = [bare_model_at(element, speed) for element, speed in zip(elements, speeds)]
    modes = bare_modes = [natural_modes(model) for model in models]
    if inputs.parameters.damping_ratio > 0.0:
        models = [model_at(element, speed, explicit) for element, speed, explicit
                  in zip(elements, speeds, bare_modes)]
        modes = [natural_modes(model) for model in models]
    table = campbell_from_modes(speeds, modes, np.asarray(models[0].M),
                                campbell_options["orders"], campbell_options["margin"])
    harmonic = harmonic_response(speeds, models, inputs.loads, modes)
    clearance = np.full(len(speeds), np.nan)
    if inputs.tilt is not None:
        clearance = tilted_minimum_gap(operating["minimum_gap"], inputs.face_radii[1],
                                       harmonic.misalignment_amplitude())
    onset = stability_onset(speeds, elements, model_at, modes)
    bare_table, bare_onset = table, onset
    if inputs.parameters.damping_ratio > 0.0:
        bare_table = campbell_from_modes(speeds, bare_modes, np.asarray(models[0].M),
                                         campbell_options["orders"], campbell_options["margin"])
        bare_onset = stability_onset(speeds, elements, bare_model_at, bare_modes)
    return MapResults(np.asarray(speeds_rpm, dtype=float), operating, table, harmonic, onset,
                      clearance, bare_table, bare_onset)
