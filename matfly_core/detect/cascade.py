"""Training a boosted cascade (Haar or LBP) the way ``opencv_traincascade`` does, in numpy.

For every stage:

1. **positives**: the labelled samples the cascade so far still accepts (a positive lost
   by an earlier stage is never seen again), at most ``max_pos``, in a seeded order;
2. **negatives re-mined**: windows drawn from the negative images at random scales and
   positions, kept only if the cascade so far accepts them (a false alarm), at most
   ``max_neg``; the share of windows accepted is the cascade's false-alarm rate so far.
   Training stops early when it reaches ``max_false_alarm ** stages`` (traincascade's
   "required leaf false alarm rate achieved") or when no negative window is accepted;
3. **features**: the values of the seeded feature pool on all samples, one
   (n_features, n_samples) matrix (:mod:`.windows`);
4. **boosting** (:func:`.boost.train_stage`) until the stage keeps ``min_hit_rate`` of the
   positives and passes at most its false-alarm target of the negatives
   (:func:`stage_false_alarms`).

The false-alarm budget of the whole cascade is ``max_false_alarm ** stages``, shared out
evenly by default, as traincascade does. ``first_stage_false_alarm`` lets stage 0 pass more
(e.g. 0.25) and the later stages share the rest (0.0292 each for 4 stages at 0.05): Viola
and Jones' cheap first stage. Stage 0 runs on every window of the frame, the later stages
only on what it let through, so a short stage 0 makes detection faster. Measured on the
default dataset (44x24, 4 stages, held-out frames, ``compare-detectors --runs haar:truth``):
stage 0 has 4 features instead of 10 and ``detectMultiScale`` takes 8.7 instead of 9.3 ms
per 400x300 frame (best of 7 passes over 80 frames), but the hit rate falls from 85.4 to
83.6 % and false boxes rise from 3.8 to 5.1 %: cv2's fixed cost per frame (pyramid, integral
images, window variance; a one-feature cascade that rejects every window) is about 5.8 ms of
the 9.3. The even schedule stays the default.

Haar windows whose grey-level spread is 10 or less are left out (cv2 rejects them before
any stage: :mod:`.integral`). The result is a :class:`~.model.Cascade` that only lists the
features it uses; :func:`.opencv_xml.save_cascade` writes it for ``cv2.CascadeClassifier``.
The same seed gives the same cascade, byte for byte in XML.
"""
from __future__ import annotations

import time
from dataclasses import asdict, dataclass, field

import numpy as np

from . import haar, lbp
from .boost import BoostParams, train_stage
from .model import Cascade, Stage, WeakTree, run_cascade, stump_tree
from .lbp import subset_to_words
from .windows import ImageWindows, SampleWindows

__all__ = ["TrainParams", "TrainReport", "train_cascade", "mine_negatives", "feature_pool", "stage_false_alarms",
           "DEFAULT_WINDOW", "DEFAULT_MAX_FALSE_ALARM"]

FEATURES = ("haar", "lbp")

#: Default detection window (W, H) px, from the flight-like truth boxes of the default
#: dataset (held-out views beta >= 60 deg, car >= the window, >= 80 % visible): aspects
#: 0.9 / 1.55 / 2.12 / 2.48 / 3.16 (5 / 25 / 50 / 75 / 95th percentiles). One fixed-aspect
#: box reaches IoU 0.5 with a truth box of another aspect only within a factor of about 2
#: (in practice less, on detectMultiScale's 1.1 scale grid), so the window's aspect sits
#: near the geometric mean of the 5th and 95th percentiles (1.69): 40 x 24, 1.67:1.
#: Measured (4 stages, beta >= 45 deg, 'strongest' fusion; held-out frames with the car
#: >= 44 x 24, split and training seeds 0 / 1 / 2; hits, false boxes on negative frames):
#: 44x24 at 0.05 per stage 85.4/3.8, 83.0/3.0, 85.5/4.2 %; 42x24 87.7/4.6, 81.9/6.1 %;
#: 40x24 87.7/7.0, 87.2/5.8, 89.9/6.4 %; 40x24 at 0.04 per stage (the default,
#: :data:`DEFAULT_MAX_FALSE_ALARM`) 89.5/2.0, 85.1/4.1, 86.6/3.3 %; 48x24 83.0 % (seed 0)
#: and the paper's 48x32 with all views 64.9 % (max fusion). The misses that remain are
#: end-on views (aspect < 1.7): :mod:`.refine`. 24 px high: the smallest flight-like cars.
DEFAULT_WINDOW = (40, 24)
#: Default false-alarm target per stage: 0.04 (4 stages: 2.6e-6 per window, about 0.4 false
#: windows per 400 x 300 frame before grouping). The smaller 40 x 24 window scans more
#: windows than 44 x 24 and at 0.05 put a false box in 5.8-7.0 % of negative frames.
DEFAULT_MAX_FALSE_ALARM = 0.04


@dataclass(frozen=True)
class TrainParams:
    """Cascade training settings.

    feature: "haar" or "lbp"; window: (W, H) pixels; stages: stages to train at most;
    min_hit_rate / max_false_alarm: per stage (shares); first_stage_false_alarm: stage 0's
    false-alarm target (share; the later stages share the rest of ``max_false_alarm **
    stages``; None or at most ``max_false_alarm``: traincascade's even schedule);
    boost_type: "GAB" | "DAB";
    weight_trim_rate: share of weight kept for the split search; max_weak_count: stumps
    per stage at most; pool_size: features drawn (seeded) from all of the window's;
    max_pos / max_neg: samples per stage; neg_batch: windows evaluated at once when mining;
    max_scanned: negative windows tried per stage at most; haar_mode: "BASIC" | "CORE";
    seed: every random choice.
    """

    feature: str = "haar"
    window: tuple[int, int] = DEFAULT_WINDOW
    stages: int = 4
    min_hit_rate: float = 0.995
    max_false_alarm: float = DEFAULT_MAX_FALSE_ALARM
    first_stage_false_alarm: float | None = None
    boost_type: str = "GAB"
    weight_trim_rate: float = 0.95
    max_weak_count: int = 100
    pool_size: int = 20000
    max_pos: int = 2000
    max_neg: int = 4000
    neg_batch: int = 65536
    max_scanned: int = 20_000_000
    haar_mode: str = "BASIC"
    seed: int = 0

    def __post_init__(self) -> None:
        if self.feature not in FEATURES:
            raise ValueError(f"feature {self.feature!r} not allowed; allowed: {', '.join(FEATURES)} (hog: see hog.py)")
        W, H = self.window
        if W < 6 or H < 6:
            raise ValueError(f"window {W}x{H} too small (>= 6x6)")
        if self.stages < 1:
            raise ValueError(f"stages must be >= 1, got {self.stages}")
        if self.max_pos < 1 or self.max_neg < 1 or self.pool_size < 1:
            raise ValueError("max_pos, max_neg and pool_size must be >= 1")
        if self.first_stage_false_alarm is not None and not 0 < self.first_stage_false_alarm < 1:
            raise ValueError(f"first_stage_false_alarm {self.first_stage_false_alarm!r} must be in (0, 1)")
        self.boost()  # validates the boosting values

    def boost(self, max_false_alarm: float | None = None) -> BoostParams:
        """One stage's boosting settings, with ``max_false_alarm`` as its target if given."""
        fa = self.max_false_alarm if max_false_alarm is None else max_false_alarm
        return BoostParams(self.boost_type, self.min_hit_rate, fa, self.weight_trim_rate, self.max_weak_count)


@dataclass
class TrainReport:
    """What happened per stage (for the chapter and the benchmark)."""

    params: dict
    pool_size: int
    n_features_total: int
    stages: list[dict] = field(default_factory=list)
    stop_reason: str = ""

    def summary(self) -> str:
        lines = [f"pool {self.pool_size} of {self.n_features_total} features; stop: {self.stop_reason}"]
        for s in self.stages:
            lines.append(f"stage {s['stage']}: {s['n_pos']} pos, {s['n_neg']} neg (acceptance {s['acceptance']:.3g}), "
                         f"{s['n_weak']} weak, HR {s['hit_rate']:.4f}, FA {s['false_alarm']:.4f}, "
                         f"mining {s['t_mining']:.1f} s, features {s['t_features']:.1f} s, boosting {s['t_boost']:.1f} s")
        return "\n".join(lines)


def stage_false_alarms(params: TrainParams) -> list[float]:
    """Each stage's false-alarm target (shares): stage 0 ``max(first_stage_false_alarm,
    max_false_alarm)``, the others equal, their product with stage 0's being
    ``max_false_alarm ** stages`` (4 stages, 0.05, 0.25: 0.25, 0.0292, 0.0292, 0.0292);
    all ``max_false_alarm`` when ``first_stage_false_alarm`` is None."""
    n, fa = params.stages, params.max_false_alarm
    first = max(params.first_stage_false_alarm or fa, fa)
    if n == 1 or first == fa:
        return [fa] * n
    rest = (fa ** n / first) ** (1.0 / (n - 1))
    return [first] + [rest] * (n - 1)


def feature_pool(params: TrainParams):
    """(pool features, number of all features) of the window, seeded."""
    if params.feature == "haar":
        allf = haar.enumerate_haar(params.window, params.haar_mode)
    else:
        allf = lbp.enumerate_lbp(params.window)
    idx = haar.sample_pool(len(allf), params.pool_size, params.seed)
    return allf.subset(idx), len(allf)


def _kind(params: TrainParams) -> str:
    return "HAAR" if params.feature == "haar" else "LBP"


def mine_negatives(cascade: Cascade, negatives, n: int, rng: np.random.Generator, batch: int = 0,
                   max_scanned: int = 30_000_000, per_image: int | None = None,
                   pyramid_step: float = 1.25) -> tuple[np.ndarray, int, float]:
    """Up to ``n`` negative windows (k, H, W) uint8 that ``cascade`` accepts, the number
    of windows tried and the share of them accepted (the cascade's false-alarm rate).

    Each pick: a random image, scanned over a pyramid of scales (``s0 * 1.25^k``, ``s0``
    random in [1, 1.25), while the window fits; visited in random order, and only until
    ``4 * per_image`` windows were accepted) on a grid of window positions with a random
    step (1-2 px) and offset, every window evaluated (whole-grid slices while many
    survive); at most ``per_image`` of the accepted windows (a random choice) are kept from
    one pick so that the negatives come from many images. Windows cv2 rejects outright
    (contrast) are not counted as tried.
    """
    import cv2
    W, H = cascade.window
    per_image = per_image or max(5, n // 100)
    out, got, scanned, accepted, tries = [], 0, 0, 0, 0
    n_st = len(cascade.stages)
    cache: dict = {}
    while got < n and scanned < max_scanned:
        tries += 1
        if tries > 50 * len(negatives) + 1000 and scanned == 0:
            raise ValueError(f"negative images smaller than the {W}x{H} window")
        img = negatives[int(rng.integers(len(negatives)))]
        Hi, Wi = img.shape
        step = int(rng.integers(1, 3))
        sc = float(rng.uniform(1.0, pyramid_step))
        found = []  # (ImageWindows, accepted indices)
        scales = []
        while Wi / sc >= W and Hi / sc >= H:
            scales.append(sc)
            sc *= pyramid_step
        n_found = 0
        for sc in rng.permutation(scales):   # random order: stop early when acceptance is high
            if n_found >= 4 * per_image:
                break
            sz = (int(round(Wi / sc)), int(round(Hi / sc)))
            im = img if sz == (Wi, Hi) else cv2.resize(img, sz, interpolation=cv2.INTER_LINEAR_EXACT)
            ox, oy = int(rng.integers(step)), int(rng.integers(step))
            grid = ImageWindows.on_grid(im, (W, H), cascade.features, cascade.feature_type, ox, oy, step,
                                        cache=cache)
            if grid.n == 0:
                continue
            reached = run_cascade(cascade, grid)
            scanned += int(grid.ok.sum())
            acc = np.flatnonzero(reached == n_st)
            accepted += len(acc)
            if len(acc):
                found.append((grid, acc))
                n_found += len(acc)
        if found:
            allw = np.concatenate([np.stack([np.full(len(a), k), a], 1) for k, (_, a) in enumerate(found)])
            pick = allw[np.sort(rng.permutation(len(allw))[:min(per_image, n - got)])]
            for k in np.unique(pick[:, 0]):
                out.append(found[int(k)][0].crops(pick[pick[:, 0] == k, 1]))
            got += len(pick)
    samples = np.concatenate(out) if out else np.zeros((0, H, W), np.uint8)
    return samples, scanned, accepted / max(scanned, 1)


def _to_tree(st, pool_to_final: dict, categorical: bool) -> WeakTree:
    fi = pool_to_final.setdefault(st.feature, len(pool_to_final))
    if categorical:
        return stump_tree(fi, 0.0, st.left, st.right, subset_to_words(st.left_codes))
    return stump_tree(fi, st.threshold, st.left, st.right)


def train_cascade(positives: np.ndarray, negatives, params: TrainParams = TrainParams(),
                  log=print) -> tuple[Cascade, TrainReport]:
    """Train a cascade from positive samples (n, H, W) uint8 and negative images
    (a sequence of grey uint8 images, e.g. :class:`.data.NegativeImages`)."""
    W, H = params.window
    positives = np.asarray(positives)
    if positives.ndim != 3 or positives.shape[1:] != (H, W) or positives.dtype != np.uint8:
        raise ValueError(f"positives must be (n, {H}, {W}) uint8 window samples, got {positives.dtype} {positives.shape}")
    if len(positives) == 0:
        raise ValueError("no positive samples")
    if len(negatives) == 0:
        raise ValueError("no negative images")
    log = log or (lambda *a: None)
    rng = np.random.default_rng(params.seed)
    pool, n_all = feature_pool(params)
    kind = _kind(params)
    categorical = kind == "LBP"
    pos_order = rng.permutation(len(positives))
    positives = positives[pos_order]
    sp = {"boostType": params.boost_type, "minHitRate": float(params.min_hit_rate),
          "maxFalseAlarm": float(params.max_false_alarm), "weightTrimRate": float(params.weight_trim_rate),
          "maxDepth": 1, "maxWeakCount": int(params.max_weak_count)}
    fp = {"maxCatCount": 256 if categorical else 0, "featSize": 1}
    if not categorical:
        fp["mode"] = params.haar_mode
    pool_to_final: dict[int, int] = {}
    stages: list[Stage] = []
    report = TrainReport(asdict(params), len(pool), n_all)
    required = params.max_false_alarm ** params.stages
    report.stop_reason = f"{params.stages} stages trained"

    def current(pool_features: bool) -> Cascade:
        if pool_features:  # stages index the pool directly while training
            return Cascade(kind, (W, H), pool, stages_pool, sp, fp)
        order = sorted(pool_to_final, key=pool_to_final.get)
        return Cascade(kind, (W, H), pool.subset(order), stages, sp, fp)

    stages_pool: list[Stage] = []
    targets = stage_false_alarms(params)
    for si in range(params.stages):
        t0 = time.perf_counter()
        cas = current(True)
        pw = SampleWindows(positives, pool, kind)
        reached = run_cascade(cas, pw)
        pos_ok = np.flatnonzero(reached == len(stages_pool))[:params.max_pos]
        if len(pos_ok) < 10:
            report.stop_reason = f"stage {si}: only {len(pos_ok)} positives left"
            break
        neg, scanned, acceptance = mine_negatives(cas, negatives, params.max_neg, rng, params.neg_batch,
                                                  params.max_scanned)
        t1 = time.perf_counter()
        if len(neg) < 10:
            report.stop_reason = f"stage {si}: only {len(neg)} negative windows accepted of {scanned} tried"
            break
        if si > 0 and acceptance <= required:
            report.stop_reason = f"stage {si}: false-alarm rate {acceptance:.3g} <= required {required:.3g}"
            break
        samples = np.concatenate([positives[pos_ok], neg])
        y = np.concatenate([np.ones(len(pos_ok), np.int8), np.zeros(len(neg), np.int8)])
        X = SampleWindows(samples, pool, kind).values(np.arange(len(pool)))
        t2 = time.perf_counter()
        res = train_stage(X, y, params.boost(targets[si]), categorical)
        del X
        t3 = time.perf_counter()
        identity = {s.feature: s.feature for s in res.stumps}  # pool indices while training
        stages_pool.append(Stage(res.threshold, [_to_tree(s, identity, categorical) for s in res.stumps]))
        stages.append(Stage(res.threshold, [_to_tree(s, pool_to_final, categorical) for s in res.stumps]))
        rec = {"stage": si, "n_pos": int(len(pos_ok)), "n_neg": int(len(neg)), "scanned": int(scanned),
               "acceptance": float(acceptance), "n_weak": len(res.stumps), "target_false_alarm": targets[si],
               "hit_rate": res.hit_rate[-1],
               "false_alarm": res.false_alarm[-1], "hr_history": res.hit_rate, "fa_history": res.false_alarm,
               "threshold": res.threshold, "t_mining": t1 - t0, "t_features": t2 - t1, "t_boost": t3 - t2}
        report.stages.append(rec)
        log(f"[train] stage {si}: {rec['n_pos']} pos, {rec['n_neg']} neg (acceptance {acceptance:.3g}), "
            f"{rec['n_weak']} weak, HR {rec['hit_rate']:.4f}, FA {rec['false_alarm']:.4f}; "
            f"mining {rec['t_mining']:.1f} s, features {rec['t_features']:.1f} s, boosting {rec['t_boost']:.1f} s")
    if not stages:
        raise ValueError(f"no stage could be trained: {report.stop_reason}")
    return current(False), report
