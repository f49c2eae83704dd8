"""Steady harmonic response: against the settled exact time response of the seal with the series
film element, the periodic signal and its amplitude, the load phasors, table, units, figure."""

import math

import matplotlib
import numpy as np
import pytest

from dynamics import (DOF, FilmElement, LinearModel, Load, ParameterError, build_model,
                      harmonic_response, natural_modes, paper_parameters, paper_shaft,
                      shaft_stiffness, simulate)
from dynamics_tables import dims_of

matplotlib.use("Agg")

SHAFT_K = shaft_stiffness(paper_shaft())
W0 = 2100.0
LOADS = [Load("F1x", "x2", 189.3, 1), Load("F2", ("y3", "z3"), 191.6, 1),
         Load("S", "x3", 50.0, 0), Load("B", "x1", 20.0, 2, phase=0.4)]


def seal(c_e=1.4e7):
    return build_model(paper_parameters(damping_ratio=0.02), SHAFT_K,
                       FilmElement("series", 3.7e8, c_e, 4.32e8, film_load=W0))


def test_the_settled_time_response_is_the_harmonic_response():
    model, speed = seal(), 2 * math.pi * 25.0
    response = simulate(model, LOADS, speed, duration=2.5, sample_rate=8000.0)
    harmonic = harmonic_response([speed], [model], LOADS)
    assert harmonic.order.tolist() == [0.0, 1.0, 2.0]
    last = response.time >= response.time[-1] - 0.08     # two revolutions, long after start-up
    t = response.time[last]
    for name in ("x1", "x2", "x3", "y3", "z2"):
        steady = harmonic.periodic(name, t, 0)
        np.testing.assert_allclose(response.coordinate(name)[last], steady, rtol=0,
                                   atol=1e-7 * np.abs(steady).max())
    xi = harmonic.periodic("xi", t, 0)
    np.testing.assert_allclose(response.film_internal_displacement[last], xi, rtol=0,
                               atol=1e-7 * np.abs(xi).max())
    opening = harmonic.periodic("opening_force", t, 0)
    np.testing.assert_allclose(response.opening_force[last], opening, rtol=0,
                               atol=1e-7 * np.ptp(opening))
    # the steady amplitude: half the peak-to-peak of the settled signal
    assert harmonic.steady_amplitude("opening_force")[0] == pytest.approx(
        np.ptp(response.opening_force[last]) / 2, rel=1e-4)


def test_load_phasors_and_the_sign_of_the_speed():
    model = seal()
    speeds = 2 * math.pi * np.array([-20.0, 20.0])
    harmonic = harmonic_response(speeds, model, [Load("F2", ("y3", "z3"), 191.6, 1, phase=0.3)])
    F = 191.6 * np.exp(0.3j)
    y3, z3 = DOF.index("y3"), DOF.index("z3")
    assert harmonic.force[1, 0, y3] == pytest.approx(F) and harmonic.force[1, 0, z3] == pytest.approx(-1j * F)
    # the y and z directions are alike: a rotating load gives a circular orbit, z lagging y by a
    # quarter period in the direction of rotation, for either sign of the speed
    for s in range(2):
        y, z = harmonic.displacement[s, 0, y3], harmonic.displacement[s, 0, z3]
        assert z == pytest.approx(-1j * y, rel=1e-12)
    assert harmonic.frequency[:, 0] == pytest.approx([20.0, 20.0])
    assert np.abs(harmonic.displacement[0]) == pytest.approx(np.abs(harmonic.displacement[1]), rel=1e-12)


def test_steady_amplitude_of_one_order_is_its_modulus_and_of_several_the_sampled_ptp():
    model = seal()
    speed = 2 * math.pi * 20.0
    single = harmonic_response([speed], model, [Load("F1x", "x2", 189.3, 1)])
    assert single.steady_amplitude("x2")[0] == abs(single.coordinate("x2")[0, 0])
    several = harmonic_response([speed], model, LOADS)
    t = np.linspace(0, several.period(0), 20001)
    assert several.period(0) == pytest.approx(1 / 20.0)
    assert several.steady_amplitude("x1")[0] == pytest.approx(
        np.ptp(several.periodic("x1", t, 0)) / 2, rel=1e-5)
    half = harmonic_response([speed], model, [Load("A", "x2", 1.0, 1), Load("H", "x2", 1.0, 1.5)])
    assert half.period(0) == pytest.approx(2 / 20.0)       # 1.5x repeats every second revolution


def test_table_units_dims_and_figure():
    harmonic = harmonic_response(2 * math.pi * np.array([10.0, 20.0, 30.0]), [seal()] * 3, LOADS)
    assert harmonic.displacement.shape == (3, 3, len(DOF))
    dims = dims_of(harmonic)
    assert dims["displacement"] == ("speed", "order", "dof")
    assert dims["opening_force"] == ("speed", "order")
    assert harmonic.units["displacement"] == "m or rad (see dof_units)"
    assert harmonic.units["opening_force"] == "N" and harmonic.units["speed"] == "rad/s"
    rows = harmonic.to_table()
    assert len(rows) == 9 and rows[4]["order"] == 1.0
    assert rows[4]["x2_amplitude_m"] == pytest.approx(abs(harmonic.coordinate("x2")[1, 1]))
    assert "opening_force_amplitude_N" in rows[0] and "xi_phase_deg" in rows[0]
    figure = harmonic.plot()
    assert figure.axes[0].get_yscale() == "log" and figure.axes[1].get_ylabel() == "phase [deg]"


def test_an_unstable_speed_is_marked_and_a_singular_one_refused():
    unstable = build_model(paper_parameters(), SHAFT_K, FilmElement("series", -6e8, 1.4e7, 4.32e8))
    harmonic = harmonic_response([100.0, 120.0], [seal(), unstable], LOADS)
    assert harmonic.stable.tolist() == [True, False]
    harmonic.plot()
    given = harmonic_response([100.0, 120.0], [seal(), unstable], LOADS,
                              [natural_modes(seal()), natural_modes(unstable)])
    assert given.stable.tolist() == [True, False]
    np.testing.assert_array_equal(given.displacement, harmonic.displacement)
    with pytest.raises(ParameterError, match="one Modes per speed"):
        harmonic_response([100.0, 120.0], [seal(), unstable], LOADS, [natural_modes(seal())])
    free = LinearModel(("x2",), [[1.0]], [[0.0]], [[0.0]])
    with pytest.raises(ParameterError, match="singular"):
        harmonic_response([10.0], free, [Load("S", "x2", 1.0, 0)])
    with pytest.raises(ParameterError, match="one model per speed"):
        harmonic_response([10.0, 20.0], [free], [Load("S", "x2", 1.0, 0)])
