"""The speeds and variants of a study: ranges of values, the map's speeds and their batches (one
job each), and the sweep, a product grid over scalar config keys, expanded into one validated
config per combination."""

from __future__ import annotations

import copy
import hashlib
import itertools
import json
import math

from sealio.errors import ConfigError
from sealio.params import film_params


def expand_range(values) -> list[float]:
    """A list of values, or a range {start, stop, step} as start, start + step, ... up to stop
    (stop included when it is on the grid, to 1e-9 of a step); floats either way, so that 800 and
    800.0 are one value to the rerun rules."""
    if not isinstance(values, dict):
        return [float(value) for value in values]
    start, stop, step = values["start"], values["stop"], values["step"]
    count = math.floor((stop - start) / step + 1e-9) + 1
    return [float(start + index * step) for index in range(max(count, 0))]


def map_speeds(cfg: dict) -> list[float]:
    """The speeds of the map (rpm, ascending): map.speeds_rpm, else speeds_rpm."""
    values = cfg["map"].get("speeds_rpm")
    return sorted(expand_range(cfg["speeds_rpm"] if values is None else values))


def map_batches(cfg: dict) -> list[list[float]]:
    """The map speeds cut into consecutive batches of map.batch speeds (one job each)."""
    speeds, size = map_speeds(cfg), cfg["map"]["batch"]
    return [speeds[start:start + size] for start in range(0, len(speeds), size)]


#: Config keys a sweep cannot vary: what defines the study, its speeds and its grids.
_NOT_SWEPT = ("study", "speeds_rpm", "map", "sweep")


def sweep_axes(cfg: dict) -> list[tuple[str, str, list[float]]]:
    """(dotted key, dimension name, values) of every swept key, in the order written. The
    dimension is the key's last part, or the dotted path where two keys share it."""
    keys = list(cfg["sweep"])
    last = [key.rsplit(".", 1)[-1] for key in keys]
    return [(key, name if last.count(name) == 1 else key, expand_range(cfg["sweep"][key]))
            for key, name in zip(keys, last)]


def _set(cfg: dict, dotted: str, value) -> None:
    """Set the key at the `dotted` path; a whole value for an integer key (mesh.radial) stays an
    integer, so that the variant equals the study where they agree (one film, one map)."""
    *parents, last = dotted.split(".")
    node = cfg
    for key in parents:
        node = node[key]
    old = node.get(last)
    if isinstance(old, int) and not isinstance(old, bool) and float(value).is_integer():
        value = int(value)
    node[last] = value


def sweep_variant(cfg: dict, overrides: dict) -> dict:
    """The config with the swept keys of `overrides` (dotted key -> value) set and no sweep."""
    variant = copy.deepcopy(cfg)
    variant["sweep"] = {}
    for key, value in overrides.items():
        _set(variant, key, value)
    return variant


def check_sweep_keys(cfg: dict) -> None:
    """Every swept key names a number of the config (after the schema's defaults): not one of
    _NOT_SWEPT, not a list, text or mapping; ConfigError naming sweep.<key> otherwise."""
    for key in cfg["sweep"]:
        where = f"sweep.{key}"
        if key.split(".", 1)[0] in _NOT_SWEPT:
            raise ConfigError(where, cfg["sweep"][key], f"{key} cannot be swept (it defines the "
                              f"study, its speeds or its grids)")
        value = _lookup(cfg, tuple(key.split(".")))
        if value is None:
            raise ConfigError(where, cfg["sweep"][key], f"{key} holds no value in the config (no "
                              "such key, or an optional key left unset)")
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(where, cfg["sweep"][key], f"{key} is not a number of the config "
                              f"(it holds {value!r}): only scalar numeric keys can be swept")
        if not expand_range(cfg["sweep"][key]):
            raise ConfigError(where, cfg["sweep"][key], "the range holds no value (stop < start)")


def variant_label(cfg: dict) -> str:
    """A short stable name of the film a config describes (a digest of its film params): the
    map folder of that film, shared by the sweep variants that differ only outside the film."""
    text = json.dumps(film_params(cfg), sort_keys=True)
    return "film-" + hashlib.sha256(text.encode()).hexdigest()[:10]


def study_variants(cfg: dict) -> list[dict]:
    """The configs the map is computed for: the study's own ("base", first), then every
    combination of the sweep, each a dict with ``index`` (one index per swept key; () for the
    base), ``overrides`` (dotted key -> value), ``config`` (the validated config of that
    combination, without the sweep) and ``film`` (its `variant_label`)."""
    base = sweep_variant(cfg, {})
    variants = [{"index": (), "overrides": {}, "config": base, "film": variant_label(base)}]
    axes = sweep_axes(cfg)
    for index in itertools.product(*(range(len(values)) for _, _, values in axes)):
        overrides = {key: values[i] for (key, _, values), i in zip(axes, index)}
        variant = sweep_variant(cfg, overrides)
        variants.append({"index": index, "overrides": overrides, "config": variant,
                         "film": variant_label(variant)})
    return variants if axes else variants[:1]


def _lookup(cfg: dict, path: tuple):
    """The value at a key path (a tuple of keys), None where a key is absent."""
    value = cfg
    for key in path:
        value = value.get(key) if isinstance(value, dict) else None
    return value
