"""Bad input fails early with a ValueError that names the parameter and the value; the
``fem.ParameterError`` of a dataclass field carries that field's name in ``parameter``."""

import math
from dataclasses import replace

import numpy as np
import pytest

from samples import PARALLEL, PRESSURES, WAVY as FACE

from fem import (AsperityContact, BoundaryPressures, ClosingForce, FaceGeometry, FilmModel,
                 Fluid, HertzContact, MeshOptions, ParameterError, solve_film,
                 solve_operating_point)
from fem.film.mesh import annulus_mesh

FLUID = Fluid(viscosity=0.03, cavitation_pressure=0.0)
SMALL = MeshOptions(radial=2, circumferential=24, order=1)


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
    assert gap == pytest.approx(h.min(), rel=1e-6, abs=0.0)
    assert (radius, angle) == pytest.approx((FACE.inner_radius, math.pi / 3))


@pytest.mark.parametrize("field, value", [
    ("viscosity", 0.0), ("viscosity", -0.03), ("viscosity", math.nan),
    ("cavitation_pressure", math.inf), ("cavitation_pressure", "0"),
    ("cavitation_model", "elrod"), ("cavitation_model", "JFO"), ("cavitation_model", None),
    ("cavitation_model", 1),
])
def test_fluid_rejects(field, value):
    with pytest.raises(ParameterError, match=field) as error:
        replace(FLUID, **{field: value})
    assert error.value.parameter == field
    assert repr(value) in str(error.value)


def test_fluid_cavitation_models():
    assert Fluid(0.03).cavitation_model == "jfo"  # mass-conserving unless told otherwise
    assert Fluid(0.03).mass_conserving
    assert not Fluid(0.03, 0.0, "reynolds").mass_conserving
    # no cavitation pressure, no cavitation: either model is the plain Reynolds film
    assert not Fluid(0.03, None, "jfo").mass_conserving
    assert not Fluid(0.03, None, "reynolds").mass_conserving


CONTACT = AsperityContact(roughness=0.4e-6, asperity_density=1e10, asperity_radius=2e-5,
                          modulus=1e11, friction_coefficient=0.1)
CLOSING = ClosingForce(balance_ratio=0.75, spring_pressure=1.5e5)


@pytest.mark.parametrize("make, field, value", [
    (HertzContact, "stiffness", 0.0), (HertzContact, "stiffness", -4.32e8),
    (HertzContact, "stiffness", math.inf), (HertzContact, "stiffness", "4.32e8"),
    (HertzContact, "stiffness", None),
    (CONTACT, "roughness", 0.0), (CONTACT, "roughness", math.nan),
    (CONTACT, "asperity_density", -1e10), (CONTACT, "asperity_radius", math.inf),
    (CONTACT, "modulus", "1e11"), (CONTACT, "modulus", True),
    (CONTACT, "friction_coefficient", -0.1), (CONTACT, "friction_coefficient", math.nan),
    (CLOSING, "balance_ratio", 0.0), (CLOSING, "balance_ratio", -0.75),
    (CLOSING, "balance_ratio", math.nan), (CLOSING, "spring_pressure", -1.0),
    (CLOSING, "spring_pressure", math.inf), (CLOSING, "spring_pressure", None),
])
def test_contact_and_closing_force_reject(make, field, value):
    with pytest.raises(ParameterError, match=field) as error:
        make(value) if make is HertzContact else replace(make, **{field: value})
    assert error.value.parameter == field
    assert error.value.value is value
    assert repr(value) in str(error.value)


def test_contact_and_closing_force_accept_their_limits():
    assert replace(CONTACT, friction_coefficient=0.0).friction_coefficient == 0.0
    assert replace(CLOSING, spring_pressure=0.0).spring_pressure == 0.0
    assert replace(CLOSING, balance_ratio=1.2).balance_ratio == 1.2  # overbalanced: allowed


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


REYNOLDS = Fluid(viscosity=0.03, cavitation_pressure=0.0, cavitation_model="reynolds")


@pytest.mark.parametrize("arguments, name, parameter", [
    ({"speed": math.nan}, "speed", "speed"),
    ({"speed": "100"}, "speed", "speed"),
    # the contact is a HertzContact or an AsperityContact, not a bare stiffness
    ({"contact": 4.32e8}, "contact", "contact"),
    ({"contact": {"stiffness": 4.32e8}}, "contact", "contact"),
    ({"squeeze_rate": math.inf}, "squeeze_rate", "squeeze_rate"),
    ({"squeeze_rate": math.inf, "fluid": REYNOLDS}, "squeeze_rate", "squeeze_rate"),
    # the mass-conserving film is solved steady: its damping is the linearised response
    ({"squeeze_rate": 1e-6}, "squeeze_rate", "squeeze_rate"),
    ({"pressures": BoundaryPressures(inner=-1.0, outer=5e5)}, "inner", "cavitation_pressure"),
    ({"pressures": BoundaryPressures(inner=6e5, outer=1e5),
      "fluid": Fluid(viscosity=0.03, cavitation_pressure=3e5)}, "outer", "cavitation_pressure"),
    ({"face": {"inner_radius": 0.0315}}, "face", "face"),
    ({"fluid": 0.03}, "fluid", "fluid"),
    ({"pressures": (1e5, 5e5)}, "pressures", "pressures"),
    ({"mesh_options": (16, 192, 2)}, "mesh_options", "mesh_options"),
    ({"annulus": "mesh.vtu"}, "annulus", "annulus"),
])
def test_solve_film_rejects_before_any_work(arguments, name, parameter):
    call = {"face": FACE, "fluid": FLUID, "pressures": PRESSURES, "speed": 100.0,
            "mesh_options": SMALL}
    call.update(arguments)
    with pytest.raises(ParameterError, match=name) as error:
        solve_film(**call)
    assert error.value.parameter == parameter


def test_the_reynolds_film_takes_a_squeeze_rate():
    film = solve_film(FACE, REYNOLDS, PRESSURES, 100.0, mesh_options=SMALL, squeeze_rate=1e-6)
    assert film.cavitation_model == "reynolds"
    # faces separating at dh/dt > 0 draw liquid in: the load falls, by c_e dh/dt while the
    # cavitated set stays (the film is then linear in dh/dt; c_e has its closed-form test)
    still = solve_film(FACE, REYNOLDS, PRESSURES, 100.0, mesh_options=SMALL)
    assert np.array_equal(film.cavitated, still.cavitated)
    assert film.load < still.load
    assert still.load - film.load == pytest.approx(still.damping * 1e-6, abs=0.0, rel=1e-9)


@pytest.mark.parametrize("arguments, parameter", [
    ({"closing_force": 0.0}, "closing_force"), ({"closing_force": -700.0}, "closing_force"),
    ({"closing_force": math.nan}, "closing_force"), ({"speed": math.inf}, "speed"),
    ({"contact": 4.32e8}, "contact"), ({"mesh_options": "fine"}, "mesh_options"),
])
def test_solve_operating_point_rejects_before_any_work(arguments, parameter):
    call = {"face": FACE, "fluid": FLUID, "pressures": PRESSURES, "speed": 100.0,
            "closing_force": 700.0, "mesh_options": SMALL, **arguments}
    with pytest.raises(ParameterError, match=parameter) as error:
        solve_operating_point(**call)
    assert error.value.parameter == parameter


@pytest.mark.parametrize("gap", [0.0, -1e-6, 0.4e-6, math.nan])
def test_a_gap_that_closes_or_is_no_number_is_rejected(gap):
    """FilmModel.solve(gap=...) builds the face at that h0: FaceGeometry's own checks apply (the
    smallest local gap of FACE is h0 − 0.5 µm)."""
    model = FilmModel(FACE, FLUID, PRESSURES, SMALL)
    with pytest.raises(ParameterError) as error:
        model.solve(100.0, gap=gap)
    assert error.value.parameter == "film_thickness"


def test_annulus_that_does_not_fit_the_face_is_rejected():
    other = annulus_mesh(0.03, 0.0375, SMALL)
    with pytest.raises(ValueError, match="neither circle"):
        solve_film(FACE, FLUID, PRESSURES, 100.0, annulus=other)


@pytest.mark.parametrize("inner, outer", [(0.0, 1.0), (2.0, 1.0), (1.0, math.nan)])
def test_annulus_mesh_rejects_radii(inner, outer):
    with pytest.raises(ValueError, match="radius"):
        annulus_mesh(inner, outer, SMALL)


def test_an_unresolved_waviness_is_warned_about():
    face = replace(PARALLEL, waviness_amplitude=0.3e-6, waviness_count=12)
    with pytest.warns(UserWarning, match="4 circumferential cells per wave"):
        solve_film(face, Fluid(0.03, None), BoundaryPressures(1e5, 5e5), 100.0,
                   MeshOptions(2, 48, 1))
