"""Tilt benchmark: what the film's 3×3 stiffness and damping over (z, ay, az) add to a film job.

    python benchmarks/bench_tilt.py                 # the default study's mesh (16 x 192, P2)
    python benchmarks/bench_tilt.py --repeat 5

Each measurement is a separate process, timed by wall clock from the outside
(``timing.time_command``), so interpreter start-up and imports count the same for all: the film
of the default config (balanced gap, asperity contact) at 1600 rpm, the JFO film on its polar grid
and the Reynolds (Swift–Stieber) film on the P2 mesh, its result written to a film file as the
workflow's film job does. The baseline is the same process with the tilt coefficients switched
off: the stiffness back to its (z, z) entry alone at every gap of the balance and the damping to
c_e (the matrices reported as NaN), i.e. the film job as it was before them. Best of ``--repeat``
alternating runs each, single-threaded BLAS as in the workflow's jobs. Reported: the process
ratio, and 1 + the time the tilt coefficients add to the job's coefficients stage over the job
without them (``added``; each gap of the balance adds only two dot products, the moments of the
axial column), the figure the limit 1.30 (issue 16) applies to: on a machine shared with other
work the process times scatter by more than the tilt costs. The process leaves out Snakemake's
start-up and the ParaView files of the job, which makes the ratios upper bounds of the job's.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
from pathlib import Path

from timing import REPOSITORY, time_command

LIMIT = 1.30
CONFIG = REPOSITORY / "config" / "config.yaml"
SCHEMA = REPOSITORY / "workflow" / "schemas" / "config.schema.yaml"
CASES = {"JFO": "jfo", "Reynolds": "reynolds"}
SPEED_RPM = 1600


def _switch_off_tilt() -> None:
    """The film job without the tilt coefficients: k_e alone at each gap, c_e alone, the other
    entries NaN."""
    import numpy as np

    from fem import solve
    from fem.film import coefficients

    damping_matrix = coefficients.film_damping_matrix

    def axial_stiffness(system, pressure, transport_sensitivity, solve_pressure_change):
        stiffness = coefficients.film_stiffness(system, pressure, transport_sensitivity(None),
                                                solve_pressure_change)
        return stiffness, lambda: np.full((3, 3), np.nan)

    def axial_damping(system, solve_free):
        matrix = np.full((3, 3), np.nan)
        matrix[0, 0] = damping_matrix(system, solve_free, ("z",))[0, 0]
        return matrix

    solve._stiffness = axial_stiffness
    coefficients.film_damping_matrix = axial_damping


def film_job(cavitation: str, tilt: bool) -> dict:
    """One film job in this process: solve, result, film file; its stage timings as JSON."""
    if not tilt:
        _switch_off_tilt()
    import numpy as np

    from sealio import film_file, stages
    from sealio.config import load_config
    from sealio.params import film_params

    cfg = load_config(CONFIG, SCHEMA)
    cfg["fluid"]["cavitation_model"] = cavitation
    cfg = load_config(cfg, SCHEMA)
    film = stages.film_at(cfg, stages.film_model(cfg), SPEED_RPM)
    with tempfile.TemporaryDirectory() as folder:
        film_file.write(film, Path(folder) / f"{SPEED_RPM}rpm.h5", film_params(cfg))
    return {"timings": film.timings, "unknowns": film.unknowns,
            "finite_matrices": bool(np.isfinite(film.film_stiffness_matrix[1, 1]))}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--job", choices=CASES.values(), help=argparse.SUPPRESS)
    parser.add_argument("--without-tilt", action="store_true", help=argparse.SUPPRESS)
    arguments = parser.parse_args()
    if arguments.job:
        print(json.dumps(film_job(arguments.job, not arguments.without_tilt)))
        return
    # single-threaded BLAS, as the workflow runs its jobs (workflow/rules/common.smk)
    for variable in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(variable, "1")
    print(f"film job at {SPEED_RPM} rpm, default config; best of {arguments.repeat} "
          f"alternating processes each")
    print(f"{'case':<10} {'without [s]':>12} {'with [s]':>10} {'ratio':>7}  "
          f"{'coefficients stage without / with [s]':>38} {'added':>7} {'limit':>6}")
    failed = False
    for case, cavitation in CASES.items():
        best = {True: float("inf"), False: float("inf")}
        stage = {True: float("inf"), False: float("inf")}
        for _ in range(arguments.repeat):
            for tilt in (False, True):
                command = [sys.executable, __file__, "--job", cavitation]
                if not tilt:
                    command.append("--without-tilt")
                seconds, output = time_command(command)
                report = json.loads(output)
                assert report["finite_matrices"] == tilt, report
                best[tilt] = min(best[tilt], seconds)
                stage[tilt] = min(stage[tilt], report["timings"]["coefficients"])
        # the tilt coefficients' own time over the job's: the process ratio beside it carries
        # the noise of a shared machine (seconds either way), the stage difference much less
        added = (stage[True] - stage[False]) / best[False]
        failed |= 1.0 + added > LIMIT
        print(f"{case:<10} {best[False]:>12.2f} {best[True]:>10.2f} "
              f"{best[True] / best[False]:>7.3f}  "
              f"{f'{stage[False]:.3f} / {stage[True]:.3f}':>38} {1.0 + added:>7.3f} "
              f"{LIMIT:>6.2f}")
    if failed:
        sys.exit(f"the tilt coefficients add more than {LIMIT - 1:.0%} to a film job")


if __name__ == "__main__":
    main()
