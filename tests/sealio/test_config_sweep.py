"""The map and sweep keys: ranges, batches, sweep dimensions and variants, and their errors."""

import copy

import pytest

from sealio.config import validate_config
from sealio.errors import ConfigError
from sealio.sweep import expand_range, map_batches, map_speeds, study_variants, sweep_axes
from samples import SCHEMA, small_config


def swept(sweep, **keys):
    """The small study with `sweep` (and top-level `keys`) set, validated."""
    cfg = copy.deepcopy(small_config())
    cfg.update(keys, sweep=sweep)
    return validate_config(cfg, SCHEMA)


def test_a_range_includes_its_stop_when_it_is_on_the_grid():
    assert expand_range({"start": 0, "stop": 3000, "step": 50}) == [50.0 * n for n in range(61)]
    assert expand_range({"start": 0, "stop": 3020, "step": 50})[-1] == 3000.0
    # 0.8 is on the grid 0.7 + 2 * 0.05 only to round-off: it is kept
    assert expand_range({"start": 0.7, "stop": 0.8, "step": 0.05}) == pytest.approx(
        [0.7, 0.75, 0.8], rel=1e-15)
    assert expand_range([800, 1200.0]) == [800.0, 1200.0]
    assert expand_range({"start": 2, "stop": 1, "step": 1}) == []


def test_the_map_defaults_to_the_detailed_speeds_and_is_cut_into_consecutive_batches():
    cfg = swept({}, map={"batch": 2}, speeds_rpm=[1600, 800, 1200])
    assert map_speeds(cfg) == [800.0, 1200.0, 1600.0]
    assert map_batches(cfg) == [[800.0, 1200.0], [1600.0]]
    cfg = swept({}, map={"speeds_rpm": {"start": 0, "stop": 1000, "step": 250}, "batch": 2})
    assert map_batches(cfg) == [[0.0, 250.0], [500.0, 750.0], [1000.0]]


def test_sweep_dimensions_are_named_after_the_last_part_unless_two_share_it():
    cfg = {"sweep": {"a.x": [1], "b.x": [2.0, 3.0], "c.y": {"start": 0, "stop": 1, "step": 0.5}}}
    assert sweep_axes(cfg) == [("a.x", "a.x", [1.0]), ("b.x", "b.x", [2.0, 3.0]),
                               ("c.y", "y", [0.0, 0.5, 1.0])]


def test_variants_are_the_product_grid_and_share_a_film_where_only_dynamics_differ():
    cfg = swept({"closing.balance_ratio": [0.7, 0.8], "dynamics.damping_ratio": [0.01, 0.02,
                                                                                0.03]})
    variants = study_variants(cfg)
    assert variants[0]["index"] == () and variants[0]["config"]["sweep"] == {}
    grid = variants[1:]
    assert [variant["index"] for variant in grid] == [(i, j) for i in range(2) for j in range(3)]
    for variant in grid:
        ratio, damping = variant["overrides"].values()
        assert variant["config"]["closing"]["balance_ratio"] == ratio
        assert variant["config"]["dynamics"]["damping_ratio"] == damping
    # the film depends on the balance ratio only: two films for six combinations
    films = {variant["overrides"]["closing.balance_ratio"]: set() for variant in grid}
    for variant in grid:
        films[variant["overrides"]["closing.balance_ratio"]].add(variant["film"])
    assert all(len(labels) == 1 for labels in films.values())
    assert len({variant["film"] for variant in grid}) == 2


def test_a_swept_integer_key_stays_an_integer_and_its_study_value_shares_the_film():
    variants = study_variants(swept({"mesh.radial": [4, 8]}))
    assert [variant["config"]["mesh"]["radial"] for variant in variants] == [4, 4, 8]
    assert all(type(variant["config"]["mesh"]["radial"]) is int for variant in variants)
    assert variants[0]["film"] == variants[1]["film"] != variants[2]["film"]


@pytest.mark.parametrize(
    "sweep, key, words",
    [
        ({"speeds_rpm": [800]}, "sweep.speeds_rpm", "cannot be swept"),
        ({"map.batch": [2, 4]}, "sweep.map.batch", "cannot be swept"),
        ({"face.radius": [0.03]}, "sweep.face.radius", "holds no value in the config"),
        ({"fluid.cavitation_model": [1]}, "sweep.fluid.cavitation_model", "not a number"),
        ({"face": [1]}, "sweep.face", "not a number"),
        ({"closing.balance_ratio": {"start": 0.8, "stop": 0.7, "step": 0.05}},
         "sweep.closing.balance_ratio", "holds no value (stop < start)"),
        ({"closing.balance_ratio": {"start": 0.7, "stop": 0.8, "step": 0}},
         "sweep.closing.balance_ratio.step", "less than or equal to the minimum of 0"),
        ({"closing.balance_ratio": [0.7, 0.7]}, "sweep.closing.balance_ratio", "non-unique"),
        # a combination the physics refuses is reported under the swept key, with its value
        ({"face.inner_radius": [0.0315, 0.04]}, "sweep.face.inner_radius",
         "smaller than outer_radius"),
        ({"mesh.radial": [4.5]}, "sweep.mesh.radial", "not of type 'integer'"),
    ],
)
def test_a_bad_sweep_names_the_swept_key(sweep, key, words):
    with pytest.raises(ConfigError) as info:
        swept(sweep)
    assert info.value.key == key
    assert words in str(info.value)


def test_a_combination_that_breaks_another_key_names_that_key_and_the_combination():
    # a 3.6 um gap is fine alone; with 4 um of waviness the faces touch
    with pytest.raises(ConfigError) as info:
        swept({"face.waviness.amplitude": [0.5e-6, 4.0e-6]})
    assert info.value.key == "face.film_thickness"
    assert "with the sweep at {'face.waviness.amplitude': 4e-06}" in str(info.value)


def test_the_number_of_film_solves_is_bounded_and_the_error_names_what_made_it():
    dense = {"speeds_rpm": {"start": 0, "stop": 20000, "step": 1}}
    with pytest.raises(ConfigError) as info:
        swept({"closing.balance_ratio": [0.6, 0.7, 0.8]}, map=dense)
    assert info.value.key == "sweep"
    assert "20001 map speeds x 3 sweep combinations = 60003 film solves" in str(info.value)
    with pytest.raises(ConfigError) as info:
        swept({}, map={"speeds_rpm": {"start": 0, "stop": 60000, "step": 1}})
    assert info.value.key == "map.speeds_rpm" and "60001 map speeds x 1" in str(info.value)


@pytest.mark.parametrize(
    "speeds, key, words",
    [
        ({"start": 0, "stop": 1000, "step": 0}, "map.speeds_rpm.step", "minimum of 0"),
        ({"start": -100, "stop": 1000, "step": 100}, "map.speeds_rpm.start", "minimum of 0"),
        ([800, 800], "map.speeds_rpm", "non-unique"),
        ([], "map.speeds_rpm", "should be non-empty"),
    ],
)
def test_a_bad_map_names_its_key(speeds, key, words):
    with pytest.raises(ConfigError) as info:
        swept({}, map={"speeds_rpm": speeds})
    assert info.value.key == key
    assert words in str(info.value)
