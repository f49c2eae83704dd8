"""The gap a seal runs at: the film and the asperity contact carry the closing force.

    python docs/examples/operating_point.py

Balance ratio 0.75 and 1.5 bar of spring pressure on the default face; each speed starts from
the film of the one before.
"""

from fem import (AsperityContact, BoundaryPressures, ClosingForce, FaceGeometry, FilmModel,
                 Fluid, MeshOptions, closing_force)
from sealio.speeds import speed_rad_s

face = FaceGeometry(inner_radius=0.0315, outer_radius=0.0375, film_thickness=3.43e-6,
                    coning=1.5e-4, waviness_amplitude=0.5e-6, waviness_count=3)
pressures = BoundaryPressures(inner=1.0e5, outer=5.0e5)
contact = AsperityContact(roughness=0.3e-6, asperity_density=6.667e9, asperity_radius=20e-6,
                          modulus=2.45e10, friction_coefficient=0.1)  # carbon-graphite on SiC
force = closing_force(ClosingForce(balance_ratio=0.75, spring_pressure=1.5e5), face, pressures)
model = FilmModel(face, Fluid(viscosity=0.03), pressures, MeshOptions(16, 192), contact)

print(f"F_close = {force:.1f} N")
print(f"{'rpm':>6} {'h0 [um]':>8} {'h_min/sigma':>11} {'contact':>8} {'leakage [m3/s]':>15}")
film = None
for rpm in (0, 200, 800, 1600, 3000):
    film = model.balance(speed_rad_s(rpm), force, warm=film)
    print(f"{rpm:6d} {film.gap * 1e6:8.3f} {film.gap_to_roughness:11.2f} "
          f"{film.contact_share:8.1%} {film.leakage_inner:15.3g}")
