"""The HOG family: its linear SVM, its NMS, its pyramid scores, its training and its name.

References: ``cv2.ml.SVM`` (C_SVC, linear) on separable samples, where both SVMs must reach
the one hard-margin hyperplane; ``cv2.dnn.NMSBoxes`` for the suppression;
``cv2.HOGDescriptor.compute`` at each window's place dotted with the weights for the pyramid's
scores; the same seed twice for the same bytes; the command line's exit 2 on bad input.
"""
from __future__ import annotations

import json

import cv2
import numpy as np
import pytest

from matfly_core.cli import main
from matfly_core.detect.hog_pyramid import (HogGeometry, HogPyramidDetector, PyramidParams, hog_for,
                                            load_hog_model, pyramid_windows, save_hog_model)
from matfly_core.detect.hog_training import train_hog_family
from matfly_core.detect.linear_svm import svm_decision, train_linear_svm
from matfly_core.detect.nms import non_max_suppression
from matfly_core.detect.synthetic import write_synthetic_dataset

#: a small recipe for the toy set (the recipe's steps all run, on fewer windows)
SMALL = dict(random_neg=300, hard_rounds=1, hard_images=10, hard_per_image=5, holdout_images=6, max_offset_deg=90.0,
             min_beta=0.0)


@pytest.fixture(scope="module")
def toy(tmp_path_factory):
    return write_synthetic_dataset(tmp_path_factory.mktemp("hogtoy"), n_pos=20, n_neg=20, seed=5)


@pytest.fixture(scope="module")
def trained(toy):
    return train_hog_family(toy, dict(SMALL, seed=4), log=None)


def test_svm_reaches_opencv_hard_margin_hyperplane():
    rng = np.random.default_rng(1)
    X = rng.normal(size=(120, 5))
    w_true = np.array([1.0, -2.0, 0.5, 0.0, 1.5])
    s = X @ w_true + 0.3
    keep = np.abs(s) > 0.8                       # a gap: linearly separable
    X, y = X[keep], np.where(s[keep] > 0, 1, -1)
    w, b = train_linear_svm(X, y, C=1e4, balanced=False)
    svm = cv2.ml.SVM_create()
    svm.setType(cv2.ml.SVM_C_SVC)
    svm.setKernel(cv2.ml.SVM_LINEAR)
    svm.setC(1e4)
    svm.setTermCriteria((cv2.TERM_CRITERIA_MAX_ITER + cv2.TERM_CRITERIA_EPS, 100000, 1e-9))
    svm.train(X.astype(np.float32), cv2.ml.ROW_SAMPLE, y.astype(np.int32))
    raw = svm.predict(X.astype(np.float32), flags=cv2.ml.STAT_MODEL_RAW_OUTPUT)[1].ravel()
    # OpenCV's raw output is the decision with its own sign convention: compare up to the sign
    ours = svm_decision(X, w, b)
    sign = np.sign(np.corrcoef(raw, ours)[0, 1])
    np.testing.assert_allclose(sign * raw, ours, atol=2e-3 * np.abs(ours).max())
    assert (np.sign(ours) == y).all()


def test_svm_rejects_bad_labels():
    with pytest.raises(ValueError, match="labels"):
        train_linear_svm(np.zeros((4, 2)), np.array([1, 1, 1, 1]))


def test_nms_matches_opencv():
    rng = np.random.default_rng(2)
    xy = rng.uniform(0, 100, (60, 2))
    wh = rng.uniform(10, 40, (60, 2))
    boxes = np.column_stack([xy, wh]).round()
    scores = rng.uniform(0, 1, 60)
    for iou in (0.1, 0.3, 0.5):
        ref = cv2.dnn.NMSBoxes([tuple(map(float, b)) for b in boxes], scores.tolist(), 0.0, iou)
        assert non_max_suppression(boxes, scores, iou) == [int(i) for i in np.asarray(ref).ravel()]


def test_pyramid_scores_are_hog_compute_dot_weights():
    g = HogGeometry((32, 24), 4)
    hog = hog_for(g)
    rng = np.random.default_rng(3)
    w = rng.normal(size=g.n_features).astype(np.float32)
    hog.setSVMDetector(np.concatenate([w, np.float32([-0.7])]))
    img = cv2.GaussianBlur(rng.integers(0, 256, (60, 80)).astype(np.uint8), (3, 3), 0)
    boxes, scores = pyramid_windows(hog, img, PyramidParams(min_width=32), threshold=-1e9)
    assert len(boxes) > 10
    for (x, y, bw, bh), s in list(zip(boxes, scores))[:40]:      # the first level is the image itself
        if bw != 32:
            break
        f = hog.compute(img, (4, 4), (0, 0), ((int(x), int(y)),)).ravel()
        assert abs(float(f @ w) - 0.7 - s) < 1e-3 * (1 + abs(s))


def test_training_is_seeded_saved_as_opencv_hog_and_finds_toy_cars(toy, trained, tmp_path):
    (hog, w, b), rep = trained
    (hog2, w2, b2), _ = train_hog_family(toy, dict(SMALL, seed=4), log=None)
    p1, p2 = save_hog_model(hog, w, b, tmp_path / "a.yml"), save_hog_model(hog2, w2, b2, tmp_path / "b.yml")
    assert p1.read_bytes() == p2.read_bytes()
    assert rep["hard"] and rep["train_accuracy_pos"] > 0.9
    h3, w3, b3 = load_hog_model(p1)
    np.testing.assert_allclose(w3, w, rtol=1e-6)
    assert abs(b3 - b) < 1e-5
    det = HogPyramidDetector(p1)
    rgb = cv2.imread(str(toy / "positives/000000.png"))[:, :, ::-1]
    assert all(len(b) == 4 for b in det.detect(rgb))
    boxes, scores = det.detect_scored(rgb)
    assert scores == sorted(scores, reverse=True)
    assert det.locate(rgb) == (boxes[0] if boxes else None)


def test_real_negatives_enter_training(toy, tmp_path):
    real = tmp_path / "real"
    real.mkdir()
    rng = np.random.default_rng(9)
    for i in range(3):
        cv2.imwrite(str(real / f"{i}.png"), rng.integers(0, 256, (64, 64, 3)).astype(np.uint8))
    _, rep = train_hog_family(toy, dict(SMALL, hard_rounds=0), real_negatives=real, log=None)
    assert rep["n_real_negative_images"] == 3 and rep["n_neg_random"] == 2 * SMALL["random_neg"]


def test_hard_negatives_beside_the_car_keep_off_it(toy):
    """Boxes beside the car: against the IoU matrix by hand and NMS applied after the cut; and a
    training that also mines the positives' frames takes more hard windows in."""
    from matfly_core.detect.hog_training import boxes_beside
    car = (10, 10, 20, 20)
    boxes = [(10, 10, 20, 20), (5, 5, 30, 30), (40, 10, 20, 20), (41, 10, 20, 20), (0, 0, 40, 40), (12, 10, 20, 20)]
    scores = [9.0, 8.0, 7.0, 6.5, 6.0, 5.0]
    # IoU with the car: 1, 0.44, 0, 0, 0.25, 0.82 -> beside: boxes 2, 3, 4; NMS drops 3 (IoU 0.90 with 2)
    assert boxes_beside(boxes, scores, car, 0.3, 0.3, 10) == [(40, 10, 20, 20), (0, 0, 40, 40)]
    assert boxes_beside(boxes, scores, car, 0.3, 0.3, 1) == [(40, 10, 20, 20)]
    assert boxes_beside([], [], car, 0.3, 0.3, 5) == []
    _, plain = train_hog_family(toy, dict(SMALL, seed=4), log=None)
    _, mined = train_hog_family(toy, dict(SMALL, seed=4, hard_positive_frames=10), log=None)
    assert mined["hard"][0] > plain["hard"][0]


def test_train_recipe_hog_and_score_real_by_name(toy, trained, tmp_path, capsys):
    out = tmp_path / "hog.yml"
    empty = tmp_path / "empty"
    empty.mkdir()
    assert main(["train", str(toy), "--recipe", "hog", "--real-negatives", str(empty), "--out", str(out)]) == 2
    assert "holds no image" in capsys.readouterr().err and not out.exists()
    assert main(["train", str(toy), "--real-negatives", str(empty), "--out", str(out)]) == 2
    assert "--recipe hog" in capsys.readouterr().err
    from matfly_core.vision.realdata.detectors import detector_by_spec, detector_label
    with pytest.raises(ValueError, match="does not exist"):
        detector_by_spec(f"hog:{tmp_path / 'none.yml'}")
    bad = tmp_path / "bad.yml"
    bad.write_text("not a model")
    with pytest.raises(ValueError, match="not an OpenCV HOG file"):
        detector_by_spec(f"hog:{bad}")
    (hog, w, b), _ = trained
    save_hog_model(hog, w, b, out)
    d = detector_by_spec(f"hog:{out}")
    assert isinstance(d, HogPyramidDetector) and detector_label(f"hog:{out}") == "hog:hog.yml"


def test_shipped_model_is_the_build_targets_recipe():
    from matfly_core.common.resources import data_file
    from matfly_core.detect.hog_pyramid import HOG_FOLLOWING
    from matfly_core.detect.hog_training import HOG_TRAINING
    from matfly_core.vision.realdata.detectors import HOG_DETECTOR_FILE, detector_by_spec
    path = data_file(HOG_DETECTOR_FILE)
    rep = json.loads(path.with_suffix(".report.json").read_text())
    # settings added to the recipe after the model was built are at the values that take no step
    # (hard_positive_frames 0: no frame of the positives is scanned): the recipe is the one it was built with
    later = {k: v for k, v in HOG_TRAINING.items() if k not in rep["settings"]}
    assert {k: HOG_TRAINING[k] for k in rep["settings"]} == rep["settings"]
    assert set(later) <= {"hard_positive_frames", "hard_positive_iou"} and later.get("hard_positive_frames", 0) == 0
    assert rep["dataset"]["params"]["variation"] == "randomized"
    assert rep["geometry"] == {"window": list(HOG_FOLLOWING.window), "cell": HOG_FOLLOWING.cell,
                               "bins": HOG_FOLLOWING.bins}
    d = detector_by_spec("hog")
    assert d.hog.winSize == HOG_FOLLOWING.window and len(d.w) == HOG_FOLLOWING.n_features
    assert path.stat().st_size < 64_000          # small enough to ship
