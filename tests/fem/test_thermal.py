"""The thermal film (fem.thermal): the heat the film makes, its transfer to the heat path, the
leakage's share, the fixed point with the global conductance, and its errors."""

import math
from dataclasses import replace

import numpy as np
import pytest
from scipy.optimize import brentq

from fem import (AsperityContact, BoundaryPressures, FaceGeometry, FilmModel, Fluid, MeshOptions,
                 NoEquilibrium, ParameterError)
from fem.contact import contact_pressure
from fem.thermal.film_heat import film_heat, hat_loads
from fem.thermal.heat_path import leakage_sink, strip_mean
from fem.liquid import Liquid
from fem.thermal import ThermalFilm, ThermalOptions
from fem.rings import RingsModel
from fem.liquid import WaltherViscosity
from sealio.speeds import speed_rad_s

VG32 = WaltherViscosity(3.2e-5, 5.4e-6, 870.0)
PRESSURES = BoundaryPressures(1.0e5, 5.0e5)
SEALED = 313.15


def flat_film(gap=2.5e-6, mesh=MeshOptions(6, 48, 2)):
    face = FaceGeometry(0.0315, 0.0375, gap)
    return FilmModel(face, Fluid(VG32(SEALED), cavitation_pressure=None), PRESSURES, mesh)


def test_global_on_flat_faces_against_the_scalar_heat_balance():
    """P(T) = mu(T) w^2 pi (r_o^4 - r_i^4)/(2h) + (p_o - p_i) Q(T) = (H + rho c_p Q) (T - T_s),
    Q = pi (p_o - p_i) h^3 / (6 mu ln(r_o/r_i)): the root by brentq."""
    gap, speed, conductance, liquid = 2.5e-6, speed_rad_s(3000), 15.0, Liquid()
    ri, ro, dp = 0.0315, 0.0375, PRESSURES.outer - PRESSURES.inner

    def imbalance(t):
        mu = VG32(t)
        flow = math.pi * dp * gap ** 3 / (6 * mu * math.log(ro / ri))
        heat = mu * speed ** 2 * math.pi * (ro ** 4 - ri ** 4) / (2 * gap) + dp * flow
        return heat - (conductance + liquid.heat_capacity * flow) * (t - SEALED)

    exact = brentq(imbalance, SEALED, SEALED + 300.0, xtol=1e-10)
    model = flat_film(gap)
    film, _ = ThermalFilm(model, VG32, liquid,
                                 ThermalOptions("global", conductance=15.0)).solve(speed)
    assert exact - SEALED == pytest.approx(60.0, abs=30.0)   # a real rise, not a trivial one
    # the curved P2 face integrates r^2 to about 1e-6; the iteration stops within 1e-4 K
    assert film.temperature_max == pytest.approx(exact, abs=2e-3)
    np.testing.assert_allclose(film.temperature, exact, atol=2e-3)
    np.testing.assert_allclose(film.viscosity, VG32(film.temperature), rtol=1e-12)
    # energy: made = into the rings + carried by the leakage
    into_rings = conductance * (film.temperature_max - SEALED)
    assert film.heat_generated == pytest.approx(into_rings + film.heat_leakage, rel=1e-8)
    assert film.heat_leakage == pytest.approx(
        liquid.heat_capacity * film.leakage_inner * (film.temperature_max - SEALED), rel=1e-6)


def test_asperity_heat_is_the_friction_of_the_contact_pressure():
    face = FaceGeometry(0.0315, 0.0375, 0.6e-6)
    contact = AsperityContact(3e-7, 6.667e9, 2e-5, 2.45e10, 0.1)
    model = FilmModel(face, Fluid(0.03, None), PRESSURES, MeshOptions(2, 24, 2), contact)
    speed = 100.0
    heat = film_heat(model, model.solve(speed))
    # parallel faces: p_c uniform, f p_c w int r dA = f p_c w 2 pi (r_o^3 - r_i^3) / 3; the
    # curved P2 cells integrate r to about 1e-6
    exact = 0.1 * contact_pressure(contact, 0.6e-6) * speed * 2 * math.pi * (
        0.0375 ** 3 - 0.0315 ** 3) / 3
    assert heat.contact == pytest.approx(exact, rel=2e-5)


def test_hat_loads_conserve_and_reproduce_a_linear_distribution():
    radii = np.array([1.0, 1.5, 3.0])
    points = np.array([1.0, 1.2, 2.0, 3.0])
    weights = np.array([1.0, 2.0, 3.0, 4.0])
    loads = hat_loads(radii, points, weights)
    assert loads.sum() == pytest.approx(weights.sum(), rel=1e-15)
    # the first moment is kept too (hats reproduce linear functions)
    assert loads @ radii == pytest.approx(weights @ points, rel=1e-14)


def test_strip_mean_of_a_linear_temperature():
    radii = np.linspace(0.0315, 0.0375, 7)
    temperature = 300.0 + 1000.0 * (radii - 0.0315)
    exact = 300.0 + 1000.0 * ((2 / 3 * (0.0375 ** 3 - 0.0315 ** 3)
                               / (0.0375 ** 2 - 0.0315 ** 2)) - 0.0315)
    assert strip_mean(radii, temperature) == pytest.approx(exact, rel=1e-14)


@pytest.mark.parametrize("flow", [2.0, -2.0])
def test_leakage_sink_sums_to_the_heat_carried_out(flow):
    temperature = np.array([330.0, 325.0, 320.0])
    sink = leakage_sink(np.array([1.0, 2.0, 3.0]), temperature, 300.0, flow)
    exit_temperature = temperature[0] if flow > 0 else temperature[-1]
    assert sink.sum() == pytest.approx(abs(flow) * (exit_temperature - 300.0), rel=1e-14)


def test_a_seal_that_cannot_shed_its_heat_is_a_thermal_runaway():
    model = flat_film(mesh=MeshOptions(2, 24, 2))
    film = ThermalFilm(model, VG32, Liquid(), ThermalOptions("global", conductance=0.05))
    with pytest.raises(NoEquilibrium) as error:
        film.solve(speed_rad_s(3000))
    assert error.value.remedy == "thermal"
    assert "conductance" in str(error.value) and "\n" not in str(error.value)


@pytest.mark.parametrize("arguments, parameter", [
    ({"model": "adiabatic"}, "model"),
    ({"conductance": -1.0}, "conductance"),
    ({"conductance": "lots"}, "conductance"),
    ({"convection_rotating": -5.0}, "convection_rotating"),
    ({"convection_stationary": "newton"}, "convection_stationary"),
    ({"sealed_temperature": 0.0}, "sealed_temperature"),
    ({"model": "global", "deformation": True}, "deformation"),
])
def test_thermal_options_bad_input(arguments, parameter):
    with pytest.raises(ParameterError) as error:
        ThermalOptions(**arguments)
    assert error.value.parameter == parameter


@pytest.mark.parametrize("name", ["density", "specific_heat", "thermal_conductivity"])
def test_liquid_bad_input(name):
    with pytest.raises(ParameterError) as error:
        Liquid(**{name: -1.0})
    assert error.value.parameter == name


DEFAULT_FACE = FaceGeometry(0.0315, 0.0375, 2.5e-6, coning=1.5e-4, waviness_amplitude=0.5e-6,
                            waviness_count=3)
GW = AsperityContact(3e-7, 6.667e9, 2e-5, 2.45e10, 0.1)
FIXED_CONVECTION = ThermalOptions("rings", convection_rotating=1500.0,
                                  convection_stationary=1000.0)


@pytest.fixture(scope="module")
def default_seal_at_3000():
    """The default seal (JFO, asperity contact, default mesh: at 8 x 96 cells the isothermal
    torque is 7 % low) at an imposed 2.5 um, 3000 r/min, fixed convection 1500 / 1000
    W/(m^2 K): isothermal and with the rings."""
    model = FilmModel(DEFAULT_FACE, Fluid(0.03), PRESSURES, MeshOptions(), GW)  # today's mu
    speed = speed_rad_s(3000)
    isothermal = model.solve(speed)
    thermal = ThermalFilm(model, VG32, Liquid(), FIXED_CONVECTION,
                          RingsModel(0.0315, 0.0375)).solve(speed)
    return isothermal, thermal


def test_the_default_seal_against_the_issues_independent_estimate(default_seal_at_3000):
    """Issue 15's hand estimate of the whole chain: the face ~56 K above the sealed oil, ~250 W
    where the isothermal film makes 1.41 kW, the leakage ~6 times the isothermal one. The
    estimate is by hand (a few per cent): 5 % on the rise and the heat, 1 on the leakage ratio."""
    isothermal, (film, rings) = default_seal_at_3000

    assert isothermal.friction_power == pytest.approx(1410.0, rel=0.02)
    assert film.temperature_mean - SEALED == pytest.approx(56.0, rel=0.05)
    assert film.heat_generated == pytest.approx(250.0, rel=0.05)
    assert film.leakage_inner / isothermal.leakage_inner == pytest.approx(6.0, abs=1.0)


def test_rings_energy_is_conserved(default_seal_at_3000):
    """Made in the film = into the rotating ring + into the stationary ring (each its own
    reaction on the strip) + carried away by the leakage, to 1e-8."""
    _, (film, rings) = default_seal_at_3000

    assert film.heat_leakage > 0.0
    assert film.heat_generated == pytest.approx(
        film.heat_rotating_ring + film.heat_stationary_ring + film.heat_leakage, rel=1e-8)
    assert film.heat_leakage == pytest.approx(
        Liquid().heat_capacity * film.leakage_inner * (film.temperature[
            np.argmin(np.hypot(*film.points.T))] - SEALED), rel=1e-4)
    assert np.max(rings.temperature.face_temperature) == pytest.approx(film.temperature_max,
                                                                       abs=1e-9)


def test_global_with_auto_conductance_against_the_rings_mean_temperature():
    """Flat faces (a flux within 30 % of uniform over the strip): the global model with H from
    the rings' uniform-flux response and the rings model agree on the mean face temperature
    within 0.5 % of the rise (measured: 0.05 %)."""
    model = flat_film(mesh=MeshOptions(4, 48, 2))
    rings = RingsModel(0.0315, 0.0375)
    speed = speed_rad_s(3000)
    options = {"convection_rotating": 1500.0, "convection_stationary": 1000.0}
    mean = {}
    for kind in ("global", "rings"):
        state, _ = ThermalFilm(model, VG32, Liquid(), ThermalOptions(kind, **options),
                                  rings).solve(speed)
        mean[kind] = state.temperature_mean - SEALED
        assert state.heat_generated == pytest.approx(
            state.heat_rotating_ring + state.heat_stationary_ring + state.heat_leakage, rel=1e-8)
    assert mean["global"] == pytest.approx(mean["rings"], rel=5e-3)


def test_quasi_static_stiffness_of_a_hydrostatic_film_is_its_frozen_stiffness():
    """A coned, axisymmetric full film carries the hydrostatic load, which does not depend on
    mu: the temperature following the gap changes nothing, so the quasi-static stiffness (a
    central difference of two thermal equilibria) equals the film's k_e to the difference's
    O(step^2) = 1e-4; on the wavy default face the hydrodynamic load softens with the heat."""
    face = FaceGeometry(0.0315, 0.0375, 2.0e-6, coning=1.5e-4)
    model = FilmModel(face, Fluid(0.03, None), PRESSURES, MeshOptions(4, 24, 2))
    solver = ThermalFilm(model, VG32, Liquid(), ThermalOptions("global", conductance=15.0))
    speed = speed_rad_s(3000)
    closing = model.solve(speed).load
    film, _ = solver.balance(speed, closing)
    assert film.temperature_max - SEALED > 20.0
    assert film.quasi_static_stiffness == pytest.approx(film.stiffness, rel=3e-4)


def test_a_gap_change_threads_through_the_film_as_a_coning_would():
    """FilmModel.with_gap_change(beta' (r - r_i)) against the face of coning beta + beta' on the
    same mesh: the Reynolds system, the asperity contact, the nodal gap, the minimum gap and the
    balance's gap bounds all see it (balanced gap, load, contact load, stiffness, leakage)."""
    extra = -2.0e-4  # closes towards r_o: the minimum gap moves from r_i to r_o
    face = FaceGeometry(0.0315, 0.0375, 2.0e-6, coning=1.5e-4, waviness_amplitude=0.5e-6,
                        waviness_count=3)
    coned = replace(face, coning=face.coning + extra)
    mesh = MeshOptions(4, 48)
    changed = FilmModel(face, Fluid(0.03), PRESSURES, mesh, GW).with_gap_change(
        lambda x, y: extra * (np.hypot(x, y) - 0.0315))
    reference = FilmModel(coned, Fluid(0.03), PRESSURES, mesh, GW)
    assert changed.gap_bounds() == pytest.approx(reference.gap_bounds(), rel=1e-9)
    speed, closing = speed_rad_s(1600), 715.0
    one, two = changed.balance(speed, closing), reference.balance(speed, closing)
    for name in ("gap", "load", "contact_load", "stiffness", "leakage_inner", "minimum_gap",
                 "friction_torque"):
        assert getattr(one, name) == pytest.approx(getattr(two, name), rel=1e-6), name
    np.testing.assert_allclose(one.film_thickness, two.film_thickness, rtol=1e-6)
    # and the heat the film makes
    assert film_heat(changed, one).total == pytest.approx(film_heat(reference, two).total,
                                                          rel=1e-6)


def test_rings_that_close_an_imposed_gap_stop_with_the_thermal_remedy(monkeypatch):
    # the solve at the imposed gap with a separation that closes the faces: a physical outcome,
    # reported as the runaway is (one line naming the thermal keys), not a traceback
    model = FilmModel(DEFAULT_FACE, Fluid(0.03), PRESSURES, MeshOptions(4, 48), GW)
    thermal = ThermalFilm(model, VG32, Liquid(), FIXED_CONVECTION, RingsModel(0.0315, 0.0375))
    monkeypatch.setattr(ThermalFilm, "deformed", lambda self, separation: model.with_gap_change(
        lambda x, y: np.full_like(x, -1.0e-5)))
    with pytest.raises(NoEquilibrium, match="closes the gap") as error:
        thermal.solve(speed_rad_s(3000))
    assert error.value.remedy == "thermal"



@pytest.fixture(scope="module")
def coned_balance_at_3000():
    """The default face (JFO, asperity contact, 4 x 48 cells) balanced at 3000 r/min with the
    rings and their thermal coning, fixed convection: the solver and its film."""
    model = FilmModel(DEFAULT_FACE, Fluid(0.03), PRESSURES, MeshOptions(4, 48), GW)
    options = replace(FIXED_CONVECTION, deformation=True)
    solver = ThermalFilm(model, VG32, Liquid(), options, RingsModel(0.0315, 0.0375))
    speed, closing = speed_rad_s(3000), 715.3
    film, rings = solver.balance(speed, closing)
    return solver, speed, closing, film, rings


def test_the_coupled_iteration_is_the_balance_at_its_own_temperature(coned_balance_at_3000):
    """The gap converged with the temperature (one film per thermal step) against the old
    definition: the force balance (fem.operating, from scratch) of the film with the converged
    temperature field and face separation frozen gives the same gap, and that film's heat
    through the rings gives back the same face temperature (the fixed point)."""
    solver, speed, closing, film, rings = coned_balance_at_3000
    assert film.temperature_max - SEALED > 30.0 and abs(film.coning_change) > 1e-5
    temperature = np.interp(solver.radii, rings.temperature.radii,
                            rings.temperature.face_temperature)
    separation = np.interp(solver.radii, rings.deformation.radii,
                           rings.deformation.face_separation)
    frozen = solver.deformed(separation - separation[0])
    viscosity = solver.viscosity_field(temperature)
    balanced = frozen.balance(speed, closing, viscosity=viscosity)
    assert abs(film.balance_residual) <= 1e-8 * closing
    # the film was solved within 1e-4 K of the reported temperature: W moves by ~1e-6
    assert balanced.gap == pytest.approx(film.gap, rel=1e-5)
    assert balanced.load == pytest.approx(film.load, rel=1e-5)
    path = solver.path(speed)
    heat = film_heat(frozen, balanced, viscosity)
    loads = heat.radial_loads(solver.radii) - leakage_sink(
        solver.radii, temperature, SEALED, Liquid().heat_capacity * balanced.leakage_inner)
    np.testing.assert_allclose(path.face_temperature(loads), temperature, atol=2e-3)
    np.testing.assert_allclose(path.separation(loads), separation - separation[0], atol=1e-11)


def test_a_warm_start_from_the_next_speed_converges_to_the_cold_equilibrium(
        coned_balance_at_3000):
    """A map speed starts from the last speed's temperature, face separation and gap: the same
    equilibrium as from cold, in fewer films."""
    solver, speed, closing, film, _ = coned_balance_at_3000
    next_speed = speed_rad_s(3050)
    warm, _ = solver.balance(next_speed, closing, warm=film)
    cold, _ = solver.balance(next_speed, closing)
    assert warm.thermal_iterations < cold.thermal_iterations
    assert warm.gap == pytest.approx(cold.gap, rel=1e-5)
    np.testing.assert_allclose(warm.temperature, cold.temperature, atol=1e-3)
    assert warm.coning_change == pytest.approx(cold.coning_change, rel=1e-4)


def test_a_cold_start_from_the_coarser_model_converges_to_the_fine_equilibrium(monkeypatch):
    """A fine model starts cold from its thermal film's equilibrium on the model 4 times
    coarser (its gap, temperature, face separation and quasi-static equilibria): the same
    equilibrium as from the fine model's own cold start, in fewer fine iterations; at an
    imposed gap too; and where the coarse film fails, the fine one still finds its own."""
    model = FilmModel(DEFAULT_FACE, Fluid(0.03), PRESSURES, MeshOptions(32, 384, order=1), GW)
    assert model.coarser().options == MeshOptions(8, 96, order=1)
    options = replace(FIXED_CONVECTION, deformation=True)
    speed, closing = speed_rad_s(3000), 715.3

    def solver():
        return ThermalFilm(model, VG32, Liquid(), options, RingsModel(0.0315, 0.0375))
    started, imposed = solver().balance(speed, closing)[0], solver().solve(speed)[0]
    with monkeypatch.context() as patch:
        patch.setattr(ThermalFilm, "_coarse", lambda self, speed, equilibrium: None)
        own, own_imposed = solver().balance(speed, closing)[0], solver().solve(speed)[0]
    # measured: 10 and 15 (the equilibria within 1e-7 in gap, 1e-5 K)
    assert started.thermal_iterations < own.thermal_iterations
    assert started.gap == pytest.approx(own.gap, rel=1e-5)
    np.testing.assert_allclose(started.temperature, own.temperature, atol=1e-3)
    assert started.coning_change == pytest.approx(own.coning_change, rel=1e-4)
    assert started.quasi_static_stiffness == pytest.approx(own.quasi_static_stiffness, rel=1e-3)
    assert imposed.thermal_iterations < own_imposed.thermal_iterations
    np.testing.assert_allclose(imposed.temperature, own_imposed.temperature, atol=1e-3)
    assert imposed.load == pytest.approx(own_imposed.load, rel=1e-5)
    # the coarse films fail: the fine film starts as it would without them
    solved = FilmModel._solved

    def failing(self, *arguments, **keywords):
        if self.options.radial == 8:
            raise RuntimeError("mass-conserving cavitation: no convergence (forced)")
        return solved(self, *arguments, **keywords)
    monkeypatch.setattr(FilmModel, "_solved", failing)
    fallen_back = solver().balance(speed, closing)[0]
    assert fallen_back.thermal_iterations == own.thermal_iterations
    assert fallen_back.gap == pytest.approx(own.gap, rel=1e-9)


def test_quasi_static_stiffness_from_an_extrapolated_start(coned_balance_at_3000):
    """The second imposed-gap equilibrium of the central difference starts from the first's
    temperature and separation extrapolated through the converged film's: the same k_qs as
    both started from the converged film (ThermalFilm.solve), to the temperature tolerance's
    effect (1e-4 K moves W by ~1e-6, over a 1 % gap step: ~1e-4)."""
    solver, speed, closing, film, _ = coned_balance_at_3000
    step = 1e-2
    loads = [solver.solve(speed, film.gap * (1.0 + sign * step), warm=film)[0].load
             for sign in (1.0, -1.0)]
    central = (loads[1] - loads[0]) / (2.0 * step * film.gap)
    assert abs(film.stiffness - central) > 0.02 * film.stiffness  # a real thermal part
    assert film.quasi_static_stiffness == pytest.approx(central, rel=1e-3)


def test_a_balanced_seal_that_cannot_shed_its_heat_is_a_thermal_runaway():
    model = FilmModel(DEFAULT_FACE, Fluid(0.03), PRESSURES, MeshOptions(4, 48), GW)
    film = ThermalFilm(model, VG32, Liquid(), ThermalOptions("global", conductance=0.05))
    with pytest.raises(NoEquilibrium) as error:
        film.balance(speed_rad_s(3000), 715.3)
    assert error.value.remedy == "thermal"
    assert "conductance" in str(error.value) and "\n" not in str(error.value)


def test_a_map_speed_extrapolated_from_the_last_two_is_the_cold_equilibrium(
        coned_balance_at_3000):
    """From the third speed of a map on, the iteration starts from the last two speeds'
    equilibria extrapolated in speed (``ThermalFilm._predicted``): a start nearer the
    equilibrium than the last speed's own, and the same equilibrium as from cold (gap, face
    temperature, quasi-static stiffness, to the iteration's tolerances)."""
    _, _, closing, _, _ = coned_balance_at_3000
    model = FilmModel(DEFAULT_FACE, Fluid(0.03), PRESSURES, MeshOptions(4, 48), GW)
    options = replace(FIXED_CONVECTION, deformation=True)
    rings = RingsModel(0.0315, 0.0375)
    solver = ThermalFilm(model, VG32, Liquid(), options, rings)
    speeds = [speed_rad_s(rpm) for rpm in (2900, 2950, 3000)]
    film = None
    for speed in speeds[:2]:
        film, _ = solver.balance(speed, closing, warm=film)
    start = solver._predicted(speeds[2], film)
    mapped, _ = solver.balance(speeds[2], closing, warm=film)
    cold, _ = ThermalFilm(model, VG32, Liquid(), options, rings).balance(speeds[2], closing)
    assert mapped.gap == pytest.approx(cold.gap, rel=1e-5)
    np.testing.assert_allclose(mapped.temperature, cold.temperature, atol=1e-3)
    assert mapped.quasi_static_stiffness == pytest.approx(cold.quasi_static_stiffness, rel=1e-3)
    # the extrapolated start is nearer than the last speed's (a 50 r/min step: ~1.5 K of rise),
    # compared at the films' node radii (every other of the thermal radii)
    def at_nodes(result):
        return solver._radial(result, result.temperature)[::2]
    converged, last = at_nodes(mapped), at_nodes(film)
    assert np.max(np.abs(last - converged)) > 0.3
    assert (np.max(np.abs(start.temperature[::2] - converged))
            < 0.1 * np.max(np.abs(last - converged)))
    assert abs(start.gap - mapped.gap) < 0.1 * abs(film.gap - mapped.gap)


def test_the_full_balance_takes_over_an_iteration_that_does_not_balance(monkeypatch,
                                                                         coned_balance_at_3000):
    """The safeguard of the coupled iteration (``COUPLED_STEPS`` films without a balanced one,
    then the bracketed balance): forced after every unbalanced film, the same equilibrium."""
    solver, speed, closing, film, _ = coned_balance_at_3000
    monkeypatch.setattr("fem.thermal.iteration.COUPLED_STEPS", 0)
    guarded, _ = ThermalFilm(solver.model, VG32, Liquid(), solver.options,
                             solver.rings).balance(speed, closing)
    assert guarded.gap == pytest.approx(film.gap, rel=1e-5)
    np.testing.assert_allclose(guarded.temperature, film.temperature, atol=1e-3)
    assert guarded.balance_iterations > film.balance_iterations  # the full balances were run


def test_an_imposed_gap_iteration_ends_on_its_loads_remaining_change():
    """``_ImposedGap.load_settled`` on a load linear in the mean temperature, W = a + b T̄: the
    secant of two films is b, and an iteration accepted at a step's mean temperature change
    small enough takes the load of where that step goes, a + b T̄_next, exactly."""
    from fem.thermal.iteration import _ImposedGap

    a, b = 700.0, -3.0
    imposed = _ImposedGap(100.0, 2e-6, load_tolerance=0.05)
    imposed.loads.append(a + b * 350.0)
    assert not imposed.load_settled(350.0, 349.0)   # no secant yet
    imposed.loads.append(a + b * 349.0)
    assert not imposed.load_settled(349.0, 348.9)   # 0.3 N still to go
    assert imposed.slope == pytest.approx(b, rel=1e-12)
    imposed.loads.append(a + b * 348.9)
    assert imposed.load_settled(348.9, 348.89)      # 0.03 N
    assert imposed.loads[-1] == pytest.approx(a + b * 348.89, rel=1e-14)
    # a secant over mean temperatures closer than RESOLVED_MEAN is not refitted
    close = _ImposedGap(100.0, 2e-6, load_tolerance=0.05, slope=-2.0)
    close.loads += [a + b * 350.0, a + b * 350.0 + 1e-6]
    close.load_settled(350.0, 350.0)
    close.load_settled(350.0 + 1e-5, 350.0 + 1e-5)
    assert close.slope == -2.0


def test_the_thermal_coning_adds_to_the_models_own_gap_change():
    """A model with a gap change of its own (a coning β' (r − r_i)) keeps it under the rings'
    separation: the same thermal equilibrium as the face of coning β + β' (before, the
    separation replaced the model's change)."""
    extra = 0.5e-4
    options = replace(FIXED_CONVECTION, deformation=True)
    rings = RingsModel(0.0315, 0.0375)
    changed = FilmModel(DEFAULT_FACE, Fluid(0.03), PRESSURES, MeshOptions(4, 48),
                        GW).with_gap_change(lambda x, y: extra * (np.hypot(x, y) - 0.0315))
    coned = FilmModel(replace(DEFAULT_FACE, coning=DEFAULT_FACE.coning + extra), Fluid(0.03),
                      PRESSURES, MeshOptions(4, 48), GW)
    speed, closing = speed_rad_s(3000), 715.3
    one, _ = ThermalFilm(changed, VG32, Liquid(), options, rings).balance(speed, closing)
    two, _ = ThermalFilm(coned, VG32, Liquid(), options, rings).balance(speed, closing)
    assert abs(one.coning_change) > 1e-5
    for name in ("gap", "temperature_max", "coning_change", "minimum_gap", "heat_generated"):
        assert getattr(one, name) == pytest.approx(getattr(two, name), rel=1e-5), name


def test_an_iteration_that_does_not_settle_is_told_apart_from_a_runaway(monkeypatch):
    # two thermal steps cannot settle a seal that has an equilibrium: a numerical failure,
    # reported as one (no remedy, no seal key to change), not as "thermal runaway"
    from fem.thermal import iteration

    monkeypatch.setattr(iteration, "MAX_THERMAL_ITERATIONS", 2)
    model = flat_film(mesh=MeshOptions(2, 24, 2))
    film = ThermalFilm(model, VG32, Liquid(), ThermalOptions("global", conductance=50.0))
    with pytest.raises(NoEquilibrium) as error:
        film.solve(speed_rad_s(3000))
    assert error.value.remedy is None
    assert "did not converge in 2 iterations" in str(error.value)
    assert "runaway" not in str(error.value).replace("not a thermal runaway", "")
    monkeypatch.setattr(iteration, "MAX_THERMAL_ITERATIONS", 60)
    film.solve(speed_rad_s(3000))  # and it has one


def test_the_stationary_ring_is_cooled_by_the_liquid_the_rotor_swirls_past_it():
    # Becker's correlation on the stationary ring at the swirl's fraction of the shaft speed
    from fem import becker_convection

    model = flat_film(mesh=MeshOptions(2, 24, 2))
    rings = RingsModel(0.0315, 0.0375)
    liquid, speed = Liquid(), speed_rad_s(3000)
    half = ThermalFilm(model, VG32, liquid, ThermalOptions("rings"), rings).convection(speed)
    full = ThermalFilm(model, VG32, liquid, ThermalOptions("rings", convection_stationary_swirl=1.0),
                       rings).convection(speed)
    oil = dict(kinematic_viscosity=float(VG32(313.15)) / liquid.density, density=liquid.density,
               specific_heat=liquid.specific_heat, thermal_conductivity=liquid.thermal_conductivity)
    diameter = 2 * rings.sections["stationary"].outer_radius
    assert half[1] == pytest.approx(becker_convection(0.5 * speed, diameter, **oil), rel=1e-12)
    assert full[1] == pytest.approx(becker_convection(speed, diameter, **oil), rel=1e-12)
    assert half[0] == full[0]                 # the rotating ring keeps the full speed
    assert full[1] / half[1] == pytest.approx(0.5 ** (-2 / 3), rel=0.05)   # ~1.6x: the notes'


@pytest.mark.parametrize("swirl", [-0.1, 1.5, float("nan")])
def test_a_swirl_outside_zero_to_one_is_refused(swirl):
    with pytest.raises(ParameterError) as error:
        ThermalOptions("rings", convection_stationary_swirl=swirl)
    assert error.value.parameter == "convection_stationary_swirl"


def test_the_film_says_which_convection_it_was_cooled_by():
    model = flat_film(mesh=MeshOptions(2, 24, 2))
    rings = RingsModel(0.0315, 0.0375)
    thermal = ThermalFilm(model, VG32, Liquid(), ThermalOptions("rings"), rings)
    speed = speed_rad_s(1600)
    film, _ = thermal.solve(speed)
    assert (film.convection_rotating, film.convection_stationary) == thermal.convection(speed)
    assert film.convection_stationary < film.convection_rotating     # the swirl, not the rotor
    glob, _ = ThermalFilm(model, VG32, Liquid(), ThermalOptions("global", conductance=5.0)).solve(
        speed)
    assert np.isnan(glob.convection_rotating) and np.isnan(glob.convection_stationary)
