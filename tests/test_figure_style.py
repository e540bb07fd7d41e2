"""Every figure drawn in the book's style: legible at the book's width and on a phone.

The smallest font of a figure, in CSS pixels as a reader sees it, is its size in points
times the image's scale: ``pt / 72 * shown_px / image_width_in``, where the image's width
is the figure's tight bounding box (what ``bbox_inches="tight"`` saves, plus its 0.1 in
pad on each side). Every figure of the build is drawn again from its artifact.
"""

from __future__ import annotations

import matplotlib
import pytest

import fibrepro.figures.style as st
from fibrepro.artifacts import read_dataset
from fibrepro.figures.registry import FIGURES, figure_module


def test_rendered_px_is_points_scaled_by_the_image():
    # 8 pt on a 7.5 in image shown 720 px wide: 8/72 in * 96 px/in = 10.67 px
    assert st.rendered_px(8.0, 7.5, 720) == pytest.approx(8.0 / 72.0 * 96.0)
    with pytest.raises(ValueError, match="image_width_in"):
        st.rendered_px(8.0, 0.0, 720)


def test_smallest_font_finds_the_smallest_text():
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots()
    ax.set_title("title", fontsize=12)
    ax.tick_params(labelsize=10)
    ax.text(0.5, 0.5, "tiny", fontsize=5.5)
    ax.text(0.5, 0.2, "hidden", fontsize=2, visible=False)
    assert st.smallest_font_pt(fig) == 5.5
    plt.close(fig)


def _drawn(draw, monkeypatch) -> tuple[float, float]:
    """(smallest font in pt, saved width in inches) of the figure that ``draw()`` saves
    through :func:`fibrepro.figures.style.save`, which must be its exit."""
    seen: dict[str, float] = {}

    def capture(fig, paths, dpi):
        seen["pt"] = st.smallest_font_pt(fig)
        box = fig.get_tightbbox(fig.canvas.get_renderer())
        seen["width"] = box.width + 2 * matplotlib.rcParams["savefig.pad_inches"]

    monkeypatch.setattr(st, "save_figure", capture)
    draw()
    assert seen, "the render does not save through fibrepro.figures.style.save"
    return seen["pt"], seen["width"]


def _draw(name: str, artifact, monkeypatch, tmp_path) -> tuple[float, float]:
    """:func:`_drawn` of figure ``name``'s render of ``artifact``."""
    return _drawn(lambda: figure_module(name).render(
        read_dataset(artifact), [str(tmp_path / f"{name}.png")]), monkeypatch)


@pytest.mark.workflow
@pytest.mark.parametrize("name", FIGURES)
def test_every_figure_is_legible_at_page_and_phone_width(build, name, monkeypatch, tmp_path):
    pt, width = _draw(name, build / "results" / name / f"{name}.nc", monkeypatch, tmp_path)
    assert pt >= st.MIN_FONT_PT, (name, pt)
    for shown in (st.PAGE_PX, st.PHONE_PX):
        px = st.rendered_px(pt, width, shown)
        assert px >= st.MIN_FONT_PX, (name, f"{pt} pt on {width:.2f} in at {shown} px: "
                                      f"{px:.1f} px")


@pytest.mark.parametrize("which", ["stability_map", "work_precision"])
def test_numerics_figures_are_legible(root, which, monkeypatch, tmp_path):
    """The Numerics page's two figures, drawn from the committed results."""
    from fibrepro.numerics import plots

    published = root / "benchmarks" / "results"
    if which == "stability_map":
        pt, width = _drawn(lambda: plots.render_stability_map(
            read_dataset(published / "stability_map.nc"), [tmp_path / "a.png"]), monkeypatch)
    else:
        pt, width = _drawn(lambda: plots.render_work_precision(plots.read_work_precision(
            published / "work_precision.csv"), [tmp_path / "a.png"]), monkeypatch)
    for shown in (st.PAGE_PX, st.PHONE_PX):
        assert st.rendered_px(pt, width, shown) >= st.MIN_FONT_PX
