"""Wall-clock timing of whole processes, shared by the benchmark scripts.

Every figure the benchmarks report is the wall time of a separate process timed from outside, so
that interpreter start-up and imports count the same for a measurement and for its baseline.
"""

from __future__ import annotations

import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import NamedTuple

REPOSITORY = Path(__file__).resolve().parents[1]
SNAKEFILE = REPOSITORY / "Snakefile"
SNAKEMAKE = Path(sys.executable).with_name("snakemake")


class Timing(NamedTuple):
    """Wall time and CPU time (user + system, the process and the children it waited for) of one
    run, s. On a machine shared with other jobs the CPU time is the steadier figure."""

    wall: float
    cpu: float


def measure_command(command: list[str]) -> tuple[Timing, str]:
    """The ``Timing`` of ``command`` run as a subprocess, and its standard output.

    RuntimeError with the command's output if it fails.
    """
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    started = time.perf_counter()
    finished = subprocess.run(command, capture_output=True, text=True)
    elapsed = time.perf_counter() - started
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if finished.returncode != 0:
        raise RuntimeError(f"{' '.join(map(str, command))} failed:\n{finished.stdout}\n"
                           f"{finished.stderr}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return Timing(elapsed, cpu), finished.stdout


def time_command(command: list[str]) -> tuple[float, str]:
    """Wall time (s) of ``command`` run as a subprocess, and its standard output
    (``measure_command``)."""
    timing, output = measure_command(command)
    return timing.wall, output


def measure_snakemake(workdir: Path, config, *args: str, targets: tuple[str, ...] = ()) -> Timing:
    """The ``Timing`` of one quiet `snakemake` process on study `config` (a YAML path) in
    `workdir`, making `targets` (files relative to `workdir`; none: the default target)."""
    # targets first: --quiet, --config and --configfile take every word that follows them
    command = [str(SNAKEMAKE), *targets, "--snakefile", str(SNAKEFILE), "--directory",
               str(workdir), *args, "--quiet", "all", "--configfile", str(config)]
    return measure_command(command)[0]


def run_snakemake(workdir: Path, config, *args: str, targets: tuple[str, ...] = ()) -> float:
    """Wall time (s) of ``measure_snakemake``."""
    return measure_snakemake(workdir, config, *args, targets=targets).wall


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
