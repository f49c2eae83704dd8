"""fem.figures: the pressure map drawn from a FilmResult, on P2 triangles (the Reynolds film) and
on the quadrilaterals of the polar grid (the mass-conserving film)."""

import math

import numpy as np
import pytest

from samples import PRESSURES, WAVY

from fem import Fluid, MeshOptions, solve_film
from fem.figures import linear_triangles, pressure_map
from sealio.speeds import speed_rad_s


@pytest.mark.parametrize("model, cell_type, triangles_per_cell", [
    ("reynolds", "triangle6", 4), ("jfo", "quad", 2)])
def test_the_pressure_map_shows_the_film_and_its_cavitated_zone(model, cell_type,
                                                                triangles_per_cell):
    film = solve_film(WAVY, Fluid(0.03, 0.0, model), PRESSURES, speed_rad_s(1200),
                      mesh_options=MeshOptions(4, 48, order=2))
    assert film.cell_type == cell_type
    assert film.cavitation_fraction > 0.05
    figure = pressure_map(film)
    ax = figure.axes[0]
    colorbars = [axes.get_ylabel() for axes in figure.axes if axes.get_label() == "<colorbar>"]
    assert colorbars[0] == "absolute film pressure [MPa]"
    # the mass-conserving film also shows its film fraction, in a second map
    assert len(figure.axes) == (4 if model == "jfo" else 2)
    assert f"{film.load:.1f} N" in ax.get_title() and "1200 r/min" in ax.get_title()
    legend = ax.get_legend().get_texts()[0].get_text()
    assert legend == f"cavitated ({film.cavitation_fraction:.1%} of the face)"
    # the drawn triangles cover the cells: their area is the area of the mesh
    triangles = linear_triangles(film.cells)
    assert len(triangles) == triangles_per_cell * len(film.cells)
    corners = film.points[triangles]
    edges = corners[:, 1:] - corners[:, :1]
    area = 0.5 * np.abs(edges[:, 0, 0] * edges[:, 1, 1] - edges[:, 0, 1] * edges[:, 1, 0])
    polygon = 0.5 * 48 * math.sin(2 * math.pi / 48) * (WAVY.outer_radius ** 2
                                                       - WAVY.inner_radius ** 2)
    if model == "jfo":  # the two halves of each trapezoid, no gap and no overlap
        assert area.sum() == pytest.approx(polygon, abs=0.0, rel=1e-12)
    else:  # the P2 sub-triangles reach the edge nodes on the circles: a finer polygon
        assert polygon < area.sum() < math.pi * (WAVY.outer_radius ** 2
                                                 - WAVY.inner_radius ** 2)


def test_linear_triangles_rejects_other_cells():
    with pytest.raises(ValueError, match="quadrilateral"):
        linear_triangles(np.zeros((3, 5), dtype=int))
