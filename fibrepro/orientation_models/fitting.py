"""Parameters of a tensor model fitted to an ensemble's ``a2``, with jackknife errors.

The fit minimises the sum over frames and the six components ``a_ij`` (``i <= j``) of the
squared difference between the model's ``a2(t)``
(:func:`fibrepro.orientation_models.tensor_models.integrate`, from the ensemble's own
``a2`` at the first frame) and the ensemble's (scipy ``least_squares``, trust-region
reflective within the parameter bounds).

Uncertainty: a linearised delete-one-group jackknife. With ``J`` the Jacobian of the
residuals at the optimum and ``a_g`` the ensemble's ``a2`` without group ``g``, the
refitted parameters are ``theta_g = theta + (J^T J)^-1 J^T (a_g - a)`` to first order, and
``SE^2 = (G - 1)/G sum_g (theta_g - mean theta_g)^2``. It measures how far the fit would
move with another sample of fibres; the residual (model error) is reported beside it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from fibrepro.checks import real_array

from .states import check_a2
from .tensor_models import MODELS, integrate

__all__ = ["BOUNDS", "ModelFit", "fit_model"]

#: accepted range of each parameter in a fit
BOUNDS: dict[str, tuple[float, float]] = {"C_I": (0.0, 0.2), "kappa_rsc": (0.01, 1.0),
                                          "k_bend": (0.0, 5.0)}
#: starting value of each parameter
START: dict[str, float] = {"C_I": 1e-3, "kappa_rsc": 0.5, "k_bend": 0.1}
_UPPER = [(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)]


@dataclass(frozen=True)
class ModelFit:
    """A fitted model: parameters, their jackknife standard errors, the fitted ``a2``.

    ``rms`` is the root-mean-square residual over frames and the six components.
    """

    model: str
    names: tuple[str, ...]
    values: NDArray[np.float64]
    errors: NDArray[np.float64]
    a2: NDArray[np.float64]
    rms: float


def _components(a: NDArray[np.float64]) -> NDArray[np.float64]:
    return np.stack([a[..., i, j] for i, j in _UPPER], axis=-1)


def fit_model(model: str, t: NDArray[np.float64], a2: NDArray[np.float64],
              a2_leave_out: NDArray[np.float64], kappa: NDArray[np.float64], lam: float,
              closure: str, rtol: float = 1e-6, names: tuple[str, ...] | None = None
              ) -> ModelFit:
    """Fit ``model``'s parameters to ``a2`` (frames, 3, 3) at times ``t``.

    Parameters
    ----------
    model : a model of :data:`~fibrepro.orientation_models.tensor_models.MODELS` with at
        least one parameter
    t, a2 : the ensemble's frames (>= 2, increasing) and ``a2`` (frames, 3, 3), each an
        orientation tensor
    a2_leave_out : ndarray, shape (G, frames, 3, 3)
        The ensemble's ``a2`` without each of ``G >= 2`` groups (the jackknife).
    kappa, lam, closure : flow, shape factor and closure of the model
    rtol : relative tolerance of the integrations, in (0, 1e-2]
    names : the parameters fitted (default: all of the model's); the others keep the
        model's defaults
    """
    from scipy.optimize import least_squares

    if model not in MODELS:
        raise ValueError(f"unknown model {model!r}; known: {', '.join(MODELS)}")
    allowed = MODELS[model][1]
    names = allowed if names is None else tuple(names)
    if set(names) - set(allowed):
        raise ValueError(f"model {model!r} has parameters {allowed}, got {names}")
    if not names:
        raise ValueError(f"model {model!r} has no parameter to fit")
    if a2_leave_out.ndim != 4 or a2_leave_out.shape[0] < 2 or \
            a2_leave_out.shape[1:] != a2.shape:
        raise ValueError(f"a2_leave_out must have shape (G >= 2, {a2.shape}), got "
                         f"{a2_leave_out.shape}")
    a2 = check_a2(a2, "a2")
    times = real_array(t, "t")
    if a2.ndim != 3 or times.shape != (a2.shape[0],) or a2.shape[0] < 2:
        raise ValueError(f"t must have one time per frame of a2 (frames >= 2, 3, 3); got t "
                         f"{times.shape}, a2 {a2.shape}")
    if not (np.isfinite(rtol) and 0.0 < rtol <= 1e-2):
        raise ValueError(f"rtol must lie in (0, 1e-2], got {rtol}")
    target = _components(a2).ravel()

    def curve(theta: NDArray[np.float64]) -> NDArray[np.float64]:
        params = dict(zip(names, (float(x) for x in theta), strict=True))
        return integrate(model, a2[0], t, kappa, lam, closure, rtol=rtol, atol=rtol * 1e-2,
                         method="RK45", **params)

    def residual(theta: NDArray[np.float64]) -> NDArray[np.float64]:
        return _components(curve(theta)).ravel() - target

    lo, hi = zip(*(BOUNDS[n] for n in names), strict=True)
    sol = least_squares(residual, [START[n] for n in names], bounds=(lo, hi),
                        diff_step=1e-3, x_scale="jac")
    J = sol.jac
    JtJ_inv = np.linalg.pinv(J.T @ J)
    shifts = np.array([JtJ_inv @ J.T @ (_components(ag).ravel() - target)
                       for ag in a2_leave_out])
    G = shifts.shape[0]
    se = np.sqrt((G - 1) / G * np.sum((shifts - shifts.mean(axis=0))**2, axis=0))
    fitted = curve(sol.x)
    rms = float(np.sqrt(np.mean((_components(fitted) - _components(a2))**2)))
    return ModelFit(model=model, names=names, values=np.asarray(sol.x), errors=se,
                    a2=fitted, rms=rms)
