"""Becker's rotating-cylinder convection: the physics notes' number and its scaling."""

import math

import pytest

from fem import ParameterError, becker_convection
from sealio.speeds import speed_rad_s

# 40 °C ISO VG 32 (physics.md section 5)
OIL = {"kinematic_viscosity": 3.2e-5, "density": 870.0, "specific_heat": 1950.0,
       "thermal_conductivity": 0.13}
SPEED = speed_rad_s(3000)


def test_rotating_ring_in_vg32_at_3000_rpm_is_about_1_6_kw():
    # physics.md: h_c ≈ 1.6 kW/(m² K) for the 80 mm rotating ring; by hand: Re = 31 416,
    # Pr = 417.6, Nu = 0.133 · 995.6 · 7.474 = 989.7, h = Nu k_f / D = 1608 W/(m² K)
    assert becker_convection(SPEED, 0.080, **OIL) == pytest.approx(1608.3, rel=1e-3)


def test_scaling_with_speed_diameter_and_direction():
    h = becker_convection(SPEED, 0.080, **OIL)
    assert becker_convection(8 * SPEED, 0.080, **OIL) == pytest.approx(4 * h, rel=1e-12)
    assert becker_convection(SPEED, 8 * 0.080, **OIL) == pytest.approx(2 * h, rel=1e-12)
    assert becker_convection(-SPEED, 0.080, **OIL) == h
    assert becker_convection(0.0, 0.080, **OIL) == 0.0


@pytest.mark.parametrize("name, value", [
    ("speed", math.inf), ("diameter", 0.0), ("kinematic_viscosity", -1e-5), ("density", 0.0),
    ("specific_heat", math.nan), ("thermal_conductivity", -0.1)])
def test_bad_inputs_name_the_argument(name, value):
    arguments = {"speed": SPEED, "diameter": 0.080, **OIL, name: value}
    with pytest.raises(ParameterError) as error:
        becker_convection(**arguments)
    assert error.value.parameter == name
