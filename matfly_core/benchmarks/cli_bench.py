"""Command-line start bench: how long ``--help`` takes, in fresh processes.

``python -m matfly_core bench cli [--quick]``. Each case is a new ``python -m matfly_core
... --help`` process, timed from its start to its exit (interpreter start-up included),
median of 9 runs (quick: 3), run in turn with two peers so that the machine's load hits
all alike:

- **the interpreter's own start** (``python -c "import argparse"``): the least any Python
  command line costs; the ratio says how much the book's parser adds to it;
- **every command's module imported** (what building the parser cost when each command's
  module was imported for it: numpy, OpenCV, trimesh, Dask, nbformat ...).

Target: under 0.5 s for each help (a help that answers at once; it took 4.7 s when the
parser imported every command's module).
"""
from __future__ import annotations

import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

from ..common.bytecode import modules_without_bytecode
from . import Row

CASES = [["--help"], ["fly", "--help"], ["sweep", "--help"], ["site", "--help"]]
#: the modules whose import built the parser before (the peer)
COMMAND_MODULES = ["matfly_core.loop.demo", "matfly_core.training.dataset", "matfly_core.training.labelling", "matfly_core.detect.cli",
                   "matfly_core.detect.views_eval", "matfly_core.loop.flight_cli", "matfly_core.sweep.cli",
                   "matfly_core.benchmarks", "matfly_core.teaching.cli"]
TARGET_S = 0.5


def _wall(argv: list[str]) -> float:
    env = os.environ | {"PYTHONPATH": str(Path(__file__).resolve().parents[2])}
    t0 = time.perf_counter()
    subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env, check=True)
    return time.perf_counter() - t0


def run(quick: bool = False) -> list[Row]:
    n = 3 if quick else 9
    interp = [sys.executable, "-c", "import argparse"]
    imports = [sys.executable, "-c", "import " + ", ".join(COMMAND_MODULES)]
    rows = []
    for case in CASES:
        ours, base, old = [], [], []
        _wall([sys.executable, "-m", "matfly_core", *case])          # warm the file cache
        for _ in range(n):
            ours.append(_wall([sys.executable, "-m", "matfly_core", *case]))
            base.append(_wall(interp))
            old.append(_wall(imports))
        v, b, o = (statistics.median(x) for x in (ours, base, old))
        name = " ".join(case)
        rows.append(Row("cli", name, "wall, median", v, "s", peer="every command's module imported",
                        peer_value=o, ratio=o / v, target=f"< {TARGET_S:g} s", ok=v < TARGET_S,
                        extra={"interpreter_start_s": b, "added_to_interpreter_s": v - b, "runs": n,
                               "modules_without_bytecode": len(modules_without_bytecode())}))
    return rows
