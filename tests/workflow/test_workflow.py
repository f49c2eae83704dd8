"""End-to-end checks of the Snakemake workflow on the tiny study config/test.yaml.

One real run in a temporary folder (module fixture) feeds the checks of the result files, the
figures, the report and the console command; dry runs on top of it check which jobs a changed
key reruns; further runs check that a killed run leaves no truncated file and that a failing run
does not rewrite finished results. Snakemake runs as a subprocess, as a user would run it.
"""

from __future__ import annotations

import hashlib
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import h5py
import numpy as np
import pytest
import xarray as xr

from samples import (REPOSITORY, SNAKEMAKE_ENVIRONMENT, SPEEDS, STUDY, planned_jobs,
                     result_files, run_snakemake, snakemake_command)

pytestmark = pytest.mark.usefixtures("plain_install")


def h5_files(workdir: Path) -> list[Path]:
    return sorted(path for path in (workdir / STUDY).rglob("*.h5") if "paraview" not in path.parts)


def test_the_runs_import_the_plain_install_not_the_source_tree(plain_install, tmp_path):
    # every module, subpackages' too: a subpackage missing from the install would be found by the
    # editable install's finder in the source tree
    probe = ("import importlib, pkgutil, fem, dynamics, sealio\n"
             "for package in (fem, dynamics, sealio):\n"
             "    for found in pkgutil.walk_packages(package.__path__, package.__name__ + '.'):\n"
             "        print(found.name, importlib.import_module(found.name).__file__)\n")
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                          cwd=tmp_path, env=SNAKEMAKE_ENVIRONMENT, check=True)
    modules = dict(line.split() for line in done.stdout.splitlines())
    assert {"fem.film.jfo", "fem.rings.conduction", "fem.thermal.iteration"} <= set(modules)
    source = {path.relative_to(REPOSITORY).with_suffix("").as_posix().replace("/", ".")
              for package in ("fem", "dynamics", "sealio")
              for path in (REPOSITORY / package).rglob("*.py") if path.name != "__init__.py"}
    assert source <= set(modules)
    for name, path in modules.items():
        assert Path(path).is_relative_to(plain_install), (name, path)


def test_run_writes_every_result_file(finished):
    root = finished / STUDY
    expected = ["study.h5", "shaft.h5", "mesh/face.vtu", "summary.md", "figures/campbell.png"]
    for n in SPEEDS:
        expected += [f"film/{n}rpm.h5", f"dynamics/{n}rpm.h5", f"paraview/{n}rpm.vtu",
                     f"paraview/{n}rpm.xdmf", f"paraview/{n}rpm.h5",
                     f"figures/pressure_{n}rpm.png", f"figures/response_{n}rpm.png",
                     f"figures/spectrum_{n}rpm.png", f"logs/film/{n}rpm.log",
                     f"benchmarks/film/{n}rpm.tsv"]
    missing = [name for name in expected if not (root / name).is_file()]
    assert not missing
    # nothing written outside the study's folder but Snakemake's own metadata
    assert sorted(p.name for p in finished.iterdir()) == [".snakemake", "results"]
    assert sorted(p.name for p in (finished / "results").iterdir()) == ["test"]


def test_one_paraview_format_unless_both_are_asked_for(tmp_path):
    # the test study asks for both (its runs exercise both writers); the default writes the .vtu
    target = f"{STUDY}/film/{SPEEDS[0]}rpm.h5"
    run_snakemake(tmp_path, "-j1", target, "--config", "paraview={formats: [vtu]}")
    assert sorted(path.name for path in (tmp_path / STUDY / "paraview").iterdir()) == [
        f"{SPEEDS[0]}rpm.vtu", f"rings_{SPEEDS[0]}rpm.vtu"]


def test_logs_report_stages_with_timings(finished):
    log = (finished / STUDY / "logs" / "film" / "800rpm.log").read_text()
    assert re.search(r"solve the film at 800 rpm done in \d+\.\d\d s", log)
    assert re.search(r"\d+ unknowns", log)


def test_every_dataset_has_units_and_opens_in_xarray_with_named_dims(finished):
    xarray = pytest.importorskip("xarray")
    files = h5_files(finished)
    # study, shaft; film and dynamics per speed; the map of 5 speeds in batches of 3
    assert len(files) == 2 + 2 * len(SPEEDS) + 2
    for path in files:
        groups = [""]
        with h5py.File(path, "r") as file:
            def visit(name, item):
                if isinstance(item, h5py.Group):
                    groups.append(name)
                elif isinstance(item, h5py.Dataset):
                    assert item.attrs.get("units"), f"{path}:{name} has no units"
                    assert item.attrs.get("description"), f"{path}:{name} has no description"
            file.visititems(visit)
        for group in groups:
            with xarray.open_dataset(path, group=group or None, engine="h5netcdf") as dataset:
                for name, variable in dataset.variables.items():
                    assert not any(dim.startswith("phony_dim") for dim in variable.dims), \
                        f"{path}:{group}/{name} has unnamed dimensions {variable.dims}"


def test_dynamics_file_holds_the_interface_names(finished):
    with h5py.File(finished / STUDY / "dynamics" / "800rpm.h5", "r") as file:
        # the test study runs the default's tilt model: the paper's 11, then the rings' tilts
        assert list(file["dof"].asstr()[()]) == ["x1", "y1", "z1", "x2", "y2", "z2", "theta1", "x3",
                                                 "y3", "z3", "theta2", "ay1", "az1", "ay2", "az2"]
        samples = round(0.2 * 2000.0) + 1
        assert file["q"].shape == (samples, 15)
        assert file["opening_force"].shape == (samples,)
        assert file["K"].shape == (15, 15)


def test_figures_are_pngs(finished):
    figures = sorted((finished / STUDY / "figures").glob("*.png"))
    expected = {"campbell.png", "harmonic.png", "operating.png", "stribeck.png",
                *(f"{kind}_{n}rpm.png" for kind in ("pressure", "response", "spectrum")
                  for n in SPEEDS)}
    assert {path.name for path in figures} == expected
    for path in figures:
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert path.stat().st_size > 10_000, f"{path.name} looks empty"


def test_console_command_prints_the_summary_table(finished):
    command = Path(sys.executable).with_name("seal-results")
    done = subprocess.run([str(command), str(finished / STUDY / "study.h5"), "--summary"],
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    rows = [line for line in done.stdout.splitlines() if re.match(r"\s*(800|1600)\b", line)]
    assert len(rows) == len(SPEEDS), done.stdout
    table = (finished / STUDY / "summary.md").read_text()
    assert re.search(r"^\|\s*800\s*\|", table, re.MULTILINE)
    assert re.search(r"^\|\s*1600\s*\|", table, re.MULTILINE)


def test_report_collects_the_figures(finished):
    report = finished / "report.zip"
    run_snakemake(finished, "--report", str(report))
    import zipfile
    names = zipfile.ZipFile(report).namelist()
    assert any(name.endswith("campbell.png") for name in names)
    assert sum(name.endswith("rpm.png") for name in names) == 3 * len(SPEEDS)
    report.unlink()


def test_nothing_to_do_after_a_complete_run(finished):
    assert planned_jobs(finished) == {}


def test_a_film_key_reruns_every_film_job_but_not_the_mesh_or_shaft(finished):
    jobs = planned_jobs(finished, "--config", "fluid={viscosity: 0.031}")
    assert jobs.get("film") == len(SPEEDS)
    assert jobs.get("dynamics") == len(SPEEDS)
    assert "mesh" not in jobs and "shaft" not in jobs


def test_a_mesh_key_reruns_the_mesh_and_the_films(finished):
    jobs = planned_jobs(finished, "--config", "mesh={radial: 3}")
    assert jobs.get("mesh") == 1 and jobs.get("film") == len(SPEEDS)
    assert "shaft" not in jobs


def test_a_dynamics_key_reruns_no_film_job(finished):
    jobs = planned_jobs(finished, "--config", "dynamics={damping_ratio: 0.05}")
    assert jobs.get("dynamics") == len(SPEEDS)
    assert {"mesh", "film", "map_film", "shaft"}.isdisjoint(jobs)
    assert jobs.get("study") == 1 and jobs.get("speed_figures") == len(SPEEDS)


def test_editing_a_package_reruns_the_jobs_that_call_it(finished, plain_install, tmp_path):
    # a copy of the installed packages with one line of dynamics changed: no --forcerun needed
    edited = tmp_path / "site-packages"
    shutil.copytree(plain_install, edited)
    with open(edited / "dynamics" / "modes.py", "a", encoding="utf-8") as module:
        module.write("\n# edited\n")
    jobs = planned_jobs(finished, environment={**SNAKEMAKE_ENVIRONMENT, "PYTHONPATH": str(edited)})
    assert jobs.get("dynamics") == len(SPEEDS) and jobs.get("shaft") == 1
    assert {"mesh", "film", "map_film"}.isdisjoint(jobs)


def test_a_new_speed_adds_only_its_own_jobs_and_the_study(finished):
    jobs = planned_jobs(finished, "--config", "speeds_rpm=[800, 1200, 1600]")
    assert jobs == {"all": 1, "film": 1, "dynamics": 1, "speed_figures": 1, "study": 1,
                    "study_figures": 1}


def test_more_map_speeds_add_batches_and_rerun_none_already_done(finished):
    # test.yaml: 0-1600 r/min by 400 in batches of 3 -> [0, 400, 800], [1200, 1600]; up to 2800
    # the second batch grows ([1200, 1600, 2000]) and one more follows ([2400, 2800]): the first
    # stays
    jobs = planned_jobs(finished, "--config",
                        "map={speeds_rpm: {start: 0, stop: 2800, step: 400}, batch: 3}")
    assert jobs.get("map_film") == 2
    assert {"mesh", "film", "dynamics", "shaft"}.isdisjoint(jobs)
    assert jobs.get("study") == 1


def test_a_sweep_adds_map_jobs_only_for_the_films_it_changes(finished):
    # two batches per film (test.yaml); a dynamics key shares the study's film and its map
    jobs = planned_jobs(finished, "--config", "sweep={dynamics.damping_ratio: [0.01, 0.03]}")
    assert {"mesh", "film", "dynamics", "map_film", "shaft"}.isdisjoint(jobs)
    assert jobs.get("study") == 1 and jobs.get("study_figures") == 1
    # 0.75 is the study's own balance ratio: its film is already mapped
    jobs = planned_jobs(finished, "--config", "sweep={closing.balance_ratio: [0.7, 0.75, 0.8]}")
    assert jobs.get("map_film") == 4
    assert {"mesh", "film", "dynamics", "shaft"}.isdisjoint(jobs)


def test_a_swept_study_tabulates_the_swept_keys_and_draws_the_envelope(plain_install, tmp_path):
    sweep = "sweep={closing.balance_ratio: [0.7, 0.8], pressure.outer: [4.0e+5, 5.0e+5]}"
    # one detailed speed and one map batch per combination: 13 jobs instead of 21
    run_snakemake(tmp_path, "-j2", "--config", sweep, "speeds_rpm=[800]",
                  "map={speeds_rpm: {start: 0, stop: 1600, step: 400}, batch: 5}")
    study = tmp_path / STUDY / "study.h5"
    with xr.open_dataset(study, group="sweep", engine="h5netcdf") as table:
        assert table["leakage_inner"].dims == ("balance_ratio", "outer", "speed")
        assert table["outer"].attrs["units"] == "Pa"
        assert list(table["speed"].values) == [0.0, 400.0, 800.0, 1200.0, 1600.0]
        # the (0.8, 5 bar) combination's gap against the film the study itself ran at 0.75:
        # a higher balance ratio closes the seal further at every speed
        with xr.open_dataset(study, group="operating", engine="h5netcdf") as operating:
            at_study = operating["gap"].values
        assert np.all(table["gap"].sel(balance_ratio=0.8, outer=5.0e5).values < at_study)
        assert np.all(table["gap"].sel(balance_ratio=0.7, outer=5.0e5).values > at_study)
    figure = tmp_path / STUDY / "figures" / "envelope.png"
    assert figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    command = Path(sys.executable).with_name("seal-results")
    tree = subprocess.run([str(command), str(study)], capture_output=True, text=True, timeout=60)
    assert tree.returncode == 0 and "sweep/gap" in tree.stdout, tree.stdout + tree.stderr


def test_new_content_in_the_same_mesh_file_reruns_the_films_and_the_map(plain_install, tmp_path):
    from fem import MeshOptions
    from fem.export import write_mesh
    from fem.film.mesh import annulus_mesh

    path = tmp_path / "face.vtu"
    write_mesh(annulus_mesh(0.0315, 0.0375, MeshOptions(4, 48, order=1)), path)
    arguments = ("--config", f"mesh={{file: {path}}}", "speeds_rpm=[800]")
    run_snakemake(tmp_path, "-j2", str(STUDY / "study.h5"), *arguments)
    assert planned_jobs(tmp_path, str(STUDY / "study.h5"), *arguments) == {}
    write_mesh(annulus_mesh(0.0315, 0.0375, MeshOptions(5, 48, order=1)), path)
    jobs = planned_jobs(tmp_path, str(STUDY / "study.h5"), *arguments)
    assert jobs.get("mesh") == 1 and jobs.get("film") == 1 and jobs.get("map_film") == 2
    assert "shaft" not in jobs


def test_the_lock_of_a_live_run_is_kept(tmp_path):
    # a lock whose recorded owner is alive (this test process) belongs to a run still going on
    locks = tmp_path / ".snakemake" / "locks"
    locks.mkdir(parents=True)
    (locks / "0.output.lock").write_text(str(STUDY / "shaft.h5") + "\n")
    (tmp_path / ".snakemake" / "sealdyn-lock-owner").write_text(f"{socket.gethostname()} {os.getpid()}\n")
    done = run_snakemake(tmp_path, "-j1", str(STUDY / "shaft.h5"), check=False)
    assert done.returncode != 0
    assert "cannot be locked" in done.stdout + done.stderr
    assert not (tmp_path / STUDY / "shaft.h5").exists()


def test_a_failing_run_leaves_the_finished_results_untouched(finished):
    before = result_files(finished)
    # a config the checks accept whose seal has no equilibrium: so little closing force that the
    # film alone blows the faces open at every gap; the film jobs stop, naming the closing keys
    done = run_snakemake(finished, "-j2", "--config",
                         "closing={balance_ratio: 0.01, spring_pressure: 0.0}", check=False)
    output = done.stdout + done.stderr
    assert done.returncode != 0
    assert "Error in rule" in output
    message = [line for line in output.splitlines() if "no equilibrium" in line]
    assert message, output
    assert all("closing.balance_ratio = 0.01" in line and "closing.spring_pressure = 0.0" in line
               and "blow open" in line and "raise the balance ratio" in line for line in message)
    assert "Traceback" not in output
    assert result_files(finished) == before


def test_a_killed_run_leaves_no_truncated_file_and_the_next_run_completes(tmp_path):
    targets = [str(STUDY / "film" / f"{SPEEDS[0]}rpm.h5")]
    first_film_log = tmp_path / STUDY / "logs" / "film"
    process = subprocess.Popen(snakemake_command(tmp_path, "-j1", *targets),
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                               start_new_session=True, env=SNAKEMAKE_ENVIRONMENT)
    try:
        deadline = time.monotonic() + 120
        # the film script's first log line: the job has started and has not written its file yet
        while not any(path.read_text().strip() for path in first_film_log.glob("*.log")):
            assert process.poll() is None, "snakemake ended before a film job started"
            assert time.monotonic() < deadline, "no film job started within 120 s"
            time.sleep(0.02)
    finally:
        os.killpg(process.pid, signal.SIGKILL)
        process.wait()
    # Under a result name there is only ever a complete file. A job killed while writing leaves
    # its partial files in hidden folders (.<name>.partial/) that nothing reads and the rerun clears.
    root = tmp_path / STUDY
    for path in root.rglob("*.h5"):
        if not any(part.startswith(".") for part in path.relative_to(root).parts):
            with h5py.File(path, "r"):
                pass  # opens: complete

    # Snakemake's lock of the killed run stays behind; the next plain run releases it itself
    assert list((tmp_path / ".snakemake" / "locks").glob("*.lock")), "the killed run held a lock"
    rerun = run_snakemake(tmp_path, "-j2", *targets)
    assert "Removed the lock left by a killed run" in rerun.stderr
    for target in targets:
        with h5py.File(tmp_path / target, "r") as file:
            assert file["load"][()] > 0.0
    assert not list(root.rglob(".*.partial")), "the rerun leaves no staging folder behind"
