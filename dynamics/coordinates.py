"""The model's generalized coordinates as data: name, body, direction, unit.

Every part of the package that needs to know what a coordinate is -- its unit, whether it is a
torsion or a tilt, which pairs of coordinates whirl together -- reads this table instead of
parsing names. A model's coordinates are one of `MODELS`:

* ``"paper"`` -- the paper's eq. (1), 11 coordinates, in this order: stationary ring (1),
  rotating ring (2), shaft (3); x axial (normal to the seal face, pointing from the stationary
  ring to the rotating ring), y and z radial, theta1/theta2 torsion of rotating ring and shaft;
* ``"tilt"`` -- the same plus the tilts of the stationary ring (ay1, az1) and of the rotating
  ring (ay2, az2): right-handed small rotations (rad) about +y and +z. A face point at radius r
  and angle theta (measured from y towards z, the direction of a positive shaft speed) then moves
  axially by x + r (ay sin theta - az cos theta), so the gap between the faces is
  h = h0 + z + r (gamma_y sin theta - gamma_z cos theta) with z = x2 - x1,
  gamma_y = ay2 - ay1, gamma_z = az2 - az1 (physics notes section 6; docs/model.md).

Adding a coordinate: a row here, its inertia in `dynamics.network.seal_inertias`, its springs
in `dynamics.network`, the keys that set them (parameters / config).
"""

from __future__ import annotations

from dataclasses import dataclass

from dynamics.validation import one_of


@dataclass(frozen=True)
class Coordinate:
    """One generalized coordinate: `name`, the `body` it belongs to, its `direction` (one of
    `DIRECTIONS`) and its `unit` (m or rad)."""

    name: str
    body: str
    direction: str
    unit: str

    def __post_init__(self):
        one_of("direction", self.direction, DIRECTIONS)
        one_of("unit", self.unit, ("m", "rad"))


#: Directions; the lateral ones pair up by body as (y, z) for the whirl of a mode.
DIRECTIONS = ("axial", "radial y", "radial z", "torsion", "tilt y", "tilt z")
LATERAL_PAIRS = (("radial y", "radial z"), ("tilt y", "tilt z"))

PAPER_COORDINATES = (
    Coordinate("x1", "stationary ring", "axial", "m"),
    Coordinate("y1", "stationary ring", "radial y", "m"),
    Coordinate("z1", "stationary ring", "radial z", "m"),
    Coordinate("x2", "rotating ring", "axial", "m"),
    Coordinate("y2", "rotating ring", "radial y", "m"),
    Coordinate("z2", "rotating ring", "radial z", "m"),
    Coordinate("theta1", "rotating ring", "torsion", "rad"),
    Coordinate("x3", "shaft", "axial", "m"),
    Coordinate("y3", "shaft", "radial y", "m"),
    Coordinate("z3", "shaft", "radial z", "m"),
    Coordinate("theta2", "shaft", "torsion", "rad"),
)
TILT_COORDINATES = (
    Coordinate("ay1", "stationary ring", "tilt y", "rad"),
    Coordinate("az1", "stationary ring", "tilt z", "rad"),
    Coordinate("ay2", "rotating ring", "tilt y", "rad"),
    Coordinate("az2", "rotating ring", "tilt z", "rad"),
)

#: The coordinates of each model (config ``dynamics.model``).
MODELS = {"paper": PAPER_COORDINATES, "tilt": PAPER_COORDINATES + TILT_COORDINATES}

#: Every known coordinate by name.
TABLE = {c.name: c for c in PAPER_COORDINATES + TILT_COORDINATES}

#: Names of the paper's 11 coordinates (the dynamics file's ``dof`` of a ``paper`` model).
DOF = tuple(c.name for c in PAPER_COORDINATES)


def model_dof(model: str) -> tuple[str, ...]:
    """Coordinate names of `model` (``"paper"`` or ``"tilt"``)."""
    one_of("model", model, tuple(MODELS))
    return tuple(c.name for c in MODELS[model])


def coordinate_unit(name: str) -> str:
    """Unit of coordinate `name` (m or rad); a name outside the table (a test structure's
    coordinate) is a displacement, m."""
    return TABLE[name].unit if name in TABLE else "m"


def has_direction(name: str, *directions: str) -> bool:
    """Coordinate `name` is in the table and points in one of `directions`."""
    return name in TABLE and TABLE[name].direction in directions


def lateral_pairs(dof) -> list[tuple[int, int]]:
    """(y index, z index) in `dof` of each body's radial and tilt pair present in `dof`."""
    dof = tuple(dof)
    pairs = []
    for y_direction, z_direction in LATERAL_PAIRS:
        for i, name in enumerate(dof):
            if not has_direction(name, y_direction):
                continue
            body = TABLE[name].body
            partner = [j for j, other in enumerate(dof)
                       if has_direction(other, z_direction) and TABLE[other].body == body]
            if partner:
                pairs.append((i, partner[0]))
    return pairs


#: Unit of a per-coordinate field (its `dims` include ``dof``): see `coordinate_unit`.
PER_COORDINATE = "m or rad (see dof_units)"
