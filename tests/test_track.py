"""track: colour model, CAMShift, the vision target selector and the distance vector.

References used:
- the numpy CAMShift, mean shift, histogram and back-projection are compared with
  OpenCV (``cv2.CamShift``, ``cv2.meanShift``, ``cv2.calcHist`` + ``cv2.normalize``,
  ``cv2.calcBackProject``) on the same inputs;
- the CAMShift orientation and size are compared with the analytic covariance of a
  synthetic Gaussian blob;
- the selector is run on a synthetic sequence whose true visible box is known (a fake
  detector returns it), and on scripted tracker results for each criterion;
- the distance vector by hand (image centre minus box centre);
- on rendered frames (if the renderer and scene exist): the renderer's true box.
"""
from __future__ import annotations

import math

import cv2
import numpy as np
import pytest

from matfly_core.vision.track import (
    CamShiftParams, CamShiftTracker, EmptyHistogramError, HueHistogramParams,
    SelectorCriteria, Selection, TargetSelector, TrackResult, back_projection,
    back_projection_numpy, box_area, bradski_window_side, camshift, camshift_cv2,
    distance_vector, hue_histogram, hue_histogram_numpy, iou, largest_box, mean_shift,
)

BLUE = (30, 80, 200)     # hue ~ 111 (OpenCV units), S ~ 217
RED = (200, 40, 30)      # hue ~ 2
H_IMG, W_IMG = 240, 320


# ----------------------------------------------------------------------------------------
# synthetic images
# ----------------------------------------------------------------------------------------
def gaussian_prob(shape, center, sigmas, theta, noise=0.0, rng=None):
    """uint8 back-projection of a rotated Gaussian blob (major axis at ``theta``, rad)."""
    yy, xx = np.mgrid[0:shape[0], 0:shape[1]].astype(float)
    dx, dy = xx + 0.5 - center[0], yy + 0.5 - center[1]
    c, s = math.cos(theta), math.sin(theta)
    u, v = c * dx + s * dy, -s * dx + c * dy
    p = 255.0 * np.exp(-0.5 * ((u / sigmas[0]) ** 2 + (v / sigmas[1]) ** 2))
    if noise:
        p = p + rng.uniform(0, noise, shape)
    return np.clip(np.rint(p), 0, 255).astype(np.uint8)


def rect_prob(shape, center, half, theta, value=200):
    """uint8 back-projection of a filled rotated rectangle."""
    c, s = math.cos(theta), math.sin(theta)
    corners = np.array([[-half[0], -half[1]], [half[0], -half[1]], [half[0], half[1]],
                        [-half[0], half[1]]])
    pts = corners @ np.array([[c, s], [-s, c]]) + np.asarray(center)
    img = np.zeros(shape, np.uint8)
    cv2.fillPoly(img, [np.round(pts).astype(np.int32)], int(value))
    return img


def scene_image(blob_box, occluder_box=None, seed=0, shape=(H_IMG, W_IMG)):
    """RGB image: grey noisy background (low saturation), a blue blob with some shading,
    optionally a red occluder drawn on top. Returns (image, true visible blob box | None)."""
    rng = np.random.default_rng(seed)
    img = np.clip(rng.normal(120, 12, shape + (1,)), 0, 255).repeat(3, axis=2)
    img = img + rng.normal(0, 4, shape + (3,))           # weak colour noise: S stays low
    label = np.zeros(shape, np.int8)
    if blob_box is not None:
        x, y, w, h = blob_box
        shade = np.linspace(0.8, 1.1, w)[None, :, None]   # a little shading across the blob
        img[y:y + h, x:x + w] = np.asarray(BLUE, float) * shade
        label[y:y + h, x:x + w] = 1
    if occluder_box is not None:
        x, y, w, h = occluder_box
        img[y:y + h, x:x + w] = RED
        label[y:y + h, x:x + w] = 2
    img = np.clip(np.rint(img), 0, 255).astype(np.uint8)
    ys, xs = np.nonzero(label == 1)
    truth = None if len(xs) == 0 else (int(xs.min()), int(ys.min()),
                                       int(xs.max() - xs.min() + 1), int(ys.max() - ys.min() + 1))
    return img, truth


class TruthDetector:
    """Fake detector: returns the true visible box of the blue blob (what a perfect
    cascade would), and counts its calls."""

    def __init__(self):
        self.truth = None
        self.calls = 0

    def detect(self, image):
        self.calls += 1
        return [] if self.truth is None else [self.truth]


# ----------------------------------------------------------------------------------------
# colour model vs OpenCV
# ----------------------------------------------------------------------------------------
@pytest.mark.parametrize("model", ["box", "ratio"])
@pytest.mark.parametrize("bins", [1, 7, 16, 32, 180])
def test_histogram_and_backprojection_numpy_match_cv2(bins, model):
    rng = np.random.default_rng(bins)
    img = rng.integers(0, 256, (60, 80, 3), dtype=np.uint8)
    p = HueHistogramParams(bins=bins, s_min=40, v_min=20, v_max=240, model=model)
    box = (5, 7, 50, 40)
    h_cv, h_np = hue_histogram(img, box, p), hue_histogram_numpy(img, box, p)
    np.testing.assert_allclose(h_cv, h_np, atol=1e-3)
    # reference: OpenCV's own calcHist (+ normalize(NORM_MINMAX), as in the camshift demo)
    hsv_full = cv2.cvtColor(img, cv2.COLOR_RGB2HSV)
    mask_full = cv2.inRange(hsv_full, (0, 40, 20), (180, 255, 240))
    ref = cv2.calcHist([hsv_full[7:47, 5:55]], [0], mask_full[7:47, 5:55], [bins], [0, 180])
    if model == "box" and ref.max() > ref.min():
        ref = cv2.normalize(ref, None, 0, 255, cv2.NORM_MINMAX).reshape(-1)
        np.testing.assert_allclose(h_cv, ref, atol=1e-3)
    if model == "ratio":
        whole = cv2.calcHist([hsv_full], [0], mask_full, [bins], [0, 180])
        ratio = (ref / np.maximum(whole, 1)).reshape(-1)
        np.testing.assert_allclose(h_cv, 255 * ratio / ratio.max(), atol=1e-3)
    assert h_cv.max() == pytest.approx(255.0)
    bp_cv, bp_np = back_projection(img, h_cv, p), back_projection_numpy(img, h_cv, p)
    assert bp_cv.dtype == np.uint8 and bp_cv.shape == img.shape[:2]
    np.testing.assert_array_equal(bp_cv, bp_np)
    full = cv2.calcBackProject([hsv_full], [0], h_cv, [0, 180], 1)
    full[mask_full == 0] = 0
    np.testing.assert_array_equal(bp_cv, full)


def test_ratio_model_suppresses_background_in_the_box():
    """A box that holds the blue blob and a corner of a large green field: the box
    histogram gives green a sizeable value, the ratio histogram (green pixels in the box /
    green pixels in the image) nearly none."""
    img, truth = scene_image((100, 100, 40, 28))
    img[:, :60] = (40, 140, 40)                      # a green field left of the blob
    box = (50, 95, 92, 38)                           # reaches 10 px into the field
    green_bin = int(cv2.cvtColor(np.uint8([[[40, 140, 40]]]), cv2.COLOR_RGB2HSV)[0, 0, 0]) * 16 // 180
    h_box = hue_histogram(img, box, HueHistogramParams(model="box"))
    h_ratio = hue_histogram(img, box, HueHistogramParams(model="ratio"))
    assert h_box[green_bin] > 60 and h_ratio[green_bin] < 20


def test_backprojection_picks_the_target_hue():
    img, truth = scene_image((100, 90, 40, 30), (200, 60, 40, 40))
    hist = hue_histogram(img, truth)
    prob = back_projection(img, hist)
    x, y, w, h = truth
    assert prob[y:y + h, x:x + w].mean() > 150          # the blue blob lights up
    assert prob[60:100, 200:240].max() == 0              # the red occluder does not
    assert prob[:50, :50].max() == 0                     # grey background is masked out


# ----------------------------------------------------------------------------------------
# CAMShift: numpy vs cv2.CamShift
# ----------------------------------------------------------------------------------------
def _angle_diff(a, b):
    d = abs(a - b) % 180.0
    return min(d, 180.0 - d)


def _compare(prob, window):
    rr_np, w_np = camshift(prob, window)
    rr_cv, w_cv = camshift_cv2(prob, window)
    dwin = max(abs(a - b) for a, b in zip(w_np, w_cv))
    dang = _angle_diff(rr_np[2], rr_cv[2])
    elongated = rr_cv[1][1] > 1.2 * rr_cv[1][0]          # angle only meaningful then
    return dwin, (dang if elongated else 0.0), rr_np, rr_cv, w_np, w_cv


def test_camshift_numpy_matches_cv2_on_random_blobs():
    """Gaussian blobs, noisy Gaussians and filled rotated rectangles, random starts
    (reference: cv2.CamShift on the same uint8 back-projection and window)."""
    rng = np.random.default_rng(0)
    worst_win, worst_ang, exact = 0, 0.0, 0
    n = 90
    for t in range(n):
        center = (rng.uniform(30, W_IMG - 30), rng.uniform(30, H_IMG - 30))
        sig = (rng.uniform(4, 35), rng.uniform(3, 20))
        theta = rng.uniform(0, math.pi)
        kind = t % 3
        if kind == 0:
            prob = gaussian_prob((H_IMG, W_IMG), center, sig, theta)
        elif kind == 1:
            prob = gaussian_prob((H_IMG, W_IMG), center, sig, theta, noise=40, rng=rng)
        else:
            prob = rect_prob((H_IMG, W_IMG), center, sig, theta, value=int(rng.integers(60, 256)))
        start = (int(np.clip(center[0] + rng.uniform(-25, 25) - 15, 0, W_IMG - 5)),
                 int(np.clip(center[1] + rng.uniform(-25, 25) - 10, 0, H_IMG - 5)),
                 int(rng.integers(6, 50)), int(rng.integers(6, 50)))
        dwin, dang, rr_np, rr_cv, w_np, w_cv = _compare(prob, start)
        worst_win, worst_ang = max(worst_win, dwin), max(worst_ang, dang)
        exact += (rr_np == rr_cv and w_np == w_cv)
        assert dwin <= 1, (t, start, w_np, w_cv)
        assert dang <= 2.0, (t, start, rr_np, rr_cv)
        np.testing.assert_allclose(rr_np[0], rr_cv[0], atol=1.0)
        np.testing.assert_allclose(rr_np[1], rr_cv[1], rtol=0.02, atol=0.5)
    print(f"numpy vs cv2.CamShift: {exact}/{n} identical, worst window {worst_win} px, "
          f"worst angle {worst_ang:.3f} deg")


def test_camshift_numpy_matches_cv2_on_edge_cases():
    """Empty image, window off the image, blob in a corner, float32 probability
    (reference: cv2.CamShift)."""
    rng = np.random.default_rng(5)
    empty = np.zeros((100, 120), np.uint8)
    corner = empty.copy()
    corner[88:100, 106:120] = 200
    noisy = (rng.uniform(0, 1, (100, 120)) * (corner > 0) + 0.02 * rng.uniform(0, 1, (100, 120)))
    cases = [(empty, (10, 10, 20, 20)), (empty, (110, 90, 30, 30)), (corner, (100, 80, 30, 30)),
             (corner, (115, 95, 30, 30)), (corner, (0, 0, 120, 100)),
             (noisy.astype(np.float32), (60, 60, 20, 20)), (noisy.astype(np.float32), (0, 0, 50, 50))]
    for prob, start in cases:
        dwin, dang, rr_np, rr_cv, w_np, w_cv = _compare(prob, start)
        assert dwin <= 1 and dang <= 2.0, (start, rr_np, rr_cv, w_np, w_cv)
    rr, win = camshift(empty, (10, 10, 20, 20))
    assert rr == ((0.0, 0.0), (0.0, 0.0), 0.0)            # no mass: OpenCV's empty RotatedRect


def test_camshift_numpy_matches_cv2_on_moving_blob():
    """A rotating, growing Gaussian blob moving across the image; each back-end carries
    its own window from frame to frame (reference: cv2.CamShift)."""
    win_np = win_cv = (40, 100, 30, 30)
    for k in range(40):
        center = (50 + 6 * k, 110 + 40 * math.sin(k / 8))
        prob = gaussian_prob((H_IMG, W_IMG), center, (10 + k / 4, 6), k * 0.05)
        rr_np, win_np = camshift(prob, win_np)
        rr_cv, win_cv = camshift_cv2(prob, win_cv)
        assert max(abs(a - b) for a, b in zip(win_np, win_cv)) <= 1, k
        assert _angle_diff(rr_np[2], rr_cv[2]) <= 2.0, k
        # and the window follows the blob (centre within 2 px of the true centre)
        assert abs(rr_np[0][0] - center[0]) <= 2 and abs(rr_np[0][1] - center[1]) <= 2, k


def test_mean_shift_matches_cv2_meanShift():
    rng = np.random.default_rng(2)
    p = CamShiftParams(max_iter=10, eps=1.0)
    for _ in range(20):
        center = (rng.uniform(40, 280), rng.uniform(40, 200))
        prob = gaussian_prob((H_IMG, W_IMG), center, (15, 9), rng.uniform(0, 3), noise=20, rng=rng)
        start = (int(center[0] + rng.uniform(-30, 10)), int(center[1] + rng.uniform(-30, 10)), 36, 24)
        path = []
        ours, steps = mean_shift(prob, start, p, path=path)
        n_cv, theirs = cv2.meanShift(prob, start, p.term_criteria())
        assert ours == tuple(theirs) and steps == n_cv
        assert len(path) >= 1 and path[-1] == ours


def test_camshift_orientation_and_size_match_the_gaussian():
    """Analytic reference: a Gaussian with sigmas (s1, s2) along theta has its major axis
    at theta, so OpenCV's angle is theta + 90 deg, and length/width = s1/s2 (window
    truncation shrinks both a little, so the sizes are checked loosely)."""
    for theta_deg in (0.0, 20.0, 65.0, 110.0, 160.0):
        th = math.radians(theta_deg)
        prob = gaussian_prob((H_IMG, W_IMG), (160, 120), (24, 10), th)
        win = (130, 100, 40, 40)
        for _ in range(6):                       # let the window settle on the still blob
            rr, win = camshift(prob, win)
        (cx, cy), (w, h), ang = rr
        assert _angle_diff(ang, theta_deg + 90.0) < 3.0, (theta_deg, ang)
        assert abs(cx - 160) <= 1.5 and abs(cy - 120) <= 1.5
        assert 0.85 * 4 * 24 < h <= 4 * 24 * 1.02 and 0.85 * 4 * 10 < w <= 4 * 10 * 1.02
        assert 2.1 < h / w < 2.7


def test_bradski_window_side():
    # 400 full-probability pixels (a 20 x 20 square at 255): s = 2 sqrt(400 * 255 / 256)
    assert bradski_window_side(400 * 255) == pytest.approx(2 * math.sqrt(400 * 255 / 256))
    with pytest.raises(ValueError, match="m00"):
        bradski_window_side(-1)


# ----------------------------------------------------------------------------------------
# the tracker
# ----------------------------------------------------------------------------------------
@pytest.mark.parametrize("backend", ["cv2", "numpy"])
def test_tracker_follows_moving_blob(backend):
    tr = CamShiftTracker(backend=backend)
    img, truth = scene_image((60, 100, 40, 28))
    res = tr.init(img, truth)
    ref_mass = res.mass
    assert res.mass == pytest.approx(40 * 28 * (tr.probability(img)[100:128, 60:100].mean() / 255), rel=0.05)
    for k in range(1, 25):
        img, truth = scene_image((60 + 6 * k, 100 + 2 * k, 40, 28), seed=k)
        res = tr.update(img)
        assert isinstance(res, TrackResult) and not res.flags
        assert iou(res.box, truth) > 0.55, (k, res.box, truth)
        assert res.mass == pytest.approx(ref_mass, rel=0.15)


def test_tracker_backends_agree():
    trs = [CamShiftTracker(backend="cv2"), CamShiftTracker(backend="numpy")]
    img, truth = scene_image((60, 100, 40, 28))
    outs = [t.init(img, truth) for t in trs]
    assert outs[0] == outs[1]
    for k in range(1, 10):
        img, _ = scene_image((60 + 9 * k, 100 + 3 * k, 40, 28), seed=k)
        a, b = (t.update(img) for t in trs)
        assert a.box == b.box and a.mass == b.mass
        assert _angle_diff(a.rotated_rect[2], b.rotated_rect[2]) < 1e-3


def test_tracker_flags_no_mass_and_border():
    tr = CamShiftTracker()
    img, truth = scene_image((100, 100, 40, 28))
    tr.init(img, truth)
    blank, _ = scene_image(None)
    assert "no_mass" in tr.update(blank).flags
    img, truth = scene_image((40, 100, 40, 28))
    res = tr.init(img, truth)
    assert not res.flags
    for x in (30, 20, 10, 0):                     # the blob drives into the left edge
        edge, _ = scene_image((x, 100, 40, 28))
        res = tr.update(edge)
    assert "touches_border" in res.flags and res.box[0] == 0


# ----------------------------------------------------------------------------------------
# the selector on a synthetic sequence
# ----------------------------------------------------------------------------------------
def sequence():
    """(frame index, blob box, occluder box): free motion 0-9; a red blob slides over the
    blue one, hiding up to 65 % of it, 10-19; free again 20-24; gone 25-29 (lost);
    back at another place from 30 (re-found)."""
    for k in range(40):
        if k < 25:
            blob = (40 + 5 * k, 90 + k, 40, 28)
        elif k < 30:
            blob = None
        else:
            blob = (200 + 2 * (k - 30), 40, 40, 28)
        occ = None
        if 10 <= k < 20:
            bx = blob[0]
            cover = min(26, 6 * (k - 9))                 # px of the blob's 40 px width
            occ = (bx + 40 - cover, blob[1] - 8, 30, 44)
        yield k, blob, occ


def test_selector_redetects_after_occlusion_and_refinds_after_loss():
    det = TruthDetector()
    sel = TargetSelector(det)
    log = []
    for k, blob, occ in sequence():
        img, truth = scene_image(blob, occ, seed=k)
        det.truth = truth
        s = sel.step(img)
        assert isinstance(s, Selection)
        log.append((k, s, truth))
    src = {k: s.source for k, s, _ in log}
    # first frame: the detector
    assert src[0] == "detector" and "first_frame" in log[0][1].flags
    # free motion: CAMShift, on target
    for k in range(1, 10):
        assert src[k] == "tracker", (k, log[k][1].reason)
        assert iou(log[k][1].box, log[k][2]) > 0.55
    # partial occlusion: the selector notices (mass / area) and re-runs the detector
    occl = [s for k, s, _ in log if 10 <= k < 20 and s.source == "detector"]
    assert occl, [(k, s.source, s.reason) for k, s, _ in log[10:20]]
    assert all(s.flags & {"low_mass", "area_jump", "aspect_jump"} for s in occl)
    # after the occluder has gone, the box is back on the whole blob
    assert iou(log[24][1].box, log[24][2]) > 0.55
    # the blob vanishes: lost, and the detector is retried every frame
    assert src[25] == "none" and log[25][1].box is None
    assert log[25][1].flags & {"no_mass", "low_mass"} and "detector_miss" in log[25][1].flags
    for k in range(26, 30):
        assert src[k] == "none" and "retry" in log[k][1].flags
    # back: re-found by the detector, then tracked again
    assert src[30] == "detector" and "retry" in log[30][1].flags
    for k in range(31, 40):
        assert src[k] == "tracker"
        assert iou(log[k][1].box, log[k][2]) > 0.55
    # the detector ran only on first frame, re-detections, and while lost
    assert det.calls == sum(s.source != "tracker" for _, s, _ in log)


# ----------------------------------------------------------------------------------------
# each criterion, on scripted tracker results
# ----------------------------------------------------------------------------------------
class ScriptedTracker:
    """Fake tracker: init returns ``first``; each update returns the next scripted result."""

    def __init__(self, first, results):
        self.first, self.results, self.inits = first, list(results), 0

    def init(self, image, box):
        self.inits += 1
        return self.first

    def update(self, image):
        return self.results.pop(0)


def _tr(box, mass=1000.0, flags=()):
    (x, y, w, h) = box
    return TrackResult(box, ((x + w / 2, y + h / 2), (w, h), 90.0), mass, frozenset(flags))


BASE = (100, 100, 40, 30)
BLANK = np.zeros((H_IMG, W_IMG, 3), np.uint8)


@pytest.mark.parametrize("result, flag, disabled", [
    (_tr(BASE, mass=480.0), "low_mass", SelectorCriteria(min_mass_fraction=0.0)),
    (_tr(BASE, mass=2100.0), "high_mass", SelectorCriteria(max_mass_ratio=math.inf)),
    (_tr((95, 95, 50, 38)), "area_jump", SelectorCriteria(max_area_ratio=math.inf)),
    (_tr((110, 105, 25, 20), mass=900), "area_jump", SelectorCriteria(max_area_ratio=math.inf)),
    (_tr((100, 95, 27, 44)), "aspect_jump", SelectorCriteria(max_aspect_ratio=math.inf,
                                                             max_area_ratio=math.inf)),
    (_tr((0, 100, 40, 30)), "border", SelectorCriteria(border_margin_px=None)),
    (_tr((280, 100, 40, 30)), "border", SelectorCriteria(border_margin_px=None)),
    (_tr((100, 210, 40, 30)), "border", SelectorCriteria(border_margin_px=None)),
    (_tr((100, 100, 5, 30), mass=900), "collapsed",
     SelectorCriteria(min_window_px=0, max_area_ratio=math.inf, max_aspect_ratio=math.inf)),
    (_tr(BASE, mass=0.0, flags=("no_mass",)), "no_mass", None),
])
def test_each_criterion_triggers_redetection(result, flag, disabled):
    det = TruthDetector()
    det.truth = BASE
    tracker = ScriptedTracker(_tr(BASE), [result])
    sel = TargetSelector(det, tracker)
    assert sel.step(BLANK).source == "detector"
    s = sel.step(BLANK)
    assert flag in s.flags, (s.flags, s.reason)
    assert s.source == "detector" and det.calls == 2 and tracker.inits == 2
    assert s.reason.startswith("re-detect")
    if disabled is not None:                      # the same result passes with it disabled
        det2 = TruthDetector()
        det2.truth = BASE
        sel2 = TargetSelector(det2, ScriptedTracker(_tr(BASE), [result]), disabled)
        sel2.step(BLANK)
        s2 = sel2.step(BLANK)
        assert flag not in s2.flags and s2.source == "tracker" and det2.calls == 1


def test_criteria_pass_small_changes():
    c = SelectorCriteria()
    prev = (100, 100, 40, 30)
    ok = [_tr((103, 101, 44, 31), mass=1900), _tr((98, 99, 36, 28), mass=510),
          _tr((1, 1, 40, 30)), _tr((100, 100, 6, 6), mass=600)]
    checks = [c.check(r, prev, 1000.0, (H_IMG, W_IMG)) for r in ok]
    assert checks[0] == {} and checks[1] == {} and checks[2] == {}
    assert set(checks[3]) == {"area_jump"}          # 6 x 6 is not collapsed, but a jump


def test_detector_miss_reports_lost_and_retries():
    det = TruthDetector()
    sel = TargetSelector(det)
    blank, _ = scene_image(None)
    s = sel.step(blank)
    assert s == Selection(None, "none", s.reason, s.flags) and "detector_miss" in s.flags
    assert sel.step(blank).source == "none" and det.calls == 2
    img, truth = scene_image((100, 100, 40, 28))
    det.truth = truth
    s = sel.step(img)
    assert s.source == "detector" and s.detection == truth and det.calls == 3
    assert s.box == s.track.box and iou(s.box, truth) > 0.55   # default report="window"


def test_detected_box_without_colour_is_lost_not_a_crash():
    det = TruthDetector()
    det.truth = (10, 10, 40, 30)                   # grey background only
    img, _ = scene_image((100, 100, 40, 28))
    s = TargetSelector(det).step(img)
    assert s.source == "none" and "no_colour" in s.flags


def test_fusion_callable_is_used():
    class Many:
        def detect(self, image):
            return [(10, 10, 5, 5), (100, 100, 40, 28), (98, 99, 30, 30)]
    img, truth = scene_image((100, 100, 40, 28))
    assert largest_box(Many().detect(img)) == (100, 100, 40, 28)
    assert largest_box([]) is None
    s = TargetSelector(Many(), report="detection").step(img)
    assert s.box == s.detection == (100, 100, 40, 28)
    seen = []

    def union(boxes):
        seen.append(len(boxes))
        x0 = min(b[0] for b in boxes[1:]); y0 = min(b[1] for b in boxes[1:])
        x1 = max(b[0] + b[2] for b in boxes[1:]); y1 = max(b[1] + b[3] for b in boxes[1:])
        return (x0, y0, x1 - x0, y1 - y0)
    s = TargetSelector(Many(), fuse=union).step(img)
    assert seen == [3] and s.detection == (98, 99, 42, 30)
    s = TargetSelector(lambda im: [truth]).step(img)       # a plain callable detector
    assert s.source == "detector" and s.detection == truth
    s = TargetSelector(lambda im: [(99.6, 100.4, 40.2, 27.9)]).step(img)   # float (averaged) box
    assert s.detection == (100, 100, 40, 28)


def test_report_modes_on_detector_frames():
    """report="window" keeps the box stream in the tracker's measure (the detector frame
    reports the window the tracker settled to on that frame); "detection" reports the
    fused detection. Both keep the detection in Selection.detection."""
    img, truth = scene_image((100, 100, 40, 28))
    img2, _ = scene_image((103, 101, 40, 28), seed=1)
    for report in ("window", "detection"):
        sel = TargetSelector(lambda im: [truth], report=report)
        s0, s1 = sel.step(img), sel.step(img2)
        assert s0.detection == truth and s1.source == "tracker"
        if report == "window":
            assert s0.box == s0.track.box != truth
            ratio = box_area(s1.box) / box_area(s0.box)
            assert 0.9 < ratio < 1.1                       # no jump from detector to tracker
        else:
            assert s0.box == truth
    with pytest.raises(ValueError, match="report"):
        TargetSelector(lambda im: [truth], report="tight")


def test_cascade_helper_fusion_plugs_in():
    detector_mod = pytest.importorskip("matfly_core.detect.detector")
    img, truth = scene_image((100, 100, 40, 28))
    boxes = [(96, 97, 44, 34), (101, 101, 38, 26), (99, 98, 41, 30)]
    for how in ("max", "average"):
        fused = detector_mod.fuse_boxes(boxes, how)
        s = TargetSelector(lambda im: boxes, fuse=lambda b, how=how: detector_mod.fuse_boxes(b, how)).step(img)
        assert s.source == "detector" and s.detection == tuple(fused)


# ----------------------------------------------------------------------------------------
# distance vector, area, IoU
# ----------------------------------------------------------------------------------------
def test_distance_vector_signs_and_values():
    # image 400 x 300: centre (200, 150)
    assert distance_vector((180, 135, 40, 30), (400, 300)) == (0.0, 0.0)
    e_u, e_v = distance_vector((300, 50, 40, 30), (400, 300))      # right of and above centre
    assert e_u == 200 - 320 and e_v == 150 - 65
    assert e_u < 0 and e_v > 0
    e_u, e_v = distance_vector((10, 250, 20, 20), np.zeros((300, 400, 3), np.uint8))
    assert e_u > 0 and e_v < 0                                      # left of and below centre
    assert distance_vector((0.5, 0.5, 2.0, 3.0), (4, 4)) == (0.5, 0.0)


def test_box_area_and_iou():
    assert box_area((3, 4, 10, 20)) == 200 and box_area((0, 0, 0, 5)) == 0
    assert iou((0, 0, 10, 10), (0, 0, 10, 10)) == 1.0
    assert iou((0, 0, 10, 10), (5, 0, 10, 10)) == pytest.approx(50 / 150)
    assert iou((0, 0, 10, 10), (20, 20, 5, 5)) == 0.0
    assert iou((0, 0, 0, 10), (0, 0, 10, 10)) == 0.0


# ----------------------------------------------------------------------------------------
# bad input
# ----------------------------------------------------------------------------------------
def test_bad_input_raises_value_error_naming_it():
    img, truth = scene_image((100, 100, 40, 28))
    tr = CamShiftTracker()
    with pytest.raises(ValueError, match="not initialised"):
        tr.update(img)
    with pytest.raises(ValueError, match="empty"):
        tr.init(img, (10, 10, 0, 5))
    with pytest.raises(ValueError, match="outside"):
        tr.init(img, (500, 400, 10, 10))
    with pytest.raises(ValueError, match=r"\(H, W, 3\)"):
        tr.init(img[..., 0], truth)
    with pytest.raises(ValueError, match="uint8"):
        tr.init(img.astype(np.float32), truth)
    with pytest.raises(ValueError, match=r"4 .*numbers"):
        tr.init(img, (1, 2, 3))
    with pytest.raises(EmptyHistogramError, match="stands out"):
        tr.init(img, (0, 0, 30, 30))
    with pytest.raises(EmptyHistogramError, match="colour mask"):
        CamShiftTracker(HueHistogramParams(gray_bins=0)).init(img, (0, 0, 30, 30))
    with pytest.raises(ValueError, match="gray_bins"):
        HueHistogramParams(gray_bins=-1)
    tr.init(img, truth)
    with pytest.raises(ValueError, match="shape"):
        tr.update(img[:100])
    with pytest.raises(ValueError, match="back-projection"):
        camshift(img, (1, 1, 5, 5))
    with pytest.raises(ValueError, match="search window is empty"):
        camshift(img[..., 0], (1, 1, 0, 5))
    with pytest.raises(ValueError, match="backend"):
        CamShiftTracker(backend="torch")
    with pytest.raises(ValueError, match="bins"):
        HueHistogramParams(bins=0)
    with pytest.raises(ValueError, match="v_min"):
        HueHistogramParams(v_min=200, v_max=100)
    with pytest.raises(ValueError, match="max_iter"):
        CamShiftParams(max_iter=0)
    with pytest.raises(ValueError, match="max_area_ratio"):
        SelectorCriteria(max_area_ratio=0.5)
    with pytest.raises(ValueError, match="max_mass_ratio"):
        SelectorCriteria(max_mass_ratio=float("nan"))
    with pytest.raises(ValueError, match="model"):
        HueHistogramParams(model="hsv")
    with pytest.raises(ValueError, match="min_mass_fraction"):
        SelectorCriteria(min_mass_fraction=1.5)
    with pytest.raises(ValueError, match="border_margin_px"):
        SelectorCriteria(border_margin_px=-1)
    with pytest.raises(ValueError, match="hist"):
        back_projection(img, np.ones(5))
    with pytest.raises(ValueError, match="box"):
        distance_vector((0, 0, -1, 4), (400, 300))
    with pytest.raises(ValueError, match="image_size"):
        distance_vector((0, 0, 1, 4), (0, 300))
    with pytest.raises(ValueError, match="detector"):
        TargetSelector(object())
    with pytest.raises(ValueError, match="image"):
        TargetSelector(TruthDetector()).step(np.zeros((10, 10)))


# ----------------------------------------------------------------------------------------
# rendered frames (skips until the renderer and the scene exist)
# ----------------------------------------------------------------------------------------
def _render_world():
    render_mod = pytest.importorskip("matfly_core.rendering.render")
    scene = pytest.importorskip("matfly_core.scenario.scene")
    from matfly_core.rendering.camera import Camera
    from matfly_core.common.frames import pose_from_xyz_euler
    from matfly_core.scenario.scene import default_world
    return render_mod.render, scene, Camera(400, 300), pose_from_xyz_euler, default_world


def test_camshift_follows_the_rendered_car():
    """The blue car weaves along +X (lateral +-1.5 m, yaw +-0.1 rad); the camera follows
    15 m behind at 4 m height. Reference: the renderer's true box of the car."""
    render, _, cam0, pose, default_world = _render_world()
    world = default_world(seed=0)
    car_id = world.object("car").id
    tracker = CamShiftTracker()
    ious = []
    for k in range(8):
        x = 2.0 * k
        world.set_pose("car", pose(x, 1.5 * math.sin(k / 3), 0, 0, 0, 0.1 * math.cos(k / 3)))
        frame = render(world, cam0.look_at([x - 15.0, 0.0, 4.0], [x, 0.0, 0.7]))
        truth = frame.bbox(car_id)
        assert truth is not None
        res = tracker.init(frame.rgb, truth) if k == 0 else tracker.update(frame.rgb)
        ious.append(iou(res.box, truth))
    assert min(ious) > 0.5, ious


@pytest.mark.parametrize("other_color, min_iou", [((200, 30, 30), 0.45), ((40, 90, 190), 0.15)])
def test_selector_through_a_rendered_occlusion(other_color, min_iou):
    """A second car crosses between the camera and the followed blue car, hiding up to
    60 % of it. A fake detector returns the renderer's true visible box (none below 20 %
    visible). A red occluder: the selector re-detects on the mass drop and never loses
    the car; a same-hue (blue) occluder: only the high-mass criterion notices the merged
    blob. Either way the selector ends on the followed car (reference: the true box)."""
    render, scene, cam0, pose, default_world = _render_world()
    world = default_world(seed=0)
    car_id = world.object("car").id
    scene.add_car(world, "other", other_color)

    class Truth:
        def detect(self, image):
            return [] if self.vis < 0.2 or self.box is None else [self.box]

    det = Truth()
    sel = TargetSelector(det)
    log = []
    for k in range(28):
        x = 1.0 * k
        world.set_pose("car", pose(x, 0.5 * math.sin(k / 4), 0, 0, 0, 0))
        world.set_pose("other", pose(x - 5 + 0.1 * k, 4.0 - 0.35 * k, 0, 0, 0, -0.2))
        frame = render(world, cam0.look_at([x - 15.0, 0.0, 4.0], [x, 0.0, 0.7]))
        det.box, det.vis = frame.bbox(car_id), frame.visible_fraction(car_id)
        s = sel.step(frame.rgb)
        log.append((s, det.box, det.vis))
    occluded = [i for i, (_, _, v) in enumerate(log) if v < 0.9]
    assert len(occluded) >= 5                          # the occlusion really happens
    redetects = [s for s, _, _ in log[1:] if s.source == "detector"]
    assert redetects, [s.reason for s, _, _ in log]
    assert all(s.box is not None for s, _, _ in log)
    ious = [iou(s.box, b) for s, b, _ in log]
    assert min(ious) > min_iou, np.round(ious, 2)
    assert min(ious[-4:]) > 0.55                      # back on the followed car at the end


# ----------------------------------------------------------------------------------------
# a target without hue: the brightness-and-hue model
# ----------------------------------------------------------------------------------------
def _white_car_image(box=(100, 100, 40, 28)):
    """A grey road (value 70), a green verge, a white car (value 235, no hue) with dark tyres."""
    img = np.full((240, 320, 3), 70, np.uint8)
    img[:, :60] = (40, 140, 40)
    x, y, w, h = box
    img[y:y + h, x:x + w] = (235, 235, 232)
    img[y + h - 5:y + h, x + 3:x + 9] = (20, 20, 22)
    return img, box


def test_a_white_target_gets_brightness_bins_in_both_backends():
    """Reference: the bins counted by hand (hue bin for saturated pixels, 16 + V * 8 // 256
    for the others), cv2 and numpy back-ends identical."""
    img, box = _white_car_image()
    p = HueHistogramParams()
    h_cv, h_np = hue_histogram(img, box, p), hue_histogram_numpy(img, box, p)
    assert len(h_cv) == p.bins + p.gray_bins
    np.testing.assert_allclose(h_cv, h_np, atol=1e-3)
    hsv = cv2.cvtColor(img, cv2.COLOR_RGB2HSV)
    white_bin = 16 + int(hsv[110, 110, 2]) * 8 // 256
    assert h_cv[white_bin] == pytest.approx(255.0)            # only in the box: ratio 1
    road_bin = 16 + 70 * 8 // 256
    assert h_cv[road_bin] < 5                                  # everywhere: ratio ~0
    bp_cv, bp_np = back_projection(img, h_cv, p), back_projection_numpy(img, h_cv, p)
    np.testing.assert_array_equal(bp_cv, bp_np)
    x, y, w, h = box
    assert bp_cv[y + 2:y + h - 6, x + 2:x + w - 2].min() == 255 and bp_cv[:50, 100:].max() < 5
    # a saturated target keeps the paper's hue-only model
    blue, tb = scene_image((100, 100, 40, 28))
    assert len(hue_histogram(blue, tb, p)) == p.bins


def test_camshift_follows_a_white_car_across_the_road():
    tr = CamShiftTracker()
    img, box = _white_car_image((100, 100, 40, 28))
    tr.init(img, box)
    for k in range(1, 12):
        moved = (100 + 4 * k, 100 + k, 40, 28)
        img, _ = _white_car_image(moved)
        res = tr.update(img)
        assert iou(res.box, moved) > 0.6, k
