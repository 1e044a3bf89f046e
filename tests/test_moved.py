"""The old flat import paths still work for one release, as the very modules of the new ones.

Independent reference: Python's own import system and ``pickle`` (object identity with ``is``,
a pickle written under an old name and read back in a spawned process), not the alias table's
own bookkeeping.
"""
from __future__ import annotations

import importlib
import multiprocessing
import pickle
import subprocess
import sys
import warnings
from pathlib import Path

import pytest

from matfly_core._moved import MOVED, new_name

ROOT = Path(__file__).resolve().parents[1]


def _old_import(name: str):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        return importlib.import_module(name)


@pytest.mark.parametrize("old", sorted(MOVED))
def test_every_old_name_is_the_new_module(old):
    assert _old_import(old) is importlib.import_module(MOVED[old])


def test_no_file_is_left_at_an_old_path():
    """Pure moves: a file at an old path would be a second module (and hide the rename from git)."""
    for old in MOVED:
        rel = Path(*old.split("."))
        assert not (ROOT / rel.with_suffix(".py")).exists(), rel
        assert not (ROOT / rel / "__init__.py").exists(), rel


def test_the_table_reaches_submodules_of_a_moved_name():
    assert new_name("matfly_core.track.sub") == MOVED["matfly_core.track"] + ".sub"
    assert new_name("matfly_core.blocks") is None
    assert new_name("matfly_core") is None


def test_an_old_name_warns_with_the_new_path():
    """A fresh interpreter: the first import of an old name says where the module went."""
    code = ("import warnings\n"
            "with warnings.catch_warnings(record=True) as w:\n"
            "    warnings.simplefilter('always')\n"
            "    import matfly_core.track as t\n"
            "    from matfly_core.control import FlightController\n"
            "import matfly_core.vision.track as new, matfly_core.flight_control.controller as c\n"
            "assert t is new and FlightController is c.FlightController\n"
            "msgs = [str(x.message) for x in w if x.category is DeprecationWarning]\n"
            "assert any('matfly_core.vision.track' in m for m in msgs), msgs\n"
            "assert any('matfly_core.flight_control.controller' in m for m in msgs), msgs\n"
            "print('ok')\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert out.returncode == 0 and out.stdout.strip() == "ok", out.stderr[-2000:]


def test_from_import_and_import_as_give_the_same_objects():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        from matfly_core.track import CamShiftTracker
        import matfly_core.drone as old_drone
    from matfly_core.vehicle import drone
    from matfly_core.vision.track import CamShiftTracker as new_tracker
    assert CamShiftTracker is new_tracker and old_drone is drone


def _old_name_pickle(obj, old_module: str, new_module: str) -> bytes:
    """``obj`` pickled as if its class still lived in ``old_module`` (protocol 0 names it in text)."""
    data = pickle.dumps(obj, protocol=0)
    assert f"c{new_module}\n".encode() in data
    return data.replace(f"c{new_module}\n".encode(), f"c{old_module}\n".encode())


def test_a_pickle_of_an_old_name_loads_here_and_in_a_spawned_worker():
    from matfly_core.flight_control.reference import ReferenceGains
    gains = ReferenceGains()
    data = _old_name_pickle(gains, "matfly_core.reference", "matfly_core.flight_control.reference")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        assert pickle.loads(data) == gains
    ctx = multiprocessing.get_context("spawn")  # a fresh interpreter, as a pool or a Dask worker starts one
    with ctx.Pool(1) as pool:
        back = pool.apply(pickle.loads, (data,))
    assert type(back) is ReferenceGains and back == gains
