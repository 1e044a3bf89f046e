"""The project's own promises: pinned requirements, the CLI's error contract."""
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def test_every_requirement_is_pinned():
    for name in ("environment.txt", "environment-bench.txt"):
        for line in (ROOT / name).read_text().splitlines():
            line = line.strip()
            if not line or line.startswith("#") or line == "-e .":
                continue
            assert re.fullmatch(r"[A-Za-z0-9_.\-\[\]]+==[0-9][0-9A-Za-z.\-+]*", line), f"{name}: not pinned: {line}"
    assert "-e ." in (ROOT / "environment.txt").read_text().splitlines()
    assert "opencv-contrib-python-headless==" in (ROOT / "environment.txt").read_text()


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "matfly_core", *args], capture_output=True, text=True,
                          cwd=ROOT, timeout=120)


def test_cli_help_lists_commands():
    r = _cli("--help")
    assert r.returncode == 0
    assert "bench" in r.stdout


def test_cli_bad_input_is_one_clear_line():
    r = _cli("bench", "no-such-suite", "--out", str(ROOT / "runs" / "test-bench"))
    assert r.returncode == 2
    assert "unknown bench suite 'no-such-suite'" in r.stderr
    assert "Traceback" not in r.stderr
