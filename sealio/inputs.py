"""The package inputs a validated config describes.

A config section whose keys are a dataclass's field names builds it directly:
``Fluid(**cfg["fluid"])``, with a nested mapping flattened as ``<key>_<subkey>``
(``face.waviness.amplitude`` is ``FaceGeometry.waviness_amplitude``). So a new key of such a
section is the schema, the field and its use. The frozen dataclasses of `fem` and `dynamics`
validate themselves; a ValueError they raise comes back as a ConfigError naming the config key
of the field the message names.
"""

from __future__ import annotations

import dataclasses
import functools
from typing import NamedTuple

from dynamics import (Load, RingBody, SealParameters, ShaftParameters, TiltParameters,
                      default_loads, paper_parameters, tilt_loads)
from fem import (AsperityContact, BoundaryPressures, ClosingForce, FaceGeometry, Fluid,
                 HertzContact, MeshOptions, closing_force)
from fem.parameters import Roughness
from fem.parameters import check_cavitation_bound
from fem.rings import RingSection, RingsModel
from fem.film.impedance import ImpedanceOptions
from fem.liquid import Liquid
from fem.thermal import ThermalOptions
from fem.liquid import ConstantViscosity, ViscosityLaw, VogelViscosity, WaltherViscosity
from sealio.errors import ConfigError, key_path
from sealio.film_element import FilmOverrides
from sealio.speeds import speed_rad_s


class FilmInputs(NamedTuple):
    """What a film job needs besides the speed and the mesh: `fem.FilmModel`'s arguments, the
    closing force (N) and whether the gap is ``"balanced"`` or ``"imposed"`` (operating.gap)."""

    face: FaceGeometry
    fluid: Fluid
    pressures: BoundaryPressures
    mesh: MeshOptions
    contact: HertzContact | AsperityContact
    closing: ClosingForce
    closing_force: float  # N
    operating_gap: str
    impedance: ImpedanceOptions | None  # None: impedance.enabled false


class DynamicsInputs(NamedTuple):
    """What a dynamics job needs from the config besides the film and the shaft stiffness."""

    parameters: SealParameters
    loads: tuple[Load, ...]
    duration: float  # s
    sample_rate: float  # Hz
    overrides: FilmOverrides
    tilt: TiltParameters | None = None  # dynamics.model: tilt (None: paper)
    face_radii: tuple[float, float] | None = None  # m, (inner, outer): the tilt element's annulus


def _construct(cls, values: dict, paths: dict):
    """cls(**values), with a ValueError turned into a ConfigError naming the config key.

    `paths` maps each field to its config key path. The packages' errors name the field they are
    about (`fem.ParameterError`, `dynamics.validation.ParameterError`: attribute ``parameter``);
    an error about no single field is reported under the key common to all fields.
    """
    known = {field.name for field in dataclasses.fields(cls)}
    for field in values:
        if field not in known:
            raise ConfigError(
                key_path(paths[field]),
                values[field],
                f"{cls.__name__} has no field {field!r}; known: {', '.join(sorted(known))}",
            )
    try:
        return cls(**values)
    except ValueError as error:
        field = getattr(error, "parameter", None)
        if field in values:
            raise ConfigError(key_path(paths[field]), values[field], str(error)) from None
        common = _common_prefix(list(paths.values()))
        raise ConfigError(key_path(common), values, str(error)) from None


def _common_prefix(paths: list[tuple]) -> tuple:
    prefix = []
    for parts in zip(*paths):  # noqa: B905  (stops at the shortest path, as a prefix must)
        if any(part != parts[0] for part in parts):
            break
        prefix.append(parts[0])
    return tuple(prefix)


def section_fields(cfg: dict, section: str, elsewhere=()) -> tuple[dict, dict]:
    """(field -> value, field -> config key path) of the config section ``section``: each key is
    a field name, a nested mapping's keys are ``<key>_<subkey>``; the keys in ``elsewhere``
    belong to another input and are left out."""
    values, paths = {}, {}
    for key, value in cfg[section].items():
        if key in elsewhere:
            continue
        if isinstance(value, dict):
            for subkey, item in value.items():
                values[f"{key}_{subkey}"] = item
                paths[f"{key}_{subkey}"] = (section, key, subkey)
        else:
            values[key], paths[key] = value, (section, key)
    return values, paths


def _build(cls, cfg: dict, section: str, elsewhere=()):
    return _construct(cls, *section_fields(cfg, section, elsewhere))


def _field_names(cls) -> tuple[str, ...]:
    return tuple(field.name for field in dataclasses.fields(cls))


#: The keys of the fluid section that describe its heat and its viscosity law, not `fem.Fluid`.
_LIQUID_KEYS = ("viscosity_law", "walther", "vogel", "density", "specific_heat",
                "thermal_conductivity")


class ThermalInputs(NamedTuple):
    """What the film's temperature needs: the viscosity law, the liquid's heat properties, the
    thermal options and the two rings' sections."""

    law: ViscosityLaw
    liquid: Liquid
    options: ThermalOptions
    rotating: RingSection
    stationary: RingSection


def fluid_inputs(cfg: dict) -> Fluid:
    """The fluid and its cavitation model; with a viscosity law other than constant its
    viscosity is the law's at thermal.sealed_temperature (the isothermal film's)."""
    fluid = _build(Fluid, cfg, "fluid", _LIQUID_KEYS)
    if cfg["fluid"].get("viscosity_law", "constant") == "constant":
        return fluid
    return dataclasses.replace(fluid, viscosity=float(
        viscosity_law(cfg)(cfg["thermal"]["sealed_temperature"])))


def viscosity_law(cfg: dict) -> ViscosityLaw:
    """The law of fluid.viscosity_law: constant (fluid.viscosity), walther (fluid.walther and
    fluid.density), vogel (fluid.vogel); checked at thermal.sealed_temperature."""
    fluid = cfg["fluid"]
    law = fluid.get("viscosity_law", "constant")
    if law == "constant":
        built = _construct(ConstantViscosity, {"viscosity": fluid["viscosity"]},
                           {"viscosity": ("fluid", "viscosity")})
    elif law == "walther":
        values = {**fluid["walther"], "density": fluid["density"]}
        paths = {key: ("fluid", "walther", key) for key in fluid["walther"]}
        built = _construct(WaltherViscosity, values, {**paths, "density": ("fluid", "density")})
    else:
        built = _construct(VogelViscosity, dict(fluid["vogel"]),
                           {key: ("fluid", "vogel", key) for key in fluid["vogel"]})
    sealed = cfg["thermal"]["sealed_temperature"]
    try:
        built(sealed)
    except ValueError as error:
        raise ConfigError("fluid.vogel.c", fluid["vogel"]["c"],
                          f"{error} (thermal.sealed_temperature = {sealed!r} K)") from None
    return built


def thermal_inputs(cfg: dict) -> ThermalInputs:
    """The viscosity law, the liquid (fluid.density, specific_heat, thermal_conductivity), the
    thermal section and the rings' sections (rings.rotating, rings.stationary), checked against
    the contact strip they must cover."""
    fluid = cfg["fluid"]
    liquid = _construct(Liquid, {key: fluid[key] for key in _field_names(Liquid)},
                        {key: ("fluid", key) for key in _field_names(Liquid)})
    options = _build(ThermalOptions, cfg, "thermal")
    sections = []
    for ring in ("rotating", "stationary"):
        # the density is the ring as a body in the dynamics (`ring_body`), not its heat
        values = {key: value for key, value in cfg["rings"][ring].items() if key != "density"}
        sections.append(_construct(RingSection, values,
                                   {key: ("rings", ring, key) for key in values}))
    face = cfg["face"]
    for ring, section in zip(("rotating", "stationary"), sections):
        if section.inner_radius > face["inner_radius"]:
            raise ConfigError(f"rings.{ring}.inner_radius", section.inner_radius,
                              f"the ring must cover the contact strip: its bore is outside "
                              f"face.inner_radius = {face['inner_radius']!r} m")
        if section.outer_radius < face["outer_radius"]:
            raise ConfigError(f"rings.{ring}.outer_radius", section.outer_radius,
                              f"the ring must cover the contact strip: its outer radius is "
                              f"inside face.outer_radius = {face['outer_radius']!r} m")
    return ThermalInputs(viscosity_law(cfg), liquid, options, *sections)


def rings_model(cfg: dict) -> RingsModel:
    """The two rings around the config's contact strip (``fem.rings.RingsModel``), cooled on
    the side the sealed liquid wets: the higher of the two pressures (pressure.inner above
    pressure.outer: a seal pressurised at its bore)."""
    inputs = thermal_inputs(cfg)
    face, pressure = cfg["face"], cfg["pressure"]
    wetted = "inner" if pressure["inner"] > pressure["outer"] else "outer"
    return _rings(face["inner_radius"], face["outer_radius"], inputs.rotating, inputs.stationary,
                  wetted)


@functools.lru_cache(maxsize=4)
def _rings(inner_radius, outer_radius, rotating, stationary, wetted) -> RingsModel:
    # meshed once per job for all its speeds (sections are frozen, hence hashable)
    return RingsModel(inner_radius, outer_radius, rotating, stationary, wetted=wetted)


def contact_inputs(cfg: dict) -> HertzContact | AsperityContact:
    """The contact of contact.model, from its keys of the contact section."""
    if cfg["contact"]["model"] == "hertz_series":
        return _build(HertzContact, cfg, "contact", ("model", *_field_names(AsperityContact)))
    return _build(AsperityContact, cfg, "contact", ("model", *_field_names(HertzContact)))


def film_inputs(cfg: dict) -> FilmInputs:
    """Face, fluid, boundary pressures, mesh options, contact, closing force and gap mode."""
    face = dataclasses.replace(_build(FaceGeometry, cfg, "face"),
                               roughness=_build(Roughness, cfg, "roughness"))
    fluid = fluid_inputs(cfg)
    pressures = _build(BoundaryPressures, cfg, "pressure")
    try:
        check_cavitation_bound(fluid, pressures)
    except ValueError as error:
        raise ConfigError("fluid.cavitation_pressure", fluid.cavitation_pressure,
                          str(error)) from None
    closing = _build(ClosingForce, cfg, "closing")
    try:
        force = closing_force(closing, face, pressures)
    except ValueError as error:
        raise ConfigError("closing.spring_pressure", closing.spring_pressure, str(error)) from None
    return FilmInputs(face=face, fluid=fluid, pressures=pressures,
                      mesh=_build(MeshOptions, cfg, "mesh", ("file",)),
                      contact=contact_inputs(cfg), closing=closing, closing_force=force,
                      operating_gap=cfg["operating"]["gap"],
                      impedance=(_build(ImpedanceOptions, cfg, "impedance", ("enabled",))
                                 if cfg["impedance"]["enabled"] else None))


def mesh_file(cfg: dict) -> str | None:
    """Path of the external annulus mesh (`mesh.file`), or None for the generated mesh."""
    return cfg["mesh"].get("file")


def shaft_inputs(cfg: dict) -> ShaftParameters:
    """The shaft of a config (m, Pa)."""
    return _build(ShaftParameters, cfg, "shaft")


def loads(cfg: dict) -> tuple[Load, ...]:
    """The loads of `dynamics.loads`, or the paper's Table 2 loads when the key is absent; a
    load's reference_speed_rpm is `Load.reference_speed` in rad/s."""
    declared = cfg["dynamics"].get("loads")
    if declared is None:
        return default_loads()
    built = []
    for index, item in enumerate(declared):
        paths = {key: ("dynamics", "loads", index, key) for key in item}
        values = dict(item)
        if "reference_speed_rpm" in item:
            paths["reference_speed"] = paths.pop("reference_speed_rpm")
            values["reference_speed"] = speed_rad_s(values.pop("reference_speed_rpm"))
        built.append(_construct(Load, values, paths))
    return tuple(built)


def seal_parameters(cfg: dict) -> SealParameters:
    """SealParameters from `dynamics.parameters` (unset fields: the paper's Table 4 reading,
    `dynamics.paper_parameters`), `dynamics.preset` and `dynamics.damping_ratio`."""
    dynamics = cfg["dynamics"]
    for key in ("preset", "damping_ratio"):
        if key in dynamics["parameters"]:
            raise ConfigError(f"dynamics.parameters.{key}", dynamics["parameters"][key],
                              f"belongs one level up, as dynamics.{key}")
    values = {**dataclasses.asdict(paper_parameters()), **dynamics["parameters"]}
    values.update(preset=dynamics["preset"], damping_ratio=dynamics["damping_ratio"])
    paths = {name: ("dynamics", "parameters", name) for name in values}
    paths.update(preset=("dynamics", "preset"), damping_ratio=("dynamics", "damping_ratio"))
    return _construct(SealParameters, values, paths)


def ring_body(cfg: dict, ring: str) -> RingBody:
    """The ring `ring` (rotating | stationary) as a rigid body: its section and density
    (rings.<ring>)."""
    names = _field_names(RingBody)
    values = {name: cfg["rings"][ring][name] for name in names}
    return _construct(RingBody, values, {name: ("rings", ring, name) for name in names})


def tilt_parameters(cfg: dict, params: SealParameters) -> TiltParameters | None:
    """TiltParameters of `dynamics.model: tilt` from its keys (`dynamics.mount.*` as
    ``mount_*``, `dynamics.inertia_*`, `dynamics.mass_centre_offset_rotating`,
    `dynamics.shaft_slope`, `dynamics.runout`, `dynamics.initial_misalignment`) and the rings'
    bodies (`ring_body`), checked against the rings' masses with their seats in `params`
    (`dynamics.parameters.mass_*_ring`); None for the paper model."""
    if cfg["dynamics"].get("model", "paper") != "tilt":
        return None
    values, paths = section_fields(cfg, "dynamics")
    names = [name for name in _field_names(TiltParameters) if name in values]
    tilt = _construct(TiltParameters,
                      {**{name: values[name] for name in names},
                       "rotating_ring": ring_body(cfg, "rotating"),
                       "stationary_ring": ring_body(cfg, "stationary")},
                      {**{name: paths[name] for name in names},
                       "rotating_ring": ("rings", "rotating"),
                       "stationary_ring": ("rings", "stationary")})
    try:
        tilt.check_masses(params)
    except ValueError as error:
        raise ConfigError(f"dynamics.parameters.{error.parameter}",
                          getattr(params, error.parameter), str(error)) from None
    return tilt


def dynamics_inputs(cfg: dict) -> DynamicsInputs:
    """Seal parameters, loads (with the tilt model's runout and misalignment), duration (s),
    sample rate (Hz), film overrides and, for the tilt model, its parameters and the face's
    radii of a config."""
    dynamics = cfg["dynamics"]
    parameters = seal_parameters(cfg)
    tilt = tilt_parameters(cfg, parameters)
    return DynamicsInputs(
        parameters=parameters,
        loads=loads(cfg) + (() if tilt is None else tilt_loads(tilt)),
        duration=float(dynamics["duration"]),
        sample_rate=float(dynamics["sample_rate"]),
        overrides=FilmOverrides(**{name: dynamics[name] for name in _field_names(FilmOverrides)}),
        tilt=tilt,
        face_radii=None if tilt is None else (float(cfg["face"]["inner_radius"]),
                                              float(cfg["face"]["outer_radius"])),
    )
