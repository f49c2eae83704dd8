# Tiny study for the tests: two speeds, a map of five, a coarse mesh, 0.2 s at 2 kHz. Merged over
# config/config.yaml (the Snakefile's default study): only the keys below differ from it; the
# film is the default's thermal one (rings and thermal coning: on the coarse mesh it costs
# milliseconds, and the workflow tests then run every thermal output).
study: test
speeds_rpm: [800, 1600]
map:
  speeds_rpm: {start: 0, stop: 1600, step: 400}
  batch: 3
paraview:
  formats: [vtu, xdmf]         # both writers run in the tests (the default writes the .vtu alone)
mesh:
  radial: 4
  circumferential: 48
  order: 2
dynamics:
  duration: 0.2                # s
  sample_rate: 2000.0          # Hz; the torsion modes (23 and 48 kHz) lie above its Nyquist frequency
