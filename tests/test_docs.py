"""The docs hold what the software declares: the generated blocks of docs/*.md are current."""

import importlib.util

import yaml

from samples import DEFAULT_CONFIG, REPOSITORY, STUDY

spec = importlib.util.spec_from_file_location("render", REPOSITORY / "docs" / "render.py")
render = importlib.util.module_from_spec(spec)
spec.loader.exec_module(render)


def block(name: str) -> str:
    """The body of the block `name` in whichever docs file holds it."""
    for path in sorted((REPOSITORY / "docs").glob("*.md")):
        for match in render._BLOCK.finditer(path.read_text(encoding="utf-8")):
            if match["name"] == name:
                return match["body"]
    raise AssertionError(f"no block {name!r} in docs/*.md")


def test_the_config_reference_is_the_schema(tmp_path):
    assert block("config-reference") == render.blocks(tmp_path)["config-reference"]


def test_the_config_reference_shows_the_default_study_beside_the_schema():
    rows = {line.split(" | ")[0].strip("| `"): [cell.strip() for cell in line.split(" | ")]
            for line in block("config-reference").splitlines() if line.startswith("| `")}
    study = yaml.safe_load(DEFAULT_CONFIG.read_text())
    # the schema's face is flat; the default study, which every study merges over, is coned
    assert rows["face.coning"][3] == "`0`"
    assert float(rows["face.coning"][4].strip("`")) == study["face"]["coning"] == 1.5e-4
    assert rows["map.batch"][4] == ""  # not set by the study: the schema default applies
    assert rows["dynamics.loads"][4] == f"{len(study['dynamics']['loads'])} items"


def test_the_table_4_of_the_docs_is_its_data():
    table = block("table-4")
    assert table == render.table_4()
    # the ambiguous k_nx4 as the parameters hold it, bold, with the other reading
    assert "| `k_nx4` | **6.63e7** | N/m |" in table and "2.663e7" in table
    assert "| k_nx3 | 6.6e5 | N/m |" in table


def test_the_result_file_tables_are_the_files_of_a_run(finished):
    rendered = render.blocks(finished / STUDY)
    for name in render.FILE_BLOCKS:
        assert block(name) == rendered[name], f"docs block {name} is stale: python docs/render.py"


def test_rendering_replaces_only_the_blocks():
    text = "intro\n<!-- BEGIN a -->\nold\n<!-- END a -->\nrest <!-- BEGIN b -->\nkept\n<!-- END b -->\n"
    assert render.render(text, {"a": "new\n"}) == text.replace("old", "new")
