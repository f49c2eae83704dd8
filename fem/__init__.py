"""The oil film of the mechanical seal face (scikit-fem): mass-conserving (JFO, the default) or
Reynolds (Swift–Stieber) cavitation, asperity contact, and the gap the faces balance at.

Modules, in the order a solve uses them:

- ``parameters``   frozen, validated inputs: FaceGeometry, Fluid, BoundaryPressures, MeshOptions
- ``contact``      the faces' contact: HertzContact (in series), AsperityContact (GW, in parallel)
- ``operating``    the closing force and the force balance that finds the gap (ClosingForce)
- ``mesh``         structured periodic annulus (P1, curved P2), polar grid, external meshes
- ``thickness``    film thickness h(r, θ) = h0 + β (r − r_i) + a cos(N θ)
- ``forms``        the Reynolds terms as scikit-fem forms
- ``pattern``      the sparsity pattern of a mesh's matrices, its solver blocks (once per mesh)
- ``assembly``     the Reynolds system assembled on one basis
- ``cavitation``   the Reynolds condition p >= p_cav as a bound-constrained QP (safeguarded PDAS)
- ``pressure``     the Reynolds pressure on one system: linear or cavitating interior
- ``transport``    the upwinded Couette transport of the film content (mass-conserving film)
- ``jfo``          mass-conserving cavitation (JFO / Elrod–Adams) as a complementarity problem
- ``nested``       first guess of the cavitated zone from coarser structured films
- ``coefficients`` load, centre of pressure, stiffness, damping, leakage, friction, k_nx3
- ``serial``       BLAS on one thread while a film is solved
- ``solve``        FilmModel, solve_film, solve_operating_point: inputs in, a SolvedFilm
- ``outputs``      the output families that make a FilmResult of a SolvedFilm
- ``result``       FilmResult, each field declared with its units (``quantities``)
- ``figures``      the pressure and film-fraction maps of a FilmResult (matplotlib, lazily)
- ``export``       the only file I/O: meshio conversion, XDMF/VTU fields, reading a mesh file
- ``rings``        heat conduction in the two seal rings fed by the face flux (RingsModel)
- ``rings_mesh``   the rings' meridian sections as one Q2 mesh, the contact strip's trace
- ``rings_elasticity`` the rings' axisymmetric thermoelasticity (thermal coning)
- ``viscosity``    the liquid's μ(T): constant, Walther (ASTM D341), Vogel
- ``thermal``      the film at its temperature: heat, heat paths, the coupled fixed point
- ``convection``   Becker's correlation for the ring → sealed liquid convection
"""

from .contact import AsperityContact, HertzContact
from .convection import becker_convection
from .operating import ClosingForce, NoEquilibrium, closing_force
from .parameters import BoundaryPressures, FaceGeometry, Fluid, MeshOptions, ParameterError
from .result import FilmResult
from .rings import (ROTATING_RING, STATIONARY_RING, RingConduction, RingDeformation, RingSection,
                    RingsModel, RingTemperature)
from .solve import FilmModel, solve_film, solve_operating_point

__all__ = ["FaceGeometry", "Fluid", "BoundaryPressures", "MeshOptions", "HertzContact",
           "AsperityContact", "ClosingForce", "closing_force", "FilmModel", "solve_film",
           "solve_operating_point", "FilmResult", "ParameterError", "NoEquilibrium"]
__all__ += ["RingSection", "ROTATING_RING", "STATIONARY_RING", "RingsModel", "RingConduction",
            "RingTemperature", "RingDeformation", "becker_convection"]
