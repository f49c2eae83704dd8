"""The oil film of the mechanical seal face (scikit-fem): mass-conserving (JFO, the default) or
Reynolds (Swift–Stieber) cavitation, asperity contact, the gap the faces balance at, and the film
at its own temperature with the rings that conduct its heat.

The rooms, from the ground up (each imports only the rooms above it in this list):

- ``parameters``   frozen, validated inputs: FaceGeometry, Fluid, BoundaryPressures, MeshOptions
- ``quantities``   the declaration of a result field (units, description, dimensions)
- ``serial``       BLAS on one thread while a film is solved
- ``liquid``       the sealed liquid: μ(T) laws (constant, Walther, Vogel), heat properties
- ``film/``        the film's numerics: mesh, thickness, Reynolds forms, assembly, the two
                   cavitation models, transport, coefficients (``fem.film``'s docstring)
- ``rings/``       the rings as solids: sections, conduction, elasticity, convection
- ``contact``      the faces' contact: HertzContact (in series), AsperityContact (GW, in parallel)
- ``operating``    the closing force and the force balance that finds the gap (ClosingForce)
- ``result``       FilmResult, each field declared with its units
- ``outputs``      the output families that make a FilmResult of a solved film
- ``solve``        FilmModel, solve_film, solve_operating_point: inputs in, a FilmResult out
- ``thermal/``     the film at its temperature: the heat it makes, its path, the coupled iteration
- ``figures``      the pressure and film-fraction maps of a FilmResult (matplotlib, lazily)
- ``export``       the only file I/O: meshio conversion, XDMF/VTU fields, reading a mesh file
"""

from . import rings
from .contact import AsperityContact, HertzContact
from .operating import ClosingForce, NoEquilibrium, closing_force
from .parameters import BoundaryPressures, FaceGeometry, Fluid, MeshOptions, ParameterError
from .result import FilmResult
from .rings import (ROTATING_RING, STATIONARY_RING, RingConduction, RingDeformation, RingSection,
                    RingsModel, RingTemperature)
from .rings.convection import becker_convection
from .solve import FilmModel, solve_film, solve_operating_point

__all__ = ["FaceGeometry", "Fluid", "BoundaryPressures", "MeshOptions", "HertzContact",
           "AsperityContact", "ClosingForce", "closing_force", "FilmModel", "solve_film",
           "solve_operating_point", "FilmResult", "ParameterError", "NoEquilibrium"]
__all__ += [*rings.__all__, "becker_convection"]
