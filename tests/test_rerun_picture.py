"""A recorded flight opens in Rerun's own web viewer (served by the ``rerun`` command of
rerun-sdk, on this machine) in headless Chromium: the screenshot is a picture, not a blank
page (compared against a one-colour frame, whose spread is 0)."""
from __future__ import annotations

import subprocess

from browser_tools import chromium_path, picture_std

from matfly_core.loop.recordings.pictures import rerun_picture
from matfly_core.loop.sim import FlightConfig, write_flight


def test_a_recorded_flight_shows_in_the_rerun_viewer(tmp_path):
    exe = chromium_path()
    write_flight(FlightConfig(vision="ground_truth", duration=1.0, record=("rerun",)), tmp_path / "f",
                 video=False, replay=False, plot=False)
    png = rerun_picture(tmp_path / "f" / "flight.rrd", tmp_path / "viewer.png", width=1000, height=640,
                        wait_s=90.0, chromium=exe, ready=lambda shot: picture_std(shot) > 40.0)
    assert png.is_file() and not list(tmp_path.glob(".*.partial.png"))
    # the viewer's empty panels alone spread about 17 grey levels; the loaded flight (world,
    # onboard image, plots) about 85
    std = picture_std(png.read_bytes())
    assert std > 40.0, f"the viewer shows no flight (pixel spread {std:.1f})"
    left = subprocess.run(["pgrep", "-f", str(tmp_path / "f" / "flight.rrd")], capture_output=True, text=True)
    assert left.stdout.strip() == "", "the viewer's server outlived the picture"
