# The default study with the film held at the sealed oil's temperature: the same seal and oil
# (ISO VG 32 at 40 degC, 0.0278 Pa s), no heat balance, no thermal coning. Merged over
# config/config.yaml; docs/default-study.md sets it beside the default (thermal) study.
study: isothermal
thermal:
  model: isothermal
  deformation: false
