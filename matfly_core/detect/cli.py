"""``python -m matfly_core train DIR ...`` and ``python -m matfly_core compare-detectors DIR``.

``train`` reads a dataset folder, trains one detector on it and writes it:
Haar / LBP cascades as OpenCV cascade XML (``cv2.CascadeClassifier`` loads it), HOG as
OpenCV's HOG file; a ``.report.json`` beside it says what each stage did.

``compare-detectors`` holds out a seeded share of the positive and negative frames
(``--holdout``), trains Haar, LBP and HOG (truth labels) and Haar on the automatic labels
on the rest, and scores them on the held-out frames seen from flight-like poses (``beta >=
--min-beta-eval`` degrees from the top, car at least the window size and at least 80 %
visible): a table on screen and ``compare.json``. Each detector runs once per frame; every
fusion, and the fused box made tight by :mod:`.refine` ("hit_rate_refined"), scores the
same boxes.

Defaults (why: :data:`DEFAULT_WINDOW`, :data:`.cascade.DEFAULT_MAX_FALSE_ALARM`, :data:`DEFAULT_MIN_BETA`,
:data:`DEFAULT_FUSION`):
window 40 x 24, false-alarm target 0.04 per stage, training views beta >= 45 deg, one box
per frame = the most-supported box ("strongest").
"""
from __future__ import annotations

import argparse
import csv
import json
import time
from dataclasses import asdict, replace
from pathlib import Path

import numpy as np

from .training import save_detector, train_detector


def _cascade_defaults() -> tuple[tuple[int, int], float]:
    from .cascade import DEFAULT_MAX_FALSE_ALARM, DEFAULT_WINDOW
    return DEFAULT_WINDOW, DEFAULT_MAX_FALSE_ALARM


__all__ = ["parse_window", "split_frames", "DEFAULT_WINDOW", "DEFAULT_MIN_BETA", "DEFAULT_FUSION"]

#: Default detection window (W, H) px: :data:`.cascade.DEFAULT_WINDOW` (why: see there).
DEFAULT_WINDOW, DEFAULT_MAX_FALSE_ALARM = _cascade_defaults()
DEFAULT_WINDOW_TEXT = f"{DEFAULT_WINDOW[0]}x{DEFAULT_WINDOW[1]}"
#: Default training subset of the hemisphere: views at least 45 deg from the top (1313 of
#: the 2626 default positives). The test views are beta >= 60 deg; near-top views look
#: nothing like what the drone sees (48x24, max fusion, same held-out frames: 78.9 % with
#: beta >= 30, 80.1 % with beta >= 45).
DEFAULT_MIN_BETA = 45.0
#: Default fusion: the box supported by most raw windows (``detectMultiScale2``'s counts),
#: not the paper's largest box, which picks loose boxes (44x24, beta >= 45: 85.4 % vs 81.3 %).
DEFAULT_FUSION = "strongest"


def parse_window(text: str) -> tuple[int, int]:
    """'48x32' -> (48, 32)."""
    try:
        w, h = (int(v) for v in str(text).lower().split("x"))
    except ValueError:
        raise ValueError(f"window {text!r} must look like WxH, e.g. 48x32") from None
    if w < 6 or h < 6:
        raise ValueError(f"window {text!r} too small (>= 6x6)")
    return w, h


def split_frames(paths: list[str], holdout: float, seed: int) -> tuple[set, set]:
    """(train, test) path sets: a seeded ``holdout`` share goes to test."""
    if not 0 <= holdout < 1:
        raise ValueError(f"holdout {holdout!r} must be in [0, 1)")
    rng = np.random.default_rng(seed + 7919)
    order = rng.permutation(len(paths))
    k = int(round(holdout * len(paths)))
    test = {paths[i] for i in order[:k]}
    return set(paths) - test, test


def _dataset(root: str) -> Path:
    p = Path(root)
    if not p.is_dir():
        raise ValueError(f"dataset folder {root!r} does not exist")
    return p


def _neg_paths(root: Path) -> list[str]:
    from .data import NegativeImages
    return NegativeImages(root).paths


def _own_detector(path: Path) -> bool:
    """A detector file ``train`` wrote: its ``.report.json`` is beside it."""
    return Path(path).with_suffix(".report.json").is_file()


def _cmd_train(args: argparse.Namespace) -> int:
    from ..common.io import check_output_file
    check_output_file(args.out, "train", force=args.force, inputs=(args.dir, args.real_negatives),
                      what="detector file", own=_own_detector)
    if args.real_negatives is not None and args.recipe not in ("hog", "cnn"):
        raise ValueError(f"--real-negatives {args.real_negatives!r} needs --recipe hog or --recipe cnn "
                         f"(not {args.recipe!r})")
    root = _dataset(args.dir)
    from .data import read_labels
    read_labels(root, args.labels)             # a bad labels file fails before minutes of training
    if args.real_negatives is not None:
        from .hog_training import real_negative_images
        real_negative_images(args.real_negatives)          # a bad folder fails before minutes of training
    window = parse_window(args.window)
    if args.feature not in ("haar", "lbp", "hog"):
        raise ValueError(f"--feature {args.feature!r} not allowed; allowed: haar, lbp, hog")
    t0 = time.perf_counter()
    if args.recipe == "hog":
        from ..common.io import atomic_write_text
        from .hog_pyramid import save_hog_model
        from .hog_training import train_hog_family
        (hog, w, b), rep = train_hog_family(root, {"seed": args.seed}, real_negatives=args.real_negatives)
        rep["seconds"] = time.perf_counter() - t0
        rep["real_negatives"] = args.real_negatives
        out = Path(args.out)
        save_hog_model(hog, w, b, out)
        atomic_write_text(out.with_suffix(".report.json"), json.dumps(rep, indent=1, default=str))
        print(f"[train] written {out} ({rep['seconds']:.1f} s)")
        return 0
    if args.recipe == "cnn":
        from ..common.io import atomic_write_text
        from .cnn_training import require_torch, save_cnn_model, train_cnn_family
        try:
            require_torch()
        except ImportError as exc:
            raise ValueError(str(exc)) from None
        net, rep = train_cnn_family(root, {"seed": args.seed}, real_negatives=args.real_negatives)
        rep["seconds"] = time.perf_counter() - t0
        rep["real_negatives"] = args.real_negatives
        out = Path(args.out)
        save_cnn_model(net, out)
        atomic_write_text(out.with_suffix(".report.json"), json.dumps(rep, indent=1, default=str))
        print(f"[train] written {out} ({rep['seconds']:.1f} s)")
        return 0
    if args.recipe == "default":
        from .default import train_default_cascade
        obj, rep = train_default_cascade(root, {"seed": args.seed})
        args.feature = "haar"
    else:
        keep = None
        if args.max_offset is not None:
            from .default import following_positives
            keep = following_positives(root, args.max_offset)
        obj, rep = train_detector(root, args.feature, args.stages, args.labels, window, args.min_hit_rate,
                                  args.max_false_alarm, args.seed, args.pool, args.max_pos, args.max_neg,
                                  args.fit, args.min_beta, pos_paths=keep, boost=args.boost,
                                  first_stage_false_alarm=args.first_stage_false_alarm, mirror=args.mirror,
                                  max_weak_count=args.max_weak)
    out = Path(args.out)
    rep["seconds"] = time.perf_counter() - t0
    save_detector(obj, args.feature, out, rep)
    print(f"[train] written {out} ({rep['seconds']:.1f} s)")
    return 0


def _eval_frames(root: Path, paths: set, neg_paths: set, window, min_beta: float, min_visible: float = 0.8):
    """Held-out frames (path, grey, truth box | None): flight-like positives and negatives."""
    import cv2
    out = []
    W, H = window
    with open(root / "labels_truth.csv", newline="") as f:
        for r in csv.DictReader(f):
            if r["path"] not in paths or r.get("x", "") == "":
                continue
            box = tuple(int(float(r[k])) for k in ("x", "y", "w", "h"))
            beta = float(r.get("beta") or 90)
            vis = float(r.get("visible_fraction") or 1)
            if np.degrees(beta) < min_beta or vis < min_visible or box[2] < W or box[3] < H:
                continue
            out.append((r["path"], cv2.imread(str(root / r["path"]), cv2.IMREAD_GRAYSCALE), box))
    for p in sorted(neg_paths):
        out.append((p, cv2.imread(str(root / p), cv2.IMREAD_GRAYSCALE), None))
    return out


def _cmd_compare(args: argparse.Namespace) -> int:
    from ..common.io import atomic_write_text, check_output_dir, json_text, staged_dir
    from .data import read_labels
    from .detector import Cv2CascadeDetector
    from .evaluate import evaluate, run_detector
    from .refine import refine_detections
    from .hog import HogDetector
    from .refine import RefinedDetector
    from .views_eval import evaluate_views, format_view_scores
    from ..training.flight_views import CONDITIONS
    inputs = (args.dir, args.test, args.paper_set)
    check_output_dir(args.out, "compare-detectors", force=args.force, inputs=inputs, what="comparison folder")
    root = _dataset(args.dir)
    view_conditions = [c.strip() for c in args.view_conditions.split(",") if c.strip()]
    for c in view_conditions:
        if c not in CONDITIONS:
            raise ValueError(f"--view-conditions: unknown condition {c!r}; allowed: {', '.join(CONDITIONS)}")
    if args.paper_set:
        if args.views < 1:
            raise ValueError(f"--paper-set scores the reality gap on flight-like views: it needs --views >= 1, "
                             f"got --views {args.views}")
        _dataset(args.paper_set)
        from ..training.dataset import load_meta
        if load_meta(args.paper_set).get("params", {}).get("variation") != "paper":
            raise ValueError(f"--paper-set {args.paper_set!r} is not a paper-variation dataset "
                             "(acquire --variation paper)")
    window = parse_window(args.window)
    eval_size = parse_window(args.eval_min_size) if args.eval_min_size else window
    runs = []
    for item in args.runs.split(","):
        feature, labels, *more = item.strip().split(":")
        stages = more[0] if more else str(args.stages)
        if feature not in ("haar", "lbp", "hog") or labels not in ("truth", "auto") or len(more) > 1 \
                or not stages.isdigit() or int(stages) < 1:
            raise ValueError(f"--runs item {item!r} must be FEATURE:LABELS[:STAGES] with haar|lbp|hog, "
                             "truth|auto and a whole number of stages >= 1")
        runs.append((feature, labels, int(stages)))
    pos_all = [r["path"] for r in read_labels(root, "truth")]
    neg_all = _neg_paths(root)
    if args.test:
        test_root = _dataset(args.test)
        pos_train, neg_train = set(pos_all), set(neg_all)
        frames = _eval_frames(test_root, {r["path"] for r in read_labels(test_root, "truth")},
                              set(_neg_paths(test_root)), eval_size, args.min_beta_eval)
    else:
        pos_train, pos_test = split_frames(pos_all, args.holdout, args.seed)
        neg_train, neg_test = split_frames(neg_all, args.holdout, args.seed + 1)
        frames = _eval_frames(root, pos_test, neg_test, eval_size, args.min_beta_eval)
    if not frames:
        raise ValueError("no held-out frames to evaluate on")
    out = Path(args.out)
    # put in place of out whole at the end: a rerun never mixes runs
    with staged_dir(out, "compare-detectors", force=args.force, inputs=inputs) as work:
        results = []
        for feature, labels, stages in runs:
            t0 = time.perf_counter()
            obj, rep = train_detector(root, feature, stages, labels, window, args.min_hit_rate, args.max_false_alarm,
                                      args.seed, args.pool, args.max_pos, args.max_neg, "pad", args.min_beta,
                                      pos_train, neg_train, first_stage_false_alarm=args.first_stage_false_alarm)
            t_train = time.perf_counter() - t0
            path = work / (f"{feature}_{labels}.xml" if stages == args.stages or feature == "hog"
                          else f"{feature}_{labels}_{stages}st.xml")
            save_detector(obj, feature, path, rep | {"seconds": t_train})
            det = HogDetector(obj) if feature == "hog" else Cv2CascadeDetector(path, scale_factor=1.1, min_neighbors=3)
            dets = run_detector(det, frames)   # once; every fusion scores the same boxes
            ev = evaluate(dets, frames, args.fusion, name=f"{feature}/{labels}")
            other = {f: evaluate(dets, frames, f).metrics["hit_rate"]
                     for f in ("max", "average", "matfly", "strongest") if f != args.fusion}
            ref = evaluate(refine_detections(dets, frames, args.fusion), frames, args.fusion).metrics
            m = dict(ev.metrics, detector=feature, labels=labels, stages=(len(obj.stages) if feature != "hog" else None),
                     train_seconds=t_train,
                     hit_rate_other_fusions=other, hit_rate_refined=ref["hit_rate"],
                     false_box_rate_neg_refined=ref["false_box_rate_neg"], ms_per_frame_refined=ref["ms_per_frame"],
                     n_weak=(obj.n_weak if feature != "hog" else None))
            if args.views > 0:      # flight-like views: per condition and sector, the box fused and refined
                m["views"] = evaluate_views(RefinedDetector(det, args.fusion), conditions=view_conditions,
                                            n=args.views, seed=args.views_seed, n_negatives=args.views)
            results.append(m)
            print(f"[compare] {feature}/{labels}/{stages}: hit {m['hit_rate']:.3f} ({m['hit_rate_refined']:.3f} refined), "
                  f"false box (neg) {m['false_box_rate_neg']:.3f}, AP {m['ap']:.3f}, {m['ms_per_frame']:.1f} ms/frame")
        head = ["detector", "labels", "stages", "hit_rate", "hit_rate_refined", "miss_rate", "false_box_rate_pos",
                "false_box_rate_neg", "precision", "recall", "ap", "ms_per_frame", "train_seconds"]
        width = [max(len(h), 8) for h in head]
        print("  ".join(h.ljust(w) for h, w in zip(head, width)))
        for m in results:
            print("  ".join((f"{m[h]:.3f}" if isinstance(m[h], float) else str(m[h])).ljust(w)
                            for h, w in zip(head, width)))
        for m in results:
            if "views" in m:
                print(format_view_scores(m["views"], f"{m['detector']}/{m['labels']}/{m['stages']} on flight-like "
                                                     f"views (seed {args.views_seed}), box fused and refined"))
        gap = reality_gap(args.paper_set, root, work, args.views, args.views_seed) if args.paper_set else None
        if gap is not None:
            print(format_reality_gap(gap))
        atomic_write_text(work / "compare.json", json_text({"args": vars(args) | {"func": None},
                                                            "n_frames": len(frames), "results": results,
                                                            "reality_gap": gap},
                                                           indent=1, default=str))
    print(f"[compare] written {out / 'compare.json'}")
    return 0


def reality_gap(paper_root, randomized_root, work: Path, n: int, seed: int) -> dict:
    """The default detector's cascade trained (:func:`.default.train_default_cascade`) on the
    paper's set and on the randomised set, each scored on clean flight-like views (the
    paper's blue sedan) and on randomised ones (any paint, body, light, camera effects):
    ``{"paper": {"clean": rate, "randomized": rate, ...}, "randomized": {...}}``."""
    from .default import DefaultDetector, train_default_cascade
    from .views_eval import evaluate_views
    out: dict = {}
    for name, root in (("paper", Path(paper_root)), ("randomized", Path(randomized_root))):
        t0 = time.perf_counter()
        cascade, rep = train_default_cascade(root)
        path = work / f"gap_{name}.xml"
        save_detector(cascade, "haar", path, rep | {"seconds": time.perf_counter() - t0})
        s = evaluate_views(DefaultDetector([path]), conditions=("blue", "randomized"), n=n, seed=seed,
                           n_negatives=n)
        out[name] = {"clean": s["conditions"]["blue"]["hit_rate"], "randomized": s["conditions"]["randomized"]["hit_rate"],
                     "false_boxes_clean": s["negatives"]["blue"]["false_box_rate"],
                     "false_boxes_noisy": s["negatives"]["blue_noisy"]["false_box_rate"], "scores": s}
    return out


def format_reality_gap(gap: dict) -> str:
    """The reality-gap table of :func:`reality_gap` as text."""
    lines = ["reality gap: hits on flight-like views (the default detector's design on each cascade)",
             "trained on        clean views (blue sedan)   randomised views   false boxes (clean / noisy)"]
    for name, g in gap.items():
        lines.append(f"{name + ' set':17s} {100 * g['clean']:6.1f} %                   {100 * g['randomized']:6.1f} %"
                     f"           {100 * g['false_boxes_clean']:.1f} / {100 * g['false_boxes_noisy']:.1f} %")
    return "\n".join(lines)
