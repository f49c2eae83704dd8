"""Film thickness h(r, θ) = h0 + β (r − r_i) + a cos(N θ) at arbitrary points of the face."""

from __future__ import annotations

import numpy as np

from ..parameters import FaceGeometry


def film_thickness(face: FaceGeometry, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Gap h (m) at Cartesian points (x, y) in m, any array shape."""
    radius = np.hypot(x, y)
    angle = np.arctan2(y, x)
    return (face.film_thickness + face.coning * (radius - face.inner_radius)
            + face.waviness_amplitude * np.cos(face.waviness_count * angle))
