"""Snakemake job `map_film`: the film at every speed of one batch of the map -> map/<film>/batch<i>.h5.

`sealio.stages.map_films` solves the speeds in turn on one film model (the structured mesh of
mesh.*, or mesh.file), each started from the previous speed's film; `sealio.map_file.write`
stores the film scalars over speed. A seal without an equilibrium stops the job with one line
naming the closing keys.
"""

from fem.export import read_mesh
from sealio import map_file
from sealio.inputs import mesh_file
from sealio.stages import map_films

from job_log import job_logger, log_film, stage, stop_without_equilibrium

log = job_logger(snakemake)
params = snakemake.params.film
speeds = snakemake.params.speeds_rpm
external = mesh_file(params)


def progress(rpm, film):
    log.info("%g rpm: h0 %.6g m, W %.6g N, k_e %.6g N/m, leakage %.6g m3/s (%d balance "
             "iterations)", rpm, film.gap, film.load, film.stiffness, film.leakage_inner,
             film.balance_iterations)


with stage(log, f"films at {len(speeds)} speeds, {speeds[0]:g} to {speeds[-1]:g} rpm"):
    with stop_without_equilibrium(log, params):
        films = map_films(params, speeds, read_mesh(external) if external else None, progress)
log_film(log, films[-1])

with stage(log, f"write {snakemake.output.map}"):
    map_file.write(snakemake.output.map, speeds, films, params, source=snakemake.scriptdir)
