"""Scoring detector blocks on real material (``matfly_core.realdata``, ``score-real``).

References: crops and label files written here by the test (so the truth is known); the
same boxes written as YOLO fractions and as VOC corners must read back alike and equal the
boxes drawn; the pasted crop compared with ``cv2.resize`` of it; the intervals with
``sweep.binomial`` called directly; plug-in detectors that return the truth box (100 %
found), nothing (0 %), or a box in a corner (a box off any car on every frame).
"""
from __future__ import annotations

import json
import sys
from pathlib import Path

import cv2
import numpy as np
import pytest

from matfly_core.cli import main
from matfly_core.realdata.scoring import SourceTally, match_boxes, rate, size_bin, score_samples
from matfly_core.realdata.sources import Sample, place_crop, read_labelled_images, read_voc, read_yolo
from matfly_core.sweep.binomial import binomial_interval

PLUGIN = '''
import numpy as np

class Truthful:
    """The box a centred crop of width 96 has in a 400 x 300 frame, found from the frame."""
    name = "truthful"
    def detect(self, rgb):
        grey = rgb.astype(int).sum(axis=2)
        ys, xs = np.nonzero(np.abs(grey - grey[0, 0]) > 30)
        if not len(xs):
            return []
        return [(int(xs.min()), int(ys.min()), int(xs.max() - xs.min() + 1), int(ys.max() - ys.min() + 1))]

class Blind:
    name = "blind"
    def detect(self, rgb):
        return []

class Corner:
    name = "corner"
    def __init__(self, size=20):
        self.size = size
    def detect(self, rgb):
        return [(0, 0, self.size, self.size)]
'''


def _write(path: Path, rgb: np.ndarray) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    assert cv2.imwrite(str(path), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))


@pytest.fixture()
def crops(tmp_path):
    """6 'car' crops (a dark box with bright lights on a grey road) and 5 plain road crops."""
    rng = np.random.default_rng(0)
    for i in range(6):
        c = np.full((64, 64, 3), 120, np.uint8)
        c[10:54, 6:58] = 30 + 10 * i
        c[14:20, 8:16] = c[14:20, 48:56] = (230, 40, 30)
        _write(tmp_path / "pos" / f"car{i}.png", c)
    for i in range(5):
        _write(tmp_path / "neg" / f"road{i}.png", rng.integers(118, 123, (64, 64, 3), dtype=np.uint8))
    return tmp_path


@pytest.fixture()
def plugin(tmp_path, monkeypatch):
    (tmp_path / "realplug.py").write_text(PLUGIN)
    monkeypatch.syspath_prepend(str(tmp_path))
    sys.modules.pop("realplug", None)
    return "realplug"


def test_place_crop_centres_the_scaled_crop():
    crop = np.random.default_rng(1).integers(0, 255, (64, 80, 3), dtype=np.uint8)
    want = cv2.resize(crop, (96, 77), interpolation=cv2.INTER_LINEAR)
    for fill in ("blur", "flat", "reflect"):
        frame, box = place_crop(crop, 96, (400, 300), fill=fill)
        assert frame.shape == (300, 400, 3) and box == (152, 111, 96, 77)
        x, y, w, h = box
        inner = frame[y + 6:y + h - 6, x + 6:x + w - 6]      # inside the blending ramp
        assert np.array_equal(inner, want[6:-6, 6:-6]), fill
    flat, _ = place_crop(crop, 96, fill="flat")
    border = np.concatenate([crop[0], crop[-1], crop[:, 0], crop[:, -1]]).mean(axis=0)
    assert np.array_equal(flat[0, 0], np.rint(border).astype(np.uint8))
    with pytest.raises(ValueError, match="does not fit"):
        place_crop(crop, 500)


def test_yolo_and_voc_read_the_same_boxes(tmp_path):
    boxes = [(10, 20, 40, 16), (100, 50, 64, 30)]
    W, H = 200, 100
    yolo = "\n".join(f"0 {(x + w / 2) / W} {(y + h / 2) / H} {w / W} {h / H}" for x, y, w, h in boxes) + "\n1 0.5 0.5 0.1 0.1\n"
    (tmp_path / "a.txt").write_text(yolo)
    objs = "".join(f"<object><name>{n}</name><bndbox><xmin>{x}</xmin><ymin>{y}</ymin><xmax>{x + w}</xmax>"
                   f"<ymax>{y + h}</ymax></bndbox></object>" for n, (x, y, w, h) in zip(("car", "car"), boxes))
    (tmp_path / "a.xml").write_text(f"<annotation>{objs}<object><name>bike</name><bndbox><xmin>1</xmin>"
                                    "<ymin>1</ymin><xmax>5</xmax><ymax>5</ymax></bndbox></object></annotation>")
    assert read_yolo(tmp_path / "a.txt", (W, H), classes={"0"}) == boxes
    assert read_voc(tmp_path / "a.xml", classes={"car"}) == boxes
    assert len(read_yolo(tmp_path / "a.txt", (W, H))) == 3 and len(read_voc(tmp_path / "a.xml")) == 3
    _write(tmp_path / "a.png", np.zeros((H, W, 3), np.uint8))
    (tmp_path / "a.xml").unlink()
    (s,) = read_labelled_images(tmp_path, classes={"0"})
    assert s.cars == boxes and s.rgb.shape == (H, W, 3)


def test_matching_is_one_to_one_best_first():
    cars = [(0, 0, 10, 10), (100, 0, 10, 10)]
    assert match_boxes([(1, 0, 10, 10), (0, 0, 10, 10)], cars, 0.4) == [1, -1]
    assert match_boxes([(0, 0, 10, 10), (101, 0, 10, 10)], cars, 0.4) == [0, 1]
    assert size_bin(10) == "< 24 px" and size_bin(30) == "24-48 px" and size_bin(96) == ">= 96 px"


def test_tally_counts_found_off_and_car_free():
    t = SourceTally(0.4)
    t.add(Sample(np.zeros((50, 50, 3), np.uint8), [(0, 0, 10, 10), (20, 20, 30, 30)], "a"),
          [(0, 0, 10, 10), (40, 0, 5, 5)])
    t.add(Sample(np.zeros((50, 50, 3), np.uint8), [], "b", ignore=[(30, 30, 10, 10)]), [(30, 30, 10, 10)])
    t.add(Sample(np.zeros((50, 50, 3), np.uint8), [], "c"), [(1, 1, 4, 4)])
    s = t.summary()
    assert (s["found"]["k"], s["found"]["n"]) == (1, 2)
    assert list(s["found"]["ci95"]) == list(binomial_interval(1, 2))
    assert s["boxes_off_car_per_frame"] == pytest.approx(2 / 3)     # the box on the ignored car is not off
    assert (s["car_free_with_box"]["k"], s["car_free_with_box"]["n"]) == (1, 1)
    assert s["by_size"] == {"< 24 px": rate(1, 1), "24-48 px": rate(0, 1)}


def test_score_real_crops_with_plugins(crops, plugin, tmp_path, capsys):
    out = tmp_path / "out"
    rc = main(["score-real", "--positives", str(crops / "pos"), "--negatives", str(crops / "neg"),
               "--detector", f"{plugin}:Truthful", "--detector", f"{plugin}:Blind",
               "--detector", f"{plugin}:Corner(size=12)", "--out", str(out), "--quiet"])
    assert rc == 0
    res = json.loads((out / "score_real.json").read_text())
    d = res["detectors"]
    assert d[f"{plugin}:Truthful"]["pos"]["found"]["k"] == 6
    assert d[f"{plugin}:Truthful"]["neg"]["car_free_with_box"]["k"] == 0
    assert d[f"{plugin}:Blind"]["pos"]["found"]["k"] == 0
    corner = d[f"{plugin}:Corner(size=12)"]
    assert corner["pos"]["boxes_off_car_per_frame"] == 1.0 and corner["neg"]["car_free_with_box"]["k"] == 5
    assert res["settings"]["fill"] == "blur"


def test_score_real_built_in_detectors_run_on_crops(crops, capsys):
    assert main(["score-real", "--positives", str(crops / "pos"), "--negatives", str(crops / "neg"),
                 "--detector", "default", "--detector", "paper-boxes"]) == 0
    table = capsys.readouterr().out
    assert "| default | pos | all |" in table and "| paper-boxes | neg | all |" in table


@pytest.mark.parametrize("make, args, named", [
    (None, ["--positives", "{t}/nope"], "nope"),
    ("badimg", ["--positives", "{t}/bad"], "x.png"),
    ("badlabel", ["--images", "{t}/img"], "a.txt"),
    ("nolabel", ["--images", "{t}/img"], "a.txt"),
    ("badxml", ["--images", "{t}/img"], "a.xml"),
    (None, ["--video", "{t}/clip.avi"], "clip.avi"),
    ("badclip", ["--video", "{t}/clip.avi"], "clip.avi"),
    (None, ["--positives", "{t}", "--detector", "nosuch"], "nosuch"),
    (None, ["--positives", "{t}", "--cascade", "{t}/none.xml"], "none.xml"),
])
def test_bad_input_exits_2_naming_the_file(tmp_path, capsys, make, args, named):
    img = np.zeros((40, 60, 3), np.uint8)
    if make == "badimg":
        (tmp_path / "bad").mkdir()
        (tmp_path / "bad" / "x.png").write_bytes(b"not a png")
    if make in ("badlabel", "nolabel", "badxml"):
        _write(tmp_path / "img" / "a.png", img)
        if make == "badlabel":
            (tmp_path / "img" / "a.txt").write_text("0 0.5 0.5 0.2\n")
        if make == "badxml":
            (tmp_path / "img" / "a.xml").write_text("<annotation><object>")
    if make == "badclip":
        (tmp_path / "clip.avi").write_bytes(b"\0" * 1000)
    out = tmp_path / "out"
    argv = ["score-real"] + [a.format(t=tmp_path) for a in args] + ["--out", str(out)]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and named in err[0], err
    assert not out.exists()
