"""The film's stiffness and damping over the axial gap and the tilts (z, ay, az) against the exact
radial equations of an axisymmetric film (physics.md section 6; `radial_film`), with measured
orders, and the symmetries of a wavy face."""

import math

import numpy as np
import pytest
from skfem import Basis, ElementTriP2, Functional

from fem import BoundaryPressures, FaceGeometry, FilmModel, Fluid, MeshOptions, ParameterError
from fem.film.assembly import assemble_reynolds
from fem.film.coefficients import COORDINATES, gap_shape, tilt_gap_change
from fem.film.mesh import annulus_mesh
from radial_film import RadialFilm
from sealio.speeds import speed_rad_s

R_I, R_O, MU = 0.0315, 0.0375, 0.03
WIDTH = R_O - R_I
PRESSURES = BoundaryPressures(1.0e5, 5.0e5)
SPEED = 150.0
#: full films about an axisymmetric state: flat faces under the pressure difference (S < 0, no
#: k_zz), and a 2 -> 4 um coning that converges along the leakage (S > 0)
AXISYMMETRIC = {"flat": (3.0e-6, 0.0), "coned": (2.0e-6, 2.0e-6 / WIDTH)}
#: (fluid, mesh options of n radial cells, radial cells, expected order): the P2 Reynolds film
#: converges at order 4 in these integrals of the pressure, the JFO film's polar grid (finite
#: volumes, trapezoidal integrals) at order 2; a cavitation pressure far below the film's keeps
#: the JFO film full.
MODELS = {
    "reynolds": (Fluid(MU, None), lambda n: MeshOptions(n, 12 * n, order=2), (4, 8, 16), 4.0),
    "jfo": (Fluid(MU, -1.0e9, "jfo"), lambda n: MeshOptions(n, 12 * n, order=1), (4, 8, 16), 2.0),
}


def slope(sizes, errors) -> float:
    """The log-log slope of the errors against the cell size 1/n."""
    return float(np.polyfit(np.log(1.0 / np.asarray(sizes, float)), np.log(errors), 1)[0])


def test_the_radial_reference_is_exact_on_the_flat_annulus():
    gap = 3.0e-6
    film = RadialFilm(R_I, R_O, gap, 0.0, MU, *PRESSURES.__dict__.values())
    tilt_damping = math.pi * MU * (R_O ** 2 - R_I ** 2) ** 3 / (8.0 * gap ** 3)
    axial_damping = (3.0 * math.pi * MU / (2.0 * gap ** 3)
                     * (R_O ** 4 - R_I ** 4 - (R_O ** 2 - R_I ** 2) ** 2 / math.log(R_O / R_I)))
    assert film.tilt_damping() == pytest.approx(tilt_damping, rel=1e-12)
    assert film.axial_damping() == pytest.approx(axial_damping, rel=1e-12)
    assert film.axial_stiffness() == 0.0
    # the narrow-seal estimate -pi R^2 dp b^2 / (4 h) is within a per cent of the exact S here
    radius = 0.5 * (R_I + R_O)
    narrow = -math.pi * radius ** 2 * (PRESSURES.outer - PRESSURES.inner) * WIDTH ** 2 / (4 * gap)
    assert film.tilt_stiffness() == pytest.approx(narrow, rel=1e-2)
    assert abs(film.tilt_stiffness() / narrow - 1.0) > 1e-3


@pytest.mark.parametrize("case", AXISYMMETRIC)
def test_the_radial_reference_has_converged(case):
    gap, coning = AXISYMMETRIC[case]
    films = [RadialFilm(R_I, R_O, gap, coning, MU, PRESSURES.inner, PRESSURES.outer, points)
             for points in (48, 96)]
    for name in ("axial_stiffness", "axial_damping", "tilt_stiffness", "tilt_damping"):
        coarse, fine = (getattr(film, name)() for film in films)
        assert coarse == pytest.approx(fine, rel=1e-11, abs=0.0), name


def _film(model, case, radial):
    fluid, options, _, _ = MODELS[model]
    gap, coning = AXISYMMETRIC[case]
    face = FaceGeometry(R_I, R_O, gap, coning=coning)
    return FilmModel(face, fluid, PRESSURES, options(radial)).solve(SPEED)


@pytest.mark.parametrize("case", AXISYMMETRIC)
@pytest.mark.parametrize("model", MODELS)
def test_an_axisymmetric_full_film_converges_to_the_radial_equations(model, case):
    gap, coning = AXISYMMETRIC[case]
    reference = RadialFilm(R_I, R_O, gap, coning, MU, PRESSURES.inner, PRESSURES.outer)
    tilt_damping = reference.tilt_damping()
    exact = {"k_zz": reference.axial_stiffness(), "c_zz": reference.axial_damping(),
             "S": reference.tilt_stiffness(), "D": tilt_damping,
             "K_yz": SPEED * tilt_damping / 2.0}
    _, _, sizes, order = MODELS[model]
    errors = {name: [] for name in exact}
    for radial in sizes:
        film = _film(model, case, radial)
        K, C = film.film_stiffness_matrix, film.film_damping_matrix
        found = {"k_zz": K[0, 0], "c_zz": C[0, 0], "S": K[1, 1], "D": C[1, 1],
                 "K_yz": K[1, 2]}
        for name, value in found.items():
            if exact[name] == 0.0:
                # parallel faces: k_zz is zero exactly (the round-off rule of the stiffness)
                assert value == 0.0, name
            else:
                errors[name].append(abs(value / exact[name] - 1.0))
    for name, error in errors.items():
        if error:
            assert slope(sizes, error) == pytest.approx(order, abs=0.25), (name, error)
            assert error[-1] < (1e-4 if order == 4.0 else 2e-2), (name, error)


@pytest.mark.parametrize("model", MODELS)
def test_an_axisymmetric_full_film_has_the_structure_of_physics_md(model):
    # K = [[k_zz, 0, 0], [0, S, Omega D/2], [0, -Omega D/2, S]], C = diag(c_zz, D, D).
    # The structured mesh turns into itself by two circumferential cells, so the z-gamma blocks
    # and the asymmetric parts vanish by a discrete symmetry: only round-off remains (the
    # stiffness reports it as 0, its round-off rule; the damping keeps it, at 1e-16 of its
    # diagonal, measured). Omega D/2 is the Couette response of a tilt, exactly the squeeze
    # response turned by 90 degrees in the continuum and on the polar grid (its vertex rule
    # integrates by parts exactly); on curved P2 triangles up to quadrature error.
    film = _film(model, "coned", 8)
    K, C = film.film_stiffness_matrix, film.film_damping_matrix
    np.testing.assert_array_equal(K[0, 1:], 0.0)
    np.testing.assert_array_equal(K[1:, 0], 0.0)
    scale = math.sqrt(C[0, 0] * C[1, 1])
    assert np.max(np.abs([C[0, 1], C[0, 2], C[1, 0], C[2, 0]])) < 1e-12 * scale
    assert abs(C[1, 2]) < 1e-12 * C[1, 1] and abs(C[2, 1]) < 1e-12 * C[1, 1]
    assert K[1, 1] == pytest.approx(K[2, 2], rel=1e-10)
    assert C[1, 1] == pytest.approx(C[2, 2], rel=1e-12)
    assert K[1, 2] == pytest.approx(-K[2, 1], rel=1e-10)
    assert K[1, 2] == pytest.approx(SPEED * C[1, 1] / 2.0, rel=1e-12 if model == "jfo" else 1e-8)
    assert K[1, 2] > 0.0 and C[1, 1] > 0.0 and K[1, 1] > 0.0  # S > 0: converging coning
    np.testing.assert_allclose(film.film_moment, 0.0, atol=1e-12 * film.load * R_O)
    # k_e and c_e are the (z, z) entries, bit for bit
    assert K[0, 0] == film.stiffness and C[0, 0] == film.damping
    # the other sense of rotation turns the cross-coupling round and leaves the rest
    fluid, options, _, _ = MODELS[model]
    gap, coning = AXISYMMETRIC["coned"]
    reverse = FilmModel(FaceGeometry(R_I, R_O, gap, coning=coning), fluid, PRESSURES,
                        options(8)).solve(-SPEED)
    np.testing.assert_allclose(reverse.film_stiffness_matrix, K * [[1, 1, 1], [1, 1, -1],
                                                                   [1, -1, 1]],
                               rtol=1e-9, atol=1e-9 * np.max(np.abs(K)))
    np.testing.assert_allclose(reverse.film_damping_matrix, C, rtol=1e-9,
                               atol=1e-12 * np.max(np.abs(C)))


def test_flat_faces_have_the_closed_form_angular_damping():
    # pi mu (r_o^2 - r_i^2)^3 / (8 h^3), exactly, at order 4 on P2 (order 2 on the polar grid is
    # in the test against the radial equations, whose D is this closed form)
    gap = AXISYMMETRIC["flat"][0]
    closed = math.pi * MU * (R_O ** 2 - R_I ** 2) ** 3 / (8.0 * gap ** 3)
    sizes = (2, 4, 8)
    errors = [abs(_film("reynolds", "flat", n).film_damping_matrix[1, 1] / closed - 1.0)
              for n in sizes]
    assert slope(sizes, errors) == pytest.approx(4.0, abs=0.3)
    assert errors[-1] < 1e-5


def _wavy(model, waves, circumferential=96):
    face = FaceGeometry(R_I, R_O, 3.43e-6, coning=1.5e-4, waviness_amplitude=0.5e-6,
                        waviness_count=waves)
    fluid = Fluid(MU, 0.0, model)
    options = MeshOptions(8, circumferential, order=1 if model == "jfo" else 2)
    return FilmModel(face, fluid, PRESSURES, options).solve(speed_rad_s(1600))


@pytest.mark.parametrize("model", ["reynolds", "jfo"])
def test_three_waves_keep_the_symmetry_of_the_axisymmetric_film(model):
    # 96 cells = 3 x 32 (an even number of cells per wave, so the triangles' alternating
    # diagonals repeat too): the discrete film turns into itself by a third of a revolution,
    # cavitated set included, and a 2x2 block that commutes with that turn is [[a, b], [-b, a]].
    # What is left is round-off (measured below 1e-12 of the entries).
    film = _wavy(model, 3)
    assert film.cavitation_fraction > 0.2
    K, C = film.film_stiffness_matrix, film.film_damping_matrix
    assert K[1, 1] == pytest.approx(K[2, 2], rel=1e-9)
    assert K[1, 2] == pytest.approx(-K[2, 1], rel=1e-9)
    assert C[1, 1] == pytest.approx(C[2, 2], rel=1e-9)
    assert abs(C[1, 2]) < 1e-9 * C[1, 1]
    np.testing.assert_array_equal(K[0, 1:], 0.0)
    np.testing.assert_array_equal(K[1:, 0], 0.0)
    assert np.max(np.abs(C[0, 1:])) < 1e-9 * math.sqrt(C[0, 0] * C[1, 1])
    np.testing.assert_allclose(film.film_moment, 0.0, atol=1e-12 * film.load * R_O)
    if model == "jfo":
        # the cavity's content, carried round by the sliding face, breaks the full film's
        # K_yz = Omega D / 2 (physics.md: 4 to 5.5 times it on the default face)
        assert K[1, 2] > 2.0 * film.speed * C[1, 1] / 2.0


@pytest.mark.parametrize("model", ["reynolds", "jfo"])
def test_two_waves_decouple_the_axial_gap_but_not_the_tilt_axes(model):
    film = _wavy(model, 2)
    K = film.film_stiffness_matrix
    np.testing.assert_array_equal(K[0, 1:], 0.0)
    np.testing.assert_array_equal(K[1:, 0], 0.0)
    assert abs(K[1, 1] - K[2, 2]) > 0.05 * abs(K[1, 1])
    np.testing.assert_allclose(film.film_moment, 0.0, atol=1e-12 * film.load * R_O)


@Functional
def _moments(w):
    x, y = w.x
    return w.pressure * np.array([y, -x])[w.axis]


def test_one_wave_has_static_moments_and_couples_the_gap_with_the_tilts():
    film = _wavy("reynolds", 1)
    # an independent quadrature of the pressure field: degree 8 on the P2 mesh
    options = MeshOptions(8, 96, order=2)
    basis = Basis(annulus_mesh(R_I, R_O, options), ElementTriP2(), intorder=8)
    pressure = basis.interpolate(film.pressure)
    moments = np.array([_moments.assemble(basis, pressure=pressure, axis=axis)
                        for axis in (0, 1)])
    assert np.hypot(*moments) > 0.1 * film.load * (R_O - R_I)
    np.testing.assert_allclose(film.film_moment, moments, rtol=1e-9)
    x, y = film.center_of_pressure
    np.testing.assert_allclose(film.film_moment, [film.load * y, -film.load * x], rtol=1e-12)
    K = film.film_stiffness_matrix
    assert np.min(np.abs(K[1:, 0])) > 1e-3 * K[0, 0] * R_I


def test_the_gap_shapes_follow_the_tilt_convention():
    # a positive ay opens the gap along +y (theta = 90 degrees), a positive az along -x
    x, y = np.array([R_O, 0.0, -R_O, 0.0]), np.array([0.0, R_O, 0.0, -R_O])
    np.testing.assert_array_equal(gap_shape("z", x, y), 1.0)
    np.testing.assert_array_equal(gap_shape("ay", x, y), [0.0, R_O, 0.0, -R_O])
    np.testing.assert_array_equal(gap_shape("az", x, y), [-R_O, 0.0, R_O, 0.0])
    change = tilt_gap_change(z=1e-7, ay=2e-5, az=-3e-5)
    np.testing.assert_allclose(change(x, y), 1e-7 + 2e-5 * y + 3e-5 * x, rtol=1e-15)
    assert COORDINATES == ("z", "ay", "az")


def test_an_unknown_coordinate_and_a_tilt_that_closes_the_gap_are_refused():
    with pytest.raises(ParameterError, match="coordinate must be one of") as error:
        gap_shape("ax", np.zeros(1), np.zeros(1))
    assert error.value.parameter == "coordinate" and error.value.value == "ax"
    face = FaceGeometry(R_I, R_O, 3.0e-6)
    model = FilmModel(face, Fluid(MU, None), PRESSURES, MeshOptions(2, 24, order=2))
    # 1e-4 rad over r_o = 37.5 mm closes a 3 um gap
    with pytest.raises(ParameterError, match="must stay open") as error:
        assemble_reynolds(face, model.fluid, SPEED, model.basis,
                          gap_change=tilt_gap_change(ay=1e-4))
    assert error.value.parameter == "gap_change"


def _couette_defect(model, radial):
    """max over the interior nodes and both tilts of |Couette flow of the tilt − the other tilt's
    squeeze source turned|, relative to the largest such source."""
    from fem.film.coefficients import couette_sensitivity, generalized_weights

    fluid, options, _, _ = MODELS[model]
    face = FaceGeometry(R_I, R_O, 3.43e-6, coning=1.5e-4, waviness_amplitude=0.5e-6,
                        waviness_count=3)
    system = assemble_reynolds(face, fluid, SPEED,
                               FilmModel(face, fluid, PRESSURES, options(radial)).basis)
    interior = system.interior_dofs
    weights = generalized_weights(system)[:, interior]
    x, y = np.asarray(system.basis.global_coordinates())
    defects = [couette_sensitivity(system, gap_shape(tilt, x, y))[interior]
               - sign * SPEED / 2.0 * weights[other]
               for tilt, other, sign in (("ay", 2, 1.0), ("az", 1, -1.0))]
    return np.max(np.abs(defects)) / (SPEED / 2.0 * np.max(np.abs(weights[1:])))


def test_the_couette_source_of_a_tilt_is_the_other_tilts_squeeze_source():
    # By parts in the periodic theta (U.n = 0 on the circles): the integral of
    # (dh/dq / 2) U.grad(phi) is -(Omega/2) times that of phi d(dh/dq)/dtheta, and
    # d(r sin theta)/dtheta = r cos theta, d(-r cos theta)/dtheta = r sin theta. So the Couette
    # flow of a tilt ay is (Omega/2) g_az and that of az is -(Omega/2) g_ay at every node, for
    # any cavitated set: the Couette part of K_yz is Omega C_yy / 2 whatever the cavity (the JFO
    # film's content transport breaks it, the Swift-Stieber film's does not). Exact on the polar
    # grid (its vertex rule sums by parts exactly); on curved P2 a quadrature error, of measured
    # order 3 at the nodes.
    assert _couette_defect("jfo", 4) < 1e-13
    sizes = (2, 4, 8)
    defects = [_couette_defect("reynolds", n) for n in sizes]
    assert slope(sizes, defects) == pytest.approx(3.0, abs=0.25)
    assert defects[-1] < 1e-6
