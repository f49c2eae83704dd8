"""The film of a coned, wavy seal face under both cavitation models, at an imposed gap.

    python docs/examples/film_cavitation_models.py

The Reynolds (Swift-Stieber) condition creates liquid where the gap diverges: its inner and outer
leakages disagree. The mass-conserving (JFO) film balances them and carries less load.
"""

from fem import BoundaryPressures, FaceGeometry, Fluid, MeshOptions, solve_film
from sealio.speeds import speed_rad_s

face = FaceGeometry(inner_radius=0.0315, outer_radius=0.0375, film_thickness=3.43e-6,
                    coning=1.5e-4, waviness_amplitude=0.5e-6, waviness_count=3)
pressures = BoundaryPressures(inner=1.0e5, outer=5.0e5)  # Pa, absolute
speed = speed_rad_s(1200)  # rad/s

print(f"{'model':>9} {'W [N]':>8} {'k_e [N/m]':>10} {'Q_in [m3/s]':>12} {'Q_out [m3/s]':>12}")
for model in ("reynolds", "jfo"):
    film = solve_film(face, Fluid(viscosity=0.03, cavitation_pressure=0.0,
                                  cavitation_model=model),
                      pressures, speed, MeshOptions(radial=16, circumferential=192, order=2))
    print(f"{model:>9} {film.load:8.1f} {film.stiffness:10.3g} {film.leakage_inner:12.3g} "
          f"{film.leakage_outer:12.3g}")
