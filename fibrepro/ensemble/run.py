"""One shard of an ensemble: run its fibres, keep only what the figures read.

Each fibre of the shard (:func:`fibrepro.ensemble.design.shard_fibres`) starts straight and
at rest along its sampled direction (Appendix A, initial_condition, but with the sampled
direction: the listing of App. B never passes its sample to the simulation, errata) and is
run to ``ensembles.t_end``. Per saved frame the shard keeps the unit end-to-end vector,
the end-to-end length, and the sine fit of the shape (Eqs. 4.1-4.4,
:func:`fibrepro.shapes.fit_sine`): waviness ``A/L`` and plane angle ``beta``, and
Hsiao-Daniel's waviness integrals measured on the rod tangents
(:func:`fibrepro.tangent_waviness.tangent_waviness_integrals`). The rod positions, body
vectors and velocities (about 90 numbers per frame) are dropped: no figure reads them.

Integrators (recorded in the artifact):

* variant ``"thesis"``: the explicit scheme of Appendix A (:func:`fibrepro.rodchain.simulate`,
  the listing's equations, the only form they have) at the case's ``thesis_dt``. A fibre
  that goes unstable (:class:`~fibrepro.rodchain.simulate.RodChainUnstable`) is rerun from
  its start at half the step, at most twice; the step each fibre used is stored. A fibre
  still unstable at a quarter of the step stops the shard with that error.
* variant ``"corrected"``: the same physics as an ODE (:mod:`fibrepro.rodchain.ode`) with the
  adaptive integrator of ``ensembles.corrected`` (numba Radau IIA by default), whose error
  and cost against the explicit scheme are measured by ``benchmarks/work_precision.py``.

The thesis variant runs its fibres in lockstep batches of
:data:`~fibrepro.rodchain.lockstep.BATCH` (:func:`fibrepro.rodchain.simulate_ensemble`,
bit-identical to one fibre at a time and about 2.9 times as fast), ``threads`` batches at a
time (numba's ``prange``); the result does not depend on either. A progress bar (tqdm, on
a terminal only) counts the fibres.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Mapping
from typing import Any

import numba
import numpy as np
import xarray as xr
from numpy.typing import NDArray
from tqdm import tqdm

from fibrepro.ensemble.design import EnsembleCase, initial_directions, shard_fibres
from fibrepro.provenance import provenance_attrs
from fibrepro.rodchain.drag import drag_law_for
from fibrepro.rodchain.frames import rod_centres
from fibrepro.rodchain.lockstep import BATCH
from fibrepro.rodchain.parameters import RodChainParameters
from fibrepro.rodchain.simulate import RodChainUnstable
from fibrepro.rodchain.solver import SCHEME, Integrator, solve, solve_many
from fibrepro.shapes import fit_sine
from fibrepro.tangent_waviness import tangent_waviness_integrals

__all__ = ["FRAME_VARIABLES", "frame_times", "rod_centres", "run_shard", "shard_settings"]

#: Hsiao-Daniel's waviness integrals measured on the rod tangents, stored per frame
TANGENT_INTEGRALS = ("I1", "I3", "I5", "I6", "I8")
#: the per-frame variables of a shard artifact
FRAME_VARIABLES = ("p_end_to_end", "end_to_end_length", "A_over_L", "beta",
                   *(f"tangent_{k}" for k in TANGENT_INTEGRALS))
#: halvings of the thesis variant's step tried after an instability
MAX_HALVINGS = 2
#: the thesis variant's integrator: the explicit scheme at the case's thesis_dt
THESIS = Integrator(SCHEME)


def frame_times(config: Mapping[str, Any]) -> NDArray[np.float64]:
    """Saved times ``0, s, 2 s, ..., t_end`` (``s = ensembles.save_interval``)."""
    ens = config["ensembles"]
    n = round(float(ens["t_end"]) / float(ens["save_interval"]))
    return np.arange(n + 1) * float(ens["save_interval"])


def _parameters(config: Mapping[str, Any], variant: str, case: EnsembleCase, dt: float
                ) -> RodChainParameters:
    rc, ens = config["rod_chain"], config["ensembles"]
    interval = float(ens["save_interval"])
    return RodChainParameters(
        Nr=int(ens["Nr"]), N=int(rc["N"]), Re=float(rc["Re"]), stiffness=case.stiffness,
        nu=float(rc["nu"]), dt=dt, t_end=float(ens["t_end"]),
        save_every=round(interval / dt), variant=variant,
        drag_law=drag_law_for(variant, rc.get("drag_law", "beads")))


def shard_settings(config: Mapping[str, Any], variant: str, case: EnsembleCase
                   ) -> dict[str, Any]:
    """The numerical settings a shard records (and that its merge checks agree)."""
    if variant == "thesis":
        return {"integrator": "explicit scheme of Appendix A (fibrepro.rodchain.simulate; "
                              "lockstep batches, fibrepro.rodchain.lockstep)",
                "dt": case.thesis_dt, "max_halvings": MAX_HALVINGS}
    c = corrected_integrator(config)
    return {"integrator": f"{c.method} on the ODE of fibrepro.rodchain.ode "
                          "(fibrepro.rodchain.integrate)",
            "rtol": c.rtol, "atol": c.atol}


def corrected_integrator(config: Mapping[str, Any]) -> Integrator:
    """The corrected variant's integrator, ``ensembles.corrected``."""
    return Integrator.from_config(config["ensembles"]["corrected"], "ensembles.corrected")


def _features(r: NDArray[np.float64], p: NDArray[np.float64], N: float
              ) -> dict[str, NDArray[np.float64]]:
    fit = fit_sine(r, p, N)
    w = tangent_waviness_integrals(p, fit.direction)
    return {"p_end_to_end": fit.direction, "end_to_end_length": fit.length,
            "A_over_L": fit.A_over_L, "beta": fit.beta,
            **{f"tangent_{k}": getattr(w, k) for k in TANGENT_INTEGRALS}}


def _thesis_fibre(config: Mapping[str, Any], case: EnsembleCase, p0: NDArray[np.float64],
                  fibre: int, halvings: int = 0) -> tuple[dict[str, NDArray[np.float64]], float]:
    """One fibre alone at ``thesis_dt / 2**halvings``, halving the step after an instability."""
    dt = case.thesis_dt / 2.0**halvings
    for halving in range(halvings, MAX_HALVINGS + 1):
        params = _parameters(config, "thesis", case, dt)
        try:
            ds, _ = solve(params, p0, THESIS)
        except RodChainUnstable as error:
            if halving == MAX_HALVINGS:
                raise RodChainUnstable(error.time, error.dt, error.step, error.omega_bound,
                                       fibre=fibre) from error
            dt /= 2.0
            continue
        return _features(ds.r.values, ds.p.values, params.N), dt
    raise AssertionError("unreachable")


def _thesis_fibres(config: Mapping[str, Any], case: EnsembleCase, p0: NDArray[np.float64],
                   fibres: NDArray[np.int64]) -> list[tuple[dict[str, Any], float]]:
    """These fibres at ``thesis_dt`` in lockstep batches; the unstable ones rerun alone.

    A fibre that goes unstable in the batch run is rerun from its start at half the step
    (:func:`_thesis_fibre`), exactly as if it had been run alone from the beginning: the
    lockstep kernel gives every fibre the one-fibre kernel's numbers.
    """
    params = _parameters(config, "thesis", case, case.thesis_dt)
    ds, _ = solve_many(params, p0, THESIS, unstable="mark")
    feats = _features(ds.r.values, ds.p.values, params.N)
    rows = {int(j): ({k: v[n] for k, v in feats.items()}, case.thesis_dt)
            for n, j in enumerate(ds.fibre.values)}
    return [rows[j] if j in rows else _thesis_fibre(config, case, p0[j], int(f), halvings=1)
            for j, f in enumerate(fibres)]


def _corrected_fibre(config: Mapping[str, Any], case: EnsembleCase, p0: NDArray[np.float64],
                     t: NDArray[np.float64], fibre: int
                     ) -> tuple[dict[str, NDArray[np.float64]], dict[str, int]]:
    params = _parameters(config, "corrected", case, float(config["rod_chain"]["dt"]))
    try:
        ds, stats = solve(params, p0, corrected_integrator(config), t_save=t,
                          body_vectors=False)
    except RodChainUnstable as error:
        raise RodChainUnstable(error.time, error.dt, error.step, error.omega_bound,
                               fibre=fibre) from error
    p = ds["p"].values
    work = {"n_steps": stats.n_steps, "n_rejected": int(stats.n_rejected or 0),
            "total_rhs": stats.total_rhs}
    return _features(rod_centres(p, params.N), p, params.N), work


def run_shard(config: Mapping[str, Any], variant: str, case: EnsembleCase, shard: int, *,
              threads: int = 1, progress: bool = True) -> xr.Dataset:
    """Run one shard and return its artifact (dimensions ``fibre``, ``time``, ``xyz``)."""
    if variant not in ("thesis", "corrected"):
        raise ValueError(f"variant must be 'thesis' or 'corrected', got {variant!r}")
    if isinstance(threads, bool) or not isinstance(threads, int) or threads < 1:
        raise ValueError(f"threads must be an integer >= 1, got {threads!r}")
    fibres = shard_fibres(config, variant, case, shard)
    p_all = initial_directions(config)[fibres]
    t = frame_times(config)
    rows: list[dict[str, NDArray[np.float64]]] = []
    per_fibre: dict[str, list[float]] = {}
    bar = tqdm(total=fibres.size, desc=f"{variant} {case.name} shard {shard}", unit="fibre",
               disable=None if progress else True, leave=False)
    start = time.perf_counter()
    if variant == "thesis":
        numba.set_num_threads(min(threads, numba.config.NUMBA_NUM_THREADS))
        chunk = BATCH * threads  # one lockstep batch per thread at a time
        for k in range(0, fibres.size, chunk):
            for feats, dt in _thesis_fibres(config, case, p_all[k:k + chunk],
                                            fibres[k:k + chunk]):
                rows.append(feats)
                per_fibre.setdefault("dt", []).append(dt)
            bar.update(min(chunk, fibres.size - k))
    else:
        for p0, f in zip(p_all, fibres, strict=True):
            feats, work = _corrected_fibre(config, case, p0, t, int(f))
            rows.append(feats)
            for key, value in work.items():
                per_fibre.setdefault(key, []).append(value)
            bar.update(1)
    bar.close()
    wall = time.perf_counter() - start
    # the run time goes to the log, not into the artifact (same inputs, same file)
    print(f"fibrepro: {variant} {case.name} shard {shard}: {fibres.size} fibres in "
          f"{wall:.1f} s", file=sys.stderr)
    return _dataset(config, variant, case, shard, fibres, p_all, t, rows, per_fibre)


_PER_FIBRE_ATTRS = {
    "dt": {"long_name": "time step used (explicit scheme)", "units": "1/gamma_dot"},
    "n_steps": {"long_name": "accepted integrator steps", "units": "1"},
    "n_rejected": {"long_name": "rejected integrator steps", "units": "1"},
    "total_rhs": {"long_name": "right-hand side evaluations, Jacobians included", "units": "1"},
}


def frame_attrs() -> dict[str, dict[str, str]]:
    """Units and long names of the per-frame variables."""
    return {
        "p_end_to_end": {"long_name": "unit end-to-end vector", "units": "1"},
        "end_to_end_length": {"long_name": "end-to-end distance", "units": "fibre radius a"},
        "A_over_L": {"long_name": "waviness A/L of the sine fit (Eqs. 4.1-4.4)", "units": "1"},
        "beta": {"long_name": "plane angle beta of the wave about x' (Fig. 4.1, Eq. 4.7)",
                 "units": "rad"},
        **{f"tangent_{k}": {"long_name": f"waviness integral {k} of Eq. 4.8 from the rod "
                                         "tangents (fibrepro.tangent_waviness)", "units": "1"}
           for k in TANGENT_INTEGRALS},
    }


def _dataset(config: Mapping[str, Any], variant: str, case: EnsembleCase, shard: int,
             fibres: NDArray[np.int64], p0: NDArray[np.float64], t: NDArray[np.float64],
             rows: list[dict[str, NDArray[np.float64]]], per_fibre: dict[str, list[float]]
             ) -> xr.Dataset:
    attrs = frame_attrs()
    data: dict[str, Any] = {}
    for name in FRAME_VARIABLES:
        stacked = np.stack([row[name] for row in rows])
        dims = ("fibre", "time", "xyz") if stacked.ndim == 3 else ("fibre", "time")
        data[name] = (dims, stacked, attrs[name])
    for name, values in per_fibre.items():
        data[name] = ("fibre", np.asarray(values), _PER_FIBRE_ATTRS[name])
    data["p0"] = (("fibre", "xyz"), p0, {"long_name": "initial direction", "units": "1"})
    ds = xr.Dataset(data, coords={
        "fibre": ("fibre", fibres, {"long_name": "fibre index in the ensemble's sample",
                                    "units": "1"}),
        "time": ("time", t, {"long_name": "time", "units": "1/gamma_dot (flow-time units)"}),
        "xyz": ("xyz", ["x1", "x2", "x3"], {"long_name": "Cartesian component (x1 flow, "
                                            "x2 vorticity, x3 gradient)", "units": "1"}),
    })
    sections = {s: config[s] for s in ("rod_chain", "ensembles")}
    ds.attrs.update(provenance_attrs(sections, **shard_settings(config, variant, case)))
    ds.attrs.update(variant=variant, case=case.name, stiffness=case.stiffness, shard=shard,
                    n_fibres=int(config["ensembles"]["n_fibres"]))
    return ds
