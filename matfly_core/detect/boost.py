"""Boosted decision stumps for one cascade stage: Gentle AdaBoost (OpenCV's default) and
Discrete AdaBoost, with weight trimming and OpenCV's stage threshold rule.

Samples are the columns of a feature matrix ``X`` (n_features, n_samples) and labels
``y`` in {0, 1} (1 = object). Weights start uniform (``1/n``, as ``CvBoost``).

Gentle AdaBoost fits each stump by weighted least squares to ``t = +-1``: splitting a
feature's values at a threshold, the leaves are the weighted means ``sum(w t)/sum(w)`` of
each side and the best split maximises ``S_L^2 / W_L + S_R^2 / W_R`` (``W`` = weight
sums, ``S`` = weighted target sums). For speed each feature's values are quantised once
per stage into 256 value ranges (as histogram gradient boosting does); one cumulative sum
over a feature's 256 bin sums then scores all its splits, and all features' bin sums of a
round are a single sparse matrix product (:class:`Histograms`). Features whose distinct
values lie at least a bin width apart are split exactly as by a full sort. After the
stump ``f``, ``w <- w exp(-t f(x))``, renormalised.

Discrete AdaBoost picks the split of least weighted error ``err``; leaves are ``+-alpha``,
``alpha = log((1 - err)/err)``; misclassified samples' weights grow by ``exp(alpha)``.

Weight trimming (rate 0.95): only the heaviest samples holding 95 % of the weight take
part in the next stump's split search (the others keep their weights).

Stage threshold (``CvCascadeBoost::isErrDesired``): the positives' stage sums sorted, the
threshold is the one at index ``int((1 - min_hit_rate) * n_pos)``, so at least
``min_hit_rate`` of the positives pass; weak classifiers are added until the negatives'
false-alarm rate at that threshold is at most ``max_false_alarm`` (or ``max_weak_count``).
A window passes when ``sum >= threshold - 1e-5`` (OpenCV's ``THRESHOLD_EPS``).

LBP features are categorical (codes 0..255): per feature the 256 category weight sums are
histogrammed, categories sorted by their mean target, and the same cumulative scan finds
the best two-way partition (optimal for squared loss, Breiman et al. 1984).
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field

import numpy as np

__all__ = ["BoostParams", "Stump", "StageResult", "train_stage", "Histograms", "bin_values",
           "best_split_ordered", "best_split_categorical", "stage_threshold", "THRESHOLD_EPS", "stump_predict"]

#: OpenCV subtracts this from every stage threshold when it loads a cascade
THRESHOLD_EPS = np.float32(1e-5)
BOOST_TYPES = ("GAB", "DAB")


@dataclass(frozen=True)
class BoostParams:
    """One stage's boosting settings (OpenCV's ``stageParams``).

    boost_type: "GAB" (Gentle, default) or "DAB" (Discrete);
    min_hit_rate: share of positives the stage must keep (0..1];
    max_false_alarm: share of negatives the stage may pass, target (0..1);
    weight_trim_rate: weight share kept for the split search (0..1];
    max_weak_count: stumps at most per stage.
    """

    boost_type: str = "GAB"
    min_hit_rate: float = 0.995
    max_false_alarm: float = 0.05
    weight_trim_rate: float = 0.95
    max_weak_count: int = 100

    def __post_init__(self) -> None:
        if self.boost_type not in BOOST_TYPES:
            raise ValueError(f"boost_type {self.boost_type!r} not allowed; allowed: {', '.join(BOOST_TYPES)}")
        if not 0 < self.min_hit_rate <= 1:
            raise ValueError(f"min_hit_rate {self.min_hit_rate!r} must be in (0, 1]")
        if not 0 < self.max_false_alarm < 1:
            raise ValueError(f"max_false_alarm {self.max_false_alarm!r} must be in (0, 1)")
        if not 0 < self.weight_trim_rate <= 1:
            raise ValueError(f"weight_trim_rate {self.weight_trim_rate!r} must be in (0, 1]")
        if self.max_weak_count < 1:
            raise ValueError(f"max_weak_count {self.max_weak_count!r} must be >= 1")


@dataclass(frozen=True)
class Stump:
    """A depth-1 tree: feature row ``feature`` of X; ordered: ``value < threshold`` -> left;
    categorical: ``left_codes[code]`` -> left. Leaves are float32."""

    feature: int
    left: float
    right: float
    threshold: float = 0.0
    left_codes: np.ndarray | None = None


def stump_predict(stump: Stump, values: np.ndarray) -> np.ndarray:
    """Leaf value (float32) of every sample for one row of feature values/codes."""
    if stump.left_codes is None:
        go_left = values < np.float32(stump.threshold)
    else:
        go_left = stump.left_codes[values]
    return np.where(go_left, np.float32(stump.left), np.float32(stump.right))


def _midpoint(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """float32 threshold strictly above a and not above b (a < b)."""
    a32, b32 = a.astype(np.float32), b.astype(np.float32)
    m = ((a32.astype(np.float64) + b32.astype(np.float64)) * 0.5).astype(np.float32)
    return np.where(m <= a32, b32, m)


def _scores(wl, sl, wt, st, kind: str):
    wr, sr = wt - wl, st - sl
    with np.errstate(divide="ignore", invalid="ignore"):
        if kind == "GAB":
            sc = sl * sl / wl + sr * sr / wr
            sc[~np.isfinite(sc)] = -np.inf  # a side without weight: not a split
        else:  # DAB: maximise |S_L| + |S_R|  <=>  least weighted error
            sc = np.abs(sl) + np.abs(sr)
    return sc


class Histograms:
    """Per-feature histograms of sample weights, rebuilt cheaply every boosting round.

    ``B`` (n_features, n) uint8 holds each sample's bin per feature (ordered features:
    value ranges, see :func:`bin_values`; LBP: the code itself). The samples grouped by
    (feature, bin) form a sparse 0/1 matrix ((n_features*256) x n), one for the positives
    and one for the negatives, so all weight histograms of a round are two sparse
    matrix-vector products (no sort per round): ``W = M+ w+ + M- w-``, ``S = M+ w+ - M- w-``.
    The features are split into ``n_parts`` blocks handled by as many threads (scipy and
    numpy release the GIL); the result does not depend on the number of parts.
    """

    def __init__(self, B: np.ndarray, y: np.ndarray, n_parts: int | None = None) -> None:
        from concurrent.futures import ThreadPoolExecutor
        if B.dtype != np.uint8 or B.ndim != 2:
            raise ValueError(f"bins must be a (n_features, n) uint8 array, got {B.dtype} {B.shape}")
        self.pos = np.flatnonzero(y == 1)
        self.neg = np.flatnonzero(y != 1)
        n_parts = n_parts or min(2, os.cpu_count() or 1)
        edges = np.linspace(0, len(B), n_parts + 1).astype(int)
        self.bounds = [(int(edges[i]), int(edges[i + 1])) for i in range(n_parts) if edges[i + 1] > edges[i]]
        with ThreadPoolExecutor(len(self.bounds)) as ex:
            self.parts = list(ex.map(lambda ab: self._part(B[ab[0]:ab[1]]), self.bounds))
        self.counts = np.concatenate([p[2] for p in self.parts])
        self.ordered_ok = np.concatenate([p[3] for p in self.parts])
        self.shape = B.shape

    def _part(self, B: np.ndarray):
        Mp, cp = self._matrix(B[:, self.pos])
        Mn, cn = self._matrix(B[:, self.neg])
        counts = cp + cn
        ccum = np.cumsum(counts, axis=1)[:, :-1]
        ok = (ccum > 0) & (ccum < counts.sum(axis=1, keepdims=True))
        return Mp, Mn, counts, ok

    @staticmethod
    def _matrix(B: np.ndarray):
        from scipy.sparse import csr_matrix
        n_f, n = B.shape
        order = np.argsort(B, axis=1, kind="stable").astype(np.int32)  # radix sort for uint8
        counts = np.empty((n_f, 256), np.int64)
        for a in range(0, n_f, 1024):
            blk = B[a:a + 1024].astype(np.int64) + 256 * np.arange(min(1024, n_f - a))[:, None]
            counts[a:a + 1024] = np.bincount(blk.ravel(), minlength=256 * len(blk)).reshape(-1, 256)
        indptr = np.concatenate([[0], np.cumsum(counts.ravel())])
        M = csr_matrix((np.ones(n_f * n, np.float32), order.ravel(), indptr), shape=(n_f * 256, n))
        return M, counts

    def _part_weights(self, k: int, wp: np.ndarray, wn: np.ndarray):
        Mp, Mn = self.parts[k][0], self.parts[k][1]
        hp = (Mp @ wp).astype(np.float64).reshape(-1, 256)
        hn = (Mn @ wn).astype(np.float64).reshape(-1, 256)
        return hp + hn, hp - hn

    def weights(self, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(n_features, 256) float64 sums of ``w`` and of ``w t`` per bin (t = +1 / -1)."""
        wp, wn = w[self.pos].astype(np.float32), w[self.neg].astype(np.float32)
        hs = [self._part_weights(k, wp, wn) for k in range(len(self.parts))]
        return np.concatenate([h[0] for h in hs]), np.concatenate([h[1] for h in hs])

    def best(self, w: np.ndarray, kind: str, categorical: bool):
        """Best split over all features for weights ``w``: (feature, split, score), split =
        last left bin (ordered) or the left codes (categorical)."""
        from concurrent.futures import ThreadPoolExecutor
        wp, wn = w[self.pos].astype(np.float32), w[self.neg].astype(np.float32)

        def one(k):
            hw, hs = self._part_weights(k, wp, wn)
            if categorical:
                return best_split_categorical(hw, hs, self.parts[k][2], kind)
            return best_split_ordered(hw, hs, self.parts[k][3], kind)
        if len(self.parts) == 1:
            res = [one(0)]
        else:
            with ThreadPoolExecutor(len(self.parts)) as ex:
                res = list(ex.map(one, range(len(self.parts))))
        best = (-1, None, -np.inf)
        for (a, _), (f, split, score) in zip(self.bounds, res):
            if f >= 0 and score > best[2]:  # strict: the lowest feature index wins a tie
                best = (a + f, split, score)
        return best


def bin_values(X: np.ndarray, n_bins: int = 256) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Quantise each feature row into ``n_bins`` equal value ranges -> (B uint8, lo, step).

    The range is ``[max(min, mean - 4 sd), min(max, mean + 4 sd)]`` (outliers go to the end
    bins). The bin is a non-decreasing function of the value, so a split between bins is a
    value threshold. Values a bin width apart or more never share a bin.
    """
    X = np.asarray(X, np.float32)
    mu = X.mean(axis=1, dtype=np.float64)
    sd = X.std(axis=1, dtype=np.float64)
    lo = np.maximum(X.min(axis=1), mu - 4 * sd)
    hi = np.minimum(X.max(axis=1), mu + 4 * sd)
    step = np.where(hi > lo, (hi - lo) / n_bins, 1.0)
    B = np.empty(X.shape, np.uint8)
    for a in range(0, len(X), 2048):
        q = np.floor((X[a:a + 2048] - lo[a:a + 2048, None]) / step[a:a + 2048, None])
        B[a:a + 2048] = np.clip(q, 0, n_bins - 1).astype(np.uint8)
    return B, lo, step


def best_split_ordered(hw: np.ndarray, hs: np.ndarray, split_ok: np.ndarray, kind: str = "GAB") -> tuple[int, int, float]:
    """Best split of all features from bin histograms: (feature, last left bin b, score).

    The left side holds bins 0..b; split_ok (n_f, 255): both sides hold samples.
    """
    wt, st = hw.sum(axis=1, keepdims=True), hs.sum(axis=1, keepdims=True)
    wl, sl = np.cumsum(hw, axis=1)[:, :-1], np.cumsum(hs, axis=1)[:, :-1]
    sc = _scores(wl, sl, wt, st, kind)
    sc[~split_ok] = -np.inf
    k = int(np.argmax(sc))
    f, b = divmod(k, sc.shape[1])
    if not np.isfinite(sc[f, b]):
        return -1, -1, -np.inf
    return f, b, float(sc[f, b])


def best_split_categorical(hw: np.ndarray, hs: np.ndarray, counts: np.ndarray, kind: str = "GAB") -> tuple[int, np.ndarray | None, float]:
    """Best two-way partition of the 256 codes for all LBP features: (feature, left (256,) bool, score).

    Categories sorted by mean target, largest first (empty ones last, so they go right);
    the left side is a prefix of that order.
    """
    wt, st = hw.sum(axis=1, keepdims=True), hs.sum(axis=1, keepdims=True)
    with np.errstate(divide="ignore", invalid="ignore"):
        key = np.where(counts > 0, hs / np.where(hw > 0, hw, 1.0), -np.inf)
        key = np.where((counts > 0) & (hw <= 0), 0.0, key)
    cat_order = np.argsort(-key, axis=1, kind="stable")
    wl = np.cumsum(np.take_along_axis(hw, cat_order, 1), axis=1)[:, :-1]
    sl = np.cumsum(np.take_along_axis(hs, cat_order, 1), axis=1)[:, :-1]
    cl = np.cumsum(np.take_along_axis(counts, cat_order, 1), axis=1)[:, :-1]
    sc = _scores(wl, sl, wt, st, kind)
    sc = np.where((cl > 0) & (cl < counts.sum(axis=1, keepdims=True)), sc, -np.inf)
    k = int(np.argmax(sc))
    f, i = divmod(k, sc.shape[1])
    if not np.isfinite(sc[f, i]):
        return -1, None, -np.inf
    left = np.zeros(256, bool)
    left[cat_order[f, :i + 1]] = True
    return f, left, float(sc[f, i])


def _leaves(go_left: np.ndarray, w: np.ndarray, t: np.ndarray, kind: str) -> tuple[float, float, float]:
    """Leaf values (and DAB's alpha) of a split given which samples go left."""
    wl, wr = w[go_left].sum(), w[~go_left].sum()
    sl, sr = (w * t)[go_left].sum(), (w * t)[~go_left].sum()
    if kind == "GAB":
        return (sl / wl if wl > 0 else 0.0), (sr / wr if wr > 0 else 0.0), 0.0
    err = ((wl - abs(sl)) + (wr - abs(sr))) / 2 / max(wl + wr, 1e-300)
    err = min(max(err, 1e-10), 1 - 1e-10)
    alpha = float(np.log((1 - err) / err))
    return (alpha if sl >= 0 else -alpha), (alpha if sr >= 0 else -alpha), alpha


def _trim(w: np.ndarray, rate: float) -> np.ndarray:
    """Weights with the lightest samples (outside the top ``rate`` weight share) set to 0."""
    if rate >= 1:
        return w
    srt = np.sort(w)[::-1]
    cum = np.cumsum(srt)
    k = int(np.searchsorted(cum, rate * cum[-1]))
    thr = srt[min(k, len(srt) - 1)]
    return np.where(w >= thr, w, 0.0)


def stage_threshold(pos_sums: np.ndarray, min_hit_rate: float) -> float:
    """OpenCV's rule: sorted positives' sums at index ``int((1 - min_hit_rate) * n_pos)`` (float32)."""
    s = np.sort(np.asarray(pos_sums, np.float64))
    idx = int(np.float32(np.float32(1.0) - np.float32(min_hit_rate)) * np.float32(len(s)))
    return float(np.float32(s[min(idx, len(s) - 1)]))


def passes(sums: np.ndarray, threshold: float) -> np.ndarray:
    """A stage passes where ``not (sum < threshold - 1e-5)`` (float32 arithmetic as OpenCV)."""
    return ~(sums < np.float64(np.float32(threshold) - THRESHOLD_EPS))


@dataclass
class StageResult:
    """A trained stage: stumps (feature = row of X), threshold, and the per-stump history of
    the hit rate and false-alarm rate at the running threshold (for plots)."""

    stumps: list[Stump]
    threshold: float
    hit_rate: list[float] = field(default_factory=list)
    false_alarm: list[float] = field(default_factory=list)
    sums: np.ndarray | None = None


def train_stage(X: np.ndarray, y: np.ndarray, params: BoostParams = BoostParams(),
                categorical: bool = False, log=None) -> StageResult:
    """Boost stumps on X (n_features, n_samples; float32 values or uint8 codes) until the
    stage meets ``max_false_alarm`` at ``min_hit_rate`` (or ``max_weak_count`` stumps)."""
    y = np.asarray(y)
    if X.ndim != 2 or X.shape[1] != len(y):
        raise ValueError(f"X must be (n_features, n_samples) with n_samples = len(y) = {len(y)}, got {X.shape}")
    pos, neg = y == 1, y == 0
    if not pos.any() or not neg.any():
        raise ValueError(f"a stage needs positives and negatives, got {int(pos.sum())} and {int(neg.sum())}")
    if not (pos | neg).all():
        raise ValueError("labels y must be 0 (background) or 1 (object)")
    t = np.where(pos, 1.0, -1.0)
    n = len(y)
    w = np.full(n, 1.0 / n)
    if categorical:
        if X.dtype != np.uint8:
            raise ValueError(f"categorical (LBP) features must be uint8 codes, got {X.dtype}")
        B = X
    else:
        B, _, _ = bin_values(X)
    hist = Histograms(B, y)
    sums = np.zeros(n, np.float64)
    res = StageResult([], 0.0)
    kind = params.boost_type
    while len(res.stumps) < params.max_weak_count:
        wtr = _trim(w, params.weight_trim_rate)
        f, split, score = hist.best(wtr, kind, categorical)
        if f < 0:
            break
        if categorical:
            left_codes = split
            go_left = left_codes[X[f]]
            thr = 0.0
        else:
            bb = split
            left_side = B[f] <= bb
            thr = float(_midpoint(X[f][left_side].max(), X[f][~left_side].min()))
            go_left = X[f] < np.float32(thr)
            left_codes = None
        lv, rv, alpha = _leaves(go_left, wtr, t, kind)
        st = Stump(int(f), float(np.float32(lv)), float(np.float32(rv)), thr, left_codes)
        h = stump_predict(st, X[f])
        sums += h
        if kind == "GAB":
            w = w * np.exp(-t * h)
        else:
            w = w * np.exp(np.where(np.sign(h) != t, alpha, 0.0))
        w /= w.sum()
        res.stumps.append(st)
        thr_s = stage_threshold(sums[pos], params.min_hit_rate)
        ok = passes(sums, thr_s)
        res.hit_rate.append(float(ok[pos].mean()))
        res.false_alarm.append(float(ok[neg].mean()))
        res.threshold = thr_s
        if log:
            log(f"    weak {len(res.stumps):3d}: HR {res.hit_rate[-1]:.4f}  FA {res.false_alarm[-1]:.4f}")
        if res.false_alarm[-1] <= params.max_false_alarm:
            break
    res.sums = sums
    return res
