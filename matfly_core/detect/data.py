"""Training data for the detectors, read from a dataset folder (the training-data format).

A dataset folder holds ``positives/*.png`` with their boxes in ``labels_truth.csv``
(ground truth, the paper's "corrected" labels; columns path, index, alpha, beta, x, y,
w, h, ...) and ``labels_auto.csv`` (the automatic, "uncorrected" labels; path, x, y, w, h,
cx, cy, found), and ``negatives/*.png`` listed in ``negatives.txt``.

A positive sample is the labelled box cut out and resized to the detection window
(``fit="pad"``: the box is first grown to the window's aspect ratio around its centre, so
the car is not distorted and the sample looks like what the detector's window will see;
``fit="stretch"``: the box itself is resized, as ``opencv_createsamples`` does). Views
from near the top of the hemisphere (``beta`` small) look nothing like the drone's
flight views; ``min_beta_deg`` drops them.
"""
from __future__ import annotations

import csv
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..common.io import read_image

__all__ = ["PositiveSet", "load_positives", "crop_to_window", "NegativeImages", "read_labels",
           "box_statistics", "FITS", "LABELS"]

FITS = ("pad", "stretch")
LABELS = ("truth", "auto")


def read_labels(root: Path, labels: str) -> list[dict]:
    """Rows of the labels CSV with ``box`` (x, y, w, h) or None, and ``beta`` (rad) or None."""
    if labels not in LABELS:
        raise ValueError(f"labels {labels!r} not allowed; allowed: {', '.join(LABELS)}")
    from ..training.labelling import read_boxes_csv, read_truth_checked
    path = root / ("labels_truth.csv" if labels == "truth" else "labels_auto.csv")
    if not path.is_file():
        raise ValueError(f"{path} does not exist (is {root} a dataset folder?)")
    truth_rows = read_truth_checked(root) if (root / "labels_truth.csv").is_file() else []
    rows = truth_rows if labels == "truth" else read_boxes_csv(path, expected_rows=len(truth_rows) or None)
    beta = {}
    for r in truth_rows:
        if r.get("beta") not in (None, ""):
            try:
                beta[r["path"]] = float(r["beta"])
            except ValueError:
                raise ValueError(f"{root / 'labels_truth.csv'}: beta {r['beta']!r} of {r['path']} is not a "
                                 "number") from None
    out = []
    for i, r in enumerate(rows):
        vals = [r.get(k, "") for k in ("x", "y", "w", "h")]
        found = r.get("found", "1") not in ("0", "False", "false")
        try:
            box = None if (not found or any(v in ("", None) for v in vals)) else tuple(int(float(v)) for v in vals)
        except ValueError:
            raise ValueError(f"{path} line {i + 2}: box {vals} is not numeric") from None
        out.append({"path": r["path"], "box": box, "beta": beta.get(r["path"])})
    return out


def crop_to_window(gray: np.ndarray, box, window: tuple[int, int], fit: str = "pad") -> np.ndarray:
    """The box's content as a (H, W) uint8 window sample (edge pixels repeated outside)."""
    import cv2
    if fit not in FITS:
        raise ValueError(f"fit {fit!r} not allowed; allowed: {', '.join(FITS)}")
    W, H = window
    x, y, w, h = (float(v) for v in box)
    if fit == "pad":
        a = W / H
        if w / h < a:
            x, w = x - (h * a - w) / 2, h * a
        else:
            y, h = y - (w / a - h) / 2, w / a
    x0, y0 = int(np.floor(x)), int(np.floor(y))
    x1, y1 = max(int(np.ceil(x + w)), x0 + 1), max(int(np.ceil(y + h)), y0 + 1)
    Hi, Wi = gray.shape
    pad = max(0, -x0, -y0, x1 - Wi, y1 - Hi)
    g = np.pad(gray, pad, mode="edge") if pad else gray
    patch = g[y0 + pad:y1 + pad, x0 + pad:x1 + pad]
    interp = cv2.INTER_AREA if patch.shape[1] >= W else cv2.INTER_LINEAR
    return cv2.resize(patch, (W, H), interpolation=interp)


@dataclass
class PositiveSet:
    """Window-sized positive samples (n, H, W) uint8, with where they came from."""

    samples: np.ndarray
    paths: list[str]
    boxes: list[tuple]
    skipped: dict = field(default_factory=dict)


def load_positives(root: str | Path, labels: str = "truth", window: tuple[int, int] = (48, 32),
                   fit: str = "pad", min_beta_deg: float | None = None,
                   paths: set[str] | None = None, mirror: bool = False) -> PositiveSet:
    """Positive samples of a dataset folder (see the module docstring).

    ``paths``: only these positives (e.g. a training split). ``mirror``: each sample also
    mirrored left to right (a car is left-right symmetric: the mirror image of the view
    from azimuth alpha is the view from -alpha, in another light). Frames without a box
    (not found / car hidden) are skipped and counted; a box outside its image or a window
    larger than every box is a ValueError.
    """
    root = Path(root)
    rows = read_labels(root, labels)
    if not rows:
        raise ValueError(f"{root}: no positives in the {labels} labels")
    W, H = window
    samples, ps, bs = [], [], []
    skipped = {"no_box": 0, "near_top": 0, "not_selected": 0}
    largest = (0, 0)
    for r in rows:
        if paths is not None and r["path"] not in paths:
            skipped["not_selected"] += 1
            continue
        if r["box"] is None or r["box"][2] <= 0 or r["box"][3] <= 0:
            skipped["no_box"] += 1
            continue
        if min_beta_deg is not None and r["beta"] is not None and np.degrees(r["beta"]) < min_beta_deg:
            skipped["near_top"] += 1
            continue
        gray = read_image(root / r["path"], "gray")
        x, y, w, h = r["box"]
        if x < 0 or y < 0 or x + w > gray.shape[1] or y + h > gray.shape[0]:
            raise ValueError(f"{r['path']}: box {r['box']} lies outside the {gray.shape[1]}x{gray.shape[0]} image")
        largest = (max(largest[0], w), max(largest[1], h))
        samples.append(crop_to_window(gray, r["box"], window, fit))
        ps.append(r["path"])
        bs.append(r["box"])
    if not samples:
        raise ValueError(f"{root}: no usable positives ({skipped})")
    if largest[0] < W and largest[1] < H:
        raise ValueError(f"window {W}x{H} larger than every box (largest {largest[0]}x{largest[1]}): "
                         "choose a smaller --window")
    arr = np.stack(samples)
    if mirror:
        arr = np.concatenate([arr, arr[:, :, ::-1]])
        ps, bs = ps + [p + "#mirror" for p in ps], bs + bs
    return PositiveSet(np.ascontiguousarray(arr), ps, bs, skipped)


class NegativeImages:
    """The negative images of a dataset (grey, loaded on demand and cached)."""

    def __init__(self, root: str | Path, paths: list[str] | None = None, cache_bytes: int = 2 << 30) -> None:
        root = Path(root)
        if paths is None:
            lst = root / "negatives.txt"
            if lst.is_file():
                paths = [p.strip() for p in lst.read_text().splitlines() if p.strip()]
            else:
                paths = [f"negatives/{p.name}" for p in sorted((root / "negatives").glob("*.png"))]
        if not paths:
            raise ValueError(f"{root}: no negative images (negatives.txt / negatives/*.png)")
        self.root, self.paths = root, list(paths)
        self._cache: dict[int, np.ndarray] = {}
        self._bytes, self._limit = 0, cache_bytes

    def __len__(self) -> int:
        return len(self.paths)

    def __getitem__(self, i: int) -> np.ndarray:
        img = self._cache.get(i)
        if img is None:
            img = read_image(self.root / self.paths[i], "gray")
            if self._bytes + img.nbytes <= self._limit:
                self._cache[i] = img
                self._bytes += img.nbytes
        return img


def box_statistics(root: str | Path, labels: str = "truth") -> dict:
    """Box width/height/aspect percentiles of a dataset (to choose the window)."""
    rows = [r for r in read_labels(Path(root), labels) if r["box"] is not None]
    if not rows:
        raise ValueError(f"{root}: no boxes")
    b = np.array([r["box"] for r in rows], float)
    asp = b[:, 2] / b[:, 3]
    q = [5, 25, 50, 75, 95]
    return {"n": len(b), "width": dict(zip(q, np.percentile(b[:, 2], q).round(1).tolist())),
            "height": dict(zip(q, np.percentile(b[:, 3], q).round(1).tolist())),
            "aspect": dict(zip(q, np.percentile(asp, q).round(3).tolist()))}
