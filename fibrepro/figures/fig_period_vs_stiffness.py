"""A figure the thesis lacks: the orbit period of a fibre against its stiffness.

Chapter One of the thesis says the period of a flexible fibre is inversely proportional
to its stiffness; Sec. 4.3 says the period falls as the fibre becomes more flexible,
i.e. rises with stiffness. The two cannot both hold. This figure measures the period of
the end-to-end vector over the first orbit (before any orbit drift) for E/(eta gamma_dot)
from 1e2 to 1e6 and three aspect ratios, and marks the two rigid limits (Eq. 2.10 with
Eq. 2.8's cylinder, and the chain's own, see :mod:`fibrepro.rodchain.rigid_limit`) and the
stiffness at which Eq. 3.1 puts the onset of buckling for each aspect ratio.

The period is the time between the first two downward zero crossings of the end-to-end
vector's p1 (linear interpolation between saved frames). A run that has not crossed twice
within its span has no measured period (NaN, said so on the page).

Integrators: the thesis variant (and the corrected one with
``rod_chain.corrected_integrator.method: scheme``) runs the explicit scheme at
:func:`step_size`, halved on instability; the corrected variant by default runs the
adaptive integrator of ``rod_chain.corrected_integrator``
(:func:`fibrepro.figures.single_fibre.integrator`), which has no step to choose: its ``dt``
entry is NaN and its frames are every ``save_interval`` exactly.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from typing import Any

import numpy as np
import xarray as xr

import fibrepro.figures.common as fc
import fibrepro.figures.style as st
from fibrepro.buckling import MIN_STIFFNESS_RATIO, critical_stiffness
from fibrepro.figures.common import Finding, Measured, Quantity, log_grid
from fibrepro.figures.single_fibre import (
    downward_crossings,
    integrator,
    integrator_settings,
    simulate_variant,
)
from fibrepro.jeffery import effective_aspect_ratio, jeffery_period
from fibrepro.provenance import figure_attrs
from fibrepro.rodchain import RodChainParameters, RodChainUnstable, simulate
from fibrepro.rodchain.rigid_limit import chain_period
from fibrepro.rodchain.solver import SCHEME

NAME = "fig_period_vs_stiffness"
SECTIONS = ("rod_chain", NAME)
TITLE = "orbit period of the end-to-end vector against fibre stiffness"

#: stiffness at which the thesis scheme's dt = 1e-3 is known to be stable (Sec. 3.1)
DT_REFERENCE_STIFFNESS = 2.0e5
#: how many times dt is halved when a run goes unstable before the point is given up
MAX_HALVINGS = 3
#: relative accuracy of a measured period (frames every save_interval, dt error, Re
#: inertia: measured ~4e-5 in the rigid limit); smaller changes are not trends
PERIOD_RESOLUTION = 1e-4
#: a period departs from the rigid chain's when it differs by more than this fraction: a
#: hundred times PERIOD_RESOLUTION, so that no change this large is measurement noise,
#: and the fraction within which a number counts as converged
#: (common.CONVERGED_FRACTION). Eq. 3.1 predicts a sharp threshold and the period
#: changes smoothly, so where the first departing point lies depends on this bar: moved,
#: it can shift by a step of the stiffness grid (a stated choice)
DEPARTURE = 0.01
#: a point "moves with the step" when its period at half the step (explicit scheme) or at
#: a tenth of the tolerances (adaptive integrator) differs by more than this fraction: the
#: DEPARTURE the Eq. 3.1 verdict reads, so a marked point cannot carry that verdict
STEP_MOVE = DEPARTURE
#: the adaptive integrator's tolerances are divided by this for the refinement check
TOL_REFINE = 10.0


def step_size(dt: float, stiffness: float) -> float:
    """The configured ``dt``, shrunk as ``sqrt(2e5 / stiffness)`` for stiffer fibres.

    The explicit scheme's stable step falls with stiffness (measured for Nr = 30:
    1e-3 at 2e5, 5e-4 at 2e6); the square-root rule stays inside those limits.
    """
    return min(dt, dt * np.sqrt(DT_REFERENCE_STIFFNESS / stiffness))


def first_orbit_period(params: RodChainParameters, p0: np.ndarray,
                       config: Mapping[str, Any] | None = None) -> tuple[float, float]:
    """Period of the first orbit and the step size used (halved on instability).

    With ``config``, the variant's integrator of ``config`` (:func:`integrator`); an
    adaptive one has no step (NaN) and is not retried. Without, the explicit scheme.
    """
    if config is not None and integrator(config, params.variant).method != SCHEME:
        try:
            ds = simulate_variant(config, params, p0)
        except RodChainUnstable:
            return float("nan"), float("nan")
        return _period(ds), float("nan")
    for _ in range(MAX_HALVINGS + 1):
        try:
            ds = simulate(params, p0)
            break
        except RodChainUnstable:
            params = dataclasses.replace(params, dt=params.dt / 2,
                                         save_every=params.save_every * 2)
    else:
        return float("nan"), params.dt
    return _period(ds), params.dt


def refined_period(params: RodChainParameters, p0: np.ndarray, dt_used: float,
                   config: Mapping[str, Any]) -> float:
    """The first-orbit period again at half the step ``dt_used`` (explicit scheme) or at
    the variant's tolerances divided by :data:`TOL_REFINE` (adaptive): the convergence
    check of one point. NaN where the refined run is unstable or has no period."""
    if integrator(config, params.variant).method == SCHEME:
        half = dataclasses.replace(params, dt=dt_used / 2,
                                   save_every=max(1, round(params.save_every * params.dt
                                                           / (dt_used / 2))))
        try:
            return _period(simulate(half, p0))
        except RodChainUnstable:
            return float("nan")
    chain = dict(config["rod_chain"])
    how = dict(chain["corrected_integrator"])
    how["rtol"], how["atol"] = (float(how[k]) / TOL_REFINE for k in ("rtol", "atol"))
    tighter = {**config, "rod_chain": {**chain, "corrected_integrator": how}}
    try:
        return _period(simulate_variant(tighter, params, p0))
    except RodChainUnstable:
        return float("nan")


def _period(ds: xr.Dataset) -> float:
    crossings = downward_crossings(ds["time"].values, ds["p_end_to_end"].values[:, 0])
    return float(crossings[1] - crossings[0]) if crossings.size >= 2 else float("nan")


def compute(config: Mapping[str, Any]) -> xr.Dataset:
    """Simulate every (variant, aspect ratio, stiffness) and measure the first period."""
    chain = config["rod_chain"]
    section = config[NAME]
    variants = list(chain["variants"])
    rods = np.array(section["Nr"], dtype=int)
    N = int(chain["N"])
    ars = N * rods
    stiffness = log_grid(section["stiffness"])
    p0 = np.asarray(section["p0"], dtype=float)
    p0 = p0 / np.linalg.norm(p0)
    period = np.full((len(variants), ars.size, stiffness.size), np.nan)
    dt_used = np.full_like(period, np.nan)
    refined = np.full_like(period, np.nan)
    for iv, variant in enumerate(variants):
        for ia, Nr in enumerate(rods):
            t_end = float(section["periods"]) * chain_period(Nr)
            for ie, E in enumerate(stiffness):
                dt = (step_size(float(chain["dt"]), E)
                      if integrator(config, variant).method == SCHEME
                      else float(chain["dt"]))  # adaptive: dt only places the frames
                params = RodChainParameters(
                    Nr=int(Nr), N=N, Re=float(chain["Re"]), stiffness=float(E),
                    nu=float(chain["nu"]), dt=dt, t_end=t_end,
                    save_every=max(1, round(float(section["save_interval"]) / dt)),
                    variant=variant)
                period[iv, ia, ie], dt_used[iv, ia, ie] = first_orbit_period(params, p0,
                                                                             config)
                if np.isfinite(period[iv, ia, ie]):
                    refined[iv, ia, ie] = refined_period(params, p0, dt_used[iv, ia, ie],
                                                         config)
    ae = effective_aspect_ratio(ars.astype(float))
    onset = np.where(ars >= 4, critical_stiffness(np.maximum(ars, 4.0)), np.nan)
    dims = ("variant", "aspect_ratio", "stiffness")
    return xr.Dataset(
        {
            "period": (dims, period, {"long_name": "period of the first orbit of the "
                                      "end-to-end vector", "units": "1/gamma_dot"}),
            "dt": (dims, dt_used, {"long_name": "time step used by the explicit scheme (NaN: "
                                   "an adaptive integrator)", "units": "1/gamma_dot"}),
            "period_refined": (dims, refined, {
                "long_name": "the same period at half the step (explicit scheme) or a tenth "
                             "of the tolerances (adaptive integrator)",
                "units": "1/gamma_dot"}),
            "period_jeffery_eq_2_10": ("aspect_ratio", jeffery_period(ae), {
                "long_name": "Eq. 2.10 at Eq. 2.8's ae = 1.24 ar / sqrt(ln ar)",
                "units": "1/gamma_dot"}),
            "period_rigid_chain": ("aspect_ratio", chain_period(rods), {
                "long_name": "rigid chain's own period (lambda = 1 - 1/Nr^2)",
                "units": "1/gamma_dot"}),
            "buckling_stiffness": ("aspect_ratio", onset, {
                "long_name": "E/(eta gamma_dot) at which ar is the critical buckle aspect "
                             "ratio of Eq. 3.1", "units": "1"}),
        },
        coords={
            "variant": ("variant", variants, {"long_name": "rod-chain model variant",
                                              "units": "1"}),
            "aspect_ratio": ("aspect_ratio", ars, {"long_name": "aspect ratio ar = N Nr",
                                                   "units": "1"}),
            "Nr": ("aspect_ratio", rods, {"long_name": "rods per fibre", "units": "1"}),
            "stiffness": ("stiffness", stiffness, {"long_name": "E / (eta gamma_dot)",
                                                   "units": "1"}),
        },
        attrs={
            **figure_attrs(f"{TITLE} (not in the thesis)", config, SECTIONS,
                           **integrator_settings(config),
                           dt_rule="explicit scheme: min(dt, dt sqrt(2e5 / stiffness)), "
                                   "halved on instability up to 3 times",
                           minimum_buckling_stiffness=MIN_STIFFNESS_RATIO,
                           refinement=f"half the step (scheme) or tolerances / "
                                      f"{TOL_REFINE:g} (adaptive); a point moves when "
                                      f"its period changes by more than {STEP_MOVE:g}"),
        },
    )


def render(ds: xr.Dataset, paths: list[str]) -> None:
    """Period against stiffness, one colour per aspect ratio, the variants in their line
    style and marker (thesis: large open circles, so that the corrected points on them
    stay visible); a NaN period leaves a gap only at its own point."""
    markers = {"thesis": {"marker": "o", "ms": 7, "mfc": "none"},
               "corrected": {"marker": "s", "ms": 3.5}}
    E = ds["stiffness"].values
    with st.rc():
        fig, axes = st.figure(1, 1, height=5.2)
        ax = axes[0, 0]
        for ia, ar in enumerate(ds["aspect_ratio"].values):
            colour = st.series(ia)
            ax.plot([], [], color=colour, lw=3, label=f"$a_r = {ar}$")
            for iv, variant in enumerate(ds["variant"].values):
                T = ds["period"].values[iv, ia]
                ok = np.isfinite(T)
                ax.plot(E[ok], T[ok], color=colour, ls=st.variant(str(variant))["ls"], lw=1.0,
                        **markers.get(str(variant), {"marker": "x"}))
                moves = step_moves(ds)[iv, ia] & ok
                ax.plot(E[moves], T[moves], "o", mfc="none", mec="k", ms=11, mew=1.0,
                        label="moves under refinement")
            ax.axhline(float(ds["period_rigid_chain"][ia]), color=colour, lw=0.8, ls=":")
            ax.axhline(float(ds["period_jeffery_eq_2_10"][ia]), color=colour, lw=0.8, ls="-.")
            onset = float(ds["buckling_stiffness"][ia])
            if np.isfinite(onset):
                ax.axvline(onset, color=colour, lw=0.8, alpha=0.6)
        for variant in ds["variant"].values:
            ax.plot([], [], color="k", ls=st.variant(str(variant))["ls"],
                    **markers.get(str(variant), {"marker": "x"}), label=f"{variant} variant")
        ax.set_xscale("log")
        ax.set_xlabel(st.STIFFNESS)
        ax.set_ylabel(r"period of the first orbit $[\dot\gamma^{-1}]$")
        st.legend_below(fig, ncol=3)
        fig.suptitle(f"Not in the thesis: {TITLE}\ndotted: rigid chain; dash-dot: Eq. 2.10 "
                     "with Eq. 2.8; vertical: Eq. 3.1 buckling onset;\ncircled: period moves "
                     f"by > {STEP_MOVE:.0%} at half the step (or tolerances / 10)")
        st.save(fig, paths)


def step_moves(ds: xr.Dataset) -> np.ndarray:
    """Per (variant, aspect ratio, stiffness): the period changes by more than
    :data:`STEP_MOVE` under refinement, or the refined run has none where the first had
    one (a point without a period is not marked)."""
    T, R = ds["period"].values, ds["period_refined"].values
    with np.errstate(invalid="ignore"):
        return np.isfinite(T) & ~(np.abs(R / T - 1) <= STEP_MOVE)


def _trends(ds: xr.Dataset, periods: np.ndarray, iv: int) -> tuple[Quantity, ...]:
    """One variant's smallest and largest relative change of ``periods`` from one
    stiffness to the next stiffer one over every aspect ratio, and the onset gap of
    :func:`measure` (each NaN where there is nothing to measure)."""
    E = ds["stiffness"].values
    step = float(np.log10(E[1] / E[0]))
    changes, gaps = [], []
    for ia in range(ds.sizes["aspect_ratio"]):
        T = periods[iv, ia]
        ok = np.isfinite(T)
        changes += list(np.diff(T[ok]) / T[ok][1:])
        departed = np.abs(T / float(ds["period_rigid_chain"][ia]) - 1) > DEPARTURE
        onset = float(ds["buckling_stiffness"][ia])
        x = (np.log10(float(E[departed].max()) / onset) if departed.any()
             else float("nan"))
        gaps.append(float(np.max([x, -step - x])))  # NaN: no point departs
    return fc.smallest(changes), fc.largest(changes), fc.largest(gaps)


def refinement_ratio(ds: xr.Dataset, iv: int) -> float:
    """How much finer the refined runs of variant ``iv`` are: 2 (half the step) for the
    explicit scheme (a finite ``dt``), :data:`TOL_REFINE` for the adaptive integrator."""
    return 2.0 if np.isfinite(ds["dt"].values[iv]).any() else TOL_REFINE


def measure(ds: xr.Dataset) -> Measured:
    """Per variant over every aspect ratio: the smallest and largest relative change of
    the period from one stiffness to the next stiffer one, and how far (in decades, 0
    inside) the stiffest point that departs from the rigid chain's period lies outside
    the grid step below Eq. 3.1's onset, each with its numerical error from the same
    number measured on the refined periods (:func:`fibrepro.figures.common.refined`,
    first order in the step or tolerance); the measured points, and how many points move
    under refinement (:func:`step_moves`)."""
    moves = step_moves(ds)
    out: Measured = {}
    for iv, variant in enumerate(fc.variant_names(ds)):
        out[f"{variant}/moved"] = Quantity(float(moves[iv].sum()))
        ratio = refinement_ratio(ds, iv)
        base = _trends(ds, ds["period"].values, iv)
        finer = _trends(ds, ds["period_refined"].values, iv)
        for key, q, f in zip(("smallest_change", "largest_change", "onset_gap"), base,
                             finer, strict=True):
            out[f"{variant}/{key}"] = fc.refined(q.value, f.value, ratio)
        out[f"{variant}/points"] = Quantity(float(np.isfinite(ds["period"].values[iv]).sum()))
    out["grid_points"] = Quantity(float(ds["period"].isel(variant=0).size))
    return out


def judge(m: Measured) -> list[Finding]:
    """Which of the thesis's two statements about period and stiffness holds, and
    whether Eq. 3.1 marks where the period departs from the rigid chain's."""
    out = []
    for v, q in fc.by_variant(m).items():
        points = (f"periods measured at {q['points'].value:.0f} of "
                  f"{m['grid_points'].value:.0f} grid points; {q['moved'].value:.0f} move by "
                  f"more than {STEP_MOVE:.0%} under refinement")
        claims = [  # (claim, estimate, verdict, criterion, resolution of the estimate)
            ("The period falls as the fibre becomes more flexible (Sec. 4.3, Fig. 4.3).",
             "smallest_change", fc.above(q["smallest_change"], -PERIOD_RESOLUTION),
             f"the smallest relative change of the period from one stiffness to the next "
             f"stiffer one, over every aspect ratio, above -{PERIOD_RESOLUTION:g} (the "
             "measurement resolution)", PERIOD_RESOLUTION),
            ("The period is inversely proportional to the fibre stiffness (Chapter One).",
             "largest_change", fc.below(q["largest_change"], 0.0),
             "the period decreases as the stiffness increases: the largest relative change "
             "from one stiffness to the next stiffer one below 0", PERIOD_RESOLUTION),
            ("Eq. 3.1 (Sec. 3.2) marks the stiffness below which a fibre of a given aspect "
             "ratio stops behaving as rigid.", "onset_gap", fc.below(q["onset_gap"], 0.0),
             f"the stiffest grid point whose period differs from the rigid chain's by more "
             f"than {DEPARTURE:.0%} lies within one grid step below the Eq. 3.1 onset: its "
             "distance outside that step, in decades, over the aspect ratios, below 0", 0.0)]
        out += [Finding(claim=claim, variant=v, verdict=verdict, estimate=q[key],
                        criterion=criterion, measured=points,
                        converged=fc.converged_from(q[key], resolution))
                for claim, key, verdict, criterion, resolution in claims]
    return out


def refinement(ds: xr.Dataset) -> str:
    """The page's sentence on the points that move under refinement, per variant, the
    largest moves first (at most three), every number from the artifact."""
    moves = step_moves(ds)
    T, R = ds["period"].values, ds["period_refined"].values
    parts = []
    for iv, variant in enumerate(fc.variant_names(ds)):
        where = np.argwhere(moves[iv])
        how = "half the step" if refinement_ratio(ds, iv) == 2.0 else (
            f"a {TOL_REFINE:g}th of the tolerances")
        if not where.size:
            parts.append(f"{variant} variant: no period moves by more than {STEP_MOVE:.0%} "
                         f"at {how}")
            continue
        with np.errstate(invalid="ignore"):
            size = [abs(R[iv, ia, ie] / T[iv, ia, ie] - 1) if np.isfinite(R[iv, ia, ie])
                    else np.inf for ia, ie in where]
        shown = [where[k] for k in np.argsort(size)[::-1][:3]]
        listed = ", ".join(
            (f"{R[iv, ia, ie]:.1f} instead of {T[iv, ia, ie]:.1f}"
             if np.isfinite(R[iv, ia, ie]) else f"none instead of {T[iv, ia, ie]:.1f}")
            + f" (a_r = {int(ds.aspect_ratio[ia])}, E/(eta gamma_dot) = "
              f"{float(ds.stiffness[ie]):.3g})" for ia, ie in shown)
        parts.append(f"{variant} variant: {where.shape[0]} of {T[iv].size} periods move by "
                     f"more than {STEP_MOVE:.0%} at {how}, the most {listed}")
    return "Under refinement: " + "; ".join(parts) + ".\n"


SNIPPETS = {"refinement": refinement}
