"""The one place a film result becomes the film element of the dynamics model (fem → dynamics),
with the axial coefficients a config may impose instead."""

from __future__ import annotations

import dataclasses

import numpy as np

from dynamics import FilmElement, film_element
from dynamics.film import CONTACT_MODELS
from sealio.errors import ConfigError

#: The film result's tilt coefficients the tilt model reads (fem.FilmResult field names).
TILT_FIELDS = ("film_stiffness_matrix", "film_damping_matrix", "angular_contact_stiffness")


@dataclasses.dataclass(frozen=True)
class FilmOverrides:
    """Axial film coefficients that replace the film solve's when not None (the config keys of
    the same names under ``dynamics``).

    axial_film_stiffness: the axial stiffness of film and contact together, k_nx3, N/m (the
    paper's 6.6e5); axial_film_damping: c_e, N s/m. film_element: ``impedance`` (the film's
    impedance with its memory's internal states, where the film file holds them) or
    ``coefficients`` (K + iωC, K the quasi-static stiffness).
    """

    axial_film_stiffness: float | None = None
    axial_film_damping: float | None = None
    film_element: str = "impedance"

    def memory(self, film) -> dict:
        """The film's memory as FilmElement fields (K_inf and the reduced element's states, and
        its exact impedance at 1x and 2x the speed for the harmonic response), or nothing: with ``coefficients``, with imposed axial coefficients (the paper's model), or
        for a film without memory (the Reynolds film, a full film: K + sC is its impedance)."""
        if (self.film_element != "impedance" or self.axial_film_stiffness is not None
                or self.axial_film_damping is not None):
            return {}
        internal = getattr(film, "impedance_internal", None)
        if internal is None or np.shape(internal)[0] == 0:
            return {}
        memory = {"film_stiffness_high_frequency": np.asarray(film.film_stiffness_high_frequency),
                  "memory_internal": np.asarray(internal),
                  "memory_input": np.asarray(film.impedance_input),
                  "memory_output": np.asarray(film.impedance_output)}
        frequency = getattr(film, "harmonic_impedance_frequency", None)
        if frequency is not None and np.size(frequency):
            # the harmonic response at 1x and 2x from the film's exact impedance there
            memory.update(harmonic_frequency=2.0 * np.pi * np.asarray(frequency),
                          harmonic_impedance_real=np.asarray(film.harmonic_impedance_real),
                          harmonic_impedance_imag=np.asarray(film.harmonic_impedance_imag))
        return memory

    def element(self, film, tilt: bool = False) -> FilmElement:
        """The film element of a film result (``fem.FilmResult`` or what a film file holds):
        its contact model, k_e, c_e, contact stiffness and opening force W0 + F_c, with the
        overrides applied. An imposed k_nx3 is one spring in parallel with the (imposed or
        solved) c_e: the paper's model.

        tilt: for the tilt model, the film's 3x3 matrices (`film_stiffness_matrix`,
        `film_damping_matrix`, rows (F, M_y, M_z), columns (z, gamma_y, gamma_z), SI) join the
        element, with the contact's stiffness per tilt axis, `angular_contact_stiffness` (the
        film solve's: Hertz's k_c spread evenly over the face, or the asperity contact's own,
        docs/model.md "Tilt"). False: the axial element alone."""
        damping = film.damping if self.axial_film_damping is None else self.axial_film_damping
        if not tilt:
            if self.axial_film_stiffness is not None:
                return FilmElement("parallel", self.axial_film_stiffness, damping, 0.0,
                                   film_load=film.opening_force)
            memory = self.memory(film)
            if memory:
                return FilmElement(CONTACT_MODELS[film.contact_model], film.stiffness, damping,
                                   film.contact_stiffness, film_load=film.opening_force,
                                   **memory)
            return film_element(film.contact_model, film.stiffness, damping,
                                film.contact_stiffness, film.opening_force)
        missing = [name for name in TILT_FIELDS if getattr(film, name, None) is None]
        if missing:
            raise ConfigError("dynamics.model", "tilt",
                              f"the tilt model needs the film's {' and '.join(missing)}, which "
                              "this film result does not hold: solve the films with a fem that "
                              "computes the tilt coefficients")
        K = np.array(film.film_stiffness_matrix, dtype=float)
        C = np.array(film.film_damping_matrix, dtype=float)
        C[0, 0] = damping
        if self.axial_film_stiffness is not None:  # refused by sealio.checks before any job
            raise ConfigError("dynamics.axial_film_stiffness", self.axial_film_stiffness,
                              "an imposed k_nx3 has no tilt rows: use dynamics.model paper")
        K[0, 0] = film.stiffness
        return FilmElement(CONTACT_MODELS[film.contact_model], float(film.stiffness), damping,
                           float(film.contact_stiffness), film_load=film.opening_force,
                           film_stiffness_matrix=K, film_damping_matrix=C,
                           angular_contact_stiffness=float(film.angular_contact_stiffness),
                           **self.memory(film))
