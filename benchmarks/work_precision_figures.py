"""Work-precision on what the figures read: orbit period, waviness, a_ij; not a test.

``work_precision.py`` and ``ensemble_integrators.py`` measure the error in the end-to-end
vector ``R/L = mean_i p_i`` only. The figures read other quantities, so this measures the
error against run time (medians of up to 3 repeats after compilation; a single run where
the first takes longer than ``--single-above`` seconds; the CSV says which) of:

1. **The single fibres of Figs. 4.3 and 4.4** (``fig_4_3`` of ``config/config.yaml``: its
   ``Nr``, stiffnesses, start ``p0``, ``t_end`` and save times; ``rod_chain``'s ``N``,
   ``Re``, ``nu``), compared at the figure's save times:

   * variant "corrected": the numba Radau IIA (:func:`fibrepro.rodchain.integrators.
     integrate`) at ``rtol = atol = 1e-3 .. 1e-8`` and the explicit scheme of Appendix A
     (:func:`fibrepro.rodchain.simulate`) at ``dt = 1e-2 .. 2.5e-4``, against Radau at
     ``rtol = atol = 1e-10``. The reference is cross-checked against the explicit scheme's
     Richardson limit over the whole window (first order: ``2 X(h/2) - X(h)`` from its two
     finest steps) and against RK4 at ``dt = 2.5e-4`` over the first 25 flow units;
   * variant "thesis" (the explicit scheme only: it has no ODE form) over the same steps,
     against its own ``dt -> 0`` limit, the Richardson extrapolation of its two finest
     steps (so the errors of those two rows are ``2 d`` and ``d``, ``d`` their difference:
     they are the reference's partners, marked in the CSV; the corrected variant's limit
     from the same pair of steps against its Radau reference shows how good such a limit
     is). For both variants the notes give the scheme's observed order from its three
     finest steps, ``log2`` of the ratio of successive differences (1 in the asymptotic
     range): a Richardson limit means nothing where it is far from 1, as where a flexible
     fibre's fold comes earlier or later with the step.

   Errors: (a) ``max_t |R/L - ref|`` (Euclidean); (b) the orbit period as Fig. 4.3 reports
   it, its "first full period" (:func:`fibrepro.figures.fig_4_3.drift`: the mean of the
   first full-period estimates from the zero crossings of p1 and p3 of the unit end-to-end
   vector), as ``|T - T_ref| / T_ref``, and the same for the mean of every full-period
   estimate in the window (``period_mean``, what the rigid fibre's finding quotes);
   (c) ``max_t |A/L - ref|`` of the waviness of Fig. 4.4 (:func:`fibrepro.shapes.waviness`,
   the sine fit of Eqs. 4.1-4.4; for the ODE from the rod directions with the chain's
   joints, :func:`fibrepro.ensemble.run.rod_centres`, as the ensembles do). The thesis
   variant's limit of a period is the extrapolation of the periods, that of ``R/L`` and
   ``A/L`` the pointwise extrapolation.

2. **A small ensemble** (``--fibres`` directions of the ensembles' seeded sample,
   :func:`fibrepro.ensemble.design.initial_directions`, and their mirror images, so a
   paired sample of ``2 --fibres`` as the ensembles are; ``ensembles.Nr``, save interval,
   ``E = 2e3, 1e4`` over ``--ensemble-t-end`` flow units, at most the ensembles' span):
   ``a_ij`` of the unit end-to-end vectors (:func:`fibrepro.orientation.orientation_tensor2`
   with ``paired=True``, what :func:`fibrepro.ensemble.statistics.orientation_moments`
   computes), error ``max_t max_ij |a_ij - ref|``:

   * corrected (its ``--fibres`` fibres simulated, the images appended, as the merge does):
     Radau at ``1e-3 .. 1e-6`` and the explicit scheme at ``dt = 1e-2 .. 1e-3``, against
     Radau at ``1e-8``;
   * thesis (every fibre of the paired sample simulated, as the ensembles do): its case's
     ``ensembles.cases[*].thesis_dt`` and ``dt = 1e-3`` against its run at ``dt = 2.5e-4``
     (first order: the error of a step ``h`` against ``h/4`` is 3/4 of the true one).

   Time: the whole ensemble (every simulated fibre, one after another), as one timed call.
   For scale, the Monte Carlo standard error of ``a_ij`` of a 1000-fibre ensemble
   (500 mirror pairs) is estimated from the reference run's pairs,
   ``standard_error2 * sqrt(pairs / 500)``.

Times are the integrator's call (``simulate`` with its xarray Dataset; ``integrate``),
not the post-processing. One thread (numba and OpenBLAS, set before numpy is imported).
A run that blows up (:class:`fibrepro.rodchain.RodChainUnstable`) is recorded with status
"unstable" and no errors. A period is left blank where the reference has no full period
in the window (``--quick``).

The speed-up at equal error, per case and error measure: the explicit scheme's time at
``dt = 1e-3`` over the time of the fastest Radau setting whose error is no larger (no
interpolation), for the corrected scheme (same physics, same reference) and the thesis
scheme (the thesis variant's only integrator, against its own limit). A Radau row at the
tolerances the figures use (``rod_chain.corrected_integrator`` for the single fibres where
the configuration has it, ``ensembles.corrected`` for the ensembles) says so in its note.

Writes ``work_precision_figures.csv`` (one row per run) and ``work_precision_figures.md``
(tables, references, speed-ups; machine and date) to ``--out`` (default
``benchmarks/results``; with ``--quick`` nothing unless ``--out`` is given). Usage:
``python -m benchmarks.work_precision_figures [--quick] [--out DIR]``. ``--quick`` (a smoke
run, its numbers are not the benchmark's): 20 flow units, 2 settings per method, 2 fibres.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse
import csv
import dataclasses
import datetime
import math
import time
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

import numba
import numpy as np
import xarray as xr
from numpy.typing import NDArray

import fibrepro.figures.fig_4_3 as fig_4_3
import fibrepro.figures.single_fibre as sf
from benchmarks import reference
from benchmarks.machine import cpu_model, report, timed
from fibrepro.config import load_config
from fibrepro.ensemble.design import EnsembleCase, case_for, initial_directions, simulated_fibres
from fibrepro.ensemble.run import rod_centres
from fibrepro.orientation import orientation_tensor2, standard_error2
from fibrepro.rodchain import RodChainParameters, RodChainUnstable, simulate
from fibrepro.rodchain.integrators import integrate
from fibrepro.rodchain.ode import Layout, end_to_end_ratio
from fibrepro.sampling import mirror_pairs
from fibrepro.shapes import end_to_end, waviness

ROOT = Path(__file__).resolve().parent.parent
CONFIG = ROOT / "config" / "config.yaml"

#: sweeps: full run, and --quick
SIZES: dict[str, dict[str, Any]] = {
    "full": {
        "radau": (1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8),
        "scheme_dt": (1e-2, 5e-3, 2e-3, 1e-3, 5e-4, 2.5e-4),
        "reference_tol": 1e-10,
        "rk4_check": (2.5e-4, 25.0),          # dt, window
        "single_t_end": None,                 # None: fig_4_3.t_end
        "ensemble_stiffness": (2e3, 1e4),
        "ensemble_fibres": 5,                 # drawn; the sample is twice as many
        "ensemble_t_end": 200.0,
        "ensemble_radau": (1e-3, 1e-4, 1e-5, 1e-6),
        "ensemble_scheme_dt": (1e-2, 5e-3, 2e-3, 1e-3),
        "ensemble_reference_tol": 1e-8,
        "ensemble_thesis_reference_dt": 2.5e-4,
    },
    "quick": {
        "radau": (1e-3, 1e-6),
        "scheme_dt": (1e-3, 5e-4),
        "reference_tol": 1e-9,
        "rk4_check": (1e-3, 5.0),
        "single_t_end": 20.0,
        "ensemble_stiffness": (2e3, 1e4),
        "ensemble_fibres": 2,
        "ensemble_t_end": 20.0,
        "ensemble_radau": (1e-3, 1e-5),
        "ensemble_scheme_dt": (2e-3, 1e-3),
        "ensemble_reference_tol": 1e-8,
        "ensemble_thesis_reference_dt": 5e-4,
    },
}
#: the explicit step the figures use (rod_chain.dt), the baseline of the speed-ups
BASELINE_DT = 1e-3
#: error measures of the CSV (single fibres, ensembles)
SINGLE_MEASURES = ("error_RL", "error_period", "error_period_mean", "error_waviness")
ENSEMBLE_MEASURES = ("error_aij",)
COLUMNS = ("case", "variant", "method", "parameter", "value", "status", "seconds", "repeats",
           "fibres", "error_RL", "error_period", "error_period_mean", "error_waviness",
           "error_aij", "note")
MEASURE_NAMES = {"error_RL": "R/L", "error_period": "first period (rel.)",
                 "error_period_mean": "mean period (rel.)", "error_waviness": "A/L",
                 "error_aij": "a_ij"}


# --------------------------------------------------------------------------- helpers
def with_step(params: RodChainParameters, dt: float, interval: float) -> RodChainParameters:
    """``params`` at step ``dt``, saving every ``interval`` (a whole number of steps)."""
    return dataclasses.replace(params, dt=dt, save_every=sf.steps_per_save(interval, dt))


def case_label(kind: str, E: float) -> str:
    return f"{kind} E={E:.0e}".replace("e+0", "e")


@dataclasses.dataclass
class Observed:
    """What the single-fibre figures read at their save times."""

    RL: NDArray[np.float64]       # (time, 3) end-to-end vector over the contour length
    unit: NDArray[np.float64]     # (time, 3) unit end-to-end vector (Fig. 4.3)
    A_over_L: NDArray[np.float64]  # (time,) waviness (Fig. 4.4)


def observe_scheme(ds: xr.Dataset, N: int) -> Observed:
    p = ds["p"].values
    return Observed(end_to_end_ratio(p), ds["p_end_to_end"].values,
                    waviness(ds["r"].values, p, N))


def observe_ode(states: NDArray[np.float64], Nr: int, N: int) -> Observed:
    p = Layout(Nr).unpack(states)["p"]
    r = rod_centres(p, N)
    return Observed(end_to_end_ratio(p), end_to_end(r, p, N)[0], waviness(r, p, N))


class Periods:
    """Fig. 4.3's period measures of a unit end-to-end vector (fibrepro.figures.fig_4_3)."""

    def __init__(self, t: NDArray[np.float64], p0: NDArray[np.float64], Nr: int, N: int,
                 E: float) -> None:
        self.t, self.p0, self.E = t, p0, E
        self.refs = sf.reference_attrs(Nr, N * Nr)
        self.jeffery = {k: sf.jeffery(p0, t, self.refs[f"lambda_{k}"])
                        for k in ("eq_2_8", "chain")}

    def __call__(self, unit: NDArray[np.float64]) -> tuple[float, float]:
        """(first full period, mean of every full-period estimate); NaN without one."""
        ds = xr.Dataset(
            {"p_end_to_end": (("variant", "stiffness", "time", "xyz"), unit[None, None]),
             "p0": (("xyz",), self.p0),
             "p_jeffery_eq_2_8": (("time", "xyz"), self.jeffery["eq_2_8"]),
             "p_jeffery_chain": (("time", "xyz"), self.jeffery["chain"])},
            coords={"variant": ["run"], "stiffness": [self.E], "time": self.t},
            attrs=self.refs)
        d = fig_4_3.drift(ds, "run", self.E)
        return float(d["first_period"]), float(d["period"])


def setting_note(setting: Mapping[str, Any] | None, tol: float, name: str) -> str:
    """``name`` where the configured integrator ``setting`` is Radau at ``rtol = atol = tol``
    (what the figures use), else empty."""
    if not setting or setting.get("method") != "radau":
        return ""
    same = all(math.isclose(float(setting.get(k, math.nan)), tol) for k in ("rtol", "atol"))
    return f"the figures' setting ({name})" if same else ""


def relative(x: float, ref: float) -> float | None:
    """``|x - ref| / ref``; None where the reference has no period in the window, infinite
    where only the run has none."""
    if not (math.isfinite(ref) and ref > 0):
        return None
    return abs(x - ref) / ref if math.isfinite(x) else math.inf


# --------------------------------------------------------------------------- single fibres
def single_fibres(config: Mapping[str, Any], sizes: Mapping[str, Any], single_above: float
                  ) -> tuple[list[dict[str, Any]], list[str]]:
    sec = config["fig_4_3"]
    t_end = float(sizes["single_t_end"] or sec["t_end"])
    print(f"single fibres (fig_4_3): Nr = {sec['Nr']}, p0 = {sec['p0']}, 0..{t_end:g} flow "
          f"units, frames every {sec['save_interval']:g}", flush=True)
    rows: list[dict[str, Any]] = []
    notes: list[str] = []
    for E in sf.as_list(sec["stiffness"]):
        more, note = single_case(config, sizes, single_above, E, t_end)
        rows += more
        notes.append(note)
    return rows, notes


def single_case(config: Mapping[str, Any], sizes: Mapping[str, Any], single_above: float,
                E: float, t_end: float) -> tuple[list[dict[str, Any]], str]:
    """Every run of one stiffness of Fig. 4.3: (CSV rows, a note on the references)."""
    sec = config["fig_4_3"]
    N, Nr = int(config["rod_chain"]["N"]), int(sec["Nr"])
    interval = float(sec["save_interval"])
    p0 = sf.unit(sec["p0"])
    scheme_dt = tuple(sizes["scheme_dt"])
    h, h2 = scheme_dt[-2], scheme_dt[-1]
    case = case_label("fig_4_3", E)
    base = sf.parameters(config, Nr=Nr, stiffness=E, t_end=t_end, save_interval=interval,
                         variant="corrected")
    t = np.arange(base.n_steps // base.save_every + 1) * interval
    periods = Periods(t, p0, Nr, N, E)
    rows: list[dict[str, Any]] = []
    print(f"\n=== {case} ===", flush=True)

    def radau(tol: float) -> Observed:
        states, _ = integrate(base, p0, "radau", t_eval=t, rtol=tol, atol=tol)
        return observe_ode(states, Nr, N)

    def scheme(dt: float, variant: str) -> Observed:
        prm = with_step(dataclasses.replace(base, variant=variant), dt, interval)
        return observe_scheme(simulate(prm, p0), N)

    # the reference of the corrected variant
    tol = float(sizes["reference_tol"])
    ref, ref_seconds, _ = timed(lambda: radau(tol), 0.0)
    ref_T = periods(ref.unit)
    rows.append(row(case, "corrected", "radau", "rtol=atol", tol, "reference", ref_seconds, 1,
                    note="reference of the corrected variant"))
    print(f"  reference Radau {tol:g}: {ref_seconds:.1f} s; first period "
          f"{period_text(ref_T[0])}, mean period {period_text(ref_T[1])}", flush=True)

    def record(variant: str, method: str, parameter: str, value: float,
               run: Callable[[], Observed], note: str = "") -> Observed | None:
        try:
            obs, seconds, repeats = timed(run, single_above)
        except RodChainUnstable:
            rows.append(row(case, variant, method, parameter, value, "unstable"))
            return None
        rows.append(row(case, variant, method, parameter, value, "ok", seconds, repeats,
                        note=note, pending=obs))
        return obs

    for tol_ in sizes["radau"]:
        record("corrected", "radau", "rtol=atol", tol_, lambda tol_=tol_: radau(tol_),
               note=setting_note(config["rod_chain"].get("corrected_integrator"), tol_,
                                 "rod_chain.corrected_integrator"))
    kept: dict[tuple[str, float], Observed] = {}
    for variant in ("corrected", "thesis"):
        for dt in scheme_dt:
            partner = variant == "thesis" and dt in (h, h2)
            obs = record(variant, "explicit", "dt", dt,
                         lambda dt=dt, variant=variant: scheme(dt, variant),
                         note="Richardson partner of the reference" if partner else "")
            if obs is not None and dt in scheme_dt[-3:]:
                kept[variant, dt] = obs
    if ("thesis", h) not in kept or ("thesis", h2) not in kept:
        raise RuntimeError(f"{case}: the thesis variant is unstable at dt = {h:g} or {h2:g}; "
                           "no Richardson limit")
    targets = {"corrected": (ref, ref_T),
               "thesis": richardson(kept["thesis", h], kept["thesis", h2], periods)}
    for r in rows:
        obs = r.pop("pending", None)
        if obs is not None:
            r.update(errors(obs, *targets[r["variant"]], periods))
        if r["status"] != "reference":
            print_row(r)

    # cross-checks of the corrected reference
    check = []
    if ("corrected", h) in kept and ("corrected", h2) in kept:
        lim, lim_T = richardson(kept["corrected", h], kept["corrected", h2], periods)
        e = errors_of_limit(lim, lim_T, ref, ref_T)
        check.append(f"the corrected explicit scheme's Richardson limit ({h:g}, {h2:g}) "
                     f"differs from it by R/L {e['error_RL']:.1e}, first period "
                     f"{fmt(e['error_period'], blank='n/a')} (rel.), A/L "
                     f"{e['error_waviness']:.1e}")
    dt_rk4, window = sizes["rk4_check"]
    window = min(float(window), t_end)
    t_short = t[t <= window + 1e-9]
    try:
        states, _ = integrate(base, p0, "rk4", t_eval=t_short, dt=float(dt_rk4))
        rk4 = observe_ode(states, Nr, N)
        k = t_short.size
        check.append(f"RK4 at dt = {dt_rk4:g} over the first {window:g} flow units by R/L "
                     f"{np.linalg.norm(rk4.RL - ref.RL[:k], axis=-1).max():.1e}, A/L "
                     f"{np.abs(rk4.A_over_L - ref.A_over_L[:k]).max():.1e}")
    except RodChainUnstable:
        check.append(f"RK4 at dt = {dt_rk4:g} unstable")
    d = errors_of_limit(kept["thesis", h2], periods(kept["thesis", h2].unit),
                        kept["thesis", h], periods(kept["thesis", h].unit))
    orders = [observed_order(kept, variant, scheme_dt[-3:]) for variant in ("corrected",
                                                                          "thesis")]
    note = (f"{case}: reference Radau at rtol = atol = {tol:g} ({ref_seconds:.1f} s; first "
            f"period {period_text(ref_T[0])}, mean {period_text(ref_T[1])}); "
            + "; ".join(check) + f". Thesis variant: X({h2:g}) - X({h:g}) = R/L "
            f"{d['error_RL']:.1e}, first period {fmt(d['error_period'], blank='n/a')} (rel.), "
            f"A/L {d['error_waviness']:.1e}; its limit's first period "
            f"{period_text(targets['thesis'][1][0])}." + "".join(o for o in orders if o))
    print("  " + note, flush=True)
    return rows, note


def observed_order(kept: Mapping[tuple[str, float], Observed], variant: str,
                   steps: tuple[float, ...]) -> str:
    """The explicit scheme's observed order from its three finest steps ``h0 = 2 h = 4 h2``:
    ``log2(d(h0, h) / d(h, h2))`` of the largest differences of R/L and of A/L (1 for a
    first-order scheme in its asymptotic range; far from 1, a Richardson limit means
    nothing). Empty without three stable steps halving each other."""
    if len(steps) < 3 or any((variant, dt) not in kept for dt in steps) or not (
            math.isclose(steps[0], 2 * steps[1]) and math.isclose(steps[1], 2 * steps[2])):
        return ""
    a, b, c = (kept[variant, dt] for dt in steps)
    parts = []
    for name, diff in (("R/L", lambda x, y: np.linalg.norm(x.RL - y.RL, axis=-1).max()),
                       ("A/L", lambda x, y: np.abs(x.A_over_L - y.A_over_L).max())):
        d1, d2 = float(diff(a, b)), float(diff(b, c))
        order = math.log2(d1 / d2) if d1 > 0 and d2 > 0 else math.nan
        parts.append(f"{name} {d1:.1e} then {d2:.1e}, order {order:.2f}")
    return (f" {variant.capitalize()} explicit scheme, largest differences of steps "
            f"{steps[0]:g} / {steps[1]:g} / {steps[2]:g}: " + "; ".join(parts) + ".")


def richardson(coarse: Observed, fine: Observed, periods: Periods
               ) -> tuple[Observed, tuple[float, float]]:
    """First-order Richardson limit ``2 X(h/2) - X(h)`` of every measure."""
    lim = Observed(2 * fine.RL - coarse.RL, 2 * fine.unit - coarse.unit,
                   2 * fine.A_over_L - coarse.A_over_L)
    Tc, Tf = periods(coarse.unit), periods(fine.unit)
    return lim, (2 * Tf[0] - Tc[0], 2 * Tf[1] - Tc[1])


def errors(obs: Observed, ref: Observed, ref_T: tuple[float, float], periods: Periods
           ) -> dict[str, Any]:
    """The single-fibre error measures of a run against a reference."""
    T = periods(obs.unit)
    return {"error_RL": float(np.linalg.norm(obs.RL - ref.RL, axis=-1).max()),
            "error_period": relative(T[0], ref_T[0]),
            "error_period_mean": relative(T[1], ref_T[1]),
            "error_waviness": float(np.abs(obs.A_over_L - ref.A_over_L).max())}


def errors_of_limit(obs: Observed, T: tuple[float, float], ref: Observed,
                    ref_T: tuple[float, float]) -> dict[str, Any]:
    return {"error_RL": float(np.linalg.norm(obs.RL - ref.RL, axis=-1).max()),
            "error_period": relative(T[0], ref_T[0]),
            "error_waviness": float(np.abs(obs.A_over_L - ref.A_over_L).max())}


# --------------------------------------------------------------------------- ensembles
def small_ensembles(config: Mapping[str, Any], sizes: Mapping[str, Any], single_above: float
                    ) -> tuple[list[dict[str, Any]], list[str]]:
    ens = config["ensembles"]
    t_end = min(float(sizes["ensemble_t_end"]), float(ens["t_end"]))
    print(f"\nsmall ensembles: {sizes['ensemble_fibres']} fibres of the ensembles' sample "
          f"(seed {ens['seed']}) and their mirror images, Nr = {ens['Nr']}, 0..{t_end:g} "
          f"flow units, frames every {ens['save_interval']:g}", flush=True)
    rows: list[dict[str, Any]] = []
    notes: list[str] = []
    for E in sizes["ensemble_stiffness"]:
        more, note = ensemble_case(config, sizes, single_above, float(E), t_end)
        rows += more
        notes.append(note)
    return rows, notes


def ensemble_case(config: Mapping[str, Any], sizes: Mapping[str, Any], single_above: float,
                  E: float, t_end: float) -> tuple[list[dict[str, Any]], str]:
    """Every run of one small ensemble: (CSV rows, a note on the references and the
    Monte Carlo error)."""
    ens = config["ensembles"]
    N, Nr = int(config["rod_chain"]["N"]), int(ens["Nr"])
    interval = float(ens["save_interval"])
    m = int(sizes["ensemble_fibres"])
    pairs_full = int(ens["n_fibres"]) // 2
    case = case_label("ensemble", E)
    thesis_dt = case_for(config, E).thesis_dt
    # the thesis variant simulates the pairs, the corrected one their first halves
    both = simulated_fibres(config, "thesis", EnsembleCase(E, thesis_dt, 2 * m))
    directions = initial_directions(config)
    p_thesis, p_corrected = directions[both], directions[both[:m]]
    base = sf.parameters(config, Nr=Nr, stiffness=E, t_end=t_end, save_interval=interval,
                         variant="corrected")
    t = np.arange(base.n_steps // base.save_every + 1) * interval
    rows: list[dict[str, Any]] = []
    print(f"\n=== {case} (fibres {both.tolist()}) ===", flush=True)

    def radau(tol: float) -> NDArray[np.float64]:
        out = []
        for p0 in p_corrected:
            states, _ = integrate(base, p0, "radau", t_eval=t, rtol=tol, atol=tol)
            out.append(observe_ode(states, Nr, N).unit)
        return mirror_pairs(np.stack(out, axis=1))

    def scheme(dt: float, variant: str) -> NDArray[np.float64]:
        prm = with_step(dataclasses.replace(base, variant=variant), dt, interval)
        starts = p_corrected if variant == "corrected" else p_thesis
        out = np.stack([simulate(prm, p0)["p_end_to_end"].values for p0 in starts], axis=1)
        return mirror_pairs(out) if variant == "corrected" else out

    def record(variant: str, method: str, parameter: str, value: float,
               run: Callable[[], NDArray[np.float64]], ref: NDArray[np.float64] | None,
               status: str = "ok", note: str = "") -> NDArray[np.float64] | None:
        fibres = m if variant == "corrected" else 2 * m
        try:
            p, seconds, repeats = timed(run, single_above)
        except RodChainUnstable:
            rows.append(row(case, variant, method, parameter, value, "unstable",
                            fibres=fibres, note=note))
            print_row(rows[-1])
            return None
        a = orientation_tensor2(p, paired=True)
        err = None if ref is None else float(np.abs(a - ref).max())
        rows.append(row(case, variant, method, parameter, value, status, seconds, repeats,
                        fibres=fibres, error_aij=err, note=note))
        print_row(rows[-1])
        return a

    tol = float(sizes["ensemble_reference_tol"])
    ref_p, ref_seconds, _ = timed(lambda: radau(tol), 0.0)
    a_ref = orientation_tensor2(ref_p, paired=True)
    rows.append(row(case, "corrected", "radau", "rtol=atol", tol, "reference", ref_seconds, 1,
                    fibres=m, note="reference of the corrected variant"))
    se = standard_error2(ref_p, paired=True) * math.sqrt(m / pairs_full)
    for tol_ in sizes["ensemble_radau"]:
        record("corrected", "radau", "rtol=atol", tol_, lambda tol_=tol_: radau(tol_), a_ref,
               note=setting_note(ens.get("corrected"), tol_, "ensembles.corrected"))
    for dt in sizes["ensemble_scheme_dt"]:
        record("corrected", "explicit", "dt", dt, lambda dt=dt: scheme(dt, "corrected"),
               a_ref)
    dt_ref = float(sizes["ensemble_thesis_reference_dt"])
    a_thesis = record("thesis", "explicit", "dt", dt_ref, lambda: scheme(dt_ref, "thesis"),
                      None, status="reference", note="reference of the thesis variant")
    if a_thesis is None:
        raise RuntimeError(f"{case}: the thesis variant is unstable at dt = {dt_ref:g}")
    for dt in sorted({thesis_dt, BASELINE_DT}, reverse=True):
        record("thesis", "explicit", "dt", dt, lambda dt=dt: scheme(dt, "thesis"), a_thesis,
               note="ensembles.cases thesis_dt" if dt == thesis_dt else "")
    note = (f"{case}: reference Radau at {tol:g} ({ref_seconds:.1f} s for {m} fibres); Monte "
            f"Carlo standard error of a_ij for {2 * pairs_full} fibres ({pairs_full} pairs, "
            f"estimated from this sample's {m} pairs): largest {se.max():.1e}, median over "
            f"the frames of the largest component {np.median(se.max(axis=(1, 2))):.1e}.")
    print("  " + note, flush=True)
    return rows, note


# --------------------------------------------------------------------------- output
def row(case: str, variant: str, method: str, parameter: str, value: float, status: str,
        seconds: float | None = None, repeats: int | None = None, *, fibres: int = 1,
        note: str = "", **errors: Any) -> dict[str, Any]:
    return {"case": case, "variant": variant, "method": method, "parameter": parameter,
            "value": value, "status": status, "seconds": seconds, "repeats": repeats,
            "fibres": fibres, "note": note, **errors}


def fmt(x: Any, spec: str = ".1e", blank: str = "") -> str:
    return blank if x is None else format(x, spec)


def period_text(T: float) -> str:
    return f"{T:.2f}" if math.isfinite(T) else "none in the window"


def print_row(r: Mapping[str, Any]) -> None:
    errs = ", ".join(f"{MEASURE_NAMES[k]} {fmt(r.get(k))}" for k in MEASURE_NAMES
                     if r.get(k) is not None)
    time_text = f"{r['seconds']:.3f} s x{r['repeats']}" if r["seconds"] is not None else ""
    print(f"  {r['variant']:<9} {r['method']:<8} {r['parameter']}={r['value']:<8g} "
          f"{r['status']:<9} {time_text:<14} {errs}", flush=True)


def speed_ups(rows: list[dict[str, Any]], case: str, measures: tuple[str, ...]) -> list[str]:
    """Markdown rows: per baseline (explicit at dt = 1e-3) and measure, the fastest Radau
    setting whose error is no larger, and the ratio of the times."""
    mine = [r for r in rows if r["case"] == case and r["status"] == "ok"]
    radau = [r for r in mine if r["method"] == "radau"]
    out = []
    for variant in ("corrected", "thesis"):
        base = next((r for r in mine if r["variant"] == variant and r["method"] == "explicit"
                     and r["value"] == BASELINE_DT), None)
        for measure in measures:
            if base is None or base.get(measure) is None:
                out.append(f"| {case} | {variant} | {MEASURE_NAMES[measure]} | "
                           "n/a | | | |")
                continue
            e0, t0 = base[measure], base["seconds"]
            ok = [r for r in radau if r.get(measure) is not None and r[measure] <= e0]
            if not ok:
                out.append(f"| {case} | {variant} | {MEASURE_NAMES[measure]} | {e0:.1e}, "
                           f"{t0:.2f} s | none as accurate | | |")
                continue
            best = min(ok, key=lambda r: r["seconds"])
            out.append(f"| {case} | {variant} | {MEASURE_NAMES[measure]} | {e0:.1e}, "
                       f"{t0:.2f} s | {best['value']:g} | {best[measure]:.1e}, "
                       f"{best['seconds']:.2f} s | {t0 / best['seconds']:.1f} |")
    return out


def markdown(rows: list[dict[str, Any]], notes: list[str], config: Mapping[str, Any],
             sizes: Mapping[str, Any], quick: bool, single_above: float,
             ref: reference.Reference) -> list[str]:
    sec, ens = config["fig_4_3"], config["ensembles"]
    t_single = float(sizes["single_t_end"] or sec["t_end"])
    t_ensemble = min(float(sizes["ensemble_t_end"]), float(ens["t_end"]))
    dt_ref = float(sizes["ensemble_thesis_reference_dt"])
    lines = [
        f"Measured {datetime.date.today()} with `python -m benchmarks.work_precision_figures"
        f"{' --quick' if quick else ''}` on {cpu_model()} ({os.cpu_count()} cores), one "
        f"thread, numba {numba.__version__}; times are medians of 3 runs after compilation "
        f"(one run where the first takes over {single_above:g} s). {ref.sentence()}",
    ]
    if quick:
        lines += ["", "**Quick mode** (a smoke run: short window, two settings per method, "
                      "few fibres); these numbers are not the benchmark's."]
    lines += [
        "", f"### Single fibres of Figs. 4.3-4.4 (Nr = {sec['Nr']}, p0 = (1/2, 1/2, "
        f"1/sqrt 2), 0..{t_single:g} flow units, frames every {sec['save_interval']:g})", "",
        "Errors: max over the frames of |R/L - ref| and of |A/L - ref| (the waviness of "
        "Fig. 4.4), and the relative error of Fig. 4.3's first full period and of the mean "
        "of its full-period estimates. Corrected variant against Radau at the tightest "
        "tolerance, thesis variant against the Richardson limit of its two finest steps "
        "(their own rows are that limit's partners). Blank: no full period in the window.",
        "", "| case | variant | method | setting | status | time (s) | R/L | first period "
        "| mean period | A/L | note |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        if r["case"].startswith("fig_4_3"):
            lines.append(f"| {r['case']} | {r['variant']} | {r['method']} | "
                         f"{r['parameter']} = {r['value']:g} | {r['status']} | "
                         f"{fmt(r['seconds'], '.3f')} | {fmt(r.get('error_RL'))} | "
                         f"{fmt(r.get('error_period'))} | {fmt(r.get('error_period_mean'))} "
                         f"| {fmt(r.get('error_waviness'))} | {r['note']} |")
    lines += ["", "References:", ""] + [f"- {n}" for n in notes if n.startswith("fig_4_3")]
    lines += [
        "", f"### Small ensembles ({2 * int(sizes['ensemble_fibres'])} fibres: "
        f"{sizes['ensemble_fibres']} of the ensembles' sample, seed {ens['seed']}, and their "
        f"mirror images; Nr = {ens['Nr']}, 0..{t_ensemble:g} flow units, frames every "
        f"{ens['save_interval']:g})", "",
        "Error: max over the frames and components of |a_ij - ref|. Corrected variant "
        "(simulates half the fibres, mirrors the rest) against Radau at the tightest "
        "tolerance; thesis variant (simulates all) against its run at "
        f"dt = {dt_ref:g}, which makes a first-order error at step h read 1 - {dt_ref:g}/h "
        f"of its true size ({1 - dt_ref / BASELINE_DT:.2g} at {BASELINE_DT:g}). Time: the "
        "whole ensemble.", "",
        "| case | variant | method | setting | status | fibres simulated | time (s) | "
        "s per fibre | a_ij | note |", "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        if r["case"].startswith("ensemble"):
            per = None if r["seconds"] is None else r["seconds"] / r["fibres"]
            lines.append(f"| {r['case']} | {r['variant']} | {r['method']} | "
                         f"{r['parameter']} = {r['value']:g} | {r['status']} | {r['fibres']} "
                         f"| {fmt(r['seconds'], '.2f')} | {fmt(per, '.3f')} | "
                         f"{fmt(r.get('error_aij'))} | {r['note']} |")
    lines += ["", "References and the Monte Carlo error for scale:", ""] + [
        f"- {n}" for n in notes if n.startswith("ensemble")]
    lines += [
        "", "### Speed-up at equal error", "",
        f"The explicit scheme at dt = {BASELINE_DT:g} (each variant against its own "
        "reference) against the fastest Radau setting (corrected variant) whose error is no "
        "larger; no interpolation.", "",
        "| case | baseline variant | measure | baseline error, time | fastest Radau "
        "rtol = atol | its error, time | speed-up |", "|---|---|---|---|---|---|---|"]
    for case in dict.fromkeys(r["case"] for r in rows):
        lines += speed_ups(rows, case, SINGLE_MEASURES if case.startswith("fig_4_3")
                           else ENSEMBLE_MEASURES)
    return lines


def warm_up(config: Mapping[str, Any]) -> None:
    """Compile (or load) the kernels on a small problem."""
    t = np.array([0.0, 0.5])
    for variant in ("corrected", "thesis"):
        prm = sf.parameters(config, Nr=4, stiffness=1e4, t_end=0.5, save_interval=0.5,
                            variant=variant)
        simulate(prm, [0.5, 0.5, 2**-0.5])
    prm = dataclasses.replace(prm, variant="corrected")
    for method, kw in (("radau", {"rtol": 1e-4, "atol": 1e-4}), ("rk4", {"dt": 1e-3})):
        integrate(prm, [0.5, 0.5, 2**-0.5], method, t_eval=t, **kw)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true",
                    help="a smoke run: 20 flow units, 2 settings per method, 2 fibres")
    ap.add_argument("--out", type=Path, help="folder for work_precision_figures.csv and .md "
                    "(default benchmarks/results; with --quick none unless given)")
    ap.add_argument("--config", type=Path, default=CONFIG)
    ap.add_argument("--single-above", type=float, default=2.0,
                    help="time a run once if it takes longer than this (s)")
    ap.add_argument("--skip-ensembles", action="store_true", help="single fibres only")
    args = ap.parse_args()
    numba.set_num_threads(1)
    out = args.out if args.out or args.quick else ROOT / "benchmarks" / "results"
    config = load_config(args.config)
    sizes = SIZES["quick" if args.quick else "full"]
    start = time.perf_counter()
    warm_up(config)
    ref = reference.measure(reference.N_STEPS // 10 if args.quick else reference.N_STEPS)
    rows, notes = single_fibres(config, sizes, args.single_above)
    if not args.skip_ensembles:
        more, more_notes = small_ensembles(config, sizes, args.single_above)
        rows, notes = rows + more, notes + more_notes
    lines = markdown(rows, notes, config, sizes, args.quick, args.single_above, ref)
    lines += ["", f"Whole benchmark: {ref.both(time.perf_counter() - start)}."]
    if out:
        out.mkdir(parents=True, exist_ok=True)
        with open(out / "work_precision_figures.csv", "w", newline="",
                  encoding="utf-8") as f:
            writer = csv.DictWriter(f, fieldnames=COLUMNS)
            writer.writeheader()
            for r in rows:
                writer.writerow({k: "" if r.get(k) is None else r[k] for k in COLUMNS})
    report(lines, out / "work_precision_figures.md" if out else None)


if __name__ == "__main__":
    main()
