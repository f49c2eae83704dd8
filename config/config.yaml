# Default study: the paper's seal (Tables 1-4) with a coned, wavy face: at each speed the gap
# where the mass-conserving film (with Patir & Cheng's flow factors of the faces' roughness) and
# the asperity contact carry the closing force at the film's own temperature (ISO VG 32, heat through both rings, thermal coning), the film
# element of the 11-DOF model, a stability map over 0-3000 r/min. SI units; speeds in rpm.
# Every key and its default: docs/configuration.md.
study: example
speeds_rpm: [800, 1200, 1600]  # full results: film file, time response from rest, figures
map:                           # film, operating point, modes, stability, harmonic response
  speeds_rpm: {start: 0, stop: 3000, step: 50}

face:                          # the contact annulus between the rings (Table 1 overlap)
  inner_radius: 0.0315         # m
  outer_radius: 0.0375         # m
  film_thickness: 3.43e-6      # m, h0 at the inner radius: the paper's (Hamrock-Dowson); here only the start of the force balance
  coning: 1.5e-4               # rad: gap opens by 0.9 um towards the outer (high-pressure) edge
  waviness:
    amplitude: 0.5e-6          # m
    count: 3                   # waves per revolution
roughness:                     # the faces at the roughness scale (docs/model.md): Patir & Cheng's average flow
  model: patir_cheng           # smooth | patir_cheng
  rms: 0.32e-6                 # m, sigma of both faces: lapped carbon Rq 0.3 um with SiC 0.1 um; the contact's sigma_s = 0.95 sigma
  orientation: 1.0             # Peklenik gamma: lapped faces, isotropic
  rotating_share: 0.5          # sigma_rot^2 / sigma^2: taken alike (no shear flow, no phi_fs) until phi_fs's sign is checked
fluid:
  viscosity: 0.03              # Pa s: the constant law's (viscosity_law: constant)
  cavitation_pressure: 0.0     # Pa (absolute); null switches cavitation off
  cavitation_model: jfo        # mass-conserving (JFO / Elrod-Adams) | reynolds (Swift-Stieber)
  viscosity_law: walther       # constant | walther (ASTM D341 from the datasheet) | vogel
  walther:                     # ISO VG 32
    kinematic_viscosity_40C: 3.2e-5    # m^2/s at 313.15 K
    kinematic_viscosity_100C: 5.4e-6   # m^2/s at 373.15 K
  density: 870.0               # kg/m^3
  specific_heat: 1950.0        # J/(kg K)
  thermal_conductivity: 0.13   # W/(m K)
thermal:                       # the seal at its temperature (docs/model.md)
  model: rings                 # isothermal | global | rings: conduction in both rings' sections
  sealed_temperature: 313.15   # K, the sealed oil
  convection: {rotating: becker, stationary: becker, stationary_swirl: 0.5}   # W/(m^2 K) or becker (Becker 1963); the stator's at half the speed
  deformation: true            # thermal coning: the rings' thermoelastic coning joins the gap
rings:                         # paper Table 1 sections; materials: carbon-graphite / SiC; density: the ring's mass and inertias (kg/m^3)
  rotating: {inner_radius: 0.0315, outer_radius: 0.040, length: 0.030, conductivity: 10.0,
             expansion: 4.9e-6, youngs_modulus: 1.3e+10, poisson_ratio: 0.2, density: 1850.0}
  stationary: {inner_radius: 0.030, outer_radius: 0.0375, length: 0.010, conductivity: 120.0,
               expansion: 4.3e-6, youngs_modulus: 4.1e+11, poisson_ratio: 0.15, density: 3100.0}
pressure:
  inner: 1.0e+5                # Pa (absolute) at r = inner_radius
  outer: 5.0e+5                # Pa (absolute) at r = outer_radius
operating:
  gap: balanced                # h0 from the force balance | imposed: face.film_thickness
closing:                       # F_close = A [p_i + B (p_o - p_i) + p_sp], A = pi (r_o^2 - r_i^2)
  balance_ratio: 0.75          # B
  spring_pressure: 1.5e+5      # Pa, spring force / face area
contact:
  model: asperity              # Greenwood-Williamson beside the film (carbon-graphite on SiC defaults) | hertz_series (paper eq. 12)
mesh:
  radial: 16                   # elements across the face width
  circumferential: 192         # elements around
  order: 2                     # 1 or 2 (Lagrange P1 / P2)

shaft:                         # simply supported shaft (Table 1); E is not in the paper
  diameter: 0.057              # m
  length: 1.5                  # m, between the supports
  youngs_modulus: 2.1e+11      # Pa, steel
  stationary_ring_position: 0.2    # m from the left support (L1)
  rotating_ring_position: 0.35     # m from the left support (L1 + L2)

dynamics:
  duration: 5.0                # s of simulated response from rest
  sample_rate: 20000.0         # Hz, output samples of the time histories
  damping_ratio: 0.02          # modal damping ratio added to the film damping (0: the paper's undamped model)
  preset: paper                # spring network: paper (the paper's reading) | seated (stationary ring held by its seat)
  model: tilt                  # coordinates: tilt (the 11 + the rings' tilts ay1, az1, ay2, az2) | paper (the 11)
  mount:                       # angular support per tilt axis; the paper gives none: estimates (docs/model.md, Tilt)
    stationary_stiffness: 2.0e+3   # N m/rad, stationary ring's seat / O-ring
    stationary_damping: 2.0        # N m s/rad
    rotating_stiffness: 5.0e+4     # N m/rad, rotating ring's seat on the shaft
    rotating_damping: 5.0          # N m s/rad
    rotating_damping_frame: rotating   # the seat's dashpot turns with the shaft (internal damping) | stationary
  inertia_transverse_stationary: null  # kg m^2 about the mass centre; null: the ring's own from rings.stationary (2.88e-5)
  inertia_transverse_rotating: null    # kg m^2; null: the ring's own from rings.rotating (7.66e-5)
  inertia_polar_rotating: null         # kg m^2, its gyroscopic I_p; null: the ring's own (1.373e-4); Table 4's 0.0154 is ring + seat
  mass_centre_offset_rotating: 0.015   # m, the rotating ring's mass centre behind its face (half its 30 mm)
  shaft_slope: true            # the rotating ring's seat on the bending shaft's slope
  runout: 1.0e-4               # rad, tilt of the rotating face to the shaft axis, turning at 1x
  initial_misalignment: 0.0    # rad, stationary ring's seat tilt about y
  axial_film_stiffness: null   # N/m; null: k_nx3 from the film solve of each speed (paper: 6.6e+5)
  axial_film_damping: null     # N s/m; null: c_e from the film solve of each speed (paper: 0.0)
  parameters:                  # Table 4 (a reading of the garbled table: docs/paper.md "Table 4")
    mass_stationary_ring: 7.92     # kg, stationary ring + seat (m1)
    mass_rotating_ring: 2.4        # kg, rotating ring + seat (m2)
    mass_shaft: 4.34               # kg (m3)
    inertia_rotating_ring: 0.0154  # kg m^2, polar, theta1
    inertia_shaft: 0.0141          # kg m^2, polar, theta2
    k_nx2: 5.6e+6                  # N/m, shaft axial to ground
    k_nx4: 6.63e+7                 # N/m, rings to shaft, axial (reading "6.63e7" of "2 ... 6.63e7")
    k_ex2: 3.8e+6                  # N/m, (reading "3.8e6" of "8 ... 3.8e6"); the paper never says where it acts: unused
    k_ex3: 9.2e+6                  # N/m, stationary ring to its housing, axial (seated preset)
    k_ey2: 5.8e+8                  # N/m, stationary ring to shaft, y
    k_ez2: 5.8e+8                  # N/m, stationary ring to shaft, z
    k_ey3: 6.8e+8                  # N/m, stationary ring to housing, y
    k_ez3: 6.8e+8                  # N/m, stationary ring to housing, z
    k_ey4: 6.4e+8                  # N/m, rotating ring to shaft, y
    k_ez4: 6.4e+8                  # N/m, rotating ring to shaft, z
    k_ty3: 4.6e+7                  # N/m, ring to ring, tangential y
    k_tz3: 4.6e+7                  # N/m, ring to ring, tangential z
    k_theta1: 6.67e+8              # N m/rad, rotating ring torsion to ground
    k_theta2: 1.08e+8              # N m/rad, shaft torsion to ground
    k_theta12: 4.47e+8             # N m/rad, rotating ring to shaft torsion
  loads:                       # Table 2 (our reading: docs/paper.md "Loads"); order = multiple of the shaft speed (0: constant from t = 0)
    - {name: F1, dofs: [y2, z2], amplitude: 189.3, order: 1, phase: 0.0, speed_exponent: 0.0}   # two dofs: rotating in that plane
    - {name: F1x, dofs: [x2], amplitude: 189.3, order: 1, phase: 0.0, speed_exponent: 0.0}
    - {name: F2, dofs: [y3, z3], amplitude: 191.6, order: 1, phase: 0.0, speed_exponent: 0.0}
    - {name: F2x, dofs: [x3], amplitude: 191.6, order: 1, phase: 0.0, speed_exponent: 0.0}
    - {name: M1, dofs: [theta1], amplitude: 64.43, order: 0, phase: 0.0, speed_exponent: 0.0}
    - {name: M2, dofs: [theta2], amplitude: 79.57, order: 0, phase: 0.0, speed_exponent: 0.0}
  spectrum:
    window: hann               # hann | boxcar
    peaks: 5                   # number of spectrum peaks reported
  campbell:                    # modes over the map speeds (each speed with its own film)
    orders: [1, 2, 3]          # excitation orders (multiples of the shaft speed) drawn and checked
    margin: 0.1                # flag a speed where |f_exc - f_n| < margin * f_n
