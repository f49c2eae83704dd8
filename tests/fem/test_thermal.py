"""The thermal film (fem.thermal): the heat the film makes, its transfer to the heat path, the
leakage's share, the fixed point with the global conductance, and its errors."""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from fem import (AsperityContact, BoundaryPressures, FaceGeometry, FilmModel, Fluid, MeshOptions,
                 NoEquilibrium, ParameterError)
from fem.contact import contact_pressure
from fem.thermal import (Anderson, GlobalConductance, Liquid, ThermalFilm, ThermalOptions,
                         film_heat, hat_loads, leakage_sink, strip_mean)
from fem.viscosity import WaltherViscosity

VG32 = WaltherViscosity(3.2e-5, 5.4e-6, 870.0)
PRESSURES = BoundaryPressures(1.0e5, 5.0e5)
SEALED = 313.15


def flat_film(gap=2.5e-6, mesh=MeshOptions(6, 48, 2)):
    face = FaceGeometry(0.0315, 0.0375, gap)
    return FilmModel(face, Fluid(VG32(SEALED), cavitation_pressure=None), PRESSURES, mesh)


def test_global_on_flat_faces_against_the_scalar_heat_balance():
    """P(T) = mu(T) w^2 pi (r_o^4 - r_i^4)/(2h) + (p_o - p_i) Q(T) = (H + rho c_p Q) (T - T_s),
    Q = pi (p_o - p_i) h^3 / (6 mu ln(r_o/r_i)): the root by brentq."""
    gap, speed, conductance, liquid = 2.5e-6, 2 * math.pi * 3000 / 60, 15.0, Liquid()
    ri, ro, dp = 0.0315, 0.0375, PRESSURES.outer - PRESSURES.inner

    def imbalance(t):
        mu = VG32(t)
        flow = math.pi * dp * gap ** 3 / (6 * mu * math.log(ro / ri))
        heat = mu * speed ** 2 * math.pi * (ro ** 4 - ri ** 4) / (2 * gap) + dp * flow
        return heat - (conductance + liquid.heat_capacity * flow) * (t - SEALED)

    exact = brentq(imbalance, SEALED, SEALED + 300.0, xtol=1e-10)
    model = flat_film(gap)
    path = GlobalConductance(ri, ro, conductance, SEALED)
    film, state = ThermalFilm(model, VG32, liquid, ThermalOptions("global", conductance=15.0),
                              path).solve(speed)
    assert exact - SEALED == pytest.approx(60.0, abs=30.0)   # a real rise, not a trivial one
    # the curved P2 face integrates r^2 to about 1e-6; the iteration stops within 1e-4 K
    assert state.temperature_max == pytest.approx(exact, abs=2e-3)
    np.testing.assert_allclose(state.temperature, exact, atol=2e-3)
    np.testing.assert_allclose(state.viscosity, VG32(state.temperature), rtol=1e-12)
    # energy: made = into the rings + carried by the leakage
    into_rings = conductance * (state.temperature_max - SEALED)
    assert state.heat_generated == pytest.approx(into_rings + state.heat_leakage, rel=1e-8)
    assert state.heat_leakage == pytest.approx(
        liquid.heat_capacity * film.leakage_inner * (state.temperature_max - SEALED), rel=1e-6)


def test_film_heat_equals_friction_power_plus_the_pressure_work_discretely():
    """On the Reynolds film (cavitating, p_cav = 0) int Phi dA = w T + p_o Q_o - p_i Q_i to
    round-off; the pressure work is ~1e-3 of the heat, so the identity sees it."""
    face = FaceGeometry(0.0315, 0.0375, 2.0e-6, coning=1.5e-4, waviness_amplitude=0.5e-6,
                        waviness_count=3)
    model = FilmModel(face, Fluid(0.03, 0.0, "reynolds"), PRESSURES, MeshOptions(4, 48, 2))
    speed = 2 * math.pi * 1600 / 60
    film = model.solve(speed)
    heat = film_heat(model, film)
    viscous_torque = film.friction_torque_couette + film.friction_torque_pressure
    work = PRESSURES.outer * film.leakage_outer - PRESSURES.inner * film.leakage_inner
    assert abs(work) > 1e-6 * heat.total
    assert heat.couette + heat.poiseuille == pytest.approx(speed * viscous_torque + work,
                                                           rel=1e-11)
    assert heat.contact == 0.0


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


def test_anderson_converges_where_plain_picard_cycles():
    # g(x) = 3 - 2x: Picard x -> g(x) cycles away from x* = 1 (|g'| = 2)
    x, accelerate = np.array([0.0]), Anderson()
    for _ in range(10):
        residual = (3.0 - 2.0 * x) - x
        if abs(residual[0]) < 1e-12:
            break
        x = accelerate.step(x, residual)
    assert x[0] == pytest.approx(1.0, abs=1e-12)


def test_a_seal_that_cannot_shed_its_heat_is_a_thermal_runaway():
    model = flat_film(mesh=MeshOptions(2, 24, 2))
    path = GlobalConductance(0.0315, 0.0375, 0.05, SEALED)
    film = ThermalFilm(model, VG32, Liquid(), ThermalOptions("global", conductance=0.05), path)
    with pytest.raises(NoEquilibrium) as error:
        film.solve(2 * math.pi * 3000 / 60)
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
