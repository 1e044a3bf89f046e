"""Tests for the closed loop (matfly_core.loop.sim) and its blocks: short, low-resolution flights.

Independent references: the renderer's id image (the ground-truth box the vision and the
IoU are measured against), the scenario's car trajectory (the stand-off is measured
against the car's own position, not the generator's estimate), a deliberately broken
controller block (the divergence must be caught and reported, not crash), and the
browser (headless Chromium renders the replay page).
"""
from __future__ import annotations

import json
import math
import os

import numpy as np
import pytest

from matfly_core.blocks import Observation
from matfly_core.flight_control.reference import ReferenceGains
from matfly_core.rendering.effects import Effects
from matfly_core.common.io import MARKER, write_marker
from matfly_core.loop.sim import Blocks, FlightConfig, fly, write_flight
from matfly_core.vision import DEFAULT_CASCADE, GroundTruthVision, load_cascade_detector

SMALL = dict(width=160, height=120)


@pytest.fixture(scope="module")
def short_flight(tmp_path_factory):
    out = tmp_path_factory.mktemp("fly") / "gt"
    res = write_flight(FlightConfig(duration=4.0, **SMALL), out)
    return out, res


def test_flight_folder_format(short_flight):
    out, res = short_flight
    names = sorted(p.name for p in out.iterdir())
    assert names == [MARKER, "log.npz", "onboard.mp4", "replay.html", "summary.json", "trajectory.png"]
    assert not any(p.name.startswith(".") for p in out.parent.iterdir())  # no temp folder left
    log = np.load(out / "log.npz")
    n = len(log["t"])
    assert n == 81                                           # 0 .. 4 s at 20 Hz
    assert np.allclose(np.diff(log["t"]), 0.05)
    assert log["car_position"].shape == (n, 3)
    assert log["drone_state"].shape == (n, 12)
    assert log["box_estimate"].shape == (n, 4) and log["box_truth"].shape == (n, 4)
    assert log["reference"].shape == (n, 6)
    assert log["timings"].shape == (n, len(log["timing_names"]))
    assert log["drone_state_fine"].shape[1] == 12
    s = json.loads((out / "summary.json").read_text())
    for key in ("status", "ended_at_s", "sim_s", "wall_s", "tracked_fraction", "standoff_rms_m",
                "iou", "iou_ok_fraction", "timings_ms_per_frame", "selector"):
        assert key in s, key
    assert s["status"] == "ok" and s["ended_at_s"] == pytest.approx(4.0)
    assert (out / "onboard.mp4").read_bytes()[4:8] == b"ftyp"    # an MP4 container
    assert (out / "trajectory.png").read_bytes()[:4] == b"\x89PNG"


def test_the_onboard_video_holds_every_frame_as_drawn(tmp_path):
    """``onboard.mp4``, decoded by imageio's ffmpeg: a frame a vision frame, each within the
    codec's loss of the frame drawn (the overlay of the rendered image: the reference is
    ``draw_overlay`` of the renderer's own frame), for an even and an odd frame size (the odd
    one padded to even for the encoder's YUV 4:2:0 with a copy of its last row and column)."""
    import imageio.v2 as imageio
    from matfly_core.loop.flight_outputs import draw_overlay
    from matfly_core.loop.recordings import RecordingSink
    from matfly_core.loop.sim import default_blocks
    for w, h in ((160, 120), (97, 61)):
        cfg = FlightConfig(duration=1.0, width=w, height=h)
        blocks = default_blocks(cfg)
        drawn = []
        folder = tmp_path / f"v{w}"
        folder.mkdir()
        with RecordingSink.open(cfg, blocks, folder) as sink:
            def keep(record):
                drawn.append(draw_overlay(record.frame.rgb, record.observation, record.truth, record.t))
                sink(record)
            fly(cfg, blocks, sinks=[keep])
        frames = [f for f in imageio.get_reader(folder / "onboard.mp4")]   # (its length is unknown: inf)
        assert len(frames) == len(drawn) == 21
        for got, want in zip(frames, drawn):
            assert got.shape[:2] == (h + h % 2, w + w % 2)         # an odd size padded to even
            got = np.asarray(got, int)
            assert np.abs(got[:h, :w] - want).mean() < 4.0          # the codec's loss, grey levels
            if got.shape[:2] != (h, w):                            # the pad: the last row and column again
                assert np.abs(got[h, :w] - want[-1]).mean() < 8.0
                assert np.abs(got[:h, w] - want[:, -1]).mean() < 8.0


def test_ground_truth_flight_keeps_the_car_centred_at_the_standoff(short_flight):
    _, res = short_flight
    log = res.log
    # the estimated box is the renderer's box, every frame
    assert np.array_equal(log["box_estimate"], log["box_truth"])
    assert res.summary["tracked_fraction"] == 1.0
    box = log["box_truth"]
    u = box[:, 0] + box[:, 2] / 2
    v = box[:, 1] + box[:, 3] / 2
    assert np.max(np.abs(u - 80)) < 8            # px of a 160 px wide image
    # vertically the eye-in-hand camera pitches with the drone (5-10 deg while it
    # accelerates behind the car): the box moves, but never reaches the image border
    assert np.all(box[:, 1] > 0) and np.all(box[:, 1] + box[:, 3] < 120)
    assert np.mean(np.abs(v - 60)) < 20
    S, car = log["drone_state"], log["car_position"]
    dist = np.hypot(car[:, 0] - S[:, 0], car[:, 1] - S[:, 1])
    # 15 +- 3 m: within it the car's image area stays inside the selector's mass limits
    # (chapter 09); the drone trails ~2 m while the car accelerates
    assert np.all(np.abs(dist - 15.0) < 3.0)
    assert res.summary["max_tilt_deg"] < 15.5


def test_rerun_replaces_the_folder_and_same_seed_gives_the_same_log(tmp_path):
    cfg = FlightConfig(duration=1.5, **SMALL)
    out = tmp_path / "f"
    out.mkdir()
    write_marker(out, "fly")                            # an earlier flight's folder: replaced whole
    (out / "stale.txt").write_text("old")
    a = write_flight(cfg, out, video=False, replay=False, plot=False)
    assert not (out / "stale.txt").exists()
    b = fly(cfg)
    for key in a.log:
        if key == "timings":
            continue
        x, y = a.log[key], b.log[key]
        if x.dtype.kind in "fc":
            assert np.array_equal(x, y, equal_nan=True), key
        else:
            assert np.array_equal(x, y), key


class _Broken:
    """A controller block that flies normally, then asks for a hard roll (as a failed
    attitude loop would): the drone flips."""

    def __init__(self, inner, after_s=0.5):
        self.inner, self.after, self.t = inner, after_s, 0.0
        self.params, self.last = inner.params, None

    def reset(self):
        self.inner.reset()
        self.t = 0.0

    def update(self, s, ref, dt):
        w = self.inner.update(s, ref, dt)
        self.last = self.inner.last
        self.t += dt
        if self.t > self.after:
            w = [w[0], w[1] * 0.5, w[2], w[3] * 1.4]     # rotor 4 (left) up, 2 (right) down
        return w


def test_divergence_is_reported_as_unstable_with_its_time():
    from matfly_core.flight_control.controller import FlightController
    cfg = FlightConfig(duration=3.0, **SMALL)
    res = fly(cfg, Blocks(controller=_Broken(FlightController(gains=cfg.flight_gains))))
    s = res.summary
    assert s["status"] == "unstable"
    assert 0.5 < s["ended_at_s"] < 1.5
    assert "tilt" in s["message"]
    assert np.all(np.isfinite(res.log["drone_state"]))
    assert res.log["t"][-1] == pytest.approx(s["ended_at_s"])


class _Blind(GroundTruthVision):
    def observe(self, frame, target_id):
        return Observation(None, "none", "blind")


def test_no_box_ends_the_flight_as_lost_target():
    cfg = FlightConfig(duration=4.0, lost_timeout_s=1.0, **SMALL)
    res = fly(cfg, Blocks(vision=_Blind()))
    assert res.summary["status"] == "lost_target"
    assert res.summary["ended_at_s"] == pytest.approx(1.0)   # 21 frames (1.05 s) without a box
    assert res.summary["tracked_fraction"] == 0.0


@pytest.mark.parametrize("kw, match", [
    (dict(scenario="nope"), "unknown scenario"),
    (dict(duration=0.0), "duration"),
    (dict(duration=-3.0), "duration"),
    (dict(vision="magic"), "vision"),
    (dict(control_dt=0.003), "whole number"),
])
def test_bad_config_raises(kw, match):
    with pytest.raises(ValueError, match=match):
        FlightConfig(**kw)


def test_gains_with_nan_raise_before_flying():
    with pytest.raises(ValueError, match="finite"):
        FlightConfig(reference_gains=ReferenceGains(kp_x=math.nan))


def test_detector_file_that_is_not_a_cascade(tmp_path):
    bad = tmp_path / "not_a_cascade.xml"
    bad.write_text("<opencv_storage><hello>1</hello></opencv_storage>")
    with pytest.raises(ValueError, match="not an OpenCV cascade"):
        load_cascade_detector(bad)
    with pytest.raises(ValueError, match="does not exist"):
        load_cascade_detector(tmp_path / "missing.xml")
    out = tmp_path / "never"
    with pytest.raises(ValueError):
        write_flight(FlightConfig(vision="cascade", detector=str(bad), duration=1.0, **SMALL), out)
    assert not out.exists()


def test_cli_bad_input_exit_code(capsys, tmp_path):
    from matfly_core.cli import main
    assert main(["fly", "--scenario", "nope", "--out", str(tmp_path / "x")]) == 2
    assert "unknown scenario" in capsys.readouterr().err
    assert main(["fly", "--duration", "0", "--out", str(tmp_path / "x")]) == 2


@pytest.mark.skipif(not DEFAULT_CASCADE.is_file(), reason="shipped cascade not built")
def test_cascade_vision_short_flight_finds_and_tracks_the_car():
    res = fly(FlightConfig(vision="cascade", duration=3.0))
    s = res.summary
    assert s["status"] == "ok"
    assert res.log["source"][0] == "detector"
    assert s["iou_ok_fraction"] >= 0.95
    assert s["selector"]["tracker"] > 0


@pytest.mark.browser
def test_replay_html_opens_in_headless_chromium(short_flight, tmp_path):
    from matfly_core.rendering.viewer import browser_screenshot, find_chromium
    if find_chromium() is None:
        reason = "headless Chromium not found; replay browser test skipped"
        if os.environ.get("MATFLY_REQUIRE_BROWSER", "") == "1":
            pytest.fail(reason + " but MATFLY_REQUIRE_BROWSER=1")
        pytest.skip(reason)
    out, _ = short_flight
    png = browser_screenshot(out / "replay.html", tmp_path / "replay.png", width=640, height=480,
                             budget_ms=4000)
    import imageio.v3 as iio
    img = iio.imread(png)[..., :3].astype(int)
    # not blank: many distinct colours, and the sky/ground split of the scene
    assert len(np.unique(img.reshape(-1, 3) // 8, axis=0)) > 50
    assert img.std() > 10


def test_drag_vehicle_matches_the_analytic_quadratic_drag_decay():
    """Hovering rotors, horizontal speed v0: with quadratic drag only, dv/dt = -k v^2 gives
    v(t) = v0 / (1 + k v0 t) (analytic), k = rho C_d A / (2 m)."""
    from matfly_core.vehicle.drone import DragQuadrotor, Quadrotor
    q = Quadrotor()
    veh = DragQuadrotor(q, cda=0.01)
    s = [0.0, 0.0, 10.0, 20.0, 0.0, 0.0] + [0.0] * 6
    w = q.hover_rotor_speeds().tolist()
    h, n = 1e-3, 2000
    for _ in range(n):
        s = veh.step(s, w, h)
    k = 0.5 * 1.2 * 0.01 / q.params.m
    assert s[3] == pytest.approx(20.0 / (1 + k * 20.0 * n * h), rel=2e-3)
    with pytest.raises(ValueError):
        FlightConfig(air_drag_cda=-1.0)


def test_speed_change_configuration():
    cfg = FlightConfig.for_scenario("speed_change")
    assert cfg.flight_gains.max_tilt_deg == 85.0 and cfg.unstable_tilt_deg == 25.0
    assert cfg.air_drag_cda > 0
    assert FlightConfig.for_scenario("object_tracking") == FlightConfig()


def test_fly_command_flies_the_papers_vision_by_default():
    from matfly_core.cli import build_parser
    from matfly_core.loop.flight_cli import config_from_args
    parser = build_parser()
    assert config_from_args(parser.parse_args(["fly"])).vision == "cascade"
    assert config_from_args(parser.parse_args(["fly", "--vision", "ground_truth"])).vision == "ground_truth"


def test_writing_a_flight_leaves_the_plotting_backend_alone(tmp_path):
    """A notebook's inline plots must keep working after write_flight (it plots without pyplot)."""
    import matplotlib
    before = matplotlib.get_backend()
    matplotlib.use("svg")                     # stands in for the notebook's inline backend
    try:
        write_flight(FlightConfig(duration=0.5, **SMALL), tmp_path / "f", video=False, replay=False)
        assert matplotlib.get_backend() == "svg"
        assert (tmp_path / "f" / "trajectory.png").read_bytes()[:4] == b"\x89PNG"
    finally:
        matplotlib.use(before)


# ----------------------------------------------------------------------------- any car
@pytest.mark.parametrize("kw", [dict(car_color=(240, 240, 238)), dict(car_color=(22, 22, 24)),
                                dict(car_color=(235, 200, 20)),
                                dict(effects=Effects(noise_sigma=6, blur_sigma=1)),
                                dict(car_model="coupe.glb")], ids=["white", "black", "yellow", "noisy", "coupe"])
def test_cascade_vision_follows_any_car(kw):
    """4 s of the object-tracking flight with the default detector and CAMShift: the box is
    there in every frame and on the car (IoU >= 0.3 with the renderer's box)."""
    s = fly(FlightConfig(vision="cascade", duration=4.0, **kw)).summary
    assert s["status"] == "ok" and s["tracked_fraction"] >= 0.98 and s["iou_ok_fraction"] >= 0.9, s["selector"]


def test_the_car_and_the_camera_are_what_the_config_says():
    """The renderer's frame (the reference) shows the configured paint; the effects change
    the image but not the ids; a model file replaces the sedan at the sedan's length."""
    from matfly_core.loop.sim import default_blocks
    b = default_blocks(FlightConfig(car_color=(240, 240, 238), effects=Effects(noise_sigma=6), duration=1.0))
    w = b.scenario.world_at(0.0)
    assert (240, 240, 238) in {tuple(int(v) for v in c) for c in w.object("car").colors}
    cam = b.mount.place(b.camera, np.array([[1, 0, 0, -15.0], [0, 1, 0, 0], [0, 0, 1, 4.0], [0, 0, 0, 1]]))
    noisy, again = b.renderer.render(w, cam), b.renderer.render(w, cam)
    assert not np.array_equal(noisy.rgb, again.rgb) and np.array_equal(noisy.ids, again.ids)   # fresh noise
    m = default_blocks(FlightConfig(car_model="coupe.glb", duration=1.0)).scenario.world_at(0.0)
    v = m.world_vertices("car")
    assert abs(np.ptp(v[:, 0]) - 4.70) < 0.05


def test_fly_car_and_effects_options(tmp_path, capsys):
    from matfly_core.cli import main
    out = tmp_path / "white"
    assert main(["fly", "--car-color", "white", "--effects", "noise=6,blur=1", "--duration", "1",
                 "--no-video", "--no-replay", "--quiet", "--out", str(out)]) == 0
    cfg = json.loads((out / "summary.json").read_text())["config"]
    assert cfg["car_color"] == [240, 240, 238] and cfg["effects"]["noise_sigma"] == 6.0
    for bad, msg in ((["--car-color", "300,0,0"], "car colour"), (["--car-color", "mauve"], "car colour"),
                     (["--car-model", str(tmp_path / "none.glb")], "does not exist"),
                     (["--effects", "fog=1"], "effect"), (["--effects", "noise=x"], "not a number")):
        assert main(["fly", *bad, "--duration", "1", "--out", str(tmp_path / "bad")]) == 2
        assert msg in capsys.readouterr().err
    assert not (tmp_path / "bad").exists()
