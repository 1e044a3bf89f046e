"""Tests of matfly_core.training.labelling: thresholds, component labelling, blob choice, scoring.

Independent references: literal re-readings of the algorithms written here (BTH from the
description by dos Anjos & Shahbazkia, Otsu by exhaustive between-class variance), OpenCV
(connected components), scipy (hole filling), analytic boxes of synthetic images.
"""
from __future__ import annotations

import csv
import json

import cv2
import numpy as np
import pytest
from scipy import ndimage

from matfly_core.training import labelling as L
from matfly_core.cli import main


# ------------------------------------------------------------------ references
def bth_reference(hist: np.ndarray) -> int:
    """BTH read literally: weigh both sides of the middle of [start, end] from scratch at
    every step, drop the outermost bin of the heavier side, stop when the ends meet."""
    h = np.asarray(hist, dtype=np.int64)
    nz = np.flatnonzero(h)
    s, e = int(nz[0]), int(nz[-1])
    while s < e:
        m = (s + e) // 2
        left, right = h[s:m + 1].sum(), h[m + 1:e + 1].sum()
        if right > left:
            e -= 1
        else:
            s += 1
    return (s + e) // 2


def otsu_reference(gray: np.ndarray) -> int:
    """Otsu by brute force: the t maximising the between-class variance of g <= t vs g > t."""
    h = np.bincount(gray.ravel(), minlength=256).astype(float)
    lv = np.arange(256)
    best, best_t = -1.0, 0
    for t in range(255):
        w0, w1 = h[:t + 1].sum(), h[t + 1:].sum()
        if w0 == 0 or w1 == 0:
            continue
        m0 = (h[:t + 1] * lv[:t + 1]).sum() / w0
        m1 = (h[t + 1:] * lv[t + 1:]).sum() / w1
        v = w0 * w1 * (m0 - m1) ** 2
        if v > best + 1e-9:
            best, best_t = v, t
    return best_t


def same_partition(a: np.ndarray, b: np.ndarray) -> bool:
    """Two label images describe the same regions (labels may be permuted; 0 = background)."""
    if not np.array_equal(a == 0, b == 0):
        return False
    pairs = np.unique(np.stack([a.ravel(), b.ravel()], axis=1), axis=0)
    return len(np.unique(pairs[:, 0])) == len(pairs) == len(np.unique(pairs[:, 1]))


def scene(road=55, car_dark=30, car_bright=75, grass=95, sky=205, H=150, W=200):
    """A synthetic positive: sky on top, grass, a road band across the middle, and a car
    made of a dark lower half and a bright upper half (darker and brighter than the road)
    at the image centre. Returns (rgb, truth box)."""
    g = np.full((H, W), grass, np.uint8)
    g[:30] = sky
    g[60:110] = road
    x, y, w, h = 80, 62, 40, 26
    g[y:y + h // 2, x:x + w] = car_bright
    g[y + h // 2:y + h, x:x + w] = car_dark
    return np.repeat(g[..., None], 3, axis=2), (x, y, w, h)


# ------------------------------------------------------------------ grayscale / thresholds
def test_gray_uses_bt601_weights():
    rng = np.random.default_rng(0)
    rgb = rng.integers(0, 256, (20, 30, 3), dtype=np.uint8)
    ref = 0.299 * rgb[..., 0] + 0.587 * rgb[..., 1] + 0.114 * rgb[..., 2]
    assert np.abs(L.to_gray(rgb).astype(float) - ref).max() <= 1.0


def test_bth_matches_literal_reading_on_random_histograms():
    rng = np.random.default_rng(1)
    for _ in range(200):
        h = np.zeros(256, np.int64)
        for _ in range(rng.integers(1, 4)):   # a few modes
            c, s, n = rng.uniform(10, 245), rng.uniform(2, 30), rng.integers(100, 5000)
            v = np.clip(np.round(rng.normal(c, s, n)), 0, 255).astype(int)
            h += np.bincount(v, minlength=256)
        assert L.balanced_histogram_threshold(h) == bth_reference(h)


def test_bth_separates_two_equal_modes_and_single_level():
    h = np.zeros(256, np.int64)
    h[40:60] = 100
    h[180:200] = 100
    t = L.balanced_histogram_threshold(h)
    assert 59 <= t < 180
    one = np.zeros(256, np.int64)
    one[77] = 5
    assert L.balanced_histogram_threshold(one) == 77
    with pytest.raises(ValueError):
        L.balanced_histogram_threshold(np.zeros(256))


def test_otsu_matches_brute_force():
    rng = np.random.default_rng(2)
    for _ in range(10):
        g = np.clip(np.concatenate([rng.normal(rng.uniform(20, 100), 10, 2000),
                                    rng.normal(rng.uniform(130, 230), 15, 3000)]), 0, 255)
        g = np.round(g).astype(np.uint8).reshape(50, 100)
        assert abs(L.otsu_threshold(g) - otsu_reference(g)) <= 1
        assert L.multilevel_thresholds(g, "otsu", levels=1)[0] == L.otsu_threshold(g)


def test_multilevel_thresholds_split_every_distinct_class():
    rgb, _ = scene()
    ts = L.multilevel_thresholds(L.to_gray(rgb), "bth", levels=7, min_split=12)
    bands = L.band_image(L.to_gray(rgb), ts)
    levels = [30, 55, 75, 95, 205]          # each gray of the scene in its own band
    assert len({int(bands[L.to_gray(rgb) == v][0]) for v in levels}) == 5
    assert L.multilevel_thresholds(L.to_gray(rgb), "fixed") == [99]


# ------------------------------------------------------------------ components, masks
def test_two_pass_labelling_equals_opencv_on_random_images():
    rng = np.random.default_rng(3)
    for k in range(30):
        m = rng.random((rng.integers(5, 40), rng.integers(5, 40))) < rng.uniform(0.2, 0.7)
        n_ref, ref = cv2.connectedComponents(m.astype(np.uint8), connectivity=8)
        n, ours = L.label_components_two_pass(m)
        assert n == n_ref
        assert same_partition(ours, ref)


def test_two_pass_joins_diagonal_neighbours():
    m = np.eye(6, dtype=bool) | np.eye(6, dtype=bool)[::-1]   # an X: one 8-connected blob
    n, lab = L.label_components_two_pass(m)
    assert n == 2 and set(np.unique(lab[m])) == {1}


def test_fill_holes_equals_scipy():
    rng = np.random.default_rng(4)
    for _ in range(30):
        m = rng.random((30, 40)) < rng.uniform(0.3, 0.8)
        assert np.array_equal(L.fill_holes(m), ndimage.binary_fill_holes(m))


def test_clear_border_keeps_only_inner_regions():
    b = np.zeros((20, 20), np.uint8)
    b[5:9, 5:9] = 1          # inner region of band 1
    b[0:4, 12:16] = 1        # band 1 touching the top border
    b[12:16, 3:6] = 2        # inner region of band 2
    fg = L.clear_border(b)
    expected = np.zeros_like(fg)
    expected[5:9, 5:9] = True
    expected[12:16, 3:6] = True
    assert np.array_equal(fg, expected)


def test_centre_rule_decides_the_side():
    g = np.full((60, 80), 200, np.uint8)
    g[20:40, 30:50] = 20                 # dark object at the centre
    assert L.decide_foreground(g, 100) == "dark"
    assert L.decide_foreground(255 - g, 100) == "bright"


# ------------------------------------------------------------------ whole pipeline
def test_pipeline_finds_a_two_tone_car_exactly():
    rgb, truth = scene()
    for method in ("bth", "otsu"):
        res = L.label_image(rgb, L.LabelParams(method=method))
        assert res.found and res.box == truth, method
        cx, cy = res.centroid
        assert abs(cx - (truth[0] + truth[2] / 2)) < 1 and abs(cy - (truth[1] + truth[3] / 2)) < 1


def test_paper_two_class_pipeline_cannot_separate_a_two_tone_car():
    # the car is darker AND brighter than the road: one threshold gives half a car at best
    rgb, truth = scene()
    res = L.label_image(rgb, L.LabelParams.paper("bth"))
    assert L.iou(res.box, truth) < 0.8


def test_nothing_in_the_middle_is_not_found():
    g = np.full((150, 200), 95, np.uint8)
    g[:30] = 205
    res = L.label_image(np.repeat(g[..., None], 3, 2))
    assert not res.found and res.box is None


def test_params_are_checked():
    with pytest.raises(ValueError, match="method"):
        L.LabelParams(method="magic")
    with pytest.raises(ValueError, match="min_area_frac"):
        L.LabelParams(min_area_frac=0.5, max_area_frac=0.1)
    with pytest.raises(ValueError, match="levels"):
        L.LabelParams(levels=0)


def test_iou_analytic():
    assert L.iou((0, 0, 10, 10), (5, 0, 10, 10)) == pytest.approx(50 / 150)
    assert L.iou((0, 0, 10, 10), None) == 0.0
    assert L.iou((0, 0, 4, 4), (10, 10, 2, 2)) == 0.0


# ------------------------------------------------------------------ dataset level
def make_dataset(root, n=6, fail=(2,)):
    """A folder with n synthetic positives (frames in ``fail`` hold no car) and their truth."""
    (root / "positives").mkdir(parents=True)
    rows = []
    for k in range(n):
        rgb, box = scene()
        if k in fail:
            rgb[60:110] = 55
        cv2.imwrite(str(root / f"positives/{k:06d}.png"), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
        rows.append([f"positives/{k:06d}.png", k, *box])
    with open(root / "labels_truth.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["path", "index", "x", "y", "w", "h"])
        w.writerows(rows)
    return root


def test_label_dataset_csv_and_scores(tmp_path):
    root = make_dataset(tmp_path / "ds")
    rows = L.label_dataset(root, progress=False, workers=1)
    assert [r["found"] for r in rows] == [True, True, False, True, True, True]
    with open(root / "labels_auto.csv") as f:
        got = list(csv.reader(f))
    assert got[0] == ["path", "x", "y", "w", "h", "cx", "cy", "found"]
    assert got[3][1:] == ["", "", "", "", "", "", "0"]
    assert got[1][:5] == ["positives/000000.png", "80", "62", "40", "26"]
    s = L.score_labels(root, ["bth"], progress=False)["methods"]["bth"]
    assert s["missed"] == 1 and s["first_failed_index"] == 2
    assert s["miss_rate"] == pytest.approx(1 / 6)
    assert s["iou_found_median"] == pytest.approx(1.0)
    assert s["iou_mean"] == pytest.approx(5 / 6)


def test_reuse_previous_hides_the_failure_but_not_from_the_score(tmp_path):
    root = make_dataset(tmp_path / "ds")
    rows = L.label_dataset(root, L.LabelParams(reuse_previous=True), progress=False, workers=1)
    assert rows[2]["box"] == rows[1]["box"] and not rows[2]["found"] and rows[2]["reused"]
    truth = L.read_boxes_csv(root / "labels_truth.csv")
    s = L.score_rows(L.read_boxes_csv(root / "labels_auto.csv"), truth)
    assert s["missed"] == 1   # still counted as a failure


def test_workers_do_not_change_the_labels(tmp_path):
    root = make_dataset(tmp_path / "ds", n=70, fail=(5, 66))
    L.label_dataset(root, progress=False, workers=1)
    one = (root / "labels_auto.csv").read_bytes()
    L.label_dataset(root, progress=False, workers=2)
    assert (root / "labels_auto.csv").read_bytes() == one


def test_missing_or_corrupt_image_is_a_clear_error_and_writes_nothing(tmp_path):
    root = make_dataset(tmp_path / "a")
    (root / "positives/000003.png").unlink()
    with pytest.raises(ValueError, match="missing"):
        L.label_dataset(root, progress=False, workers=1)
    assert not (root / "labels_auto.csv").exists()
    root = make_dataset(tmp_path / "b")
    (root / "positives/000004.png").write_bytes(b"not a png")
    with pytest.raises(ValueError, match="cannot be read"):
        L.label_dataset(root, progress=False, workers=1)
    assert not list(root.glob("labels_auto*"))


def test_cli_label_and_score(tmp_path, capsys):
    root = make_dataset(tmp_path / "ds")
    assert main(["label", str(root), "--method", "bth", "--quiet"]) == 0
    assert (root / "labels_auto_bth.csv").is_file() and not (root / "labels_auto.csv").exists()
    assert main(["label", str(root), "--quiet"]) == 0       # the default method writes the trainer's file too
    assert (root / "labels_auto_otsu.csv").read_bytes() == (root / "labels_auto.csv").read_bytes()
    assert main(["score-labels", str(root), "--methods", "bth,otsu", "--quiet"]) == 0
    out = capsys.readouterr().out
    assert "miss rate" in out and "paper" in out
    scores = json.loads((root / "scores.json").read_text())
    assert set(scores["methods"]) == {"bth", "otsu"}
    assert main(["label", str(tmp_path / "nowhere"), "--quiet"]) == 2


# ------------------------------------------------------------ noise and colour
def test_median_denoise_is_scipys_median_filter():
    """Independent reference: scipy.ndimage.median_filter (same window, mirrored edges)."""
    from scipy import ndimage
    g = np.random.default_rng(3).integers(0, 256, (40, 60)).astype(np.uint8)
    ours = L.denoise_gray(g, "median", 3)
    ref = ndimage.median_filter(g, size=3, mode="mirror")
    assert np.array_equal(ours[1:-1, 1:-1], ref[1:-1, 1:-1])
    assert np.array_equal(L.denoise_gray(g, "none", 3), g)
    with pytest.raises(ValueError, match="denoise"):
        L.LabelParams(denoise="gauss")
    with pytest.raises(ValueError, match="odd"):
        L.LabelParams(denoise_px=4)


def test_value_channel_is_the_largest_of_rgb():
    rgb = np.random.default_rng(4).integers(0, 256, (5, 7, 3)).astype(np.uint8)
    assert np.array_equal(L.channel_image(rgb, "value"), rgb.max(axis=2))
    assert np.array_equal(L.channel_image(rgb, "gray"), L.to_gray(rgb))
    with pytest.raises(ValueError, match="channels"):
        L.LabelParams(channels=("hue",))


def test_a_paint_of_the_asphalts_gray_is_found_in_the_value_channel():
    """Analytic case: a red car (184, 10, 10) whose gray (0.299 R + 0.587 G + 0.114 B = 62)
    is the asphalt's: the gray image is one flat level (nothing to threshold), the value
    channel max(R, G, B) shows the car at 184 on 66; the truth is the painted rectangle."""
    rgb = np.zeros((150, 200, 3), np.uint8)
    rgb[:] = (62, 62, 66)
    rgb[55:95, 70:130] = (184, 10, 10)
    assert len(np.unique(L.to_gray(rgb))) == 1
    assert L.label_image(rgb, L.LabelParams(channels=("gray",))).box is None
    res = L.label_image(rgb, L.LabelParams())
    assert res.channel == "value" and res.box == (70, 55, 60, 40)


def test_noise_is_repaired_by_the_median_step():
    """Sensor noise sigma 6 and blur 1 px on hemisphere views of the blue car (beta 70 deg,
    16 azimuths): with the median step nearly every box overlaps the renderer's box
    (IoU > 0.5 in 14 or more, median > 0.75); without it half of them do not, and the
    paper's two-class BTH finds almost none."""
    from matfly_core.rendering.camera import Camera
    from matfly_core.training.dataset import car_sphere, positive_camera
    from matfly_core.rendering.render import Effects, render
    from matfly_core.scenario.scene import default_world
    w = default_world(0)
    centre, _ = car_sphere(w)
    frames = []
    for k in range(16):
        cam = positive_camera(Camera(400, 300), 2 * np.pi * k / 16, np.radians(70), 15.0, centre)
        fr = render(w, cam, Effects(noise_sigma=6, blur_sigma=1, seed=k))
        frames.append((fr.rgb, fr.bbox(w.object_ids["car"])))

    def ious(params):
        out = []
        for rgb, truth in frames:
            box = L.label_image(rgb, params).box
            out.append(0.0 if box is None else L.iou(box, truth))
        return np.array(out)

    default, raw = ious(L.LabelParams()), ious(L.LabelParams(denoise="none"))
    assert np.sum(default > 0.5) >= 14 and np.median(default) > 0.75
    assert np.sum(raw > 0.5) <= 10 and np.median(raw) < np.median(default) - 0.2
    assert np.sum(ious(L.LabelParams.paper()) > 0.5) <= 3


def test_scores_split_by_condition():
    truth = [{"path": f"p{i}", "box": (0, 0, 10, 10), "paint": p, "body": b, "noise_sigma": n}
             for i, (p, b, n) in enumerate([("red", "suv", "0"), ("red", "sedan", "5"), ("white", "suv", "2")])]
    auto = [{"path": "p0", "box": (0, 0, 10, 10), "found": 1}, {"path": "p1", "box": None, "found": 0},
            {"path": "p2", "box": (0, 0, 10, 5), "found": 1}]
    by = L.score_by_condition(auto, truth)
    assert by["paint"]["red"]["missed"] == 1 and by["paint"]["red"]["n"] == 2
    assert by["paint"]["white"]["iou_median"] == pytest.approx(0.5)
    assert by["noise"]["clean"]["n"] == 1 and by["noise"]["noise 4-8+"]["missed"] == 1
    assert set(by["body"]) == {"suv", "sedan"}
    assert L.score_by_condition(auto, [{"path": "p", "box": None}]) == {}
