# The default study with smooth faces: the smooth-film Reynolds equation (no flow factors), the
# same seal, oil, heat and contact. Merged over config/config.yaml; docs/default-study.md sets it
# beside the default (average flow) study.
study: smooth
roughness:
  model: smooth
