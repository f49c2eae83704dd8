"""The seal at its temperature: ISO VG 32, the heat through both rings, their thermal coning.

    python docs/examples/thermal_film.py

The default face, balance ratio 0.75 and 1.5 bar of spring pressure; Becker's convection on the
rings' wetted surfaces; each speed starts from the film of the one before. Beside each thermal
film, the isothermal film of the same oil at the sealed 40 °C.
"""

import math

from fem import (AsperityContact, BoundaryPressures, ClosingForce, FaceGeometry, FilmModel,
                 Fluid, MeshOptions, closing_force)
from fem.rings import RingsModel
from fem.liquid import Liquid
from fem.thermal import ThermalFilm, ThermalOptions
from fem.liquid import WaltherViscosity

face = FaceGeometry(inner_radius=0.0315, outer_radius=0.0375, film_thickness=3.43e-6,
                    coning=1.5e-4, waviness_amplitude=0.5e-6, waviness_count=3)
pressures = BoundaryPressures(inner=1.0e5, outer=5.0e5)
contact = AsperityContact(roughness=0.3e-6, asperity_density=6.667e9, asperity_radius=20e-6,
                          modulus=2.45e10, friction_coefficient=0.1)
force = closing_force(ClosingForce(balance_ratio=0.75, spring_pressure=1.5e5), face, pressures)
oil = WaltherViscosity(kinematic_viscosity_40C=3.2e-5, kinematic_viscosity_100C=5.4e-6,
                       density=870.0)                                   # ISO VG 32
model = FilmModel(face, Fluid(viscosity=float(oil(313.15))), pressures, MeshOptions(16, 192),
                  contact)
thermal = ThermalFilm(model, oil, Liquid(), ThermalOptions("rings", sealed_temperature=313.15,
                                                           deformation=True),
                      RingsModel(face.inner_radius, face.outer_radius))  # paper Table 1 rings

print(f"{'rpm':>6} {'h0 iso/thermal [um]':>20} {'torque iso/thermal [N m]':>25} "
      f"{'T_max [C]':>9} {'heat [W]':>8} {'coning change [rad]':>19}")
film = None
for rpm in (800, 1600, 3000):
    speed = 2 * math.pi * rpm / 60
    isothermal = model.balance(speed, force)
    film, rings = thermal.balance(speed, force, warm=film)
    print(f"{rpm:6d} {isothermal.gap * 1e6:9.3f} / {film.gap * 1e6:6.3f} "
          f"{isothermal.friction_torque:12.3f} / {film.friction_torque:8.3f} "
          f"{film.temperature_max - 273.15:9.1f} {film.heat_generated:8.1f} "
          f"{film.coning_change:19.3g}")
print(f"heat at {rpm} r/min: {film.heat_rotating_ring:.1f} W into the rotating ring, "
      f"{film.heat_stationary_ring:.1f} W into the stationary ring, {film.heat_leakage:.2g} W "
      f"with the leakage")
