"""Benchmark of the exact time response against scipy's solve_ivp on the seal's 11-DOF model.

    python benchmarks/bench_dynamics.py           # 5 s at 20 kHz; solve_ivp over 0.05 s
    python benchmarks/bench_dynamics.py --small   # CI size: 0.5 s; solve_ivp over 0.005 s
    python benchmarks/bench_dynamics.py --map     # the map's dynamics: the ratios only

Two models of the paper's seal (`paper_parameters`, 2 % modal damping, the computed shaft
bending) at 1200 r/min under the Table-2 loads (`default_loads`): the paper's film, one spring
k_nx3 = 6.6e5 N/m (11 coordinates), and the default study's film element, k_c = 4.32e8 N/m in
series with k_e = 2.5e8 N/m and c_e = 2e7 N s/m (its internal coordinate is one more state).
Their torsion modes (23 and 48 kHz) make them stiff for an explicit integrator: DOP853 must
resolve them over the whole run, so it only gets a short window, and the speed ratio is per
simulated second. The accuracy of both is measured against DOP853 at rtol 1e-12 on that window
(itself checked against rtol 1e-11), all on the same first-order system z' = A z + B f.

The map (`--map`, and after the table otherwise): the dynamics part of a 200-speed map
(0-3000 r/min) as the workflow's map job does it -- per speed the model, its modes and the
steady harmonic response; then the Campbell table and, for tilt, the stability onset -- once
with `dynamics.model: paper` (11 coordinates, the axial series element), with `tilt` (15, the
film's 3x3 matrices of a full film, k = w D / 2, the default mounts, runout) as the rings were
before issue 27 (the seat's dashpot standing still, a square shaft, the mass centre at the face)
and with the rings as bodies (the default: the dashpot turning, the seat on the shaft's slope,
the mass centre behind the face), best of 3 each, alternating, in one run. The figures: tilt /
paper (issue 16: <= 1.5) and bodies / before (issue 27: <= 1.2). The API 684 flags are in
every run (the Campbell table always computes them). Prints a table; writes nothing.
"""

from __future__ import annotations

import argparse
import math
import time
import warnings

import numpy as np
from scipy.integrate import solve_ivp

from dynamics import (FilmElement, TiltParameters, campbell_from_modes, harmonic_response,
                      natural_modes, stability_onset, tilt_loads)
from dynamics.loads import default_loads, harmonics
from dynamics.model import build_model
from dynamics.parameters import paper_parameters
from dynamics.response import simulate
from dynamics.shaft import paper_shaft, shaft_stiffness, shaft_stiffness_with_slope
from sealio.speeds import speed_rad_s

SPEED = speed_rad_s(1200)  # rad/s
SAMPLE_RATE = 20000.0  # Hz


#: The two film elements: the paper's spring, and the default study's series (Zener) element.
FILMS = {"paper spring": FilmElement("parallel", 6.6e5, 0.0, 0.0),
         "series element": FilmElement("series", 2.5e8, 2.0e7, 4.32e8)}


def seal_model(film: FilmElement):
    params = paper_parameters(damping_ratio=0.02)
    return build_model(params, shaft_stiffness(paper_shaft()), film)


def run_exact(model, loads, duration, repeats=5):
    """Best wall time (s) of `repeats` runs, and the last response."""
    best = math.inf
    for _ in range(repeats):
        start = time.perf_counter()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # the torsion modes lie above Nyquist, as expected
            response = simulate(model, loads, SPEED, duration, SAMPLE_RATE)
        best = min(best, time.perf_counter() - start)
    return best, response


def run_ivp(model, loads, window, rtol, scale):
    """solve_ivp DOP853 from rest over `window` s at the same sample times: (wall time s, q)."""
    load = harmonics(loads, model.dof, SPEED)
    A, B = model.state_matrices()
    n = len(model.dof)

    def rate(t, z):
        return A @ z + B @ load.evaluate(np.array([t]))[0]

    times = np.arange(math.floor(window * SAMPLE_RATE * (1 + 1e-12)) + 1) / SAMPLE_RATE
    start = time.perf_counter()
    solution = solve_ivp(rate, (0.0, times[-1]), np.zeros(A.shape[0]), method="DOP853",
                         t_eval=times, rtol=rtol, atol=rtol * scale)
    elapsed = time.perf_counter() - start
    if not solution.success:
        raise RuntimeError(f"solve_ivp failed: {solution.message}")
    return elapsed, solution.y[:n].T


def relative_error(q, reference):
    """Largest error over the coordinates that move, each relative to its own range."""
    size = np.abs(reference).max(axis=0)
    moving = size > 1e-12 * size.max()
    return float((np.abs(q - reference).max(axis=0)[moving] / size[moving]).max())


def compare(name: str, film: FilmElement, duration: float, window: float) -> None:
    model, loads = seal_model(film), default_loads()
    exact_time, response = run_exact(model, loads, duration)
    samples = response.time.size
    window_time, window_response = run_exact(model, loads, window)
    # absolute tolerance of each state: its range in the exact run (floored for states that stay
    # at 0); the internal state u = x2 - xi of a series element is one more
    ranges = [np.abs(response.q).max(axis=0), np.abs(response.velocity).max(axis=0)]
    if model.internal_states:
        u = response.coordinate("x2") - response.film_internal_displacement
        ranges.append([np.abs(u).max()])
    ranges = np.concatenate(ranges)
    scale = np.maximum(ranges, 1e-6 * ranges.max())

    ivp_time, ivp_q = run_ivp(model, loads, window, 1e-9, scale)
    _, reference = run_ivp(model, loads, window, 1e-12, scale)
    _, check = run_ivp(model, loads, window, 1e-11, scale)

    per_second_exact = exact_time / duration
    per_second_ivp = ivp_time / window
    states = 2 * len(model.dof) + model.internal_states
    print(f"{name}: {states} states, 1200 r/min, Table-2 loads, {SAMPLE_RATE:.0f} Hz samples")
    print(f"  exact   {duration:6.3f} s simulated, {samples} samples x 11 dof: {exact_time:.3f} s "
          f"wall (target <= {0.5 * duration / 5.0:.3f} s)")
    print(f"  exact   {window:6.3f} s window: {window_time * 1e3:.2f} ms wall")
    print(f"  DOP853  {window:6.3f} s window, rtol 1e-9: {ivp_time:.3f} s wall")
    print(f"  speed ratio per simulated second: {per_second_ivp / per_second_exact:.0f}x "
          f"(same window: {ivp_time / window_time:.0f}x)")
    print(f"  error vs DOP853 rtol 1e-12 (reference self-check vs rtol 1e-11: "
          f"{relative_error(check, reference):.1e}):")
    print(f"    exact            {relative_error(window_response.q, reference):.1e}")
    print(f"    DOP853 rtol 1e-9 {relative_error(ivp_q, reference):.1e}")


#: The map: 200 speeds over 0-3000 r/min, the default study's film scale.
MAP_SPEEDS = np.linspace(0.0, 2 * math.pi * 3000 / 60, 200)
#: N m/rad, N m s/rad: D = pi mu (r_o^2 - r_i^2)^3 / (8 h^3) of the flat default face at 2.1 um
ANGULAR_STIFFNESS, ANGULAR_DAMPING = 1.0e5, 9.0e4


def map_film(speed: float, tilt: bool) -> FilmElement:
    """The film element of one map speed: the default study's axial series element and, with
    tilt, a full film's angular block (K_yz = -K_zy = w D / 2)."""
    if not tilt:
        return FilmElement("series", 2.5e8, 2.0e7, 4.32e8, film_load=700.0)
    kappa = speed * ANGULAR_DAMPING / 2
    K = [[2.5e8, 0, 0], [0, ANGULAR_STIFFNESS, kappa], [0, -kappa, ANGULAR_STIFFNESS]]
    return FilmElement("series", 2.5e8, 2.0e7, 4.32e8, film_load=700.0, film_stiffness_matrix=K,
                       film_damping_matrix=np.diag([2.0e7, ANGULAR_DAMPING, ANGULAR_DAMPING]),
                       angular_contact_stiffness=2.59e5)


#: The map's variants: (film with tilt, TiltParameters or None).
MAP_VARIANTS = {
    "paper (11 dof)": (False, None),
    "tilt, rings before": (True, TiltParameters(mount_rotating_damping_frame="stationary",
                                                shaft_slope=False, mass_centre_offset_rotating=0.0)),
    "tilt, rings as bodies": (True, TiltParameters()),
}


def run_map(variant: str) -> float:
    """Wall time (s) of the map's dynamics (module docstring) of one of `MAP_VARIANTS`."""
    tilt, parameters = MAP_VARIANTS[variant]
    params, shaft = paper_parameters(damping_ratio=0.02), shaft_stiffness_with_slope(paper_shaft())
    loads = default_loads() + (tilt_loads(parameters) if tilt else ())

    def model_at(film, speed):
        return build_model(params, shaft, film, tilt=parameters, speed=speed)

    start = time.perf_counter()
    films = [map_film(w, tilt) for w in MAP_SPEEDS]
    models = [model_at(f, w) for f, w in zip(films, MAP_SPEEDS)]
    modes = [natural_modes(m) for m in models]
    campbell_from_modes(MAP_SPEEDS, modes, models[0].M, [1, 2], 0.05)
    harmonic_response(MAP_SPEEDS, models, loads, modes)
    if tilt:
        stability_onset(MAP_SPEEDS, films, model_at, modes)
    return time.perf_counter() - start


def compare_map(repeats: int = 3) -> None:
    best = dict.fromkeys(MAP_VARIANTS, math.inf)
    for _ in range(repeats):
        for variant in MAP_VARIANTS:
            best[variant] = min(best[variant], run_map(variant))
    print(f"map dynamics, {MAP_SPEEDS.size} speeds (model, modes, Campbell, harmonic response; "
          f"tilt: + onset), best of {repeats}:")
    for variant, seconds in best.items():
        print(f"  {variant:<24s}{seconds:.3f} s")
    paper, before, bodies = best.values()
    print(f"  ratio tilt (before) / paper: {before / paper:.2f} (target <= 1.5)")
    print(f"  ratio bodies / before:       {bodies / before:.2f} (target <= 1.2)")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--small", action="store_true", help="CI size: 0.5 s, solve_ivp over 5 ms")
    parser.add_argument("--map", action="store_true", help="the map's ratios only")
    args = parser.parse_args()
    if not args.map:
        duration, window = (0.5, 0.005) if args.small else (5.0, 0.05)
        for name, film in FILMS.items():
            compare(name, film, duration, window)
    compare_map()


if __name__ == "__main__":
    main()
