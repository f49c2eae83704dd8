"""The package's only file I/O: meshio conversion of meshes and solved fields, XDMF/VTU output,
and reading a face mesh back.

``write_fields`` writes by suffix: ``.vtu`` (one file) or ``.xdmf`` (meshio puts the heavy data in
an ``.h5`` of the same stem beside it); both open in ParaView. P2 fields are written on
"triangle6" cells, whose edge nodes carry the curved geometry.
"""

from __future__ import annotations

from pathlib import Path

import meshio
import numpy as np
from skfem.io.meshio import from_meshio, to_meshio as skfem_to_meshio
from skfem.mesh import Mesh

SUFFIXES = (".vtu", ".xdmf")
#: meshio's writer options per suffix: the XDMF's HDF5 at gzip level 1 (level 4, meshio's
#: default, takes twice as long over a film's fields for 2 % less space)
WRITE_OPTIONS = {".vtu": {}, ".xdmf": {"compression": "gzip", "compression_opts": 1}}


def mesh_to_meshio(mesh: Mesh) -> meshio.Mesh:
    """The face mesh as a meshio mesh ("triangle" for MeshTri1, "triangle6" for MeshTri2)."""
    return skfem_to_meshio(mesh, encode_cell_data=False)


def to_meshio(result) -> meshio.Mesh:
    """The solved film (a `fem.FilmResult`) as a meshio mesh with point data ``pressure`` (Pa),
    ``film_thickness`` (m),
    ``film_fraction`` (1), ``contact_pressure`` (Pa), ``cavitated`` (0/1), ``temperature`` (K)
    and ``viscosity`` (Pa s)."""
    return meshio.Mesh(
        result.points,
        [(result.cell_type, result.cells)],
        point_data={
            "pressure": result.pressure,
            "film_thickness": result.film_thickness,
            "film_fraction": result.film_fraction,
            "contact_pressure": result.contact_pressure,
            "cavitated": result.cavitated.astype(np.int8),
            "temperature": result.temperature,
            "viscosity": result.viscosity,
        },
    )


def rings_to_meshio(rings) -> meshio.Mesh:
    """The two ring sections of a ``fem.thermal.RingsState`` as one meshio mesh in the (r, z)
    plane (x = r, y = z; quad9 cells, the strip's nodes once per ring), with point data
    ``temperature`` (K) and, with thermal deformation, ``displacement`` (u_r, u_z, 0; m), and
    cell data ``ring`` (0 rotating, 1 stationary)."""
    temperature, deformation = rings.temperature, rings.deformation
    points, cells, fields, displacement, ring_of_cell = [], [], [], [], []
    offset = 0
    for index, ring in enumerate(("rotating", "stationary")):
        nodes = getattr(temperature, f"{ring}_points")
        points.append(nodes)
        cells.append(getattr(temperature, f"{ring}_cells") + offset)
        fields.append(getattr(temperature, f"{ring}_temperature"))
        if deformation is not None:
            displacement.append(getattr(deformation, f"{ring}_displacement"))
        ring_of_cell.append(np.full(len(cells[-1]), index))
        offset += len(nodes)
    point_data = {"temperature": np.concatenate(fields)}
    if deformation is not None:
        planar = np.concatenate(displacement)
        point_data["displacement"] = np.column_stack([planar, np.zeros(len(planar))])
    return meshio.Mesh(np.column_stack([np.concatenate(points), np.zeros(offset)]),
                       [("quad9", np.concatenate(cells))], point_data=point_data,
                       cell_data={"ring": [np.concatenate(ring_of_cell)]})


def write_rings(rings, path) -> Path:
    """Write the ring sections (``rings_to_meshio``) to ``path`` (.vtu or .xdmf)."""
    path = _checked_suffix(path)
    meshio.write(path, rings_to_meshio(rings), **WRITE_OPTIONS[path.suffix])
    return path


def write_fields(result, path) -> Path:
    """Write the film to ``path`` (``.vtu`` or ``.xdmf``); returns the path."""
    path = _checked_suffix(path)
    meshio.write(path, _in_space(to_meshio(result)), **WRITE_OPTIONS[path.suffix])
    return path


def write_mesh(mesh: Mesh, path) -> Path:
    """Write the face mesh alone to ``path`` (``.vtu`` or ``.xdmf``); returns the path."""
    path = _checked_suffix(path)
    meshio.write(path, _in_space(mesh_to_meshio(mesh)), **WRITE_OPTIONS[path.suffix])
    return path


#: meshio cell types of a face mesh: P1 and P2 triangles, the quadrilaterals of the polar grid.
CELL_TYPES = ("triangle", "triangle6", "quad")


def read_mesh(path) -> Mesh:
    """A mesh of the annulus from any file meshio reads: a MeshTri1 ("triangle" cells), MeshTri2
    ("triangle6") or MeshQuad1 ("quad").

    The node order is kept, so a mesh written by ``write_mesh`` (of ``annulus_mesh`` or
    ``polar_grid``) comes back node for node; line and vertex cells (boundary tags of mesh
    generators) are ignored.
    """
    try:
        data = meshio.read(path)
    except SystemExit:  # meshio's VTU reader exits the interpreter on a file it cannot parse
        raise ValueError(f"path {str(path)!r}: meshio cannot read it as a mesh") from None
    kinds = [block.type for block in data.cells]
    triangles = [kind for kind in kinds if kind in CELL_TYPES]
    if len(triangles) != 1:
        raise ValueError(f"path {str(path)!r}: need exactly one block of triangle, triangle6 or "
                         f"quad cells, found cell blocks {kinds}")
    if data.points.shape[1] > 2 and np.ptp(data.points[:, 2]) > 0.0:
        raise ValueError(f"path {str(path)!r}: the mesh is not planar (z varies)")
    only_triangles = meshio.Mesh(data.points[:, :2], [(triangles[0],
                                                       data.cells_dict[triangles[0]])])
    return from_meshio(only_triangles)


def _in_space(mesh: meshio.Mesh) -> meshio.Mesh:
    """The planar mesh with z = 0 added: VTU stores 3-D points (and meshio warns about 2-D ones);
    `read_mesh` drops the z again."""
    mesh.points = np.column_stack([mesh.points, np.zeros(len(mesh.points))])
    return mesh


def _checked_suffix(path) -> Path:
    path = Path(path)
    if path.suffix not in SUFFIXES:
        raise ValueError(f"path {str(path)!r}: suffix must be one of {SUFFIXES}")
    return path
