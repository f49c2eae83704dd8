# Configuration check and the file names shared by the stages.
#
# The check runs while Snakemake parses the workflow, so a bad config stops the run before any job,
# folder or log exists. Its message names the key and the value; sys.exit prints only that message
# (an exception would make Snakemake print a traceback of the Snakefile).

import sys

import jsonschema
from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

from sealio.config import (
    coerce_numbers,
    dynamics_params,
    film_params,
    load_schema,
    mesh_params,
    shaft_params,
    speed_label,
    study_params,
    validate_config,
)

CONFIG_SCHEMA = str(Path(workflow.basedir) / "workflow" / "schemas" / "config.schema.yaml")


def schema_error_message(error):
    """'config key a.b: <what is wrong>' from the jsonschema error inside Snakemake's WorkflowError."""
    # Snakemake raises its WorkflowError while handling the jsonschema error: that is its context.
    cause = error.__context__
    if not isinstance(cause, jsonschema.ValidationError):
        return str(error)
    key = ".".join(str(part) for part in cause.absolute_path) or "(top level)"
    return f"config key {key}: {cause.message}"


def checked_config(raw):
    """The validated config (numbers coerced, schema defaults filled in), or exit with the reason."""
    try:
        # YAML 1.1 reads 1e-6 as text: coerce first, or the schema would reject it as a string.
        coerced = coerce_numbers(raw, load_schema(CONFIG_SCHEMA))
        validate(coerced, CONFIG_SCHEMA)
        return validate_config(coerced, CONFIG_SCHEMA)
    except WorkflowError as error:
        sys.exit(f"Invalid configuration: {schema_error_message(error)}")
    except ValueError as error:
        sys.exit(f"Invalid configuration: {error}")


# Keep Snakemake's config object (other parts of Snakemake hold it) and replace its content.
_validated = checked_config(config)
config.clear()
config.update(_validated)

# the speeds as they appear in file names (1200 -> results/<study>/film/1200rpm.h5)
SPEEDS = [speed_label(speed) for speed in config["speeds_rpm"]]
STUDY = f"results/{config['study']}"
LOGS = f"{STUDY}/logs"
BENCHMARKS = f"{STUDY}/benchmarks"

MESH_FILE = f"{STUDY}/mesh/face.vtu"
FILM_FILE = f"{STUDY}/film/{{rpm}}rpm.h5"
PARAVIEW_VTU = f"{STUDY}/paraview/{{rpm}}rpm.vtu"
PARAVIEW_XDMF = f"{STUDY}/paraview/{{rpm}}rpm.xdmf"
PARAVIEW_XDMF_DATA = f"{STUDY}/paraview/{{rpm}}rpm.h5"
SHAFT_FILE = f"{STUDY}/shaft.h5"
DYNAMICS_FILE = f"{STUDY}/dynamics/{{rpm}}rpm.h5"
STUDY_FILE = f"{STUDY}/study.h5"
SUMMARY_TABLE = f"{STUDY}/summary.md"
FIGURES = f"{STUDY}/figures"

wildcard_constraints:
    rpm=r"\d+",
