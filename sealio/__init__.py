"""Files of the seal pipeline: config, HDF5 results, browsing.

- ``config``         load and validate a study config (YAML-1.1 numbers, schema defaults, physics);
                     re-exports the builders of ``inputs``
- ``inputs``         fem/dynamics inputs built from a validated config; the config subset of each stage
- ``checks``         the checks no schema or dataclass makes (finiteness, whole speeds, sample rate,
                     run size, mesh file)
- ``errors``         ConfigError, which names the key path and the value
- ``atomic``         outputs that appear only once complete (staging folder, rename)
- ``hdf5``           atomic HDF5 files, arrays with units and dimension scales, provenance
- ``film_file``, ``dynamics_file``, ``shaft_file``, ``study_file``   the four kinds of result file
                     (layouts in their docstrings)
- ``browse``         the ``seal-results`` command
- ``figures``        the workflow's figures
"""
