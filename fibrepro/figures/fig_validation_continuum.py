"""Validation, continuum side: growth rates and thresholds of the compressed elastica.

Not a thesis figure. The linearised free-free elastica in planar extension
(:mod:`fibrepro.elastica`) for the rod chain's isotropic drag (``zeta_par / zeta_perp = 1``,
:mod:`fibrepro.validation.mapping`) and for local slender-body drag (``1/2``): the
leading rates of each parity against ``mu`` by both discretisations, and the first
thresholds. Becker & Shelley (2001, Phys. Rev. Lett. 87, 198301) measure a fibre in shear
with ``eta_bar = 8 pi mu_f gamma_dot L^4 / (c E)`` (``mu_f`` the viscosity,
``c = -ln(eps^2 e)``, ``E`` the bending rigidity); local slender-body drag is
``zeta_perp = 8 pi mu_f / c`` with ratio 1/2, and on the compressional axis the
compression rate is ``gamma_dot / 2``, so ``eta_bar = 2 mu`` (:data:`BECKER_SHELLEY_FACTOR`).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import xarray as xr

import fibrepro.figures.common as fc
import fibrepro.figures.style as st
from fibrepro.elastica import chebyshev, finite_difference
from fibrepro.elastica import thresholds as th
from fibrepro.elastica.problem import PARITIES, ElasticaProblem
from fibrepro.figures.common import Finding, Measured, Quantity, log_grid
from fibrepro.provenance import figure_attrs

NAME = "fig_validation_continuum"
SECTIONS = (NAME,)
TITLE = "growth rates and buckling thresholds of the compressed elastica"

#: ``eta_bar`` of Becker & Shelley over ``mu`` (module docstring)
BECKER_SHELLEY_FACTOR = 2.0
#: relative agreement required of the two discretisations (Chebyshev collocation and
#: finite differences). Chosen ten times tighter than the tightest comparison of the
#: chain with this continuum (fig_validation_growth's threshold tolerances, 1e-3), so
#: that the reference's own error cannot decide a chain's verdict
AGREEMENT = 1e-4


def compute(config: Mapping[str, Any]) -> xr.Dataset:
    """Leading rates on the ``mu`` grid by both methods and the threshold sequence."""
    section = config[NAME]
    ratios = np.array(section["drag_ratios"], dtype=float)
    mus = log_grid(section["mu"])
    n_rates = int(section["rates"])
    n_thr = int(section["thresholds"])
    rates = np.full((2, ratios.size, 2, mus.size, n_rates), np.nan)
    thr = np.full((2, ratios.size, n_thr), np.nan)
    thr_parity = np.full((ratios.size, n_thr), "", dtype=object)
    for ir, r in enumerate(ratios):
        for ip, parity in enumerate(PARITIES):
            for im, mu in enumerate(mus):
                problem = ElasticaProblem(float(mu), float(r))
                rates[0, ir, ip, im] = chebyshev.eigenvalues(problem, parity=parity)[
                    :n_rates].real
                rates[1, ir, ip, im] = finite_difference.eigenvalues(
                    problem, n=int(section["fd_intervals"]), count=n_rates,
                    parity=parity).real
        seq = th.threshold_sequence(float(r), n_thr, rtol=1e-9)
        for k, (mu_k, parity, mode) in enumerate(seq):
            thr[0, ir, k] = mu_k
            thr_parity[ir, k] = f"{parity} {mode}"
            thr[1, ir, k] = th.threshold(float(r), parity, mode, "finite_difference",
                                         bracket=(0.999 * mu_k, 1.001 * mu_k), rtol=1e-7,
                                         n=int(section["fd_intervals"]))
    methods = ["chebyshev", "finite_difference"]
    return xr.Dataset(
        {
            "rate": (("discretisation", "drag_ratio", "parity", "mu", "order"), rates, {
                "long_name": "real part of the growth rates of each parity, largest first",
                "units": "eps_dot"}),
            "threshold": (("discretisation", "drag_ratio", "k"), thr, {
                "long_name": "mu at which the k-th bending mode (both parities) turns "
                             "unstable", "units": "1"}),
            "threshold_mode": (("drag_ratio", "k"), thr_parity.astype(str), {
                "long_name": "parity and number of the mode of each threshold",
                "units": "1"}),
        },
        coords={
            "discretisation": ("discretisation", methods, {
                "long_name": "discretisation of the eigenproblem", "units": "1"}),
            "drag_ratio": ("drag_ratio", ratios, {"long_name": "zeta_par / zeta_perp",
                                                  "units": "1"}),
            "parity": ("parity", list(PARITIES), {"long_name": "mode parity in s",
                                                  "units": "1"}),
            "mu": ("mu", mus, {"long_name": "mu = zeta_perp eps_dot L^4 / B", "units": "1"}),
            "order": ("order", np.arange(1, n_rates + 1), {
                "long_name": "rank of the rate within its parity", "units": "1"}),
            "k": ("k", np.arange(1, n_thr + 1), {"long_name": "threshold number",
                                                 "units": "1"}),
        },
        attrs={
            **figure_attrs(f"{TITLE} (not in the thesis)", config, SECTIONS,
                           chebyshev_intervals=chebyshev.DEFAULT_N,
                           fd_intervals=int(section["fd_intervals"]),
                           fd_extrapolation="Richardson from n and 2n",
                           becker_shelley_factor=BECKER_SHELLEY_FACTOR),
        },
    )


def render(ds: xr.Dataset, paths: list[str]) -> None:
    """Leading bending rates against mu, both parities and drag ratios, thresholds marked."""
    mu = ds["mu"].values
    with st.rc():
        fig, axes = st.figure(1, ds.sizes["drag_ratio"], height=3.8, sharey=True)
        for ir, ax in enumerate(axes[0]):
            for ip, parity in enumerate(ds["parity"].values):
                for io in range(1, min(3, ds.sizes["order"])):
                    ax.plot(mu, ds["rate"].values[0, ir, ip, :, io], "-", color=st.series(ip),
                            lw=1.5 if io == 1 else 0.8,
                            label=f"{parity}, Chebyshev" if io == 1 else None)
                    ax.plot(mu[::3], ds["rate"].values[1, ir, ip, ::3, io], "o", mfc="none",
                            color=st.series(ip), ms=4,
                            label=f"{parity}, finite differences" if io == 1 else None)
            for mu_k in ds["threshold"].values[0, ir]:
                ax.axvline(mu_k, color="0.6", lw=0.7, ls=":")
            ax.axhline(0.0, color="k", lw=0.6)
            ax.set_xscale("log")
            ax.set_ylim(-20, 15)
            ax.set_xlabel(r"$\mu = \zeta_\perp \dot\epsilon L^4 / B$")
            ax.set_title(rf"$\zeta_\parallel/\zeta_\perp = {float(ds['drag_ratio'][ir]):g}$")
        axes[0, 0].set_ylabel(r"growth rate $\sigma / \dot\epsilon$")
        st.legend_below(fig, ncol=2)
        fig.suptitle(f"{TITLE} (rigid modes not shown)")
        st.save(fig, paths)


def _ratio_index(ds: xr.Dataset, ratio: float) -> int | None:
    hits = np.flatnonzero(np.isclose(ds["drag_ratio"].values, ratio))
    return int(hits[0]) if hits.size else None


def becker_shelley(ds: xr.Dataset) -> str:
    """``eta_bar = 2 mu_1`` at drag ratio 1/2, for the page (markdown)."""
    half = _ratio_index(ds, 0.5)
    if half is None:
        return "(drag ratio 1/2 not computed)"
    mu1 = float(ds["threshold"].values[0, half, 0])
    return (f"$\\mu_1 = {mu1:.2f}$ at $\\zeta_\\parallel/\\zeta_\\perp = 1/2$, i.e. "
            f"$\\bar\\eta = 2\\mu_1 = {BECKER_SHELLEY_FACTOR * mu1:.2f}$")


#: markdown the book includes as ``_generated/fig_validation_continuum_<key>.md``
SNIPPETS = {"becker_shelley": becker_shelley}


def measure(ds: xr.Dataset) -> Measured:
    """Largest relative differences of the two discretisations (rates, thresholds); the
    first thresholds at drag ratio 1 and whether the first is the even C mode."""
    cheb, fd = ds["rate"].values[0], ds["rate"].values[1]
    rel = np.abs(fd - cheb) / np.maximum(1.0, np.abs(cheb))
    thr = ds["threshold"].values
    out: Measured = {
        "rate_difference": fc.largest(rel.ravel()),
        "threshold_difference": fc.largest(np.abs(thr[1] / thr[0] - 1).ravel()),
        "rates_compared": Quantity(float(rel.size)),
    }
    one = _ratio_index(ds, 1.0)
    if one is not None:
        out["first_is_even"] = Quantity(float(ds["threshold_mode"].values[one, 0] == "even 1"))
        for k in range(ds.sizes["k"]):
            out[f"mu_{k + 1}"] = Quantity(float(thr[0, one, k]))
    return out


def judge(m: Measured) -> list[Finding]:
    """The discretisations agree to four digits; the C mode buckles first."""
    out = [Finding(
        claim="Validation (not in the thesis): the two discretisations of the elastica "
              "eigenproblem agree to four digits",
        variant="-",
        verdict=fc.all_of(fc.below(m["rate_difference"], AGREEMENT),
                          fc.below(m["threshold_difference"], AGREEMENT)),
        estimate=m["rate_difference"],
        criterion=f"largest relative difference of the rates and of the thresholds below "
                  f"{AGREEMENT:g}",
        measured=f"{m['rates_compared'].value:.0f} rates compared; thresholds differ by at "
                 f"most {m['threshold_difference'].value:.1e}")]
    if "first_is_even" in m:
        seq = ", ".join(f"{q.value:.1f}" for k, q in sorted(m.items()) if k.startswith("mu_"))
        out.append(Finding(
            claim="Validation: with the rod chain's isotropic drag the straight fibre buckles "
                  "first in the even (C-shaped) mode",
            variant="-", verdict=fc.above(m["first_is_even"], 0.5),
            estimate=m["mu_1"],
            criterion="the first threshold's mode is the first even bending mode",
            measured=f"thresholds mu = {seq} (even and odd modes alternate)"))
    return out
