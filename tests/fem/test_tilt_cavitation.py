"""The tilt coefficients of a cavitating film: the stiffness against central differences of the
nonlinear solve of the tilted face, the damping against the squeeze response of the film with its
cavitated set frozen, solved here on its own."""

import math

import numpy as np
import pytest
from scipy.sparse.linalg import spsolve
from skfem import LinearForm

from fem import BoundaryPressures, FaceGeometry, FilmModel, Fluid, MeshOptions
from fem.film.assembly import assemble_reynolds
from fem.film.coefficients import COORDINATES, generalized_forces, tilt_gap_change
from fem.film.jfo import solve_mass_conserving
from fem.film.pressure import solve_pressure
from fem.film.transport import film_content_transport
from sealio.speeds import speed_rad_s

R_I, R_O = 0.0315, 0.0375
PRESSURES = BoundaryPressures(1.0e5, 5.0e5)
SPEED = speed_rad_s(1600)
#: one wave: no symmetry, every entry of K and C non-zero
FACE = FaceGeometry(R_I, R_O, 3.43e-6, coning=1.5e-4, waviness_amplitude=0.5e-6,
                    waviness_count=1)
ORDERS = {"jfo": 1, "reynolds": 2}


def _model(cavitation):
    return FilmModel(FACE, Fluid(0.03, 0.0, cavitation), PRESSURES,
                     MeshOptions(8, 96, order=ORDERS[cavitation]))


def _tilted_forces(model, film, change):
    """(F, M_y, M_z) of the nonlinear film with the gap change, started from ``film``, and the
    nodes whose cavitated state differs from ``film``'s."""
    system = assemble_reynolds(model.face, model.fluid, film.speed, model.basis,
                               gap_change=change)
    interior = system.interior_dofs
    if model.fluid.mass_conserving:
        solution = solve_mass_conserving(
            system, film_content_transport(system), model.fluid, model.pressures,
            (film.pressure[interior], film.film_fraction[interior]))
        pressure, cavitated = solution.pressure, solution.cavitated
    else:
        pressure, solution = solve_pressure(system, model.fluid, model.pressures,
                                            film.pressure[interior])
        cavitated = np.zeros(system.basis.N, dtype=bool)
        cavitated[interior] = solution.active
    return generalized_forces(system, pressure), int(np.sum(cavitated != film.cavitated))


def _central_differences(model, film, step):
    """−∂Q/∂q by central differences, each coordinate stepped by ``step`` h0 of gap at the
    outer radius (z by step h0, a tilt by step h0 / r_o), and the nodes that switched."""
    columns, switched = [], 0
    for name in COORDINATES:
        amount = step * FACE.film_thickness / (1.0 if name == "z" else R_O)
        (opened, first), (closed, second) = (
            _tilted_forces(model, film, tilt_gap_change(**{name: sign * amount}))
            for sign in (1.0, -1.0))
        columns.append(-(opened - closed) / (2.0 * amount))
        switched += first + second
    return np.array(columns).T, switched


@pytest.mark.parametrize("cavitation", ["jfo", "reynolds"])
def test_the_stiffness_is_the_derivative_of_the_nonlinear_film(cavitation):
    # Steps of 1e-4 and 2e-4 h0 move no node in or out of the cavity (checked: the solved
    # film's force is piecewise smooth, and the linearisation holds the set): the central
    # difference then differs from K by its truncation error, c step^2 — the ratio of the two
    # errors measures the order, 2. (Beyond about 1e-3 h0 nodes switch: on the 3-wave default
    # face the difference is then 2 % off, the force's kinks, not a truncation error.)
    model = _model(cavitation)
    film = model.solve(SPEED)
    assert film.cavitation_fraction > 0.15
    stiffness = film.film_stiffness_matrix
    assert np.all(stiffness != 0.0)
    scale = np.max(np.abs(stiffness), axis=1, keepdims=True)  # each row by its largest entry
    errors = []
    for step in (2e-4, 1e-4):
        differences, switched = _central_differences(model, film, step)
        assert switched == 0, (step, switched)
        errors.append(np.linalg.norm((differences - stiffness) / scale))
    assert errors[1] < 1e-7
    assert math.log2(errors[0] / errors[1]) == pytest.approx(2.0, abs=0.15)


@LinearForm
def _tilt_source(v, w):
    x, y = w.x
    return np.array([np.ones_like(x), y, -x])[w.coordinate] * v


@pytest.mark.parametrize("cavitation", ["jfo", "reynolds"])
def test_the_damping_is_the_squeeze_response_with_the_cavitated_set_frozen(cavitation):
    # A rate q_dot_j squeezes the film by q_dot_j dh/dq_j; with the cavitated nodes held at
    # p_cav (JFO: the content of the cavity frozen, its gas taking up the change) the pressure
    # change solves the Reynolds operator on the full-film nodes. Solved here with the
    # assembled operator, spsolve and a source form of its own.
    model = _model(cavitation)
    film = model.solve(SPEED)
    system = assemble_reynolds(model.face, model.fluid, SPEED, model.basis)
    full = np.setdiff1d(system.interior_dofs, np.flatnonzero(film.cavitated))
    operator = system.operator[full][:, full].tocsc()
    sources = np.array([_tilt_source.assemble(model.basis, coordinate=j)[full]
                        for j in range(3)])
    responses = np.array([spsolve(operator, source) for source in sources])
    damping = film.film_damping_matrix
    np.testing.assert_allclose(damping, sources @ responses.T, rtol=1e-9,
                               atol=1e-12 * np.max(np.abs(damping)))
    np.testing.assert_allclose(damping, damping.T, rtol=1e-12)
    assert np.all(np.linalg.eigvalsh(damping) > 0.0)
    assert damping[0, 0] == film.damping and film.film_stiffness_matrix[0, 0] == film.stiffness
    # the cavity takes part of the face out of the squeeze: less damping than a full film
    full_film = FilmModel(FACE, Fluid(0.03, None if cavitation == "reynolds" else -1e9,
                                      cavitation),
                          PRESSURES, model.options).solve(SPEED)
    assert np.all(np.diag(damping) < np.diag(full_film.film_damping_matrix))
