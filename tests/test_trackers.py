"""trackers: the tracker blocks by name, the Kalman filter, tracking by detection, the selector's rule.

References used:
- the book's Kalman filter against ``cv2.KalmanFilter`` built with the same matrices, on
  the same measurements (predict and correct, every step);
- each OpenCV wrapper against the same OpenCV tracker driven directly on the same frames;
- every tracker by name on a synthetic sequence whose true box is known (a white car on a
  grey road with white lane lines, through sensor noise): IoU with the truth;
- tracking by detection with a scripted detector (known misses, a second car): the box
  coasts at the constant velocity it had, the confidence falls as documented;
- the selector's rule on scripted tracker results, one criterion at a time.
"""
from __future__ import annotations

import math

import cv2
import numpy as np
import pytest

from matfly_core.vision.track import SelectorCriteria, TargetSelector, TrackResult, iou
from matfly_core.vision.trackers import TRACKERS, check_tracker_name, make_tracker, tracker_names
from matfly_core.vision.trackers.by_detection import DetectionTracker, associate
from matfly_core.vision.trackers.colour_camshift import JointCamShiftTracker
from matfly_core.vision.trackers.kalman import BoxKalman, cv2_kalman
from matfly_core.vision.trackers.opencv_trackers import OPENCV_TRACKERS, OpenCVTracker

H, W = 240, 320
ROAD, LANE, WHITE, GLASS = (110, 110, 112), (235, 235, 235), (240, 240, 240), (40, 45, 60)


def road_frame(box, rng, noise=6.0):
    """A grey road with two white lane lines and a white car (body, dark rear window) at
    ``box``; Gaussian sensor noise of ``noise`` grey levels."""
    img = np.empty((H, W, 3), np.float32)
    img[:] = (150, 170, 200)                                 # sky
    img[60:] = ROAD
    for x0 in (60, 250):
        img[60:, x0:x0 + 5] = LANE
    x, y, w, h = box
    img[y:y + h, x:x + w] = WHITE
    img[y + 3:y + h // 3, x + 5:x + w - 5] = GLASS
    img[y + h - 5:y + h, x + 2:x + 10] = (20, 20, 20)        # tyres
    img[y + h - 5:y + h, x + w - 10:x + w - 2] = (20, 20, 20)
    img += rng.normal(0, noise, img.shape)
    return np.clip(img, 0, 255).astype(np.uint8)


def sequence(n=40, seed=0):
    """Frames and true boxes of a car moving right by 2 px and down by 1 px per frame."""
    rng = np.random.default_rng(seed)
    boxes = [(100 + 2 * k, 100 + k, 48, 40) for k in range(n)]
    return [road_frame(b, rng) for b in boxes], boxes


class TruthDetector:
    """Returns the true box of frame ``k`` (set by the test before each frame) except on
    the frames listed in ``miss``; ``calls`` counts its runs."""

    def __init__(self, boxes, miss=()):
        self.boxes, self.miss, self.k, self.calls = boxes, set(miss), 0, 0

    def detect(self, image):
        self.calls += 1
        return [] if self.k in self.miss else [self.boxes[min(self.k, len(self.boxes) - 1)]]


# ----------------------------------------------------------------------------- names
def test_names_cover_the_trackers_asked_for():
    for name in ("camshift", "camshift_hsv", "csrt", "kcf", "mil", "mosse", "medianflow", "detection"):
        assert name in tracker_names()
    with pytest.raises(ValueError, match="unknown tracker 'nope'; allowed: camshift"):
        check_tracker_name("nope")


def _track_ious(name, frames, boxes):
    det = TruthDetector(boxes)
    tr = make_tracker(name, det)
    first = tr.init(frames[0], boxes[0])
    assert 0.0 <= first.confidence <= 1.0
    ious = []
    for k, (img, b) in enumerate(zip(frames[1:], boxes[1:]), start=1):
        det.k = k
        r = tr.update(img)
        assert 0.0 <= r.confidence <= 1.0
        ious.append(iou(r.box, b))
    return ious


@pytest.mark.parametrize("name", list(TRACKERS))
def test_every_tracker_holds_a_white_car_through_noise(name):
    frames, boxes = sequence()
    # the paper's hue CAMShift has only the brightness bins for a white car, which it
    # shares with the lane lines: it is held to a lower bar than the others
    floor = 0.3 if name == "camshift" else 0.5
    if name == "mil":
        # MIL draws its training patches at random (not repeatable from run to run, not even
        # with OpenCV's generator seeded and one thread): a run holds when no more than one
        # frame in ten slips and the track is not lost; three runs of five must hold. Measured:
        # from OpenCV's generator seeded 0..199 (one thread), 7 of 200 runs did not hold; the
        # generator is seeded before each run so that what earlier tests drew from it (GrabCut
        # seeds it) does not choose the runs' start (two runs of three failed so in a CI run)
        runs = []
        for seed in range(1, 6):
            cv2.setRNGSeed(seed)
            runs.append(_track_ious(name, frames, boxes))
        held = [np.mean(np.array(r) > floor) >= 0.9 and r[-1] > floor for r in runs]
        assert sum(held) >= 3, (name, runs)
    else:
        ious = _track_ious(name, frames, boxes)
        assert min(ious) > floor, (name, min(ious))


# ----------------------------------------------------------------------------- OpenCV
@pytest.mark.parametrize("kind", [k for k in OPENCV_TRACKERS if k != "mil"])
def test_wrapper_gives_opencvs_own_boxes(kind):
    # MIL samples its training patches on several threads: two instances on the same frames
    # do not give the same boxes, so its hold is checked on the truth only (above)
    frames, boxes = sequence(20)
    mine = OpenCVTracker(kind)
    mine.init(frames[0], boxes[0])
    got = [mine.update(img).box for img in frames[1:]]
    theirs = OPENCV_TRACKERS[kind][1]()
    b0 = boxes[0] if kind not in ("mosse", "medianflow") else tuple(float(v) for v in boxes[0])
    theirs.init(cv2.cvtColor(frames[0], cv2.COLOR_RGB2BGR), b0)
    for img, r in zip(frames[1:], got):
        ok, bb = theirs.update(cv2.cvtColor(img, cv2.COLOR_RGB2BGR))
        assert ok
        x0, y0 = round(bb[0]), round(bb[1])
        assert r == (x0, y0, round(bb[0] + bb[2]) - x0, round(bb[1] + bb[3]) - y0)


def test_wrapper_confidence_falls_off_the_car():
    frames, boxes = sequence(2)
    tr = OpenCVTracker("kcf")
    tr.init(frames[0], boxes[0])
    on = tr.update(frames[1]).confidence
    # the same tracker's template compared with a patch of plain road
    from matfly_core.vision.trackers.opencv_trackers import grey_patch, patch_similarity
    grey = cv2.cvtColor(frames[1], cv2.COLOR_RGB2GRAY)
    off = patch_similarity(tr.template, grey_patch(grey, (150, 180, 48, 40), tr.template_px))
    assert on > 0.8 and off < tr.confidence_floor


# ----------------------------------------------------------------------------- Kalman
def test_kalman_matches_opencv():
    rng = np.random.default_rng(3)
    mine = BoxKalman((100, 80, 40, 30), accel_px=0.7, measure_px=2.5)
    cv = cv2_kalman((100, 80, 40, 30), accel_px=0.7, measure_px=2.5)
    for k in range(30):
        a = mine.predict()
        b = cv.predict().ravel()
        np.testing.assert_allclose(a, b, rtol=1e-9, atol=1e-9)
        if k % 4 != 3:                                     # some frames without a measurement
            z = (100 + 2 * k + rng.normal(0, 2), 80 + k + rng.normal(0, 2), 40 + rng.normal(0, 1), 30)
            a = mine.correct(z)
            cz = np.array([z[0] + z[2] / 2, z[1] + z[3] / 2, z[2], z[3]], float).reshape(4, 1)
            b = cv.correct(cz).ravel()
            np.testing.assert_allclose(a, b, rtol=1e-9, atol=1e-9)
            np.testing.assert_allclose(mine.P, cv.errorCovPost, rtol=1e-9, atol=1e-9)


def test_kalman_learns_a_constant_velocity():
    kf = BoxKalman((0, 0, 20, 20), measure_px=0.5)
    for k in range(1, 40):
        kf.predict()
        kf.correct((3 * k, -k, 20, 20))
    assert kf.x[4] == pytest.approx(3.0, abs=0.05) and kf.x[5] == pytest.approx(-1.0, abs=0.05)


# ----------------------------------------------------------------------------- by detection
def test_detection_tracker_coasts_and_its_confidence_falls():
    boxes = [(50 + 3 * k, 60, 40, 30) for k in range(40)]
    img = np.zeros((H, W, 3), np.uint8)
    det = TruthDetector(boxes, miss=range(20, 40))
    tr = DetectionTracker(det, max_coast=4)
    tr.init(img, boxes[0])
    for k in range(1, 20):
        det.k = k
        r = tr.update(img)
    assert r.confidence == 1.0 and iou(r.box, boxes[19]) > 0.8
    confs = []
    for k in range(20, 25):
        det.k = k
        r = tr.update(img)
        confs.append(r.confidence)
        assert "coasting" in r.flags
        assert abs(r.box[0] - boxes[k][0]) <= 2             # kept the car's 3 px per frame
    assert confs == pytest.approx([0.8, 0.6, 0.4, 0.2, 0.0])


def test_association_takes_the_overlapping_detection_and_gates_far_ones():
    pred = (100, 100, 40, 30)
    assert associate(pred, [(250, 100, 40, 30), (104, 101, 40, 30)], 0.2)[0] == (104, 101, 40, 30)
    assert associate(pred, [(250, 100, 40, 30)], 0.2)[0] is None


# ----------------------------------------------------------------------------- the rule
def _res(box, conf=1.0, mass=0.0):
    x, y, w, h = box
    return TrackResult(box=box, rotated_rect=((x + w / 2, y + h / 2), (w, h), 0.0), mass=mass, confidence=conf)


def test_rule_low_confidence_shrunk_and_drift():
    c = SelectorCriteria(min_mass_fraction=0.0, min_area_fraction=0.4)
    prev, shape = (100, 100, 40, 30), (H, W)
    assert c.check(_res(prev), prev, 0.0, shape, 1200.0, 0.3) == {}
    assert set(c.check(_res(prev, conf=0.2), prev, 0.0, shape, 1200.0, 0.3)) == {"low_confidence"}
    assert set(c.check(_res((100, 100, 20, 20)), (100, 100, 22, 22), 0.0, shape, 1200.0)) == {"shrunk"}
    assert set(c.check(_res(prev), prev, 0.0, shape, 1200.0, detection=(135, 100, 40, 30))) == {"drift"}
    assert set(c.check(_res(prev), prev, 0.0, shape, 1200.0, detection=(95, 95, 50, 40))) == {"drift"}
    assert c.check(_res(prev), prev, 0.0, shape, 1200.0, detection=(102, 101, 40, 30)) == {}
    # the paper's criteria have none of these: the same results pass
    assert SelectorCriteria().check(_res((100, 100, 20, 20)), (100, 100, 22, 22), 0.0, shape, 1200.0) == {}


def test_selector_verifies_and_redetects_a_drifting_tracker():
    class Stuck:
        confidence_floor = 0.0

        def init(self, image, box):
            self.box = tuple(box)
            return _res(self.box)

        def update(self, image):
            return _res(self.box)                  # never moves

    boxes = [(50 + 4 * k, 60, 40, 30) for k in range(30)]
    det = TruthDetector(boxes)
    sel = TargetSelector(det, tracker=Stuck(),
                         criteria=SelectorCriteria(min_mass_fraction=0.0, verify_every=5))
    img = np.zeros((H, W, 3), np.uint8)
    sources = []
    for k in range(12):
        det.k = k
        sources.append(sel.step(img).source)
    # the detector runs on the first frame and on every 5th tracked frame; the stuck box has
    # slid 20 px off the 40 px car at frame 5 (IoU 0.33 >= 0.3: kept) and 40 px at frame 10
    # (IoU 0: drift, the tracker starts again on that detection)
    assert sources == ["detector"] + ["tracker"] * 9 + ["detector", "tracker"]
    assert det.calls == 3


def test_flight_config_and_sweep_key():
    from matfly_core.loop.sim import FlightConfig
    from matfly_core.sweep.grid import Grid
    assert FlightConfig(tracker="kcf").tracker == "kcf"
    with pytest.raises(ValueError, match="unknown tracker 'nope'"):
        FlightConfig(tracker="nope")
    runs = Grid.parse("tracker=camshift,camshift_hsv seed=10").runs()
    assert sorted(r.config.tracker for r in runs) == ["camshift", "camshift_hsv"]


def test_cli_refuses_an_unknown_tracker(capsys):
    from matfly_core.cli import main
    assert main(["fly", "--tracker", "nope"]) == 2      # one line, exit 2 (the CLI's rule)
    err = capsys.readouterr().err.strip().splitlines()[-1]
    assert "--tracker" in err and "'nope'" in err and "camshift" in err


# ----------------------------------------------------------------------------- held, compare
def test_held_criterion_and_its_interval():
    from matfly_core.common.binomial import wilson_interval
    from matfly_core.sweep.holding import format_held, held, held_rates
    ok = {"status": "ok", "tracked_fraction": 1.0, "standoff_rms_m": 1.2, "tracker": "a"}
    assert held(ok)
    assert not held({**ok, "standoff_rms_m": 2.01}) and not held({**ok, "tracked_fraction": 0.97})
    assert not held({**ok, "status": "lost_target"}) and not held({**ok, "standoff_rms_m": float("nan")})
    rows = [ok] * 9 + [{**ok, "status": "unstable"}] + [{**ok, "status": "error"}]
    (rate,) = held_rates(rows, ["tracker"])
    assert (rate.k, rate.n) == (9, 10) and (rate.lo, rate.hi) == pytest.approx(wilson_interval(9, 10))
    assert "| a | 9/10 | 0.90 |" in format_held([rate])


def test_holding_command_refuses_a_missing_folder(tmp_path, capsys):
    from matfly_core.sweep.holding import main
    assert main([str(tmp_path / "nowhere")]) == 2
    assert "nowhere" in capsys.readouterr().err


def test_side_by_side_runs_record_every_frame():
    from types import SimpleNamespace
    from matfly_core.vision.trackers.compare import run_trackers, summary_rows
    frames, boxes = sequence(12)
    seq = SimpleNamespace(rgb=frames, truth=boxes, times=np.arange(12) * 0.05)
    runs = run_trackers(seq, ["camshift_hsv", "kcf"])
    for r in runs.values():
        assert r.boxes.shape == (12, 4) and r.iou[0] == pytest.approx(iou(r.boxes[0], boxes[0]))
        assert np.all(r.ms > 0)
    assert [row["tracker"] for row in summary_rows(runs)] == ["camshift_hsv", "kcf"]


# ----------------------------------------------------------------------------- in a window
def test_kalman_centre_update_matches_opencv():
    # the centre-only update against cv2.KalmanFilter(8, 2) built with the first two rows
    # of H and R: the same filter taking in only the box centre
    from matfly_core.vision.trackers.kalman import _matrices
    rng = np.random.default_rng(5)
    mine = BoxKalman((100, 80, 40, 30), accel_px=2.0, measure_px=4.0)
    F, Hm, Q, R = _matrices(1.0, 2.0, 4.0)
    cv = cv2.KalmanFilter(8, 2, 0, cv2.CV_64F)
    cv.transitionMatrix, cv.measurementMatrix, cv.processNoiseCov = F, Hm[:2].copy(), Q
    cv.measurementNoiseCov = R[:2, :2].copy()
    cv.statePost = mine.x.reshape(8, 1).copy()
    cv.errorCovPost = mine.P.copy()
    for k in range(20):
        np.testing.assert_allclose(mine.predict(), cv.predict().ravel(), rtol=1e-9, atol=1e-9)
        z = (100 + 3 * k + rng.normal(0, 2), 80 - k + rng.normal(0, 2), 40 + 5 * rng.normal(), 30)
        a = mine.correct_centre(z)
        b = cv.correct(np.array([[z[0] + z[2] / 2], [z[1] + z[3] / 2]], float)).ravel()
        np.testing.assert_allclose(a, b, rtol=1e-9, atol=1e-9)
    assert mine.x[2] == pytest.approx(40.0) and mine.x[3] == pytest.approx(30.0)   # size untouched


def test_window_tracker_moves_its_box_with_the_camera():
    from matfly_core.vision.trackers.window_detection import WindowDetectionTracker
    frames, boxes = sequence(3)
    tr = WindowDetectionTracker(TruthDetector(boxes))
    tr.init(frames[0], boxes[0])
    tr.camera_moved(np.array([[1.0, 0, 7], [0, 1.0, -30], [0, 0, 1]]))    # the view shifted 7 px right, 30 up
    assert tr.filter.box == pytest.approx((107, 70, 48, 40))


def test_window_tracker_keeps_only_detections_in_its_window():
    from matfly_core.vision.trackers.window_detection import WindowDetectionTracker
    frames, boxes = sequence(10)
    far = [(10, 200, 30, 25)]                    # another "car" far from the track, on every frame
    det = TruthDetector([[b] + far for b in boxes])
    det.detect = lambda image: det.boxes[det.k]
    tr = WindowDetectionTracker(det)
    tr.init(frames[0], boxes[0])
    for k in range(1, 10):
        det.k = k
        r = tr.update(frames[k])
        assert iou(r.box, boxes[k]) > 0.7 and r.confidence == 1.0


def test_selector_vision_tells_the_tracker_how_the_camera_turned():
    # the homography handed to the tracker maps a far point's pixel in the last frame to its
    # pixel in this one: checked against the camera's own projection of that point
    from types import SimpleNamespace
    from matfly_core.rendering.camera import Camera
    from matfly_core.vision import SelectorVision

    class Recorder:
        def __init__(self):
            self.seen = []

        def reset(self):
            pass

        def init(self, image, box):
            return TrackResult(tuple(box), ((0, 0), (1, 1), 0.0), 0.0)

        def update(self, image):
            return TrackResult((100, 100, 48, 40), ((0, 0), (1, 1), 0.0), 0.0)

        def camera_moved(self, H):
            self.seen.append(np.asarray(H))

    frames, boxes = sequence(2)
    rec = Recorder()
    vis = SelectorVision(TruthDetector(boxes), tracker=rec, criteria=SelectorCriteria(min_mass_fraction=0.0))
    vis.reset()
    cam1 = Camera(width=W, height=H).look_at((0, 0, 4), (15, 0, 0))
    cam2 = Camera(width=W, height=H).look_at((0, 0, 4), (15, 1.5, 1.0))      # turned left and up
    vis.observe(SimpleNamespace(rgb=frames[0], camera=cam1), 0)
    vis.observe(SimpleNamespace(rgb=frames[1], camera=cam2), 0)
    assert len(rec.seen) == 1
    p = np.array([[4000.0, 300.0, 500.0]])                       # far: the camera's travel does not count
    (u1, v1), (u2, v2) = cam1.project(p)[0][0], cam2.project(p)[0][0]
    q = rec.seen[0] @ np.array([u1, v1, 1.0])
    assert q[:2] / q[2] == pytest.approx((u2, v2), abs=1e-6)


def test_window_tracker_refines_on_a_smaller_crop_than_the_detector():
    # the tracker's GrabCut crop is capped at refine_max_side; the detector's own stays as shipped
    from matfly_core.detect.default import default_detector
    from matfly_core.vision.trackers.window_detection import WindowDetectionTracker
    det = default_detector()
    own = det.params.refine.max_side
    assert WindowDetectionTracker(det).refine.max_side == min(64, own)
    assert WindowDetectionTracker(det, refine_max_side=None).refine.max_side == own
    assert det.params.refine.max_side == own
    for bad in (8, 15.5, True, "64"):
        with pytest.raises(ValueError, match="refine_max_side"):
            WindowDetectionTracker(det, refine_max_side=bad)


def test_colour_signature_and_distance_against_their_definitions():
    # reference: a flat patch's HSV bin worked out by hand from OpenCV's HSV ranges, and the
    # Bhattacharyya distance of normalised histograms, sqrt(1 - sum sqrt(a b)), in numpy
    import colorsys

    from matfly_core.vision.trackers.appearance import SIGNATURE_BINS, colour_signature, signature_distance
    img = np.zeros((60, 80, 3), np.uint8)
    img[:, :40] = (200, 30, 30)
    img[:, 40:] = (235, 200, 20)
    sig = colour_signature(img, (0, 0, 40, 60))
    h, s, v = colorsys.rgb_to_hsv(*(np.array([200, 30, 30]) / 255.0))
    want = (int(h * 180 * SIGNATURE_BINS[0] / 180), int(s * 255 * SIGNATURE_BINS[1] / 256),
            int(v * 255 * SIGNATURE_BINS[2] / 256))
    assert sig.sum() == pytest.approx(1.0) and sig[want] == pytest.approx(1.0)
    yellow = colour_signature(img, (40, 0, 40, 60))
    assert signature_distance(sig, sig) == pytest.approx(0.0, abs=1e-6)
    assert signature_distance(sig, yellow) == pytest.approx(1.0, abs=1e-6)
    rng = np.random.default_rng(0)
    for _ in range(5):
        a, b = (colour_signature(rng.integers(0, 256, (30, 30, 3), dtype=np.uint8), (0, 0, 30, 30))
                for _ in range(2))
        assert signature_distance(a, b) == pytest.approx(np.sqrt(max(0.0, 1 - np.sqrt(a * b).sum())), abs=1e-5)
    assert colour_signature(img, (200, 0, 10, 10)) is None         # off the image
    with pytest.raises(ValueError, match="inner"):
        colour_signature(img, (0, 0, 10, 10), inner=0.0)


def test_window_tracker_refuses_a_detection_of_another_colour():
    # a red car tracked; on frames 5-9 the detector sees only a yellow car passing over the
    # red one's place: the colour gate keeps the track on the red car (it coasts), without it
    # the track jumps to the yellow one
    from matfly_core.vision.trackers.window_detection import WindowDetectionTracker
    rng = np.random.default_rng(1)
    red = [(100 + 2 * k, 100, 48, 40) for k in range(14)]
    yellow = [(b[0] + 14, b[1] + 8, 48, 40) for b in red]

    def frame(k, with_yellow):
        img = np.full((H, W, 3), ROAD, np.float32)
        x, y, w, h = red[k]
        img[y:y + h, x:x + w] = (200, 30, 30)
        if with_yellow:
            x, y, w, h = yellow[k]
            img[y:y + h, x:x + w] = (235, 200, 20)
        return np.clip(img + rng.normal(0, 6, img.shape), 0, 255).astype(np.uint8)

    frames = [frame(k, 5 <= k < 10) for k in range(14)]
    seen = [[yellow[k]] if 5 <= k < 10 else [red[k]] for k in range(14)]
    for gate, follows in ((0.35, red), (None, yellow)):
        det = TruthDetector(seen)
        det.detect = lambda image, d=det: d.boxes[d.k]
        tr = WindowDetectionTracker(det, colour_gate=gate)
        tr.init(frames[0], red[0])
        for k in range(1, 10):
            det.k = k
            r = tr.update(frames[k])
        assert iou(r.box, follows[9]) > 0.5, gate
    with pytest.raises(ValueError, match="colour_gate"):
        WindowDetectionTracker(det, colour_gate=1.5)


def test_window_tracker_kept_between_flights_starts_like_a_new_one():
    # reference: a fresh tracker on the same frames (a sweep's worker keeps its vision block,
    # the tracker in it, and resets it between flights)
    from matfly_core.vision.trackers.window_detection import WindowDetectionTracker
    rng = np.random.default_rng(2)

    def frames_of(colour, n=8):
        boxes = [(90 + 3 * k, 100, 48, 40) for k in range(n)]
        out = []
        for x, y, w, h in boxes:
            img = np.full((H, W, 3), ROAD, np.float32)
            img[y:y + h, x:x + w] = colour
            out.append(np.clip(img + rng.normal(0, 6, img.shape), 0, 255).astype(np.uint8))
        return out, boxes

    first, first_boxes = frames_of((235, 200, 20))
    second, second_boxes = frames_of((22, 22, 24))

    def track(tr, frames, boxes):
        # the detector's boxes are a quarter larger than the car's, as a cascade's are: the
        # tracker's first detection sets the ratio of the two
        det = TruthDetector([(x - w // 8, y - h // 8, w + w // 4, h + h // 4) for x, y, w, h in boxes])
        tr.detector = det
        got = [tr.init(frames[0], boxes[0]).box]
        for k in range(1, len(frames)):
            det.k = k
            got.append(tr.update(frames[k]).box)
        return got, (tr.ratio, tr.ratio0)

    kept = WindowDetectionTracker(TruthDetector(first_boxes))
    track(kept, first, first_boxes)
    kept.reset()
    assert track(kept, second, second_boxes) == track(WindowDetectionTracker(TruthDetector(second_boxes)), second,
                                                      second_boxes)
