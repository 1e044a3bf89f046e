"""Boosting against brute force: the best Gentle/Discrete stump found from histograms
equals an exhaustive search over every feature and threshold (integer-valued features,
where the 256 value bins are exact); the stage threshold keeps the hit rate."""
import numpy as np
import pytest

from matfly_core.detect.boost import (BoostParams, Histograms, best_split_categorical, best_split_ordered,
                                      bin_values, passes, stage_threshold, train_stage)


def _brute_ordered(X, w, t, kind):
    best = (-np.inf, None, None)
    for f in range(len(X)):
        for thr in np.unique(X[f])[1:]:
            left = X[f] < thr
            wl, wr = w[left].sum(), w[~left].sum()
            sl, sr = (w * t)[left].sum(), (w * t)[~left].sum()
            sc = sl**2 / wl + sr**2 / wr if kind == "GAB" else abs(sl) + abs(sr)
            if sc > best[0] + 1e-12:
                best = (sc, f, left)
    return best


@pytest.mark.parametrize("kind", ["GAB", "DAB"])
def test_best_ordered_stump_equals_brute_force(kind):
    rng = np.random.default_rng(0)
    n, nf = 120, 15
    y = (rng.random(n) < 0.4).astype(int)
    t = np.where(y == 1, 1.0, -1.0)
    X = rng.integers(0, 30, (nf, n)).astype(np.float32)
    X[3] += 6 * y  # one informative feature
    w = rng.random(n)
    w /= w.sum()
    B, _, _ = bin_values(X)
    h = Histograms(B, y)
    hw, hs = h.weights(w)
    f, b, score = best_split_ordered(hw, hs, h.ordered_ok, kind)
    ref_score, ref_f, ref_left = _brute_ordered(X, w, t, kind)
    assert score == pytest.approx(ref_score, rel=1e-5)
    assert np.array_equal(B[f] <= b, ref_left) or f != ref_f  # same split unless a tie


def test_best_categorical_stump_equals_brute_force_over_partitions():
    rng = np.random.default_rng(1)
    n = 80
    codes = rng.integers(0, 5, (3, n)).astype(np.uint8)  # five categories: 2^5 partitions
    y = (rng.random(n) < 0.5).astype(int)
    t = np.where(y == 1, 1.0, -1.0)
    w = np.full(n, 1.0 / n)
    h = Histograms(codes, y)
    hw, hs = h.weights(w)
    f, left, score = best_split_categorical(hw, hs, h.counts)
    best = -np.inf
    for fi in range(3):
        for mask in range(1, 31):
            gl = np.array([(mask >> c) & 1 for c in range(5)], bool)[codes[fi]]
            if gl.all() or not gl.any():
                continue
            wl, wr = w[gl].sum(), w[~gl].sum()
            sl, sr = (w * t)[gl].sum(), (w * t)[~gl].sum()
            best = max(best, sl**2 / wl + sr**2 / wr)
    assert score == pytest.approx(best, rel=1e-6)


def test_stage_threshold_keeps_min_hit_rate():
    rng = np.random.default_rng(2)
    for n_pos in (10, 199, 200, 1000):
        s = rng.normal(size=n_pos)
        thr = stage_threshold(s, 0.995)
        assert passes(s, thr).sum() >= n_pos - int(np.float32(0.005) * n_pos)


@pytest.mark.parametrize("kind", ["GAB", "DAB"])
def test_train_stage_meets_targets(kind):
    rng = np.random.default_rng(3)
    n = 600
    y = (rng.random(n) < 0.3).astype(int)
    X = rng.normal(size=(40, n)).astype(np.float32)
    X[:8] += 1.2 * y  # weak, independent evidence in eight features
    p = BoostParams(kind, 0.99, 0.2, 0.95, 50)
    r = train_stage(X, y, p)
    s = r.sums
    ok = passes(s, r.threshold)
    assert ok[y == 1].mean() >= 0.99
    assert ok[y == 0].mean() <= 0.2
    assert r.false_alarm[-1] == ok[y == 0].mean() and len(r.stumps) > 1
    assert r.false_alarm[0] > r.false_alarm[-1]  # more stumps, fewer false alarms


def test_bad_boost_params():
    with pytest.raises(ValueError, match="boost_type"):
        BoostParams("RAB")
    with pytest.raises(ValueError, match="min_hit_rate"):
        BoostParams(min_hit_rate=1.5)
    with pytest.raises(ValueError, match="positives and negatives"):
        train_stage(np.zeros((2, 5), np.float32), np.ones(5))


def test_weight_trimming_keeps_the_heaviest_share():
    from matfly_core.detect.boost import _trim
    rng = np.random.default_rng(4)
    w = rng.exponential(size=500)
    t = _trim(w, 0.95)
    kept = t > 0
    assert t[kept].sum() >= 0.95 * w.sum()                 # at least the asked share survives
    assert w[kept].min() >= w[~kept].max()                  # and it is the heaviest samples
    assert np.array_equal(_trim(w, 1.0), w)
