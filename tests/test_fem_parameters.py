"""Bad input fails early with a ValueError that names the parameter and the value."""

import math
from dataclasses import replace

import numpy as np
import pytest

from fem import BoundaryPressures, FaceGeometry, Fluid, MeshOptions, solve_film
from fem.mesh import annulus_mesh

FACE = FaceGeometry(inner_radius=0.0315, outer_radius=0.0375, film_thickness=3.43e-6,
                    coning=1.5e-4, waviness_amplitude=0.5e-6, waviness_count=3)
FLUID = Fluid(viscosity=0.03, cavitation_pressure=0.0)
PRESSURES = BoundaryPressures(inner=1.0e5, outer=5.0e5)
SMALL = MeshOptions(radial=2, circumferential=12, order=1)


@pytest.mark.parametrize("field, value", [
    ("inner_radius", 0.0), ("inner_radius", -0.01), ("inner_radius", math.nan),
    ("outer_radius", math.inf), ("outer_radius", 0.03), ("outer_radius", 0.0315),
    ("film_thickness", 0.0), ("film_thickness", -1e-6), ("film_thickness", "3e-6"),
    ("coning", math.nan), ("waviness_amplitude", -1e-7), ("waviness_amplitude", math.inf),
    ("waviness_count", -1), ("waviness_count", 2.5), ("waviness_count", True),
])
def test_face_geometry_rejects(field, value):
    with pytest.raises(ValueError, match=field) as error:
        replace(FACE, **{field: value})
    assert repr(value) in str(error.value)


@pytest.mark.parametrize("changes, where", [
    # waviness deeper than the gap: minimum at the inner circle, at θ = π/N
    ({"waviness_amplitude": 4e-6}, (0.0315, math.pi / 3)),
    # negative coning closes the gap at the outer circle
    ({"coning": -1e-3, "waviness_amplitude": 0.0, "waviness_count": 0}, (0.0375, 0.0)),
])
def test_closing_gap_reports_minimum_and_where(changes, where):
    face = {**FACE.__dict__, **changes}
    h_min = (face["film_thickness"] + face["coning"] * (where[0] - face["inner_radius"])
             - (face["waviness_amplitude"] if face["waviness_count"] else 0.0))
    with pytest.raises(ValueError, match="gap closes") as error:
        FaceGeometry(**face)
    message = str(error.value)
    assert f"h = {h_min:.6g} m" in message
    assert f"r = {where[0]:.6g} m" in message and f"theta = {where[1]:.6g} rad" in message


def test_minimum_gap_is_the_minimum_over_the_annulus():
    r, theta = np.meshgrid(np.linspace(FACE.inner_radius, FACE.outer_radius, 61),
                           np.linspace(0, 2 * np.pi, 3601))
    h = (FACE.film_thickness + FACE.coning * (r - FACE.inner_radius)
         + FACE.waviness_amplitude * np.cos(FACE.waviness_count * theta))
    gap, radius, angle = FACE.minimum_gap()
    assert gap == pytest.approx(h.min(), rel=1e-6)
    assert (radius, angle) == pytest.approx((FACE.inner_radius, math.pi / 3))


@pytest.mark.parametrize("field, value", [
    ("viscosity", 0.0), ("viscosity", -0.03), ("viscosity", math.nan),
    ("cavitation_pressure", math.inf), ("cavitation_pressure", "0"),
])
def test_fluid_rejects(field, value):
    with pytest.raises(ValueError, match=field):
        replace(FLUID, **{field: value})


@pytest.mark.parametrize("field, value", [("inner", math.nan), ("outer", -math.inf),
                                          ("outer", None)])
def test_boundary_pressures_reject(field, value):
    with pytest.raises(ValueError, match=field):
        replace(PRESSURES, **{field: value})


@pytest.mark.parametrize("field, value", [
    ("radial", 0), ("radial", -4), ("radial", 4.0), ("circumferential", 2),
    ("circumferential", math.nan), ("order", 3), ("order", 0), ("order", 2.0), ("order", "2"),
])
def test_mesh_options_reject(field, value):
    with pytest.raises(ValueError, match=field) as error:
        replace(SMALL, **{field: value})
    assert repr(value) in str(error.value)


@pytest.mark.parametrize("arguments, name", [
    ({"speed": math.nan}, "speed"),
    ({"speed": "100"}, "speed"),
    ({"contact_stiffness": 0.0}, "contact_stiffness"),
    ({"contact_stiffness": -4.32e8}, "contact_stiffness"),
    ({"squeeze_rate": math.inf}, "squeeze_rate"),
    ({"pressures": BoundaryPressures(inner=-1.0, outer=5e5)}, "inner"),
    ({"pressures": BoundaryPressures(inner=6e5, outer=1e5),
      "fluid": Fluid(viscosity=0.03, cavitation_pressure=3e5)}, "outer"),
    ({"face": {"inner_radius": 0.0315}}, "face"),
    ({"mesh": (16, 192, 2)}, "mesh"),
    ({"annulus": "mesh.vtu"}, "annulus"),
])
def test_solve_film_rejects_before_any_work(arguments, name):
    call = {"face": FACE, "fluid": FLUID, "pressures": PRESSURES, "speed": 100.0, "mesh": SMALL}
    call.update(arguments)
    with pytest.raises(ValueError, match=name):
        solve_film(**call)


def test_annulus_that_does_not_fit_the_face_is_rejected():
    other = annulus_mesh(0.03, 0.0375, SMALL)
    with pytest.raises(ValueError, match="neither circle"):
        solve_film(FACE, FLUID, PRESSURES, 100.0, annulus=other)


@pytest.mark.parametrize("inner, outer", [(0.0, 1.0), (2.0, 1.0), (1.0, math.nan)])
def test_annulus_mesh_rejects_radii(inner, outer):
    with pytest.raises(ValueError, match="radius"):
        annulus_mesh(inner, outer, SMALL)


def test_an_unresolved_waviness_is_warned_about():
    face = FaceGeometry(0.0315, 0.0375, 3.43e-6, waviness_amplitude=0.3e-6, waviness_count=12)
    with pytest.warns(UserWarning, match="4 circumferential cells per wave"):
        solve_film(face, Fluid(0.03, None), BoundaryPressures(1e5, 5e5), 100.0,
                   MeshOptions(2, 48, 1))
