"""Assembly of the seal model of one speed: M, C, K of the structure from the parameters and
the shaft's bending matrix, and the film element of that speed.

* the coordinates of the model (`dynamics.coordinates.MODELS`): ``paper`` (11) or, with
  `TiltParameters`, ``tilt`` (15: the rings' tilts ay1, az1, ay2, az2);
* K from the declared spring network of `params.preset` and the shaft reading `shaft_model`
  (`dynamics.network`; the shaft's stations without mass -- its deflection at the stationary
  ring, its slope at the rotating ring -- condensed out exactly), plus the tilt mounts, the
  rotating ring's on the shaft's slope (`TiltParameters.shaft_slope`), and the circulatory
  Omega D_r of its dashpot turning with the shaft;
* M from the declared inertias (`dynamics.network.seal_inertias`): diagonal, except that the
  rotating ring's mass centre behind its face couples its tilt and radial motion
  (`dynamics.network.ring_offsets`);
* C = the modal damping that tops up each undamped mode of the conservative model (the film
  element at its static stiffness, symmetric part) to the ratio zeta where the dashpots and
  the film leave it short (`modal_damping`); plus, with tilt, the mount dashpots and the
  rotating ring's gyroscopic I_p Omega at `speed`;
* the film (k_e, c_e, the contact, W0; with tilt its 3x3 matrices) is the model's
  `FilmElement`, not part of M, C, K.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dynamics.coordinates import DOF, model_dof
from dynamics.film import FilmElement
from dynamics.modes import Modes, natural_modes, undamped_modes
from dynamics.network import (SHAFT_MODELS, circulatory_stiffness, damping_matrix,
                              mass_matrix as assemble_mass, project, ring_offsets, seal_inertias,
                              seal_springs, station_map, stiffness_matrix, tilt_network)
from dynamics.parameters import SealParameters, TiltParameters
from dynamics.quantities import Quantities, quantity
from dynamics.system import LinearModel
from dynamics.validation import ParameterError, finite


def mass_matrix(params: SealParameters, tilt: TiltParameters | None = None) -> np.ndarray:
    """M (kg, kg m^2) over the model's coordinates (`DOF`: diagonal; the tilt model's: with the
    rotating ring's mass centre behind its face, `dynamics.network.ring_offsets`)."""
    if tilt is None:
        return assemble_mass(DOF, seal_inertias(params))
    return assemble_mass(model_dof("tilt"), seal_inertias(params, tilt), ring_offsets(tilt))


def modal_damping(M: np.ndarray, K: np.ndarray, damping_ratio: float,
                  explicit=None) -> np.ndarray:
    """C (N s/m) that brings every undamped mode of (M, K) to the damping ratio `damping_ratio`
    (1) where the explicit damping leaves it short: ``explicit`` (None: none) holds the ratio
    each mode already has from the dashpots and the film (`explicit_ratios`), and mode k,
    mass-normalised, gets 2 omega_k min(zeta, max(0, zeta - zeta_k)): assumed damping is added
    where nothing else damps, not on top of a film or a dashpot, continuously (a dashpot that
    fades lets it back in), and never more than zeta (it does not hide a growing mode more)."""
    omega, shapes = undamped_modes(M, K)
    added = np.full(omega.shape, damping_ratio)
    if explicit is not None:
        explicit = np.asarray(explicit, dtype=float)
        # a ratio the modes cannot give (a rigid body, a root lost to round-off) counts as none
        explicit = np.where(np.isfinite(explicit), explicit, 0.0)
        added = np.clip(damping_ratio - explicit, 0.0, damping_ratio)
    left = M @ shapes
    return left @ np.diag(2.0 * added * omega) @ left.T


def explicit_ratios(modes: Modes) -> np.ndarray:
    """The damping ratio of each structural mode of a model's `modes` (``natural_modes`` of its
    dashpots and film element, no assumed damping), in the order of the undamped modes: from
    the damped modes themselves, not from a projection on the undamped shapes, which a heavily
    damped film misleads (its x1-x2 motion locks, and the mode it leaves moves undamped)."""
    return np.asarray(modes.damping_ratio)[~np.asarray(modes.internal_pole)]


def build_model(params: SealParameters, shaft_stiffness, film: FilmElement | None,
                shaft_model: str = "two_station", tilt: TiltParameters | None = None,
                speed: float = 0.0, explicit: Modes | None = None) -> LinearModel:
    """The `LinearModel` of one speed.

    params -- `SealParameters` (masses, springs, preset, modal damping ratio);
    shaft_stiffness -- 2x2 lateral bending stiffness (N/m) at the (stationary, rotating) ring
    stations, e.g. `dynamics.shaft.shaft_stiffness(shaft)`;
    film -- the `dynamics.film.FilmElement` of this speed (None: the structure alone);
    shaft_model -- ``"two_station"`` (default: k_ey2 at the stationary-ring station) or
    ``"rotating_station"`` (the earlier one-station reading), see `dynamics.network`;
    tilt -- `TiltParameters` for the tilt model (None: the paper's 11 coordinates);
    speed -- shaft speed (rad/s) of the gyroscopic coupling (tilt model only);
    explicit -- the modes of this model without the modal damping, where in hand (the modal
    damping tops up what they leave, `modal_damping`; None: solved here).
    """
    if not isinstance(params, SealParameters):
        raise ParameterError(f"params must be a SealParameters, got {type(params).__name__}",
                             "params", params)
    if film is not None and not isinstance(film, FilmElement):
        raise ParameterError(f"film must be a FilmElement or None, got {type(film).__name__}",
                             "film", film)
    if tilt is not None and not isinstance(tilt, TiltParameters):
        raise ParameterError(f"tilt must be a TiltParameters or None, got {type(tilt).__name__}",
                             "tilt", tilt)
    speed = finite("speed", speed)
    dof = DOF if tilt is None else model_dof("tilt")
    springs = seal_springs(params, shaft_stiffness, shaft_model)
    dashpots = gyroscopes = ()
    if tilt is not None:
        if tilt.shaft_slope and np.shape(shaft_stiffness) != (3, 3):
            raise ParameterError("the rotating ring's seat on the shaft's slope (shaft_slope) "
                                 "needs the 3x3 shaft_stiffness with the slope "
                                 "(dynamics.shaft.shaft_stiffness_with_slope), got shape "
                                 f"{np.shape(shaft_stiffness)}", "shaft_stiffness",
                                 shaft_stiffness)
        mounts, dashpots, gyroscopes = tilt_network(params, tilt)
        springs = springs + mounts
    M = mass_matrix(params, tilt)
    # the shaft's massless stations follow the model's coordinates statically; a dashpot on
    # one is seen through them too (its own moment on the shaft's slope is left out)
    full, P = station_map(dof, springs)
    K = project(P, stiffness_matrix(full, springs))
    K = (K + K.T) / 2 + project(P, circulatory_stiffness(full, dashpots, speed))
    C = project(P, damping_matrix(full, dashpots, gyroscopes, speed))
    if params.damping_ratio > 0.0:
        structure = LinearModel(dof=dof, M=M, C=C, K=K, film=film, springs=springs)
        if explicit is None:
            explicit = natural_modes(structure)
        C = C + modal_damping(M, structure.conservative_stiffness, params.damping_ratio,
                              explicit_ratios(explicit))
    return LinearModel(dof=dof, M=M, C=C, K=K, film=film, springs=springs)


@dataclass(frozen=True, eq=False)
class StationComparison(Quantities):
    """The two shaft readings side by side (`shaft_station_comparison`)."""

    reading: tuple[str, ...] = quantity("-", "shaft reading: two_station (k_ey2 at the "
                                        "stationary-ring station) or rotating_station (earlier: "
                                        "k_ey2 at y3, shaft 1/delta22)", ("reading",))
    radial_frequency: np.ndarray = quantity("Hz", "undamped natural frequencies of the radial "
                                            "(y) modes, ascending", ("reading", "radial_mode"))
    radial_dominant_dof: np.ndarray = quantity("-", "dominant coordinate of each radial mode",
                                               ("reading", "radial_mode"))
    static_y3: np.ndarray = quantity("m", "static shaft deflection y3 under F2 alone on y3",
                                     ("reading",))
    static_y1: np.ndarray = quantity("m", "static stationary-ring deflection y1 under F2",
                                     ("reading",))
    static_y2: np.ndarray = quantity("m", "static rotating-ring deflection y2 under F2",
                                     ("reading",))
    force: float = quantity("N", "the static load F2 on y3")

    def to_table(self) -> list[dict]:
        """One row per reading: the radial frequencies (Hz) and the static deflections (m)."""
        return [{"reading": name,
                 **{f"radial_mode_{k + 1}_hz": float(f)
                    for k, f in enumerate(self.radial_frequency[r])},
                 "static_y3_m": float(self.static_y3[r]), "static_y1_m": float(self.static_y1[r]),
                 "static_y2_m": float(self.static_y2[r])} for r, name in enumerate(self.reading)]


def shaft_station_comparison(params: SealParameters, shaft_stiffness,
                             force: float = 191.6) -> StationComparison:
    """The radial natural frequencies and the static deflections under F2 (`force` N on y3) of
    both shaft readings (`SHAFT_MODELS`), with `params` (preset, masses, springs); the film does
    not act radially, so none is needed."""
    frequencies, dominant, y3, y1, y2 = [], [], [], [], []
    radial = [DOF.index(name) for name in ("y1", "y2", "y3")]
    for reading in SHAFT_MODELS:
        model = build_model(params, shaft_stiffness, None, shaft_model=reading)
        omega, shapes = undamped_modes(model.M[np.ix_(radial, radial)],
                                       model.K[np.ix_(radial, radial)])
        energy = shapes * (model.M[np.ix_(radial, radial)] @ shapes)
        frequencies.append(omega / (2 * np.pi))
        dominant.append([DOF[radial[i]] for i in np.argmax(energy, axis=0)])
        load = np.zeros(len(DOF))
        load[DOF.index("y3")] = force
        static = np.linalg.solve(model.K, load)
        y3.append(static[DOF.index("y3")])
        y1.append(static[DOF.index("y1")])
        y2.append(static[DOF.index("y2")])
    return StationComparison(reading=SHAFT_MODELS, radial_frequency=np.array(frequencies),
                             radial_dominant_dof=np.array(dominant), static_y3=np.array(y3),
                             static_y1=np.array(y1), static_y2=np.array(y2), force=float(force))
