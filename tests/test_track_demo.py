"""track_demo: the chapter's following camera, crossing car, stand-in detector and runs.

References used:
- the first-order lag against its closed-form step response ``1 - exp(-t / tau)``;
- the following camera against the pinhole projection of the car (``Camera.project``)
  and the sign convention of ``distance_vector`` (car left of the centre -> e_u > 0);
- the crossing car against the renderer's visible fraction (it must hide part of the
  followed car only while it is in front of it);
- the selector run against :class:`matfly_core.vision.track.TargetSelector` driven by hand, and
  the criterion signals against the selector's own re-detection reasons.
"""
from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from matfly_core.rendering.camera import Camera
from matfly_core.vision.track import (CamShiftTracker, SelectorCriteria, TargetSelector,
                               distance_vector, iou)
from matfly_core.teaching.track_demo import (Crossing, FollowCamera, Run, TruthDetector, _lagged,
                                    criterion_signals, crossing_pose, follow_cameras,
                                    render_sequence, run_selector, run_tracker)


def straight_then_step(lateral=3.0, speed=10.0, t_step=1.0, duration=6.0, dt=0.01):
    """A fake trajectory: along +X at ``speed``, jumping sideways by ``lateral`` m at t_step."""
    t = np.arange(0.0, duration + dt / 2, dt)
    x = speed * t
    y = np.where(t >= t_step, lateral, 0.0)
    yaw = np.zeros_like(t)

    def pose(tt):
        T = np.eye(4)
        T[0, 3], T[1, 3] = np.interp(tt, t, x), np.interp(tt, t, y)
        return T
    return SimpleNamespace(t=t, x=x, y=y, yaw=yaw, speed=np.full_like(t, speed), pose=pose)


def test_lag_matches_the_first_order_step_response():
    t = np.arange(0, 5, 0.01)
    y = np.ones_like(t)
    y[0] = 0.0                                     # a unit step just after t = 0
    out = _lagged(t, y, 0.8)
    np.testing.assert_allclose(out[1:], 1 - np.exp(-(t[1:] - t[1]) / 0.8), atol=1e-12)
    np.testing.assert_array_equal(_lagged(t, y, 0.0), y)


def test_follow_camera_centres_the_car_then_lags_behind_a_side_step():
    traj = straight_then_step()
    cam = Camera(320, 240)
    cams = follow_cameras(traj, [0.5, 1.2, 5.5], cam, FollowCamera(lag_s=0.8))
    for c, tt in zip(cams, [0.5, 1.2, 5.5]):
        assert np.isclose(c.position[0], traj.x[0] + 10 * tt - 15.0) and np.isclose(c.position[2], 4.0)
    centre = lambda c, tt: c.project(np.array([[10 * tt, np.interp(tt, traj.t, traj.y), 0.7]]))[0][0]
    u0, v0 = centre(cams[0], 0.5)                  # straight behind: at the image centre
    assert abs(u0 - 160) < 1e-6 and abs(v0 - 120) < 1e-6
    u1, _ = centre(cams[1], 1.2)                   # 0.2 s after a 3 m step to the left
    e_u = distance_vector((u1 - 5, v0 - 5, 10, 10), (320, 240))[0]
    assert e_u > 20                                # the car is left of the centre: e_u > 0
    u2, _ = centre(cams[2], 5.5)                   # 4.5 s later the camera has caught up
    assert abs(u2 - 160) < 0.05 * abs(u1 - 160)


def test_crossing_pose_crosses_the_followed_cars_line_at_t_cross():
    traj = straight_then_step(lateral=0.0)
    c = Crossing(gap_m=5.0, t_cross=2.0, lateral_speed=2.5)
    for tt in (1.0, 2.0, 3.0):
        T = crossing_pose(traj, tt, c)
        assert np.isclose(T[0, 3], 10 * tt - 5.0)
        assert np.isclose(T[1, 3], 2.5 * (2.0 - tt))
        assert np.isclose(math.atan2(T[1, 0], T[0, 0]), math.atan2(-2.5, 10.0))


def test_truth_detector():
    d = TruthDetector(min_visible=0.3)
    d.show((1, 2, 3, 4), 0.5)
    assert d.detect(None) == [(1, 2, 3, 4)]
    d.show((1, 2, 3, 4), 0.2)
    assert d.detect(None) == []
    d.show(None, 1.0)
    assert d.detect(None) == [] and d.calls == 3


@pytest.mark.parametrize("bad", [dict(back_m=0.0), dict(up_m=-1.0), dict(lag_s=-0.1),
                                 dict(look_height_m=float("nan"))])
def test_bad_follow_camera(bad):
    with pytest.raises(ValueError, match=next(iter(bad))):
        FollowCamera(**bad)


def test_bad_inputs():
    with pytest.raises(ValueError, match="gap_m"):
        Crossing(gap_m=0.0)
    with pytest.raises(ValueError, match="min_visible"):
        TruthDetector(1.5)
    with pytest.raises(ValueError, match="times"):
        follow_cameras(straight_then_step(), [], Camera(320, 240))
    run = Run(np.zeros((1, 4)), np.zeros(1), np.zeros(1), ["tracker"], [""], [frozenset()])
    with pytest.raises(ValueError, match="selector run"):
        criterion_signals(run, (240, 320))


@pytest.fixture(scope="module")
def crossing_sequence():
    """The followed blue car on a straight road and a red car crossing in front of it,
    rendered at 320 x 240."""
    pytest.importorskip("matfly_core.rendering.render")
    from matfly_core.scenario.scene import default_world
    traj = straight_then_step(lateral=0.0, duration=8.0)
    world = default_world(seed=0)
    times = np.arange(1.0, 3.0, 0.05)
    seq = render_sequence(world, traj, times, Camera(320, 240),
                          crossing=Crossing(t_cross=2.0, lateral_speed=2.5))
    return seq


def test_crossing_car_hides_part_of_the_followed_car(crossing_sequence):
    seq = crossing_sequence
    assert len(seq) == 40 and seq.other_id is not None
    assert all(b is not None for b in seq.truth)
    k_min = int(np.argmin(seq.visible))
    assert 0.3 < seq.visible[k_min] < 0.9                     # partly hidden, never gone
    assert abs(seq.times[k_min] - 2.0) < 0.3                  # around t_cross
    assert seq.visible[0] > 0.99 and seq.visible[-1] > 0.99   # nothing in front at the ends
    assert seq.other_pixels.shape == (40,) and seq.other_pixels[k_min] > 0


def test_run_selector_matches_the_selector_driven_by_hand(crossing_sequence):
    seq = crossing_sequence
    strict = SelectorCriteria(min_mass_fraction=0.8, max_mass_ratio=1.3)
    run = run_selector(seq, criteria=strict)
    det = TruthDetector(0.2)
    sel = TargetSelector(det, CamShiftTracker(), strict)
    for k, img in enumerate(seq.rgb):
        det.show(seq.truth[k], seq.visible[k])
        s = sel.step(img)
        assert s.source == run.source[k] and s.reason == run.reason[k]
        if s.box is not None:
            assert tuple(run.boxes[k].astype(int)) == s.box
            assert run.iou[k] == pytest.approx(iou(s.box, seq.truth[k]))
    assert run.source[0] == "detector" and run.count("detector") >= 2   # re-detected
    assert run.detector_calls == det.calls
    # the signals explain every decision: a re-detection frame fails a criterion, a
    # tracker frame passes them all
    sig = criterion_signals(run, seq.rgb[0].shape)
    for k in range(1, len(seq)):
        fails = {
            "low_mass": sig["mass_ratio"][k] < 0.8, "high_mass": sig["mass_ratio"][k] > 1.3,
            "area_jump": not (1 / 1.5 <= sig["area_ratio"][k] <= 1.5),
            "aspect_jump": not (1 / 1.5 <= sig["aspect_ratio"][k] <= 1.5),
            "border": sig["border_px"][k] <= 0, "collapsed": sig["short_side_px"][k] < 6}
        fired = {f for f, v in fails.items() if v}
        if run.source[k] == "tracker":
            assert not fired, (k, fired)
        else:
            assert fired == set(run.flags[k]) - {"no_mass"}, (k, fired, run.flags[k])


def test_run_tracker_backends_agree_and_never_redetect(crossing_sequence):
    seq = crossing_sequence
    a, b = run_tracker(seq, backend="cv2"), run_tracker(seq, backend="numpy")
    np.testing.assert_array_equal(a.boxes, b.boxes)
    assert a.count("tracker") == len(seq) and a.detector_calls == 0
    assert a.iou.min() > 0.4


def test_head_keeps_the_first_frames_of_every_field(crossing_sequence):
    seq = crossing_sequence
    short = seq.head(3)
    assert len(short) == 3 and short.times.tolist() == seq.times[:3].tolist()
    assert short.truth == seq.truth[:3] and short.rgb[2] is seq.rgb[2] and len(short.cameras) == 3
    assert short.other_id == seq.other_id and list(short.other_pixels) == list(seq.other_pixels[:3])
    assert len(seq.head(10 ** 6)) == len(seq)
    with pytest.raises(ValueError, match="head"):
        seq.head(0)
