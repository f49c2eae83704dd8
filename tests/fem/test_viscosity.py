"""The viscosity-temperature laws (fem.liquid): Walther / ASTM D341 through an oil datasheet,
Vogel, constant; their ranges and their bad input."""

import math

import numpy as np
import pytest

from fem import ParameterError
from fem.liquid import ConstantViscosity, VogelViscosity, WaltherViscosity

VG32 = WaltherViscosity(kinematic_viscosity_40C=3.2e-5, kinematic_viscosity_100C=5.4e-6,
                        density=870.0)


def test_walther_reproduces_both_datasheet_points_to_round_off():
    assert VG32.kinematic(313.15) == pytest.approx(3.2e-5, rel=1e-13)
    assert VG32.kinematic(373.15) == pytest.approx(5.4e-6, rel=1e-13)
    assert VG32(313.15) == pytest.approx(870.0 * 3.2e-5, rel=1e-13)


def test_walther_between_the_points_against_the_hand_computed_vg32_values():
    # physics.md section 5, from log10 log10(nu + 0.7) = A - B log10 T by hand: 0.0132 and
    # 0.0074 Pa s at 60 and 80 degC (3 digits)
    assert VG32(333.15) == pytest.approx(0.0132, rel=5e-3)
    assert VG32(353.15) == pytest.approx(0.0074, rel=5e-3)


@pytest.mark.parametrize("law", [VG32, VogelViscosity(6.48e-5, 842.6, 173.8)])
def test_viscosity_is_positive_and_falls_monotonically_over_its_range(law):
    low, high = law.temperature_range
    temperatures = np.linspace(max(low, 250.0), min(high, 450.0), 400)
    mu = law(temperatures)
    assert np.all(mu > 0.0)
    assert np.all(np.diff(mu) < 0.0)
    assert np.all(law.slope(temperatures) < 0.0)


@pytest.mark.parametrize("law", [VG32, VogelViscosity(6.48e-5, 842.6, 173.8)])
def test_slope_against_a_central_difference(law):
    temperatures = np.array([300.0, 340.0, 390.0])
    step = 1e-3
    difference = (law(temperatures + step) - law(temperatures - step)) / (2 * step)
    np.testing.assert_allclose(law.slope(temperatures), difference, rtol=1e-7)


def test_vogel_against_its_formula_and_the_oil_fit():
    law = VogelViscosity(6.48e-5, 842.6, 173.8)
    assert law(350.0) == pytest.approx(6.48e-5 * math.exp(842.6 / (350.0 - 173.8)), rel=1e-14)
    # the physics.md oil fit is close to VG 32 at 40 degC (2 %)
    assert law(313.15) == pytest.approx(VG32(313.15), rel=2e-2)


def test_constant_law_is_constant():
    law = ConstantViscosity(0.03)
    np.testing.assert_array_equal(law(np.array([280.0, 400.0])), [0.03, 0.03])
    assert law.out_of_range([1.0, 1e4]) is None


def test_a_temperature_outside_the_range_is_reported():
    low, high = VG32.temperature_range
    assert VG32.kinematic(high) == pytest.approx(2e-6, rel=1e-12)  # nu = 2 mm^2/s there
    assert VG32.out_of_range([320.0, high - 1.0]) is None
    note = VG32.out_of_range([320.0, high + 5.0])
    assert "walther" in note and "extrapolated" in note


@pytest.mark.parametrize("arguments, parameter", [
    ((5.4e-6, 3.2e-5, 870.0), "kinematic_viscosity_100C"),   # nu100 >= nu40
    ((3.2e-5, 3.2e-5, 870.0), "kinematic_viscosity_100C"),
    ((-3.2e-5, 5.4e-6, 870.0), "kinematic_viscosity_40C"),
    ((3.2e-5, 2e-7, 870.0), "kinematic_viscosity_100C"),      # below the D341 form's reach
    ((3.2e-5, 5.4e-6, 0.0), "density"),
])
def test_walther_bad_input_names_the_field(arguments, parameter):
    with pytest.raises(ParameterError) as error:
        WaltherViscosity(*arguments)
    assert error.value.parameter == parameter
    assert parameter in str(error.value)


@pytest.mark.parametrize("arguments, parameter", [
    ((0.0, 842.6, 173.8), "a"), ((6.48e-5, -1.0, 173.8), "b"), ((6.48e-5, 842.6, -5.0), "c"),
    ((6.48e-5, 842.6, math.nan), "c")])
def test_vogel_bad_input_names_the_field(arguments, parameter):
    with pytest.raises(ParameterError) as error:
        VogelViscosity(*arguments)
    assert error.value.parameter == parameter


def test_vogel_refuses_a_temperature_at_or_below_c():
    with pytest.raises(ParameterError, match="T > c"):
        VogelViscosity(6.48e-5, 842.6, 173.8)(np.array([300.0, 173.8]))
