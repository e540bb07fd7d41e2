"""One figure style for the book: sizes, fonts, the encoding of the variants, legends, bands.

Every figure's ``render`` draws through this module, so that the same thing looks the
same on every page:

- **size**: a figure is :data:`WIDTH_IN` inches wide (:func:`figure`), shown at the
  book's column width :data:`PAGE_PX` CSS pixels (and kept at least :data:`PHONE_PX`
  wide on a phone, where it scrolls sideways inside its frame: ``book/_static``);
- **fonts**: :data:`RC` sets every text size; no text is smaller than
  :data:`MIN_FONT_PT`, which is :data:`MIN_FONT_PX` CSS pixels or more at both widths
  (:func:`rendered_px`, checked on every figure by ``tests/test_figure_style.py``);
- **variants**: the rod-chain variant is always its line style and, where colour is
  free, its colour (:func:`variant`); the two Jeffery references always
  :data:`JEFFERY` (colour, line style, label);
- **legends** sit outside the data, below the axes (:func:`legend_below`);
- **bands** (+-2 standard errors) are a light fill with edge lines of their curve's
  colour (:func:`band`), so that overlapping bands stay apart.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from fibrepro.savefig import save_figure

#: every figure's width in inches (the book's column at about 96 CSS px per inch)
WIDTH_IN = 7.5
#: resolution of the PNG files
DPI = 150
#: width of the book's main column in CSS px at a 1280 px wide window (measured in
#: Chromium by tests/test_book_browser.py)
PAGE_PX = 720
#: smallest width of a figure on a narrow (phone) screen, CSS px: below it the figure
#: keeps this width and scrolls inside its frame (book/_static/fibrepro.css)
PHONE_PX = 600
#: the smallest font size any figure uses, points
MIN_FONT_PT = 8.0
#: the smallest font size a reader meets, CSS px, at PAGE_PX and at PHONE_PX
MIN_FONT_PX = 8.5

#: matplotlib settings of every figure
RC: dict[str, Any] = {
    "font.size": 9.0,
    "axes.titlesize": 9.0,
    "axes.labelsize": 9.0,
    "xtick.labelsize": MIN_FONT_PT,
    "ytick.labelsize": MIN_FONT_PT,
    "legend.fontsize": MIN_FONT_PT,
    "legend.frameon": False,
    "figure.titlesize": 10.0,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "lines.linewidth": 1.4,
    "mathtext.fontset": "dejavusans",
}

#: colour-blind-safe colours (Okabe-Ito) of the two rod-chain variants
VARIANT_COLOUR = {"thesis": "#D55E00", "corrected": "#0072B2"}
#: line style of each rod-chain variant: the same on every figure
VARIANT_LINESTYLE = {"thesis": "--", "corrected": "-"}
#: drawing order: the dashed thesis variant above the solid corrected one, so that where
#: the two coincide both stay visible
VARIANT_ZORDER = {"thesis": 2.6, "corrected": 2.4}
#: hatching of each rod-chain variant's +-2 SE bands, so that bands that overlap stay
#: apart
VARIANT_HATCH = {"thesis": "////", "corrected": None}
#: the two Jeffery references, the same on every figure
JEFFERY: dict[str, dict[str, Any]] = {
    "eq_2_8": {"color": "0.35", "ls": "-.", "lw": 1.0,
               "label": r"Jeffery, Eq. 2.8 (cylinder, $a_r = N N_r$)"},
    "chain": {"color": "k", "ls": ":", "lw": 1.3,
              "label": r"Jeffery, chain's own $\lambda = 1 - 1/N_r^2$"},
}
#: colours of a series that is not a variant (orbits, components, cases)
SERIES = ("#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000",
          "#F0E442")

#: axis labels with their units (flow-time units: 1/gamma_dot)
TIME = r"time $t\,\dot\gamma$"
STIFFNESS = r"stiffness $E/(\eta\dot\gamma)$"
ASPECT_RATIO = r"aspect ratio $a_r$"


def label(symbol: str, unit: str = "") -> str:
    """An axis label: the quantity in math (``symbol`` is TeX without ``$``) and its unit
    in brackets (none for a dimensionless one)."""
    return f"${symbol}$" + (f" [{unit}]" if unit else "")


def component(name: str, symbol: str = "a") -> str:
    """``$a_{11}$`` for component ``"11"`` of an orientation tensor."""
    return f"${symbol}_{{{name}}}$"


def variant(name: str, *, colour: bool = True) -> dict[str, Any]:
    """Line properties of a rod-chain variant: its line style always, its colour when
    ``colour`` (leave it off where colour encodes another quantity). ``KeyError``-free:
    an unknown variant draws solid black."""
    out: dict[str, Any] = {"ls": VARIANT_LINESTYLE.get(name, "-"),
                           "zorder": VARIANT_ZORDER.get(name, 2.5)}
    if colour:
        out["color"] = VARIANT_COLOUR.get(name, "k")
    return out


def jeffery(name: str, *, with_label: bool = True) -> dict[str, Any]:
    """Line properties of Jeffery reference ``name`` (``eq_2_8`` or ``chain``)."""
    props = dict(JEFFERY[name])
    if not with_label:
        props.pop("label")
    return props


def variant_key(ax: Any, names: Sequence[Any], *, colour: bool = False) -> None:
    """Legend entries (empty lines on ``ax``) naming each variant's line style, for a
    figure where colour encodes something else; nothing for a single variant."""
    names = [str(n) for n in names]
    if len(names) > 1:
        for name in names:
            ax.plot([], [], lw=1.4, label=f"{name} variant",
                    **{"color": "k", **variant(name, colour=colour)})


def sci(x: float, digits: int = 0) -> str:
    """``x`` in TeX scientific notation, ``2\\times10^{5}`` for 2e5 (no ``$``)."""
    if x == 0 or not np.isfinite(x):
        return f"{x:g}"
    exp = int(np.floor(np.log10(abs(x))))
    mant = x / 10.0**exp
    if round(mant, digits) == 1.0:
        return f"10^{{{exp}}}"
    return f"{mant:.{digits}f}\\times10^{{{exp}}}"


def series(k: int) -> str:
    """Colour ``k`` (cycling) of a series that is not a variant."""
    return SERIES[k % len(SERIES)]


@contextmanager
def rc() -> Iterator[None]:
    """Matplotlib's settings of :data:`RC` for the figures made inside."""
    import matplotlib as mpl

    with mpl.rc_context(RC):
        yield


def figure(nrows: int = 1, ncols: int = 1, *, height: float, width: float = WIDTH_IN,
           **kwargs: Any) -> tuple[Any, Any]:
    """``plt.subplots`` at the book's width (``height`` in inches), constrained layout,
    axes always a 2-D array; ``kwargs`` go to ``plt.subplots``. Call inside :func:`rc`."""
    import matplotlib.pyplot as plt

    kwargs.setdefault("layout", "constrained")
    return plt.subplots(nrows, ncols, figsize=(width, height), squeeze=False, **kwargs)


def blank(*, height: float, width: float = WIDTH_IN) -> Any:
    """An empty figure at the book's width, for gridspec layouts (3-D axes)."""
    import matplotlib.pyplot as plt

    return plt.figure(figsize=(width, height), layout="constrained")


def legend_below(fig: Any, axes: Any = None, *, ncol: int = 2, **kwargs: Any) -> Any:
    """One legend for the figure, below every axes (outside the data), from the labelled
    artists of ``axes`` (default: all), duplicates dropped."""
    handles: dict[str, Any] = {}
    for ax in np.ravel(fig.axes if axes is None else axes):
        for h, lab in zip(*ax.get_legend_handles_labels(), strict=True):
            if lab and not lab.startswith("_"):
                handles.setdefault(lab, h)
    if not handles:
        return None
    return fig.legend(list(handles.values()), list(handles), loc="outside lower center",
                      ncol=min(ncol, len(handles)), **kwargs)


def band(ax: Any, x: ArrayLike, mean: ArrayLike, se: ArrayLike, *, color: str,
         label: str = "", ls: str = "-", lw: float = 1.2, hatch: str | None = None,
         zorder: float = 2.5) -> None:
    """``mean`` with a +-2 ``se`` band: a light fill (``hatch`` to tell overlapping bands
    apart) bounded by thin lines of the curve's colour."""
    x, mean, se = (np.asarray(v, dtype=float) for v in (x, mean, se))
    lo, hi = mean - 2.0 * se, mean + 2.0 * se
    ax.fill_between(x, lo, hi, facecolor=color, alpha=0.15, lw=0, hatch=hatch,
                    edgecolor=color if hatch else None)
    for edge in (lo, hi):
        ax.plot(x, edge, color=color, lw=0.4, alpha=0.7)
    ax.plot(x, mean, color=color, ls=ls, lw=lw, label=label, zorder=zorder)


def stiffness_label(E: float) -> str:
    """``$E/\\eta\\dot\\gamma = 10^{4}$``: the legend entry of one stiffness."""
    return f"$E/\\eta\\dot\\gamma = {sci(float(E))}$"


def line_and_check(ax: Any, x: ArrayLike, line: ArrayLike, check: ArrayLike, *,
                   line_label: str, check_label: str, ylabel: str, xlabel: str,
                   markers: int = 15) -> None:
    """A closed-form curve and about ``markers`` open circles of an independent check
    of it, on one axes with its labels (the micromechanics figures)."""
    x, line, check = (np.asarray(v, dtype=float) for v in (x, line, check))
    every = slice(None, None, max(1, x.size // markers))
    ax.plot(x, line, color=SERIES[0], label=line_label)
    ax.plot(x[every], check[every], "o", mfc="none", color=SERIES[1], label=check_label)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)


#: the lamina constants of the micromechanics figures' three panels: variable -> y label
LAMINA_PANELS = {"E11_over_Em": r"E_{11}/E_m", "E22_over_Em": r"E_{22}/E_m",
                 "nu12": r"\nu_{12}"}


def lamina_panels(ds: Any, x: str, check_prefix: str, *, line_label: str, check_label: str,
                  xlabel: str, height: float = 3.0) -> tuple[Any, Any]:
    """``(fig, axes)``: one row of :func:`line_and_check` axes, one per variable of
    :data:`LAMINA_PANELS`, each against ``ds[x]`` with ``ds[check_prefix + name]`` as its
    check. Call it inside :func:`rc`."""
    fig, axes = figure(1, len(LAMINA_PANELS), height=height)
    for ax, (name, symbol) in zip(axes[0], LAMINA_PANELS.items(), strict=True):
        line_and_check(ax, ds[x], ds[name], ds[check_prefix + name], line_label=line_label,
                       check_label=check_label, ylabel=label(symbol), xlabel=xlabel)
    return fig, axes


def variant_band(ax: Any, x: ArrayLike, mean: ArrayLike, se: ArrayLike, name: str, *,
                 label: str = "", color: str | None = None) -> None:
    """:func:`band` in variant ``name``'s line style, hatching and (unless ``color`` is
    given, for a figure whose colour encodes something else) colour."""
    band(ax, x, mean, se, color=color or VARIANT_COLOUR.get(name, "k"),
         ls=VARIANT_LINESTYLE.get(name, "-"), hatch=VARIANT_HATCH.get(name), label=label,
         zorder=VARIANT_ZORDER.get(name, 2.5))


def save(fig: Any, paths: Sequence[str]) -> None:
    """Save ``fig`` to every path byte-reproducibly (:func:`fibrepro.savefig.save_figure`,
    at :data:`DPI`) and close it."""
    import matplotlib.pyplot as plt

    save_figure(fig, paths, dpi=DPI)
    plt.close(fig)


def rendered_px(font_pt: float, image_width_in: float, shown_px: float) -> float:
    """CSS pixels of a ``font_pt`` font of an image ``image_width_in`` inches wide (as
    saved, after the tight bounding box) shown ``shown_px`` CSS pixels wide: a point is
    1/72 inch of the image, which is scaled by ``shown_px / image_width_in``."""
    if image_width_in <= 0 or shown_px <= 0:
        raise ValueError(f"image_width_in ({image_width_in}) and shown_px ({shown_px}) "
                         "must be > 0")
    return font_pt / 72.0 * shown_px / image_width_in


def smallest_font_pt(fig: Any) -> float:
    """The smallest size in points of any visible non-empty text of ``fig`` (titles, axis
    and tick labels, legends, annotations), after drawing it."""
    from matplotlib.text import Text

    fig.canvas.draw()
    sizes = [t.get_fontsize() for t in fig.findobj(Text)
             if t.get_visible() and t.get_text().strip()]
    return float(min(sizes)) if sizes else float("inf")
