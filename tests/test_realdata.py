"""Scoring detector blocks on real material (``matfly_core.vision.realdata``, ``score-real``).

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
from matfly_core.vision.realdata.scoring import SourceTally, match_boxes, rate, size_bin, score_samples
from matfly_core.vision.realdata.sources import Sample, place_crop, read_labelled_images, read_voc, read_yolo
from matfly_core.common.binomial import binomial_interval

PLUGIN = '''
import numpy as np

class Truthful:
    """The box a centred crop of width 96 has in a 400 x 300 frame, found from the frame."""
    name = "truthful"
    def reset(self):
        pass
    def detect(self, rgb):
        grey = rgb.astype(int).sum(axis=2)
        ys, xs = np.nonzero(np.abs(grey - grey[0, 0]) > 30)
        if not len(xs):
            return []
        return [(int(xs.min()), int(ys.min()), int(xs.max() - xs.min() + 1), int(ys.max() - ys.min() + 1))]

class Blind:
    name = "blind"
    def reset(self):
        pass
    def detect(self, rgb):
        return []

class Corner:
    name = "corner"
    def __init__(self, size=20):
        self.size = size
    def reset(self):
        pass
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
        _write(tmp_path / "cars" / f"car{i}.png", c)
    for i in range(5):
        _write(tmp_path / "road" / f"road{i}.png", rng.integers(118, 123, (64, 64, 3), dtype=np.uint8))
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
    assert s["boxes_off_car_per_frame_covering_a_car"] == 0.0     # (40, 0, 5, 5) and (1, 1, 4, 4) touch no car
    assert s["boxes_off_car_per_frame_on_no_car"] == pytest.approx(2 / 3)


def test_off_car_boxes_in_the_region_are_counted_apart_and_scale_with_the_frame():
    """A region (the left half, by construction): an off-car box centred in it and one centred
    outside; scaled to twice the width, the region and the boxes scale alike."""
    from matfly_core.vision.realdata.sources import scale_samples
    region = ((0, 0), (50, 0), (50, 100), (0, 100))
    sample = Sample(np.zeros((100, 100, 3), np.uint8), [(10, 10, 10, 10)], "a", region=region)
    boxes = [(10, 60, 10, 10), (70, 60, 10, 10)]          # centres (15, 65): in; (75, 65): out
    for smp, f in ((sample, 1), (next(scale_samples(iter([sample]), 200)), 2)):
        t = SourceTally(0.4)
        t.add(smp, [tuple(f * v for v in b) for b in boxes])
        s = t.summary()
        assert s["boxes_off_car_per_frame"] == 2 and s["boxes_off_car_per_frame_in_region"] == 1
    assert next(scale_samples(iter([sample]), 200)).region == ((0, 0), (100, 0), (100, 200), (0, 200))
    t = SourceTally(0.4)
    t.add(Sample(np.zeros((100, 100, 3), np.uint8), [], "b"), boxes)    # no region: the whole frame
    assert t.summary()["boxes_off_car_per_frame_in_region"] == 2


def test_off_car_boxes_split_into_loose_boxes_on_cars_and_boxes_on_none():
    """By construction: a box twice the car's size round it (IoU 0.25: off the car, covering
    it), a box round two cars, a box on a third of a car, a box on empty road."""
    cars = [(20, 20, 10, 10), (60, 20, 10, 10)]
    boxes = [(15, 15, 20, 20),          # round car 0, twice its size: IoU 0.25, covers it
             (55, 15, 20, 20),          # the same round car 1
             (10, 60, 10, 10)]          # road: touches no car
    t = SourceTally(0.4)
    t.add(Sample(np.zeros((100, 100, 3), np.uint8), cars, "a"), boxes)
    t.add(Sample(np.zeros((100, 100, 3), np.uint8), cars, "b"),
          [(18, 18, 54, 14),            # round both cars: IoU 0.13 with each, covers both
           (20, 20, 3, 10)])            # a third of car 0 inside a small box: IoU 0.3, covers too little
    s = t.summary()
    assert s["found"]["k"] == 0
    assert s["boxes_off_car_per_frame"] == pytest.approx(5 / 2)
    assert s["boxes_off_car_per_frame_covering_a_car"] == pytest.approx(3 / 2)
    assert s["boxes_off_car_per_frame_on_no_car"] == pytest.approx(2 / 2)


def test_score_real_crops_with_plugins(crops, plugin, tmp_path, capsys):
    out = tmp_path / "out"
    rc = main(["score-real", "--positives", str(crops / "cars"), "--negatives", str(crops / "road"),
               "--detector", f"{plugin}:Truthful", "--detector", f"{plugin}:Blind",
               "--detector", f"{plugin}:Corner(size=12)", "--out", str(out), "--quiet"])
    assert rc == 0
    res = json.loads((out / "score_real.json").read_text())
    d = res["detectors"]
    assert d[f"{plugin}:Truthful"]["cars"]["found"]["k"] == 6
    assert d[f"{plugin}:Truthful"]["road"]["car_free_with_box"]["k"] == 0
    assert d[f"{plugin}:Blind"]["cars"]["found"]["k"] == 0
    corner = d[f"{plugin}:Corner(size=12)"]
    assert corner["cars"]["boxes_off_car_per_frame"] == 1.0 and corner["road"]["car_free_with_box"]["k"] == 5
    assert res["settings"]["fill"] == "blur"


def test_score_real_built_in_detectors_run_on_crops(crops, tmp_path, capsys):
    """The default pipeline on the paper-set cascade file gives the figures of ``paper``."""
    from matfly_core.common.resources import data_file
    paper_xml = data_file("cascades/car_following_paper_400x300.xml")
    assert main(["score-real", "--positives", str(crops / "cars"), "--negatives", str(crops / "road"),
                 "--detector", "default", "--detector", "paper-boxes", "--detector", "paper",
                 "--detector", f"default:{paper_xml}", "--out", str(tmp_path / "o")]) == 0
    table = capsys.readouterr().out
    assert "| default | cars | all |" in table and "| paper-boxes | road | all |" in table
    res = json.loads((tmp_path / "o" / "score_real.json").read_text())["detectors"]
    assert res[f"default:{paper_xml.name}"] == res["paper"]


def test_the_textured_cascade_is_the_default_pipeline_on_its_own_shipped_file(crops, tmp_path):
    """``textured`` is the default detector's pipeline on the textured renders' cascade: the same
    figures as ``default:FILE`` on that file, another cascade than the default's."""
    from matfly_core.common.resources import data_file
    from matfly_core.vision.realdata.detectors import TEXTURED_DETECTOR_FILE, detector_by_spec
    xml = data_file(TEXTURED_DETECTOR_FILE)
    assert cv2.CascadeClassifier(str(xml)).getOriginalWindowSize() == (28, 24)
    assert xml.read_bytes() != data_file("cascades/car_following_400x300.xml").read_bytes()
    assert detector_by_spec("textured").name == "textured" and detector_by_spec("textured-boxes").name == "textured-boxes"
    assert main(["score-real", "--positives", str(crops / "cars"), "--negatives", str(crops / "road"),
                 "--detector", "textured", "--detector", "textured-boxes", "--detector", f"default:{xml}",
                 "--out", str(tmp_path / "o")]) == 0
    res = json.loads((tmp_path / "o" / "score_real.json").read_text())["detectors"]
    assert res[f"default:{xml.name}"] == res["textured"] and "textured-boxes" in res


def test_the_shipped_textured_cascade_was_built_by_its_recipe():
    """Its report (written by build_cascade.py) names the textured acquisition at the default's sizes
    and the default detector's training, seed 0: the recipe ``--variation textured`` runs."""
    import dataclasses
    from matfly_core.common.resources import data_file
    from matfly_core.detect.default import TRAINING
    from matfly_core.training.dataset import AcquireParams
    from matfly_core.vision.realdata.detectors import TEXTURED_DETECTOR_FILE
    rep = json.loads(data_file(TEXTURED_DETECTOR_FILE).with_suffix(".report.json").read_text())
    want = json.loads(json.dumps(dataclasses.asdict(AcquireParams(variation="textured"))))
    assert rep["dataset"]["params"] == want
    assert rep["settings"] == json.loads(json.dumps(TRAINING)) and rep["stop_reason"] == "6 stages trained"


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
    (None, ["--dashcam", "--track", "kcf-nope"], "kcf-nope"),
    (None, ["--dashcam", "--track", "camshift"], "--video"),
    ("clip", ["--video", "{t}/clip.avi", "--roi", "1,2,3"], "1,2,3"),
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
    if make == "clip":
        _synthetic_clip(tmp_path / "clip.avi", 5)
    out = tmp_path / "out"
    argv = ["score-real"] + [a.format(t=tmp_path) for a in args] + ["--out", str(out)]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and named in err[0], err
    assert not out.exists()


def _synthetic_clip(path: Path, n: int = 150) -> list[list[tuple]]:
    """A fixed camera over a textured road: a red and a blue rectangle drive across (the
    red one enters from the left edge, the blue one later), then the road stays empty (a
    background model takes whatever covers a pixel often for background: here a car covers
    one for about 10 of the 150 frames); returns the drawn boxes."""
    rng = np.random.default_rng(3)
    road = cv2.GaussianBlur(rng.integers(90, 140, (120, 160, 3), dtype=np.uint8), (5, 5), 0)
    vw = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"FFV1"), 25, (160, 120))
    drawn = []
    for i in range(n):
        img, boxes = road.copy(), []
        for (x0, y, w, h, v, colour, start) in ((-30, 30, 30, 20, 3, (220, 30, 30), 0),
                                                 (-28, 75, 28, 22, 4, (30, 60, 220), 15)):
            x = x0 + v * (i - start)
            if i >= start and x + w > 0 and x < 160:
                cv2.rectangle(img, (x, y), (x + w - 1, y + h - 1), colour, -1)
                bx0, bx1 = max(x, 0), min(x + w, 160)
                boxes.append((bx0, y, bx1 - bx0, h))
        vw.write(cv2.cvtColor(img, cv2.COLOR_RGB2BGR))
        drawn.append(boxes)
    vw.release()
    return drawn


def test_background_model_finds_the_moving_rectangles(tmp_path):
    from matfly_core.vision.realdata.clip_truth import moving_boxes
    from matfly_core.vision.track import iou
    clip = tmp_path / "clip.avi"
    drawn = _synthetic_clip(clip)
    from matfly_core.vision.realdata.clip_truth import BackgroundParams
    for method in ("mog2",):     # KNN keeps learning at rate 0: see clip_truth's doc
        found = moving_boxes(clip, BackgroundParams(method=method, min_area_px=60))
        assert len(found) == len(drawn)
        whole = [[d for d in ds if d[0] >= 2 and d[0] + d[2] <= 158] for ds in drawn]   # not cut by the edge
        good = sum(1 for ds, fs in zip(whole, found) for d in ds if any(iou(d, f) >= 0.8 for f in fs))
        total = sum(len(ds) for ds in whole)
        assert total > 50 and good >= 0.95 * total, (method, good, total)


def test_score_real_clip_with_tracker_and_contact_sheet(tmp_path, plugin, capsys):
    clip = tmp_path / "clip.avi"
    drawn = _synthetic_clip(clip)
    out = tmp_path / "out"
    assert main(["score-real", "--video", str(clip), "--detector", f"{plugin}:Blind", "--min-car-px", "20",
                 "--track", "camshift", "--out", str(out)]) == 0
    res = json.loads((out / "score_real.json").read_text())
    blind = res["detectors"][f"{plugin}:Blind"]["clip.avi"]
    inside = sum(1 for ds in drawn for x, y, w, h in ds if x >= 2 and x + w <= 158)
    assert blind["found"]["k"] == 0 and 0.9 * inside <= blind["found"]["n"] <= inside, (blind["found"], inside)
    tr = res["tracking"]["clip.avi"]
    assert tr["cars"] == 2 and tr["frames_on_car"]["rate"] >= 0.9 and tr["identity_switches"] == 0
    sheet = cv2.imread(res["contact_sheets"]["clip.avi"])
    assert sheet is not None and sheet.shape[1] == 4 * 160
    assert "| clip.avi | camshift | 2 |" in capsys.readouterr().out


def test_score_real_scores_several_trackers_in_one_run(tmp_path, plugin, capsys):
    clip = tmp_path / "clip.avi"
    _synthetic_clip(clip)
    out = tmp_path / "out"
    assert main(["score-real", "--video", str(clip), "--detector", f"{plugin}:Blind", "--min-car-px", "20",
                 "--track", "camshift", "--track", "mosse", "--out", str(out)]) == 0
    res = json.loads((out / "score_real.json").read_text())
    by = res["tracking_by_tracker"]
    assert set(by) == {"camshift", "mosse"} and res["tracking"] == by["camshift"]    # the first, as with one
    assert by["mosse"]["clip.avi"]["tracker"] == "mosse" and by["mosse"]["clip.avi"]["ms_per_frame"] > 0
    text = capsys.readouterr().out
    assert "| clip.avi | camshift | 2 |" in text and "| clip.avi | mosse | 2 |" in text
    assert text.count("| clip | tracker |") == 1                                   # one table, a row each


def test_tracker_by_name_names_the_allowed():
    from matfly_core.vision.realdata.tracking import tracker_by_name
    from matfly_core.blocks import check_block
    from matfly_core.vision.trackers import tracker_names
    for name in tracker_names():               # the flights' trackers, every one
        check_block(tracker_by_name(name), "tracker")
    with pytest.raises(ValueError, match="allowed: camshift"):
        tracker_by_name("kcf-nope")


def test_a_generic_folder_is_named_with_its_parent(tmp_path):
    from matfly_core.vision.realdata.cli import source_name
    assert source_name(tmp_path / "drone_set" / "images") == "drone_set/images"
    assert source_name(tmp_path / "kitti_crops") == "kitti_crops"


def test_scale_samples_scales_frames_and_boxes():
    from matfly_core.vision.realdata.sources import scale_samples
    s = Sample(np.zeros((600, 800, 3), np.uint8), [(100, 100, 200, 100)], "x", [(10, 10, 20, 20)])
    (t,) = scale_samples(iter([s]), 400)
    assert t.rgb.shape == (300, 400, 3) and t.cars == [(50, 50, 100, 50)] and t.ignore == [(5, 5, 10, 10)]


def test_the_shipped_dashcam_material_and_its_boxes(capsys, tmp_path):
    """The MIT photos ship with the package, with their licence; every car boxed in the
    label files (counted in their text) is scored; difficult ones are not."""
    import re
    from matfly_core.vision.realdata.shipped import dashcam_clip, dashcam_labels, dashcam_license, dashcam_photos
    assert "MIT" in dashcam_license().read_text() or "Permission is hereby granted" in dashcam_license().read_text()
    assert len(list(dashcam_photos().glob("test*.jpg"))) == 6 and dashcam_clip().is_file()
    texts = [p.read_text() for p in sorted(dashcam_labels().glob("*.xml"))]
    n_cars = sum(len(re.findall(r"<difficult>0</difficult>", t)) for t in texts)
    assert len(texts) == 6 and n_cars == 9
    assert main(["score-real", "--dashcam", "--frame-width", "400", "--detector", "default",
                 "--out", str(tmp_path), "--quiet"]) == 0
    res = json.loads((tmp_path / "score_real.json").read_text())
    s = res["detectors"]["default"]["udacity_dashcam"]
    assert s["frames"] == 6 and s["found"]["n"] == n_cars


def test_same_files_same_bytes(crops, tmp_path):
    outs = []
    for k in range(2):
        out = tmp_path / f"out{k}"
        assert main(["score-real", "--positives", str(crops / "cars"), "--negatives", str(crops / "road"),
                     "--detector", "default", "--out", str(out), "--quiet"]) == 0
        outs.append((out / "score_real.json").read_bytes())
    assert outs[0] == outs[1]


def test_package_names_resolve_and_the_cli_module_stays_light():
    import importlib
    import subprocess
    import matfly_core.vision.realdata as rd
    for name in rd.__all__:
        assert getattr(rd, name) is getattr(importlib.import_module(f"matfly_core.vision.realdata.{rd._WHERE[name]}"), name)
    code = "import sys, matfly_core.vision.realdata.cli; print('cv2' in sys.modules, 'matfly_core.sweep' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    assert out == ["False", "False"]


def test_out_follows_the_output_rule(crops, tmp_path, capsys):
    """A folder of other files is refused (exit 2, untouched); an earlier score-real's is replaced."""
    other = tmp_path / "other"
    other.mkdir()
    (other / "notes.txt").write_text("mine")
    argv = ["score-real", "--positives", str(crops / "cars"), "--detector", "default", "--quiet"]
    assert main(argv + ["--out", str(other)]) == 2
    assert sorted(p.name for p in other.iterdir()) == ["notes.txt"]
    assert "notes.txt" in capsys.readouterr().err
    out = tmp_path / "scores"
    assert main(argv + ["--out", str(out)]) == 0 and main(argv + ["--out", str(out)]) == 0
    assert (out / "score_real.json").is_file()
