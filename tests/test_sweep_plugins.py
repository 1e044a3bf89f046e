"""Blocks of your own in a sweep: specs parsed, imported and checked before anything runs,
cached on the workers, flown on a real LocalCluster beside the book's blocks.

References: the plug-in classes built directly in this process (not through the spec) and
flown with a plain ``sim.fly(config, Blocks(...))``; the tracked fraction a vision that
loses every 5th frame must have, counted from the frames of the flight; the run id
recomputed with hashlib over ``json.dumps``; object identity of the blocks a BlockCache
hands out; the output folder's absence after a refused sweep.
"""
from __future__ import annotations

import dataclasses
import hashlib
import importlib
import json
import math
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from matfly_core.cli import main
from matfly_core.rendering.effects import EffectsRenderer
from matfly_core.scenario.scenarios import SCENARIOS
from matfly_core.loop.sim import Blocks, FlightConfig, fly
from matfly_core.sweep import BlockSpec, Grid, read_results, run_id, run_sweep
from matfly_core.sweep.worker import BlockCache

ROOT = Path(__file__).resolve().parents[1]
FIGURES = ("status", "ended_at_s", "tracked_fraction", "iou_ok_fraction", "max_tilt_deg")

#: the README's example block (mine.py), as printed there
MINE = next(e for e in re.findall(r"```python\n(.*?)```", (ROOT / "README.md").read_text(), re.S)
            if e.startswith("# mine.py"))

CONTROL = '''
from matfly_core.flight_control.controller import FlightController


class CappedController:
    """The book's flight controller for the flight's gains, rotor speeds capped at cap_rad_s."""

    def __init__(self, config=None, cap_rad_s=240.0):
        self.config, self.cap = config, cap_rad_s
        self.inner = FlightController(gains=config.flight_gains)
        self.params = self.inner.params

    @property
    def last(self):
        return self.inner.last

    def reset(self):
        self.inner.reset()

    def update(self, state, reference, dt):
        return [min(w, self.cap) for w in self.inner.update(state, reference, dt)]
'''

BAD = '''
from matfly_core.vision import GroundTruthVision

LIMIT = 3


class HalfVision:
    def reset(self):
        pass


class Broken:
    def __init__(self):
        raise RuntimeError("no camera attached")


def make_vision(every=5):
    return GroundTruthVision()
'''


@pytest.fixture
def plugin_dirs(tmp_path, monkeypatch):
    """``tmp_path/here/mine.py`` (the README's block) and the package
    ``tmp_path/lib/plugblocks`` (``control``: a capped controller, ``bad``: broken blocks),
    both importable in this process; forgotten again afterwards."""
    here, lib = tmp_path / "here", tmp_path / "lib"
    (lib / "plugblocks").mkdir(parents=True)
    here.mkdir()
    (here / "mine.py").write_text(MINE)
    (lib / "plugblocks" / "__init__.py").write_text("")
    (lib / "plugblocks" / "control.py").write_text(CONTROL)
    (lib / "plugblocks" / "bad.py").write_text(BAD)
    monkeypatch.syspath_prepend(str(here))
    monkeypatch.syspath_prepend(str(lib))
    importlib.invalidate_caches()
    yield here, lib
    for name in [m for m in sys.modules if m == "mine" or m.split(".")[0] == "plugblocks"]:
        del sys.modules[name]


def test_block_keys_take_built_in_names_and_specs_and_the_spec_is_in_the_run_id():
    g = Grid.parse("vision=ground_truth,cascade,mine:FlakyLink,'mine:FlakyLink( every = 3 )' "
                   "controller=default,pkg.ctl:Capped(cap_rad_s=240.0,name='a b') seed=0 duration=1")
    assert g.labels() == {"vision": ["ground_truth", "cascade", "mine:FlakyLink", "mine:FlakyLink(every=3)"],
                          "controller": ["default", "pkg.ctl:Capped(cap_rad_s=240.0,name='a b')"],
                          "seed": [0], "duration": [1.0]}
    runs = g.runs()
    assert len(runs) == 8 and len({r.run_id for r in runs}) == 8
    book = {r.labels["vision"]: r for r in runs if r.labels["controller"] == "default"}
    # the book's blocks: no "blocks" entry, the id of the configuration alone
    assert book["cascade"].blocks == {} and book["cascade"].run_id == run_id(book["cascade"].config)
    # a plug-in vision: the configuration keeps its default vision, the spec rides on the run
    mine = book["mine:FlakyLink(every=3)"]
    assert mine.config == book["ground_truth"].config and mine.config.vision == "ground_truth"
    assert mine.blocks == {"vision": "mine:FlakyLink(every=3)"}
    params = SCENARIOS["object_tracking"][0](seed=0, duration=1.0)
    doc = {"flight": mine.config.as_dict(),
           "scenario": {**dataclasses.asdict(params), "__class__": type(params).__name__},
           "blocks": {"vision": "mine:FlakyLink(every=3)"}}
    expected = hashlib.sha256(json.dumps(doc, sort_keys=True, separators=(",", ":")).encode()).hexdigest()[:16]
    assert mine.run_id == expected
    assert BlockSpec.parse("vision", "a.b:C.D(y=[1, 2], x=None)").text == "a.b:C.D(x=None,y=[1, 2])"
    # the same study from a TOML file
    from_toml = Grid.from_mapping({"vision": ["ground_truth", "mine:FlakyLink"], "reference": "default"})
    assert from_toml.labels() == {"vision": ["ground_truth", "mine:FlakyLink"], "reference": ["default"]}


@pytest.mark.parametrize("grid, words", [
    ("vision=nosuchmodule:X", ["vision 'nosuchmodule:X'", "cannot import module 'nosuchmodule'",
                               "installed, on PYTHONPATH, or in the current folder"]),
    ("vision=plugblocks.nothere:X", ["cannot import module 'plugblocks.nothere'"]),
    ("vision=mine:Nope", ["vision 'mine:Nope'", "has no attribute 'Nope'", "mine.py"]),
    ("vision=plugblocks.bad:LIMIT", ["plugblocks.bad.LIMIT is not a class or a function", "type int"]),
    ("vision=plugblocks.bad:HalfVision", ["vision block HalfVision lacks observe(frame, target_id)",
                                          "VisionBlock in matfly_core.blocks"]),
    ("controller=mine:FlakyLink", ["controller 'mine:FlakyLink'", "lacks update(state, reference, dt)"]),
    ("vision=plugblocks.bad:Broken", ["plugblocks.bad.Broken raised RuntimeError: no camera attached"]),
    ("vision=mine:FlakyLink(often=2)", ["mine.FlakyLink(often=2) raised TypeError", "often"]),
    ("vision=mine:FlakyLink(3)", ["bad value 'mine:FlakyLink(3)': give the arguments by name"]),
    ("vision=mine:FlakyLink(every=open('x'))", ["'every' is not a Python literal"]),
    ("vision=mine:", ["is not a block of your own as module:Class[(key=value,...)]"]),
    ("controller=plugblocks.control:CappedController(config=1)", ["'config' is not an argument to give"]),
    ("vision=__main__:FlakyLink", ["cannot import __main__", "module file"]),
    ("reference=cascade", ["unknown reference block 'cascade'", "allowed: default, or a block of your own"]),
])
def test_bad_specs_exit_2_with_one_line_and_write_nothing(plugin_dirs, tmp_path, capsys, grid, words):
    out = tmp_path / "out"
    rc = main(["sweep", "--grid", grid + " duration=1", "--out", str(out), "--quiet"])
    lines = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(lines) == 1 and lines[0].startswith("error: "), lines
    for w in words:
        assert w in lines[0], (w, lines[0])
    assert not out.exists()


def test_a_function_is_a_factory_too(plugin_dirs):
    spec = BlockSpec.parse("vision", "plugblocks.bad:make_vision(every=2)")
    assert type(spec.build()).__name__ == "GroundTruthVision"


def test_the_worker_cache_keeps_plugins_the_detector_and_the_rasteriser(plugin_dirs):
    cache = BlockCache()
    # a colour and the camera's effects are the scenario's and the renderer's: one detector
    runs = Grid.parse("vision=cascade car_color=white,black,'200,30,30' effects=none,'noise=6,blur=1' "
                      "seed=0 duration=1").runs()
    got = [cache.blocks_for(r.config) for r in runs]
    assert len(runs) == 6 and len({id(b.vision) for b in got}) == 1
    assert (cache.misses["vision"], cache.hits["vision"]) == (1, 5)
    assert cache.misses["scenario"] == 3 and len({id(b.scenario) for b in got}) == 3
    noisy = [b.renderer for b, r in zip(got, runs) if r.config.effects is not None]
    # an EffectsRenderer counts its frames (the noise seed): the cached one flies again, and
    # fly() resets it, so every flight's count starts at 0 (one task at a time per worker)
    assert all(isinstance(x, EffectsRenderer) for x in noisy) and len({id(x) for x in noisy}) == 1
    cfg = next(r.config for r in runs if r.config.effects is not None)
    for _ in range(2):                                  # 1 s at 20 Hz: 21 frames, counted from 0 each time
        fly(cfg, cache.blocks_for(cfg))
        assert noisy[0].frames == 21
    # plug-ins: one block per spec, or per spec and configuration when it takes config
    c0, c1 = (FlightConfig.for_scenario("object_tracking", seed=s, duration=1.0) for s in (0, 1))
    plug = {"vision": "mine:FlakyLink", "controller": "plugblocks.control:CappedController(cap_rad_s=250.0)"}
    a, b, a2 = cache.blocks_for(c0, plug), cache.blocks_for(c1, plug), cache.blocks_for(c0, plug)
    assert type(a.vision).__name__ == "FlakyLink" and a.vision is b.vision is a2.vision
    assert a.controller is a2.controller and a.controller is not b.controller
    assert a.controller.config == c0 and b.controller.config == c1 and a.controller.cap == 250.0
    assert (cache.misses["plugins"], cache.hits["plugins"]) == (3, 3)


def test_mine_vs_the_books_on_a_local_cluster(plugin_dirs, tmp_path):
    here, lib = plugin_dirs
    out = tmp_path / "study"
    capped = "plugblocks.control:CappedController(cap_rad_s=240.0)"
    grid = f"vision=ground_truth,mine:FlakyLink controller=default,'{capped}' seed=0 duration=1"
    # the command in the folder of mine.py (found through the workers' sys.path), the package on PYTHONPATH
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(lib), os.environ.get("PYTHONPATH", "")]))
    r = subprocess.run([sys.executable, "-m", "matfly_core", "sweep", "--grid", grid, "--out", str(out),
                        "--workers", "2", "--no-dashboard", "--keep-logs", "--quiet"],
                       cwd=here, env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-3000:]
    rows = read_results(out)
    runs = Grid.parse(grid).runs()
    assert sorted(x["run_id"] for x in rows) == sorted(x.run_id for x in runs) and len(rows) == 4
    assert len({x["worker"] for x in rows}) == 2
    by = {(x["vision"], x["controller"]): x for x in rows}
    assert set(by) == {(v, c) for v in ("ground_truth", "mine:FlakyLink") for c in ("default", capped)}

    import mine
    from plugblocks.control import CappedController
    for run in runs:
        row = by[run.labels["vision"], run.labels["controller"]]
        blocks = Blocks(vision=mine.FlakyLink() if "vision" in run.blocks else None,
                        controller=CappedController(run.config, 240.0) if "controller" in run.blocks else None)
        ref = fly(run.config, blocks).summary                      # the classes built here, a plain flight
        assert all(row[k] == ref[k] for k in FIGURES), (run.labels, row, ref)
        logged = json.loads((out / "runs" / run.run_id / "summary.json").read_text())
        assert logged.get("blocks", {}) == run.blocks
    # the flaky link loses frames 5, 10, 15, 20 of the 21 (0 .. 1 s at 20 Hz); the book's sees all
    frames = math.floor(1.0 / runs[0].config.vision_dt + 1e-9) + 1
    for c in ("default", capped):
        assert by["ground_truth", c]["tracked_fraction"] == 1.0
        assert by["mine:FlakyLink", c]["tracked_fraction"] == pytest.approx(1 - (frames // 5) / frames, abs=1e-12)
    # weaker motors: the drone cannot tilt as far after the car
    for v in ("ground_truth", "mine:FlakyLink"):
        assert by[v, capped]["max_tilt_deg"] < by[v, "default"]["max_tilt_deg"]
    # the same study again: every run is in the results, nothing flies
    o = run_sweep(grid, out, progress=False, log=lambda _m: None)
    assert (o.total, o.skipped, o.ran, o.workers) == (4, 4, 0, 0)


def test_car_colours_and_camera_effects_in_a_real_sweep(tmp_path):
    grid = "vision=cascade car_color=white,black,'200,30,30' effects='noise=6,blur=1' seed=0 duration=1"
    out = tmp_path / "study"
    o = run_sweep(grid, out, n_workers=1, keep_logs=True, dashboard_port=None, progress=False,
                  log=lambda _m: None)
    assert (o.total, o.ran, o.errors) == (3, 3, 0)
    rows = {x["car_color"]: x for x in read_results(out)}
    assert set(rows) == {"white", "black", "200,30,30"} and {x["effects"] for x in rows.values()} == {"noise=6,blur=1"}
    import numpy as np
    boxes = {}
    for run in Grid.parse(grid).runs():
        # one worker flew the three in a row with its cached detector and rasteriser; each
        # equals a flight of its own configuration with fresh blocks (noise from frame 0 on)
        ref = fly(run.config)
        row = rows[run.labels["car_color"]]
        assert all(row[k] == ref.summary[k] for k in FIGURES), (run.labels, row)
        logged = np.load(out / "runs" / run.run_id / "log.npz")["box_estimate"]
        np.testing.assert_array_equal(logged, ref.log["box_estimate"])
        boxes[run.labels["car_color"]] = logged
    # the colour reached the flights: the tracker's windows differ from car to car
    assert not np.array_equal(boxes["white"], boxes["black"]) and not np.array_equal(boxes["white"], boxes["200,30,30"])


def test_a_module_the_workers_cannot_import_is_refused_before_anything_is_written(tmp_path, monkeypatch):
    # a module that lives in this process only (made in memory, no file): the client builds
    # its block, the workers' import check refuses it before the output folder exists
    import types

    from matfly_core.vision import GroundTruthVision
    ghost = types.ModuleType("plugghost")
    ghost.Vision = GroundTruthVision
    monkeypatch.setitem(sys.modules, "plugghost", ghost)
    out = tmp_path / "study"
    with pytest.raises(ValueError) as e:
        run_sweep("vision=plugghost:Vision duration=1", out, n_workers=1, dashboard_port=None, progress=False,
                  log=lambda _m: None)
    msg = str(e.value)
    assert "\n" not in msg and msg.startswith("the Dask worker tcp://127.0.0.1:"), msg
    assert "cannot load a plug-in block: vision 'plugghost:Vision': cannot import module 'plugghost'" in msg
    assert not out.exists()
