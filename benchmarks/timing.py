"""Wall-clock timing of whole processes, shared by the benchmark scripts.

Every figure the benchmarks report is the wall time of a separate process timed from outside, so
that interpreter start-up and imports count the same for a measurement and for its baseline.
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPOSITORY = Path(__file__).resolve().parents[1]
SNAKEFILE = REPOSITORY / "Snakefile"
SNAKEMAKE = Path(sys.executable).with_name("snakemake")


def time_command(command: list[str]) -> tuple[float, str]:
    """Wall time (s) of ``command`` run as a subprocess, and its standard output.

    RuntimeError with the command's output if it fails.
    """
    started = time.perf_counter()
    finished = subprocess.run(command, capture_output=True, text=True)
    elapsed = time.perf_counter() - started
    if finished.returncode != 0:
        raise RuntimeError(f"{' '.join(map(str, command))} failed:\n{finished.stdout}\n"
                           f"{finished.stderr}")
    return elapsed, finished.stdout


def run_snakemake(workdir: Path, config, *args: str, targets: tuple[str, ...] = ()) -> float:
    """Wall time (s) of one quiet `snakemake` process on study `config` (a YAML path) in
    `workdir`, making `targets` (files relative to `workdir`; none: the default target)."""
    # targets first: --quiet, --config and --configfile take every word that follows them
    command = [str(SNAKEMAKE), *targets, "--snakefile", str(SNAKEFILE), "--directory",
               str(workdir), *args, "--quiet", "all", "--configfile", str(config)]
    return time_command(command)[0]


def time_snakemake_target(target: str, config, workdir=None) -> float:
    """Wall time (s) of `snakemake -j1 <target>` as a whole process (start-up, DAG, jobs).

    target: a file the workflow makes, relative to the working folder, e.g.
    "results/example/film/1200rpm.h5"; config: path of the study's YAML file; workdir: the
    working folder (default a fresh temporary one, so the run is cold: mesh and all
    prerequisites of `target` included).
    """
    if workdir is not None:
        return run_snakemake(Path(workdir), config, "-j1", targets=(target,))
    with tempfile.TemporaryDirectory(prefix="sealdyn-bench-") as folder:
        return run_snakemake(Path(folder), config, "-j1", targets=(target,))
