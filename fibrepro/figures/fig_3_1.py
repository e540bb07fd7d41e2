"""Thesis Fig. 3.1: orbits of an effectively rigid rod chain for several initial angles.

A rod chain of ``Nr = 10`` rods at ``E / (eta gamma_dot) = 2e5`` is below its critical
buckle aspect ratio (Eq. 3.1: ``rc = 21.1``), so it turns as a rigid body. The figure
traces one of its ends on the unit sphere, i.e. the unit end-to-end vector, for fibres
starting at several polar angles ``alpha`` from the vorticity axis x2 (the caption of the
thesis calls x3 the vortex axis; for ``v1 = gamma_dot x3`` the vorticity is along x2). Each
fibre starts in the x2-x3 plane, ``p0 = (0, cos alpha, sin alpha)``, where Jeffery's orbit
constant (Eq. 2.9) is ``C = tan alpha`` whatever the shape factor.

The thesis (Sec. 3.2) says the orbits are stable, as Jeffery's equation predicts. The
artifact holds the rod chain's trajectories for every configured variant and Jeffery's
exact orbits from the same starts with the chain's own shape factor ``1 - 1/Nr^2`` and
with Eq. 2.8's cylinder of aspect ratio ``N Nr``.
"""

from __future__ import annotations

from collections.abc import Mapping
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

NAME = "fig_3_1"
SECTIONS = ("rod_chain", "fig_3_1")
TITLE = "orbits of a rigid rod chain for several initial angles"

#: an orbit is closed when the end comes back to within this distance of its start, and
#: stable when the orbit constant C (Eq. 2.9, chain's ae) varies by less than this
#: fraction; 5 times the ~1e-2 trajectory error that particle inertia (Re = 0.1) causes
CLOSED_TOL = 0.05
#: largest distance (on the unit sphere) of the chain's path from a Jeffery orbit that
#: still counts as the same orbit; same reasoning as CLOSED_TOL
ORBIT_TOL = 0.05


def initial_directions(alpha_deg: list[float]) -> np.ndarray:
    """``(0, cos alpha, sin alpha)``: in the x2-x3 plane, ``alpha`` from the vorticity axis."""
    a = np.radians(np.asarray(alpha_deg, dtype=float))
    return np.stack([np.zeros_like(a), np.cos(a), np.sin(a)], axis=-1)


def compute(config: Mapping[str, Any]) -> xr.Dataset:
    """Trajectories of the rod chain (every variant) and the two Jeffery references."""
    sec = config["fig_3_1"]
    Nr, stiffness = int(sec["Nr"]), float(sec["stiffness"])
    ar = int(config["rod_chain"]["N"]) * Nr
    alpha = sf.as_list(sec["alpha_deg"])
    p0 = initial_directions(alpha)
    run = {"Nr": Nr, "stiffness": stiffness, "t_end": sec["t_end"],
           "save_interval": sec["save_interval"]}
    runs, finer = sf.run_variants(config, p0, **run, many=True)
    time = runs[0]["time"].values
    refs = sf.reference_attrs(Nr, ar)
    chain = np.swapaxes(sf.jeffery(p0, time, refs["lambda_chain"]), 0, 1)
    cylinder = np.swapaxes(sf.jeffery(p0, time, refs["lambda_eq_2_8"]), 0, 1)
    dims = ("orbit", "time", "xyz")
    ds = xr.Dataset(
        {
            "p_end_to_end": (("variant", *dims),
                             np.stack([r["p_end_to_end"].values for r in runs]),
                             {"long_name": "unit end-to-end vector of the rod chain",
                              "units": "1"}),
            "p_end_to_end_refined": (("variant", *dims),
                                     np.stack([r["p_end_to_end"].values for r in finer]),
                                     {"long_name": "p_end_to_end at the refined step or "
                                                   "tolerances", "units": "1"}),
            "refinement_ratio": ("variant", [sf.refined_config(config, v)[1]
                                             for v in fc.variants(config)], {
                "long_name": "how much finer the refined run is: step / 2 or tolerances "
                             "/ 10", "units": "1"}),
            "p_jeffery_chain": (dims, chain, {
                "long_name": "Jeffery orbit with the chain's shape factor 1 - 1/Nr^2",
                "units": "1"}),
            "p_jeffery_eq_2_8": (dims, cylinder, {
                "long_name": "Jeffery orbit with Eq. 2.8's ae of a cylinder of aspect ratio "
                             "N Nr", "units": "1"}),
            "p0": (("orbit", "xyz"), p0, {"long_name": "initial direction", "units": "1"}),
            "critical_aspect_ratio": ((), float(critical_aspect_ratio(stiffness)), {
                "long_name": "critical buckle aspect ratio rc of Eq. 3.1", "units": "1"}),
        },
        coords={
            "variant": ("variant", fc.variants(config), fc.VARIANT),
            "orbit": ("orbit", np.arange(len(alpha)),
                      {"long_name": "initial-angle index", "units": "1"}),
            "alpha_deg": ("orbit", np.asarray(alpha), {
                "long_name": "initial polar angle from the vorticity axis x2",
                "units": "degree"}),
            "time": ("time", time, fc.TIME),
            "xyz": ("xyz", ["x1", "x2", "x3"], fc.XYZ),
        },
        attrs={
            "Nr": Nr, "aspect_ratio": ar, "stiffness": stiffness, **refs,
            **figure_attrs(f"Thesis Fig. 3.1: {TITLE}", config, SECTIONS,
                           **sf.numerical_settings(config)),
        },
    )
    return ds


def render(ds: xr.Dataset, paths: list[str]) -> None:
    """3-D view of the orbits on the unit sphere, and their projection along x2."""
    import matplotlib.pyplot as plt

    with st.rc():
        fig = st.blank(height=4.6)
        grid = fig.add_gridspec(1, 2, width_ratios=(1.0, 1.0))
        ax3 = fig.add_subplot(grid[0], projection="3d")
        ax2 = fig.add_subplot(grid[1])
        u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 37), np.linspace(0, np.pi, 19))
        ax3.plot_wireframe(np.cos(u) * np.sin(v), np.sin(u) * np.sin(v), np.cos(v),
                           color="0.85", lw=0.4)
        ax2.add_patch(plt.Circle((0, 0), 1.0, fill=False, color="0.7", lw=0.6))
        for k in ds["orbit"].values:
            color = st.series(int(k))
            ax2.plot([], [], color=color,
                     label=rf"$\alpha_0 = {float(ds['alpha_deg'][k]):g}^\circ$")
            for v_name in ds["variant"].values:
                p = ds["p_end_to_end"].sel(variant=v_name, orbit=k).values
                line = {**st.variant(str(v_name), colour=False), "color": color}
                ax3.plot(p[:, 0], p[:, 1], p[:, 2], **line)
                ax2.plot(p[:, 0], p[:, 2], **line)
            for ref in fc.REFERENCES:
                q = ds[f"p_jeffery_{ref}"].sel(orbit=k).values
                ax3.plot(q[:, 0], q[:, 1], q[:, 2], **st.jeffery(ref, with_label=False))
                ax2.plot(q[:, 0], q[:, 2], **st.jeffery(ref, with_label=k == 0))
            ax3.scatter(*ds["p0"].values[k], color=color, s=12)
        st.variant_key(ax2, ds["variant"].values)
        ax3.set_box_aspect((1, 1, 1), zoom=0.9)
        ax3.view_init(elev=20, azim=-60)
        for axis in (ax3.xaxis, ax3.yaxis, ax3.zaxis):
            axis.set_ticks([-1, 0, 1])
        ax3.set_xlabel(r"$x_1$ (flow)")
        ax3.set_ylabel(r"$x_2$ (vorticity)")
        ax3.set_zlabel(r"$x_3$ (gradient)")
        ax3.set_title("end of the fibre on the unit sphere")
        ax2.set_aspect("equal")
        ax2.set_xlim(-1.05, 1.05)
        ax2.set_ylim(-1.05, 1.05)
        ax2.set_xticks([-1, -0.5, 0, 0.5, 1])
        ax2.set_yticks([-1, -0.5, 0, 0.5, 1])
        ax2.set_xlabel(r"$p_1$ (flow)")
        ax2.set_ylabel(r"$p_3$ (gradient)")
        ax2.set_title(r"seen along $x_2$ (the end with $p_2 > 0$)")
        st.legend_below(fig, ncol=3)
        fig.suptitle(f"{TITLE} ($N_r = {ds.attrs['Nr']}$, "
                     f"$E/\\eta\\dot\\gamma = {st.sci(ds.attrs['stiffness'])}$)")
        st.save(fig, paths)


def path_distance(path: np.ndarray, reference: np.ndarray) -> float:
    """Largest distance from a point of ``path`` to the polyline ``reference`` (n, 3)."""
    a, b = reference[:-1], reference[1:]
    ab = b - a
    length2 = np.maximum(np.sum(ab * ab, axis=-1), 1e-300)
    worst = 0.0
    for chunk in np.array_split(path, max(1, path.shape[0] // 200)):
        rel = chunk[:, None, :] - a[None]
        s = np.clip(np.sum(rel * ab[None], axis=-1) / length2[None], 0.0, 1.0)
        d = np.linalg.norm(rel - s[..., None] * ab[None], axis=-1).min(axis=1)
        worst = max(worst, float(d.max()))
    return worst


def measure(ds: xr.Dataset) -> Measured:
    """Per variant: the largest return distance after half a chain period, the largest
    relative change of C, and the largest distance from each Jeffery orbit."""
    time = ds["time"].values
    later = time >= 0.5 * ds.attrs["period_chain"]
    out: Measured = {"span": Quantity(float(time[-1])),
                     "bent": Quantity(fc.bends(ds.attrs["stiffness"],
                                               ds.attrs["aspect_ratio"]))}
    for iv, v in enumerate(fc.variant_names(ds)):
        ratio = float(ds["refinement_ratio"].values[iv])
        base, finer = _numbers(ds, v, later), _numbers(ds, v, later, "_refined")
        out.update({f"{v}/{k}": fc.refined(x, finer[k], ratio) for k, x in base.items()})
    return out


def _numbers(ds: xr.Dataset, v: str, later: np.ndarray, suffix: str = ""
             ) -> dict[str, float]:
    """One variant's runs (``suffix="_refined"``: the refined ones): the largest return
    distance after ``later``, the largest relative change of C, and the largest distance
    from each Jeffery orbit."""
    p = ds[f"p_end_to_end{suffix}"].sel(variant=v).values  # (orbit, time, 3)
    back = (np.linalg.norm(p[:, later] - ds["p0"].values[:, None], axis=-1).min(axis=1)
            if later.any() else np.full(p.shape[0], np.inf))  # too short to come back
    C = orbit_constant(p, ds.attrs["ae_chain"])
    out = {"closure": float(back.max()),
           "C_variation": float(np.max(np.abs(C / C[:, :1] - 1.0)))}
    for ref in fc.REFERENCES:
        out[f"distance_{ref}"] = fc.largest(
            path_distance(p[k], ds[f"p_jeffery_{ref}"].values[k])
            for k in range(p.shape[0])).value
    return out


def refinement(ds: xr.Dataset) -> str:
    """The page's sentence on the refined runs, every number from the artifact."""
    later = ds["time"].values >= 0.5 * ds.attrs["period_chain"]
    return sf.refinement_sentence(
        ds, lambda d, v, suffix="": _numbers(d, v, later, suffix),
        [("closest return {}", "closure", ".2g"), ("C varies by {}", "C_variation", ".2%"),
         ("distance from the chain's Jeffery orbit {}", "distance_chain", ".3f")])

#: book snippets made from the artifact: ``_generated/fig_3_1_<key>.md``
SNIPPETS = {"refinement": refinement}


def judge(m: Measured) -> list[Finding]:
    """Closed and stable orbits; the same orbits as Jeffery's (either shape factor)."""
    out = []
    bent = bool(m["bent"].value)
    for v, q in fc.by_variant(m).items():
        out.append(Finding(
            claim=("The rigid rod chain moves on stable (closed) orbits, as Jeffery's "
                   "equation predicts for a rigid fibre (Sec. 3.2, Fig. 3.1)."),
            variant=v,
            verdict=fc.all_of(fc.below(q["closure"], CLOSED_TOL), fc.below(q["C_variation"],
                                                                   CLOSED_TOL)),
            estimate=q["closure"],
            criterion=(f"return distance below {CLOSED_TOL} and relative variation of C "
                       f"below {CLOSED_TOL:.0%} for every initial angle (5 times the 1e-2 "
                       "inertia error at Re = 0.1)"),
            measured=(f"over {m['span'].value:g} flow units the end comes back to within "
                      f"{q['closure'].value:.2g} of its start; C (Eq. 2.9) varies by at most "
                      f"{q['C_variation'].value:.2%}"),
            converged=fc.converged_numbers(v, bent, q["closure"], q["C_variation"],
                                           resolution=fc.INERTIA_ERROR)))
        out.append(fc.jeffery_finding(
            q, "distance_", ORBIT_TOL,
            claim="The orbits are Jeffery's orbits of a rigid fibre of the chain's aspect "
                  "ratio (Sec. 3.2).",
            variant=v, bent=bent,
            criterion=(f"largest distance on the unit sphere from the path to the Jeffery "
                       f"orbit through the same start below {ORBIT_TOL}"),
            measured=(f"distance {q['distance_eq_2_8'].value:.3f} from Eq. 2.8's orbit, "
                      f"{q['distance_chain'].value:.3f} from the chain's own")))
    return out
