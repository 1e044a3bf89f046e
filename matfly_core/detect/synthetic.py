"""A tiny synthetic dataset in the training-data folder format (tests, chapter, smoke runs).

The "car" is a toy side view: a body rectangle, a lighter window band on its upper half
and two dark wheels, on a textured random background. Everything follows the seed.
"""
from __future__ import annotations

import csv
import io
import json
from pathlib import Path

import numpy as np

from ..common.io import atomic_write_bytes, atomic_write_text

__all__ = ["background", "draw_toy_car", "write_synthetic_dataset"]


def background(rng: np.random.Generator, size: tuple[int, int]) -> np.ndarray:
    """(H, W, 3) uint8 textured background: smooth blobs + gradient + noise."""
    import cv2
    W, H = size
    low = rng.random((max(H // 16, 2), max(W // 16, 2), 3))
    img = cv2.resize(low, (W, H), interpolation=cv2.INTER_CUBIC) * 170 + 40
    img += np.linspace(-30, 30, H)[:, None, None] * rng.choice([-1, 1])
    img += rng.normal(0, 12, (H, W, 1))
    for _ in range(rng.integers(2, 6)):  # clutter: random lines and boxes
        p0 = tuple(int(v) for v in rng.integers(0, [W, H]))
        p1 = tuple(int(v) for v in rng.integers(0, [W, H]))
        col = tuple(float(v) for v in rng.integers(0, 256, 3))
        if rng.random() < 0.5:
            cv2.line(img, p0, p1, col, int(rng.integers(1, 4)))
        else:
            cv2.rectangle(img, p0, (p0[0] + int(rng.integers(3, 20)), p0[1] + int(rng.integers(3, 20))), col, -1)
    return np.clip(img, 0, 255).astype(np.uint8)


def draw_distractor(img: np.ndarray, rng: np.random.Generator) -> None:
    """A car-like part on a negative: a body without its windows, or wheels and a window band."""
    import cv2
    H, W = img.shape[:2]
    w = int(rng.integers(30, max(31, W // 2)))
    h = int(w / rng.uniform(1.2, 2.5))
    x, y = int(rng.integers(0, max(W - w, 1))), int(rng.integers(0, max(H - h, 1)))
    body = tuple(float(v) for v in rng.integers(20, 200, 3))
    u = rng.random()
    if u < 0.33:
        cv2.rectangle(img, (x, y + h // 3), (x + w - 1, y + h - 1), body, -1)
    elif u < 0.66:  # a body with a window band but no wheels, squashed or stretched
        cv2.rectangle(img, (x, y + h // 3), (x + w - 1, y + h - 1), body, -1)
        cv2.rectangle(img, (x + w // 5, y), (x + 4 * w // 5, y + h // 3), body, -1)
        cv2.rectangle(img, (x + w // 4, y + h // 12), (x + 3 * w // 4, y + h // 3 - 1),
                      tuple(float(v) for v in rng.integers(90, 256, 3)), -1)
    else:
        cv2.rectangle(img, (x + w // 4, y), (x + 3 * w // 4, y + h // 4), (210, 220, 230), -1)
        r = max(h // 6, 2)
        for cx in (x + w // 5, x + 4 * w // 5):
            cv2.circle(img, (cx, y + h - r), r, (15, 15, 15), -1)


def draw_toy_car(img: np.ndarray, box: tuple[int, int, int, int], rng: np.random.Generator) -> None:
    """Draw the toy car filling ``box`` (x, y, w, h) in place."""
    import cv2
    x, y, w, h = box
    body = tuple(float(v) for v in rng.integers(20, 200, 3))
    glass = tuple(float(v) for v in rng.integers(90, 256, 3))
    cv2.rectangle(img, (x, y + h // 3), (x + w - 1, y + h - h // 5), body, -1)
    cv2.rectangle(img, (x + w // 5, y), (x + 4 * w // 5, y + h // 3), body, -1)
    cv2.rectangle(img, (x + w // 4, y + h // 12), (x + 3 * w // 4, y + h // 3 - 1), glass, -1)
    r = max(h // 6, 2)
    for cx in (x + w // 5, x + 4 * w // 5):
        cv2.circle(img, (cx, y + h - r), r, (15, 15, 15), -1)


def _png(img: np.ndarray) -> bytes:
    import cv2
    ok, buf = cv2.imencode(".png", img[..., ::-1].copy())
    return buf.tobytes()


def write_synthetic_dataset(root: str | Path, n_pos: int = 60, n_neg: int = 60, size: tuple[int, int] = (160, 120),
                            seed: int = 0, box_width: tuple[int, int] = (50, 110)) -> Path:
    """Write a toy dataset folder; returns its path. Negatives carry car-like parts (so a
    cascade needs several stages). Boxes are ground truth; the "auto"
    labels are the truth boxes jittered by a few pixels (one in ten missing)."""
    root = Path(root)
    rng = np.random.default_rng(seed)
    W, H = size
    truth, auto, info = [], [], []
    for i in range(n_pos):
        img = background(rng, size)
        w = int(rng.integers(box_width[0], min(box_width[1], W - 2) + 1))
        h = int(round(w / rng.uniform(1.5, 2.0)))
        h = min(h, H - 2)
        x, y = int(rng.integers(0, W - w + 1)), int(rng.integers(0, H - h + 1))
        draw_toy_car(img, (x, y, w, h), rng)
        img = np.clip(img + rng.normal(0, 6, img.shape), 0, 255).astype(np.uint8)
        p = f"positives/{i:06d}.png"
        atomic_write_bytes(root / p, _png(img))
        beta = float(rng.uniform(0.0, np.pi / 2))
        truth.append([p, i, f"{rng.uniform(0, 2 * np.pi):.6f}", f"{beta:.6f}", x, y, w, h,
                      f"{x + w / 2:.1f}", f"{y + h / 2:.1f}", "1.0000", w * h])
        info.append(f"{p} 1 {x} {y} {w} {h}\n")
        if rng.random() < 0.1:
            auto.append([p, "", "", "", "", "", "", 0])
        else:
            j = rng.integers(-3, 4, 4)
            ax, ay = max(x + int(j[0]), 0), max(y + int(j[1]), 0)
            aw, ah = min(w + int(j[2]), W - ax), min(h + int(j[3]), H - ay)
            auto.append([p, ax, ay, aw, ah, f"{ax + aw / 2:.2f}", f"{ay + ah / 2:.2f}", 1])
    negs = []
    for i in range(n_neg):
        p = f"negatives/{i:06d}.png"
        img = background(rng, size)
        for _ in range(int(rng.integers(1, 4))):
            draw_distractor(img, rng)
        atomic_write_bytes(root / p, _png(img))
        negs.append(p)

    def table(head, rows):
        buf = io.StringIO()
        wr = csv.writer(buf, lineterminator="\n")
        wr.writerow(head)
        wr.writerows(rows)
        return buf.getvalue()

    atomic_write_text(root / "labels_truth.csv", table(
        ["path", "index", "alpha", "beta", "x", "y", "w", "h", "cx", "cy", "visible_fraction", "pixels"], truth))
    atomic_write_text(root / "labels_auto.csv", table(["path", "x", "y", "w", "h", "cx", "cy", "found"], auto))
    atomic_write_text(root / "positives.info", "".join(info))
    atomic_write_text(root / "negatives.txt", "".join(p + "\n" for p in negs))
    atomic_write_text(root / "meta.json", json.dumps({"format": "matfly-synthetic/1", "seed": seed,
                                                       "size": list(size), "n_pos": n_pos, "n_neg": n_neg}))
    return root
