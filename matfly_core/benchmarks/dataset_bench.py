"""Bench of chapter 02/03: frame acquisition (frames per second per worker count, the
paper-size run) and auto-labelling (time, miss rate and IoU against the truth).

``python -m matfly_core bench dataset`` renders the paper-size randomised dataset once (2626 +
10504 frames at 400 x 300, each with its own paint, body, light, clutter and camera effects;
target < 3 min on 2 cores) and labels its 2626 positives with the book's pipeline (target
< 30 s; miss rate < 3 %, median IoU > 0.8, the other thresholds beside it). ``--quick`` does the same on a small
dataset (10 x 5 poses). Why these targets: the dataset is made again whenever the world
changes (its fingerprint changes), so acquiring and labelling it must take minutes, not an
afternoon; the paper's auto-labelling missed 8.18 % of the frames (215 of 2626), the book's
aims at under a third of that; a median IoU of 0.8 is a box off by about a ninth of its
width, tight enough to train the cascade on. Wall time depends on what else runs on the machine, so each
acquisition row also gives the CPU time per frame (parent and workers).
"""
from __future__ import annotations

import os
import shutil
import tempfile
import time
from pathlib import Path

from . import Row
from ..training.dataset import AcquireParams, acquire
from ..training.labelling import METHODS, LabelParams, label_dataset, score_labels


def _cpu() -> float:
    t = os.times()
    return t.user + t.system + t.children_user + t.children_system


def _acquire_rows(case: str, params: AcquireParams, workers: int, root: Path, target_s: float | None) -> list[Row]:
    out = root / f"{case}-w{workers}"
    c0, t0 = _cpu(), time.perf_counter()
    acquire(out, params, workers=workers, progress=False)
    dt, cpu = time.perf_counter() - t0, _cpu() - c0
    n = params.n_positives + params.n_negatives
    extra = {"frames": n, "seconds": round(dt, 2), "cpu_seconds": round(cpu, 2),
             "size": f"{params.width}x{params.height}", "workers": workers,
             "load_avg_1min": round(os.getloadavg()[0], 2)}
    rows = [Row("dataset", f"acquire {case} w={workers}", "frames/s", n / dt, "frames/s", extra=extra),
            Row("dataset", f"acquire {case} w={workers}", "cpu per frame", 1e3 * cpu / n, "ms", extra=extra)]
    if target_s is not None:
        rows.append(Row("dataset", f"acquire {case} w={workers}", "wall time", dt, "s",
                        target=f"< {target_s:.0f} s", ok=dt < target_s, extra=extra))
    return rows


def _label_rows(case: str, root: Path, n_expected: int, target_s: float | None) -> list[Row]:
    rows = []
    t0 = time.perf_counter()
    book = LabelParams().method
    label_dataset(root, LabelParams(), progress=False)
    dt = time.perf_counter() - t0
    rows.append(Row("dataset", f"label {case} {book}", "time", dt, "s",
                    target=None if target_s is None else f"< {target_s:.0f} s for {n_expected}",
                    ok=None if target_s is None else dt < target_s,
                    extra={"frames": n_expected, "ms_per_frame": round(1e3 * dt / max(n_expected, 1), 2)}))
    scores = score_labels(root, METHODS, progress=False)
    for m, s in scores["methods"].items():
        is_book = m == book
        rows.append(Row("dataset", f"label {case} {m}", "miss rate", 100 * s["miss_rate"], "%",
                        peer="MAT-Fly paper", peer_value=8.18,
                        ratio=(8.18 / (100 * s["miss_rate"])) if s["miss_rate"] > 0 else None,
                        target="< 3 %" if is_book else None, ok=(100 * s["miss_rate"] < 3) if is_book else None,
                        extra={"first_failed_index": s["first_failed_index"], "missed": s["missed"],
                               "wrong_iou_below_0.5": s["wrong"]}))
        rows.append(Row("dataset", f"label {case} {m}", "IoU median", s["iou_median"], "",
                        target="> 0.8" if is_book else None, ok=(s["iou_median"] > 0.8) if is_book else None,
                        extra={"iou_mean": round(s["iou_mean"], 4), "iou_p5": round(s["iou_p5"], 4)}))
    return rows


def run(quick: bool = False) -> list[Row]:
    rows: list[Row] = []
    cores = os.cpu_count() or 1
    root = Path(tempfile.mkdtemp(prefix="matfly-dataset-bench-"))
    try:
        small = AcquireParams(alpha_steps=10, beta_steps=5)            # 50 + 200 frames
        for w in sorted({1, min(2, cores), cores}):
            rows += _acquire_rows("10x5", small, w, root, None)
        if quick:
            rows += _label_rows("10x5", root / f"10x5-w{cores}", small.n_positives, None)
        else:
            full = AcquireParams()                                    # 2626 + 10504 randomised frames
            rows += _acquire_rows("paper 101x26", full, cores, root, 180.0)
            rows += _label_rows("paper 101x26", root / f"paper 101x26-w{cores}", full.n_positives, 30.0)
    finally:
        shutil.rmtree(root, ignore_errors=True)
    return rows
