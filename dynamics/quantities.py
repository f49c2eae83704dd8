"""One declaration per result field: units, description and dimensions as dataclass metadata.

Every public result type of `dynamics` declares each of its array and scalar fields with
`quantity`, so that the units, a one-line description and the names of the array's dimensions
live once, beside the field, and every consumer (the `units` property of the result, the HDF5
writers of `sealio`, tables, figures) reads them from there::

    @dataclass(frozen=True)
    class Spectrum(Quantities):
        frequency: np.ndarray = quantity("Hz", "bin frequency", ("frequency",))

`dims` names one dimension per array axis (``()`` for a scalar). The names the files use are
``time``, ``dof``, ``dof_j``, ``mode``, ``envelope_time``, ``frequency``, ``peak``, ``speed``,
``order`` (and, new with this package version: ``root``, the two roots of a mode; ``side``, the
two ends of the film element, stationary first; ``ring``/``ring_j``, the two ring stations of
the shaft file; ``reading`` and ``radial_mode`` of the shaft-station comparison). A
per-coordinate unit is written ``"m or rad (see dof_units)"`` (`dynamics.coordinates.PER_COORDINATE`):
the unit of each coordinate is `dynamics.coordinates.coordinate_unit` of its name. Tilt adds
``generalized_force``/``generalized_coordinate`` (the film element's 3x3 matrices),
``tilt_side`` and ``tilt_axis``. Text fields (names, labels) have units ``"-"``;
dimensionless numbers ``"1"``.
"""

from __future__ import annotations

import dataclasses

#: The metadata keys `quantity` writes, and only these.
KEYS = ("units", "description", "dims")


def quantity(units: str, description: str, dims: tuple[str, ...] = (), **field_kwargs) -> dataclasses.Field:
    """A `dataclasses.field` whose metadata holds exactly ``units``, ``description``, ``dims``.

    `field_kwargs` go to `dataclasses.field` (``default``, ``default_factory``, ``repr``, ...);
    ``metadata`` among them is refused (this function owns it).
    """
    if "metadata" in field_kwargs:
        raise TypeError("quantity() sets the metadata itself; pass units, description, dims")
    if not isinstance(units, str) or not isinstance(description, str):
        raise TypeError(f"units and description must be text, got {units!r}, {description!r}")
    dims = tuple(dims)
    if not all(isinstance(name, str) and name for name in dims):
        raise TypeError(f"dims must be a tuple of dimension names, got {dims!r}")
    return dataclasses.field(metadata={"units": units, "description": description, "dims": dims},
                             **field_kwargs)


def _declared(obj_or_class):
    if not dataclasses.is_dataclass(obj_or_class):
        raise TypeError(f"{obj_or_class!r} is not a dataclass or dataclass instance")
    return [f for f in dataclasses.fields(obj_or_class) if "units" in f.metadata]


def units_of(obj_or_class) -> dict[str, str]:
    """Field name -> units of every field declared with `quantity` (declaration order)."""
    return {f.name: f.metadata["units"] for f in _declared(obj_or_class)}


class Quantities:
    """Mixin of the result dataclasses: a `units` property derived from the field metadata
    (``obj.units["time"] == "s"``), so no unit is written twice."""

    __slots__ = ()

    @property
    def units(self) -> dict[str, str]:
        """Field name -> units, from the `quantity` declarations."""
        return units_of(self)
