"""11-DOF ring-ring-shaft dynamics of the mechanical seal (SI units throughout).

Modules, in the order a model is made and used:

* `system` -- `DOF` and `LinearModel` (M, C, K of one speed), the contract between the parts;
* `parameters` -- `SealParameters` (masses, inertias, every stiffness) and the paper's Table 4
  reading `paper_parameters()`, with its two ambiguous values written down;
* `shaft` -- `ShaftParameters`, lateral bending flexibility/stiffness at the ring positions by
  superposition, the independent Hermite beam FE check, the paper's printed matrix beside ours;
* `torsion` -- the rotating ring's torsional stiffness from its geometry (G J_p / L);
* `network` -- `Spring`/`Dashpot` and the declared spring networks (presets "paper", "seated");
* `model` -- `build_model`: K from the network, M, C = film dashpot + modal damping;
* `loads` -- `Load` as data (amplitude, order, phase, speed scaling), `default_loads()`;
* `response` -- `simulate`: the exact time response of the LTI system, `TimeResponse`;
* `spectrum` -- `amplitude_spectrum`, `Spectrum`;
* `modes` -- `natural_modes`: undamped and damped modes, dominant coordinates;
* `campbell` -- `campbell`: natural frequencies against speed with excitation orders;
* `validation` -- the input checks shared by the dataclasses.

The package never imports `fem`: the film enters only as two numbers per speed (k_nx3, c_e).
"""

from dynamics.campbell import CampbellTable, campbell
from dynamics.loads import Load, default_loads
from dynamics.model import build_model
from dynamics.modes import Modes, natural_modes
from dynamics.network import Dashpot, Spring
from dynamics.parameters import TABLE_4, SealParameters, paper_parameters
from dynamics.response import TimeResponse, simulate
from dynamics.shaft import (PAPER_SHAFT_STIFFNESS, ShaftParameters, beam_fe_flexibility,
                            paper_comparison, paper_shaft, shaft_flexibility, shaft_stiffness)
from dynamics.spectrum import Spectrum, amplitude_spectrum
from dynamics.system import DOF, LinearModel
from dynamics.torsion import (PAPER_RING_TORSIONAL_STIFFNESS, RingGeometry, paper_ring,
                              ring_torsional_stiffness)

__all__ = [
    "DOF", "LinearModel",
    "SealParameters", "paper_parameters", "TABLE_4",
    "ShaftParameters", "paper_shaft", "shaft_flexibility", "shaft_stiffness",
    "beam_fe_flexibility", "PAPER_SHAFT_STIFFNESS", "paper_comparison",
    "RingGeometry", "paper_ring", "ring_torsional_stiffness", "PAPER_RING_TORSIONAL_STIFFNESS",
    "Spring", "Dashpot", "build_model",
    "Load", "default_loads", "simulate", "TimeResponse", "amplitude_spectrum", "Spectrum",
    "Modes", "natural_modes", "CampbellTable", "campbell",
]
