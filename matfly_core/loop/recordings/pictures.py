"""A picture of a recorded flight as the Rerun viewer shows it: the ``rerun`` command of
rerun-sdk serves its web viewer and the ``.rrd`` on this machine (no network), headless
Chromium opens it (Playwright, Debian's ``chromium``: no browser download) and a screenshot
is taken once the viewer has played into the flight (on a busy machine the viewer loads
slower: give ``--wait`` more).

``python -m matfly_core.loop.recordings.pictures runs/recorded/flight.rrd docs/img/rerun_flight.png``
(the README's picture). The PNG is written whole or not at all.
"""
from __future__ import annotations

import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path
from typing import Callable

__all__ = ["rerun_picture", "CHROMIUM_ARGS"]

#: headless Chromium with software WebGL (SwiftShader) and no network services
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--enable-unsafe-swiftshader", "--use-angle=swiftshader",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--no-first-run", "--no-default-browser-check", "--hide-scrollbars", "--mute-audio"]


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _rerun_command() -> str:
    exe = Path(sys.executable).with_name("rerun")
    found = str(exe) if exe.is_file() else shutil.which("rerun")
    if found is None:
        raise FileNotFoundError("the rerun command was not found (pip install rerun-sdk, environment.txt)")
    return found


def _stop(server: subprocess.Popen) -> None:
    """Stop the viewer's server and every process it started (the ``rerun`` script runs the
    viewer's binary as its child, so the whole process group, started with
    ``start_new_session``, is signalled)."""
    import signal
    for sig, wait in ((signal.SIGTERM, 10.0), (signal.SIGKILL, 10.0)):
        try:
            os.killpg(server.pid, sig)
        except ProcessLookupError:
            break
        try:
            server.wait(timeout=wait)
        except subprocess.TimeoutExpired:
            continue
        try:                                   # the wrapper is gone; its child too?
            os.killpg(server.pid, 0)
        except ProcessLookupError:
            break


def _wait_http(url: str, timeout_s: float) -> None:
    end = time.monotonic() + timeout_s
    while True:
        try:
            with urllib.request.urlopen(url, timeout=2.0):
                return
        except OSError:
            if time.monotonic() > end:
                raise TimeoutError(f"the Rerun web viewer did not answer at {url} within {timeout_s:g} s") from None
            time.sleep(0.2)


def rerun_picture(rrd: str | Path, png: str | Path, width: int = 1400, height: int = 850, wait_s: float = 40.0,
                  chromium: str | None = None, ready: Callable[[bytes], bool] | None = None) -> Path:
    """Screenshot [``width`` x ``height`` px] of ``rrd`` in Rerun's web viewer after
    ``wait_s`` [s] of loading and playing, written to ``png``; with ``ready`` (a test of a
    screenshot's PNG bytes), as soon as a screenshot passes it (one every 2 s, at most
    ``wait_s``). ``chromium``: the browser (default: ``$MATFLY_CHROMIUM`` or Debian's
    ``/usr/bin/chromium``)."""
    from playwright.sync_api import sync_playwright
    rrd, png = Path(rrd), Path(png)
    if not rrd.is_file():
        raise FileNotFoundError(f"no Rerun recording at {str(rrd)!r}")
    exe = chromium or os.environ.get("MATFLY_CHROMIUM") or shutil.which("chromium") or "/usr/bin/chromium"
    if not Path(exe).is_file():
        raise FileNotFoundError(f"headless Chromium not found at {exe!r} (apt-get install chromium)")
    web, grpc = _free_port(), _free_port()
    server = subprocess.Popen([_rerun_command(), "--serve-web", "--web-viewer-port", str(web), "--port", str(grpc),
                               str(rrd)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                              env={**os.environ, "RERUN_ANALYTICS": "0"}, start_new_session=True)
    try:
        _wait_http(f"http://127.0.0.1:{web}/", 30.0)
        url = f"http://127.0.0.1:{web}/?url=rerun%2Bhttp%3A%2F%2F127.0.0.1%3A{grpc}%2Fproxy"
        png.parent.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryDirectory(prefix="matfly-chromium-") as profile, sync_playwright() as p:
            context = p.chromium.launch_persistent_context(profile, executable_path=exe, args=CHROMIUM_ARGS,
                                                           headless=True, viewport={"width": width, "height": height})
            try:
                page = context.new_page()
                page.goto(url)
                end = time.monotonic() + wait_s
                # a screenshot waits for the viewer's frame: on a loaded machine (swiftshader's WebGL
                # on the CPU) one took over Playwright's 30 s default, so each may take the whole wait
                shot_ms = 1000.0 * max(30.0, wait_s)
                while ready is not None and time.monotonic() < end and not ready(page.screenshot(timeout=shot_ms)):
                    time.sleep(2.0)
                if ready is None:
                    time.sleep(wait_s)
                tmp = png.with_name(f".{png.stem}.partial.png")
                page.screenshot(path=str(tmp), timeout=shot_ms)
                os.replace(tmp, png)
            finally:
                context.close()
    finally:
        _stop(server)
    return png


def main(argv: list[str] | None = None) -> int:
    from ...common.arguments import OneLineParser
    ap = OneLineParser(prog="python -m matfly_core.loop.recordings.pictures",
                       description="A screenshot of a flight's .rrd in Rerun's web viewer (headless Chromium).")
    ap.add_argument("rrd", help="the recording, e.g. runs/recorded/flight.rrd")
    ap.add_argument("png", help="the picture to write")
    ap.add_argument("--wait", type=float, default=40.0, help="seconds the viewer loads and plays first (40)")
    args = ap.parse_args(argv)
    try:
        print(f"wrote {rerun_picture(args.rrd, args.png, wait_s=args.wait)}")
    except (OSError, TimeoutError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
