"""The built book, read as a reader would: every page in headless Chromium, offline.

Serves the CI build of the book on localhost and loads every page: it must load, show
all its images, render its math with the local MathJax, make no request that leaves
localhost, have no broken internal link, and its search page must find a term.
Skipped (with the reason) where no Chromium is installed; .ci/run installs Debian's.
"""

from __future__ import annotations

import re
import urllib.parse
from pathlib import Path

import pytest

from tests.browser_cdp import Browser, find_chromium, serve

pytestmark = [
    pytest.mark.workflow,
    pytest.mark.skipif(find_chromium() is None, reason="no Chromium: apt-get install chromium"),
]

LOCAL = ("data:", "about:", "blob:")


@pytest.fixture(scope="module")
def site(build):
    html = build / "results" / "book" / "_build" / "html"
    server, base = serve(html)
    with Browser(find_chromium()) as browser:
        yield html, base, browser
    server.shutdown()


def _pages(html: Path) -> list[str]:
    return sorted(p.name for p in html.glob("*.html"))


def test_every_page_loads_with_images_and_math(site):
    html, base, browser = site
    pages = _pages(html)
    assert {"intro.html", "errata.html", "fig_4_7.html"} <= set(pages)
    browser.navigate(base + "index.html")
    assert browser.wait_until("location.pathname.endsWith('intro.html') && "
                              "document.readyState === 'complete'")
    for name in pages:
        if name == "index.html":  # a redirect to intro.html, checked above
            continue
        browser.navigate(base + name)
        browser.wait_until("document.readyState === 'complete'")
        assert "404" not in browser.evaluate("document.title"), name
        broken = browser.evaluate(
            "Array.from(document.images).filter(i => !(i.complete && i.naturalWidth > 0))"
            ".map(i => i.src)")
        assert broken == [], (name, broken)
        n_math = browser.evaluate("document.querySelectorAll('.math').length")
        if n_math:
            browser.wait_until("window.MathJax && MathJax.startup && MathJax.startup.promise"
                               " && document.querySelectorAll('mjx-container').length > 0")
            rendered = browser.evaluate("document.querySelectorAll('mjx-container').length")
            assert rendered >= n_math, (name, rendered, n_math)
            errors = browser.evaluate("document.querySelectorAll('mjx-merror').length")
            assert errors == 0, name


def test_no_request_leaves_localhost(site):
    html, base, browser = site
    for name in _pages(html):
        browser.navigate(base + name)
    outside = [u for u in browser.requests if not (u.startswith(base) or u.startswith(LOCAL))]
    assert outside == []
    assert any("mathjax/tex-chtml.js" in u for u in browser.requests)


def test_no_internal_link_is_broken(site):
    html, _, _ = site
    ids = {p.name: set(re.findall(r'\sid="([^"]+)"', p.read_text(encoding="utf-8")))
           for p in html.glob("*.html")}
    broken = []
    for page in html.glob("*.html"):
        for href in re.findall(r'<a[^>]+href="([^"]+)"', page.read_text(encoding="utf-8")):
            parts = urllib.parse.urlsplit(href)
            if parts.scheme or parts.netloc or href.startswith("mailto:"):
                continue
            target = (page.parent / urllib.parse.unquote(parts.path)).resolve() \
                if parts.path else page
            if not target.exists():
                broken.append((page.name, href))
            elif parts.fragment and target.suffix == ".html" and \
                    parts.fragment not in ids.get(target.name, set()):
                broken.append((page.name, href))
    assert broken == []


def test_search_finds_a_term_offline(site):
    _, base, browser = site
    browser.navigate(base + "search.html?q=Eshelby")
    hits = browser.wait_until(
        "document.querySelectorAll('#search-results li').length", timeout=30)
    assert hits >= 1
    assert "errata" in browser.evaluate(
        "Array.from(document.querySelectorAll('#search-results a')).map(a => a.href)"
        ".join(' ')")


def test_captions_carry_one_figure_number(site):
    """A caption's only number is the thesis's, in its text: Sphinx adds none."""
    html, _, _ = site
    doubled = []
    for page in html.glob("*.html"):
        text = page.read_text(encoding="utf-8")
        numbers = re.findall(r'<span class="caption-number">([^<]*)<', text)
        doubled += [(page.name, number) for number in numbers]
    assert doubled == []


def _figure_pages(html: Path) -> list[str]:
    return sorted(p.name for p in html.glob("fig_*.html"))


#: console errors of Jupyter Book 1.0's own theme on every page, not of the book:
#: sphinx-thebe's inline script declares THEBE_JS_URL twice (thebe is off, the
#: extension still loads), and pydata-sphinx-theme logs an empty stored theme mode
#: as an error on a first visit
THEME_ERRORS = ("Identifier 'THEBE_JS_URL' has already been declared",
                "Got invalid theme mode")


def test_no_page_logs_a_console_error(site):
    html, base, browser = site
    browser.errors.clear()
    for name in _pages(html):
        browser.navigate(base + name)
        browser.wait_until("document.readyState === 'complete'")
    errors = [(url, text) for url, text in browser.errors
              if not any(known in text for known in THEME_ERRORS)]
    assert errors == [], errors[:10]


def test_no_parameter_table_has_an_empty_cell(site):
    """Every row of every parameter table (header: parameter, value, source) is filled."""
    html, base, browser = site
    empty = []
    for name in _figure_pages(html):
        browser.navigate(base + name)
        empty += [(name, row) for row in browser.evaluate(
            "Array.from(document.querySelectorAll('table')).filter(t => "
            "Array.from(t.querySelectorAll('th')).map(h => h.textContent.trim()).join('|')"
            " === 'parameter|value|source').flatMap(t => Array.from(t.querySelectorAll("
            "'tbody tr')).filter(r => Array.from(r.cells).some(c => !c.textContent.trim()))"
            ".map(r => r.cells[0].textContent))")]
    assert empty == []


def test_every_figure_page_has_badges_a_provenance_box_and_its_data(site):
    """Findings as badged blocks; the provenance box with the volatile host and run time
    marked; the module, netCDF and CSV downloads present."""
    html, _, _ = site
    for page in html.glob("fig_*.html"):
        text = page.read_text(encoding="utf-8")
        name = page.stem
        assert 'class="fibrepro-finding' in text and "sd-badge" in text, name
        assert text.count('class="fibrepro-volatile"') == 1, name
        for target in (f"{name}.py", f"{name}.nc", f"{name}.csv"):
            assert f'download="{target}"' in text or f"/{target}\"" in text, (name, target)


def test_phone_width_figure_pages_do_not_overflow(site, tmp_path_factory):
    """At 400 CSS px every figure page's text fits the window (a figure may scroll
    inside its own frame, book/_static/fibrepro.css); a screenshot of each is kept."""
    html, base, browser = site
    shots = tmp_path_factory.mktemp("phone")
    browser.viewport(400, 860)
    wide = []
    try:
        for name in _figure_pages(html):
            browser.navigate(base + name)
            browser.wait_until("document.readyState === 'complete'")
            browser.screenshot(shots / f"{Path(name).stem}.png")
            over = browser.evaluate(
                "Array.from(document.querySelectorAll('.bd-article p, .bd-article li, "
                ".bd-article h1, .bd-article h2, .bd-article figcaption, .bd-article "
                ".fibrepro-finding')).filter(e => e.closest('table, figure, pre') === null)"
                ".filter(e => e.getBoundingClientRect().right > window.innerWidth + 1)"
                ".map(e => e.textContent.slice(0, 60))")
            page_wide = browser.evaluate(
                "document.documentElement.scrollWidth > window.innerWidth + 1")
            if over or page_wide:
                wide.append((name, page_wide, over[:3]))
    finally:
        browser.viewport(1280, 900)
    assert wide == []
    assert len(list(shots.glob("*.png"))) == len(_figure_pages(html))


def test_the_book_column_is_the_width_the_figure_style_assumes(site):
    """fibrepro.figures.style.PAGE_PX is the figures' width on the page at 1280 px."""
    from fibrepro.figures import style

    _, base, browser = site
    browser.viewport(1280, 900)
    browser.navigate(base + "fig_4_7.html")
    browser.wait_until("document.readyState === 'complete'")
    width = browser.evaluate("document.querySelector('figure img').getBoundingClientRect()"
                             ".width")
    assert abs(width - style.PAGE_PX) <= 0.15 * style.PAGE_PX, width
