"""Validation (not in the thesis): the corrected chain under slender-body drag.

The drag law ``"slender_body"`` of :mod:`fibrepro.rodchain.drag` against the thesis's
beads, three ways:

* ``rigid``: the stiff straight chain in simple shear (explicit scheme, ``rod_chain.dt``,
  from ``e1``), its period between the first two downward crossings of ``p1`` against the
  derived rigid limit (:func:`fibrepro.rodchain.rigid_limit.slender_chain_period`) and
  against Eq. 2.10 at Eq. 2.8's aspect ratio, for each ``rigid_Nr``;
* ``growth``: the chain's linear bending rate in planar extension (Jacobian eigenvalue,
  :func:`fibrepro.figures.fig_validation_growth.linear_bending_rate`) against the
  continuum's (:mod:`fibrepro.elastica`) at the chain's own drag ratio ``r(ar)``, with
  ``mu = zeta_perp eps_dot L^4 / B`` of the slender-body drag
  (:func:`fibrepro.validation.mapping.stiffness_for_mu`), for each ``growth_Nr``;
* ``period``: the first-orbit period in simple shear at the thesis's stiffnesses
  (Figs. 3.2b and 4.3) with each drag law, the corrected variant integrated as
  ``rod_chain.corrected_integrator`` says.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import xarray as xr

import fibrepro.figures.common as fc
import fibrepro.figures.fig_validation_growth as vg
import fibrepro.figures.style as st
from fibrepro.elastica import chebyshev
from fibrepro.elastica.problem import ElasticaProblem
from fibrepro.elastica.thresholds import threshold
from fibrepro.figures.common import Finding, Measured, Quantity
from fibrepro.figures.single_fibre import downward_crossings, simulate_variant, steps_per_save
from fibrepro.flow import planar_extension_gradient
from fibrepro.jeffery import effective_aspect_ratio, jeffery_period
from fibrepro.provenance import figure_attrs
from fibrepro.rodchain import RodChainParameters, RodChainUnstable, simulate
from fibrepro.rodchain.drag import DRAG_LAWS
from fibrepro.rodchain.rigid_limit import chain_period, slender_chain_period
from fibrepro.validation import growth, mapping

NAME = "fig_validation_drag"
SECTIONS = ("rod_chain", NAME)
TITLE = "the rod chain with slender-body drag: rigid period, growth rates, flexible periods"

#: the simulated rigid chain must match its derived period to this relative difference:
#: the run against its own closed form, ten times the accuracy of a period read off a
#: run (the period figure's PERIOD_RESOLUTION), so that only a wrong derivation fails it
RIGID_TOLERANCE = 1e-3
#: the slender-body chain's rigid period counts as near Eq. 2.10 at Eq. 2.8 within this.
#: Chosen: the question is whether slender-body drag removes the bead chain's period
#: error, a factor of about two (Jeffery page); a fifth of the period is far tighter
#: than that and looser than the difference between a chain of rods and the continuum
#: fibre Eq. 2.8 fits
COX_TOLERANCE = 0.2
#: the slender-body chain's linear rate at its largest Nr within this relative error of
#: the continuum (of max(1, |sigma|)). Looser than fig_validation_growth's 2e-3 for the
#: beads: each rod's thickness resistance c_t (rodchain.drag), which the infinitely
#: slender continuum lacks, shifts the rates by O(c_t k^2 / zeta_perp), k the mode's
#: wavenumber in units of 1/a, i.e. O(ln(ar) / ar^2) with ar = Nr here
GROWTH_TOLERANCE = 1e-2
#: the drag law "changes the period" where slender-body over bead period is below this:
#: a 10 % change, ten times the period figure's DEPARTURE, so that the change is the
#: drag law's and not step or tolerance error
PERIOD_CHANGE = 0.9
#: the observed order of the slender-body chain's error over the last Nr pair at least
#: this: the chain is second order (the bead chain's order finding,
#: fig_validation_growth); 1.5 accepts a pair not yet in the asymptotic range and
#: rejects first order
GROWTH_ORDER = 1.5


def _kappa_extension() -> tuple[tuple[float, ...], ...]:
    return tuple(tuple(float(x) for x in row) for row in planar_extension_gradient(1.0))


def _first_period(ds: xr.Dataset) -> float:
    crossings = downward_crossings(ds["time"].values, ds["p_end_to_end"].values[:, 0])
    return float(crossings[1] - crossings[0]) if crossings.size >= 2 else float("nan")


def _rigid_period(chain: Mapping[str, Any], Nr: int, stiffness: float, drag_law: str,
                  save_interval: float) -> float:
    """The stiff chain's first period by the explicit scheme at ``rod_chain.dt`` from e1."""
    expected = chain_period(Nr) if drag_law == "beads" else slender_chain_period(Nr)
    dt = float(chain["dt"])
    params = RodChainParameters(Nr=Nr, N=1, Re=float(chain["Re"]), stiffness=stiffness,
                                nu=float(chain["nu"]), dt=dt, t_end=2.2 * expected,
                                save_every=steps_per_save(save_interval, dt),
                                variant="corrected", drag_law=drag_law)
    return _first_period(simulate(params, (1.0, 0.0, 0.0)))


def _growth(section: Mapping[str, Any]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Drag ratios (Nr), continuum and chain rates (Nr, mu) under slender-body drag."""
    rods = [int(n) for n in section["growth_Nr"]]
    mus = [float(m) for m in section["growth_mu"]]
    Re = float(section["growth_Re"])
    ratios = np.array([mapping.drag_ratio(float(n), "slender_body") for n in rods])
    continuum = np.full((len(rods), len(mus)), np.nan)
    linear = np.full_like(continuum, np.nan)
    for i, Nr in enumerate(rods):
        for j, mu in enumerate(mus):
            sigma, phi = growth.seed_shape(ElasticaProblem(mu, float(ratios[i])))
            continuum[i, j] = sigma.real
            params = RodChainParameters(
                Nr=Nr, N=1, Re=Re, kappa=_kappa_extension(), dt=1e-3, t_end=1.0,
                stiffness=mapping.stiffness_for_mu(mu, Nr, drag_law="slender_body"),
                variant="corrected", drag_law="slender_body")
            linear[i, j] = vg.linear_bending_rate(params,
                                                  growth.seeded_directions(Nr, phi, 1e-6))
    return ratios, continuum, linear


def _flexible_period(config: Mapping[str, Any], section: Mapping[str, Any], stiffness: float,
                     p0: np.ndarray, drag_law: str) -> float:
    """First-orbit period of the corrected chain at ``stiffness`` from ``p0``, NaN if none."""
    chain = config["rod_chain"]
    Nr = int(section["period_Nr"])
    rigid = chain_period(Nr) if drag_law == "beads" else slender_chain_period(Nr * int(chain["N"]))
    dt = float(chain["dt"])
    params = RodChainParameters(
        Nr=Nr, N=int(chain["N"]), Re=float(chain["Re"]), stiffness=stiffness,
        nu=float(chain["nu"]), dt=dt, t_end=float(section["periods"]) * rigid,
        save_every=steps_per_save(float(section["save_interval"]), dt), variant="corrected",
        drag_law=drag_law)
    try:
        return _first_period(simulate_variant(config, params, p0))
    except RodChainUnstable:
        return float("nan")


def compute(config: Mapping[str, Any]) -> xr.Dataset:
    """Rigid periods, growth rates and flexible periods with each drag law."""
    chain, section = config["rod_chain"], config[NAME]
    laws = list(DRAG_LAWS)
    rigid_rods = np.array(section["rigid_Nr"], dtype=int)
    interval = float(section["save_interval"])
    rigid = np.array([[_rigid_period(chain, int(n), float(section["rigid_stiffness"]), law,
                                     interval) for n in rigid_rods] for law in laws])
    derived = np.array([[chain_period(int(n)) for n in rigid_rods],
                        [slender_chain_period(int(n)) for n in rigid_rods]])
    cox = np.array([jeffery_period(effective_aspect_ratio(float(n))) for n in rigid_rods])
    ratios, continuum, linear = _growth(section)
    first_threshold = np.array([threshold(float(r), "even", 1) for r in ratios])
    stiff = np.array(section["period_stiffness"], dtype=float)
    starts = np.array(section["period_p0"], dtype=float)
    if starts.shape != (stiff.size, 3) or len(section["period_figure"]) != stiff.size or not (
            np.all(np.linalg.norm(starts, axis=1) > 0)):
        raise ValueError(f"{NAME}.period_p0 and {NAME}.period_figure must give one non-zero "
                         f"direction and one name per period_stiffness ({stiff.size})")
    starts = starts / np.linalg.norm(starts, axis=1, keepdims=True)
    flexible = np.array([[_flexible_period(config, section, float(e), starts[k], law)
                          for k, e in enumerate(stiff)] for law in laws])
    period = {"units": "1/gamma_dot"}
    rate = {"units": "eps_dot"}
    return xr.Dataset(
        {
            "rigid_period": (("drag_law", "rigid_Nr"), rigid, {
                **period, "long_name": "simulated first period of the stiff chain"}),
            "rigid_period_derived": (("drag_law", "rigid_Nr"), derived, {
                **period, "long_name": "derived rigid-limit period (rigid_limit)"}),
            "period_eq_2_8": ("rigid_Nr", cox, {
                **period, "long_name": "Eq. 2.10 at Eq. 2.8's ae = 1.24 ar / sqrt(ln ar)"}),
            "drag_ratio": ("growth_Nr", ratios, {
                "units": "1", "long_name": "slender-body drag ratio zeta_par / zeta_perp"}),
            "continuum_threshold": ("growth_Nr", first_threshold, {
                "units": "1", "long_name": "continuum's first threshold mu_1 at that ratio"}),
            "continuum": (("growth_Nr", "mu"), continuum, {
                **rate, "long_name": "continuum rate of the fastest even bending mode"}),
            "linear": (("growth_Nr", "mu"), linear, {
                **rate, "long_name": "slender-body chain's linear rate (Jacobian)"}),
            "flexible_period": (("drag_law", "case"), flexible, {
                **period, "long_name": "first-orbit period of the corrected chain"}),
            "case_stiffness": ("case", stiff, {"units": "1",
                                               "long_name": "stiffness E / (eta gamma_dot)"}),
            "case_figure": ("case", [str(x) for x in section["period_figure"]], {
                "units": "1", "long_name": "thesis figure the case belongs to"}),
        },
        coords={
            "drag_law": ("drag_law", laws, {"long_name": "drag law", "units": "1"}),
            "rigid_Nr": ("rigid_Nr", rigid_rods, {"long_name": "rods (ar = Nr)",
                                                  "units": "1"}),
            "growth_Nr": ("growth_Nr", np.array(section["growth_Nr"], dtype=int),
                          {"long_name": "rods (ar = Nr)", "units": "1"}),
            "mu": ("mu", np.array(section["growth_mu"], dtype=float),
                   {"long_name": "mu = zeta_perp eps_dot L^4 / B", "units": "1"}),
            "case": ("case", np.arange(stiff.size), {"long_name": "period case",
                                                     "units": "1"}),
        },
        attrs={
            "period_Nr": int(section["period_Nr"]),
            "threshold_half": threshold(0.5, "even", 1),
            **figure_attrs(f"{TITLE} (not in the thesis)", config, SECTIONS,
                           chebyshev_intervals=chebyshev.DEFAULT_N),
        },
    )


def render(ds: xr.Dataset, paths: list[str]) -> None:
    """(a) rigid period against Nr; (b) growth rates; (c) flexible periods by drag law."""
    n = ds["rigid_Nr"].values
    grid = np.arange(max(2, int(n.min())), int(n.max()) + 1)
    with st.rc():
        fig, axes = st.figure(3, 1, height=9.0)
        ax = axes[0, 0]
        ax.loglog(grid, [jeffery_period(effective_aspect_ratio(float(x))) for x in grid],
                  "k-", label="Eq. 2.10 at Eq. 2.8's $a_e$")
        for k, law in enumerate(ds["drag_law"].values):
            derived = chain_period(grid) if law == "beads" else slender_chain_period(grid)
            ax.loglog(grid, derived, "--", color=st.series(k), label=f"{law}, derived")
            ax.loglog(n, ds["rigid_period"].values[k], "o", mfc="none", color=st.series(k),
                      label=f"{law}, simulated")
        ax.set_xlabel("$N_r$ (= aspect ratio)")
        ax.set_ylabel(r"period $\dot\gamma T$")
        ax.set_title("(a) stiff chain in simple shear", loc="left")
        ax.legend(loc="center left", bbox_to_anchor=(1.0, 0.5))
        ax = axes[1, 0]
        mu = ds["mu"].values
        for i, Nr in enumerate(ds["growth_Nr"].values):
            r = float(ds["drag_ratio"].values[i])
            ax.plot(mu, ds["continuum"].values[i], "-", color=st.series(i), lw=1,
                    label=f"elastica, $r = {r:.3f}$")
            ax.plot(mu, ds["linear"].values[i], "o", mfc="none", color=st.series(i),
                    label=f"chain, $N_r = {Nr}$")
        ax.axhline(0.0, color="0.5", lw=0.6)
        ax.set(xscale="log", xlabel=r"$\mu$", ylabel=r"growth rate $\sigma / \dot\epsilon$")
        ax.set_title("(b) slender-body drag: even bending mode, planar extension", loc="left")
        ax.legend(loc="center left", bbox_to_anchor=(1.0, 0.5), ncol=2)
        ax = axes[2, 0]
        cases = [f"{f}\n{st.stiffness_label(float(e))}" for f, e in
                 zip(ds["case_figure"].values, ds["case_stiffness"].values, strict=True)]
        x = np.arange(len(cases))
        for k, law in enumerate(ds["drag_law"].values):
            ax.bar(x + 0.4 * (k - 0.5), ds["flexible_period"].values[k], width=0.4,
                   color=st.series(k), label=str(law))
        ax.set_xticks(x, cases)
        ax.set_ylabel(r"first-orbit period $\dot\gamma T$")
        ax.set_title(f"(c) corrected chain, $N_r = {ds.attrs['period_Nr']}$", loc="left")
        ax.legend(loc="center left", bbox_to_anchor=(1.0, 0.5))
        st.save(fig, paths)


def measure(ds: xr.Dataset) -> Measured:
    """Simulated against derived rigid periods; the slender chain's gap to Eq. 2.8's
    period at Nr >= 10; its growth-rate error at the largest Nr; the flexible periods'
    ratio slender / beads."""
    rigid, derived = ds["rigid_period"].values, ds["rigid_period_derived"].values
    cox = ds["period_eq_2_8"].values
    slender = list(ds["drag_law"].values).index("slender_body")
    beads = list(ds["drag_law"].values).index("beads")
    long = ds["rigid_Nr"].values >= 10
    gap = np.abs(rigid[slender] / cox - 1.0)
    e = vg.relative(ds["linear"].values, ds["continuum"].values)
    rods = ds["growth_Nr"].values.astype(float)
    order = (np.log(e[-2] / e[-1]) / np.log(rods[-1] / rods[-2]) if rods.size >= 2
             else np.full(e.shape[1], np.nan))
    ratio = ds["flexible_period"].values[slender] / ds["flexible_period"].values[beads]
    return {
        "corrected/rigid_deviation": fc.largest(np.abs(rigid[slender] / derived[slender] - 1)),
        "beads_rigid_deviation": fc.largest(np.abs(rigid[beads] / derived[beads] - 1)),
        "corrected/eq_2_8_gap": fc.largest(gap[long]) if long.any() else Quantity(np.nan),
        "corrected/eq_2_8_gap_falls": Quantity(float(np.all(np.diff(gap) < 0))),
        "beads_eq_2_8_ratio": (fc.smallest(rigid[beads][long] / cox[long]) if long.any()
                               else Quantity(np.nan)),
        "corrected/growth_error": fc.largest(e[-1]),
        "corrected/growth_order": fc.smallest(order),
        "corrected/period_ratio_min": fc.smallest(ratio),
        "corrected/period_ratio_max": fc.largest(ratio),
        "Nr_max": Quantity(float(ds["growth_Nr"].values[-1])),
    }


def judge(m: Measured) -> list[Finding]:
    """Derived rigid limit; nearness to Eq. 2.8's period; growth rates; flexible periods."""
    n = f"{m['Nr_max'].value:.0f}"
    converges = fc.all_of(fc.below(m["corrected/growth_error"], GROWTH_TOLERANCE),
                          fc.above(m["corrected/growth_order"], GROWTH_ORDER))
    return [
        Finding(claim="Validation (not in the thesis): with slender-body drag the stiff "
                      "chain turns with its derived Jeffery factor", variant="corrected",
                verdict=fc.below(m["corrected/rigid_deviation"], RIGID_TOLERANCE),
                criterion=f"largest relative period difference below {RIGID_TOLERANCE:g}",
                estimate=m["corrected/rigid_deviation"],
                measured=f"bead drag against its own limit: "
                         f"{m['beads_rigid_deviation'].value:.1e}"),
        Finding(claim="Validation: with slender-body drag the stiff chain's period is near "
                      "Eq. 2.10 at Eq. 2.8's aspect ratio, and nearer as Nr grows",
                variant="corrected",
                verdict=fc.all_of(fc.below(m["corrected/eq_2_8_gap"], COX_TOLERANCE),
                                  fc.above(m["corrected/eq_2_8_gap_falls"], 0.5)),
                estimate=m["corrected/eq_2_8_gap"],
                criterion=f"relative gap below {COX_TOLERANCE:g} for Nr >= 10, falling "
                          "with Nr",
                measured=f"the bead chain's period is {m['beads_eq_2_8_ratio'].value:.2f} "
                         "times Eq. 2.8's or more"),
        Finding(claim="Validation: the slender-body chain's bending growth rate converges "
                      "to the elastica's at its drag ratio",
                variant="corrected",
                verdict=converges, estimate=m["corrected/growth_error"],
                criterion=f"largest relative error over mu at Nr = {n} below "
                          f"{GROWTH_TOLERANCE:g}, observed order of the last Nr pair above "
                          f"{GROWTH_ORDER:g}",
                measured=f"smallest observed order {m['corrected/growth_order'].value:.2f}"),
        Finding(claim="Validation: the drag law changes the flexible fibre's period at the "
                      "thesis's stiffnesses (Figs. 3.2b, 4.3)",
                variant="corrected",
                verdict=fc.below(m["corrected/period_ratio_max"], PERIOD_CHANGE),
                estimate=m["corrected/period_ratio_max"],
                criterion=f"slender-body period over bead period below {PERIOD_CHANGE:g} in "
                          "every case",
                measured=f"ratios {m['corrected/period_ratio_min'].value:.2f} to "
                         f"{m['corrected/period_ratio_max'].value:.2f}"),
    ]


def _rigid_table(ds: xr.Dataset) -> str:
    """Markdown: the stiff chain's period by Nr, simulated and derived, each drag law."""
    laws = [str(x) for x in ds["drag_law"].values]
    head = ["Nr", *(f"{law}: simulated / derived" for law in laws), "Eq. 2.10 at Eq. 2.8",
            "slender / Eq. 2.8"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    slender = laws.index("slender_body")
    for i, n in enumerate(ds["rigid_Nr"].values):
        cells = [f"{ds['rigid_period'].values[k, i]:.2f} / "
                 f"{ds['rigid_period_derived'].values[k, i]:.2f}" for k in range(len(laws))]
        cox = float(ds["period_eq_2_8"].values[i])
        ratio = ds["rigid_period"].values[slender, i] / cox
        lines.append(f"| {n} | " + " | ".join(cells) + f" | {cox:.2f} | {ratio:.3f} |")
    return "\n".join(lines) + "\n"


def _period_table(ds: xr.Dataset) -> str:
    """Markdown: the first-orbit period at the thesis's stiffnesses with each drag law."""
    laws = [str(x) for x in ds["drag_law"].values]
    head = ["case", "E / (eta gamma_dot)", *laws, "slender / beads"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    T = ds["flexible_period"].values
    for c in range(ds.sizes["case"]):
        cells = [f"{T[k, c]:.1f}" for k in range(len(laws))]
        ratio = T[laws.index("slender_body"), c] / T[laws.index("beads"), c]
        lines.append(f"| {ds['case_figure'].values[c]} | {ds['case_stiffness'].values[c]:g} | "
                     + " | ".join(cells) + f" | {ratio:.2f} |")
    return (f"Corrected variant, Nr = {ds.attrs['period_Nr']}, first-orbit period in "
            "1/gamma_dot:\n\n" + "\n".join(lines) + "\n")


def _growth_table(ds: xr.Dataset) -> str:
    """Markdown: drag ratio, continuum threshold and the chain's error by Nr."""
    e = vg.relative(ds["linear"].values, ds["continuum"].values)
    head = ["Nr", "drag ratio", "continuum mu_1",
            *(f"error at mu = {m:g}" for m in ds["mu"].values)]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for i, n in enumerate(ds["growth_Nr"].values):
        lines.append(f"| {n} | {ds['drag_ratio'].values[i]:.3f} | "
                     f"{ds['continuum_threshold'].values[i]:.1f} | "
                     + " | ".join(f"{x:.1e}" for x in e[i]) + " |")
    return (f"Continuum first threshold at drag ratio 1/2: {ds.attrs['threshold_half']:.1f}; "
            "errors relative to max(1, |sigma|):\n\n" + "\n".join(lines) + "\n")


SNIPPETS = {"rigid": _rigid_table, "periods": _period_table, "growth": _growth_table}
