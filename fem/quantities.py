"""Result fields declared once: units, description and dimensions as dataclass field metadata.

The file writers, the `seal-results` columns and the docs tables read these declarations
(``dataclasses.fields(cls)[i].metadata``) instead of keeping their own copies.
"""

from __future__ import annotations

from dataclasses import field


def quantity(units: str, description: str, dims: tuple[str, ...] = (),
             entry_units: tuple | None = None, **field_options):
    """A dataclass field with ``metadata`` {"units", "description", "dims"}: `units` as text
    ("1" dimensionless, "-" labels), a short `description`, one dimension name per array axis.
    `entry_units`: for an array whose entries have different units (a stiffness matrix over
    coordinates of different kinds), the units of each entry, nested like the array; `units`
    then says so."""
    metadata = {"units": units, "description": description, "dims": tuple(dims)}
    if entry_units is not None:
        metadata["entry_units"] = entry_units
    return field(metadata=metadata, **field_options)
