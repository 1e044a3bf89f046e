"""The chapter notebooks in git are committed clean: no outputs, no execution counts,
and every chapter imports the library (heavy code lives in matfly_core, not in cells).

Reference: the notebook JSON itself (nbformat v4), read from git's index, i.e. what a
fresh clone gets, not whatever a running Jupyter has just saved in the working tree.
"""
from __future__ import annotations

import json
import re
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def tracked_notebooks() -> list[str]:
    try:
        out = subprocess.run(["git", "ls-files", "--", "book/*.ipynb"], cwd=ROOT,
                             capture_output=True, text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return sorted(str(p.relative_to(ROOT)) for p in (ROOT / "book").glob("*.ipynb"))
    return sorted(line for line in out.splitlines() if line.strip())


def committed_text(rel: str) -> str:
    """The notebook as staged in git (the index), else as on disk."""
    try:
        return subprocess.run(["git", "show", f":{rel}"], cwd=ROOT, capture_output=True,
                              text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return (ROOT / rel).read_text(encoding="utf-8")


def problems(nb: dict) -> list[str]:
    """What makes a notebook unclean (empty list: clean)."""
    found = []
    for i, cell in enumerate(nb.get("cells", [])):
        if cell.get("cell_type") != "code":
            continue
        if cell.get("outputs"):
            found.append(f"cell {i} has {len(cell['outputs'])} output(s)")
        if cell.get("execution_count") is not None:
            found.append(f"cell {i} has execution_count {cell['execution_count']}")
    return found


def imports_library(nb: dict) -> bool:
    src = "\n".join("".join(c.get("source", "")) for c in nb.get("cells", [])
                    if c.get("cell_type") == "code")
    return re.search(r"^\s*(from\s+matfly_core[\s.]|import\s+matfly_core)", src, flags=re.M) is not None


NOTEBOOKS = tracked_notebooks()


def test_the_checks_catch_a_dirty_notebook():
    dirty = {"cells": [{"cell_type": "code", "source": "import numpy", "execution_count": 3,
                        "outputs": [{"output_type": "stream", "name": "stdout", "text": "x"}]}]}
    assert len(problems(dirty)) == 2 and not imports_library(dirty)
    clean = {"cells": [{"cell_type": "code", "source": "from matfly_core import world",
                        "execution_count": None, "outputs": []}]}
    assert problems(clean) == [] and imports_library(clean)


@pytest.mark.skipif(not NOTEBOOKS, reason="no notebook tracked in git under book/")
@pytest.mark.parametrize("rel", NOTEBOOKS)
def test_notebook_in_git_has_no_outputs_and_imports_matfly_core(rel):
    nb = json.loads(committed_text(rel))
    assert nb.get("nbformat") == 4, f"{rel}: not an nbformat-4 notebook"
    bad = problems(nb)
    assert not bad, f"{rel} is committed with outputs; clear them (e.g. jupyter nbconvert " \
                    f"--clear-output --inplace {rel}): " + "; ".join(bad[:5])
    assert imports_library(nb), f"{rel} does not import matfly_core"
