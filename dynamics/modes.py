"""Natural modes of a `LinearModel`: undamped frequencies and mass-normalised shapes, damped
frequencies and damping ratios from the state-space eigenvalues, and the dominant coordinates.

The seal's springs never join different directions, so the coordinates fall apart into
independent groups (axial x, radial y, radial z, torsion). Modes are computed group by group:
the y and z groups are identical, and solving them together would return arbitrary mixtures of
the two degenerate partners instead of a pure y mode and a pure z mode.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np
import scipy.linalg
from scipy.sparse.csgraph import connected_components

from dynamics.system import LinearModel


def coordinate_groups(M: np.ndarray, C: np.ndarray, K: np.ndarray) -> list[np.ndarray]:
    """Index arrays of the groups of coordinates that M, C and K leave uncoupled."""
    coupled = (M != 0) | (C != 0) | (K != 0)
    count, label = connected_components(coupled, directed=False)
    return [np.flatnonzero(label == group) for group in range(count)]


def undamped_modes(M: np.ndarray, K: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Natural angular frequencies (rad/s, ascending) and mass-normalised shapes (dof x mode,
    Phi^T M Phi = I) of K phi = omega^2 M phi, solved per uncoupled group."""
    omega, shapes = _undamped_by_group(M, K, coordinate_groups(M, np.zeros_like(M), K))
    order = np.argsort(omega, kind="stable")
    return omega[order], shapes[:, order]


def _undamped_by_group(M, K, groups):
    n = M.shape[0]
    omega = np.empty(n)
    shapes = np.zeros((n, n))
    column = 0
    for group in groups:
        block = np.ix_(group, group)
        eigenvalues, vectors = scipy.linalg.eigh(K[block], M[block])
        # a rigid-body mode comes out as a tiny negative round-off eigenvalue
        width = len(group)
        omega[column:column + width] = np.sqrt(np.clip(eigenvalues, 0.0, None))
        shapes[group, column:column + width] = vectors
        column += width
    return omega, shapes


def _damped_pairs(M, C, K, shapes):
    """The 2m state-space eigenvalues of one group, two per undamped mode (columns of `shapes`).

    Each eigenvalue goes to the undamped mode its displacement part resembles most (modal
    assurance criterion, mass-weighted), two per mode, by an optimal assignment. An oscillating
    mode gets a conjugate pair; an overdamped one two real eigenvalues.
    """
    m = M.shape[0]
    system = np.block([[np.zeros((m, m)), np.eye(m)],
                       [-np.linalg.solve(M, K), -np.linalg.solve(M, C)]])
    eigenvalues, vectors = scipy.linalg.eig(system)
    displacement = vectors[:m]
    overlap = np.abs(shapes.T @ M @ displacement) ** 2
    norms = np.real(np.einsum("ik,ij,jk->k", displacement.conj(), M, displacement))
    mac = overlap / np.where(norms > 0, norms, 1.0)
    from scipy.optimize import linear_sum_assignment  # here, not at the top: slow to import

    rows, slots = linear_sum_assignment(-np.repeat(mac, 2, axis=0))
    pairs = np.empty((m, 2), dtype=complex)
    filled = np.zeros(m, dtype=int)
    for mode, eigenvalue in zip(rows // 2, eigenvalues[slots]):
        pairs[mode, filled[mode]] = eigenvalue
        filled[mode] += 1
    return pairs


def _frequency_and_ratio(pair):
    """Damped frequency (rad/s) and damping ratio of the quadratic s^2 + 2 zeta w s + w^2 whose
    roots are `pair` (a conjugate pair, or two real roots of an overdamped mode); the ratio of
    a rigid-body mode (w = 0) is undefined: nan."""
    product = np.abs(pair[0] * pair[1])
    if product == 0.0:
        return 0.0, np.nan
    return float(np.max(np.abs(pair.imag))), float(-np.real(pair.sum()) / (2 * np.sqrt(product)))


@dataclass(frozen=True)
class Modes:
    """Natural modes of one model, sorted by undamped frequency.

    ``undamped_frequency`` (mode,) Hz; ``damped_frequency`` (mode,) Hz, 0 for an overdamped
    mode; ``damping_ratio`` (mode,) 1, from the state-space eigenvalues (> 1: overdamped,
    nan: rigid body);
    ``shapes`` (dof x mode) mass-normalised undamped shapes (m or rad per sqrt(kg));
    ``energy_fraction`` (dof x mode) 1, each coordinate's share of the mode's kinetic energy;
    ``dominant_dof`` (mode,) the coordinate with the largest share; ``eigenvalues`` (mode x 2)
    1/s, the two state-space eigenvalues behind each damped mode; ``dof`` the coordinate names.
    """

    dof: tuple[str, ...]
    undamped_frequency: np.ndarray
    damped_frequency: np.ndarray
    damping_ratio: np.ndarray
    shapes: np.ndarray
    energy_fraction: np.ndarray
    dominant_dof: tuple[str, ...]
    eigenvalues: np.ndarray

    units: ClassVar[dict] = {"undamped_frequency": "Hz", "damped_frequency": "Hz",
                             "damping_ratio": "1", "shapes": "m/sqrt(kg) or rad/sqrt(kg m^2)",
                             "energy_fraction": "1", "eigenvalues": "1/s"}

    @property
    def torsional(self) -> np.ndarray:
        """Boolean (mode,): modes dominated by a torsion coordinate (theta1, theta2)."""
        return np.array([name.startswith("theta") for name in self.dominant_dof])

    def to_table(self) -> list[dict]:
        """One row per mode: frequencies (Hz), damping ratio, dominant coordinate and its share."""
        return [{"mode": k + 1,
                 "undamped_frequency_hz": float(self.undamped_frequency[k]),
                 "damped_frequency_hz": float(self.damped_frequency[k]),
                 "damping_ratio": float(self.damping_ratio[k]),
                 "dominant_dof": self.dominant_dof[k],
                 "dominant_energy_fraction": float(self.energy_fraction[:, k].max())}
                for k in range(len(self.undamped_frequency))]

    def plot(self, ax=None):
        """Kinetic-energy share of each coordinate (rows) in each mode (columns, labelled by
        frequency); returns the axes."""
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(8, 4))
        image = ax.imshow(self.energy_fraction, vmin=0.0, vmax=1.0, cmap="viridis", aspect="auto")
        ax.set_yticks(range(len(self.dof)), self.dof)
        ax.set_xticks(range(len(self.undamped_frequency)),
                      [f"{f:.4g}" for f in self.undamped_frequency], rotation=60)
        ax.set_xlabel("undamped natural frequency (Hz)")
        ax.figure.colorbar(image, ax=ax, label="kinetic energy fraction (1)")
        return ax


def natural_modes(model: LinearModel) -> Modes:
    """Undamped and damped natural modes of `model` (see `Modes`); ValueError unless M is
    symmetric positive definite and K, C are symmetric."""
    M, C, K = (np.asarray(matrix, dtype=float) for matrix in (model.M, model.C, model.K))
    for name, matrix in (("M", M), ("C", C), ("K", K)):
        if not np.allclose(matrix, matrix.T, rtol=1e-10, atol=1e-12 * np.abs(matrix).max()):
            raise ValueError(f"model.{name} must be symmetric, got {matrix.tolist()!r}")
    if np.linalg.eigvalsh(M).min() <= 0.0:
        raise ValueError(f"model.M must be positive definite, got {M.tolist()!r}")
    groups = coordinate_groups(M, C, K)
    omega, shapes = _undamped_by_group(M, K, groups)
    pairs = np.empty((len(model.dof), 2), dtype=complex)
    column = 0
    for group in groups:
        columns = slice(column, column + len(group))
        block = np.ix_(group, group)
        pairs[columns] = _damped_pairs(M[block], C[block], K[block], shapes[group, columns])
        column += len(group)
    order = np.argsort(omega, kind="stable")
    omega, shapes, pairs = omega[order], shapes[:, order], pairs[order]
    damped = np.array([_frequency_and_ratio(pair) for pair in pairs])
    energy = shapes * (M @ shapes)
    return Modes(dof=tuple(model.dof),
                 undamped_frequency=omega / (2 * np.pi),
                 damped_frequency=damped[:, 0] / (2 * np.pi),
                 damping_ratio=damped[:, 1],
                 shapes=shapes,
                 energy_fraction=energy,
                 dominant_dof=tuple(model.dof[i] for i in np.argmax(energy, axis=0)),
                 eigenvalues=pairs)
