"""The convolutional family: its network as OpenCV's DNN module runs it, its score map's
boxes, its training and export, its name.

References: a forward pass written here in numpy (the contrast stage by reflected padding and a
direct convolution, the layers by direct convolution and max pooling) from the weights read out
of the ONNX file, against OpenCV's (``sepFilter2D`` then ``cv2.dnn``) on the shipped network; the box of a
score-map cell worked out by hand from the stride and the pyramid's factor; PyTorch's own
forward pass (its contrast stage inside) against OpenCV's on the exported file; the same seed twice for the same
bytes. The training tests need PyTorch (``environment-train.txt``): they skip without it, and
fail under ``MATFLY_REQUIRE_TORCH=1``, as in CI.
"""
from __future__ import annotations

import json
import os

import cv2
import numpy as np
import pytest

from matfly_core.detect.cnn_pyramid import (CNN_LAYERS, CNN_WINDOW, STRIDE, CnnPyramidDetector, cnn_windows,
                                            contrast_normalised, gaussian_kernel, load_cnn, network_input,
                                            onnx_weights)
from matfly_core.detect.hog_pyramid import PyramidParams


def _conv(a: np.ndarray, w: np.ndarray) -> np.ndarray:
    """Direct 'valid' convolution (cross-correlation, as every deep-learning library) of a (C, H, W) by w (O, C, kh, kw)."""
    from numpy.lib.stride_tricks import sliding_window_view
    patches = sliding_window_view(a, w.shape[2:], axis=(1, 2))                 # (C, H', W', kh, kw)
    return np.einsum("chwij,ocij->ohw", patches, w)


def _numpy_forward(weights: dict, x: np.ndarray) -> np.ndarray:
    """The network of CNN_LAYERS on x (H, W) float32, in plain numpy: the second implementation."""
    a = x[None].astype(np.float64)                      # (C, H, W)
    names = sorted({k.split(".")[0] for k in weights if ".blur." not in k}, key=int)
    convs = [spec for spec in CNN_LAYERS if spec[0] == "conv"]
    ci = 0
    for spec in CNN_LAYERS:
        if spec[0] == "contrast":
            _, sigma, size, floor = spec
            g = gaussian_kernel(sigma, size).astype(np.float64)[None, None]

            def blur(v, g=g, r=size // 2):
                return _conv(np.pad(v, ((0, 0), (r, r), (r, r)), mode="reflect"), g)
            d = a - blur(a)
            a = d / np.sqrt(blur(d * d) + floor ** 2)
            continue
        if spec[0] == "pool":
            C, H, W = a.shape
            a = a[:, :H // 2 * 2, :W // 2 * 2].reshape(C, H // 2, 2, W // 2, 2).max(axis=(2, 4))
            continue
        _, c_in, c_out, (kh, kw), pad = spec
        w, b = weights[f"{names[ci]}.weight"].astype(np.float64), weights[f"{names[ci]}.bias"].astype(np.float64)
        assert w.shape == (c_out, c_in, kh, kw)
        if pad:
            a = np.pad(a, ((0, 0), (pad, pad), (pad, pad)))
        a = _conv(a, w) + b[:, None, None]
        if spec is not convs[-1]:
            a = np.maximum(a, 0.0)
        ci += 1
    return a[0]


def _shipped():
    from matfly_core.common.resources import data_file
    from matfly_core.vision.realdata.detectors import CNN_DETECTOR_FILE
    return data_file(CNN_DETECTOR_FILE)


def test_opencv_runs_the_shipped_network_as_numpy_does():
    path = _shipped()
    weights = onnx_weights(path)
    net = load_cnn(path)
    rng = np.random.default_rng(3)
    for h, w in ((24, 32), (61, 90)):                  # one window; a level of several windows
        gray = rng.integers(0, 256, (h, w)).astype(np.uint8)
        net.setInput(contrast_normalised(network_input(gray)[0, 0])[None, None])
        got = np.asarray(net.forward())[0, 0]
        want = _numpy_forward(weights, network_input(gray)[0, 0])
        assert got.shape == want.shape == ((h // 8) - 2, (w // 8) - 3)
        np.testing.assert_allclose(got, want, rtol=1e-4, atol=1e-4)


@pytest.mark.parametrize("shifts", [1, 2])
def test_a_score_map_cell_is_the_window_at_its_stride(shifts):
    """A map with one cell (i, j) above the threshold, on a level of factor f shifted by (ox, oy)
    px, gives the box ((8 j + ox) / f, (8 i + oy) / f, 32 / f, 24 / f) in the image (by hand)."""
    gray = np.zeros((300, 400), np.uint8)
    params = PyramidParams(min_width=24, scale_step=1.2)
    calls, want = [], []
    level_sizes = []
    f = CNN_WINDOW[0] / 24
    while 400 * f >= CNN_WINDOW[0] and 300 * f >= CNN_WINDOW[1]:
        level_sizes.append((int(round(400 * f)), int(round(300 * f))))
        f /= 1.2
    offsets = [(ox, oy) for oy in range(0, STRIDE, STRIDE // shifts) for ox in range(0, STRIDE, STRIDE // shifts)]
    for w, h in level_sizes:
        for ox, oy in offsets:
            if h - oy >= CNN_WINDOW[1] and w - ox >= CNN_WINDOW[0]:
                rows, cols = (h - oy) // 8 - 2, (w - ox) // 8 - 3
                i, j = min(2, rows - 1), min(3, cols - 1)
                want.append(((8 * j + ox) * 400 / w, (8 * i + oy) * 300 / h, CNN_WINDOW[0] * 400 / w,
                             CNN_WINDOW[1] * 300 / h))

    def one_cell(part):
        h, w = part.shape
        m = np.full((h // 8 - 2, w // 8 - 3), -5.0, np.float32)
        m[min(2, m.shape[0] - 1), min(3, m.shape[1] - 1)] = 1.0 + len(calls)
        calls.append((w, h))
        return m

    boxes, scores = cnn_windows(None, gray, params, score_map=one_cell, shifts=shifts)
    assert level_sizes[0] == (533, 400)                    # the first level: a 24 px car -> 32 px
    assert len(calls) == len(want) == len(boxes)
    np.testing.assert_allclose(boxes, np.array(want))
    np.testing.assert_allclose(scores, 1.0 + np.arange(len(calls)))
    with pytest.raises(ValueError, match="shifts"):
        cnn_windows(None, gray, params, score_map=one_cell, shifts=3)


def test_the_detector_block_and_its_name(tmp_path):
    from matfly_core.vision.realdata.detectors import detector_by_spec, detector_label
    d = detector_by_spec("cnn")
    assert isinstance(d, CnnPyramidDetector)
    rgb = np.full((300, 400, 3), 128, np.uint8)
    boxes, scores = d.detect_scored(rgb)
    assert scores == sorted(scores, reverse=True) and d.locate(rgb) == (boxes[0] if boxes else None)
    with pytest.raises(ValueError, match="does not exist"):
        detector_by_spec(f"cnn:{tmp_path / 'none.onnx'}")
    bad = tmp_path / "bad.onnx"
    bad.write_bytes(b"not a network")
    with pytest.raises(ValueError, match="bad.onnx"):
        detector_by_spec(f"cnn:{bad}")
    assert detector_label(f"cnn:{bad}") == "cnn:bad.onnx"


def test_the_shipped_network_is_the_build_targets_recipe():
    from matfly_core.detect.cnn_training import CNN_TRAINING
    path = _shipped()
    rep = json.loads(path.with_suffix(".report.json").read_text())
    assert rep["settings"] == CNN_TRAINING
    assert rep["dataset"]["params"]["variation"] == "randomized"
    assert rep["window"] == list(CNN_WINDOW) and rep["layers"] == [list(map(str, s)) for s in CNN_LAYERS]
    assert path.stat().st_size < 200_000          # small enough to ship


# ----------------------------------------------------------------------------- training (PyTorch)
def _torch():
    try:
        import torch
    except ImportError:
        if os.environ.get("MATFLY_REQUIRE_TORCH", "") == "1":
            pytest.fail("PyTorch is not installed, but MATFLY_REQUIRE_TORCH=1")
        pytest.skip("PyTorch is not installed (pip install -r environment-train.txt)")
    try:
        import onnx  # noqa: F401 - torch's exporter needs it
    except ImportError:
        if os.environ.get("MATFLY_REQUIRE_TORCH", "") == "1":
            pytest.fail("onnx is not installed, but MATFLY_REQUIRE_TORCH=1")
        pytest.skip("onnx is not installed (pip install -r environment-train.txt)")
    return torch


#: a small recipe for the toy set (every step runs, on fewer windows)
SMALL = dict(random_neg=400, epochs=2, hard_rounds=1, hard_images=8, hard_per_image=5, hard_epochs=1,
             holdout_images=6, max_offset_deg=90.0, min_beta=0.0, batch=64)


@pytest.fixture(scope="module")
def toy(tmp_path_factory):
    from matfly_core.detect.synthetic import write_synthetic_dataset
    return write_synthetic_dataset(tmp_path_factory.mktemp("cnntoy"), n_pos=20, n_neg=20, seed=5)


def test_training_is_seeded_and_opencv_runs_the_export_as_torch_does(toy, tmp_path):
    torch = _torch()
    from matfly_core.detect.cnn_training import save_cnn_model, train_cnn_family
    net, rep = train_cnn_family(toy, dict(SMALL, seed=4), log=None)
    net2, _ = train_cnn_family(toy, dict(SMALL, seed=4), log=None)
    a, b = save_cnn_model(net, tmp_path / "a.onnx"), save_cnn_model(net2, tmp_path / "b.onnx")
    assert a.read_bytes() == b.read_bytes()
    assert rep["hard"] and rep["n_pos"] == 40 and len(rep["loss"]) == 2
    assert rep["operating_point"]["holdout_with_a_box"] <= SMALL.get("false_frames", 0.05) + 1 / 6
    # the operating point holds for the detector as it runs: OpenCV's network on the exported
    # file, the detector's own passes a level (CnnPyramidDetector's default), on the same
    # held-out car-free renders; the trainer counted them with torch's score maps
    from matfly_core.detect.cnn_pyramid import CNN_SHIFTS, CnnPyramidDetector
    from matfly_core.detect.data import NegativeImages
    op, negs = rep["operating_point"], NegativeImages(toy)
    detector = CnnPyramidDetector(a)
    assert detector.shifts == op["shifts"] == CNN_SHIFTS and len(op["holdout"]) == op["holdout_images"] > 0
    boxed = np.mean([len(detector.windows(negs[i])[1]) > 0 for i in op["holdout"]])
    assert abs(boxed - op["holdout_with_a_box"]) <= 1 / len(op["holdout"]) + 1e-9
    gray = cv2.imread(str(toy / "positives/000000.png"), cv2.IMREAD_GRAYSCALE)
    cv = load_cnn(a)
    cv.setInput(contrast_normalised(network_input(gray)[0, 0])[None, None])
    got = np.asarray(cv.forward())
    with torch.no_grad():                       # torch's whole network, its contrast stage inside
        want = net(torch.from_numpy(network_input(gray))).numpy()
    np.testing.assert_allclose(got, want, rtol=1e-4, atol=1e-4)
    w = onnx_weights(a)
    np.testing.assert_array_equal(w["0.weight"], net[1].weight.detach().numpy())
    np.testing.assert_allclose(got[0, 0], _numpy_forward(w, network_input(gray)[0, 0]), rtol=1e-4, atol=1e-4)
    from matfly_core.detect.cnn_training import load_into_network
    back = load_into_network(a)
    with torch.no_grad():
        np.testing.assert_array_equal(back(torch.from_numpy(network_input(gray))).numpy(), want)


def _clutter(folder, n=12, seed=3):
    """Car-free "photographs" no render holds: 64 x 64 stripes and checks at random angles
    and periods, with grain."""
    rng = np.random.default_rng(seed)
    folder.mkdir()
    yy, xx = np.mgrid[0:64, 0:64].astype(float)
    for i in range(n):
        a, period = rng.uniform(0, np.pi), rng.uniform(5, 16)
        u = (np.cos(a) * xx + np.sin(a) * yy) / period
        img = 128 + 90 * (np.sign(np.sin(2 * np.pi * u)) if i % 2 else np.sign(np.sin(2 * np.pi * u) * np.sin(2 * np.pi * yy / period)))
        cv2.imwrite(str(folder / f"clutter_{i:02d}.png"), np.clip(img + rng.normal(0, 12, img.shape), 0, 255).astype(np.uint8))
    return folder


def test_real_negatives_are_trained_on_and_lower_the_networks_logits_there(toy, tmp_path):
    """With ``real_negatives`` the recipe takes as many random windows again from them and mines
    hard ones from every one of them each round; the network's strongest logit on those images
    (torch's score maps, the detector's own passes, before the operating point) falls against
    the same recipe without them; seeded as ever; the operating point stays the renders'."""
    _torch()
    import torch
    from matfly_core.detect.cnn_pyramid import CNN_SHIFTS, cnn_windows
    from matfly_core.detect.cnn_training import _torch_map, train_cnn_family
    from matfly_core.detect.hog_pyramid import PyramidParams
    from matfly_core.detect.hog_training import real_negative_images
    real = _clutter(tmp_path / "real")
    s = dict(SMALL, seed=4, hard_margin=-3.0)
    plain, rep0 = train_cnn_family(toy, s, log=None)
    taught, rep = train_cnn_family(toy, s, log=None, real_negatives=real)
    again, _ = train_cnn_family(toy, s, log=None, real_negatives=real)
    assert rep["n_real_negative_images"] == 12 and rep0["n_real_negative_images"] == 0
    assert rep["n_neg_random"] == 2 * SMALL["random_neg"] and rep0["n_neg_random"] == SMALL["random_neg"]
    assert rep["hard_real"][0] > 0 and rep0["hard_real"] == [0]
    assert rep["operating_point"]["holdout"] == rep0["operating_point"]["holdout"]
    for a, b in zip(taught.parameters(), again.parameters()):
        assert torch.equal(a, b)

    def strongest(net, op):
        run = _torch_map(torch, net)
        return np.array([cnn_windows(None, im, PyramidParams(), threshold=-1e9, score_map=run, shifts=CNN_SHIFTS)[1].max()
                         for _, im in real_negative_images(real)]) + op["logit"]   # undo the operating point's shift
    before, after = strongest(plain, rep0["operating_point"]), strongest(taught, rep["operating_point"])
    assert np.median(after) < np.median(before) - 1.0, (before, after)


def test_train_recipe_cnn_takes_real_negatives_and_names_a_missing_set(toy, tmp_path, capsys):
    from matfly_core.cli import main
    out = tmp_path / "cnn.onnx"
    assert main(["train", str(tmp_path / "none"), "--recipe", "cnn", "--out", str(out)]) == 2
    assert "does not exist" in capsys.readouterr().err and not out.exists()
    assert main(["train", str(toy), "--recipe", "cnn", "--real-negatives", str(tmp_path / "gone"),
                 "--out", str(out)]) == 2
    assert "gone" in capsys.readouterr().err and not out.exists()
    assert main(["train", str(toy), "--recipe", "default", "--real-negatives", str(_clutter(tmp_path / "real")),
                 "--out", str(tmp_path / "c.xml")]) == 2
    assert "--recipe hog or --recipe cnn" in capsys.readouterr().err
