"""The 11-DOF seal model with the film as a Zener element: modes, damping, stability, and the
steady response to the paper's loads.

    python docs/examples/film_element_stability.py

The contact stiffness k_c in series with the film (k_e beside the squeeze damping c_e): the
ring-to-ring axial mode is held by k_c and lightly damped. A film of negative stiffness (faces
diverging towards the sealed side) is statically unstable.
"""

from dynamics import (FilmElement, build_model, default_loads, harmonic_response, natural_modes,
                      paper_parameters, paper_shaft, shaft_stiffness)
from sealio.speeds import speed_rad_s

speed = speed_rad_s(1200)  # rad/s
shaft = shaft_stiffness(paper_shaft())
for k_e in (2.5e8, -5.0e8):
    film = FilmElement("series", film_stiffness=k_e, film_damping=2.0e7, contact_stiffness=4.32e8,
                       film_load=715.0)
    modes = natural_modes(build_model(paper_parameters(damping_ratio=0.02), shaft, film))
    print(f"k_e = {k_e:.3g} N/m: {modes.stability_message(speed)}")

model = build_model(paper_parameters(damping_ratio=0.02), shaft,
                    FilmElement("series", 2.5e8, 2.0e7, 4.32e8, film_load=715.0))
for row in natural_modes(model).to_table()[:5]:
    print(f"  mode {row['mode']}: {row['damped_frequency_hz']:8.1f} Hz, log decrement "
          f"{row['log_decrement']:.3g}, {row['kind']}, {row['dominant_dof']}")
steady = harmonic_response([speed], model, default_loads())
print(f"steady opening-force fluctuation at 1200 r/min: "
      f"{steady.steady_amplitude('opening_force')[0]:.2f} N")
