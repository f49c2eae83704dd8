"""The geometry helpers behind the figures: drawing P2 cells (fem.figures), labelling modes
(dynamics.figures)."""

from __future__ import annotations

import numpy as np
import pytest

from fem.figures import linear_triangles
from dynamics.figures import _mode_labels


def signed_areas(points: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    a, b, c = (points[triangles[:, k]] for k in range(3))
    return 0.5 * ((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]))


def test_p2_cells_split_into_four_congruent_quarters_covering_the_cell():
    # two straight six-node triangles in meshio order (corners, then midpoints of 01, 12, 20)
    corners = np.array([[0.0, 0.0], [2.0, 0.0], [0.5, 1.5], [2.5, 2.0]])
    cells = np.array([[0, 1, 2], [1, 3, 2]])
    points = [*corners]
    six = []
    for cell in cells:
        mids = []
        for i, j in ((0, 1), (1, 2), (2, 0)):
            points.append(0.5 * (corners[cell[i]] + corners[cell[j]]))
            mids.append(len(points) - 1)
        six.append([*cell, *mids])
    points = np.array(points)
    quarters = linear_triangles(np.array(six))
    assert quarters.shape == (8, 3)
    parent = signed_areas(points, cells)
    # each quarter has the same orientation and a quarter of the parent's area
    np.testing.assert_allclose(signed_areas(points, quarters), np.repeat(parent / 4.0, 4), rtol=1e-14)


def test_p2_split_of_the_curved_annulus_mesh_covers_the_inscribed_polygons():
    from fem import MeshOptions
    from fem.export import mesh_to_meshio
    from fem.film.mesh import annulus_mesh

    inner, outer = 0.0315, 0.0375
    for n in (24, 96):
        mesh = mesh_to_meshio(annulus_mesh(inner, outer, MeshOptions(2, n, 2)))
        cells = mesh.cells_dict["triangle6"]
        areas = signed_areas(mesh.points[:, :2], linear_triangles(cells))
        # no quarter flipped against its cell (the cells themselves come in both orientations)
        parents = np.sign(signed_areas(mesh.points[:, :2], cells[:, :3]))
        np.testing.assert_array_equal(np.sign(areas).reshape(-1, 4), np.repeat(parents[:, None], 4, axis=1))
        # corners and arc midpoints put 2n equally spaced nodes on each circle: the drawn region
        # is the ring between the two inscribed regular 2n-gons, area n (ro^2 - ri^2) sin(pi / n)
        polygon_ring = n * (outer**2 - inner**2) * np.sin(np.pi / n)
        assert np.abs(areas).sum() == pytest.approx(polygon_ring, rel=1e-12)


def test_p1_cells_are_drawn_as_they_are():
    cells = np.array([[0, 1, 2], [2, 1, 3]])
    np.testing.assert_array_equal(linear_triangles(cells), cells)


def test_cells_of_another_shape_are_rejected():
    with pytest.raises(ValueError, match=r"cells .* shape \(2, 5\)"):
        linear_triangles(np.zeros((2, 5), dtype=int))


def test_mode_labels_merge_pairs_and_keep_labels_apart():
    # a y/z pair (one dominant name, dynamics.modes.dominant_coordinates) and two close modes
    frequencies = [948.0, 97.3, 948.0, 1029.4, 23240.9, 1040.0]
    dominant = ["y3", "x1", "y3", "x3", "theta2", "ay1"]
    labels = _mode_labels(frequencies, dominant, tolerance=0.02, spacing=0.08)
    assert [names for _, _, names in labels] == ["x1", "y3", "x3, ay1", "theta2"]
    heights = np.log10([height for _, height, _ in labels])
    assert np.all(np.diff(heights) >= 0.08 - 1e-12)
    # a label is only ever moved up, and only as far as the spacing asks
    assert heights[0] == pytest.approx(np.log10(97.3))
    assert heights[2] == pytest.approx(np.log10(948.0) + 0.08)
