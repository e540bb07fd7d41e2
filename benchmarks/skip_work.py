"""Work the project skips because no figure needs it: time with and without; not a test.

Issue 4 asks that what a figure does not need is not computed, and that each such saving
is measured. This benchmark measures five, each against the naive alternative, in one run
(medians of ``--repeats`` runs after a first, untimed call that compiles or loads the
numba kernels), and checks that both give the same answer:

1. **Frames a figure reads.** The single-fibre figures save the rod chain every 0.1 flow
   units (``save_every = 100`` at ``dt = 1e-3``), the ensembles every flow unit. Against
   saving every step: wall time of :func:`fibrepro.rodchain.simulate` and bytes of its
   Dataset, for the fibre of Fig. 3.2 (b) (``Nr = 30``, ``E/(eta gamma_dot) = 2e3``,
   ``p0 = x1``, thesis variant) over ``--t-end`` flow units (default 200). Agreement: the
   saved frames equal the every-step run at the same steps.
2. **Only the quantities the figures read.** A shard (:mod:`fibrepro.ensemble.run`) keeps
   per frame the end-to-end vector, its length, ``A/L`` and ``beta``; against keeping the
   chain state (``p``, ``u``, ``r`` of every rod and the centre) per frame: bytes of the
   artifact and the time to write and read it (:mod:`fibrepro.artifacts`), for a shard
   of ``--shard-fibres`` fibres (thesis variant, ``E = 2e3``, the ensembles' span and
   frames). Agreement: the shard's four variables recomputed from the stored chain state
   (read back from disk) equal the shard's.
3. **The exact solution of Jeffery's equation.** :func:`fibrepro.jeffery.exact_orientation`
   against integrating Eq. 2.8 with ``solve_ivp`` (DOP853, ``rtol = atol = 1e-12``,
   :func:`fibrepro.jeffery.integrate_orientation`, all fibres as one system) for
   ``--jeffery-fibres`` isotropic directions over the ensembles' frames (300 flow units,
   every unit) with Eq. 2.8's shape factor at aspect ratio 30. Agreement: the largest
   difference of the unit vectors.
4. **Mirror pairs.** The corrected variant simulates fibres ``0 .. n/2 - 1`` of a
   mirror-paired sample and the merge appends their images
   (:func:`fibrepro.ensemble.merge.mirror_completion`); against also simulating the
   mirrored fibres: wall time for ``--mirror-fibres`` fibres at ``E = 2e3`` over the
   ensembles' span (numba Radau, as the shards). Agreement: the images against the
   simulated mirrored fibres (end-to-end vector, length, ``A/L``, and ``beta`` where the
   fibre is bent).
5. **Artifacts shared through the DAG.**

   * Fig. 4.4 derives its artifact from Fig. 4.3's runs (``derive``, DAG rule
     ``fig_4_4_artifact``): Fig. 4.3's runs plus reading and deriving, against Fig. 4.3's
     runs plus ``fig_4_4.compute`` (which runs them again). Both measured. Agreement: the
     derived artifact equals the recomputed one.
   * A merged ensemble read by several figures (the processed-part ensemble is read by
     Figs. 4.5, 4.10, 4.11 and 4.12, counted from their ``ensembles_needed``): built once,
     against once per figure. The cost of one ensemble is *extrapolated*: seconds per
     fibre of ``--ensemble-fibres`` fibres per variant (one shard's run, over the
     ensembles' span) times the fibres the variant simulates; without sharing it is that
     times the number of figures that read it. Agreement: by construction (one file).
   * Jeffery's fibres of the whole sample (``ensemble_common.orientation_block``) reuse
     the exact solution of the variant that ran the whole sample instead of a second
     one: per case and shape factor, one exact solution per variant against one more.
     Agreement: the solution from the merged ensemble's (mirror-completed) initial
     directions against the one from the sample.

Writes ``skip_work.md`` (the table, the machine, the date) and ``skip_work.json`` to
``--out`` (default ``benchmarks/results``). ``--quick`` shrinks every case so that the
whole run takes seconds (the smoke test ``tests/test_benchmark_skip_work.py``); its
numbers are not the benchmark's, and it writes files only where ``--out`` is given.
Usage: ``python -m benchmarks.skip_work [--quick] [--repeats 3] [--out DIR]``.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse
import contextlib
import datetime
import io
import json
import statistics
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numba
import numpy as np
import xarray as xr

import fibrepro.figures.fig_4_3 as fig_4_3
import fibrepro.figures.fig_4_4 as fig_4_4
import fibrepro.figures.single_fibre as sf
from benchmarks import reference
from benchmarks.machine import cpu_model, report
from fibrepro.artifacts import read_dataset, write_dataset
from fibrepro.config import deep_merge, load_config
from fibrepro.ensemble.design import case_for, initial_directions, simulated_fibres
from fibrepro.ensemble.merge import mirror_completion
from fibrepro.ensemble.run import (
    FRAME_VARIABLES,
    _corrected_fibre,
    _parameters,
    frame_times,
    run_shard,
)
from fibrepro.figures.common import variants
from fibrepro.figures.registry import FIGURES
from fibrepro.flow import simple_shear_gradient
from fibrepro.jeffery import exact_orientation, integrate_orientation
from fibrepro.rodchain.parameters import RodChainParameters
from fibrepro.rodchain.simulate import simulate
from fibrepro.sampling import isotropic_orientations
from fibrepro.shapes import fit_sine

ROOT = Path(__file__).resolve().parent.parent
#: A/L above which a fibre has a plane angle worth comparing (as tests/ensemble do)
BENT = 1e-6
#: agreement tolerances: reruns of the same computation; mirror images against runs of the
#: mirrored fibres (Radau's adaptive steps round differently: ~1e-11), and their plane angle
#: (ill-conditioned where A/L is small), as tests/ensemble/test_run_merge.py; a solve_ivp
#: run at rtol = atol = 1e-12 against the exact solution
EXACT, MIRROR_TOL, BETA_TOL, ODE_TOL = 1e-12, 1e-9, 1e-6, 1e-8

Row = dict[str, Any]


def _median_time(fn: Callable[[], Any], repeats: int) -> tuple[float, Any]:
    """Median wall time of ``repeats`` calls and the last result (one kept at a time)."""
    times, out = [], None
    for _ in range(repeats):
        out = None  # drop the previous result before the next call (saving 1 is large)
        start = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times), out


def _quiet(fn: Callable[..., Any], *args: Any, **kwargs: Any) -> Any:
    """Call ``fn`` without the line a shard logs to stderr."""
    with contextlib.redirect_stderr(io.StringIO()):
        return fn(*args, **kwargs)


def _row(saving: str, compared: str, measure: str, with_: float, without: float,
         agreement: str, checks: dict[str, tuple[float, float]] | None) -> Row:
    """One line of the table; ``checks``: name -> (largest difference, tolerance), or None
    where the two agree by construction."""
    checks = checks or {}
    return {"saving": saving, "compared": compared, "measure": measure, "with": with_,
            "without": without, "ratio": without / with_ if with_ > 0 else float("nan"),
            "agreement": agreement,
            "checks": {k: {"max_difference": d, "tolerance": tol} for k, (d, tol) in
                       checks.items()},
            "agrees": all(d <= tol for d, tol in checks.values())}


def _angle_difference(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.abs(np.angle(np.exp(1j * (a - b))))


def _config(sizes: dict[str, Any]) -> dict[str, Any]:
    """The thesis configuration with the ensembles' size and span of this run."""
    config = load_config(ROOT / "config" / "config.yaml")
    return deep_merge(config, {"ensembles": {"t_end": sizes["ensemble_t_end"]}})


def _ensemble_config(config: dict[str, Any], n_fibres: int, stiffness: float
                     ) -> dict[str, Any]:
    """``config`` with one case (its own ``thesis_dt``) and ``n_fibres`` in one shard."""
    case = next(c for c in config["ensembles"]["cases"] if float(c["stiffness"]) == stiffness)
    return deep_merge(config, {"ensembles": {
        "n_fibres": n_fibres, "shard_size": n_fibres,
        "cases": [{k: v for k, v in case.items() if k != "thesis_fibres"}]}})


# ------------------------------------------------------------------ 1. frames
def frames(sizes: dict[str, Any], repeats: int) -> list[Row]:
    base = {"Nr": 30, "stiffness": 2.0e3, "variant": "thesis", "dt": 1.0e-3}
    p0 = np.array([1.0, 0.0, 0.0])
    simulate(RodChainParameters(**base, t_end=0.01, save_every=1), p0)  # compile
    t_end = sizes["single_t_end"]
    every_step = RodChainParameters(**base, t_end=t_end, save_every=1)
    t_all, ds_all = _median_time(lambda: simulate(every_step, p0), repeats)
    rows = []
    for interval, used_by in ((0.1, "the single-fibre figures"), (1.0, "the ensembles")):
        every = round(interval / base["dt"])
        params = RodChainParameters(**base, t_end=t_end, save_every=every)
        t_saved, ds = _median_time(lambda params=params: simulate(params, p0), repeats)
        same = ds_all.isel(time=ds.step.values)
        diff = max(float(np.abs(ds[v].values - same[v].values).max())
                   for v in ("p", "u", "r", "rm", "p_end_to_end", "end_to_end_length"))
        what = (f"Nr = 30, E = 2e3, {t_end:g} flow units at dt = 1e-3: every {interval:g} "
                f"flow units ({used_by}) vs every step")
        agreement = f"frames equal the every-step run's: max diff {diff:.1g}"
        checks = {"saved frames": (diff, EXACT)}
        rows.append(_row("1. frames a figure reads", what, "run time, s", t_saved, t_all,
                         agreement, checks))
        rows.append(_row("1. frames a figure reads", what, "output (Dataset), MB", ds.nbytes / 1e6,
                         ds_all.nbytes / 1e6, agreement, checks))
    return rows


# ------------------------------------------------------------------ 2. shard variables
def _full_state(config: dict[str, Any], shard: xr.Dataset, case: Any) -> xr.Dataset:
    """The same fibres' chain state per frame, as an artifact would store it."""
    runs = []
    for p0, dt in zip(shard.p0.values, shard.dt.values, strict=True):
        runs.append(simulate(_parameters(config, "thesis", case, float(dt)), p0))
    rods = ("fibre", "time", "rod", "xyz")
    data = {name: (rods, np.stack([ds[name].values for ds in runs]), runs[0][name].attrs)
            for name in ("p", "u", "r")}
    data["rm"] = (("fibre", "time", "xyz"), np.stack([ds.rm.values for ds in runs]),
                  runs[0].rm.attrs)
    data["p0"] = shard.p0.variable
    data["dt"] = shard.dt.variable
    out = xr.Dataset(data, coords={"fibre": shard.fibre, "time": shard.time,
                                   "xyz": shard.xyz, "rod": runs[0].rod})
    out["rod"].attrs.update(units="1")
    out.attrs.update(shard.attrs)
    return out


def shard_variables(sizes: dict[str, Any], repeats: int, folder: Path) -> list[Row]:
    config = _ensemble_config(_config(sizes), sizes["shard_fibres"], 2.0e3)
    case = case_for(config, 2.0e3)
    shard = _quiet(run_shard, config, "thesis", case, 0, progress=False)
    full = _full_state(config, shard, case)
    files = {"with": folder / "shard.nc", "without": folder / "full_state.nc"}
    seconds: dict[str, dict[str, float]] = {}
    for key, ds in (("with", shard), ("without", full)):
        path = files[key]
        t_write, _ = _median_time(lambda ds=ds, path=path: write_dataset(ds, path), repeats)
        t_read, back = _median_time(lambda path=path: read_dataset(path), repeats)
        seconds[key] = {"write": t_write, "read": t_read, "bytes": path.stat().st_size}
        if key == "without":
            fit = fit_sine(back.r.values, back.p.values, float(config["rod_chain"]["N"]))
            recomputed = {"p_end_to_end": fit.direction, "end_to_end_length": fit.length,
                          "A_over_L": fit.A_over_L}
            diff = max(float(np.abs(recomputed[v] - shard[v].values).max())
                       for v in recomputed)
            diff = max(diff, float(_angle_difference(fit.beta, shard.beta.values).max()))
    n, frames_ = shard.sizes["fibre"], shard.sizes["time"]
    what = (f"{n} fibres x {frames_} frames (thesis variant, E = 2e3): "
            f"{', '.join(FRAME_VARIABLES)} vs p, u, r, rm of every rod")
    agreement = f"the four recomputed from the stored state equal the shard's: max diff {diff:.1g}"
    return [_row("2. only what the figures read", what, measure, seconds["with"][k] / scale,
                 seconds["without"][k] / scale, agreement,
                 {"recomputed shard variables": (diff, EXACT)})
            for measure, k, scale in (("artifact, MB", "bytes", 1e6),
                                      ("write (write_dataset), s", "write", 1.0),
                                      ("read (read_dataset), s", "read", 1.0))]


# ------------------------------------------------------------------ 3. Jeffery
def jeffery(sizes: dict[str, Any], repeats: int) -> list[Row]:
    config = _config(sizes)
    t = frame_times(config)
    P = isotropic_orientations(sizes["jeffery_fibres"], np.random.default_rng(3))
    kappa, lam = simple_shear_gradient(1.0), sf.lambda_cylinder(30)
    t_exact, exact = _median_time(lambda: exact_orientation(P, t, kappa, lam), repeats)
    t_ode, ode = _median_time(lambda: integrate_orientation(P, t, kappa, lam), repeats)
    diff = float(np.abs(exact - ode).max())
    what = (f"{P.shape[0]} directions x {t.size} frames ({t[-1]:g} flow units), ar = 30: "
            "exp(M t) p0 vs solve_ivp DOP853 at rtol = atol = 1e-12")
    return [_row("3. exact Jeffery solution", what, "time, s", t_exact, t_ode,
                 f"max |p_exact - p_ode| = {diff:.1g}", {"orientation": (diff, ODE_TOL)})]


# ------------------------------------------------------------------ 4. mirror pairs
def mirror(sizes: dict[str, Any], repeats: int) -> list[Row]:
    n = sizes["mirror_fibres"]
    config = _ensemble_config(_config(sizes), n, 2.0e3)
    config = deep_merge(config, {"ensembles": {"shard_size": n // 2}})
    case = case_for(config, 2.0e3)
    p_all, t = initial_directions(config), frame_times(config)
    _quiet(run_shard, config, "corrected", case, 0, progress=False)  # compile

    def halved() -> xr.Dataset:
        return mirror_completion(_quiet(run_shard, config, "corrected", case, 0,
                                        progress=False), n)

    def everything() -> tuple[xr.Dataset, list[dict[str, np.ndarray]]]:
        first = _quiet(run_shard, config, "corrected", case, 0, progress=False)
        images = [_corrected_fibre(config, case, p_all[k], t, k)[0] for k in range(n // 2, n)]
        return first, images

    t_half, completed = _median_time(halved, repeats)
    t_all, (_, images) = _median_time(everything, repeats)
    diff, beta = 0.0, 0.0
    for k, feats in zip(range(n // 2, n), images, strict=True):
        m = completed.sel(fibre=k)
        for name in ("p_end_to_end", "end_to_end_length", "A_over_L"):
            diff = max(diff, float(np.abs(m[name].values - feats[name]).max()))
        bent = feats["A_over_L"] > BENT
        if bent.any():
            beta = max(beta, float(_angle_difference(m.beta.values[bent],
                                                     feats["beta"][bent]).max()))
    what = (f"{n} fibres (corrected variant, Radau, E = 2e3, {t[-1]:g} flow units): "
            f"{n // 2} simulated + mirrored vs {n} simulated")
    agreement = (f"images vs the simulated mirrored fibres: end-to-end vector, length, A/L "
                 f"max diff {diff:.1g}; beta (A/L > {BENT:g}) {beta:.1g} rad")
    return [_row("4. mirror pairs", what, "run time, s", t_half, t_all, agreement,
                 {"end-to-end vector, length, A/L": (diff, MIRROR_TOL),
                  "beta": (beta, BETA_TOL)})]


# ------------------------------------------------------------------ 5. shared artifacts
def shared_runs(sizes: dict[str, Any], repeats: int, folder: Path) -> Row:
    config = deep_merge(_config(sizes), {"fig_4_3": {"t_end": sizes["fig_4_3_t_end"]}})
    small = deep_merge(config, {"fig_4_3": {"t_end": 1.0}})
    fig_4_3.compute(small)  # compile
    t_runs, runs = _median_time(lambda: fig_4_3.compute(config), repeats)
    path = write_dataset(runs, folder / "fig_4_3.nc")
    t_derive, derived = _median_time(lambda: fig_4_4.derive(read_dataset(path)), repeats)
    t_again, recomputed = _median_time(lambda: fig_4_4.compute(config), repeats)
    diff = max(float(np.abs(derived[v].values - recomputed[v].values).max())
               for v in fig_4_4.VARIABLES)
    n_runs = runs.sizes["variant"] * runs.sizes["stiffness"]
    what = (f"Fig. 4.4 from Fig. 4.3's {n_runs} runs ({sizes['fig_4_3_t_end']:g} flow units): "
            "runs + read + derive vs runs + fig_4_4.compute (runs again)")
    return _row("5. shared through the DAG", what, "time of both artifacts, s",
                t_runs + t_derive, t_runs + t_again,
                f"derived equals recomputed: max diff {diff:.1g}",
                {"Fig. 4.4 variables": (diff, EXACT)})


def ensemble_consumers(config: dict[str, Any]) -> dict[tuple[str, str], list[str]]:
    """Which figures read each merged ensemble (from their ``ensembles_needed``)."""
    readers: dict[tuple[str, str], list[str]] = {}
    for name, module in FIGURES.items():
        for key in getattr(module, "ensembles_needed", lambda _c: [])(config):
            readers.setdefault(tuple(key), []).append(name)
    return readers


def shared_ensembles(sizes: dict[str, Any], repeats: int) -> tuple[list[Row], str]:
    config = _config(sizes)
    readers = ensemble_consumers(config)
    shared = sorted({c for (_, c), names in readers.items() if len(names) > 1})
    rows = []
    for name in shared:
        case = case_for(config, name)
        small = _ensemble_config(config, sizes["ensemble_fibres"], case.stiffness)
        seconds, simulated = 0.0, {}
        for variant in variants(config):
            if (variant, name) not in readers:
                continue

            def one_shard(variant: str = variant, small: dict = small, case: Any = case
                          ) -> xr.Dataset:
                return _quiet(run_shard, small, variant, case, 0, progress=False)

            one_shard()  # compile
            t_shard, shard = _median_time(one_shard, repeats)
            simulated[variant] = simulated_fibres(config, variant, case).size
            seconds += t_shard / shard.sizes["fibre"] * simulated[variant]
        figures = sorted({f for (_, c), names in readers.items() if c == name for f in names})
        fibres = ", ".join(f"{v} {k}" for v, k in simulated.items())
        what = (f"ensemble {name} ({fibres} fibres simulated, {config['ensembles']['t_end']:g} "
                f"flow units) read by {', '.join(figures)}: once vs once per figure "
                f"(extrapolated from {sizes['ensemble_fibres']} fibres per variant)")
        rows.append(_row("5. shared through the DAG", what, "simulation, s", seconds,
                         seconds * len(figures), "one artifact per variant read by every "
                         "figure (by construction)", None))
    counts = "; ".join(f"{v} {c}: {', '.join(names)}" for (v, c), names in sorted(readers.items()))
    return rows, counts


def shared_jeffery(sizes: dict[str, Any], repeats: int) -> Row:
    config = _config(sizes)
    n = int(config["ensembles"]["n_fibres"])
    sample, t = initial_directions(config), frame_times(config)
    kappa, lam = simple_shear_gradient(1.0), sf.lambda_cylinder(30)
    # the merged corrected ensemble's p0: its first half, mirror-completed as in the merge
    half = xr.Dataset({"p0": (("fibre", "xyz"), sample[: n // 2]),
                       "p_end_to_end": (("fibre", "time", "xyz"), np.zeros((n // 2, 1, 3))),
                       "beta": (("fibre", "time"), np.zeros((n // 2, 1)))},
                      coords={"fibre": np.arange(n // 2)})
    merged_p0 = mirror_completion(half, n).p0.values
    one, reused = _median_time(lambda: exact_orientation(merged_p0, t, kappa, lam), repeats)
    diff = float(np.abs(reused - exact_orientation(sample, t, kappa, lam)).max())
    k = len(variants(config))
    what = (f"Jeffery's fibres of the whole sample ({n} x {t.size} frames), per case and "
            f"shape factor: {k} exact solutions (one per variant, the whole sample's reused) "
            f"vs {k + 1}")
    return _row("5. shared through the DAG", what, "time, s", k * one, (k + 1) * one,
                f"reused (merged p0) equals the sample's: max diff {diff:.1g}",
                {"Jeffery's fibres": (diff, EXACT)})


# ------------------------------------------------------------------ output
SIZES = {
    "full": {"single_t_end": 200.0, "ensemble_t_end": 300.0, "shard_fibres": 10,
             "jeffery_fibres": 1000, "mirror_fibres": 20, "fig_4_3_t_end": 800.0,
             "ensemble_fibres": 10},
    "quick": {"single_t_end": 5.0, "ensemble_t_end": 10.0, "shard_fibres": 4,
              "jeffery_fibres": 100, "mirror_fibres": 4, "fig_4_3_t_end": 5.0,
              "ensemble_fibres": 2},
}


def markdown(rows: list[Row], sizes: dict[str, Any], repeats: int, quick: bool,
             readers: str, ref: reference.Reference) -> list[str]:
    head = [f"Measured {datetime.date.today()} with `python -m benchmarks.skip_work"
            f"{' --quick' if quick else ''}` on {cpu_model()} ({os.cpu_count()} cores), one "
            f"thread; medians of {repeats} runs after a first, untimed one (numba "
            "compilation). *with*: what the project does; *without*: the naive "
            "alternative; ratio = without / with. " + ref.sentence(), ""]
    if quick:
        head += ["**Quick mode (smoke test): shrunken cases, not the benchmark's numbers.**",
                 ""]
    lines = [*head, "| saving | what is compared | measure | with | without | ratio "
             "| agreement |", "|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['saving']} | {r['compared']} | {r['measure']} | "
                     f"{r['with']:.3g} | {r['without']:.3g} | {r['ratio']:.3g} | "
                     f"{r['agreement']}{'' if r['agrees'] else ' **(DISAGREES)**'} |")
    lines += ["", f"Readers of each merged ensemble (from the figures' `ensembles_needed`): "
              f"{readers}."]
    return lines


def main(argv: list[str] | None = None) -> list[Row]:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true",
                    help="shrink every case (smoke test; seconds, not the benchmark)")
    ap.add_argument("--repeats", type=int, help="timed runs per measurement (default 3, "
                    "2 with --quick)")
    ap.add_argument("--out", type=Path, help="folder for skip_work.md and skip_work.json "
                    "(default benchmarks/results; with --quick none unless given)")
    for name in SIZES["full"]:
        ap.add_argument(f"--{name.replace('_', '-')}", type=type(SIZES["full"][name]),
                        help=f"default {SIZES['full'][name]:g}, {SIZES['quick'][name]:g} "
                             "with --quick")
    args = ap.parse_args(argv)
    numba.set_num_threads(1)
    sizes = dict(SIZES["quick" if args.quick else "full"])
    sizes.update({k: getattr(args, k) for k in sizes if getattr(args, k) is not None})
    repeats = args.repeats or (2 if args.quick else 3)
    out = args.out if args.out or args.quick else ROOT / "benchmarks" / "results"
    ref = reference.measure(reference.N_STEPS // 10 if args.quick else reference.N_STEPS)
    rows: list[Row] = []
    with tempfile.TemporaryDirectory(prefix="fibrepro_skip_work_") as tmp:
        folder = Path(tmp)
        for step in (lambda: frames(sizes, repeats),
                     lambda: shard_variables(sizes, repeats, folder),
                     lambda: jeffery(sizes, repeats),
                     lambda: mirror(sizes, repeats),
                     lambda: [shared_runs(sizes, repeats, folder)]):
            rows += step()
            print(*(f"{r['saving']} | {r['measure']}: {r['with']:.4g} vs {r['without']:.4g}"
                    for r in rows[-1:]), flush=True)
        ensemble_rows, readers = shared_ensembles(sizes, repeats)
        rows += ensemble_rows
        rows.append(shared_jeffery(sizes, repeats))
    lines = markdown(rows, sizes, repeats, args.quick, readers, ref)
    if out:
        out.mkdir(parents=True, exist_ok=True)
        record = {"date": str(datetime.date.today()), "machine": cpu_model(),
                  "cores": os.cpu_count(),
                  "reference_fibre_steps_per_s": ref.steps_per_second, "quick": args.quick,
                  "repeats": repeats,
                  "sizes": sizes, "ensemble_readers": readers, "rows": rows}
        (out / "skip_work.json").write_text(json.dumps(record, indent=1) + "\n",
                                            encoding="utf-8")
    report(lines, out / "skip_work.md" if out else None)
    return rows


if __name__ == "__main__":
    main()
