"""The two seal rings as solids: their meridian sections, the heat they conduct from the face to
the sealed liquid, the convection that takes it there, and their axisymmetric deformation.

- ``mesh``         the rings' meridian sections as one Q2 mesh, the contact strip's trace
- ``conduction``   steady conduction fed by the face flux; the rings' model (RingsModel)
- ``elasticity``   the rings' axisymmetric thermoelasticity (thermal coning)
- ``convection``   Becker's correlation for the ring → sealed liquid convection

Each imports only ``fem.parameters``, ``fem.quantities`` and its neighbours here.
"""

from .conduction import (ROTATING_RING, STATIONARY_RING, RingConduction, RingDeformation,
                         RingSection, RingsModel, RingTemperature)

__all__ = ["RingSection", "ROTATING_RING", "STATIONARY_RING", "RingsModel", "RingConduction",
           "RingTemperature", "RingDeformation"]
