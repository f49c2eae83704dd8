"""The workflow's config check: a bad config stops Snakemake before any job, with a message that
names the key and the value, no Python traceback, and nothing written; YAML-1.1 text numbers pass.
"""

from __future__ import annotations

import pytest

from samples import TEST_CONFIG, run_snakemake

pytestmark = pytest.mark.usefixtures("plain_install")

BAD_CONFIGS = [
    # (--config override, words the message must contain: the key and the value)
    ("face={inner_radius: 0.04}", ["face.inner_radius", "0.04"]),
    ("fluid={viscosity: abc}", ["fluid.viscosity", "'abc'", "number"]),
    ("face={waviness: {amplitude: 5.0e-6}}", ["face.film_thickness", "gap"]),
    ("speeds_rpm=[]", ["speeds_rpm", "[]"]),
    ("speeds_rpm=[1200.5]", ["speeds_rpm", "1200.5"]),
    ("mesh={order: 3}", ["mesh.order", "3"]),
    ("map={speeds_rpm: {start: 0, stop: 3000, step: 0}}", ["map.speeds_rpm.step", "0"]),
    ("sweep={fluid.cavitation_model: [1, 2]}", ["sweep.fluid.cavitation_model", "[1.0, 2.0]", "jfo"]),
    ("sweep={face.inner_radius: [0.0315, 0.04]}", ["sweep.face.inner_radius", "0.04"]),
]


@pytest.mark.parametrize("override, words", BAD_CONFIGS, ids=[case[0] for case in BAD_CONFIGS])
def test_bad_config_stops_before_any_job(tmp_path, override, words):
    done = run_snakemake(tmp_path, "-j1", "--config", override, check=False)
    output = done.stdout + done.stderr
    assert done.returncode != 0
    message = [line for line in output.splitlines() if line.startswith("Invalid configuration:")]
    assert len(message) == 1, output
    for word in words:
        assert word in message[0], f"{word!r} missing from {message[0]!r}"
    assert "Traceback" not in output and 'File "' not in output, output
    # Snakemake's own metadata folder aside, nothing is written: no results, no logs
    assert [path.name for path in tmp_path.iterdir()] in ([], [".snakemake"])


def test_yaml_1_1_text_numbers_are_accepted(tmp_path):
    config = tmp_path / "text_numbers.yaml"
    # PyYAML (YAML 1.1) reads all four as strings
    config.write_text("study: text\nface: {film_thickness: 4e-6}\nfluid: {viscosity: 3e-2}\n"
                      "pressure: {outer: 5.0e5}\ndynamics: {duration: 2e-1}\n")
    done = run_snakemake(tmp_path, "--dry-run", configfiles=(TEST_CONFIG, config))
    assert "results/text/film/800rpm.h5" in done.stdout
