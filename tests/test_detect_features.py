"""Integral images, Haar and LBP features, against independent references:
cv2.integral3 (sum / squared / tilted tables), brute-force numpy sums, the literal
nested loops of OpenCV's traincascade (feature enumeration), hand-computed LBP codes."""
import cv2
import numpy as np
import pytest

from matfly_core.detect import haar, lbp
from matfly_core.detect.integral import (integral, integral_squared, integral_tilted, rect_sum,
                                         window_norm_factor)
from matfly_core.detect.windows import ImageWindows, SampleWindows


@pytest.mark.parametrize("shape", [(1, 1), (5, 7), (13, 9), (3, 20), (32, 48)])
def test_integral_tables_match_cv2(shape):
    img = np.random.default_rng(sum(shape)).integers(0, 256, shape, dtype=np.uint8)
    s, sq, t = cv2.integral3(img, sdepth=cv2.CV_32S, sqdepth=cv2.CV_64F)
    assert np.array_equal(integral(img), s)
    assert np.array_equal(integral_squared(img), sq)
    assert np.array_equal(integral_tilted(img), t)


def test_rect_sum_vs_brute_force():
    rng = np.random.default_rng(1)
    img = rng.integers(0, 256, (20, 30), dtype=np.uint8)
    ii = integral(img)
    for _ in range(50):
        x, y = rng.integers(0, 29), rng.integers(0, 19)
        w, h = rng.integers(1, 30 - x + 1), rng.integers(1, 20 - y + 1)
        assert rect_sum(ii, x, y, w, h) == int(img[y:y + h, x:x + w].astype(np.int64).sum())


def test_norm_factor_is_area_times_std_of_inner_rect():
    rng = np.random.default_rng(2)
    img = rng.integers(0, 256, (32, 48), dtype=np.uint8)
    inv, ok = window_norm_factor(integral(img), integral_squared(img), (48, 32))
    inner = img[1:31, 1:47].astype(np.float64)
    nf = inner.size * inner.std()
    assert inv == pytest.approx(1 / nf, rel=1e-6)
    assert ok
    flat = np.full((32, 48), 100, np.uint8)
    flat[1::2] += 9  # std 4.5 <= 10: cv2 rejects such a window
    _, ok = window_norm_factor(integral(flat), integral_squared(flat), (48, 32))
    assert not ok


def _opencv_loop_count(W, H):
    """Literal transcription of CvHaarEvaluator::generateFeatures (BASIC) counting."""
    n = 0
    for x in range(W):
        for y in range(H):
            for dx in range(1, W + 1):
                for dy in range(1, H + 1):
                    n += (x + dx * 2 <= W and y + dy <= H)
                    n += (x + dx <= W and y + dy * 2 <= H)
                    n += (x + dx * 3 <= W and y + dy <= H)
                    n += (x + dx <= W and y + dy * 3 <= H)
                    n += (x + dx * 2 <= W and y + dy * 2 <= H)
    return n


@pytest.mark.parametrize("window", [(3, 3), (6, 4), (10, 7), (12, 12)])
def test_haar_count_matches_traincascade_loops(window):
    f = haar.enumerate_haar(window)
    assert len(f) == _opencv_loop_count(*window) == haar.count_haar(window)
    assert f.fits(window).all()


def test_haar_count_48x32_is_the_issue_figure():
    assert haar.count_haar((48, 32)) == 1_145_208
    assert len(haar.enumerate_haar((48, 32))) == 1_145_208


def test_haar_first_features_and_weights_as_opencv_writes_them():
    f = haar.enumerate_haar((24, 24))
    # x=0, y=0, dx=1, dy=1: haar_x2, haar_y2, haar_x3, haar_y3, x2_y2
    assert f.rects[0, :2].tolist() == [[0, 0, 2, 1], [1, 0, 1, 1]]
    assert f.weights[0].tolist() == [-1, 2, 0]
    assert f.weights[2].tolist() == [-1, 3, 0]
    assert f.rects[4].tolist() == [[0, 0, 2, 2], [0, 0, 1, 1], [1, 1, 1, 1]]
    assert f.weights[4].tolist() == [-1, 2, 2]
    # balanced weights: a flat patch gives 0 for every feature
    area = f.rects[..., 2] * f.rects[..., 3]
    assert np.all((f.weights * area).sum(axis=1) == 0)


def test_pool_is_seeded_and_sorted():
    a, b = haar.sample_pool(1000, 100, 7), haar.sample_pool(1000, 100, 7)
    assert np.array_equal(a, b) and np.all(np.diff(a) > 0)
    assert not np.array_equal(a, haar.sample_pool(1000, 100, 8))


def test_haar_values_vs_brute_force_both_layouts():
    rng = np.random.default_rng(3)
    W, H = 12, 10
    f = haar.enumerate_haar((W, H)).subset(rng.choice(haar.count_haar((W, H)), 200, replace=False))
    samples = rng.integers(0, 256, (7, H, W), dtype=np.uint8)
    sw = SampleWindows(samples, f, "HAAR")
    got = sw.values(np.arange(len(f)))
    img = rng.integers(0, 256, (30, 40), dtype=np.uint8)
    pos = np.array([[0, 0], [5, 3], [28, 20]])
    iw = ImageWindows(img, (W, H), f, "HAAR", pos)
    got_img = iw.values(np.arange(len(f)))
    for k in range(len(f)):
        for j, s in enumerate(list(samples) + [img[y:y + H, x:x + W] for x, y in pos]):
            ref = sum(float(f.weights[k, r]) * float(s[f.rects[k, r, 1]:f.rects[k, r, 1] + f.rects[k, r, 3],
                                                     f.rects[k, r, 0]:f.rects[k, r, 0] + f.rects[k, r, 2]].sum())
                      for r in range(3))
            inner = s[1:H - 1, 1:W - 1].astype(np.float64)
            nf = inner.size * inner.std()
            val = got[k, j] if j < len(samples) else got_img[k, j - len(samples)]
            assert val == pytest.approx(ref / nf, rel=1e-4, abs=1e-6)


def test_lbp_count_and_codes_vs_hand_computation():
    assert len(lbp.enumerate_lbp((48, 32))) == lbp.count_lbp((48, 32))
    n = sum(1 for x in range(24) for y in range(24) for w in range(1, 9) for h in range(1, 9)
            if x + 3 * w <= 24 and y + 3 * h <= 24)
    assert lbp.count_lbp((24, 24)) == n
    rng = np.random.default_rng(4)
    f = lbp.enumerate_lbp((12, 9))
    samples = rng.integers(0, 256, (5, 9, 12), dtype=np.uint8)
    codes = SampleWindows(samples, f, "LBP").values(np.arange(len(f)))
    for k in rng.choice(len(f), 40, replace=False):
        x, y, w, h = f.rects[k]
        for j, s in enumerate(samples):
            cell = np.array([[s[y + r * h:y + (r + 1) * h, x + c * w:x + (c + 1) * w].astype(int).sum()
                              for c in range(3)] for r in range(3)])
            bits = [(0, 0), (0, 1), (0, 2), (1, 2), (2, 2), (2, 1), (2, 0), (1, 0)]  # 128 .. 1
            ref = sum(1 << (7 - i) for i, (r, c) in enumerate(bits) if cell[r, c] >= cell[1, 1])
            assert codes[k, j] == ref


def test_lbp_subset_words_round_trip():
    rng = np.random.default_rng(5)
    left = rng.random(256) < 0.5
    words = lbp.subset_to_words(left)
    assert all(-2**31 <= w < 2**31 for w in words)
    assert np.array_equal(lbp.words_to_subset(words), left)
    with pytest.raises(ValueError):
        lbp.subset_to_words(np.zeros(10, bool))


def test_bad_windows_raise():
    with pytest.raises(ValueError, match="window"):
        haar.enumerate_haar((2, 10))
    with pytest.raises(ValueError, match="mode"):
        haar.enumerate_haar((10, 10), "ALL")
