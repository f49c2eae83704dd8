"""sealio.study_file: per-speed results tabulated over speed, self-contained for xarray."""

import copy
import math
import shutil

import h5py
import numpy as np
import pytest
import xarray as xr
from samples import SCHEMA, SPEEDS_RPM

from dynamics import shaft_stiffness_with_slope
from fem import BoundaryPressures, FilmModel
from sealio import map_file, stages, study_file
from sealio.config import validate_config
from sealio.inputs import film_inputs, shaft_inputs
from sealio.params import film_params, study_params
from sealio.sweep import map_speeds, study_variants, sweep_axes
from sealio.reference import key_units
from sealio.speeds import speed_rad_s
from sealio.study_file import SweepAxis


def test_film_table_over_speed(study):
    with xr.open_dataset(study.path, group="film", engine="h5netcdf") as film:
        assert film["load"].dims == ("speed",)
        assert list(film["speed"].values) == SPEEDS_RPM and film["speed"].attrs["units"] == "rpm"
        for name in (
            "load",
            "stiffness",
            "damping",
            "leakage_inner",
            "leakage_outer",
            "friction_torque",
            "cavitation_fraction",
            "contact_stiffness_combined",
            "friction_power",
            "unknowns",
        ):
            np.testing.assert_array_equal(
                film[name].values, [getattr(f, name) for f in study.films], err_msg=name
            )
            assert film[name].attrs["units"] and film[name].attrs["description"]
        assert film["center_of_pressure"].dims == ("speed", "coordinate")
        assert float(film["load"].sel(speed=1200)) == study.films[1].load
        assert list(film["file"].values) == ["film/800rpm.h5", "film/1200rpm.h5"]
        assert "pressure" not in film and "speed_rpm" not in film


def test_dynamics_and_campbell_tables_over_speed(study):
    with xr.open_dataset(study.path, group="dynamics", engine="h5netcdf") as dynamics:
        assert dynamics["natural_frequency"].dims == ("speed", "mode")
        np.testing.assert_array_equal(
            dynamics["natural_frequency"].values, [run.modes.undamped_frequency for run in study.runs]
        )
        assert dynamics["opening_force_amplitude"].dims == ("speed",)
        assert dynamics["opening_force_amplitude"].attrs["units"] == "N"
        assert dynamics["dominant_dof"].dims == ("speed", "mode")
        assert list(dynamics["speed"].values) == SPEEDS_RPM
        for name in (
            "max_axial_displacement_rotating_ring",
            "max_radial_displacement_shaft",
            "steady_opening_force_amplitude",
        ):
            assert dynamics[name].dims == ("speed",), name
    with xr.open_dataset(study.path, group="campbell", engine="h5netcdf") as campbell:
        assert campbell["near_resonance"].dims == ("speed", "order", "mode")
        np.testing.assert_array_equal(
            campbell["near_resonance"].values, study.campbell.near_resonance
        )
        np.testing.assert_array_equal(campbell["order"].values, [1, 2, 3])
        # order x rpm / 60: independent of the code under test
        np.testing.assert_allclose(
            campbell["excitation_frequency"].sel(speed=1200).values, [20.0, 40.0, 60.0], rtol=1e-13
        )
    with xr.open_dataset(study.path, engine="h5netcdf") as root:
        assert list(root["speed"].values) == SPEEDS_RPM
        assert "campbell" in root.attrs["config"]


def test_the_margins_without_the_assumed_modal_damping_are_the_map_at_ratio_zero(study):
    # the study's dynamics.damping_ratio is 0.02; its margin without it is the map at 0
    assert study.cfg["dynamics"]["damping_ratio"] > 0
    bare = copy.deepcopy(study.cfg)
    bare["dynamics"]["damping_ratio"] = 0.0
    speeds, operating, rows = map_file.read(study.map_files)
    expected = stages.map_dynamics(bare, speeds, rows, operating,
                                   shaft_stiffness_with_slope(shaft_inputs(bare)))
    with xr.open_dataset(study.path, group="campbell", engine="h5netcdf") as campbell:
        stored = campbell["log_decrement_no_modal_damping"]
        assert stored.dims == ("speed", "mode") and stored.attrs["units"] == "1"
        np.testing.assert_array_equal(stored.values, expected.campbell.log_decrement)
        # the assumed damping is most of the margin of the lightly damped modes
        assert np.nanmin(campbell["log_decrement"].values) > np.nanmin(stored.values)
        onset = campbell["stability_onset_speed_no_modal_damping"].item()
    assert onset == pytest.approx(expected.onset.speed * 30 / math.pi, nan_ok=True)


def test_external_links_reach_the_per_speed_files_from_anywhere(study, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with h5py.File(study.path, "r") as h5file:
        link = h5file["files/film"].get("1200rpm", getlink=True)
        assert isinstance(link, h5py.ExternalLink) and link.filename == "film/1200rpm.h5"
        assert h5file["files/film/1200rpm/load"][()] == study.films[1].load
        np.testing.assert_array_equal(h5file["files/dynamics/800rpm/q"][()],
                                      study.runs[0].response.q)


def test_the_tables_are_self_contained(study, tmp_path):
    alone = tmp_path / "study.h5"
    shutil.copy(study.path, alone)  # the per-speed files are not there: dangling links
    for group in (None, "film", "dynamics"):
        with xr.open_dataset(alone, group=group, engine="h5netcdf") as ds:
            assert list(ds["speed"].values) == SPEEDS_RPM
    for group in ("operating", "campbell", "harmonic"):
        with xr.open_dataset(alone, group=group, engine="h5netcdf") as ds:
            assert list(ds["speed"].values) == list(study.map.speeds_rpm)
    assert study_file.read_summary(alone)["film"]["load"].shape == (2,)


def test_every_dataset_has_units_and_a_description(study):
    datasets = []
    with h5py.File(study.path, "r") as h5file:
        for group in (h5file, *(h5file[name] for name in
                                ("film", "dynamics", "operating", "campbell", "harmonic"))):
            datasets += [item for item in group.values() if isinstance(item, h5py.Dataset)]
        assert len(datasets) > 40
        for dataset in datasets:
            assert dataset.attrs["units"] and dataset.attrs["description"], dataset.name


def test_read_summary(study):
    summary = study_file.read_summary(study.path)
    np.testing.assert_array_equal(summary["speed_rpm"], SPEEDS_RPM)
    np.testing.assert_array_equal(summary["film"]["stiffness"], [f.stiffness for f in study.films])
    assert (
        summary["units"]["film/load"] == "N"
        and summary["units"]["dynamics/natural_frequency"] == "Hz"
    )
    assert summary["provenance"]["config"]["speeds_rpm"] == SPEEDS_RPM


def test_files_of_other_speeds_are_rejected(study, tmp_path):
    target = tmp_path / "study.h5"
    with pytest.raises(
        ValueError, match=r"800rpm.h5 holds speed 800 rpm, but its entry in speeds_rpm is 1200"
    ):
        study_file.write(
            target, [1200, 800], study.film_files, study.dynamics_files, study.map, {}
        )
    with pytest.raises(
        ValueError, match="one film and one dynamics file per speed: 2 speeds, 1 film files"
    ):
        study_file.write(
            target, SPEEDS_RPM, study.film_files[:1], study.dynamics_files, study.map, {}
        )
    with pytest.raises(ValueError, match="campbell speeds"):
        study_file.write(
            target,
            [800, 1200],
            study.film_files,
            study.dynamics_files,
            study.map._replace(speeds_rpm=study.map.speeds_rpm + 1.0),
            {},
        )
    assert not target.exists()


def test_the_map_groups_over_the_map_speeds(study):
    speeds = [0.0, 400.0, 800.0, 1200.0, 1600.0]
    with xr.open_dataset(study.path, group="operating", engine="h5netcdf") as operating:
        assert list(operating["speed"].values) == speeds
        np.testing.assert_array_equal(operating["gap"].values, study.map.operating["gap"])
        assert operating["gap"].attrs["units"] == "m" and operating["leakage_inner"].dims == ("speed",)
        # the map's 800 and 1200 rpm are the detailed films' (same mesh, same balance)
        detailed = {800.0: study.films[0], 1200.0: study.films[1]}
        for rpm, film in detailed.items():
            assert float(operating["gap"].sel(speed=rpm)) == pytest.approx(film.gap, rel=1e-9)
    with xr.open_dataset(study.path, group="campbell", engine="h5netcdf") as campbell:
        assert campbell["log_decrement"].dims == ("speed", "mode")
        np.testing.assert_array_equal(campbell["log_decrement"].values,
                                      study.campbell.log_decrement)
        assert campbell["kind"].dims == ("speed", "mode")
    with xr.open_dataset(study.path, group="harmonic", engine="h5netcdf") as harmonic:
        assert harmonic["displacement_amplitude"].dims == ("speed", "order", "dof")
        amplitude = harmonic["displacement_amplitude"].sel(dof="y3", order=1.0).values
        np.testing.assert_array_equal(amplitude,
                                      np.abs(study.map.harmonic.coordinate("y3")[:, 1]))
        assert harmonic["opening_force_phase"].attrs["units"] == "rad"


def test_a_sweep_is_a_named_dimension_and_each_combination_is_its_own_balance(study, tmp_path):
    cfg = copy.deepcopy(study.cfg)
    cfg["sweep"] = {"closing.balance_ratio": [0.7, 0.8], "pressure.outer": [4.0e5, 5.0e5]}
    # isothermal: the check below balances each combination's film at the fluid's viscosity
    cfg["thermal"].update(model="isothermal", deformation=False)
    cfg = validate_config(cfg, SCHEMA)
    axes = [SweepAxis(key, name, values, key_units(SCHEMA, key))
            for key, name, values in sweep_axes(cfg)]
    shaft = shaft_stiffness_with_slope(shaft_inputs(cfg))
    grid = {}
    for variant in study_variants(cfg)[1:]:  # as the map and study jobs do, one batch each
        batch = tmp_path / variant["film"] / "batch0.h5"
        speeds = map_speeds(variant["config"])
        map_file.write(batch, speeds, stages.map_films(variant["config"], speeds),
                       film_params(variant["config"]))
        speeds, operating, rows = map_file.read([batch])
        grid[variant["index"]] = stages.map_dynamics(variant["config"], speeds, rows, operating,
                                                     shaft)
    path = tmp_path / "study.h5"
    study_file.write(path, SPEEDS_RPM, study.film_files, study.dynamics_files, study.map,
                     study_params(cfg), sweep=(axes, grid))
    with xr.open_dataset(path, group="sweep", engine="h5netcdf") as sweep:
        assert sweep["gap"].dims == ("balance_ratio", "outer", "speed")
        assert list(sweep["balance_ratio"].values) == [0.7, 0.8]
        assert sweep["outer"].attrs["units"] == "Pa" and sweep["gap"].attrs["units"] == "m"
        gap = sweep["gap"].sel(speed=1200.0)
        # independently: the film model of that face balancing A [p_i + B (p_o - p_i) + p_sp]
        inputs = film_inputs(cfg)
        area = math.pi * (inputs.face.outer_radius**2 - inputs.face.inner_radius**2)
        for ratio in (0.7, 0.8):
            for outer in (4.0e5, 5.0e5):
                pressures = BoundaryPressures(inputs.pressures.inner, outer)
                force = area * (pressures.inner + ratio * (outer - pressures.inner)
                                + cfg["closing"]["spring_pressure"])
                model = FilmModel(inputs.face, inputs.fluid, pressures, inputs.mesh,
                                  inputs.contact)
                film = model.balance(speed_rad_s(1200), force)
                assert float(gap.sel(balance_ratio=ratio, outer=outer)) == pytest.approx(
                    film.gap, rel=1e-4)
        # more closing force, a thinner film
        assert np.all(sweep["gap"].sel(balance_ratio=0.8) < sweep["gap"].sel(balance_ratio=0.7))
        assert sweep["lowest_log_decrement"].dims == ("balance_ratio", "outer", "speed")
        assert sweep["stable"].values.all()
        # stable over every map: no onset in any combination
        assert sweep["stability_onset_speed"].dims == ("balance_ratio", "outer")
        assert np.isnan(sweep["stability_onset_speed"].values).all()


def test_per_speed_mode_tables_of_different_lengths_are_padded():
    # a film element with memory gives each speed as many modes as its reduced order needs
    from sealio.study_file import _stacked

    stacked = _stacked([np.array([1.0, 2.0]), np.array([3.0, 4.0, 5.0])])
    np.testing.assert_array_equal(stacked, [[1.0, 2.0, np.nan], [3.0, 4.0, 5.0]])
    whirl = _stacked([np.array(["forward"]), np.array(["forward", "none"])])
    assert whirl.tolist() == [["forward", ""], ["forward", "none"]]
    flags = _stacked([np.array([True]), np.array([False, True])])
    assert flags[0, 0] == 1.0 and np.isnan(flags[0, 1])
    same = _stacked([np.array(3), np.array(4)])
    assert same.tolist() == [3, 4]
