"""Leakage of the mass-conserving film: the discrete mass balance, and the closed form of a face
with waviness and no coning, which the Reynolds (Swift–Stieber) condition misses by far. On the
polar grid (the default of the mass-conserving film) and on P1 triangles of the same vertices."""

import math
from dataclasses import replace

import numpy as np
import pytest

from samples import H0, MU, PRESSURES, R_I, R_O, WAVY

from fem import FaceGeometry, Fluid, MeshOptions, solve_film
from fem.film.mesh import annulus_mesh
from sealio.speeds import speed_rad_s

FLUID = Fluid(viscosity=MU, cavitation_pressure=0.0, cavitation_model="jfo")
REYNOLDS = replace(FLUID, cavitation_model="reynolds")
WAVY_ONLY = FaceGeometry(R_I, R_O, H0, waviness_amplitude=1.0e-6, waviness_count=3)


def _triangles(options):
    return annulus_mesh(R_I, R_O, replace(options, order=1))


@pytest.mark.parametrize("kind", ["polar", "triangles"])
@pytest.mark.parametrize("face, speed", [
    (WAVY, speed_rad_s(1200)), (WAVY, speed_rad_s(3000)), (WAVY_ONLY, speed_rad_s(1200)),
    (FaceGeometry(R_I, R_O, H0, coning=-5e-5, waviness_amplitude=1.0e-6, waviness_count=5),
     speed_rad_s(-800)),
])
def test_inner_and_outer_leakage_balance_in_a_cavitating_film(face, speed, kind):
    options = MeshOptions(8, 120, order=1)
    annulus = None if kind == "polar" else _triangles(options)
    film = solve_film(face, FLUID, PRESSURES, speed, mesh_options=options, annulus=annulus)
    assert film.cell_type == ("quad" if kind == "polar" else "triangle")
    assert 0.1 < film.cavitation_fraction < 0.8
    # to round-off: measured at most 3e-14 over these faces, grids and speeds
    assert film.leakage_outer == pytest.approx(film.leakage_inner, rel=1e-12, abs=0.0)
    assert film.leakage_imbalance <= 1e-12
    fraction = film.film_fraction
    assert fraction.min() >= 0.0 and fraction.max() <= 1.0
    reynolds = solve_film(face, REYNOLDS, PRESSURES, speed, mesh_options=options)
    assert abs(reynolds.leakage_outer - reynolds.leakage_inner) > 0.1 * abs(film.leakage_inner)
    assert reynolds.leakage_imbalance > 0.1


def _closed_form():
    """h = h(θ): r h³ ∂p/∂r integrates over r to h³ (p_o − p_i) whatever cavitates, so
    Q = (p_o − p_i) ∫ h³ dθ / (12 μ ln(r_o/r_i)) inwards, ∫ h³ dθ = 2π (h0³ + 3/2 h0 a²)."""
    a = WAVY_ONLY.waviness_amplitude
    return ((PRESSURES.outer - PRESSURES.inner) * 2.0 * math.pi * (H0 ** 3 + 1.5 * H0 * a ** 2)
            / (12.0 * MU * math.log(R_O / R_I)))


def test_without_coning_the_leakage_integrates_the_pressure_difference_only():
    """On the polar grid. Measured relative errors 6.1e-3, 1.6e-3, 4.0e-4, 1.0e-4 on 4×48 …
    32×384: slope 1.97, set by the circumferential step (4×96 is as good as 16×96)."""
    leakage = _closed_form()
    sizes, errors = [], []
    for radial in (4, 8, 16, 32):
        film = solve_film(WAVY_ONLY, FLUID, PRESSURES, speed_rad_s(1200),
                          mesh_options=MeshOptions(radial, 12 * radial))
        assert film.cell_type == "quad"
        assert film.cavitation_fraction > 0.4
        assert film.leakage_outer == pytest.approx(film.leakage_inner, rel=1e-10, abs=0.0)
        sizes.append(1.0 / radial)
        errors.append(abs(film.leakage_inner / leakage - 1.0))
    assert errors[-1] < 1.5e-4
    assert np.polyfit(np.log(sizes), np.log(errors), 1)[0] == pytest.approx(2.0, abs=0.1)
    # the Reynolds condition destroys and creates liquid: its flows are off by more than 10x
    reynolds = solve_film(WAVY_ONLY, REYNOLDS, PRESSURES, speed_rad_s(1200),
                          mesh_options=MeshOptions(16, 192, order=1))
    assert abs(reynolds.leakage_inner / leakage - 1.0) > 10.0
    assert abs(reynolds.leakage_outer / leakage - 1.0) > 10.0


def test_without_coning_the_p1_leakage_converges_to_the_closed_form():
    """On P1 triangles of the same vertices. Measured relative errors 7.8e-3, 1.6e-3, 3.3e-4 on
    4×48, 8×96, 16×192, slope 2.3."""
    leakage = _closed_form()
    sizes, errors = [], []
    for radial in (4, 8, 16):
        options = MeshOptions(radial, 12 * radial, order=1)
        film = solve_film(WAVY_ONLY, FLUID, PRESSURES, speed_rad_s(1200), mesh_options=options,
                          annulus=_triangles(options))
        assert film.cell_type == "triangle"
        assert film.cavitation_fraction > 0.4
        sizes.append(1.0 / radial)
        errors.append(abs(film.leakage_inner / leakage - 1.0))
    assert errors[-1] < 1e-3
    assert np.polyfit(np.log(sizes), np.log(errors), 1)[0] == pytest.approx(2.3, abs=0.3)
