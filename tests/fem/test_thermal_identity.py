"""The film's energy identity, discrete (fem.thermal.film_heat): the heat the film makes is the
rotating face's friction power plus the leakage's pressure work,

    ∫ Φ_viscous dA = |ω| T_viscous + (p_o − p_cav) Q_o − (p_i − p_cav) Q_i,

T_viscous and Q the torque and leakages the film reports (a mass-conserving film: Q_o = Q_i = Q,
(p_o − p_i) Q), on every film to round-off; and the per-radius heat the rings receive: positive
and converging to the continuous one."""

import numpy as np
import pytest

from fem import (AsperityContact, BoundaryPressures, FaceGeometry, FilmModel, Fluid, MeshOptions)
from fem.film.mesh import annulus_mesh
from fem.thermal.film_heat import film_heat
from fem.thermal.heat_path import radial_mass
from fem.liquid import Liquid
from fem.thermal import ThermalFilm, ThermalOptions
from fem.liquid import WaltherViscosity
from sealio.speeds import speed_rad_s

PRESSURES = BoundaryPressures(1.0e5, 5.0e5)
WAVY = FaceGeometry(0.0315, 0.0375, 3.43e-6, coning=1.5e-4, waviness_amplitude=0.5e-6,
                    waviness_count=3)
CONED = FaceGeometry(0.0315, 0.0375, 2.0e-6, coning=1.5e-4)
GW = AsperityContact(3e-7, 6.667e9, 2e-5, 2.45e10, 0.1)
JFO = Fluid(0.03, 0.0, "jfo")
GRID = MeshOptions(8, 96)
TRIANGLES = MeshOptions(8, 96, 1)
SPEED = speed_rad_s(1600)


def viscosity_field(x, y):
    """A μ(x, y) (Pa s) falling towards r_o and varying around: no symmetry left to hide in."""
    return 0.03 * (1.0 - 8.0 * (np.hypot(x, y) - 0.0315)) * (1.0 + 0.1 * np.cos(np.arctan2(y, x)))


def opening(x, y):
    """A gap change (m) opening towards r_o, as the rings' thermal coning does."""
    return 3.0e-4 * (np.hypot(x, y) - 0.0315)


# (model, speed in rad/s, viscosity field, imposed gap in m): the films the identity must hold on
FILMS = {
    "jfo cavitating": (lambda: FilmModel(WAVY, JFO, PRESSURES, GRID), SPEED, None, None),
    "jfo backwards": (lambda: FilmModel(WAVY, JFO, PRESSURES, GRID), -SPEED, None, None),
    "jfo full": (lambda: FilmModel(CONED, JFO, PRESSURES, GRID), SPEED, None, None),
    "jfo viscosity field": (lambda: FilmModel(WAVY, JFO, PRESSURES, GRID), SPEED,
                            viscosity_field, None),
    "jfo gap change": (lambda: FilmModel(WAVY, JFO, PRESSURES, GRID).with_gap_change(opening),
                       SPEED, None, None),
    "jfo contact": (lambda: FilmModel(WAVY, JFO, PRESSURES, GRID, GW), SPEED, None, 1.0e-6),
    "jfo cavitation pressure": (lambda: FilmModel(WAVY, Fluid(0.03, 0.5e5, "jfo"), PRESSURES,
                                                  GRID), SPEED, None, None),
    "jfo triangles": (lambda: FilmModel(WAVY, JFO, PRESSURES, TRIANGLES,
                                        annulus=annulus_mesh(0.0315, 0.0375, TRIANGLES)),
                      SPEED, None, None),
    "reynolds cavitating": (lambda: FilmModel(WAVY, Fluid(0.03, 0.0, "reynolds"), PRESSURES,
                                              MeshOptions(4, 48, 2)), SPEED, None, None),
    "reynolds cavitation pressure": (lambda: FilmModel(WAVY, Fluid(0.03, 0.5e5, "reynolds"),
                                                       PRESSURES, MeshOptions(4, 48, 2)),
                                     SPEED, viscosity_field, None),
    "reynolds full": (lambda: FilmModel(WAVY, Fluid(0.03, None), PRESSURES,
                                        MeshOptions(4, 48, 2)), SPEED, None, None),
}


@pytest.mark.parametrize("name", FILMS)
def test_the_heat_is_the_friction_power_plus_the_pressure_work_to_round_off(name):
    """Part by part: the Couette heat is |ω| T_Couette, and the pressure flow's heat plus the
    reformation work is |ω| T_pressure plus the pressure work, to 1e-10 of the pressure terms
    (the Couette heat is 10-1000 times larger and would hide an error in them). The reformation
    work is what the JFO identity needs beyond the Reynolds one: several per cent of the
    pressure terms on these faces, 1e8 times the tolerance."""
    build, speed, viscosity, gap = FILMS[name]
    model = build()
    film = model.solve(speed, gap, viscosity=viscosity)
    heat = film_heat(model, film, viscosity)
    cavitation = model.fluid.cavitation_pressure or 0.0
    work = ((PRESSURES.outer - cavitation) * film.leakage_outer
            - (PRESSURES.inner - cavitation) * film.leakage_inner)
    torque_power = abs(speed) * film.friction_torque_pressure
    pressure_heat = heat.poiseuille + heat.reformation
    scale = abs(pressure_heat) + abs(torque_power) + abs(work)

    assert heat.couette == pytest.approx(abs(speed) * film.friction_torque_couette, rel=1e-12)
    assert abs(pressure_heat - torque_power - work) <= 1e-10 * scale
    assert abs(work) > 1e-4 * scale  # the pressure work is seen
    if model.fluid.mass_conserving:
        # one leakage through both circles: (p_o - p_i) Q
        assert abs(pressure_heat - torque_power
                   - (PRESSURES.outer - PRESSURES.inner) * film.leakage_inner) <= 1e-10 * scale
    if film.cavitation_fraction > 0.0 and model.fluid.mass_conserving:
        assert heat.reformation > 1e-2 * scale
    else:
        assert abs(heat.reformation) <= 1e-14 * scale
    # every part is >= 0 where it is put: the shear, the pressure flow's, the void's collapse
    assert np.min(heat.heat) >= -1e-12 * np.max(heat.heat)
    assert heat.total == pytest.approx(np.sum(heat.heat), rel=1e-13)


@pytest.mark.parametrize("name", ["jfo viscosity field", "jfo gap change", "jfo contact",
                                  "reynolds cavitation pressure"])
def test_a_solved_films_heat_reads_its_own_system(name):
    """The heat of a solved film (``fem.outputs.SolvedFilm``, as the thermal iteration has it)
    takes the gap and μ at the quadrature points from its Reynolds system; those of a
    ``FilmResult`` are evaluated again from the face, the gap change and the viscosity field:
    the same heat, part by part."""
    build, speed, viscosity, gap = FILMS[name]
    model = build()
    solved = model._solved(speed, gap, 0.0, None, viscosity)
    result = model.solve(speed, gap, viscosity=viscosity)
    one, two = film_heat(model, solved, viscosity), film_heat(model, result, viscosity)
    np.testing.assert_allclose(one.heat, two.heat, rtol=1e-12, atol=1e-15 * np.max(two.heat))
    for part in ("couette", "poiseuille", "reformation", "contact"):
        assert getattr(one, part) == pytest.approx(getattr(two, part), rel=1e-12, abs=1e-18)


def test_the_jfo_heat_by_radius_converges_at_second_order_and_the_reformation_work_vanishes():
    """On the wavy default face (half of it in partial film): the loads ∫ Φ ψ_k dA on 7 fixed
    radii from the polar grids of 6, 12, 24 radial cells against 48 converge at second order
    (measured 1.86; 1.71 against 96 cells, which this test cannot afford), and the reformation
    work, a discretisation term, goes to zero at first order (measured 1.03)."""
    radii = np.linspace(0.0315, 0.0375, 7)
    levels = (6, 12, 24, 48)
    loads, reformation = [], []
    for radial in levels:
        model = FilmModel(WAVY, JFO, PRESSURES, MeshOptions(radial, 12 * radial))
        heat = film_heat(model, model.solve(speed_rad_s(1200)))
        loads.append(heat.radial_loads(radii))
        reformation.append(heat.reformation / heat.total)
    size = 1.0 / np.array(levels, dtype=float)
    errors = [np.max(np.abs(load - loads[-1])) / np.max(loads[-1]) for load in loads[:-1]]
    assert np.polyfit(np.log(size[:-1]), np.log(errors), 1)[0] == pytest.approx(2.0, abs=0.5)
    assert np.polyfit(np.log(size), np.log(reformation), 1)[0] == pytest.approx(1.0, abs=0.35)
    assert errors[-1] < 1e-3


def test_the_flux_the_rings_receive_from_a_jfo_film_is_positive_at_every_radius():
    """The polar grid's vertex rule has its points on the grid's circles; the thermal path's
    hats are at the circles and half-way between them (2R + 1 radii). Put at the corners, the heat
    loaded every other hat only, and the piecewise-linear flux the loads are of (the radial mass
    matrix solved) alternated between +5e5 and -3e5 W/m^2; put at its quarter cells' middles it is
    the heat spread evenly over them: a flux within 20 % of its mean here, positive everywhere."""
    model = FilmModel(WAVY, JFO, PRESSURES, GRID)
    heat = film_heat(model, model.solve(speed_rad_s(1200)))
    radii = np.linspace(0.0315, 0.0375, 2 * GRID.radial + 1)
    loads = heat.radial_loads(radii)
    flux = np.linalg.solve(radial_mass(radii), loads)
    assert loads.sum() == pytest.approx(heat.total, rel=1e-13)
    mean = heat.total / (np.pi * (0.0375 ** 2 - 0.0315 ** 2))
    assert np.all(np.abs(flux / mean - 1.0) < 0.2)


def test_a_thermal_jfo_film_makes_its_friction_power_plus_the_pressure_work():
    """End to end, at a thermal equilibrium (global H, 3000 r/min: μ follows the face
    temperature): heat_generated = friction_power + (p_o − p_i) Q to 1e-12, where leaving out
    the reformation work would miss by 7e-6 of the heat."""
    model = FilmModel(WAVY, JFO, PRESSURES, GRID)
    film, _ = ThermalFilm(model, WaltherViscosity(3.2e-5, 5.4e-6, 870.0), Liquid(),
                          ThermalOptions("global", conductance=15.0)).solve(speed_rad_s(3000))
    assert film.temperature_max > 313.15 + 20.0 and film.cavitation_fraction > 0.1
    assert film.friction_torque_contact == 0.0  # the Hertz contact makes no heat
    work = (PRESSURES.outer - PRESSURES.inner) * film.leakage_inner
    assert film.heat_generated == pytest.approx(film.friction_power + work, rel=1e-12)
