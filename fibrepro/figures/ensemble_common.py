"""Shared pieces of the ensemble figures (3.5, 4.5, 4.10-4.12): inputs, a_ij, Jeffery, peaks.

An ensemble figure module has, beside the contract of :mod:`fibrepro.figures`,
``ensembles_needed(config) -> [(variant, case), ...]`` (the merged ensembles it reads) and
``compute(config, ensembles)`` taking them as ``{(variant, case): Dataset}``.

Jeffery's fibres. For each ensemble the same initial directions are run through Jeffery's
exact solution (Eq. 2.8 integrated in closed form, :func:`fibrepro.jeffery.exact_orientation`),
with two shape factors: Eq. 2.8's cylinder equivalent ``ae`` of the aspect ratio (the
thesis's Jeffery curve) and the rod chain's own rigid limit ``lambda = 1 - 1/Nr^2``
(:mod:`fibrepro.rodchain.rigid_limit`). Same fibres, so the differences between the curves
are not sampling noise.

Periods of ``a_ij``. A fibre's ``a_ij`` contribution ``p_i p_j`` repeats every half
period of its orbit (``p`` and ``-p`` are one orientation), so for Jeffery's fibres, whose
period does not depend on the orbit, ``a_ij(t)`` has period ``T/2``. Between flips the
fibres lie near the flow axis (``a11`` near 1); a flip is a dip of ``a11``. The period of
an ensemble curve is the mean spacing of its flips, the minima of ``a11`` of prominence
above :data:`PEAK_PROMINENCE` standard errors (and :data:`PEAK_FLOOR`).
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from typing import Any

import numpy as np
import xarray as xr
from numpy.typing import NDArray

import fibrepro.figures.common as fc
import fibrepro.figures.style as st
import fibrepro.provenance as provenance
from fibrepro.ensemble.design import case_id
from fibrepro.ensemble.statistics import orientation_moments
from fibrepro.flow import simple_shear_gradient
from fibrepro.jeffery import effective_aspect_ratio, exact_orientation, orbit_constant, shape_factor
from fibrepro.rodchain.rigid_limit import chain_effective_aspect_ratio, chain_shape_factor

#: components of a_ij plotted and stored (i <= j)
COMPONENTS = ("11", "22", "33", "12", "13", "23")
#: a peak of a11 counts when its prominence exceeds this many standard errors: sampling
#: noise alone makes such a dip with a one-sided normal probability of about 0.1 %, so
#: that over a run's few hundred frames noise does not pass for a flip
PEAK_PROMINENCE = 3.0
#: smallest prominence of a peak in absolute terms, for the Jeffery curves, which have
#: no sampling error: a hundredth of a11's range, the size of the rod chains' standard
#: errors, so that both are held to a comparable bar
PEAK_FLOOR = 0.01
#: the orbit drift is read over the last DRIFT_WINDOW flow units: a third of the default
#: span and about one Jeffery period of Eq. 2.8's cylinder at the thesis's aspect ratio
#: 30, so that the late median is not carried by one fold's jump of the orbit angle and
#: still reads the late state
DRIFT_WINDOW = 100.0


def needed(config: Mapping[str, Any], stiffnesses: list[float]) -> list[tuple[str, str]]:
    """(variant, case) pairs for these stiffnesses and every configured variant."""
    return [(v, case_id(s)) for s in stiffnesses for v in fc.variants(config)]


#: the merged ensembles an ensemble figure reads, by ``(variant, case)``
Ensembles = Mapping[tuple[str, str], xr.Dataset]
#: the sections a figure of the processed part reads (Figs. 4.10, 4.12)
PART_SECTIONS = ("rod_chain", "ensembles", "processed_part")


def part_case(config: Mapping[str, Any]) -> str:
    """The case label of the processed part's stiffness (``processed_part.stiffness``)."""
    return case_id(float(config["processed_part"]["stiffness"]))


def part_needed(config: Mapping[str, Any]) -> list[tuple[str, str]]:
    """The processed part's ensembles, one per configured variant (Figs. 4.10-4.12)."""
    return needed(config, [float(config["processed_part"]["stiffness"])])


def sample_attrs(config: Mapping[str, Any]) -> dict[str, int]:
    """The sample behind an ensemble figure: rods per fibre, fibres, seed (``ensembles``)."""
    ensembles = config["ensembles"]
    return {"Nr": int(ensembles["Nr"]), "n_sample": int(ensembles["n_fibres"]),
            "seed": int(ensembles["seed"])}


def figure_attrs(title: str, config: Mapping[str, Any], sections: tuple[str, ...],
                 ensembles: Ensembles, **settings: Any) -> dict[str, str]:
    """:func:`fibrepro.provenance.figure_attrs` of an ensemble figure: its ``title``, its
    declared ``sections`` of ``config``, the ensembles' settings and any further
    ``settings``."""
    return provenance.figure_attrs(title, config, sections, **ensemble_settings(ensembles),
                                   **settings)


def ensemble_settings(ensembles: Ensembles) -> dict[str, Any]:
    """The integrator settings of each ensemble read, for the provenance."""
    return {f"{v}_{c}": ds.attrs["numerical_settings"] for (v, c), ds in ensembles.items()}


def component(a: NDArray[np.float64]) -> NDArray[np.float64]:
    """(..., 3, 3) -> (..., 6) in the order of :data:`COMPONENTS`."""
    idx = [(int(c[0]) - 1, int(c[1]) - 1) for c in COMPONENTS]
    return np.stack([a[..., i, j] for i, j in idx], axis=-1)


def jeffery_models(Nr: int, N: int) -> dict[str, float]:
    """Shape factors of the two Jeffery references: Eq. 2.8's ``ae`` and the chain's."""
    return {"eq_2_8": float(shape_factor(effective_aspect_ratio(N * Nr))),
            "chain": float(chain_shape_factor(Nr))}


def orbit_angle(p: NDArray[np.float64], Nr: int) -> NDArray[np.float64]:
    """``psi = arctan C`` (Eq. 2.9, the chain's ``ae``) of unit vectors (..., 3), in [0, pi/2].

    ``psi = 0``: along the vorticity axis (``C = 0``); ``pi/2``: in the shear plane
    (``C = infinity``). Jeffery's fibres keep their ``psi``.
    """
    return np.arctan(orbit_constant(p, float(chain_effective_aspect_ratio(Nr))))


#: a drift counts when the mean orbit-angle change exceeds this (radians) and 3 SE. A
#: stated choice, not a thesis number: about 6 degrees, a fifteenth of the orbit angle's
#: range 0 to pi/2, well above the rigid ensemble's drift (Fig. 4.5, which Jeffery says
#: is none); the same change a factor 2 in C makes for C between 0.1 and 5
DRIFT_MIN = 0.1


def bends(ds: xr.Dataset, stiffness: float) -> float:
    """:func:`fibrepro.figures.common.bends` for an ensemble's fibres (aspect ratio
    ``N Nr`` from the artifact's configuration) at ``stiffness``."""
    config = json.loads(ds.attrs["config"])
    return fc.bends(stiffness, int(config["rod_chain"]["N"]) * int(config["ensembles"]["Nr"]))


def late_mean(t: NDArray[np.float64], x: NDArray[np.float64], se: NDArray[np.float64]
              ) -> fc.Quantity:
    """The mean of ``x`` over the last :data:`DRIFT_WINDOW` flow units, with the mean of
    its standard errors there as its own: the standard deviation of a mean of correlated
    frames is at most the mean of their standard deviations (triangle inequality)."""
    start = t[-1] - DRIFT_WINDOW
    return fc.Quantity(window_mean(t, x, start), window_mean(t, se, start))


def drift_verdict(drift: fc.Quantity, toward: str) -> fc.Verdict:
    """Does the mean orbit drift (:func:`orbit_drift`, with its SE) go ``toward``
    ``"C = infinity"`` (its interval above :data:`DRIFT_MIN`) or ``"C = 0"`` (below
    -DRIFT_MIN)?"""
    if toward == "C = infinity":
        return fc.above(drift, DRIFT_MIN)
    return fc.below(drift, -DRIFT_MIN)


#: the criterion of :func:`drift_verdict`, in words
DRIFT_CRITERION = ("per fibre the median of arctan C (Eq. 2.9, the chain's ae) over the last "
                   f"{DRIFT_WINDOW:g} flow units minus its initial value; its mean over the "
                   f"fibres beyond +-{DRIFT_MIN:g} rad: positive is C = infinity, negative "
                   "C = 0")


def drift_direction(mean: float, se: float) -> str:
    """``"C = infinity"``, ``"C = 0"`` or ``"none"`` from an :func:`orbit_drift` result."""
    if mean > DRIFT_MIN and mean > 3 * se:
        return "C = infinity"
    if mean < -DRIFT_MIN and mean < -3 * se:
        return "C = 0"
    return "none"


def orbit_drift(t: NDArray[np.float64], p: NDArray[np.float64], Nr: int, paired: bool
                ) -> tuple[float, float]:
    """Mean over the fibres of the drift of their orbit angle, and its standard error.

    Per fibre: the median of ``psi`` over the last :data:`DRIFT_WINDOW` flow units minus
    its initial value (``p``: time x fibre x 3). A fibre's ``C`` wobbles within an orbit
    and jumps when it folds; the median over a window longer than an orbit is its trend.
    Positive: toward ``C = infinity`` (the shear plane); negative: toward ``C = 0``.
    ``C`` is even in ``p2``, so mirror pairs have equal drifts: the error counts pairs.
    """
    psi = orbit_angle(p, Nr)
    late = np.median(psi[t >= t[-1] - DRIFT_WINDOW], axis=0) - psi[0]
    units = late[: late.size // 2] if paired else late
    return float(units.mean()), float(units.std(ddof=1) / np.sqrt(units.size))


def orientation_block(ensembles: Ensembles, cases: list[str],
                      variants: list[str], config: Mapping[str, Any]) -> xr.Dataset:
    """``a_ij`` with standard errors for every (case, variant), and Jeffery's for each case.

    Variables ``a`` (case, variant, time, component), ``a_se`` (same), ``a_jeffery``
    (case, jeffery, time, component: the whole sample), ``a_jeffery_same_fibres`` (case,
    variant, jeffery, ...: the fibres that variant ran, where it ran a subsample),
    ``orbit_drift``; ``n_fibres`` (case, variant).
    """
    first = ensembles[(variants[0], cases[0])]
    t = first.time.values
    Nr, N = int(config["ensembles"]["Nr"]), int(config["rod_chain"]["N"])
    models = jeffery_models(Nr, N)
    a = np.full((len(cases), len(variants), t.size, 6), np.nan)
    se = np.full_like(a, np.nan)
    aj = np.empty((len(cases), len(models), t.size, 6))
    drift = np.full((len(cases), len(variants), 2), np.nan)
    aj_same = np.empty((len(cases), len(variants), len(models), t.size, 6))
    drift_j = np.empty((len(cases), len(models), 2))
    n_fib = np.zeros((len(cases), len(variants)), dtype=np.int64)
    for i, case in enumerate(cases):
        # Jeffery's fibres of the whole sample are those of the variant that ran the most
        largest = max(range(len(variants)),
                      key=lambda j: ensembles[(variants[j], case)].sizes["fibre"])
        for j, v in enumerate(variants):
            ds = ensembles[(v, case)]
            m = orientation_moments(ds)
            a[i, j], se[i, j] = component(m["a2"]), component(m["a2_se"])
            n_fib[i, j] = ds.sizes["fibre"]
            p = ds.p_end_to_end.transpose("time", "fibre", "xyz").values
            drift[i, j] = orbit_drift(t, p, Nr, bool(ds.attrs["paired"]))
            for k, lam in enumerate(models.values()):
                pj = exact_orientation(ds.p0.values, t, simple_shear_gradient(1.0), lam)
                aj_same[i, j, k] = component(np.einsum("tni,tnj->tij", pj, pj) / pj.shape[1])
                if j == largest:
                    drift_j[i, k] = orbit_drift(t, pj, Nr, bool(ds.attrs["paired"]))
        aj[i] = aj_same[i, largest]
    unit = {"units": "1"}
    return xr.Dataset(
        {"a": (("case", "variant", "time", "component"), a,
               {"long_name": "orientation tensor a_ij of the rod chains (Eq. 3.3)", **unit}),
         "a_se": (("case", "variant", "time", "component"), se,
                  {"long_name": "Monte Carlo standard error of a_ij", **unit}),
         "a_jeffery": (("case", "jeffery", "time", "component"), aj,
                       {"long_name": "a_ij of Jeffery's fibres from the same directions",
                        **unit}),
         "a_jeffery_same_fibres": (("case", "variant", "jeffery", "time", "component"),
                                   aj_same, {"long_name": "a_ij of Jeffery's fibres from the "
                                             "directions of the variant's own fibres", **unit}),
         "orbit_drift": (("case", "variant", "estimate"), drift,
                         {"long_name": "mean drift of the orbit angle arctan C (Eq. 2.9, the "
                                       "chain's ae) over the last window, and its standard "
                                       "error", "units": "rad"}),
         "orbit_drift_jeffery": (("case", "jeffery", "estimate"), drift_j,
                                 {"long_name": "the same for Jeffery's fibres (a control: "
                                               "their orbits do not drift with the chain's "
                                               "lambda)", "units": "rad"}),
         "n_fibres": (("case", "variant"), n_fib, {"long_name": "fibres averaged", **unit})},
        coords={"case": ("case", cases, {"long_name": "stiffness label", **unit}),
                "stiffness": ("case", [float(ensembles[(variants[0], c)].attrs["stiffness"])
                                       for c in cases],
                              {"long_name": "fibre stiffness E/(eta gamma_dot)", **unit}),
                "variant": ("variant", variants, fc.VARIANT),
                "jeffery": ("jeffery", list(models),
                            {"long_name": "Jeffery shape factor: eq_2_8 (cylinder ae of "
                                          "Eq. 2.8) or chain (1 - 1/Nr^2)", **unit}),
                "lambda": ("jeffery", list(models.values()),
                           {"long_name": "Jeffery shape factor", **unit}),
                "time": ("time", t, fc.TIME),
                "estimate": ("estimate", ["mean", "se"], {"long_name": "value, standard "
                                                          "error", **unit}),
                "component": ("component", list(COMPONENTS),
                              {"long_name": "tensor component ij", **unit})})


def peaks(x: NDArray[np.float64], se: NDArray[np.float64] | None = None) -> NDArray[np.int64]:
    """Indices of the maxima of ``x`` whose prominence exceeds the noise (module docstring)."""
    from scipy.signal import find_peaks  # not at the top: the Snakefile imports this

    floor = PEAK_FLOOR if se is None else max(PEAK_FLOOR, PEAK_PROMINENCE * float(np.max(se)))
    return find_peaks(x, prominence=floor)[0]


def flips(t: NDArray[np.float64], a11: NDArray[np.float64],
          se: NDArray[np.float64] | None = None) -> NDArray[np.float64]:
    """Times of the flips: significant minima of ``a11`` (fibres leaving the flow axis)."""
    return t[peaks(-a11, se)]


def flip_period(t: NDArray[np.float64], a11: NDArray[np.float64],
                se: NDArray[np.float64] | None = None, merge_within: float = 0.0) -> float:
    """Mean spacing of the flips, i.e. the period of ``a_ij`` (NaN with fewer than two).

    A flip less than ``merge_within`` after the previous one is the second dip of a double
    flip and does not start a new period.
    """
    times = flips(t, a11, se)
    starts = [x for k, x in enumerate(times) if k == 0 or x - times[k - 1] >= merge_within]
    return float(np.mean(np.diff(starts))) if len(starts) >= 2 else float("nan")


def window_mean(t: NDArray[np.float64], x: NDArray[np.float64], start: float) -> float:
    """Mean of ``x`` over ``t >= start``."""
    return float(np.mean(x[t >= start]))


def draw_components(ax: Any, t: NDArray[np.float64], a: NDArray[np.float64],
                    se: NDArray[np.float64], names: tuple[str, ...], *,
                    variant: str) -> None:
    """Curves of the chosen components (a colour each) with +-2 SE bands, in the line
    style of ``variant`` (``a``, ``se``: time x component)."""
    for k, name in enumerate(COMPONENTS):
        if name in names:
            st.variant_band(ax, t, a[:, k], se[:, k], variant, color=st.series(k),
                            label=st.component(name))


def draw_jeffery(ax: Any, t: NDArray[np.float64], a_jeffery: xr.DataArray,
                 names: tuple[str, ...]) -> None:
    """Both Jeffery references (``a_jeffery``: jeffery x time x component) of the chosen
    components as thin lines in the references' own style (:data:`style.JEFFERY`)."""
    for m in a_jeffery.jeffery.values:
        for k, name in enumerate(COMPONENTS):
            if name in names:
                ax.plot(t, a_jeffery.sel(jeffery=m).values[:, k],
                        **st.jeffery(str(m), with_label=k == 0), zorder=3)
