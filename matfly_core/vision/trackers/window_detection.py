"""Tracking by detection in a search window: the detector's cascade around the predicted box.

Each frame the constant-velocity filter (:class:`~matfly_core.vision.trackers.kalman.BoxKalman`)
predicts the box; the cascade then scans only a window around that prediction (the box
grown by ``margin`` of its size on each side), only at the sizes ``min_scale``..``max_scale``
of the predicted one, with the crop resized so that the predicted box is ``window_px``
high. The detection that overlaps the prediction most (IoU >= ``gate_iou``) corrects the
filter; on a frame without one the filter coasts. The model is grey-level Haar features, the
detector's own, not a colour: a white, silver or black car through sensor noise is found as
well as a blue one. So that another car of another paint crossing the window is not taken
for the target, a detection must also keep the track's colours (:mod:`.appearance`).

Why a window and not the whole frame (measured on a flight-like sequence of a white car
through noise 6 / blur 1, world 11, 200 frames, the previous frame's true box as the
prediction): the cascade in the window found the car on every frame with IoU >= 0.5 with
the true box at 4 neighbours (on the whole frame the default detector needs 16 neighbours
against false alarms, and its unrefined box held IoU >= 0.5 on 22 % of the frames), and it
took 1.7 times a CAMShift step where the whole-frame detector took 13. The resize: a
car smaller than ``window_px`` is scanned enlarged (the whole-frame detector does not look
below 16 px, the range at which a drone that fell behind loses the car), a larger one
shrunk (fewer pixels to scan).

Confidence: 1 after a detection was taken in, falling by ``1 / (max_coast + 1)`` with each
frame without one; at 0 (``max_coast`` misses in a row) the selector re-detects on the whole
frame.
"""
from __future__ import annotations

import dataclasses
from typing import Any

import cv2
import numpy as np
from numpy.typing import ArrayLike

from ...detect.detector import in_fixed_order
from ..track import Box, TrackResult, check_image, clip_box, iou
from .appearance import colour_signature, signature_distance
from .by_detection import filtered_result
from .kalman import BoxKalman

__all__ = ["WindowDetectionTracker", "cascade_in_window"]


def cascade_in_window(detector: Any, image: np.ndarray, box: ArrayLike, margin: float, min_scale: float,
                      max_scale: float, window_px: float, min_neighbors: int,
                      scale_factor: float = 1.1) -> tuple[list[Box], list[float]]:
    """The cascade boxes ``(x, y, w, h)`` px, with their raw-window counts, of ``detector``
    (the book's default detector, or anything with a ``cascades`` list of :class:`~matfly_core.detect.detector.Cv2CascadeDetector`
    and ``params.blur_px``) in the window around ``box``, at heights ``min_scale``..``max_scale``
    of its height in steps of ``scale_factor``, the crop resized so that ``box`` is ``window_px``
    high. A detector block
    without cascades can only be run on the whole frame (``detect(image)``): its boxes whose
    centre lies in the window are kept."""
    H, W = image.shape[:2]
    x, y, w, h = (float(v) for v in box)
    x0, y0 = int(max(0, np.floor(x - margin * w))), int(max(0, np.floor(y - margin * h)))
    x1, y1 = int(min(W, np.ceil(x + w + margin * w))), int(min(H, np.ceil(y + h + margin * h)))
    if x1 - x0 < 4 or y1 - y0 < 4 or h <= 0:
        return [], []
    inner = getattr(detector, "detector", detector)           # a timing wrapper's detector
    cascades = getattr(inner, "cascades", None)
    if not cascades:
        det = detector.detect if hasattr(detector, "detect") else detector
        found = [tuple(int(v) for v in b) for b in det(image)]
        found = [b for b in found if x0 <= b[0] + b[2] / 2 <= x1 and y0 <= b[1] + b[3] / 2 <= y1]
        return found, [1.0] * len(found)
    crop = np.ascontiguousarray(image[y0:y1, x0:x1])
    s = float(window_px) / h
    gray = cv2.cvtColor(crop, cv2.COLOR_RGB2GRAY)
    if abs(s - 1.0) > 0.05:
        gray = cv2.resize(gray, None, fx=s, fy=s, interpolation=cv2.INTER_AREA if s < 1 else cv2.INTER_LINEAR)
    else:
        s = 1.0
    blur = int(getattr(getattr(inner, "params", None), "blur_px", 0) or 0)
    if blur:
        gray = cv2.GaussianBlur(gray, (blur, blur), 0)
    hs = h * s
    out: list[Box] = []
    counts: list[float] = []
    for c in cascades:
        # only the heights bound the scan: the cascade's window is wider than high
        lo, hi = int(min_scale * hs), int(np.ceil(max_scale * hs))
        r, n = c.cc.detectMultiScale2(gray, scaleFactor=scale_factor, minNeighbors=min_neighbors, minSize=(1, lo),
                                      maxSize=(10 * hi, hi))
        for (bx, by, bw, bh), k in zip(*in_fixed_order(r, n)):
            out.append((int(round(bx / s)) + x0, int(round(by / s)) + y0, int(round(bw / s)), int(round(bh / s))))
            counts.append(float(k))
    return out, counts


class WindowDetectionTracker:
    """A tracker block that follows the target by detecting it in a window around the
    filter's prediction (see the module doc).

    detector: the flight's detector (the book's default: its cascades are scanned in the
    window and its refinement, GrabCut, gives the size; another detector block is run on the
    whole frame and its boxes near the prediction taken as they are); every: detect on every
    ``every``-th frame (1: every frame, the tracker ``window``; 2: the flights' default
    ``window_k2``, which holds the same flights in about half the tracker's time a frame), predict on the others; margin: the window is the
    predicted box grown by this share of its size on each side (default 0.5); min_scale,
    max_scale: the detection heights scanned, as shares of the predicted one (0.7..1.8: the
    car's image grows fast when it brakes in front of the drone), in steps of
    ``scale_factor`` (default 1.2, the whole-frame detector's); window_px: the predicted
    box is scanned at this height, px (default 30); min_neighbors: raw windows a detection needs (default 4: in a window of a few box
    sizes there is little to mistake the car for); gate_iou: the least IoU of a detection
    with the prediction to be the target (default 0.3); max_coast: frames without a detection
    before the confidence reaches 0 (default 10, 0.5 s at 20 Hz); ``accel_px``, ``measure_px``:
    the filter's noise on the centre (:class:`BoxKalman`; 3 px / frame^2, 4 px).

    The size: every ``refine_every``-th detection (default 3) is refined as the whole-frame
    detector refines its box (GrabCut); a refined box whose height's ratio to the cascade's
    box stays within ``max_ratio_change`` (1.25) of that at :meth:`init` moves the box's width and
    height by ``size_gain`` (0.3) towards its own (an average over about 13 frames, 0.65 s:
    the reference generator reads the range from the height, and GrabCut's heights through
    noise 6 jump by +-15 % from one refinement to the next), and the cascade-to-box ratio by
    ``ratio_gain`` (0.3). Between refinements the cascade's box corrects the centre only.
    ``colour_gate``: a detection in the window is the target only when its colour signature
    (:mod:`.appearance`: the HSV histogram of the box's middle) lies within this Bhattacharyya
    distance of the track's (default 0.35; None: no gate), which follows the accepted
    detections at ``colour_rate`` (0.1) a detection. The cascade sees grey levels only, and in
    ``two_cars`` on world 7 the track without it took the crossing yellow car for the red one
    and followed it for 4 s (317 of 661 frames with IoU 0; stand-off RMS 4.26 m; with the gate
    none, 2.10 m). Chosen on world 10 (ground-truth flights, the true boxes): the followed car's
    distance from its running signature stayed under 0.25 on 99 % of the frames (noise 6 /
    blur 1, every paint; at most 0.36-0.44 while the other car covered it), another car of
    another paint's never under 0.37.
    ``refine_max_side``: the refinement's crop is shrunk to at most this many px (default 64;
    None: the detector's own, 128). GrabCut's cost grows with the crop's pixels: 3.2 ms a call
    instead of 11.7 ms in a 33 s flight (``cProfile``). Without the colour gate it tipped
    ``two_cars`` on world 7 over (the track stayed on the crossing car: "lost_target" at 31.1 s);
    with it the flight keeps its car (0.93 m).

    The window's size and steps (margin 0.5, window_px 30, scale_factor 1.2; before: 1.0, 34,
    1.1) scan a quarter of the pixels in about half the scales: the cascade in the window took
    1.4 ms instead of 5.1 ms a call on one thread (210 windows of a 33 s flight), and it is the
    tracker's largest cost. Chosen on worlds 10 and 11 (every paint and both car models, clean
    and through noise 6 / blur 1, and ``two_cars``: 36 flights a setting, seven settings): every
    setting held the same 34 of 36 (the microcar's clean flight on world 10 at 2.2-2.6 m, and
    ``two_cars`` through noise on world 11 at 5-7 m, with every setting); this one had the lowest
    mean stand-off error (0.75 m against 0.78 m).
    """

    def __init__(self, detector: Any, every: int = 1, margin: float = 0.5, min_scale: float = 0.7,
                 max_scale: float = 1.8, window_px: float = 30.0, min_neighbors: int = 4, gate_iou: float = 0.3,
                 max_coast: int = 10, confidence_floor: float = 0.05, accel_px: float = 3.0,
                 measure_px: float = 4.0, refine_every: int = 3, ratio_gain: float = 0.3,
                 max_ratio_change: float = 1.25, size_gain: float = 0.5, refine_max_side: int | None = 64,
                 colour_gate: float | None = 0.35, colour_rate: float = 0.1, scale_factor: float = 1.2) -> None:
        if not (hasattr(detector, "detect") or callable(detector)):
            raise ValueError("detector must have a detect(image) method or be callable")
        for name, v, lo in (("every", every, 1), ("max_coast", max_coast, 0), ("min_neighbors", min_neighbors, 0),
                            ("refine_every", refine_every, 1),
                            ("refine_max_side", 16 if refine_max_side is None else refine_max_side, 16)):
            if isinstance(v, bool) or not isinstance(v, int) or v < lo:
                raise ValueError(f"{name} must be a whole number >= {lo}, got {v!r}")
        for name, v in (("gate_iou", gate_iou), ("confidence_floor", confidence_floor), ("colour_rate", colour_rate),
                        ("colour_gate", 0.0 if colour_gate is None else colour_gate)):
            if isinstance(v, bool) or not (isinstance(v, (int, float)) and 0.0 <= v <= 1.0):
                raise ValueError(f"{name} must be in [0, 1], got {v!r}")
        if not (0 < min_scale < 1 < max_scale):
            raise ValueError(f"min_scale, max_scale must satisfy 0 < min_scale < 1 < max_scale, got "
                             f"{min_scale!r}, {max_scale!r}")
        for name, v in (("margin", margin), ("window_px", window_px)):
            if not (isinstance(v, (int, float)) and v > 0):
                raise ValueError(f"{name} must be a number > 0, got {v!r}")
        if isinstance(scale_factor, bool) or not (isinstance(scale_factor, (int, float)) and 1.0 < scale_factor <= 2.0):
            raise ValueError(f"scale_factor must be a number in (1, 2], got {scale_factor!r}")
        self.scale_factor = float(scale_factor)
        self.detector = detector
        self.every, self.margin, self.min_scale, self.max_scale = every, float(margin), float(min_scale), float(max_scale)
        self.window_px, self.min_neighbors, self.gate_iou = float(window_px), min_neighbors, float(gate_iou)
        self.max_coast, self.confidence_floor = max_coast, float(confidence_floor)
        self.accel_px, self.measure_px = accel_px, measure_px
        self.size_gain = float(size_gain)
        self.refine_every, self.ratio_gain, self.max_ratio_change = refine_every, float(ratio_gain), float(max_ratio_change)
        inner = getattr(detector, "detector", detector)
        params = getattr(inner, "params", None)
        self.refine = getattr(params, "refine", None) if getattr(inner, "cascades", None) else None
        if self.refine is not None and refine_max_side is not None:
            self.refine = dataclasses.replace(self.refine, max_side=min(self.refine.max_side, refine_max_side))
        self.filter: BoxKalman | None = None
        self.ratio = self.ratio0 = (1.0, 1.0)
        self.colour_gate = None if colour_gate is None else float(colour_gate)
        self.colour_rate = float(colour_rate)
        self.signature: np.ndarray | None = None
        self._colour_rejected = False

    def _scan_box(self, around: ArrayLike) -> tuple[float, float, float, float]:
        """``around`` (the track's measure) taken to the cascade's measure, about its centre."""
        rw, rh = self.ratio
        x, y, w, h = (float(v) for v in around)
        cx, cy = x + w / 2.0, y + h / 2.0
        return (cx - w / rw / 2.0, cy - h / rh / 2.0, w / rw, h / rh)

    def _scan_box_inverse(self, found: ArrayLike) -> tuple[float, float, float, float]:
        """A cascade box taken to the track's measure, about its centre."""
        rw, rh = self.ratio
        x, y, w, h = (float(v) for v in found)
        cx, cy = x + w / 2.0, y + h / 2.0
        return (cx - w * rw / 2.0, cy - h * rh / 2.0, w * rw, h * rh)

    def _find(self, image: np.ndarray, around: ArrayLike) -> Box | None:
        """The cascade's box of the target (its own measure) in the window around ``around``
        (the track's measure), or None: of the boxes overlapping the prediction by IoU >=
        ``gate_iou`` the one grouping the most raw windows (the whole-frame detector's
        "strongest" fusion; a box on part of the car groups fewer)."""
        scan = self._scan_box(around)
        boxes, counts = cascade_in_window(self.detector, image, scan, self.margin, self.min_scale, self.max_scale,
                                          self.window_px, self.min_neighbors, self.scale_factor)
        gated = [(k, b) for b, k in zip(boxes, counts) if iou(scan, b) >= self.gate_iou]
        self._colour_rejected = False
        if gated and self.colour_gate is not None and self.signature is not None:
            kept = [(k, b) for k, b in gated if self._colour_distance(image, b) <= self.colour_gate]
            self._colour_rejected = len(kept) < len(gated)
            gated = kept
        return None if not gated else max(gated)[1]

    def _colour_distance(self, image: np.ndarray, found: Box) -> float:
        """The signature distance of the cascade box ``found`` (taken to the track's measure)
        from the track's (1 when the box holds no pixel)."""
        sig = colour_signature(image, self._scan_box_inverse(found))
        return 1.0 if sig is None else signature_distance(self.signature, sig)

    def _learn_colour(self, image: np.ndarray, box: ArrayLike) -> None:
        """Move the track's signature by ``colour_rate`` towards that of ``box`` (track measure)."""
        if self.colour_gate is None or self.signature is None:
            return
        sig = colour_signature(image, box)
        if sig is not None:
            self.signature = (1.0 - self.colour_rate) * self.signature + self.colour_rate * sig

    def _tight(self, image: np.ndarray, found: Box) -> Box | None:
        """The detector's refinement of the cascade box ``found`` (GrabCut, as on a whole frame)."""
        if self.refine is None:
            return None
        from ...detect.refine import refine_box
        b, ok = refine_box(image, found, self.refine)
        return b if ok else None

    def _result(self, image: np.ndarray, flags: frozenset) -> TrackResult:
        res = filtered_result(self.filter.box, image.shape, self.box, self.misses, self.max_coast, flags)
        self.box = res.box
        return res

    def reset(self) -> None:
        """Forget the target, its filter and its colours."""
        self.filter = None
        self.signature = None

    def _set_ratio(self, tight: ArrayLike, found: ArrayLike, gain: float = 1.0) -> None:
        """The ratio of the track's measure to the cascade's, moved by ``gain`` towards the
        ratio of ``tight`` (the refined box) to ``found`` (the cascade's)."""
        new = [float(np.clip(t / f, 0.4, 1.6)) for t, f in zip(tight[2:], found[2:])]
        self.ratio = tuple((1 - gain) * r + gain * n for r, n in zip(self.ratio, new))

    def _plausible(self, tight: ArrayLike, found: ArrayLike) -> bool:
        """A refined box whose height's ratio to the cascade box's stays within
        ``max_ratio_change`` of the track's first (the width is not checked: a car seen
        obliquely in the lane change is wider than the cascade's window, not higher): GrabCut in a noisy crop sometimes keeps only
        the car's windows or takes the road in, and one such box would set the range. The
        ratios are compared with those at :meth:`init` (the whole-frame detector's refined box),
        not the running ones, so that a run of slightly short boxes cannot walk the size off."""
        k = self.max_ratio_change
        return 1.0 / k <= (tight[3] / found[3]) / self.ratio0[1] <= k

    def camera_moved(self, homography: ArrayLike) -> None:
        """The camera turned between the last frame and the next one: ``homography`` (3 x 3)
        maps the last frame's pixels to the next one's (``K R K^-1`` for a rotation ``R``;
        the drone knows its attitude). The filter's box is moved with it (its centre mapped,
        its size kept), so that the filter's velocity is the car's own motion and the window
        is searched where the car now is, not where the drone's pitching left it."""
        if self.filter is None:
            return
        Hm = np.asarray(homography, float).reshape(3, 3)
        cx, cy = self.filter.x[0], self.filter.x[1]
        p = Hm @ np.array([cx, cy, 1.0])
        if not np.all(np.isfinite(p)) or abs(p[2]) < 1e-9:
            return
        self.filter.x[0], self.filter.x[1] = p[0] / p[2], p[1] / p[2]

    def init(self, image: ArrayLike, box: ArrayLike) -> TrackResult:
        """Start on ``box`` (x, y, w, h) px, the filter at rest. The window's own detection of
        it sets the ratio of ``box``'s width and height to the cascade's (its grouped box is
        about 1.5 times the car's tight box in height): every later detection is scaled by it,
        so that the boxes of a track keep the measure of the first (the reference generator
        reads the range from their heights)."""
        img = check_image(image)
        b = clip_box(box, img.shape)
        self.ratio = (1.0, 1.0)
        found = self._find(img, b)
        if found is not None:
            self._set_ratio(b, found)
        self.ratio0 = self.ratio
        self.filter = BoxKalman(b, accel_px=self.accel_px, measure_px=self.measure_px)
        self.frames, self.misses, self.detections, self.box = 0, 0, 0, b
        # a new start within a flight checks its first detection against the colours tracked
        # so far (above), then takes the new box's; reset() forgets them between flights
        self.signature = colour_signature(img, b) if self.colour_gate is not None else None
        return self._result(img, frozenset())

    def update(self, image: ArrayLike) -> TrackResult:
        """Predict; on a detector frame detect in the window, associate and correct (or coast)."""
        if self.filter is None:
            raise ValueError("tracker not initialised: call init(image, box) first")
        img = check_image(image)
        self.frames += 1
        self.filter.predict()
        self.filter.x[6:8] = 0.0                 # the size changes only with a refined box
        flags: set = set()
        if self.frames % self.every == 0:
            pred = self.filter.box
            found = self._find(img, pred) if pred[2] > 1 and pred[3] > 1 else None
            self.detections += found is not None
            if self._colour_rejected:
                flags.add("colour_rejected")
            if found is not None:
                self._learn_colour(img, self._scan_box_inverse(found))
            tight = self._tight(img, found) if found is not None and self.detections % self.refine_every == 0 \
                else None
            if tight is not None and self._plausible(tight, found):
                self.filter.correct_centre(tight)
                g = self.size_gain
                self.filter.x[2:4] = (1 - g) * self.filter.x[2:4] + g * np.asarray(tight[2:], float)
                self._set_ratio(tight, found, self.ratio_gain)
                self.misses = 0
                flags.add("refined")
            elif found is not None and self.refine is None:
                self.filter.correct(found)                  # a detector block's own boxes
                self.misses = 0
            elif found is not None:
                self.filter.correct_centre(self._scan_box_inverse(found))
                self.misses = 0
            else:
                self.misses += 1
                self.filter.x[6:8] = 0.0
                flags.add("coasting")
        else:
            flags.add("predicted")
        return self._result(img, frozenset(flags))
