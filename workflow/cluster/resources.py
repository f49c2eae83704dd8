"""The SLURM profile's per-rule resources from the benchmark files of finished studies.

    python workflow/cluster/resources.py results/example results/test ...

Every job writes ``results/<study>/benchmarks/<stage>/....tsv`` (Snakemake's ``benchmark:``:
``s`` the wall time of the job's script, ``max_rss`` its largest resident memory, MB). Per rule,
the slowest time and the largest memory over the studies given set (docs/cluster.md):

- ``runtime`` = 3 × (slowest script + 30 s), whole minutes up: a SLURM job also pays two
  Snakemake starts (about 25 s measured on the local cluster), which its time limit counts;
- ``mem_mb`` = 2 × 185 MB + 3 × the largest script RSS, up to 100 MB: a SLURM job holds two
  Snakemake processes (the batch step's and the ``srun`` step's, 185 MB each) beside the script.

Prints the table of docs/cluster.md and the profile's ``set-resources`` lines.
"""

from __future__ import annotations

import argparse
import csv
import math
from pathlib import Path

#: The rule of each benchmark file, by its path under ``benchmarks/`` (workflow/rules/*.smk).
RULES = (
    ("mesh", "mesh.tsv"),
    ("shaft", "shaft.tsv"),
    ("film", "film/*rpm.tsv"),
    ("map_film", "map/*/batch*.tsv"),
    ("dynamics", "dynamics/*rpm.tsv"),
    ("study", "study.tsv"),
    ("speed_figures", "figures/*rpm.tsv"),
    ("study_figures", "figures/study.tsv"),
)

#: s: a SLURM job's own cost beside its script (two Snakemake starts, measured 18-25 s).
JOB_COST = 30.0
#: MB: one Snakemake process of a SLURM job.
SNAKEMAKE_RSS = 185.0
#: Headroom on the slowest time and the largest memory measured.
HEADROOM = 3.0


def measured(studies) -> dict[str, tuple[float, float, int]]:
    """Rule -> (slowest script s, largest max_rss MB, files read) over the ``studies`` folders."""
    found = {}
    for rule, pattern in RULES:
        rows = []
        for study in studies:
            for path in sorted((Path(study) / "benchmarks").glob(pattern)):
                with path.open(newline="") as table:
                    rows.extend(csv.DictReader(table, delimiter="\t"))
        if rows:
            found[rule] = (max(float(row["s"]) for row in rows),
                           max(_megabytes(row["max_rss"]) for row in rows), len(rows))
    return found


def _megabytes(value: str) -> float:
    # a job too short for psutil to sample writes "NA"
    return 0.0 if value in ("", "NA", "-") else float(value)


def resources(seconds: float, megabytes: float) -> tuple[int, int]:
    """(runtime in minutes, mem_mb) of a rule whose slowest script took ``seconds`` and whose
    largest used ``megabytes``."""
    runtime = math.ceil(HEADROOM * (seconds + JOB_COST) / 60.0)
    memory = 100 * math.ceil((2 * SNAKEMAKE_RSS + HEADROOM * megabytes) / 100.0)
    return runtime, memory


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("studies", nargs="+", help="folders results/<study> of finished runs")
    arguments = parser.parse_args(argv)
    found = measured(arguments.studies)
    if not found:
        raise SystemExit(f"no benchmark files under {', '.join(arguments.studies)}/benchmarks")
    print("| rule | slowest script [s] | largest RSS [MB] | runtime [min] | mem_mb |")
    print("| --- | --- | --- | --- | --- |")
    for rule, (seconds, megabytes, _) in found.items():
        runtime, memory = resources(seconds, megabytes)
        print(f"| {rule} | {seconds:.1f} | {megabytes:.0f} | {runtime} | {memory} |")
    print("\nset-resources:")
    for rule, (seconds, megabytes, _) in found.items():
        runtime, memory = resources(seconds, megabytes)
        print(f'  {rule}: {{runtime: "{runtime} * attempt", mem_mb: {memory}, cpus_per_task: 1}}')


if __name__ == "__main__":
    main()
