"""Thesis Fig. 4.3: end-to-end vector of single fibres of several stiffnesses against time.

``Nr = 30`` rods (aspect ratio 30) starting straight along ``p0 = [1/2, 1/2, 1/sqrt(2)]``
(``theta = phi = pi/4``, Sec. 4.3) at ``E / (eta gamma_dot) = 2e5`` (the rigid fibre),
``1e4`` and ``5e3``, against Jeffery's rigid fibre of the same aspect ratio. The thesis
(Sec. 4.3) says

* the rigid rod chain is visually identical to Jeffery's fibre;
* before their orbits drift, the flexible fibres move periodically with a period that
  falls as the stiffness falls;
* the orbit of the 1e4 fibre drifts toward ``C = 0`` (p3 falls toward 0), that of the
  5e3 fibre toward ``C = infinity`` (p2 falls toward 0): the direction of the drift depends
  on the flexibility.

The same runs give the waviness of Fig. 4.4 (:mod:`fibrepro.figures.fig_4_4` derives its
artifact from this one, so the fibres are simulated once). Drift is measured with
Jeffery's orbit constant (Eq. 2.9) of the end-to-end vector, with the chain's own
effective aspect ratio ``sqrt(2 Nr^2 - 1)``: its median over each full period (from the
zero crossings of p3) against its initial value ``C0``.
"""

from __future__ import annotations

from collections.abc import Mapping
from itertools import pairwise
from typing import Any

import numpy as np
import xarray as xr

import fibrepro.figures.common as fc
import fibrepro.figures.single_fibre as sf
import fibrepro.figures.style as st
from fibrepro.buckling import critical_aspect_ratio
from fibrepro.figures.common import Finding, Measured, Quantity
from fibrepro.jeffery import orbit_constant
from fibrepro.provenance import figure_attrs
from fibrepro.rodchain import simulate
from fibrepro.shapes import listing_waviness, waviness

NAME = "fig_4_3"
SECTIONS = ("rod_chain", "fig_4_3")
TITLE = "end-to-end vector of single fibres of several stiffnesses"

#: "visually identical": largest |p - p_Jeffery| below this; particle inertia (Re = 0.1)
#: makes the rigid chain lag Jeffery's solution by about 0.06 flow units, up to ~0.065
#: in p during a flip, and a wrong period moves p by O(1)
SAME_TOL = 0.1
#: "the period falls": each softer fibre's period at least this fraction shorter than
#: the next stiffer one's. The fraction within which a number counts as converged
#: (common.CONVERGED_FRACTION) and the period figure's DEPARTURE: a smaller step could
#: be numerical error, and the period figure reads a departure at the same fraction
PERIOD_STEP = 0.01
#: a drift: the median orbit constant of the last full period differs from that of the
#: first full period by this factor (C fluctuates within a period and jumps at a fold,
#: so the trend between whole periods is measured, not single values). C runs from 0 to
#: infinity and is read as the orbit angle arctan C, so its drift is a ratio; for C
#: between 0.1 and 5 a factor 2 moves arctan C by about 0.1 rad or more, the ensembles'
#: DRIFT_MIN. With only two full periods the ratio rests on two medians, so a verdict
#: near the factor is fragile (the page says which)
DRIFT_FACTOR = 2.0
#: the thesis's reading of the drift (Sec. 4.3): stiffness -> direction
THESIS_DRIFT = {1.0e4: "C = 0", 5.0e3: "C = infinity"}
#: the ablation run: the listing's equations with only this correction applied
#: (``fixes=`` of :func:`fibrepro.rodchain.simulate`), to tell how much of the thesis
#: variant's period drop its twist formula makes
ABLATION = frozenset({"twist"})


def compute(config: Mapping[str, Any]) -> xr.Dataset:
    """Runs for every stiffness and variant: end-to-end vector, length, both waviness
    measures; Jeffery's solution with Eq. 2.8's ae and with the chain's shape factor."""
    sec = config["fig_4_3"]
    N = int(config["rod_chain"]["N"])
    Nr = int(sec["Nr"])
    stiffness = sf.as_list(sec["stiffness"])
    p0 = sf.unit(sec["p0"])
    names = fc.variants(config)
    fields: dict[str, list[list[np.ndarray]]] = {k: [] for k in (
        "p", "length", "shape", "listing", "refined", "shape_refined", "listing_refined")}
    time = np.empty(0)
    ratios = []
    for v in names:
        rows: dict[str, list[np.ndarray]] = {k: [] for k in fields}
        finer, ratio = sf.refined_config(config, v)
        ratios.append(ratio)
        for E in stiffness:
            run = {"Nr": Nr, "stiffness": E, "t_end": sec["t_end"],
                   "save_interval": sec["save_interval"], "variant": v}
            ds = sf.run(config, p0, **run)
            time = ds["time"].values
            r, p, u = ds["r"].values, ds["p"].values, ds["u"].values
            rows["p"].append(ds["p_end_to_end"].values)
            fine = sf.run(finer, p0, **run)
            rows["refined"].append(fine["p_end_to_end"].values)
            rows["shape_refined"].append(waviness(fine["r"].values, fine["p"].values, N))
            rows["listing_refined"].append(listing_waviness(
                fine["r"].values, fine["p"].values, fine["u"].values, N))
            rows["length"].append(ds["end_to_end_length"].values)
            rows["shape"].append(waviness(r, p, N))
            rows["listing"].append(listing_waviness(r, p, u, N))
        for k in fields:
            fields[k].append(rows[k])
    ablation = [simulate(sf.parameters(config, Nr=Nr, stiffness=E, t_end=sec["t_end"],
                                       save_interval=sec["save_interval"],
                                       variant="thesis"), p0, fixes=ABLATION
                         )["p_end_to_end"].values for E in stiffness]
    refs = sf.reference_attrs(Nr, N * Nr)
    dims = ("variant", "stiffness", "time")
    return xr.Dataset(
        {
            "p_end_to_end": ((*dims, "xyz"), np.array(fields["p"]), {
                "long_name": "unit end-to-end vector of the rod chain", "units": "1"}),
            "end_to_end_length": (dims, np.array(fields["length"]), {
                "long_name": "end-to-end distance", "units": "fibre radius a"}),
            "A_over_L": (dims, np.array(fields["shape"]), {
                "long_name": "waviness A/L of the sine fit to the shape (Eqs. 4.1-4.4, "
                             "fibrepro.shapes.waviness)", "units": "1"}),
            "A_over_L_listing": (dims, np.array(fields["listing"]), {
                "long_name": "waviness A/L as the Appendix B listing computes it, signs "
                             "from the body vectors u (fibrepro.shapes.listing_waviness)",
                "units": "1"}),
            "p_jeffery_eq_2_8": (("time", "xyz"), sf.jeffery(p0, time, refs["lambda_eq_2_8"]),
                                 {"long_name": "Jeffery with Eq. 2.8's ae of a cylinder of "
                                               "aspect ratio N Nr (the thesis's rigid fibre)",
                                  "units": "1"}),
            "p_jeffery_chain": (("time", "xyz"), sf.jeffery(p0, time, refs["lambda_chain"]), {
                "long_name": "Jeffery with the chain's shape factor 1 - 1/Nr^2",
                "units": "1"}),
            "p_end_to_end_refined": ((*dims, "xyz"), np.array(fields["refined"]), {
                "long_name": "the same end-to-end vector at the refined step (explicit "
                             "scheme) or tolerances (adaptive integrator)", "units": "1"}),
            "A_over_L_refined": (dims, np.array(fields["shape_refined"]), {
                "long_name": "A_over_L of the refined run", "units": "1"}),
            "A_over_L_listing_refined": (dims, np.array(fields["listing_refined"]), {
                "long_name": "A_over_L_listing of the refined run", "units": "1"}),
            "refinement_ratio": (("variant",), np.array(ratios), {
                "long_name": "how much finer the refined run is: step / 2 or tolerances "
                             "/ 10", "units": "1"}),
            "p_end_to_end_twist_fixed": (("stiffness", "time", "xyz"), np.array(ablation), {
                "long_name": "unit end-to-end vector of the listing's equations with only "
                             "the twist corrected (explicit scheme at rod_chain.dt)",
                "units": "1"}),
            "p0": (("xyz",), p0, {"long_name": "initial direction", "units": "1"}),
            "critical_aspect_ratio": (("stiffness",), np.array(
                [critical_aspect_ratio(E) for E in stiffness]), {
                "long_name": "critical buckle aspect ratio rc of Eq. 3.1", "units": "1"}),
        },
        coords={
            "variant": ("variant", names, fc.VARIANT),
            "stiffness": ("stiffness", np.asarray(stiffness), {
                "long_name": "fibre stiffness E / (eta gamma_dot)", "units": "1"}),
            "time": ("time", time, fc.TIME),
            "xyz": ("xyz", ["x1", "x2", "x3"], fc.XYZ),
        },
        attrs={
            "Nr": Nr, "aspect_ratio": N * Nr, **refs,
            **figure_attrs(f"Thesis Fig. 4.3: {TITLE}", config, SECTIONS,
                           **sf.numerical_settings(config)),
        },
    )


def render(ds: xr.Dataset, paths: list[str]) -> None:
    """p1, p2, p3 against time (rows), one column per variant: every stiffness and both
    Jeffery references (Eq. 2.8's cylinder, the chain's own shape factor)."""
    t = ds["time"].values
    variants = [str(v) for v in ds["variant"].values]
    with st.rc():
        fig, axes = st.figure(3, len(variants), height=7.0, sharex=True, sharey=True)
        for j, v in enumerate(variants):
            for c, ax in enumerate(axes[:, j]):
                for ref in fc.REFERENCES:
                    ax.plot(t, ds[f"p_jeffery_{ref}"].values[:, c], **st.jeffery(ref))
                for k, E in enumerate(ds["stiffness"].values):
                    ax.plot(t, ds["p_end_to_end"].sel(variant=v, stiffness=E).values[:, c],
                            **{**st.variant(v), "color": st.series(k)}, lw=1.1,
                            label=st.stiffness_label(E))
                ax.set_ylim(-1.05, 1.05)
                ax.set_title(f"({'abc'[c]}{j + 1}) {v} variant, $p_{c + 1}$", loc="left")
            axes[-1, j].set_xlabel(st.TIME)
        for c in range(3):
            axes[c, 0].set_ylabel(f"$p_{c + 1}$")
        axes[-1, 0].set_xlim(t[0], t[-1])
        st.legend_below(fig, ncol=3)
        fig.suptitle(f"{TITLE} ($N_r = {ds.attrs['Nr']}$, "
                     r"$\mathbf{p}_0 = [1/2, 1/2, 1/\sqrt{2}]$)")
        st.save(fig, paths)


def first_period(t: np.ndarray, p: np.ndarray) -> float:
    """The mean of the first full-period estimates ``c2 - c0`` of p1 and of p3 (zero
    crossings with hysteresis), NaN where neither crosses three times."""
    firsts = []
    for comp in (0, 2):
        c = sf.crossing_times(t, p[:, comp])
        if c.size >= 3:
            firsts.append(c[2] - c[0])
    return float(np.mean(firsts)) if firsts else float("nan")


def period_drop(ds: xr.Dataset) -> dict[str, Any]:
    """First periods of the flexible fibres per variant and of the twist-only ablation,
    against the rigid chain's (the stiffest run of the corrected variant, or of the first
    variant), and per flexible stiffness the share of the thesis variant's drop that the
    twist correction removes: ``(T_twist_fixed - T_thesis) / (T_rigid - T_thesis)``."""
    t = ds["time"].values
    stiff = sorted((float(E) for E in ds["stiffness"].values), reverse=True)
    names = [str(v) for v in ds["variant"].values]
    ref = "corrected" if "corrected" in names else names[0]
    rigid = first_period(t, ds["p_end_to_end"].sel(variant=ref, stiffness=stiff[0]).values)
    out: dict[str, Any] = {"rigid": rigid, "rigid_variant": ref, "flexible": stiff[1:],
                           "variants": {}, "twist_fixed": {}, "twist_share": {}}
    for v in names:
        out["variants"][v] = {E: first_period(t, ds["p_end_to_end"].sel(
            variant=v, stiffness=E).values) for E in stiff[1:]}
    for E in stiff[1:]:
        fixed = first_period(t, ds["p_end_to_end_twist_fixed"].sel(stiffness=E).values)
        out["twist_fixed"][E] = fixed
        if "thesis" in names:
            T = out["variants"]["thesis"][E]
            out["twist_share"][E] = (fixed - T) / (rigid - T)
    return out


def headline(ds: xr.Dataset) -> str:
    """One paragraph for the book's introduction: where Fig. 4.3's period drop comes from,
    every number read from the artifact."""
    d = period_drop(ds)
    periods = ", ".join
    parts = [f"Fig. 4.3's rigid chain ($E/\\eta\\dot\\gamma$ = {max(ds['stiffness'].values):.0e}, "
             f"{d['rigid_variant']} variant) turns in {d['rigid']:.0f} flow units, close to "
             f"its own Jeffery period ({ds.attrs['period_chain']:.0f}); Eq. 2.8's cylinder "
             f"of the same aspect ratio turns in {ds.attrs['period_eq_2_8']:.0f}: the "
             "free-draining chain (isotropic bead drag, no hydrodynamic interaction) turns "
             f"{ds.attrs['period_chain'] / ds.attrs['period_eq_2_8']:.1f} times too slowly."]
    for v, T in d["variants"].items():
        parts.append(f"First periods of the flexible fibres, {v} variant: " + periods(
            f"{x:.0f} at {E:.0e}" for E, x in T.items()) + ".")
    if d["twist_share"]:
        most = all(share > 0.5 for share in d["twist_share"].values())
        parts.insert(0, "**Most of the period drop comes from the listing's twist formula, "
                     "not from the fibres' flexibility.**" if most else
                     "**The listing's twist formula makes less than half of the period drop "
                     "at some stiffness.**")
        parts.append("With the listing's equations and only the twist angle corrected: "
                     + periods(f"{x:.0f} at {E:.0e}" for E, x in d["twist_fixed"].items())
                     + ", so the listing's twist formula makes " + periods(
                         f"{share:.0%} ({E:.0e})" for E, share in d["twist_share"].items())
                     + " of the thesis variant's drop from the rigid chain's period.")
    return " ".join(parts) + "\n"


def refinement(ds: xr.Dataset) -> str:
    """The page's sentence on the refined runs: per variant and stiffness the first
    period and the C ratio at the figure's step and at the refined one, every number from
    the artifact."""
    def how(v: str) -> str:
        ratio = float(ds["refinement_ratio"].sel(variant=v))
        return f"{v} variant at " + ("half the step" if v == "thesis" or ratio == sf.STEP_REFINE
                                     else f"the tolerances / {ratio:g}")

    def cell(v: str, E: float) -> str:
        d, f = drift(ds, v, E), drift(ds, v, E, "p_end_to_end_refined")
        return (f"{E:.0e}: first period {f['first_period']:.1f} instead of "
                f"{d['first_period']:.1f}, C ratio {_c_ratio(f):.3g} instead of "
                f"{_c_ratio(d):.3g}")

    stiff = sorted((float(x) for x in ds["stiffness"].values), reverse=True)
    return sf.refinement_by_stiffness(ds, stiff, cell, "The refined runs: ", how)


#: book snippets made from the artifact: ``_generated/fig_4_3_<key>.md``
SNIPPETS = {"headline": headline, "refinement": refinement}


def drift(ds: xr.Dataset, variant: Any, E: float, field: str = "p_end_to_end"
          ) -> dict[str, Any]:
    """Period and orbit drift of one run.

    ``first_period``: the mean of the first full-period estimate of p1 and of p3, before
    the orbit has drifted far; ``medians``: the median of C (Eq. 2.9, chain's ae) over each
    full period between every second zero crossing of p3; ``C0``: C of ``p0``;
    ``direction``: the trend from the first to the last full period ("undetermined" with
    fewer than two). ``field``: the run read (``p_end_to_end_refined``: the refined one).
    """
    t = ds["time"].values
    p = ds[field].sel(variant=variant, stiffness=E).values
    C = orbit_constant(p, ds.attrs["ae_chain"])
    C0 = float(orbit_constant(ds["p0"].values, ds.attrs["ae_chain"]))
    windows = sf.full_periods(sf.crossing_times(t, p[:, 2]))
    medians = [float(np.median(C[(t >= a) & (t < b)])) for a, b in windows]
    direction = "undetermined"
    if len(medians) >= 2:
        ratio = medians[-1] / medians[0]
        direction = ("C = 0" if ratio < 1 / DRIFT_FACTOR else
                     "C = infinity" if ratio > DRIFT_FACTOR else "none")
    return {"first_period": first_period(t, p),
            "period": sf.orientation_period(t, p)[0], "C0": C0, "medians": medians,
            "windows": windows, "direction": direction,
            "d_eq": float(np.max(np.linalg.norm(p - ds["p_jeffery_eq_2_8"].values, axis=-1))),
            "d_chain": float(np.max(np.linalg.norm(p - ds["p_jeffery_chain"].values,
                                                   axis=-1)))}


def stiffnesses(m: Measured) -> list[float]:
    """The stiffnesses measured, stiffest first (``stiffness_<k>`` entries of ``m``)."""
    return sorted((q.value for k, q in m.items() if k.startswith("stiffness_")), reverse=True)


def stiffness_entries(ds: xr.Dataset) -> tuple[list[float], Measured]:
    """The stiffnesses, stiffest first, and the measured entries every stiffness has: the
    span, ``stiffness_<k>`` and whether the fibre bends (``bent_<E>``)."""
    stiff = sorted((float(E) for E in ds["stiffness"].values), reverse=True)
    ar = float(ds.attrs["aspect_ratio"])
    out: Measured = {"span": Quantity(float(ds["time"].values[-1]))}
    for k, E in enumerate(stiff):
        out[f"stiffness_{k}"] = Quantity(E)
        out[f"bent_{E:g}"] = Quantity(fc.bends(E, ar))
    return stiff, out


def _c_ratio(d: Mapping[str, Any]) -> float:
    med = d["medians"]
    return med[-1] / med[0] if len(med) >= 2 else float("nan")


def measure(ds: xr.Dataset) -> Measured:
    """Per variant and stiffness: the first full period, the ratio of the median C of the
    last full period to that of the first, whether the fibre bends; for the stiffest,
    the largest distance from each Jeffery solution. Each with its numerical error from
    the same number of the refined run (:func:`fibrepro.figures.common.refined`)."""
    stiff, out = stiffness_entries(ds)
    for iv, v in enumerate(fc.variant_names(ds)):
        ratio = float(ds["refinement_ratio"].values[iv])
        for E in stiff:
            d, f = drift(ds, v, E), drift(ds, v, E, "p_end_to_end_refined")
            out[f"{v}/first_period_{E:g}"] = fc.refined(d["first_period"],
                                                        f["first_period"], ratio)
            out[f"{v}/C_ratio_{E:g}"] = fc.refined(_c_ratio(d), _c_ratio(f), ratio)
            out[f"{v}/C0_{E:g}"] = Quantity(d["C0"])
            if E == stiff[0]:
                out[f"{v}/distance_eq_2_8"] = fc.refined(d["d_eq"], f["d_eq"], ratio)
                out[f"{v}/distance_chain"] = fc.refined(d["d_chain"], f["d_chain"], ratio)
    return out


def _factor(q: Quantity) -> Quantity:
    """A drift's size as a factor >= 1 (the ratio or its inverse), its numerical error
    carried to first order (``num / q**2`` for the inverse)."""
    if not (np.isfinite(q.value) and q.value > 0):
        return Quantity(np.nan)
    if q.value >= 1.0:
        return q
    return Quantity(1.0 / q.value, 0.0, q.num / q.value**2)


def _shortening(a: Quantity, b: Quantity) -> Quantity:
    """``1 - b / a``, the relative shortening of a period ``a`` to ``b``, with the
    numerical errors of both carried to first order and added (they need not be
    independent)."""
    return Quantity(1.0 - b.value / a.value, 0.0,
                    abs(b.num / a.value) + abs(b.value * a.num / a.value**2))


def judge(m: Measured) -> list[Finding]:
    """Rigid = Jeffery?; period falls with stiffness; drift directions."""
    stiff = stiffnesses(m)
    rigid, flexible = stiff[0], stiff[1:]
    span = m["span"].value
    bent = any(m[f"bent_{E:g}"].value for E in flexible)
    out = []
    for v, q in fc.by_variant(m).items():
        out.append(fc.jeffery_finding(
            q, "distance_", SAME_TOL,
            claim=(f"The rigid rod chain (E/(eta gamma_dot) = {rigid:.0e}) moves visually "
                   "identically to Jeffery's rigid fibre of the same aspect ratio "
                   "(Sec. 4.3)."),
            variant=v, bent=m[f"bent_{rigid:g}"].value,
            criterion=(f"largest |p - p_Jeffery| over {span:g} flow units below {SAME_TOL} "
                       "(the inertial lag at Re = 0.1 accounts for up to 0.065)"),
            measured=(f"{q['distance_eq_2_8'].value:.3f} from Eq. 2.8's cylinder, "
                      f"{q['distance_chain'].value:.3f} from the chain's lambda")))
        T = [q[f"first_period_{E:g}"].value for E in stiff]
        steps = [_shortening(a, b) for a, b in pairwise(
            q[f"first_period_{E:g}"] for E in stiff)]
        shortest = min(steps, key=lambda x: x.value) if all(
            np.isfinite(x.value) for x in steps) else Quantity(np.nan)
        out.append(Finding(
            claim=("Before their orbits drift, the fibres move periodically with a period "
                   "that decreases as the stiffness decreases (Sec. 4.3)."),
            variant=v, verdict=fc.above(shortest, PERIOD_STEP),
            estimate=shortest,
            criterion=(f"the smallest relative shortening of the first full period from "
                       f"one stiffness to the next softer one above {PERIOD_STEP:.0%}"),
            measured="first full periods " + ", ".join(
                f"{x:.1f} at {E:.0e}" for x, E in zip(T, stiff, strict=True)),
            converged=fc.converged_numbers(v, bent, shortest)))
        for E, expected in THESIS_DRIFT.items():
            if E not in stiff:
                continue
            ratio = q[f"C_ratio_{E:g}"]
            out.append(Finding(
                claim=(f"The orbit of the fibre with E/(eta gamma_dot) = {E:.0e} drifts "
                       f"toward {expected} (Sec. 4.3)."),
                variant=v,
                verdict=(fc.below(ratio, 1 / DRIFT_FACTOR) if expected == "C = 0"
                         else fc.above(ratio, DRIFT_FACTOR)),
                estimate=ratio,
                criterion=(f"ratio of the median orbit constant C of the last full period "
                           f"to that of the first within {span:g} flow units "
                           + (f"below 1/{DRIFT_FACTOR:g}" if expected == "C = 0"
                              else f"above {DRIFT_FACTOR:g}")),
                measured=f"C0 = {q[f'C0_{E:g}'].value:.3f}",
                converged=fc.converged_numbers(v, m[f"bent_{E:g}"].value, ratio)))
        if len(flexible) >= 2:
            drifts = [_factor(q[f"C_ratio_{E:g}"]) for E in flexible]
            factors = [x.value for x in drifts]
            # directions: is the ratio above or below 1 (NaN if any is not measured)
            sides = [q[f"C_ratio_{E:g}"].value > 1 for E in flexible]
            directions = (Quantity(float(len(set(sides)))) if np.all(np.isfinite(factors))
                          else Quantity(np.nan))
            smallest = (min(drifts, key=lambda x: x.value) if np.all(np.isfinite(factors))
                        else Quantity(np.nan))
            out.append(Finding(
                claim=("Fibres of the same aspect ratio and start drift in different "
                       "directions depending on their flexibility (Sec. 4.3)."),
                variant=v,
                verdict=fc.all_of(fc.above(smallest, DRIFT_FACTOR),
                                  fc.above(directions, 1.5)),
                estimate=smallest,
                criterion=(f"every flexible fibre's drift factor (the C ratio or its "
                           f"inverse) above {DRIFT_FACTOR:g}, and the directions not all "
                           "the same"),
                measured="C ratios " + ", ".join(
                    f"{q[f'C_ratio_{E:g}'].value:.3g} at {E:.0e}" for E in flexible),
                converged=fc.converged_numbers(v, bent, smallest)))
    return out

