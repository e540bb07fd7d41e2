"""Tensor models of fibre orientation: rates of ``a2`` (and, for bead-rods, of B and C).

Every model is one function ``<model>_rate(a2, kappa, lam, closure, **params)`` of the
same shape, returning ``da2/dt`` (3 x 3), with ``kappa[i, j] = dv_i/dx_j``,
``D = (kappa + kappa^T)/2``, ``W = (kappa - kappa^T)/2`` (:mod:`fibrepro.flow`),
``gamma = sqrt(2 D:D)`` and ``lam`` the shape factor of thesis Eq. 2.8. Averaging thesis
Eq. 2.8 over the fibres gives Jeffery's tensor equation

    da/dt = W a - a W + lam (D a + a D - 2 a4 : D),                 (Jeffery)

closed by ``a4 = closure(a)`` (:mod:`fibrepro.orientation_models.closures`). The others
add to it:

* Folgar & Tucker (1984): ``+ 2 C_I gamma (I - 3 a)``;
* RSC, Wang, O'Gara & Tucker (2008, J. Rheol. 52:1179, Eq. 30): ``a4`` in the ``lam``
  term replaced by ``a4 + (1 - kappa_rsc)(L - M : a4)`` with ``L = sum_i mu_i e_i e_i e_i
  e_i``, ``M = sum_i e_i e_i e_i e_i`` over the eigenpairs of ``a``, and the diffusion
  ``2 kappa_rsc C_I gamma (I - 3 a)``;
* Strautins & Latz (2007, Rheol. Acta 46:1057), the bead-rod model of a semi-flexible
  fibre: two rods ``p``, ``q`` joined at a bead, each turning as in Jeffery's equation
  and, by the bending resistance ``k``, towards the other's opposite,

      dp/dt = W p + lam (D p - (D:pp) p) - k (q - (p.q) p)   (and p <-> q),

  in a homogeneous flow (the terms in the velocity's second derivatives, which bend the
  fibre, vanish). Averaging ``pp``, ``pq`` and ``p`` with ``B = <p q>`` (symmetric: the
  two rods are interchangeable), ``C = <p> = <q>`` and the model's closures
  ``<(D:pp) pq> = (D:A) B``, ``<(p.q) pp> = tr(B) A``, ``<(p.q) p> = tr(B) C`` gives the
  tensor form (as restated by Ortman et al. 2012, Polym. Compos. 33:1360)

      dA/dt = Jeffery(A) - 2 k (B - A tr B)            [+ Folgar-Tucker term]
      dB/dt = W B - B W + lam (D B + B D - 2 (D:A) B) - 2 k (A - B tr B)
      dC/dt = W C + lam (D C - (D:A) C) - k C (1 - tr B).

  A straight fibre has ``q = -p``, ``B = -A``; then the bending terms vanish. Without
  flow and for fibres of one opening angle the closures are exact, and the tests check
  the tensor form against the vector equations' closed-form solution there.

:func:`integrate` is the one adapter from any model to scipy's ``solve_ivp``; a
classical fixed-step RK4 (:func:`integrate_rk4`) is the second integrator the tests use.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from itertools import pairwise
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from fibrepro.checks import real_array
from fibrepro.flow import rate_of_strain, vorticity_tensor

from .closures import Closure
from .closures import closure as closure_by_name
from .states import finite_array

__all__ = ["MODELS", "folgar_tucker_rate", "integrate", "integrate_rk4", "jeffery_rate",
           "rsc_rate", "strautins_latz_rate"]

Array = NDArray[np.float64]


def _flow(kappa: ArrayLike) -> tuple[Array, Array, float]:
    k = finite_array(kappa, "velocity gradient kappa", (3, 3))
    if k.shape != (3, 3):
        raise ValueError(f"velocity gradient kappa must have shape (3, 3), got {k.shape}")
    D, W = rate_of_strain(k), vorticity_tensor(k)
    return D, W, float(np.sqrt(2.0 * np.sum(D * D)))


def _check_lam(lam: float) -> float:
    lam = float(lam)
    if not -1.0 <= lam <= 1.0:
        raise ValueError(f"shape factor lam must lie in [-1, 1], got {lam}")
    return lam


def _non_negative(x: float, name: str) -> float:
    x = float(x)
    if not np.isfinite(x) or x < 0.0:
        raise ValueError(f"{name} must be finite and >= 0, got {x}")
    return x


def _tensor(a2: ArrayLike, name: str = "a2") -> Array:
    """A finite real 3 x 3 (not checked as an orientation tensor: the intermediate stages
    of an integrator may leave that set slightly)."""
    a = finite_array(a2, name, (3, 3))
    if a.shape != (3, 3):
        raise ValueError(f"{name} must have shape (3, 3), got {a.shape}")
    return a


def _times(t: ArrayLike) -> Array:
    times = real_array(t, "t")
    if times.ndim != 1 or times.size < 1 or not np.all(np.isfinite(times)) \
            or np.any(np.diff(times) <= 0.0):
        raise ValueError("t must be a 1-D array of finite, increasing times")
    return times


def _jeffery_part(a: Array, a4: Array, D: Array, W: Array, lam: float) -> Array:
    return W @ a - a @ W + lam * (D @ a + a @ D - 2.0 * np.einsum("ijkl,kl->ij", a4, D))


def jeffery_rate(a2: Array, kappa: ArrayLike, lam: float, closure: Closure) -> Array:
    """``da/dt`` of Jeffery's tensor equation (module notes), ``a4 = closure(a2)``.

    ``a2``, ``kappa``: finite real 3 x 3; ``lam`` in [-1, 1] (ValueError otherwise).
    """
    D, W, _ = _flow(kappa)
    a2 = _tensor(a2)
    return _jeffery_part(a2, closure(a2), D, W, _check_lam(lam))


def folgar_tucker_rate(a2: Array, kappa: ArrayLike, lam: float, closure: Closure,
                       C_I: float = 0.0) -> Array:
    """Folgar-Tucker: Jeffery plus ``2 C_I gamma (I - 3 a)``; ``C_I >= 0``."""
    D, W, gamma = _flow(kappa)
    a2 = _tensor(a2)
    c = _non_negative(C_I, "C_I")
    return (_jeffery_part(a2, closure(a2), D, W, _check_lam(lam))
            + 2.0 * c * gamma * (np.eye(3) - 3.0 * a2))


def rsc_rate(a2: Array, kappa: ArrayLike, lam: float, closure: Closure, C_I: float = 0.0,
             kappa_rsc: float = 1.0) -> Array:
    """Reduced-strain-closure model (Wang et al. 2008, Eq. 30); ``0 < kappa_rsc <= 1``.

    ``kappa_rsc = 1`` is Folgar-Tucker with the same ``C_I``.
    """
    D, W, gamma = _flow(kappa)
    a2 = _tensor(a2)
    c = _non_negative(C_I, "C_I")
    k = float(kappa_rsc)
    if not 0.0 < k <= 1.0:
        raise ValueError(f"RSC kappa_rsc must lie in (0, 1], got {kappa_rsc}")
    a4 = closure(a2)
    mu, e = np.linalg.eigh(0.5 * (a2 + a2.T))
    M = np.einsum("ia,ja,ka,la->aijkl", e, e, e, e)          # e_a e_a e_a e_a
    L = np.einsum("a,aijkl->ijkl", mu, M)
    M_a4 = np.einsum("aijmn,mnkl->ijkl", M, a4)
    a4_rsc = a4 + (1.0 - k) * (L - M_a4)
    return (_jeffery_part(a2, a4_rsc, D, W, _check_lam(lam))
            + 2.0 * k * c * gamma * (np.eye(3) - 3.0 * a2))


def strautins_latz_rate(state: Mapping[str, Array], kappa: ArrayLike, lam: float,
                        closure: Closure, k_bend: float = 0.0, C_I: float = 0.0
                        ) -> dict[str, Array]:
    """Rates of ``A``, ``B``, ``C`` of the Strautins-Latz bead-rod model (module notes).

    Parameters
    ----------
    state : mapping
        ``"A"`` (3 x 3 orientation tensor of the rods), ``"B"`` (3 x 3, ``<p q>``), ``"C"``
        (3-vector, ``<p>``).
    k_bend : float
        Bending resistance in units of the shear rate, >= 0.
    C_I : float
        Folgar-Tucker interaction coefficient added to the ``A`` equation, >= 0.
    """
    D, W, gamma = _flow(kappa)
    lam = _check_lam(lam)
    k = _non_negative(k_bend, "k_bend")
    c = _non_negative(C_I, "C_I")
    missing = {"A", "B", "C"} - set(state)
    if missing:
        raise ValueError(f"Strautins-Latz state must hold A, B and C; missing "
                         f"{sorted(missing)}")
    A, B = _tensor(state["A"], "state A"), _tensor(state["B"], "state B")
    C = finite_array(state["C"], "state C", (3,))
    if C.shape != (3,):
        raise ValueError(f"state C must have shape (3,), got {C.shape}")
    trB = np.trace(B)
    DA = float(np.sum(D * A))
    dA = (_jeffery_part(A, closure(A), D, W, lam) - 2.0 * k * (B - A * trB)
          + 2.0 * c * gamma * (np.eye(3) - 3.0 * A))
    dB = W @ B - B @ W + lam * (D @ B + B @ D - 2.0 * DA * B) - 2.0 * k * (A - B * trB)
    dC = W @ C + lam * (D @ C - DA * C) - k * C * (1.0 - trB)
    return {"A": dA, "B": dB, "C": dC}


#: every a2 model by name, with its parameter names (Strautins-Latz adds B and C)
MODELS: dict[str, tuple[Callable[..., Any], tuple[str, ...]]] = {
    "jeffery": (jeffery_rate, ()),
    "folgar_tucker": (folgar_tucker_rate, ("C_I",)),
    "rsc": (rsc_rate, ("C_I", "kappa_rsc")),
    "strautins_latz": (strautins_latz_rate, ("k_bend", "C_I")),
}


#: the solve_ivp methods :func:`integrate` accepts
_METHODS = ("RK45", "RK23", "DOP853", "Radau", "BDF", "LSODA")


def _pack(model: str, a2: Array) -> Array:
    """Initial state vector: ``a2`` (9), and for Strautins-Latz also B = -a2, C = 0."""
    if model == "strautins_latz":
        return np.concatenate([a2.ravel(), -a2.ravel(), np.zeros(3)])
    return a2.ravel()


def _rhs(model: str, kappa: ArrayLike, lam: float, clos: Closure,
         params: Mapping[str, float]) -> Callable[[float, Array], Array]:
    try:
        rate, names = MODELS[model]
    except KeyError:
        raise ValueError(f"unknown model {model!r}; known: {', '.join(MODELS)}") from None
    unknown = set(params) - set(names)
    if unknown:
        raise ValueError(f"model {model!r} takes parameters {names}, got {sorted(unknown)}")

    def _sym(y: Array) -> Array:
        a = y.reshape(3, 3)
        return 0.5 * (a + a.T)

    if model == "strautins_latz":
        def rhs_sl(_t: float, y: Array) -> Array:
            state = {"A": _sym(y[:9]), "B": y[9:18].reshape(3, 3), "C": y[18:]}
            r = rate(state, kappa, lam, clos, **params)
            return np.concatenate([r["A"].ravel(), r["B"].ravel(), r["C"]])
        return rhs_sl

    def rhs(_t: float, y: Array) -> Array:
        return rate(_sym(y), kappa, lam, clos, **params).ravel()
    return rhs


def integrate(model: str, a2_0: ArrayLike, t: ArrayLike, kappa: ArrayLike, lam: float,
              closure: str | Closure, *, rtol: float = 1e-8, atol: float = 1e-10,
              method: str = "DOP853", **params: float) -> Array:
    """``a2`` of ``model`` at the times ``t`` from ``a2_0`` at ``t[0]`` (scipy ``solve_ivp``).

    Parameters
    ----------
    model : one of :data:`MODELS`
    a2_0 : array_like, shape (3, 3)
        Initial orientation tensor (for Strautins-Latz, straight fibres: ``B = -a2_0``,
        ``C = 0``).
    t : array_like, shape (n,)
        Finite, increasing output times, in units of ``1/gamma``.
    kappa, lam, closure
        Velocity gradient, shape factor, closure (name in
        :data:`~fibrepro.orientation_models.closures.CLOSURES` or a function).
    rtol, atol, method
        Passed to ``solve_ivp``: tolerances in (0, 1), a method of ``solve_ivp``.
    **params
        The model's parameters (:data:`MODELS`).

    Returns
    -------
    ndarray, shape (n, 3, 3)
    """
    from scipy.integrate import solve_ivp

    from .states import check_a2

    a0 = check_a2(a2_0, "a2_0")
    times = _times(t)
    for name, tol in (("rtol", rtol), ("atol", atol)):
        if not (np.isfinite(tol) and 0.0 < tol < 1.0):
            raise ValueError(f"{name} must lie in (0, 1), got {tol}")
    if method not in _METHODS:
        raise ValueError(f"method must be one of {', '.join(_METHODS)}, got {method!r}")
    clos = closure_by_name(closure, checked=False) if isinstance(closure, str) else closure
    rhs = _rhs(model, kappa, lam, clos, params)
    sol = solve_ivp(rhs, (times[0], times[-1]), _pack(model, a0), t_eval=times,
                    method=method, rtol=rtol, atol=atol)
    if not sol.success:
        raise RuntimeError(f"{model}: solve_ivp failed: {sol.message}")
    a = sol.y[:9].T.reshape(-1, 3, 3)
    return 0.5 * (a + np.swapaxes(a, -1, -2))


def integrate_rk4(model: str, a2_0: ArrayLike, t: ArrayLike, kappa: ArrayLike, lam: float,
                  closure: str | Closure, *, steps_per_interval: int = 20,
                  **params: float) -> Array:
    """The same as :func:`integrate` by classical fixed-step RK4 (the second integrator),
    ``steps_per_interval`` (an integer >= 1) equal steps between successive ``t``."""
    from .states import check_a2

    a0 = check_a2(a2_0, "a2_0")
    times = _times(t)
    if isinstance(steps_per_interval, bool) or not isinstance(steps_per_interval, int) \
            or steps_per_interval < 1:
        raise ValueError(f"steps_per_interval must be an integer >= 1, got "
                         f"{steps_per_interval!r}")
    clos = closure_by_name(closure, checked=False) if isinstance(closure, str) else closure
    rhs = _rhs(model, kappa, lam, clos, params)
    y = _pack(model, a0)
    out = [y[:9].copy()]
    for t0, t1 in pairwise(times):
        h = (t1 - t0) / steps_per_interval
        for k in range(steps_per_interval):
            s = t0 + k * h
            k1 = rhs(s, y)
            k2 = rhs(s + h / 2, y + h / 2 * k1)
            k3 = rhs(s + h / 2, y + h / 2 * k2)
            k4 = rhs(s + h, y + h * k3)
            y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        out.append(y[:9].copy())
    a = np.array(out).reshape(-1, 3, 3)
    return 0.5 * (a + np.swapaxes(a, -1, -2))
