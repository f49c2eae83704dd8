"""The film at the roughness scale: Patir & Cheng's average flow model (physics notes section 9).

With the nominal separation h of the faces' mean planes, the combined RMS roughness
σ = (σ_rot² + σ_stat²)^½ and H = h/σ, the mean flow through a rough gap is

    q = −φ_p h³/(12μ) ∇p̄ + (U/2) h̄_T + (U/2) σ φ_s,

the pressure flow factors φ_p radial and circumferential (the roughness's orientation: the
Peklenik number γ = λ_θ/λ_r, correlation lengths circumferential over radial; γ > 1 a
circumferential lay), the shear flow factor φ_s (which face is rough and moving), and the mean
gap h̄_T = E[max(h + δ, 0)] over a Gaussian height δ (its derivative is the contact factor φ_c).
The viscous shear stress on the faces carries the shear-stress factors φ_f, φ_fs, φ_fp
(Patir & Cheng 1979). H → ∞ gives the smooth film: φ_p, φ_c, φ_f, φ_fp → 1, φ_s, φ_fs → 0.

The fits and where they were read:

* φ_p (Patir & Cheng, J. Lubr. Technol. 100 (1978) 12–17, Table 1): for γ ≤ 1
  φ_x = 1 − C e^{−rH}, for γ > 1 φ_x = 1 + C H^{−r}, x the sliding direction, and
  φ_y(H, γ) = φ_x(H, 1/γ). The rows ``PRESSURE_FLOW`` as the paper tabulates them; checked
  against the closed fits of C(γ), r(γ) in R. Boman's EHD code (github rboman/progs,
  apps/EHD/EHD/ehd_flow_factors.c), which follow them within 5 % (tests).
* Φ_s (Patir & Cheng, J. Lubr. Technol. 101 (1979) 220–229, Table 1): A1 H^{α1}
  e^{−α2 H + α3 H²} for H ≤ 5, A2 e^{−H/4} above; the rows ``SHEAR_FLOW``. Each row's two
  branches meet at H = 5 to 4 digits (tests): a check of the row that no single source gives.
  φ_s = (V_rot − V_stat) Φ_s with V the faces' shares of σ² (`Roughness.rotating_share`):
  equal roughness cancels it.
* φ_f (1979, eq. for the polynomial height distribution that Patir & Cheng use, ±3σ): the two
  branches at z = H/3 ≤ 1 and > 1; φ_fs = (V_rot − V_stat) A3 H^{α4} e^{−α5 H + α6 H²} for
  H ≤ 7 (0 above), φ_fp = 1 − D e^{−sH} (1979, Table 2: ``SHEAR_STRESS``). The isotropic rows
  (γ = 1) and φ_f as in R. Boman's EHD code (apps/EHD/EHD/ehd_flow_cisail.c); the other
  orientations' rows of Table 2 from the paper alone.

Between the tabulated orientations the factors are interpolated linearly in ln γ; outside
[1/9, 9] none is given and `Roughness` refuses the orientation. The fits hold for Gaussian
surfaces and H ≥ ``VALID_FROM`` (0.5): below, the factors are taken at 0.5 and the film says so.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.special import erf

from ..parameters import ORIENTATIONS, Roughness

__all__ = ["Roughness", "FlowFactors", "flow_factors", "factors_of", "shear_stress_factors"]

#: The smallest H at which Patir & Cheng's fits hold; below it they are taken at this value.
VALID_FROM = 0.5

#: φ_x: (C, r) per orientation (1978, Table 1).
PRESSURE_FLOW = ((1.48, 0.42), (1.38, 0.42), (1.18, 0.42), (0.90, 0.56), (0.225, 1.5),
                 (0.520, 1.5), (0.870, 1.5))
#: Φ_s: (A1, α1, α2, α3, A2) per orientation (1979, Table 1).
SHEAR_FLOW = ((2.046, 1.12, 0.78, 0.03, 1.856), (1.962, 1.08, 0.77, 0.03, 1.754),
              (1.858, 1.01, 0.76, 0.03, 1.561), (1.899, 0.98, 0.92, 0.05, 1.126),
              (1.560, 0.85, 1.13, 0.08, 0.556), (1.290, 0.62, 1.09, 0.08, 0.388),
              (1.011, 0.54, 1.07, 0.08, 0.295))
#: Φ_fs: (A3, α4, α5, α6) and φ_fp: (D, s) per orientation (1979, Table 2).
SHEAR_STRESS = (((14.1, 2.45, 2.30, 0.10), (1.51, 0.52)), ((13.4, 2.42, 2.30, 0.10), (1.51, 0.54)),
                ((12.3, 2.32, 2.30, 0.10), (1.47, 0.58)), ((11.1, 2.31, 2.38, 0.11), (1.40, 0.66)),
                ((9.8, 2.25, 2.80, 0.18), (0.98, 0.79)), ((10.1, 2.25, 2.90, 0.18), (0.97, 0.91)),
                ((8.7, 2.15, 2.97, 0.18), (0.73, 0.91)))


@dataclass(frozen=True)
class FlowFactors:
    """The average flow model's flow terms at a set of gaps (arrays of their shape, 1) and their
    derivatives along the nominal gap h (the same names with ``_slope``, 1/m): pressure flow
    radial and circumferential, shear flow, mean gap h̄_T (m) and the contact factor
    φ_c = dh̄_T/dh (the shear stress's factors: `shear_stress_factors`, on demand)."""

    radial: np.ndarray
    circumferential: np.ndarray
    shear: np.ndarray
    mean_gap: np.ndarray
    contact: np.ndarray
    radial_slope: np.ndarray
    circumferential_slope: np.ndarray
    shear_slope: np.ndarray
    contact_slope: np.ndarray


def factors_of(roughness: Roughness, gap) -> FlowFactors:
    """Every factor at the nominal gaps `gap` (m) of faces of `roughness`, with its derivative
    along h (1/m)."""
    return flow_factors(np.asarray(gap, dtype=float) / roughness.rms, roughness.orientation,
                        roughness.rotating_share, roughness.rms)


def shear_stress_factors(roughness: Roughness, gap) -> tuple[np.ndarray, np.ndarray]:
    """The viscous shear stress's factors at the nominal gaps `gap` (m): of its sliding part
    φ_f + φ_fs (φ_fs with the sign of the rotating face's excess of roughness, V_rot − V_stat)
    and of its pressure part φ_fp (Patir & Cheng 1979)."""
    H = np.asarray(gap, dtype=float) / roughness.rms
    sign = 2.0 * roughness.rotating_share - 1.0
    return (shear_stress(H) + sign * sliding_shear_stress(H, roughness.orientation),
            pressure_shear_stress(H, roughness.orientation))


def pressure_flow(H, gamma: float) -> np.ndarray:
    """φ_x(H, γ): the pressure flow factor along the direction whose correlation length is γ
    times the other's (1978), H taken at VALID_FROM below it."""
    H = np.maximum(np.asarray(H, dtype=float), VALID_FROM)
    rows = [(c, r, along > 1.0) for (c, r), along in zip(PRESSURE_FLOW, ORIENTATIONS)]
    return _interpolated(gamma, lambda row: (1.0 + row[0] * H ** -row[1] if row[2]
                                             else 1.0 - row[0] * np.exp(-row[1] * H)), rows)


def shear_flow(H, gamma: float) -> np.ndarray:
    """Φ_s(H, γ) of a face that carries all the roughness (1979)."""
    H = np.maximum(np.asarray(H, dtype=float), VALID_FROM)
    low = np.minimum(H, 5.0)  # the branch below 5 only where it holds (its e^{α3 H²} grows)
    return _interpolated(gamma, lambda row: np.where(
        H <= 5.0, row[0] * low ** row[1] * np.exp(-row[2] * low + row[3] * low * low),
        row[4] * np.exp(-0.25 * H)), SHEAR_FLOW)


def mean_gap(H) -> np.ndarray:
    """h̄_T/σ = (H/2)(1 + erf(H/√2)) + e^{−H²/2}/√(2π): the mean local gap over a Gaussian height
    distribution, the faces in contact where h + δ < 0 holding none."""
    H = np.asarray(H, dtype=float)
    return 0.5 * H * (1.0 + erf(H / math.sqrt(2.0))) + np.exp(-0.5 * H * H) / math.sqrt(2 * math.pi)


def contact_factor(H) -> np.ndarray:
    """φ_c = dh̄_T/dh = (1 + erf(H/√2))/2: the share of the face not in contact."""
    return 0.5 * (1.0 + erf(np.asarray(H, dtype=float) / math.sqrt(2.0)))


#: Above this H the mean of h/h_T is summed from the heights' moments: the closed form's two
#: terms then cancel to their round-off (1e9 of each other at H = 100).
SERIES_FROM = 9.0
#: E[δ^(2k)]/σ^(2k), k = 1 .. 12, of Patir & Cheng's heights 35/96 (1 − u²)³ on u = δ/3σ in
#: [−1, 1]: 35/96 · 2 · 3^(2k+1) Σ_j C(3, j) (−1)^j / (2k + 2j + 1).
_MOMENTS = tuple(35 / 96 * 2 * 3 ** (2 * k + 1) * sum(
    math.comb(3, j) * (-1) ** j / (2 * k + 2 * j + 1) for j in range(4)) for k in range(1, 13))


def shear_stress(H) -> np.ndarray:
    """φ_f(H): the mean of h/h_T for Patir & Cheng's polynomial height distribution (±3σ), the
    local gap's cut at the contact taken at h_T = σ/100 (their ε* = 1/300 of 3σ); above
    ``SERIES_FROM`` the series 1 + Σ E[δ^2k]/h^2k. Each branch only where it holds."""
    H = np.maximum(np.asarray(H, dtype=float), VALID_FROM)
    result = np.empty_like(H)
    low, series = H <= 3.0, H > SERIES_FROM
    high = ~low & ~series
    z = H[low] / 3.0
    result[low] = 35 / 32 * z * ((1.0 - z * z) ** 3 * np.log(300.0 * (z + 1.0)) + (-55.0 + z * (
        132.0 + z * (345.0 + z * (-160.0 + z * (-405.0 + z * (60.0 + 147.0 * z)))))) / 60.0)
    z = H[high] / 3.0
    result[high] = 35 / 32 * z * ((1.0 - z * z) ** 3 * np.log((z + 1.0) / (z - 1.0))
                                  + z / 15.0 * (66.0 + z * z * (30.0 * z * z - 80.0)))
    inverse = 1.0 / H[series] ** 2
    result[series] = 1.0 + sum(moment * inverse ** k for k, moment in enumerate(_MOMENTS, start=1))
    return result


def sliding_shear_stress(H, gamma: float) -> np.ndarray:
    """Φ_fs(H, γ) of a face that carries all the roughness, 0 above H = 7 (1979)."""
    H = np.maximum(np.asarray(H, dtype=float), VALID_FROM)
    low = np.minimum(H, 7.0)
    return _interpolated(gamma, lambda row: np.where(
        H <= 7.0, row[0] * low ** row[1] * np.exp(-row[2] * low + row[3] * low * low), 0.0),
        [stress for stress, _ in SHEAR_STRESS])


def pressure_shear_stress(H, gamma: float) -> np.ndarray:
    """φ_fp(H, γ) = 1 − D e^{−sH} (1979)."""
    H = np.maximum(np.asarray(H, dtype=float), VALID_FROM)
    return _interpolated(gamma, lambda row: 1.0 - row[0] * np.exp(-row[1] * H),
                         [pressure for _, pressure in SHEAR_STRESS])


def flow_factors(H, gamma: float, rotating_share: float, rms: float) -> FlowFactors:
    """`FlowFactors` at the film parameters `H` (γ = λ_θ/λ_r the orientation, the rotating
    face's share of σ², σ = `rms` in m for the derivatives along h = H σ). The derivatives are
    central differences of the fits over 1e-6 in H (the fits are smooth there; the mean gap's
    and the contact factor's are exact)."""
    H = np.asarray(H, dtype=float)
    sign = 2.0 * rotating_share - 1.0  # V_rot − V_stat

    def radial(x):
        return pressure_flow(x, 1.0 / gamma)

    def circumferential(x):
        return pressure_flow(x, gamma)

    def shear(x):
        return sign * shear_flow(x, gamma)

    def slope(function):
        step = 1e-6
        return (function(H + step) - function(H - step)) / (2.0 * step * rms)

    across, across_slope = radial(H), slope(radial)
    # isotropic: the same fit both ways, evaluated once
    along, along_slope = ((across, across_slope) if gamma == 1.0
                          else (circumferential(H), slope(circumferential)))
    return FlowFactors(
        radial=across, circumferential=along, shear=shear(H), mean_gap=rms * mean_gap(H),
        contact=contact_factor(H), radial_slope=across_slope, circumferential_slope=along_slope,
        shear_slope=slope(shear),
        contact_slope=np.exp(-0.5 * H * H) / (math.sqrt(2 * math.pi) * rms))


def _interpolated(gamma: float, evaluate, rows):
    """The factor at orientation γ: at a tabulated one its row, between two linear in ln γ."""
    logs = np.log(ORIENTATIONS)
    where = float(np.log(gamma))
    k = int(np.clip(np.searchsorted(logs, where), 1, len(logs) - 1))
    if math.isclose(where, logs[k - 1], abs_tol=1e-12):
        return evaluate(rows[k - 1])
    if math.isclose(where, logs[k], abs_tol=1e-12):
        return evaluate(rows[k])
    t = (where - logs[k - 1]) / (logs[k] - logs[k - 1])
    return (1.0 - t) * evaluate(rows[k - 1]) + t * evaluate(rows[k])
