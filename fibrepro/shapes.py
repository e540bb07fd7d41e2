"""Shape measures of a bent rod-chain fibre: end-to-end vector, waviness, plane angle, Q.

Thesis Sec. 4.2 (Eqs. 4.1-4.4, Figs. 4.1-4.2), Sec. 4.4 (Eqs. 4.6-4.7), Appendix C
(Eqs. C.4-C.8) and the listing of Appendix B 2.1 (main code, the loop over fibres).

A fibre is ``Nr`` rods with centres ``r`` (shape ``(..., Nr, 3)``) and unit directions
``p`` (same shape); every rod has half-length ``N`` in the length unit of ``r`` (fibre
radii in the rod-chain model, where ``N`` is the number of beads per rod), so rod ``i``
runs from ``r_i - N p_i`` to ``r_i + N p_i``. Leading axes (frames, fibres, ...) are
carried through every function.

Definitions
-----------
End-to-end vector (Sec. 2.3.4, Fig. 2.6; listing App. A 1.1 post-processing)
    From the free end of rod 1, ``r_1 - N p_1`` (the *tail*), to the free end of rod
    ``Nr``, ``r_Nr + N p_Nr`` (the *head*). Its unit vector is the material axis ``x'``,
    its length is ``L``.

Local coordinates of the fitted points (Sec. 4.2, Fig. 4.2; listing App. B 2.1)
    The listing fits the *heads* ``r_j + N p_j`` of rods ``j = 1 .. Nr-1``, i.e. the
    joints between consecutive rods (plus two zero entries that stand for the tail and the
    head and add nothing to the fit, as ``sin(+-pi) = 0`` there anyway). ``x'`` is the
    signed distance along the end-to-end axis measured from the **midpoint** of the
    end-to-end vector, so ``x'`` runs over ``[-L/2, L/2]``; the transverse coordinate is
    the distance of the joint from the end-to-end line. :func:`local_coordinates` returns
    ``x'`` and the perpendicular offset *vectors* ``d_j`` (global components).

Sine fit, waviness (Eqs. 4.1-4.4; listing App. B 2.1)
    The fitted curve is ``z' = A sin(2 pi x' / L)`` with ``L`` the end-to-end length and
    ``x'`` from the midpoint: **one full wavelength over the end-to-end length**, an
    S-shape that is odd about the midpoint (a symmetric C-shaped bow has ``A = 0``).
    The least-squares amplitude of Eq. 4.4 is applied to the offset vectors:
    ``A_vec = sum_j d_j sin(2 pi x'_j/L) / sum_j sin^2(2 pi x'_j/L)``, ``A = |A_vec|``
    and the waviness is ``A/L``, with ``alpha = 2 pi A / L`` (Eq. 4.2). For a planar fibre
    and transverse coordinates ``z'_j = d_j . z'`` this is exactly Eq. 4.4 (the listing also
    takes ``|A|``). Where every fitted point has ``sin(2 pi x'_j/L) = 0`` (``Nr <= 2``;
    two equal rods always put their joint at ``x' = 0``) the amplitude is undetermined
    (the listing divides 0 by 0); here it is the minimum-norm least-squares value 0.

Plane of the wave, beta (Sec. 4.4, Fig. 4.1)
    ``z'`` is the unit vector ``A_vec / A``: the in-plane direction toward which the head
    half of the fibre (``x' > 0``) bows, so that the fitted curve is ``+A sin(2 pi x'/L)``
    with ``A >= 0``. ``y' = z' x x'`` is the normal of the fibre plane. This is the axis
    system of :mod:`fibrepro.micromechanics.hsiao_daniel` (``x'`` end-to-end, ``y'``
    normal to the plane of the wave, ``z'`` the waviness direction in that plane).
    ``beta`` is the angle of ``z'`` about ``x'``: with ``w = (x3 - cos(theta) x')/sin(theta)``
    (perpendicular to ``x'`` in the vertical plane through ``x'`` and x3, pointing up) and
    ``n = x' x x3 / sin(theta)``, ``z' = cos(beta) w + sin(beta) n``, ``beta`` in
    ``[0, 2 pi)``. So ``beta = 0`` is a fibre whose plane contains x3 (the text's reference
    plane of Sec. 4.4), and this is exactly the third row of ``Q(theta, phi, beta)``
    (Eq. 4.7). At the poles (``x' = +-x3``) ``w`` and ``n`` are the limits of Q's rows at
    the ``phi`` that :func:`angles_from_direction` returns (``phi = 0`` at ``+x3``).
    ``z'`` and ``beta`` are fixed only up to the sign of the sine: ``beta`` and
    ``beta + pi`` give the same orthotropic stiffness in Eq. 4.6 (a half turn about ``x'``).
    A fibre with ``A <= straight_tol * L`` has no plane: ``beta = 0``, ``z' = w``
    (harmless, since the Hsiao-Daniel lamina at ``A/L -> 0`` is transversely isotropic
    about ``x'``).

Rotation matrix (Eq. 4.7 = Eq. C.8)
    ``Q = R^T`` with ``R = R_z(-phi) R_y(pi/2 - theta) R_x(-beta)`` (Eq. C.7) and the
    elementary matrices of Eqs. C.4-C.6. Its rows are ``x', y', z'`` in global components,
    so a global vector ``v`` has local components ``Q v`` and the wavy stiffness ``C_bar``
    of the lamina (in ``x', y', z'``) is ``C_ijkl = Q_pi Q_qj Q_rk Q_sl C_bar_pqrs`` in the
    global frame (Eq. 4.6): ``rotate_voigt(C_bar, Q.T)`` in
    :mod:`fibrepro.micromechanics.voigt` (which maps with ``v'_i = Q_ip v_p``).

The listing defines the transverse sign and beta differently
------------------------------------------------------------
The listing signs each joint's distance by the body-fixed vector ``u_j`` of rod ``j``
(positive when ``u_j`` points from the axis toward the joint) and takes ``beta`` as the
angle of the body-fixed vector ``u_Nr`` of the last rod, not of the bent shape; it also
uses the *absolute value* of the axial distance from the head, which folds a joint that
projects beyond the head back inside the fibre. With only ``(r, p, N)`` the functions
above use the shape itself; :func:`listing_waviness` and :func:`listing_beta` reproduce the
listing's formulas from ``u`` for comparison. They agree with the shape-based ones when
every ``u_j`` lies in the fibre plane on the ``+z'`` side (tested).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from fibrepro.checks import real_array as _real_array
from fibrepro.jeffery import spherical_angles

__all__ = [
    "LocalCoordinates",
    "SineFit",
    "angles_from_direction",
    "end_to_end",
    "fit_sine",
    "listing_beta",
    "listing_waviness",
    "local_coordinates",
    "plane_angle_beta",
    "plane_reference_axes",
    "rotation_matrix",
    "waviness",
    "waviness_alpha",
]

Points = Literal["joints", "centres"]

#: tolerance on ``| |p_i| - 1 |`` for rod directions
UNIT_TOL = 1e-6
#: default ``A / L`` at or below which a fibre counts as straight (no plane, ``beta = 0``)
STRAIGHT_TOL = 1e-10
#: ``sum sin^2`` at or below which the sine amplitude is undetermined (set to 0)
_DEGENERATE_SUM = 1e-16
#: an end-to-end length at or below this fraction of the contour length ``2 N Nr`` is zero
_ZERO_LENGTH = 1e-12

_TWO_PI = 2.0 * np.pi


def _half_length(N: float) -> float:
    try:
        if isinstance(N, bool | np.bool_):
            raise TypeError("a bool is not a number here")
        n = float(N)
    except (TypeError, ValueError):
        raise ValueError(f"N (rod half-length) must be a finite number > 0, got {N!r}") from None
    if not (np.isfinite(n) and n > 0.0):
        raise ValueError(f"N (rod half-length) must be a finite number > 0, got {N!r}")
    return n


def _rod_array(x: ArrayLike, name: str) -> NDArray[np.float64]:
    a = _real_array(x, name)
    if a.ndim < 2 or a.shape[-1] != 3 or a.shape[-2] < 1:
        raise ValueError(f"{name} must have shape (..., Nr, 3) with Nr >= 1, got {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite")
    return a


def _rods(
    r: ArrayLike, p: ArrayLike, N: float
) -> tuple[NDArray[np.float64], NDArray[np.float64], float]:
    """Validate a fibre ``(r, p, N)``: shapes ``(..., Nr, 3)``, finite, ``|p_i| = 1``."""
    r_a = _rod_array(r, "r")
    p_a = _rod_array(p, "p")
    if r_a.shape != p_a.shape:
        raise ValueError(f"r and p must have the same shape, got {r_a.shape} and {p_a.shape}")
    norm = np.linalg.norm(p_a, axis=-1)
    if np.any(np.abs(norm - 1.0) > UNIT_TOL):
        worst = float(np.max(np.abs(norm - 1.0)))
        raise ValueError(f"p must hold unit rod directions (| |p_i| - 1 | = {worst:.3g})")
    return r_a, p_a, _half_length(N)


def _end_to_end_vector(
    r: NDArray[np.float64], p: NDArray[np.float64], N: float
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Tail, unit end-to-end direction and length of validated rods."""
    tail = r[..., 0, :] - N * p[..., 0, :]
    vec = (r[..., -1, :] + N * p[..., -1, :]) - tail
    length = np.linalg.norm(vec, axis=-1)
    contour = 2.0 * N * r.shape[-2]
    if np.any(length <= _ZERO_LENGTH * contour):
        raise ValueError(
            "the end-to-end vector of the fibre (r, p, N) has zero length (its ends meet); "
            "its direction, waviness and plane are undefined"
        )
    return tail, vec / length[..., None], length


def end_to_end(
    r: ArrayLike, p: ArrayLike, N: float
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Unit end-to-end vector and end-to-end length of a fibre (thesis Fig. 2.6).

    Parameters
    ----------
    r, p : array_like, shape (..., Nr, 3)
        Rod centres and unit rod directions.
    N : float
        Rod half-length, in the length unit of ``r``.

    Returns
    -------
    direction : ndarray, shape (..., 3)
        ``e / |e|`` with ``e = (r_Nr + N p_Nr) - (r_1 - N p_1)``: the material axis ``x'``.
    length : ndarray, shape (...)
        ``L = |e|``; ``2 N Nr`` for a straight fibre.

    Raises
    ------
    ValueError
        Bad shapes, non-finite values, non-unit ``p``, ``N <= 0``, or ``|e| = 0``.
    """
    r_a, p_a, n = _rods(r, p, N)
    _, direction, length = _end_to_end_vector(r_a, p_a, n)
    return direction, length


@dataclass(frozen=True)
class LocalCoordinates:
    """Fitted points of a fibre in its end-to-end frame (thesis Fig. 4.2).

    Attributes
    ----------
    x : ndarray, shape (..., M)
        Axial coordinate ``x'`` of each point, from the midpoint of the end-to-end vector.
    offset : ndarray, shape (..., M, 3)
        Perpendicular offset ``d`` of each point from the end-to-end line (global
        components, ``d . x' = 0``).
    direction : ndarray, shape (..., 3)
        Unit end-to-end vector ``x'``.
    length : ndarray, shape (...)
        End-to-end length ``L``.
    """

    x: NDArray[np.float64]
    offset: NDArray[np.float64]
    direction: NDArray[np.float64]
    length: NDArray[np.float64]


def _fit_points(r: NDArray[np.float64], p: NDArray[np.float64], N: float,
                points: Points) -> NDArray[np.float64]:
    if points == "joints":
        return r[..., :-1, :] + N * p[..., :-1, :]
    if points == "centres":
        return r
    raise ValueError(f"points must be 'joints' or 'centres', got {points!r}")


def local_coordinates(
    r: ArrayLike, p: ArrayLike, N: float, *, points: Points = "joints"
) -> LocalCoordinates:
    """Local coordinates of the points the waviness fit uses (thesis Sec. 4.2, Fig. 4.2).

    Parameters
    ----------
    r, p, N
        As in :func:`end_to_end`.
    points : {"joints", "centres"}
        ``"joints"`` (the listing, App. B 2.1): the heads ``r_j + N p_j`` of rods
        ``1 .. Nr-1``, ``M = Nr - 1`` points. ``"centres"``: the rod centres ``r_i``,
        ``M = Nr`` (one reading of the text's "local coordinates of each rod"; it
        underestimates ``A`` of an inscribed sine by a fraction ``c / Nr^2`` with
        ``c ~ pi^2 / 2`` for small ``A/L``, 5.4 at ``A/L = 0.1``).

    Returns
    -------
    LocalCoordinates
    """
    r_a, p_a, n = _rods(r, p, N)
    tail, direction, length = _end_to_end_vector(r_a, p_a, n)
    mid = tail + 0.5 * length[..., None] * direction
    rel = _fit_points(r_a, p_a, n, points) - mid[..., None, :]
    x = np.einsum("...mk,...k->...m", rel, direction)
    offset = rel - x[..., None] * direction[..., None, :]
    return LocalCoordinates(x=x, offset=offset, direction=direction, length=length)


def angles_from_direction(p: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Polar angle ``theta`` from x3 and azimuth ``phi`` from x1 of a direction (Eq. 2.1).

    ``p = [sin theta cos phi, sin theta sin phi, cos theta]``; ``theta`` in ``[0, pi]``,
    ``phi`` in ``[0, 2 pi)`` and ``phi = 0`` on the poles. The listing (App. B 2.1) gets
    the same angles from ``acos`` and quadrant tests (and NaN for ``phi`` on the poles).
    This is :func:`fibrepro.jeffery.spherical_angles`.

    Parameters
    ----------
    p : array_like, shape (..., 3)
        Finite non-zero direction(s); normalised before use.

    Returns
    -------
    theta, phi : ndarray, shape ``p.shape[:-1]``
    """
    return spherical_angles(p)


def _angle(x: ArrayLike, name: str) -> NDArray[np.float64]:
    a = _real_array(x, f"angle {name}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"angle {name} must be finite")
    return a


def rotation_matrix(theta: ArrayLike, phi: ArrayLike, beta: ArrayLike) -> NDArray[np.float64]:
    """Rotation matrix ``Q(theta, phi, beta)`` of thesis Eq. 4.7 (= Eq. C.8).

    Rows are the material axes in global components:

    * ``x' = [s_t c_p, s_t s_p, c_t]`` (the end-to-end direction, Eq. 2.1);
    * ``y' = [-s_p c_b - c_t c_p s_b, c_p c_b - c_t s_p s_b, s_t s_b]`` (normal of the
      fibre plane);
    * ``z' = [s_p s_b - c_t c_p c_b, -c_p s_b - c_t s_p c_b, s_t c_b]`` (in the fibre
      plane, the waviness direction),

    with ``s_t = sin theta``, ``c_b = cos beta`` etc. ``Q = R^T`` with
    ``R = R_z(-phi) R_y(pi/2 - theta) R_x(-beta)`` (Eq. C.7). A global vector ``v`` has
    local components ``Q v``; Eq. 4.6 rotates the lamina stiffness with ``Q^T``.

    Parameters
    ----------
    theta, phi, beta : array_like
        Angles in radians (finite); broadcast together.

    Returns
    -------
    ndarray, shape ``broadcast(theta, phi, beta).shape + (3, 3)``
    """
    angles = (_angle(theta, "theta"), _angle(phi, "phi"), _angle(beta, "beta"))
    try:
        th, ph, be = np.broadcast_arrays(*angles)
    except ValueError:
        raise ValueError("angles theta, phi and beta must broadcast together, got shapes "
                         f"{[a.shape for a in angles]}") from None
    st, ct = np.sin(th), np.cos(th)
    sp, cp = np.sin(ph), np.cos(ph)
    sb, cb = np.sin(be), np.cos(be)
    rows = (
        (st * cp, st * sp, ct),
        (-sp * cb - ct * cp * sb, cp * cb - ct * sp * sb, st * sb),
        (sp * sb - ct * cp * cb, -cp * sb - ct * sp * cb, st * cb),
    )
    return np.stack([np.stack(row, axis=-1) for row in rows], axis=-2)


def plane_reference_axes(
    direction: ArrayLike,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The axes ``w`` (``beta = 0``) and ``n`` (``beta = pi/2``) about a direction ``x'``.

    ``w`` and ``n`` are the third row and minus the second row of
    ``Q(theta, phi, 0)`` (Eq. 4.7) at the angles of ``direction``; away from the poles
    ``w = (x3 - cos(theta) x')/sin(theta)`` and ``n = x' x x3 / sin(theta)``, so
    ``z'(beta) = cos(beta) w + sin(beta) n`` is the third row of ``Q(theta, phi, beta)``.

    Parameters
    ----------
    direction : array_like, shape (..., 3)
        End-to-end direction(s); non-zero, normalised before use.

    Returns
    -------
    w, n : ndarray, shape (..., 3)
    """
    theta, phi = angles_from_direction(direction)
    Q0 = rotation_matrix(theta, phi, 0.0)
    return Q0[..., 2, :], -Q0[..., 1, :]


@dataclass(frozen=True)
class SineFit:
    """Result of the sine fit of a fibre (thesis Eqs. 4.1-4.4) and its frame (Eq. 4.7).

    Attributes
    ----------
    amplitude : ndarray, shape (...)
        ``A >= 0`` (length unit of ``r``).
    length : ndarray, shape (...)
        End-to-end length ``L``.
    direction : ndarray, shape (..., 3)
        Unit end-to-end vector, axis ``x'``.
    deflection : ndarray, shape (..., 3)
        Unit waviness direction ``z'`` (in the fibre plane, toward which the head half
        bows); ``w`` of :func:`plane_reference_axes` for a straight fibre.
    theta, phi : ndarray, shape (...)
        Angles of ``x'`` (Eq. 2.1).
    beta : ndarray, shape (...)
        Plane angle in ``[0, 2 pi)``: ``deflection`` is the third row of
        ``Q(theta, phi, beta)``.
    """

    amplitude: NDArray[np.float64]
    length: NDArray[np.float64]
    direction: NDArray[np.float64]
    deflection: NDArray[np.float64]
    theta: NDArray[np.float64]
    phi: NDArray[np.float64]
    beta: NDArray[np.float64]

    @property
    def A_over_L(self) -> NDArray[np.float64]:
        """Waviness ratio ``A / L``."""
        return self.amplitude / self.length

    @property
    def alpha(self) -> NDArray[np.float64]:
        """Waviness ``alpha = 2 pi A / L`` (thesis Eq. 4.2)."""
        return _TWO_PI * self.A_over_L

    @property
    def rotation(self) -> NDArray[np.float64]:
        """``Q(theta, phi, beta)`` (Eq. 4.7): rows ``x', y', z'``, shape (..., 3, 3)."""
        return rotation_matrix(self.theta, self.phi, self.beta)


def fit_sine(
    r: ArrayLike,
    p: ArrayLike,
    N: float,
    *,
    points: Points = "joints",
    straight_tol: float = STRAIGHT_TOL,
) -> SineFit:
    """Least-squares sine fit of a fibre (thesis Eqs. 4.1-4.4, listing App. B 2.1).

    Fits ``z' = A sin(2 pi x'/L)`` (one full wave over the end-to-end length ``L``,
    ``x'`` from the midpoint of the end-to-end vector) to the perpendicular offsets of the
    fitted points, as a vector amplitude ``A_vec = sum d_j s_j / sum s_j^2`` with
    ``s_j = sin(2 pi x'_j / L)``; ``A = |A_vec|``, ``z' = A_vec / A`` and ``beta`` is the
    angle of ``z'`` about ``x'`` in the convention of ``Q`` (module docstring).

    Parameters
    ----------
    r, p, N
        As in :func:`end_to_end`.
    points : {"joints", "centres"}
        Which points are fitted (:func:`local_coordinates`); ``"joints"`` is the listing.
    straight_tol : float
        ``A/L`` at or below which the fibre has no plane (``beta = 0``); finite, >= 0.

    Returns
    -------
    SineFit
    """
    tol = _real_array(straight_tol, "straight_tol")
    if tol.ndim != 0 or not (np.isfinite(tol) and tol >= 0.0):
        raise ValueError(f"straight_tol must be a finite number >= 0, got {straight_tol!r}")
    loc = local_coordinates(r, p, N, points=points)
    s = np.sin(_TWO_PI * loc.x / loc.length[..., None])
    sum_s2 = np.sum(s * s, axis=-1)
    ok = sum_s2 > _DEGENERATE_SUM
    a_vec = np.einsum("...m,...mk->...k", s, loc.offset)
    a_vec = np.where(ok[..., None], a_vec / np.where(ok, sum_s2, 1.0)[..., None], 0.0)
    # keep A_vec exactly normal to x' (round-off)
    a_vec = a_vec - np.sum(a_vec * loc.direction, axis=-1, keepdims=True) * loc.direction
    amplitude = np.linalg.norm(a_vec, axis=-1)
    theta, phi = angles_from_direction(loc.direction)
    Q0 = rotation_matrix(theta, phi, 0.0)
    w, n = Q0[..., 2, :], -Q0[..., 1, :]
    bent = amplitude > straight_tol * loc.length
    beta = np.mod(np.arctan2(np.sum(a_vec * n, axis=-1), np.sum(a_vec * w, axis=-1)), _TWO_PI)
    beta = np.where(bent & (beta < _TWO_PI), beta, 0.0)  # mod may round up to 2 pi
    deflection = np.where(
        bent[..., None], a_vec / np.where(bent, amplitude, 1.0)[..., None], w
    )
    return SineFit(amplitude=amplitude, length=loc.length, direction=loc.direction,
                   deflection=deflection, theta=theta, phi=phi, beta=beta)


def waviness(
    r: ArrayLike, p: ArrayLike, N: float, *, points: Points = "joints"
) -> NDArray[np.float64]:
    """Waviness ratio ``A / L`` of a fibre by the sine fit of thesis Eqs. 4.1-4.4.

    See :func:`fit_sine`. Parameters as there; returns an array of shape ``r.shape[:-2]``.
    """
    return fit_sine(r, p, N, points=points).A_over_L


def waviness_alpha(
    r: ArrayLike, p: ArrayLike, N: float, *, points: Points = "joints"
) -> NDArray[np.float64]:
    """Fibre waviness ``alpha = 2 pi A / L`` (thesis Eq. 4.2) from the sine fit.

    The input ``A_over_L`` of :mod:`fibrepro.micromechanics.hsiao_daniel` is
    :func:`waviness`; ``alpha`` is what its ``waviness_from_amplitude`` returns.
    """
    return fit_sine(r, p, N, points=points).alpha


def plane_angle_beta(
    r: ArrayLike, p: ArrayLike, N: float, *, points: Points = "joints"
) -> NDArray[np.float64]:
    """Angle ``beta`` of the plane of the wave about the end-to-end axis (Fig. 4.1).

    ``beta`` in ``[0, 2 pi)`` with ``z' = cos(beta) w + sin(beta) n`` the fitted
    waviness direction, ``w`` the upward perpendicular of ``x'`` in the vertical plane
    through ``x'`` (``beta = 0``: the fibre plane contains x3) and ``n = x' x x3 /
    sin(theta)``: the third row of ``Q(theta, phi, beta)`` (Eq. 4.7) is ``z'``. ``0`` for a
    straight fibre. The listing takes the angle of the last rod's body-fixed vector
    instead (:func:`listing_beta`). Parameters as :func:`fit_sine` (which also takes the
    straightness tolerance).
    """
    return fit_sine(r, p, N, points=points).beta


def listing_waviness(r: ArrayLike, p: ArrayLike, u: ArrayLike, N: float) -> NDArray[np.float64]:
    """``A / L`` computed literally as the listing of App. B 2.1 does, from ``u``.

    For each joint (head of rods ``1 .. Nr-1``): ``extent = |x' . (head - joint)|``
    (absolute value), projection ``= head - extent x'``, transverse coordinate ``+-`` the
    distance from the end-to-end line with the sign of ``u_j . (joint - projection)``
    (``-`` when that is ``<= 0``), axial coordinate ``(projection - midpoint) . x'``; then
    ``A = sum z_j sin / sum sin^2`` and ``|A| / L``. NaN or inf where ``sum sin^2 = 0``
    (the listing's division by zero).

    Parameters
    ----------
    r, p, u : array_like, shape (..., Nr, 3)
        Rod centres, unit rod directions, body-fixed vectors of the rods.
    N : float
        Rod half-length.
    """
    r_a, p_a, n = _rods(r, p, N)
    u_a = _rod_array(u, "u")
    if u_a.shape != r_a.shape:
        raise ValueError(f"u must have the shape of r and p, {r_a.shape}, got {u_a.shape}")
    _, e, length = _end_to_end_vector(r_a, p_a, n)
    head = r_a[..., -1, :] + n * p_a[..., -1, :]
    joint = r_a[..., :-1, :] + n * p_a[..., :-1, :]
    to_head = head[..., None, :] - joint
    ev = e[..., None, :]
    distance = np.linalg.norm(np.cross(ev, to_head), axis=-1)
    extent = np.abs(np.sum(ev * to_head, axis=-1))
    projection = head[..., None, :] - extent[..., None] * ev
    sign = np.where(np.sum(u_a[..., :-1, :] * (joint - projection), axis=-1) > 0.0, 1.0, -1.0)
    z = sign * distance
    mid = head - 0.5 * length[..., None] * e
    x = np.sum((projection - mid[..., None, :]) * ev, axis=-1)
    s = np.sin(_TWO_PI * x / length[..., None])
    with np.errstate(divide="ignore", invalid="ignore"):
        A = np.sum(z * s, axis=-1) / np.sum(s * s, axis=-1)
    return np.abs(A) / length


def listing_beta(direction: ArrayLike, u: ArrayLike) -> NDArray[np.float64]:
    """``beta`` computed literally as the listing of App. B 2.1 does, from a body vector.

    With ``c = u . n`` (``n = x' x x3 / sin(theta)``) and the sign of ``u . w`` (``w``
    as in :func:`plane_reference_axes`), the listing's four branches reduce to
    ``beta = asin(c)`` for ``u . w > 0`` and ``pi - asin(c)`` for ``u . w < 0``, taken in
    ``[0, 2 pi)``; for a ``u`` normal to ``x'`` this is the angle of ``u`` about ``x'`` in
    the convention of ``Q``. NaN where the listing has no branch (``u . w = 0``, where it
    keeps a stale value) or divides by zero (``x'`` along +-x3).

    Parameters
    ----------
    direction : array_like, shape (..., 3)
        Unit end-to-end vector(s) (non-zero, normalised before use).
    u : array_like, shape (..., 3)
        Body-fixed vector of the last rod, ``u_Nr`` (non-zero, normalised before use).
    """
    e = _real_array(direction, "direction")
    u_a = _real_array(u, "u")
    if e.shape[-1:] != (3,) or u_a.shape[-1:] != (3,):
        raise ValueError(f"direction and u must have shape (..., 3), got {e.shape}, {u_a.shape}")
    if not (np.all(np.isfinite(e)) and np.all(np.isfinite(u_a))):
        raise ValueError("direction and u must be finite")
    if np.any(np.linalg.norm(e, axis=-1) == 0.0) or np.any(np.linalg.norm(u_a, axis=-1) == 0.0):
        raise ValueError("direction and u must be non-zero vectors (they are normalised)")
    e = e / np.linalg.norm(e, axis=-1, keepdims=True)
    u_a = u_a / np.linalg.norm(u_a, axis=-1, keepdims=True)
    plane_normal = np.cross(e, np.array([0.0, 0.0, 1.0]))
    sin_theta = np.linalg.norm(plane_normal, axis=-1)
    with np.errstate(divide="ignore", invalid="ignore"):
        c = np.sum(u_a * plane_normal, axis=-1) / sin_theta
        side = np.sum(np.cross(u_a, plane_normal) * e, axis=-1)  # = sin(theta) u . w
        a = np.arcsin(np.clip(c, -1.0, 1.0))
        beta = np.where(side > 0.0, np.mod(a, _TWO_PI), np.where(side < 0.0, np.pi - a, np.nan))
    beta = np.where(beta >= _TWO_PI, 0.0, beta)  # mod may round up to 2 pi
    return np.where(sin_theta > 0.0, beta, np.nan)
