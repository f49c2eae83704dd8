"""Snakemake job `pressure_figure`: the film pressure map of one speed (sealio.figures)."""

from sealio import figures

from job_log import job_logger, stage
from sealio.atomic import staged_outputs

log = job_logger(snakemake)
with stage(log, f"pressure map {snakemake.output.figure}"), \
        staged_outputs(snakemake.output.figure) as (png,):
    figures.save(figures.pressure_map(snakemake.input.film), png)
