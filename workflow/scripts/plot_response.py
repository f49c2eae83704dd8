"""Snakemake job `response_figures`: time histories and opening-force spectrum of one speed."""

from sealio import figures

from job_log import job_logger, stage
from sealio.atomic import staged_outputs

log = job_logger(snakemake)
output = snakemake.output
with staged_outputs(output.response, output.spectrum) as (response, spectrum):
    with stage(log, f"time histories {output.response}"):
        figures.save(figures.response_histories(snakemake.input.dynamics), response)
    with stage(log, f"spectrum {output.spectrum}"):
        figures.save(figures.opening_force_spectrum(snakemake.input.dynamics), spectrum)
