"""The one error a bad configuration raises, and how it names the offending key."""

from __future__ import annotations

#: Added where text stands for a number: Snakemake reads YAML 1.1, in which a number with an
#: exponent needs a dot and a signed exponent; anything else is a string.
YAML_NUMBER_HINT = (
    "write numbers as numbers; note that YAML 1.1 (as Snakemake reads it) takes 1e-6, 1e5 and "
    "1.0e5 as text: write 1.0e-6 and 1.0e+5"
)


class ConfigError(ValueError):
    """A configuration value that breaks the schema or the physics.

    `key` is the dotted path of the value in the config (e.g. ``face.inner_radius``,
    ``dynamics.loads.0.dofs``), `value` the offending value; the message names both.
    """

    def __init__(self, key: str, value, problem: str, hint: str | None = None):
        self.key = key
        self.value = value
        super().__init__(
            f"config key {key} = {value!r}: {problem}" + (f" ({hint})" if hint else "")
        )


def key_path(parts) -> str:
    """Dotted key path of a sequence of dict keys and list indices: ('loads', 0) -> 'loads.0'."""
    return ".".join(str(part) for part in parts) or "<config>"
