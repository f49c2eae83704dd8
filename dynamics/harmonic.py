"""Steady harmonic response over speed (what ROSS users call the frequency or unbalance
response): the complex amplitude of every coordinate, of the film element's internal coordinate
and of the opening force, for each load order, at each speed.

At shaft speed w a load of order k is a harmonic of angular frequency W = k w (signed), and the
steady response to it is q(t) = Re(X e^{i W t}) with

    (K - W^2 M + i W C + Z(W) g g^T) X = F,

Z the film element's complex stiffness at W (`dynamics.film.Realization.harmonic`): built on
the film's exact impedance Z_f(i k w) where the film gives it (1x and 2x the speed, the film
file's ``harmonic_impedance_*``), else on its reduced element -- k_c (Z_f)/(k_c + Z_f) for
series, Z_f + k_asp for parallel, with Z_f = k_e + i W c_e for a film without memory; no
internal state needs to be carried, its amplitude follows as u = k_c dh / (k_c + Z_f),
xi = x2 - u. The
complex load amplitudes are those of `dynamics.loads`: F_a = A e^{i p} on the first coordinate
and -i A e^{i p} on the second of a rotating load (A cos(W t + p), A sin(W t + p)). Order 0 is
the static deflection under the constant loads (W = 0). The opening force's fluctuation is
-Z(W) dh (its mean W0 is `film_load`): F_open(t) = W0 + sum_k Re(F_k e^{i k w t}).

The periodic (steady) response is the sum over the orders; `periodic` evaluates it in time and
`steady_amplitude` gives half its peak-to-peak over one period -- the "steady" values of a run
without its start-up transient. At a speed where the model is unstable the amplitudes are still
the particular solution, but no steady state exists: ``stable`` says so.

Tilt. A runout (`dynamics.loads.Runout`) is an input e of the element's rows: the element force
is -G^T Z(W) (G X + e), so (K - W^2 M + i W C + G^T Z G) X = F - G^T Z(W) e. The faces' relative
tilt is gamma = G_tilt X + e_tilt (`relative_tilt`, complex (gamma_y, gamma_z) per order); its
magnitude over one period is the relative misalignment (`misalignment_amplitude`), and its
ratio to the runout says whether the flexibly mounted ring tracks the other (ratio << 1) or
not. A tilt of magnitude |gamma| narrows the gap at the outer radius by r_o |gamma|:
`tilted_minimum_gap` reports where the faces would touch.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from dynamics.coordinates import PER_COORDINATE, coordinate_unit
from dynamics.loads import check_coordinates, element_rows, split_loads
from dynamics.modes import natural_modes
from dynamics.quantities import Quantities, quantity
from dynamics.system import LinearModel
from dynamics.validation import ParameterError, finite, positive, to_rpm

#: Samples per period of the fastest order in `HarmonicResponse.periodic` peak-to-peak search.
SAMPLES_PER_CYCLE = 256


@dataclass(frozen=True, eq=False)
class HarmonicResponse(Quantities):
    """Complex amplitudes over (speed, order, ...): x(t) = Re(X e^{i k w t})."""

    speed: np.ndarray = quantity("rad/s", "shaft speed", ("speed",))
    order: np.ndarray = quantity("1", "load order, multiple of the shaft speed (0: static)",
                                 ("order",))
    dof: tuple[str, ...] = quantity("-", "generalized coordinates", ("dof",))
    displacement: np.ndarray = quantity(PER_COORDINATE, "complex amplitude of every coordinate",
                                        ("speed", "order", "dof"))
    internal_displacement: np.ndarray = quantity(
        "m", "complex amplitude of the series film element's internal coordinate xi (nan: no "
        "series element)", ("speed", "order"))
    opening_force: np.ndarray = quantity(
        "N", "complex amplitude of the opening-force fluctuation -Z dh", ("speed", "order"))
    force: np.ndarray = quantity("N or N m (theta)", "complex amplitude of the loads",
                                 ("speed", "order", "dof"))
    frequency: np.ndarray = quantity("Hz", "excitation frequency |k w| / 2 pi", ("speed", "order"))
    film_load: np.ndarray = quantity("N", "steady opening force W0", ("speed",))
    stable: np.ndarray = quantity("1", "the model of that speed is stable (else no steady state "
                                  "exists)", ("speed",))
    relative_tilt: np.ndarray | None = quantity(
        "rad", "complex amplitude of the faces' relative tilt (gamma_y, gamma_z), runout "
        "included (None: no tilt)", ("speed", "order", "tilt_axis"), default=None)
    runout: float = quantity("rad", "the rotating face's runout amplitude (0: none)",
                             default=0.0)

    @property
    def speed_rpm(self) -> np.ndarray:
        """(speed,) r/min."""
        return to_rpm(self.speed)

    def misalignment_amplitude(self) -> np.ndarray:
        """(speed,) rad: the largest magnitude |gamma(t)| of the faces' relative tilt over one
        period, its static part included (the major semi-axis of its orbit for one moving order
        alone; sampled otherwise); nan without tilt."""
        if self.relative_tilt is None:
            return np.full(self.speed.size, np.nan)
        result = np.empty(self.speed.size)
        for s in range(self.speed.size):
            tilt = self.relative_tilt[s]
            moving = (self.order * self.speed[s] != 0) & (np.abs(tilt).sum(axis=1) > 0)
            # at zero frequency (order 0, or any order at rest) a tilt is static: Re X
            constant = tilt[self.order * self.speed[s] == 0].real.sum(axis=0)
            if not moving.any():
                result[s] = float(np.hypot(*constant))
                continue
            if moving.sum() == 1 and not np.any(constant):
                a = tilt[moving][0]
                result[s] = math.sqrt((np.sum(np.abs(a) ** 2) + abs(np.sum(a**2))) / 2)
                continue
            time = self._period_samples(s)
            omega = self.order * self.speed[s]
            signal = np.real(np.einsum("tk,ka->ta", np.exp(1j * np.multiply.outer(time, omega)),
                                       tilt))
            result[s] = float(np.sqrt((signal**2).sum(axis=1)).max())
        return result

    def misalignment_ratio(self) -> np.ndarray:
        """(speed,) 1: `misalignment_amplitude` / `runout` (nan without a runout)."""
        if not self.runout:
            return np.full(self.speed.size, np.nan)
        return self.misalignment_amplitude() / self.runout

    def coordinate(self, name: str) -> np.ndarray:
        """(speed, order) complex amplitude of coordinate `name`, ``"xi"`` (the film's internal
        coordinate) or ``"opening_force"``."""
        if name == "opening_force":
            return self.opening_force
        if name == "xi":
            return self.internal_displacement
        if name not in self.dof:
            raise ParameterError(f"unknown coordinate {name!r}; known: {', '.join(self.dof)}, xi, "
                                 "opening_force", "coordinate", name)
        return self.displacement[:, :, self.dof.index(name)]

    def unit(self, name: str) -> str:
        """Unit of `coordinate(name)`."""
        return "N" if name == "opening_force" else "m" if name == "xi" else coordinate_unit(name)

    def periodic(self, name: str, time, speed_index: int) -> np.ndarray:
        """The steady periodic signal of `name` (see `coordinate`) at the times `time` (s) and
        speed number `speed_index`: sum over orders of Re(X_k e^{i k w t}) (plus W0 for the
        opening force)."""
        amplitudes = self.coordinate(name)[speed_index]
        omega = self.order * self.speed[speed_index]
        time = np.asarray(time, dtype=float)
        signal = np.real(np.exp(1j * np.multiply.outer(time, omega)) @ np.nan_to_num(amplitudes))
        return signal + (self.film_load[speed_index] if name == "opening_force" else 0.0)

    def period(self, speed_index: int) -> float:
        """Common period (s) of all orders at that speed: whole orders repeat every revolution,
        fractional ones after the revolutions of their denominator (orders as fractions of
        denominator <= 1000); inf at zero speed."""
        speed = abs(self.speed[speed_index])
        if speed == 0.0:
            return math.inf
        revolutions = 1
        for order in self.order[self.order > 0]:
            revolutions = math.lcm(revolutions,
                                   Fraction(float(order)).limit_denominator(1000).denominator)
        return revolutions * 2 * math.pi / speed

    def steady_amplitude(self, name: str) -> np.ndarray:
        """(speed,) half the peak-to-peak of the periodic signal of `name` over one period:
        exact (|X|) when one nonzero order acts, else from `SAMPLES_PER_CYCLE` samples per
        cycle of the fastest order."""
        values = self.coordinate(name)
        result = np.empty(self.speed.size)
        for s in range(self.speed.size):
            moving = (self.order * self.speed[s] != 0) & (np.nan_to_num(np.abs(values[s])) > 0)
            if moving.sum() <= 1:
                result[s] = float(np.abs(values[s][moving]).sum())
                continue
            signal = self.periodic(name, self._period_samples(s), s)
            result[s] = float(np.ptp(signal) / 2)
        return result

    def _period_samples(self, s: int) -> np.ndarray:
        """Times (s) over one period at speed number `s`, `SAMPLES_PER_CYCLE` per cycle of the
        fastest order."""
        period = self.period(s)
        cycles = period * abs(self.speed[s]) * self.order.max() / (2 * math.pi)
        return np.linspace(0.0, period, int(math.ceil(cycles * SAMPLES_PER_CYCLE)) + 1)

    def to_table(self) -> list[dict]:
        """One row per (speed, order): amplitude and phase (deg) of every coordinate, of xi and
        of the opening force, with the units in the column names."""
        rows = []
        names = [*self.dof, "xi", "opening_force"]
        for s in range(self.speed.size):
            for k, order in enumerate(self.order):
                row = {"speed_rpm": float(self.speed_rpm[s]), "order": float(order),
                       "frequency_hz": float(self.frequency[s, k]), "stable": bool(self.stable[s])}
                for name in names:
                    value = self.coordinate(name)[s, k]
                    unit = self.unit(name)
                    row[f"{name}_amplitude_{unit}"] = float(abs(value))
                    row[f"{name}_phase_deg"] = float(np.degrees(np.angle(value)))
                rows.append(row)
        return rows


    def plot(self, coordinates=None, order=None):
        """Bode figure (`dynamics.figures.harmonic_bode`): amplitude and phase over speed."""
        from dynamics import figures

        return figures.harmonic_bode(self, coordinates=coordinates, order=order)


def load_amplitudes(loads, dof: tuple[str, ...], speed: float) -> tuple[np.ndarray, np.ndarray]:
    """(orders, F): the distinct load orders (ascending) and the complex load amplitudes
    (order x dof) at shaft speed `speed` (rad/s), loads of one order summed (a runout's on the
    element rows named in `dof`)."""
    loads = tuple(loads)
    for load in loads:
        check_coordinates(load, dof)
    orders = np.array(sorted({load.order for load in loads}), dtype=float)
    F = np.zeros((orders.size, len(dof)), dtype=complex)
    for load in loads:
        k = int(np.searchsorted(orders, load.order))
        amplitude = load.amplitude_at(speed) * np.exp(1j * load.phase)
        F[k, dof.index(load.dofs[0])] += amplitude
        if len(load.dofs) == 2:
            F[k, dof.index(load.dofs[1])] += -1j * amplitude
    return orders, F


def harmonic_response(speeds_rad_s, models_per_speed, loads, modes=None) -> HarmonicResponse:
    """Steady harmonic response (module docstring) at each of `speeds_rad_s` (rad/s) of its own
    model (`models_per_speed`, one `LinearModel` per speed, or one model for all speeds) to the
    `loads` (`dynamics.loads.Load`, `dynamics.loads.Runout`). `modes`: the `Modes` of each
    model, one per speed, where the caller has them already (their stability is taken; default:
    computed here). ParameterError if a speed's dynamic stiffness is singular (an undamped
    resonance hit exactly, or a rigid body under a constant load)."""
    speeds = np.array([finite("speeds_rad_s", s) for s in np.ravel(speeds_rad_s)])
    if isinstance(models_per_speed, LinearModel):
        models = [models_per_speed] * speeds.size
    else:
        models = list(models_per_speed)
    if speeds.size == 0 or len(models) != speeds.size:
        raise ParameterError(f"models_per_speed must hold one model per speed: {len(models)} "
                             f"models for {speeds.size} speeds", "models_per_speed", models)
    dof = tuple(models[0].dof)
    if any(tuple(m.dof) != dof for m in models):
        raise ParameterError("models_per_speed must all have the same coordinates",
                             "models_per_speed", models)
    if modes is not None and len(modes) != speeds.size:
        raise ParameterError(f"modes must hold one Modes per speed: {len(modes)} for "
                             f"{speeds.size} speeds", "modes", modes)
    forces, runouts = split_loads(loads)
    element_count = max(m.element_coupling.shape[0] for m in models)
    rows = element_rows(element_count, runouts)
    names = dof + rows
    tilted = element_count == 3
    orders, _ = load_amplitudes(forces + runouts, names, speeds[0])
    n = len(dof)
    shape = (speeds.size, orders.size)
    displacement = np.zeros(shape + (n,), dtype=complex)
    force = np.zeros(shape + (n,), dtype=complex)
    internal = np.full(shape, np.nan, dtype=complex)
    opening = np.zeros(shape, dtype=complex)
    relative_tilt = np.zeros(shape + (2,), dtype=complex) if tilted else None
    stable = np.zeros(speeds.size, dtype=bool)
    film_load = np.zeros(speeds.size)
    cache: dict[int, bool] = {}
    for s, (speed, model) in enumerate(zip(speeds, models)):
        _, amplitudes = load_amplitudes(forces + runouts, names, speed)
        F, inputs = amplitudes[:, :n], amplitudes[:, n:]
        force[s] = F
        if modes is not None:
            stable[s] = modes[s].stable
        else:
            if id(model) not in cache:
                cache[id(model)] = natural_modes(model).stable
            stable[s] = cache[id(model)]
        film_load[s] = 0.0 if model.film is None else model.film.film_load
        element = model.element
        for k, order in enumerate(orders):
            omega = order * speed
            D = model.dynamic_stiffness(omega, harmonic=True)
            rhs = F[k]
            if element is not None:
                Z = element.harmonic(omega)
                e = np.zeros(element.rows, dtype=complex)
                e[:inputs.shape[1]] = inputs[k]
                rhs = rhs - element.coupling.T @ (Z @ e)
            try:
                X = np.linalg.solve(D, rhs)
            except np.linalg.LinAlgError:
                raise ParameterError(f"the dynamic stiffness is singular at {speed:.6g} rad/s, "
                                     f"order {order:g}: an undamped resonance or a free rigid "
                                     "body", "speeds_rad_s", speed) from None
            displacement[s, k] = X
            if element is None:
                continue
            y = element.coupling @ X + e
            opening[s, k] = -(Z @ y)[0]
            if tilted:
                relative_tilt[s, k] = y[1:3]
            if model.film.arrangement == "series":
                rows = model.film.active_rows(dof)
                K_c = model.film.own_matrices(rows)[2]
                Z_f = model.film.film_impedance(omega, rows)
                u = np.linalg.solve(K_c + Z_f, K_c @ y)[0]
                stationary, rotating = model.film.coordinates
                x2 = X[dof.index(rotating)] if rotating in dof else 0.0
                internal[s, k] = x2 - u
    frequency = np.abs(speeds[:, None] * orders[None, :]) / (2 * math.pi)
    return HarmonicResponse(speed=speeds, order=orders, dof=dof, displacement=displacement,
                            internal_displacement=internal, opening_force=opening, force=force,
                            frequency=frequency, film_load=film_load, stable=stable,
                            relative_tilt=relative_tilt,
                            runout=float(sum(r.amplitude for r in runouts)))


def tilted_minimum_gap(minimum_film_thickness, outer_radius: float, misalignment) -> np.ndarray:
    """h_min - r_o |gamma| (m): the smallest gap of a face of untilted minimum gap
    `minimum_film_thickness` (m) under the relative tilt magnitude `misalignment` (rad) at the
    outer radius `outer_radius` (m); <= 0 where the faces would touch (reported: the linear
    film model does not hold there, no exception)."""
    outer = positive("outer_radius", outer_radius)
    return np.asarray(minimum_film_thickness, dtype=float) - outer * np.abs(misalignment)
