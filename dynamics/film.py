"""The film between the seal faces as one declared element of the dynamic model.

The film solver (`fem`) hands over numbers per speed -- its stiffness k_e = -dW/dh0, its squeeze
damping c_e = -dW/dh', its load W0 -- and the contact model says how the face contact joins it.
This module turns them into one `FilmElement` between the two axial ring coordinates, stationary
side first (``("x1", "x2")``). It never imports `fem` (as ROSS keeps its seal solvers apart
from the element that consumes their coefficients).

Sign convention. x is axial, pointing from the stationary ring (1) to the rotating ring (2), so
the gap change is dh = x2 - x1 (opening > 0). The element force F_el is the force it adds to
the steady state, positive when the element is stretched (gap opened): it pulls x1 by +F_el and
x2 by -F_el. The opening force on the face is

    F_open = W0 - F_el.

Arrangements (`arrangement`):

* ``"series"`` (contact model ``hertz_series``, paper eq. 12): a Zener element,
  x1 --k_c-- xi --(k_e || c_e)-- x2, with the massless internal coordinate xi:
  F_el = k_c (xi - x1) = k_e (x2 - xi) + c_e (x2' - xi'). One first-order internal state. Its
  complex stiffness is Z(w) = k_c (k_e + i w c_e) / (k_c + k_e + i w c_e): the series spring
  k_nx3 = k_e k_c / (k_e + k_c) at w = 0 (`combined_stiffness`), k_c at high frequency, and the
  parallel element k_e + i w c_e as k_c -> oo. With c_e = 0 the element *is* the spring k_nx3
  (no internal state, nothing singular); then xi = (k_c x1 + k_e x2) / (k_c + k_e).
* ``"parallel"`` (contact model ``asperity``, Greenwood-Williamson contact beside the film):
  the spring k_e + k_asp and the dashpot c_e, both between x1 and x2, no internal state;
  `contact_stiffness` is the asperity stiffness k_asp. F_el includes the contact, so W0
  (`film_load`) should be the whole opening force at the operating point (film load + asperity
  contact load) for F_open to be the force on the face.

A coordinate named here but absent from a model's ``dof`` is a rigid, fixed part (ground).

Tilt (`film_stiffness_matrix`, `film_damping_matrix`; physics notes section 6). With the film's
3x3 matrices the element acts on the gap's generalized coordinates y = (z, gamma_y, gamma_z):
z = x2 - x1, gamma_y = ay2 - ay1, gamma_z = az2 - az1 (`tilt_coordinates`, see
`dynamics.coordinates` for the convention), rows (F, M_y, M_z), K_ij = -dQ_i/dy_j,
C_ij = -dQ_i/dy'_j, SI (N/m, N/rad, N m/m, N m/rad and the rate counterparts). The element's
own matrices replace the scalars: film K_f + s C_f and the contact K_c = diag(k_c, k_c_gamma,
k_c_gamma), with `angular_contact_stiffness` = k_c_gamma per axis (N m/rad), as the film
solve gives it (`fem.FilmResult.angular_contact_stiffness`):

* series: the Hertz contact (k_c_gamma = k_c (r_o^2 + r_i^2) / 4, k_c spread evenly over the
  annulus) in series with the film's angular block exactly as the axial contact is in series
  with k_e: x_ring --K_c-- xi --(K_f || C_f)-- x_other, with
  three massless internal coordinates (one per row) and C_f u' = K_c y - (K_c + K_f) u for the
  film's own compression u; Z(s) = K_c (K_c + K_f + s C_f)^-1 (K_f + s C_f). C_f must then be
  zero (no internal state: the static series matrix) or invertible;
* parallel: K_f + K_c and C_f between the coordinates, with k_c_gamma the asperity contact's
  own, -int p_c'(h) r^2/2 dA.

Off-diagonal entries within ``ROUND_OFF`` of their scale are round-off and taken as 0, as k_e
is (`_round_off_free`). A model without tilt coordinates uses the z row alone: the scalar element above, whatever
matrices the element carries (``dynamics.model: paper`` is unchanged by a film with moments).

Zero and negative film stiffness. A flat face has k_e = 0 in exact arithmetic; `fem` reports it
as 0, but a film stiffness from elsewhere may carry round-off (+-1e-7 N/m). A film stiffness
with |k_e| <= ``ROUND_OFF`` x the film's own scale, c_e times ``ROUND_OFF_RATE`` (1 rad/s: far
below any mode of a seal, so the tolerance is conservative), is taken as exactly 0: for the
default face |k_e| <= 1e-9 x 1.4e7 N/m = 0.014 N/m. The contact's stiffness is no scale of
the film's: a contact made rigid (contact.stiffness 1e20) leaves the film's k_e whole. A larger negative k_e (divergent
faces) is a physical state and is kept: the model is built and its modes show the unstable real
root (`dynamics.modes`). The one degenerate case refused is series with k_e = -k_c (an
element of infinite static stiffness).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

from dynamics.quantities import Quantities, quantity
from dynamics.validation import ParameterError, finite, non_negative, one_of, positive

#: Arrangements of film and contact, and the contact models (config ``contact.model``) behind them.
ARRANGEMENTS = ("series", "parallel")
CONTACT_MODELS = {"hertz_series": "series", "asperity": "parallel"}

#: Relative tolerance below which a film stiffness is round-off (see the module docstring).
ROUND_OFF = 1e-9
#: rad/s: the rate that turns c_e into a stiffness scale for `ROUND_OFF`.
ROUND_OFF_RATE = 1.0

#: Name of the element's internal coordinate (series arrangement) where a coordinate name is due.
INTERNAL = "xi"


#: Labels of the element's own coordinates and forces (the film file's (z, ay, az)).
ROWS = ("z", "ay", "az")


class Realization:
    """An element in state-space form on its own coordinates y = G q (r rows, s internal states):

        element force on y:  F = K_d y + C_d y' + E u,     u' = A u + B y

    and, on the model's coordinates, -G^T F. `coupling` G (r x n), `stiffness` K_d, `damping`
    C_d (r x r), `output` E (r x s), `internal` A (s x s), `input` B (s x r), `static` Z(0)
    (r x r), `scale` (s,) the damping behind each internal state (N s/m or N m s/rad), for
    conditioning. Frequency-dependent through its internal states:
    Z(w) = K_d + i w C_d + E (i w I - A)^-1 B (`dynamic`); `exact` (w -> Z, or None) the
    element's exact Z where its film gives one, for the harmonic response (`harmonic`)."""

    def __init__(self, coupling, stiffness, damping, output, internal, inputs, static, scale,
                 exact=None):
        self.coupling, self.stiffness, self.damping = coupling, stiffness, damping
        self.output, self.internal, self.input = output, internal, inputs
        self.static, self.scale = static, scale
        self._exact = exact

    @property
    def rows(self) -> int:
        return self.coupling.shape[0]

    @property
    def states(self) -> int:
        return self.internal.shape[0]

    def internal_response(self, omega: float) -> np.ndarray:
        """(i w I - A)^-1 B (s x r): the internal states per unit harmonic y at `omega` rad/s."""
        return np.linalg.solve(1j * omega * np.eye(self.states) - self.internal, self.input)

    def dynamic(self, omega: float) -> np.ndarray:
        """Z(w) (r x r, complex): the element force per unit harmonic y at `omega` rad/s."""
        Z = self.stiffness + 1j * omega * self.damping
        if self.states:
            Z = Z + self.output @ self.internal_response(omega)
        return Z

    def harmonic(self, omega: float) -> np.ndarray:
        """Z(w) for a steady harmonic at `omega` rad/s: the element built on the film's exact
        impedance where the film gives it there (`FilmElement.harmonic_frequency`), else
        `dynamic` -- the reduced element the modes and the time response share."""
        return self.dynamic(omega) if self._exact is None else self._exact(omega)


def _matrix(name, value):
    """A 3x3 finite matrix as a tuple of tuples (hashable, comparable), None kept."""
    if value is None:
        return None
    try:
        matrix = np.array(value, dtype=float)
    except (TypeError, ValueError):
        matrix = None
    if matrix is None or matrix.shape != (3, 3) or not np.all(np.isfinite(matrix)):
        raise ParameterError(f"{name} must be a finite 3x3 matrix (rows F, M_y, M_z; columns z, "
                             f"gamma_y, gamma_z), got {value!r}", name, value)
    return tuple(tuple(float(x) for x in row) for row in matrix)


def _round_off_free(K: np.ndarray, C: np.ndarray):
    """K, C (as tuples) with the off-diagonal entries that are round-off set to 0: |X_ij| <=
    ``ROUND_OFF`` sqrt(s_i s_j), s_i = max(|K_ii|, |C_ii| ``ROUND_OFF_RATE``), the film's own
    scale of consistent units for each entry's row and column (not the contact's: a contact
    made rigid to look at the film alone must not zero the film's entries). A film solve leaves
    ~1e-16 of its scale in the z-gamma entries of an axisymmetric face; kept, they would join
    the axial and the tilt modes into one group and mix them (`dynamics.modes`)."""
    scale = np.maximum(np.abs(np.diag(K)), np.abs(np.diag(C)) * ROUND_OFF_RATE)
    floor = ROUND_OFF * np.sqrt(np.outer(scale, scale))
    off = ~np.eye(3, dtype=bool)
    K = np.where(off & (np.abs(K) <= floor), 0.0, K)
    C = np.where(off & (np.abs(C) <= floor), 0.0, C)
    return (tuple(tuple(float(x) for x in row) for row in K),
            tuple(tuple(float(x) for x in row) for row in C))


@dataclass(frozen=True)
class FilmElement(Quantities):
    """The film (with the face contact) between the rings; see the module docstring.

    The fields are the dynamics file's group ``film_element``, one to one:
    ``FilmElement(**group)`` rebuilds the element from it.
    """

    arrangement: str = quantity("-", "how film and contact join: series (Zener: k_c in series "
                                "with k_e || c_e) or parallel (k_e + k_asp with c_e)")
    film_stiffness: float = quantity("N/m", "film stiffness k_e = -dW/dh0")
    film_damping: float = quantity("N s/m", "film squeeze damping c_e = -dW/dh'")
    contact_stiffness: float = quantity("N/m", "contact stiffness: k_c (series) or the asperity "
                                        "contact stiffness (parallel)")
    coordinates: tuple[str, str] = quantity("-", "the two coordinates joined, stationary side "
                                            "first", ("side",), default=("x1", "x2"))
    film_load: float = quantity("N", "steady opening force W0 at the operating point",
                                default=0.0)
    film_stiffness_matrix: tuple | None = quantity(
        "N/m, N/rad, N m/m, N m/rad", "the film's 3x3 stiffness K_ij = -dQ_i/dy_j, rows (F, M_y, "
        "M_z), columns (z, gamma_y, gamma_z) (None: axial only)",
        ("generalized_force", "generalized_coordinate"), default=None)
    film_damping_matrix: tuple | None = quantity(
        "N s/m, N s/rad, N m s/m, N m s/rad", "the film's 3x3 damping C_ij = -dQ_i/dy'_j (None: "
        "axial only)", ("generalized_force", "generalized_coordinate"), default=None)
    angular_contact_stiffness: float = quantity(
        "N m/rad", "contact stiffness per tilt axis: k_c (r_o^2 + r_i^2)/4 (series) or the "
        "asperity contact's (parallel)", default=0.0)
    tilt_coordinates: tuple[str, ...] = quantity(
        "-", "the tilt coordinates joined: stationary (y, z), then rotating (y, z)",
        ("tilt_side",), default=("ay1", "az1", "ay2", "az2"))
    film_stiffness_high_frequency: tuple | None = quantity(
        "N/m, N/rad, N m/m, N m/rad", "the film's impedance Z(s) = K_inf + s C + memory_output "
        "(s I - memory_internal)^-1 memory_input: K_inf, its stiffness once the cavity's content "
        "no longer follows (None: the film as K + s C)",
        ("generalized_force", "generalized_coordinate"), default=None)
    memory_internal: np.ndarray | None = quantity(
        "1/s", "state matrix of the film's memory (the reduced element of its impedance)",
        ("state", "state_j"), default=None)
    memory_input: np.ndarray | None = quantity(
        "SI per unit coordinate and second", "input matrix of the memory's states over (z, "
        "gamma_y, gamma_z)", ("state", "generalized_coordinate"), default=None)
    memory_output: np.ndarray | None = quantity(
        "N, N m per state", "output matrix of the memory's states, rows (F, M_y, M_z)",
        ("generalized_force", "state"), default=None)
    harmonic_frequency: tuple | None = quantity(
        "rad/s", "angular frequencies at which the film's exact impedance is given (1x and 2x "
        "the shaft speed, for the harmonic response; None: the reduced element everywhere)",
        ("harmonic",), default=None)
    harmonic_impedance_real: tuple | None = quantity(
        "N/m, N/rad, N m/m, N m/rad", "real part of the film's exact impedance there, rows "
        "(F, M_y, M_z), columns (z, gamma_y, gamma_z)",
        ("harmonic", "generalized_force", "generalized_coordinate"), default=None)
    harmonic_impedance_imag: tuple | None = quantity(
        "N/m, N/rad, N m/m, N m/rad", "imaginary part of the film's exact impedance there",
        ("harmonic", "generalized_force", "generalized_coordinate"), default=None)

    def __post_init__(self):
        # a file may give names back as bytes (h5py without asstr): accept them as text
        def text(value):
            return value.decode() if isinstance(value, bytes) else value

        def names(field):
            value = getattr(self, field)
            if not isinstance(value, (str, bytes)):
                try:
                    object.__setattr__(self, field, tuple(text(c) for c in value))
                except TypeError:
                    pass  # refused below, naming the field

        object.__setattr__(self, "arrangement", text(self.arrangement))
        names("coordinates")
        names("tilt_coordinates")
        one_of("arrangement", self.arrangement, ARRANGEMENTS)
        stiffness = finite("film_stiffness", self.film_stiffness)
        damping = non_negative("film_damping", self.film_damping)
        if self.arrangement == "series":
            contact = positive("contact_stiffness", self.contact_stiffness)
        else:
            contact = non_negative("contact_stiffness", self.contact_stiffness)
        # the film's own scale, not the contact's: a contact made rigid must not zero the film
        if abs(stiffness) <= ROUND_OFF * damping * ROUND_OFF_RATE:
            stiffness = 0.0
        if self.arrangement == "series" and stiffness + contact == 0.0:
            raise ParameterError(
                f"film_stiffness {self.film_stiffness!r} = -contact_stiffness makes a series "
                "element of infinite static stiffness", "film_stiffness", self.film_stiffness)
        for field, count in (("coordinates", 2), ("tilt_coordinates", 4)):
            value = getattr(self, field)
            value = value if isinstance(value, tuple) else ()
            if (len(value) != count or not all(isinstance(c, str) and c for c in value)
                    or len(set(value)) != count):
                raise ParameterError(f"{field} must be {count} different coordinate names, "
                                     f"stationary side first, got {getattr(self, field)!r}",
                                     field, getattr(self, field))
        object.__setattr__(self, "film_stiffness", stiffness)
        object.__setattr__(self, "film_damping", damping)
        object.__setattr__(self, "contact_stiffness", contact)
        object.__setattr__(self, "film_load", finite("film_load", self.film_load))
        self._check_matrices()
        self._check_memory()
        self._check_harmonic()

    def _check_harmonic(self):
        """The film's exact impedance at its harmonic frequencies: all three fields or none."""
        names = ("harmonic_frequency", "harmonic_impedance_real", "harmonic_impedance_imag")
        given = [getattr(self, name) is not None for name in names]
        if not any(given):
            return
        frequency, real, imag = (np.array(getattr(self, name), dtype=float)
                                 if there else None for name, there in zip(names, given))
        n = frequency.size if frequency is not None else -1
        if (not all(given) or frequency.shape != (n,) or real.shape != (n, 3, 3)
                or imag.shape != (n, 3, 3) or not (np.all(np.isfinite(frequency))
                                                   and np.all(np.isfinite(real))
                                                   and np.all(np.isfinite(imag)))):
            raise ParameterError("harmonic_frequency (n), harmonic_impedance_real and _imag "
                                 "(n x 3 x 3) come together, finite", "harmonic_frequency",
                                 self.harmonic_frequency)
        object.__setattr__(self, "harmonic_frequency", tuple(float(w) for w in frequency))
        for name, value in zip(names[1:], (real, imag)):
            object.__setattr__(self, name, tuple(tuple(tuple(float(x) for x in row)
                                                       for row in matrix) for matrix in value))

    def film_impedance(self, omega: float, rows=(0, 1, 2)) -> np.ndarray:
        """The film's own Z_f(i w) over `rows` at `omega` rad/s (signed; Z_f(-w) = conj Z_f(w)):
        exact where the film gives it (`harmonic_frequency`, within 1e-9), else its memory's
        reduced element, else K_f + i w C_f."""
        rows = list(rows)
        if self.harmonic_frequency is not None:
            frequency = np.array(self.harmonic_frequency)
            match = np.flatnonzero(np.isclose(frequency, abs(omega), rtol=1e-9, atol=0.0))
            if match.size:
                Z = (np.array(self.harmonic_impedance_real[match[0]])
                     + 1j * np.array(self.harmonic_impedance_imag[match[0]]))[np.ix_(rows, rows)]
                return Z if omega >= 0 else np.conj(Z)
        K_f, C_f, _ = self.own_matrices(rows)
        if not self.has_memory:
            return K_f + 1j * omega * C_f
        A, B, E = self.memory()
        K_inf = self.high_frequency_stiffness[np.ix_(rows, rows)]
        response = np.linalg.solve(1j * omega * np.eye(A.shape[0]) - A, B[:, rows])
        return K_inf + 1j * omega * C_f + E[rows] @ response

    def element_impedance(self, omega: float, rows=(0, 1, 2)) -> np.ndarray:
        """The element's Z(i w) over `rows`: the film's (`film_impedance`) beside the contact,
        K_c + Z_f (parallel), or in series with it, K_c (K_c + Z_f)^-1 Z_f."""
        Z_f = self.film_impedance(omega, rows)
        K_c = self.own_matrices(rows)[2]
        if self.arrangement == "parallel":
            return K_c + Z_f
        return K_c @ np.linalg.solve(K_c + Z_f, Z_f)

    def _check_memory(self):
        """The film's memory: K_inf and the three state matrices together, a stable state
        matrix."""
        names = ("film_stiffness_high_frequency", "memory_internal", "memory_input",
                 "memory_output")
        given = [getattr(self, name) is not None for name in names]
        if not any(given):
            return
        if not all(given):
            missing = [name for name, there in zip(names, given) if not there]
            raise ParameterError(f"the film's memory needs {', '.join(names)} together; "
                                 f"missing {', '.join(missing)}", missing[0], None)
        object.__setattr__(self, "film_stiffness_high_frequency", _matrix(
            "film_stiffness_high_frequency", self.film_stiffness_high_frequency))
        A, B, E = (np.array(getattr(self, name), dtype=float) for name in names[1:])
        s = A.shape[0] if A.ndim == 2 else -1
        if A.shape != (s, s) or B.shape != (s, 3) or E.shape != (3, s) or not (
                np.all(np.isfinite(A)) and np.all(np.isfinite(B)) and np.all(np.isfinite(E))):
            raise ParameterError("memory_internal (s x s), memory_input (s x 3) and memory_output "
                                 f"(3 x s) must be finite and agree, got shapes {A.shape}, "
                                 f"{B.shape}, {E.shape}", "memory_internal", A.shape)
        if s and np.linalg.eigvals(A).real.max() >= 0.0:
            raise ParameterError("memory_internal must be stable (every eigenvalue with a "
                                 "negative real part)", "memory_internal", np.linalg.eigvals(A))
        # as tuples, like the matrices: the element stays comparable and hashable
        for name, value in zip(names[1:], (A, B, E)):
            object.__setattr__(self, name, tuple(tuple(float(x) for x in row) for row in value))

    @property
    def has_memory(self) -> bool:
        """The element is the film's impedance with internal states (a cavitated JFO film)."""
        return bool(self.memory_internal)

    @property
    def high_frequency_stiffness(self) -> np.ndarray:
        """K_inf (3x3): the film's, or for a film without memory its stiffness (its K over the
        rows it has: k_e alone for an axial element)."""
        if self.film_stiffness_high_frequency is not None:
            return np.array(self.film_stiffness_high_frequency)
        if self.has_tilt:
            return np.array(self.film_stiffness_matrix)
        return np.diag([self.film_stiffness, 0.0, 0.0])

    def memory(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(A, B, E) of the memory's states: s x s, s x 3, 3 x s (s = 0: no memory)."""
        s = len(self.memory_internal or ())
        return (np.array(self.memory_internal or (), dtype=float).reshape(s, s),
                np.array(self.memory_input or (), dtype=float).reshape(s, 3),
                np.array(self.memory_output or (), dtype=float).reshape(3, s))

    def _check_matrices(self):
        K = _matrix("film_stiffness_matrix", self.film_stiffness_matrix)
        C = _matrix("film_damping_matrix", self.film_damping_matrix)
        if (K is None) != (C is None):
            raise ParameterError("film_stiffness_matrix and film_damping_matrix come together "
                                 "(both or neither)", "film_damping_matrix" if C is None else
                                 "film_stiffness_matrix", self.film_damping_matrix)
        angular = non_negative("angular_contact_stiffness", self.angular_contact_stiffness)
        object.__setattr__(self, "angular_contact_stiffness", angular)
        if K is None:
            return
        # the z row is the scalar element: one value, whichever field it is read from
        for field, matrix, scalar in (("film_stiffness_matrix", K, self.film_stiffness),
                                      ("film_damping_matrix", C, self.film_damping)):
            if abs(matrix[0][0] - scalar) > 1e-12 * max(abs(scalar), abs(matrix[0][0])) and not (
                    field == "film_stiffness_matrix" and scalar == 0.0
                    and abs(matrix[0][0]) <= ROUND_OFF * self.film_damping * ROUND_OFF_RATE):
                raise ParameterError(f"{field}[0][0] = {matrix[0][0]!r} must equal the axial "
                                     f"scalar {scalar!r}", field, matrix)
        K = ((self.film_stiffness,) + K[0][1:],) + K[1:]
        K, C = _round_off_free(np.array(K), np.array(C))
        if self.arrangement == "series":
            if angular <= 0.0:
                raise ParameterError("angular_contact_stiffness must be positive for a series "
                                     f"element with tilt, got {self.angular_contact_stiffness!r}",
                                     "angular_contact_stiffness", self.angular_contact_stiffness)
            damping = np.array(C)
            if np.any(damping != 0.0) and np.linalg.cond(damping) > 1e12:
                raise ParameterError("film_damping_matrix of a series element must be zero or "
                                     f"invertible (its internal states), got {C!r}",
                                     "film_damping_matrix", C)
        object.__setattr__(self, "film_stiffness_matrix", K)
        object.__setattr__(self, "film_damping_matrix", C)

    # --- what the element is -------------------------------------------------------------------

    @property
    def has_tilt(self) -> bool:
        """The element carries the film's 3x3 matrices."""
        return self.film_stiffness_matrix is not None

    @property
    def has_internal_state(self) -> bool:
        """True for a series element with film damping: internal states (one per active row)."""
        if self.arrangement != "series":
            return False
        return self.film_damping > 0.0 or (self.has_tilt
                                           and any(any(row) for row in self.film_damping_matrix))

    @property
    def combined_stiffness(self) -> float:
        """Static (zero-frequency) axial stiffness of the element, N/m: the series spring
        k_nx3 = k_e k_c / (k_e + k_c) (series), k_e + k_asp (parallel)."""
        k_e, k_c = self.film_stiffness, self.contact_stiffness
        if self.arrangement == "parallel":
            return k_e + k_c
        return k_e * k_c / (k_e + k_c)

    def complex_stiffness(self, omega) -> np.ndarray | complex:
        """Z(omega), N/m, of the axial element: the element force per unit harmonic gap change
        at `omega` rad/s (signed; Z(-w) = conj Z(w)), the z row of `realization`:
        k_c (k_e + i w c_e)/(k_c + k_e + i w c_e) for series, k_e + k_asp + i w c_e for
        parallel."""
        omega = np.asarray(omega, dtype=float)
        axial = self.realization(self.coordinates)
        value = np.array([axial.dynamic(w)[0, 0] for w in omega.ravel()],
                         dtype=complex).reshape(omega.shape)
        return value[()] if value.ndim == 0 else value

    def active_rows(self, dof) -> tuple[int, ...]:
        """The element's rows (of `ROWS`) that act in a model of coordinates `dof`: z, and the
        tilts when the element has them and `dof` holds a tilt coordinate. ParameterError if
        neither axial coordinate is in `dof`."""
        stationary, rotating = self.coordinates
        if stationary not in dof and rotating not in dof:
            raise ParameterError(f"film element coordinates {list(self.coordinates)} are not in "
                                 f"the model's dof {list(dof)}", "coordinates", self.coordinates)
        if self.has_tilt and any(name in dof for name in self.tilt_coordinates):
            return (0, 1, 2)
        return (0,)

    def coupling(self, dof) -> np.ndarray:
        """G (rows x dof): y = G q, +1 at each row's rotating-side coordinate, -1 at its
        stationary side; 0 for a coordinate absent from `dof` (a fixed part)."""
        dof = tuple(dof)
        rows = self.active_rows(dof)
        ay1, az1, ay2, az2 = self.tilt_coordinates
        ends = (self.coordinates, (ay1, ay2), (az1, az2))
        G = np.zeros((len(rows), len(dof)))
        for r, row in enumerate(rows):
            stationary, rotating = ends[row]
            if rotating in dof:
                G[r, dof.index(rotating)] = 1.0
            if stationary in dof:
                G[r, dof.index(stationary)] = -1.0
        return G

    def own_matrices(self, rows) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(K_f, C_f, K_c) over the element's `rows`: the film's stiffness and damping and the
        contact's diagonal stiffness."""
        rows = list(rows)
        if self.has_tilt:
            K_f = np.array(self.film_stiffness_matrix)[np.ix_(rows, rows)]
            C_f = np.array(self.film_damping_matrix)[np.ix_(rows, rows)]
        else:
            K_f, C_f = np.array([[self.film_stiffness]]), np.array([[self.film_damping]])
        contact = np.array([self.contact_stiffness] + [self.angular_contact_stiffness] * 2)
        return K_f, C_f, np.diag(contact[rows])

    def realization(self, dof) -> Realization:
        """The element in state-space form on the coordinates `dof` (`Realization`), with the
        film's exact impedance at its harmonic frequencies for the harmonic response."""
        G = self.coupling(dof)
        rows = list(self.active_rows(dof))
        exact = (None if self.harmonic_frequency is None
                 else lambda omega: self.element_impedance(omega, rows))
        K_f, C_f, K_c = self.own_matrices(rows)
        r = G.shape[0]
        none = np.zeros((r, 0)), np.zeros((0, 0)), np.zeros((0, r)), np.zeros(0)
        if self.has_memory:
            return self._memory_realization(G, rows, C_f, K_c, exact)
        if self.arrangement == "parallel":
            return Realization(G, K_f + K_c, C_f, *none[:3], K_f + K_c, none[3], exact)
        try:
            static = K_c @ np.linalg.solve(K_c + K_f, K_f) if r > 1 else np.array(
                [[self.combined_stiffness]])
        except np.linalg.LinAlgError:
            raise ParameterError("film_stiffness_matrix = -K_c (singular K_c + K_f) makes a "
                                 "series element of infinite static stiffness",
                                 "film_stiffness_matrix", self.film_stiffness_matrix) from None
        if not self.has_internal_state or not np.any(C_f):
            return Realization(G, static, np.zeros((r, r)), *none[:3], static, none[3], exact)
        # C_f u' = K_c y - (K_c + K_f) u: the film's own compression u, one state per row
        internal = -np.linalg.solve(C_f, K_c + K_f)
        inputs = np.linalg.solve(C_f, K_c)
        scale = np.abs(np.diag(C_f))
        return Realization(G, K_c, np.zeros((r, r)), -K_c, internal, inputs, static,
                           np.where(scale > 0, scale, np.linalg.norm(C_f, 2)), exact)

    def _memory_realization(self, G, rows, C_f, K_c, exact) -> Realization:
        """The film as its impedance Z_f(s) = K_inf + sC + E (sI - A)^-1 B over the active
        ``rows``: beside the contact (parallel), K_c + Z_f with the memory's states w; in series
        with it, the film's compression u (C u' = K_c (y - u) - K_inf u - E w) joins them, the
        force K_c (y - u), Z(s) = K_c (K_c + Z_f)^-1 Z_f."""
        K_inf = np.array(self.film_stiffness_high_frequency)[np.ix_(rows, rows)]
        A, B, E = self.memory()
        B, E = B[:, rows], E[rows]
        film_static = K_inf + E @ np.linalg.solve(-A, B)
        damping_scale = max(float(np.linalg.norm(C_f, 2)), ROUND_OFF_RATE)
        if self.arrangement == "parallel":
            return Realization(G, K_inf + K_c, C_f, E, A, B, film_static + K_c,
                               np.full(A.shape[0], damping_scale), exact)
        r, s = len(rows), A.shape[0]
        internal = np.block([[-np.linalg.solve(C_f, K_c + K_inf), -np.linalg.solve(C_f, E)],
                             [B, A]])
        inputs = np.vstack((np.linalg.solve(C_f, K_c), np.zeros((s, r))))
        output = np.hstack((-K_c, np.zeros((r, s))))
        static = K_c @ np.linalg.solve(K_c + film_static, film_static)
        scale = np.concatenate((np.where(np.diag(C_f) > 0, np.abs(np.diag(C_f)), damping_scale),
                                np.full(s, damping_scale)))
        return Realization(G, K_c, np.zeros((r, r)), output, internal, inputs, static, scale,
                           exact)

    def to_dict(self) -> dict:
        """The fields as plain values: the dynamics file's group ``film_element`` (the tilt
        fields only for an element that has them)."""
        values = {"arrangement": self.arrangement, "film_stiffness": self.film_stiffness,
                  "film_damping": self.film_damping, "contact_stiffness": self.contact_stiffness,
                  "coordinates": tuple(self.coordinates), "film_load": self.film_load}
        if self.has_tilt:
            values.update(film_stiffness_matrix=np.array(self.film_stiffness_matrix),
                          film_damping_matrix=np.array(self.film_damping_matrix),
                          angular_contact_stiffness=self.angular_contact_stiffness,
                          tilt_coordinates=tuple(self.tilt_coordinates))
        if self.film_stiffness_high_frequency is not None:
            values.update(film_stiffness_high_frequency=np.array(
                self.film_stiffness_high_frequency),
                **dict(zip(("memory_internal", "memory_input", "memory_output"), self.memory())))
        if self.harmonic_frequency is not None:
            values.update(harmonic_frequency=np.array(self.harmonic_frequency),
                          harmonic_impedance_real=np.array(self.harmonic_impedance_real),
                          harmonic_impedance_imag=np.array(self.harmonic_impedance_imag))
        return values


def interpolate(a: FilmElement, b: FilmElement, fraction: float) -> FilmElement:
    """The element (1 - fraction) a + fraction b, field by field: the film coefficients between
    two speeds of a map, linear in speed (both of one arrangement and coordinates). Films with
    memory are interpolated as impedances, (1 - t) Z_a(s) + t Z_b(s): the two memories side by
    side, their outputs weighted (the states of both)."""
    if (a.arrangement, a.coordinates, a.tilt_coordinates, a.has_tilt) != (
            b.arrangement, b.coordinates, b.tilt_coordinates, b.has_tilt):
        raise ParameterError("elements to interpolate must share arrangement, coordinates and "
                             "tilt", "b", b)
    t = float(fraction)

    def mix(x, y):
        return None if x is None else (1 - t) * np.asarray(x, dtype=float) + t * np.asarray(y)

    fields = ("film_stiffness", "film_damping", "contact_stiffness", "film_load",
              "film_stiffness_matrix", "film_damping_matrix", "angular_contact_stiffness")
    values = {name: mix(getattr(a, name), getattr(b, name)) for name in fields}
    values = {k: (float(v) if v is not None and np.ndim(v) == 0 else v) for k, v in values.items()}
    if a.has_memory or b.has_memory:  # a film without memory: K_inf = K, no state
        (A_a, B_a, E_a), (A_b, B_b, E_b) = a.memory(), b.memory()
        values.update(
            film_stiffness_high_frequency=mix(a.high_frequency_stiffness,
                                              b.high_frequency_stiffness),
            memory_internal=scipy.linalg.block_diag(A_a, A_b),
            memory_input=np.vstack((B_a, B_b)), memory_output=np.hstack(((1 - t) * E_a, t * E_b)))
    return FilmElement(a.arrangement, coordinates=a.coordinates,
                       tilt_coordinates=a.tilt_coordinates, **values)


def film_element(contact_model: str, film_stiffness: float, film_damping: float,
                 contact_stiffness: float, film_load: float = 0.0,
                 coordinates: tuple[str, str] = ("x1", "x2")) -> FilmElement:
    """The element of a contact model (config ``contact.model``): ``hertz_series`` -> series
    (contact_stiffness = k_c), ``asperity`` -> parallel (contact_stiffness = the asperity
    stiffness at the operating point); k_e, c_e (N/m, N s/m) and W0 (N) from the film solve."""
    one_of("contact_model", contact_model, tuple(CONTACT_MODELS))
    return FilmElement(CONTACT_MODELS[contact_model], film_stiffness, film_damping,
                       contact_stiffness, coordinates, film_load)
