"""Files: XDMF/VTU fields that meshio reads back, the mesh round trip of the workflow's mesh stage,
and an externally made triangle mesh; the Reynolds film on curved P2 triangles and the
mass-conserving film on the polar grid ("quad" cells)."""

import math

import meshio
import numpy as np
import pytest
from scipy.spatial import Delaunay

from samples import PRESSURES, WAVY as FACE

from fem import AsperityContact, Fluid, MeshOptions, solve_film
from fem.export import mesh_to_meshio, to_meshio, write_fields, write_mesh
from fem.export import read_mesh
from fem.film.mesh import annulus_mesh, polar_grid
from sealio.speeds import speed_rad_s

FLUID = Fluid(viscosity=0.03, cavitation_pressure=0.0, cavitation_model="reynolds")
JFO = Fluid(viscosity=0.03, cavitation_pressure=0.0, cavitation_model="jfo")
SPEED = speed_rad_s(1600)
SCALARS = ("load", "stiffness", "damping", "leakage_inner", "leakage_outer", "friction_torque",
           "cavitation_fraction", "contact_stiffness_combined")


@pytest.fixture(scope="module")
def film():
    return solve_film(FACE, FLUID, PRESSURES, SPEED, mesh_options=MeshOptions(4, 48, order=2))


@pytest.fixture(scope="module")
def mass_conserving_film():
    return solve_film(FACE, JFO, PRESSURES, SPEED, mesh_options=MeshOptions(4, 48),
                      contact=CONTACT)


CONTACT = AsperityContact(roughness=0.4e-6, asperity_density=1e10, asperity_radius=2e-5,
                          modulus=1e11, friction_coefficient=0.1)
FIELDS = {"pressure", "film_thickness", "film_fraction", "contact_pressure", "cavitated",
          "temperature", "viscosity"}


@pytest.mark.parametrize("which, cell_type", [("film", "triangle6"),
                                              ("mass_conserving_film", "quad")])
@pytest.mark.parametrize("suffix", [".vtu", ".xdmf"])
def test_fields_read_back_with_their_point_data(request, which, cell_type, tmp_path, suffix):
    film = request.getfixturevalue(which)
    assert film.cell_type == cell_type
    path = write_fields(film, tmp_path / f"film{suffix}")
    if suffix == ".xdmf":
        assert path.with_suffix(".h5").exists()  # meshio's XDMF keeps its arrays beside it
    back = meshio.read(path)
    np.testing.assert_array_equal(back.points[:, :2], film.points)
    np.testing.assert_array_equal(back.cells_dict[cell_type], film.cells)
    assert set(back.point_data) == FIELDS
    for name in FIELDS - {"cavitated"}:
        np.testing.assert_array_equal(back.point_data[name], getattr(film, name), err_msg=name)
    np.testing.assert_array_equal(back.point_data["cavitated"].astype(bool), film.cavitated)


def test_to_meshio_has_the_seven_fields(film, mass_conserving_film):
    for result, cell_type in ((film, "triangle6"), (mass_conserving_film, "quad")):
        converted = to_meshio(result)
        assert set(converted.point_data) == FIELDS
        assert converted.cells[0].type == cell_type
    # the mass-conserving film has a partial film and, at this gap, no asperity contact to speak
    # of; the Reynolds film is full everywhere and has no asperities (Hertz contact in series)
    fraction = to_meshio(mass_conserving_film).point_data["film_fraction"]
    assert fraction.min() < 0.9 and fraction.max() == 1.0
    np.testing.assert_array_equal(to_meshio(film).point_data["film_fraction"], 1.0)
    np.testing.assert_array_equal(to_meshio(film).point_data["contact_pressure"], 0.0)
    assert to_meshio(mass_conserving_film).point_data["contact_pressure"].max() > 0.0


@pytest.mark.parametrize("order, cell_type", [(1, "triangle"), (2, "triangle6"), (1, "quad")])
@pytest.mark.parametrize("suffix", [".vtu", ".xdmf"])
def test_mesh_stage_round_trip_is_exact(tmp_path, order, cell_type, suffix):
    options = MeshOptions(3, 24, order=order)
    if cell_type == "quad":  # the polar grid of the mass-conserving film
        mesh, fluid = polar_grid(FACE.inner_radius, FACE.outer_radius, options), JFO
    else:
        mesh, fluid = annulus_mesh(FACE.inner_radius, FACE.outer_radius, options), FLUID
    assert mesh_to_meshio(mesh).cells[0].type == cell_type
    back = read_mesh(write_mesh(mesh, tmp_path / f"face{suffix}"))
    assert type(back) is type(mesh)
    np.testing.assert_array_equal(back.doflocs, mesh.doflocs)
    np.testing.assert_array_equal(back.t, mesh.t)
    structured = solve_film(FACE, fluid, PRESSURES, SPEED, mesh_options=options)
    from_file = solve_film(FACE, fluid, PRESSURES, SPEED, mesh_options=options, annulus=back)
    assert from_file.cell_type == structured.cell_type == cell_type
    np.testing.assert_array_equal(from_file.pressure, structured.pressure)
    np.testing.assert_array_equal(from_file.film_fraction, structured.film_fraction)
    for name in SCALARS:
        assert getattr(from_file, name) == getattr(structured, name), name


def _delaunay_annulus(path, interior_points):
    """An unstructured P1 triangulation of the face, made here and written with meshio."""
    r_i, r_o = FACE.inner_radius, FACE.outer_radius
    spacing = math.sqrt(math.pi * (r_o ** 2 - r_i ** 2) / interior_points)
    rings = [r * np.exp(1j * np.linspace(0, 2 * np.pi, round(2 * np.pi * r / spacing),
                                         endpoint=False)) for r in (r_i, r_o)]
    # a sunflower spiral fills the interior evenly
    k = np.arange(1, interior_points)
    radius = np.sqrt(r_i ** 2 + (r_o ** 2 - r_i ** 2) * k / interior_points)
    keep = (radius > r_i + 0.5 * spacing) & (radius < r_o - 0.5 * spacing)
    spiral = radius[keep] * np.exp(1j * k[keep] * np.pi * (3 - np.sqrt(5)))
    points = np.concatenate(rings + [spiral])
    triangles = Delaunay(np.column_stack((points.real, points.imag))).simplices
    triangles = triangles[np.abs(points[triangles].mean(axis=1)) > r_i]  # not the hole
    xyz = np.column_stack((points.real, points.imag, np.zeros(points.size)))
    meshio.write(path, meshio.Mesh(xyz, [("triangle", triangles)]))
    return path


def test_external_triangle_mesh_converges_to_the_structured_film(tmp_path):
    reference = solve_film(FACE, FLUID, PRESSURES, SPEED,
                           mesh_options=MeshOptions(16, 192, order=2))
    errors = []
    for interior_points in (1400, 5600):
        external = read_mesh(_delaunay_annulus(tmp_path / f"face{interior_points}.vtk",
                                               interior_points))
        film = solve_film(FACE, FLUID, PRESSURES, SPEED, annulus=external)
        assert film.cell_type == "triangle"
        errors.append({name: abs(getattr(film, name) / getattr(reference, name) - 1.0)
                       for name in ("load", "stiffness", "damping", "friction_torque")})
    coarse, fine = errors
    # P1 on a mesh with half the spacing: errors shrink about fourfold
    for name in ("load", "stiffness", "damping"):
        assert coarse[name] > 3.0 * fine[name], name
    for name, tolerance in (("load", 1e-2), ("stiffness", 1.5e-2), ("damping", 2e-2),
                            ("friction_torque", 1e-4)):
        assert fine[name] < tolerance, name


def test_bad_files_are_rejected(film, tmp_path):
    with pytest.raises(ValueError, match="suffix"):
        write_fields(film, tmp_path / "film.csv")
    lines = tmp_path / "lines.vtu"
    meshio.write(lines, meshio.Mesh(np.zeros((2, 3)), [("line", np.array([[0, 1]]))]))
    with pytest.raises(ValueError, match="triangle"):
        read_mesh(lines)
