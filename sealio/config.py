"""Reading and validating the study config: YAML-1.1 numbers, JSON schema (with defaults), physics.

The schema belongs to the workflow (``workflow/schemas/config.schema.yaml``), which passes it in;
sealio itself knows no paths of the source tree. Use from Python or a notebook, in a checkout::

    cfg = load_config("config/config.yaml", "workflow/schemas/config.schema.yaml")
    film = sealio.inputs.film_inputs(cfg)   # face, fluid, pressures, mesh, contact, closing, gap

and at the top of the Snakefile, before any rule (the config keys are replaced in place, so that
the scripts see the validated values too)::

    config.update(validate_config(config, CONFIG_SCHEMA))

Every problem raises a ConfigError (a ValueError) naming the key path and the value, so that a
bad config stops the run before any job starts.
"""

from __future__ import annotations

import copy
import itertools
import math
from pathlib import Path

import jsonschema
import yaml

from sealio.checks import (check_film_element, check_finite, check_map_size, check_mesh_file,
                           check_run_size, check_sample_rate, check_tilt_overrides,
                           check_whole_speeds)
from sealio.errors import YAML_NUMBER_HINT, ConfigError, key_path
from sealio.inputs import dynamics_inputs, film_inputs, shaft_inputs, thermal_inputs
from sealio.sweep import check_sweep_keys, sweep_axes, sweep_variant


def load_schema(schema) -> dict:
    """The JSON schema (written in YAML) at the path `schema`; a dict is returned as it is."""
    if isinstance(schema, dict):
        return schema
    with open(schema, encoding="utf-8") as stream:
        # libyaml's loader where PyYAML has it: the pure-Python one takes 0.35 s over the schema,
        # at every Snakemake start
        return yaml.load(stream, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))


def coerce_numbers(cfg: dict, schema) -> dict:
    """A copy of `cfg` with number-like text turned into numbers where `schema` wants a number.

    Strings that parse as floats become floats where the schema's type is number; where it is
    integer they become ints when integral (as do integral floats). Text elsewhere (the study
    name, load names, dofs, the window, the preset) is left alone, and so is text that does not
    parse: the schema then rejects it with a hint. `schema`: a path or the loaded schema.
    """
    schema = load_schema(schema)
    return _coerce(copy.deepcopy(cfg), schema, schema.get("$defs", {}))


def _resolve(subschema: dict, defs: dict) -> dict:
    ref = subschema.get("$ref")
    if ref is None:
        return subschema
    prefix = "#/$defs/"
    if not ref.startswith(prefix):
        raise ValueError(f"schema $ref {ref!r} is not a local {prefix}... reference")
    siblings = {key: value for key, value in subschema.items() if key != "$ref"}
    return {**_resolve(defs[ref[len(prefix) :]], defs), **siblings}


def _alternative(value, subschema: dict, defs: dict) -> dict:
    """The alternative of a oneOf/anyOf that has the structure of `value` (a mapping, a list or
    a scalar); the subschema itself where there is no such choice."""
    choices = subschema.get("oneOf") or subschema.get("anyOf")
    if not choices:
        return subschema
    kind = "object" if isinstance(value, dict) else "array" if isinstance(value, list) else None
    for choice in (_resolve(choice, defs) for choice in choices):
        if choice.get("type") == kind or (kind == "object" and "properties" in choice):
            return choice
    return subschema


def _coerce(value, subschema, defs):
    if not isinstance(subschema, dict):
        return value
    subschema = _alternative(value, _resolve(subschema, defs), defs)
    if isinstance(value, dict):
        properties = subschema.get("properties", {})
        extra = subschema.get("additionalProperties")
        return {key: _coerce(item, properties.get(key, extra), defs) for key, item in value.items()}
    if isinstance(value, list):
        return [_coerce(item, subschema.get("items"), defs) for item in value]
    wanted = subschema.get("type", ())
    wanted = {wanted} if isinstance(wanted, str) else set(wanted)
    if isinstance(value, str) and wanted & {"number", "integer"}:
        try:
            value = float(value.strip())
        except ValueError:
            return value
    if (
        isinstance(value, float)
        and "integer" in wanted
        and "number" not in wanted
        and value.is_integer()
    ):
        return int(value)
    return value


def _with_defaults(validator_class):
    """A validator class that fills the schema's defaults as it validates (jsonschema FAQ)."""
    validate_properties = validator_class.VALIDATORS["properties"]

    def set_defaults(validator, properties, instance, schema):
        if isinstance(instance, dict):
            for name, subschema in properties.items():
                if "default" in subschema and name not in instance:
                    # a copy: the filled instance must never share objects with the schema
                    instance[name] = copy.deepcopy(subschema["default"])
        yield from validate_properties(validator, properties, instance, schema)

    return jsonschema.validators.extend(validator_class, {"properties": set_defaults})


_Validator = _with_defaults(jsonschema.Draft202012Validator)


def apply_schema(cfg: dict, schema: dict) -> dict:
    """A copy of `cfg` with the schema's defaults filled; ConfigError at the first violation."""
    filled = copy.deepcopy(cfg)
    error = jsonschema.exceptions.best_match(_Validator(schema).iter_errors(filled))
    if error is not None:
        raise _config_error(error) from None
    return filled


def _config_error(error: jsonschema.ValidationError) -> ConfigError:
    path = tuple(error.absolute_path)
    if error.validator == "required":
        missing = next(name for name in error.validator_value if name not in error.instance)
        return ConfigError(key_path((*path, missing)), None, "is required but missing")
    if error.validator == "additionalProperties" and error.validator_value is False:
        known = error.schema.get("properties", {})
        extra = next(name for name in error.instance if name not in known)
        return ConfigError(
            key_path((*path, extra)),
            error.instance[extra],
            f"unknown key; known here: {', '.join(known)}",
        )
    wanted = error.validator_value if error.validator == "type" else ()
    wanted = {wanted} if isinstance(wanted, str) else set(wanted)
    hint = (
        YAML_NUMBER_HINT
        if isinstance(error.instance, str) and wanted & {"number", "integer"}
        else None
    )
    return ConfigError(key_path(path), error.instance, error.message, hint)


def validate_config(cfg: dict, schema) -> dict:
    """The validated config: numbers coerced, defaults filled, schema and physics checked.

    Order: YAML-1.1 text to numbers (`coerce_numbers`); every number finite; the JSON schema
    `schema` (a path or the loaded schema) with its defaults; `mesh.file` exists; the
    `fem`/`dynamics` dataclasses accept the values (radius order, a gap open over the whole face,
    ...); the run's size is bounded; the sample rate resolves the fastest load at the highest
    speed; every swept key is a number, and every combination of the sweep passes all of this
    (its errors name the swept key).
    Returns a new plain dict (the input is not modified); raises ConfigError.
    """
    if not isinstance(cfg, dict):
        raise ConfigError("<config>", cfg, "a config must be a mapping of keys to values")
    schema = load_schema(schema)
    cfg = coerce_numbers(cfg, schema)
    # before the schema: its bounds let NaN through, and its message for one would be obscure
    check_finite(cfg)
    cfg = apply_schema(cfg, schema)
    check_whole_speeds(cfg)
    check_tilt_overrides(cfg)
    check_film_element(cfg)
    check_mesh_file(cfg)
    check_run_size(cfg)
    film_inputs(cfg)
    thermal_inputs(cfg)
    shaft_inputs(cfg)
    check_sample_rate(cfg, dynamics_inputs(cfg).loads)
    _check_sweep(cfg, schema)
    return cfg


def _check_sweep(cfg: dict, schema: dict) -> None:
    if not cfg["sweep"]:
        check_map_size(cfg, 1)
        return
    check_sweep_keys(cfg)
    axes = sweep_axes(cfg)
    check_map_size(cfg, math.prod(len(values) for _, _, values in axes))
    for combination in itertools.product(*(values for _, _, values in axes)):
        overrides = {key: value for (key, _, _), value in zip(axes, combination)}
        try:
            validate_config(sweep_variant(cfg, overrides), schema)
        except ConfigError as error:
            swept = error.key if error.key in overrides else None
            if swept is None:
                raise ConfigError(error.key, error.value,
                                  f"{_problem(error)} with the sweep at {overrides}") from None
            raise ConfigError(f"sweep.{swept}", overrides[swept], _problem(error)) from None


def _problem(error: ConfigError) -> str:
    """The message of `error` without its "config key a.b = value: " prefix."""
    return str(error).split(": ", 1)[-1]


def load_config(source, schema) -> dict:
    """Read (a YAML path, with PyYAML's YAML 1.1 as Snakemake does) or take (a dict) a config,
    and return it validated against `schema` (a path or the loaded schema; `validate_config`)."""
    if isinstance(source, dict):
        return validate_config(source, schema)
    path = Path(source)
    if not path.is_file():
        raise ConfigError("<config file>", str(path), "no such file")
    with open(path, encoding="utf-8") as stream:
        return validate_config(yaml.safe_load(stream), schema)
