# Configuration check and the file names shared by the stages.
#
# The check runs while Snakemake parses the workflow, so a bad config stops the run before any job,
# folder or log exists. Its message names the key and the value; sys.exit prints only that message
# (an exception would make Snakemake print a traceback of the Snakefile).

import functools
import hashlib
import importlib.machinery
import os
import sys

from snakemake.exceptions import WorkflowError

from sealio.config import validate_config
from sealio.inputs import mesh_file
from sealio.params import dynamics_params, film_params, mesh_params, shaft_params, study_params
from sealio.speeds import speed_label
from sealio.sweep import map_batches, study_variants, sweep_axes
from sealio.reference import key_units

CONFIG_SCHEMA = str(Path(workflow.basedir) / "workflow" / "schemas" / "config.schema.yaml")


def checked_config(raw):
    """The validated config (numbers coerced, schema defaults filled in), or exit with the reason.

    One checker for the schema and the physics (sealio.config.validate_config), so that every
    message has one format: "config key <a.b> = <value>: <what is wrong>".
    """
    try:
        return validate_config(raw, CONFIG_SCHEMA)
    except ValueError as error:
        sys.exit(f"Invalid configuration: {error}")


def job_package_folder(package):
    """The folder a job process imports `package` from. Snakemake puts the workflow's folder on
    this process's sys.path (and has imported the packages from it), but a job's script sees the
    installed package: look it up as the job will, without the workflow folder and without
    what is already imported."""
    here = {Path(workflow.basedir).resolve(), Path.cwd().resolve()}
    search = [entry for entry in sys.path if Path(entry or ".").resolve() not in here]
    for finder in sys.meta_path:
        if finder is importlib.machinery.PathFinder:
            spec = finder.find_spec(package, search)
        elif hasattr(finder, "find_spec"):
            spec = finder.find_spec(package, None)
        else:
            continue
        if spec is not None and spec.origin:
            return Path(spec.origin).parent
    raise WorkflowError(f"package {package} is not installed: pip install -e . in {workflow.basedir}")


@functools.cache
def package_digest(package):
    """A digest of the installed source of `package` (each package read once per run)."""
    folder = job_package_folder(package)
    digest = hashlib.sha256()
    for path in sorted(folder.rglob("*.py")):
        digest.update(path.relative_to(folder).as_posix().encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()


def code_version(*packages):
    """A digest of the installed source of `packages`: passed to the rules as a param, so that a
    job reruns when the code it calls changes, wherever the packages are installed."""
    return hashlib.sha256("".join(map(package_digest, packages)).encode()).hexdigest()[:16]


# Every job is single-threaded (threads: 1). A BLAS that starts a thread per core in each job
# would put four threads on two cores when two jobs run side by side: one each (a user's own
# setting wins).
for variable in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(variable, "1")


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
# the film's ParaView files by format (paraview.formats): the XDMF keeps its heavy data in the .h5
PARAVIEW_FILES = {"vtu": {"vtu": f"{STUDY}/paraview/{{rpm}}rpm.vtu"},
                  "xdmf": {"xdmf": f"{STUDY}/paraview/{{rpm}}rpm.xdmf",
                           "xdmf_data": f"{STUDY}/paraview/{{rpm}}rpm.h5"}}
PARAVIEW = {name: path for kind in config["paraview"]["formats"]
            for name, path in PARAVIEW_FILES[kind].items()}
PARAVIEW_RINGS = f"{STUDY}/paraview/rings_{{rpm}}rpm.vtu"
SHAFT_FILE = f"{STUDY}/shaft.h5"
DYNAMICS_FILE = f"{STUDY}/dynamics/{{rpm}}rpm.h5"
STUDY_FILE = f"{STUDY}/study.h5"
SUMMARY_TABLE = f"{STUDY}/summary.md"
FIGURES = f"{STUDY}/figures"

# the code each stage runs (its rules' `code` param): fem and/or dynamics, and sealio for the files
FILM_CODE = code_version("fem", "sealio")
DYNAMICS_CODE = code_version("dynamics", "sealio")
ALL_CODE = code_version("fem", "dynamics", "sealio")

# The map: the sorted map speeds cut into batches of map.batch, one job per batch and film; the
# study's own config ("base") first, then every combination of the sweep. Combinations that
# differ only outside the film (a dynamics key) share one film and its map files.
MAP_BATCHES = map_batches(config)

# Job order when more jobs are ready than cores. First the detailed speeds' chain (mesh -> film ->
# dynamics, and the shaft): the longest path to the study. Then the map batches from the lowest
# speeds up: the slowest batch is the first (mixed lubrication near rest: contact and more
# balance iterations), and started first it does not end the run alone. The study and its
# figures as soon as they can run; the per-speed figures, on no path to anything, fill the gaps.
DETAILED_PRIORITY = len(MAP_BATCHES) + 1
STUDY_PRIORITY = 1


def map_batch_priority(wildcards):
    return len(MAP_BATCHES) - int(wildcards.batch)


VARIANTS = study_variants(config)
FILMS = {variant["film"]: film_params(variant["config"]) for variant in VARIANTS}
SWEEP_AXES = [(key, name, values, key_units(CONFIG_SCHEMA, key))
              for key, name, values in sweep_axes(config)]
MAP_FILE = f"{STUDY}/map/{{film}}/batch{{batch}}.h5"


def map_files(film):
    """The map files of one film, batch by batch."""
    return [MAP_FILE.format(film=film, batch=batch) for batch in range(len(MAP_BATCHES))]


wildcard_constraints:
    rpm=r"\d+",
    film=r"film-[0-9a-f]{10}",
    batch=r"\d+",
