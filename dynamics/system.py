"""The linear time-invariant system of one shaft speed: coordinates, the M, C, K matrices of the
structure and the film element.

The model builder (`dynamics.model`) produces it; the time response, the modes, the harmonic
response and the writers consume it, so none of them needs to know how the matrices were
assembled. A model is its matrices plus its element: ``LinearModel(dof, M, C, K, film)`` rebuilt
from a dynamics file (``M``, ``C``, ``K`` and the group ``film_element``) is the same model.

One element interface (`dynamics.film.Realization`): the element acts on its own coordinates
y = G q (G the `element_coupling`, r x n: the axial gap, and the two relative tilts in a tilt
model) with the force F = K_d y + C_d y' + E u and internal states u' = A u + B y; on the
model it is -G^T F. So, with the element's input e(t) (a kinematic excitation of y, the face
runout; 0 otherwise) and y = G q + e:

    M q'' + (C + G^T C_d G) q' + (K + G^T K_d G) q + G^T E u = f - G^T (K_d e + C_d e')
    u' = A u + B G q + B e

For the axial series (Zener) element with c_e > 0: K_d = k_c, E = -k_c, A = -(k_c + k_e)/c_e,
B = k_c / c_e, i.e. F_el = k_c (dh - u) = k_e u + c_e u' (u = x2 - xi, the film's own
compression, m); without internal state (parallel, or series with c_e = 0) K_d is the
element's static stiffness and C_d its damping. In first-order form the state is z = (q, q', u):
2n + s states (`state_matrices`). C may hold a skew-symmetric gyroscopic part (the rotating
ring's I_p Omega) and K a skew-symmetric circulatory one (its seat's dashpot turning with the
shaft, Omega D_r), so only M is symmetric by construction.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.linalg

from dynamics.coordinates import DOF, coordinate_unit
from dynamics.film import FilmElement, Realization
from dynamics.validation import ParameterError

__all__ = ["DOF", "LinearModel", "coordinate_unit"]


@dataclass(frozen=True, eq=False)
class LinearModel:
    """M q'' + C q' + K q + (film element force) = f(t) for the coordinates `dof`.

    M in kg or kg m^2, C in N s/m (N m s/rad), K in N/m (N m/rad): everything *except* the film
    element; `film` the `dynamics.film.FilmElement` (None: no film, e.g. a test structure);
    `springs` the declared network the matrices came from (data, may be empty).
    """

    dof: tuple[str, ...]
    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    film: FilmElement | None = None
    springs: tuple = ()
    element: Realization | None = field(init=False, repr=False)

    def __post_init__(self):
        object.__setattr__(self, "dof", tuple(self.dof))
        element = None
        if self.film is not None:
            if not isinstance(self.film, FilmElement):
                raise ParameterError(f"film must be a FilmElement or None, got "
                                     f"{type(self.film).__name__}", "film", self.film)
            element = self.film.realization(self.dof)  # one of its coordinates is in dof
        object.__setattr__(self, "element", element)

    def index(self, name: str) -> int:
        """Position of coordinate `name` in `dof`; ValueError naming it if unknown."""
        try:
            return self.dof.index(name)
        except ValueError:
            raise ParameterError(f"unknown coordinate {name!r}; known: {', '.join(self.dof)}",
                                 "coordinate", name) from None

    def mass_factor(self) -> np.ndarray:
        """L of M = L L^T after checking the matrices: M, C, K n x n and finite, M symmetric
        positive definite (C may hold a skew gyroscopic part, K a skew circulatory one);
        ParameterError naming the matrix otherwise."""
        n = len(self.dof)
        for name in ("M", "C", "K"):
            matrix = np.asarray(getattr(self, name))
            if matrix.shape != (n, n):
                raise ParameterError(f"model.{name} must be {n}x{n} for {n} coordinates, got "
                                     f"shape {matrix.shape}", name, matrix)
            if not np.all(np.isfinite(matrix)):
                raise ParameterError(f"model.{name} must be finite", name, matrix)
        M = np.asarray(self.M, dtype=float)
        if not np.allclose(M, M.T, rtol=1e-10, atol=1e-12 * np.abs(M).max()):
            raise ParameterError(f"model.M must be symmetric, got {M.tolist()!r}", "M", M)
        try:
            return scipy.linalg.cholesky(M, lower=True)
        except np.linalg.LinAlgError:
            raise ParameterError(f"model.M must be positive definite, got {M.tolist()!r}",
                                 "M", M) from None

    # --- the film element in matrix form ------------------------------------------------------

    @property
    def internal_states(self) -> int:
        """Number of internal (massless, first-order) states of the element: one per active row
        of a series element with film damping, else 0."""
        return 0 if self.element is None else self.element.states

    @property
    def element_coupling(self) -> np.ndarray:
        """G (rows x dof): y = G q, the element's own coordinates (the gap change dh = x2 - x1,
        then the relative tilts); a 0 x dof matrix without a film."""
        return (np.zeros((0, len(self.dof))) if self.element is None
                else self.element.coupling)

    def _folded(self, matrix) -> np.ndarray:
        G = self.element_coupling
        return G.T @ matrix @ G

    @property
    def static_stiffness(self) -> np.ndarray:
        """K + G^T Z(0) G (N/m): the stiffness with the film element at zero frequency (k_nx3
        for the axial series element, k_e + k_asp for parallel). Not symmetric where the film's
        moments are cross-coupled (K_yz = -K_zy, a circulatory term)."""
        K = np.asarray(self.K, dtype=float)
        if self.element is None:
            return K
        return K + self._folded(self.element.static)

    @property
    def conservative_stiffness(self) -> np.ndarray:
        """The symmetric part of `static_stiffness`: the conservative model whose undamped modes
        number the modes and give the modal damping."""
        static = self.static_stiffness
        return (static + static.T) / 2

    def second_order(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(M, C_t, K_t) with the film element folded in, for a model without internal state
        (parallel, or series without film damping); ValueError for one with an internal state,
        which no second-order M, C, K can hold."""
        if self.internal_states:
            raise ValueError("the series film element with c_e > 0 has an internal state: use "
                             "state_matrices() or dynamic_stiffness()")
        C, K = self.plant_matrices()
        return np.asarray(self.M, dtype=float), C, K

    def dynamic_stiffness(self, omega: float, harmonic: bool = False) -> np.ndarray:
        """K - w^2 M + i w C + G^T Z(w) G (complex, dof x dof) at `omega` rad/s (signed), with
        the element's frequency-dependent matrix Z: its realization's (`Realization.dynamic`),
        or with `harmonic` the film's exact impedance where the film gives it
        (`Realization.harmonic`: 1x and 2x the shaft speed)."""
        omega = float(omega)
        D = (np.asarray(self.K, dtype=float) - omega**2 * np.asarray(self.M, dtype=float)
             + 1j * omega * np.asarray(self.C, dtype=float))
        if self.element is not None:
            Z = self.element.harmonic(omega) if harmonic else self.element.dynamic(omega)
            D = D + self._folded(Z)
        return D

    def plant_matrices(self) -> tuple[np.ndarray, np.ndarray]:
        """(C + G^T C_d G, K + G^T K_d G): the coordinates' damping and stiffness in the
        state-space form (the element's internal states act through G^T E u besides)."""
        C, K = np.asarray(self.C, dtype=float), np.asarray(self.K, dtype=float)
        if self.element is None:
            return C, K
        return C + self._folded(self.element.damping), K + self._folded(self.element.stiffness)

    def state_matrices(self) -> tuple[np.ndarray, np.ndarray]:
        """(A, B) of z' = A z + B f with z = (q, q', u) (u: the internal states), in SI
        units; A is (2n + s) square, B (2n + s) x n."""
        n, s = len(self.dof), self.internal_states
        M = np.asarray(self.M, dtype=float)
        C, K = self.plant_matrices()
        inverse_mass = np.linalg.inv(M)
        A = np.zeros((2 * n + s, 2 * n + s))
        A[:n, n:2 * n] = np.eye(n)
        A[n:2 * n, :n] = -inverse_mass @ K
        A[n:2 * n, n:2 * n] = -inverse_mass @ C
        B = np.zeros((2 * n + s, n))
        B[n:2 * n] = inverse_mass
        if s:
            element = self.element
            A[n:2 * n, 2 * n:] = -inverse_mass @ (element.coupling.T @ element.output)
            A[2 * n:, :n] = element.input @ element.coupling
            A[2 * n:, 2 * n:] = element.internal
        return A, B

    # --- outputs ------------------------------------------------------------------------------

    def element_force(self, q, velocity=None, internal=None, element_input=None) -> np.ndarray:
        """F_el (N) over the samples of `q` (..., dof): the axial force in the film element due
        to the motion (positive stretched; F_open = W0 - F_el). `velocity` (..., dof) is needed
        for an element with direct damping, `internal` (u, (..., s)) for one with internal
        states, `element_input` (e, (..., rows)) for a kinematic excitation (runout)."""
        q = np.asarray(q, dtype=float)
        if self.element is None:
            return np.zeros(q.shape[:-1])
        element = self.element
        y = q @ element.coupling.T
        if element_input is not None:
            y = y + element_input
        force = y @ element.stiffness[0]
        if np.any(element.damping[0]):
            force = force + (np.asarray(velocity, dtype=float) @ element.coupling.T) @ element.damping[0]
        if element.states:
            force = force + np.asarray(internal, dtype=float).reshape(
                q.shape[:-1] + (element.states,)) @ element.output[0]
        return force

    def internal_displacement(self, q, internal=None) -> np.ndarray | None:
        """xi (m) over the samples of `q`: the series element's axial internal coordinate
        (xi = x2 - u; without internal state xi = (k_c x1 + k_e x2)/(k_c + k_e)); None for a
        parallel element or no film."""
        if self.film is None or self.film.arrangement != "series":
            return None
        q = np.asarray(q, dtype=float)
        stationary, rotating = self.film.coordinates
        x1 = q[..., self.dof.index(stationary)] if stationary in self.dof else np.zeros(q.shape[:-1])
        x2 = q[..., self.dof.index(rotating)] if rotating in self.dof else np.zeros(q.shape[:-1])
        if self.internal_states:
            u = np.asarray(internal, dtype=float).reshape(q.shape[:-1] + (self.internal_states,))
            return x2 - u[..., 0]
        k_e, k_c = self.film.film_stiffness, self.film.contact_stiffness
        return (k_c * x1 + k_e * x2) / (k_c + k_e)
