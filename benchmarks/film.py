"""Film benchmark: the film job of one speed against a bare scikit-fem solve of the same size.

    python benchmarks/film.py                                      # small, seconds (CI)
    python benchmarks/film.py --radial 48 --circumferential 768    # about 1.5e5 P2 unknowns

Each measurement is a separate ``python`` process, timed by wall clock from the outside
(``time_command``), so interpreter start-up and imports count the same for both:

- baseline: import scikit-fem, build the P2 annulus, assemble the Reynolds operator once, solve it
  once with scipy.sparse.linalg.spsolve;
- film, cavitating: ``solve_film`` of the default config face (coning 1.5e-4, waviness 0.5 µm × 3,
  p_cav = 0) at 1600 rpm, the full coefficient set;
- film, no cavitation: the same with ``cavitation_pressure=None``.

The film processes report their stage timings, unknowns and active-set iterations as JSON.
"""

from __future__ import annotations

import argparse
import json
import math
import subprocess
import sys
import time

FACE = dict(inner_radius=0.0315, outer_radius=0.0375, film_thickness=3.43e-6, coning=1.5e-4,
            waviness_amplitude=0.5e-6, waviness_count=3)
VISCOSITY = 0.03  # Pa s
PRESSURES = dict(inner=1.0e5, outer=5.0e5)  # Pa
SPEED = 2.0 * math.pi * 1600 / 60  # rad/s
# ratios to the baseline the film job must stay within (issue 2)
LIMITS = {"cavitating": 8.0, "no cavitation": 2.0}


def time_command(command: list[str]) -> tuple[float, str]:
    """Wall time (s) of ``command`` run as a subprocess, and its standard output."""
    started = time.perf_counter()
    finished = subprocess.run(command, check=True, capture_output=True, text=True)
    return time.perf_counter() - started, finished.stdout


def baseline(radial: int, circumferential: int) -> dict:
    """One assembly and one spsolve of the Reynolds operator on the P2 annulus, nothing else."""
    import numpy as np
    from scipy.sparse.linalg import spsolve
    from skfem import Basis, BilinearForm, ElementTriP2, condense
    from skfem.helpers import dot, grad

    from fem.mesh import annulus_mesh, boundary_circles
    from fem.parameters import MeshOptions

    started = time.perf_counter()
    mesh = annulus_mesh(FACE["inner_radius"], FACE["outer_radius"],
                        MeshOptions(radial, circumferential, order=2))
    basis = Basis(mesh, ElementTriP2(), intorder=4)
    x, y = np.asarray(basis.global_coordinates())
    gap = (FACE["film_thickness"] + FACE["coning"] * (np.hypot(x, y) - FACE["inner_radius"])
           + FACE["waviness_amplitude"] * np.cos(FACE["waviness_count"] * np.arctan2(y, x)))

    @BilinearForm
    def reynolds(p, v, w):
        return w.conductance * dot(grad(p), grad(v))

    operator = reynolds.assemble(basis, conductance=gap ** 3 / (12 * VISCOSITY))
    inner, outer = boundary_circles(mesh, FACE["inner_radius"], FACE["outer_radius"])
    pressure = basis.zeros()
    pressure[basis.get_dofs(inner).all()] = PRESSURES["inner"]
    outer_dofs = basis.get_dofs(outer).all()
    pressure[outer_dofs] = PRESSURES["outer"]
    dirichlet = np.concatenate((basis.get_dofs(inner).all(), outer_dofs))
    matrix, rhs, _, interior = condense(operator, np.zeros(basis.N), x=pressure, D=dirichlet)
    pressure[interior] = spsolve(matrix, rhs)
    return {"unknowns": int(basis.N), "in_process": time.perf_counter() - started}


def film(radial: int, circumferential: int, cavitation: bool) -> dict:
    """solve_film of the default face at 1600 rpm; its stage timings and solver figures."""
    from fem import BoundaryPressures, FaceGeometry, Fluid, MeshOptions, solve_film

    started = time.perf_counter()
    result = solve_film(FaceGeometry(**FACE),
                        Fluid(VISCOSITY, cavitation_pressure=0.0 if cavitation else None),
                        BoundaryPressures(**PRESSURES), SPEED,
                        mesh=MeshOptions(radial, circumferential, order=2))
    return {"unknowns": result.unknowns, "in_process": time.perf_counter() - started,
            "timings": result.timings, "active_set_iterations": result.active_set_iterations,
            "complementarity_residual": result.complementarity_residual,
            "load": result.load, "stiffness": result.stiffness, "damping": result.damping,
            "cavitation_fraction": result.cavitation_fraction}


def compare(radial: int, circumferential: int) -> None:
    """Time the three processes and print the table."""
    size = ["--radial", str(radial), "--circumferential", str(circumferential)]
    runs = {
        "baseline": [sys.executable, __file__, "baseline", *size],
        "cavitating": [sys.executable, __file__, "film", *size],
        "no cavitation": [sys.executable, __file__, "film", "--no-cavitation", *size],
    }
    measured = {}
    for name, command in runs.items():
        wall, output = time_command(command)
        measured[name] = {"wall": wall, **json.loads(output)}
    reference = measured["baseline"]["wall"]
    print(f"mesh {radial} x {circumferential}, P2: {measured['baseline']['unknowns']} unknowns")
    for name, figures in measured.items():
        line = f"{name:>14}: {figures['wall']:7.2f} s wall ({figures['in_process']:.2f} s solve)"
        if name in LIMITS:
            ratio = figures["wall"] / reference
            stages = ", ".join(f"{stage} {seconds:.2f}"
                               for stage, seconds in figures["timings"].items())
            line += (f", {ratio:.2f}x baseline (limit {LIMITS[name]:g}x), "
                     f"{figures['active_set_iterations']} active-set iterations; "
                     f"stages: {stages}")
        print(line)
    cavitating = measured["cavitating"]
    print(f"cavitating film: W = {cavitating['load']:.6g} N, k_e = {cavitating['stiffness']:.6g} "
          f"N/m, c_e = {cavitating['damping']:.6g} N s/m, cavitated "
          f"{cavitating['cavitation_fraction']:.3f}, residual "
          f"{cavitating['complementarity_residual']:.2e} Pa")


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mode", nargs="?", default="compare", choices=["compare", "baseline",
                                                                       "film"])
    parser.add_argument("--radial", type=int, default=8)
    parser.add_argument("--circumferential", type=int, default=96)
    parser.add_argument("--no-cavitation", action="store_true")
    arguments = parser.parse_args(argv)
    if arguments.mode == "compare":
        compare(arguments.radial, arguments.circumferential)
    elif arguments.mode == "baseline":
        print(json.dumps(baseline(arguments.radial, arguments.circumferential)))
    else:
        print(json.dumps(film(arguments.radial, arguments.circumferential,
                              not arguments.no_cavitation)))


if __name__ == "__main__":
    main()
