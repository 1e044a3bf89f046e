"""Truth from a fixed-camera clip: the moving cars found by a background model.

The camera does not move, so whatever differs from the learned background is a moving
object. The model (OpenCV's MOG2 or KNN) is first learned over the whole clip (pass 1: every
frame, at OpenCV's own learning rate), then frozen (learning rate 0) and applied to every
frame again (pass 2): a car that stops for a while is still told from the road, and the
first frames get the same model as the last. (OpenCV's KNN model keeps updating its samples
even at learning rate 0: on a test clip a uniformly painted rectangle faded to its leading
12 px. MOG2 freezes, and is the default.) A pixel that a car covers for more than about a
tenth of the clip (a queue, a car that waits) becomes background for either model. Per frame the foreground mask (shadows, which
both models mark grey, dropped) is opened (specks), closed (a car's windows and its paint
joined), and each 8-connected blob of at least ``min_area_px`` is a box.

What such truth cannot see, and how it is handled: cars that never move are not in it; two
cars close together may form one blob; a car cut by the frame edge is a part of a car. The
scorer therefore counts only blobs at least ``min_car_px`` wide, inside the region scored,
not touching the frame edge; the other blobs are *ignored* (a box on them is neither a hit
nor a false box). :func:`contact_sheet` draws the boxes on frames spread over the clip so a
person can check them (counted cars green, ignored blobs yellow).
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Iterator, Optional

import numpy as np

from .sources import Sample

__all__ = ["BackgroundParams", "clip_frames", "clip_length", "moving_boxes", "clip_samples", "contact_sheet",
           "parse_roi", "split_truth", "inside"]

Box = tuple[int, int, int, int]


@dataclass(frozen=True)
class BackgroundParams:
    """The background model and the blob cleaning. method: "mog2" or "knn"; history:
    frames the model remembers; shadow_threshold: a pixel darker than the background by a
    factor in (this, 1) is the background in shadow, not a car (OpenCV's 0.5 takes a dark
    car on grey asphalt for a shadow: measured on the traffic camera, half the dark cars
    were lost); min_area_px: smallest blob kept (px^2); open_px / close_px:
    square kernels of the opening and closing (px); edge_px: a blob this close to the frame
    edge (px) is cut by it."""

    method: str = "mog2"
    history: int = 500
    shadow_threshold: float = 0.75
    min_area_px: int = 120
    open_px: int = 3
    close_px: int = 9
    edge_px: int = 2

    def __post_init__(self) -> None:
        if self.method not in ("mog2", "knn"):
            raise ValueError(f"background model {self.method!r} not allowed; allowed: mog2, knn")
        for name in ("history", "min_area_px", "open_px", "close_px"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                raise ValueError(f"{name} must be a whole number >= 1, got {v!r}")
        if not 0.0 < self.shadow_threshold < 1.0:
            raise ValueError(f"shadow_threshold must be in (0, 1), got {self.shadow_threshold!r}")

    def model(self):
        import cv2
        if self.method == "mog2":
            m = cv2.createBackgroundSubtractorMOG2(history=self.history, detectShadows=True)
        else:
            m = cv2.createBackgroundSubtractorKNN(history=self.history, detectShadows=True)
        m.setShadowThreshold(self.shadow_threshold)
        return m


def clip_frames(path: str | Path, limit: Optional[int] = None) -> Iterator[np.ndarray]:
    """The frames of the clip ``path`` as RGB uint8 arrays (ValueError when it cannot be read)."""
    import cv2
    p = Path(path)
    if not p.is_file():
        raise ValueError(f"clip {str(p)!r} does not exist")
    cap = cv2.VideoCapture(str(p))
    try:
        ok, frame = cap.read() if cap.isOpened() else (False, None)
        if not ok:
            raise ValueError(f"clip {str(p)!r} cannot be read as a video (no frame decodes)")
        n = 0
        while ok and (limit is None or n < limit):
            yield cv2.cvtColor(frame, cv2.COLOR_BGR2RGB)
            n += 1
            ok, frame = cap.read()
    finally:
        cap.release()


def clip_length(path: str | Path, limit: Optional[int] = None) -> int:
    """The number of frames that decode (up to ``limit``)."""
    return sum(1 for _ in clip_frames(path, limit))


def moving_boxes(path: str | Path, params: BackgroundParams = BackgroundParams(),
                 limit: Optional[int] = None) -> list[list[Box]]:
    """Per frame, the boxes (x, y, w, h px) of the moving blobs (see the module doc)."""
    import cv2
    model = params.model()
    for rgb in clip_frames(path, limit):                 # pass 1: learn over the whole clip
        model.apply(rgb)
    k_open = np.ones((params.open_px, params.open_px), np.uint8)
    k_close = np.ones((params.close_px, params.close_px), np.uint8)
    out = []
    for rgb in clip_frames(path, limit):                 # pass 2: the frozen model
        mask = model.apply(rgb, learningRate=0)
        fg = np.where(mask > 200, 255, 0).astype(np.uint8)    # 127 = shadow
        fg = cv2.morphologyEx(fg, cv2.MORPH_OPEN, k_open)
        fg = cv2.morphologyEx(fg, cv2.MORPH_CLOSE, k_close)
        n, _, stats, _ = cv2.connectedComponentsWithStats(fg, connectivity=8)
        out.append([tuple(int(v) for v in stats[i, :4]) for i in range(1, n)
                    if stats[i, cv2.CC_STAT_AREA] >= params.min_area_px])
    return out


Region = tuple[tuple[int, int], ...]


def parse_roi(text: Optional[str]) -> Optional[Region]:
    """``"x0,y0,x1,y1"`` (a rectangle's corners) or ``"x0,y0,x1,y1,x2,y2,..."`` (a polygon of
    3 or more corners), px, as the polygon's corners; None for the whole frame."""
    if text is None:
        return None
    try:
        v = [int(t) for t in text.split(",")]
    except ValueError:
        raise ValueError(f"region {text!r} is not x0,y0,x1,y1[,x2,y2,...] in whole pixels") from None
    if len(v) % 2 or len(v) < 4 or min(v) < 0:
        raise ValueError(f"region {text!r} is not x0,y0,x1,y1 (a rectangle) or 3 or more x,y corners >= 0")
    if len(v) == 4:
        x0, y0, x1, y1 = v
        if x1 <= x0 or y1 <= y0:
            raise ValueError(f"region {text!r} is an empty rectangle")
        return ((x0, y0), (x1, y0), (x1, y1), (x0, y1))
    return tuple(zip(v[0::2], v[1::2]))


def inside(region: Region, x: float, y: float) -> bool:
    """Whether the point (x, y) px lies in the polygon ``region`` (its edge included)."""
    import cv2
    return cv2.pointPolygonTest(np.array(region, np.float32).reshape(-1, 1, 2), (float(x), float(y)), False) >= 0


def _counts(box: Box, size: tuple[int, int], min_car_px: int, roi: Optional[Region], edge_px: int) -> bool:
    x, y, w, h = box
    W, H = size
    if w < min_car_px or x < edge_px or y < edge_px or x + w > W - edge_px or y + h > H - edge_px:
        return False
    return roi is None or inside(roi, x + w / 2, y + h / 2)


def split_truth(boxes: list[Box], size: tuple[int, int], min_car_px: int, roi: Optional[Region],
                edge_px: int) -> tuple[list[Box], list[Box]]:
    """(cars that count, blobs ignored) of one frame's moving boxes."""
    cars = [b for b in boxes if _counts(b, size, min_car_px, roi, edge_px)]
    return cars, [b for b in boxes if b not in cars]


def clip_samples(path: str | Path, truth: list[list[Box]], min_car_px: int = 24, roi: Optional[Region] = None,
                 every: int = 1, edge_px: int = BackgroundParams.edge_px) -> Iterator[Sample]:
    """The clip's frames (every ``every``-th) as samples with the truth of :func:`moving_boxes`."""
    if isinstance(every, bool) or not isinstance(every, int) or every < 1:
        raise ValueError(f"every must be a whole number >= 1, got {every!r}")
    for i, rgb in enumerate(clip_frames(path, len(truth))):
        if i % every:
            continue
        H, W = rgb.shape[:2]
        cars, ignore = split_truth(truth[i], (W, H), min_car_px, roi, edge_px)
        yield Sample(rgb, cars, f"{path}#{i}", ignore, i, roi)


def contact_sheet(path: str | Path, truth: list[list[Box]], out_png: str | Path, min_car_px: int = 24,
                  roi: Optional[Region] = None, n: int = 12, cols: int = 4) -> Path:
    """A PNG of ``n`` frames spread evenly over the clip with the truth drawn: counted cars
    green, ignored blobs yellow, the region scored blue, the frame number top left."""
    import cv2
    from ...common.io import atomic_write_bytes
    if not truth:
        raise ValueError(f"clip {str(path)!r} has no frame to draw")
    pick = set(np.linspace(0, len(truth) - 1, min(n, len(truth))).round().astype(int).tolist())
    tiles = []
    for i, rgb in enumerate(clip_frames(path, len(truth))):
        if i not in pick:
            continue
        img = np.ascontiguousarray(rgb.copy())
        H, W = img.shape[:2]
        cars, ignore = split_truth(truth[i], (W, H), min_car_px, roi, BackgroundParams.edge_px)
        if roi is not None:
            cv2.polylines(img, [np.array(roi, np.int32).reshape(-1, 1, 2)], True, (60, 120, 255), 1)
        for boxes, colour in ((ignore, (255, 220, 0)), (cars, (0, 255, 0))):
            for x, y, w, h in boxes:
                cv2.rectangle(img, (x, y), (x + w - 1, y + h - 1), colour, 1)
        cv2.putText(img, f"#{i}", (4, 14), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (255, 255, 255), 1, cv2.LINE_AA)
        tiles.append(img)
    while len(tiles) % cols:
        tiles.append(np.zeros_like(tiles[0]))
    rows = [np.hstack(tiles[r:r + cols]) for r in range(0, len(tiles), cols)]
    ok, buf = cv2.imencode(".png", cv2.cvtColor(np.vstack(rows), cv2.COLOR_RGB2BGR))
    if not ok:
        raise ValueError(f"cannot encode the contact sheet {str(out_png)!r}")
    atomic_write_bytes(out_png, buf.tobytes())
    return Path(out_png)
