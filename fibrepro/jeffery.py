"""Jeffery's equation for a rigid fibre (thesis Sec. 2.2.2, Eqs. 2.8-2.10).

A rigid fibre (an ellipsoid of revolution, or a cylinder through its equivalent ellipsoid)
with unit direction ``p`` in a homogeneous flow of velocity gradient ``kappa`` turns as

    dp/dt = W p + lam (D p - (p . D p) p)                            (thesis Eq. 2.8)

with ``W``, ``D`` from :mod:`fibrepro.flow` and the shape factor
``lam = (ae^2 - 1) / (ae^2 + 1)`` of the effective aspect ratio ``ae``.

For a constant ``kappa`` the equation is the projection onto the unit sphere of the linear
ODE ``dq/dt = M q`` with ``M = W + lam D`` (Bretherton 1962, J. Fluid Mech. 14; used by
Advani & Tucker 1987), so ``p(t) = exp(M t) p0 / |exp(M t) p0|`` exactly:
:func:`exact_orientation`. :func:`integrate_orientation` integrates Eq. 2.8 with
:func:`scipy.integrate.solve_ivp` as an independent cross-check.

Angles and frames
-----------------
* :func:`unit_vector` / :func:`spherical_angles` follow thesis Eq. 2.1 (Fig. 2.2):
  ``p = [sin(theta) cos(phi), sin(theta) sin(phi), cos(theta)]``, i.e. the polar axis is
  x3 (the velocity-gradient direction of the thesis's shear) and ``phi`` is measured in the
  x1-x2 plane from x1. Appendix A 1.2's ``theta = 0, phi = pi/2`` is therefore a fibre
  along x3, and Sec. 4.3's ``theta = phi = pi/4`` is ``[1/2, 1/2, 1/sqrt(2)]``.
* The orbit constant of Eq. 2.9 uses other angles: ``alpha`` from the vorticity axis (x2)
  and ``gamma`` between x3 and the projection of ``p`` on the x1-x3 plane, so that
  ``tan(gamma) = p1 / p3``. :func:`orbit_constant` is that expression rewritten in the
  components of ``p``.

Direction vectors
-----------------
Functions that take directions accept any finite non-zero vectors and normalise them;
zero or non-finite vectors raise ValueError. ``p`` and ``-p`` are the same fibre (thesis
Eq. 2.2); all functions here are odd (or even, for scalars) under ``p -> -p``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from fibrepro.checks import finite_result
from fibrepro.checks import real_array as _real_array
from fibrepro.flow import rate_of_strain, vorticity_tensor

__all__ = [
    "effective_aspect_ratio",
    "exact_orientation",
    "integrate_orientation",
    "jeffery_period",
    "jeffery_rate",
    "orbit_constant",
    "shape_factor",
    "spherical_angles",
    "unit_vector",
]


def _scalar_or_array(x: NDArray[np.float64]) -> float | NDArray[np.float64]:
    return float(x) if x.ndim == 0 else x


def _directions(p: ArrayLike, name: str = "p") -> NDArray[np.float64]:
    """Return ``p`` (shape (..., 3)) normalised; reject non-finite or zero vectors."""
    p = _real_array(p, f"direction vector(s) {name}")
    if p.ndim == 0 or p.shape[-1] != 3:
        raise ValueError(f"direction vector(s) {name} must have shape (..., 3), got {p.shape}")
    if not np.all(np.isfinite(p)):
        raise ValueError(f"direction vector(s) {name} must be finite")
    norm = np.linalg.norm(p, axis=-1, keepdims=True)
    if np.any(norm == 0.0):
        raise ValueError(f"direction vector(s) {name} must be non-zero (they are normalised)")
    return p / norm


def _shape_factor_value(lam: float) -> float:
    lam_f = float(_real_array(lam, "shape factor lam"))
    if not (np.isfinite(lam_f) and -1.0 <= lam_f <= 1.0):
        raise ValueError(f"shape factor lam must be finite and in [-1, 1], got {lam!r}")
    return lam_f


#: largest |tr kappa| relative to max |kappa_ij| accepted as traceless (incompressible flow)
TRACE_TOL = 1e-10


def _gradient(kappa: ArrayLike) -> NDArray[np.float64]:
    """``kappa`` as a finite, traceless (3, 3) array: Jeffery's equation (Eq. 2.8) is that
    of an ellipsoid in an incompressible linear flow, ``tr kappa = div v = 0``."""
    k = _real_array(kappa, "velocity gradient kappa")
    if k.shape != (3, 3) or not np.all(np.isfinite(k)):
        return k  # fibrepro.flow names the shape or the non-finite entries
    trace, size = float(np.trace(k)), float(np.abs(k).max())  # max: no underflow of squares
    if abs(trace) > TRACE_TOL * size:
        raise ValueError(f"velocity gradient kappa must be traceless (incompressible flow, "
                         f"|tr kappa| <= {TRACE_TOL:g} max |kappa_ij|), got tr kappa = {trace!r}")
    return k


def _positive(x: ArrayLike, name: str) -> NDArray[np.float64]:
    x = _real_array(x, name)
    if not np.all(np.isfinite(x)) or np.any(x <= 0.0):
        raise ValueError(f"{name} must be finite and > 0, got {x}")
    return x


def shape_factor(ar: ArrayLike) -> float | NDArray[np.float64]:
    """Jeffery shape factor ``lam = (ar^2 - 1) / (ar^2 + 1)`` (thesis text of Eq. 2.8).

    The thesis evaluates it at the effective aspect ratio ``ae``
    (:func:`effective_aspect_ratio`) for cylinders. ``lam = 0`` for a sphere, ``-> 1`` for
    a long rod, ``< 0`` for an oblate spheroid (``ar < 1``).

    Parameters
    ----------
    ar : array_like
        Aspect ratio (length / diameter) of the ellipsoid; finite and > 0.
    """
    ar = _positive(ar, "aspect ratio ar")
    # in 1/ar^2 for huge ar, where ar^2 would overflow (lam is 1 to rounding there)
    big = ar > 1e150
    x = np.where(big, 1.0 / np.where(big, ar, 1.0), ar) ** 2
    lam = np.where(big, (1.0 - x) / (1.0 + x), (x - 1.0) / (x + 1.0))
    return _scalar_or_array(lam)


def effective_aspect_ratio(ar: ArrayLike) -> float | NDArray[np.float64]:
    """Equivalent-ellipsoid aspect ratio of a cylinder, ``ae = 1.24 ar / sqrt(ln ar)``.

    Thesis text of Eq. 2.8 (the Cox 1971 correction for a long cylindrical rod, the
    ellipsoid with the same Jeffery period). It is meant for long rods; the formula is
    defined only for ``ar > 1`` and grows without bound as ``ar -> 1``.

    Parameters
    ----------
    ar : array_like
        Cylinder aspect ratio (length / diameter); finite and > 1.
    """
    ar = _real_array(ar, "aspect ratio ar")
    if not np.all(np.isfinite(ar)) or np.any(ar <= 1.0):
        raise ValueError(
            "aspect ratio ar must be finite and > 1 for the Cox effective aspect ratio "
            f"1.24 ar / sqrt(ln ar) (ln ar must be positive), got {ar}"
        )
    ae = finite_result(1.24 * ar / np.sqrt(np.log(ar)), "the effective aspect ratio",
                       "ar <= 1e307")
    return _scalar_or_array(ae)


def _rate(p_hat: NDArray[np.float64], w: NDArray[np.float64], d: NDArray[np.float64],
          lam: float) -> NDArray[np.float64]:
    """Eq. 2.8 for already-normalised ``p_hat`` of shape (..., 3); no validation."""
    wp = p_hat @ w.T
    dp = p_hat @ d.T
    pdp = np.sum(p_hat * dp, axis=-1, keepdims=True)
    return wp + lam * (dp - pdp * p_hat)


def jeffery_rate(p: ArrayLike, kappa: ArrayLike, lam: float) -> NDArray[np.float64]:
    """Right-hand side of Jeffery's equation, ``dp/dt = W p + lam (D p - (p.D.p) p)``.

    Thesis Eq. 2.8, with ``W = (kappa - kappa^T)/2`` and ``D = (kappa + kappa^T)/2``
    (see :mod:`fibrepro.flow` for the factor 1/2). The rate is tangent to the unit sphere.

    Parameters
    ----------
    p : array_like, shape (..., 3)
        Fibre direction(s); finite and non-zero, normalised before use.
    kappa : array_like, shape (3, 3)
        Velocity gradient, ``kappa[i, j] = d v_i / d x_j``.
    lam : float
        Shape factor in [-1, 1] (:func:`shape_factor`).

    Returns
    -------
    ndarray, shape (..., 3)
    """
    p_hat = _directions(p)
    kappa = _gradient(kappa)
    return _rate(p_hat, vorticity_tensor(kappa), rate_of_strain(kappa),
                 _shape_factor_value(lam))


def exact_orientation(p0: ArrayLike, t: ArrayLike, kappa: ArrayLike,
                      lam: float) -> NDArray[np.float64]:
    """Exact solution of Jeffery's equation for a constant velocity gradient.

    ``p(t) = exp(M t) p0 / |exp(M t) p0|`` with ``M = W + lam D``: the linear-ODE solution
    of thesis Eq. 2.8 (Bretherton 1962; Advani & Tucker 1987). The matrix exponential is
    computed once per time (batched :func:`scipy.linalg.expm`) and applied to all fibres.
    ``M`` is shifted by its extreme real eigenvalue before exponentiating (the shift is a
    scalar factor, removed by the normalisation), so that stretching flows do not overflow.

    Parameters
    ----------
    p0 : array_like, shape (3,) or (n, 3)
        Initial direction(s) at ``t = 0``; finite and non-zero, normalised before use.
    t : array_like, shape () or (m,)
        Times (any finite reals, in any order; negative times run the flow backwards).
    kappa : array_like, shape (3, 3)
        Constant velocity gradient.
    lam : float
        Shape factor in [-1, 1].

    Returns
    -------
    ndarray, shape ``t.shape + p0.shape``
        Unit direction vectors; e.g. (m, n, 3) for ``t`` of shape (m,) and ``p0`` (n, 3).
    """
    p_hat = _directions(p0, "p0")
    if p_hat.ndim > 2:
        raise ValueError(f"p0 must have shape (3,) or (n, 3), got {p_hat.shape}")
    t_arr = _real_array(t, "times t")
    kappa = _gradient(kappa)
    if t_arr.ndim > 1:
        raise ValueError(f"times t must be a scalar or 1-D, got shape {t_arr.shape}")
    if not np.all(np.isfinite(t_arr)):
        raise ValueError("times t must be finite")
    m = vorticity_tensor(kappa) + _shape_factor_value(lam) * rate_of_strain(kappa)
    re_eig = np.linalg.eigvals(m).real
    tt = t_arr.reshape(-1)
    shift = np.where(tt >= 0.0, re_eig.max(), re_eig.min())
    generators = (m[None, :, :] - shift[:, None, None] * np.eye(3)) * tt[:, None, None]
    from scipy.linalg import expm  # here, not at the top: shard jobs import this module

    propagators = expm(generators)  # (m, 3, 3)
    q = p_hat @ propagators.transpose(0, 2, 1)  # (m, 3) or (m, n, 3)
    norm = np.linalg.norm(q, axis=-1, keepdims=True)
    if not (np.all(np.isfinite(q)) and np.all(norm > 0.0)):
        raise OverflowError("exp(M t) p0 is not representable in floating point for these t")
    return (q / norm).reshape(t_arr.shape + p_hat.shape)


def integrate_orientation(p0: ArrayLike, t: ArrayLike, kappa: ArrayLike, lam: float, *,
                          rtol: float = 1e-12, atol: float = 1e-12,
                          method: str = "DOP853") -> NDArray[np.float64]:
    """Integrate Jeffery's equation (thesis Eq. 2.8) numerically with ``solve_ivp``.

    An independent check of :func:`exact_orientation`. The right-hand side is evaluated at
    ``p / |p|``, which makes the unit sphere invariant; the result is normalised.

    Parameters
    ----------
    p0 : array_like, shape (3,) or (n, 3)
        Initial direction(s) at ``t = 0``; finite, non-zero, normalised before use.
    t : array_like, shape () or (m,)
        Output times; finite, >= 0 and non-decreasing.
    kappa : array_like, shape (3, 3)
        Constant velocity gradient.
    lam : float
        Shape factor in [-1, 1].
    rtol, atol : float
        Tolerances passed to :func:`scipy.integrate.solve_ivp`; finite and > 0.
    method : str
        Integrator passed to :func:`scipy.integrate.solve_ivp`.

    Returns
    -------
    ndarray, shape ``t.shape + p0.shape``
    """
    p_hat = _directions(p0, "p0")
    if p_hat.ndim > 2:
        raise ValueError(f"p0 must have shape (3,) or (n, 3), got {p_hat.shape}")
    t_arr = _real_array(t, "times t")
    kappa = _gradient(kappa)
    for name, tol in (("rtol", rtol), ("atol", atol)):
        if not 0.0 < float(_real_array(tol, name)) < np.inf:
            raise ValueError(f"{name} must be finite and > 0, got {tol!r}")
    tt = t_arr.reshape(-1)
    if t_arr.ndim > 1 or not np.all(np.isfinite(tt)) or np.any(tt < 0.0) or np.any(
            np.diff(tt) < 0.0):
        raise ValueError("times t must be a finite, non-negative, non-decreasing scalar or 1-D")
    w, d, lam_f = vorticity_tensor(kappa), rate_of_strain(kappa), _shape_factor_value(lam)
    shape = p_hat.shape

    def rhs(_t: float, y: NDArray[np.float64]) -> NDArray[np.float64]:
        p = y.reshape(shape)
        p = p / np.linalg.norm(p, axis=-1, keepdims=True)
        return _rate(p, w, d, lam_f).reshape(-1)

    t_end = float(tt.max()) if tt.size else 0.0
    if t_end == 0.0:
        out = np.broadcast_to(p_hat, (tt.size, *shape)).copy()
    else:
        from scipy.integrate import solve_ivp  # here: shard jobs import this module

        sol = solve_ivp(rhs, (0.0, t_end), p_hat.reshape(-1), method=method, t_eval=tt,
                        rtol=rtol, atol=atol)
        if not sol.success:
            raise RuntimeError(f"solve_ivp failed: {sol.message}")
        out = sol.y.T.reshape(tt.size, *shape)
    out = out / np.linalg.norm(out, axis=-1, keepdims=True)
    return out.reshape(t_arr.shape + shape)


def orbit_constant(p: ArrayLike, ar_e: ArrayLike) -> float | NDArray[np.float64]:
    """Jeffery orbit constant ``C`` in the thesis's simple shear (thesis Eq. 2.9).

    Eq. 2.9 reads ``C = tan(alpha) sqrt(cos^2 gamma + sin^2 gamma / ae^2)`` with ``alpha``
    the angle from the vorticity axis x2 and ``gamma`` the angle between x3 and the
    x1-x3 projection of ``p`` (``cos alpha = p2``, ``tan gamma = p1 / p3``), i.e.

        C = sqrt(p3^2 + p1^2 / ae^2) / |p2|.

    It is conserved by Jeffery's equation in the flow ``v1 = gamma_dot x3`` (flow x1,
    gradient x3, vorticity x2) with ``lam = shape_factor(ae)``. ``C = 0`` is a fibre
    spinning on the vorticity axis; ``C = inf`` (returned for ``p2 == 0``) is tumbling in
    the x1-x3 shear plane. Even in ``p``.

    Parameters
    ----------
    p : array_like, shape (..., 3)
        Fibre direction(s); finite and non-zero, normalised before use.
    ar_e : array_like
        Effective aspect ratio ``ae`` (the one in ``lam``); finite and > 0; broadcasts
        against ``p.shape[:-1]``.
    """
    p_hat = _directions(p)
    ae = _positive(ar_e, "effective aspect ratio ar_e")
    num = finite_result(np.hypot(p_hat[..., 2], p_hat[..., 0] / ae),
                        "the orbit constant's numerator sqrt(p3^2 + p1^2 / ae^2)",
                        "ar_e above 1e-307 for a fibre off the x2-x3 plane")
    den = np.abs(p_hat[..., 1])
    with np.errstate(divide="ignore", over="ignore"):
        c = np.where(den > 0.0, num / np.where(den > 0.0, den, 1.0), np.inf)
    finite_result(np.where(den > 0.0, c, 0.0), "the orbit constant of a fibre off the shear "
                  "plane", "C = sqrt(p3^2 + p1^2 / ae^2) / |p2| below 1.8e308")
    return _scalar_or_array(np.asarray(c))


def jeffery_period(ar_e: ArrayLike, shear_rate: ArrayLike = 1.0) -> float | NDArray[np.float64]:
    """Period of a Jeffery orbit, ``T = 2 pi (ae + 1/ae) / gamma_dot`` (thesis Eq. 2.10).

    The time for ``p`` to return to itself. After ``T/2`` the fibre has turned by pi about
    the vorticity axis x2, ``(p1, p2, p3) -> (-p1, p2, -p3)`` (which is ``-p``, the same
    fibre, only in the shear plane ``p2 = 0``); so ``p_i p_j`` has period ``T/2`` for
    ``ij`` in {11, 22, 33, 13} and ``T`` for 12 and 23.

    Parameters
    ----------
    ar_e : array_like
        Effective aspect ratio; finite and > 0.
    shear_rate : array_like
        ``gamma_dot = sqrt(2 D:D)``; finite and > 0.
    """
    ae = _positive(ar_e, "effective aspect ratio ar_e")
    gamma_dot = _positive(shear_rate, "shear_rate")
    with np.errstate(over="ignore"):
        period = 2.0 * np.pi * (ae + 1.0 / ae) / gamma_dot
    return _scalar_or_array(finite_result(
        period, f"the Jeffery period for ar_e = {ae}, shear_rate = {gamma_dot}",
        "2 pi (ar_e + 1/ar_e) / shear_rate below 1.8e308"))


def spherical_angles(p: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Angles ``(theta, phi)`` of direction(s) ``p`` in the convention of thesis Eq. 2.1.

    Polar axis x3: ``theta = angle(p, x3)`` in [0, pi]; ``phi`` the azimuth in the x1-x2
    plane measured from x1, in [0, 2 pi) (thesis Sec. 4.2); ``phi = 0`` on the poles.

    Parameters
    ----------
    p : array_like, shape (..., 3)
        Direction(s); finite and non-zero, normalised before use.

    Returns
    -------
    theta, phi : ndarray, shape ``p.shape[:-1]``
    """
    p_hat = _directions(p)
    theta = np.arctan2(np.hypot(p_hat[..., 0], p_hat[..., 1]), p_hat[..., 2])
    phi = np.mod(np.arctan2(p_hat[..., 1], p_hat[..., 0]), 2.0 * np.pi)
    phi = np.where(phi >= 2.0 * np.pi, 0.0, phi)  # mod can round up to 2 pi
    return theta, phi


def unit_vector(theta: ArrayLike, phi: ArrayLike) -> NDArray[np.float64]:
    """Unit vector ``[sin th cos ph, sin th sin ph, cos th]`` (thesis Eq. 2.1, Fig. 2.2).

    Parameters
    ----------
    theta, phi : array_like
        Polar angle from x3 and azimuth from x1 (radians, any finite values); broadcast.

    Returns
    -------
    ndarray, shape ``broadcast(theta, phi).shape + (3,)``
    """
    theta = _real_array(theta, "angle theta")
    phi = _real_array(phi, "angle phi")
    if not (np.all(np.isfinite(theta)) and np.all(np.isfinite(phi))):
        raise ValueError("angles theta and phi must be finite")
    s = np.sin(theta)
    return np.stack(np.broadcast_arrays(s * np.cos(phi), s * np.sin(phi), np.cos(theta)),
                    axis=-1)
