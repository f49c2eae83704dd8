"""Snakemake job `mesh`: the face mesh of the study -> results/<study>/mesh/face.vtu.

The structured mesh of the film (`fem.film.mesh.film_mesh`: the polar grid of the mass-conserving
film, else the P1/P2 annulus) from mesh.radial/circumferential/order, or the external mesh named by
`mesh.file`, read by `fem.export.read_mesh` and written in the same format.
"""

from fem import MeshOptions
from fem.export import write_mesh
from fem.export import read_mesh
from fem.film.mesh import film_mesh

from job_log import job_logger, stage
from sealio.atomic import staged_outputs

log = job_logger(snakemake)
face, options = snakemake.params.mesh["face"], snakemake.params.mesh["mesh"]
external = options.get("file")

with stage(log, f"read {external}" if external else "structured mesh"):
    if external:
        mesh = read_mesh(external)
    else:
        mesh = film_mesh(face["inner_radius"], face["outer_radius"],
                         MeshOptions(options["radial"], options["circumferential"], options["order"]),
                         snakemake.params.mesh["mass_conserving"])
log.info("%s: %d nodes, %d cells", type(mesh).__name__, mesh.doflocs.shape[1], mesh.t.shape[1])

with stage(log, f"write {snakemake.output.mesh}"), staged_outputs(snakemake.output.mesh) as (staged,):
    write_mesh(mesh, staged)
