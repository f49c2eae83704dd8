"""Snakemake job `study`: tables over the speeds, the map and the sweep -> study.h5.

For the study's config and every sweep combination: the map files of its film joined
(`sealio.map_file.read`), its models built from them with the shaft stiffness, modes tracked over
the map speeds with their stability and the steady harmonic response (`sealio.stages
.map_dynamics`); then `sealio.study_file.write` with the per-speed files' tables and links.
"""

import numpy as np

from sealio import map_file, shaft_file, study_file
from sealio.stages import map_dynamics
from sealio.study_file import SweepAxis

from job_log import job_logger, stage

log = job_logger(snakemake)
params = snakemake.params
shaft_stiffness = shaft_file.model_stiffness(snakemake.input.shaft)  # N/m (with the slope)

maps = {}
with stage(log, f"modes, stability and harmonic response of {len(params.variants)} map(s)"):
    for variant in params.variants:
        speeds, operating, films = map_file.read(variant["maps"])
        maps[tuple(variant["index"])] = map_dynamics(variant["config"], speeds, films, operating,
                                                     shaft_stiffness)
base = maps.pop(())
for line in base.campbell.stability_messages():
    if not line.startswith("stable"):
        log.warning("%s", line)
log.info("map: %d speeds, %d sweep combinations; lowest log decrement %.3g",
         len(base.speeds_rpm), len(maps), np.nanmin(base.lowest_log_decrement, initial=np.inf))

sweep = None
if params.sweep_axes:
    sweep = ([SweepAxis(*axis) for axis in params.sweep_axes], maps)

with stage(log, f"write {snakemake.output.study}"):
    study_file.write(snakemake.output.study, params.speeds_rpm, list(snakemake.input.film),
                     list(snakemake.input.dynamics), base, params.study, sweep=sweep,
                     source=snakemake.scriptdir)
