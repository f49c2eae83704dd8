"""The one place a film result becomes the film element of the dynamics model (fem → dynamics),
with the axial coefficients a config may impose instead."""

from __future__ import annotations

import dataclasses

from dynamics import FilmElement, film_element


@dataclasses.dataclass(frozen=True)
class FilmOverrides:
    """Axial film coefficients that replace the film solve's when not None (the config keys of
    the same names under ``dynamics``).

    axial_film_stiffness: the axial stiffness of film and contact together, k_nx3, N/m (the
    paper's 6.6e5); axial_film_damping: c_e, N s/m.
    """

    axial_film_stiffness: float | None = None
    axial_film_damping: float | None = None

    def element(self, film) -> FilmElement:
        """The film element of a film result (``fem.FilmResult`` or what a film file holds):
        its contact model, k_e, c_e, contact stiffness and opening force W0 + F_c, with the
        overrides applied. An imposed k_nx3 is one spring in parallel with the (imposed or
        solved) c_e: the paper's model."""
        damping = film.damping if self.axial_film_damping is None else self.axial_film_damping
        if self.axial_film_stiffness is not None:
            return FilmElement("parallel", self.axial_film_stiffness, damping, 0.0,
                               film_load=film.opening_force)
        return film_element(film.contact_model, film.stiffness, damping, film.contact_stiffness,
                            film.opening_force)
