"""make demo's main job: the flight and the world preview land in one folder, replaced whole."""
import json

import numpy as np
import pytest

from matfly_core.cli import main
from matfly_core.loop.demo import DemoParams, run_main_job
from matfly_core.common.io import write_marker


def test_main_job_writes_flight_and_preview(tmp_path):
    out = tmp_path / "demo"
    out.mkdir()
    (out / "stale.txt").write_text("older run")
    with pytest.raises(ValueError, match="holds files not written by `demo`"):     # not a demo's folder
        run_main_job(out, DemoParams(width=160, height=120, frames=4, fps=4), vision="ground_truth", duration=1.0)
    assert sorted(p.name for p in out.iterdir()) == ["stale.txt"]
    write_marker(out, "demo")                                # an earlier demo's: replaced whole
    summary = run_main_job(out, DemoParams(width=160, height=120, frames=4, fps=4),
                           vision="ground_truth", duration=1.0)
    names = {p.name for p in out.iterdir()}
    assert "stale.txt" not in names
    assert {"log.npz", "summary.json", "replay.html", "trajectory.png", "world"} <= names
    assert {"start_view.png", "scene.html", "summary.json"} <= {p.name for p in (out / "world").iterdir()}
    on_disk = json.loads((out / "summary.json").read_text())
    assert on_disk["status"] == summary["status"] == "ok"
    log = np.load(out / "log.npz")
    assert log["drone_state"].shape[1] == 12 and len(log["t"]) == log["car_position"].shape[0]
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # no temp folder left


def test_demo_bad_input_writes_nothing(tmp_path):
    assert main(["demo", "--out", str(tmp_path / "bad"), "--duration", "-1"]) == 2
    assert not (tmp_path / "bad").exists()
    with pytest.raises(ValueError, match="vision"):
        run_main_job(tmp_path / "bad2", vision="telepathy")
    assert not (tmp_path / "bad2").exists()
