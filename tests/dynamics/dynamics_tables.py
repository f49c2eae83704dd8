"""Test helpers: the declared dimensions of a result type, and the Campbell table of models."""

import dataclasses

import numpy as np

from dynamics import LinearModel, campbell_from_modes, natural_modes


def dims_of(obj_or_class) -> dict:
    """Field name -> dimension names of every field declared with `quantity`."""
    return {f.name: f.metadata["dims"] for f in dataclasses.fields(obj_or_class)
            if "dims" in f.metadata}


def campbell(speeds_rad_s, models_per_speed, orders, margin):
    """The Campbell table of one model per speed, as the workflow makes it: the modes of each,
    then `campbell_from_modes` (which validates); anything not a model is passed on as is."""
    models = list(models_per_speed)
    modes = [natural_modes(m) if isinstance(m, LinearModel) else m for m in models]
    mass = models[0].M if models and isinstance(models[0], LinearModel) else np.eye(1)
    return campbell_from_modes(speeds_rad_s, modes, np.asarray(mass), orders, margin)

