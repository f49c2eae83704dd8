"""The JFO film on a 1-D strip against its semi-analytical solution; measured orders.

Strip 0 <= x <= L of one wave, h(x) = h0 − a cos(2πx/L), sliding at U along x, p = p_a at both
ends, no flow across the long sides. The film ruptures at x_c (p = p_cav, p' = 0, so the flux is
q = U h(x_c)/2), the cavity x_c..x_f carries θh = h(x_c), and the film reforms at x_f with the same
flux and p(x_f) = p_cav, p(L) = p_a; in the full film p' = 12μ (Uh/2 − q)/h³. x_c and x_f come from
root finding on those integrals (scipy), not from the solver.

Two discretisations of the strip, both assembled with ``fem.film.forms`` and solved by
``fem.film.jfo.solve_mass_conserving``:

- P1 triangles (``MeshTri.init_tensor``, one cell across). Upwinding makes the scheme first order
  where θ varies: measured slopes 0.96 (max pressure error), 1.00 (L1 error of θ), 1.02 (rupture)
  and 1.01 (reformation); the flux converges faster (about 1.9).
- Quadrilaterals aligned with the sliding direction (``MeshQuad1.init_tensor``) with
  ``fem.film.assembly.film_basis`` (Q1, vertex rule): the finite-volume scheme of the polar grid. θ
  and the rupture front stay first order (slopes 1.00 and 0.98: the upwind flux), but the
  pressure converges at second order (1.97) and so does the reformation front (2.11), which is
  found from the pressure rise beyond it; the diagonals of the triangles, which the triangle
  strip upwinds along the flow, cost it that order.

The position of a front inside its cell changes the error by a factor of up to ten from one mesh
to the next, so each size takes the worst error over five meshes of nearly that size, and the
orders are the slopes of least-squares lines through log(worst error) against log(cell size).
"""

import functools
import math

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import brentq
from skfem import Basis, ElementTriP1, MeshQuad1, MeshTri, asm

from fem import BoundaryPressures, Fluid
from fem.film import forms
from fem.film.assembly import ReynoldsSystem, film_basis
from fem.film.coefficients import mass_conserving_leakage
from fem.film.jfo import solve_mass_conserving
from fem.film.transport import film_content_transport

LENGTH, WIDTH = 0.02, 0.0025  # m
H0, AMPLITUDE = 3.43e-6, 1.0e-6  # m
SPEED = 0.02  # m/s
MU = 0.03
P_A, P_CAV = 1.0e5, 0.0
FLUID = Fluid(viscosity=MU, cavitation_pressure=P_CAV)


def gap(x):
    return H0 - AMPLITUDE * np.cos(2.0 * np.pi * x / LENGTH)


def pressure_gradient(x, film_content):
    """p' in a full film carrying the flux q = U h_m / 2, h_m = ``film_content`` (m)."""
    return 6.0 * MU * SPEED * (gap(x) - film_content) / gap(x) ** 3


def _integral(start, end, film_content):
    return quad(pressure_gradient, start, end, args=(film_content,), epsabs=1e-9, epsrel=1e-11,
                limit=200)[0]


@functools.cache
def fronts():
    """(x_c, x_f), m."""
    rupture = brentq(lambda x: _integral(0.0, x, gap(x)) - (P_CAV - P_A), 1e-9, LENGTH / 2,
                     xtol=1e-15)
    content = gap(rupture)
    # θ = h_m/h <= 1 needs h >= h_m: the film reforms before the gap closes to h_m again
    reformation = brentq(lambda x: _integral(x, LENGTH, content) - (P_A - P_CAV), rupture,
                         LENGTH - rupture, xtol=1e-15)
    return rupture, reformation


def reference_pressure(x):
    rupture, reformation = fronts()
    content = gap(rupture)
    if x <= rupture:
        return P_A + _integral(0.0, x, content)
    if x < reformation:
        return P_CAV
    return P_CAV + _integral(reformation, x, content)


def reference_film_fraction(x):
    rupture, reformation = fronts()
    return np.where((x > rupture) & (x < reformation), gap(rupture) / gap(x), 1.0)


def strip_system(cells, kind="triangle"):
    """The strip assembled with fem.film.forms on a structured mesh, ``cells`` along x, one across:
    P1 triangles (``kind`` "triangle") or Q1 quadrilaterals with the vertex rule ("quad")."""
    x_nodes, y_nodes = np.linspace(0.0, LENGTH, cells + 1), np.array([0.0, WIDTH])
    if kind == "quad":
        mesh = MeshQuad1.init_tensor(x_nodes, y_nodes)
        basis = film_basis(mesh)
    else:
        mesh = MeshTri.init_tensor(x_nodes, y_nodes)
        basis = Basis(mesh, ElementTriP1(), intorder=2)
    x, _ = np.asarray(basis.global_coordinates())
    thickness = gap(x)
    velocity = np.array([np.full_like(x, SPEED), np.zeros_like(x)])

    def end(at):
        return basis.get_dofs(mesh.facets_satisfying(lambda p: np.isclose(p[0], at),
                                                     boundaries_only=True)).all()

    inlet, outlet = end(0.0), end(LENGTH)
    interior = np.setdiff1d(np.arange(basis.N), np.concatenate((inlet, outlet)))
    return ReynoldsSystem(
        basis=basis,
        operator=asm(forms.film_conductance, basis, conductance=thickness ** 3 / (12 * MU)).tocsr(),
        rhs=asm(forms.couette_flow, basis, film_thickness=thickness, sliding_velocity=velocity),
        area=asm(forms.unit_source, basis),
        film_thickness=thickness,
        sliding_velocity=velocity,
        viscosity=np.full_like(x, MU),
        inner_dofs=inlet, outer_dofs=outlet, interior_dofs=interior)


def solve_strip(cells, kind="triangle"):
    system = strip_system(cells, kind)
    transport = film_content_transport(system)
    return system, transport, solve_mass_conserving(system, transport, FLUID,
                                                    BoundaryPressures(P_A, P_A))


def _errors(cells, kind):
    """Relative max pressure error, L1 error of θ / L, |x_c,h − x_c| / L, |x_f,h − x_f| / L."""
    system, transport, solution = solve_strip(cells, kind)
    x, y = system.basis.doflocs
    rupture, reformation = fronts()
    peak = max(reference_pressure(s) for s in np.linspace(0.0, LENGTH, 801))
    pressure_error = max(abs(p - reference_pressure(s)) for p, s in zip(solution.pressure, x))

    edge = np.flatnonzero(y == 0.0)
    edge = edge[np.argsort(x[edge])]
    nodes, pressure = x[edge], solution.pressure[edge]
    film_fraction, cavitated = solution.film_fraction[edge], solution.cavitated[edge]
    fine = np.linspace(0.0, LENGTH, 200_001)
    film_error = np.trapezoid(np.abs(np.interp(fine, nodes, film_fraction)
                                     - reference_film_fraction(fine)), fine)
    # rupture: 1 − θ grows linearly from x_c; extrapolate it from the first two cavity nodes
    first = np.flatnonzero(cavitated)[0]
    void = 1.0 - film_fraction[first:first + 2]
    rupture_h = nodes[first] - void[0] * (nodes[first + 1] - nodes[first]) / (void[1] - void[0])
    # reformation: p − p_cav grows linearly from x_f; extrapolate it from the full film beyond
    after = np.flatnonzero(cavitated)[-1] + 2
    rise = pressure[after:after + 2] - P_CAV
    reformation_h = nodes[after] - rise[0] * (nodes[after + 1] - nodes[after]) / (rise[1] - rise[0])

    assert solution.film_fraction.min() >= 0.0 and solution.film_fraction.max() <= 1.0
    inner, outer = mass_conserving_leakage(system, transport, solution.pressure,
                                           solution.film_fraction)
    assert outer == pytest.approx(inner, rel=1e-10, abs=0.0)
    return np.array([pressure_error / peak, film_error / LENGTH,
                     abs(rupture_h - rupture) / LENGTH, abs(reformation_h - reformation) / LENGTH])


def test_reference_fronts_conserve_the_flux():
    """Rupture with zero slope and reformation with the cavity's flux: p(L) = p_a."""
    rupture, reformation = fronts()
    assert 0.05 < rupture / LENGTH < 0.2 and 0.6 < reformation / LENGTH < 0.75
    assert reference_pressure(LENGTH) == pytest.approx(P_A, rel=1e-10)
    assert pressure_gradient(rupture, gap(rupture)) == 0.0
    assert min(reference_film_fraction(np.linspace(0, LENGTH, 1001))) == pytest.approx(
        gap(rupture) / (H0 + AMPLITUDE), rel=1e-3)


def _worst_errors(kind):
    """Cell sizes / L and, per size, the worst of the four errors over five nearby meshes."""
    sizes, worst = [], []
    for cells in (64, 128, 256, 512, 1024):
        sizes.append(1.0 / cells)
        worst.append(np.max([_errors(cells + k * max(cells // 32, 1), kind) for k in range(5)],
                            axis=0))
    worst = np.array(worst)
    return worst, [np.polyfit(np.log(sizes), np.log(worst[:, k]), 1)[0] for k in range(4)]


def test_strip_converges_at_first_order_to_the_semi_analytical_solution():
    worst, slopes = _worst_errors("triangle")
    pressure, film_fraction, rupture, reformation = slopes
    assert pressure == pytest.approx(1.0, abs=0.15)
    assert film_fraction == pytest.approx(1.0, abs=0.1)
    assert rupture == pytest.approx(1.0, abs=0.15)
    assert reformation == pytest.approx(1.0, abs=0.2)
    # and small in absolute terms on the finest meshes (about a third of these)
    assert np.all(worst[-1] < [8e-3, 1.5e-3, 2e-3, 1e-3])


def test_finite_volume_strip_keeps_first_order_fronts_and_a_second_order_pressure():
    """On quadrilaterals with the vertex rule (the polar grid's scheme). Measured slopes 1.97
    (pressure), 1.00 (θ), 0.98 (rupture), 2.11 (reformation); worst errors on the finest meshes
    1.8e-5, 4.0e-4, 4.9e-4, 3.1e-6."""
    worst, slopes = _worst_errors("quad")
    pressure, film_fraction, rupture, reformation = slopes
    assert pressure == pytest.approx(2.0, abs=0.2)
    assert film_fraction == pytest.approx(1.0, abs=0.1)
    assert rupture == pytest.approx(1.0, abs=0.1)
    assert reformation == pytest.approx(2.0, abs=0.25)
    assert np.all(worst[-1] < [6e-5, 1.2e-3, 1.5e-3, 1e-5])


@pytest.mark.parametrize("kind", ["triangle", "quad"])
def test_strip_flux_is_the_couette_flux_at_rupture(kind):
    """q = U h(x_c)/2 per unit width, through both ends."""
    rupture, _ = fronts()
    flux = SPEED * gap(rupture) / 2.0 * WIDTH
    sizes, errors = [], []
    for cells in (128, 256, 512, 1024):
        system, transport, solution = solve_strip(cells, kind)
        inlet, outlet = mass_conserving_leakage(system, transport, solution.pressure,
                                                solution.film_fraction)
        # leakage is positive towards the inner circle, here the inlet at x = 0
        sizes.append(1.0 / cells)
        errors.append(abs(-inlet / flux - 1.0))
    # measured, triangles: 4.4e-5 at 128 cells to 1.1e-6 at 1024, slope 1.92 (irregular, as the
    # fronts); quadrilaterals: 1.3e-4 to 2.5e-6, slope 1.96
    assert errors[-1] < 4e-6
    assert np.polyfit(np.log(sizes), np.log(errors), 1)[0] > 1.3
