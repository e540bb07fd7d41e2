"""Closure approximations: the fourth-order orientation tensor ``a4`` from ``a2``.

A tensor model of orientation (:mod:`fibrepro.orientation_models.tensor_models`) evolves
``a2`` but its rate needs ``a4`` (thesis Eq. 2.6 defines both moments); a closure supplies
it. Every closure here takes ``a2`` of shape (..., 3, 3) and returns (..., 3, 3, 3, 3).

* :func:`linear_closure` (Hand 1962; Advani & Tucker 1987, Eq. 18): exact for the
  isotropic state.
* :func:`quadratic_closure` ``a_ij a_kl`` (Doi 1981): exact for aligned fibres.
* :func:`hybrid_closure` (Advani & Tucker 1987; 1990): ``(1 - f) linear + f quadratic``
  with ``f = 1 - 27 det a2``, exact in both limits.
* :func:`ibof_closure`, the invariant-based optimal fitting closure of Chung & Kwon (2002,
  J. Rheol. 46:169, Eqs. 23-28 and Appendix): ``a4 = S(b1 d d + b2 d a + b3 a a + b4 d a.a
  + b5 a a.a + b6 a.a a.a)`` (``S`` the full symmetric part), ``b3, b4, b6`` quintic
  polynomials in the invariants ``II = (1 - a:a)/2`` and ``III = det a`` with the
  published coefficients (:data:`IBOF_COEFFICIENTS`), ``b1, b2, b5`` fixed by
  ``a_ijkk = a_ij`` and full symmetry.
* :func:`orf_closure`, the orthotropic fitted closure of Cintra & Tucker (1995, J.
  Rheol. 39:1095): orthotropic in the principal axes of ``a2``, its three principal
  ``a_iiii`` fitted quadratics of the two largest eigenvalues.
* :func:`exact_closure`, the exact closure for Jeffery's equation (Montgomery-Smith, He,
  Jack & Smith 2011, J. Fluid Mech. 680:321): Jeffery's equation maps an isotropic
  sample to the angular central Gaussian distribution ``p = B x / |B x|`` (``x``
  isotropic), so every ``a2`` reached from the isotropic state fixes the distribution and
  its ``a4``. In the principal axes of ``a2``, with ``y ~ N(0, diag c)`` and ``x_i = 1/c_i``,

      a_ii   = E[y_i^2 / |y|^2] = sqrt(x1 x2 x3) R_D(x_j, x_k, x_i) / 3,
      a_iijj = E[y_i^2 y_j^2 / |y|^4]
             = (1 + 2 d_ij) sqrt(x1 x2 x3) / 4  int_0^inf s ds
               / [(s + x_i)^(3/2) (s + x_j)^(3/2) (s + x_k)^(1/2)]   (i != j != k),

  (``R_D`` Carlson's elliptic integral; the integral by the trapezoidal rule in
  ``log s``, which converges exponentially); :func:`exact_closure` solves the first line
  for ``x`` by Newton's method and evaluates the second.

The book page "Macroscopic models: closures" compares them with sampled ``a4``.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .states import A2_TOLERANCE, _symmetrize4, check_a2, finite_array

__all__ = ["CLOSURES", "IBOF_COEFFICIENTS", "ORF_COEFFICIENTS", "Closure", "closure",
           "exact_closure", "hybrid_closure", "ibof_closure", "linear_closure",
           "orf_closure", "quadratic_closure"]

Closure = Callable[[NDArray[np.float64]], NDArray[np.float64]]

_D = np.eye(3)


def _outer(a: NDArray[np.float64], b: NDArray[np.float64]) -> NDArray[np.float64]:
    return np.einsum("...ij,...kl->...ijkl", a, b)


def linear_closure(a2: ArrayLike) -> NDArray[np.float64]:
    """Hand's linear closure (Advani & Tucker 1987, Eq. 18), exact for isotropy.

    ``a_ijkl = -(d_ij d_kl + d_ik d_jl + d_il d_jk)/35 + (a_ij d_kl + a_ik d_jl + a_il d_jk
    + a_kl d_ij + a_jl d_ik + a_jk d_il)/7``.
    """
    return _linear(check_a2(a2))


def _linear(a: NDArray[np.float64]) -> NDArray[np.float64]:
    dd = _outer(_D, _D)
    six = (np.einsum("...ij,kl->...ijkl", a, _D) + np.einsum("...ik,jl->...ijkl", a, _D)
           + np.einsum("...il,jk->...ijkl", a, _D) + np.einsum("...kl,ij->...ijkl", a, _D)
           + np.einsum("...jl,ik->...ijkl", a, _D) + np.einsum("...jk,il->...ijkl", a, _D))
    three = dd + np.einsum("ik,jl->ijkl", _D, _D) + np.einsum("il,jk->ijkl", _D, _D)
    return -three / 35.0 + six / 7.0


def quadratic_closure(a2: ArrayLike) -> NDArray[np.float64]:
    """Doi's quadratic closure ``a_ijkl = a_ij a_kl``, exact for aligned fibres."""
    return _quadratic(check_a2(a2))


def _quadratic(a: NDArray[np.float64]) -> NDArray[np.float64]:
    return _outer(a, a)


def hybrid_closure(a2: ArrayLike) -> NDArray[np.float64]:
    """Advani & Tucker's hybrid closure: ``(1 - f) linear + f quadratic``, ``f = 1 - 27 det a``.

    ``f = 0`` at isotropy (``det = 1/27``) and ``1`` for any ``a2`` with a zero eigenvalue
    (aligned or planar), so it is exact for the isotropic and the aligned states.
    """
    return _hybrid(check_a2(a2))


def _hybrid(a: NDArray[np.float64]) -> NDArray[np.float64]:
    f = (1.0 - 27.0 * np.linalg.det(a))[..., None, None, None, None]
    return (1.0 - f) * _linear(a) + f * _quadratic(a)


#: Chung & Kwon (2002, J. Rheol. 46:169), Appendix, the fit to flows of Folgar-Tucker
#: fibres: rows b3, b4, b6; column m multiplies the m-th monomial of
#: :func:`_ibof_monomials` (1, II, II^2, III, III^2, II III, II^2 III, II III^2, II^3,
#: III^3, II^3 III, II^2 III^2, II III^3, II^4, III^4, II^4 III, II^3 III^2, II^2 III^3,
#: II III^4, II^5, III^5). Checked digit for digit against two independent transcriptions
#: of the paper's table (C. L. Tucker's Fiber-Orientation-Tools, closeA4.m; fiberoripy,
#: closures.py); a third table in circulation (Elmer/Ice's IBOF.f90, leading coefficient
#: 21.777...) is a different fit and is not Chung & Kwon's.
IBOF_COEFFICIENTS = np.array([
    [2.494090816578600e+01, -4.351011531603290e+02, 3.723893356638770e+03,
     7.034436579164760e+03, 8.239951873661060e+05, -1.339319298942450e+05,
     8.806835153279160e+05, -9.916306907419810e+06, -1.593923962373070e+04,
     8.009700268497960e+06, -2.370104586892520e+06, 3.790105993552670e+07,
     -3.370108202738210e+07, 3.222194162564170e+04, -2.572588058705670e+08,
     2.144190903444740e+06, -4.492755918514900e+07, -2.131339202233550e+07,
     1.570767023722040e+09, -2.321534885252980e+04, -3.957693983044730e+09],
    [-4.972177901107540e-01, 2.349807975114050e+01, -3.910442513978380e+02,
     1.539658205935060e+02, 1.527729507438190e+05, -2.137552487856460e+03,
     -4.001389470928120e+03, -1.859493059223080e+06, 2.960048652758140e+03,
     2.477178100543660e+06, 1.010139833390620e+05, 7.323414942135780e+06,
     -1.479190276442020e+07, -1.040920721897670e+04, -6.351499296243360e+07,
     -2.474351062102370e+05, -9.029803789292719e+06, 7.249697968073990e+06,
     4.870934528925950e+08, 1.380886909649460e+04, -1.601621786142340e+09],
    [2.341462915709990e+01, -4.120480433725340e+02, 3.195532003920890e+03,
     5.732595943310150e+03, -4.852128030648130e+04, -6.050061135155920e+04,
     -4.771737400175670e+04, 5.990664866898360e+06, -1.106569351765690e+04,
     -4.605435806806960e+07, 2.030429603228740e+06, -5.566061567348350e+07,
     5.674249110078371e+08, 1.289670586862040e+04, -1.527528549565140e+09,
     -4.993217460925340e+06, 1.321248281433330e+08, -1.623599946209830e+09,
     7.925268498822180e+09, 4.667675812929850e+03, -1.280507782794590e+10],
])


def _ibof_monomials(II: NDArray[np.float64], III: NDArray[np.float64]) -> NDArray[np.float64]:
    """The 21 monomials of degree <= 5 in the order of :data:`IBOF_COEFFICIENTS`."""
    ii = np.asarray(II)[..., None] ** _POWERS_OF_II
    iii = np.asarray(III)[..., None] ** _POWERS_OF_III
    return ii * iii


#: the exponents of II and III in the monomials of :data:`IBOF_COEFFICIENTS`
_POWERS_OF_II, _POWERS_OF_III = np.array(
    [(0, 0), (1, 0), (2, 0), (0, 1), (0, 2), (1, 1), (2, 1), (1, 2), (3, 0), (0, 3), (3, 1),
     (2, 2), (1, 3), (4, 0), (0, 4), (4, 1), (3, 2), (2, 3), (1, 4), (5, 0), (0, 5)]).T


def ibof_coefficients(II: ArrayLike, III: ArrayLike) -> tuple[NDArray[np.float64], ...]:
    """``b1 .. b6`` of the IBOF closure (Chung & Kwon 2002, Eqs. 26-28 and Appendix).

    ``II = (1 - a:a)/2`` in ``[0, 1/3]`` and ``III = det a`` in ``[0, 1/27]``, the ranges
    of an orientation tensor's invariants (each to :data:`A2_TOLERANCE`; ValueError
    otherwise).
    """
    II = _in_range(II, "IBOF invariant II", 1.0 / 3.0)
    III = _in_range(III, "IBOF invariant III", 1.0 / 27.0)
    return _ibof_coefficients(II, III)


def _in_range(x: ArrayLike, name: str, top: float) -> NDArray[np.float64]:
    a = finite_array(x, name, ())
    if np.any(a < -A2_TOLERANCE) or np.any(a > top + A2_TOLERANCE):
        raise ValueError(f"{name} must lie in [0, {top:.6g}], got {a.min():.6g} .. "
                         f"{a.max():.6g}")
    return a


def _ibof_coefficients(II: NDArray[np.float64], III: NDArray[np.float64]
                       ) -> tuple[NDArray[np.float64], ...]:
    b3, b4, b6 = np.moveaxis(_ibof_monomials(II, III) @ IBOF_COEFFICIENTS.T, -1, 0)
    b1 = 3.0 / 5.0 * (-1.0 / 7.0 + b3 / 5.0 * (1.0 / 7.0 + 4.0 / 7.0 * II + 8.0 / 3.0 * III)
                      - b4 * (1.0 / 5.0 - 8.0 / 15.0 * II - 14.0 / 15.0 * III)
                      - b6 * (1.0 / 35.0 - 24.0 / 105.0 * III - 4.0 / 35.0 * II
                              + 16.0 / 15.0 * II * III + 8.0 / 35.0 * II**2))
    b2 = 6.0 / 7.0 * (1.0 - b3 / 5.0 * (1.0 + 4.0 * II) + 7.0 / 5.0 * b4 * (1.0 / 6.0 - II)
                      - b6 * (-1.0 / 5.0 + 2.0 / 3.0 * III + 4.0 / 5.0 * II
                              - 8.0 / 5.0 * II**2))
    b5 = -4.0 / 5.0 * b3 - 7.0 / 5.0 * b4 - 6.0 / 5.0 * b6 * (1.0 - 4.0 / 3.0 * II)
    return b1, b2, b3, b4, b5, b6


def ibof_closure(a2: ArrayLike) -> NDArray[np.float64]:
    """Chung & Kwon's (2002) IBOF closure (module notes); fully symmetric, ``a_ijkk = a_ij``."""
    return _ibof(check_a2(a2))


def _ibof(a: NDArray[np.float64]) -> NDArray[np.float64]:
    II = 0.5 * (1.0 - np.einsum("...ij,...ij->...", a, a))
    III = np.linalg.det(a)
    b = [x[..., None, None, None, None] for x in _ibof_coefficients(II, III)]
    aa = a @ a
    d = np.broadcast_to(_D, a.shape)
    terms = (_outer(d, d), _outer(d, a), _outer(a, a), _outer(d, aa), _outer(a, aa),
             _outer(aa, aa))
    return _symmetrize4(sum(bk * t for bk, t in zip(b, terms, strict=True)))


#: Cintra & Tucker (1995, J. Rheol. 39:1095), the orthotropic fitted closure ORF: rows
#: a_1111, a_2222, a_3333 in the principal axes of a2 (eigenvalues mu1 >= mu2 >= mu3);
#: column m multiplies the m-th of 1, mu1, mu1^2, mu2, mu2^2, mu1 mu2. Checked against two
#: independent transcriptions (Tucker's Fiber-Orientation-Tools, closeA4.m case 'F';
#: fiberoripy, closures.py)
ORF_COEFFICIENTS = np.array([
    [0.060964, 0.371243, 0.555301, -0.369160, 0.318266, 0.371218],
    [0.124711, -0.389402, 0.258844, 0.086169, 0.796080, 0.544992],
    [1.228982, -2.054116, 0.821548, -2.260574, 1.053907, 1.819756],
])


def orf_closure(a2: ArrayLike) -> NDArray[np.float64]:
    """Cintra & Tucker's (1995) orthotropic fitted closure ORF (:data:`ORF_COEFFICIENTS`).

    In the principal axes of ``a2`` (eigenvalues ``mu1 >= mu2 >= mu3``) ``a4`` is
    orthotropic: ``a_iiii`` are the fitted quadratics of ``mu1, mu2`` and ``a_iijj``
    (``i != j``, with its index permutations) follow from ``a_ijkk = a_ij``:
    ``a_2233 = (1 - 2 mu1 + a_1111 - a_2222 - a_3333) / 2`` and cyclically. Fully
    symmetric; exact in no state (a fit): 1.4e-3 off the isotropic ``a4``, 1.25e-2 off the
    aligned one (largest component).
    """
    return _orf(check_a2(a2))


def _orf(a: NDArray[np.float64]) -> NDArray[np.float64]:
    mu, R = np.linalg.eigh(0.5 * (a + np.swapaxes(a, -1, -2)))
    mu, R = mu[..., ::-1], R[..., ::-1]
    m1, m2 = mu[..., 0], mu[..., 1]
    mono = np.stack([np.ones_like(m1), m1, m1**2, m2, m2**2, m1 * m2], axis=-1)
    diag = mono @ ORF_COEFFICIENTS.T                        # a_1111, a_2222, a_3333
    total = diag.sum(axis=-1)
    # a_iijj (i != j) from sum_j a_iijj = mu_i: a_jjkk = (mu_j + mu_k - mu_i - ...) / 2
    off = np.empty_like(diag)                              # off[..., i]: the pair without i
    for i in range(3):
        off[..., i] = 0.5 * (1.0 - 2.0 * mu[..., i] - total + 2.0 * diag[..., i])
    t = np.zeros((*a.shape[:-2], 3, 3, 3, 3))
    for i in range(3):
        t[..., i, i, i, i] = diag[..., i]
        j, k = (i + 1) % 3, (i + 2) % 3
        for p, q in ((j, k), (k, j)):
            t[..., p, p, q, q] = t[..., p, q, p, q] = t[..., p, q, q, p] = off[..., i]
    return np.einsum("...ip,...jq,...kr,...ls,...pqrs->...ijkl", R, R, R, R, t)


# ---- exact closure for Jeffery's equation (Montgomery-Smith et al. 2011) -------------

#: nodes of the trapezoidal rule in v = log(s / scale): the integrands decay like
#: exp(2 v) and exp(-3 v / 2), so [-40, 40] at step 0.05 is converged to round-off
_V = np.linspace(-40.0, 40.0, 1601)
#: eigenvalues of a2 below this are raised to it (the exact closure's x_i diverges at 0)
EXACT_FLOOR = 1e-10
_NEWTON_TOL = 1e-13


def acg_a2_eigenvalues(x: ArrayLike) -> NDArray[np.float64]:
    """``a_ii`` of the angular central Gaussian with ``x_i = 1/c_i`` (module notes, R_D).

    ``x``: shape (..., 3), finite and > 0 (ValueError otherwise).
    """
    return _acg_a2(_positive3(x))


def _positive3(x: ArrayLike) -> NDArray[np.float64]:
    a = finite_array(x, "ACG parameters x", (3,))
    if np.any(a <= 0.0):
        raise ValueError(f"ACG parameters x must be > 0, got {a.min():.3g}")
    return a


def _acg_a2(x: NDArray[np.float64]) -> NDArray[np.float64]:
    from scipy.special import elliprd

    x1, x2, x3 = np.moveaxis(x, -1, 0)
    root = np.sqrt(x1 * x2 * x3)[..., None]
    return root * np.stack([elliprd(x2, x3, x1), elliprd(x1, x3, x2),
                            elliprd(x1, x2, x3)], axis=-1) / 3.0


def acg_a4_principal(x: ArrayLike) -> NDArray[np.float64]:
    """``a_iijj`` (3 x 3) of the angular central Gaussian with ``x_i = 1/c_i`` (notes).

    ``x``: shape (3,), finite and > 0 (ValueError otherwise).
    """
    x = _positive3(x)
    if x.shape != (3,):
        raise ValueError(f"ACG parameters x must have shape (3,), got {x.shape}")
    return _acg_a4(x)


def _acg_a4(x: NDArray[np.float64]) -> NDArray[np.float64]:
    scale = np.exp(np.mean(np.log(x)))
    xs = x / scale                                  # the integral is scale free
    s = np.exp(_V)
    f = (s[:, None] + xs[None, :]) ** -0.5          # (nodes, 3)
    g = f**3
    prod = f.prod(axis=1)                           # prod_k (s + x_k)^(-1/2)
    # integrand s * ds = s^2 dv; the (s + x_i)^-3/2 (s + x_j)^-3/2 (s + x_k)^-1/2 term
    w = s**2 * prod
    m = np.einsum("n,ni,nj->ij", w, g / f, g / f)   # (s+x_i)^-1 (s+x_j)^-1 times prod
    h = _V[1] - _V[0]
    out = np.sqrt(xs.prod()) / 4.0 * h * m
    return out * (1.0 + 2.0 * np.eye(3))


def _solve_x(mu: NDArray[np.float64]) -> NDArray[np.float64]:
    """``x`` (with ``x1 x2 x3 = 1``) whose ACG eigenvalues are ``mu`` (Newton in log x)."""
    mu = np.maximum(mu, EXACT_FLOOR)
    mu = mu / mu.sum()
    z = np.log(1.0 / mu)                            # a good start: x_i ~ 1 / mu_i
    z -= z.mean()
    for _ in range(60):
        r = _acg_a2(np.exp(z))[:2] - mu[:2]
        if np.max(np.abs(r)) < _NEWTON_TOL:
            break
        J = np.empty((2, 2))
        for k in range(2):
            dz = np.zeros(3)
            dz[k], dz[2] = 1e-7, -1e-7              # keep sum z = 0
            J[:, k] = (_acg_a2(np.exp(z + dz))[:2] - mu[:2] - r) / 1e-7
        step = np.linalg.solve(J, -r)
        step = np.clip(step, -2.0, 2.0)
        z[:2] += step
        z[2] = -z[0] - z[1]
    else:
        raise ValueError(f"exact closure: no angular central Gaussian matches the "
                         f"eigenvalues {mu} of a2")
    return np.exp(z)


def exact_closure(a2: ArrayLike) -> NDArray[np.float64]:
    """Exact closure for Jeffery's equation from an isotropic start (module notes).

    Parameters
    ----------
    a2 : array_like, shape (..., 3, 3)
        Orientation tensor; eigenvalues below :data:`EXACT_FLOOR` are raised to it.

    Returns
    -------
    ndarray, shape (..., 3, 3, 3, 3)
        The ``a4`` of the angular central Gaussian distribution with this ``a2``: fully
        symmetric, ``a_ijkk = a_ij`` to the quadrature's round-off.
    """
    return _exact(check_a2(a2))


def _exact(a: NDArray[np.float64]) -> NDArray[np.float64]:
    flat = a.reshape(-1, 3, 3)
    out = np.empty((flat.shape[0], 3, 3, 3, 3))
    for n, an in enumerate(flat):
        mu, R = np.linalg.eigh(an)
        a4p = _acg_a4(_solve_x(mu))
        t = np.zeros((3, 3, 3, 3))
        for i in range(3):
            for j in range(3):
                if i == j:
                    t[i, i, i, i] = a4p[i, i]
                else:
                    t[i, i, j, j] = t[i, j, i, j] = t[i, j, j, i] = a4p[i, j]
        out[n] = np.einsum("ip,jq,kr,ls,pqrs->ijkl", R, R, R, R, t)
    return out.reshape(*a.shape[:-2], 3, 3, 3, 3)


#: every closure by name (the figures loop over these)
CLOSURES: dict[str, Closure] = {"linear": linear_closure, "quadratic": quadratic_closure,
                                "hybrid": hybrid_closure, "ibof": ibof_closure,
                                "orf": orf_closure, "exact": exact_closure}


#: the same without the input check, for the right-hand sides of the tensor models (whose
#: intermediate Runge-Kutta stages may leave the set of orientation tensors slightly)
UNCHECKED: dict[str, Closure] = {"linear": _linear, "quadratic": _quadratic,
                                 "hybrid": _hybrid, "ibof": _ibof, "orf": _orf,
                                 "exact": _exact}


def closure(name: str, checked: bool = True) -> Closure:
    """The closure called ``name`` (one of :data:`CLOSURES`); a clear error otherwise.

    ``checked=False`` returns the version without the input check (:data:`UNCHECKED`).
    """
    if not isinstance(name, str):
        raise ValueError(f"closure must be a name (one of {', '.join(CLOSURES)}), got "
                         f"{name!r}")
    try:
        return CLOSURES[name] if checked else UNCHECKED[name]
    except KeyError:
        raise ValueError(f"unknown closure {name!r}; known: {', '.join(CLOSURES)}") from None
