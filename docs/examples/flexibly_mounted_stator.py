"""A flexibly mounted stator on a full film: its whirl, its stability threshold and how it tracks
the rotor's runout (physics notes section 6, docs/model.md "Tilt").

The stator tilts (ay1, az1) on its O-ring mount (K_s, D_s); the rotor is rigid (its coordinates
are absent from the model: ground) and its face runs out by gamma_r, turning with the shaft. The
full film's angular block is K = [[S, k], [-k, S]] with k = w D / 2, C = D I. Below the onset
Omega_cr = 2 omega_n (1 + D_s/D) the stator is stable; above it a forward whirl at omega_n grows.

    python docs/examples/flexibly_mounted_stator.py
"""

import math

import numpy as np

from dynamics import (FilmElement, LinearModel, Runout, harmonic_response, natural_modes,
                      stability_onset)

I_T, K_S, D_S = 4.6e-3, 2.0e3, 2.0      # stator: kg m^2, N m/rad, N m s/rad (mount per axis)
S, D = 3.0e4, 40.0                      # film: angular stiffness N m/rad, damping N m s/rad
RUNOUT = 1.0e-4                         # rad


def film(speed):
    """The full film's element at `speed` rad/s (the axial row: a stiff film on the stator)."""
    kappa = speed * D / 2
    return FilmElement("parallel", 2.5e8, 2.0e5, 0.0,
                       film_stiffness_matrix=[[2.5e8, 0, 0], [0, S, kappa], [0, -kappa, S]],
                       film_damping_matrix=np.diag([2.0e5, D, D]))


def stator(element, speed=None):
    return LinearModel(("x1", "ay1", "az1"), np.diag([7.92, I_T, I_T]), np.diag([0.0, D_S, D_S]),
                       np.diag([9.2e6, K_S, K_S]), film=element)


omega_n = math.sqrt((K_S + S) / I_T)
closed_form = 2 * omega_n * (1 + D_S / D)
speeds = np.linspace(0.0, 2 * closed_form, 9)
onset = stability_onset(speeds, [film(w) for w in speeds], stator)
print(f"omega_n = {omega_n:.1f} rad/s; onset {onset.speed:.3f} rad/s by root bracketing, "
      f"closed form 2 omega_n (1 + D_s/D) = {closed_form:.3f} rad/s")
print(f"at the onset: {onset.whirl} whirl at {onset.damped_frequency:.2f} Hz "
      f"(omega_n / 2 pi = {omega_n / (2 * math.pi):.2f} Hz)")

print("speed [rad/s]  least damped tilt mode                       misalignment / runout")
for speed in speeds[1::2]:
    model = stator(film(speed))
    modes = natural_modes(model)
    k = max((k for k in range(len(modes.kind)) if modes.tilting[k]),
            key=lambda k: -modes.decay_rate[k])
    ratio = harmonic_response([speed], model, [Runout("runout", RUNOUT)]).misalignment_ratio()[0]
    print(f"{speed:12.0f}   {modes.whirl[k]:8s} {modes.damped_frequency[k]:7.1f} Hz, log dec "
          f"{modes.log_decrement[k]:+.3f}{'  UNSTABLE' if modes.unstable[k] else '':10s}"
          f"  {ratio:.3f}")
