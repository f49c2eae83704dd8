"""Ring thermoelasticity: the axisymmetric forms against a manufactured solution of the strong
equations (measured order), the free rings against free thermal expansion (uniform rise: no
coning; a linear axial gradient: the closed-form section rotation), the sign of the thermal
coning and the linear response the coupling loop uses."""

import math

import numpy as np
import pytest
from skfem import (Basis, ElementQuad2, ElementVector, Functional, LinearForm, MeshQuad, asm,
                   condense, solve)

from fem import ParameterError, ROTATING_RING, STATIONARY_RING, RingSection, RingsModel
from fem.rings.elasticity import axisymmetric_elasticity, lame_constants, thermal_expansion

R_I, R_O, T_S = 0.0315, 0.0375, 313.15
R_MID = 0.5 * (R_I + R_O)
RADII = np.linspace(R_I, R_O, 13)


@pytest.fixture(scope="module")
def model():
    return RingsModel(R_I, R_O, cells=4, corner_levels=1)


# manufactured: u_r = sin(a r) cos(b z), u_z = cos(a r) sin(b z), θ = T0 sin(a r) sin(b z) on a
# thick ring section; the body force is −div σ of the strong axisymmetric equations,
#   ∂r σ_rr + ∂z σ_rz + (σ_rr − σ_θθ)/r + f_r = 0,   ∂r σ_rz + ∂z σ_zz + σ_rz/r + f_z = 0,
# written out by hand below (independent of the weak form under test)
A_R, B_Z, T0 = 120.0, 90.0, 50.0
LAME, SHEAR = lame_constants(1.3e10, 0.2)
THERMAL = (3 * LAME + 2 * SHEAR) * 4.9e-6


def manufactured(r, z):
    sr, cr, sz, cz = np.sin(A_R * r), np.cos(A_R * r), np.sin(B_Z * z), np.cos(B_Z * z)
    u, w = sr * cz, cr * sz
    u_r, u_z, u_rz = A_R * cr * cz, -B_Z * sr * sz, -A_R * B_Z * cr * sz
    w_r, w_z, w_rz = -A_R * sr * sz, B_Z * cr * cz, -A_R * B_Z * sr * cz
    u_rr, u_zz, w_rr, w_zz = -A_R ** 2 * u, -B_Z ** 2 * u, -A_R ** 2 * w, -B_Z ** 2 * w
    theta_r, theta_z = T0 * A_R * cr * sz, T0 * B_Z * sr * cz
    trace_r = u_rr + u_r / r - u / r ** 2 + w_rz
    trace_z = u_rz + u_z / r + w_zz
    force_r = -(LAME * trace_r + 2 * SHEAR * u_rr + SHEAR * (u_zz + w_rz)
                + 2 * SHEAR * (u_r - u / r) / r) + THERMAL * theta_r
    force_z = -(SHEAR * (u_rz + w_rr) + LAME * trace_z + 2 * SHEAR * w_zz
                + SHEAR * (u_z + w_r) / r) + THERMAL * theta_z
    return np.array([u, w]), np.array([force_r, force_z]), T0 * sr * sz


@LinearForm
def body_force(v, w):
    return (w.force[0] * v[0] + w.force[1] * v[1]) * w.x[0]


def test_forms_against_a_manufactured_solution_third_order():
    r0, r1, z0, z1 = 0.02, 0.04, -0.02, 0.0
    sizes, errors = [], []
    for cells in (2, 4, 8):
        mesh = MeshQuad.init_tensor(np.linspace(r0, r1, cells + 1),
                                    np.linspace(z0, z1, cells + 1))
        vector = Basis(mesh, ElementVector(ElementQuad2()), intorder=6)
        scalar = Basis(mesh, ElementQuad2(), intorder=6)
        exact = lambda x: manufactured(*x)[0]  # noqa: E731
        stiffness = asm(axisymmetric_elasticity, vector, lame_first=LAME, shear_modulus=SHEAR)
        rise = manufactured(*scalar.doflocs)[2]
        load = (asm(body_force, vector, force=manufactured(*vector.global_coordinates())[1])
                + asm(thermal_expansion, scalar, vector, thermal_modulus=THERMAL) @ rise)
        boundary = vector.get_dofs().all()
        values = np.zeros(vector.N)
        values[0::2], values[1::2] = exact(scalar.doflocs)
        displacement = solve(*condense(stiffness, load, x=values, D=boundary))

        @Functional
        def squared_error(w):
            difference = w.u - exact(w.x)
            return (difference[0] ** 2 + difference[1] ** 2) * w.x[0]

        @Functional
        def squared(w):
            field = exact(w.x)
            return (field[0] ** 2 + field[1] ** 2) * w.x[0]

        error = squared_error.assemble(vector, u=vector.interpolate(displacement))
        sizes.append(1.0 / cells)
        errors.append(math.sqrt(error / squared.assemble(vector)))
    # measured: 1.1e-2, 1.3e-3, 1.7e-4 (slope 3.0, Q2 displacement in L2)
    assert errors[-1] < 1e-3
    assert 2.7 < np.polyfit(np.log(sizes), np.log(errors), 1)[0] < 3.4


def test_a_uniform_rise_expands_the_rings_freely_without_coning(model):
    rise = 12.0
    shape = model.deformation_of(lambda r, z: rise + 0 * r, RADII)
    for ring, section in (("rotating", ROTATING_RING), ("stationary", STATIONARY_RING)):
        r, z = model.points(ring).T
        back = -section.length if ring == "rotating" else section.length
        expected = section.expansion * rise * np.column_stack([r, z - back])
        np.testing.assert_allclose(getattr(shape, f"{ring}_displacement"), expected,
                                   atol=1e-10 * np.abs(expected).max())
    # each face moves towards the other by α ΔT L: the gap closes uniformly
    closing = -(ROTATING_RING.expansion * ROTATING_RING.length
                + STATIONARY_RING.expansion * STATIONARY_RING.length) * rise
    np.testing.assert_allclose(shape.face_separation, closing, rtol=1e-10)
    assert abs(shape.coning_change) < 1e-10 * abs(closing) / (R_O - R_I)


def _linear_gradient_displacement(section, gradient, r, z, back):
    """The stress-free displacement of T − T_s = G z (linear temperature: no stress in a free
    body), u_r = α G r z, u_z = α G (z² − r²)/2 + c, c putting the back's r-weighted mean of u_z
    at 0 (the r-weighted mean of r² over the back is (a² + b²)/2)."""
    a, b = section.inner_radius, section.outer_radius
    alpha = section.expansion * gradient
    return np.column_stack([alpha * r * z,
                            alpha * (z ** 2 - back ** 2 - r ** 2 + 0.5 * (a ** 2 + b ** 2)) / 2])


THIN = RingSection(inner_radius=0.0340, outer_radius=0.0350, length=0.010, conductivity=10.0,
                   expansion=5e-6, youngs_modulus=1e11, poisson_ratio=0.3)


def _rigid(inner, outer):
    """A partner ring that does not expand (α = 0): the coning is the other ring's rotation."""
    return RingSection(inner_radius=inner, outer_radius=outer, length=0.002, conductivity=100.0,
                       expansion=0.0, youngs_modulus=4e11, poisson_ratio=0.15)


@pytest.mark.parametrize("rotating, inner, outer, stationary", [
    (ROTATING_RING, R_I, R_O, _rigid(0.031, 0.038)),
    (THIN, 0.0342, 0.0348, _rigid(0.0339, 0.0351))], ids=["paper", "thin"])
def test_a_linear_axial_gradient_rotates_the_section_by_the_closed_form(rotating, inner, outer,
                                                                        stationary):
    # the section of a free ring with ΔT_z over its length L turns by α ΔT_z r̄ / L; a linear
    # temperature is stress-free, so this holds for a thick section as exactly as for a thin
    # one (the face's u_z = −α G r²/2 + c, its least-squares slope over the strip −α G r̄)
    model = RingsModel(inner, outer, rotating=rotating, stationary=stationary, cells=3,
                       corner_levels=0)
    across = 40.0                                       # K over the rotating ring's length
    gradient = across / rotating.length
    shape = model.deformation_of(lambda r, z: gradient * z, np.linspace(inner, outer, 5))
    for ring, section in (("rotating", rotating), ("stationary", stationary)):
        r, z = model.points(ring).T
        back = -section.length if ring == "rotating" else section.length
        expected = _linear_gradient_displacement(section, gradient, r, z, back)
        scale = max(np.abs(expected).max(), 1e-30)
        np.testing.assert_allclose(getattr(shape, f"{ring}_displacement"), expected,
                                   atol=1e-10 * scale if section.expansion else 1e-30)
    rotation = rotating.expansion * across * 0.5 * (inner + outer) / rotating.length
    assert shape.coning_change == pytest.approx(rotation, rel=1e-10)


def test_a_hot_face_opens_the_gap_towards_the_outer_radius(model):
    # face hotter than the backs: each face expands radially more than its back, so both faces
    # dish away from each other at the outer radius (positive coning)
    rings = model.conduction(1600.0, 1100.0)
    state = rings.solve(RADII, np.full(RADII.size, 2e5), T_S)
    shape = model.deformation(state)
    assert shape.coning_change > 0
    assert np.all(np.diff(shape.face_separation) > 0)


def test_the_deformation_response_is_the_deformation_of_the_solve(model):
    rings = model.conduction(1600.0, 1100.0)
    flux = 1e5 * (1 + 3 * (RADII - R_I) / (R_O - R_I))
    shape = model.deformation(rings.solve(RADII, flux, T_S))
    separation, coning = rings.deformation_response(RADII)
    np.testing.assert_allclose(separation @ flux, shape.face_separation,
                               atol=1e-12 * np.abs(shape.face_separation).max())
    assert coning @ flux == pytest.approx(shape.coning_change, rel=1e-12)
    # the same from a rise given at the dofs as from the ring temperatures
    rise = rings.rise(model.flux_load(RADII)[0] @ flux)
    direct = model.deformation_of(rise, RADII)
    np.testing.assert_allclose(direct.face_separation, shape.face_separation, rtol=1e-12)


def test_a_rise_of_the_wrong_size_is_refused(model):
    with pytest.raises(ParameterError) as error:
        model.deformation_of(np.zeros(7), RADII)
    assert error.value.parameter == "rise"
    with pytest.raises(ParameterError) as error:
        model.deformation_of(lambda r, z: 0 * r, [R_O, R_I])
    assert error.value.parameter == "radii"


def test_lame_constants_of_steel():
    # E = 210 GPa, ν = 0.3: λ = E ν / ((1 + ν)(1 − 2ν)) = 121.15 GPa,
    # μ = E / (2 (1 + ν)) = 80.77 GPa
    lame, shear = lame_constants(210e9, 0.3)
    assert lame == pytest.approx(121.1538e9, rel=1e-6)
    assert shear == pytest.approx(80.76923e9, rel=1e-6)
