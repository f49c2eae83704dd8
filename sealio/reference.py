"""Reference tables for the docs, generated from what the software itself declares.

- `config_reference(schema, study)`: every config key with its type, unit, default and meaning,
  from the workflow's JSON schema (the one home of the defaults and their descriptions), beside
  the value the study config `study` (config/config.yaml, which every study merges over) sets;
- `file_reference(path)`: every dataset of a result file with its dimensions, unit and
  description, from the file's own attributes (written from the result types' declarations).

`docs/render.py` puts them into the docs between ``<!-- BEGIN name -->`` / ``<!-- END name -->``
markers; the tests check that the docs hold what these functions give today.
"""

from __future__ import annotations

import json

import h5py

from sealio.config import load_schema


def _resolved(node: dict, defs: dict) -> dict:
    while "$ref" in node:
        siblings = {key: value for key, value in node.items() if key != "$ref"}
        node = {**defs[node["$ref"].rsplit("/", 1)[-1]], **siblings}
    return node


def _type(node: dict) -> str:
    if "oneOf" in node:
        return " or ".join("list" if choice.get("type") == "array" else "range"
                           for choice in node["oneOf"])
    if "enum" in node:
        return " \\| ".join(f"`{value}`" for value in node["enum"])
    kinds = node.get("type", "")
    return " or ".join(kinds) if isinstance(kinds, list) else kinds


def _default(node: dict) -> str:
    if "default" not in node:
        return "required" if node.get("_required") else "—"
    value = node["default"]
    if isinstance(value, dict) and not value:
        return "—"
    return f"`{_shown(value)}`"


def _shown(value) -> str:
    """A default as a user would type it in YAML: 4.32e+08, [1, 2, 3], null, example."""
    if isinstance(value, float):
        return f"{value:.6g}"
    if isinstance(value, list):
        return "[" + ", ".join(_shown(item) for item in value) + "]"
    return json.dumps(value) if value is None else str(value)


def _rows(node: dict, defs: dict, path: str, required=()):
    node = _resolved(node, defs)
    properties = node.get("properties")
    if properties:
        needed = set(node.get("required", ()))
        for name, child in properties.items():
            yield from _rows({**child, "_required": name in needed}, defs,
                             f"{path}.{name}" if path else name)
        extra = node.get("additionalProperties")
        if isinstance(extra, dict):
            yield from _rows({**extra, "description": node.get("description", "")}, defs,
                             f"{path}.<name>")
        return
    items = _resolved(node.get("items", {}), defs) if node.get("type") == "array" else {}
    if items.get("properties"):
        yield (path, "list", node.get("units", ""), _default(node),
               node.get("description", ""))
        yield from _rows(items, defs, f"{path}[]")
        return
    yield (path, _type(node), node.get("units", ""), _default(node),
           " ".join(node.get("description", "").split()))


def _set_by(study: dict, path: str, kind: str) -> str:
    """What the config `study` sets at the key `path` (as `_rows` names it, of type `kind`), ""
    where it sets nothing: a value as typed, a list of mappings or a mapping of free names
    (type "object") by its size (the items of a list have the list's own row)."""
    node = study
    for part in path.split("."):
        if part == "<name>":
            return f"{len(node)} set" if isinstance(node, dict) and node else ""
        if not isinstance(node, dict) or part not in node:
            return ""
        node = node[part]
    if isinstance(node, list) and node and isinstance(node[0], dict):
        return f"{len(node)} items"
    if isinstance(node, dict) and kind == "object":
        return f"{len(node)} keys"
    if isinstance(node, dict):
        return "`{" + ", ".join(f"{key}: {_shown(value)}" for key, value in node.items()) + "}`"
    return f"`{_shown(node)}`"


def key_units(schema, dotted: str) -> str:
    """The units the schema gives the config key `dotted` (e.g. "closing.spring_pressure" ->
    "Pa"), "1" where it gives none."""
    schema = load_schema(schema)
    node = schema
    for part in dotted.split("."):
        node = _resolved(node, schema.get("$defs", {})).get("properties", {}).get(part, {})
    return _resolved(node, schema.get("$defs", {})).get("units", "1")


def config_reference(schema, study: dict) -> str:
    """Markdown table of every config key of `schema` (a path or the loaded schema): its type,
    unit, schema default, the value the config `study` sets (e.g. config/config.yaml as read,
    which every study merges over: the value a study gets unless it sets the key) and meaning."""
    schema = load_schema(schema)
    lines = ["| key | type | unit | schema default | config/config.yaml | meaning |",
             "| --- | --- | --- | --- | --- | --- |"]
    for path, kind, unit, default, meaning in _rows(schema, schema.get("$defs", {}), ""):
        cells = (f"`{path}`", kind, unit, default, _set_by(study, path, kind), meaning)
        lines.append("| " + " | ".join(cell.replace("|", "\\|") if i != 1 else cell
                                       for i, cell in enumerate(cells)) + " |")
    return "\n".join(lines) + "\n"


def _dims(dataset: h5py.Dataset) -> str:
    if dataset.is_scale:
        return "(its own dimension)"
    names = [dataset.dims[axis][0].name.rsplit("/", 1)[-1] if len(dataset.dims[axis]) else "?"
             for axis in range(dataset.ndim)]
    return " × ".join(names) if names else "scalar"


def file_reference(path) -> str:
    """Markdown table of every dataset in the result file at `path`: name (with its group),
    dimensions, unit, description."""
    lines = ["| dataset | dimensions | unit | description |", "| --- | --- | --- | --- |"]

    def visit(name, item):
        if isinstance(item, h5py.Dataset):
            units = item.attrs.get("units", "")
            description = item.attrs.get("description", "")
            lines.append(f"| `{name}` | {_dims(item)} | {units} | {description} |")

    with h5py.File(path, "r") as h5file:
        h5file.visititems(visit)
    return "\n".join(lines) + "\n"
