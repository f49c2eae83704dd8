"""Mesh convergence of the mass-conserving film on the default wavy, cavitating face, and the
cross-check of its two discretisations.

Face: coned 1.5e-4 rad, 0.5 µm × 3 waves, h0 = 3.43 µm; 1 → 5 bar absolute, p_cav = 0,
μ = 0.03 Pa s, 1200 r/min (a cavity over about 40 % of the face).

- The polar grid (Q1 with the vertex rule: finite volumes), refined in both directions at a fixed
  aspect (radial × 12 radial): the load W and the leakage Q converge at second order, measured
  by the slope of the successive differences against the cell size. The stiffness k_e (the
  slope of the piecewise smooth discrete W(h0) with the cavitated set held) has no clean
  asymptotic order: it settles to a few 1e-3.
- P1 triangles on the same vertices (an external triangle annulus): their upwinded transport
  diffuses the film content radially, at a rate ∝ Δr²/Δs (Δs the circumferential step). So at a
  fixed aspect they converge at first order only, to the same limit as the polar grid; and at a
  fixed circumferential step their excess over the polar grid of the same vertices vanishes as
  Δr².

No value here comes from the code under test: the references are the finer grids themselves
(successive differences, Richardson extrapolation) and the other discretisation.
"""

from dataclasses import dataclass

import numpy as np
import pytest

from samples import PRESSURES, R_I, R_O, WAVY as FACE

from fem import FilmModel, Fluid, MeshOptions
from fem.film.mesh import annulus_mesh
from sealio.speeds import speed_rad_s

FLUID = Fluid(viscosity=0.03, cavitation_pressure=0.0, cavitation_model="jfo")
SPEED = speed_rad_s(1200)

RADIAL = (4, 8, 16, 32, 64)  # polar grids radial × 12 radial: 16 cells per wave and more


@dataclass
class Series:
    sizes: np.ndarray     # radial cell size / face width
    load: np.ndarray      # N
    stiffness: np.ndarray  # N/m
    leakage: np.ndarray   # m³/s, inwards


def _solve(radial, circumferential, triangles=False):
    options = MeshOptions(radial, circumferential, order=1)
    annulus = annulus_mesh(R_I, R_O, options) if triangles else None
    film = FilmModel(FACE, FLUID, PRESSURES, options, annulus=annulus).solve(SPEED)
    assert film.cell_type == ("triangle" if triangles else "quad")
    # mass balance and monotone film fraction on every grid
    assert film.leakage_outer == pytest.approx(film.leakage_inner, rel=1e-10, abs=0.0)
    assert 0.0 <= film.film_fraction.min() and film.film_fraction.max() <= 1.0
    assert 0.3 < film.cavitation_fraction < 0.6
    return film


def _series(grids, triangles=False):
    films = [_solve(radial, circumferential, triangles) for radial, circumferential in grids]
    return Series(np.array([1.0 / radial for radial, _ in grids]),
                  np.array([film.load for film in films]),
                  np.array([film.stiffness for film in films]),
                  np.array([film.leakage_inner for film in films]))


@pytest.fixture(scope="module")
def polar():
    return _series([(radial, 12 * radial) for radial in RADIAL])


def _slope(sizes, values):
    return np.polyfit(np.log(sizes), np.log(values), 1)[0]


def _richardson(values, order=2.0):
    """The limit from the two finest values of a sequence halving the cell size."""
    return values[-1] + (values[-1] - values[-2]) / (2.0 ** order - 1.0)


def test_polar_grid_load_and_leakage_converge_at_second_order(polar):
    """Measured W = 516.73, 525.43, 527.26, 527.82, 527.94 N and Q = 2.2481 … 2.2180e-9 m³/s on
    4×48 … 64×768. Successive differences of W 8.7, 1.8, 0.56, 0.12 N (slope 2.01), of Q
    2.3e-11 … 3.4e-13 m³/s (slope 2.00); Richardson limits 527.98 N and 2.21785e-9 m³/s."""
    for values in (polar.load, polar.leakage):
        differences = np.abs(np.diff(values))
        assert np.all(differences[1:] < differences[:-1])
        assert _slope(polar.sizes[1:], differences) == pytest.approx(2.0, abs=0.2)
    # the load rises and the leakage falls to their limits: the finest grid is within 1e-4
    # of the Richardson limit, the default 16×192 within 2e-3
    for values in (polar.load, polar.leakage):
        limit = _richardson(values)
        assert abs(values[-1] / limit - 1.0) < 1e-4
        assert abs(values[2] / limit - 1.0) < 2e-3


def test_polar_grid_stiffness_settles_without_a_clean_order(polar):
    """k_e = 7.06, 7.52, 7.769, 7.786, 7.786 e7 N/m on 4×48 … 64×768 (128×1536: 7.769e7): the
    differences fall from 6 % to 0.2 % and below, then scatter at the 0.2 % level (the slope of
    the discrete load holds the cavitated set, whose edge moves node by node)."""
    finest = polar.stiffness[-1]
    assert np.all(polar.stiffness > 0.0)
    relative = np.abs(polar.stiffness / finest - 1.0)
    assert relative[0] > 0.05 and relative[1] > 0.02  # coarse grids: percents
    assert np.all(relative[2:] < 3e-3)  # from 16×192 on: within 0.3 %


@pytest.fixture(scope="module")
def p1():
    """P1 triangles on the vertices of the polar grids 8×96 … 64×768."""
    return _series([(radial, 12 * radial) for radial in RADIAL[1:]], triangles=True)


def test_p1_triangles_converge_at_first_order_to_the_polar_limit(polar, p1):
    """Errors of W, k_e, Q against the polar grid's limits (Richardson for W and Q, the finest
    grid for k_e): measured W 29 %, 18 %, 10 %, 5.3 % (slope 0.82, 0.87 over the three finest),
    k_e 228 % … 45 %, Q 14 % … 2.5 %: first order, as the radial cell size. The first-order
    Richardson extrapolation of the two finest P1 grids lands within 0.7 % (W), 4.8 % (k_e) and
    0.27 % (Q) of the polar limits: the two discretisations share their limit, and the P1 one
    is the worse for it by an order of magnitude."""
    limits = {"load": _richardson(polar.load), "stiffness": polar.stiffness[-1],
              "leakage": _richardson(polar.leakage)}
    close = {"load": 1e-2, "stiffness": 6e-2, "leakage": 5e-3}
    for name, limit in limits.items():
        values = getattr(p1, name)
        errors = np.abs(values / limit - 1.0)
        assert np.all(errors[1:] < errors[:-1]), name
        assert 0.7 < _slope(p1.sizes[1:], errors[1:]) < 1.1, name
        extrapolated = abs(_richardson(values, order=1.0) / limit - 1.0)
        assert extrapolated < close[name], name
        assert errors[-1] > 3.0 * extrapolated, name
    # P1 overstates the load and the stiffness, understates the leakage: the radial diffusion
    # of the content smears the cavity
    assert np.all(p1.load > limits["load"]) and np.all(p1.leakage < limits["leakage"])


def test_p1_excess_over_the_polar_grid_of_the_same_vertices_vanishes_as_the_radial_step_squared():
    """At 96 cells around (32 per wave), radial 16, 32, 64: the P1 load exceeds the polar grid's
    of the same vertices by 52.2, 14.6, 3.66 N (slope 1.92; the leakage falls short by 1.1e-10 …
    1.1e-11 m³/s, slope 1.67): the numerical radial diffusion ∝ Δr²/Δs of the triangles' upwinded
    transport, which the polar grid does not have."""
    grids = [(radial, 96) for radial in (16, 32, 64)]
    triangles, polar = _series(grids, triangles=True), _series(grids)
    excess = triangles.load - polar.load
    shortfall = polar.leakage - triangles.leakage
    assert np.all(excess > 0.0) and np.all(shortfall > 0.0)
    assert _slope(polar.sizes, excess) == pytest.approx(2.0, abs=0.2)
    assert _slope(polar.sizes, shortfall) == pytest.approx(1.8, abs=0.3)
    # and the polar grid itself hardly moves under the same radial refinement
    assert np.ptp(polar.load) < 0.03 * excess[0]
