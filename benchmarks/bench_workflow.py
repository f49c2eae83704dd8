"""Wall time of whole Snakemake runs of the pipeline, each a separate process in a fresh folder.

    python benchmarks/bench_workflow.py           # default study; a 200-speed map with -j1, -j2
    python benchmarks/bench_workflow.py --small   # the test study; an 8-speed map, once (CI)
    python benchmarks/bench_workflow.py --thermal # the 200-speed map, -j2: isothermal / rings

Measures (1) a cold `snakemake -j2` of the study (everything, figures included), (2) a no-op
rerun in the same folder, (3) the study tables of a dense speed map (`study.h5`: the films of the
map, its modes, stability and harmonic response, and one detailed speed; not the figures) run
with -j1 and with -j2 in fresh folders: the wall-time ratio shows whether two jobs really run in
parallel (2 on an idle 2-core machine), and so does the summed job time over the wall time (the
mean number of jobs at once). The map runs are repeated (-j1, -j2 alternately) and the fastest of
each kept, as timeit does: on a shared machine the same run varies by 10-20 %, and the minimum is
the one least disturbed. Per map speed it gives the core-seconds all jobs of the run took (from
Snakemake's per-job benchmark files) beside the bare computation: the seconds the map jobs spent
inside their film loop plus the study job's modes and harmonic response (from the job logs).

With ``--thermal`` it measures instead, in the same run and in turn (best of ``--repeat``), the
dense map with -j2 of the study as it is (the default study: ``thermal.model: rings`` with thermal
coning), of the same study without the coning, and of the isothermal study (``thermal.model:
isothermal``, ``fluid.viscosity_law: constant``), and the ratios of their wall times to the
isothermal one (issue 15: rings <= 2).
"""

from __future__ import annotations

import argparse
import re
import tempfile
from pathlib import Path

import yaml

from timing import REPOSITORY, run_snakemake

DEFAULT_CONFIG = REPOSITORY / "config" / "config.yaml"
SMALL_CONFIG = REPOSITORY / "config" / "test.yaml"
#: The dense map: speeds (start, step) in rpm; 200 speeds, or 8 for --small.
MAP_START, MAP_STEP = 0, 20


def job_seconds(workdir: Path) -> tuple[float, float]:
    """(summed wall time, summed CPU time) in s of all jobs of a run, from Snakemake's per-job
    benchmark files."""
    wall = cpu = 0.0
    for path in workdir.glob("results/*/benchmarks/**/*.tsv"):
        header, values = path.read_text().splitlines()[:2]
        row = dict(zip(header.split("\t"), values.split("\t")))
        wall += float(row["s"])
        cpu += float(row["cpu_time"])
    return wall, cpu


def bare_seconds(workdir: Path) -> float:
    """Seconds the map jobs spent in their film loops and the study job in the map's modes and
    harmonic response: the computation itself, without process start-up, imports and files."""
    total = 0.0
    stages = re.compile(r"(?:films at \d+ speeds.*|modes, stability and harmonic response.*) "
                        r"done in (\d+\.\d+) s")
    for path in [*workdir.glob("results/*/logs/map/*/*.log"),
                 *workdir.glob("results/*/logs/study.log")]:
        total += sum(float(match) for match in stages.findall(path.read_text()))
    return total


#: The studies of ``--thermal``: name and the keys merged over the study's (a --configfile).
THERMAL_STUDIES = {
    "isothermal": "thermal: {model: isothermal, deformation: false}\n"
                  "fluid: {viscosity_law: constant}\n",
    "rings": "thermal: {deformation: false}\n",
    "rings + coning": "",
}


def dense_map(config, jobs: int, speeds: int) -> dict:
    """Figures of a cold run of the study tables of `config` with one detailed speed and a map
    of `speeds` speeds."""
    stop = MAP_START + MAP_STEP * (speeds - 1)
    overrides = ["speeds_rpm=[1200]",
                 f"map={{speeds_rpm: {{start: {MAP_START}, stop: {stop}, step: {MAP_STEP}}}}}"]
    study = yaml.safe_load(Path(config).read_text()).get("study", "example")
    with tempfile.TemporaryDirectory(prefix="sealdyn-bench-") as folder:
        wall = run_snakemake(Path(folder), config, f"-j{jobs}", "--config", *overrides,
                             targets=(f"results/{study}/study.h5",))
        busy, cpu = job_seconds(Path(folder))
        return {"wall": wall, "busy": busy, "cpu": cpu, "bare": bare_seconds(Path(folder))}


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--small", action="store_true",
                        help="config/test.yaml and an 8-speed map instead of the default study")
    parser.add_argument("--repeat", type=int, default=None,
                        help="runs of the map with each -j (default 3, or 1 with --small)")
    parser.add_argument("--thermal", action="store_true",
                        help="the dense map with -j2 of the isothermal, rings and rings + coning "
                             "studies instead")
    args = parser.parse_args(argv)
    config = SMALL_CONFIG if args.small else DEFAULT_CONFIG
    speeds = 8 if args.small else 200
    repeat = args.repeat or (1 if args.small else 3)
    if args.thermal:
        thermal_maps(config, speeds, repeat)
        return

    print(f"study {config.relative_to(REPOSITORY)}")
    with tempfile.TemporaryDirectory(prefix="sealdyn-bench-") as folder:
        cold = run_snakemake(Path(folder), config, "-j2")
        print(f"cold snakemake -j2              {cold:7.1f} s")
        noop = run_snakemake(Path(folder), config, "-j2")
        print(f"no-op rerun                     {noop:7.1f} s")
    trials = {1: [], 2: []}
    for _ in range(repeat):
        for jobs, runs in trials.items():
            runs.append(dense_map(config, jobs, speeds))
    runs = {jobs: min(runs, key=lambda run: run["wall"]) for jobs, runs in trials.items()}
    for jobs, run in runs.items():
        walls = ", ".join(f"{trial['wall']:.1f}" for trial in trials[jobs])
        print(f"{speeds}-speed map tables -j{jobs}       {run['wall']:7.1f} s   (best of {walls})")
        print(f"    jobs at once on average {run['busy'] / run['wall']:4.2f}; {run['cpu'] / speeds:.3f} core-s per "
              f"speed (bare computation {run['bare'] / speeds:.3f} s per speed)")
    print(f"ratio -j1 / -j2                 {runs[1]['wall'] / runs[2]['wall']:7.2f}")


def thermal_maps(config, speeds: int, repeat: int) -> None:
    """The dense map with -j2 of each of THERMAL_STUDIES, in turn, best of ``repeat``."""
    print(f"study {config.relative_to(REPOSITORY)}: {speeds}-speed map tables with -j2")
    trials = {name: [] for name in THERMAL_STUDIES}
    with tempfile.TemporaryDirectory(prefix="sealdyn-bench-") as folder:
        studies = {}
        for number, (name, keys) in enumerate(THERMAL_STUDIES.items()):
            studies[name] = Path(folder) / f"thermal_{number}.yaml"
            merged = yaml.safe_load(Path(config).read_text())
            for section, values in (yaml.safe_load(keys) or {}).items():
                merged[section] = {**merged.get(section, {}), **values}
            studies[name].write_text(yaml.safe_dump(merged))
        for _ in range(repeat):
            for name, study in studies.items():
                trials[name].append(dense_map(study, 2, speeds))
    runs = {name: min(runs, key=lambda run: run["wall"]) for name, runs in trials.items()}
    base = runs["isothermal"]
    for name, run in runs.items():
        walls = ", ".join(f"{trial['wall']:.1f}" for trial in trials[name])
        print(f"{name:>15}: {run['wall']:7.1f} s wall (best of {walls}), "
              f"{run['wall'] / base['wall']:4.2f}x isothermal; {run['cpu'] / speeds:.3f} "
              f"core-s per speed ({run['cpu'] / base['cpu']:4.2f}x), bare computation "
              f"{run['bare'] / speeds:.3f} s per speed ({run['bare'] / base['bare']:4.2f}x)",
              flush=True)


if __name__ == "__main__":
    main()
