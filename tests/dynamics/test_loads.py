"""Loads as data: construction from the config, the paper's defaults, time functions, bad input."""

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from dynamics.loads import REFERENCE_SPEED, Load, default_loads, harmonics
from dynamics.system import DOF

CONFIG = Path(__file__).resolve().parents[2] / "config" / "config.yaml"


def test_config_entries_build_loads_equal_to_the_defaults():
    entries = yaml.safe_load(CONFIG.read_text())["dynamics"]["loads"]
    loads = tuple(Load(**entry) for entry in entries)
    assert loads == default_loads()
    assert all(isinstance(load.dofs, tuple) for load in loads)


def test_default_loads_are_the_papers_table_2():
    by_name = {load.name: load for load in default_loads()}
    assert {n: (l.dofs, l.amplitude, l.order) for n, l in by_name.items()} == {
        "F1": (("y2", "z2"), 189.3, 1.0),
        "F1x": (("x2",), 189.3, 1.0),
        "F2": (("y3", "z3"), 191.6, 1.0),
        "F2x": (("x3",), 191.6, 1.0),
        "M1": (("theta1",), 64.43, 0.0),
        "M2": (("theta2",), 79.57, 0.0),
    }


def test_rotating_load_turns_from_a_to_b_at_k_times_the_speed():
    speed, order, amplitude, phase = 100.0, 2, 5.0, 0.3
    load = Load("F", ("y2", "z2"), amplitude, order, phase=phase)
    parts = harmonics([load], DOF, speed)
    # quarter turns of the force vector: at k w t + phase = 0, pi/2, pi, 3 pi/2
    time = (np.arange(4) * math.pi / 2 - phase) / (order * speed)
    force = parts.evaluate(time)
    y, z = DOF.index("y2"), DOF.index("z2")
    np.testing.assert_allclose(force[:, y], amplitude * np.array([1, 0, -1, 0]), atol=1e-12)
    np.testing.assert_allclose(force[:, z], amplitude * np.array([0, 1, 0, -1]), atol=1e-12)
    assert np.count_nonzero(force[:, [i for i in range(len(DOF)) if i not in (y, z)]]) == 0
    np.testing.assert_allclose(parts.frequency, [order * speed])


def test_negative_speed_reverses_the_rotation():
    load = Load("F", ("y3", "z3"), 2.0, 1, phase=0.4)
    speed, t = -50.0, np.linspace(0, 0.3, 7)
    force = harmonics([load], DOF, speed).evaluate(t)
    np.testing.assert_allclose(force[:, DOF.index("y3")], 2 * np.cos(speed * t + 0.4), atol=1e-14)
    np.testing.assert_allclose(force[:, DOF.index("z3")], 2 * np.sin(speed * t + 0.4), atol=1e-14)


def test_order_zero_is_a_constant_step_and_equal_frequencies_are_merged():
    loads = [Load("M", "theta1", 3.0, 0), Load("S", ("y1", "z1"), 2.0, 0, phase=math.pi / 6),
             Load("A", "x2", 1.0, 1), Load("B", "x3", 4.0, 1, phase=1.0)]
    parts = harmonics(loads, DOF, 20.0)
    expected = np.zeros(len(DOF))
    expected[DOF.index("theta1")] = 3.0
    expected[DOF.index("y1")] = 2.0 * math.cos(math.pi / 6)
    expected[DOF.index("z1")] = 2.0 * math.sin(math.pi / 6)
    np.testing.assert_allclose(parts.constant, expected, atol=1e-15)
    assert parts.frequency.tolist() == [20.0]
    t = np.array([0.01, 0.2])
    np.testing.assert_allclose(parts.evaluate(t)[:, DOF.index("x3")], 4 * np.cos(20 * t + 1.0), atol=1e-14)


def test_speed_scaling_of_the_amplitude():
    load = Load("U", ("y3", "z3"), 10.0, 1, speed_exponent=2.0)
    assert load.amplitude_at(REFERENCE_SPEED) == pytest.approx(10.0, rel=1e-15)
    assert load.amplitude_at(-2 * REFERENCE_SPEED) == pytest.approx(40.0, rel=1e-14)
    assert Load("U", "x2", 10.0, 1, speed_exponent=1.0, reference_speed=5.0).amplitude_at(15.0) == pytest.approx(30.0)
    assert REFERENCE_SPEED == pytest.approx(125.6637, rel=1e-6)  # 1200 r/min


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"dofs": ("q7",)}, "unknown coordinate 'q7'"),
        ({"dofs": ("y2", "z2", "x2")}, "one or two coordinates"),
        ({"dofs": ()}, "one or two coordinates"),
        ({"dofs": ("y2", "y2")}, "must differ"),
        ({"amplitude": math.nan}, "amplitude must be finite"),
        ({"amplitude": math.inf}, "amplitude must be finite"),
        ({"amplitude": "big"}, "amplitude must be a number"),
        ({"amplitude": "189.3"}, "amplitude must be a number"),  # text, even of a number
        ({"order": -1}, "order must be non-negative"),
        ({"phase": math.inf}, "phase must be finite"),
        ({"speed_exponent": math.nan}, "speed_exponent must be finite"),
        ({"reference_speed": 0.0}, "reference_speed must be positive"),
        ({"name": ""}, "name must be a non-empty string"),
    ],
)
def test_bad_load_input_is_named(kwargs, message):
    arguments = {"name": "F", "dofs": ("y2", "z2"), "amplitude": 1.0, "order": 1} | kwargs
    with pytest.raises(ValueError, match=message):
        Load(**arguments)


def test_load_on_a_coordinate_the_model_lacks():
    with pytest.raises(ValueError, match="'z2' is not in the model's dof"):
        harmonics([Load("F", ("y2", "z2"), 1.0, 1)], ("y2",), 10.0)


def test_negative_exponent_at_zero_speed():
    with pytest.raises(ValueError, match="speed_exponent"):
        Load("F", "x2", 1.0, 1, speed_exponent=-1.0).amplitude_at(0.0)
