"""The workflow on SLURM: the test study (config/test.yaml) through `workflow/profiles/slurm` and
snakemake-executor-plugin-slurm, on the one-node cluster of `workflow/cluster/local-slurm start`
(or any SLURM whose `sinfo` answers here).

One run of the study through the profile (module fixture `slurm_run`) feeds three checks: its
files equal the local run's (conftest's `finished`), the job it had cancelled with `scancel` while
the job's script ran was retried, and jobs ran side by side. A second, short run makes one job
fail. squeue is polled through each run (every 0.5 s) to see the jobs; the timings compared are
SLURM's own start and end times, at whole seconds, of jobs that last several seconds each.

Skipped, with the reason, where no SLURM runs or the plugin is not installed; `.ci/run` starts
the local cluster and runs them with SEALDYN_CLUSTER_TESTS=required, which turns a skip into a
failure.
"""

from __future__ import annotations

import importlib.util
import os
import re
import shutil
import signal
import subprocess
import time
from dataclasses import dataclass
from datetime import datetime
from pathlib import Path

import h5py
import numpy as np
import pytest

from samples import REPOSITORY, SNAKEMAKE_ENVIRONMENT, STUDY, result_files, snakemake_command

PROFILE = REPOSITORY / "workflow" / "profiles" / "slurm"
FINAL_STATES = {"COMPLETED", "CANCELLED", "FAILED", "TIMEOUT", "OUT_OF_MEMORY", "NODE_FAIL",
                "BOOT_FAIL", "DEADLINE", "PREEMPTED"}
#: the slowest run here took a few minutes on two shared cores; SLURM jobs wait for free CPUs
RUN_TIMEOUT = 1800.0  # s


def slurm_unavailable() -> str | None:
    """Why the cluster tests cannot run here, or None."""
    if importlib.util.find_spec("snakemake_executor_plugin_slurm") is None:
        return "snakemake-executor-plugin-slurm is not installed (pip install -e \".[slurm]\")"
    for command in ("sinfo", "squeue", "sbatch", "scancel"):
        if shutil.which(command) is None:
            return (f"no SLURM here ({command} not found): apt-get install slurm-wlm munge, "
                    "then workflow/cluster/local-slurm start")
    try:
        done = subprocess.run(["sinfo", "--noheader", "--format=%T"], capture_output=True,
                              text=True, timeout=30)
    except subprocess.TimeoutExpired:
        return "no SLURM running (sinfo did not answer in 30 s): workflow/cluster/local-slurm start"
    if done.returncode != 0:
        last_line = (done.stderr.strip().splitlines() or [f"exit {done.returncode}"])[-1]
        return f"no SLURM running (sinfo: {last_line}): workflow/cluster/local-slurm start"
    if not set(done.stdout.split()) & {"idle", "mixed", "allocated"}:
        return f"no SLURM node up (sinfo: {' '.join(done.stdout.split()) or 'no nodes'})"
    return None


UNAVAILABLE = slurm_unavailable()
if UNAVAILABLE is not None and os.environ.get("SEALDYN_CLUSTER_TESTS") == "required":
    # .ci/run has started a cluster: a skip there would hide that the cluster path is untested
    pytest.fail(f"the cluster tests are required here but cannot run: {UNAVAILABLE}",
                pytrace=False)
pytestmark = [
    pytest.mark.cluster,
    pytest.mark.skipif(UNAVAILABLE is not None, reason=str(UNAVAILABLE)),
    pytest.mark.usefixtures("plain_install"),
]


@dataclass(frozen=True)
class SlurmJob:
    """One SLURM job as squeue shows it; `comment` is the plugin's rule_<rule>_wildcards_<values>."""
    id: str
    state: str
    start: str
    end: str
    comment: str

    def interval(self) -> tuple[datetime, datetime]:
        """SLURM's start and end of a finished job (whole seconds)."""
        return datetime.fromisoformat(self.start), datetime.fromisoformat(self.end)


def slurm_jobs(workdir: Path) -> dict[str, SlurmJob]:
    """The jobs SLURM still lists (MinJobAge keeps finished ones) that run in `workdir`."""
    done = subprocess.run(["squeue", "--states=all", "--noheader", "--format=%i|%T|%S|%e|%k|%Z"],
                          capture_output=True, text=True, timeout=60)
    jobs = {}
    for line in done.stdout.splitlines():
        fields = line.split("|")
        if len(fields) == 6 and os.path.realpath(fields[5]) == os.path.realpath(workdir):
            jobs[fields[0]] = SlurmJob(*fields[:5])
    return jobs


def slurm_log(workdir: Path, job_id: str) -> Path | None:
    """SLURM's log of a job: .snakemake/slurm_logs/<rule or group>/<wildcards>/<job id>.log."""
    return next((workdir / ".snakemake" / "slurm_logs").rglob(f"{job_id}.log"), None)


@dataclass
class SlurmRun:
    returncode: int
    output: str
    jobs: dict[str, SlurmJob]  # every job of the run, in its last state seen


def run_on_slurm(workdir: Path, *args: str, watch=None) -> SlurmRun:
    """Run the test study in `workdir` through the SLURM profile, polling squeue meanwhile and
    calling `watch(jobs)` with each poll."""
    output_path = workdir.parent / f"{workdir.name}.snakemake.out"
    seen: dict[str, SlurmJob] = {}
    with open(output_path, "w") as output:
        process = subprocess.Popen(snakemake_command(workdir, "--profile", str(PROFILE), *args),
                                   stdout=output, stderr=subprocess.STDOUT,
                                   env=SNAKEMAKE_ENVIRONMENT, start_new_session=True)
        deadline = time.monotonic() + RUN_TIMEOUT
        try:
            while process.poll() is None:
                jobs = slurm_jobs(workdir)
                seen.update(jobs)
                if watch is not None:
                    watch(jobs)
                if time.monotonic() > deadline:
                    pytest.fail(f"the SLURM run did not end within {RUN_TIMEOUT:.0f} s:\n"
                                f"{output_path.read_text()}")
                time.sleep(0.5)
        finally:
            if process.poll() is None:
                # Snakemake cancels its SLURM jobs on SIGINT
                os.killpg(process.pid, signal.SIGINT)
                try:
                    process.wait(120)
                except subprocess.TimeoutExpired:
                    os.killpg(process.pid, signal.SIGKILL)
                    process.wait()
    seen.update(slurm_jobs(workdir))
    return SlurmRun(process.returncode, output_path.read_text(), seen)


class CancelOneJob:
    """Cancel (scancel) the first job of the run found running its script, i.e. with the script's
    first log line (job_log: "<time> [<rule> <wildcards>] INFO ...") already in SLURM's log."""

    def __init__(self, workdir: Path):
        self.workdir = workdir
        self.cancelled: SlurmJob | None = None
        self.missed: list[SlurmJob] = []  # ended before the cancellation reached them

    def __call__(self, jobs: dict[str, SlurmJob]) -> None:
        if self.cancelled is not None:
            return
        for job in jobs.values():
            if job.state != "RUNNING" or not job.comment.startswith("rule_") \
                    or job in self.missed:
                continue
            log = slurm_log(self.workdir, job.id)
            if log is None or not re.search(r"\] INFO ", log.read_text(errors="replace")):
                continue
            subprocess.run(["scancel", job.id], capture_output=True, timeout=60)
            state = job.state
            deadline = time.monotonic() + 120
            while state not in FINAL_STATES and time.monotonic() < deadline:
                time.sleep(0.2)
                state = slurm_jobs(self.workdir).get(job.id, job).state
            if state == "CANCELLED":
                self.cancelled = job
                return
            self.missed.append(job)


@pytest.fixture(scope="module")
def slurm_run(tmp_path_factory) -> tuple[Path, SlurmRun, CancelOneJob]:
    """The test study run through the SLURM profile, one of its jobs cancelled mid-run."""
    workdir = tmp_path_factory.mktemp("slurm") / "study"
    workdir.mkdir()
    canceller = CancelOneJob(workdir)
    run = run_on_slurm(workdir, watch=canceller)
    if run.returncode != 0:
        pytest.fail(f"the SLURM run failed ({run.returncode}):\n{run.output}")
    return workdir, run, canceller


#: What differs between two runs of the same study on the same machine, and nothing else:
#: the wall times of a job's stages (the film files' `timings` group) and the time a file was
#: written (the root attribute `created_utc`).
TIMINGS_GROUP = "timings"
CREATION_TIME = "created_utc"


def h5_content(path: Path) -> dict:
    """Every group and dataset of an HDF5 file: name -> (attributes, values), timings and the
    creation time aside; dimension scales named by the path of the dataset they point to."""
    content = {}
    with h5py.File(path, "r") as file:
        def attributes(item):
            values = {}
            for key, value in item.attrs.items():
                if key == CREATION_TIME or key == "REFERENCE_LIST":
                    continue  # REFERENCE_LIST mirrors the datasets' DIMENSION_LIST
                if key == "DIMENSION_LIST":
                    value = [[file[reference].name for reference in axis] for axis in value]
                values[key] = value
            return values

        def visit(name, item):
            if TIMINGS_GROUP in name.split("/"):
                return
            data = item[()] if isinstance(item, h5py.Dataset) else None
            content[name] = (attributes(item), data)

        content["/"] = (attributes(file), None)
        file.visititems(visit)
    return content


def assert_same_value(expected, actual, where):
    if isinstance(expected, dict):
        assert expected.keys() == actual.keys(), where
        for key in expected:
            assert_same_value(expected[key], actual[key], f"{where} attribute {key}")
        return
    expected, actual = np.asarray(expected), np.asarray(actual)
    assert expected.dtype == actual.dtype and expected.shape == actual.shape, where
    # tolerance 0: the same code on the same inputs with BLAS single-threaded in every job
    # (workflow/rules/common.smk sets OMP/OPENBLAS/MKL_NUM_THREADS=1; sbatch --export=ALL passes
    # it on) is bit-identical, whichever process or host runs it
    assert np.array_equal(expected, actual, equal_nan=expected.dtype.kind in "fc"), where


def assert_same_results(local: Path, cluster: Path, names=None):
    """The result files of two runs are equal: HDF5 dataset by dataset (timings and creation
    time aside), every other file byte by byte."""
    expected, actual = result_files(local), result_files(cluster)
    assert sorted(expected) == sorted(actual)
    for name in names or expected:
        if name.endswith(".h5"):
            first, second = h5_content(local / STUDY / name), h5_content(cluster / STUDY / name)
            assert first.keys() == second.keys(), name
            for item in first:
                assert_same_value(first[item][0], second[item][0], f"{name}:{item} attributes")
                if first[item][1] is not None:
                    assert_same_value(first[item][1], second[item][1], f"{name}:{item}")
        else:
            assert expected[name] == actual[name], f"{name} differs"


def test_the_slurm_run_gives_the_local_results(finished, slurm_run):
    workdir, run, _ = slurm_run
    assert "SLURM run ID" in run.output, "the run did not go through the SLURM executor"
    # every job went through SLURM: none ran in the main process
    assert run.jobs and all(job.state in FINAL_STATES for job in run.jobs.values())
    assert_same_results(finished, workdir)


def test_a_job_cancelled_mid_run_is_retried_and_the_study_completes(finished, slurm_run):
    workdir, run, canceller = slurm_run
    cancelled = canceller.cancelled
    assert cancelled is not None, f"no job could be cancelled while its script ran: {run.jobs}"
    same_job = [job for job in run.jobs.values() if job.comment == cancelled.comment]
    assert [job.state for job in same_job] == ["CANCELLED", "COMPLETED"], same_job
    assert "Trying to restart job" in run.output
    # the retry's files are the local ones, and the killed attempt left no staging folder
    assert_same_results(finished, workdir)
    assert not list((workdir / STUDY).rglob(".*.partial"))


def test_jobs_run_side_by_side(slurm_run):
    """More than one job of the study at once: the speeds' films, the map's batches, ..."""
    _, run, _ = slurm_run
    intervals = {job.comment + f" ({job.id})": job.interval() for job in run.jobs.values()}
    overlapping = [(a, b) for a in intervals for b in intervals if a < b
                   and intervals[a][0] < intervals[b][1] and intervals[b][0] < intervals[a][1]]
    assert overlapping, f"no two jobs ran at the same time: {intervals}"
    # two jobs of one rule, different speeds or batches, side by side
    rule = re.compile(r"rule_(\w+?)_wildcards_")
    assert any(rule.match(a) and rule.match(b) and rule.match(a)[1] == rule.match(b)[1]
               for a, b in overlapping), overlapping


def test_a_failing_job_stops_the_run_naming_its_log_and_leaves_no_partial_file(finished, tmp_path):
    workdir = tmp_path / "study"
    shutil.copytree(finished, workdir, symlinks=True)  # copy2: the modification times stay
    # bad input for one speed: the 1600 rpm film file damaged on the shared file system, so that
    # its dynamics job (and, after it, its figures and the study) rerun, and the dynamics job fails
    damaged = workdir / STUDY / "film" / "1600rpm.h5"
    damaged.write_bytes(b"not an HDF5 file\n")
    before = result_files(workdir)

    run = run_on_slurm(workdir)
    assert run.returncode != 0, run.output
    assert "Error in rule dynamics" in run.output
    job_log = STUDY / "logs" / "dynamics" / "1600rpm.log"
    assert f"log: {job_log}" in run.output, run.output
    assert "read the film and shaft files failed" in (workdir / job_log).read_text()
    # SLURM's log of the job is named too, and holds the job's own output
    slurm_logs = re.findall(r"log: (\S*slurm_logs/\S+\.log)", run.output)
    assert slurm_logs, run.output
    assert all("read the film and shaft files failed" in Path(path).read_text()
               for path in slurm_logs)
    # the run stopped there: the failing job and its retries (profile: retries 2), nothing else
    assert [job.comment for job in run.jobs.values()] == ["rule_dynamics_wildcards_1600"] * 3
    assert all(job.state == "FAILED" for job in run.jobs.values())
    # no partial file: Snakemake removed the failed job's output, every other result is the
    # complete one of before, and no staging folder is left
    failed_output = "dynamics/1600rpm.h5"
    assert not (workdir / STUDY / failed_output).exists()
    assert result_files(workdir) == {name: digest for name, digest in before.items()
                                     if name != failed_output}
    assert not list((workdir / STUDY).rglob(".*.partial"))
