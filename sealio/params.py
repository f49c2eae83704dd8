"""The config subset each stage reads: the workflow passes them as Snakemake ``params`` (a change
reruns exactly the jobs that read it) and the writers record them as provenance."""

from __future__ import annotations

import copy

from sealio.inputs import fluid_inputs

#: The config sections a film reads.
FILM_SECTIONS = ("face", "roughness", "fluid", "pressure", "contact", "mesh", "operating",
                 "closing", "thermal", "rings", "impedance")


def film_params(cfg: dict) -> dict:
    """The keys a film job reads: face, fluid, pressure, contact, mesh, operating, closing,
    thermal, rings (without their densities: the rings' heat and thermal coning do not weigh
    them)."""
    params = copy.deepcopy({key: cfg[key] for key in FILM_SECTIONS})
    for ring in params.get("rings", {}).values():
        ring.pop("density", None)
    return params


def mesh_params(cfg: dict) -> dict:
    """The keys the face mesh reads: the annulus radii, the mesh options (or mesh.file), and
    whether the film is mass conserving (it has its own grid)."""
    face = cfg["face"]
    return copy.deepcopy(
        {"face": {"inner_radius": face["inner_radius"], "outer_radius": face["outer_radius"]},
         "mesh": cfg["mesh"], "mass_conserving": fluid_inputs(cfg).mass_conserving}
    )


def shaft_params(cfg: dict) -> dict:
    """The keys the shaft stiffness reads: shaft."""
    return copy.deepcopy({"shaft": cfg["shaft"]})


#: The ring keys the tilt model's bodies read (`sealio.inputs.ring_body`).
_RING_BODY_KEYS = ("inner_radius", "outer_radius", "length", "density")


def _tilt_face(cfg: dict) -> dict:
    """The face radii the tilt model's element reads (its contact's angular stiffness) and the
    rings' sections and densities (their bodies); nothing for the paper model, whose dynamics
    no face or ring key changes."""
    if cfg["dynamics"].get("model", "paper") != "tilt":
        return {}
    return {"face": {key: cfg["face"][key] for key in ("inner_radius", "outer_radius")},
            "rings": {ring: {key: cfg["rings"][ring][key] for key in _RING_BODY_KEYS}
                      for ring in ("rotating", "stationary")}}


def dynamics_params(cfg: dict) -> dict:
    """The keys a dynamics job reads: shaft and dynamics, without the study-level campbell (and
    the face radii and the rings' bodies for the tilt model)."""
    dynamics = {key: value for key, value in cfg["dynamics"].items() if key != "campbell"}
    return copy.deepcopy({"shaft": cfg["shaft"], "dynamics": dynamics, **_tilt_face(cfg)})


def study_params(cfg: dict) -> dict:
    """The keys the study job reads: the study, its speeds, the map, the sweep, the dynamics and
    the shaft (it builds the map's models; the face radii and ring bodies for the tilt model)."""
    return copy.deepcopy({**{key: cfg[key] for key in
                             ("study", "speeds_rpm", "map", "sweep", "dynamics", "shaft")},
                          **_tilt_face(cfg)})
