"""Reynolds film of the mechanical seal face (scikit-fem)."""
