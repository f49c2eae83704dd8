"""Files of the seal pipeline: config, HDF5 results, browsing.

- ``config``         load and validate a study config (YAML-1.1 numbers, schema defaults, physics)
- ``inputs``         fem/dynamics inputs built from a validated config (section keys = field names)
- ``params``         the config subset each stage reads (its Snakemake params, its provenance)
- ``sweep``          value ranges, the map's speeds and batches, the sweep's variants
- ``speeds``         rpm (the user's edge) to rad/s, and the speed in file names
- ``film_element``   the one adapter of a film result to the dynamics film element
- ``checks``         the checks no schema or dataclass makes (finiteness, whole speeds, sample rate,
                     run size, mesh file)
- ``errors``         ConfigError, which names the key path and the value; the no-equilibrium message
- ``atomic``         outputs that appear only once complete (staging folder, rename)
- ``hdf5``           atomic HDF5 files, arrays with units and dimension scales, provenance
- ``film_file``, ``dynamics_file``, ``shaft_file``, ``study_file``   the four kinds of result file
                     (layouts in their docstrings)
- ``browse``         the ``seal-results`` command
- ``figures``        the workflow's figures
"""
