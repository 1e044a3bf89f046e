"""``python -m matfly_core --help`` and every ``COMMAND --help`` import none of the heavy
modules (the parser lives in ``matfly_core.commands``; a command imports its work when it
runs), and the defaults the parser shows are the library's own.

Reference: ``sys.modules`` of a fresh interpreter after building the parser and printing
every help; the library's dataclasses and constants for the defaults.
"""
from __future__ import annotations

import importlib
import json
import os
import subprocess
import sys
from dataclasses import fields
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
COMMANDS = ["demo", "acquire", "label", "score-labels", "train", "compare-detectors", "score-detector", "score-real", "fly",
            "sweep", "sweep-report", "bench", "learn-follow", "student", "grade", "site"]
#: what a --help must not pull in (each takes 0.1-3 s to import)
HEAVY = ["numpy", "cv2", "scipy", "trimesh", "matplotlib", "dask", "distributed", "nbformat", "nbconvert",
         "pandas", "pyarrow", "meshcat", "imageio", "tqdm", "jupyter_client"]


def test_help_imports_no_heavy_module():
    code = ("import contextlib, io, json, sys\n"
            "from matfly_core.cli import build_parser, main\n"
            "build_parser()\n"
            f"for argv in [['--help']] + [[c, '--help'] for c in {COMMANDS!r}]:\n"
            "    with contextlib.redirect_stdout(io.StringIO()):\n"
            "        assert main(argv) == 0, argv\n"
            "print(json.dumps(sorted(sys.modules)))\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120,
                       env=os.environ | {"PYTHONPATH": str(ROOT)})
    assert r.returncode == 0, r.stderr
    loaded = json.loads(r.stdout)
    heavy = sorted({m.split(".")[0] for m in loaded} & set(HEAVY))
    assert heavy == [], f"--help imported {heavy}"
    ours = sorted(m for m in loaded if m.startswith("matfly_core"))
    assert set(ours) <= {"matfly_core", "matfly_core._moved", "matfly_core.common", "matfly_core.common.arguments",
                         "matfly_core.cli", "matfly_core.commands", "matfly_core.teaching",
                         "matfly_core.teaching.cli"}, ours


def test_every_command_runs_a_function_that_exists():
    from matfly_core.cli import build_parser
    sub = next(a for a in build_parser()._actions if a.dest == "command")
    assert sorted(sub.choices) == sorted(COMMANDS)
    for name, p in sub.choices.items():
        func = p.get_default("func")
        target = getattr(func, "target", None)
        if target is not None:                    # a lazy reference: the module has the function
            assert callable(getattr(importlib.import_module(target[0]), target[1])), (name, target)
        else:
            assert callable(func), name


def test_the_parser_shows_the_library_defaults():
    from matfly_core import commands as C
    from matfly_core.benchmarks import SUITES
    from matfly_core.training.dataset import VARIATIONS, AcquireParams
    from matfly_core.loop.demo import DemoParams
    from matfly_core.detect import cli as detect_cli
    from matfly_core.detect.cascade import DEFAULT_MAX_FALSE_ALARM
    from matfly_core.training.flight_views import CONDITIONS
    from matfly_core.training.labelling import METHODS, LabelParams
    from matfly_core.scenario.scenarios import scenario_names
    from matfly_core.sweep.runner import DEFAULT_MAX_RUNS
    from matfly_core.teaching import cli as teaching_cli
    from matfly_core.teaching.notebooks import CELL_TIMEOUT_S
    from matfly_core.vision import DEFAULT_CASCADE, VISION_MODES
    d = DemoParams()
    assert C.DEMO == {k: getattr(d, k) for k in C.DEMO}
    a = AcquireParams()
    assert C.ACQUIRE == {k: getattr(a, k) for k in C.ACQUIRE}
    assert set(C.ACQUIRE) < {f.name for f in fields(AcquireParams)}
    assert C.VARIATIONS == tuple(VARIATIONS)
    assert (C.LABEL_METHOD, C.LABEL_METHODS) == (LabelParams().method, tuple(METHODS))
    assert C.VIEW_CONDITIONS == tuple(CONDITIONS)
    assert C.SCENARIOS == tuple(scenario_names())
    assert (C.VISION_MODES, C.DEFAULT_CASCADE_NAME) == (tuple(VISION_MODES), DEFAULT_CASCADE.name)
    assert (C.DEFAULT_WINDOW_TEXT, C.DEFAULT_MIN_BETA, C.DEFAULT_FUSION) == (
        detect_cli.DEFAULT_WINDOW_TEXT, detect_cli.DEFAULT_MIN_BETA, detect_cli.DEFAULT_FUSION)
    assert C.DEFAULT_MAX_FALSE_ALARM == DEFAULT_MAX_FALSE_ALARM
    assert C.DEFAULT_MAX_RUNS == DEFAULT_MAX_RUNS
    assert teaching_cli.CELL_TIMEOUT_S == CELL_TIMEOUT_S
    assert C.BENCH_SUITES == tuple(SUITES)
    from matfly_core.vision.realdata.clip_truth import BackgroundParams
    from matfly_core.vision.realdata.sources import CROP_CAR_WIDTH_PX, FILLS
    from matfly_core.vision.trackers import DEFAULT_TRACKER, PAPER_TRACKER, tracker_names
    assert (C.CROP_CAR_WIDTH_PX, C.CROP_FILLS) == (CROP_CAR_WIDTH_PX, FILLS)
    assert C.BACKGROUND_MODELS[0] == BackgroundParams().method and C.TRACKER_NAMES == tracker_names()
    assert (C.DEFAULT_TRACKER, C.PAPER_TRACKER) == (DEFAULT_TRACKER, PAPER_TRACKER)
    from matfly_core.loop.recordings import FORMATS
    assert C.RECORD_FORMATS == FORMATS
    from matfly_core.envs.cloning import CLONE_DEFAULTS
    assert C.LEARN_FOLLOW == CLONE_DEFAULTS


def test_modules_without_bytecode_follows_compileall(tmp_path):
    # reference: the standard library's compileall writes the cache the interpreter reads
    import compileall
    import time

    import pytest

    from matfly_core.common.bytecode import modules_without_bytecode
    pkg = tmp_path / "pkg"
    (pkg / "sub").mkdir(parents=True)
    for name in ("__init__.py", "a.py", "sub/b.py"):
        (pkg / name).write_text("X = 1\n")
    assert modules_without_bytecode(pkg) == ["__init__.py", "a.py", "sub/b.py"]
    assert compileall.compile_dir(str(pkg), quiet=1)
    assert modules_without_bytecode(pkg) == []
    later = time.time() + 5
    os.utime(pkg / "a.py", (later, later))                     # edited after its bytecode
    assert modules_without_bytecode(pkg) == ["a.py"]
    with pytest.raises(ValueError, match="does not exist"):
        modules_without_bytecode(tmp_path / "none")
