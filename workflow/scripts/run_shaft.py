"""Snakemake job `shaft`: the shaft's lateral stiffness at the two ring positions -> shaft.h5.

Beside each other: the flexibility and stiffness by superposition of point-load deflections
(`dynamics.shaft_flexibility`, `shaft_stiffness`), the same from the independent Hermite beam
finite-element model (`dynamics.beam_fe_flexibility`), the paper's printed matrix and the
comparison with it (`dynamics.shaft.paper_comparison`), and the condensed stiffness of the shaft
coordinate y3/z3, and the 3x3 stiffness with the slope at the rotating ring that the tilt
model's seat sits on; written by `sealio.shaft_file`.
"""

from dynamics.shaft import (beam_fe_flexibility, condensed_stiffness, paper_comparison,
                            shaft_flexibility, shaft_stiffness, shaft_stiffness_with_slope)
from sealio import shaft_file
from sealio.inputs import shaft_inputs

from job_log import job_logger, stage

BEAM_ELEMENTS = 30  # the Hermite beam is exact for point loads at nodes: a few elements suffice

log = job_logger(snakemake)
shaft = shaft_inputs(snakemake.params.shaft)

with stage(log, "superposition, beam finite elements, paper comparison"):
    flexibility = shaft_flexibility(shaft)
    stiffness = shaft_stiffness(shaft)
    beam_flexibility = beam_fe_flexibility(shaft, BEAM_ELEMENTS)
    comparison = paper_comparison(shaft)
log.info("stiffness %s N/m; beam FE vs superposition: %.2e relative", stiffness.tolist(),
         abs(beam_flexibility - flexibility).max() / abs(flexibility).max())

with stage(log, f"write {snakemake.output.shaft}"):
    shaft_file.write(snakemake.output.shaft, shaft, flexibility, stiffness, beam_flexibility,
                     BEAM_ELEMENTS, comparison, condensed_stiffness(stiffness),
                     shaft_stiffness_with_slope(shaft), snakemake.params.shaft,
                     source=snakemake.scriptdir)
