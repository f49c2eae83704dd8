"""Campbell table: excitation orders against a known natural frequency, flags and bad input;
stability over speed: modes tracked by their shapes through a crossing, damping and log
decrement per mode and speed, unstable flags and messages, the kinds of roots, the Campbell
figure with its damping panel."""

import math

import matplotlib
import numpy as np
import pytest

from dynamics import (FilmElement, LinearModel, build_model, natural_modes,
                      paper_parameters, paper_shaft, shaft_stiffness)
from dynamics_tables import campbell, dims_of
from sealio.speeds import to_rad_s

matplotlib.use("Agg")

NATURAL_HZ = 20.0


def oscillator(frequency_hz=NATURAL_HZ, mass=2.0):
    k = mass * (2 * np.pi * frequency_hz) ** 2
    return LinearModel(dof=("x",), M=np.array([[mass]]), C=np.zeros((1, 1)), K=np.array([[k]]))


def speeds_for(excitation_hz):
    """Shaft speeds (rad/s) at which order 1 excites at `excitation_hz`."""
    return 2 * np.pi * np.asarray(excitation_hz)


def test_order_one_is_flagged_within_the_margin_only():
    excitation = [17.0, 19.0, 20.0, 21.9, 22.1, 25.0]
    table = campbell(speeds_for(excitation), [oscillator()] * 6, orders=[1], margin=0.1)
    assert table.natural_frequency[:, 0] == pytest.approx(np.full(6, NATURAL_HZ), rel=1e-12)
    assert table.excitation_frequency[:, 0] == pytest.approx(excitation, rel=1e-14)
    assert table.near_resonance[:, 0, 0].tolist() == [False, True, True, True, False, False]


def test_higher_orders_excite_at_multiples_of_the_speed():
    # 10 Hz shaft speed: 2x hits 20 Hz, 3x (30 Hz) misses by 50 %
    table = campbell(speeds_for([10.0]), [oscillator()], orders=[1, 2, 3], margin=0.05)
    assert table.near_resonance.shape == (1, 3, 1)
    assert table.near_resonance[0, :, 0].tolist() == [False, True, False]
    assert table.excitation_frequency[0] == pytest.approx([10.0, 20.0, 30.0], rel=1e-14)


def test_each_speed_uses_its_own_model():
    models = [oscillator(20.0), oscillator(40.0)]
    table = campbell(speeds_for([20.0, 20.0]), models, orders=[1], margin=0.1)
    assert table.natural_frequency[:, 0] == pytest.approx([20.0, 40.0], rel=1e-12)
    assert table.near_resonance[:, 0, 0].tolist() == [True, False]


def test_table_rows_and_plot():
    table = campbell(speeds_for([15.0, 20.0]), [oscillator()] * 2, orders=[1, 2], margin=0.1)
    rows = table.to_table()
    assert len(rows) == 2 * 2 * 1
    assert rows[2]["frequency_ratio"] == pytest.approx(20.0 / NATURAL_HZ)
    assert rows[2]["near_resonance"] is True and table.units["speed"] == "rad/s"
    assert rows[2]["speed_rpm"] == pytest.approx(20.0 * 60.0)  # tables in r/min, like every table
    ax = table.plot(max_frequency=60.0)
    assert ax.get_ylim() == (0.0, 60.0)
    assert ax.get_xlabel() == "shaft speed (rad/s)"


@pytest.mark.parametrize("kwargs, word", [
    (dict(margin=1.0), "margin"),
    (dict(margin=-0.1), "margin"),
    (dict(orders=[0]), "orders"),
    (dict(orders=[1, float("nan")]), "orders"),
    (dict(speeds_rad_s=[-1.0]), "speeds_rad_s"),
    (dict(speeds_rad_s=[1.0, 2.0]), "one model per speed"),
])
def test_bad_input_is_rejected(kwargs, word):
    arguments = dict(speeds_rad_s=[100.0], models_per_speed=[oscillator()], orders=[1],
                     margin=0.1)
    arguments.update(kwargs)
    with pytest.raises(ValueError, match=word):
        campbell(**arguments)


SHAFT_K = shaft_stiffness(paper_shaft())
K_C, C_E = 4.32e8, 1.4e7


def rpm(n):
    return to_rad_s(n)


def seal(k_e, c_e=C_E, damping_ratio=0.02):
    return build_model(paper_parameters(damping_ratio=damping_ratio), SHAFT_K,
                       FilmElement("series", k_e, c_e, K_C, film_load=2000.0))


def test_modes_are_tracked_through_a_crossing_not_sorted_by_frequency():
    # a soft film at low speed and a stiff one at high speed: the ring-to-ring axial mode
    # (c_e = 0 here, so its frequency is the undamped one) climbs through the radial y/z pairs
    film_stiffness = np.geomspace(3e7, 3e9, 12)
    speeds = rpm(np.linspace(500, 3000, 12))
    models = [seal(k, c_e=0.0, damping_ratio=0.0) for k in film_stiffness]
    table = campbell(speeds, models, orders=[1], margin=0.05)
    axial = [m for m in range(table.natural_frequency.shape[1]) if table.dominant_dof[0, m] == "x2"]
    assert len(axial) == 1
    track = table.natural_frequency[:, axial[0]]
    assert np.all(np.diff(track) > 0)
    others = np.delete(table.natural_frequency, axial[0], axis=1)
    # it starts below and ends above a radial pair: sorting by frequency would renumber it
    crossed = (others[0] > track[0]) & (others[-1] < track[-1])
    assert crossed.any()
    for m in range(table.dominant_dof.shape[1]):      # every radial/torsion track keeps its coordinate
        if table.dominant_dof[0, m][0] != "x":        # (axial shapes change with the film)
            assert len(set(table.dominant_dof[:, m])) == 1
            assert np.nanmin(table.tracking_mac[:, m]) > 1 - 1e-12
    assert np.nanmin(table.tracking_mac) > 0.8
    sorted_numbers = np.argsort(np.argsort(table.natural_frequency, axis=1), axis=1)
    assert not np.all(sorted_numbers == sorted_numbers[0])   # the frequency order did change


def test_table_holds_damping_log_decrement_and_the_internal_pole_per_speed():
    film = {800: 3.7e8, 1200: 5.7e8, 1600: 7.6e8}
    speeds = rpm(np.array(list(film)))
    models = [seal(k) for k in film.values()]
    table = campbell(speeds, models, orders=[1, 2, 3], margin=0.1)
    count = len(models[0].dof) + 1
    assert table.natural_frequency.shape == (3, count) and table.kind.shape == (3, count)
    assert table.internal_pole.tolist() == [False] * (count - 1) + [True]
    assert set(table.kind[:, -1]) == {"creep"} and np.all(table.damped_frequency[:, -1] == 0)
    for s, model in enumerate(models):
        modes = natural_modes(model)
        assert sorted(table.damped_frequency[s]) == pytest.approx(sorted(modes.damped_frequency))
        assert sorted(table.log_decrement[s]) == pytest.approx(sorted(modes.log_decrement))
    assert table.stable.all() and not table.unstable.any()
    assert table.stability_messages()[0] == "stable at 800 r/min"
    # every array carries its dims, with the file's dimension names
    dims = dims_of(table)
    assert dims["damping_ratio"] == ("speed", "mode") and dims["near_resonance"] == ("speed", "order", "mode")
    assert dims["orders"] == ("order",) and table.units["log_decrement"] == "1"
    rows = table.stability_table()
    assert len(rows) == 3 * count and {"log_decrement", "unstable", "kind"} <= set(rows[0])


def test_a_speed_with_a_negative_film_stiffness_is_flagged_statically_unstable():
    speeds = rpm(np.array([800, 1200, 1600]))
    models = [seal(3.7e8), seal(-6.0e8), seal(7.6e8)]
    table = campbell(speeds, models, orders=[1], margin=0.1)
    assert table.stable.tolist() == [True, False, True]
    assert "statically unstable" in set(table.kind[1])
    message = table.stability_messages()[1]
    assert message.startswith("statically unstable at 1200 r/min: mode")
    assert "real root +" in message
    figure = table.plot(speed_unit="r/min").figure
    assert len(figure.axes) >= 2 and figure.axes[1].get_ylabel() == "log decrement (1)"


@pytest.mark.parametrize("damping, kind, sign", [(-4.0, "dynamically unstable", -1),
                                                 (4.0, "oscillating", 1),
                                                 (4000.0, "overdamped", 1)])
def test_kinds_of_roots(damping, kind, sign):
    # m x'' + c x' + k x = 0: roots of m s^2 + c s + k; log decrement 2 pi zeta / sqrt(1 - zeta^2)
    m, k = 2.0, 8.0e4
    modes = natural_modes(LinearModel(("x",), [[m]], [[damping]], [[k]]))
    zeta = damping / (2 * math.sqrt(k * m))
    assert modes.kind == (kind,)
    assert modes.damping_ratio[0] == pytest.approx(zeta, rel=1e-12)
    expected = 2 * math.pi * zeta / math.sqrt(1 - zeta**2) if abs(zeta) < 1 else math.inf
    assert modes.log_decrement[0] == pytest.approx(expected, rel=1e-12)
    assert np.sign(modes.decay_rate[0]) == sign and modes.unstable[0] == (sign < 0)
    assert modes.stable == (sign > 0)
    if sign < 0:
        assert modes.dynamically_unstable and "dynamically unstable" in modes.stability_message()


def test_free_rigid_body_and_a_static_divergence():
    rigid = natural_modes(LinearModel(("a", "b"), np.eye(2), np.zeros((2, 2)),
                                      np.array([[1e4, -1e4], [-1e4, 1e4]])))
    assert "rigid body" in rigid.kind and rigid.stable
    # a zero root comes out real or imaginary, of either sign, as the BLAS rounds: the same verdict
    rng = np.random.default_rng(7)
    for _ in range(20):
        noise = 1e-15 * rng.standard_normal((2, 2))
        K = np.array([[1e4, -1e4], [-1e4, 1e4]]) * (1 + noise + noise.T)
        M = np.eye(2) + np.diag(1e-15 * rng.standard_normal(2))
        perturbed = natural_modes(LinearModel(("a", "b"), M, np.zeros((2, 2)), K))
        assert perturbed.kind.count("rigid body") == 1 and perturbed.stable
        assert perturbed.damped_frequency[perturbed.kind.index("rigid body")] == 0.0
    divergent = natural_modes(LinearModel(("a",), [[1.0]], [[0.0]], [[-4.0e4]]))
    assert divergent.kind == ("statically unstable",)
    assert divergent.eigenvalues[0, 0] == pytest.approx(200.0, rel=1e-12)
    assert divergent.log_decrement[0] == -math.inf
    assert divergent.stability_message(rpm(1200)).startswith("statically unstable at 1200 r/min")


def test_a_speed_without_the_internal_state_leaves_its_track_empty():
    speeds = rpm(np.array([800, 1200]))
    table = campbell(speeds, [seal(3.7e8), seal(3.7e8, c_e=0.0)], orders=[1], margin=0.1)
    assert table.internal_pole[-1]
    assert table.kind[1, -1] == "" and math.isnan(table.damped_frequency[1, -1])
    assert table.kind[0, -1] == "creep"


def test_forward_and_backward_whirl_keep_their_tracks_whatever_basis_the_solver_returns():
    # a gyroscopic rotor on an isotropic mount: its two tilts share one undamped frequency at
    # every speed, so the undamped shapes are any basis of that pair (steered here, speed by
    # speed, by a round-off-sized anisotropy); speed splits the damped roots into a backward and
    # a forward whirl, each of which must stay on its own track, the backward (lower) one first
    I_t, I_p, K_r = 1.7e-3, 0.0154, 5.0e4
    speeds = np.linspace(0.0, 300.0, 7)
    rng = np.random.default_rng(7)
    for _ in range(6):
        models = []
        for w in speeds:
            direction = rng.normal(size=(2, 2))
            models.append(LinearModel(("ay2", "az2"), np.eye(2) * I_t,
                                      np.array([[0.0, I_p * w], [-I_p * w, 0.0]]),
                                      np.eye(2) * K_r + 1e-14 * K_r * (direction + direction.T)))
        table = campbell(speeds, models, orders=[1], margin=0.05)
        backward, forward = table.damped_frequency[:, 0], table.damped_frequency[:, 1]
        assert np.all(np.diff(backward) < 0) and np.all(np.diff(forward) > 0)
        assert set(table.whirl[1:, 0]) == {"backward"} and set(table.whirl[1:, 1]) == {"forward"}
        assert np.nanmin(table.tracking_mac[2:]) > 0.99


def damped_oscillator(zeta, frequency_hz=NATURAL_HZ, mass=2.0):
    omega = 2 * np.pi * frequency_hz
    return LinearModel(dof=("x",), M=np.array([[mass]]), C=np.array([[2 * zeta * mass * omega]]),
                       K=np.array([[mass * omega ** 2]]))


def test_api_684_flags_only_modes_that_amplify():
    # AF = 1/(2 zeta) >= 2.5: zeta 0.1 (AF 5) responds, zeta 0.3 (AF 1.7) is critically damped
    for zeta, flagged in ((0.1, True), (0.3, False)):
        model = damped_oscillator(zeta)
        f_d = NATURAL_HZ * math.sqrt(1 - zeta ** 2)
        table = campbell(speeds_for([f_d]), [model], orders=[1], margin=0.05)
        assert table.amplification_factor[0, 0] == pytest.approx(1 / (2 * zeta), rel=1e-9)
        assert table.near_resonance[0, 0, 0] == flagged


def test_a_forward_1x_load_does_not_flag_a_backward_mode():
    # an isotropic rotor with a gyroscopic coupling: backward and forward whirl split about 20 Hz
    mass, k, gyro = 2.0, 2.0 * (2 * np.pi * NATURAL_HZ) ** 2, 60.0
    rotor = LinearModel(dof=("y1", "z1"), M=np.diag([mass, mass]),
                        C=np.array([[0.0, gyro], [-gyro, 0.0]]), K=np.diag([k, k]))
    modes = natural_modes(rotor)
    by_whirl = {whirl: f for whirl, f in zip(modes.whirl, modes.damped_frequency)}
    assert set(by_whirl) == {"forward", "backward"}
    for whirl, flagged in (("forward", True), ("backward", False)):
        table = campbell(speeds_for([by_whirl[whirl]]), [rotor], orders=[1, 2], margin=0.01)
        mode = list(table.whirl[0]).index(whirl)
        assert table.near_resonance[0, 0, mode] == flagged
    # twice the speed excites either way: 2x at a backward mode's frequency is flagged
    table = campbell(speeds_for([by_whirl["backward"] / 2]), [rotor], orders=[2], margin=0.01)
    assert table.near_resonance[0, 0, list(table.whirl[0]).index("backward")]
