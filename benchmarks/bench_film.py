"""Film benchmark: the film jobs of one speed against a bare scikit-fem solve of the same size, and
the mass-conserving film's solve over the polar grid sizes against one spsolve of each size.

    python benchmarks/bench_film.py                                      # small, a minute
    python benchmarks/bench_film.py --cases "JFO, balanced gap"          # its jobs only (CI)
    python benchmarks/bench_film.py --radial 48 --circumferential 768 --repeats 3  # 1.5e5 unknowns
    python benchmarks/bench_film.py sizes --repeats 3     # polar grids 16 x 192 ... 192 x 3072
    python benchmarks/bench_film.py sizes --grids 250x4000 --repeats 1   # 1e6 nodes, by hand
    python benchmarks/bench_film.py thermal --repeats 2   # thermal films in one process
    python benchmarks/bench_film.py impedance --grids 16x192 96x1536   # the film's impedance
    python benchmarks/bench_film.py roughness --grids 16x192 48x768 --repeats 3  # flow factors
    python benchmarks/bench_film.py homogenisation --pixels 512   # a surface's flow factors

Each measurement of the first form is a separate process, timed from the outside
(``timing.measure_command``: wall time, and the CPU time of the process and its children, the
steadier figure on a shared machine), so interpreter start-up and imports count the same for all;
with ``--repeats N`` the baseline and the film jobs are run in turn N times and each keeps its
best. With ``--radial R --circumferential C``:

- baseline: import scikit-fem, build the P2 annulus of R x C cells, assemble the Reynolds operator
  once, solve it once with scipy.sparse.linalg.spsolve ((2R + 1) 2C unknowns);
- the bare films, in a ``python`` process each (they report stage timings and solver figures as
  JSON): the default config face (coning 1.5e-4, waviness 0.5 µm × 3, p_cav = 0) at 1600 rpm,
  the full coefficient set: the mass-conserving film (JFO) on the polar grid of 2R x 2C cells
  (the same (2R + 1) 2C nodes), at the imposed gap and at the balanced one; the Reynolds film on
  the P2 mesh, cavitating and not (all isothermal at 0.03 Pa s); the balanced JFO film at its
  thermal equilibrium (ISO VG 32): the global model, the rings, the rings with thermal coning,
  each against the isothermal balanced job (issue 15: global <= 1.5x, rings <= 2.5x);
- film job, ...: the workflow's film job of the same cases as a whole process, ``snakemake -j1
  results/bench/film/1600rpm.h5`` (its mesh made beforehand, untimed): Snakemake start-up,
  config check, mesh read, solve, HDF5 result and ParaView files written. These are the figures
  the limits apply to; the balanced job's is against the imposed-gap JFO job.

``thermal``: in one process, at the default mesh (config/config.yaml's 16 × 192), the balanced
film of ``sealio.stages.thermal_film_at`` at 1600 rpm from cold (the model built beforehand,
best of ``--repeats``, CPU time) of each thermal case against the isothermal balanced film; then
the film loop of a map, ``sealio.stages.map_films`` over 1000–1180 rpm in steps of 20 (each speed
warm-started from the last), per speed, against the isothermal one.

``sizes``: per polar grid, in a fresh process, the build of the mass-conserving ``FilmModel``,
one imposed-gap solve of the default face at 1600 rpm (cold, from the coarse levels: the first,
and the best of ``--repeats`` on the same model), the same solve warm (started from the film 1 %
slower, as in a speed map; best of ``--repeats``), and one ``spsolve`` of the Reynolds operator
on the same grid's interior nodes (best of ``--repeats``; a grid whose solve takes less than a
second is repeated more, up to ``MORE_REPEATS``), in process, wall and CPU; then the
growth exponent k of the solve (time ∝ n^k, least squares over the grids of 9e3 nodes and
more).
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from timing import Timing, measure_command, measure_snakemake, run_snakemake

from sealio.speeds import speed_rad_s

FACE = dict(inner_radius=0.0315, outer_radius=0.0375, film_thickness=3.43e-6, coning=1.5e-4,
            waviness_amplitude=0.5e-6, waviness_count=3)
VISCOSITY = 0.03  # Pa s
PRESSURES = dict(inner=1.0e5, outer=5.0e5)  # Pa
SPEED_RPM = 1600
SPEED = speed_rad_s(SPEED_RPM)  # rad/s
#: The isothermal film at 0.03 Pa s (the default study is thermal), without its impedance (the
#: cases whose limits came before it; "JFO, imposed gap, impedance" measures its cost).
NO_IMPEDANCE = "impedance: {enabled: false}\ndynamics: {film_element: coefficients}\n"
ISOTHERMAL = "thermal: {model: isothermal, deformation: false}\n" + NO_IMPEDANCE
#: The thermal films: ISO VG 32 (Walther), one face temperature (global, conductance from the
#: rings) or the rings' conduction, with and without thermal coning.
THERMAL = ("fluid: {cavitation_model: jfo, viscosity_law: walther}\noperating: {gap: balanced}\n"
           + NO_IMPEDANCE)
#: The cases: (config lines of the study, the limit of its job's wall time, what it is a ratio
#: to: "baseline" or another case). The mesh line is added per case (JFO: 2R x 2C).
CASES = {
    "JFO, imposed gap": ("fluid: {cavitation_model: jfo, viscosity_law: constant}\n"
                         "operating: {gap: imposed}\n" + ISOTHERMAL, 2.0, "baseline"),
    "JFO, balanced gap": ("fluid: {cavitation_model: jfo, viscosity_law: constant}\n"
                          "operating: {gap: balanced}\n" + ISOTHERMAL, 1.3,
                          "JFO, imposed gap"),
    "JFO, imposed gap, impedance": ("fluid: {cavitation_model: jfo, viscosity_law: constant}\n"
                                    "operating: {gap: imposed}\n"
                                    "thermal: {model: isothermal, deformation: false}\n", 1.5,
                                    "JFO, imposed gap"),
    "Reynolds, cavitating": ("fluid: {cavitation_model: reynolds, viscosity_law: constant}\n"
                             "operating: {gap: imposed}\n" + ISOTHERMAL, 8.0, "baseline"),
    "Reynolds, no cavitation": ("fluid: {cavitation_pressure: null, viscosity_law: constant}\n"
                                "operating: {gap: imposed}\n" + ISOTHERMAL, 2.0, "baseline"),
    "JFO, balanced, global": (THERMAL + "thermal: {model: global, deformation: false}\n", 1.5,
                              "JFO, balanced gap"),
    "JFO, balanced, rings": (THERMAL + "thermal: {model: rings, deformation: false}\n", 2.5,
                             "JFO, balanced gap"),
    "JFO, balanced, rings + coning": (THERMAL + "thermal: {model: rings, deformation: true}\n",
                                      2.5, "JFO, balanced gap"),
}


def mesh_of(case: str, radial: int, circumferential: int) -> tuple[int, int, int]:
    """(radial, circumferential, order) of a case: the polar grid of the JFO film has the P2
    mesh's nodes as its vertices."""
    if case.startswith("JFO"):
        return 2 * radial, 2 * circumferential, 1
    return radial, circumferential, 2


def baseline(radial: int, circumferential: int) -> dict:
    """One assembly and one spsolve of the Reynolds operator on the P2 annulus, nothing else."""
    import numpy as np
    from scipy.sparse.linalg import spsolve
    from skfem import Basis, BilinearForm, ElementTriP2, condense
    from skfem.helpers import dot, grad

    from fem.film.mesh import annulus_mesh, boundary_circles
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


def film(case: str, radial: int, circumferential: int) -> dict:
    """One bare film of `case` at 1600 rpm: its stage timings and solver figures."""
    from sealio import stages

    cfg = study_config(case, dict(zip(("radial", "circumferential", "order"),
                                      mesh_of(case, radial, circumferential))))
    started = time.perf_counter()
    result = stages.film_at(cfg, stages.film_model(cfg), SPEED_RPM)
    return {"unknowns": result.unknowns, "in_process": time.perf_counter() - started,
            "timings": result.timings, "iterations": result.active_set_iterations,
            "balance_iterations": result.balance_iterations, "gap": result.gap,
            "complementarity_residual": result.complementarity_residual,
            "load": result.load, "stiffness": result.stiffness, "damping": result.damping,
            "leakage": result.leakage_inner, "cavitation_fraction": result.cavitation_fraction}


def film_job(case: str, radial: int, circumferential: int, repeats: int) -> list[Timing]:
    """The ``Timing`` of each of ``repeats`` runs of the workflow's film job of `case`, as a
    whole process (the result file removed between runs)."""
    with tempfile.TemporaryDirectory(prefix="sealdyn-bench-") as folder:
        workdir = Path(folder)
        study = workdir / "bench.yaml"
        cells = mesh_of(case, radial, circumferential)
        study.write_text(
            f"study: bench\nspeeds_rpm: [{SPEED_RPM}]\n" + CASES[case][0]
            + f"mesh: {{radial: {cells[0]}, circumferential: {cells[1]}, order: {cells[2]}}}\n")
        run_snakemake(workdir, study, "-j1", targets=("results/bench/mesh/face.vtu",))
        target = f"results/bench/film/{SPEED_RPM}rpm.h5"
        timings = []
        for _ in range(repeats):
            (workdir / target).unlink(missing_ok=True)
            timings.append(measure_snakemake(workdir, study, "-j1", targets=(target,)))
        written = (workdir / "results/bench/logs/film" / f"{SPEED_RPM}rpm.log").read_text()
        print(f"    film job log ({case}):")
        print("".join(f"      {line}\n" for line in written.splitlines()), end="")
        return timings


def _best(timings: list[Timing]) -> Timing:
    return Timing(min(t.wall for t in timings), min(t.cpu for t in timings))


def with_references(cases) -> list[str]:
    """`cases` and every case a ratio of theirs is taken against, in CASES' order."""
    wanted = set(cases)
    for case in cases:
        while CASES[case][2] != "baseline":
            case = CASES[case][2]
            wanted.add(case)
    return [case for case in CASES if case in wanted]


def compare(radial: int, circumferential: int, repeats: int, cases=tuple(CASES)) -> None:
    """Time the baseline, the bare solves and the workflow's film jobs of `cases` (with the
    cases they are compared with); print the table."""
    size = ["--radial", str(radial), "--circumferential", str(circumferential)]
    cases = with_references(cases)
    measured = {}
    timing, output = measure_command([sys.executable, __file__, "baseline", *size])
    measured["baseline"] = {"timing": timing, **json.loads(output)}
    for case in cases:
        timing, output = measure_command([sys.executable, __file__, "film", "--case", case,
                                          *size])
        measured[case] = {"timing": timing, **json.loads(output)}
    # the baseline again beside the jobs, in turn, so that the load of the machine is shared
    baselines, jobs = [measured["baseline"]["timing"]], {case: [] for case in cases}
    for _ in range(repeats):
        baselines.append(measure_command([sys.executable, __file__, "baseline", *size])[0])
        for case in cases:
            jobs[case] += film_job(case, radial, circumferential, 1)
    reference = _best(baselines)
    jobs = {case: _best(timings) for case, timings in jobs.items()}
    print(f"P2 mesh {radial} x {circumferential}: {measured['baseline']['unknowns']} unknowns; "
          f"JFO polar grid {2 * radial} x {2 * circumferential}; best of {repeats}")
    print(f"{'baseline':>36}: {reference.wall:7.2f} s wall, {reference.cpu:7.2f} s CPU")
    for name, figures in measured.items():
        if "timings" not in figures:
            continue
        stages = ", ".join(f"{stage} {seconds:.2f}"
                           for stage, seconds in figures["timings"].items())
        print(f"{name:>36}: {figures['timing'].wall:7.2f} s wall ({figures['in_process']:.2f} s "
              f"in process); {figures['unknowns']} unknowns, {figures['iterations']} solver and "
              f"{figures['balance_iterations']} balance iterations; stages: {stages}")
    for case, timing in jobs.items():
        _, limit, against = CASES[case]
        base = reference if against == "baseline" else jobs[against]
        print(f"{'film job, ' + case:>36}: {timing.wall:7.2f} s wall, {timing.cpu:7.2f} s CPU; "
              f"{timing.wall / base.wall:.2f}x {against} wall, {timing.cpu / base.cpu:.2f}x CPU "
              f"(limit {limit:g}x)")
    for case in cases:
        figures = measured[case]
        print(f"{case}: h0 = {figures['gap']:.6g} m, W = {figures['load']:.6g} N, k_e = "
              f"{figures['stiffness']:.6g} N/m, c_e = {figures['damping']:.6g} N s/m, leakage "
              f"{figures['leakage']:.4g} m3/s, cavitated {figures['cavitation_fraction']:.3f}, "
              f"residual {figures['complementarity_residual']:.2e} Pa")


#: The cases of ``thermal``: the isothermal balanced film and the thermal ones (issue 15's
#: limits on the ratio: global 1.5, rings 2.5, rings + coning 2.5).
THERMAL_CASES = ("JFO, balanced gap", "JFO, balanced, global", "JFO, balanced, rings",
                 "JFO, balanced, rings + coning")
#: The speeds (rpm) of the map's film loop in ``thermal``.
MAP_SPEEDS = tuple(range(1000, 1200, 20))


def study_config(case: str, mesh: dict | None = None) -> dict:
    """The validated config of `case`: config/config.yaml with the case's lines merged as
    --configfile would, and ``mesh`` (None: the config's own)."""
    import yaml

    from sealio.config import load_config

    repository = Path(__file__).resolve().parents[1]
    cfg = yaml.safe_load((repository / "config" / "config.yaml").read_text())
    for section, values in yaml.safe_load(CASES[case][0]).items():
        cfg[section] = {**cfg.get(section, {}), **values}
    if mesh is not None:
        cfg["mesh"] = mesh
    return load_config(cfg, repository / "workflow" / "schemas" / "config.schema.yaml")


def thermal(repeats: int) -> None:
    """The thermal films against the isothermal one, in this process (see the module)."""
    from sealio import stages

    rows = {}
    for case in THERMAL_CASES:
        cfg = study_config(case)
        model = stages.film_model(cfg)
        single = []
        for _ in range(repeats):
            start = _clocks()
            film, _ = stages.thermal_film_at(cfg, model, SPEED_RPM)
            single.append(_since(start))
        stages.map_films(cfg, MAP_SPEEDS[:1])  # the rings' meshes and factorisations cached
        sweep = []
        for _ in range(repeats):
            start = _clocks()
            films = stages.map_films(cfg, MAP_SPEEDS)
            sweep.append(_since(start))
        rows[case] = (_best(single), _best(sweep), film, films)
    base_single, base_sweep = rows[THERMAL_CASES[0]][:2]
    print(f"thermal films in one process (default mesh, best of {repeats}; CPU time, ratios to "
          f"the isothermal balanced film)")
    for case, (single, sweep, film, films) in rows.items():
        limit = CASES[case][1] if case != THERMAL_CASES[0] else 1.0
        per_speed = sweep.cpu / len(MAP_SPEEDS)
        iterations = "/".join(str(f.thermal_iterations) for f in (film, films[-1]))
        print(f"{case:>32}: {SPEED_RPM} rpm cold {single.cpu:6.2f} s CPU ({single.wall:6.2f} s "
              f"wall), {single.cpu / base_single.cpu:4.2f}x (limit {limit:g}x); map "
              f"{per_speed:6.3f} s CPU per speed, {sweep.cpu / base_sweep.cpu:4.2f}x; "
              f"thermal iterations cold/warm {iterations}; h0 {film.gap:.6e} m, T_max "
              f"{film.temperature_max:.4f} K, k_e {film.stiffness:.5e}, k_qs "
              f"{film.quasi_static_stiffness:.5e} N/m", flush=True)


#: The warm solve of ``sizes`` starts from the film at this fraction of the speed (a step of a
#: speed map).
WARM_STEP = 0.99

#: ``sizes`` repeats the solves of a grid (cold, warm, spsolve) up to this many times, as many as
#: a second of cold solves holds (at least ``--repeats``).
MORE_REPEATS = 20

#: The polar grids of ``sizes``: 3.3e3 (the default mesh) to 5.9e5 nodes.
GRIDS = ((16, 192), (24, 384), (48, 768), (96, 1536), (136, 2176), (192, 3072))


def _clocks():
    return time.perf_counter(), time.process_time()


def _since(start) -> Timing:
    wall, cpu = _clocks()
    return Timing(wall - start[0], cpu - start[1])


def jfo_solve(radial: int, circumferential: int, repeats: int) -> dict:
    """In one process: the mass-conserving FilmModel of the polar grid, its imposed-gap solves of
    the default face at 1600 rpm, and spsolve of the Reynolds operator on the same interior."""
    from scipy.sparse.linalg import spsolve

    from fem import BoundaryPressures, FaceGeometry, FilmModel, Fluid, MeshOptions
    from fem.film.assembly import assemble_reynolds

    face = FaceGeometry(FACE["inner_radius"], FACE["outer_radius"], FACE["film_thickness"],
                        coning=FACE["coning"], waviness_amplitude=FACE["waviness_amplitude"],
                        waviness_count=FACE["waviness_count"])
    fluid = Fluid(viscosity=VISCOSITY, cavitation_pressure=0.0, cavitation_model="jfo")
    pressures = BoundaryPressures(**PRESSURES)
    start = _clocks()
    model = FilmModel(face, fluid, pressures, MeshOptions(radial, circumferential, order=1))
    build = _since(start)
    solves, warm = [], []
    for _ in range(repeats):
        start = _clocks()
        film = model.solve(SPEED)
        solves.append(_since(start))
    # a small grid's solve takes tens of milliseconds, which the other process on the shared
    # cores can double: more repeats there, up to a second of solves (counted by the fastest so
    # far: the first solve also builds the model's pattern and orders)
    fastest = min(solve.cpu for solve in solves)
    repeats = max(repeats, min(MORE_REPEATS, int(1.0 / max(fastest, 1e-3))))
    for _ in range(repeats - len(solves)):
        start = _clocks()
        film = model.solve(SPEED)
        solves.append(_since(start))
    for _ in range(repeats):
        # a speed map's step: started from the film 1 % slower, the model's last solve
        nearby = model.solve(WARM_STEP * SPEED)
        start = _clocks()
        model.solve(SPEED, warm=nearby)
        warm.append(_since(start))
    system = assemble_reynolds(face, fluid, SPEED, model.basis)
    interior = system.interior_dofs
    pressure = np.zeros(system.basis.N)
    pressure[system.inner_dofs], pressure[system.outer_dofs] = pressures.inner, pressures.outer
    matrix = system.operator[interior][:, interior].tocsc()
    rhs = (system.rhs - system.operator @ pressure)[interior]
    plain = []
    for _ in range(repeats):
        start = _clocks()
        spsolve(matrix, rhs)
        plain.append(_since(start))
    return {"nodes": int(system.basis.N), "build": build, "first": solves[0],
            "solve": _best(solves), "warm": _best(warm), "spsolve": _best(plain),
            "load": film.load, "iterations": film.active_set_iterations}


def sizes(grids, repeats: int) -> None:
    """Time ``jfo_solve`` per grid, each in a fresh process; print the table and the exponent."""
    rows = []
    for radial, circumferential in grids:
        _, output = measure_command([sys.executable, __file__, "solve", "--radial", str(radial),
                                     "--circumferential", str(circumferential), "--repeats",
                                     str(repeats)])
        figures = json.loads(output)
        rows.append(figures)
        build, first, solve, warm, plain = (
            Timing(*figures[key]) for key in ("build", "first", "solve", "warm", "spsolve"))
        print(f"polar grid {radial:4d} x {circumferential:5d}: {figures['nodes']:8d} nodes; "
              f"FilmModel {build.wall:6.3f} s wall {build.cpu:6.3f} s CPU; solve first "
              f"{first.wall:7.3f} s, best {solve.wall:7.3f} s wall {solve.cpu:7.3f} s CPU "
              f"({figures['iterations']} iterations, W {figures['load']:.6g} N); warm "
              f"{warm.wall:7.3f} s wall {warm.cpu:7.3f} s CPU; spsolve "
              f"{plain.wall:7.3f} s wall {plain.cpu:7.3f} s CPU; solve / spsolve "
              f"{solve.wall / plain.wall:5.2f} wall {solve.cpu / plain.cpu:5.2f} CPU", flush=True)
    large = [row for row in rows if row["nodes"] >= 9e3]
    if len(large) >= 2:
        nodes = np.log([row["nodes"] for row in large])
        for key in ("solve", "spsolve"):
            for clock, name in ((0, "wall"), (1, "CPU")):
                slope = np.polyfit(nodes, np.log([row[key][clock] for row in large]), 1)[0]
                print(f"growth exponent of {key} ({name}), time ∝ n^k over "
                      f"{len(large)} grids of 9e3 nodes and more: k = {slope:.2f}")


def impedance(grids, repeats: int) -> None:
    """The film's impedance (``fem.film.impedance``) per polar grid, in this process, CPU time,
    best of ``repeats``: the imposed-gap JFO film of the default face at 1600 rpm with all its
    coefficients, Z at one frequency (100 Hz) against that solve, and the film with its
    impedance sampled and reduced (``ImpedanceOptions()``) against the film without."""
    from fem import FaceGeometry, FilmModel, Fluid, MeshOptions, BoundaryPressures
    from fem.film.coefficients import COORDINATES
    from fem.film.impedance import ImpedanceOptions

    for radial, circumferential in grids:
        model = FilmModel(FaceGeometry(**FACE), Fluid(viscosity=VISCOSITY, cavitation_pressure=0.0),
                          BoundaryPressures(**PRESSURES), MeshOptions(radial, circumferential))
        model.solve(SPEED)  # the model's caches (pattern, coarse levels) outside the timings

        def best(work):
            times = []
            for _ in range(repeats):
                started = time.process_time()
                result = work()
                times.append(time.process_time() - started)
            return min(times), result

        plain, _ = best(lambda: model.solve(SPEED))
        solved = model._solved(SPEED, None, 0.0, None, None, COORDINATES)
        Z = solved.impedance(solved.stiffness_matrix(), solved.damping_matrix())
        one, _ = best(lambda: Z(2j * np.pi * 100.0))
        full, film = best(lambda: model.solve(SPEED, impedance=ImpedanceOptions()))
        print(f"polar grid {radial:4d} x {circumferential:5d} ({film.unknowns} nodes): film "
              f"{plain:.3f} s CPU; Z at one frequency {one:.4f} s = {one / plain:.2f}x the film; "
              f"the film with its impedance ({film.impedance_frequency.size} frequencies, "
              f"{film.impedance_order} states, error {film.impedance_error:.2g}) {full:.3f} s = "
              f"{full / plain:.2f}x", flush=True)


def roughness(grids, repeats: int) -> None:
    """The film with Patir & Cheng's flow factors against the smooth film (issue 28: <= 1.3x),
    per polar grid, in this process, CPU time, best of ``repeats``: the imposed-gap JFO film of
    the default face at 1600 rpm with all its coefficients, and the balanced one, both with the
    default study's roughness (σ 0.32 µm, isotropic) and without."""
    from dataclasses import replace

    from fem import BoundaryPressures, FaceGeometry, FilmModel, Fluid, MeshOptions
    from fem.parameters import Roughness

    rough = Roughness("patir_cheng", 0.32e-6, 1.0, 0.5)
    for radial, circumferential in grids:
        models = {name: FilmModel(replace(FaceGeometry(**FACE), roughness=faces),
                                  Fluid(viscosity=VISCOSITY, cavitation_pressure=0.0),
                                  BoundaryPressures(**PRESSURES), MeshOptions(radial, circumferential))
                  for name, faces in (("smooth", Roughness()), ("rough", rough))}
        # a closing force that neither film carries at the start: both balance
        closing = 1.2 * models["smooth"].solve(SPEED).load
        best = {}
        for _ in range(repeats):
            for name, model in models.items():
                for kind, work in (("imposed", lambda: model.solve(SPEED)),
                                   ("balanced", lambda: model.balance(SPEED, closing))):
                    started = time.process_time()
                    work()
                    best[name, kind] = min(best.get((name, kind), np.inf),
                                           time.process_time() - started)
        for kind in ("imposed", "balanced"):
            print(f"polar grid {radial:4d} x {circumferential:5d}, {kind} gap: smooth "
                  f"{best['smooth', kind]:.3f} s CPU, with flow factors {best['rough', kind]:.3f} "
                  f"s = {best['rough', kind] / best['smooth', kind]:.2f}x (limit 1.3)", flush=True)


def homogenisation(pixels: int) -> None:
    """The pressure flow factors of a generated isotropic Gaussian height map of ``pixels`` ×
    ``pixels`` over 12 separations H = 0.5 .. 6, both directions (issue 28: a 512 × 512 map in
    <= 60 s), in this process, CPU time, against one ``spsolve`` of the patch's matrix at H = 3."""
    from scipy.sparse import identity
    from scipy.sparse.linalg import spsolve

    from fem.film.homogenisation import gaussian_surface, pressure_flow_factors
    from fem.film.roughness import pressure_flow

    sigma = 1.0e-6
    patch = gaussian_surface(pixels, 1.0, sigma, 8.0, 8.0, seed=0)
    separations = np.linspace(0.5, 6.0, 12)
    started = time.process_time()
    factors = [pressure_flow_factors(patch, H * sigma) for H in separations]
    total = time.process_time() - started
    # the baseline: the same size's periodic five-point matrix of the smooth gap, one spsolve
    n = pixels * pixels
    index = np.arange(n).reshape(pixels, pixels)
    from scipy.sparse import coo_matrix
    pairs = [(index, np.roll(index, -1, axis=axis)) for axis in (0, 1)]
    rows = np.concatenate([np.concatenate([a.ravel(), a.ravel(), b.ravel(), b.ravel()])
                           for a, b in pairs])
    columns = np.concatenate([np.concatenate([a.ravel(), b.ravel(), b.ravel(), a.ravel()])
                              for a, b in pairs])
    values = np.concatenate([np.concatenate([np.ones(n), -np.ones(n), np.ones(n), -np.ones(n)])
                             for _ in pairs])
    matrix = coo_matrix((values, (rows, columns)), shape=(n, n)).tocsc() + 1e-12 * identity(n)
    started = time.process_time()
    spsolve(matrix.tocsc(), np.random.default_rng(0).standard_normal(n))
    plain = time.process_time() - started
    for H, (along, across) in zip(separations, factors):
        print(f"H {H:4.2f}: phi_x {along:.4f}, phi_y {across:.4f} (Patir & Cheng "
              f"{pressure_flow(H, 1.0):.4f})")
    print(f"{pixels} x {pixels} pixels, {separations.size} separations, both directions: "
          f"{total:.1f} s CPU (limit 60 s) = {total / plain:.1f}x one spsolve of its size "
          f"({plain:.2f} s)", flush=True)


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mode", nargs="?", default="compare",
                        choices=["compare", "baseline", "film", "sizes", "solve", "thermal",
                                 "impedance", "roughness", "homogenisation"])
    parser.add_argument("--radial", type=int, default=8)
    parser.add_argument("--circumferential", type=int, default=96)
    parser.add_argument("--case", choices=sorted(CASES), default="JFO, imposed gap")
    parser.add_argument("--cases", nargs="+", choices=list(CASES), default=list(CASES),
                        help="the cases compared (with the cases their ratios are taken to)")
    parser.add_argument("--repeats", type=int, default=1)
    parser.add_argument("--pixels", type=int, default=512, help="homogenisation: the patch size")
    parser.add_argument("--grids", nargs="+", default=[f"{r}x{c}" for r, c in GRIDS],
                        help="polar grids of sizes, RADIALxCIRCUMFERENTIAL")
    arguments = parser.parse_args(argv)
    if arguments.mode == "compare":
        compare(arguments.radial, arguments.circumferential, arguments.repeats, arguments.cases)
    elif arguments.mode == "baseline":
        print(json.dumps(baseline(arguments.radial, arguments.circumferential)))
    elif arguments.mode == "film":
        print(json.dumps(film(arguments.case, arguments.radial, arguments.circumferential)))
    elif arguments.mode == "thermal":
        thermal(arguments.repeats)
    elif arguments.mode == "impedance":
        impedance([tuple(int(n) for n in grid.split("x")) for grid in arguments.grids],
                  arguments.repeats)
    elif arguments.mode == "homogenisation":
        homogenisation(arguments.pixels)
    elif arguments.mode == "roughness":
        roughness([tuple(int(n) for n in grid.split("x")) for grid in arguments.grids],
                  arguments.repeats)
    elif arguments.mode == "sizes":
        sizes([tuple(int(n) for n in grid.split("x")) for grid in arguments.grids],
              arguments.repeats)
    else:
        print(json.dumps(jfo_solve(arguments.radial, arguments.circumferential,
                                   arguments.repeats)))


if __name__ == "__main__":
    main()
