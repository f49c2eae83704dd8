"""Snakemake job `study_figures`: the study-level figures and the summary table of study.h5."""

from sealio import figures
from sealio.browse import summary_table

from job_log import job_logger, stage
from sealio.atomic import staged_outputs

log = job_logger(snakemake)
output = snakemake.output
study = snakemake.input.study
drawn = [(figures.campbell_diagram, output.campbell), (figures.harmonic_bode, output.harmonic),
         (figures.operating_curve, output.operating), (figures.stribeck_curve, output.stribeck)]
if hasattr(output, "envelope"):
    drawn.append((figures.sweep_envelope, output.envelope))
with staged_outputs(*(path for _, path in drawn), output.table) as staged:
    for (draw, path), target in zip(drawn, staged):
        with stage(log, f"figure {path}"):
            figures.save(draw(study), target)
    with stage(log, f"summary table {output.table}"):
        staged[-1].write_text(summary_table(study, style="markdown"))
