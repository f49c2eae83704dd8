"""Snakemake job `campbell_figure`: the Campbell diagram of the study (sealio.figures)."""

from sealio import figures

from job_log import job_logger, stage
from sealio.atomic import staged_outputs

log = job_logger(snakemake)
with stage(log, f"Campbell diagram {snakemake.output.figure}"), \
        staged_outputs(snakemake.output.figure) as (png,):
    figures.save(figures.campbell_diagram(snakemake.input.study), png)
