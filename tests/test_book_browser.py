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
