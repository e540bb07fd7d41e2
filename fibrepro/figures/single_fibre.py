"""Shared pieces of the single-fibre figures (thesis Secs. 3.2 and 4.3): runs, periods, plots.

Every single-fibre figure reads the ``rod_chain`` section (beads per rod, Reynolds
number, fibre Poisson ratio, time step, the model variants to run and the integrator of
the corrected one) and its own section, runs the rod chain once per variant, and
compares with Jeffery's equation twice:

* with the shape factor of the straight chain itself, ``lambda = 1 - 1/Nr^2``
  (:mod:`fibrepro.rodchain.rigid_limit`), the rigid limit of the model;
* with the shape factor the thesis uses, Eq. 2.8's equivalent ellipsoid of a cylinder of
  aspect ratio ``ar = N Nr``, ``ae = 1.24 ar / sqrt(ln ar)``.

Integrators (:func:`integrator`, recorded in every artifact by :func:`numerical_settings`):

* variant ``"thesis"``: the explicit scheme of Appendix A (:func:`fibrepro.rodchain.simulate`)
  at ``rod_chain.dt``, the only form its equations have (:mod:`fibrepro.rodchain.ode`): the
  faithful reproduction;
* variant ``"corrected"``: ``rod_chain.corrected_integrator``, by default the numba Radau
  IIA on the ODE of :mod:`fibrepro.rodchain.ode` at tolerances chosen for an error of at
  most 1e-4 in the end-to-end vector over the contour length ``R/L`` over each figure's
  window (the configuration's ``source`` note gives the measurement), its states turned
  into :func:`simulate`'s frames by :func:`fibrepro.rodchain.frames.ode_run`; or, with
  ``method: scheme``, the explicit scheme at ``rod_chain.dt`` as for the thesis variant.
  Either way the frames are saved at the same times.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np
import xarray as xr
from numpy.typing import ArrayLike, NDArray

import fibrepro.figures.style as st
from fibrepro.figures.common import variants
from fibrepro.flow import simple_shear_gradient
from fibrepro.jeffery import (
    effective_aspect_ratio,
    exact_orientation,
    jeffery_period,
    shape_factor,
)
from fibrepro.rodchain import Integrator, RodChainParameters, solve, solve_many
from fibrepro.rodchain.drag import drag_law_for
from fibrepro.rodchain.frames import BODY_INTERVAL
from fibrepro.rodchain.rigid_limit import (
    chain_effective_aspect_ratio,
    chain_period,
    chain_shape_factor,
)
from fibrepro.rodchain.solver import SCHEME

#: tolerance on save_interval / dt being a whole number of steps
STEP_TOL = 1.0e-9
#: hysteresis of the zero-crossing detector: a component must pass from below -h to above
#: +h (or back) to count, so that round-off and small wobbles about zero do not
CROSSING_HYSTERESIS = 0.05




def steps_per_save(interval: float, dt: float) -> int:
    """Whole number of time steps in a save interval (validated by the configuration)."""
    n = interval / dt
    if abs(n - round(n)) > STEP_TOL * max(1.0, n) or round(n) < 1:
        raise ValueError(f"save interval {interval} is not a whole number of steps dt = {dt}")
    return round(n)


def unit(p: ArrayLike) -> NDArray[np.float64]:
    """A configured direction, normalised (the configuration checks it is non-zero)."""
    v = np.asarray(p, dtype=float)
    return v / np.linalg.norm(v)


def parameters(config: Mapping[str, Any], *, Nr: int, stiffness: float, t_end: float,
               save_interval: float, variant: str, N: int | None = None
               ) -> RodChainParameters:
    """Rod-chain parameters from the ``rod_chain`` section and a figure's values."""
    rc = config["rod_chain"]
    dt = float(rc["dt"])
    return RodChainParameters(
        Nr=int(Nr), N=int(rc["N"] if N is None else N), Re=float(rc["Re"]),
        stiffness=float(stiffness), nu=float(rc["nu"]), dt=dt, t_end=float(t_end),
        save_every=steps_per_save(float(save_interval), dt), variant=variant,
        drag_law=drag_law_for(variant, rc.get("drag_law", "beads")))


#: the methods ``rod_chain.corrected_integrator.method`` may name (the schema's
#: ``$defs/integrator``)
CONFIG_METHODS = ("radau", "dopri5", SCHEME)
SCHEME_TEXT = "explicit scheme of Appendix A (fibrepro.rodchain.simulate) at rod_chain.dt"
FIELD = "rod_chain.corrected_integrator"


def integrator(config: Mapping[str, Any], variant: str) -> Integrator:
    """How ``variant`` is integrated: the corrected variant by ``rod_chain.corrected_integrator``
    (:meth:`fibrepro.rodchain.Integrator.from_config`), the thesis variant always by the
    explicit scheme (it has no ODE form)."""
    if variant != "corrected":
        return Integrator(SCHEME)
    try:
        chosen = config["rod_chain"]["corrected_integrator"]
    except KeyError:
        raise ValueError(f"{FIELD} is missing: it says how the corrected variant is "
                         f"integrated (method {', '.join(CONFIG_METHODS)})") from None
    if chosen.get("method") not in CONFIG_METHODS:
        raise ValueError(f"{FIELD}.method must be one of {CONFIG_METHODS}, got "
                         f"{chosen.get('method')!r}")
    return Integrator.from_config(chosen, FIELD)


def simulate_variant(config: Mapping[str, Any], params: RodChainParameters, p0: ArrayLike
                     ) -> xr.Dataset:
    """One run of ``params`` (its variant) from the unit vector ``p0`` with that variant's
    :func:`integrator` (:func:`fibrepro.rodchain.solve`).

    The Dataset of :func:`fibrepro.rodchain.simulate` either way, with frames at the same
    times; from an adaptive integrator it lacks the ``step`` coordinate.
    """
    return solve(params, p0, integrator(config, params.variant))[0]


def run(config: Mapping[str, Any], p0: ArrayLike, **kwargs: Any) -> xr.Dataset:
    """One rod-chain run (see :func:`parameters` for the keywords) with the variant's
    :func:`integrator`."""
    return simulate_variant(config, parameters(config, **kwargs), unit(p0))


def run_many(config: Mapping[str, Any], p0: ArrayLike, **kwargs: Any) -> xr.Dataset:
    """Runs from each row of ``p0`` (``(n, 3)`` unit vectors) with the same parameters
    (:func:`fibrepro.rodchain.solve_many`): the Dataset of
    :func:`fibrepro.rodchain.simulate_ensemble`, leading dimension ``fibre``."""
    params = parameters(config, **kwargs)
    starts = np.asarray(p0, dtype=float)
    return solve_many(params, starts, integrator(config, params.variant))[0]


#: how much finer the refined run of a single-fibre figure is: the explicit scheme's step
#: is halved, an adaptive integrator's tolerances are divided by ten
STEP_REFINE, TOL_REFINE = 2.0, 10.0


def refined_config(config: Mapping[str, Any], variant: str) -> tuple[dict[str, Any], float]:
    """``config`` with ``variant``'s integration refined, and the refinement ratio: the
    explicit scheme at ``rod_chain.dt / STEP_REFINE``, an adaptive integrator at its
    tolerances / ``TOL_REFINE`` (the numerical-error estimate of
    :func:`fibrepro.figures.common.refined`)."""
    chain = dict(config["rod_chain"])
    if integrator(config, variant).method == SCHEME:
        return {**config, "rod_chain": {**chain, "dt": float(chain["dt"]) / STEP_REFINE}}, (
            STEP_REFINE)
    how = dict(chain["corrected_integrator"])
    how["rtol"], how["atol"] = (float(how[k]) / TOL_REFINE for k in ("rtol", "atol"))
    return {**config, "rod_chain": {**chain, "corrected_integrator": how}}, TOL_REFINE


def run_variants(config: Mapping[str, Any], p0: ArrayLike, *, many: bool = False,
                 **kwargs: Any) -> tuple[list[xr.Dataset], list[xr.Dataset]]:
    """Per variant of ``config`` (:func:`fibrepro.figures.common.variants`, in its order):
    the run at the configured integration and the same run refined
    (:func:`refined_config`). Keywords as :func:`parameters`; ``many``: ``p0`` holds one
    start per row (:func:`run_many`), else one start (:func:`run`)."""
    how = run_many if many else run
    runs = [how(config, p0, **kwargs, variant=v) for v in variants(config)]
    finer = [how(refined_config(config, v)[0], p0, **kwargs, variant=v)
             for v in variants(config)]
    return runs, finer


def refinement_sentence(ds: xr.Dataset, numbers: Callable[..., dict[str, float]],
                        items: Sequence[tuple[str, str, str]]) -> str:
    """A page's sentence on a figure's refined runs: per variant, for each
    ``(words, key, form)`` of ``items``, ``words`` with its ``{}`` replaced by "``b``
    instead of ``a``", the number ``key`` at the refined step (``b = numbers(ds, v,
    "_refined")``) and at the figure's (``a = numbers(ds, v)``), both formatted by
    ``form``."""
    def describe(a: Mapping[str, float], b: Mapping[str, float]) -> str:
        return ", ".join(words.format(f"{b[key]:{form}} instead of {a[key]:{form}}")
                         for words, key, form in items)

    parts = [f"{v} variant: " + describe(numbers(ds, v), numbers(ds, v, "_refined"))
             for v in (str(x) for x in ds["variant"].values)]
    return "At the refined step or tolerance: " + "; ".join(parts) + ".\n"


def refinement_by_stiffness(ds: xr.Dataset, stiffnesses: Sequence[float],
                            cell: Callable[[str, float], str], intro: str,
                            lead: Callable[[str], str] = lambda v: f"{v} variant") -> str:
    """A page's sentence on a figure's refined runs at several stiffnesses: ``intro``,
    then per variant ``lead(v)`` and ``cell(v, E)`` for each of ``stiffnesses``."""
    parts = [f"{lead(v)}: " + "; ".join(cell(v, E) for E in stiffnesses)
             for v in (str(x) for x in ds["variant"].values)]
    return intro + ". ".join(parts) + ".\n"


def integrator_settings(config: Mapping[str, Any]) -> dict[str, Any]:
    """Per configured variant, the integrator and its step or tolerances, and ``dt``
    (the explicit scheme's step; the frames are saved at multiples of it either way)."""
    integrators: dict[str, dict[str, Any]] = {}
    for v in variants(config):
        how = integrator(config, v)
        if how.method == SCHEME:
            integrators[v] = {**how.settings(), "description": SCHEME_TEXT,
                              "dt": float(config["rod_chain"]["dt"])}
        else:
            integrators[v] = {
                **how.settings(),
                "description": f"{how.method} on the ODE of fibrepro.rodchain.ode "
                "(fibrepro.rodchain.integrate), frames by fibrepro.rodchain.frames.ode_run",
                "body_vectors": "rod 1's carried over the dense output every "
                                f"{BODY_INTERVAL:g} flow units, the others from the twist"}
    return {"integrators": integrators, "dt": float(config["rod_chain"]["dt"])}


def numerical_settings(config: Mapping[str, Any]) -> dict[str, Any]:
    """What the artifacts record beside the configuration: :func:`integrator_settings`,
    the Jeffery solution and the zero-crossing detector."""
    return {
        **integrator_settings(config),
        "jeffery": "exact solution exp(M t) p0 / |exp(M t) p0| (fibrepro.jeffery)",
        "crossing_hysteresis": CROSSING_HYSTERESIS,
    }


# ------------------------------------------------------------------ Jeffery references
def lambda_cylinder(ar: float) -> float:
    """Shape factor of Eq. 2.8 for a cylinder of aspect ratio ``ar`` (thesis's Jeffery)."""
    return float(shape_factor(effective_aspect_ratio(ar)))


def period_cylinder(ar: float) -> float:
    """Jeffery period (Eq. 2.10) at Eq. 2.8's effective aspect ratio of ``ar``."""
    return float(jeffery_period(effective_aspect_ratio(ar)))


def jeffery(p0: ArrayLike, time: ArrayLike, lam: float) -> NDArray[np.float64]:
    """Jeffery's exact orientation in the thesis's simple shear, shape ``time + (3,)``."""
    return exact_orientation(unit(p0), np.asarray(time, dtype=float),
                             simple_shear_gradient(1.0), lam)


def reference_attrs(Nr: int, ar: float) -> dict[str, float]:
    """Shape factors and periods of the two Jeffery references, as artifact attributes."""
    return {
        "lambda_chain": float(chain_shape_factor(Nr)),
        "ae_chain": float(chain_effective_aspect_ratio(Nr)),
        "period_chain": float(chain_period(Nr)),
        "lambda_eq_2_8": lambda_cylinder(ar),
        "ae_eq_2_8": float(effective_aspect_ratio(ar)),
        "period_eq_2_8": period_cylinder(ar),
    }


# ------------------------------------------------------------------ periods
def crossing_times(t: ArrayLike, x: ArrayLike, hysteresis: float = CROSSING_HYSTERESIS
                   ) -> NDArray[np.float64]:
    """Times at which ``x`` changes sign, ignoring excursions smaller than ``hysteresis``.

    A crossing is counted when ``x`` passes from below ``-h`` to above ``+h`` or back;
    its time is the last sign change before that, interpolated linearly.
    """
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    out: list[float] = []
    state = 0.0 if abs(x[0]) <= hysteresis else float(np.sign(x[0]))
    for k in range(1, x.size):
        side = 1.0 if x[k] > hysteresis else (-1.0 if x[k] < -hysteresis else 0.0)
        if side == 0.0 or side == state:
            continue
        if state != 0.0:
            j = k
            while j > 0 and np.sign(x[j - 1]) == np.sign(x[k]):
                j -= 1
            frac = x[j - 1] / (x[j - 1] - x[j])
            out.append(float(t[j - 1] + frac * (t[j] - t[j - 1])))
        state = side
    return np.asarray(out)


def downward_crossings(t: ArrayLike, x: ArrayLike) -> NDArray[np.float64]:
    """Times where ``x`` crosses zero from above, by linear interpolation (no hysteresis).

    One per period for a component that turns once per orbit; used where the first
    orbit's period is wanted exactly, before any drift or noise.
    """
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    i = np.flatnonzero((x[:-1] > 0) & (x[1:] <= 0))
    return t[i] - x[i] * (t[i + 1] - t[i]) / (x[i + 1] - x[i])


def period(crossings: ArrayLike) -> float:
    """Period from the crossing times: mean of ``c[k + 2] - c[k]`` (NaN for < 3 crossings).

    A component crosses zero twice per period; pairing every other crossing makes the
    estimate insensitive to unequal half periods.
    """
    c = np.asarray(crossings, dtype=float)
    return float(np.mean(c[2:] - c[:-2])) if c.size >= 3 else math.nan


def orientation_period(t: ArrayLike, p: ArrayLike) -> tuple[float, NDArray[np.float64]]:
    """Period of a direction ``p(t)`` (shape ``(time, 3)``) from the zero crossings of p1, p3.

    Returns the mean of every full-period estimate ``c[k + 2] - c[k]`` of both components
    (NaN if neither has three crossings) and the estimates themselves, whose spread shows
    how periodic the motion is.
    """
    p = np.asarray(p, dtype=float)
    estimates = [np.asarray(c[2:] - c[:-2]) for c in
                 (crossing_times(t, p[:, 0]), crossing_times(t, p[:, 2])) if c.size >= 3]
    values = np.concatenate(estimates) if estimates else np.array([])
    return (float(values.mean()) if values.size else math.nan), values


def full_periods(crossings: ArrayLike) -> list[tuple[float, float]]:
    """Consecutive windows ``[c[2k], c[2k + 2])``, each one full period."""
    c = np.asarray(crossings, dtype=float)
    return [(float(c[k]), float(c[k + 2])) for k in range(0, c.size - 2, 2)]


# ------------------------------------------------------------------ verdicts
# ------------------------------------------------------------------ plotting
VARIANT_STYLE = {"thesis": "-", "corrected": "--"}
JEFFERY_CHAIN = {"color": "k", "ls": ":", "lw": 1.2}
JEFFERY_EQ_2_8 = {"color": "C3", "ls": "--", "lw": 0.9}
LABEL_CHAIN = r"Jeffery, chain's own $\lambda = 1 - 1/N_r^2$"
LABEL_EQ_2_8 = r"Jeffery, Eq. 2.8 (cylinder of aspect ratio $N N_r$)"


def variant_style(variant: str) -> str:
    return VARIANT_STYLE.get(variant, "-")


def draw_fibre(ax: Any, points: NDArray[np.float64], *, color: str = "C0",
               end_marker: bool = True) -> None:
    """Draw a fibre centreline (``(Nr + 1, 3)`` points) on a 3-D axes, with its
    end-to-end vector (grey arrow, tail to head) and ``end 1`` (the tail) marked."""
    centred = points - points.mean(axis=0)
    ax.plot(centred[:, 0], centred[:, 1], centred[:, 2], color=color, lw=1.6)
    tail, head = centred[0], centred[-1]
    ax.quiver(*tail, *(head - tail), color="0.45", lw=0.8, arrow_length_ratio=0.12)
    if end_marker:
        ax.scatter(*tail, color="C3", s=10, depthshade=False)


#: axis labels of the 3-D fibre frames: the thesis's simple shear has its flow along x1,
#: its velocity gradient along x3 and its vorticity along x2 (:mod:`fibrepro.flow`);
#: the centreline is stored in fibre radii ``a``
FRAME_AXES = (r"$x_1/a$ flow", r"$x_2/a$ vort.", r"$x_3/a$ grad.")
#: (tick pad, label pad) in points of each frame axis: drawn close so that small frames
#: keep their data large; the vorticity axis, seen end-on, keeps its values off x1's
FRAME_PADS = ((-3.0, -7.0), (-1.0, -3.0), (-3.0, -7.0))
#: height of a row of 3-D frames [in] and the layout's vertical space between rows (a
#: fraction of the figure), so that a frame's title clears the axis names above it
FRAME_ROW_IN, FRAME_HSPACE = 1.9, 0.06


def frame_ticks(half: float) -> list[float]:
    """Ticks of a frame of half-width ``half``: 0 and the largest 1, 2 or 5 times a power
    of ten at most 0.7 ``half`` on either side, away from the cube's corners, where the
    values of two axes would meet."""
    reach = 0.7 * half
    power = 10.0 ** math.floor(math.log10(reach))
    step = max(m * power for m in (1.0, 2.0, 5.0) if m * power <= reach)
    return [-step, 0.0, step]


def fibre_axes(ax: Any, half: float, *, title: str = "") -> None:
    """Common limits and view of a fibre snapshot: a cube of half-width ``half`` about the
    centroid, in fibre radii ``a``, its three axes named (:data:`FRAME_AXES`) and ticked
    with their values (:func:`frame_ticks`), so that each frame carries its own scale."""
    for setter in (ax.set_xlim, ax.set_ylim, ax.set_zlim):
        setter(-half, half)
    ax.set_box_aspect((1.0, 1.0, 1.0), zoom=0.88)
    ax.view_init(elev=18.0, azim=-70.0)
    ax.set_facecolor("none")  # a frame's background must not hide its neighbour's names
    ticks = frame_ticks(half)
    for axis, name, (pad, labelpad) in zip((ax.xaxis, ax.yaxis, ax.zaxis), FRAME_AXES,
                                            FRAME_PADS, strict=True):
        axis.set_ticks(ticks)
        axis.set_ticklabels([f"{t:g}" for t in ticks])
        axis.set_tick_params(pad=pad)
        axis.labelpad = labelpad
        axis.set_label_text(name)
    if title:
        ax.set_title(title, pad=0)


def frame_rows(n_variants: int, n_frames: int, per_row: int, below_in: float
               ) -> tuple[Any, Any, Any, list[list[Any]]]:
    """The layout of Figs. 3.3 and 3.6 (call inside :func:`fibrepro.figures.style.rc`):
    for each variant, rows of ``n_frames`` 3-D frames, ``per_row`` a row, above a
    subfigure ``below_in`` inches tall for the panels; the cells past ``n_frames`` in a
    variant's last row are switched off. Returns the figure, the frames' and the panels'
    subfigures, and each variant's ``n_frames`` frame axes in order."""
    cols = min(n_frames, per_row)
    rows = -(-n_frames // cols)
    frames_in = FRAME_ROW_IN * rows * n_variants
    fig = st.blank(height=frames_in + below_in)
    fig.get_layout_engine().set(hspace=FRAME_HSPACE)
    top, bottom = fig.subfigures(2, 1, height_ratios=(frames_in, below_in))
    axes = top.subplots(rows * n_variants, cols, subplot_kw={"projection": "3d"},
                        squeeze=False)
    frames = []
    for i in range(n_variants):
        cells = [axes[i * rows + k // cols, k % cols] for k in range(rows * cols)]
        for ax in cells[n_frames:]:
            ax.set_axis_off()
        frames.append(cells[:n_frames])
    return fig, top, bottom, frames


def as_list(values: Sequence[Any]) -> list[float]:
    return [float(v) for v in values]
