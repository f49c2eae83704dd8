"""Ring-ring-shaft dynamics of the mechanical seal (SI units throughout): the paper's 11
coordinates, or 15 with the rings' tilts.

Modules, in the order a model is made and used:

* `coordinates` -- the coordinate table (name, body, direction, unit) and the models' lists;
* `system` -- `DOF` and `LinearModel` (M, C, K of the structure plus the film element), the
  contract between the parts;
* `film` -- `FilmElement`: the film with the face contact between the rings (axial, and with
  tilt its 3x3 force-and-moment matrices), in series (Zener, internal states) or in parallel,
  built from the film solver's numbers; its `Realization`, the one element interface;
* `parameters` -- `SealParameters` (masses, inertias, every stiffness) and the paper's Table 4
  reading `paper_parameters()`, with its two ambiguous values written down;
* `shaft` -- `ShaftParameters`, lateral bending flexibility/stiffness at the ring stations by
  superposition, the independent Hermite beam FE check, the paper's printed matrix beside ours;
* `torsion` -- the rotating ring's torsional stiffness from its geometry (G J_p / L);
* `network` -- `Spring`/`StiffnessBlock`/`Inertia`/`Dashpot`/`Gyroscope` and the declared
  networks (presets "paper", "seated"; both shaft stations, the stationary-ring one condensed
  exactly; the tilt mounts);
* `model` -- `build_model`: K from the network, M, modal C, the film element;
  `shaft_station_comparison`;
* `loads` -- `Load` as data (amplitude, order, phase, speed scaling), `default_loads()`, the
  runout `Runout` and `tilt_loads`;
* `response` -- `simulate`: the exact time response of the LTI system, `TimeResponse`;
* `spectrum` -- `amplitude_spectrum`, `Spectrum` (peaks above the local noise floor);
* `modes` -- `natural_modes`: state-space roots, damped frequency, damping ratio, log decrement,
  stability;
* `campbell` -- `campbell_from_modes`: modes tracked over speed (MAC), stability and
  near-resonance table;
* `stability` -- `stability_onset`: the onset speed by root bracketing between map speeds;
* `harmonic` -- `harmonic_response`: steady complex amplitudes over speed and load order;
* `figures` -- matplotlib figures of the results (imported on demand, never at package import);
* `quantities` -- `quantity`/`units_of`: units, description, dims declared once per field;
* `validation` -- `ParameterError` and the input checks shared by the dataclasses.

The package never imports `fem`: the film enters only as numbers per speed (k_e, c_e, the
contact stiffness, W0) in a `FilmElement`.
"""

from dynamics.campbell import CampbellTable, campbell_from_modes, track_modes
from dynamics.coordinates import MODELS, Coordinate, model_dof
from dynamics.film import FilmElement, film_element
from dynamics.harmonic import HarmonicResponse, harmonic_response, tilted_minimum_gap
from dynamics.loads import Load, Runout, default_loads, tilt_loads
from dynamics.model import StationComparison, build_model, shaft_station_comparison
from dynamics.modes import Modes, natural_modes
from dynamics.network import (Dashpot, Gyroscope, Inertia, OffsetMass, RotatingDashpot, Spring,
                              StiffnessBlock)
from dynamics.parameters import (TABLE_4, RingBody, SealParameters, TiltParameters,
                                 paper_parameters)
from dynamics.stability import StabilityOnset, stability_onset
from dynamics.quantities import quantity, units_of
from dynamics.response import (Envelope, ResponseSummary, TimeResponse, UnstableModelError,
                               coordinate_unit, simulate)
from dynamics.shaft import (PAPER_SHAFT_STIFFNESS, ShaftComparison, ShaftParameters,
                            beam_fe_flexibility, paper_comparison, paper_shaft, shaft_flexibility,
                            shaft_stiffness, shaft_stiffness_with_slope)
from dynamics.spectrum import Spectrum, amplitude_spectrum
from dynamics.system import DOF, LinearModel
from dynamics.torsion import (PAPER_RING_TORSIONAL_STIFFNESS, RingGeometry, paper_ring,
                              ring_torsional_stiffness)
from dynamics.validation import ParameterError

__all__ = [
    "DOF", "LinearModel", "coordinate_unit", "Coordinate", "MODELS", "model_dof",
    "FilmElement", "film_element",
    "SealParameters", "paper_parameters", "TABLE_4", "TiltParameters", "RingBody",
    "ShaftParameters", "paper_shaft", "shaft_flexibility", "shaft_stiffness",
    "shaft_stiffness_with_slope",
    "beam_fe_flexibility", "PAPER_SHAFT_STIFFNESS", "paper_comparison", "ShaftComparison",
    "RingGeometry", "paper_ring", "ring_torsional_stiffness", "PAPER_RING_TORSIONAL_STIFFNESS",
    "Spring", "StiffnessBlock", "Inertia", "OffsetMass", "Dashpot", "RotatingDashpot", "Gyroscope",
    "build_model",
    "shaft_station_comparison",
    "StationComparison",
    "Load", "Runout", "default_loads", "tilt_loads", "simulate", "TimeResponse", "ResponseSummary", "Envelope",
    "UnstableModelError",
    "amplitude_spectrum", "Spectrum",
    "Modes", "natural_modes", "CampbellTable", "campbell_from_modes", "track_modes",
    "HarmonicResponse", "harmonic_response", "tilted_minimum_gap",
    "StabilityOnset", "stability_onset",
    "quantity", "units_of", "ParameterError",
]
