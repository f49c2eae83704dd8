"""sealio.config: YAML-1.1 numbers, schema with defaults, physics checks, builders, param subsets."""

import copy
import dataclasses
import math
from pathlib import Path
from types import SimpleNamespace

import jsonschema
import pytest
import yaml

from dynamics import default_loads
from sealio.config import coerce_numbers, load_config, load_schema, validate_config
from sealio.errors import ConfigError
from sealio.inputs import dynamics_inputs, film_inputs, mesh_file, shaft_inputs
from sealio.params import dynamics_params, film_params, shaft_params, study_params
from sealio.speeds import speed_label, speed_rad_s
from fem import AsperityContact, ClosingForce, HertzContact
from fem.contact import combined_modulus
from fem.parameters import Roughness
from sealio.inputs import _construct
from samples import DEFAULT_CONFIG, SCHEMA

MINIMAL = """
speeds_rpm: [800, 1200]
face: {inner_radius: 0.0315, outer_radius: 0.0375, film_thickness: 3.43e-6}
fluid: {viscosity: 0.03}
pressure: {inner: 1e5, outer: 5.0e5}
"""


def minimal():
    return yaml.safe_load(MINIMAL)


def with_value(path, value, cfg=None):
    """A copy of `cfg` (default: MINIMAL) with the value at the dotted `path` set."""
    cfg = copy.deepcopy(minimal() if cfg is None else cfg)
    *parents, last = path.split(".")
    node = cfg
    for key in parents:
        node = node[int(key)] if isinstance(node, list) else node.setdefault(key, {})
    node[int(last) if isinstance(node, list) else last] = value
    return cfg


def test_the_schema_is_a_valid_draft_2020_12_schema():
    schema = load_schema(SCHEMA)
    jsonschema.Draft202012Validator.check_schema(schema)
    assert schema["$schema"] == "https://json-schema.org/draft/2020-12/schema"


def test_the_default_config_is_valid_and_keeps_its_values():
    cfg = load_config(DEFAULT_CONFIG, SCHEMA)
    raw = yaml.safe_load(DEFAULT_CONFIG.read_text())
    assert cfg["speeds_rpm"] == raw["speeds_rpm"] == [800, 1200, 1600]
    assert cfg["face"] == raw["face"]
    assert cfg["dynamics"]["parameters"] == raw["dynamics"]["parameters"]
    assert cfg["dynamics"]["loads"] == raw["dynamics"]["loads"]


def test_yaml_11_exponent_text_becomes_numbers():
    text = """
study: 1e5
speeds_rpm: [8e2, 1.2e3, 1600]
face: {inner_radius: 3.15e-2, outer_radius: 0.0375, film_thickness: 1e-6, coning: 0.0}
fluid: {viscosity: 3e-2, cavitation_pressure: 1e3}
pressure: {inner: 1e5, outer: 1.0e5}
mesh: {radial: 1.6e1, circumferential: 192, order: 2}
dynamics:
  sample_rate: 2e4
  loads:
    - {name: 1e3, dofs: [y2, z2], amplitude: 1.893e2, order: 1}
"""
    raw = yaml.safe_load(text)
    # the premise: PyYAML (YAML 1.1, as Snakemake reads it) gives text here
    assert raw["face"]["film_thickness"] == "1e-6"
    assert raw["pressure"] == {"inner": "1e5", "outer": "1.0e5"}
    cfg = validate_config(raw, SCHEMA)
    assert cfg["face"]["film_thickness"] == 1e-6
    assert cfg["pressure"] == {"inner": 1e5, "outer": 1e5}
    assert cfg["speeds_rpm"] == [800.0, 1200.0, 1600]
    assert {key: cfg["fluid"][key] for key in ("viscosity", "cavitation_pressure",
                                               "cavitation_model")} == {
        "viscosity": 0.03, "cavitation_pressure": 1000.0, "cavitation_model": "jfo"}
    assert cfg["dynamics"]["sample_rate"] == 20000.0
    assert cfg["mesh"]["radial"] == 16 and isinstance(cfg["mesh"]["radial"], int)
    assert cfg["dynamics"]["loads"][0]["amplitude"] == 189.3
    # text stays text where the schema wants text
    assert cfg["study"] == "1e5"
    assert cfg["dynamics"]["loads"][0]["name"] == "1e3"
    assert raw["face"]["film_thickness"] == "1e-6", "the input must not be modified"


def test_coerce_numbers_only_where_the_schema_wants_numbers():
    cfg = coerce_numbers(
        {
            "study": "2e3",
            "mesh": {"order": "2", "radial": "16.0"},
            "speeds_rpm": ["1e3"],
            "dynamics": {"preset": "1e0", "parameters": {"k_nx2": "5.6e6"}},
        },
        SCHEMA,
    )
    assert cfg == {
        "study": "2e3",
        "mesh": {"order": 2, "radial": 16},
        "speeds_rpm": [1000.0],
        "dynamics": {"preset": "1e0", "parameters": {"k_nx2": 5.6e6}},
    }


def test_defaults_are_filled_and_the_input_is_untouched():
    raw = minimal()
    before = copy.deepcopy(raw)
    cfg = validate_config(raw, SCHEMA)
    assert raw == before
    assert cfg["study"] == "example"
    assert cfg["face"]["coning"] == 0.0 and cfg["face"]["waviness"] == {
        "amplitude": 0.0,
        "count": 0,
    }
    assert cfg["mesh"] == {"radial": 16, "circumferential": 192, "order": 2}
    assert cfg["contact"] == {"model": "asperity", "stiffness": 4.32e8, "roughness": 3.0e-7,
                              "asperity_density": 6.667e9, "asperity_radius": 2.0e-5,
                              "modulus": 2.45e10, "friction_coefficient": 0.1}
    assert cfg["operating"] == {"gap": "balanced"}
    assert cfg["closing"] == {"balance_ratio": 0.75, "spring_pressure": 1.5e5}
    assert cfg["map"] == {"batch": 16} and cfg["sweep"] == {}
    assert cfg["dynamics"]["campbell"] == {"orders": [1, 2, 3], "margin": 0.1}
    assert "loads" not in cfg["dynamics"]
    # defaults are copies, never shared with the schema or between two configs
    cfg["dynamics"]["campbell"]["orders"].append(9)
    assert validate_config(minimal(), SCHEMA)["dynamics"]["campbell"]["orders"] == [1, 2, 3]


@pytest.mark.parametrize(
    "path, value, key",
    [
        ("face.coning", float("nan"), "face.coning"),
        ("fluid.viscosity", float("inf"), "fluid.viscosity"),
        ("pressure.outer", "nan", "pressure.outer"),
        ("speeds_rpm", [800, float("nan")], "speeds_rpm.1"),
    ],
)
def test_non_finite_numbers_are_rejected(path, value, key):
    with pytest.raises(
        ConfigError, match=rf"config key {key} = nan|config key {key} = inf"
    ) as info:
        validate_config(with_value(path, value), SCHEMA)
    assert info.value.key == key and "finite" in str(info.value)


def test_yaml_nan_is_rejected():
    cfg = yaml.safe_load(MINIMAL.replace("film_thickness: 3.43e-6", "film_thickness: .nan"))
    assert math.isnan(cfg["face"]["film_thickness"])
    with pytest.raises(ConfigError, match="face.film_thickness = nan: must be a finite number"):
        validate_config(cfg, SCHEMA)


@pytest.mark.parametrize(
    "path, value, key, words",
    [
        ("face.inner_radius", 0.04, "face.inner_radius", "smaller than outer_radius"),
        ("face.inner_radius", -0.01, "face.inner_radius", "less than or equal to the minimum of 0"),
        (
            "face.film_thickness",
            0.0,
            "face.film_thickness",
            "less than or equal to the minimum of 0",
        ),
        ("fluid.viscosity", -0.03, "fluid.viscosity", "less than or equal to the minimum of 0"),
        ("fluid.viscosity", "thick", "fluid.viscosity", "not of type 'number'"),
        ("face.waviness.amplitude", -1e-7, "face.waviness.amplitude", ">= 0"),
        ("speeds_rpm", [], "speeds_rpm", "should be non-empty"),
        ("speeds_rpm", [800, -5], "speeds_rpm.1", "less than or equal to the minimum of 0"),
        ("speeds_rpm", [800, 1200, 800.0], "speeds_rpm", "non-unique"),
        ("speeds_rpm", [800, 1200.5], "speeds_rpm.1", "whole number of rpm"),
        ("mesh.radial", 0, "mesh.radial", "less than the minimum of 1"),
        ("mesh.radial", "16.5", "mesh.radial", "not of type 'integer'"),
        ("mesh.order", 3, "mesh.order", "is not one of [1, 2]"),
        ("paraview.formats", ["vtk"], "paraview.formats.0", "is not one of ['vtu', 'xdmf']"),
        ("impedance.enabled", False, "impedance.enabled", "dynamics.film_element impedance needs"),
        ("impedance.tolerance", 0.0, "impedance.tolerance", "less than or equal to the minimum"),
        ("paraview.formats", ["vtu", "vtu"], "paraview.formats", "non-unique"),
        ("mesh.file", "no/such/mesh.msh", "mesh.file", "no such file"),
        ("study", "../elsewhere", "study", "does not match"),
        ("study", "a b", "study", "does not match"),
        ("face.inner_radios", 0.03, "face.inner_radios", "unknown key"),
        ("dynamics.preset", "floating", "dynamics.preset", "is not one of"),
        (
            "dynamics.parameters.k_foo",
            1.0,
            "dynamics.parameters.k_foo",
            "SealParameters has no field 'k_foo'",
        ),
        (
            "dynamics.parameters.mass_shaft",
            0.0,
            "dynamics.parameters.mass_shaft",
            "must be positive",
        ),
        (
            "shaft.rotating_ring_position",
            2.0,
            "shaft.rotating_ring_position",
            "between the supports",
        ),
        (
            "dynamics.loads",
            [{"name": "F9", "dofs": ["y2", "q9"], "amplitude": 1.0, "order": 1}],
            "dynamics.loads.0.dofs",
            "unknown coordinate 'q9'",
        ),
        (
            "dynamics.loads",
            [{"name": "F9", "dofs": ["y2", "y2"], "amplitude": 1.0, "order": 1}],
            "dynamics.loads.0.dofs",
            "must differ",
        ),
        ("fluid.cavitation_pressure", 2.0e5, "fluid.cavitation_pressure", "above the inner pressure"),
        ("dynamics.duration", 1e-9, "dynamics.duration", "samples"),
        ("dynamics.duration", 1.0e6, "dynamics.duration", "a run needs 8 to 2e+06"),
        ("mesh.circumferential", 100_000, "mesh.circumferential", "more than 500000"),
        ("dynamics.parameters.damping_ratio", 0.3, "dynamics.parameters.damping_ratio",
         "as dynamics.damping_ratio"),
    ],
)
def test_each_error_names_the_key_and_the_value(path, value, key, words):
    with pytest.raises(ConfigError) as info:
        validate_config(with_value(path, value), SCHEMA)
    message = str(info.value)
    assert info.value.key == key
    assert message.startswith(f"config key {key} = ")
    assert words in message
    if not isinstance(value, list):
        assert str(value) in message


def test_a_missing_key_is_named():
    cfg = minimal()
    del cfg["face"]["outer_radius"]
    with pytest.raises(ConfigError, match="config key face.outer_radius = None: is required"):
        validate_config(cfg, SCHEMA)


def test_text_for_a_number_gets_the_yaml_hint():
    with pytest.raises(ConfigError, match=r"fluid.viscosity = '3e-2 Pa s'.*write 1.0e-6"):
        validate_config(with_value("fluid.viscosity", "3e-2 Pa s"), SCHEMA)


def test_a_closing_gap_is_rejected_with_its_minimum_and_where():
    # coned inwards: h = h0 + beta (r - r_i) - a is smallest at r_o, theta = pi/N
    h0, beta, amplitude, count = 3.43e-6, -1.0e-3, 0.5e-6, 3
    cfg = with_value("face.coning", beta)
    cfg["face"]["waviness"] = {"amplitude": amplitude, "count": count}
    expected = h0 + beta * (0.0375 - 0.0315) - amplitude
    with pytest.raises(ConfigError) as info:
        validate_config(cfg, SCHEMA)
    message = str(info.value)
    assert info.value.key == "face.film_thickness" and "3.43e-06" in message
    assert f"{expected:.6g}" in message and "r = 0.0375" in message
    assert f"theta = {math.pi / count:.6g}" in message


def test_waviness_deeper_than_the_film_closes_the_gap():
    cfg = minimal()
    cfg["face"]["waviness"] = {"amplitude": 4e-6, "count": 2}
    with pytest.raises(ConfigError, match=f"{3.43e-6 - 4e-6:.6g}"):
        validate_config(cfg, SCHEMA)
    cfg["face"]["waviness"]["amplitude"] = 3.4e-6  # 0.03 um left: still a film
    validate_config(cfg, SCHEMA)


def test_the_sample_rate_must_resolve_the_fastest_load_at_the_highest_speed():
    cfg = with_value("speeds_rpm", [600, 1800])
    cfg["dynamics"] = {
        "sample_rate": 170.0,
        "loads": [
            {"name": "F1", "dofs": ["y2", "z2"], "amplitude": 1.0, "order": 1},
            {"name": "blade", "dofs": ["x2"], "amplitude": 1.0, "order": 3},
        ],
    }
    # order 3 at 1800 rpm: 90 Hz, so at least 180 Hz
    with pytest.raises(ConfigError) as info:
        validate_config(cfg, SCHEMA)
    assert info.value.key == "dynamics.sample_rate"
    assert (
        "170.0" in str(info.value) and "'blade'" in str(info.value) and "180 Hz" in str(info.value)
    )
    cfg["dynamics"]["sample_rate"] = 180.0
    validate_config(cfg, SCHEMA)


def test_an_existing_mesh_file_of_the_face_is_accepted(tmp_path):
    from fem import MeshOptions
    from fem.export import write_mesh
    from fem.film.mesh import annulus_mesh

    path = tmp_path / "face.vtu"
    write_mesh(annulus_mesh(0.0315, 0.0375, MeshOptions(2, 24, 2)), path)
    assert mesh_file(validate_config(with_value("mesh.file", str(path)), SCHEMA)) == str(path)


@pytest.mark.parametrize("content, words", [
    ("a mesh file", "not a mesh of the face"),
    (None, "lies on neither circle"),
])
def test_a_mesh_file_that_is_not_the_face_is_rejected(tmp_path, content, words):
    path = tmp_path / "face.vtu"
    if content is None:  # a real mesh, of another annulus
        from fem import MeshOptions
        from fem.export import write_mesh
        from fem.film.mesh import annulus_mesh

        write_mesh(annulus_mesh(0.02, 0.0375, MeshOptions(2, 24, 1)), path)
    else:
        path.write_text(content)
    with pytest.raises(ConfigError, match=words) as info:
        validate_config(with_value("mesh.file", str(path)), SCHEMA)
    assert info.value.key == "mesh.file" and str(path) in str(info.value)


def test_validation_is_idempotent_and_allows_no_loads():
    cfg = with_value("dynamics.loads", [])
    once = validate_config(cfg, SCHEMA)
    assert validate_config(once, SCHEMA) == once
    assert dynamics_inputs(once).loads == ()


def test_a_config_that_is_not_a_mapping_or_file_is_rejected(tmp_path):
    with pytest.raises(ConfigError, match="must be a mapping"):
        validate_config([1, 2], SCHEMA)
    with pytest.raises(ConfigError, match="no such file"):
        load_config(tmp_path / "missing.yaml", SCHEMA)


def test_builders_give_the_package_inputs():
    cfg = load_config(DEFAULT_CONFIG, SCHEMA)
    face, fluid, pressures, mesh, contact, closing, closing_force, gap, _ = film_inputs(cfg)
    assert (face.inner_radius, face.outer_radius, face.film_thickness) == (0.0315, 0.0375, 3.43e-6)
    assert (face.coning, face.waviness_amplitude, face.waviness_count) == (1.5e-4, 0.5e-6, 3)
    # the default's Walther law (ISO VG 32) at the sealed 313.15 K: rho nu40
    assert (fluid.viscosity, fluid.cavitation_pressure) == (pytest.approx(870.0 * 3.2e-5,
                                                                          rel=1e-12), 0.0)
    assert fluid.cavitation_model == "jfo" and fluid.mass_conserving
    assert (pressures.inner, pressures.outer) == (1e5, 5e5)
    assert (mesh.radial, mesh.circumferential, mesh.order) == (16, 192, 2)
    assert isinstance(contact, AsperityContact) and contact.roughness == 3.0e-7
    assert (closing.balance_ratio, closing.spring_pressure, gap) == (0.75, 1.5e5, "balanced")
    # F_close = A [p_i + B (p_o - p_i) + p_sp], A = pi (r_o^2 - r_i^2)
    area = math.pi * (0.0375 ** 2 - 0.0315 ** 2)
    assert closing_force == pytest.approx(area * (1e5 + 0.75 * 4e5 + 1.5e5), rel=1e-14)
    hertz = film_inputs(validate_config(with_value("contact.model", "hertz_series", cfg), SCHEMA))
    assert isinstance(hertz.contact, HertzContact) and hertz.contact.stiffness == 4.32e8
    assert mesh_file(cfg) is None
    shaft = shaft_inputs(cfg)
    assert (shaft.diameter, shaft.length, shaft.rotating_ring_position) == (0.057, 1.5, 0.35)
    parameters, loads, duration, sample_rate, overrides, tilt, face_radii = dynamics_inputs(cfg)
    assert tilt is not None and face_radii == (0.0315, 0.0375)  # the default: dynamics.model tilt
    assert parameters.preset == "paper" and parameters.damping_ratio == 0.02
    assert parameters.k_nx4 == 6.63e7 and parameters.mass_shaft == 4.34
    assert [load.name for load in loads] == ["F1", "F1x", "F2", "F2x", "M1", "M2", "runout"]
    assert loads[0].dofs == ("y2", "z2") and loads[0].amplitude == 189.3
    assert (duration, sample_rate) == (5.0, 20000.0)
    film = SimpleNamespace(contact_model="hertz_series", stiffness=1.0, damping=2.0,
                           contact_stiffness=4.32e8, opening_force=700.0)
    element = overrides.element(film)
    assert (element.arrangement, element.film_stiffness, element.film_damping,
            element.contact_stiffness, element.film_load) == ("series", 1.0, 2.0, 4.32e8, 700.0)


def test_dynamics_inputs_defaults_and_overrides():
    cfg = validate_config(minimal(), SCHEMA)
    inputs = dynamics_inputs(cfg)
    assert inputs.loads == default_loads()
    assert inputs.parameters.k_theta12 == 4.47e8  # unset fields keep the paper's Table 4 reading
    cfg = minimal()
    cfg["dynamics"] = {
        "axial_film_stiffness": 6.6e5,
        "parameters": {"k_nx4": 2.663e7},
        "loads": [
            {
                "name": "U",
                "dofs": ["y3", "z3"],
                "amplitude": 2.0,
                "order": 1,
                "speed_exponent": 2,
                "reference_speed_rpm": 1200,
            }
        ],
    }
    inputs = dynamics_inputs(validate_config(cfg, SCHEMA))
    assert inputs.parameters.k_nx4 == 2.663e7
    film = SimpleNamespace(contact_model="asperity", stiffness=1.0, damping=2.0,
                           contact_stiffness=3.0, opening_force=700.0)
    element = inputs.overrides.element(film)
    # an imposed k_nx3 is one spring beside the film's damping: the paper's model
    assert (element.arrangement, element.film_stiffness, element.film_damping,
            element.contact_stiffness, element.film_load) == ("parallel", 6.6e5, 2.0, 0.0, 700.0)
    assert inputs.loads[0].reference_speed == pytest.approx(40.0 * math.pi, rel=1e-15)


def test_each_stage_sees_only_its_keys():
    base = validate_config(minimal(), SCHEMA)
    changed_dynamics = validate_config(with_value("dynamics.duration", 1.0), SCHEMA)
    assert film_params(changed_dynamics) == film_params(base)
    assert dynamics_params(changed_dynamics) != dynamics_params(base)
    changed_campbell = validate_config(with_value("dynamics.campbell.margin", 0.2), SCHEMA)
    assert dynamics_params(changed_campbell) == dynamics_params(base)
    assert study_params(changed_campbell) != study_params(base)
    assert film_params(changed_campbell) == film_params(base)
    changed_closing = validate_config(with_value("closing.balance_ratio", 0.8), SCHEMA)
    assert film_params(changed_closing) != film_params(base)
    assert dynamics_params(changed_closing) == dynamics_params(base)
    changed_mesh = validate_config(with_value("mesh.radial", 8), SCHEMA)
    assert film_params(changed_mesh) != film_params(base)
    assert dynamics_params(changed_mesh) == dynamics_params(base)
    assert shaft_params(changed_mesh) == shaft_params(base)
    changed_shaft = validate_config(with_value("shaft.length", 1.2), SCHEMA)
    assert shaft_params(changed_shaft) != shaft_params(base)
    assert dynamics_params(changed_shaft) != dynamics_params(base)
    assert film_params(changed_shaft) == film_params(base)
    assert set(study_params(base)) == {"study", "speeds_rpm", "map", "sweep", "dynamics", "shaft"}


def test_the_tilt_models_dynamics_see_the_rings_bodies_not_their_heat():
    base = validate_config(load_config(DEFAULT_CONFIG, SCHEMA), SCHEMA)
    assert base["dynamics"]["model"] == "tilt"
    denser = copy.deepcopy(base)
    denser["rings"]["rotating"]["density"] = 2000.0
    denser = validate_config(denser, SCHEMA)
    assert dynamics_params(denser) != dynamics_params(base)
    assert study_params(denser) != study_params(base)
    assert film_params(denser) == film_params(base)   # the film's heat is the rings' conduction
    conductive = copy.deepcopy(base)
    conductive["rings"]["rotating"]["conductivity"] = 20.0
    conductive = validate_config(conductive, SCHEMA)
    assert dynamics_params(conductive) == dynamics_params(base)
    assert dynamics_inputs(denser).tilt.rotating_ring.density == 2000.0


@dataclasses.dataclass(frozen=True)
class _Pair:
    low: float
    high: float

    def __post_init__(self):
        if self.low > self.high:
            raise ValueError("the pair is out of order")


def test_a_package_error_naming_no_field_reports_the_common_key():
    paths = {"low": ("band", "low"), "high": ("band", "high")}
    with pytest.raises(ConfigError, match=r"config key band = \{'low': 2.0, 'high': 1.0\}: the pair"):
        _construct(_Pair, {"low": 2.0, "high": 1.0}, paths)


def test_speed_conversion_and_labels():
    assert speed_rad_s(60) == pytest.approx(2.0 * math.pi, rel=1e-15)
    assert speed_rad_s(1200.0) == pytest.approx(40.0 * math.pi, rel=1e-15)
    assert [speed_label(n) for n in (800, 1200.0, 1200.5)] == ["800", "1200", "1200.5"]
    for bad in (float("nan"), "1200", None, True):
        with pytest.raises(ValueError, match="rpm must be a finite number"):
            speed_rad_s(bad)


def _schema_default(schema, path):
    node = schema
    for key in path:
        node = node["properties"][key]
        while "$ref" in node:
            node = {**schema["$defs"][node["$ref"].rsplit("/", 1)[-1]],
                    **{k: v for k, v in node.items() if k != "$ref"}}
    return node.get("default", dataclasses.MISSING)


def test_defaults_have_one_home_the_schema():
    # a dataclass default for a config key must be the schema's, which the docs show
    from dynamics import SealParameters
    from fem import FaceGeometry, Fluid, MeshOptions
    from sealio.inputs import section_fields

    schema = load_schema(SCHEMA)
    cfg = load_config(minimal(), SCHEMA)
    mapped = [(cls, section_fields(cfg, section)[1]) for cls, section in (
        (FaceGeometry, "face"), (Fluid, "fluid"), (MeshOptions, "mesh"),
        (AsperityContact, "contact"), (HertzContact, "contact"), (ClosingForce, "closing"))]
    mapped.append((SealParameters, {"preset": ("dynamics", "preset"),
                                    "damping_ratio": ("dynamics", "damping_ratio")}))
    checked = 0
    for cls, paths in mapped:
        for field in dataclasses.fields(cls):
            if field.name in paths and field.default is not dataclasses.MISSING:
                assert field.default == _schema_default(schema, paths[field.name]), \
                    f"{cls.__name__}.{field.name}"
                checked += 1
    assert checked >= 8


def test_the_carbon_on_sic_contact_defaults_are_in_the_ranges_they_cite():
    contact = film_inputs(load_config(minimal(), SCHEMA)).contact
    assert isinstance(contact, AsperityContact)
    gw_product = contact.asperity_density * contact.asperity_radius * contact.roughness
    assert gw_product == pytest.approx(0.04, rel=1e-3)  # Greenwood & Williamson 1966: 0.03-0.05
    # carbon-graphite 25 GPa, nu 0.2 on SiC 415 GPa, nu 0.16 (Munro 1997): the carbon sets E'
    assert contact.modulus == pytest.approx(combined_modulus(25e9, 0.2, 415e9, 0.16), rel=2e-3)
    assert 0.05 <= contact.friction_coefficient <= 0.1


@pytest.mark.parametrize("values, key", [
    ({"rms": -1e-7}, "roughness.rms"),
    ({"rms": 0.0}, "roughness.rms"),
    ({"orientation": 0.0}, "roughness.orientation"),
    ({"orientation": 20.0}, "roughness.orientation"),
    ({"rotating_share": 1.5}, "roughness.rotating_share"),
    ({"model": "rough"}, "roughness.model"),
])
def test_bad_roughness_stops_the_run_naming_the_key(values, key):
    cfg = load_config(DEFAULT_CONFIG, SCHEMA)
    cfg["roughness"] = {"model": "patir_cheng", **values}
    with pytest.raises(ConfigError) as error:
        validate_config(cfg, SCHEMA)
    assert error.value.key == key


def test_the_roughness_reaches_the_films_face_and_reruns_the_films():
    base = validate_config(load_config(DEFAULT_CONFIG, SCHEMA), SCHEMA)
    rough = copy.deepcopy(base)
    rough["roughness"] = {**rough["roughness"], "model": "patir_cheng", "rms": 0.4e-6}
    rough = validate_config(rough, SCHEMA)
    assert film_inputs(base).face.roughness == Roughness("patir_cheng", 0.32e-6, 1.0, 0.5)
    assert film_inputs(rough).face.roughness.rms == 0.4e-6
    assert film_params(rough) != film_params(base)
    assert dynamics_params(rough) == dynamics_params(base)
