"""Ensemble averages with Monte Carlo standard errors: a_ij, waviness, the part's stiffness.

Input: a merged ensemble (:func:`fibrepro.ensemble.merge.merge_shards`), dimensions
``fibre``, ``time``. A mirror-paired ensemble (``attrs["paired"]``) has its pairs at
positions ``k`` and ``k + n/2`` along ``fibre``, and its standard errors come from the
``n/2`` pair means (the pairs, not the fibres, are independent).

* :func:`orientation_moments`: ``a_ij`` (Eq. 3.3) and ``a_ijkl`` of the end-to-end vectors
  at every frame, with the standard error of ``a_ij`` (central limit theorem,
  Sec. 4.4.2.3).
* :func:`waviness_mean`: the ensemble's mean ``A/L`` (Fig. 4.12) and its standard error.
* :func:`part_stiffness`: the sample-mean stiffness of Eq. 4.12 of straight-fibre
  (Tandon-Weng) and wavy-fibre (Hsiao-Daniel) aggregates, oriented by ``Q(theta, phi,
  beta)`` of Eq. 4.7 from each fibre's end-to-end vector and plane of the wave, and its
  engineering constants ``E11, E22, nu12`` (Fig. 4.11). These are non-linear functions of
  the mean stiffness, so their standard errors are delete-one-group jackknife estimates
  over ``G`` groups of whole pairs: with ``theta_g`` the constant of the mean without group
  ``g``, ``SE^2 = (G - 1)/G sum_g (theta_g - mean_g theta_g)^2``.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import xarray as xr
from numpy.typing import NDArray

from fibrepro.micromechanics import (
    Constituents,
    tandon_weng_constants,
    transversely_isotropic_compliance,
    transversely_isotropic_stiffness,
    wavy_stiffness,
)
from fibrepro.micromechanics.averaging import (
    advani_tucker_stiffness,
    engineering_constants,
    sample_mean_stiffness,
)
from fibrepro.micromechanics.hsiao_daniel import (
    WavinessIntegrals,
    wavy_stiffness_from_integrals,
)
from fibrepro.orientation import orientation_tensor2, orientation_tensor4, standard_error2
from fibrepro.shapes import angles_from_direction, rotation_matrix

__all__ = ["CONSTANTS", "group_indices", "jackknife_se", "orientation_moments",
           "part_stiffness", "waviness_mean"]

#: the engineering constants of Fig. 4.11
CONSTANTS = ("E11", "E22", "nu12")


def _directions(ds: xr.Dataset) -> NDArray[np.float64]:
    """End-to-end vectors as (time, fibre, 3)."""
    return ds.p_end_to_end.transpose("time", "fibre", "xyz").values


def orientation_moments(ds: xr.Dataset) -> dict[str, NDArray[np.float64]]:
    """``a2`` (time, 3, 3), its standard error, and ``a4`` (time, 3, 3, 3, 3)."""
    p, paired = _directions(ds), bool(ds.attrs["paired"])
    return {"a2": orientation_tensor2(p, paired=paired),
            "a2_se": standard_error2(p, paired=paired),
            "a4": orientation_tensor4(p, paired=paired)}


def _pair_units(x: NDArray[np.float64], paired: bool) -> NDArray[np.float64]:
    """Independent units along the last axis: pair means, or the fibres themselves."""
    if not paired:
        return x
    half = x.shape[-1] // 2
    return 0.5 * (x[..., :half] + x[..., half:])


def waviness_mean(ds: xr.Dataset) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Mean ``A/L`` over the fibres at every frame, and its standard error."""
    units = _pair_units(ds.A_over_L.transpose("time", "fibre").values, bool(ds.attrs["paired"]))
    return units.mean(axis=-1), units.std(axis=-1, ddof=1) / np.sqrt(units.shape[-1])


def group_indices(n_fibres: int, groups: int, paired: bool) -> NDArray[np.int64]:
    """Fibre positions of each jackknife group, shape (groups, n_fibres / groups).

    Groups hold whole pairs: with pairs, group ``g`` is units ``g u .. (g + 1) u - 1`` of the
    first half followed by their partners in the second half.
    """
    units = n_fibres // 2 if paired else n_fibres
    if groups < 2 or units % groups:
        raise ValueError(f"groups must be >= 2 and divide the {units} independent units, "
                         f"got {groups}")
    per = units // groups
    idx = np.arange(units).reshape(groups, per)
    return np.concatenate([idx, idx + units], axis=1) if paired else idx


def jackknife_se(theta: NDArray[np.float64]) -> NDArray[np.float64]:
    """Jackknife standard error from leave-one-group-out estimates (time, G)."""
    G = theta.shape[1]
    return np.sqrt((G - 1) / G * np.sum((theta - theta.mean(axis=1, keepdims=True))**2,
                                        axis=1))


def _leave_out(group_means: NDArray[np.float64]) -> tuple[Any, Any]:
    """Constants of the overall mean and of each leave-one-group-out mean.

    ``group_means``: (time, G, 6, 6), equal-sized groups.
    """
    G = group_means.shape[1]
    total = group_means.mean(axis=1)
    leave_out = (G * total[:, None] - group_means) / (G - 1)
    return engineering_constants(total), engineering_constants(leave_out)


def _jackknife(full: Any, partial: Any
               ) -> tuple[dict[str, NDArray[np.float64]], dict[str, NDArray[np.float64]]]:
    return ({c: getattr(full, c) for c in CONSTANTS},
            {c: jackknife_se(getattr(partial, c)) for c in CONSTANTS})


def part_stiffness(ds: xr.Dataset, materials: Mapping[str, float], aspect_ratio: float,
                   groups: int, wavy_from: str = "sine") -> dict[str, Any]:
    """Engineering constants of the part cured at each frame, straight and wavy fibres.

    Returns ``{"straight": (values, errors), "wavy": (values, errors), "difference_se":
    errors, "advani_tucker_gap": max |m - m_AT| / max |m|}`` where values and errors map
    ``E11, E22, nu12`` to arrays over time; ``difference_se`` is the jackknife standard
    error of straight minus wavy (the same fibres: much smaller than either error);
    ``wavy_leave_out`` maps each constant to its leave-one-group-out values (time, G), for
    the jackknife of a difference between two wavy models of the same fibres; the gap
    compares the straight-fibre sample mean with Eq. 2.118 at the same sample's ``a2``,
    ``a4`` (an identity). ``wavy_from``: ``"sine"`` (Eq. 4.9 at the sine fit's ``A/L``) or
    ``"tangent"`` (Eq. 4.8 with the integrals measured on the rod tangents, the
    ``tangent_I*`` variables of the ensemble).
    """
    if wavy_from not in ("sine", "tangent"):
        raise ValueError(f"wavy_from must be 'sine' or 'tangent', got {wavy_from!r}")
    paired = bool(ds.attrs["paired"])
    p = _directions(ds)                                    # (time, fibre, 3)
    a_over_l = ds.A_over_L.transpose("time", "fibre").values
    beta = ds.beta.transpose("time", "fibre").values
    theta, phi = angles_from_direction(p)
    Q = rotation_matrix(theta, phi, beta)                  # (time, fibre, 3, 3)
    lamina = tandon_weng_constants(Constituents(ar=aspect_ratio, **materials))
    S = transversely_isotropic_compliance(lamina)
    C_straight = transversely_isotropic_stiffness(lamina)
    idx = group_indices(p.shape[1], groups, paired)
    out: dict[str, Any] = {}
    Qg = Q[:, idx]                                         # (time, G, n_g, 3, 3)
    straight = sample_mean_stiffness(C_straight, Qg, paired=paired).mean
    if wavy_from == "sine":
        wavy_local = wavy_stiffness(S, a_over_l)           # (time, fibre, 6, 6)
    else:
        wavy_local = wavy_stiffness_from_integrals(S, WavinessIntegrals(**{
            k: ds[f"tangent_{k}"].transpose("time", "fibre").values
            for k in ("I1", "I3", "I5", "I6", "I8")}))
    wavy = sample_mean_stiffness(wavy_local[:, idx], Qg, paired=paired).mean
    s_full, s_part = _leave_out(straight)
    w_full, w_part = _leave_out(wavy)
    out["straight"] = _jackknife(s_full, s_part)
    out["wavy"] = _jackknife(w_full, w_part)
    out["difference_se"] = {c: jackknife_se(getattr(s_part, c) - getattr(w_part, c))
                            for c in CONSTANTS}
    out["wavy_leave_out"] = {c: getattr(w_part, c) for c in CONSTANTS}
    moments = orientation_moments(ds)
    m_at = advani_tucker_stiffness(C_straight, moments["a2"], moments["a4"])
    m = straight.mean(axis=1)
    out["advani_tucker_gap"] = float(np.max(np.abs(m - m_at)) / np.max(np.abs(m)))
    return out
