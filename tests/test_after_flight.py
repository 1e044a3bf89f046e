"""The files drawn after a flight in a process of their own (``loop.after_flight``): the same
plot as the one drawn in this process, a failure named in one line, a cancelled drawing
that leaves nothing."""
from __future__ import annotations

import pytest

from matfly_core.loop.after_flight import AfterFlightError, AfterFlightFiles
from matfly_core.loop.flight_outputs import FlightResult, plot_trajectory
from matfly_core.loop.sim import FlightConfig, fly


@pytest.fixture(scope="module")
def result():
    return fly(FlightConfig(vision="ground_truth", duration=1.0))


def test_the_child_draws_the_plot_this_process_draws(result, tmp_path):
    """Compared against plot_trajectory run here: the log crosses the pipe whole."""
    drawn = AfterFlightFiles.start(tmp_path, plot=True, replay=True)
    drawn.submit(result)
    drawn.wait()
    plot_trajectory(result, tmp_path / "here.png")
    assert (tmp_path / "trajectory.png").read_bytes() == (tmp_path / "here.png").read_bytes()
    page = (tmp_path / "replay.html").read_text(encoding="utf-8")
    assert page.startswith("<!DOCTYPE html>")
    assert "matfly flight: object_tracking (ground_truth)" in page


def test_a_drawing_that_fails_is_named_in_one_line(result, tmp_path):
    broken = FlightResult(result.config, {}, dict(result.summary), None)      # a log without arrays
    drawn = AfterFlightFiles.start(tmp_path, plot=True, replay=False)
    drawn.submit(broken)
    with pytest.raises(AfterFlightError) as err:
        drawn.wait()
    assert str(err.value).startswith("trajectory.png could not be drawn: KeyError") and "\n" not in str(err.value)
    assert not (tmp_path / "trajectory.png").exists()


def test_cancel_stops_the_child_and_draws_nothing(tmp_path):
    drawn = AfterFlightFiles.start(tmp_path, plot=True, replay=True)
    proc = drawn._proc
    drawn.cancel()
    assert proc is not None and not proc.is_alive()
    assert list(tmp_path.iterdir()) == []


def test_nothing_asked_starts_no_process(tmp_path):
    drawn = AfterFlightFiles.start(tmp_path, plot=False, replay=False)
    assert drawn._proc is None
    drawn.wait()
    assert list(tmp_path.iterdir()) == []


def test_a_script_without_the_main_guard_writes_its_flight(tmp_path):
    """A student's script calling write_flight at its top level (no ``if __name__ ==
    "__main__":``) with every writer process on: the children do not run it again
    (multiprocessing's own check would stop it with a RuntimeError)."""
    import os
    import subprocess
    import sys
    script = tmp_path / "my_flight.py"
    script.write_text("from matfly_core.loop.sim import FlightConfig, write_flight\n"
                      "cfg = FlightConfig(vision='ground_truth', duration=0.5, record=('rerun', 'rosbag'))\n"
                      f"write_flight(cfg, {str(tmp_path / 'out')!r}, video=False)\n"
                      "print('flown once')\n", encoding="utf-8")
    r = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, cwd=tmp_path,
                       env={**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)}, timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    assert r.stdout.count("flown once") == 1
    assert {"trajectory.png", "replay.html", "flight.rrd", "rosbag", "log.npz"} <= {p.name for p in (tmp_path / "out").iterdir()}


def test_a_drawing_process_started_ahead_is_the_one_that_draws(result, tmp_path):
    """``prestart`` (the ``fly`` command, before the scenario is loaded): the next drawing of
    the same files takes that process (its pid) and draws into the folder it is handed then;
    the plot is the one drawn in this process."""
    from matfly_core.loop import after_flight
    after_flight.prestart(plot=True, replay=True)
    pid = after_flight._PRESTARTED[0].pid
    drawn = AfterFlightFiles.start(tmp_path, plot=True, replay=True)
    assert drawn._proc.pid == pid and after_flight._PRESTARTED is None
    drawn.submit(result)
    drawn.wait()
    plot_trajectory(result, tmp_path / "here.png")
    assert (tmp_path / "trajectory.png").read_bytes() == (tmp_path / "here.png").read_bytes()
    assert (tmp_path / "replay.html").is_file()


def test_a_drawing_process_started_for_other_files_is_stopped(result, tmp_path):
    from matfly_core.loop import after_flight
    after_flight.prestart(plot=True, replay=True)
    ahead = after_flight._PRESTARTED[0]
    drawn = AfterFlightFiles.start(tmp_path, plot=True, replay=False)
    assert drawn._proc.pid != ahead.pid and not ahead.is_alive()
    drawn.submit(result)
    drawn.wait()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["trajectory.png"]
    after_flight.prestart(plot=True, replay=False)
    ahead = after_flight._PRESTARTED[0]
    after_flight.discard_prestarted()                 # no flight came: stopped, nothing drawn
    assert not ahead.is_alive() and after_flight._PRESTARTED is None
