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
