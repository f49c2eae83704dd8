"""Session fixtures, each built once per test run: the sample study solved and written in this
process, a plain (non-editable) install of the packages, and a workflow run of the test study."""

import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import pytest

import samples
from samples import REPOSITORY, SPEEDS_RPM, dynamics_at, film_at, run_snakemake, small_config
from dynamics import shaft_stiffness_with_slope
from sealio import dynamics_file, film_file, map_file, stages, study_file
from sealio.inputs import shaft_inputs
from sealio.params import dynamics_params, film_params, study_params
from sealio.speeds import speed_label
from sealio.sweep import map_batches, variant_label


def pytest_collection_modifyitems(items):
    """Tests of one session fixture that runs the workflow go to one xdist worker (``--dist
    loadgroup``): each worker would otherwise run it again."""
    for item in items:
        if "finished" in getattr(item, "fixturenames", ()):
            item.add_marker(pytest.mark.xdist_group("finished"))


@pytest.fixture(scope="session")
def study(tmp_path_factory):
    """A written study: folder, cfg, per-speed objects and files, the map, the study file."""
    cfg = small_config()
    folder = tmp_path_factory.mktemp("results") / cfg["study"]
    shaft = shaft_stiffness_with_slope(shaft_inputs(cfg))
    films, runs, film_files, dynamics_files = [], [], [], []
    for rpm in SPEEDS_RPM:
        film = film_at(cfg, rpm)
        run = dynamics_at(cfg, rpm, film)
        film_path = folder / "film" / f"{speed_label(rpm)}rpm.h5"
        dynamics_path = folder / "dynamics" / f"{speed_label(rpm)}rpm.h5"
        film_file.write(film, film_path, film_params(cfg))
        dynamics_file.write(dynamics_path, *run, dynamics_params(cfg))
        films.append(film)
        runs.append(run)
        film_files.append(film_path)
        dynamics_files.append(dynamics_path)
    map_paths = []
    for index, batch in enumerate(map_batches(cfg)):
        map_paths.append(folder / "map" / variant_label(cfg) / f"batch{index}.h5")
        map_file.write(map_paths[-1], batch, stages.map_films(cfg, batch), film_params(cfg))
    speeds, operating, rows = map_file.read(map_paths)
    base = stages.map_dynamics(cfg, speeds, rows, operating, shaft)
    study_path = folder / "study.h5"
    study_file.write(study_path, SPEEDS_RPM, film_files, dynamics_files, base, study_params(cfg))
    return SimpleNamespace(
        cfg=cfg,
        folder=folder,
        films=films,
        runs=runs,
        film_files=film_files,
        dynamics_files=dynamics_files,
        map_files=map_paths,
        map=base,
        campbell=base.campbell,
        path=study_path,
    )


@pytest.fixture(scope="session")
def plain_install(tmp_path_factory) -> Path:
    """fem, dynamics and sealio installed from the repository with a plain `pip install` (no
    editable hooks back into the source tree) into a folder that every Snakemake run of the tests
    puts first on PYTHONPATH: the workflow must work wherever the packages are installed."""
    target = tmp_path_factory.mktemp("site-packages")
    done = subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", "--no-deps",
                           "--target", str(target), str(REPOSITORY)],
                          capture_output=True, text=True, timeout=600)
    if done.returncode != 0:
        pytest.fail(f"pip install . failed:\n{done.stdout}\n{done.stderr}")
    samples.SNAKEMAKE_ENVIRONMENT["PYTHONPATH"] = str(target)
    return target


@pytest.fixture(scope="session")
def finished(plain_install, tmp_path_factory) -> Path:
    """A folder holding a complete run of the test study (-j2)."""
    workdir = tmp_path_factory.mktemp("study")
    run_snakemake(workdir, "-j2")
    return workdir
