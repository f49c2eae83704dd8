"""sealio.dynamics_file: a real short run written, read back and opened in xarray."""

import h5py
import numpy as np
import pytest
import xarray as xr

from dynamics import FilmElement, model_dof, natural_modes
from sealio import dynamics_file


def test_the_run_is_stored_whole(study):
    model, modes, response, summary, *_ = study.runs[1]
    spectrum = summary.opening_force_spectrum
    content = dynamics_file.read(study.dynamics_files[1])
    # the sample study is the default's: the tilt model's 15 coordinates
    assert tuple(content["dof"]) == model_dof("tilt") == tuple(content["dof_j"]) == model.dof
    np.testing.assert_array_equal(content["time"], response.time)
    np.testing.assert_array_equal(content["q"], response.q)
    np.testing.assert_array_equal(content["force"], response.force)
    np.testing.assert_array_equal(content["opening_force"], response.opening_force)
    for name in ("M", "C", "K"):
        np.testing.assert_array_equal(content[name], getattr(model, name))
    np.testing.assert_array_equal(content["natural_frequency"], modes.undamped_frequency)
    np.testing.assert_array_equal(content["mode_shape"], modes.shapes)
    assert tuple(content["dominant_dof"]) == modes.dominant_dof
    np.testing.assert_array_equal(content["spectrum"]["amplitude"], spectrum.amplitude)
    np.testing.assert_array_equal(content["spectrum"]["peak_frequency"], spectrum.peak_frequency)
    assert content["spectrum"]["window"] == spectrum.window
    assert content["speed_rpm"] == pytest.approx(1200.0, rel=1e-14)
    assert list(content["dof_units"]) == ["m"] * 6 + ["rad"] + ["m"] * 3 + ["rad"] + ["rad"] * 4


def test_summary_scalars_match_an_independent_reduction_of_the_stored_histories(study):
    content = dynamics_file.read(study.dynamics_files[1])
    q, time, force = content["q"], content["time"], content["opening_force"]
    column = {name: i for i, name in enumerate(content["dof"])}
    steady = force[time >= content["transient"]]
    assert content["opening_force_amplitude"] == pytest.approx(
        (steady.max() - steady.min()) / 2, rel=1e-12
    )
    assert content["opening_force_amplitude_total"] == pytest.approx(
        (force.max() - force.min()) / 2, rel=1e-12
    )
    assert content["max_axial_displacement_rotating_ring"] == pytest.approx(
        np.abs(q[:, column["x2"]]).max(), rel=1e-12
    )
    assert content["max_axial_displacement_stationary_ring"] == pytest.approx(
        np.abs(q[:, column["x1"]]).max(), rel=1e-12
    )
    shaft = np.hypot(q[:, column["y3"]], q[:, column["z3"]]).max()
    assert content["max_radial_displacement_shaft"] == pytest.approx(shaft, rel=1e-12)
    ring = np.hypot(q[:, column["y2"]], q[:, column["z2"]]).max()
    assert content["max_radial_displacement_rotating_ring"] == pytest.approx(ring, rel=1e-12)


def test_the_dynamics_file_opens_in_xarray_with_named_dimensions(study):
    model, modes, response, *_ = study.runs[0]
    with xr.open_dataset(study.dynamics_files[0], engine="h5netcdf") as ds:
        assert ds["q"].dims == ("time", "dof") and ds["K"].dims == ("dof", "dof_j")
        assert float(ds["K"].sel(dof="x1", dof_j="x2")) == model.K[0, 3]
        np.testing.assert_array_equal(ds["q"].sel(dof="x2").values, response.q[:, 3])
        assert ds["time"].dtype == np.float64 and ds["time"].attrs["units"] == "s"
        assert ds["natural_frequency"].dims == ("mode",) and list(ds["mode"].values) == list(
            range(1, len(modes.kind) + 1)
        )
        assert ds["mode_shape"].dims == ("dof", "mode")
        for name, variable in ds.variables.items():
            assert variable.attrs.get("units") and variable.attrs.get("description"), name
    with xr.open_dataset(study.dynamics_files[0], group="spectrum", engine="h5netcdf") as spectrum:
        assert spectrum["amplitude"].dims == ("frequency",)
        assert spectrum["peak_frequency"].dims == ("peak",)
        assert spectrum["frequency"].attrs["units"] == "Hz"


def test_the_spectrum_peaks_are_stored_largest_first(study):
    spectrum = study.runs[0].summary.opening_force_spectrum
    assert len(spectrum.peak_frequency) > 0  # the sample must exercise the peak datasets
    with h5py.File(study.dynamics_files[0], "r") as h5file:
        peaks = h5file["spectrum/peak_amplitude"][()]
        assert np.all(np.diff(peaks) <= 0)


def test_mismatched_coordinates_are_rejected(study, tmp_path):
    model, modes, response, summary, harmonic, _ = study.runs[0]
    reordered = type(model)(dof=tuple(reversed(model.dof)), M=model.M, C=model.C, K=model.K,
                            film=model.film)
    with pytest.raises(ValueError, match="share one dof order"):
        dynamics_file.write(tmp_path / "bad.h5", reordered, modes, response, summary, harmonic, None,
                            {})
    assert not (tmp_path / "bad.h5").exists()


def test_the_envelope_is_each_revolution_s_extremes(study):
    content = dynamics_file.read(study.dynamics_files[1])
    q, time = content["q"], content["time"]
    revolution = 60.0 / content["speed_rpm"]  # s
    starts = content["envelope_time"]
    assert starts[0] == 0.0 and np.diff(starts) == pytest.approx(revolution, rel=1e-3)
    for k, start in enumerate(starts):
        window = (time >= start - 1e-12) & (time < start + revolution - 1e-12)
        np.testing.assert_array_equal(content["envelope_lower"][k], q[window].min(axis=0))
        np.testing.assert_array_equal(content["envelope_upper"][k], q[window].max(axis=0))
    with xr.open_dataset(study.dynamics_files[1], engine="h5netcdf") as dataset:
        assert dataset["envelope_upper"].dims == ("envelope_time", "dof")


def test_the_model_reads_back_alone(study):
    model, modes, *_ = study.runs[1]
    stored = dynamics_file.read_model(study.dynamics_files[1])
    assert stored.dof == model.dof
    for name in ("M", "C", "K"):
        np.testing.assert_array_equal(getattr(stored, name), getattr(model, name))
    assert stored.film == model.film
    # the whole model, film element included, comes back from the file: the same modes
    again = natural_modes(stored)
    np.testing.assert_array_equal(again.eigenvalues, modes.eigenvalues)
    assert again.kind == modes.kind


def test_the_film_element_group_holds_the_interface_names(study):
    model = study.runs[0].model
    with h5py.File(study.dynamics_files[0], "r") as h5file:
        group = h5file["film_element"]
        assert set(group) >= {"arrangement", "film_stiffness", "film_damping",
                              "contact_stiffness", "coordinates", "film_load"}
        assert group["arrangement"].asstr()[()] == model.film.arrangement == "parallel"
        assert list(group["coordinates"].asstr()[()]) == ["x1", "x2"]
        assert group["film_stiffness"].attrs["units"] == "N/m"
    film = study.films[0]
    # W0 of a parallel element is the whole opening force: film load plus asperity load
    assert model.film.film_load == film.opening_force == film.load + film.contact_load
    assert model.film.film_stiffness == film.stiffness
    assert model.film.contact_stiffness == film.contact_stiffness


def test_stability_and_the_steady_amplitudes_are_stored(study):
    _, modes, _, _, harmonic, _ = study.runs[1]
    content = dynamics_file.read(study.dynamics_files[1])
    assert content["stable"] == 1 and content["stability"].startswith("stable at 1200 r/min")
    np.testing.assert_array_equal(content["log_decrement"], modes.log_decrement)
    assert content["steady_opening_force_amplitude"] == harmonic.steady_amplitude(
        "opening_force")[0]
    assert content["steady_radial_amplitude_shaft"] == harmonic.steady_amplitude("y3")[0] > 0


def test_an_unstable_speed_is_written_without_a_response(study, tmp_path):
    model, _, _, _, harmonic, _ = study.runs[0]
    diverging = type(model)(dof=model.dof, M=model.M, C=model.C, K=model.K,
                            film=FilmElement("parallel", -1.0e9, model.film.film_damping, 0.0,
                                             film_load=700.0))
    modes = natural_modes(diverging)
    assert modes.statically_unstable
    path = tmp_path / "unstable.h5"
    dynamics_file.write(path, diverging, modes, None, None, harmonic, None, {})
    content = dynamics_file.read(path)
    assert content["stable"] == 0 and content["stability"].startswith("statically unstable")
    assert content["q"].shape == (0, len(model.dof)) and np.isnan(content["opening_force_amplitude"])
    with xr.open_dataset(path, engine="h5netcdf") as dataset:
        assert dataset.sizes["time"] == 0
