"""Validation, rod-chain side: the bending mode's growth rate against the elastica.

Not a thesis figure. A chain of ``Nr`` rods (``N = 1``) lies along the compressional axis of
planar extension (``eps_dot = 1``), its stiffness set so that its ``mu``
(:func:`fibrepro.validation.mapping.stiffness_for_mu`) takes each value of the grid. Three
measurements of the growth rate of the even (C-shaped) bending mode:

* ``linear``: the corrected chain's own linear rate, the eigenvalue of its Jacobian at the
  straight state (:func:`fibrepro.validation.growth.linear_rates`) whose eigenvector bends
  the chain like the seeded shape, for every ``Nr``;
* ``fit``: seeded runs (:mod:`fibrepro.validation.growth`) of the corrected variant (Radau
  IIA) and of the thesis variant (its explicit scheme) for the ``fit_Nr``, the rate fitted
  after the rigid motion is removed, with the fit's standard error;
* the continuum's rate for the chain's isotropic drag (:mod:`fibrepro.elastica`).

The chain's own buckling threshold (:mod:`fibrepro.validation.threshold`): the ``mu`` where
the linear rate crosses zero, for every ``Nr``, and where the fitted rate of each variant
does, for the ``fit_Nr``; against the continuum's first threshold ``mu1``
(:func:`fibrepro.elastica.thresholds.threshold`).

Shear's compressional quarter (:mod:`fibrepro.validation.held_shear`): the corrected chain
held at 45 degrees (in the strain part of simple shear, where it is at rest), ``held_Nr``
rods of ``held_ar / held_Nr`` beads, seeded and fitted at each ``held_mu``, against the
continuum's rate at ``eps_dot = gamma_dot / 2`` and against half the chain's own
planar-extension linear rate at the same ``Nr``.

The continuum is inertialess and the chain is not (``Re``, Sec. 2.3.4): a rod's rotation
relaxes in ``4 Re / (3 pi)`` flow units, which shifts a rate ``sigma`` by about
``sigma * 4 Re / (3 pi)``. The convergence study runs at a small ``Re``; the thesis's
``Re`` is shown by a sweep of the linear rate over ``Re``.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import xarray as xr

import fibrepro.figures.common as fc
import fibrepro.figures.style as st
from fibrepro.elastica import chebyshev
from fibrepro.elastica import thresholds as continuum_thresholds
from fibrepro.elastica.problem import ElasticaProblem
from fibrepro.figures.common import Finding, Measured, Quantity
from fibrepro.flow import planar_extension_gradient
from fibrepro.provenance import figure_attrs
from fibrepro.rodchain import ode
from fibrepro.rodchain.parameters import RodChainParameters
from fibrepro.rodchain.simulate import RodChainUnstable
from fibrepro.validation import growth, held_shear, mapping, threshold

NAME = "fig_validation_growth"
SECTIONS = (NAME,)
TITLE = "growth rate of the rod chain's bending mode against the elastica"

VARIANTS = ("corrected", "thesis")
#: a Jacobian eigenvector counts as the seeded mode when its shape correlates this well
SHAPE_CORRELATION = 0.9
#: an eigenvector's direction block below this fraction of its norm is round-off
SHAPE_ROUNDOFF = 1e-8
#: the corrected chain at its largest Nr must be within this relative error of the
#: continuum (of max(1, |sigma|)). A stated choice, a fifth of a percent of the rate;
#: that the chain converges to the elastica is tested by the order finding (ORDER_MIN to
#: ORDER_MAX), so moving this bound moves only this finding's verdict
TOLERANCE = 2e-3
#: "second order in 1/Nr": the observed order of the chain's error against the elastica
#: over the largest Nr pair lies between these; half an order either side of 2 accepts a
#: pair not yet in the asymptotic range while rejecting first and third order
ORDER_MIN, ORDER_MAX = 1.5, 2.5
#: the rate fitted to a seeded corrected run against the chain's linear (Jacobian) rate:
#: half of TOLERANCE, so that a fit that passes cannot decide the chain-against-continuum
#: finding; the fit's standard errors (in the finding) are the noise it must clear
FIT_DEVIATION = 1e-3
#: the thesis variant's fitted rate against the corrected chain's linear rate: ten times
#: FIT_DEVIATION, room for the explicit scheme's step error at its configured step, which
#: the corrected chain's Radau runs do not have; the 1e-6-seed findings look for a failure
#: of another kind (the listing's acos angle zeroes a bend that small)
THESIS_DEVIATION = 1e-2
#: how many times the explicit scheme's step is halved on instability
MAX_HALVINGS = 4
#: root-finding tolerance on log mu: Jacobian rates (smooth) and fitted rates (whose
#: standard errors, about 1e-7, move the zero by about 1e-6 of mu)
LINEAR_XTOL, FIT_XTOL = 1e-9, 1e-6
#: the corrected chain's threshold at its largest Nr must be within this relative distance
#: of the continuum's mu1 (chosen: the rate tolerance TOLERANCE over d sigma / d ln mu,
#: about 4 at mu1, is 5e-4; twice that)
THRESHOLD_TOLERANCE = 1e-3
#: a threshold root-found on seeded fits must be within this relative distance of the
#: corrected chain's Jacobian threshold at the same Nr (chosen: a fitted rate within 1e-3
#: of the linear one, TOLERANCE of the fits' finding, moves the zero by about 2.5e-4)
FIT_THRESHOLD_TOLERANCE = 1e-3
#: the held chain's fitted rate against half its planar-extension linear rate (chosen: a
#: 1e-4 seed grown by e^5 and the next even mode's decay move the fit by about 1e-3)
HELD_TOLERANCE = 5e-3
#: the held chain's fitted rate against the continuum's (chosen: the chain's own
#: discretisation error at Nr = 20 in planar extension is about 4e-3, panel b)
HELD_CONTINUUM_TOLERANCE = 1e-2


def _kappa() -> tuple[tuple[float, ...], ...]:
    return tuple(tuple(float(x) for x in row) for row in planar_extension_gradient(1.0))


def _params(Nr: int, mu: float, Re: float, variant: str, dt: float, t_end: float,
            frames: int) -> RodChainParameters:
    save_every = max(1, round(t_end / (frames - 1) / dt))
    return RodChainParameters(Nr=Nr, N=1, Re=Re, stiffness=mapping.stiffness_for_mu(mu, Nr),
                              kappa=_kappa(), dt=dt, t_end=save_every * (frames - 1) * dt,
                              save_every=save_every, variant=variant)


def linear_bending_rate(params: RodChainParameters, seeded: np.ndarray) -> float:
    """The chain's Jacobian eigenvalue of largest real part that bends it like ``seeded``.

    Among the real eigenvalues whose eigenvector lies in the plane of bending (its x2
    direction components carry more than :data:`SHAPE_CORRELATION` of the norm of the
    direction and twist blocks: not an out-of-plane rotation; the centre of mass is left
    out, since under slender-body drag a bending mode drags it along) and is more than
    round-off (:data:`SHAPE_ROUNDOFF` of the whole vector: not a translation), bends
    (less than 1e3 of it is the rigid rotation, a straight line) and
    correlates with the seeded shape better than :data:`SHAPE_CORRELATION`. NaN if none.
    """
    sigma, vectors = growth.linear_eigenpairs(params)
    layout = ode.Layout(params.Nr)
    shape = growth.bending_shape(seeded)
    best = float("nan")
    for k in range(sigma.size):
        if abs(sigma[k].imag) > 1e-9 * max(1.0, abs(sigma[k])):
            continue
        v = vectors[:, k].real
        dp = np.zeros((params.Nr, 3))
        dp[:, 1] = v[layout.p][1::3]
        rest = np.concatenate([v[layout.p], v[layout.theta]])
        bent = growth.bending_shape(dp)
        if (not np.linalg.norm(dp) > SHAPE_CORRELATION * np.linalg.norm(rest)
                or np.linalg.norm(dp) < SHAPE_ROUNDOFF * np.linalg.norm(v)
                or np.linalg.norm(bent) < 1e-3 * np.linalg.norm(growth.joint_displacements(dp))):
            continue
        correlation = abs(bent @ shape) / (np.linalg.norm(bent) * np.linalg.norm(shape))
        if correlation > SHAPE_CORRELATION and not sigma[k].real <= best:
            best = float(sigma[k].real)
    return best


def _linear_rate(Nr: int, mu: float, Re: float) -> float:
    """:func:`linear_bending_rate` of the corrected chain of ``Nr`` rods at ``mu`` and ``Re``,
    seeded with the continuum's fastest even mode at that ``mu``."""
    _, phi = growth.seed_shape(ElasticaProblem(mu, mapping.DRAG_RATIO))
    return linear_bending_rate(_params(Nr, mu, Re, "corrected", 1e-3, 1.0, 2),
                               growth.seeded_directions(Nr, phi, 1e-6))


def _continuum_rate(mu: float) -> float:
    """The continuum's fastest even bending rate at ``mu`` (the chain's drag ratio)."""
    return growth.seed_shape(ElasticaProblem(mu, mapping.DRAG_RATIO))[0].real


def chain_thresholds(section: Mapping[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    """The chain's buckling thresholds (:mod:`fibrepro.validation.threshold`): from the
    corrected chain's linear rate at ``Re`` per ``Nr``, and from the fitted rate of each
    variant per ``fit_Nr`` (``(variant, fit_Nr)``; the runs as :func:`_fit`, as long as
    the continuum's rate at that ``mu`` asks; NaN where a run failed)."""
    bracket = threshold.check_bracket(section["threshold_bracket"])
    Re = float(section["Re"])
    linear = np.array([threshold.zero_crossing(
        lambda mu, n=int(n): _linear_rate(n, mu, Re), bracket, LINEAR_XTOL)
        for n in section["Nr"]])
    fitted = np.full((len(VARIANTS), len(section["fit_Nr"])), np.nan)
    for v, variant in enumerate(VARIANTS):
        for i, n in enumerate(section["fit_Nr"]):
            try:
                fitted[v, i] = threshold.zero_crossing(
                    lambda mu, n=int(n), variant=variant: _fit(
                        variant, n, mu, _continuum_rate(mu), section)[0],
                    bracket, FIT_XTOL)
            except ValueError:
                continue
    return linear, fitted


def held_rates(section: Mapping[str, Any]) -> dict[str, np.ndarray]:
    """The held chain's fitted rates and standard errors, the continuum's and half the
    chain's planar-extension linear rate, per ``held_mu``, in units of ``gamma_dot``."""
    Nr, ar, Re = int(section["held_Nr"]), int(section["held_ar"]), float(section["Re"])
    out: dict[str, list[float]] = {"fit": [], "stderr": [], "continuum": [], "linear": []}
    for mu in section["held_mu"]:
        c = held_shear.continuum_rate(float(mu))
        t_end = min(float(section["max_time"]), float(section["e_folds"]) / max(abs(c), 1e-3))
        rate, err = held_shear.held_rate(Nr, ar, float(mu), Re, float(section["held_amplitude"]),
                                         t_end, int(section["frames"]), float(section["rtol"]),
                                         float(section["held_atol"]))
        out["fit"].append(rate)
        out["stderr"].append(err)
        out["continuum"].append(c)
        out["linear"].append(0.5 * _linear_rate(Nr, float(mu), Re))
    return {k: np.array(v) for k, v in out.items()}


def _fit(variant: str, Nr: int, mu: float, sigma: float, section: Mapping[str, Any],
         thesis_amplitude: float | None = None, fixes: frozenset[str] = frozenset()
         ) -> tuple[float, float, float]:
    """Fitted rate, its standard error and the step used (NaN for Radau).

    ``thesis_amplitude``: the thesis variant's seed (default the section's); ``fixes``:
    as :func:`fibrepro.validation.growth.run_thesis`.
    """
    problem = ElasticaProblem(mu, mapping.DRAG_RATIO)
    _, phi = growth.seed_shape(problem)
    t_end = min(float(section["max_time"]), float(section["e_folds"]) / max(abs(sigma), 1e-3))
    frames = int(section["frames"])
    if variant == "corrected":
        amplitude = float(section["amplitude"])
        d = growth.seeded_directions(Nr, phi, amplitude)
        params = _params(Nr, mu, float(section["Re"]), variant, t_end / (frames - 1), t_end,
                         frames)
        t = np.linspace(0.0, params.t_end, frames)
        p = growth.run_corrected(params, d, t, float(section["rtol"]), float(section["atol"]))
        return (*growth.fit_rate(t, growth.bending_amplitude(p, d)), float("nan"))
    seed = float(section["thesis_amplitude"]) if thesis_amplitude is None else thesis_amplitude
    d = growth.seeded_directions(Nr, phi, seed)
    dt = float(section["thesis_dt"])
    for _ in range(MAX_HALVINGS + 1):
        params = _params(Nr, mu, float(section["thesis_Re"]), variant, dt, t_end, frames)
        try:
            t, p = growth.run_thesis(params, d, fixes)
        except RodChainUnstable:
            dt /= 2.0
            continue
        return (*growth.fit_rate(t, growth.bending_amplitude(p, d)), dt)
    return float("nan"), float("nan"), float("nan")


def compute(config: Mapping[str, Any]) -> xr.Dataset:
    """Continuum, linear and fitted rates on the (mu, Nr) grid; the Re sweep."""
    section = config[NAME]
    mus = np.array(section["mu"], dtype=float)
    rods = np.array(section["Nr"], dtype=int)
    fit_rods = np.array(section["fit_Nr"], dtype=int)
    re_sweep = np.array(section["Re_sweep"], dtype=float)
    continuum = np.array([_continuum_rate(float(m)) for m in mus])
    linear = np.full((rods.size, mus.size), np.nan)
    linear_thesis_re = np.full((fit_rods.size, mus.size), np.nan)
    for j, mu in enumerate(mus):
        for i, Nr in enumerate(rods):
            linear[i, j] = _linear_rate(int(Nr), float(mu), float(section["Re"]))
        for i, Nr in enumerate(fit_rods):
            linear_thesis_re[i, j] = _linear_rate(int(Nr), float(mu), float(section["thesis_Re"]))
    fit = np.full((len(VARIANTS), fit_rods.size, mus.size), np.nan)
    fit_err, fit_dt = np.full_like(fit, np.nan), np.full_like(fit, np.nan)
    for v, variant in enumerate(VARIANTS):
        for i, Nr in enumerate(fit_rods):
            for j, mu in enumerate(mus):
                fit[v, i, j], fit_err[v, i, j], fit_dt[v, i, j] = _fit(
                    variant, int(Nr), float(mu), float(continuum[j]), section)
    small_seed = _fit("thesis", int(fit_rods[0]), float(mus[0]), float(continuum[0]), section,
                      thesis_amplitude=float(section["amplitude"]))
    small_atan2 = _fit("thesis", int(fit_rods[0]), float(mus[0]), float(continuum[0]), section,
                       thesis_amplitude=float(section["amplitude"]),
                       fixes=frozenset({"angles"}))
    sweep_Nr, sweep_mu = int(section["sweep_Nr"]), float(section["sweep_mu"])
    _, phi = growth.seed_shape(ElasticaProblem(sweep_mu, mapping.DRAG_RATIO))
    seeded = growth.seeded_directions(sweep_Nr, phi, 1e-6)
    sweep = np.array([linear_bending_rate(_params(sweep_Nr, sweep_mu, Re, "corrected", 1e-3,
                                                  1.0, 2), seeded) for Re in re_sweep])
    rigid = np.array([growth.linear_eigenpairs(_params(int(Nr), float(mus[0]),
                                                       float(section["Re"]), "corrected",
                                                       1e-3, 1.0, 2))[0][0].real
                      for Nr in rods])
    thr_linear, thr_fit = chain_thresholds(section)
    held = held_rates(section)
    shear_rate = {"long_name": "growth rate of the even bending mode, held at 45 degrees in "
                               "simple shear", "units": "gamma_dot"}
    mu1 = continuum_thresholds.threshold(mapping.DRAG_RATIO, "even", 1)
    rate = {"long_name": "growth rate of the even bending mode", "units": "eps_dot"}
    mu_units = {"units": "1"}
    return xr.Dataset(
        {
            "continuum": ("mu", continuum, {**rate, "long_name": "continuum growth rate of "
                                            "the fastest even bending mode (Chebyshev)"}),
            "linear": (("Nr", "mu"), linear, {**rate, "long_name": "corrected chain's "
                                              "linear rate (Jacobian eigenvalue) at Re"}),
            "linear_thesis_Re": (("fit_Nr", "mu"), linear_thesis_re, {
                **rate, "long_name": "corrected chain's linear rate at thesis_Re"}),
            "fit": (("variant", "fit_Nr", "mu"), fit, {**rate, "long_name": "rate fitted to "
                                                       "a seeded run"}),
            "fit_stderr": (("variant", "fit_Nr", "mu"), fit_err, {
                **rate, "long_name": "standard error of the fitted rate"}),
            "fit_dt": (("variant", "fit_Nr", "mu"), fit_dt, {
                "long_name": "explicit scheme's step (NaN: Radau IIA)", "units": "1/eps_dot"}),
            "rigid_rotation": ("Nr", rigid, {
                "long_name": "largest Jacobian eigenvalue (the rigid rotation in the plane)",
                "units": "eps_dot"}),
            "rigid_rotation_expected": ("Nr", [mapping.rigid_rotation_rate(int(n))
                                               for n in rods], {
                "long_name": "2 (1 - 1/Nr^2), the chain's Jeffery factor", "units": "eps_dot"}),
            "threshold_continuum": ((), mu1, {**mu_units, "long_name": "continuum's first "
                                              "threshold mu1 (even mode, drag ratio 1)"}),
            "threshold_linear": ("Nr", thr_linear, {**mu_units, "long_name": "corrected "
                                                    "chain's threshold: zero of its linear "
                                                    "rate at Re"}),
            "threshold_fit": (("variant", "fit_Nr"), thr_fit, {
                **mu_units, "long_name": "threshold: zero of the rate fitted to seeded runs "
                                         "(corrected at Re, thesis at thesis_Re)"}),
            "held_fit": ("held_mu", held["fit"], {**shear_rate, "long_name": "held chain's "
                                                  "rate fitted to a seeded run"}),
            "held_fit_stderr": ("held_mu", held["stderr"], {
                **shear_rate, "long_name": "standard error of the held chain's fitted rate"}),
            "held_continuum": ("held_mu", held["continuum"], {
                **shear_rate, "long_name": "continuum rate at eps_dot = gamma_dot / 2"}),
            "held_linear": ("held_mu", held["linear"], {
                **shear_rate, "long_name": "half the chain's planar-extension linear rate "
                                           "(same Nr, Re)"}),
            "re_sweep_rate": ("Re", sweep, {**rate, "long_name": f"linear rate at Nr = "
                                            f"{sweep_Nr}, mu = {sweep_mu:g} against Re"}),
        },
        coords={
            "mu": ("mu", mus, {"long_name": "mu = zeta_perp eps_dot L^4 / B", "units": "1"}),
            "Nr": ("Nr", rods, {"long_name": "rods per fibre", "units": "1"}),
            "fit_Nr": ("fit_Nr", fit_rods, {"long_name": "rods per fibre of the seeded runs",
                                            "units": "1"}),
            "variant": ("variant", list(VARIANTS), {"long_name": "rod-chain variant",
                                                    "units": "1"}),
            "Re": ("Re", re_sweep, {"long_name": "particle Reynolds number", "units": "1"}),
            "held_mu": ("held_mu", np.array(section["held_mu"], dtype=float), {
                "long_name": "mu = 96 ar^4 / E of the chain held in shear", "units": "1"}),
        },
        attrs={
            "thesis_small_seed_rate": small_seed[0],
            "thesis_small_seed_stderr": small_seed[1],
            "thesis_small_seed_atan2_rate": small_atan2[0],
            "thesis_small_seed_atan2_stderr": small_atan2[1],
            "held_Nr": int(section["held_Nr"]),
            "held_ar": int(section["held_ar"]),
            "sweep_continuum": float(growth.seed_shape(
                ElasticaProblem(sweep_mu, mapping.DRAG_RATIO))[0].real),
            **figure_attrs(f"{TITLE} (not in the thesis)", config, SECTIONS,
                           corrected="Radau IIA (fibrepro.rodchain.integrators)",
                           thesis=f"explicit scheme, halved up to {MAX_HALVINGS} times "
                                  "on instability",
                           chebyshev_intervals=chebyshev.DEFAULT_N),
        },
    )


def relative(rate: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """``|rate - reference| / max(1, |reference|)``: relative, or absolute for small rates."""
    return np.abs(rate - reference) / np.maximum(1.0, np.abs(reference))


def errors(ds: xr.Dataset) -> np.ndarray:
    """Relative error of the linear rate against the continuum (:func:`relative`), (Nr, mu)."""
    return relative(ds["linear"].values, ds["continuum"].values)


def observed_orders(ds: xr.Dataset) -> np.ndarray:
    """``log(e_i / e_{i+1}) / log(Nr_{i+1} / Nr_i)`` per consecutive Nr pair, (pair, mu)."""
    e = errors(ds)
    n = ds["Nr"].values.astype(float)
    return np.log(e[:-1] / e[1:]) / np.log(n[1:] / n[:-1])[:, None]


def threshold_errors(ds: xr.Dataset) -> np.ndarray:
    """Relative distance of the corrected chain's linear threshold from ``mu1``, per ``Nr``."""
    return np.abs(ds["threshold_linear"].values / float(ds["threshold_continuum"]) - 1.0)


def threshold_table(ds: xr.Dataset) -> str:
    """The thresholds side by side (markdown): continuum, and the chain by Nr and variant."""
    fits = {int(n): i for i, n in enumerate(ds["fit_Nr"].values)}
    mu1 = float(ds["threshold_continuum"])
    rows = ["| $N_r$ | corrected, linear | corrected, seeded fits | thesis, seeded fits | "
            "linear against $\\mu_1$ |", "|---:|---:|---:|---:|---:|"]
    for k, n in enumerate(ds["Nr"].values):
        lin = float(ds["threshold_linear"].values[k])
        cells = [f"{float(ds['threshold_fit'].sel(variant=v).values[fits[int(n)]]):.3f}"
                 if int(n) in fits else "-" for v in ("corrected", "thesis")]
        rows.append(f"| {int(n)} | {lin:.3f} | {cells[0]} | {cells[1]} | "
                    f"{lin / mu1 - 1.0:+.2e} |")
    rows.append(f"| elastica | $\\mu_1 = {mu1:.3f}$ | | | |")
    return "\n".join(rows) + "\n"


def held_table(ds: xr.Dataset) -> str:
    """The held chain's rates against the continuum's (markdown), units of gamma_dot."""
    rows = ["| $\\mu$ | elastica | chain, fitted | fit's standard error | chain, linear / 2 | "
            "fitted against elastica |", "|---:|---:|---:|---:|---:|---:|"]
    for k, mu in enumerate(ds["held_mu"].values):
        fit, cont = float(ds["held_fit"].values[k]), float(ds["held_continuum"].values[k])
        rows.append(f"| {mu:g} | {cont:.5f} | {fit:.5f} | "
                    f"{float(ds['held_fit_stderr'].values[k]):.1e} | "
                    f"{float(ds['held_linear'].values[k]):.5f} | "
                    f"{float(relative(np.array(fit), np.array(cont))):.2e} |")
    return "\n".join(rows) + "\n"


#: markdown the book includes as ``_generated/fig_validation_growth_<key>.md``
SNIPPETS = {"thresholds": threshold_table, "held": held_table}


def render(ds: xr.Dataset, paths: list[str]) -> None:
    """(a) rates against mu; (b) error against Nr; (c) the linear rate against Re."""
    mu = ds["mu"].values
    with st.rc():
        fig, axes = st.figure(3, 1, height=9.0)
        ax = axes[0, 0]
        ax.plot(mu, ds["continuum"].values, "k-", lw=1.5, label="elastica (continuum)")
        for i, Nr in enumerate(ds["Nr"].values):
            ax.plot(mu, ds["linear"].values[i], "o", mfc="none", ms=3 + i, color=st.series(i),
                    label=f"corrected chain, linear, $N_r = {Nr}$")
        for v, variant in enumerate(ds["variant"].values):
            for i, Nr in enumerate(ds["fit_Nr"].values):
                ax.errorbar(mu, ds["fit"].values[v, i], yerr=ds["fit_stderr"].values[v, i],
                            fmt="x" if variant == "thesis" else "+", ms=6,
                            color=st.variant(str(variant))["color"],
                            label=f"{variant}, seeded fit, $N_r = {Nr}$" if i == 0 else None)
        ax.errorbar(ds["held_mu"].values, 2.0 * ds["held_fit"].values,
                    yerr=2.0 * ds["held_fit_stderr"].values, fmt="s", mfc="none", ms=6,
                    color=st.VARIANT_COLOUR["corrected"],
                    label=f"corrected, held at 45° in shear ($\\times 2$), "
                          f"$N_r = {int(ds.attrs['held_Nr'])}$")
        ax.axhline(0.0, color="0.5", lw=0.6)
        ax.set_xscale("log")
        ax.set_xlabel(r"$\mu$")
        ax.set_ylabel(r"growth rate $\sigma / \dot\epsilon$")
        ax.set_title("(a) even bending mode, planar extension", loc="left")
        ax.legend(loc="center left", bbox_to_anchor=(1.0, 0.5))
        ax = axes[1, 0]
        e = errors(ds)
        n = ds["Nr"].values
        for j, m in enumerate(mu):
            ax.loglog(n, e[:, j], "-o", ms=3, color=st.series(j), label=rf"$\mu = {m:g}$")
        ax.loglog(n, e[0, 0] * (n / n[0]) ** -2.0, "k:", label="slope $-2$")
        ax.set_xlabel("$N_r$")
        ax.set_ylabel("relative error of the linear rate")
        ax.set_title("(b) corrected chain against the elastica", loc="left")
        ax.legend(loc="center left", bbox_to_anchor=(1.0, 0.5), ncol=2)
        ax = axes[2, 0]
        ax.semilogx(ds["Re"].values, ds["re_sweep_rate"].values, "o-",
                    color=st.VARIANT_COLOUR["corrected"], label="corrected chain")
        ax.axhline(float(ds.attrs["sweep_continuum"]), color="k", lw=1.0, label="elastica")
        ax.set_xlabel(r"$\mathrm{Re}$")
        ax.set_ylabel(r"$\sigma / \dot\epsilon$")
        ax.set_title("(c) inertia: the linear rate against Re", loc="left")
        ax.legend(loc="center left", bbox_to_anchor=(1.0, 0.5))
        st.save(fig, paths)


def measure(ds: xr.Dataset) -> Measured:
    """The corrected chain's largest error against the elastica at its largest Nr and the
    observed orders of the last Nr pair; the seeded fits against the linear rates (both
    variants, and the thesis variant at the small seed); the inertia shift at the largest
    Re against the discretisation error at the smallest; the corrected chain's threshold
    against mu1 at the largest Nr with its observed order, and the thresholds of the seeded
    fits against the linear one at the same Nr."""
    e = errors(ds)
    order = observed_orders(ds)[-1]
    fit, err = ds["fit"], ds["fit_stderr"]
    lin = ds["linear"].sel(Nr=ds["fit_Nr"].values).values
    sweep = ds["re_sweep_rate"].values
    cont = float(ds.attrs["sweep_continuum"])
    lowest, highest = int(np.argmin(ds["Re"].values)), int(np.argmax(ds["Re"].values))
    scale = max(1.0, abs(cont))
    small_ref = float(ds["linear_thesis_Re"].values[0, 0])
    small = float(ds.attrs["thesis_small_seed_rate"])
    thr_lin = ds["threshold_linear"].sel(Nr=ds["fit_Nr"].values).values
    return {
        "corrected/error": fc.largest(e[-1]),
        "corrected/order_min": fc.smallest(order),
        "corrected/order_max": fc.largest(order),
        "corrected/fit_deviation": fc.largest(
            relative(fit.sel(variant="corrected").values, lin).ravel()),
        "corrected/fit_stderr": fc.largest(err.sel(variant="corrected").values.ravel()),
        "thesis/fit_deviation": fc.largest(
            relative(fit.sel(variant="thesis").values, ds["linear_thesis_Re"].values).ravel()),
        "thesis/small_seed_deviation": Quantity(
            float(relative(np.array(small), np.array(small_ref))),
            float(ds.attrs["thesis_small_seed_stderr"]) / max(1.0, abs(small_ref))),
        "thesis/small_seed_atan2_deviation": Quantity(
            float(relative(np.array(float(ds.attrs["thesis_small_seed_atan2_rate"])),
                           np.array(small_ref))),
            float(ds.attrs["thesis_small_seed_atan2_stderr"]) / max(1.0, abs(small_ref))),
        "corrected/inertia_excess": Quantity(
            float((abs(sweep[highest] - sweep[lowest]) - abs(sweep[lowest] - cont)) / scale)),
        "corrected/threshold_error": Quantity(float(threshold_errors(ds)[-1])),
        "corrected/threshold_order": Quantity(float(
            np.log(threshold_errors(ds)[-2] / threshold_errors(ds)[-1])
            / np.log(ds["Nr"].values[-1] / ds["Nr"].values[-2]))),
        "corrected/threshold_fit_deviation": fc.largest(np.abs(
            ds["threshold_fit"].sel(variant="corrected").values / thr_lin - 1.0)),
        "thesis/threshold_deviation": fc.largest(np.abs(
            ds["threshold_fit"].sel(variant="thesis").values / thr_lin - 1.0)),
        "corrected/held_deviation": fc.largest(
            relative(ds["held_fit"].values, ds["held_linear"].values)),
        "corrected/held_error": fc.largest(
            relative(ds["held_fit"].values, ds["held_continuum"].values)),
        "corrected/held_stderr": fc.largest(ds["held_fit_stderr"].values),
        "held_Nr": Quantity(float(ds.attrs["held_Nr"])),
        "mu1": Quantity(float(ds["threshold_continuum"])),
        "threshold_Nr_max": Quantity(float(ds["threshold_linear"].values[-1])),
        "Nr_max": Quantity(float(ds["Nr"].values[-1])),
        "Re_max": Quantity(float(ds["Re"].values[highest])),
    }


def judge(m: Measured) -> list[Finding]:
    """Convergence at second order; fits equal to the linear rates; inertia; small seeds;
    the chain's threshold against the continuum's and the variants' against each other."""
    n = f"{m['Nr_max'].value:.0f}"
    return [
        Finding(claim="Validation (not in the thesis): the corrected chain's bending growth "
                      "rate converges to the elastica's",
                variant="corrected", verdict=fc.below(m["corrected/error"], TOLERANCE),
                estimate=m["corrected/error"],
                criterion=f"largest relative error over mu at Nr = {n} below {TOLERANCE:g}",
                measured=f"observed order {m['corrected/order_min'].value:.2f} to "
                         f"{m['corrected/order_max'].value:.2f} at the largest Nr pair"),
        Finding(claim="Validation: the chain's error against the elastica falls at second "
                      "order in 1/Nr",
                variant="corrected",
                verdict=fc.all_of(fc.above(m["corrected/order_min"], ORDER_MIN),
                                  fc.below(m["corrected/order_max"], ORDER_MAX)),
                estimate=m["corrected/order_min"],
                criterion=(f"observed orders of the largest Nr pair between {ORDER_MIN:g} and "
                           f"{ORDER_MAX:g}")),
        Finding(claim="Validation: the rate fitted to a seeded run is the chain's linear rate",
                variant="corrected",
                verdict=fc.below(m["corrected/fit_deviation"], FIT_DEVIATION),
                estimate=m["corrected/fit_deviation"],
                criterion=f"largest relative difference below {FIT_DEVIATION:g}",
                measured=f"fit standard errors up to {m['corrected/fit_stderr'].value:.1e}; "
                         "the fit also carries the slower decay of the next even mode"),
        Finding(claim="Validation: the thesis variant's seeded bending mode grows at the "
                      "corrected chain's linear rate (same Re, same Nr)",
                variant="thesis", verdict=fc.below(m["thesis/fit_deviation"], THESIS_DEVIATION),
                estimate=m["thesis/fit_deviation"],
                criterion=f"largest relative difference below {THESIS_DEVIATION:g}"),
        Finding(claim="Validation: seeded at 1e-6 of the length, the thesis variant's bend "
                      "still relaxes at the chain's linear rate",
                variant="thesis",
                verdict=fc.below(m["thesis/small_seed_deviation"], THESIS_DEVIATION),
                estimate=m["thesis/small_seed_deviation"],
                criterion=(f"relative difference below {THESIS_DEVIATION:g} (listing's acos "
                           "angle and its 10 eps guard)")),
        Finding(claim="Validation: with atan2 joint angles (the corrected variant's 'angles' "
                      "fix) alone, the thesis variant's 1e-6 bend relaxes at the linear rate",
                variant="thesis",
                verdict=fc.below(m["thesis/small_seed_atan2_deviation"], THESIS_DEVIATION),
                estimate=m["thesis/small_seed_atan2_deviation"],
                criterion=(f"relative difference below {THESIS_DEVIATION:g}: the acos angle is "
                           "the cause")),
        Finding(claim="Validation: at the thesis's Re the chain's inertia moves the bending "
                      "rate further than its discretisation does",
                variant="corrected", verdict=fc.above(m["corrected/inertia_excess"], 0.0),
                estimate=m["corrected/inertia_excess"],
                criterion=f"shift of the rate from the smallest Re to Re = "
                          f"{m['Re_max'].value:g}, less the discretisation error, above 0"),
        Finding(claim="Validation: the corrected chain's buckling threshold in planar "
                      "extension (zero of its linear bending rate) converges to the "
                      "elastica's mu1",
                variant="corrected",
                verdict=fc.below(m["corrected/threshold_error"], THRESHOLD_TOLERANCE),
                estimate=m["corrected/threshold_error"],
                criterion=f"relative distance from mu1 at Nr = {n} below "
                          f"{THRESHOLD_TOLERANCE:g}",
                measured=f"mu = {m['threshold_Nr_max'].value:.3f} against mu1 = "
                         f"{m['mu1'].value:.3f}; observed order "
                         f"{m['corrected/threshold_order'].value:.2f} at the largest Nr pair"),
        _same_threshold(m, "corrected", "the threshold root-found on the corrected chain's "
                                        "seeded fits is its Jacobian's", ""),
        _same_threshold(m, "thesis", "the thesis variant buckles in planar extension at "
                                     "the corrected chain's threshold (same Nr)",
                        "; the zero does not depend on Re"),
        _held(m, "corrected/held_deviation", HELD_TOLERANCE,
              "its orientation frozen, the seeded chain's bending mode grows at half its "
              "planar-extension linear rate",
              "(rates in gamma_dot, mu = 96 ar^4 / E, N = ar / Nr beads per rod)"),
        _held(m, "corrected/held_error", HELD_CONTINUUM_TOLERANCE,
              "the chain's fitted bending rate is the elastica's at eps_dot = gamma_dot / 2",
              f"at Nr = {m['held_Nr'].value:.0f}"),
    ]


def _held(m: Measured, key: str, tolerance: float, claim: str, where: str) -> Finding:
    """A finding on the chain held at 45 degrees in shear: ``m[key]`` below ``tolerance``."""
    return Finding(claim=f"Validation: held at 45 degrees in simple shear, {claim}",
                   variant="corrected", verdict=fc.below(m[key], tolerance), estimate=m[key],
                   criterion=f"largest relative difference {where} below {tolerance:g}",
                   measured=f"fit standard errors up to "
                            f"{m['corrected/held_stderr'].value:.1e}")


def _same_threshold(m: Measured, variant: str, claim: str, note: str) -> Finding:
    """The threshold of a variant's seeded fits against the corrected chain's Jacobian."""
    key = "corrected/threshold_fit_deviation" if variant == "corrected" else \
        "thesis/threshold_deviation"
    return Finding(claim=f"Validation: {claim}", variant=variant,
                   verdict=fc.below(m[key], FIT_THRESHOLD_TOLERANCE), estimate=m[key],
                   criterion=f"zero of the fitted rate within {FIT_THRESHOLD_TOLERANCE:g} "
                             f"(relative) of the corrected chain's linear threshold at the "
                             f"same Nr{note}")
