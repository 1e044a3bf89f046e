"""Cascade training and OpenCV interoperability. References: cv2.CascadeClassifier itself
(loads our XML, and accepts exactly the windows our numpy detector accepts), OpenCV's
shipped cascades (our loader + detector reproduce cv2's raw detections on them)."""
import os
from pathlib import Path

import cv2
import numpy as np
import pytest

from matfly_core.detect.cascade import TrainParams, train_cascade
from matfly_core.detect.data import NegativeImages, load_positives
from matfly_core.detect.detector import CascadeDetector, Cv2CascadeDetector, fuse_boxes
from matfly_core.detect.model import Cascade
from matfly_core.detect.opencv_xml import cascade_from_xml, cascade_to_xml, load_cascade, save_cascade
from matfly_core.detect.synthetic import write_synthetic_dataset

WIN = (24, 16)


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    return write_synthetic_dataset(tmp_path_factory.mktemp("toy"), n_pos=40, n_neg=30, seed=1)


def _params(feature, seed=0):
    return TrainParams(feature=feature, window=WIN, stages=3, pool_size=800, max_neg=150,
                       max_false_alarm=0.05, seed=seed)


@pytest.fixture(scope="module")
def trained(dataset):
    pos = load_positives(dataset, "truth", WIN)
    negs = NegativeImages(dataset)
    return {f: train_cascade(pos.samples, negs, _params(f), log=None) for f in ("haar", "lbp")}


def _frames(dataset, n=6):
    """Frames at their size and shrunk by 3 (the toy cars then span about one window)."""
    paths = sorted((dataset / "positives").glob("*.png"))[:n] + sorted((dataset / "negatives").glob("*.png"))[:n]
    imgs = [cv2.imread(str(p), cv2.IMREAD_GRAYSCALE) for p in paths]
    return imgs + [cv2.resize(i, (i.shape[1] // 3, i.shape[0] // 3), interpolation=cv2.INTER_AREA) for i in imgs]


@pytest.mark.parametrize("feature", ["haar", "lbp"])
def test_xml_loads_in_cv2_and_windows_agree_at_native_scale(trained, dataset, tmp_path, feature):
    cascade, report = trained[feature]
    assert len(cascade.stages) >= 1 and sum(cascade.n_weak) >= 2
    path = save_cascade(cascade, tmp_path / f"{feature}.xml")
    cc = cv2.CascadeClassifier(str(path))
    assert not cc.empty()
    assert tuple(cc.getOriginalWindowSize()) == WIN
    totals = []
    for k in range(1, len(cascade.stages) + 1):  # the full cascade and its first stages alone
        part = Cascade(cascade.feature_type, cascade.window, cascade.features, cascade.stages[:k],
                       cascade.stage_params, cascade.feature_params)
        ours_d = CascadeDetector(part, min_neighbors=0, min_size=WIN, max_size=WIN)
        cv_d = Cv2CascadeDetector(part if k < len(cascade.stages) else path, min_neighbors=0,
                                  min_size=WIN, max_size=WIN)
        total = 0
        for img in _frames(dataset):
            a, b = sorted(ours_d.detect(img)), sorted(cv_d.detect(img))
            assert a == b
            total += len(a)
        totals.append(total)
    assert totals[0] > 0  # the comparison is not vacuous


@pytest.mark.parametrize("feature", ["haar", "lbp"])
def test_windows_agree_over_all_scales(trained, dataset, feature):
    cascade, _ = trained[feature]
    ours_d, cv_d = CascadeDetector(cascade, min_neighbors=0), Cv2CascadeDetector(cascade, min_neighbors=0)
    for img in _frames(dataset, 3):
        assert sorted(ours_d.detect(img)) == sorted(cv_d.detect(img))


def test_grouped_detections_agree(trained, dataset):
    cascade, _ = trained["haar"]
    for img in _frames(dataset, 3):
        a = CascadeDetector(cascade, min_neighbors=2).detect(img)
        b = Cv2CascadeDetector(cascade, min_neighbors=2).detect(img)
        assert sorted(a) == sorted(b)


def test_cascade_finds_the_toy_car(trained, dataset):
    cascade, _ = trained["haar"]
    det = Cv2CascadeDetector(cascade, min_neighbors=1)
    hits = 0
    import csv
    rows = list(csv.DictReader(open(dataset / "labels_truth.csv")))[:20]
    for r in rows:
        img = cv2.imread(str(dataset / r["path"]), cv2.IMREAD_GRAYSCALE)
        box = fuse_boxes(det.detect(img), "max")
        if box is not None:
            cx, cy = box[0] + box[2] / 2, box[1] + box[3] / 2
            hits += abs(cx - float(r["cx"])) < float(r["w"]) / 2 and abs(cy - float(r["cy"])) < float(r["h"]) / 2
    assert hits >= 10  # a training-set sanity check, not an accuracy claim


def test_same_seed_same_xml_bytes(dataset, trained):
    pos = load_positives(dataset, "truth", WIN)
    again, _ = train_cascade(pos.samples, NegativeImages(dataset), _params("haar"), log=None)
    assert cascade_to_xml(again) == cascade_to_xml(trained["haar"][0])


def test_xml_round_trip_is_exact(trained):
    for feature in ("haar", "lbp"):
        c = trained[feature][0]
        text = cascade_to_xml(c)
        back = cascade_from_xml(text)
        assert cascade_to_xml(back) == text


def _shipped(name):
    p = Path(cv2.data.haarcascades) / name if hasattr(cv2, "data") else None
    if p is None or not p.is_file():
        pytest.skip(f"OpenCV wheel ships no {name}")
    return p


@pytest.mark.parametrize("name", ["haarcascade_frontalface_default.xml",        # stumps
                                  "haarcascade_frontalcatface_extended.xml",    # tilted features
                                  "haarcascade_eye_tree_eyeglasses.xml"])       # 3-node trees
def test_shipped_cascades_load_and_agree_with_cv2(name):
    path = _shipped(name)
    c = load_cascade(path)
    assert c.feature_type == "HAAR" and len(c.stages) > 10
    rng = np.random.default_rng(0)
    img = cv2.normalize(cv2.GaussianBlur(rng.integers(0, 256, (90, 120)).astype(np.uint8), (0, 0), 1.5),
                        None, 0, 255, cv2.NORM_MINMAX)
    short = Cascade(c.feature_type, c.window, c.features, c.stages[:2], c.stage_params, c.feature_params)
    a = sorted(CascadeDetector(short, min_neighbors=0).detect(img))
    b = sorted(Cv2CascadeDetector(short, min_neighbors=0).detect(img))
    assert a == b and len(a) > 0


def test_old_format_and_foreign_and_corrupt_xml_raise(tmp_path):
    old = Path(cv2.data.haarcascades) / "haarcascade_license_plate_rus_16stages.xml"
    if old.is_file():
        with pytest.raises(ValueError, match="new-format"):
            load_cascade(old)
    bad = {"corrupt.xml": "<opencv_storage><cascade><stageType>BOOST",
           "foreign.xml": "<?xml version='1.0'?><html><body/></html>",
           "storage.xml": "<?xml version='1.0'?><opencv_storage><camera_matrix>1 2</camera_matrix></opencv_storage>",
           "hog.xml": "<opencv_storage><cascade><stageType>BOOST</stageType><featureType>HOG</featureType>"
                      "</cascade></opencv_storage>",
           "binary.xml": b"\xff\xfe\x00garbage"}
    for name, text in bad.items():
        p = tmp_path / name
        p.write_bytes(text if isinstance(text, bytes) else text.encode())
        with pytest.raises(ValueError):
            load_cascade(p)
    with pytest.raises(ValueError):
        load_cascade(tmp_path / "missing.xml")


def test_feature_index_out_of_range_raises(trained):
    text = cascade_to_xml(trained["haar"][0])
    i = text.index("<internalNodes>") + len("<internalNodes>")
    parts = text[i:].split(" ", 3)
    broken = text[:i] + " ".join(parts[:2] + ["99999"] + parts[3:])
    with pytest.raises(ValueError, match="feature"):
        cascade_from_xml(broken)


def test_failed_write_leaves_no_partial_xml(tmp_path, trained, monkeypatch):
    target = tmp_path / "out.xml"
    import matfly_core.detect.opencv_xml as ox

    def boom(c):
        raise RuntimeError("disk full")
    monkeypatch.setattr(ox, "cascade_to_xml", boom)
    with pytest.raises(RuntimeError):
        ox.save_cascade(trained["haar"][0], target)
    assert not target.exists() and not any(tmp_path.iterdir())


def test_bad_training_input(dataset, tmp_path):
    with pytest.raises(ValueError, match="larger than every box"):
        load_positives(dataset, "truth", (400, 300))
    with pytest.raises(ValueError, match="does not exist"):
        load_positives(tmp_path, "truth", WIN)
    (tmp_path / "labels_truth.csv").write_text("path,index,alpha,beta,x,y,w,h\n")
    with pytest.raises(ValueError, match="has a header but no rows"):   # the CSV reader names it
        load_positives(tmp_path, "truth", WIN)
    (tmp_path / "labels_truth.csv").write_text("path,index,alpha,beta,x,y,w,h\npositives/000000.png,0,0,1,150,100,40,30\n")
    (tmp_path / "positives").mkdir()
    cv2.imwrite(str(tmp_path / "positives/000000.png"), np.zeros((120, 160), np.uint8))
    with pytest.raises(ValueError, match="outside"):
        load_positives(tmp_path, "truth", WIN)
    with pytest.raises(ValueError, match="no negative"):
        NegativeImages(tmp_path)
    with pytest.raises(ValueError, match="feature"):
        TrainParams(feature="sift")


def test_fusion_rules():
    boxes = [(0, 0, 10, 10), (5, 5, 30, 8), (2, 2, 20, 20), (1, 1, 15, 25)]
    assert fuse_boxes(boxes, "max") == (2, 2, 20, 20)
    assert fuse_boxes(boxes, "matfly") == (2, 2, 20, 20)   # (5,5,30,8) is not taller; (1,1,15,25) not wider
    assert fuse_boxes(boxes, "average") == (2, 2, 19, 16)
    assert fuse_boxes([], "max") is None
    assert fuse_boxes(boxes, "strongest", [1, 5, 2, 3]) == (5, 5, 30, 8)
    with pytest.raises(ValueError, match="score"):
        fuse_boxes(boxes, "strongest")
    with pytest.raises(ValueError):
        fuse_boxes(boxes, "median")
