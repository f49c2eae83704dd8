"""The SLURM profile's per-rule resources (workflow/cluster/resources.py): the rule of every
benchmark file, the sizing rule of docs/cluster.md, and a profile that covers what a run used."""

import importlib.util
import re

import pytest
import yaml

from samples import REPOSITORY, STUDY

spec = importlib.util.spec_from_file_location(
    "resources", REPOSITORY / "workflow" / "cluster" / "resources.py")
resources = importlib.util.module_from_spec(spec)
spec.loader.exec_module(resources)

PROFILE = yaml.safe_load((REPOSITORY / "workflow" / "profiles" / "slurm" / "config.yaml")
                         .read_text())
HEADER = "s\th:m:s\tmax_rss\tmax_vms\tmax_uss\tmax_pss\tio_in\tio_out\tmean_load\tcpu_time\n"


def benchmark(path, seconds, megabytes):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(HEADER + f"{seconds}\t0:00:00\t{megabytes}\t0\t0\t0\t0\t0\t0\t0\n")


def test_every_rule_with_a_benchmark_has_its_pattern_and_its_profile_entry():
    rules = set()
    for path in (REPOSITORY / "workflow" / "rules").glob("*.smk"):
        text = path.read_text()
        rules |= {name for name, body in re.findall(r"^rule (\w+):\n(.*?)(?=^rule |\Z)", text,
                                                    flags=re.S | re.M) if "benchmark:" in body}
    assert rules == {rule for rule, _ in resources.RULES}
    assert rules == set(PROFILE["set-resources"])


def test_the_slowest_and_the_largest_of_each_rule_over_the_studies_set_its_resources(tmp_path):
    first, second = tmp_path / "a", tmp_path / "b"
    benchmark(first / "benchmarks" / "map" / "film-1" / "batch0.tsv", 82.3, 516.0)
    benchmark(second / "benchmarks" / "map" / "film-2" / "batch3.tsv", 12.0, 600.5)
    benchmark(first / "benchmarks" / "figures" / "800rpm.tsv", 11.2, "NA")
    benchmark(first / "benchmarks" / "figures" / "study.tsv", 8.0, 151.0)
    found = resources.measured([first, second])
    assert found == {"map_film": (82.3, 600.5, 2), "speed_figures": (11.2, 0.0, 1),
                     "study_figures": (8.0, 151.0, 1)}
    # 3 x (82.3 + 30) s = 5.6 min -> 6; 2 x 185 + 3 x 600.5 = 2171.5 MB -> 2200
    assert resources.resources(82.3, 600.5) == (6, 2200)
    assert resources.resources(0.0, 0.0) == (2, 400)


def test_the_profile_covers_the_memory_of_the_test_study(finished):
    found = resources.measured([finished / STUDY])
    assert found, "the test study wrote no benchmark files"
    for rule, (_, megabytes, _) in found.items():
        needed = resources.resources(0.0, megabytes)[1]
        assert PROFILE["set-resources"][rule]["mem_mb"] >= needed, (
            f"{rule} used {megabytes:.0f} MB: the SLURM profile's mem_mb needs {needed}")
