"""The chapters in a real JupyterLab: a server on 127.0.0.1 with a token, headless
Chromium through Playwright, every cell run in FULL mode (the server's environment has no
``MATFLY_TEST_MODE``), as a student would.

Checks, from what the browser shows and from the notebook JupyterLab saves: no cell has an
error output; the ipywidgets sliders are drawn; typing a new value into a slider's readout
redraws the image below it (the image's data changes); the MeshCat viewer's frame is drawn
(its screenshot is not blank): the live server's page for chapters 00 and 07, and the
embedded scene when the kernel runs with ``MATFLY_VIEWER=inline`` (chapter 00 again).

The chapters run on copies in a temporary folder, so the book's notebooks stay clean.
"""
from __future__ import annotations

import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
import urllib.request
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator

import nbformat
import pytest

from browser_tools import chromium, chromium_path, picture_std

pytestmark = [pytest.mark.browser, pytest.mark.slow]
ROOT = Path(__file__).resolve().parents[1]
RUN_TIMEOUT_S = 600
#: idle kernel with cells not run for this long (s): run-all stopped at a failing cell
STALLED_S = 15.0


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


LAB_SETTINGS = {
    # every cell in the page (no virtual scrolling), no news or update checks
    "@jupyterlab/notebook-extension/tracker.jupyterlab-settings": {"windowingMode": "none"},
    "@jupyterlab/apputils-extension/notification.jupyterlab-settings": {"fetchNews": "false",
                                                                         "checkForUpdates": False},
}


@contextmanager
def jupyterlab(root: Path, tmp: Path, extra_env: dict[str, str] | None = None) -> Iterator[str]:
    """A JupyterLab server on ``root``; yields its base URL with the token."""
    token = os.urandom(16).hex()
    port = free_port()
    settings = tmp / "lab-settings"
    for name, value in LAB_SETTINGS.items():
        (settings / name).parent.mkdir(parents=True, exist_ok=True)
        (settings / name).write_text(json.dumps(value))
    env = {k: v for k, v in os.environ.items() if k not in ("MATFLY_TEST_MODE", "MATFLY_VIEWER")}
    env.update({"JUPYTERLAB_SETTINGS_DIR": str(settings), "JUPYTERLAB_WORKSPACES_DIR": str(tmp / "ws"),
                "JUPYTER_RUNTIME_DIR": str(tmp / "runtime"), "JUPYTER_DATA_DIR": str(tmp / "data"), "MPLBACKEND": "module://matplotlib_inline.backend_inline"})
    env.update(extra_env or {})
    env["MATFLY_LAB_RUN"] = token       # marks every process this server starts (kernels, MeshCat servers)
    log = open(tmp / "jupyterlab.log", "w")
    proc = subprocess.Popen(
        [sys.executable, "-m", "jupyter", "lab", "--no-browser", "--allow-root", "--ip=127.0.0.1",
         f"--port={port}", "--port-retries=0", f"--IdentityProvider.token={token}",
         f"--ServerApp.root_dir={root}", f"--LabApp.workspaces_dir={tmp / 'ws'}",
         f"--LabApp.user_settings_dir={settings}", "--LabApp.expose_app_in_browser=True",
         ],
        cwd=root, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    base = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + 90
        while True:
            try:
                with urllib.request.urlopen(f"{base}/api/status?token={token}", timeout=2) as r:
                    if r.status == 200:
                        break
            except OSError:
                pass
            if proc.poll() is not None or time.monotonic() > deadline:
                raise AssertionError("JupyterLab did not start: " + (tmp / "jupyterlab.log").read_text()[-2000:])
            time.sleep(0.5)
        yield f"{base}|{token}"
    finally:
        try:
            req = urllib.request.Request(f"{base}/api/shutdown?token={token}", method="POST")
            urllib.request.urlopen(req, timeout=5)
            proc.wait(timeout=20)
        except (OSError, subprocess.TimeoutExpired):
            pass
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGTERM)     # the server we started
            proc.wait(timeout=20)
        for pid in processes_marked(token):         # what its kernels left: MeshCat's servers
            try:
                os.kill(pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
        log.close()


def processes_marked(token: str) -> list[int]:
    """Processes whose environment carries ``MATFLY_LAB_RUN=token``."""
    mark = f"MATFLY_LAB_RUN={token}".encode()
    found = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit() and int(entry.name) != os.getpid():
            try:
                if mark in (entry / "environ").read_bytes().split(b"\0"):
                    found.append(int(entry.name))
            except OSError:
                pass
    return found


#: the notebook in front has a connected kernel with nothing to do
KERNEL_IDLE_JS = """() => { const w = window.jupyterapp && window.jupyterapp.shell.currentWidget;
    const k = w && w.sessionContext && w.sessionContext.session && w.sessionContext.session.kernel;
    return !!k && k.connectionStatus === 'connected' && k.status === 'idle'; }"""
PROMPTS_JS = """() => Array.from(document.querySelectorAll('.jp-Notebook .jp-CodeCell .jp-InputArea-prompt'))
                     .map(e => e.textContent.trim())"""


def error_outputs_in_page(page) -> list[str]:
    """The error outputs the page shows (their first line)."""
    texts = page.locator(".jp-OutputArea-output[data-mime-type='application/vnd.jupyter.stderr']").all_inner_texts()
    return [t.strip().splitlines()[0] for t in texts if "Error" in t][:3]


def run_all_cells(page, base_token: str, name: str) -> float:
    """Open ``name`` in JupyterLab, run every cell, wait for the last one, save; seconds."""
    base, token = base_token.split("|")
    # a workspace of its own, reset: only this notebook open
    page.goto(f"{base}/lab/workspaces/{Path(name).stem}/tree/{name}?reset&token={token}", wait_until="domcontentloaded")
    page.wait_for_selector(".jp-NotebookPanel .jp-CodeCell", timeout=120000)
    page.wait_for_function(KERNEL_IDLE_JS, timeout=120000)
    t0 = time.monotonic()
    # not awaited: the command's promise does not settle when a cell fails and the rest is skipped
    page.evaluate("() => { window.jupyterapp.commands.execute('notebook:run-all-cells'); }")
    deadline = time.monotonic() + RUN_TIMEOUT_S
    idle_since = None
    while True:
        prompts = page.evaluate(PROMPTS_JS)
        done = prompts and all(p.startswith("[") and p[1:-2].isdigit() for p in prompts)
        idle = page.evaluate(KERNEL_IDLE_JS)
        if done and idle:
            break
        # a failing cell stops run-all: the kernel stays idle with cells never run
        idle_since = (idle_since or time.monotonic()) if idle and "[*]:" not in prompts else None
        if idle_since is not None and time.monotonic() - idle_since > STALLED_S:
            skipped = [i for i, p in enumerate(prompts) if not p[1:-2].isdigit()]
            raise AssertionError(f"{name}: run-all stopped with cells {skipped} not run: "
                                 f"{error_outputs_in_page(page)}")
        assert time.monotonic() < deadline, f"{name}: cells still running after {RUN_TIMEOUT_S} s: {prompts}"
        page.wait_for_timeout(500)
    seconds = time.monotonic() - t0
    page.evaluate("() => window.jupyterapp.commands.execute('docmanager:save')")
    page.wait_for_timeout(1500)
    return seconds


def error_outputs(path: Path) -> list[str]:
    nb = nbformat.read(path, as_version=4)
    return [f"cell {i}: {o.ename}: {o.evalue}" for i, c in enumerate(nb.cells) if c.cell_type == "code"
            for o in c.outputs if o.output_type == "error"]


def first_slider_redraws_its_image(page) -> None:
    """Type a new value into the first slider's readout; the image in its output changes."""
    box = page.locator(".jp-NotebookPanel:visible .jp-OutputArea-output .widget-interact").first
    box.scroll_into_view_if_needed()
    image = box.locator(".widget-output img").first
    image.wait_for(timeout=60000)
    before = image.get_attribute("src")
    readout = box.locator(".widget-slider .widget-readout").first
    old = float(readout.inner_text().strip().replace("\u2212", "-"))   # the readout writes U+2212 for minus
    readout.click()
    page.keyboard.press("Control+A")
    page.keyboard.type(f"{old + 5.0:g}")
    page.keyboard.press("Enter")
    page.wait_for_function("""([el, before]) => { const img = el.querySelector('.widget-output img');
                              return img && img.getAttribute('src') !== before; }""",
                           arg=[box.element_handle(), before], timeout=120000)


def viewer_frame_std(page, selector: str) -> float:
    frame = page.locator(selector).first
    frame.scroll_into_view_if_needed()
    page.wait_for_timeout(4000)                   # the scene's first frames
    return picture_std(frame.screenshot())


@pytest.fixture()
def chapters(tmp_path) -> Path:
    root = tmp_path / "book"
    root.mkdir()
    for name in ("00_world.ipynb", "07_integral_backstepping.ipynb"):
        shutil.copyfile(ROOT / "book" / name, root / name)
    return root


def test_chapters_00_and_07_in_jupyterlab_full_mode(chapters, tmp_path):
    chromium_path()
    timings = {}
    t_all = time.monotonic()
    with jupyterlab(chapters, tmp_path) as base, chromium(1400, 1000) as browser:
        for name in ("00_world.ipynb", "07_integral_backstepping.ipynb"):
            page = browser.new_page()                     # a page per notebook
            timings[name] = run_all_cells(page, base, name)
            assert not error_outputs(chapters / name), error_outputs(chapters / name)
            sliders = page.locator(".jp-NotebookPanel:visible .widget-slider").count()
            assert sliders >= 1, f"{name}: no slider drawn"
            first_slider_redraws_its_image(page)
            std = viewer_frame_std(page, '.jp-NotebookPanel:visible .jp-OutputArea-output iframe[src*="/static/"]')
            print(f"{name}: {sliders} sliders; live MeshCat frame pixel std {std:.1f}")
            assert std > 15.0, f"{name}: the live MeshCat viewer looks blank (pixel std {std:.1f})"
            page.close()
    print(f"JupyterLab test: {time.monotonic() - t_all:.0f} s in all; running the cells: "
          + ", ".join(f"{k} {v:.0f} s" for k, v in timings.items()))


def test_chapter_00_in_jupyterlab_with_the_inline_viewer(chapters, tmp_path):
    chromium_path()
    with jupyterlab(chapters, tmp_path, {"MATFLY_VIEWER": "inline"}) as base, chromium(1400, 1000) as browser:
        page = browser.new_page()
        run_all_cells(page, base, "00_world.ipynb")
        assert not error_outputs(chapters / "00_world.ipynb")
        assert page.locator('.jp-OutputArea-output iframe[src*="/static/"]').count() == 0, "a live viewer in inline mode"
        std = viewer_frame_std(page, ".jp-NotebookPanel:visible .jp-OutputArea-output iframe[srcdoc]")
        print(f"inline MeshCat frame pixel std {std:.1f}")
        assert std > 15.0, f"the inline MeshCat viewer looks blank (pixel std {std:.1f})"
