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
class RingSection:
    """A ring's meridian section: inner and outer radius, axial length (m)."""

    inner_radius: float
    outer_radius: float
    length: float

    def __post_init__(self):
        for name in ("inner_radius", "outer_radius", "length"):
            object.__setattr__(self, name, positive(name, getattr(self, name)))
        if self.inner_radius >= self.outer_radius:
            raise ParameterError(f"inner_radius {self.inner_radius!r} must be below outer_radius "
                                 f"{self.outer_radius!r}", "inner_radius", self.inner_radius)

    def transverse_inertia(self, mass: float) -> float:
        """I_t = m (3 (R_o^2 + R_i^2) + L^2) / 12 (kg m^2): the ring of `mass` kg about a
        diameter through its centre."""
        return (positive("mass", mass) * (3 * (self.outer_radius**2 + self.inner_radius**2)
                                          + self.length**2) / 12.0)


#: The paper's Table 1 rings: rotating ID 63 / OD 80 mm x 30 mm, stationary 60 / 75 mm x 10 mm.
ROTATING_RING_SECTION = RingSection(0.0315, 0.040, 0.030)
STATIONARY_RING_SECTION = RingSection(0.030, 0.0375, 0.010)


@dataclass(frozen=True)
class TiltParameters:
    """The tilt model's additions (config ``dynamics.mount.*``, ``dynamics.inertia_transverse_*``,
    ``dynamics.runout``, ``dynamics.initial_misalignment``; docs/model.md, "Tilt").

    Mounts, per tilt axis, to ground: the stationary ring's seat / O-ring
    (`mount_stationary_stiffness` N m/rad, `mount_stationary_damping` N m s/rad; config
    ``dynamics.mount.stationary_*``) and the rotating ring's seat on the shaft
    (`mount_rotating_*`). The paper gives no value; the defaults are the interface's
    check values (2e3 N m/rad, 2 N m s/rad; 5e4 N m/rad, 5 N m s/rad), an O-ring seated stator
    some 60 times the size of the small gas-seal stator of the literature (31 N m/rad, 1.4 N m
    s/rad), scaled with the ring. Transverse inertias (kg m^2): None takes I_t of the ring's
    section (`ROTATING_RING_SECTION`, `STATIONARY_RING_SECTION`) with the ring's mass
    (`SealParameters.mass_*`, seat included): 1.735e-3 (rotating, 2.4 kg) and 4.632e-3
    (stationary, 7.92 kg). `runout` (rad, >= 0): the rotating face's tilt to the shaft axis,
    turning with the shaft; `initial_misalignment` (rad): the stationary ring's seat tilt about
    y, acting through the stationary mount.
    """

    mount_stationary_stiffness: float = 2.0e3
    mount_stationary_damping: float = 2.0
    mount_rotating_stiffness: float = 5.0e4
    mount_rotating_damping: float = 5.0
    inertia_transverse_stationary: float | None = None
    inertia_transverse_rotating: float | None = None
    runout: float = 1.0e-4
    initial_misalignment: float = 0.0

    def __post_init__(self):
        for name in ("mount_stationary_stiffness", "mount_stationary_damping",
                     "mount_rotating_stiffness", "mount_rotating_damping", "runout"):
            object.__setattr__(self, name, non_negative(name, getattr(self, name)))
        for name in ("inertia_transverse_stationary", "inertia_transverse_rotating"):
            if getattr(self, name) is not None:
                object.__setattr__(self, name, positive(name, getattr(self, name)))
        object.__setattr__(self, "initial_misalignment",
                           finite("initial_misalignment", self.initial_misalignment))

    def transverse_inertias(self, params: SealParameters) -> tuple[float, float]:
        """(stationary, rotating) I_t (kg m^2): the given values, else from the ring sections."""
        stationary = self.inertia_transverse_stationary
        rotating = self.inertia_transverse_rotating
        if stationary is None:
            stationary = STATIONARY_RING_SECTION.transverse_inertia(params.mass_stationary_ring)
        if rotating is None:
            rotating = ROTATING_RING_SECTION.transverse_inertia(params.mass_rotating_ring)
        return stationary, rotating
