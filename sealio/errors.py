"""The one error a bad configuration raises, how it names the offending key, and the message of
a seal the configured closing force cannot balance."""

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


def no_equilibrium_message(error: ValueError, cfg: dict) -> str:
    """One line for a seal without an equilibrium (``fem.NoEquilibrium``): the keys to change
    and their values (the closing keys; the thermal keys for a thermal runaway, remedy
    "thermal"), and what the solver found (its speed, and which way to change the keys)."""
    if getattr(error, "remedy", None) == "thermal":
        thermal = cfg["thermal"]
        return (f"config keys thermal.model = {thermal['model']!r}, thermal.conductance = "
                f"{thermal['conductance']!r}, thermal.convection = {thermal['convection']!r}, "
                f"thermal.sealed_temperature = {thermal['sealed_temperature']!r}: {error}")
    closing = cfg["closing"]
    return (f"config keys closing.balance_ratio = {closing['balance_ratio']!r}, "
            f"closing.spring_pressure = {closing['spring_pressure']!r}: {error}")
