"""The seal's lumped parameters: masses, polar inertias and every named stiffness (paper Table 4).

The paper's Table 4 was garbled in extraction: its "Contact Stiffness" cell is four wrapped lines
read across three columns. Re-flowed, it gives the values below; two of them carry a stray digit
that belongs either to nothing or to the number, and no reading is certain. ``TABLE_4`` holds the
same table as data (docs/paper.md copies it).

| symbol | value | unit | between | status |
| --- | --- | --- | --- | --- |
| m1 `mass_stationary_ring` | 7.92 | kg | stationary ring + seat | printed |
| m2 `mass_rotating_ring` | 2.4 | kg | rotating ring + seat | printed |
| m3 `mass_shaft` | 4.34 | kg | shaft | printed |
| J1 `inertia_rotating_ring` | 0.0154 | kg m^2 | rotating ring + seat, polar (theta1) | printed |
| J2 `inertia_shaft` | 0.0141 | kg m^2 | shaft, polar (theta2) | printed |
| (stationary ring inertia) | 0.2566 | kg m^2 | unused: the stationary ring has no torsion coordinate | printed |
| `k_nx2` | 5.6e6 | N/m | shaft - ground, axial | reading |
| `k_nx3` | 6.6e5 | N/m | ring - ring, axial (film + contact; computed per speed, not a parameter here) | reading |
| `k_nx4` | **6.63e7** | N/m | rings - shaft, axial | **ambiguous**: printed "2 ... 6.63e7"; 2.663e7 if the "2" is its leading digit |
| `k_ex2` | **3.8e6** | N/m | stationary ring - shaft, axial (no preset uses it) | **ambiguous**: printed "8 ... 3.8e6"; 8.38e6 if the "8" is its leading digit |
| `k_ex3` | 9.2e6 | N/m | stationary ring - housing, axial | reading |
| `k_ey2`, `k_ez2` | 5.8e8 | N/m | stationary ring - shaft, radial | reading |
| `k_ey3`, `k_ez3` | 6.8e8 | N/m | stationary ring - housing, radial | reading |
| `k_ey4`, `k_ez4` | 6.4e8 | N/m | rotating ring - shaft, radial | reading |
| `k_ty3`, `k_tz3` | 4.6e7 | N/m | ring - ring, tangential | reading |
| `k_theta1` | 6.67e8 | N m/rad | rotating ring torsion (the text derives the same 6.67e8) | printed |
| `k_theta2` | 1.08e8 | N m/rad | shaft torsion | printed |
| `k_theta12` | 4.47e8 | N m/rad | rotating ring - shaft torsion | printed |

"printed" = legible as printed; "reading" = legible once the wrapped lines are re-flowed.
Table 3 prints k_nx3 = 6.66e5 N/m as the series combination of k_e = 6.66e5 and k_c = 4.32e8; that
combination is 6.650e5, so one of its digits is rounded. The geometric ring torsion stiffness
(G J_p / L) differs from k_theta1 by three orders of magnitude: see `dynamics.torsion`.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import NamedTuple

import numpy as np

from dynamics.validation import ParameterError, finite, non_negative, one_of, positive

#: Spring networks `dynamics.network` can assemble (see there for what each spring is).
PRESETS = ("paper", "seated")


class Table4Entry(NamedTuple):
    """One row of the Table-4 reading: `value` in `unit`; `status` printed | reading | ambiguous."""

    symbol: str
    value: float
    unit: str
    between: str
    status: str
    note: str = ""


TABLE_4 = (
    Table4Entry("mass_stationary_ring", 7.92, "kg", "stationary ring + seat (m1)", "printed"),
    Table4Entry("mass_rotating_ring", 2.4, "kg", "rotating ring + seat (m2)", "printed"),
    Table4Entry("mass_shaft", 4.34, "kg", "shaft (m3)", "printed"),
    Table4Entry("inertia_rotating_ring", 0.0154, "kg m^2", "rotating ring + seat, polar", "printed"),
    Table4Entry("inertia_shaft", 0.0141, "kg m^2", "shaft, polar", "printed"),
    Table4Entry("inertia_stationary_ring", 0.2566, "kg m^2", "stationary ring + seat, polar",
                "printed", "unused: the stationary ring has no torsion coordinate"),
    Table4Entry("k_nx2", 5.6e6, "N/m", "shaft - ground, axial", "reading"),
    Table4Entry("k_nx3", 6.6e5, "N/m", "ring - ring, axial (film + contact)", "reading",
                "computed per speed by the film solver; 6.6e5 only for reproducing the paper"),
    Table4Entry("k_nx4", 6.63e7, "N/m", "rings - shaft, axial", "ambiguous",
                'printed "2 ... 6.63e7"; 2.663e7 if the "2" is its leading digit'),
    Table4Entry("k_ex2", 3.8e6, "N/m", "stationary ring - shaft, axial", "ambiguous",
                'printed "8 ... 3.8e6"; 8.38e6 if the "8" is its leading digit; no preset uses it'),
    Table4Entry("k_ex3", 9.2e6, "N/m", "stationary ring - housing, axial", "reading"),
    Table4Entry("k_ey2", 5.8e8, "N/m", "stationary ring - shaft, y", "reading"),
    Table4Entry("k_ez2", 5.8e8, "N/m", "stationary ring - shaft, z", "reading"),
    Table4Entry("k_ey3", 6.8e8, "N/m", "stationary ring - housing, y", "reading"),
    Table4Entry("k_ez3", 6.8e8, "N/m", "stationary ring - housing, z", "reading"),
    Table4Entry("k_ey4", 6.4e8, "N/m", "rotating ring - shaft, y", "reading"),
    Table4Entry("k_ez4", 6.4e8, "N/m", "rotating ring - shaft, z", "reading"),
    Table4Entry("k_ty3", 4.6e7, "N/m", "ring - ring, tangential y", "reading"),
    Table4Entry("k_tz3", 4.6e7, "N/m", "ring - ring, tangential z", "reading"),
    Table4Entry("k_theta1", 6.67e8, "N m/rad", "rotating ring torsion - ground", "printed"),
    Table4Entry("k_theta2", 1.08e8, "N m/rad", "shaft torsion - ground", "printed"),
    Table4Entry("k_theta12", 4.47e8, "N m/rad", "rotating ring - shaft torsion", "printed"),
)


@dataclass(frozen=True)
class SealParameters:
    """Masses (kg), polar inertias (kg m^2) and spring stiffnesses (N/m; torsion N m/rad).

    Field names are the config keys under ``dynamics.parameters``; the defaults of
    `paper_parameters()` are the paper's Table 4 as read in this module's docstring. Two values
    are ambiguous in the print: k_nx4 = 6.63e7 N/m (or 2.663e7) and k_ex2 = 3.8e6 N/m (or
    8.38e6); the first of each is the default. The film's axial
    stiffness k_nx3 and damping c_e are not here: they come from the film solver per speed and
    are arguments of `dynamics.model.build_model`.

    `preset` chooses the spring network (``"paper"`` or ``"seated"``, see `dynamics.network`);
    `damping_ratio` (1) is the modal damping ratio added to the film damping: 0.02 by default
    (the config schema's default too), 0 for the paper's undamped model. A zero stiffness removes
    that spring; masses and inertias must be positive.
    """

    mass_stationary_ring: float
    mass_rotating_ring: float
    mass_shaft: float
    inertia_rotating_ring: float
    inertia_shaft: float
    k_nx2: float
    k_nx4: float
    k_ex2: float
    k_ex3: float
    k_ey2: float
    k_ez2: float
    k_ey3: float
    k_ez3: float
    k_ey4: float
    k_ez4: float
    k_ty3: float
    k_tz3: float
    k_theta1: float
    k_theta2: float
    k_theta12: float
    preset: str = "paper"
    damping_ratio: float = 0.02

    def __post_init__(self):
        for field in fields(self):
            name = field.name
            value = getattr(self, name)
            if name == "preset":
                one_of("preset", value, PRESETS)
                continue
            check = positive if name.startswith(("mass_", "inertia_")) else non_negative
            object.__setattr__(self, name, check(name, value))


def paper_parameters(preset: str = "paper", damping_ratio: float = 0.0) -> SealParameters:
    """The Table-4 reading (module docstring) with the given network `preset` and damping ratio
    (default 0: the paper's model is undamped)."""
    used = {field.name for field in fields(SealParameters)}
    table = {entry.symbol: entry.value for entry in TABLE_4 if entry.symbol in used}
    return SealParameters(**table, preset=preset, damping_ratio=damping_ratio)


@dataclass(frozen=True)
class RingBody:
    """A seal ring as a rigid body: its meridian section (inner and outer radius, axial length,
    m) filled with a material of `density` (kg/m^3). The ring alone, without its seat: it is
    what tilts on its secondary seal (docs/model.md, "The rings as bodies")."""

    inner_radius: float
    outer_radius: float
    length: float
    density: float

    def __post_init__(self):
        for name in ("inner_radius", "outer_radius", "length", "density"):
            object.__setattr__(self, name, positive(name, getattr(self, name)))
        if self.inner_radius >= self.outer_radius:
            raise ParameterError(f"inner_radius {self.inner_radius!r} must be below outer_radius "
                                 f"{self.outer_radius!r}", "inner_radius", self.inner_radius)

    @property
    def mass(self) -> float:
        """m = rho pi (R_o^2 - R_i^2) L (kg)."""
        return (self.density * np.pi * (self.outer_radius**2 - self.inner_radius**2)
                * self.length)

    @property
    def polar_inertia(self) -> float:
        """I_p = m (R_o^2 + R_i^2) / 2 (kg m^2), about the ring's axis."""
        return self.mass * (self.outer_radius**2 + self.inner_radius**2) / 2.0

    @property
    def transverse_inertia(self) -> float:
        """I_t = m (3 (R_o^2 + R_i^2) + L^2) / 12 (kg m^2), about a diameter through the mass
        centre: I_p / 2 + m L^2 / 12, so I_p <= 2 I_t with equality only for a thin disc."""
        return self.mass * (3 * (self.outer_radius**2 + self.inner_radius**2)
                            + self.length**2) / 12.0


#: The paper's Table 1 rings with their materials' densities (interface: ``rings.*.density``):
#: the rotating ring ID 63 / OD 80 mm x 30 mm of carbon graphite (1850 kg/m^3, 0.106 kg), the
#: stationary ring ID 60 / OD 75 mm x 10 mm of sintered SiC (3100 kg/m^3, 0.049 kg).
ROTATING_RING = RingBody(0.0315, 0.040, 0.030, 1850.0)
STATIONARY_RING = RingBody(0.030, 0.0375, 0.010, 3100.0)

#: Frames a mount's dashpot may act in (`TiltParameters.mount_rotating_damping_frame`).
DAMPING_FRAMES = ("rotating", "stationary")


class TiltBody(NamedTuple):
    """What a ring brings to the tilt model: the ring's `mass` (kg), its polar and transverse
    inertias about its mass centre (kg m^2) and the mass centre's distance behind the face
    (`offset`, m, along the ring's own side of the face)."""

    mass: float
    polar_inertia: float
    transverse_inertia: float
    offset: float


@dataclass(frozen=True)
class TiltParameters:
    """The tilt model's additions (config ``dynamics.mount.*``, ``dynamics.inertia_*``,
    ``dynamics.mass_centre_offset_rotating``, ``dynamics.shaft_slope``, ``dynamics.runout``,
    ``dynamics.initial_misalignment``, the rings' ``rings.*.density``; docs/model.md, "Tilt"
    and "The rings as bodies").

    Mounts, per tilt axis: the stationary ring's seat / O-ring to the housing
    (`mount_stationary_stiffness` N m/rad, `mount_stationary_damping` N m s/rad) and the
    rotating ring's seat on the shaft (`mount_rotating_*`), whose dashpot turns with the shaft
    (`mount_rotating_damping_frame` ``"rotating"``: it damps the tilt rate seen by the seat,
    a circulatory stiffness Omega D_r; ``"stationary"``: the earlier model, for comparison).
    The paper gives no value; the defaults are the interface's check values (2e3 N m/rad,
    2 N m s/rad; 5e4 N m/rad, 5 N m s/rad), an O-ring seated stator some 60 times the size of
    the small gas-seal stator of the literature (31 N m/rad, 1.4 N m s/rad), scaled with the
    ring.

    The rings tilt alone, without their seats: `rotating_ring`, `stationary_ring` (`RingBody`)
    give each ring's mass and inertias; `inertia_transverse_*`, `inertia_polar_rotating`
    (kg m^2, about the mass centre) replace them where given, and are refused where no rigid
    body containing the ring can have them (below the ring's own, or I_p > 2 I_t).
    `mass_centre_offset_rotating` (m, 0 .. the ring's length): the rotating ring's mass centre
    behind its face, which couples its tilt and radial motion. `shaft_slope`: the rotating
    ring's seat sits on the bending shaft (its slope and angular stiffness at the ring's
    station, `dynamics.shaft`); False: on a shaft that stays square. `runout` (rad, >= 0): the
    rotating face's tilt to the shaft axis, turning with the shaft; `initial_misalignment`
    (rad): the stationary ring's seat tilt about y, acting through the stationary mount.
    """

    mount_stationary_stiffness: float = 2.0e3
    mount_stationary_damping: float = 2.0
    mount_rotating_stiffness: float = 5.0e4
    mount_rotating_damping: float = 5.0
    mount_rotating_damping_frame: str = "rotating"
    rotating_ring: RingBody = ROTATING_RING
    stationary_ring: RingBody = STATIONARY_RING
    inertia_transverse_stationary: float | None = None
    inertia_transverse_rotating: float | None = None
    inertia_polar_rotating: float | None = None
    mass_centre_offset_rotating: float = 0.015
    shaft_slope: bool = True
    runout: float = 1.0e-4
    initial_misalignment: float = 0.0

    def __post_init__(self):
        for name in ("mount_stationary_stiffness", "mount_stationary_damping",
                     "mount_rotating_stiffness", "mount_rotating_damping", "runout",
                     "mass_centre_offset_rotating"):
            object.__setattr__(self, name, non_negative(name, getattr(self, name)))
        one_of("mount_rotating_damping_frame", self.mount_rotating_damping_frame, DAMPING_FRAMES)
        for name in ("rotating_ring", "stationary_ring"):
            if not isinstance(getattr(self, name), RingBody):
                raise ParameterError(f"{name} must be a RingBody, got {getattr(self, name)!r}",
                                     name, getattr(self, name))
        if not isinstance(self.shaft_slope, bool):
            raise ParameterError(f"shaft_slope must be true or false, got {self.shaft_slope!r}",
                                 "shaft_slope", self.shaft_slope)
        if self.mass_centre_offset_rotating > self.rotating_ring.length:
            raise ParameterError(
                f"mass_centre_offset_rotating {self.mass_centre_offset_rotating!r} m lies beyond "
                f"the rotating ring's back (its length is {self.rotating_ring.length!r} m)",
                "mass_centre_offset_rotating", self.mass_centre_offset_rotating)
        for name in ("inertia_transverse_stationary", "inertia_transverse_rotating",
                     "inertia_polar_rotating"):
            if getattr(self, name) is not None:
                object.__setattr__(self, name, positive(name, getattr(self, name)))
        object.__setattr__(self, "initial_misalignment",
                           finite("initial_misalignment", self.initial_misalignment))
        self._check_rigid(*self.bodies())

    def bodies(self) -> tuple[TiltBody, TiltBody]:
        """(stationary, rotating) `TiltBody`: each ring's own mass and inertias, replaced by the
        given ones; the stationary ring's mass centre taken at its face (it has no spin, and
        its offset is left out: docs/model.md)."""
        stationary, rotating = self.stationary_ring, self.rotating_ring
        return (TiltBody(stationary.mass, stationary.polar_inertia,
                         _given(self.inertia_transverse_stationary, stationary.transverse_inertia),
                         0.0),
                TiltBody(rotating.mass, _given(self.inertia_polar_rotating, rotating.polar_inertia),
                         _given(self.inertia_transverse_rotating, rotating.transverse_inertia),
                         self.mass_centre_offset_rotating))

    def _check_rigid(self, stationary: TiltBody, rotating: TiltBody) -> None:
        """A body that contains the ring has at least the ring's inertias, and every rigid
        body has I_p <= 2 I_t (equality: a thin disc)."""
        own = {"inertia_transverse_stationary": self.stationary_ring.transverse_inertia,
               "inertia_transverse_rotating": self.rotating_ring.transverse_inertia,
               "inertia_polar_rotating": self.rotating_ring.polar_inertia}
        for name, minimum in own.items():
            value = getattr(self, name)
            if value is not None and value < minimum * (1 - 1e-12):
                raise ParameterError(f"{name} {value!r} kg m^2 is below the ring's own "
                                     f"{minimum:.4g} kg m^2 (its section and density): no body "
                                     "containing the ring has less", name, value)
        if rotating.polar_inertia > 2 * rotating.transverse_inertia * (1 + 1e-12):
            name = ("inertia_polar_rotating" if self.inertia_polar_rotating is not None
                    else "inertia_transverse_rotating")
            raise ParameterError(
                f"{name} {getattr(self, name)!r} kg m^2: the rotating ring's I_p = "
                f"{rotating.polar_inertia:.4g} exceeds 2 I_t = {2 * rotating.transverse_inertia:.4g}"
                " kg m^2, which no rigid body can have", name, getattr(self, name))

    def check_masses(self, params: SealParameters) -> None:
        """ParameterError naming ``mass_*_ring`` where `params` gives a ring with its seat less
        mass than the ring alone (the seats' masses are what is left)."""
        for name, ring in (("mass_stationary_ring", self.stationary_ring),
                           ("mass_rotating_ring", self.rotating_ring)):
            if getattr(params, name) < ring.mass:
                raise ParameterError(f"{name} {getattr(params, name)!r} kg (ring and seat) is below "
                                     f"the ring's own {ring.mass:.4g} kg (its section and density)",
                                     name, getattr(params, name))


def _given(value: float | None, default: float) -> float:
    return default if value is None else value
