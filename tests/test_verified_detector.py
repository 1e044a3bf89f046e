"""The two-stage detector (HOG proposes, the CNN verifies): its logits, its boxes, its name.

References: the verifier's logit of a box against the CNN family's own detector
(``CnnPyramidDetector.windows``: its pyramid's resize, its contrast stage, its score map) run
on the box's pixels alone as an image whose first pyramid level is the 32 x 24 window; the
boxes kept against the HOG family's own detector, built separately at the same margin, and
the logits' threshold; the HOG stage at the margin 0 against ``detector_by_spec("hog")``.
Only shipped data (the dashcam photos, the two models) and synthetic frames: no
``../shared`` material.
"""
from __future__ import annotations

import cv2
import numpy as np
import pytest

from matfly_core.common.resources import data_file
from matfly_core.detect.cnn_pyramid import CNN_WINDOW, CnnPyramidDetector, load_cnn, window_logits
from matfly_core.detect.hog_pyramid import HogPyramidDetector, PyramidParams
from matfly_core.detect.verified import VerifiedDetector, VerifiedParams
from matfly_core.vision.realdata.detectors import CNN_DETECTOR_FILE, HOG_DETECTOR_FILE


@pytest.fixture(scope="module")
def photos():
    """The six shipped dashcam photos at the book's 400 px width, RGB."""
    from matfly_core.vision.realdata.shipped import dashcam_photos
    out = []
    for f in sorted(dashcam_photos().glob("test*.jpg")):
        bgr = cv2.imread(str(f))
        out.append(cv2.cvtColor(cv2.resize(bgr, (400, 225), interpolation=cv2.INTER_AREA), cv2.COLOR_BGR2RGB))
    assert len(out) == 6
    return out


@pytest.fixture(scope="module")
def det():
    return VerifiedDetector()


def test_a_boxs_logit_is_the_cnn_detectors_score_of_that_window(det, photos):
    gray = cv2.cvtColor(photos[0], cv2.COLOR_RGB2GRAY)
    net = load_cnn(data_file(CNN_DETECTOR_FILE))
    # boxes of the window's 4:3 shape: shrunk (area resize), as is, and enlarged (linear resize)
    boxes = [(150, 100, 64, 48), (10, 20, 32, 24), (300, 150, 48, 36), (200, 60, 20, 15), (0, 0, 96, 72)]
    got = det.logits(photos[0], boxes)
    for (x, y, w, h), g in zip(boxes, got):
        alone = np.ascontiguousarray(gray[y:y + h, x:x + w])
        cnn = CnnPyramidDetector(net, PyramidParams(min_width=w, threshold=-1e9), shifts=1)
        b, s = cnn.windows(alone)                  # its first level is the window itself: one cell
        first = np.isclose(b[:, 2], w) & np.isclose(b[:, 0], 0) & np.isclose(b[:, 1], 0)
        assert first.sum() == 1, (w, b)
        assert g == pytest.approx(float(s[first][0]), abs=1e-5), (x, y, w, h)
    assert np.ptp(got) > 1.0                      # the boxes are not all scored alike


def test_kept_boxes_are_the_hog_proposals_the_cnn_scores_at_its_operating_point(det, photos):
    hog = HogPyramidDetector(data_file(HOG_DETECTOR_FILE), PyramidParams(threshold=det.params.hog_threshold))
    rejected = kept_total = 0
    for rgb in photos:
        proposals, margins = hog.detect_scored(rgb)
        boxes, m, lg = det.scored(rgb)
        want = [p for p, v in zip(proposals, det.logits(rgb, proposals)) if v >= 0.0]
        assert boxes == want                       # a subset of HOG's, in HOG's order
        assert set(boxes) <= set(proposals)
        assert m == sorted(m, reverse=True) and all(v >= det.params.hog_threshold for v in m)
        assert all(v >= det.params.cnn_threshold for v in lg) and len(lg) == len(boxes)
        assert det.detect(rgb) == boxes and det.locate(rgb) == (boxes[0] if boxes else None)
        rejected += len(proposals) - len(boxes)
        kept_total += len(boxes)
    assert rejected > 0 and kept_total > 0         # the verifier both keeps and rejects on real photos


def test_the_hog_stage_at_margin_0_is_the_hog_family(photos):
    from matfly_core.vision.realdata.detectors import detector_by_spec
    d0 = VerifiedDetector(params=VerifiedParams(hog_threshold=0.0))
    hog = detector_by_spec("hog")
    for rgb in photos[:2]:
        assert d0.proposals(rgb) == hog.detect_scored(rgb)
    loose = VerifiedDetector(params=VerifiedParams(hog_threshold=0.0, cnn_threshold=-1e9))
    assert loose.detect(photos[0]) == hog.detect(photos[0])       # nothing rejected: the proposals
    strict = VerifiedDetector(params=VerifiedParams(cnn_threshold=1e9))
    assert strict.detect(photos[0]) == [] and strict.locate(photos[0]) is None


def test_no_proposal_no_box(det):
    for frame in (np.full((300, 400, 3), 128, np.uint8), np.zeros((20, 20), np.uint8)):
        assert det.proposals(frame) == ([], [])
        assert det.detect(frame) == [] and det.locate(frame) is None
    assert det.logits(np.zeros((300, 400), np.uint8), []).shape == (0,)


def test_bad_input_is_named(det):
    with pytest.raises(ValueError, match="float64"):
        det.detect(np.zeros((300, 400, 3)))
    with pytest.raises(ValueError, match=r"\(300, 400, 4\)"):
        det.detect(np.zeros((300, 400, 4), np.uint8))
    with pytest.raises(ValueError, match="list"):
        det.detect([[0, 1], [2, 3]])
    with pytest.raises(ValueError, match=r"\(10\.0, 10\.0, 0\.0, 24\.0\)"):
        det.logits(np.zeros((300, 400), np.uint8), [(10, 10, 0, 24)])
    with pytest.raises(ValueError, match=r"\(x, y, w, h\).*\[\(10, 10, 32\)\]"):
        det.logits(np.zeros((300, 400), np.uint8), [(10, 10, 32)])
    with pytest.raises(ValueError, match=r"\(x, y, w, h\)"):
        det.logits(np.zeros((300, 400), np.uint8), [(10, 10, 32, 24), (1, 2)])
    with pytest.raises(ValueError, match=r"\(2, 32, 24\)"):
        window_logits(det.net, np.zeros((2, 32, 24), np.uint8))
    with pytest.raises(ValueError, match="float32"):
        window_logits(det.net, np.zeros((2, 24, 32), np.float32))
    with pytest.raises(ValueError, match="'crop'"):
        VerifiedParams(fit="crop")
    with pytest.raises(ValueError, match="hog_threshold.*nan"):
        VerifiedParams(hog_threshold=float("nan"))


def test_batched_logits_are_each_windows_alone(det):
    rng = np.random.default_rng(3)
    W, H = CNN_WINDOW
    windows = rng.integers(0, 256, (7, H, W), dtype=np.uint8)
    together = window_logits(det.net, windows)
    alone = np.array([window_logits(det.net, w[None])[0] for w in windows])
    np.testing.assert_array_equal(together, alone)


def test_deterministic(photos):
    a, b = VerifiedDetector(), VerifiedDetector()
    for rgb in photos[:3]:
        assert a.scored(rgb) == b.scored(rgb)
        assert a.scored(rgb) == a.scored(rgb)


def test_its_name_for_scoring():
    from matfly_core.vision.realdata.detectors import BUILT_IN_DETECTORS, detector_by_spec, detector_label
    d = detector_by_spec("hog+cnn")
    assert isinstance(d, VerifiedDetector) and d.name == "hog+cnn" and detector_label("hog+cnn") == "hog+cnn"
    assert "hog+cnn" in BUILT_IN_DETECTORS
    assert d.params == VerifiedParams()
    import matfly_core.detect as detect
    assert detect.VerifiedDetector is VerifiedDetector



def test_a_cnn_model_of_ones_own_verifies_by_its_file(photos, tmp_path, monkeypatch):
    """``hog+cnn:FILE``: the network read is FILE's (the load recorded), the shipped HOG model
    proposes; a copy of the shipped network gives the shipped pair's boxes; a missing file is named."""
    import shutil
    from pathlib import Path
    import matfly_core.detect.cnn_pyramid as cnn_pyramid
    from matfly_core.common.resources import data_file
    from matfly_core.vision.realdata.detectors import detector_by_spec, detector_label
    mine = tmp_path / "mine.onnx"
    shutil.copyfile(data_file(cnn_pyramid.CNN_DETECTOR_FILE), mine)
    read = []
    load = cnn_pyramid.load_cnn
    monkeypatch.setattr(cnn_pyramid, "load_cnn", lambda path: read.append(Path(path)) or load(path))
    d = detector_by_spec(f"hog+cnn:{mine}")
    assert read == [mine] and d.name == detector_label(f"hog+cnn:{mine}") == "hog+cnn:mine.onnx"
    assert d.detect(photos[3]) == VerifiedDetector().detect(photos[3])
    with pytest.raises(ValueError, match="missing.onnx"):
        detector_by_spec(f"hog+cnn:{tmp_path / 'missing.onnx'}")

def test_the_choices_shortcut_is_the_detector_at_each_margin(photos):
    """choose_hog_threshold finds a frame's windows once at the loosest margin and keeps each
    margin's own: the same boxes as the detector built at that margin."""
    from matfly_core.detect.detector import to_gray
    from matfly_core.detect.hog_pyramid import pyramid_windows
    loose = VerifiedDetector(params=VerifiedParams(hog_threshold=-1.0))
    gray = to_gray(photos[3])
    boxes, scores = pyramid_windows(loose.hog.hog, gray, loose.hog.params, threshold=-1.0)
    for t in (0.0, -0.5):
        m = scores >= t
        got = loose.hog.thinned(boxes[m], scores[m], gray.shape)
        assert got == VerifiedDetector(params=VerifiedParams(hog_threshold=t)).proposals(photos[3])
