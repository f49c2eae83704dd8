"""Snakemake job `shaft`: the shaft's lateral stiffness at the two ring positions -> shaft.h5.

Beside each other: the flexibility and stiffness by superposition of point-load deflections
(`dynamics.shaft_flexibility`, `shaft_stiffness`), the same from the independent Hermite beam
finite-element model (`dynamics.beam_fe_flexibility`), the paper's printed matrix and the
comparison with it (`dynamics.shaft.paper_comparison`), and the condensed stiffness of the shaft
coordinate y3/z3 that the dynamics model uses.
"""

import numpy as np
from dynamics.shaft import (beam_fe_flexibility, condensed_stiffness, paper_comparison,
                            shaft_flexibility, shaft_stiffness)
from sealio.config import shaft_inputs
from sealio.hdf5 import atomic_h5, provenance, write_array, write_scale

from job_log import job_logger, stage

BEAM_ELEMENTS = 30  # the Hermite beam is exact for point loads at nodes: a few elements suffice

log = job_logger(snakemake)
shaft = shaft_inputs(snakemake.params.shaft)

with stage(log, "superposition, beam finite elements, paper comparison"):
    flexibility = shaft_flexibility(shaft)
    stiffness = shaft_stiffness(shaft)
    beam_flexibility = beam_fe_flexibility(shaft, BEAM_ELEMENTS)
    comparison = paper_comparison(shaft)
difference = np.abs(beam_flexibility - flexibility).max() / np.abs(flexibility).max()
log.info("stiffness %s N/m; beam FE vs superposition: %.2e relative", stiffness.tolist(), difference)

MATRIX = ("ring", "ring_j")
with stage(log, f"write {snakemake.output.shaft}"), atomic_h5(snakemake.output.shaft) as file:
    file.attrs.update(provenance(snakemake.params.shaft))
    for dim in MATRIX:
        write_scale(file, dim, ["stationary", "rotating"], "-",
                    "ring position on the shaft: stationary ring (L1), rotating ring (L1 + L2)")
    write_array(file, "position", shaft.ring_positions, "m",
                "distance of the ring from the left support", dims=("ring",))
    write_array(file, "flexibility", flexibility, "m/N",
                "lateral flexibility, superposition of point-load deflections (eq. 7)", dims=MATRIX)
    write_array(file, "stiffness", stiffness, "N/m",
                "lateral stiffness, inverse of the flexibility (eq. 8)", dims=MATRIX)
    write_array(file, "flexibility_beam_fe", beam_flexibility, "m/N",
                f"lateral flexibility from {BEAM_ELEMENTS} Hermite beam elements (independent check)",
                dims=MATRIX)
    write_array(file, "beam_fe_difference", difference, "1",
                "max |beam FE - superposition| / max |superposition| of the flexibility")
    write_array(file, "paper_stiffness", comparison.paper, "N/m",
                "the paper's printed stiffness matrix (negative diagonal: no stable beam)", dims=MATRIX)
    write_array(file, "condensed_stiffness", condensed_stiffness(stiffness), "N/m",
                "stiffness of the shaft coordinate y3/z3: deflection at the rotating ring, "
                "stationary-ring point force-free (1/delta22)")
    write_array(file, "sign_flip_youngs_modulus", comparison.sign_flip_youngs_modulus, "Pa",
                "E bringing our matrix closest to minus the paper's (least squares)")
    write_array(file, "sign_flip_residual", comparison.sign_flip_residual, "1",
                "relative misfit left at that E (0: the paper's matrix reproduced)")
    write_array(file, "reproducing_position", np.array(comparison.reproducing_positions), "m",
                "load points at which minus the paper's matrix is a simply supported beam's stiffness",
                dims=("ring",))
    write_array(file, "reproducing_youngs_modulus", comparison.reproducing_youngs_modulus, "Pa",
                "E that those load points need with this diameter")
