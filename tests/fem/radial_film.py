"""The exact film coefficients of an axisymmetric face h0(r) = h + β (r − r_i), from the 1-D
radial equations of the first two Fourier modes (physics.md section 6), solved by Chebyshev
collocation: independent of the finite elements, and spectrally accurate (the coefficients are
polynomials in r, the solutions smooth).

With g0 = h0³/(12μ) and the flow constant c = r g0 p0′ = (p_o − p_i)/∫ dr/(r g0):

- mode 0 (the axial gap): (1/r)(r g0 P′)′ = s(r), P(r_i) = P(r_o) = 0, and the load per unit
  q is 2π ∫ P r dr. k_zz: s = −(1/r)(r δg p0′)′ with δg = 3 g0/h0, i.e. s = 3cβ/(r h0²);
  c_zz: s = 1 (a unit ḣ).
- mode 1 (a tilt, p = P(r) sin θ): (1/r)(r g0 P′)′ − g0 P/r² = s(r), the moment per unit q
  π ∫ P r² dr. S: s = −(3c/r)(r/h0)′; D: s = r (a unit tilt rate).

Each coefficient is minus the generalised force per unit coordinate (or rate).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

#: Collocation points: the coefficients are smooth, 48 points reach round-off (the tests check
#: it against 96 and against the flat annulus's closed forms).
POINTS = 48


def chebyshev(n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Chebyshev–Gauss–Lobatto points x_k = cos(kπ/n) on [−1, 1], the differentiation matrix
    (Trefethen, Spectral Methods in MATLAB, cheb.m) and the Clenshaw–Curtis weights."""
    k = np.arange(n + 1)
    x = np.cos(np.pi * k / n)
    c = np.where((k == 0) | (k == n), 2.0, 1.0) * (-1.0) ** k
    dx = x[:, None] - x[None, :]
    derivative = np.outer(c, 1.0 / c) / (dx + np.eye(n + 1))
    derivative -= np.diag(derivative.sum(axis=1))
    # Clenshaw–Curtis: integrate the interpolant through the cosine series
    theta = np.pi * k / n
    weights = np.zeros(n + 1)
    interior = np.arange(1, n)
    v = np.ones(n - 1)
    if n % 2 == 0:
        weights[0] = weights[n] = 1.0 / (n ** 2 - 1)
        for j in range(1, n // 2):
            v -= 2.0 * np.cos(2 * j * theta[interior]) / (4 * j ** 2 - 1)
        v -= np.cos(n * theta[interior]) / (n ** 2 - 1)
    else:
        weights[0] = weights[n] = 1.0 / n ** 2
        for j in range(1, (n - 1) // 2 + 1):
            v -= 2.0 * np.cos(2 * j * theta[interior]) / (4 * j ** 2 - 1)
    weights[interior] = 2.0 * v / n
    return x, derivative, weights


@dataclass(frozen=True)
class RadialFilm:
    """The full film between r_i and r_o (m), gap h + β (r − r_i) (m), viscosity μ (Pa s),
    pressures p_i, p_o (Pa)."""

    inner_radius: float
    outer_radius: float
    gap: float
    coning: float
    viscosity: float
    inner_pressure: float
    outer_pressure: float
    points: int = POINTS

    def _grid(self):
        x, derivative, weights = chebyshev(self.points)
        half = 0.5 * (self.outer_radius - self.inner_radius)
        r = self.inner_radius + half * (x + 1.0)
        return r, derivative / half, weights * half

    def _gap(self, r):
        return self.gap + self.coning * (r - self.inner_radius)

    def flow_constant(self) -> float:
        """c = r g0 p0′ = (p_o − p_i) / ∫ dr/(r g0), m³/s (per radian of circumference)."""
        r, _, weights = self._grid()
        conductance = self._gap(r) ** 3 / (12.0 * self.viscosity)
        resistance = float(weights @ (1.0 / (r * conductance)))
        return (self.outer_pressure - self.inner_pressure) / resistance

    def _mode(self, order: int, source: np.ndarray) -> float:
        """Minus the generalised force per unit of a mode-``order`` source s(r) at the points."""
        r, d, weights = self._grid()
        conductance = self._gap(r) ** 3 / (12.0 * self.viscosity)
        slope = 3.0 * self._gap(r) ** 2 * self.coning / (12.0 * self.viscosity)
        operator = (conductance[:, None] * (d @ d) + (conductance / r + slope)[:, None] * d
                    - np.diag(order ** 2 * conductance / r ** 2))
        # Dirichlet rows at both ends
        operator[[0, -1]] = 0.0
        operator[0, 0] = operator[-1, -1] = 1.0
        rhs = source.copy()
        rhs[[0, -1]] = 0.0
        pressure = np.linalg.solve(operator, rhs)
        if order == 0:
            return -2.0 * math.pi * float(weights @ (pressure * r))
        return -math.pi * float(weights @ (pressure * r ** 2))

    def axial_stiffness(self) -> float:
        """k_zz = −dF/dz, N/m."""
        r, _, _ = self._grid()
        return self._mode(0, 3.0 * self.flow_constant() * self.coning / (r * self._gap(r) ** 2))

    def axial_damping(self) -> float:
        """c_zz = −dF/dż, N s/m."""
        r, _, _ = self._grid()
        return self._mode(0, np.ones_like(r))

    def tilt_stiffness(self) -> float:
        """S = K_yy = K_zz, N m/rad (hydrostatic, speed-independent)."""
        r, _, _ = self._grid()
        h0 = self._gap(r)
        # (r/h0)′ = 1/h0 − r β/h0²
        slope = 1.0 / h0 - r * self.coning / h0 ** 2
        return self._mode(1, -3.0 * self.flow_constant() / r * slope)

    def tilt_damping(self) -> float:
        """D = C_yy = C_zz, N m s/rad."""
        r, _, _ = self._grid()
        return self._mode(1, r)
