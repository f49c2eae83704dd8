"""Snakemake job `summary`: the per-speed summary table of study.h5 as Markdown -> summary.md."""

from sealio.browse import summary_table

from job_log import job_logger, stage
from sealio.atomic import staged_outputs

log = job_logger(snakemake)
with stage(log, f"summary table {snakemake.output.table}"), \
        staged_outputs(snakemake.output.table) as (table,):
    table.write_text(summary_table(snakemake.input.study, style="markdown"))
