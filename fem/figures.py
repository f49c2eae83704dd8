"""Figures of a solved film, built from a `FilmResult` (matplotlib objects, no display, no files).

The only module of `fem` that imports matplotlib, and only when a figure is asked for:
`import fem` stays light for the workflow's jobs. Axes are in engineering units (MPa, mm).
"""

from __future__ import annotations

import numpy as np

#: The four corner-and-midpoint triangles of a six-node triangle in meshio's node order
#: (corners 0, 1, 2, then the midpoints of edges 01, 12, 20): P2 nodal values drawn on them.
P2_SUBTRIANGLES = np.array([[0, 3, 5], [3, 1, 4], [5, 4, 2], [3, 4, 5]])

#: The two triangles of a quadrilateral (the polar grid's cells, corners counter-clockwise).
QUAD_SUBTRIANGLES = np.array([[0, 1, 2], [0, 2, 3]])


def linear_triangles(cells: np.ndarray) -> np.ndarray:
    """(n, 3) node triangles that draw the cells: P1 cells as they are, P2 cells split in four,
    quadrilaterals in two."""
    cells = np.asarray(cells)
    if cells.ndim != 2 or cells.shape[1] not in (3, 4, 6):
        raise ValueError(f"cells must have 3 (P1), 6 (P2) nodes per triangle or 4 per "
                         f"quadrilateral, got shape {cells.shape}")
    if cells.shape[1] == 3:
        return cells
    split = P2_SUBTRIANGLES if cells.shape[1] == 6 else QUAD_SUBTRIANGLES
    return cells[:, split].reshape(-1, 3)


def pressure_map(result):
    """Film pressure (MPa) on the face, cavitated zone hatched (cf. the paper's Fig. 5), and
    beside it the film fraction θ of a mass-conserving film, of a `fem.FilmResult`; returns a
    matplotlib Figure."""
    from matplotlib.figure import Figure
    from matplotlib.patches import Patch
    from matplotlib.tri import Triangulation

    points = result.points
    cavitated = np.asarray(result.cavitated, dtype=float)
    fraction = result.cavitation_model == "jfo"
    figure = Figure(figsize=(12.4 if fraction else 6.4, 5.4), layout="constrained")
    axes = figure.subplots(1, 2 if fraction else 1, squeeze=False)[0]
    ax = axes[0]
    mesh = Triangulation(points[:, 0] * 1e3, points[:, 1] * 1e3, linear_triangles(result.cells))
    image = ax.tripcolor(mesh, result.pressure / 1e6, shading="gouraud", cmap="viridis")
    figure.colorbar(image, ax=ax, label="absolute film pressure [MPa]")
    if fraction:
        share = axes[1].tripcolor(mesh, result.film_fraction, shading="gouraud", cmap="cividis",
                                  vmin=min(float(result.film_fraction.min()), 0.999), vmax=1.0)
        figure.colorbar(share, ax=axes[1], label="film fraction θ (1 = full film)")
        axes[1].set_aspect("equal")
        axes[1].set_xlabel("x [mm]")
        axes[1].set_title(f"Film fraction: {result.cavitation_fraction:.1%} of the face in "
                          "partial film", fontsize="medium")
    if cavitated.any():
        ax.tricontourf(mesh, cavitated, levels=[0.5, 1.5], colors="none", hatches=["////"])
        ax.tricontour(mesh, cavitated, levels=[0.5], colors="white", linewidths=0.8)
        ax.legend(handles=[Patch(facecolor="none", edgecolor="black", hatch="////",
                                 label=f"cavitated ({result.cavitation_fraction:.1%} of the face)")],
                  loc="center", fontsize="small")  # in the hole of the annulus
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_title(f"Film pressure at {result.speed_rpm:.0f} r/min, h0 = {result.gap * 1e6:.3g} µm, "
                 f"film load {result.load:.1f} N", fontsize="medium")
    return figure
