"""The loops built ahead of time (:mod:`matfly_core.common.ahead_of_time`): which module is
loaded, and that a flight's frames and steps need no numba with it. Their bits are checked
against the numpy and plain-float paths in ``test_raster_kernels.py`` and ``test_drone.py``."""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from loops_tools import built_loops
from matfly_core.common import ahead_of_time
from matfly_core.common.compiled import BackgroundModule

ROOT = Path(__file__).resolve().parents[1]


def test_the_module_name_follows_every_source(tmp_path, monkeypatch):
    """A copy of the sources gives the same name; a byte changed in any of them another one."""
    for rel in ahead_of_time.SOURCES:
        (tmp_path / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(ROOT / "matfly_core" / rel, tmp_path / rel)
    here = ahead_of_time.module_name()
    monkeypatch.setattr(ahead_of_time, "_PACKAGE", tmp_path)
    assert ahead_of_time.module_name() == here
    names = {here}
    for rel in ahead_of_time.SOURCES:
        text = (tmp_path / rel).read_bytes()
        (tmp_path / rel).write_bytes(text + b"\n")
        names.add(ahead_of_time.module_name())
        (tmp_path / rel).write_bytes(text)
    assert len(names) == len(ahead_of_time.SOURCES) + 1
    assert all(n.startswith("_loops_") for n in names)


def test_no_module_for_these_sources_means_none(tmp_path, monkeypatch):
    """A module built from other sources is not loaded: ``load`` gives None and the loader
    starts numba's JIT in its thread as before."""
    for rel in ahead_of_time.SOURCES:
        (tmp_path / rel).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / rel).write_text(f"# not the book's {rel}\n")
    monkeypatch.setattr(ahead_of_time, "_PACKAGE", tmp_path)
    assert ahead_of_time.load() is None
    loader = BackgroundModule("matfly_core.vehicle.rk4_kernels", ahead_of_time=ahead_of_time.load)
    module = loader.get(wait=True)
    assert loader._thread is not None
    assert module is None or module.__name__ == "matfly_core.vehicle.rk4_kernels"


def test_a_built_module_is_given_at_once_without_a_thread():
    built = built_loops()
    loader = BackgroundModule("matfly_core.rendering.raster_kernels", ahead_of_time=ahead_of_time.load)
    assert loader.get() is built and loader._thread is None
    assert built.__name__ == f"matfly_core.{ahead_of_time.module_name()}"


def test_a_flight_with_the_built_module_imports_no_numba():
    """A fresh interpreter flies a short cascade flight: with the module built, numba is never
    imported (it cost the first flight-second about 1.1 s of CPU) and the loops are the built ones."""
    built_loops()
    code = ("import json, sys\n"
            "from matfly_core.loop.sim import FlightConfig, default_blocks, fly\n"
            "from matfly_core.rendering import render\n"
            "from matfly_core.vehicle import drone\n"
            "cfg = FlightConfig(vision='cascade', duration=1.0, width=160, height=120)\n"
            "r = fly(cfg, default_blocks(cfg))\n"
            "print(json.dumps([r.summary['status'], 'numba' in sys.modules, render._COMPILED.get().__name__,\n"
            "                  drone._COMPILED_STEP.get().__name__]))\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300,
                         env=os.environ | {"PYTHONPATH": str(ROOT)})
    assert out.returncode == 0, out.stderr
    status, numba_loaded, raster, step = json.loads(out.stdout.strip().splitlines()[-1])
    name = f"matfly_core.{ahead_of_time.module_name()}"
    assert (status, numba_loaded, raster, step) == ("ok", False, name, name)


def test_the_exports_are_the_callers_functions():
    """Every export names a numba function of the loops' modules (the built module is those
    functions, compiled with these signatures)."""
    import importlib
    for export, (module, fn, signature) in ahead_of_time.EXPORTS.items():
        target = getattr(importlib.import_module(module), fn)
        assert hasattr(target, "py_func") and export == fn and "(" in signature


def test_a_failed_build_says_so_in_one_line_and_leaves_nothing(monkeypatch, capsys, tmp_path):
    """Without a C compiler (here: a build that raises) the command prints one line naming the
    error and that the JIT path stays, exits 1, and writes no module."""
    def no_compiler(verbose: bool = False):
        raise OSError("gcc: not found")
    monkeypatch.setattr(ahead_of_time, "build", no_compiler)
    monkeypatch.setattr(ahead_of_time, "load", lambda: None)
    before = sorted(p.name for p in (ROOT / "matfly_core").glob("_loops_*"))
    assert ahead_of_time.main([]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "OSError: gcc: not found" in err[0] and "numba's JIT" in err[0]
    assert sorted(p.name for p in (ROOT / "matfly_core").glob("_loops_*")) == before
