"""The seal pipeline: face mesh -> film per speed -> shaft -> dynamics per speed -> study -> figures.

Run the default study with `snakemake -j2`; another study with `snakemake -j2 --configfile my.yaml`
(merged over config/config.yaml). The stages and rerun rules are described in docs/workflow.md, the
config keys in docs/configuration.md, the result files in docs/results.md. The configuration is validated before any job runs (workflow/rules/common.smk).
"""

from pathlib import Path

from snakemake.utils import min_version

min_version("8.0")

# Resolved against the repository rather than the working directory, so that
# `snakemake --snakefile <repo>/Snakefile --directory <elsewhere>` still finds the default study.
configfile: str(Path(workflow.basedir) / "config" / "config.yaml")

report: "workflow/report/workflow.rst"

include: "workflow/rules/common.smk"
include: "workflow/rules/lock.smk"
include: "workflow/rules/mesh.smk"
include: "workflow/rules/film.smk"
include: "workflow/rules/map.smk"
include: "workflow/rules/shaft.smk"
include: "workflow/rules/dynamics.smk"
include: "workflow/rules/study.smk"
include: "workflow/rules/figures.smk"


rule all:
    input:
        study_file=STUDY_FILE,
        summary=SUMMARY_TABLE,
        figures=ALL_FIGURES,
        paraview=expand(list(PARAVIEW.values()), rpm=SPEEDS),
    default_target: True
