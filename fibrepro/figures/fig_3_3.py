"""Thesis Fig. 3.3: snapshots of a flexible fibre bending and twisting in shear.

The fibre of Fig. 3.2 (b): ``Nr = 30`` rods (aspect ratio 30) at ``E / (eta gamma_dot) =
2e3``, far above its critical buckle aspect ratio (Eq. 3.1: 4.71), starting straight along
the flow. The thesis (Sec. 3.2) says the fibre is bent and twisted significantly. The
artifact holds the centreline at the configured times and, at every saved frame, the
shape measures that test the claim:

* bending: the waviness ``A/L`` of the sine fit (Eqs. 4.1-4.4,
  :func:`fibrepro.shapes.waviness`), the largest angle between neighbouring rods and the
  end-to-end length;
* twisting out of a plane: the largest distance of a centreline point from the fibre's
  best-fit plane (:func:`fibrepro.figures.fibre_geometry.out_of_plane`), zero for any
  planar shape however bent.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import xarray as xr

import fibrepro.figures.common as fc
import fibrepro.figures.fibre_geometry as geo
import fibrepro.figures.single_fibre as sf
import fibrepro.figures.style as st
from fibrepro.buckling import critical_aspect_ratio
from fibrepro.figures.common import Finding, Measured, Quantity
from fibrepro.provenance import figure_attrs
from fibrepro.shapes import waviness

NAME = "fig_3_3"
SECTIONS = ("rod_chain", "fig_3_3")
TITLE = "deformation of a flexible fibre"

#: "bent significantly": a sine-fit waviness of at least this much (a wave whose amplitude
#: is 5 % of the end-to-end length; Fig. 4.8's E11 has lost a third of its stiffening there)
BENT = 0.05
#: "twisted significantly": some part of the centreline at least one fibre diameter out
#: of the fibre's best-fit plane. A smaller distance lies within the fibre's own
#: thickness (a planar fibre drawn solid would cover it); one diameter puts a
#: cross-section wholly off the plane, a three-dimensional shape the eye can see
TWISTED = geo.DIAMETER


#: the series kept for the refined run too: series key -> artifact variable
REFINED = {"A_over_L": "A_over_L", "bending": "max_bending_angle",
           "out_of_plane": "out_of_plane", "length": "end_to_end_length"}
UNITS = {"A_over_L": "1", "bending": "degree", "out_of_plane": "fibre radius a",
         "length": "fibre radius a"}


def _series(ds: xr.Dataset, N: int) -> dict[str, np.ndarray]:
    """A run's shape measures at every frame."""
    r, p = ds["r"].values, ds["p"].values
    return {"A_over_L": waviness(r, p, N),
            "bending": np.degrees(geo.bending_angles(p).max(axis=-1)),
            "out_of_plane": geo.out_of_plane(r, p, N),
            "length": ds["end_to_end_length"].values}


def compute(config: Mapping[str, Any]) -> xr.Dataset:
    """Shape measures at every frame and the centreline at the snapshot times."""
    sec = config["fig_3_3"]
    N = int(config["rod_chain"]["N"])
    Nr, stiffness = int(sec["Nr"]), float(sec["stiffness"])
    run = {"Nr": Nr, "stiffness": stiffness, "t_end": sec["t_end"],
           "save_interval": sec["save_interval"]}
    runs, finer = sf.run_variants(config, sec["p0"], **run)
    time = runs[0]["time"].values
    wanted = np.asarray(sf.as_list(sec["times"]))
    frames = np.array([int(np.argmin(np.abs(time - t))) for t in wanted])
    series = {"A_over_L": [], "bending": [], "out_of_plane": [], "length": [], "shape": []}
    for ds in runs:
        for k, x in _series(ds, N).items():
            series[k].append(x)
        series["shape"].append(geo.joints(ds["r"].values[frames], ds["p"].values[frames], N))
    measured = [_series(ds, N) for ds in finer]
    refined = {k: np.stack([x[k] for x in measured]) for k in REFINED}
    vt = ("variant", "time")
    return xr.Dataset(
        {
            **{f"{REFINED[k]}_refined": (vt, x, {
                "long_name": f"{REFINED[k]} of the run at the refined step or tolerances",
                "units": UNITS[k]}) for k, x in refined.items()},
            "refinement_ratio": ("variant", [sf.refined_config(config, v)[1]
                                             for v in fc.variants(config)], {
                "long_name": "how much finer the refined run is: step / 2 or tolerances "
                             "/ 10", "units": "1"}),
            "A_over_L": (vt, np.stack(series["A_over_L"]), {
                "long_name": "waviness A/L of the sine fit (Eqs. 4.1-4.4, joints)",
                "units": "1"}),
            "max_bending_angle": (vt, np.stack(series["bending"]), {
                "long_name": "largest angle between neighbouring rods", "units": "degree"}),
            "out_of_plane": (vt, np.stack(series["out_of_plane"]), {
                "long_name": "largest distance of the centreline from its best-fit plane",
                "units": "fibre radius a"}),
            "end_to_end_length": (vt, np.stack(series["length"]), {
                "long_name": "end-to-end distance", "units": "fibre radius a"}),
            "centreline": (("variant", "snapshot", "point", "xyz"), np.stack(series["shape"]),
                           {"long_name": "centreline points: tail, joints, head",
                            "units": "fibre radius a"}),
            "critical_aspect_ratio": ((), float(critical_aspect_ratio(stiffness)), {
                "long_name": "critical buckle aspect ratio rc of Eq. 3.1", "units": "1"}),
        },
        coords={
            "variant": ("variant", fc.variants(config), fc.VARIANT),
            "time": ("time", time, fc.TIME),
            "snapshot": ("snapshot", np.arange(wanted.size),
                         {"long_name": "snapshot index", "units": "1"}),
            "snapshot_time": ("snapshot", time[frames], {**fc.TIME,
                                                         "long_name": "snapshot time"}),
            "point": ("point", np.arange(Nr + 1),
                      {"long_name": "centreline point (0 = tail, end 1)", "units": "1"}),
            "xyz": ("xyz", ["x1", "x2", "x3"], fc.XYZ),
        },
        attrs={
            "Nr": Nr, "N": N, "stiffness": stiffness,
            "contour_length": 2.0 * N * Nr,
            **figure_attrs(f"Thesis Fig. 3.3: {TITLE}", config, SECTIONS,
                           **sf.numerical_settings(config)),
        },
    )


#: snapshots per row of the 3-D frames: wide enough for each frame's axis names and values
SNAPSHOTS_PER_ROW = 4


def render(ds: xr.Dataset, paths: list[str]) -> None:
    """Rows of 3-D snapshots per variant (:data:`SNAPSHOTS_PER_ROW` a row); below, the
    shape measures against time."""
    n_var = ds.sizes["variant"]
    with st.rc():
        fig, top, bottom, frames = sf.frame_rows(n_var, ds.sizes["snapshot"],
                                                 SNAPSHOTS_PER_ROW, 4.6)
        half = 0.5 * ds.attrs["contour_length"]
        for v, variant_frames in zip(ds["variant"].values, frames, strict=True):
            for k, ax in enumerate(variant_frames):
                title = f"$t = {float(ds['snapshot_time'][k]):g}$"
                if n_var > 1 and k == 0:
                    title = f"{v}: {title}"
                sf.draw_fibre(ax, ds["centreline"].sel(variant=v).values[k],
                              color=st.VARIANT_COLOUR.get(str(v), "k"))
                sf.fibre_axes(ax, half, title=title)
        top.suptitle(f"{TITLE} ($N_r = {ds.attrs['Nr']}$, "
                     f"$E/\\eta\\dot\\gamma = {st.sci(ds.attrs['stiffness'])}$)\n"
                     f"axes in fibre radii $a$, each frame one fibre length wide; grey arrow: "
                     "end-to-end vector, red dot: end 1")
        panels = bottom.subplots(2, 2).ravel()
        panels[-1].set_axis_off()
        t = ds["time"].values
        specs = (("A_over_L", "waviness $A/L$", BENT),
                 ("max_bending_angle", "largest bend between rods [deg]", None),
                 ("out_of_plane", "out of plane [radii]", TWISTED))
        for ax, (name, label, threshold) in zip(panels, specs, strict=False):
            for v in ds["variant"].values:
                ax.plot(t, ds[name].sel(variant=v), **st.variant(str(v)),
                        label=f"{v} variant")
            if threshold is not None:
                ax.axhline(threshold, color="0.5", lw=0.8, ls=":", label="threshold")
            for ts in ds["snapshot_time"].values:
                ax.axvline(ts, color="0.85", lw=0.6, zorder=0)
            ax.set_xlabel(st.TIME)
            ax.set_ylabel(label)
            ax.set_xlim(t[0], t[-1])
        handles, labels = panels[0].get_legend_handles_labels()
        panels[-1].legend(handles, labels, loc="center")
        st.save(fig, paths)


def measure(ds: xr.Dataset) -> Measured:
    """Per variant: the largest waviness and out-of-plane distance, with their times."""
    L0 = ds.attrs["contour_length"]
    t = ds["time"].values
    out: Measured = {"rc": Quantity(float(ds["critical_aspect_ratio"])),
                     "contour_length": Quantity(L0),
                     "bent": Quantity(fc.bends(ds.attrs["stiffness"],
                                               ds.attrs["N"] * ds.attrs["Nr"]))}
    for iv, v in enumerate(fc.variant_names(ds)):
        sel = {"variant": v}
        ratio = float(ds["refinement_ratio"].values[iv])
        base, finer = _extremes(ds, v), _extremes(ds, v, "_refined")
        out.update({f"{v}/{k}": fc.refined(x, finer[k], ratio) for k, x in base.items()})
        w = ds["A_over_L"].sel(sel).values
        oop = ds["out_of_plane"].sel(sel).values
        out.update({f"{v}/t_max_A_over_L": Quantity(t[int(np.argmax(w))]),
                    f"{v}/t_max_out_of_plane": Quantity(t[int(np.argmax(oop))])})
    return out


def _extremes(ds: xr.Dataset, v: str, suffix: str = "") -> dict[str, float]:
    """One run's largest waviness, bending angle and out-of-plane distance and its
    smallest end-to-end length over the fibre length (``suffix="_refined"``: the refined
    run's)."""
    sel = {"variant": v}
    return {"max_A_over_L": float(ds[f"A_over_L{suffix}"].sel(sel).max()),
            "max_bending_angle": float(ds[f"max_bending_angle{suffix}"].sel(sel).max()),
            "min_length": float(ds[f"end_to_end_length{suffix}"].sel(sel).min())
            / ds.attrs["contour_length"],
            "max_out_of_plane": float(ds[f"out_of_plane{suffix}"].sel(sel).max())}


def refinement(ds: xr.Dataset) -> str:
    """The page's sentence on the refined runs, every number from the artifact."""
    return sf.refinement_sentence(ds, _extremes, [
        ("largest waviness {}", "max_A_over_L", ".3f"),
        ("end-to-end length down to {} of the fibre length", "min_length", ".0%"),
        ("centreline up to {} radii out of its plane", "max_out_of_plane", ".2f")])

#: book snippets made from the artifact: ``_generated/fig_3_3_<key>.md``
SNIPPETS = {"refinement": refinement}


def judge(m: Measured) -> list[Finding]:
    """Bent and twisted significantly, measured by waviness and out-of-plane distance."""
    out = []
    rc = m["rc"].value
    for v, q in fc.by_variant(m).items():
        out.append(Finding(
            claim=(f"A fibre well above its critical aspect ratio (ar = 30, rc = {rc:.2f}) "
                   "is bent significantly in the flow (Sec. 3.2, Fig. 3.3)."),
            variant=v, verdict=fc.above(q["max_A_over_L"], BENT), estimate=q["max_A_over_L"],
            criterion=f"largest sine-fit waviness A/L above {BENT}",
            measured=(f"largest A/L at t = {q['t_max_A_over_L'].value:g}; largest angle "
                      f"between neighbouring rods {q['max_bending_angle'].value:.0f} degrees; "
                      f"end-to-end length down to {q['min_length'].value:.0%} of the fibre's"),
            converged=fc.converged_numbers(v, m["bent"].value, q["max_A_over_L"])))
        out.append(Finding(
            claim="The fibre is also twisted significantly (Sec. 3.2, Fig. 3.3).",
            variant=v, verdict=fc.above(q["max_out_of_plane"], TWISTED),
            estimate=q["max_out_of_plane"],
            criterion=(f"some part of the centreline more than {TWISTED:g} radii (one fibre "
                       "diameter) out of the fibre's best-fit plane"),
            measured=(f"at t = {q['t_max_out_of_plane'].value:g}, "
                      f"{q['max_out_of_plane'].value / m['contour_length'].value:.1%} of the "
                      "fibre length"),
            converged=fc.converged_numbers(v, m["bent"].value, q["max_out_of_plane"])))
    return out

