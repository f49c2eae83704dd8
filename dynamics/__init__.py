"""11-DOF ring-ring-shaft dynamics of the mechanical seal."""
