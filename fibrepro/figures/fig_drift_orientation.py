"""Not a thesis figure: does the orbit drift depend on the initial orientation?

Sec. 4.3 of the thesis says two things about the drift of flexible fibres' orbits that the
ensembles of Figs. 3.5 and 4.5 can test fibre by fibre:

* citing [22], that an orbit drifts toward ``C = infinity`` when its orbit constant is
  large (``C > 0.2``) and toward ``C = 0`` when it is small (``C < 0.05``);
* that "the orbit drifting of all the fibers indicates its independence of the initial
  orientations".

Per fibre of every stored ensemble (each variant and stiffness): the initial orbit
constant ``C0`` (Eq. 2.9 with the chain's own ``ae = sqrt(2 Nr^2 - 1)``, as for the
ensemble drift of :mod:`fibrepro.figures.ensemble_common`), the drift of the orbit angle
``psi = arctan C`` (median over the last ``DRIFT_WINDOW`` flow units minus its initial
value), and the direction of the drift: toward ``C = infinity`` when the median ``C`` of
that window is at least :data:`DRIFT_FACTOR` times ``C0``, toward ``C = 0`` when at most
``1 / DRIFT_FACTOR`` times, none otherwise (the single-fibre criterion of Fig. 4.3).
Fractions are counted over independent units: mirror pairs (equal ``C0``) count once, as
the mean of their two fibres.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import xarray as xr
from numpy.typing import NDArray

import fibrepro.figures.common as fc
import fibrepro.figures.ensemble_common as ec
import fibrepro.figures.style as st
from fibrepro.ensemble.design import case_id
from fibrepro.figures.common import Finding, Measured, Quantity, Verdict, Z
from fibrepro.jeffery import orbit_constant
from fibrepro.rodchain.rigid_limit import chain_effective_aspect_ratio

NAME = "fig_drift_orientation"
SECTIONS = ("rod_chain", "ensembles", NAME)
TITLE = "orbit drift of each fibre against its initial orbit constant"

#: the rule the thesis cites (Sec. 4.3, [22]): above C_HIGH toward infinity, below C_LOW
#: toward 0
C_HIGH, C_LOW = 0.2, 0.05
#: a fibre's drift has a direction when its late median C differs from C0 by this
#: factor: the criterion of Fig. 4.3's single fibres (for C between 0.1 and 5 a change
#: of the orbit angle arctan C by about 0.1 rad or more, the ensembles' DRIFT_MIN)
DRIFT_FACTOR = 2.0
#: "independent of the initial orientation": the share of fibres drifting toward
#: C = infinity differs between the large-C0 and the small-C0 class by less than this
#: (a quarter of the full 0-to-1 contrast the cited rule predicts)
EQUIVALENCE = 0.25
#: the classes of C0 compared
CLASSES = ("C0 < 0.05", "0.05 <= C0 <= 0.2", "C0 > 0.2")
DIRECTIONS = ("C = infinity", "none", "C = 0")


def ensembles_needed(config: Mapping[str, Any]) -> list[tuple[str, str]]:
    return ec.needed(config, [float(s) for s in config[NAME]["stiffness"]])


def per_fibre(t: NDArray[np.float64], p: NDArray[np.float64], p0: NDArray[np.float64],
              Nr: int) -> dict[str, NDArray[np.float64]]:
    """``C0``, the late median ``C``, and the drift of ``psi = arctan C`` of each fibre.

    ``p``: time x fibre x 3 end-to-end vectors; ``p0``: fibre x 3 initial directions.
    The window is the last :data:`fibrepro.figures.ensemble_common.DRIFT_WINDOW` flow
    units, as for the ensemble drift.
    """
    ae = float(chain_effective_aspect_ratio(Nr))
    C = orbit_constant(p, ae)
    late = t >= t[-1] - ec.DRIFT_WINDOW
    C0 = orbit_constant(p0, ae)
    C_late = np.median(C[late], axis=0)
    return {"C0": C0, "C_late": C_late,
            "psi_drift": np.arctan(C_late) - np.arctan(C0)}


def direction_codes(C0: NDArray[np.float64], C_late: NDArray[np.float64]
                    ) -> NDArray[np.float64]:
    """+1 toward ``C = infinity``, -1 toward ``C = 0``, 0 none (NaN for a missing fibre)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = C_late / C0
    code = np.where(ratio >= DRIFT_FACTOR, 1.0, np.where(ratio <= 1 / DRIFT_FACTOR, -1.0, 0.0))
    return np.where(np.isfinite(C0) & np.isfinite(C_late), code, np.nan)


def class_of(C0: NDArray[np.float64]) -> NDArray[np.int64]:
    """0, 1, 2 for the classes of :data:`CLASSES` (-1 for a missing fibre)."""
    out = np.where(C0 < C_LOW, 0, np.where(C0 > C_HIGH, 2, 1))
    return np.where(np.isfinite(C0), out, -1)


def compute(config: Mapping[str, Any], ensembles: ec.Ensembles) -> xr.Dataset:
    """Per (variant, stiffness, fibre): ``C0``, late median ``C``, drift of arctan C,
    direction; NaN where a variant ran fewer fibres (the thesis variant's subsamples)."""
    variants = fc.variants(config)
    cases = [case_id(float(s)) for s in config[NAME]["stiffness"]]
    Nr = int(config["ensembles"]["Nr"])
    n = max(ensembles[(v, c)].sizes["fibre"] for v in variants for c in cases)
    fields = {k: np.full((len(variants), len(cases), n), np.nan)
              for k in ("C0", "C_late", "psi_drift")}
    paired = np.zeros((len(variants), len(cases)), dtype=np.int64)
    for i, v in enumerate(variants):
        for j, c in enumerate(cases):
            ds = ensembles[(v, c)]
            p = ds.p_end_to_end.transpose("time", "fibre", "xyz").values
            got = per_fibre(ds.time.values, p, ds.p0.values, Nr)
            for k, x in got.items():
                fields[k][i, j, :x.size] = x
            paired[i, j] = int(bool(ds.attrs["paired"]))
    dims = ("variant", "case", "fibre")
    direction = direction_codes(fields["C0"], fields["C_late"])
    first = ensembles[(variants[0], cases[0])]
    return xr.Dataset(
        {"C0": (dims, fields["C0"], {"long_name": "initial orbit constant C0 (Eq. 2.9, "
                                     "the chain's ae)", "units": "1"}),
         "C_late": (dims, fields["C_late"], {
             "long_name": f"median orbit constant over the last {ec.DRIFT_WINDOW:g} flow "
                          "units", "units": "1"}),
         "psi_drift": (dims, fields["psi_drift"], {
             "long_name": "drift of the orbit angle arctan C: late median minus initial",
             "units": "rad"}),
         "direction": (dims, direction, {
             "long_name": f"drift direction: +1 C = infinity (late C >= {DRIFT_FACTOR:g} "
                          f"C0), -1 C = 0 (late C <= C0 / {DRIFT_FACTOR:g}), 0 none",
             "units": "1"}),
         "paired": (("variant", "case"), paired, {
             "long_name": "1: fibres k and k + n/2 are a mirror pair (one unit)",
             "units": "1"})},
        coords={"variant": ("variant", variants, fc.VARIANT),
                "case": ("case", cases, {"long_name": "stiffness label", "units": "1"}),
                "stiffness": ("case", [float(s) for s in config[NAME]["stiffness"]],
                              {"long_name": "fibre stiffness E/(eta gamma_dot)",
                               "units": "1"}),
                "fibre": ("fibre", np.arange(n), {"long_name": "fibre index", "units": "1"})},
        attrs={"figure": NAME, "Nr": Nr,
               "aspect_ratio": Nr * int(config["rod_chain"]["N"]),
               "drift_window": ec.DRIFT_WINDOW, "t_end": float(first.time.values[-1]),
               **ec.figure_attrs(f"Not in the thesis: {TITLE}", config, SECTIONS, ensembles)})


def _units(x: NDArray[np.float64], n: int, paired: bool) -> NDArray[np.float64]:
    """Independent units of the first ``n`` fibres (the rest is padding): with mirror
    pairs (``k``, ``k + n/2``: equal ``C0``, so in the same class) the pair means, else
    the fibres; NaN entries (fibres outside the class) dropped."""
    x = x[:n]
    if paired:
        x = 0.5 * (x[: n // 2] + x[n // 2: 2 * (n // 2)])
    return x[np.isfinite(x)]


def wilson(mean: float, n: int) -> tuple[float, float]:
    """Wilson score interval of a share ``mean`` of ``n`` units at ``Z`` (sensible at 0
    and 1, where ``mean +- Z SE`` collapses to a point); NaN bounds without units."""
    if n == 0:
        return float("nan"), float("nan")
    z2 = Z * Z
    centre = (mean + z2 / (2 * n)) / (1 + z2 / n)
    half = Z * np.sqrt(mean * (1 - mean) / n + z2 / (4 * n * n)) / (1 + z2 / n)
    return float(centre - half), float(centre + half)


def share(indicator: NDArray[np.float64], n: int, paired: bool
          ) -> tuple[float, float, float, int]:
    """Mean of a 0/1 indicator (NaN: not counted) over independent units, its
    :func:`wilson` interval and the unit count (NaN share and bounds with no unit)."""
    u = _units(indicator, n, paired)
    mean = float(u.mean()) if u.size else float("nan")
    return (mean, *wilson(mean, int(u.size)), int(u.size))


def difference(a: tuple[float, float, float, int], b: tuple[float, float, float, int]
               ) -> tuple[float, float, float]:
    """``a - b`` of two shares of independent classes with Newcombe's interval from their
    Wilson intervals (square-and-add of the distances to each bound)."""
    pa, la, ua, _ = a
    pb, lb, ub, _ = b
    d = pa - pb
    return (d, d - float(np.hypot(pa - la, ub - pb)), d + float(np.hypot(ua - pa, pb - lb)))


def class_shares(ds: xr.Dataset, variant: str, case: str) -> dict[str, Any]:
    """Per class of C0: units, and the share (with SE) of fibres drifting each way."""
    d = ds.sel(variant=variant, case=case)
    paired = bool(d.paired)
    n = int(np.isfinite(d.C0.values).sum())
    cls = class_of(d.C0.values)
    code = d.direction.values
    out: dict[str, Any] = {}
    for k, name in enumerate(CLASSES):
        inside = (cls == k) & np.isfinite(code)
        out[name] = {direction: share(np.where(inside, (code == sign).astype(float), np.nan),
                                      n, paired)
                     for sign, direction in zip((1.0, 0.0, -1.0), DIRECTIONS, strict=True)}
    return out


def _share_text(q: Measured, case: str, key: str) -> str:
    """``share [low, high] (n units)`` of one class, or ``no fibres``."""
    n = int(q[f"{case}_{key}_units"].value)
    lo, hi = q[f"{case}_{key}"].interval
    return (f"{q[f'{case}_{key}_share'].value:.2f} [{lo:.2f}, {hi:.2f}] ({n} units)" if n
            else "no fibres")


def _bounds(low: float, high: float) -> Quantity:
    """An interval ``[low, high]`` as a Quantity whose :attr:`Quantity.interval` it is
    (centre and half-width / Z): the Wilson and Newcombe intervals are not centred on the
    share itself, which the measured text gives."""
    return Quantity((low + high) / 2, (high - low) / (2 * Z))


def measure(ds: xr.Dataset) -> Measured:
    """Per case and variant: the shares of the cited rule's two classes drifting the
    stated way and the difference between the classes' shares drifting to C = infinity,
    each as its interval (raw shares alongside), and whether any fibre drifts."""
    out: Measured = {}
    for case in map(str, ds.case.values):
        E = float(ds.stiffness.sel(case=case))
        out[f"stiffness_{case}"] = Quantity(E)
        out[f"bent_{case}"] = Quantity(fc.bends(E, float(ds.attrs.get("aspect_ratio",
                                                                         ds.attrs["Nr"]))))
        for v in fc.variant_names(ds):
            s = class_shares(ds, v, case)
            for key, share in (("high", s[CLASSES[2]]["C = infinity"]),
                               ("low", s[CLASSES[0]]["C = 0"])):
                out[f"{v}/{case}_{key}"] = _bounds(share[1], share[2])
                out[f"{v}/{case}_{key}_share"] = Quantity(share[0])
                out[f"{v}/{case}_{key}_units"] = Quantity(float(share[3]))
            diff, low, high = difference(s[CLASSES[2]]["C = infinity"],
                                         s[CLASSES[0]]["C = infinity"])
            out[f"{v}/{case}_difference"] = _bounds(low, high)
            out[f"{v}/{case}_difference_value"] = Quantity(diff)
            out[f"{v}/{case}_drifting"] = Quantity(float(any(
                x[0] > 0 for row in s.values() for name, x in row.items() if name != "none")))
    return out


def independence(q: Quantity, drifting: bool) -> Verdict:
    """``holds`` when the interval of the class difference lies within +-EQUIVALENCE,
    ``does not hold`` when it clears 0, ``undecided`` otherwise or with no drift at all."""
    if not drifting:
        return "undecided"
    if fc.all_of(fc.below(q, EQUIVALENCE), fc.above(q, -EQUIVALENCE)) == "holds":
        return "holds"
    if "holds" in (fc.above(q, 0.0), fc.below(q, 0.0)):
        return "does not hold"
    return "undecided"


def judge(m: Measured) -> list[Finding]:
    """The cited C0 rule (both classes) and independence of the initial orientation, per
    stiffness and variant."""
    out: list[Finding] = []
    cases = {k.removeprefix("stiffness_"): q.value for k, q in m.items()
             if k.startswith("stiffness_")}
    for v, q in fc.by_variant(m).items():
        for case, E in cases.items():
            conv = fc.converged(v, m[f"bent_{case}"].value)

            rule = fc.all_of(fc.above(q[f"{case}_high"], 0.5), fc.above(q[f"{case}_low"], 0.5))
            out.append(Finding(
                claim=(f"At E/(eta gamma_dot) = {E:g}, orbits with C > {C_HIGH:g} drift toward "
                       f"C = infinity and orbits with C < {C_LOW:g} toward C = 0 (the rule "
                       "Sec. 4.3 cites from [22])."),
                variant=v, verdict=rule, estimate=q[f"{case}_low"],
                criterion=(f"in each class the share of fibres drifting the stated way (late "
                           f"median C at least {DRIFT_FACTOR:g} times larger or smaller than "
                           f"C0), Wilson interval (z = {Z:g}), above 1/2; the estimate is the "
                           f"C0 < {C_LOW:g} class's interval"),
                measured=(f"C0 > {C_HIGH:g}: share drifting to C = infinity "
                          f"{_share_text(q, case, 'high')}; C0 < {C_LOW:g}: share drifting "
                          f"to C = 0 {_share_text(q, case, 'low')}"),
                converged=conv))
            drifting = bool(q[f"{case}_drifting"].value)
            out.append(Finding(
                claim=(f"At E/(eta gamma_dot) = {E:g} the orbit drift does not depend on the "
                       "initial orientation (Sec. 4.3)."),
                variant=v, verdict=independence(q[f"{case}_difference"], drifting),
                estimate=q[f"{case}_difference"],
                criterion=(f"the share drifting to C = infinity in the C0 > {C_HIGH:g} class "
                           f"minus that in the C0 < {C_LOW:g} class, Newcombe's interval "
                           f"(z = {Z:g}): within +-{EQUIVALENCE:g} (holds), clear of 0 (does "
                           "not hold); undecided where no fibre drifts"),
                measured=(f"difference {q[f'{case}_difference_value'].value:+.2f}"
                          + ("" if drifting else "; no fibre drifts")),
                converged=conv))
    return out


def render(ds: xr.Dataset, paths: list[str]) -> None:
    """One panel per (stiffness, variant): each fibre's drift of arctan C against its
    arctan C0, coloured by direction; the rule's class limits as vertical lines."""
    variants, cases = list(ds.variant.values), list(ds.case.values)
    colours = {1.0: st.SERIES[1], 0.0: "0.6", -1.0: st.SERIES[0]}
    with st.rc():
        fig, axes = st.figure(len(cases), len(variants), height=2.2 * len(cases) + 1.0,
                              sharex=True, sharey=True)
        for i, c in enumerate(cases):
            for j, v in enumerate(variants):
                d, ax = ds.sel(case=c, variant=v), axes[i, j]
                x, y = np.arctan(d.C0.values), d.psi_drift.values
                for code, name in zip((1.0, 0.0, -1.0), DIRECTIONS, strict=True):
                    m = d.direction.values == code
                    ax.plot(x[m], y[m], ".", ms=2.5, color=colours[code],
                            label=f"to {name}" if name != "none" else "no direction")
                for limit in (C_LOW, C_HIGH):
                    ax.axvline(np.arctan(limit), color="k", lw=0.7, ls=":")
                ax.axhline(0.0, color="k", lw=0.5)
                ax.set_title(f"{v}: {st.stiffness_label(float(d.stiffness))}")
        for ax in axes[-1]:
            ax.set_xlabel(r"initial orbit angle $\arctan C_0$ [rad]")
        for ax in axes[:, 0]:
            ax.set_ylabel(r"drift of $\arctan C$ [rad]")
        st.legend_below(fig, ncol=3, markerscale=3)
        fig.suptitle(f"Not in the thesis: {TITLE}\n(dotted: $C = {C_LOW:g}$ and "
                     f"${C_HIGH:g}$)")
        st.save(fig, paths)
