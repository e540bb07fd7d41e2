"""Thesis Fig. 3.6: nine consecutive frames of a strongly flexing fibre.

``Nr = 30`` rods (aspect ratio 30) at ``E / (eta gamma_dot) = 1e4``. The thesis (Sec. 3.2)
reads two things off its nine frames: the ends of the fibre suddenly "bounce back" after
a heavy deformation (frames 6-9), and the fibre cuts across and passes through itself
(frames 3-5), which a solid fibre cannot do (the rod chain has no contact forces).

The frames are placed around the first fold of the fibre, the first minimum of the
end-to-end length below half the fibre length: the first frame is ``lead_time`` before
it, then one every ``frame_interval``. Contact is measured at every saved frame of the
run (:mod:`fibrepro.figures.fibre_geometry`): the smallest axis-to-axis distance between
rods at least two apart in the chain (below the fibre diameter 2 the solid fibre
overlaps itself), and the pass-through events, where the separation of two rods in
contact along their common normal changes sign.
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
from fibrepro.figures.common import Finding, Measured, Quantity
from fibrepro.provenance import figure_attrs

NAME = "fig_3_6"
SECTIONS = ("rod_chain", "fig_3_6")
TITLE = "nine consecutive frames of a strongly flexing fibre"

#: the fold: the end-to-end length falls below this fraction of the fibre length.
#: Chosen: a fibre whose ends have come within half its length is bent back on itself,
#: far beyond the 5 % waviness that counts as "bent significantly" (Fig. 3.3's BENT);
#: the nine frames are placed around the first such minimum
FOLD = 0.5
#: "bounce back": after the fold the ends separate again by at least this fraction of
#: the fibre length within the frames. Chosen: ten times the inertial error of a chain's
#: path (common.INERTIA_ERROR), so that a wobble of the ends is not a rebound, and a
#: fifth of the depth FOLD the fibre must have reached first
REBOUND = 0.1


def fold_time(time: np.ndarray, length: np.ndarray, contour: float) -> float:
    """Time of the first local minimum of the end-to-end length below ``FOLD`` of it.

    NaN when the length never falls that low.
    """
    below = np.flatnonzero(length < FOLD * contour)
    if below.size == 0:
        return float("nan")
    k = int(below[0])
    while k + 1 < length.size and length[k + 1] <= length[k]:
        k += 1
    return float(time[k])


def compute(config: Mapping[str, Any]) -> xr.Dataset:
    """Contact and length at every frame; the nine frames around the first fold."""
    sec = config["fig_3_6"]
    N = int(config["rod_chain"]["N"])
    Nr, stiffness = int(sec["Nr"]), float(sec["stiffness"])
    n_frames, interval = int(sec["frames"]), float(sec["frame_interval"])
    contour = 2.0 * N * Nr
    names = fc.variants(config)
    out: dict[str, list[Any]] = {k: [] for k in (
        "length", "contact", "pair", "fold", "frame_time", "shape", "events",
        "length_refined", "contact_refined", "events_refined")}
    time = np.empty(0)
    run = {"Nr": Nr, "stiffness": stiffness, "t_end": sec["t_end"],
           "save_interval": sec["save_interval"]}
    for v in names:
        ds = sf.run(config, sec["p0"], **run, variant=v)
        fine = sf.run(sf.refined_config(config, v)[0], sec["p0"], **run, variant=v)
        out["length_refined"].append(fine["end_to_end_length"].values)
        out["contact_refined"].append(geo.self_contact(fine["r"].values, fine["p"].values,
                                                       N).distance)
        out["events_refined"].append([e[0] for e in geo.pass_through_events(
            fine["time"].values, fine["r"].values, fine["p"].values, N)])
        time = ds["time"].values
        r, p = ds["r"].values, ds["p"].values
        length = ds["end_to_end_length"].values
        contact = geo.self_contact(r, p, N)
        t_fold = fold_time(time, length, contour)
        start = (t_fold if np.isfinite(t_fold) else float(time[np.argmin(length)])
                 ) - float(sec["lead_time"])
        wanted = np.clip(start + interval * np.arange(n_frames), time[0], time[-1])
        frames = np.array([int(np.argmin(np.abs(time - t))) for t in wanted])
        out["length"].append(length)
        out["contact"].append(contact.distance)
        out["pair"].append(np.stack([contact.rod_i, contact.rod_j], axis=-1) + 1)
        out["fold"].append(t_fold)
        out["frame_time"].append(time[frames])
        out["shape"].append(geo.joints(r[frames], p[frames], N))
        out["events"].append(geo.pass_through_events(time, r, p, N))
    n_events = max(1, max(len(e) for e in out["events"]))
    ev_time = np.full((len(names), n_events), np.nan)
    ev_pair = np.zeros((len(names), n_events, 2), dtype=np.int64)
    for i, events in enumerate(out["events"]):
        for k, (t_e, a, b) in enumerate(events):
            ev_time[i, k] = t_e
            ev_pair[i, k] = (a + 1, b + 1)
    n_fine = max(1, max(len(e) for e in out["events_refined"]))
    fine_time = np.full((len(names), n_fine), np.nan)
    for i, events in enumerate(out["events_refined"]):
        fine_time[i, :len(events)] = events
    vt = ("variant", "time")
    return xr.Dataset(
        {
            "end_to_end_length_refined": (vt, np.stack(out["length_refined"]), {
                "long_name": "end_to_end_length of the run at the refined step or "
                             "tolerances", "units": "fibre radius a"}),
            "contact_distance_refined": (vt, np.stack(out["contact_refined"]), {
                "long_name": "contact_distance of the refined run", "units": "fibre radius a"}),
            "pass_through_time_refined": (("variant", "event_refined"), fine_time, {
                **fc.TIME, "long_name": "pass_through_time of the refined run (NaN: no "
                                        "event)"}),
            "refinement_ratio": ("variant", [sf.refined_config(config, v)[1] for v in names],
                                 {"long_name": "how much finer the refined run is: step / 2 "
                                               "or tolerances / 10", "units": "1"}),
            "end_to_end_length": (vt, np.stack(out["length"]), {
                "long_name": "end-to-end distance", "units": "fibre radius a"}),
            "contact_distance": (vt, np.stack(out["contact"]), {
                "long_name": "smallest axis distance between rods two or more apart",
                "units": "fibre radius a"}),
            "contact_pair": ((*vt, "pair"), np.stack(out["pair"]), {
                "long_name": "the closest pair of rods (thesis numbering)", "units": "1"}),
            "fold_time": (("variant",), np.asarray(out["fold"]), {
                "long_name": "first minimum of the end-to-end length below half the fibre "
                             "length", **fc.TIME}),
            "frame_time": (("variant", "frame"), np.stack(out["frame_time"]), {
                **fc.TIME, "long_name": "time of each frame"}),
            "centreline": (("variant", "frame", "point", "xyz"), np.stack(out["shape"]), {
                "long_name": "centreline points: tail (end 1), joints, head",
                "units": "fibre radius a"}),
            "pass_through_time": (("variant", "event"), ev_time, {
                **fc.TIME, "long_name": "time at which two rods pass through each other "
                                        "(NaN: no event)"}),
            "pass_through_pair": (("variant", "event", "pair"), ev_pair, {
                "long_name": "rods that pass through each other (thesis numbering; 0: none)",
                "units": "1"}),
        },
        coords={
            "variant": ("variant", names, fc.VARIANT),
            "time": ("time", time, fc.TIME),
            "frame": ("frame", np.arange(1, n_frames + 1),
                      {"long_name": "frame number", "units": "1"}),
            "event": ("event", np.arange(n_events),
                      {"long_name": "pass-through event index", "units": "1"}),
            "event_refined": ("event_refined", np.arange(n_fine),
                              {"long_name": "pass-through event index, refined run",
                               "units": "1"}),
            "pair": ("pair", ["i", "j"], {"long_name": "rod of the pair", "units": "1"}),
            "point": ("point", np.arange(Nr + 1),
                      {"long_name": "centreline point (0 = tail, end 1)", "units": "1"}),
            "xyz": ("xyz", ["x1", "x2", "x3"], fc.XYZ),
        },
        attrs={
            "Nr": Nr, "N": N, "stiffness": stiffness,
            "contour_length": contour, "diameter": geo.DIAMETER,
            **figure_attrs(f"Thesis Fig. 3.6: {TITLE}", config, SECTIONS,
                           **sf.numerical_settings(config)),
        },
    )


def _window(ds: xr.Dataset, v: Any) -> np.ndarray:
    ft = ds["frame_time"].sel(variant=v).values
    t = ds["time"].values
    return (t >= ft[0] - 1e-9) & (t <= ft[-1] + 1e-9)


#: frames in a row of the figure: the nine frames fit two rows on the book's width
FRAMES_PER_ROW = 5


def render(ds: xr.Dataset, paths: list[str]) -> None:
    """Rows of 3-D frames per variant (:data:`FRAMES_PER_ROW` a row); below, length and
    contact."""
    n_var = ds.sizes["variant"]
    with st.rc():
        fig, top, bottom, frames = sf.frame_rows(n_var, ds.sizes["frame"], FRAMES_PER_ROW, 3.4)
        half = 0.5 * ds.attrs["contour_length"]
        t = ds["time"].values
        for v, variant_frames in zip(ds["variant"].values, frames, strict=True):
            for k, ax in enumerate(variant_frames):
                ft = float(ds["frame_time"].sel(variant=v)[k])
                j = int(np.argmin(np.abs(t - ft)))
                touching = bool(geo.overlaps(float(ds["contact_distance"].sel(variant=v)[j])))
                sf.draw_fibre(ax, ds["centreline"].sel(variant=v).values[k],
                              color="#CC79A7" if touching else st.VARIANT_COLOUR.get(str(v), "k"))
                title = f"{k + 1}: $t = {ft:.2f}$" + (" overlap" if touching else "")
                if n_var > 1 and k == 0:
                    title = f"{v}, {title}"
                sf.fibre_axes(ax, half, title=title)
        top.suptitle(f"{TITLE} ($N_r = {ds.attrs['Nr']}$, "
                     f"$E/\\eta\\dot\\gamma = {st.sci(ds.attrs['stiffness'])}$)\n"
                     f"axes in fibre radii $a$, each frame one fibre length wide; pink: rods "
                     "closer than a diameter; red dot: end 1")
        ax_l, ax_d = bottom.subplots(1, 2)
        for v in ds["variant"].values:
            L = ds["end_to_end_length"].sel(variant=v).values / ds.attrs["contour_length"]
            ax_l.plot(t, L, **st.variant(str(v)), label=f"{v} variant")
            ax_d.plot(t, ds["contact_distance"].sel(variant=v), **st.variant(str(v)))
            ft = ds["frame_time"].sel(variant=v).values
            for ax in (ax_l, ax_d):
                ax.axvspan(ft[0], ft[-1], color="0.92", zorder=0)
            ev = ds["pass_through_time"].sel(variant=v).values
            ev = ev[np.isfinite(ev)]
            ax_d.plot(ev, np.zeros_like(ev), "v", color="#CC79A7", ms=5,
                      label="rods pass through each other")
        ax_d.axhline(ds.attrs["diameter"], color="0.4", lw=0.8, ls=":", label="fibre diameter")
        ax_l.set_ylabel(r"$|\mathbf{R}|/L$")
        ax_d.set_ylabel("closest approach [radii]")
        ax_d.set_ylim(-0.3, 6.0)
        first = float(ds["frame_time"].values.min())
        for ax in (ax_l, ax_d):
            ax.set_xlabel(st.TIME + " (shaded: frames)")
            ax.set_xlim(max(t[0], first - 15.0), t[-1])
        st.legend_below(bottom, [ax_l, ax_d], ncol=2)
        st.save(fig, paths)


def measure(ds: xr.Dataset) -> Measured:
    """Per variant, within the nine frames: the shortest end-to-end length and the
    rebound after it (fractions of the fibre length), the closest approach of two rods
    and the number of pass-through events, each with its numerical error from the
    refined run (:func:`fibrepro.figures.common.refined`)."""
    t = ds["time"].values
    out: Measured = {"diameter": Quantity(ds.attrs["diameter"]),
                     "bent": Quantity(fc.bends(ds.attrs["stiffness"],
                                               ds.attrs["N"] * ds.attrs["Nr"]))}
    for iv, v in enumerate(fc.variant_names(ds)):
        w = _window(ds, v)
        Lw = ds["end_to_end_length"].sel(variant=v).values[w]
        k = int(np.argmin(Lw))
        d = ds["contact_distance"].sel(variant=v).values
        ev = ds["pass_through_time"].sel(variant=v).values
        ratio = float(ds["refinement_ratio"].values[iv])
        base, finer = _numbers(ds, v), _numbers(ds, v, "_refined")
        out.update({f"{v}/{key}": fc.refined(x, finer[key], ratio) for key, x in base.items()})
        out.update({f"{v}/t_min_length": Quantity(float(t[w][k])),
                    f"{v}/overlap_frames": Quantity(float(np.sum(geo.overlaps(d[w])))),
                    f"{v}/pass_throughs_run": Quantity(float(np.isfinite(ev).sum()))})
    return out


def _numbers(ds: xr.Dataset, v: Any, suffix: str = "") -> dict[str, float]:
    """Within the nine frames of variant ``v`` (``suffix="_refined"``: of its refined
    run, in the same window): the shortest end-to-end length and the rebound after it
    over the fibre length, the closest approach of two rods and the pass-through events."""
    t, w = ds["time"].values, _window(ds, v)
    L0 = ds.attrs["contour_length"]
    Lw = ds[f"end_to_end_length{suffix}"].sel(variant=v).values[w]
    k = int(np.argmin(Lw))
    ev = ds[f"pass_through_time{suffix}"].sel(variant=v).values
    inside = np.isfinite(ev) & (ev >= t[w][0]) & (ev <= t[w][-1])
    return {"min_length": float(Lw[k]) / L0, "rebound": float(Lw[k:].max() - Lw[k]) / L0,
            "closest": float(ds[f"contact_distance{suffix}"].sel(variant=v).values[w].min()),
            "pass_throughs": float(inside.sum())}


def refinement(ds: xr.Dataset) -> str:
    """The page's sentence on the refined runs, every number from the artifact."""
    return sf.refinement_sentence(ds, _numbers, [
        ("shortest end-to-end length {} of the fibre length", "min_length", ".0%"),
        ("rebound {}", "rebound", ".0%"), ("closest approach {} radii", "closest", ".2f"),
        ("{} pass-through event(s) within the frames", "pass_throughs", ".0f")])

#: book snippets made from the artifact: ``_generated/fig_3_6_<key>.md``
SNIPPETS = {"refinement": refinement}


def judge(m: Measured) -> list[Finding]:
    """The ends bounce back; the fibre passes through itself, within the nine frames."""
    out = []
    for v, q in fc.by_variant(m).items():
        out.append(fc.two_part(
            fc.below(q["min_length"], FOLD), q["rebound"], REBOUND, variant=v,
            claim=("After the heavy deformation the ends of the fibre suddenly bounce back "
                   "(Sec. 3.2, frames 6-9 of Fig. 3.6)."),
            criterion=(f"within the nine frames the end-to-end length falls below "
                       f"{FOLD:.0%} of the fibre length and then grows again by more than "
                       f"{REBOUND:.0%} of it (the estimate: that growth)"),
            measured=(f"shortest end-to-end length {q['min_length'].value:.0%} of the fibre "
                      f"length at t = {q['t_min_length'].value:.2f}"),
            converged=fc.converged_numbers(v, m["bent"].value, q["min_length"],
                                           q["rebound"])))
        out.append(Finding(
            claim=("The fibre cuts across and passes through itself (Sec. 3.2, frames 3-5 of "
                   "Fig. 3.6)."),
            variant=v, verdict=fc.above(q["pass_throughs"], 0.5),
            estimate=q["pass_throughs"],
            criterion=("at least one event within the nine frames where two rods in contact "
                       "(axes closer than a fibre diameter) pass through each other: their "
                       "separation along the common normal changes sign"),
            measured=(f"closest approach of two rods {q['closest'].value:.2f} radii "
                      f"(diameter {m['diameter'].value:g}); {q['overlap_frames'].value:.0f} "
                      f"frames overlap; {q['pass_throughs_run'].value:.0f} event(s) over the "
                      "whole run"),
            converged=fc.converged_numbers(v, m["bent"].value, q["pass_throughs"])))
    return out

