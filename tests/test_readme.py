"""The README's Python examples run as printed (from a folder outside the checkout).

Independent reference: the examples' own output, checked for what the README says they show.
"""
from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = re.findall(r"```python\n(.*?)```", (ROOT / "README.md").read_text(), re.S)


def test_the_readme_has_its_examples():
    assert len(EXAMPLES) >= 2
    assert any("class CappedController" in e and "Blocks(" in e for e in EXAMPLES)


@pytest.mark.parametrize("code", EXAMPLES, ids=[f"example{i}" for i in range(len(EXAMPLES))])
def test_readme_example_runs(code, tmp_path):
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=tmp_path,
                       timeout=300)
    assert r.returncode == 0, r.stderr[-3000:]
    if "CappedController" in code:                       # the three flights: book, noisy, capped
        lines = [ln for ln in r.stdout.splitlines() if "stand-off RMS" in ln]
        assert len(lines) == 3 and all(ln.startswith("ok") for ln in lines), r.stdout
