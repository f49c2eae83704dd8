"""The seal as a declared network of springs, and the matrices it assembles to.

Each `Spring` joins two coordinates (``b`` a name) or one coordinate and ground (``b=None``).
A spring of stiffness k between a and b adds k to K[a, a] and K[b, b] and -k to K[a, b] and
K[b, a], so K is symmetric and positive semi-definite by construction, and every connection is
visible as data. A `StiffnessBlock` adds a symmetric matrix over some coordinates to ground (the
shaft's 2x2 bending stiffness at its two ring stations). The paper's printed equations (2)-(6)
are not symmetric (e.g. the x3 row couples to x1 and x2 through k_nx4 but carries one k_nx4 on
its diagonal), so the model is built from this reading of their off-diagonal terms instead
(physics notes section 3). The paper's torsion equations (4) and (6) also multiply inertias and
stiffnesses by lengths (L2^2, L1 L2, ...), which no torsion spring does: here torsion uses the
polar inertias (kg m^2) and the N m/rad stiffnesses as they are.

Masses and inertias are data the same way (`Inertia`: a mass or a moment of inertia on one
coordinate, assembled to the diagonal M by `mass_matrix`), and so are the tilt model's mount
dampers (`Dashpot`, assembled like a spring into C) and the rotating ring's gyroscopic coupling
(`Gyroscope`: I_p Omega on its (ay, az) pair, skew-symmetric, into C at the model's speed).

The film between the rings is *not* in this network: it is the model's `FilmElement`
(`dynamics.film`), which the matrices leave out.

Shaft stations. The shaft bends under the stationary ring's force at L1 and the rotating ring's
at L1 + L2 (paper eqs. 7-8): its 2x2 stiffness matrix joins the shaft's lateral deflections at
those two stations. ``y3``/``z3`` is the shaft at the rotating-ring station (where the rotating
ring sits and where the paper's Fig. 9 reads the shaft); the shaft at the stationary-ring
station, ``y3_stationary``/``z3_stationary``, is a massless coordinate (the shaft's mass is
lumped at y3) that only springs touch, so it is condensed out exactly (`station_map`): the model
keeps its 11 coordinates. Shaft readings (`SHAFT_MODELS`):

* ``"two_station"`` (default): k_ey2 joins the stationary ring y1 to the shaft at its own
  station y3_stationary, and the full 2x2 bending matrix joins (y3_stationary, y3) to ground;
* ``"rotating_station"`` (the earlier reading, for comparison): k_ey2 joins y1 to y3 directly
  and the shaft is the single spring 1/delta22 (`dynamics.shaft.condensed_stiffness`) at y3,
  i.e. the stationary-ring station force-free.

Preset ``"paper"`` -- the reproduction of the paper's reading:

| direction | spring | joins | what it is |
| --- | --- | --- | --- |
| axial | film element | x1 - x2 | the film with the face contact (`dynamics.film`, per speed) |
| axial | k_nx4 | x1 - x3 | stationary ring to shaft (the paper's eq. 2 uses k_nx4 here) |
| axial | k_nx4 | x2 - x3 | rotating ring to shaft: its seat and compensation spring |
| axial | k_nx2 | x3 - ground | shaft thrust support |
| radial y | k_ty3 | y1 - y2 | ring to ring, tangential contact of the faces |
| radial y | k_ey2 | y1 - y3_stationary | stationary ring to shaft, at its station |
| radial y | k_ey4 | y2 - y3 | rotating ring to shaft |
| radial y | k_ey3 | y1 - ground | stationary ring to its housing |
| radial y | shaft bending | (y3_stationary, y3) - ground | the 2x2 bending matrix |
| radial z | k_tz3, k_ez2, k_ez4, k_ez3, shaft bending | as y | |
| torsion | k_theta1 | theta1 - ground | rotating ring torsion |
| torsion | k_theta12 | theta1 - theta2 | rotating ring to shaft |
| torsion | k_theta2 | theta2 - ground | shaft torsion |

Tilt (``dynamics.model: tilt``, `tilt_network`): each ring's tilt coordinates on its angular
mount, per axis; the rotating ring's seat sits on the shaft's slope at its station (the massless
rotations ay3, az3 of the 3x3 shaft block, condensed; to ground with `shaft_slope` false):

| direction | element | joins | what it is |
| --- | --- | --- | --- |
| tilt y, z | `mount stationary` spring + dashpot | ay1, az1 - ground | the stationary ring's seat / O-ring |
| tilt y, z | `mount rotating` spring | ay2, az2 - ay3, az3 | the rotating ring's seat on the shaft |
| tilt | `mount rotating` `RotatingDashpot` | (ay2, az2) - (ay3, az3) | its dashpot, turning with the shaft |
| tilt | gyroscope I_p Omega | (ay2, az2) | the rotating ring's spin (I_p its own, `TiltParameters.bodies`) |
| tilt, radial | `OffsetMass` | (y2, z2) - (ay2, az2) | the rotating ring's mass centre behind its face |
| tilt | film element | (ay1, ay2), (az1, az2) | the film's angular block (`dynamics.film`) |

The seat of the rotating ring is in Table 4's m2 on y2, as the paper has it (ring and seat
translate together, on k_ey4 to the shaft), while its angular spring joins the ring's tilt to
the shaft's slope: a seat clamped to the shaft would move with y3 instead. The choice is the
paper's; docs/model.md says what it changes.

Preset ``"seated"`` -- physically consistent axially: a stationary ring sits in its seat in the
housing and does not touch the shaft, so x1 - x3 (k_nx4) is replaced by x1 - ground (k_ex3, the
seat); all other springs as in ``"paper"``. (Radially a real stationary ring also clears the
shaft; both presets keep the paper's k_ey2 there.) Table 4's k_ex2 is used by neither preset.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dynamics.parameters import SealParameters, TiltParameters
from dynamics.shaft import check_shaft_stiffness, condensed_stiffness
from dynamics.validation import ParameterError, non_negative, one_of, positive

#: Shaft readings (module docstring).
SHAFT_MODELS = ("two_station", "rotating_station")

#: The massless coordinates of the shaft, condensed out: its deflection at the stationary-ring
#: station and its rotation (slope) at the rotating ring's (about y, z).
STATION_COORDINATES = ("y3_stationary", "z3_stationary", "ay3", "az3")


@dataclass(frozen=True)
class Spring:
    """A linear spring `name` of `stiffness` (N/m, or N m/rad between torsion coordinates)
    between coordinate `a` and coordinate `b` (``None`` = ground)."""

    name: str
    a: str
    b: str | None
    stiffness: float

    def __post_init__(self):
        object.__setattr__(self, "stiffness", non_negative(f"stiffness of spring {self.name!r}",
                                                           self.stiffness, "stiffness"))
        if self.a == self.b:
            raise ParameterError(f"spring {self.name!r} joins coordinate {self.a!r} to itself",
                                 "b", self.b)


@dataclass(frozen=True, eq=False)
class StiffnessBlock:
    """A symmetric stiffness matrix `matrix` (N/m) over `coordinates` to ground, e.g. the shaft's
    2x2 bending matrix at its (stationary, rotating) ring stations."""

    name: str
    coordinates: tuple[str, ...]
    matrix: np.ndarray

    def __post_init__(self):
        coordinates = tuple(self.coordinates)
        matrix = np.array(self.matrix, dtype=float)
        if matrix.shape != (len(coordinates),) * 2 or not np.all(np.isfinite(matrix)):
            raise ParameterError(f"stiffness block {self.name!r} must be a finite "
                                 f"{len(coordinates)}x{len(coordinates)} matrix, got {self.matrix!r}",
                                 "matrix", self.matrix)
        if not np.allclose(matrix, matrix.T, rtol=1e-9, atol=0.0):
            raise ParameterError(f"stiffness block {self.name!r} must be symmetric",
                                 "matrix", self.matrix)
        matrix.flags.writeable = False
        object.__setattr__(self, "coordinates", coordinates)
        object.__setattr__(self, "matrix", matrix)


@dataclass(frozen=True)
class Inertia:
    """A mass (kg) or a moment of inertia (kg m^2) `value` named `name` on `coordinate`."""

    name: str
    coordinate: str
    value: float

    def __post_init__(self):
        object.__setattr__(self, "value", positive(f"inertia {self.name!r}", self.value, "value"))


@dataclass(frozen=True)
class OffsetMass:
    """A body of `mass` (kg) whose mass centre lies `offset` (m) along +x from the point the
    coordinates `translation` (y, z) and `tilt` (about y, about z) describe: a tilt then moves
    it, y_c = y + offset az, z_c = z - offset ay, so its kinetic energy adds m d to M[y, az],
    -m d to M[z, ay] and m d^2 to both tilts (the radial force at the face tilts the ring).
    Its mass and inertias themselves are `Inertia` entries."""

    name: str
    translation: tuple[str, str]
    tilt: tuple[str, str]
    mass: float
    offset: float

    def __post_init__(self):
        object.__setattr__(self, "mass", positive(f"mass of {self.name!r}", self.mass, "mass"))
        object.__setattr__(self, "offset", non_negative(f"offset of {self.name!r}", self.offset,
                                                        "offset"))


@dataclass(frozen=True)
class Dashpot:
    """A linear dashpot `name` of `damping` (N s/m, or N m s/rad) between coordinate `a` and
    `b` (``None`` = ground)."""

    name: str
    a: str
    b: str | None
    damping: float

    def __post_init__(self):
        object.__setattr__(self, "damping", non_negative(f"damping of dashpot {self.name!r}",
                                                         self.damping, "damping"))


@dataclass(frozen=True)
class RotatingDashpot:
    """A dashpot `name` of `damping` (N m s/rad, or N s/m) on a pair of coordinates `a` = (about
    or along y, z) against the pair `b` (None = ground) that turns with the shaft: it damps the
    relative motion r = a - b seen in the frame spinning at the shaft speed w about +x, the
    moment -D (r' - i w r) in complex form r = r_y + i r_z. So besides D on the pair's rates it
    adds the circulatory (skew) stiffness w D [[0, 1], [-1, 0]] over (r_y, r_z)
    (`circulatory_stiffness`), which feeds forward whirl below w: internal damping."""

    name: str
    a: tuple[str, str]
    b: tuple[str, str] | None
    damping: float

    def __post_init__(self):
        object.__setattr__(self, "damping", non_negative(f"damping of dashpot {self.name!r}",
                                                         self.damping, "damping"))


@dataclass(frozen=True)
class Gyroscope:
    """A body spinning with the shaft, polar inertia `polar_inertia` (kg m^2), tilting on the
    coordinates `coordinates` = (about y, about z): at the speed w it adds
    I_p w [[0, 1], [-1, 0]] to C over them (`damping_matrix`)."""

    name: str
    coordinates: tuple[str, str]
    polar_inertia: float

    def __post_init__(self):
        object.__setattr__(self, "polar_inertia", positive(f"polar inertia of {self.name!r}",
                                                           self.polar_inertia, "polar_inertia"))


def _check_names(name, ends, index, dof):
    for end in ends:
        if end is not None and end not in index:
            raise ParameterError(f"{name!r} names unknown coordinate {end!r}; "
                                 f"known: {', '.join(dof)}", "coordinate", end)


def _assemble(dof: tuple[str, ...], links, blocks=()) -> np.ndarray:
    """Sum of c (e_a - e_b)(e_a - e_b)^T over the (name, a, b, c) links, plus the blocks."""
    index = {name: i for i, name in enumerate(dof)}
    matrix = np.zeros((len(dof), len(dof)))
    for block in blocks:
        _check_names(block.name, block.coordinates, index, dof)
        ix = [index[c] for c in block.coordinates]
        matrix[np.ix_(ix, ix)] += block.matrix
    for name, a, b, coefficient in links:
        _check_names(name, (a, b), index, dof)
        i = index[a]
        matrix[i, i] += coefficient
        if b is not None:
            j = index[b]
            matrix[j, j] += coefficient
            matrix[i, j] -= coefficient
            matrix[j, i] -= coefficient
    return matrix


def stiffness_matrix(dof: tuple[str, ...], springs) -> np.ndarray:
    """K (N/m, N m/rad) of the `springs` (`Spring` and `StiffnessBlock` elements) over the
    coordinates `dof`; ParameterError naming an element's unknown coordinate."""
    springs = tuple(springs)
    blocks = [s for s in springs if isinstance(s, StiffnessBlock)]
    return _assemble(dof, ((s.name, s.a, s.b, s.stiffness) for s in springs
                           if not isinstance(s, StiffnessBlock)), blocks)


def mass_matrix(dof: tuple[str, ...], inertias, offsets=()) -> np.ndarray:
    """M (kg, kg m^2) over `dof`: diagonal from the `Inertia` entries (each coordinate exactly
    once; ParameterError for a missing or a doubled one), plus the couplings of the
    `OffsetMass` entries `offsets`."""
    dof = tuple(dof)
    index = {name: i for i, name in enumerate(dof)}
    diagonal = np.full(len(dof), np.nan)
    for inertia in inertias:
        _check_names(inertia.name, (inertia.coordinate,), index, dof)
        i = index[inertia.coordinate]
        if not np.isnan(diagonal[i]):
            raise ParameterError(f"coordinate {inertia.coordinate!r} has two inertias",
                                 "coordinate", inertia.coordinate)
        diagonal[i] = inertia.value
    missing = [dof[i] for i in np.flatnonzero(np.isnan(diagonal))]
    if missing:
        raise ParameterError(f"coordinates {missing} have no inertia", "coordinate", missing[0])
    M = np.diag(diagonal)
    for body in offsets:
        _check_names(body.name, body.translation + body.tilt, index, dof)
        (y, z), (ay, az) = ([index[c] for c in pair] for pair in (body.translation, body.tilt))
        moment = body.mass * body.offset
        M[y, az] += moment
        M[az, y] += moment
        M[z, ay] -= moment
        M[ay, z] -= moment
        M[ay, ay] += moment * body.offset
        M[az, az] += moment * body.offset
    return M


def damping_matrix(dof: tuple[str, ...], dashpots, gyroscopes=(), speed: float = 0.0) -> np.ndarray:
    """C (N s/m, N m s/rad) over `dof` of the `dashpots` (`Dashpot`, `RotatingDashpot`) and, at
    shaft speed `speed` (rad/s), the `gyroscopes`. A spin w about +x with the tilts (ay, az)
    about +y, +z gives the angular momentum I_p w (1, az, -ay) + I_t (0, ay', az'), hence
    I_t ay'' + I_p w az' = M_y and I_t az'' - I_p w ay' = M_z: C[ay, az] = +I_p w,
    C[az, ay] = -I_p w."""
    dof = tuple(dof)
    C = _assemble(dof, _dashpot_links(dashpots))
    index = {name: i for i, name in enumerate(dof)}
    for gyroscope in gyroscopes:
        _check_names(gyroscope.name, gyroscope.coordinates, index, dof)
        i, j = (index[c] for c in gyroscope.coordinates)
        C[i, j] += gyroscope.polar_inertia * speed
        C[j, i] -= gyroscope.polar_inertia * speed
    return C


def _dashpot_links(dashpots):
    for dashpot in dashpots:
        if isinstance(dashpot, RotatingDashpot):
            for k in range(2):
                yield (dashpot.name, dashpot.a[k],
                       None if dashpot.b is None else dashpot.b[k], dashpot.damping)
        else:
            yield dashpot.name, dashpot.a, dashpot.b, dashpot.damping


def circulatory_stiffness(dof: tuple[str, ...], dashpots, speed: float) -> np.ndarray:
    """The skew stiffness (N/m, N m/rad) over `dof` of the `RotatingDashpot` among `dashpots`
    at shaft speed `speed` (rad/s): w D (g_y^T g_z - g_z^T g_y), g the row of each relative
    coordinate r = a - b (`RotatingDashpot`); the other dashpots add nothing."""
    dof = tuple(dof)
    index = {name: i for i, name in enumerate(dof)}
    K = np.zeros((len(dof), len(dof)))
    for dashpot in dashpots:
        if not isinstance(dashpot, RotatingDashpot):
            continue
        rows = np.zeros((2, len(dof)))
        for k in range(2):
            ends = (dashpot.a[k], None if dashpot.b is None else dashpot.b[k])
            _check_names(dashpot.name, ends, index, dof)
            rows[k, index[ends[0]]] = 1.0
            if ends[1] is not None:
                rows[k, index[ends[1]]] = -1.0
        skew = np.outer(rows[0], rows[1]) - np.outer(rows[1], rows[0])
        K += speed * dashpot.damping * skew
    return K


def _shaft_bending(axis: str, shaft_stiffness: np.ndarray, shaft_model: str):
    """The shaft's bending spring in the x-`axis` plane: its deflections at the two stations
    (``two_station``) or at the rotating one (``rotating_station``) and, with a 3x3
    `shaft_stiffness`, its slope at the rotating ring as the rotation ``az3`` (y plane: dy/dx
    turns +x towards +y) or ``ay3`` (z plane: dz/dx = -ay3)."""
    station, shaft = f"{axis}3_stationary", f"{axis}3"
    slope = shaft_stiffness.shape == (3, 3)
    sign = np.diag([1.0, 1.0, 1.0 if axis == "y" else -1.0])
    if slope:
        shaft_stiffness = sign @ shaft_stiffness @ sign
    coordinates = (station, shaft) + ((("az3" if axis == "y" else "ay3"),) if slope else ())
    name = f"shaft bending {axis}"
    if shaft_model == "two_station":
        return StiffnessBlock(name, coordinates, shaft_stiffness)
    if not slope:
        return Spring(name, shaft, None, condensed_stiffness(shaft_stiffness))
    # the stationary-ring station force-free: the inverse of the rest of the flexibility
    return StiffnessBlock(name, coordinates[1:], np.linalg.inv(np.linalg.inv(shaft_stiffness)[1:, 1:]))


def _common_springs(params: SealParameters, shaft_stiffness: np.ndarray, shaft_model: str):
    """Springs both presets share: everything except the stationary ring's axial support."""
    p = params
    radial = []
    for axis, (k_t, k_e2, k_e4, k_e3) in (("y", (p.k_ty3, p.k_ey2, p.k_ey4, p.k_ey3)),
                                          ("z", (p.k_tz3, p.k_ez2, p.k_ez4, p.k_ez3))):
        ring1, ring2, shaft = f"{axis}1", f"{axis}2", f"{axis}3"
        station = f"{axis}3_stationary" if shaft_model == "two_station" else shaft
        radial += [Spring(f"k_t{axis}3", ring1, ring2, k_t), Spring(f"k_e{axis}2", ring1, station, k_e2),
                   Spring(f"k_e{axis}4", ring2, shaft, k_e4), Spring(f"k_e{axis}3", ring1, None, k_e3),
                   _shaft_bending(axis, shaft_stiffness, shaft_model)]
    return (
        Spring("k_nx4 (rotating ring - shaft)", "x2", "x3", p.k_nx4),
        Spring("k_nx2", "x3", None, p.k_nx2),
        *radial,
        Spring("k_theta1", "theta1", None, p.k_theta1),
        Spring("k_theta12", "theta1", "theta2", p.k_theta12),
        Spring("k_theta2", "theta2", None, p.k_theta2),
    )


def seal_springs(params: SealParameters, shaft_stiffness, shaft_model: str = "two_station"):
    """The spring network of `params.preset` and `shaft_model` (module docstring) as a tuple of
    `Spring` and `StiffnessBlock`; `shaft_stiffness` is the 2x2 lateral bending stiffness (N/m)
    at the (stationary, rotating) ring stations, or the 3x3 with the slope at the rotating ring
    (`dynamics.shaft.shaft_stiffness_with_slope`), which a model without the seat on it
    condenses out moment-free (the 2x2 again)."""
    one_of("shaft_model", shaft_model, SHAFT_MODELS)
    shaft_stiffness = check_shaft_stiffness(shaft_stiffness)
    stationary_axial = {
        "paper": Spring("k_nx4 (stationary ring - shaft)", "x1", "x3", params.k_nx4),
        "seated": Spring("k_ex3", "x1", None, params.k_ex3),
    }[params.preset]
    return (stationary_axial, *_common_springs(params, shaft_stiffness, shaft_model))


def station_map(dof: tuple[str, ...], springs) -> tuple[tuple[str, ...], np.ndarray]:
    """(dof + the massless station coordinates the `springs` touch, P): P ((n + e) x n) gives
    every coordinate of the network from the model's, q_full = P q, the stations where the
    springs leave them (exact static condensation, P = [I; -K_dd^-1 K_dk]: nothing but springs
    acts on a station)."""
    springs, dof = tuple(springs), tuple(dof)
    named = {c for s in springs for c in ((s.coordinates if isinstance(s, StiffnessBlock)
                                            else (s.a, s.b)))}
    full = dof + tuple(c for c in STATION_COORDINATES if c in named)
    n = len(dof)
    P = np.vstack([np.eye(n), np.zeros((len(full) - n, n))])
    if len(full) > n:
        K = stiffness_matrix(full, springs)
        P[n:] = -np.linalg.solve(K[n:, n:], K[n:, :n])
    return full, P


def project(P: np.ndarray, matrix: np.ndarray) -> np.ndarray:
    """P^T matrix P: a matrix over the network's coordinates seen by the model's."""
    return P.T @ matrix @ P


def seal_inertias(params: SealParameters, tilt: TiltParameters | None = None) -> tuple[Inertia, ...]:
    """Each coordinate's mass or inertia: the rings' (with their seats) and the shaft's masses
    on their x, y, z, the polar inertias of the rotating ring (with its seat) and the shaft on
    theta1, theta2 and, with `tilt`, the rings' own transverse inertias about their mass
    centres on their tilts (`TiltParameters.bodies`; the mass centre's offset adds its m d^2
    through `ring_offsets`)."""
    p = params
    inertias = [Inertia(f"mass {body}", f"{axis}{k}", mass)
                for k, (body, mass) in enumerate((("stationary ring", p.mass_stationary_ring),
                                                  ("rotating ring", p.mass_rotating_ring)), 1)
                for axis in "xyz"]
    inertias.append(Inertia("polar inertia rotating ring", "theta1", p.inertia_rotating_ring))
    inertias += [Inertia("mass shaft", f"{axis}3", p.mass_shaft) for axis in "xyz"]
    inertias.append(Inertia("polar inertia shaft", "theta2", p.inertia_shaft))
    if tilt is not None:
        tilt.check_masses(params)
        inertias += [Inertia(f"transverse inertia {ring}", f"a{axis}{k}", body.transverse_inertia)
                     for k, ring, body in zip((1, 2), ("stationary ring", "rotating ring"),
                                              tilt.bodies()) for axis in "yz"]
    return tuple(inertias)


def ring_offsets(tilt: TiltParameters) -> tuple[OffsetMass, ...]:
    """The rotating ring's mass centre behind its face (`OffsetMass`; none at offset 0)."""
    rotating = tilt.bodies()[1]
    if rotating.offset == 0.0:
        return ()
    return (OffsetMass("rotating ring mass centre", ("y2", "z2"), ("ay2", "az2"), rotating.mass,
                       rotating.offset),)


def tilt_network(params: SealParameters, tilt: TiltParameters):
    """(springs, dashpots, gyroscopes) of the tilt coordinates (module docstring, "Tilt")."""
    springs, dashpots = [], []
    seat = ("ay3", "az3") if tilt.shaft_slope else (None, None)
    for k, ring, ends in ((1, "stationary", (None, None)), (2, "rotating", seat)):
        stiffness = getattr(tilt, f"mount_{ring}_stiffness")
        for axis, end in zip("yz", ends):
            springs.append(Spring(f"mount {ring} {axis}", f"a{axis}{k}", end, stiffness))
    dashpots = [Dashpot(f"mount stationary {axis}", f"a{axis}1", None, tilt.mount_stationary_damping)
                for axis in "yz"]
    if tilt.mount_rotating_damping_frame == "rotating":
        dashpots.append(RotatingDashpot("mount rotating", ("ay2", "az2"),
                                        seat if tilt.shaft_slope else None,
                                        tilt.mount_rotating_damping))
    else:
        dashpots += [Dashpot(f"mount rotating {axis}", f"a{axis}2", end,
                             tilt.mount_rotating_damping) for axis, end in zip("yz", seat)]
    polar = tilt.bodies()[1].polar_inertia
    gyroscopes = (Gyroscope("rotating ring spin", ("ay2", "az2"), polar),)
    return tuple(springs), tuple(dashpots), gyroscopes
