"""The train / compare-detectors commands on a toy dataset: the XML they write loads in
cv2.CascadeClassifier (the reference reader), HOG files load in cv2.HOGDescriptor, and bad
input exits with code 2 and one error line, leaving no output file."""
import json

import cv2
import pytest

from matfly_core.cli import main
from matfly_core.detect.cli import DEFAULT_WINDOW, parse_window, split_frames
from matfly_core.detect.hog import HogParams, hog_window
from matfly_core.detect.synthetic import write_synthetic_dataset


@pytest.fixture(scope="module")
def toy(tmp_path_factory):
    return write_synthetic_dataset(tmp_path_factory.mktemp("toycli"), n_pos=30, n_neg=20, seed=3)


def test_train_haar_writes_loadable_xml_and_report(toy, tmp_path):
    out = tmp_path / "haar.xml"
    rc = main(["train", str(toy), "--feature", "haar", "--stages", "2", "--window", "24x16", "--pool", "800",
               "--max-neg", "150", "--seed", "1", "--out", str(out)])
    assert rc == 0
    assert not cv2.CascadeClassifier(str(out)).empty()
    rep = json.loads(out.with_suffix(".report.json").read_text())
    assert rep["pool_size"] == 800 and len(rep["stages"]) >= 1


def test_train_hog_writes_loadable_file(toy, tmp_path):
    out = tmp_path / "hog.xml"
    assert main(["train", str(toy), "--feature", "hog", "--window", "24x16", "--max-neg", "150", "--out", str(out)]) == 0
    h = cv2.HOGDescriptor()
    assert h.load(str(out)) and len(h.svmDetector) == h.getDescriptorSize() + 1


def test_bad_input_exits_2_without_output(toy, tmp_path, capsys):
    out = tmp_path / "x.xml"
    assert main(["train", str(tmp_path / "nope"), "--out", str(out)]) == 2
    assert main(["train", str(toy), "--feature", "sift", "--out", str(out)]) == 2
    assert main(["train", str(toy), "--window", "48by32", "--out", str(out)]) == 2
    assert main(["train", str(toy), "--window", "300x200", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("error:") == 4
    assert not out.exists()


def test_helpers():
    assert parse_window("48x32") == (48, 32)
    with pytest.raises(ValueError):
        parse_window("4x3")
    tr, te = split_frames([f"p{i}" for i in range(50)], 0.2, 0)
    assert len(te) == 10 and not tr & te and split_frames([f"p{i}" for i in range(50)], 0.2, 0)[1] == te


def test_hog_beside_the_default_cascade_window(toy, tmp_path):
    # a cascade window off HOG's 8-px grid (44x24) is grown to the smallest valid one,
    # which cv2.HOGDescriptor (the reference) then reports; the default (40x24) is on it
    assert hog_window(DEFAULT_WINDOW) == DEFAULT_WINDOW == (40, 24)
    assert hog_window((44, 24)) == (48, 24)
    assert hog_window((48, 32)) == (48, 32) and hog_window((17, 25)) == (24, 32)
    with pytest.raises(ValueError):
        HogParams(window=(44, 24))
    out = tmp_path / "hog.xml"
    assert main(["train", str(toy), "--feature", "hog", "--window", "44x24", "--max-neg", "150",
                 "--out", str(out)]) == 0
    h = cv2.HOGDescriptor()
    assert h.load(str(out)) and tuple(h.winSize) == (48, 24)


def test_compare_detectors_table_with_stage_counts_and_refined_hits(toy, tmp_path, capsys):
    # toy frames from every view (--min-beta-eval 0); the table's rows must be the runs asked
    out = tmp_path / "cmp"
    rc = main(["compare-detectors", str(toy), "--runs", "haar:truth,haar:truth:1,hog:truth", "--stages", "2",
               "--window", "24x16", "--pool", "800", "--max-neg", "150", "--holdout", "0.3",
               "--min-beta-eval", "0", "--min-beta", "0", "--views", "3", "--view-conditions", "blue,white",
               "--out", str(out)])
    assert rc == 0
    res = json.loads((out / "compare.json").read_text())["results"]
    for r in res:                 # flight-like views: per condition and sector
        assert set(r["views"]["conditions"]) == {"blue", "white"}
        assert sum(s["n"] for s in r["views"]["conditions"]["white"]["sectors"].values()) == 3
        assert 0 <= r["views"]["negatives"]["blue_noisy"]["false_box_rate"] <= 1
    assert [(r["detector"], r["stages"]) for r in res][1:] == [("haar", 1), ("hog", None)]
    assert 1 <= res[0]["stages"] <= 2
    for r in res:
        assert 0 <= r["hit_rate"] <= 1 and 0 <= r["hit_rate_refined"] <= 1
        assert r["false_box_rate_neg_refined"] == r["false_box_rate_neg"]   # refinement never adds a box
    assert (out / "haar_truth.xml").is_file() and (out / "haar_truth_1st.xml").is_file()
    assert json.loads((out / "haar_truth.report.json").read_text())["stages"]
    assert main(["compare-detectors", str(toy), "--runs", "hog:truth", "--window", "24x16", "--max-neg", "150",
                 "--holdout", "0.3", "--min-beta-eval", "0", "--min-beta", "0", "--views", "0", "--out", str(out)]) == 0
    assert sorted(p.name for p in out.iterdir()) == [".matfly-output.json", "compare.json", "hog_truth.report.json",
                                                     "hog_truth.xml"]     # the marker: a rerun may replace it
    for bad in ("haar:truth:0", "haar:truth:x", "sift:truth", "haar:auto:2:3"):
        assert main(["compare-detectors", str(toy), "--runs", bad, "--out", str(tmp_path / "bad")]) == 2
    assert capsys.readouterr().err.count("FEATURE:LABELS[:STAGES]") == 4
    assert main(["compare-detectors", str(toy), "--view-conditions", "purple", "--out", str(tmp_path / "bad")]) == 2
    assert main(["compare-detectors", str(toy), "--paper-set", str(toy), "--out", str(tmp_path / "bad")]) == 2
    assert not (tmp_path / "bad").exists()
