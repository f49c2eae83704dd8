"""The film at its own temperature: the heat the film makes, where it goes, and the coupled
iteration of film, heat and force balance.

- ``film_heat``    the heat the film makes: viscous shear, asperity friction, by radius
- ``heat_path``    where it goes: one conductance or the rings (``fem.rings``), and the leakage
- ``iteration``    the film, the heat balance and the force balance converged together
"""

from .iteration import THERMAL_MODELS, RingsState, ThermalFilm, ThermalOptions, isothermal

__all__ = ["ThermalFilm", "ThermalOptions", "RingsState", "isothermal", "THERMAL_MODELS"]
