"""The operating point: closing force, the balance W(h0) + F_c(h0) = F_close, and its failures.

References: the balanced gap of parallel and coned faces from closed forms (physics.md) and
quadrature, found by scipy.optimize.brentq, independently of the Newton solver under test.
"""

import functools
import math
import re
from dataclasses import replace

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import brentq

from samples import CONED, CONING, MU, P_I, P_O, PARALLEL, PRESSURES, R_I, R_O, WAVY, coned_load

from fem import (BoundaryPressures, FilmModel, Fluid, MeshOptions, ParameterError,
                 solve_operating_point)
from fem.contact import AsperityContact, FaceContact, contact_pressure, contact_pressure_slope
from fem.operating import (ClosingForce, NoEquilibrium, balance_gap, closing_force,
                           duty_parameter, face_friction_coefficient, gap_bounds)
from sealio.speeds import speed_rad_s

AREA = math.pi * (R_O ** 2 - R_I ** 2)
CONTACT = AsperityContact(roughness=0.4e-6, asperity_density=1e10, asperity_radius=2e-5,
                          modulus=1e11, friction_coefficient=0.1)
CLOSING = ClosingForce(balance_ratio=0.75, spring_pressure=1.5e5)
F_CLOSE = AREA * (P_I + 0.75 * (P_O - P_I) + 1.5e5)
LOWER, UPPER = 1e-8, 50e-6


# -- closing force ------------------------------------------------------------------------------

@pytest.mark.parametrize("field, value", [
    ("balance_ratio", 0.0), ("balance_ratio", -0.7), ("balance_ratio", math.nan),
    ("balance_ratio", "0.75"), ("spring_pressure", -1.0), ("spring_pressure", math.inf),
    ("spring_pressure", True),
])
def test_closing_force_rejects(field, value):
    with pytest.raises(ValueError, match=field) as error:
        replace(CLOSING, **{field: value})
    assert repr(value) in str(error.value)


def test_closing_force_outside_and_inside_pressurised():
    assert closing_force(CLOSING, CONED, PRESSURES) == pytest.approx(F_CLOSE, abs=0.0, rel=1e-14)
    # pressurised at r_i: the hydraulic load acts from r_i, A [p_o + B (p_i − p_o) + p_sp]
    inside = BoundaryPressures(inner=6.0e5, outer=1.0e5)
    assert closing_force(CLOSING, CONED, inside) == pytest.approx(
        AREA * (1.0e5 + 0.75 * 5.0e5 + 1.5e5), abs=0.0, rel=1e-14)
    # B = 1 puts the sealed pressure on the whole face; equal pressures need no balance
    assert closing_force(ClosingForce(1.0, 0.0), CONED, PRESSURES) == pytest.approx(
        AREA * P_O, abs=0.0, rel=1e-14)
    for ratio in (0.6, 1.2):
        assert closing_force(ClosingForce(ratio, 2e4), CONED, BoundaryPressures(3e5, 3e5)) == (
            pytest.approx(AREA * 3.2e5, abs=0.0, rel=1e-14))


def test_closing_force_needs_absolute_pressures():
    with pytest.raises(ValueError, match="absolute"):
        closing_force(ClosingForce(0.75, 0.0), CONED, BoundaryPressures(-2e5, -1e5))


def test_gap_bounds_put_the_smallest_gap_at_smallest_gap():
    diverging = replace(WAVY, coning=-CONING, film_thickness=2e-6)
    for face in (PARALLEL, WAVY, diverging):
        lower, upper = gap_bounds(face, smallest_gap=2e-8, largest_gap=40e-6)
        assert upper == 40e-6
        smallest, _, _ = replace(face, film_thickness=lower).minimum_gap()
        assert smallest == pytest.approx(2e-8, abs=0.0, rel=1e-9)
    # the diverging face is smallest at r_o: h0 + β (r_o − r_i) − a
    assert gap_bounds(diverging)[0] == pytest.approx(1e-8 + CONING * (R_O - R_I) + 0.5e-6,
                                                     abs=0.0, rel=1e-12)
    with pytest.raises(ValueError, match="largest_gap"):
        gap_bounds(WAVY, largest_gap=0.4e-6)


# -- parallel faces: hydrostatic film, contact A p_c(h0) ----------------------------------------

def parallel_load():
    """W = ∫ p dA for p = p_i + (p_o − p_i) ln(r/r_i)/ln(r_o/r_i), integrated in closed form."""
    log_ratio = math.log(R_O / R_I)
    return P_I * AREA + (P_O - P_I) * math.pi * (R_O ** 2 - (R_O ** 2 - R_I ** 2) /
                                                  (2.0 * log_ratio))


def gw_pressure_by_quad(gap):
    sigma = CONTACT.roughness
    integral = quad(lambda u: u ** 1.5 * math.exp(-0.5 * ((u + gap) / sigma) ** 2), 0.0,
                    40.0 * sigma, epsabs=0.0, epsrel=1e-13, limit=200)[0]
    return (4.0 / 3.0 * CONTACT.modulus * math.sqrt(CONTACT.asperity_radius)
            * CONTACT.asperity_density * integral / (sigma * math.sqrt(2.0 * math.pi)))


def test_parallel_load_closed_form():
    def pressure(r):
        return P_I + (P_O - P_I) * math.log(r / R_I) / math.log(R_O / R_I)
    by_quad = quad(lambda r: 2.0 * math.pi * r * pressure(r), R_I, R_O, epsabs=0.0,
                   epsrel=1e-13)[0]
    assert parallel_load() == pytest.approx(by_quad, abs=0.0, rel=1e-12)


def parallel_reference_gap():
    return brentq(lambda h: parallel_load() + AREA * gw_pressure_by_quad(h) - F_CLOSE,
                  0.2e-6, 3e-6, xtol=1e-20, rtol=1e-14)


def hydrostatic_film(_gap):
    return parallel_load(), 0.0


def parallel_contact(gap):
    return (AREA * float(contact_pressure(CONTACT, gap)),
            -AREA * float(contact_pressure_slope(CONTACT, gap)))


def test_parallel_faces_balance_matches_the_closed_form_root():
    reference = parallel_reference_gap()
    point = balance_gap(hydrostatic_film, F_CLOSE, 3.43e-6, LOWER, UPPER, parallel_contact)
    assert abs(point.residual) <= 1e-8 * F_CLOSE
    # |R| <= 1e-8 F_close allows 2e-9 of the gap with k_asp = 2.9e9 N/m; measured 5e-10
    assert point.gap == pytest.approx(reference, abs=0.0, rel=1e-8)
    assert point.film_load == pytest.approx(parallel_load(), abs=0.0, rel=1e-14)
    assert point.contact_load == pytest.approx(F_CLOSE - parallel_load(), abs=0.0, rel=1e-7)
    assert point.film_share + point.contact_share == pytest.approx(1.0, abs=0.0, rel=1e-14)
    assert point.total_stiffness == pytest.approx(point.contact_stiffness, abs=0.0, rel=1e-14)
    print(f"parallel: h0 = {point.gap:.9g} m, contact share {point.contact_share:.4f}, "
          f"{point.iterations} iterations {point.steps}")


FLUIDS = {"reynolds": Fluid(viscosity=MU, cavitation_pressure=0.0, cavitation_model="reynolds"),
          "jfo": Fluid(viscosity=MU, cavitation_pressure=0.0, cavitation_model="jfo")}


def _check_balanced(film, model, reference):
    """What FilmModel.balance reports at the gap it found (film at that gap, F_open = F_close)."""
    assert film.operating_gap == "balanced" and film.balance_iterations >= 1
    assert film.cavitation_model == model and film.contact_model == "asperity"
    assert film.closing_force == F_CLOSE
    assert abs(film.balance_residual) <= 1e-8 * F_CLOSE
    assert film.balance_residual == film.opening_force - F_CLOSE
    assert film.opening_force == pytest.approx(film.load + film.contact_load, abs=0.0, rel=1e-15)
    assert film.contact_share == pytest.approx(film.contact_load / film.opening_force, abs=0.0,
                                               rel=1e-15)
    # the film returned is the one at the balanced gap
    np.testing.assert_allclose(film.film_thickness - film.gap, reference.node_gap_shape,
                               rtol=0.0, atol=1e-20)
    load, stiffness = reference(film.gap)
    assert film.contact_load == pytest.approx(load, abs=0.0, rel=1e-14)
    assert film.contact_stiffness == pytest.approx(stiffness, abs=0.0, rel=1e-14)
    assert film.contact_stiffness_combined == pytest.approx(film.stiffness + stiffness, abs=0.0,
                                                            rel=1e-15)


def test_parallel_faces_balance_with_the_fe_film_and_fe_contact():
    """The Reynolds film on curved P2 triangles."""
    model = FilmModel(PARALLEL, FLUIDS["reynolds"], PRESSURES, MeshOptions(4, 48, order=2),
                      contact=CONTACT)
    film = model.balance(100.0, F_CLOSE)
    reference = parallel_reference_gap()
    # measured 1.4e-7: the FE film load (8e-7 of W) and the mesh area (6e-7 of the contact) over
    # the steep asperity stiffness, 2.9e9 N/m
    assert film.gap == pytest.approx(reference, abs=0.0, rel=5e-7)
    assert abs(film.balance_residual) <= 1e-8 * F_CLOSE
    assert film.stiffness == 0.0  # parallel faces (was: below 1e-6 of the contact stiffness)
    assert film.cell_type == "triangle6"
    # the film returned is the one at the balanced gap
    np.testing.assert_allclose(film.film_thickness, film.gap, rtol=1e-14)
    _check_balanced(film, "reynolds", FaceContact.on_basis(CONTACT, PARALLEL, model.basis))


def test_parallel_faces_balance_on_the_polar_grid_converges_at_second_order():
    """The mass-conserving film on the polar grid: the trapezoidal load and the polygonal contact
    area are second order, and so is the gap. Measured 4.3e-4, 1.1e-4, 2.7e-5 (slope 2.00)."""
    reference = parallel_reference_gap()
    sizes, errors = [], []
    for radial in (4, 8, 16):
        model = FilmModel(PARALLEL, FLUIDS["jfo"], PRESSURES, MeshOptions(radial, 12 * radial),
                          contact=CONTACT)
        film = model.balance(100.0, F_CLOSE)
        assert film.cell_type == "quad" and film.stiffness == 0.0
        _check_balanced(film, "jfo", FaceContact.on_basis(CONTACT, PARALLEL, model.basis))
        sizes.append(1.0 / radial)
        errors.append(abs(film.gap / reference - 1.0))
    assert np.polyfit(np.log(sizes), np.log(errors), 1)[0] == pytest.approx(2.0, abs=0.1)
    assert errors[-1] < 4e-5


# -- coned faces: r h³ dp/dr constant, GW over the coned gap ------------------------------------

def coned_contact(h0):
    return quad(lambda r: 2.0 * math.pi * r * float(contact_pressure(CONTACT,
                                                                     h0 + CONING * (r - R_I))),
                R_I, R_O, epsabs=0.0, epsrel=1e-13)[0]


@functools.cache
def coned_reference_gap():
    return brentq(lambda h: coned_load(h) + coned_contact(h) - F_CLOSE, 0.5e-6, 3e-6,
                  xtol=1e-20, rtol=1e-14)


def _coned_model(radial, model="reynolds"):
    """The coned face on ``radial`` × 12 ``radial`` cells: curved P2 triangles for the Reynolds
    condition, the polar grid for the mass-conserving film."""
    return FilmModel(CONED, FLUIDS[model], PRESSURES, MeshOptions(radial, 12 * radial, order=2),
                     contact=CONTACT)


def _coned_balance(film_model, tolerance=1e-8, start=3.43e-6):
    """balance_gap with the model's film h0 ↦ (W, k_e) and its contact (FaceContact on the
    model's basis), at rest: the steps and a tolerance of one's own, unlike FilmModel.balance."""
    contact = FaceContact.on_basis(CONTACT, CONED, film_model.basis)

    def film(gap):
        solved = film_model.solve(0.0, gap=gap)
        return solved.load, solved.stiffness

    lower, upper = gap_bounds(CONED)
    point = balance_gap(film, F_CLOSE, start, lower, upper, contact, tolerance=tolerance)
    return point, film, contact


def test_coned_faces_balance_converges_at_fourth_order():
    reference = coned_reference_gap()
    sizes, errors = [], []
    for radial in (2, 4, 8):
        point, _, _ = _coned_balance(_coned_model(radial), tolerance=1e-12)
        sizes.append(1.0 / radial)
        errors.append(abs(point.gap / reference - 1.0))
    # measured 4.3e-4, 3.0e-5, 2.0e-6: slope 3.9, the order of the P2 load
    slope = np.polyfit(np.log(sizes), np.log(errors), 1)[0]
    print(f"coned: h0 = {reference:.9g} m, gap errors {errors}, slope {slope:.2f}")
    assert slope == pytest.approx(4.0, abs=0.3)
    assert errors[-1] < 6e-6


def test_coned_faces_balance_on_the_polar_grid_converges_at_second_order():
    """Measured 6.5e-3, 1.7e-3, 4.2e-4 on 8×96, 16×192, 32×384 (slope 1.97): the vertex rule
    sums the contact, which lies near r_i within about σ/β = 2.7 mm, at second order."""
    reference = coned_reference_gap()
    sizes, errors = [], []
    for radial in (8, 16, 32):
        film = _coned_model(radial, "jfo").balance(0.0, F_CLOSE)
        assert film.cell_type == "quad" and film.cavitation_fraction == 0.0
        sizes.append(1.0 / radial)
        errors.append(abs(film.gap / reference - 1.0))
    slope = np.polyfit(np.log(sizes), np.log(errors), 1)[0]
    assert slope == pytest.approx(2.0, abs=0.15)
    assert errors[-1] < 6e-4


@pytest.mark.parametrize("model, radial, share_tolerance", [
    ("reynolds", 4, 1e-4),
    # the polar grid's contact sum is second order and the contact hugs r_i: measured 1.8e-2 of
    # the share on 16×192 (test_coned_faces_balance_on_the_polar_grid_converges_at_second_order)
    ("jfo", 16, 3e-2)])
def test_coned_faces_share_and_total_stiffness_against_central_difference(model, radial,
                                                                          share_tolerance):
    film_model = _coned_model(radial, model)
    film = film_model.balance(0.0, F_CLOSE)
    contact = FaceContact.on_basis(CONTACT, CONED, film_model.basis)
    _check_balanced(film, model, contact)
    # a third of F_close on the asperities near r_i: a real test of both parts
    assert film.contact_share == pytest.approx(coned_contact(film.gap) / F_CLOSE, abs=0.0,
                                               rel=share_tolerance)
    assert 0.2 < film.contact_share < 0.5

    def opening_force(h0):
        return film_model.solve(0.0, gap=h0).opening_force

    step = 1e-4 * film.gap
    difference = -(opening_force(film.gap + step) - opening_force(film.gap - step)) / (
        2.0 * step)
    # measured 1.1e-7, the central difference's own error (∝ step², 1.1e-5 at 10 times the step)
    assert film.contact_stiffness_combined == pytest.approx(difference, abs=0.0, rel=1e-6)
    assert film.contact_stiffness > 10.0 * film.stiffness > 0.0


@pytest.mark.parametrize("start", [50e-6, 3.43e-6, 0.05e-6])
def test_newton_from_a_poor_start_takes_few_iterations(start):
    film_model = _coned_model(2)
    point, _, _ = _coned_balance(film_model, start=start)
    print(f"start {start:.3g} m: {point.iterations} iterations {point.steps}")
    assert abs(point.residual) <= 1e-8 * F_CLOSE
    # measured 5 (from 3.43 µm), 7 (from 0.05 µm), 8 (from 50 µm); quadratic once near
    assert point.iterations <= 10
    assert point.steps[-3:] == ("newton",) * 3
    # FilmModel.balance and solve_operating_point run the same iteration
    film = film_model.balance(0.0, F_CLOSE, start=start)
    assert film.balance_iterations == point.iterations
    assert film.gap == point.gap
    same = solve_operating_point(CONED, FLUIDS["reynolds"], PRESSURES, 0.0, F_CLOSE,
                                 MeshOptions(2, 24, order=2), contact=CONTACT, start=start)
    assert same.gap == point.gap and same.load == film.load
    # started at its own equilibrium, the balance takes no step and still says "balanced"
    again = film_model.balance(0.0, F_CLOSE, start=film.gap)
    assert again.balance_iterations == 0 and again.operating_gap == "balanced"
    assert abs(again.balance_residual) <= 1e-8 * F_CLOSE


# -- the safeguard ------------------------------------------------------------------------------

SCALE = 0.5e-6    # m, width of the arctan step
ROOT = 20e-6      # m
DROP = 0.2        # share of F_close the arctan takes off


def arctan_film(gap):
    """W = F_close (1 − c atan((h − h*)/s)): the classic function on which plain Newton from
    beyond 1.39 s diverges; root at h*."""
    x = (gap - ROOT) / SCALE
    return F_CLOSE * (1.0 - DROP * math.atan(x)), F_CLOSE * DROP / (SCALE * (1.0 + x * x))


def test_plain_newton_leaves_the_interval_on_the_arctan_film():
    gap = ROOT - 3.0 * SCALE
    for _ in range(3):
        load, stiffness = arctan_film(gap)
        gap += (load - F_CLOSE) / stiffness
    assert not LOWER < gap < UPPER


def test_bisection_keeps_newton_inside_the_bracket():
    point = balance_gap(arctan_film, F_CLOSE, ROOT - 3.0 * SCALE, LOWER, UPPER)
    print(f"arctan film: {point.iterations} iterations {point.steps}")
    assert "bisection" in point.steps
    assert abs(point.residual) <= 1e-8 * F_CLOSE
    # |atan(x)| <= 1e-8 / c: the gap within 5e-8 s of the root
    assert abs(point.gap - ROOT) <= 1e-8 / DROP * SCALE * 1.01
    assert point.steps[-1] == "newton"


def test_a_film_that_rises_with_the_gap_is_searched_towards_the_stable_root():
    # W grows with h0 (k_e < 0), F_c ∝ 1/h0: F_open = F_close at 1 µm (stable: F_open falls
    # through F_close) and at 4 µm (unstable). From 3 µm Newton points to the unstable root; the
    # sign of F_open − F_close says the faces close, and the search follows it.
    def film(gap):
        return F_CLOSE * (0.5 + gap / 10e-6), -F_CLOSE / 10e-6

    def contact(gap):
        return F_CLOSE * 0.4e-6 / gap, F_CLOSE * 0.4e-6 / gap ** 2

    point = balance_gap(film, F_CLOSE, 3.0e-6, LOWER, UPPER, contact)
    assert point.gap == pytest.approx(1.0e-6, abs=0.0, rel=1e-8)
    assert point.total_stiffness > 0.0 > point.film_stiffness
    assert point.steps[0] == "expansion"
    # beyond the unstable root the faces blow open
    with pytest.raises(NoEquilibrium, match="blow open"):
        balance_gap(film, F_CLOSE, 4.5e-6, LOWER, UPPER, contact)


# -- no equilibrium -----------------------------------------------------------------------------

def _number(message, name):
    """The number printed after ``name = `` in ``message``."""
    return float(re.search(rf"{re.escape(name)} = ([-+0-9.e]+)", message).group(1))


@pytest.mark.parametrize("fluid, options", [
    # cavitation off: either model is the plain Reynolds film (curved P2 triangles)
    (Fluid(viscosity=MU, cavitation_pressure=None), MeshOptions(2, 24, order=2)),
    # the mass-conserving film on the polar grid, fine enough for the load's 1e-4 (2.7e-5)
    (FLUIDS["jfo"], MeshOptions(32, 384)),
])
def test_the_faces_blow_open_with_a_tiny_balance_ratio_and_spring(fluid, options):
    weak = AREA * (P_I + 0.05 * (P_O - P_I))
    model = FilmModel(PARALLEL, fluid, PRESSURES, options, contact=CONTACT)
    with pytest.raises(NoEquilibrium) as error:
        model.balance(100.0, weak)
    message = str(error.value)
    assert "\n" not in message
    assert message.startswith("the faces blow open: the film carries W = ")
    # the hydrostatic load, to the accuracy of the coarse film (measured 1.3e-5)
    assert _number(message, "W") == pytest.approx(parallel_load(), abs=0.0, rel=1e-4)
    assert _number(message, "F_c") == 0.0
    # printed to 6 digits
    assert _number(message, "F_close") == pytest.approx(weak, abs=0.0, rel=5e-6)
    assert _number(message, "h0") == UPPER
    assert message.endswith("raise the balance ratio or the spring pressure")
    assert error.value.remedy == "raise"
    assert isinstance(error.value, ValueError)


@pytest.mark.parametrize("with_contact", [False, True])
def test_the_faces_close_when_the_contact_cannot_reach_the_closing_force(with_contact):
    # a soft contact: η a million times smaller carries under 1 N at the smallest gap
    soft = replace(CONTACT, asperity_density=1e4)

    def soft_contact(gap):
        return (AREA * float(contact_pressure(soft, gap)),
                -AREA * float(contact_pressure_slope(soft, gap)))

    strong = AREA * (P_I + 1.2 * (P_O - P_I) + 5e5)
    with pytest.raises(NoEquilibrium) as error:
        balance_gap(hydrostatic_film, strong, 3.43e-6, LOWER, UPPER,
                    soft_contact if with_contact else None)
    message = str(error.value)
    at_lower = soft_contact(LOWER)[0] if with_contact else 0.0
    assert "\n" not in message
    assert message.startswith("the faces close: at the smallest allowed gap, h0 = ")
    assert _number(message, "h0") == LOWER
    # printed to 6 digits
    assert _number(message, "W") == pytest.approx(parallel_load(), abs=0.0, rel=5e-6)
    assert _number(message, "F_c") == pytest.approx(at_lower, abs=0.0, rel=5e-6)
    assert _number(message, "F_open") == pytest.approx(parallel_load() + at_lower, abs=0.0,
                                                       rel=5e-6)
    assert _number(message, "F_close") == pytest.approx(strong, abs=0.0, rel=5e-6)
    assert message.endswith("lower the balance ratio or the spring pressure")
    assert error.value.remedy == "lower"


def test_a_failing_film_solver_is_reported_with_the_gap():
    def failing(gap):
        raise RuntimeError("cavitation solver: NCP residual 3.2 Pa\nafter 40 iterations")

    with pytest.raises(NoEquilibrium, match=r"^the film solver failed at h0 = 3\.43e-06 m: "
                                            r"cavitation solver: NCP residual 3\.2 Pa after 40 "
                                            r"iterations$") as error:
        balance_gap(failing, F_CLOSE, 3.43e-6, LOWER, UPPER)
    assert isinstance(error.value.__cause__, RuntimeError)
    assert error.value.remedy is None
    with pytest.raises(NoEquilibrium, match="not finite at h0 = 3.43e-06 m: W = nan N"):
        balance_gap(lambda gap: (math.nan, 1e8), F_CLOSE, 3.43e-6, LOWER, UPPER)


def test_no_convergence_is_reported():
    with pytest.raises(NoEquilibrium, match="no balance in 2 iterations"):
        balance_gap(hydrostatic_film, F_CLOSE, 3.43e-6, LOWER, UPPER, parallel_contact,
                    max_iterations=2)


@pytest.mark.parametrize("arguments, name", [
    ({"closing_force": 0.0}, "closing_force"), ({"closing_force": math.nan}, "closing_force"),
    ({"lower": -1e-8}, "lower"), ({"upper": 1e-9}, "lower must be smaller than upper"),
    ({"start": 60e-6}, "start"), ({"start": math.inf}, "start"),
    ({"tolerance": 0.0}, "tolerance"),
])
def test_balance_gap_rejects(arguments, name):
    given = {"closing_force": F_CLOSE, "start": 3.43e-6, "lower": LOWER, "upper": UPPER,
             **arguments}
    with pytest.raises(ValueError, match=name):
        balance_gap(hydrostatic_film, **given)


# -- what the designer reads --------------------------------------------------------------------

def test_friction_torque_coefficient_and_duty_parameter():
    mean = 0.5 * (R_I + R_O)
    torque = 1.2 + 0.1 * 300.0 * 0.0345  # viscous 1.2 N m, μ_c F_c r_m with F_c = 300 N
    assert face_friction_coefficient(torque, F_CLOSE, CONED) == pytest.approx(
        torque / (F_CLOSE * mean), abs=0.0, rel=1e-14)
    speed = speed_rad_s(1200)
    duty = duty_parameter(MU, speed, F_CLOSE, CONED)
    # G = μ V b / W with V = ω r_m, b = r_o − r_i; and, as A = 2π r_m b, μ ω / (2π W/A)
    assert duty == pytest.approx(MU * speed * mean * (R_O - R_I) / F_CLOSE, abs=0.0, rel=1e-14)
    assert duty == pytest.approx(MU * speed / (2.0 * math.pi * F_CLOSE / AREA), abs=0.0, rel=1e-13)
    assert duty_parameter(MU, -speed, F_CLOSE, CONED) == duty
    for name, call in (("face_load", lambda: face_friction_coefficient(torque, 0.0, CONED)),
                       ("face_load", lambda: duty_parameter(MU, speed, -1.0, CONED)),
                       ("viscosity", lambda: duty_parameter(0.0, speed, F_CLOSE, CONED))):
        with pytest.raises(ParameterError, match=name) as error:
            call()
        assert error.value.parameter == name


@pytest.mark.parametrize("model", ["reynolds", "jfo"])
def test_the_film_reports_the_asperity_friction_and_the_designers_numbers(model):
    """At the balanced gap of the coned face a third of F_close is on the asperities: their
    friction μ_c F_c r_m joins the viscous torque, and f and G use the face load F_open."""
    film = _coned_model(4, model).balance(speed_rad_s(1200), F_CLOSE)
    mean = 0.5 * (R_I + R_O)
    assert film.contact_share > 0.2
    assert film.friction_torque_contact == pytest.approx(
        CONTACT.friction_coefficient * film.contact_load * mean, abs=0.0, rel=1e-14)
    assert film.friction_torque == pytest.approx(
        film.friction_torque_couette + film.friction_torque_pressure
        + film.friction_torque_contact, abs=0.0, rel=1e-14)
    assert film.friction_torque_contact > 0.1 * film.friction_torque > 0.0
    assert film.friction_power == pytest.approx(film.friction_torque * 2.0 * math.pi * 20,
                                                abs=0.0, rel=1e-14)
    assert film.friction_coefficient == pytest.approx(
        film.friction_torque / (film.opening_force * mean), abs=0.0, rel=1e-14)
    assert film.duty_parameter == pytest.approx(
        MU * 2.0 * math.pi * 20 * mean * (R_O - R_I) / film.opening_force, abs=0.0, rel=1e-14)
    # h_min/σ: the coned face is closest at r_i, h_min = h0
    assert film.minimum_gap == film.gap
    assert film.gap_to_roughness == pytest.approx(film.gap / CONTACT.roughness, abs=0.0,
                                                  rel=1e-14)


# -- the default face: wavy, cavitating, mass-conserving ----------------------------------------

SPEED = speed_rad_s(1200)


def _default_model(radial, model="jfo"):
    return FilmModel(WAVY, FLUIDS[model], PRESSURES, MeshOptions(radial, 12 * radial),
                     contact=CONTACT)


def test_closing_force_of_the_default_face_is_the_interface_value():
    # F_close = A [p_i + B (p_o − p_i) + p_sp] with B = 0.75, p_sp = 1.5e5 Pa: 715.34 N
    assert closing_force(CLOSING, WAVY, PRESSURES) == pytest.approx(F_CLOSE, abs=0.0,
                                                                       rel=1e-14)
    assert F_CLOSE == pytest.approx(715.34, abs=0.0, rel=1e-5)


def test_default_face_balances_near_2_1_um_and_its_gap_converges_at_second_order():
    """JFO at 1200 r/min, B = 0.75, p_sp = 1.5e5 Pa, the GW contact of interface.md. Measured
    gaps 1.983, 2.083, 2.107, 2.112 µm on 4×48 … 32×384: successive differences 1.0e-7, 2.4e-8,
    4.7e-9 m, slope 2.20 (the next, to 64×768, is 1.5e-9: locally 1.7); the Richardson
    extrapolation (order 2) of the two finest is 2.113 µm; an independent solve gave about
    2.1 µm. The film carries it nearly alone: h_min/σ ≈ 4, the asperities 0.02 %."""
    sizes, gaps = [], []
    for radial in (4, 8, 16, 32):
        # each grid starts from the gap of the one before (the balance does not depend on it)
        model = _default_model(radial)
        film = model.balance(SPEED, F_CLOSE, start=gaps[-1] if gaps else None)
        assert film.cell_type == "quad" and film.cavitation_model == "jfo"
        assert abs(film.balance_residual) <= 1e-8 * F_CLOSE
        assert 0.3 < film.cavitation_fraction < 0.7
        assert film.leakage_imbalance <= 1e-10
        sizes.append(1.0 / radial)
        gaps.append(film.gap)
    differences = np.abs(np.diff(gaps))
    assert np.all(differences[1:] < differences[:-1])
    slope = np.polyfit(np.log(sizes[1:]), np.log(differences), 1)[0]
    assert 1.8 < slope < 2.6
    extrapolated = gaps[-1] + (gaps[-1] - gaps[-2]) / 3.0
    assert extrapolated == pytest.approx(2.1e-6, abs=0.0, rel=0.03)
    assert abs(gaps[-1] / extrapolated - 1.0) < 1e-3
    # what the designer reads at the finest of these
    _check_balanced(film, "jfo", FaceContact.on_basis(CONTACT, WAVY, model.basis))
    assert film.gap_to_roughness == pytest.approx((film.gap - 0.5e-6) / CONTACT.roughness,
                                                  abs=0.0, rel=1e-12)
    assert 3.5 < film.gap_to_roughness < 4.5
    assert 0.0 < film.contact_share < 1e-3


def test_default_face_total_stiffness_against_central_difference_of_full_solves():
    """k_e + k_asp at the balanced gap against −ΔF_open/Δh0 of two full JFO solves (film and
    contact) at h0 ± 1e-4 h0 on 8×96: measured agreement 3.4e-8; k_asp is 0.8 % of the sum, so
    a missing or wrong contact part would show."""
    model = _default_model(8)
    film = model.balance(SPEED, F_CLOSE)
    step = 1e-4 * film.gap

    def opening_force(gap):
        return model.solve(SPEED, gap=gap, warm=film).opening_force

    difference = -(opening_force(film.gap + step) - opening_force(film.gap - step)) / (2 * step)
    assert film.contact_stiffness_combined == pytest.approx(
        film.stiffness + film.contact_stiffness, abs=0.0, rel=1e-15)
    assert film.contact_stiffness_combined == pytest.approx(difference, abs=0.0, rel=1e-6)
    assert film.contact_stiffness > 1e-3 * film.contact_stiffness_combined


def test_warm_balance_from_a_neighbouring_speed_takes_few_iterations():
    """Measured on 16×192: 6 gap iterations (7 film solves) from the face's h0 at 1200 r/min;
    from the 1200 r/min operating point, 2 at 1250 r/min (0.08 s against 0.45 s cold), to the
    same gap within the balance tolerance."""
    model = _default_model(16)
    first = model.balance(SPEED, F_CLOSE)
    nearby = speed_rad_s(1250)
    warm = model.balance(nearby, F_CLOSE, warm=first)
    cold = model.balance(nearby, F_CLOSE)
    print(f"balance iterations: {first.balance_iterations} at 1200 r/min, then at 1250 r/min "
          f"{warm.balance_iterations} warm, {cold.balance_iterations} cold")
    assert warm.balance_iterations <= 3 < cold.balance_iterations
    # |F_open − F_close| <= 1e-8 F_close = 7e-6 N with k ≈ 2.5e8 N/m: each gap within 3e-14 m
    # of the root, 1.4e-8 of it; measured 2.8e-15 m apart
    assert warm.gap == pytest.approx(cold.gap, abs=0.0, rel=3e-8)
    np.testing.assert_allclose(warm.pressure, cold.pressure, rtol=0.0, atol=1e-5 * P_O)
    assert warm.gap != first.gap


def test_the_reynolds_condition_overstates_the_load_of_the_wavy_face():
    """physics.md: Swift–Stieber creates liquid in the cavity and overstates the load of a wavy
    face; at the same closing force its faces balance at about twice the mass-conserving gap
    (measured 4.15 µm on P2 8×96 against 2.08 µm)."""
    jfo = _default_model(8).balance(SPEED, F_CLOSE)
    reynolds = FilmModel(WAVY, FLUIDS["reynolds"], PRESSURES, MeshOptions(8, 96, order=2),
                         contact=CONTACT).balance(SPEED, F_CLOSE)
    assert reynolds.cell_type == "triangle6"
    assert reynolds.gap > 1.5 * jfo.gap
    # at the mass-conserving gap, the Reynolds film carries more than F_close
    assert FilmModel(WAVY, FLUIDS["reynolds"], PRESSURES, MeshOptions(8, 96, order=2),
                     contact=CONTACT).solve(SPEED, gap=jfo.gap).opening_force > 1.2 * F_CLOSE
