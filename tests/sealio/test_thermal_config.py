"""The thermal keys (fluid.viscosity_law and the liquid, thermal.*, rings.*): what they build,
their errors, and that the isothermal film with the constant law is today's film exactly."""

import copy
import math
from dataclasses import fields

import numpy as np
import pytest
import yaml

from fem import FilmResult
from fem.liquid import VogelViscosity, WaltherViscosity
from sealio import stages
from sealio.config import validate_config
from sealio.errors import ConfigError
from sealio.inputs import fluid_inputs, thermal_inputs
from samples import SCHEMA, small_config
from sealio.speeds import speed_rad_s

MINIMAL = """
speeds_rpm: [800]
face: {inner_radius: 0.0315, outer_radius: 0.0375, film_thickness: 3.43e-6}
fluid: {viscosity: 0.03}
pressure: {inner: 1e5, outer: 5.0e5}
"""


def config(**sections):
    cfg = yaml.safe_load(MINIMAL)
    for section, values in sections.items():
        cfg.setdefault(section, {}).update(copy.deepcopy(values))
    return validate_config(cfg, SCHEMA)


def test_defaults_are_isothermal_with_the_constant_law():
    inputs = thermal_inputs(config())
    assert inputs.options.model == "isothermal"
    assert inputs.law(350.0) == 0.03
    assert inputs.rotating.outer_radius == 0.040 and inputs.stationary.conductivity == 120.0


def test_walther_and_vogel_are_built_and_set_the_isothermal_viscosity():
    cfg = config(fluid={"viscosity_law": "walther"})
    law = thermal_inputs(cfg).law
    assert isinstance(law, WaltherViscosity) and law.density == 870.0
    assert fluid_inputs(cfg).viscosity == pytest.approx(870.0 * 3.2e-5, rel=1e-12)
    cfg = config(fluid={"viscosity_law": "vogel"}, thermal={"sealed_temperature": 350.0})
    assert isinstance(thermal_inputs(cfg).law, VogelViscosity)
    assert fluid_inputs(cfg).viscosity == pytest.approx(
        6.48e-5 * math.exp(842.6 / (350.0 - 173.8)), rel=1e-12)


@pytest.mark.parametrize("sections, key", [
    ({"fluid": {"viscosity_law": "walther", "walther": {"kinematic_viscosity_100C": 4e-5}}},
     "fluid.walther.kinematic_viscosity_100C"),
    ({"fluid": {"viscosity_law": "vogel", "vogel": {"c": 400.0}}}, "fluid.vogel.c"),
    ({"fluid": {"viscosity_law": "viscous"}}, "fluid.viscosity_law"),
    ({"fluid": {"density": -870.0}}, "fluid.density"),
    ({"fluid": {"thermal_conductivity": -0.13}}, "fluid.thermal_conductivity"),
    ({"rings": {"rotating": {"conductivity": -10.0}}}, "rings.rotating.conductivity"),
    ({"rings": {"stationary": {"conductivity": 0.0}}}, "rings.stationary.conductivity"),
    ({"rings": {"rotating": {"inner_radius": 0.033}}}, "rings.rotating.inner_radius"),
    ({"rings": {"stationary": {"outer_radius": 0.036}}}, "rings.stationary.outer_radius"),
    ({"rings": {"rotating": {"poisson_ratio": 0.7}}}, "rings.rotating.poisson_ratio"),
    ({"thermal": {"conductance": -2.0}}, "thermal.conductance"),
    ({"thermal": {"convection": {"rotating": -5.0}}}, "thermal.convection.rotating"),
    ({"thermal": {"model": "global", "deformation": True}}, "thermal.deformation"),
    ({"thermal": {"model": "adiabatic"}}, "thermal.model"),
])
def test_bad_thermal_input_names_the_key(sections, key):
    with pytest.raises(ConfigError) as error:
        config(**sections)
    assert error.value.key == key, str(error.value)
    assert str(error.value).startswith(f"config key {key} = ")
    assert "\n" not in str(error.value)


@pytest.mark.parametrize("gap", ["balanced", "imposed"])
def test_isothermal_constant_law_reproduces_the_film_exactly(gap):
    """thermal.model: isothermal with viscosity_law: constant is the film of FilmModel alone,
    field by field and bit for bit; the thermal fields then say T_s, mu and no leakage heat."""
    cfg = small_config()
    cfg["operating"]["gap"] = gap
    cfg["thermal"].update(model="isothermal", deformation=False)
    cfg["fluid"]["viscosity_law"] = "constant"
    # smooth faces: the heat is then the friction power to the pressure work (with flow factors
    # Patir & Cheng's phi_fp on the torque and phi_p on the pressure flow's heat differ)
    cfg["roughness"]["model"] = "smooth"
    model = stages.film_model(cfg)
    film = stages.film_at(cfg, model, 1600)
    speed = speed_rad_s(1600)
    inputs = stages.film_inputs(cfg)
    alone = (model.balance(speed, inputs.closing_force, impedance=inputs.impedance)
             if gap == "balanced" else model.solve(speed, closing_force=inputs.closing_force,
                                                   impedance=inputs.impedance))
    thermal = {"temperature", "viscosity", "temperature_max", "temperature_mean",
               "heat_generated", "heat_leakage", "timings"}
    for field in fields(FilmResult):
        if field.name not in thermal:
            np.testing.assert_array_equal(getattr(film, field.name), getattr(alone, field.name),
                                          err_msg=field.name)
    np.testing.assert_array_equal(film.temperature, 313.15)
    np.testing.assert_array_equal(film.viscosity, 0.03)
    assert film.heat_leakage == 0.0
    assert film.heat_generated == pytest.approx(film.friction_power, rel=1e-3)


def test_the_rings_are_cooled_on_the_side_the_sealed_liquid_wets():
    from sealio.inputs import rings_model

    cfg = small_config()
    assert rings_model(cfg).wetted_side == "outer"           # 5 bar outside, 1 bar at the bore
    bore = small_config()
    bore["pressure"].update(inner=5.0e5, outer=1.0e5)
    assert rings_model(bore).wetted_side == "inner"
