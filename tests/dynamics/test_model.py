"""Model assembly: the spring network, K, M and C of both presets, and bad input."""

import numpy as np
import pytest

from dynamics.film import FilmElement
from dynamics.model import build_model, explicit_ratios, mass_matrix, modal_damping
from dynamics.modes import natural_modes
from dynamics.network import Spring, stiffness_matrix
from dynamics.parameters import PRESETS, paper_parameters
from dynamics.shaft import PAPER_SHAFT_STIFFNESS, paper_shaft, shaft_flexibility, shaft_stiffness
from dynamics.system import DOF, LinearModel

SHAFT_K = shaft_stiffness(paper_shaft())
SHAFT_LATERAL = 1 / shaft_flexibility(paper_shaft())[1, 1]
I = {name: i for i, name in enumerate(DOF)}


def model(preset="paper", damping_ratio=0.0, film_stiffness=6.6e5, film_damping=0.0,
          shaft_model="two_station"):
    """The seal with the earlier film (k_nx3 || c_e between the rings, a parallel element)."""
    return build_model(paper_parameters(preset, damping_ratio), SHAFT_K,
                       FilmElement("parallel", film_stiffness, film_damping, 0.0),
                       shaft_model=shaft_model)


def total(m):
    """(M, C, K) with the film element folded in: what M, C, K held when the film was a spring."""
    return m.second_order()


@pytest.mark.parametrize("preset", PRESETS)
@pytest.mark.parametrize("film_stiffness", [0.0, 6.6e5, 1e8])
def test_K_symmetric_positive_semidefinite_and_M_positive_definite(preset, film_stiffness):
    m = model(preset, damping_ratio=0.02, film_stiffness=film_stiffness, film_damping=3e4)
    M, C, K = total(m)
    assert np.array_equal(K, K.T)
    scale = np.abs(K).max()
    assert np.linalg.eigvalsh(K).min() > -1e-12 * scale
    assert np.linalg.eigvalsh(M).min() > 0
    assert np.allclose(C, C.T, rtol=0, atol=1e-12 * np.abs(C).max())
    assert np.linalg.eigvalsh(C).min() > -1e-9 * np.abs(C).max()


def test_mass_matrix_puts_each_body_on_its_coordinates():
    p = paper_parameters()
    expected = [7.92] * 3 + [2.4] * 3 + [0.0154] + [4.34] * 3 + [0.0141]
    assert np.array_equal(mass_matrix(p), np.diag(expected))


def test_paper_preset_stiffness_entries_follow_the_physics_table():
    # the earlier one-station shaft reading, whose entries are single springs (the two-station
    # default: tests/dynamics/test_stations.py)
    p, K = paper_parameters(), total(model("paper", film_stiffness=6.6e5,
                                           shaft_model="rotating_station"))[2]
    assert K[I["x1"], I["x1"]] == pytest.approx(6.6e5 + p.k_nx4)
    assert K[I["x1"], I["x2"]] == pytest.approx(-6.6e5)
    assert K[I["x1"], I["x3"]] == pytest.approx(-p.k_nx4)
    assert K[I["x3"], I["x3"]] == pytest.approx(2 * p.k_nx4 + p.k_nx2)
    assert K[I["y1"], I["y1"]] == pytest.approx(p.k_ty3 + p.k_ey2 + p.k_ey3)
    assert K[I["y3"], I["y3"]] == pytest.approx(p.k_ey2 + p.k_ey4 + SHAFT_LATERAL)
    assert K[I["z3"], I["z3"]] == pytest.approx(p.k_ez2 + p.k_ez4 + SHAFT_LATERAL)
    assert K[I["y2"], I["y3"]] == pytest.approx(-p.k_ey4)
    assert K[I["theta1"], I["theta1"]] == pytest.approx(p.k_theta1 + p.k_theta12)
    assert K[I["theta1"], I["theta2"]] == pytest.approx(-p.k_theta12)
    assert K[I["theta2"], I["theta2"]] == pytest.approx(p.k_theta2 + p.k_theta12)
    # no spring joins two directions
    for a, b in [("x1", "y1"), ("y3", "z3"), ("x2", "theta1"), ("y2", "z2")]:
        assert K[I[a], I[b]] == 0.0


def test_seated_preset_holds_the_stationary_ring_by_its_seat_not_the_shaft():
    p, paper, seated = paper_parameters(), total(model("paper"))[2], total(model("seated"))[2]
    assert seated[I["x1"], I["x3"]] == 0.0
    assert seated[I["x1"], I["x1"]] == pytest.approx(6.6e5 + p.k_ex3)
    assert seated[I["x3"], I["x3"]] == pytest.approx(p.k_nx4 + p.k_nx2)
    axial = [I[name] for name in ("x1", "x2", "x3")]
    others = [i for i in range(len(DOF)) if i not in axial]
    assert np.array_equal(seated[np.ix_(others, others)], paper[np.ix_(others, others)])


@pytest.mark.parametrize("preset, ground", [("paper", {"x3": "k_nx2"}),
                                            ("seated", {"x3": "k_nx2", "x1": "k_ex3"})])
def test_rigid_axial_translation_is_resisted_by_the_ground_springs_only(preset, ground):
    p = paper_parameters()
    rigid = np.zeros(len(DOF))
    rigid[[I["x1"], I["x2"], I["x3"]]] = 1.0
    force = total(model(preset))[2] @ rigid
    expected = np.zeros(len(DOF))
    for name, symbol in ground.items():
        expected[I[name]] = getattr(p, symbol)
    assert force == pytest.approx(expected, abs=1e-6)


def test_model_records_its_springs_and_film_coefficients():
    m = model(film_stiffness=2e6, film_damping=5e3)
    names = {s.name for s in m.springs}
    # the film is the model's element now, not the spring "k_nx3" of the network
    assert {"shaft bending y", "shaft bending z", "k_theta12"} <= names
    assert "k_nx3" not in names
    assert m.film.film_stiffness == 2e6 and m.film.film_damping == 5e3
    assert m.dof == DOF


def test_film_damping_is_a_dashpot_between_the_rings():
    C = total(model(film_damping=5e3))[1]
    expected = np.zeros((len(DOF), len(DOF)))
    expected[I["x1"], I["x1"]] = expected[I["x2"], I["x2"]] = 5e3
    expected[I["x1"], I["x2"]] = expected[I["x2"], I["x1"]] = -5e3
    assert np.array_equal(C, expected)


@pytest.mark.parametrize("preset", PRESETS)
def test_modal_damping_gives_every_mode_the_requested_ratio(preset):
    zeta = 0.03
    modes = natural_modes(model(preset, damping_ratio=zeta, film_damping=0.0))
    assert modes.damping_ratio == pytest.approx(np.full(len(DOF), zeta), rel=1e-8)
    assert modes.damped_frequency == pytest.approx(
        modes.undamped_frequency * np.sqrt(1 - zeta**2), rel=1e-8)


def test_modal_damping_tops_up_only_what_the_explicit_dampers_leave():
    # two uncoupled oscillators (10 and 30 Hz): one with a dashpot of ratio zeta_e, one
    # without: the assumed ratio 0.02 is added in full to the free one, topped up to 0.02 on a
    # lightly damped one, and not at all on one damped beyond it
    M, K = np.diag([2.0, 1.0]), np.diag([2.0 * (2 * np.pi * 10) ** 2, (2 * np.pi * 30) ** 2])
    omega = np.sqrt(np.diag(K) / np.diag(M))
    for own in (0.05, 0.005):
        dashpot = np.diag([2 * own * M[0, 0] * omega[0], 0.0])
        explicit = explicit_ratios(natural_modes(LinearModel(("a", "b"), M, dashpot, K)))
        np.testing.assert_allclose(explicit, [own, 0.0], rtol=1e-9, atol=1e-15)
        C = modal_damping(M, K, 0.02, explicit)
        added = max(0.0, 0.02 - own)
        np.testing.assert_allclose(np.diag(C), [2 * added * M[0, 0] * omega[0],
                                                2 * 0.02 * M[1, 1] * omega[1]], rtol=1e-9)
        total = LinearModel(("a", "b"), M, C + dashpot, K)
        assert natural_modes(total).damping_ratio == pytest.approx(
            [max(own, 0.02), 0.02], rel=1e-9)
    # a growing mode (negative explicit ratio) gets no more than the assumed ratio itself
    assert np.diag(modal_damping(M, K, 0.02, [-0.01, 0.0]))[0] == pytest.approx(
        2 * 0.02 * M[0, 0] * omega[0], rel=1e-12)


def test_two_mass_chain_through_the_network_matches_the_closed_form():
    # ground -k1- a -k2- b: omega^2 are the roots of
    # m1 m2 w^4 - (m1 k2 + m2 (k1 + k2)) w^2 + k1 k2 = 0
    m1, m2, k1, k2 = 3.0, 1.5, 4e6, 1e6
    dof = ("a", "b")
    K = stiffness_matrix(dof, [Spring("k1", "a", None, k1), Spring("k2", "a", "b", k2)])
    M = np.diag([m1, m2])
    b, c = m1 * k2 + m2 * (k1 + k2), k1 * k2
    root = np.sqrt(b**2 - 4 * m1 * m2 * c)
    expected = np.sqrt([(b - root) / (2 * m1 * m2), (b + root) / (2 * m1 * m2)]) / (2 * np.pi)
    chain = LinearModel(dof=dof, M=M, C=np.zeros((2, 2)), K=K)
    assert natural_modes(chain).undamped_frequency == pytest.approx(expected, rel=1e-12)
    assert K == pytest.approx(np.array([[k1 + k2, -k2], [-k2, k2]]))


def test_spring_naming_an_unknown_coordinate_is_rejected():
    with pytest.raises(ValueError, match=r"'k_bad'.*unknown coordinate 'x9'"):
        stiffness_matrix(DOF, [Spring("k_bad", "x1", "x9", 1e6)])


@pytest.mark.parametrize("make, word", [
    (lambda: Spring("k", "x1", "x2", -1.0), "non-negative"),
    (lambda: Spring("k", "x1", "x1", 1.0), "itself"),
    (lambda: Spring("k", "x1", "x2", float("nan")), "finite"),
])
def test_bad_springs_are_rejected(make, word):
    with pytest.raises(ValueError, match=word):
        make()


@pytest.mark.parametrize("kwargs, name", [
    # a negative film stiffness is a physical state now (divergent faces): NaN is still refused
    (dict(film_stiffness=float("nan")), "film_stiffness"),
    (dict(film_damping=float("inf")), "film_damping"),
    (dict(shaft_stiffness=PAPER_SHAFT_STIFFNESS), "shaft_stiffness"),
    (dict(params={"k_nx2": 1.0}), "params"),
])
def test_build_model_rejects_bad_input(kwargs, name):
    arguments = dict(params=paper_parameters(), shaft_stiffness=SHAFT_K, film_stiffness=6.6e5,
                     film_damping=0.0)
    arguments.update(kwargs)
    with pytest.raises(ValueError, match=name):
        film = FilmElement("series", arguments.pop("film_stiffness"),
                           arguments.pop("film_damping"), 4.32e8)
        build_model(**arguments, film=film)
