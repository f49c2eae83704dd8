"""Where the film's heat goes: the heat paths from the face to the sealed liquid at the thermal
radii (``GlobalConductance``, one conductance H in W/K; ``RingsPath``, the meridian sections of
both rings of ``fem.rings.conduction``), and the leakage, which enters at the sealed liquid's
temperature T_s and leaves at the film's, ρ c_p Q (T_exit − T_s) (``leakage_sink``). A path maps the
heat loads (W) on the hat functions of the radii to the face temperature there, T_f = T_s + A loads.
"""

from __future__ import annotations

import math

import numpy as np

from ..parameters import positive_number


def leakage_sink(radii: np.ndarray, temperature: np.ndarray, sealed_temperature: float,
                 capacity_flow: float) -> np.ndarray:
    """The heat (W) the leakage takes up at each node of ``radii``: it enters at T_s on the
    side it comes from and takes the film temperature node by node (upwind), so the loads sum to
    ρ c_p Q (T_exit − T_s). ``capacity_flow``: ρ c_p Q, W/K, Q positive radially inwards."""
    flow = abs(capacity_flow)
    upstream = np.empty_like(temperature)
    if capacity_flow >= 0.0:  # in at r_o, out at r_i
        upstream[:-1], upstream[-1] = temperature[1:], sealed_temperature
    else:
        upstream[1:], upstream[0] = temperature[:-1], sealed_temperature
    return flow * (temperature - upstream)


class GlobalConductance:
    """One face temperature: T = T_s + (heat into the rings) / H at every radius.

    conductance: H, W/K. rotating_share: the share of the heat the rotating ring takes (from
    the rings' response to a uniform flux with ``auto``; None: not known).
    """

    def __init__(self, conductance: float, sealed_temperature: float,
                 rotating_share: float | None = None):
        self.conductance = positive_number("conductance", conductance)
        self.sealed_temperature = sealed_temperature
        self.rotating_share = rotating_share

    def face_temperature(self, loads: np.ndarray) -> np.ndarray:
        """T_f (K) at the loads' radii for heat loads (W) into the rings there."""
        return np.full(len(loads),
                       self.sealed_temperature + float(np.sum(loads)) / self.conductance)

    def ring_heat(self, loads: np.ndarray) -> tuple[float, float]:
        """(into the rotating ring, into the stationary ring), W; NaN without a known share."""
        total = float(np.sum(loads))
        share = math.nan if self.rotating_share is None else self.rotating_share
        return share * total, (1.0 - share) * total


def radial_mass(radii: np.ndarray) -> np.ndarray:
    """M_kl = ∫ ψ_k ψ_l 2πr dr of the hat functions of ``radii`` (m), m²: loads = M flux."""
    r0, r1 = radii[:-1], radii[1:]
    width = (r1 - r0) * 2.0 * math.pi / 12.0
    mass = np.zeros((len(radii), len(radii)))
    cells = np.arange(len(radii) - 1)
    np.add.at(mass, (cells, cells), width * (3.0 * r0 + r1))
    np.add.at(mass, (cells + 1, cells + 1), width * (r0 + 3.0 * r1))
    np.add.at(mass, (cells, cells + 1), width * (r0 + r1))
    np.add.at(mass, (cells + 1, cells), width * (r0 + r1))
    return mass


class RingsPath:
    """The rings' conduction (``fem.rings.RingConduction``) as the heat path: the loads (W) on
    the hat functions of ``radii`` are the flux (W/m², piecewise linear) whose loads they are
    (solving the radial mass matrix: the heat is kept exactly), and T_f = T_s + A flux."""

    def __init__(self, conduction, radii: np.ndarray, sealed_temperature: float):
        self.conduction, self.radii = conduction, np.asarray(radii, dtype=float)
        self.sealed_temperature = sealed_temperature
        self.mass = radial_mass(self.radii)
        self.response = np.linalg.solve(self.mass.T, conduction.face_response(self.radii).T).T
        self._coning = None

    def face_temperature(self, loads: np.ndarray) -> np.ndarray:
        return self.sealed_temperature + self.response @ loads

    def rings(self, loads: np.ndarray):
        """The rings' temperature (``fem.rings.RingTemperature``) for the loads (W)."""
        return self.conduction.solve(self.radii, np.linalg.solve(self.mass, loads),
                                     self.sealed_temperature)

    def _deformation(self):
        if self._coning is None:  # the elasticity is solved only with thermal coning
            separation, coning = self.conduction.deformation_response(self.radii)
            separation = separation - separation[:1]  # δ(r) − δ(r_i): h0 stays the gap at r_i
            self._separation = np.linalg.solve(self.mass.T, separation.T).T
            self._coning = np.linalg.solve(self.mass.T, coning)
        return self._separation, self._coning

    def coning_change(self, loads: np.ndarray) -> float:
        """The rings' thermoelastic coning change (rad, the least-squares slope of the face
        separation) for the loads (W)."""
        return float(self._deformation()[1] @ loads)

    def separation(self, loads: np.ndarray) -> np.ndarray:
        """The face separation δ(r) − δ(r_i) (m) at ``radii`` for the loads (W): > 0 opens."""
        return self._deformation()[0] @ loads

    def ring_heat(self, loads: np.ndarray) -> tuple[float, float]:
        state = self.rings(loads)
        return state.heat_rotating_ring, state.heat_stationary_ring


def strip_mean(radii: np.ndarray, temperature: np.ndarray) -> float:
    """∫ T 2πr dr / ∫ 2πr dr over the strip, T piecewise linear on ``radii`` (m): exact."""
    r0, r1 = radii[:-1], radii[1:]
    t0, t1 = temperature[:-1], temperature[1:]
    integral = np.sum((r1 - r0) / 6.0 * (t0 * (2.0 * r0 + r1) + t1 * (r0 + 2.0 * r1)))
    return float(integral / (0.5 * (radii[-1] ** 2 - radii[0] ** 2)))
