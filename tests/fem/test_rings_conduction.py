"""Ring heat conduction: the r-weighted forms against closed forms (hollow cylinder with a radial
flux, slab with a face flux and convection, a harmonic field with side convection; measured
orders), and the two-ring model's heat balance, reactions, face response and inputs."""

import math

import numpy as np
import pytest
from scipy.sparse.linalg import spsolve
from scipy.special import j0, j1
from skfem import (Basis, BilinearForm, ElementQuad2, FacetBasis, Functional, LinearForm,
                   MeshQuad, asm)

from fem import ParameterError
from fem.rings.conduction import (ROTATING_RING, STATIONARY_RING, RingSection, RingsModel,
                                  ring_conduction)
from fem.rings.mesh import edge_integrals

R_I, R_O, T_S = 0.0315, 0.0375, 313.15


@LinearForm
def boundary_source(v, w):
    """∫ g v r ds: a given boundary heat input g (W/m²)."""
    return w.source * v * w.x[0]


@BilinearForm
def boundary_exchange(u, v, w):
    return u * v * w.x[0]


def test_edge_integrals_are_skfems_facet_integrals():
    mesh = MeshQuad.init_tensor(np.linspace(0.03, 0.04, 4), np.linspace(-0.01, 0.0, 3))
    basis = Basis(mesh, ElementQuad2())
    facets = mesh.boundary_facets()
    mass, weight = edge_integrals(mesh, basis, facets)
    facet_basis = FacetBasis(mesh, ElementQuad2(), facets=facets, intorder=6)
    expected = asm(boundary_exchange, facet_basis).toarray()
    np.testing.assert_allclose(mass.toarray(), expected, atol=1e-14 * np.abs(expected).max())
    np.testing.assert_allclose(weight, expected.sum(axis=1), rtol=1e-12, atol=1e-18)
    # ∫ r ds over the boundary of the rectangle
    perimeter = 0.01 * (0.03 + 0.04) + 2 * (0.04 ** 2 - 0.03 ** 2) / 2
    assert weight.sum() == pytest.approx(perimeter, rel=1e-14)


def _rectangle(r, z, conductivity, sides):
    """(basis, θ): the Q2 solution on the rectangle r × z (grid lines, m) of conductivity k,
    with on each listed side ("inner", "outer", "bottom", "top") a pair (h, g(r, z)):
    −k ∂θ/∂n = h θ − g; the other sides adiabatic."""
    mesh = MeshQuad.init_tensor(r, z).with_boundaries({
        "inner": lambda x: np.isclose(x[0], r[0]), "outer": lambda x: np.isclose(x[0], r[-1]),
        "bottom": lambda x: np.isclose(x[1], z[0]), "top": lambda x: np.isclose(x[1], z[-1])})
    basis = Basis(mesh, ElementQuad2(), intorder=6)
    matrix = asm(ring_conduction, basis, conductivity=conductivity)
    load = np.zeros(basis.N)
    for side, (h, source) in sides.items():
        facets = FacetBasis(mesh, ElementQuad2(), facets=mesh.boundaries[side], intorder=6)
        matrix = matrix + h * edge_integrals(mesh, basis, mesh.boundaries[side])[0]
        r_q, z_q = facets.global_coordinates()
        load += asm(boundary_source, facets, source=source(r_q, z_q))
    return basis, spsolve(matrix.tocsc(), load)


def _error(basis, field, exact):
    """Relative L2 error, r-weighted, of the nodal ``field`` against ``exact(r, z)``."""

    @Functional
    def squared_error(w):
        return (w.field - exact(*w.x)) ** 2 * w.x[0]

    @Functional
    def squared(w):
        return exact(*w.x) ** 2 * w.x[0]

    error = squared_error.assemble(basis, field=basis.interpolate(field))
    return math.sqrt(error / squared.assemble(basis))


def _slope(sizes, errors):
    return np.polyfit(np.log(sizes), np.log(errors), 1)[0]


def _zero(r, z):
    return 0.0 * r


def test_hollow_cylinder_with_a_radial_flux_has_the_logarithmic_profile_third_order():
    # flux q into the bore r = a, convection h at r = b, adiabatic ends:
    # θ(r) = q a / (h b) + (q a / k) ln(b / r)
    a, b, length, k, h, q = 0.01, 0.04, 0.01, 10.0, 1500.0, 2e4

    def exact(r, z):
        return q * a / (h * b) + q * a / k * np.log(b / r)

    sizes, errors = [], []
    for cells in (4, 8, 16):
        basis, theta = _rectangle(np.linspace(a, b, cells + 1), np.linspace(0, length, 3), k, {
            "inner": (0.0, lambda r, z: q + 0 * r), "outer": (h, _zero)})
        sizes.append(1.0 / cells)
        errors.append(_error(basis, theta, exact))
    # measured: 1.1e-3, 1.6e-4, 2.0e-5 (slope 2.9, tending to 3 for Q2)
    assert errors[-1] < 3e-5
    assert 2.7 < _slope(sizes, errors) < 3.3


def test_slab_with_face_flux_and_convection_is_linear_to_round_off():
    # flux q into the face z = 0, convection h at the back z = −L, adiabatic cylinders:
    # θ(z) = q / h + q (z + L) / k, in the Q2 space exactly
    length, k, h, q = 0.03, 10.0, 1600.0, 1e5
    basis, theta = _rectangle(np.linspace(R_I, 0.040, 4), np.linspace(-length, 0.0, 4), k, {
        "top": (0.0, lambda r, z: q + 0 * r), "bottom": (h, _zero)})
    exact = q / h + q * (basis.doflocs[1] + length) / k
    np.testing.assert_allclose(theta, exact, rtol=1e-11)


def test_harmonic_field_with_face_flux_and_side_convection_third_order():
    # θ = T0 e^(β z) J0(β r) solves the axisymmetric Laplace equation; the face flux, the side
    # convection's liquid temperature and the bore and back fluxes are its own data
    a, b, length, k, h, beta, scale = R_I, 0.040, 0.02, 10.0, 1500.0, 150.0, 20.0

    def exact(r, z):
        return scale * np.exp(beta * z) * j0(beta * r)

    def d_r(r, z):
        return -scale * beta * np.exp(beta * z) * j1(beta * r)

    def d_z(r, z):
        return beta * exact(r, z)

    sides = {"top": (0.0, lambda r, z: k * d_z(r, z)),
             "bottom": (0.0, lambda r, z: -k * d_z(r, z)),
             "inner": (0.0, lambda r, z: -k * d_r(r, z)),
             "outer": (h, lambda r, z: h * exact(r, z) + k * d_r(r, z))}
    sizes, errors = [], []
    for cells in (2, 4, 8):
        basis, theta = _rectangle(np.linspace(a, b, cells + 1),
                                  np.linspace(-length, 0.0, 2 * cells + 1), k, sides)
        sizes.append(1.0 / cells)
        errors.append(_error(basis, theta, exact))
    # measured: 4.1e-3, 5.3e-4, 6.7e-5 (slope 3.0)
    assert errors[-1] < 1e-4
    assert 2.8 < _slope(sizes, errors) < 3.3


RADII = np.linspace(R_I, R_O, 17)
HEAT_FLUX = 1e5 * (1.0 + 2.0 * (RADII - R_I) / (R_O - R_I)) ** 2   # W/m², hotter outside


@pytest.fixture(scope="module")
def model():
    return RingsModel(R_I, R_O, cells=6)


@pytest.fixture(scope="module")
def rings(model):
    return model.conduction(1600.0, 1100.0)


def test_heat_into_the_two_rings_is_the_face_heat_to_round_off(rings):
    state = rings.solve(RADII, HEAT_FLUX, T_S)
    # the flux piecewise linear between RADII: 2π ∫ Φ r dr segment by segment, exactly
    r0, r1, f0, f1 = RADII[:-1], RADII[1:], HEAT_FLUX[:-1], HEAT_FLUX[1:]
    exact = 2 * math.pi * np.sum((r1 - r0) * (f0 * (2 * r0 + r1) + f1 * (r0 + 2 * r1)) / 6)
    assert state.heat_into_faces == pytest.approx(exact, rel=1e-13)
    total = state.heat_rotating_ring + state.heat_stationary_ring
    assert total == pytest.approx(state.heat_into_faces, rel=1e-10)
    assert state.heat_rotating_ring > 0 and state.heat_stationary_ring > 0
    # and node by node on the strip: the two faces' reactions add up to the flux's load there
    load = rings.model.flux_load(RADII)[0] @ HEAT_FLUX
    rise = rings.rise(load)
    strip = rings.model.trace.dofs
    reactions = sum(rings.ring_matrices[ring] @ rise for ring in ("rotating", "stationary"))
    np.testing.assert_allclose(reactions[strip], load[strip], rtol=0, atol=1e-10 * load.max())


def test_each_rings_reaction_is_what_its_wetted_surfaces_give_to_the_liquid(model, rings):
    state = rings.solve(RADII, HEAT_FLUX, T_S)
    for ring in ("rotating", "stationary"):
        facets = FacetBasis(model.rings.mesh, ElementQuad2(), intorder=6,
                            facets=model.rings.convection_facets[ring])
        field = np.zeros(model.basis.N)
        field[model.nodes[ring]] = getattr(state, f"{ring}_temperature") - T_S

        @Functional
        def convected(w):
            return rings.convection[ring] * w.rise * w.x[0]

        loss = 2 * math.pi * convected.assemble(facets, rise=facets.interpolate(field))
        assert getattr(state, f"heat_{ring}_ring") == pytest.approx(loss, rel=1e-9)


def test_an_adiabatic_rotating_ring_passes_all_heat_to_the_stationary_ring(model):
    state = model.conduction(0.0, 1000.0).solve(RADII, HEAT_FLUX, T_S)
    assert abs(state.heat_rotating_ring) < 1e-10 * state.heat_into_faces
    assert state.heat_stationary_ring == pytest.approx(state.heat_into_faces, rel=1e-10)


def test_face_response_matrix_reproduces_the_solve(rings):
    state = rings.solve(RADII, HEAT_FLUX, T_S)
    response = rings.face_response(RADII)
    assert response.shape == (RADII.size, RADII.size)
    np.testing.assert_allclose(T_S + response @ HEAT_FLUX, state.face_temperature, rtol=1e-13)
    # a liquid 10 K warmer shifts every ring temperature by 10 K, and nothing else
    warmer = rings.solve(RADII, HEAT_FLUX, T_S + 10.0)
    np.testing.assert_allclose(warmer.face_temperature - state.face_temperature, 10.0,
                               rtol=1e-11)
    assert warmer.heat_into_faces == pytest.approx(state.heat_into_faces, rel=1e-14)


@pytest.mark.parametrize("convection", [(2400.0, 700.0), (0.0, 1000.0), (16000.0, 11000.0)])
def test_other_convection_through_the_factorisation_is_the_factorised_problem(model, rings,
                                                                              convection):
    """``at``'s low-rank change on the wetted dofs against a fresh factorisation of the same
    coefficients: fields, face and deformation responses, and the rings' heat to round-off
    (a tenfold change and one to an adiabatic rotating ring included)."""
    changed, factorised = rings.at(*convection), model.conduction(*convection)
    one, other = changed.solve(RADII, HEAT_FLUX, T_S), factorised.solve(RADII, HEAT_FLUX, T_S)
    for ring in ("rotating", "stationary"):
        np.testing.assert_allclose(getattr(one, f"{ring}_temperature") - T_S,
                                   getattr(other, f"{ring}_temperature") - T_S, rtol=1e-9,
                                   atol=1e-11 * (other.temperature_max - T_S))
        assert getattr(one, f"heat_{ring}_ring") == pytest.approx(
            getattr(other, f"heat_{ring}_ring"), rel=1e-9, abs=1e-11 * other.heat_into_faces)
    np.testing.assert_allclose(changed.face_response(RADII), factorised.face_response(RADII),
                               rtol=1e-10)
    for part, expected in zip(changed.deformation_response(RADII),
                              factorised.deformation_response(RADII)):
        np.testing.assert_allclose(part, expected, rtol=1e-9, atol=1e-12 * np.abs(expected).max())
    # and far from the base it is not the base's answer: the test can fail
    assert not np.allclose(changed.face_response(RADII), rings.face_response(RADII), rtol=1e-3)
    # a conduction made by ``at`` passes its own factorised base on
    assert changed.at(1600.0, 1100.0).face_response(RADII) == pytest.approx(
        rings.face_response(RADII), rel=1e-10)


def test_the_flux_is_constant_beyond_the_first_and_last_radius(rings):
    uniform = rings.solve([0.034], [3e5], T_S)
    inside = rings.solve([0.033, 0.035, 0.036], [3e5, 3e5, 3e5], T_S)
    assert uniform.heat_into_faces == pytest.approx(3e5 * math.pi * (R_O ** 2 - R_I ** 2),
                                                   rel=1e-13)
    assert inside.heat_into_faces == pytest.approx(uniform.heat_into_faces, rel=1e-13)
    np.testing.assert_allclose(inside.stationary_temperature, uniform.stationary_temperature,
                               rtol=1e-12)
    # a step in the flux: 2π ∫ r dr of each constant end and of the linear ramp, exactly
    step = rings.solve([0.033, 0.036], [1e5, 4e5], T_S)
    a, b = 0.033, 0.036
    ramp = 2 * math.pi * (b - a) * (1e5 * (2 * a + b) + 4e5 * (a + 2 * b)) / 6
    ends = math.pi * (1e5 * (a ** 2 - R_I ** 2) + 4e5 * (R_O ** 2 - b ** 2))
    assert step.heat_into_faces == pytest.approx(ramp + ends, rel=1e-13)


def test_the_flux_between_radii_is_piecewise_linear_exactly(rings):
    # the same linear flux given at 2 and at 9 unevenly spaced radii: one problem
    coarse = np.array([R_I, R_O])
    fine = R_I + (R_O - R_I) * np.sort(np.r_[0.0, 1.0, np.random.default_rng(1).random(7)])

    def flux(r):
        return 5e4 + 3e7 * (r - R_I)

    two = rings.solve(coarse, flux(coarse), T_S)
    nine = rings.solve(fine, flux(fine), T_S)
    np.testing.assert_allclose(nine.rotating_temperature, two.rotating_temperature, rtol=1e-12)
    assert nine.heat_into_faces == pytest.approx(two.heat_into_faces, rel=1e-13)


def test_uniform_flux_conductance_is_heat_over_mean_rise(rings):
    state = rings.solve(RADII, np.full(RADII.size, 2e5), T_S)
    conductance = rings.uniform_flux_conductance()
    assert conductance == pytest.approx(
        state.heat_into_faces / (state.temperature_mean - T_S), rel=1e-12)
    assert state.temperature_max >= state.face_temperature.max()


def test_ring_mesh_cells_are_meshio_quad9(model):
    for ring in ("rotating", "stationary"):
        points, cells = model.points(ring), model.quad9[ring]
        corners = points[cells[:, :4]]
        np.testing.assert_allclose(points[cells[:, 4:8]],
                                   0.5 * (corners + np.roll(corners, -1, axis=1)), atol=1e-15)
        np.testing.assert_allclose(points[cells[:, 8]], corners.mean(axis=1), atol=1e-15)
        section = {"rotating": ROTATING_RING, "stationary": STATIONARY_RING}[ring]
        r, z = points.T
        assert r.min() == section.inner_radius and r.max() == section.outer_radius
        assert np.ptp(z) == pytest.approx(section.length, rel=1e-14)
        # counterclockwise in (r, z)
        d1, d2 = corners[:, 1] - corners[:, 0], corners[:, 3] - corners[:, 0]
        assert np.all(d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0] > 0)


@pytest.mark.parametrize("field, value", [
    ("inner_radius", -0.01), ("outer_radius", -0.02), ("length", 0.0), ("conductivity", -10.0),
    ("expansion", math.nan), ("youngs_modulus", 0.0), ("poisson_ratio", 0.5),
    ("poisson_ratio", "0.2")])
def test_bad_ring_section_names_the_field(field, value):
    values = {"inner_radius": 0.0315, "outer_radius": 0.040, "length": 0.03,
              "conductivity": 10.0, "expansion": 4.9e-6, "youngs_modulus": 1.3e10,
              "poisson_ratio": 0.2, field: value}
    with pytest.raises(ParameterError) as error:
        RingSection(**values)
    assert error.value.parameter == field


@pytest.mark.parametrize("ring, field, value", [
    ("rotating", "inner_radius", 0.032), ("stationary", "outer_radius", 0.037)])
def test_rings_that_do_not_cover_the_strip_are_refused(ring, field, value):
    sections = {"rotating": ROTATING_RING, "stationary": STATIONARY_RING}
    values = {**sections[ring].__dict__, field: value}
    sections[ring] = RingSection(**values)
    with pytest.raises(ParameterError, match=f"{ring}.{field}") as error:
        RingsModel(R_I, R_O, **sections, cells=2)
    assert error.value.parameter == f"{ring}.{field}"
    assert error.value.value == value


def test_bad_conduction_inputs_name_the_argument(model):
    with pytest.raises(ParameterError) as error:
        model.conduction(-1.0, 1000.0)
    assert error.value.parameter == "convection_rotating"
    with pytest.raises(ParameterError, match="both 0"):
        model.conduction(0.0, 0.0)
    with pytest.raises(ParameterError) as error:
        RingsModel(R_I, R_O, cells=0)
    assert error.value.parameter == "cells"
    with pytest.raises(ParameterError) as error:
        RingsModel(R_I, R_O, corner_levels=-1)
    assert error.value.parameter == "corner_levels"
    rings = model.conduction(1000.0, 1000.0)
    for radii in ([], [0.030, R_O], [R_I, 0.038], [R_I, 0.034, 0.033, R_O], [[R_I, R_O]]):
        with pytest.raises(ParameterError) as error:
            rings.face_response(radii)
        assert error.value.parameter == "radii"
    with pytest.raises(ParameterError) as error:
        rings.solve(RADII, HEAT_FLUX[:-1], T_S)
    assert error.value.parameter == "flux"
    with pytest.raises(ParameterError) as error:
        rings.solve(RADII, HEAT_FLUX, -5.0)
    assert error.value.parameter == "sealed_temperature"


def _mean_face_temperature(cells, corner_levels):
    rings = RingsModel(R_I, R_O, cells=cells, corner_levels=corner_levels)
    return rings.conduction(1600.0, 1100.0).solve(RADII, HEAT_FLUX, T_S).temperature_mean


def test_two_ring_model_converges_at_first_order_set_by_the_strip_corners():
    # where the strip ends the rings meet in re-entrant corners (T ~ ρ^0.52): on uniform meshes
    # the mean face temperature converges at about first order, measured from successive
    # refinements (3 → 6 → 12 → 24 cells on the strip: differences 0.60, 0.33, 0.18 K)
    means = [_mean_face_temperature(cells, 0) for cells in (3, 6, 12)]
    order = math.log2(abs(means[1] - means[0]) / abs(means[2] - means[1]))
    assert 0.7 < order < 1.5


def test_corner_grading_takes_the_error_down_by_more_than_an_order_of_magnitude():
    # the same refinement on meshes halved 6 times towards the corners (the default): the
    # differences 0.016, 0.008 K (2 → 4 → 8 cells) against 0.33 K (6 → 12 uniform cells,
    # 5481 nodes; graded 8 cells: 7969 nodes)
    uniform = abs(_mean_face_temperature(12, 0) - _mean_face_temperature(6, 0))
    default = _mean_face_temperature(8, 6)
    graded = abs(default - _mean_face_temperature(4, 6))
    assert graded < uniform / 20
    assert graded < 2e-4 * (default - T_S)


def test_thin_rings_conduct_as_two_fins_in_parallel():
    # rings as wide as the strip, 1 mm thick: each is a fin with an adiabatic tip (its back),
    # losing heat from its outer cylinder, G = sqrt(h P k A) tanh(m L), m = sqrt(h P / (k A)),
    # P = 2π b, A = π (b² − a²); in parallel at the face, H = G_rot + G_stat. The fin neglects the
    # radial temperature drop across the wall (Biot h t / k = 0.03 and 0.008 here), which the
    # section resolves: measured 0.36 % below the fins on every mesh of 2 to 8 strip cells
    a, b = 0.034, 0.035
    rotating = RingSection(a, b, 0.030, 50.0, 4.9e-6, 1.3e10, 0.2)
    stationary = RingSection(a, b, 0.010, 120.0, 4.3e-6, 4.1e11, 0.15)
    convection = {"rotating": 1500.0, "stationary": 1000.0}

    def fin(section, h):
        perimeter, area = 2 * math.pi * b, math.pi * (b ** 2 - a ** 2)
        m = math.sqrt(h * perimeter / (section.conductivity * area))
        return (math.sqrt(h * perimeter * section.conductivity * area)
                * math.tanh(m * section.length))

    fins = {"rotating": fin(rotating, convection["rotating"]),
            "stationary": fin(stationary, convection["stationary"])}
    rings = RingsModel(a, b, rotating=rotating, stationary=stationary,
                       cells=2).conduction(*convection.values())
    conductance = rings.uniform_flux_conductance()
    assert conductance == pytest.approx(sum(fins.values()), rel=0.01)
    assert conductance < sum(fins.values())
    state = rings.solve([a], [1e5], T_S)
    share = fins["rotating"] / sum(fins.values())
    assert state.heat_rotating_ring / state.heat_into_faces == pytest.approx(share, abs=0.005)


def test_faces_beyond_the_strip_are_separate_boundaries():
    # both rings overhang the strip on both sides: the faces share only the strip's nodes, and
    # beyond r_o both faces are wetted (the sealed side), inside r_i both adiabatic
    rotating = RingSection(0.030, 0.040, 0.020, 10.0, 4.9e-6, 1.3e10, 0.2)
    stationary = RingSection(0.029, 0.039, 0.010, 120.0, 4.3e-6, 4.1e11, 0.15)
    model = RingsModel(R_I, R_O, rotating=rotating, stationary=stationary, cells=6)
    mesh = model.rings.mesh
    shared = np.intersect1d(model.nodes["rotating"], model.nodes["stationary"])
    np.testing.assert_array_equal(np.sort(model.trace.dofs), shared)
    for ring, section in (("rotating", rotating), ("stationary", stationary)):
        ends = mesh.p[:, mesh.facets[:, model.rings.convection_facets[ring]]]
        r_mid, z_mid = ends.mean(axis=1)
        on_cylinder = np.isclose(r_mid, section.outer_radius)
        assert np.all(on_cylinder | (np.isclose(z_mid, 0.0, atol=1e-12) & (r_mid > R_O)))
        lengths = np.hypot(*(ends[:, 1] - ends[:, 0]))
        assert lengths.sum() == pytest.approx(section.length + section.outer_radius - R_O,
                                              rel=1e-12)
    state = model.conduction(1600.0, 1100.0).solve(RADII, HEAT_FLUX, T_S)
    assert (state.heat_rotating_ring + state.heat_stationary_ring
            == pytest.approx(state.heat_into_faces, rel=1e-10))


def test_a_seal_pressurised_at_its_bore_is_cooled_at_its_bore():
    # the sealed liquid inside: the bores and the faces inside r_i are the wetted surfaces, the
    # outer ones adiabatic; the heat then leaves through the bores (their temperature nearer T_s)
    rotating = RingSection(0.030, 0.040, 0.020, 10.0, 4.9e-6, 1.3e10, 0.2)
    stationary = RingSection(0.029, 0.039, 0.010, 120.0, 4.3e-6, 4.1e11, 0.15)
    outside, inside = (RingsModel(R_I, R_O, rotating=rotating, stationary=stationary, cells=6,
                                  wetted=wetted) for wetted in ("outer", "inner"))
    mesh = inside.rings.mesh
    for ring, section in (("rotating", rotating), ("stationary", stationary)):
        ends = mesh.p[:, mesh.facets[:, inside.rings.convection_facets[ring]]]
        r_mid, z_mid = ends.mean(axis=1)
        on_bore = np.isclose(r_mid, section.inner_radius)
        assert np.all(on_bore | (np.isclose(z_mid, 0.0, atol=1e-12) & (r_mid < R_I)))
        lengths = np.hypot(*(ends[:, 1] - ends[:, 0]))
        assert lengths.sum() == pytest.approx(section.length + R_I - section.inner_radius,
                                              rel=1e-12)
    hot_outside, hot_inside = (model.conduction(1600.0, 1100.0).solve(RADII, HEAT_FLUX, T_S)
                               for model in (outside, inside))
    for state in (hot_outside, hot_inside):
        assert (state.heat_rotating_ring + state.heat_stationary_ring
                == pytest.approx(state.heat_into_faces, rel=1e-10))
    # the face runs cooler at the wetted edge: r_o when wetted outside, r_i inside
    assert hot_outside.face_temperature[-1] < hot_outside.face_temperature[0]
    assert hot_inside.face_temperature[0] < hot_inside.face_temperature[-1]
    with pytest.raises(ParameterError) as error:
        RingsModel(R_I, R_O, wetted="both")
    assert error.value.parameter == "wetted"
