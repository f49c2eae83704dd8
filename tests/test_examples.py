"""The runnable examples of docs/examples/ run and print what they promise (as scikit-fem runs
its examples in its tests)."""

import subprocess
import sys

import pytest

from samples import REPOSITORY

EXAMPLES = {
    "film_cavitation_models.py": ["reynolds", "jfo"],
    "operating_point.py": ["F_close = 715.3 N", "3000"],
    "film_element_stability.py": ["stable at 1200 r/min", "statically unstable at 1200 r/min",
                                  "steady opening-force fluctuation"],
    "thermal_film.py": ["T_max", "into the rotating ring"],
    "flexibly_mounted_stator.py": ["onset 5538.796 rad/s by root bracketing, closed form 2 omega_n "
                                   "(1 + D_s/D) = 5538.796 rad/s", "forward whirl at 419.77 Hz",
                                   "UNSTABLE"],
}


@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_the_example_runs(name, tmp_path):
    done = subprocess.run([sys.executable, str(REPOSITORY / "docs" / "examples" / name)],
                          capture_output=True, text=True, cwd=tmp_path, timeout=300)
    assert done.returncode == 0, done.stderr
    for words in EXAMPLES[name]:
        assert words in done.stdout, done.stdout


def test_every_example_is_run():
    assert sorted(path.name for path in (REPOSITORY / "docs" / "examples").glob("*.py")) == \
        sorted(EXAMPLES)
