# Reproduction of the paper (its 800/1200/1600 r/min runs, 5 s from rest): its own axial film
# stiffness k_nx3 = 6.6e5 N/m (Table 4) instead of the film solve's, no film damping and no modal
# damping (the paper's model is undamped). Merged over config/config.yaml: the face, shaft,
# parameters and loads are the default study's (the paper's Tables 1-4); the film jobs still run
# and give the steady opening force W0.
study: paper
speeds_rpm: [800, 1200, 1600]
map:
  speeds_rpm: {start: 0, stop: 3000, step: 50}   # the Campbell diagram that tests the paper's resonance claim
# The paper's film: a commercial FE solve at its imposed h0 = 3.43 um with the faces in series
# through the Hertz contact (its eq. 12). It shows a pressure field with p >= 0 and no film
# fraction, so we read it as the Reynolds (Swift-Stieber) condition. The film here only gives W0:
# the axial stiffness and damping are the paper's own (below).
roughness:
  model: smooth                # the paper's film is the smooth Reynolds equation
fluid:
  cavitation_model: reynolds
  viscosity_law: constant      # the paper's film: 0.03 Pa s, isothermal
thermal:
  model: isothermal
  deformation: false
operating:
  gap: imposed
contact:
  model: hertz_series
dynamics:
  duration: 5.0                # s, as the paper's Figs. 6-10
  sample_rate: 20000.0         # Hz
  damping_ratio: 0.0
  preset: paper
  model: paper                 # the paper's 11 coordinates (no tilt), whatever the default study runs
  axial_film_stiffness: 6.6e+5 # N/m, the paper's k_nx3
  axial_film_damping: 0.0      # N s/m
