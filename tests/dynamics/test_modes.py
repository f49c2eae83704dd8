"""Natural modes against closed forms: undamped chains, single damped oscillators, a
non-proportionally damped pair against its characteristic polynomial, and the seal model's groups."""

import matplotlib
import numpy as np
import pytest
import scipy.linalg
from scipy.optimize import linear_sum_assignment

from dynamics.film import FilmElement
from dynamics.model import build_model
from dynamics.modes import natural_modes, undamped_modes
from dynamics.parameters import paper_parameters
from dynamics.shaft import paper_shaft, shaft_stiffness
from dynamics.system import DOF, LinearModel

matplotlib.use("Agg")


def assert_same_eigenvalues(found, expected, rel):
    """Equal as multisets: pair them up by an optimal assignment, then compare."""
    found, expected = np.ravel(found), np.ravel(expected)
    rows, columns = linear_sum_assignment(np.abs(found[:, None] - expected[None, :]))
    assert len(found) == len(expected)
    assert np.all(np.abs(found[rows] - expected[columns]) <= rel * np.abs(expected[columns]))


def linear_model(dof, M, C, K):
    return LinearModel(dof=tuple(dof), M=np.asarray(M, float), C=np.asarray(C, float),
                       K=np.asarray(K, float))


def seal(film_damping=0.0, damping_ratio=0.0, film_stiffness=6.6e5, preset="paper"):
    """The seal with the earlier film: k_nx3 with c_e in parallel between the rings."""
    return build_model(paper_parameters(preset, damping_ratio), shaft_stiffness(paper_shaft()),
                       FilmElement("parallel", film_stiffness, film_damping, 0.0))


def test_two_mass_chain_shapes_are_mass_normalised_with_the_closed_form_ratio():
    m1, m2, k1, k2 = 3.0, 1.5, 4e6, 1e6
    M = np.diag([m1, m2])
    K = np.array([[k1 + k2, -k2], [-k2, k2]])
    omega, shapes = undamped_modes(M, K)
    assert shapes.T @ M @ shapes == pytest.approx(np.eye(2), abs=1e-12)
    for w, shape in zip(omega, shapes.T):
        # second row of (K - w^2 M) phi = 0: phi_b / phi_a = k2 / (k2 - m2 w^2)
        assert shape[1] / shape[0] == pytest.approx(k2 / (k2 - m2 * w**2), rel=1e-10)


@pytest.mark.parametrize("damping, zeta", [(80.0, 0.1), (4000.0, 5.0), (0.0, 0.0)])
def test_single_oscillator_has_the_closed_form_ratio_and_damped_frequency(damping, zeta):
    m, k = 2.0, 8.0e4                      # omega_n = 200 rad/s, c_critical = 800 N s/m
    modes = natural_modes(linear_model(["x"], [[m]], [[damping]], [[k]]))
    assert modes.undamped_frequency[0] == pytest.approx(200 / (2 * np.pi), rel=1e-13)
    assert modes.damping_ratio[0] == pytest.approx(zeta, rel=1e-12, abs=1e-15)
    expected = 200 * np.sqrt(max(1 - zeta**2, 0.0)) / (2 * np.pi)
    assert modes.damped_frequency[0] == pytest.approx(expected, rel=1e-12)


def test_an_undamped_seal_has_log_decrements_of_exactly_zero_not_round_off():
    # the paper's seal without structural damping: its lateral modes are undamped, and their
    # eigenvalues carry real parts of either sign at round-off level
    modes = natural_modes(seal(film_damping=1.4e7))
    lateral = np.array([kind == "oscillating" and dof[0] in "yz"
                        for kind, dof in zip(modes.kind, modes.dominant_dof)])
    assert lateral.sum() >= 4
    assert np.all(modes.log_decrement[lateral] == 0.0)
    assert np.all(modes.damping_ratio[lateral] == 0.0)
    assert modes.stable and "log decrement 0 " in modes.stability_message()


def test_non_proportional_damping_matches_the_characteristic_polynomial():
    # det(l^2 M + l C + K) = (m1 l^2 + c11 l + k11)(m2 l^2 + c22 l + k22) - (c12 l + k12)^2
    M = np.diag([2.0, 0.5])
    K = np.array([[3e5, -1e5], [-1e5, 1e5]])
    C = np.array([[400.0, 0.0], [0.0, 0.0]])   # a dashpot to ground on the first mass only
    polynomial = np.polysub(np.polymul([M[0, 0], C[0, 0], K[0, 0]], [M[1, 1], C[1, 1], K[1, 1]]),
                            np.polymul([C[0, 1], K[0, 1]], [C[0, 1], K[0, 1]]))
    roots = np.roots(polynomial)
    modes = natural_modes(linear_model(["a", "b"], M, C, K))
    assert_same_eigenvalues(modes.eigenvalues, roots, rel=1e-10)
    for pair, zeta, frequency in zip(modes.eigenvalues, modes.damping_ratio,
                                     modes.damped_frequency):
        assert pair[0] == pytest.approx(np.conj(pair[1]), rel=1e-12)     # oscillating modes
        assert zeta == pytest.approx(-pair[0].real / abs(pair[0]), rel=1e-12)
        assert frequency == pytest.approx(abs(pair[0].imag) / (2 * np.pi), rel=1e-12)


def test_uncoupled_oscillators_are_dominated_by_their_own_coordinate():
    modes = natural_modes(linear_model(["slow", "fast"], np.diag([1.0, 1.0]), np.zeros((2, 2)),
                                       np.diag([4e6, 1e4])))
    assert modes.dominant_dof == ("fast", "slow")       # sorted by frequency: 1e4 first
    assert modes.energy_fraction == pytest.approx(np.array([[0.0, 1.0], [1.0, 0.0]]))


def test_seal_modes_stay_in_one_direction_and_y_z_come_in_pairs():
    modes = natural_modes(seal())
    groups = [[i for i, n in enumerate(DOF) if n.startswith(prefix)]
              for prefix in ("x", "y", "z", "theta")]
    for k in range(len(DOF)):
        shares = [modes.energy_fraction[g, k].sum() for g in groups]
        assert max(shares) == pytest.approx(1.0, abs=1e-12)
    lateral = [k for k, name in enumerate(modes.dominant_dof) if name[0] in "yz"]
    frequencies = modes.undamped_frequency[lateral]
    assert frequencies[::2] == pytest.approx(frequencies[1::2], rel=1e-12)


def test_seal_torsion_modes_match_the_two_inertia_closed_form():
    p = paper_parameters()
    J1, J2 = p.inertia_rotating_ring, p.inertia_shaft
    k11, k22, k12 = p.k_theta1 + p.k_theta12, p.k_theta2 + p.k_theta12, -p.k_theta12
    # det(K - w^2 J) = J1 J2 w^4 - (J1 k22 + J2 k11) w^2 + k11 k22 - k12^2 = 0
    b, c = J1 * k22 + J2 * k11, k11 * k22 - k12**2
    root = np.sqrt(b**2 - 4 * J1 * J2 * c)
    expected = np.sqrt([(b - root) / (2 * J1 * J2), (b + root) / (2 * J1 * J2)]) / (2 * np.pi)
    modes = natural_modes(seal())
    assert modes.undamped_frequency[modes.torsional] == pytest.approx(expected, rel=1e-12)
    assert modes.torsional.sum() == 2


def test_overdamped_film_mode_keeps_every_state_space_eigenvalue():
    model = seal(film_damping=3.5e7, damping_ratio=0.02)
    modes = natural_modes(model)
    n = len(DOF)
    M, C, K = model.second_order()  # the parallel film element folded into C and K
    system = np.block([[np.zeros((n, n)), np.eye(n)],
                       [-np.linalg.solve(M, K), -np.linalg.solve(M, C)]])
    assert_same_eigenvalues(modes.eigenvalues, scipy.linalg.eigvals(system), rel=1e-9)
    overdamped = modes.damping_ratio > 1
    assert overdamped.sum() == 1
    assert modes.damped_frequency[overdamped] == 0.0
    assert np.all(modes.eigenvalues[overdamped].imag == 0.0)


def test_table_and_plot():
    modes = natural_modes(seal(damping_ratio=0.02))
    rows = modes.to_table()
    assert [row["mode"] for row in rows] == list(range(1, len(DOF) + 1))
    assert rows[-1]["dominant_dof"] == modes.dominant_dof[-1]
    assert modes.units["undamped_frequency"] == "Hz"
    ax = modes.plot()
    assert ax.get_xlabel() == "undamped natural frequency (Hz)"
    assert len(ax.get_yticklabels()) == len(DOF)


@pytest.mark.parametrize("M, C, K, word", [
    ([[1.0, 0.0], [0.0, 0.0]], np.zeros((2, 2)), np.eye(2), "M must be positive definite"),
    ([[1.0, 0.5], [0.0, 1.0]], np.zeros((2, 2)), np.eye(2), "M must be symmetric"),
])
def test_unphysical_models_are_rejected(M, C, K, word):
    with pytest.raises(ValueError, match=word):
        natural_modes(linear_model(["a", "b"], M, C, K))


@pytest.mark.parametrize("angle", [0.0, 0.3, np.pi / 4, 1.2, np.pi / 2])
def test_a_lateral_pair_is_dominant_as_one_whatever_basis_the_eigensolver_returns(angle):
    """A repeated y/z root's shapes are any rotation of its space; the pair's shares count
    together and name it by its y coordinate, so that the label is the same for every basis (a
    largest single share would say y1 or z1 as the rotation falls), and a mode elsewhere keeps
    its own coordinate."""
    from dynamics.coordinates import lateral_pairs
    from dynamics.modes import dominant_coordinates

    dof = ("x1", "y1", "z1", "ay1", "az1")
    c, s = np.cos(angle), np.sin(angle)
    # columns: an axial mode, the radial pair rotated by `angle`, a tilt mode mostly in az1
    energy = np.array([[0.9, 0.05, 0.05, 0.0],
                       [0.1, 0.9 * c**2, 0.9 * s**2, 0.1],
                       [0.0, 0.9 * s**2, 0.9 * c**2, 0.0],
                       [0.0, 0.05, 0.0, 0.2],
                       [0.0, 0.0, 0.0, 0.7]])
    names = [dof[i] for i in dominant_coordinates(energy, lateral_pairs(dof))]
    assert names == ["x1", "y1", "y1", "ay1"]
