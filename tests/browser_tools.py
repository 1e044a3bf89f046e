"""Shared by the browser tests: headless Chromium (Debian's, driven by Playwright; no
browser download), and the "is this picture blank?" measure."""
from __future__ import annotations

import os
import shutil
import tempfile
from contextlib import contextmanager
from typing import Iterator

import pytest

#: flags that give headless Chromium software WebGL (SwiftShader) and no network services
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--enable-unsafe-swiftshader", "--use-angle=swiftshader",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--no-first-run", "--no-default-browser-check", "--hide-scrollbars", "--mute-audio"]


def chromium_path() -> str:
    """Debian's Chromium, or skip (fail under ``MATFLY_REQUIRE_BROWSER=1``, as in CI)."""
    exe = os.environ.get("MATFLY_CHROMIUM") or shutil.which("chromium") or (
        "/usr/bin/chromium" if os.path.isfile("/usr/bin/chromium") else None)
    try:
        import playwright  # noqa: F401
    except ImportError:
        exe, why = None, "Playwright's Python package is not installed (pip install -r environment.txt)"
    else:
        why = "headless Chromium not found (apt-get install chromium)"
    if exe is None:
        if os.environ.get("MATFLY_REQUIRE_BROWSER", "") == "1":
            pytest.fail(f"{why}, but MATFLY_REQUIRE_BROWSER=1")
        pytest.skip(f"{why}; browser test skipped")
    return exe


@contextmanager
def chromium(width: int = 1280, height: int = 900) -> Iterator:
    """A Playwright browser context on Debian's Chromium with a fresh profile."""
    from playwright.sync_api import sync_playwright
    exe = chromium_path()
    with tempfile.TemporaryDirectory(prefix="matfly-chromium-") as profile, sync_playwright() as p:
        context = p.chromium.launch_persistent_context(profile, executable_path=exe, args=CHROMIUM_ARGS,
                                                       headless=True, viewport={"width": width, "height": height})
        try:
            yield context
        finally:
            context.close()


def picture_std(png: bytes) -> float:
    """Pixel standard deviation of a screenshot (a blank or one-colour frame is near 0)."""
    import imageio.v3 as iio
    return float(iio.imread(png)[..., :3].astype(float).std())
