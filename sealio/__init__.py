"""Files of the seal pipeline: config, HDF5 results, browsing."""
