"""The import contracts of ARCHITECTURE.md, checked on the source: what each package may import.

Every import statement counts, at module level or inside a function (a lazy import is still a
dependency). The standard library is always allowed.
"""

import ast
import re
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


#: fem's rooms that stand on the foundation alone: module prefix -> the other fem modules it may
#: import (ARCHITECTURE.md, "fem's rooms"): the film's numerics know nothing of contact, rings,
#: results or files, the rings nothing of the film.
FOUNDATION = {"fem.parameters", "fem.quantities", "fem.serial"}
GROUNDED_ROOMS = {"fem.film": FOUNDATION, "fem.rings": FOUNDATION,
                  "fem.liquid": FOUNDATION, "fem.parameters": set(), "fem.quantities": set(),
                  "fem.serial": set()}


def imported_packages(path: Path) -> set[str]:
    """Top-level names of every package `path` imports (relative imports: its own package)."""
    names = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            names.update(alias.name.split(".")[0] for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            names.add(top_package(path) if node.level else node.module.split(".")[0])
    return names


def top_package(path: Path) -> str:
    """The outermost package folder holding `path` (its own folder where that has no
    ``__init__.py``): where a relative import of it starts from."""
    folder = path.parent
    while (folder.parent / "__init__.py").exists():
        folder = folder.parent
    return folder.name


@pytest.mark.parametrize("package", sorted(CONTRACTS))
def test_each_package_imports_only_what_its_contract_allows(package):
    allowed, confined = CONTRACTS[package]
    modules = sorted((REPOSITORY / package).rglob("*.py"))
    assert modules
    broken = []
    for module in modules:
        for name in imported_packages(module) - sys.stdlib_module_names - allowed:
            if module.stem not in confined.get(name, ()):
                broken.append(f"{module.relative_to(REPOSITORY)} imports {name}")
    assert not broken, "\n".join(broken)


def module_name(path: Path) -> str:
    parts = path.relative_to(REPOSITORY).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def imported_modules(path: Path, modules: set[str]) -> set[str]:
    """The project modules `path` imports, lazy and type-only imports included: ``from a import
    b`` is module ``a.b`` where that is a module, else ``a``."""
    own = module_name(path).split(".")
    package = own if path.name == "__init__.py" else own[:-1]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            targets = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = package[:len(package) - node.level + 1] if node.level else []
            stem = ".".join(base + ([node.module] if node.module else []))
            targets = [f"{stem}.{alias.name}" if f"{stem}.{alias.name}" in modules else stem
                       for alias in node.names]
        else:
            continue
        found.update(name for name in targets if name in modules)
    return found


def import_graph(package: str) -> dict[str, set[str]]:
    paths = sorted((REPOSITORY / package).rglob("*.py"))
    modules = {module_name(path) for path in paths}
    return {module_name(path): imported_modules(path, modules) - {module_name(path)}
            for path in paths}


def import_circles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Every strongly connected set of more than one module (Tarjan), each sorted."""
    index, low, stack, on_stack, circles = {}, {}, [], set(), []

    def visit(node):
        index[node] = low[node] = len(index)
        stack.append(node)
        on_stack.add(node)
        for target in graph.get(node, ()):
            if target not in index:
                visit(target)
                low[node] = min(low[node], low[target])
            elif target in on_stack:
                low[node] = min(low[node], index[target])
        if low[node] == index[node]:
            members = []
            while True:
                member = stack.pop()
                on_stack.discard(member)
                members.append(member)
                if member == node:
                    break
            if len(members) > 1:
                circles.append(sorted(members))

    for node in sorted(graph):
        if node not in index:
            visit(node)
    return circles


@pytest.mark.parametrize("package", sorted(CONTRACTS))
def test_no_module_imports_one_that_imports_it(package):
    # a package __init__ that re-exports its modules is not a circle with them
    graph = {module: {target for target in targets
                      if not module.startswith(target + ".")}
             for module, targets in import_graph(package).items()}
    assert import_circles(graph) == []


def test_the_film_and_the_rings_stand_on_the_foundation_alone():
    broken = []
    for module, targets in import_graph("fem").items():
        for room, allowed in GROUNDED_ROOMS.items():
            if module == room or module.startswith(room + "."):
                broken += [f"{module} imports {target}" for target in sorted(targets)
                           if not (target == room or target.startswith(room + ".")
                                   or target in allowed or room.startswith(target + "."))]
    assert not broken, "\n".join(broken)


def fem_rooms() -> tuple[list[str], str]:
    """The rooms of ARCHITECTURE.md's table, in its order, and the table's text."""
    text = (REPOSITORY / "ARCHITECTURE.md").read_text(encoding="utf-8")
    section = text.split("### fem's rooms", 1)[1].split("\n#", 1)[0]
    return re.findall(r"^\| `fem/([a-z_]+)(?:\.py|/)` \|", section, flags=re.M), section


def test_each_room_of_fem_imports_only_the_rooms_above_it_in_architecture_md():
    order = {room: rank for rank, room in enumerate(fem_rooms()[0])}

    def room(module):
        return module.split(".")[1] if module != "fem" else None

    broken = [f"{module} imports {target}"
              for module, targets in import_graph("fem").items() if room(module)
              for target in targets
              if room(target) and room(target) != room(module)
              and order[room(target)] > order[room(module)]]
    assert not broken, "\n".join(broken)


def test_architecture_md_names_every_room_of_fem_and_no_other():
    listed, section = fem_rooms()
    named = set(listed)
    rooms = {path.stem if path.is_file() else path.name
             for path in (REPOSITORY / "fem").iterdir()
             if (path.suffix == ".py" and path.stem != "__init__")
             or (path.is_dir() and (path / "__init__.py").exists())}
    assert named == rooms
    for folder in ("film", "rings", "thermal"):
        row = re.search(rf"^\| `fem/{folder}/` \| [^|]* \| ([^|]*) \|", section, flags=re.M)
        listed = set(re.findall(r"`([a-z_]+)`", row.group(1)))
        modules = {path.stem for path in (REPOSITORY / "fem" / folder).glob("*.py")} - {"__init__"}
        assert listed == modules, folder


def test_the_checker_finds_a_circle_through_a_lazy_import(tmp_path):
    graph = {"fem.a": {"fem.b"}, "fem.b": {"fem.c"}, "fem.c": {"fem.a"}, "fem.d": {"fem.a"}}
    assert import_circles(graph) == [["fem.a", "fem.b", "fem.c"]]
    assert import_circles({"fem.a": {"fem.b"}, "fem.b": set()}) == []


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
