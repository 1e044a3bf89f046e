"""``make site``: the book as a website, built in test mode (same code path, short runs)
into a temporary folder, then opened page by page in headless Chromium.

Checks, each against the browser's own view of the page: every page loads with no script
error; every internal link (and every iframe's or video's source) points to a file of the site (and to an element with that id
when it has a fragment); every image has loaded (naturalWidth > 0); no page asks for
anything outside the site (no network: CDN scripts, fonts or MathJax would show up as
requests); equations are typeset by MathJax; a 3D scene's frame is drawn (its screenshot
is not blank); each chapter links its notebook and its student edition, and those files
are the committed notebook and the edition without solutions. A second build runs no
chapter again (the cache is keyed by the notebooks' code).

``MATFLY_SITE_DIR=dist/site`` checks a site built before instead of building one.
"""
from __future__ import annotations

import os
from pathlib import Path
from urllib.parse import unquote, urlparse

import nbformat
import pytest

from browser_tools import chromium, chromium_path, picture_std
from matfly_core.teaching.notebooks import chapter_notebooks

pytestmark = pytest.mark.browser
ROOT = Path(__file__).resolve().parents[1]
CHAPTERS = chapter_notebooks(ROOT / "book")


@pytest.fixture(scope="module")
def site(tmp_path_factory) -> Path:
    chromium_path()                                   # skip early when there is no browser
    prebuilt = os.environ.get("MATFLY_SITE_DIR")
    if prebuilt:
        return Path(prebuilt).resolve()
    from matfly_core.teaching.site import build_site
    tmp = tmp_path_factory.mktemp("site")
    out, cache = tmp / "site", tmp / "cache"
    first = build_site(ROOT / "book", out, cache=cache, test_mode=True, log=print)
    assert first.executed == len(CHAPTERS) and first.cached == 0
    second = build_site(ROOT / "book", out, cache=cache, test_mode=True, log=print)
    assert (second.executed, second.cached) == (0, len(CHAPTERS)), "the second build ran chapters again"
    return out


def test_a_page_per_chapter_an_index_and_the_teachers_page(site):
    pages = {p.name for p in site.glob("*.html")}
    assert {"index.html", "teacher.html"} <= pages
    assert {p.stem + ".html" for p in CHAPTERS} <= pages


def test_downloads_are_the_chapter_and_its_student_edition(site):
    for path in CHAPTERS:
        page = (site / f"{path.stem}.html").read_text(encoding="utf-8")
        assert f'href="downloads/{path.name}"' in page and f'href="downloads/student/{path.name}"' in page
        assert (site / "downloads" / path.name).read_bytes() == path.read_bytes()
        student = nbformat.read(site / "downloads" / "student" / path.name, as_version=4)
        assert "BEGIN SOLUTION" not in nbformat.writes(student)


def internal_target(page: Path, href: str) -> tuple[Path, str] | None:
    url = urlparse(href)
    if url.scheme in ("http", "https", "mailto", "javascript", "data"):
        return None
    if url.scheme == "file":
        return Path(unquote(url.path)), url.fragment
    return (page.parent / unquote(url.path)).resolve() if url.path else page, url.fragment


def test_every_page_loads_offline_with_links_images_and_equations(site):
    outside, broken, bad_images, errors = [], [], [], []
    typeset = {}
    with chromium() as browser:
        page = browser.new_page()
        page.on("request", lambda r: outside.append(r.url)
                if not r.url.startswith(("file:", "data:", "about:", "blob:")) else None)
        page.on("pageerror", lambda e: errors.append(f"{page.url}: {e}"))
        for html in sorted(site.glob("*.html")):
            response = page.goto(html.as_uri(), wait_until="load")
            assert response is None or response.ok, html.name
            page.wait_for_timeout(300)
            links = page.eval_on_selector_all(
                "a[href], iframe[src], video[src], source[src]",
                "els => els.map(e => e.getAttribute(e.tagName === 'A' ? 'href' : 'src'))")
            for href in links:
                target = internal_target(html, href)
                if target is None:
                    continue
                file, fragment = target
                if not file.is_file():
                    broken.append(f"{html.name}: {href}")
                elif fragment and file == html and not page.query_selector(f"[id='{fragment}']"):
                    broken.append(f"{html.name}: {href} (no element with that id)")
            page.evaluate("window.scrollTo(0, document.body.scrollHeight)")
            page.wait_for_function("Array.from(document.images).every(i => i.complete)", timeout=20000)
            for src, width in page.eval_on_selector_all(
                    "img", "els => els.map(e => [e.getAttribute('src'), e.naturalWidth])"):
                if not width:
                    bad_images.append(f"{html.name}: {src}")
            if html.stem in {p.stem for p in CHAPTERS}:
                page.wait_for_function("!window.MathJax || !MathJax.startup || MathJax.startup.promise", timeout=20000)
                page.evaluate("window.MathJax && MathJax.startup ? MathJax.startup.promise : null")
                typeset[html.stem] = page.eval_on_selector_all("mjx-container", "els => els.length")
                assert not page.query_selector("mjx-merror"), f"{html.name}: a MathJax error"
    assert not outside, f"pages asked for something outside the site: {sorted(set(outside))[:10]}"
    assert not broken, f"broken internal links: {broken[:10]}"
    assert not bad_images, f"images that did not load: {bad_images[:10]}"
    assert not errors, f"script errors: {errors[:5]}"
    assert typeset["00_world"] > 10 and typeset["06_drone_model"] > 10, typeset


def test_a_3d_scene_is_drawn(site):
    with chromium() as browser:
        page = browser.new_page()
        page.goto((site / "00_world.html").as_uri(), wait_until="load")
        frames = page.query_selector_all("iframe[srcdoc]")
        assert frames, "no embedded 3D scene on the chapter 00 page"
        frame = frames[0]
        frame.scroll_into_view_if_needed()
        page.wait_for_function("el => el.contentWindow && el.contentWindow.matflyCommandsDone > 0", arg=frame,
                               timeout=30000)
        page.wait_for_timeout(1500)
        std = picture_std(frame.screenshot())
        print(f"3D scene screenshot pixel std {std:.1f}")
        assert std > 15.0, f"the 3D scene looks blank (pixel std {std:.1f})"
