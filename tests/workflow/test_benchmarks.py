"""The benchmark scripts run at their small (CI) size and print their tables.

They are measured by hand (figures in docs/performance.md); here they only have to keep
working. The workflow benchmark reruns whole studies that tests/workflow already runs: it is
marked slow (``pytest -m slow``, which .ci/run runs after the rest).
"""

import subprocess
import sys
from pathlib import Path

import pytest

BENCHMARKS = Path(__file__).resolve().parents[2] / "benchmarks"


@pytest.mark.parametrize("script, arguments, expected", [
    ("bench_dynamics.py", ["--small"], "DOP853"),
    ("bench_film.py", ["--cases", "JFO, balanced gap"], "film job, JFO, balanced gap"),
    ("bench_film.py", ["sizes", "--grids", "8x96"], "warm"),
    pytest.param("bench_workflow.py", ["--small"], "ratio -j1 / -j2", marks=pytest.mark.slow),
])
def test_benchmark_runs_at_its_small_size(script, arguments, expected):
    done = subprocess.run([sys.executable, str(BENCHMARKS / script), *arguments],
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    assert expected in done.stdout
