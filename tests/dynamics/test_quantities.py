"""House rules of the dynamics package: one declaration (units, description, dims) per result
field, structured parameter errors, one name per quantity, one presentation path (figures from
result objects rebuilt from plain arrays; matplotlib only on demand)."""

import dataclasses
import math
import subprocess
import sys
from pathlib import Path

import matplotlib
import numpy as np
import pytest

import dynamics
from dynamics import (DOF, CampbellTable, Envelope, FilmElement, HarmonicResponse, Load, Modes,
                      ParameterError, ShaftComparison, Spectrum, StationComparison, TimeResponse,
                      amplitude_spectrum, build_model, harmonic_response, natural_modes,
                      paper_comparison, paper_parameters, paper_shaft, shaft_station_comparison,
                      shaft_stiffness, simulate, units_of)
from dynamics import figures
from dynamics.quantities import KEYS, quantity
from dynamics_tables import campbell, dims_of
from dynamics.response import ResponseSummary

matplotlib.use("Agg")

PACKAGE = Path(dynamics.__file__).parent
SHAFT_K = shaft_stiffness(paper_shaft())
RESULT_TYPES = (TimeResponse, ResponseSummary, Envelope, Spectrum, Modes, CampbellTable,
                HarmonicResponse, ShaftComparison, StationComparison, FilmElement)
FILE_DIMS = {"time", "dof", "dof_j", "mode", "envelope_time", "frequency", "peak", "speed",
             "order", "root", "side", "ring", "ring_j", "reading", "radial_mode",
             "generalized_force", "generalized_coordinate", "tilt_side", "tilt_axis", "state",
             "state_j", "harmonic"}


@pytest.fixture(scope="module")
def results():
    film = FilmElement("series", 3.7e8, 1.4e7, 4.32e8, film_load=2100.0)
    model = build_model(paper_parameters(damping_ratio=0.02), SHAFT_K, film)
    speed = 2 * math.pi * 20.0
    loads = [Load("F1x", "x2", 189.3, 1), Load("F2", ("y3", "z3"), 191.6, 1)]
    response = simulate(model, loads, speed, 0.5, 10000.0)
    summary = response.summary()
    modes = natural_modes(model)
    return {TimeResponse: response, ResponseSummary: summary, Envelope: response.envelope(),
            Spectrum: summary.opening_force_spectrum, Modes: modes,
            CampbellTable: campbell([speed, 2 * speed], [model, model], [1, 2], 0.1),
            HarmonicResponse: harmonic_response([speed], model, loads),
            ShaftComparison: paper_comparison(paper_shaft()),
            StationComparison: shaft_station_comparison(paper_parameters(), SHAFT_K),
            FilmElement: film}


def test_quantity_writes_exactly_units_description_dims():
    @dataclasses.dataclass
    class Probe:
        a: float = quantity("m", "a length", ("time",), default=1.0)
        b: int = 3

    (a, b) = dataclasses.fields(Probe)
    assert dict(a.metadata) == {"units": "m", "description": "a length", "dims": ("time",)}
    assert tuple(a.metadata) == KEYS and a.default == 1.0 and not b.metadata
    assert units_of(Probe) == {"a": "m"} and units_of(Probe()) == {"a": "m"}
    with pytest.raises(TypeError, match="metadata"):
        quantity("m", "x", metadata={})


@pytest.mark.parametrize("cls", RESULT_TYPES, ids=lambda c: c.__name__)
def test_every_field_of_every_result_type_is_declared_once(cls, results):
    fields = dataclasses.fields(cls)
    undeclared = [f.name for f in fields if "units" not in f.metadata]
    assert undeclared == ([] if cls is not ResponseSummary else ["opening_force_spectrum"])
    assert "units" not in vars(cls) or isinstance(vars(cls)["units"], property)  # no ClassVar dict
    instance = results[cls]
    assert set(instance.units) == {f.name for f in fields if f.metadata}
    for name, dims in dims_of(cls).items():
        assert set(dims) <= FILE_DIMS, (name, dims)
        value = getattr(instance, name)
        if value is None or isinstance(value, str):
            continue
        assert np.ndim(value) == len(dims) or (dims == ("dof",) and len(value) == len(DOF)) \
            or (isinstance(value, tuple) and len(dims) == 1), (name, np.shape(value), dims)


def test_units_the_files_use():
    assert units_of(TimeResponse)["q"] == "m or rad (see dof_units)"
    assert units_of(TimeResponse)["time"] == "s"
    assert units_of(Modes)["shapes"] == "m/sqrt(kg) or rad/sqrt(kg m^2)"
    assert dims_of(TimeResponse)["q"] == ("time", "dof") and dims_of(Envelope)["lower"] == ("envelope_time", "dof")
    assert dims_of(Spectrum)["peak_amplitude"] == ("peak",) and dims_of(Modes)["eigenvalues"] == ("mode", "root")


@pytest.mark.parametrize("make, parameter", [
    (lambda: dataclasses.replace(paper_parameters(), k_ey2=-1.0), "k_ey2"),
    (lambda: dataclasses.replace(paper_parameters(), preset="bolted"), "preset"),
    (lambda: dynamics.ShaftParameters(0.057, 1.5, 2.1e11, 0.2, 1.6), "rotating_ring_position"),
    (lambda: Load("F1", ("y2", "z2"), math.nan, 1), "amplitude"),
    (lambda: Load("F1", ("q9",), 1.0, 1), "dofs"),
    (lambda: dynamics.RingGeometry(0.08, 0.09, 0.03, 5e9), "inner_diameter"),
    (lambda: build_model({"k_nx2": 1.0}, SHAFT_K, None), "params"),
    (lambda: build_model(paper_parameters(), -SHAFT_K, None), "shaft_stiffness"),
    (lambda: amplitude_spectrum(np.ones(8), 100.0, window="hamming"), "window"),
    (lambda: campbell([1.0], [None], [1], 1.5), "margin"),
    (lambda: dynamics.Spring("k", "x1", "x2", -1.0), "stiffness"),
])
def test_parameter_errors_carry_the_field_name_and_value(make, parameter):
    with pytest.raises(ParameterError) as error:
        make()
    assert isinstance(error.value, ValueError)
    assert error.value.parameter == parameter


def test_simulate_names_its_arguments():
    model = build_model(paper_parameters(), SHAFT_K, FilmElement("series", 3.7e8, 1.4e7, 4.32e8))
    with pytest.raises(ParameterError) as error:
        simulate(model, [Load("F", "x2", 1.0, 1)], 100.0, 1.0, 10.0)
    assert error.value.parameter == "sample_rate" and error.value.value == 10.0
    assert not hasattr(model, "film_stiffness")  # film_stiffness is k_e, on the element only
    assert model.film.film_stiffness == 3.7e8


def test_importing_dynamics_imports_no_matplotlib():
    code = "import sys, dynamics; sys.exit('matplotlib' in sys.modules)"
    assert subprocess.run([sys.executable, "-c", code]).returncode == 0
    importing = [path.name for path in PACKAGE.glob("*.py")
                 if "import matplotlib" in path.read_text() or "from matplotlib" in path.read_text()]
    assert importing == ["figures.py"]
    source = (PACKAGE / "figures.py").read_text()
    assert "import pyplot" not in source and "pyplot." not in source


def test_figures_from_result_objects_rebuilt_from_plain_arrays(results):
    response = results[TimeResponse]
    # as a file gives it back: no velocity, lists and numpy scalars
    rebuilt = TimeResponse(time=np.array(response.time), dof=list(response.dof),
                           q=np.array(response.q), velocity=None, force=np.array(response.force),
                           opening_force=np.array(response.opening_force),
                           speed=np.float64(response.speed), sample_rate=10000.0,
                           film_load=2100.0)
    figure = figures.response_histories(rebuilt)
    assert len(figure.axes) == 8
    spectrum = results[Spectrum]
    again = Spectrum(frequency=spectrum.frequency, amplitude=spectrum.amplitude,
                     peak_frequency=spectrum.peak_frequency, peak_amplitude=spectrum.peak_amplitude,
                     window="hann", sample_rate=10000.0)
    assert figures.opening_force_spectrum(again, rebuilt.speed, 2100.0).axes[0].get_yscale() == "log"
    campbell_figure = figures.campbell_diagram(results[CampbellTable])
    assert campbell_figure.axes[0].get_xlabel() == "shaft speed [r/min]"
    assert campbell_figure.axes[1].get_ylabel() == "log decrement (1)"
    assert len(figures.mode_energy(results[Modes]).axes) == 2
    assert len(figures.harmonic_bode(results[HarmonicResponse]).axes) >= 2
    with pytest.raises(ValueError, match="order"):
        figures.harmonic_bode(results[HarmonicResponse], order=7)
