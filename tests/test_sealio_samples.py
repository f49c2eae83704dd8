"""Small real results for the sealio file tests: a coarse film solve and a short dynamics run per
speed of the default study, written to a temporary study folder once per test session.

No tests here: the file writers' tests import the `study` fixture from this module.
"""

import warnings
from pathlib import Path
from types import SimpleNamespace

import pytest

from dynamics import amplitude_spectrum, build_model, natural_modes, shaft_stiffness, simulate
from fem import solve_film
from sealio import dynamics_file, film_file, study_file
from sealio.config import (
    dynamics_inputs,
    dynamics_params,
    film_inputs,
    film_params,
    load_config,
    shaft_inputs,
    speed_label,
    speed_rad_s,
    study_params,
)

DEFAULT_CONFIG = Path(__file__).resolve().parents[1] / "config" / "config.yaml"
SPEEDS_RPM = [800, 1200]


def small_config() -> dict:
    """The default study, coarse and short enough for a unit test."""
    cfg = load_config(DEFAULT_CONFIG)
    cfg["speeds_rpm"] = SPEEDS_RPM
    cfg["mesh"].update(radial=2, circumferential=24, order=1)
    cfg["dynamics"]["duration"] = 0.2
    # the default loads are all radial or torsional and leave the opening force constant: an
    # axial 2x load on the rotating ring makes it fluctuate, so the spectrum has peaks to store
    cfg["dynamics"]["loads"].append({"name": "Fx", "dofs": ["x2"], "amplitude": 10.0, "order": 2})
    return load_config(cfg)


def film_at(cfg: dict, rpm):
    face, fluid, pressures, mesh, contact_stiffness = film_inputs(cfg)
    return solve_film(face, fluid, pressures, speed_rad_s(rpm), mesh, contact_stiffness)


def dynamics_at(cfg: dict, rpm, film):
    parameters, loads, duration, sample_rate, overrides = dynamics_inputs(cfg)
    stiffness, damping = overrides.resolve(film.contact_stiffness_combined, film.damping)
    model = build_model(parameters, shaft_stiffness(shaft_inputs(cfg)), stiffness, damping)
    with warnings.catch_warnings():
        # the paper's stiff torsion modes (23, 48 kHz) alias at 20 kHz; known and irrelevant here
        warnings.filterwarnings("ignore", message=".*above the Nyquist frequency")
        response = simulate(
            model, loads, speed_rad_s(rpm), duration, sample_rate, film_load=film.load
        )
    spectrum = amplitude_spectrum(
        response.opening_force,
        sample_rate,
        window=cfg["dynamics"]["spectrum"]["window"],
        peaks=cfg["dynamics"]["spectrum"]["peaks"],
    )
    return response, model, natural_modes(model), spectrum


@pytest.fixture(scope="session")
def study(tmp_path_factory):
    """A written study: folder, cfg, per-speed objects and files, the study file."""
    from dynamics import campbell

    cfg = small_config()
    folder = tmp_path_factory.mktemp("results") / cfg["study"]
    films, runs, film_files, dynamics_files = [], [], [], []
    for rpm in SPEEDS_RPM:
        film = film_at(cfg, rpm)
        run = dynamics_at(cfg, rpm, film)
        film_path = folder / "film" / f"{speed_label(rpm)}rpm.h5"
        dynamics_path = folder / "dynamics" / f"{speed_label(rpm)}rpm.h5"
        film_file.write(film, film_path, film_params(cfg))
        dynamics_file.write(*run, dynamics_path, dynamics_params(cfg))
        films.append(film)
        runs.append(run)
        film_files.append(film_path)
        dynamics_files.append(dynamics_path)
    table = campbell(
        [speed_rad_s(n) for n in SPEEDS_RPM],
        [run[1] for run in runs],
        cfg["dynamics"]["campbell"]["orders"],
        cfg["dynamics"]["campbell"]["margin"],
    )
    study_path = folder / "study.h5"
    study_file.write(study_path, SPEEDS_RPM, film_files, dynamics_files, table, study_params(cfg))
    return SimpleNamespace(
        cfg=cfg,
        folder=folder,
        films=films,
        runs=runs,
        film_files=film_files,
        dynamics_files=dynamics_files,
        campbell=table,
        path=study_path,
    )
