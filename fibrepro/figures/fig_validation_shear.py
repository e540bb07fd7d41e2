"""Validation, simple shear: the stiffness at which a seeded chain starts to buckle.

Not a thesis figure. For each aspect ratio and rod-chain variant, a straight chain in the
compressional quarter of simple shear, seeded with a small bend, is run through the quarter
(:mod:`fibrepro.validation.onset`); the onset is the stiffness at which the seeded bend's
growth factor crosses ``growth_factor``, bracketed by bisection in ``log E`` (the bracket is
the numerical error). Compared with:

* the steady threshold: ``E = 96 ar^4 / mu1``, the continuum's first threshold ``mu1`` held
  at shear's peak compression ``eps_dot = 1/2`` (:mod:`fibrepro.validation.mapping`);
* the quasi-static continuum: the elastica's growth rate integrated along the rigid orbit
  (:func:`fibrepro.validation.onset.quasi_static_onset`), the same rule and start angle;
* thesis Eq. 3.1 (Forgacs & Mason; :func:`fibrepro.buckling.critical_stiffness`).

The chain models are the ``variant`` coordinate (:func:`models`): ``rod_chain.variants``,
the corrected variant once per drag law of ``drag_laws`` (``"corrected"`` with the beads,
``"corrected, slender-body"``); each model's steady and quasi-static references are the
elastica's at its own drag law (:func:`fibrepro.validation.onset.references`), and its
bisection starts from ``bracket`` in units of its own steady threshold.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np
import xarray as xr

import fibrepro.figures.common as fc
import fibrepro.figures.style as st
from fibrepro.buckling import critical_stiffness
from fibrepro.figures.common import Finding, Measured, Quantity
from fibrepro.provenance import figure_attrs
from fibrepro.validation import onset

NAME = "fig_validation_shear"
SECTIONS = (NAME, "rod_chain")
TITLE = "onset of buckling in simple shear against the elastica and Eq. 3.1"

#: the corrected chain's onset must lie within this relative distance of the quasi-static
#: continuum's (chosen: the quasi-static rate ignores the mode's own adjustment time, of
#: order 1/sigma against a growth window of a few flow units)
QUASI_STATIC_TOLERANCE = 0.25


#: the thesis variant's onset counts as converged in the step when halving it moves the
#: growth factor at the onset by less than this (relative): the fraction within which
#: the project counts a number as converged (common.CONVERGED_FRACTION)
DT_TOLERANCE = 1e-2


def _dt_check(run: onset.ShearRun, variants: list[str], ars: np.ndarray, low: np.ndarray,
              high: np.ndarray, phi: Any) -> float:
    """Relative change of the thesis variant's growth factor at its onset (largest aspect
    ratio, bracket's geometric mean) when its step is halved; NaN if not computed."""
    if "thesis" not in variants:
        return float("nan")
    v = variants.index("thesis")
    E = math.sqrt(low[v, -1] * high[v, -1])
    if not math.isfinite(E):
        return float("nan")
    f1, dt = onset.growth_factor(run, int(ars[-1]), E, "thesis", phi)
    f2, _ = onset.growth_factor(run._replace(thesis_dt=0.5 * dt), int(ars[-1]), E, "thesis",
                                phi)
    return abs(f2 / f1 - 1.0)


def models(config: Mapping[str, Any], section: Mapping[str, Any]) -> list[onset.ChainModel]:
    """The chain models of a shear figure: ``rod_chain.variants``, the corrected variant
    once per drag law of the section's ``drag_laws`` (:func:`~.onset.chain_models`)."""
    return onset.chain_models(fc.variants(config), section["drag_laws"])


def reference_table(ars: np.ndarray, laws: list[str], G: float, theta0: float
                    ) -> dict[str, np.ndarray]:
    """The continuum's references per (drag law, aspect ratio) (:func:`~.onset.references`)
    and Eq. 3.1 per aspect ratio, as the artifact's variables."""
    refs = [[onset.references(float(a), law, G, theta0) for a in ars] for law in laws]
    out = {key: np.array([[getattr(r, key) for r in row] for row in refs])
           for key in onset.References._fields}
    out["eq_3_1"] = critical_stiffness(ars.astype(float))
    return out


def reference_variables(refs: dict[str, np.ndarray], what: str) -> dict[str, Any]:
    """The reference variables of an artifact (``what``: the quasi-static line's name)."""
    stiff = {"units": "E / (eta gamma_dot)"}
    dims = ("drag_law", "aspect_ratio")
    return {
        "steady": (dims, refs["steady"], {**stiff, "long_name": "4 zeta_perp (2 ar)^4 / "
                                          "(2 mu1) (96 ar^4 / mu1 with the beads): continuum "
                                          "threshold at shear's peak compression held steady"}),
        "quasi_static": (dims, refs["quasi_static"], {**stiff, "long_name": what}),
        "drag_ratio": (dims, refs["drag_ratio"], {"units": "1", "long_name":
                                                  "zeta_par / zeta_perp of the chain"}),
        "mu1": (dims, refs["mu1"], {"units": "1", "long_name": "first threshold of the "
                                    "elastica at the chain's drag ratio"}),
        "m0_star": (dims, refs["m0_star"], {"units": "1", "long_name": "peak mu of the "
                                            "quasi-static continuum onset"}),
        "eq_3_1": (("aspect_ratio",), refs["eq_3_1"], {
            **stiff, "long_name": "thesis Eq. 3.1: stiffness whose critical buckle "
                                  "aspect ratio is ar"}),
    }


def model_coords(chain: list[onset.ChainModel], laws: list[str]) -> dict[str, Any]:
    """The ``variant`` coordinate of the chain models, its rod-chain variant and drag law,
    and the ``drag_law`` coordinate of the references."""
    return {
        "variant": ("variant", [m.name for m in chain], {
            "long_name": "rod-chain model: variant, and drag law where not the beads",
            "units": "1"}),
        "rod_chain_variant": ("variant", [m.variant for m in chain], fc.VARIANT),
        "variant_drag_law": ("variant", [m.drag_law for m in chain], {
            "long_name": "drag law of the model (fibrepro.rodchain.drag)", "units": "1"}),
        "drag_law": ("drag_law", laws, {"long_name": "drag law of the references",
                                        "units": "1"}),
    }


def own(ds: xr.Dataset, key: str) -> np.ndarray:
    """Reference ``key`` of each model's own drag law, ``(variant, aspect_ratio)``."""
    laws = [str(x) for x in ds["drag_law"].values]
    return np.stack([ds[key].values[laws.index(str(law))]
                     for law in ds["variant_drag_law"].values])


def compute(config: Mapping[str, Any]) -> xr.Dataset:
    """Onset brackets per (model, aspect ratio); the references per (drag law, aspect
    ratio) and Eq. 3.1."""
    section = config[NAME]
    run = onset.shear_run(section, config["rod_chain"])
    chain = models(config, section)
    laws = list(dict.fromkeys(m.drag_law for m in chain))
    ars = np.array(section["aspect_ratios"], dtype=int)
    G = float(section["growth_factor"])
    lo_f, hi_f = (float(x) for x in section["bracket"])
    n_bis = int(section["bisections"])
    refs = reference_table(ars, laws, G, run.theta0)
    phi = onset.seed_mode()
    n_eval = 2 + n_bis
    low = np.full((len(chain), ars.size), np.nan)
    high = np.full_like(low, np.nan)
    e_stiff = np.full((len(chain), ars.size, n_eval), np.nan)
    e_factor = np.full_like(e_stiff, np.nan)
    for v, model in enumerate(chain):
        steady = refs["steady"][laws.index(model.drag_law)]
        for i, ar in enumerate(ars):
            def factor(E: float, ar: int = int(ar), m: onset.ChainModel = model) -> float:
                return onset.growth_factor(run, ar, E, m.variant, phi, m.drag_law)[0]
            b = onset.bisect_onset(factor, lo_f * steady[i], hi_f * steady[i], G, n_bis)
            low[v, i], high[v, i] = b.low, b.high
            for k, (E, f) in enumerate(b.evaluated):
                e_stiff[v, i, k], e_factor[v, i, k] = E, f
    variants = [m.name for m in chain]
    dt_check = _dt_check(run, variants, ars, low, high, phi)
    stiff = {"units": "E / (eta gamma_dot)"}
    return xr.Dataset(
        {
            "onset_low": (("variant", "aspect_ratio"), low, {
                **stiff, "long_name": "softer end of the onset bracket (buckles)",
                "nan_means": "the starting bracket did not straddle the onset"}),
            "onset_high": (("variant", "aspect_ratio"), high, {
                **stiff, "long_name": "stiffer end of the onset bracket (does not buckle)",
                "nan_means": "the starting bracket did not straddle the onset"}),
            "evaluated_stiffness": (("variant", "aspect_ratio", "evaluation"), e_stiff, {
                **stiff, "long_name": "stiffness of each bisection run",
                "nan_means": "not evaluated (bisection stopped)"}),
            "evaluated_factor": (("variant", "aspect_ratio", "evaluation"), e_factor, {
                "units": "1", "long_name": "growth factor of the seeded bend at that stiffness",
                "nan_means": "not evaluated, or every step halving was unstable"}),
            **reference_variables(refs, "4 zeta_perp (2 ar)^4 / (2 m0*): quasi-static "
                                        "continuum onset"),
        },
        coords={
            **model_coords(chain, laws),
            "aspect_ratio": ("aspect_ratio", ars, {"long_name": "aspect ratio N Nr",
                                                   "units": "1"}),
            "evaluation": ("evaluation", np.arange(n_eval), {
                "long_name": "run number: the bracket's two ends, then the bisections",
                "units": "1"}),
        },
        attrs={
            "growth_factor": G,
            "thesis_dt_change": dt_check,
            "Nr": run.Nr,
            **figure_attrs(f"{TITLE} (not in the thesis)", config, SECTIONS,
                           corrected="Radau IIA (fibrepro.rodchain.integrators)",
                           thesis="explicit scheme at rod_chain.dt, halved up to "
                                  f"{run.max_halvings} times on instability"),
        },
    )


def _onset(ds: xr.Dataset) -> tuple[np.ndarray, np.ndarray]:
    """Geometric mean of each bracket and its half-width (variant, aspect_ratio)."""
    lo, hi = ds["onset_low"].values, ds["onset_high"].values
    return np.sqrt(lo * hi), 0.5 * (hi - lo)


#: the line styles of the references of each drag law (steady, quasi-static)
REFERENCE_STYLES = {"beads": ("k-", "k--"), "slender_body": ("-", "--")}
#: colour of the slender-body references and of the model (no variant colour of its own)
SLENDER_COLOUR = "0.45"


def reference_lines(ax: Any, ds: xr.Dataset) -> None:
    """The steady and quasi-static elastica lines of each drag law and Eq. 3.1 on log axes,
    over the artifact's aspect ratios: the beads' lines scale as ``ar^4`` exactly, the
    slender-body lines (``ar^4 zeta_perp(ar)`` over a threshold at ``r(ar)``) are drawn
    through the artifact's aspect ratios."""
    ars = ds["aspect_ratio"].values
    grid = np.linspace(ars.min(), ars.max(), 100)
    for k, law in enumerate(str(x) for x in ds["drag_law"].values):
        styles = REFERENCE_STYLES.get(law, ("-", "--"))
        name = "" if law == "beads" else f", {law.replace('_', '-')} drag"
        for key, style, label in zip(("steady", "quasi_static"), styles,
                                     (rf"elastica, steady ($\mu_1$){name}",
                                      f"elastica, quasi-static in shear{name}"), strict=True):
            y = ds[key].values[k]
            if law == "beads":
                ax.plot(grid, y[0] / ars[0] ** 4 * grid**4, style, lw=1.0, label=label)
            else:
                ax.plot(ars, y, style, color=SLENDER_COLOUR, lw=1.0, label=label)
    ax.plot(grid, critical_stiffness(grid), "r-.", lw=1.0, label="thesis Eq. 3.1")
    ax.set(xscale="log", yscale="log")


def model_style(name: str) -> dict[str, Any]:
    """Colour and line style of a chain model: its variant's, grey dotted for a drag law
    other than the beads."""
    if ", " in name:
        return {"color": SLENDER_COLOUR, "ls": ":"}
    props = st.variant(name)
    return {"color": props["color"], "ls": props["ls"]}


#: the marker of each chain model on the shear figures
MARKS = {"corrected": "o", "thesis": "x"}


def render(ds: xr.Dataset, paths: list[str]) -> None:
    """(a) growth factor against stiffness per run; (b) onset stiffness against ar."""
    ars = ds["aspect_ratio"].values
    steady = own(ds, "steady")
    with st.rc():
        fig, axes = st.figure(2, 1, height=8.5)
        ax = axes[0, 0]
        for v, variant in enumerate(fc.variant_names(ds)):
            for i, ar in enumerate(ars):
                E = ds["evaluated_stiffness"].values[v, i] / steady[v, i]
                f = ds["evaluated_factor"].values[v, i]
                order = np.argsort(E)
                ax.loglog(E[order], f[order], marker=MARKS.get(variant, "s"), mfc="none",
                          color=st.series(i), ls=model_style(variant)["ls"], lw=0.8,
                          label=f"{variant}, $a_r = {ar}$")
        ax.axhline(float(ds.attrs["growth_factor"]), color="k", ls=":", lw=1.0,
                   label="onset factor $G$")
        ax.set(xlabel=r"$E / E_{steady}$ (each model's own steady threshold)",
               ylabel="growth factor of the seeded bend")
        ax.set_title("(a) seeded runs through the compressional quarter", loc="left")
        ax.legend(loc="center left", bbox_to_anchor=(1.0, 0.5), ncol=2)
        ax = axes[1, 0]
        est, half = _onset(ds)
        for v, variant in enumerate(fc.variant_names(ds)):
            ax.errorbar(ars * (1.0 + 0.02 * v), est[v], yerr=half[v],
                        fmt=MARKS.get(variant, "s"), capsize=3,
                        color=model_style(variant)["color"], label=f"rod chain, {variant}")
        reference_lines(ax, ds)
        ax.set(xlabel="aspect ratio $a_r$", ylabel=r"onset stiffness $E / \eta\dot\gamma$")
        ax.set_title("(b) onset of buckling in simple shear", loc="left")
        ax.legend(loc="center left", bbox_to_anchor=(1.0, 0.5))
        st.save(fig, paths)


def onsets(ds: xr.Dataset) -> str:
    """The onset brackets by model beside the references of each drag law and Eq. 3.1, per
    aspect ratio (markdown table for the page), then each drag law's thresholds."""
    names = fc.variant_names(ds)
    laws = [str(x) for x in ds["drag_law"].values]
    refs = [(f"{what}, {law.replace('_', '-')}", key, k) for k, law in enumerate(laws)
            for what, key in (("steady", "steady"), ("quasi-static", "quasi_static"))]
    head = ("| ar | " + " | ".join(f"onset, {v}" for v in names) + " | "
            + " | ".join(f"{label} elastica" for label, *_ in refs) + " | Eq. 3.1 |")
    rows = [head, "|" + "---|" * (len(names) + len(refs) + 2)]
    for i, ar in enumerate(ds["aspect_ratio"].values):
        cells = [f"[{ds['onset_low'].values[v, i]:.4g}, {ds['onset_high'].values[v, i]:.4g}]"
                 for v in range(len(names))]
        cells += [f"{ds[key].values[k, i]:.4g}" for _, key, k in refs]
        rows.append(f"| {ar} | " + " | ".join(cells) + f" | {ds['eq_3_1'].values[i]:.4g} |")
    G = float(ds.attrs["growth_factor"])
    notes = []
    for k, law in enumerate(laws):
        r, mu1, m0 = (ds[key].values[k] for key in ("drag_ratio", "mu1", "m0_star"))
        if law == "beads":
            notes.append(f"beads (drag ratio 1): $\\mu_1 = {mu1[0]:.2f}$, quasi-static onset at "
                         f"peak $\\mu = m_0^* = {m0[0]:.1f} = {m0[0] / mu1[0]:.2f}\\,\\mu_1$")
        else:
            notes.append(f"{law.replace('_', '-')} drag (drag ratio {r[0]:.3f} at "
                         f"$a_r = {ds['aspect_ratio'].values[0]}$ to {r[-1]:.3f}): "
                         f"$\\mu_1$ {mu1[0]:.2f} to {mu1[-1]:.2f}, $m_0^*/\\mu_1$ "
                         f"{m0[0] / mu1[0]:.2f} to {m0[-1] / mu1[-1]:.2f}")
    return ("\n".join(rows) + "\n\nStiffnesses $E/\\eta\\dot\\gamma$; " + "; ".join(notes)
            + f"; growth factor {G:g}.\n")


def drag_change(ds: xr.Dataset) -> str:
    """What the drag law changes in the onset (markdown for the page): per aspect ratio
    each model's onset over Eq. 3.1's stiffness, and each other drag law's onset over the
    beads' (corrected variant)."""
    names = fc.variant_names(ds)
    est, _ = _onset(ds)
    eq = ds["eq_3_1"].values
    others = [v for v, n in enumerate(names) if ", " in n]
    if "corrected" not in names or not others:
        return "Only the bead drag was run.\n"
    c = names.index("corrected")
    head = ("| ar | " + " | ".join(f"{n}: onset / Eq. 3.1" for n in names) + " | "
            + " | ".join(f"{names[v]} / corrected" for v in others) + " |")
    rows = [head, "|" + "---|" * (1 + len(names) + len(others))]
    for i, ar in enumerate(ds["aspect_ratio"].values):
        cells = [f"{est[v, i] / eq[i]:.3g}" for v in range(len(names))]
        cells += [f"{est[v, i] / est[c, i]:.3g}" for v in others]
        rows.append(f"| {ar} | " + " | ".join(cells) + " |")
    return ("Onset stiffness (bracket's geometric mean) over Eq. 3.1's, and the drag laws' "
            "onsets against each other:\n\n" + "\n".join(rows) + "\n")


#: markdown the book includes as ``_generated/fig_validation_shear_<key>.md``
SNIPPETS = {"onsets": onsets, "drag_change": drag_change}


def _ratio(ds: xr.Dataset, v: int, reference: np.ndarray, pick: Any) -> Quantity:
    """``pick`` (largest or smallest) over aspect ratios of onset / reference; num: the
    bracket's half-width over the reference, divided by Z so that the interval is the
    bracket (a bound, not a standard error)."""
    est, half = _onset(ds)
    r, w = est[v] / reference, half[v] / reference
    if not np.all(np.isfinite(r)):
        return Quantity(float("nan"))
    k = int(pick(r))
    return Quantity(float(r[k]), 0.0, float(w[k]) / fc.Z)


def _law_ratio(ds: xr.Dataset, v: int, c: int) -> Quantity:
    """Largest over aspect ratios of model ``v``'s onset over model ``c``'s (brackets'
    geometric means); num: half the width of the ratio's bound ``[low_v / high_c,
    high_v / low_c]`` over Z, so that the interval covers it."""
    lo, hi = ds["onset_low"].values, ds["onset_high"].values
    est, _ = _onset(ds)
    r = est[v] / est[c]
    if not np.all(np.isfinite(r)):
        return Quantity(float("nan"))
    k = int(np.argmax(r))
    width = max(hi[v, k] / lo[c, k] - r[k], r[k] - lo[v, k] / hi[c, k])
    return Quantity(float(r[k]), 0.0, float(width) / fc.Z)


def measure(ds: xr.Dataset) -> Measured:
    """Per model, over aspect ratios: the largest onset over Eq. 3.1's stiffness, the
    largest onset over its own steady threshold, the largest relative distance from its
    own quasi-static continuum; for each drag law other than the beads, the largest onset
    over the bead chain's (corrected variant)."""
    out: Measured = {}
    names = fc.variant_names(ds)
    steady, quasi = own(ds, "steady"), own(ds, "quasi_static")
    est, half = _onset(ds)
    for v, variant in enumerate(names):
        out[f"{variant}/over_eq_3_1"] = _ratio(ds, v, ds["eq_3_1"].values, np.argmax)
        out[f"{variant}/over_steady"] = _ratio(ds, v, steady[v], np.argmax)
        d = np.abs(est[v] / quasi[v] - 1.0)
        if np.all(np.isfinite(d)):
            k = int(np.argmax(d))
            out[f"{variant}/from_quasi_static"] = Quantity(float(d[k]), 0.0,
                                                           float(half[v, k] / quasi[v, k]) / fc.Z)
        else:
            out[f"{variant}/from_quasi_static"] = Quantity(float("nan"))
        if ", " in variant and "corrected" in names:
            out[f"{variant}/over_beads"] = _law_ratio(ds, v, names.index("corrected"))
    out["growth_factor"] = Quantity(float(ds.attrs["growth_factor"]))
    out["thesis_dt_change"] = Quantity(float(ds.attrs["thesis_dt_change"]))
    return out


def _below(q: Mapping[str, Quantity], key: str, tol: float, *, claim: str, variant: str,
           criterion: str, measured: str = "", converged: fc.Converged = "n/a") -> Finding:
    """The finding that ``q[key]`` (its estimate) lies below ``tol``."""
    return Finding(claim=claim, variant=variant, verdict=fc.below(q[key], tol),
                   estimate=q[key], criterion=criterion, measured=measured,
                   converged=converged)


def judge(m: Measured) -> list[Finding]:
    """Per model: below Eq. 3.1 (the thesis's rigid-fibre statement); softer than its steady
    threshold; a corrected model at its quasi-static continuum; another drag law's onset
    softer than the beads'."""
    G = f"{m['growth_factor'].value:g}"
    change = m["thesis_dt_change"].value
    out: list[Finding] = []
    for variant, q in fc.by_variant(m).items():
        converged: fc.Converged = ("yes" if variant != "thesis" or change < DT_TOLERANCE
                                   else "no")
        out += [
            _below(q, "over_eq_3_1", 1.0, variant=variant, converged=converged,
                   claim="Sec. 3.2: a fibre below the critical buckle aspect ratio (Eq. 3.1) "
                         "is effectively rigid and moves as Jeffery's fibre",
                   criterion="largest onset stiffness over Eq. 3.1's, over ar, below 1 (no "
                             "chain stiffer than Eq. 3.1's buckles)",
                   measured=f"onset: a 1e-4 seeded bend grows by more than {G} through the "
                            "compressional quarter"),
            _below(q, "over_steady", 1.0, variant=variant, converged=converged,
                   claim="Validation (not in the thesis): transient compression in shear "
                         "needs a softer fibre than the steady threshold",
                   criterion="largest onset over the model's own steady threshold "
                             "(96 ar^4 / mu1 with the beads), over ar, below 1"),
        ]
        if variant != "thesis":
            out.append(_below(
                q, "from_quasi_static", QUASI_STATIC_TOLERANCE, variant=variant,
                claim="Validation: the corrected chain's onset in shear is the quasi-static "
                      "elastica's",
                criterion=f"largest relative distance over ar, from the elastica at the "
                          f"model's own drag, below {QUASI_STATIC_TOLERANCE:g}"))
        if "over_beads" in q:
            out.append(_below(
                q, "over_beads", 1.0, variant=variant,
                claim="Validation: slender-body drag moves the shear onset to softer fibres "
                      "than the bead drag",
                criterion="largest onset over the corrected bead chain's, over ar, below 1 "
                          "(interval: the two brackets)"))
    return out
