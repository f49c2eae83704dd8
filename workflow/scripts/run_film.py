"""Snakemake job `film`: the film at one speed -> film/<n>rpm.h5 and its ParaView fields.

Reads the study's face mesh back (`fem.export.read_mesh`) so that every speed solves on the same
nodes, finds the gap from the force balance or takes the imposed one (`fem.FilmModel`), and
writes the result (`sealio.film_file.write`, atomic) and the fields (`fem.export.write_fields`,
.vtu and/or .xdmf with its .h5 as paraview.formats asks; with thermal.model rings the ring
sections, `fem.export.write_rings`).
A seal without an equilibrium stops the job with one line naming the closing keys (the thermal
keys for a thermal runaway).
"""

from fem.export import read_mesh, write_fields, write_rings
from sealio import film_file
from sealio.inputs import film_inputs
from sealio.stages import film_model, thermal_film_at

from job_log import job_logger, log_film, stage, stop_without_equilibrium
from sealio.atomic import staged_outputs

log = job_logger(snakemake)
rpm = int(snakemake.wildcards.rpm)
params = snakemake.params.film
inputs = film_inputs(params)

with stage(log, f"read mesh {snakemake.input.mesh}"):
    annulus = read_mesh(snakemake.input.mesh)

cavitation = ("none (fluid.cavitation_pressure null)" if inputs.fluid.cavitation_pressure is None
              else f"{inputs.fluid.cavitation_model} at {inputs.fluid.cavitation_pressure:g} Pa")
log.info("%s gap, cavitation %s, contact %s", inputs.operating_gap, cavitation, type(inputs.contact).__name__)
with stage(log, f"solve the film at {rpm} rpm"):
    with stop_without_equilibrium(log, params):
        result, rings = thermal_film_at(params, film_model(params, annulus), rpm)
log_film(log, result)

output = snakemake.output
# the XDMF's .h5 is written by meshio beside the .xdmf: staged with it, not written itself
fields = [name for name in ("vtu", "xdmf") if name in output.keys()]
staged_names = [*fields, *(["xdmf_data"] if "xdmf" in fields else []),
                *(["rings_vtu"] if rings is not None else [])]
with stage(log, "write the film file and the ParaView fields"):
    with staged_outputs(*(getattr(output, name) for name in staged_names)) as staged:
        paths = dict(zip(staged_names, staged))
        for name in fields:
            write_fields(result, paths[name])
        if rings is not None:
            write_rings(rings, paths["rings_vtu"])
        film_file.write(result, output.film, {**params, "speed_rpm": rpm},
                        source=snakemake.scriptdir, rings=rings)
