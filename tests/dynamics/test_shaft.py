"""Shaft bending: the point-load formula against closed forms, the paper's eq. (7) against it, the
Hermite beam FE against superposition (round-off, and third order off the nodes), the paper's
printed matrix, and bad input."""

import math

import numpy as np
import pytest

from dynamics.shaft import (PAPER_SHAFT_STIFFNESS, ShaftParameters, beam_fe_flexibility,
                            condensed_stiffness, hermite_beam_flexibility, paper_comparison,
                            paper_shaft, point_load_deflection, shaft_flexibility, shaft_stiffness)

SHAFT = paper_shaft()
EI = 2.1e11 * math.pi * 0.057**4 / 64          # N m^2, written out independently of the class


def test_bending_rigidity_is_steel_times_solid_circle():
    assert SHAFT.bending_rigidity == pytest.approx(EI, rel=1e-14)
    assert EI == pytest.approx(1.08815e5, rel=1e-5)    # by hand: 2.1e11 * 5.18167e-7


def test_midspan_load_gives_the_textbook_central_deflection():
    # P L^3 / (48 E I) under a central load
    assert point_load_deflection(SHAFT, 0.75, 0.75) == pytest.approx(1.5**3 / (48 * EI), rel=1e-13)


def test_off_centre_load_gives_the_textbook_maximum_deflection():
    # load at a, b = L - a < a: max deflection b (L^2 - b^2)^(3/2) / (9 sqrt(3) L E I)
    # at x = sqrt((L^2 - b^2) / 3)
    length, a = 1.5, 1.0
    b = length - a
    x_max = math.sqrt((length**2 - b**2) / 3)
    expected = b * (length**2 - b**2) ** 1.5 / (9 * math.sqrt(3) * length * EI)
    assert point_load_deflection(SHAFT, a, x_max) == pytest.approx(expected, rel=1e-13)
    near = point_load_deflection(SHAFT, a, x_max + np.array([-1e-3, 1e-3]))
    assert np.all(near < expected)


def test_deflection_vanishes_at_supports_and_is_reciprocal():
    assert point_load_deflection(SHAFT, 0.4, np.array([0.0, 1.5])) == pytest.approx(0, abs=1e-20)
    # Maxwell: deflection at x from a load at a = deflection at a from a load at x
    assert point_load_deflection(SHAFT, 0.3, 1.1) == pytest.approx(
        point_load_deflection(SHAFT, 1.1, 0.3), rel=1e-13)


def test_flexibility_at_the_rings_matches_the_hand_formula():
    # a load's own point: a^2 b^2 / (3 E I L)
    flexibility = shaft_flexibility(SHAFT)
    assert flexibility[0, 0] == pytest.approx(0.2**2 * 1.3**2 / (3 * EI * 1.5), rel=1e-13)
    assert flexibility[1, 1] == pytest.approx(0.35**2 * 1.15**2 / (3 * EI * 1.5), rel=1e-13)
    assert flexibility[0, 1] == pytest.approx(flexibility[1, 0], rel=1e-14)


def test_paper_equation_7_is_the_textbook_formula_with_deflection_negative_along_the_force():
    L1, L2, L3 = 0.2, 0.15, 1.15
    L = L1 + L2 + L3
    c = 6 * EI * L
    omega_b = (-L1 * (L2 + L3) * (L**2 - L1**2 - (L2 + L3) ** 2) / c,
               -L1 * L3 * (L**2 - L1**2 - L3**2) / c)
    omega_c = (-(L2 + L3) / c * (L / (L2 + L3) * L2**3 + (L**2 - (L2 + L3) ** 2) * (L1 + L2)
                                 - (L1 + L2) ** 3),
               -L3 * (L1 + L2) * (L**2 - L3**2 - (L1 + L2) ** 2) / c)
    assert -np.array([omega_b, omega_c]) == pytest.approx(shaft_flexibility(SHAFT), rel=1e-12)


def test_stiffness_is_the_inverse_flexibility_and_positive_definite():
    stiffness = shaft_stiffness(SHAFT)
    assert stiffness @ shaft_flexibility(SHAFT) == pytest.approx(np.eye(2), abs=1e-12)
    assert np.all(np.linalg.eigvalsh(stiffness) > 0)


@pytest.mark.parametrize("elements", [3, 10, 30])
def test_beam_fe_with_nodes_at_the_rings_agrees_with_superposition(elements):
    fe = beam_fe_flexibility(SHAFT, elements)
    assert np.abs(fe / shaft_flexibility(SHAFT) - 1).max() < 1e-10


def test_beam_fe_superposes_both_ring_loads_at_an_independent_point():
    x = 0.9
    nodes = np.unique(np.concatenate([np.linspace(0, 1.5, 16), [0.2, 0.35, x]]))
    fe = hermite_beam_flexibility(SHAFT, nodes, [0.2, 0.35, x])
    forces = np.array([189.3, -191.6, 0.0])      # N at the two rings, none at x
    expected = (189.3 * point_load_deflection(SHAFT, 0.2, x)
                - 191.6 * point_load_deflection(SHAFT, 0.35, x))
    assert (fe @ forces)[2] == pytest.approx(expected, rel=1e-10)


def test_beam_fe_without_nodes_at_the_rings_converges_at_third_order():
    # Loads between nodes: the point-load kink falls inside an element. n = 10 * 2^k puts both
    # rings at the same relative place (1/3 or 2/3) of their element on every mesh.
    exact = np.diag(shaft_flexibility(SHAFT))
    sizes, errors = [], []
    for k in range(4):
        n = 10 * 2**k
        fe = hermite_beam_flexibility(SHAFT, np.linspace(0, 1.5, n + 1), SHAFT.ring_positions)
        sizes.append(1.5 / n)
        errors.append(np.abs(np.diag(fe) / exact - 1).max())
    slope = np.polyfit(np.log(sizes), np.log(errors), 1)[0]
    assert slope == pytest.approx(3.0, abs=0.05)
    assert errors[-1] < 1e-5


def test_condensed_stiffness_is_one_over_the_rotating_ring_flexibility():
    assert condensed_stiffness(shaft_stiffness(SHAFT)) == pytest.approx(
        1 / shaft_flexibility(SHAFT)[1, 1], rel=1e-12)


@pytest.mark.parametrize("matrix, word", [
    (PAPER_SHAFT_STIFFNESS, "positive definite"),
    ([[1e8, -9e7], [-8e7, 6e7]], "symmetric"),
    ([[1e8]], "2x2"),
    ([[np.nan, 0], [0, 1]], "finite"),
])
def test_condensed_stiffness_rejects_unphysical_matrices(matrix, word):
    with pytest.raises(ValueError, match=f"shaft_stiffness.*{word}"):
        condensed_stiffness(matrix)


def test_paper_matrix_is_not_ours_for_any_youngs_modulus():
    comparison = paper_comparison(SHAFT)
    assert np.all(comparison.paper_eigenvalues < 0)           # negative definite as printed
    assert np.all(comparison.ours_eigenvalues > 0)
    assert comparison.sign_flip_residual > 0.1                # the shape itself differs


def test_reproducing_reading_rebuilds_minus_the_paper_matrix():
    comparison = paper_comparison(SHAFT)
    first, second = comparison.reproducing_positions
    reading = ShaftParameters(diameter=0.057, length=1.5,
                              youngs_modulus=comparison.reproducing_youngs_modulus,
                              stationary_ring_position=first, rotating_ring_position=second)
    assert shaft_stiffness(reading) == pytest.approx(-PAPER_SHAFT_STIFFNESS, rel=1e-8)
    assert comparison.reproducing_residual < 1e-10
    assert (first, second) != pytest.approx((0.2, 0.35), abs=0.1)   # not Table 1's positions
    rows = comparison.to_table()
    assert rows[0] == {"quantity": "K11", "ours": comparison.ours[0, 0], "paper": -6.1078e9,
                       "unit": "N/m"}


@pytest.mark.parametrize("field, value, word", [
    ("diameter", -0.057, "positive"),
    ("youngs_modulus", float("nan"), "finite"),
    ("length", 0.0, "positive"),
    ("rotating_ring_position", 1.5, "between the supports"),
    ("stationary_ring_position", "0.2 m", "number"),
])
def test_shaft_parameters_reject_bad_values(field, value, word):
    values = dict(diameter=0.057, length=1.5, youngs_modulus=2.1e11,
                  stationary_ring_position=0.2, rotating_ring_position=0.35)
    values[field] = value
    with pytest.raises(ValueError, match=field) as error:
        ShaftParameters(**values)
    assert word in str(error.value) and repr(value) in str(error.value)


def test_shaft_parameters_reject_coincident_rings():
    with pytest.raises(ValueError, match="stationary_ring_position and rotating_ring_position"):
        ShaftParameters(0.057, 1.5, 2.1e11, 0.3, 0.3)


@pytest.mark.parametrize("elements", [2, 3.5, True])
def test_beam_fe_rejects_bad_element_counts(elements):
    with pytest.raises(ValueError, match=f"elements.*{elements!r}"):
        beam_fe_flexibility(SHAFT, elements)


def test_hermite_beam_rejects_a_mesh_that_misses_a_support():
    with pytest.raises(ValueError, match="nodes must span"):
        hermite_beam_flexibility(SHAFT, np.linspace(0, 1.4, 8), [0.2])
