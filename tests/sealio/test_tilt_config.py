"""The tilt model from a config: its keys and their errors, the film -> dynamics adapter on film
results built here (their 3x3 matrices), the map's stability onset and misalignment, and what
the study file keeps of them (read with xarray)."""

import copy
import math
import warnings
from types import SimpleNamespace

import h5py
import numpy as np
import pytest
import xarray

from dynamics import TiltParameters, natural_modes, paper_shaft, shaft_stiffness_with_slope
from dynamics.stability import growth_rate
from sealio import stages, study_file
from sealio.browse import stability_notes
from sealio.hdf5 import read_group
from sealio.config import load_config, validate_config
from sealio.errors import ConfigError
from sealio.film_element import FilmOverrides
from sealio.inputs import dynamics_inputs
from samples import DEFAULT_CONFIG, SCHEMA

R_I, R_O = 0.0315, 0.0375


def tilt_config(**dynamics):
    cfg = load_config(DEFAULT_CONFIG, SCHEMA)
    cfg["dynamics"].update(model="tilt", **dynamics)
    return validate_config(cfg, SCHEMA)


def film(speed, angular=1.0e3, damping=2.0e3, contact_model="hertz_series", **fields):
    """A film result as the tilt film job gives it: a full film's angular block."""
    kappa = speed * damping / 2
    values = dict(contact_model=contact_model, stiffness=2.5e8, damping=2.0e7,
                  contact_stiffness=4.32e8, opening_force=715.3, minimum_gap=2.0e-6,
                  angular_contact_stiffness=4.32e8 * (R_O**2 + R_I**2) / 4,
                  film_stiffness_matrix=np.array([[2.5e8, 0, 0], [0, angular, kappa],
                                                  [0, -kappa, angular]]),
                  film_damping_matrix=np.diag([2.0e7, damping, damping]))
    values.update(fields)
    return SimpleNamespace(**values)


def test_the_tilt_keys_build_tilt_parameters_with_the_documented_defaults():
    inputs = dynamics_inputs(tilt_config())
    assert inputs.tilt == TiltParameters()
    assert inputs.face_radii == (R_I, R_O)
    assert [load.name for load in inputs.loads][-1] == "runout"
    paper = load_config(DEFAULT_CONFIG, SCHEMA)
    paper["dynamics"]["model"] = "paper"
    assert dynamics_inputs(validate_config(paper, SCHEMA)).tilt is None
    custom = dynamics_inputs(tilt_config(mount={"stationary_stiffness": 31.0},
                                         inertia_transverse_rotating=2e-3,
                                         initial_misalignment=1e-5))
    assert custom.tilt.mount_stationary_stiffness == 31.0
    assert custom.tilt.inertia_transverse_rotating == 2e-3
    misalignment = [load for load in custom.loads if load.name == "initial misalignment"]
    assert misalignment[0].amplitude == pytest.approx(31.0 * 1e-5) and misalignment[0].dofs == ("ay1",)


@pytest.mark.parametrize("key, value", [
    ("mount", {"stationary_stiffness": -1.0}),
    ("mount", {"rotating_damping": -5.0}),
    ("inertia_transverse_stationary", -1e-3),
    ("runout", -1e-4),
    ("model", "tilted"),
    ("axial_film_stiffness", 6.6e5),   # the paper's lumped k_nx3 has no tilt rows
    ("inertia_polar_rotating", 0.0154),  # Table 4's, ring + seat: > 2 I_t of the ring
    ("inertia_transverse_rotating", 1e-5),  # below the ring's own 7.66e-5
    ("mass_centre_offset_rotating", 0.05),  # behind the 30 mm ring's back
    ("mount", {"rotating_damping_frame": "spinning"}),
    ("shaft_slope", "yes"),
])
def test_bad_tilt_keys_stop_the_run_naming_the_key(key, value):
    cfg = load_config(DEFAULT_CONFIG, SCHEMA)
    cfg["dynamics"].update({"model": "tilt", key: value})
    with pytest.raises(ConfigError) as error:
        validate_config(cfg, SCHEMA)
    assert error.value.key.startswith(f"dynamics.{key}")


@pytest.mark.parametrize("path, value, key", [
    (("rings", "rotating", "density"), -1850.0, "rings.rotating.density"),
    (("rings", "stationary", "density"), 0.0, "rings.stationary.density"),
    (("dynamics", "parameters", "mass_rotating_ring"), 0.05, "dynamics.parameters.mass_rotating_ring"),
])
def test_bad_ring_bodies_stop_the_run_naming_the_key(path, value, key):
    cfg = load_config(DEFAULT_CONFIG, SCHEMA)
    cfg["dynamics"]["model"] = "tilt"
    *parents, last = path
    section = cfg
    for part in parents:
        section = section.setdefault(part, {})
    section[last] = value
    with pytest.raises(ConfigError) as error:
        validate_config(cfg, SCHEMA)
    assert error.value.key == key


def test_the_adapter_joins_the_film_matrices_and_the_contact_angular_stiffness():
    element = FilmOverrides().element(film(300.0), tilt=True)
    assert element.arrangement == "series" and element.has_tilt
    assert element.angular_contact_stiffness == film(300.0).angular_contact_stiffness
    np.testing.assert_array_equal(element.film_stiffness_matrix, film(300.0).film_stiffness_matrix)
    assert element.film_load == 715.3
    # an imposed k_nx3 lumps film and contact: it has no tilt rows (the config check refuses it)
    with pytest.raises(ConfigError, match="tilt rows") as error:
        FilmOverrides(axial_film_stiffness=6.6e5).element(film(300.0), tilt=True)
    assert error.value.key == "dynamics.axial_film_stiffness"
    damped = FilmOverrides(axial_film_damping=1.0e7).element(film(300.0), tilt=True)
    assert damped.film_damping_matrix[0][0] == 1.0e7 and damped.film_damping_matrix[1][1] == 2e3
    # without face radii (the paper model) the element is the axial one, matrices or not
    assert not FilmOverrides().element(film(300.0)).has_tilt
    bare = film(300.0)
    del bare.film_stiffness_matrix
    with pytest.raises(ConfigError, match="film_stiffness_matrix") as error:
        FilmOverrides().element(bare, tilt=True)
    assert error.value.key == "dynamics.model"


def test_the_map_finds_the_onset_between_its_speeds_and_the_study_file_keeps_it(tmp_path):
    # a heavy stator (0.1 kg m^2) on a soft film: its forward whirl loses stability near 3300 rpm
    cfg = tilt_config(inertia_transverse_stationary=0.1)
    speeds_rpm = np.arange(0.0, 4001.0, 500.0)
    films = [film(2 * math.pi * rpm / 60) for rpm in speeds_rpm]
    operating = {"minimum_gap": np.full(speeds_rpm.size, 2.0e-6)}
    shaft = shaft_stiffness_with_slope(paper_shaft())
    results = stages.map_dynamics(cfg, speeds_rpm, films, operating, shaft)
    onset = results.onset
    below = speeds_rpm[results.campbell.stable].max()
    assert below * 2 * math.pi / 60 < onset.speed < (below + 500) * 2 * math.pi / 60
    assert onset.whirl == "forward"
    # the least stable root is neutral there: the model at the onset, film interpolated
    inputs = dynamics_inputs(cfg)
    element = FilmOverrides().element(film(onset.speed), tilt=True)
    model = stages._model_of(inputs, shaft)(element, onset.speed)
    growth, row = growth_rate(natural_modes(model))
    assert abs(growth) <= 1e-7 * abs(natural_modes(model).eigenvalues[row, 0])
    ratio = results.harmonic.misalignment_ratio()
    assert np.all(np.isfinite(ratio[1:])) and np.all(ratio > 0)
    np.testing.assert_allclose(results.tilted_minimum_gap,
                               2.0e-6 - R_O * results.harmonic.misalignment_amplitude(),
                               rtol=1e-14)
    with h5py.File(tmp_path / "study.h5", "w") as h5file:
        for name in ("campbell", "harmonic"):
            group = h5file.create_group(name)
            study_file.write_scale(group, "speed", speeds_rpm, "rpm", "shaft speed of the map")
        study_file._write_campbell(h5file["campbell"], results)
        study_file._write_harmonic(h5file["harmonic"], results.harmonic,
                                   results.tilted_minimum_gap)
    campbell = xarray.open_dataset(tmp_path / "study.h5", group="campbell", engine="h5netcdf")
    assert campbell.stability_onset_speed.item() == pytest.approx(onset.speed * 30 / math.pi)
    assert campbell.stability_onset_speed.attrs["units"] == "rpm"
    assert str(campbell.stability_onset_whirl.values) == "forward"
    assert set(np.unique(campbell.whirl.values)) <= {"forward", "backward", "none"}
    assert campbell.whirl.dims == ("speed", "mode")
    harmonic = xarray.open_dataset(tmp_path / "study.h5", group="harmonic", engine="h5netcdf")
    assert harmonic.misalignment_ratio.dims == ("speed",)
    assert harmonic.relative_tilt_amplitude.dims == ("speed", "order", "tilt_axis")
    assert harmonic.tilted_minimum_gap.attrs["units"] == "m"
    # summary.md's notes name the onset and the misalignment
    with h5py.File(tmp_path / "study.h5", "r") as h5file:
        summary = {"dynamics": {"stability": ["stable at 800 r/min"]},
                   "campbell": read_group(h5file["campbell"]),
                   "harmonic": read_group(h5file["harmonic"])}
    notes = stability_notes(summary)
    assert f"stability onset (root bracketing between map speeds): {onset.speed * 30 / math.pi:.5g}" \
        " r/min, forward whirl" in " ".join(notes)
    assert any(note.startswith("relative misalignment") for note in notes)


def test_a_runout_that_closes_the_gap_is_reported_in_the_map_not_raised():
    # rings held stiffly (the rotating one on a square shaft: the bending shaft's own 4.7e5
    # N m/rad would let it follow) cannot follow: the relative tilt is the runout, r_o 1e-4 > h_min
    cfg = tilt_config(runout=1.0e-4, shaft_slope=False,
                      mount={"stationary_stiffness": 1.0e9, "rotating_stiffness": 1.0e9})
    speeds_rpm = np.array([0.0, 1000.0])
    films = [film(2 * math.pi * rpm / 60, angular=1e5, damping=9e4) for rpm in speeds_rpm]
    operating = {"minimum_gap": np.full(2, 2.0e-6)}
    results = stages.map_dynamics(cfg, speeds_rpm, films, operating,
                                  shaft_stiffness_with_slope(paper_shaft()))
    assert np.all(results.tilted_minimum_gap < 0)
    assert results.harmonic.misalignment_ratio() == pytest.approx([1.0, 1.0], abs=0.05)
    assert math.isnan(results.onset.speed)


def test_a_tilt_dynamics_file_rebuilds_its_model_and_keeps_the_whirl(tmp_path):
    from sealio import dynamics_file
    from sealio.params import dynamics_params

    cfg = tilt_config(duration=0.02)
    shaft = shaft_stiffness_with_slope(paper_shaft())
    with warnings.catch_warnings():  # the paper's torsion modes (23, 48 kHz) alias at 20 kHz
        warnings.filterwarnings("ignore", message=".*above the Nyquist frequency")
        result = stages.dynamics_at(cfg, film(125.66), shaft, 1200)
    assert result.model.dof[-4:] == ("ay1", "az1", "ay2", "az2") and result.response is not None
    path = tmp_path / "1200rpm.h5"
    dynamics_file.write(path, result.model, result.modes, result.response, result.summary,
                        result.harmonic, result.bodies, dynamics_params(cfg))
    rebuilt = dynamics_file.read_model(path)
    assert rebuilt.film == result.model.film and rebuilt.dof == result.model.dof
    np.testing.assert_array_equal(rebuilt.C, result.model.C)   # the gyroscope's skew part kept
    np.testing.assert_array_equal(natural_modes(rebuilt).eigenvalues,
                                  result.modes.eigenvalues)
    stored = xarray.open_dataset(path, engine="h5netcdf")
    assert set(np.unique(stored.whirl.values)) <= {"forward", "backward", "none"}
    assert list(stored.dof_units.values[-4:]) == ["rad"] * 4
    # the rings as bodies: the rotating ring's own mass from its section and density
    assert list(stored.ring.values) == ["rotating", "stationary"]
    assert float(stored.ring_mass[0]) == pytest.approx(
        1850.0 * np.pi * (0.040**2 - 0.0315**2) * 0.030, rel=1e-12)
    assert stored.ring_transverse_inertia.attrs["units"] == "kg m^2"
    element = xarray.open_dataset(path, group="film_element", engine="h5netcdf")
    assert element.film_stiffness_matrix.dims == ("generalized_force", "generalized_coordinate")
    assert list(element.generalized_coordinate.values) == ["z", "ay", "az"]
    paper = load_config(DEFAULT_CONFIG, SCHEMA)
    paper["dynamics"]["model"] = "paper"
    assert "face" in dynamics_params(cfg) and "face" not in dynamics_params(paper)
