"""Pressure flow factors of a measured (or generated) surface by homogenisation (physics notes
section 9): the deterministic Reynolds equation on a periodic patch of the height map.

On a patch of heights δ (m, zero mean) over square pixels of side a, at the nominal separation
h the local gap is g = max(h + δ, 0) (a contact spot holds no liquid). A mean pressure gradient G
along x drives the flow ∇·(g³ ∇p) = 0, p = −G x + p̃ with p̃ periodic; the mean flow over the
smooth film's at h is the pressure flow factor,

    φ_x(H) = ⟨g³ ∂p/∂x⟩ / (h³ (−G)),   H = h/σ,

and along y by the same with the gradient along y, on the same matrix. The scheme: finite volumes on the pixels, p at
their centres, each face's conductance the harmonic mean of its two pixels' g³ (a face next to
a contact spot is closed), so that a gap varying along the flow alone gives the series
resistance 1/⟨g⁻³⟩ and one varying across it the parallel ⟨g³⟩ exactly (tests). One sparse
factorisation per separation serves both directions.

`gaussian_surface` generates the patches the checks use: white noise filtered to a Gaussian
autocorrelation exp(−(x/λ_x)² − (y/λ_y)²), scaled to the RMS asked for; `shear_flow_factor`
the shear flow factor of the patch as a sliding face's roughness. What is not here yet: the film
taking a surface's tabulated factors (``roughness.model: surface``) and its workflow rule.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from scipy.sparse import coo_matrix, identity
from scipy.sparse.linalg import splu

from ..parameters import ParameterError, positive_number


#: The diagonal added to the patch's periodic problem, relative to its largest conductance.
REGULARISATION = 1e-12


def gaussian_surface(size: int, pixel: float, rms: float, correlation_x: float,
                     correlation_y: float, seed: int = 0) -> np.ndarray:
    """A periodic `size` × `size` patch of heights (m, rows along y, columns along x) of RMS
    `rms` (m), zero mean, Gaussian heights with the autocorrelation exp(−(x/λ_x)² − (y/λ_y)²),
    λ the correlation lengths (m), on square pixels of side `pixel` (m)."""
    for name, value in (("pixel", pixel), ("rms", rms), ("correlation_x", correlation_x),
                        ("correlation_y", correlation_y)):
        positive_number(name, value)
    rng = np.random.default_rng(seed)
    k_x = 2 * np.pi * np.fft.fftfreq(size, d=pixel)
    k_y = 2 * np.pi * np.fft.fftfreq(size, d=pixel)
    spectrum = np.exp(-(np.outer(k_y**2, np.ones(size)) * correlation_y**2
                        + np.outer(np.ones(size), k_x**2) * correlation_x**2) / 8.0)
    heights = np.real(np.fft.ifft2(np.fft.fft2(rng.standard_normal((size, size))) * spectrum))
    heights -= heights.mean()
    return heights * rms / heights.std()


class _Patch(NamedTuple):
    """A patch at one separation: its gaps g (m), the pixels' numbering, its faces (axis, the
    neighbour's number, the face conductance g³) along x (axis 1) then y (axis 0), and the
    factorisation of its matrix."""

    gap: np.ndarray
    index: np.ndarray
    faces: list
    factor: object


def _patch(heights, separation: float) -> _Patch:
    heights = np.asarray(heights, dtype=float)
    if heights.ndim != 2 or heights.shape[0] != heights.shape[1] or not np.all(
            np.isfinite(heights)):
        raise ParameterError("heights", heights.shape,
                             f"heights must be a finite square patch, got shape {heights.shape}")
    positive_number("separation", separation)
    gap = np.maximum(separation + heights, 0.0)
    cube = gap**3
    n = gap.shape[0]
    index = np.arange(n * n).reshape(n, n)
    faces = [(axis, np.roll(index, -1, axis=axis), _harmonic(cube, np.roll(cube, -1, axis=axis)))
             for axis in (1, 0)]
    rows, columns, values = [], [], []
    for _, neighbour, conductance in faces:
        for a, b in ((index, neighbour), (neighbour, index)):
            rows += [a.ravel(), a.ravel()]
            columns += [a.ravel(), b.ravel()]
            values += [conductance.ravel(), -conductance.ravel()]
    matrix = coo_matrix((np.concatenate(values), (np.concatenate(rows), np.concatenate(columns))),
                        shape=(n * n, n * n)).tocsc()
    # the periodic problem leaves p̃ free by a constant (and in every pocket a contact spot
    # encloses): a diagonal of 1e-12 of the largest conductance fixes them, at that size
    matrix = matrix + REGULARISATION * float(cube.max()) * identity(n * n, format="csc")
    # symmetric, so a symmetric ordering with diagonal pivots (3x faster than spsolve's)
    factor = splu(matrix, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                  options={"SymmetricMode": True})
    return _Patch(gap, index, faces, factor)


def pressure_flow_factors(heights: np.ndarray, separation: float) -> tuple[float, float]:
    """(φ_x, φ_y) of the patch `heights` (m, rows y, columns x; periodic) at the nominal
    separation `separation` (m): the mean flows along the columns' direction x and the rows' y
    (module docstring). Both share the patch's one matrix: one factorisation."""
    patch = _patch(heights, separation)
    n = patch.gap.shape[0]
    # p = −x + p̃ (a unit gradient per pixel): the jump across each face along the flow is a
    # source, one right-hand side per direction
    sources = np.zeros((n * n, 2))
    for k, (_, neighbour, conductance) in enumerate(patch.faces):
        np.add.at(sources[:, k], patch.index.ravel(), -conductance.ravel())
        np.add.at(sources[:, k], neighbour.ravel(), conductance.ravel())
    periodic = patch.factor.solve(sources)
    factors = []
    for k, (axis, _, conductance) in enumerate(patch.faces):
        field = periodic[:, k].reshape(n, n)
        flow = conductance * (1.0 + field - np.roll(field, -1, axis=axis))
        factors.append(float(flow.mean() / separation**3))
    return factors[0], factors[1]


def shear_flow_factor(heights: np.ndarray, separation: float, rms: float) -> float:
    """φ_s of the patch `heights` (m, rows y, columns x; periodic) as the roughness of a face
    sliding along x over a smooth one, at the nominal separation `separation` (m), σ = `rms` (m).

    In the sliding face's frame the gap is steady and the smooth face moves at −U: the flow
    q′ = −g³∇p/(12μ) − (U/2) g e_x keeps ∇·q′ = 0. Back in the frame of the smooth face the
    liquid the rough one carries adds U g, so the mean flow is ⟨q′_x⟩ + U⟨g⟩ = (U/2) h̄_T +
    (U/2) σ φ_s, h̄_T = ⟨g⟩: φ_s = (2⟨q′_x⟩/U + ⟨g⟩)/σ. In one dimension
    σ φ_s = ⟨g⟩ − ⟨g⁻²⟩/⟨g⁻³⟩ > 0: the rough face drags more than its mean gap's share, Patir &
    Cheng's sign for the moving face rough (tests). On the pixels: the faces' g³ harmonic, their
    gaps arithmetic, both 0 at a contact spot."""
    positive_number("rms", rms)
    patch = _patch(heights, separation)
    gap, index = patch.gap, patch.index
    _, right, conductance = patch.faces[0]
    # the drag (U/2) g_f through each x face (U = 1, 12 μ = 1): its divergence is the source
    dragged = np.where(conductance > 0.0, 0.5 * (gap + np.roll(gap, -1, axis=1)), 0.0)
    source = np.zeros(gap.size)
    np.add.at(source, index.ravel(), 0.5 * dragged.ravel())
    np.add.at(source, right.ravel(), -0.5 * dragged.ravel())
    pressure = patch.factor.solve(source).reshape(gap.shape)
    flow = conductance * (pressure - np.roll(pressure, -1, axis=1)) - 0.5 * dragged
    return float((2.0 * flow.mean() + gap.mean()) / rms)


def _harmonic(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The harmonic mean 2ab/(a + b) of two conductances, 0 where either is 0."""
    total = a + b
    return np.where(total > 0.0, 2.0 * a * b / np.where(total > 0.0, total, 1.0), 0.0)
