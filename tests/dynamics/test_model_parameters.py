"""Seal parameters (Table 4 reading, config keys, bad input) and the ring torsion stiffness."""

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from dynamics.parameters import PRESETS, TABLE_4, SealParameters, paper_parameters
from dynamics.shaft import ShaftParameters, paper_shaft
from dynamics.torsion import (PAPER_RING_TORSIONAL_STIFFNESS, RingGeometry, paper_ring,
                              ring_torsional_stiffness)

CONFIG = yaml.safe_load((Path(__file__).parents[2] / "config" / "config.yaml").read_text())


def test_config_keys_build_the_parameter_classes():
    dynamics = CONFIG["dynamics"]
    params = SealParameters(**dynamics["parameters"], preset=dynamics["preset"],
                            damping_ratio=dynamics["damping_ratio"])
    assert params.preset == "paper" and params.damping_ratio == 0.02
    assert ShaftParameters(**CONFIG["shaft"]) == paper_shaft()


def test_default_config_holds_the_table_4_reading():
    dynamics = CONFIG["dynamics"]
    from_config = SealParameters(**dynamics["parameters"])
    # the damping ratio is no Table 4 value: the dataclass default (the schema's) stays
    assert from_config == paper_parameters(damping_ratio=from_config.damping_ratio)


def test_paper_parameters_are_the_printed_values():
    p = paper_parameters()
    assert (p.mass_stationary_ring, p.mass_rotating_ring, p.mass_shaft) == (7.92, 2.4, 4.34)
    assert (p.inertia_rotating_ring, p.inertia_shaft) == (0.0154, 0.0141)
    assert (p.k_theta1, p.k_theta2, p.k_theta12) == (6.67e8, 1.08e8, 4.47e8)
    assert (p.k_ey2, p.k_ey3, p.k_ey4, p.k_ty3, p.k_nx2) == (5.8e8, 6.8e8, 6.4e8, 4.6e7, 5.6e6)
    assert p.preset == "paper" and p.damping_ratio == 0.0


def test_table_4_marks_exactly_the_two_ambiguous_values_with_their_alternatives():
    ambiguous = {row.symbol: row for row in TABLE_4 if row.status == "ambiguous"}
    assert set(ambiguous) == {"k_nx4", "k_ex2"}
    assert "2.663e7" in ambiguous["k_nx4"].note and "8.38e6" in ambiguous["k_ex2"].note
    fields = {f.name for f in dataclasses.fields(SealParameters)} - {"preset", "damping_ratio"}
    assert fields <= {row.symbol for row in TABLE_4}


def _with(**change):
    return dataclasses.replace(paper_parameters(), **change)


@pytest.mark.parametrize("field, value, word", [
    ("k_ey2", -5.8e8, "non-negative"),
    ("k_theta12", float("inf"), "finite"),
    ("k_nx4", float("nan"), "finite"),
    ("mass_shaft", 0.0, "positive"),
    ("inertia_rotating_ring", -0.0154, "positive"),
    ("mass_rotating_ring", "heavy", "number"),
    ("damping_ratio", -0.01, "non-negative"),
    ("k_nx2", True, "number"),
])
def test_bad_parameters_are_rejected_naming_field_and_value(field, value, word):
    with pytest.raises(ValueError) as error:
        _with(**{field: value})
    message = str(error.value)
    assert field in message and repr(value) in message and word in message


def test_unknown_preset_is_rejected():
    with pytest.raises(ValueError, match=r"preset.*'bolted'"):
        _with(preset="bolted")


def test_zero_stiffness_switches_a_spring_off_and_numbers_are_coerced():
    params = _with(k_ex2=0, k_nx2=5600000)
    assert params.k_ex2 == 0.0 and isinstance(params.k_nx2, float)
    assert set(PRESETS) == {"paper", "seated"}


def test_ring_torsion_stiffness_matches_the_hand_value():
    # J_p = pi/32 (0.080^4 - 0.063^4) = pi/32 (4.096e-5 - 1.575296e-5) = 2.474695e-6 m^4;
    # k = 5e9 Pa * 2.474695e-6 m^4 / 0.03 m = 4.12449e5 N m/rad
    assert ring_torsional_stiffness(paper_ring()) == pytest.approx(4.12449e5, rel=1e-5)
    assert PAPER_RING_TORSIONAL_STIFFNESS / ring_torsional_stiffness(paper_ring()) > 1000


def test_thin_ring_approaches_the_thin_walled_tube_formula():
    # J_p -> 2 pi r_m^3 t, with relative error (t / 2 r_m)^2 / ... = O(1e-4) for t / r_m = 0.02
    ring = RingGeometry(outer_diameter=0.100, inner_diameter=0.098, length=0.05, shear_modulus=8e10)
    r_m, t = 0.0495, 0.001
    thin = 8e10 * 2 * math.pi * r_m**3 * t / 0.05
    assert ring_torsional_stiffness(ring) == pytest.approx(thin, rel=2e-4)
    solid = RingGeometry(0.02, 0.0, 0.1, 8e10)
    assert ring_torsional_stiffness(solid) == pytest.approx(8e10 * math.pi * 0.02**4 / 32 / 0.1)


def test_paper_table_2_twist_agrees_with_the_geometric_stiffness_not_with_k_theta1():
    table_2_stiffness = 64.43 / np.deg2rad(0.00856)     # M1 / ring torsion angle, N m/rad
    assert table_2_stiffness == pytest.approx(ring_torsional_stiffness(paper_ring()), rel=0.05)


@pytest.mark.parametrize("change, field", [
    (dict(outer_diameter=-0.08), "outer_diameter"),
    (dict(inner_diameter=0.09), "inner_diameter"),
    (dict(shear_modulus=float("nan")), "shear_modulus"),
    (dict(length=0.0), "length"),
])
def test_ring_geometry_rejects_bad_values(change, field):
    values = dict(outer_diameter=0.08, inner_diameter=0.063, length=0.03, shear_modulus=5e9)
    values.update(change)
    with pytest.raises(ValueError, match=field):
        RingGeometry(**values)
