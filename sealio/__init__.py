"""Files of the seal pipeline: config, HDF5 results, browsing.

- ``config``         load and validate a study config (YAML-1.1 numbers, schema defaults, physics);
                     re-exports the builders of ``inputs``
- ``inputs``         fem/dynamics inputs built from a validated config; the config subset of each stage
- ``checks``         the physics checks no schema or dataclass makes (finiteness, sample rate, mesh file)
- ``errors``         ConfigError, which names the key path and the value
- ``hdf5``           atomic files, arrays with units and dimension scales, provenance
- ``film_file``, ``dynamics_file``, ``study_file``   the three kinds of result file (layouts in
                     their docstrings)
- ``browse``         the ``seal-results`` command
- ``figures``        the workflow's figures
"""
