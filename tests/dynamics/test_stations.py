"""The shaft's two stations: k_ey2 at the stationary-ring station, the massless station condensed
exactly (statics and dynamics), the entries by hand, the earlier one-station reading beside it."""

import numpy as np
import pytest
import scipy.linalg

from dynamics import (DOF, build_model, natural_modes, paper_parameters, paper_shaft,
                      shaft_station_comparison, shaft_stiffness)
from dynamics.model import mass_matrix
from dynamics.network import STATION_COORDINATES, seal_springs, stiffness_matrix
from dynamics.parameters import PRESETS
from dynamics.shaft import condensed_stiffness

SHAFT_K = shaft_stiffness(paper_shaft())
I = {name: i for i, name in enumerate(DOF)}
FULL = DOF + STATION_COORDINATES[:2]  # the 11 coordinates and the two massless shaft stations


def full_stiffness(params):
    return stiffness_matrix(FULL, seal_springs(params, SHAFT_K, "two_station"))


@pytest.mark.parametrize("preset", PRESETS)
def test_condensing_the_station_is_exact_in_statics(preset):
    params = paper_parameters(preset)
    K = build_model(params, SHAFT_K, None).K
    full = full_stiffness(params)
    rng = np.random.default_rng(4)
    loads = rng.normal(size=(len(DOF), 3)) * 100.0         # loads on the 11 coordinates only
    condensed = np.linalg.solve(K, loads)
    uncondensed = np.linalg.solve(full, np.vstack([loads, np.zeros((2, 3))]))[:len(DOF)]
    np.testing.assert_allclose(condensed, uncondensed, rtol=1e-12, atol=0)


def test_condensing_the_station_is_the_massless_limit_in_dynamics():
    # give the stations a small mass eps: the 11 frequencies of the model converge to the
    # condensed ones linearly in eps (the two extra ones go to infinity)
    params = paper_parameters()
    radial = [I["y1"], I["y2"], I["y3"]]
    model = build_model(params, SHAFT_K, None)
    condensed = np.sqrt(scipy.linalg.eigh(model.K[np.ix_(radial, radial)],
                                          model.M[np.ix_(radial, radial)],
                                          eigvals_only=True)) / (2 * np.pi)
    with_station = radial + [FULL.index("y3_stationary")]
    full = full_stiffness(params)[np.ix_(with_station, with_station)]
    errors = []
    for eps in (1e-2, 1e-3, 1e-4):
        M = scipy.linalg.block_diag(mass_matrix(params)[np.ix_(radial, radial)], [[eps]])
        frequency = np.sqrt(scipy.linalg.eigh(full, M, eigvals_only=True)) / (2 * np.pi)
        errors.append(np.max(np.abs(frequency[:3] - condensed) / condensed))
        assert frequency[3] > 10 * condensed.max()
    assert errors[0] / errors[1] == pytest.approx(10, rel=0.1)
    assert errors[1] / errors[2] == pytest.approx(10, rel=0.1)


def test_two_station_entries_by_hand():
    # y1 -k_ey2- ys, ys and y3 on the 2x2 bending matrix; condensing ys (D = k_ey2 + K11):
    p = paper_parameters()
    K = build_model(p, SHAFT_K, None).K
    (K11, K12), (_, K22) = SHAFT_K
    D = p.k_ey2 + K11
    assert K[I["y1"], I["y1"]] == pytest.approx(p.k_ty3 + p.k_ey3 + p.k_ey2 - p.k_ey2**2 / D,
                                                rel=1e-12)
    assert K[I["y1"], I["y3"]] == pytest.approx(p.k_ey2 * K12 / D, rel=1e-12)
    assert K[I["y3"], I["y3"]] == pytest.approx(p.k_ey4 + K22 - K12**2 / D, rel=1e-12)
    assert K[I["y2"], I["y3"]] == pytest.approx(-p.k_ey4, rel=1e-15)
    assert K[I["y1"], I["y2"]] == pytest.approx(-p.k_ty3, rel=1e-15)
    np.testing.assert_array_equal(K[np.ix_([I["y1"], I["y2"], I["y3"]], [I["y1"], I["y2"], I["y3"]])],
                                  K[np.ix_([I["z1"], I["z2"], I["z3"]], [I["z1"], I["z2"], I["z3"]])])


def test_without_k_ey2_the_two_readings_agree():
    # nothing then acts at the stationary-ring station: condensing it leaves 1/delta22 at y3
    import dataclasses

    p = dataclasses.replace(paper_parameters(), k_ey2=0.0, k_ez2=0.0)
    two = build_model(p, SHAFT_K, None, shaft_model="two_station").K
    one = build_model(p, SHAFT_K, None, shaft_model="rotating_station").K
    np.testing.assert_allclose(two, one, rtol=1e-12, atol=1e-12 * np.abs(one).max())
    assert one[I["y3"], I["y3"]] == pytest.approx(p.k_ey4 + condensed_stiffness(SHAFT_K))


def test_station_comparison_of_the_two_readings():
    comparison = shaft_station_comparison(paper_parameters(), SHAFT_K)
    assert comparison.reading == ("two_station", "rotating_station")
    assert comparison.radial_frequency.shape == (2, 3)
    for r, reading in enumerate(comparison.reading):
        modes = natural_modes(build_model(paper_parameters(), SHAFT_K, None, shaft_model=reading))
        # each radial y/z pair (one frequency) is named by its y coordinate
        radial = [k for k, name in enumerate(modes.dominant_dof) if name.startswith("y")]
        assert comparison.radial_frequency[r] == pytest.approx(
            modes.undamped_frequency[radial][::2], rel=1e-12)
        assert modes.undamped_frequency[radial][1::2] == pytest.approx(
            modes.undamped_frequency[radial][::2], rel=1e-9)
    # k_ey2 now holds the shaft at L1, not at L1 + L2: the shaft is softer at the rotating ring
    assert comparison.static_y3[0] > comparison.static_y3[1] > 0
    assert comparison.radial_frequency[0, 0] < comparison.radial_frequency[1, 0]
    assert comparison.units["static_y3"] == "m" and len(comparison.to_table()) == 2
