"""The import contracts of ARCHITECTURE.md, checked on the source: what each package may import.

Every import statement counts, at module level or inside a function (a lazy import is still a
dependency). The standard library is always allowed.
"""

import ast
import sys
from pathlib import Path

import pytest

from samples import REPOSITORY

#: package -> (third-party or project packages it may import anywhere,
#:             {package: modules of this package that alone may import it})
CONTRACTS = {
    "fem": ({"numpy", "scipy", "skfem", "fem"},
            {"meshio": {"export"}, "matplotlib": {"figures"}, "threadpoolctl": {"serial"}}),
    "dynamics": ({"numpy", "scipy", "dynamics"},
                 {"skfem": {"shaft"}, "matplotlib": {"figures"}}),
    "sealio": ({"numpy", "h5py", "yaml", "jsonschema", "fem", "dynamics", "sealio"},
               {"matplotlib": {"figures"}}),
}


def imported_packages(path: Path) -> set[str]:
    """Top-level names of every package `path` imports (relative imports: its own package)."""
    names = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            names.update(alias.name.split(".")[0] for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            names.add(path.parent.name if node.level else node.module.split(".")[0])
    return names


@pytest.mark.parametrize("package", sorted(CONTRACTS))
def test_each_package_imports_only_what_its_contract_allows(package):
    allowed, confined = CONTRACTS[package]
    modules = sorted((REPOSITORY / package).glob("*.py"))
    assert modules
    broken = []
    for module in modules:
        for name in imported_packages(module) - sys.stdlib_module_names - allowed:
            if module.stem not in confined.get(name, ()):
                broken.append(f"{package}/{module.name} imports {name}")
    assert not broken, "\n".join(broken)


def test_the_checker_sees_lazy_and_relative_imports(tmp_path):
    module = tmp_path / "fem" / "probe.py"
    module.parent.mkdir()
    module.write_text("from .mesh import x\n\ndef f():\n    import matplotlib.pyplot\n")
    assert imported_packages(module) == {"fem", "matplotlib"}


def test_importing_the_numerical_packages_stays_light():
    # a workflow job pays every import at start-up: fem and dynamics load no plotting or file code
    import subprocess

    probe = ("import sys, fem, dynamics; "
             "print(sorted({'matplotlib', 'meshio', 'h5py', 'snakemake'} & set(sys.modules)))")
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                          check=True, cwd=REPOSITORY)
    assert done.stdout.strip() == "[]"


def test_test_files_have_unique_names():
    # pytest imports tests/fem/test_x.py and tests/dynamics/test_x.py under one module name
    names = [path.name for path in (REPOSITORY / "tests").rglob("test_*.py")]
    assert sorted(name for name in set(names) if names.count(name) > 1) == []
