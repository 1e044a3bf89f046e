"""The environment's observations: three modes, each a Gymnasium space.

``image``  a ``Dict``: ``image`` the onboard camera's frame (H, W, 3) uint8, ``state`` the
           drone's 12 floats (x, y, z [m], vx, vy, vz [m/s], roll, pitch, yaw [rad],
           p, q, r [rad/s]), ``box`` the vision's box (x, y, w, h) [px] (zeros when there
           is none), ``seen`` 1 when there is a box, ``errors`` the distance vector
           (image centre minus box centre, e_u, e_v [px]; zeros without a box). Every entry
           is a ``Box``: ``FlattenObservation`` turns it into one vector.
``vector`` the same without the image, already one ``Box`` (19,): state, box, seen, errors
           (the frame is still rendered: the vision needs it).
``state``  one ``Box`` (18,): the drone's 12 floats, then the followed car's position
           relative to the drone (3, m) and its velocity (3, m/s), from the scenario's truth.
           Nothing is rasterised: the car's box is its mesh projected with the onboard camera
           (:class:`ProjectedBoxRenderer`), so the target is lost when it leaves the view,
           as in the camera modes.
"""
from __future__ import annotations

import math
from typing import Any, Optional, Sequence

import numpy as np

__all__ = ["OBSERVATION_MODES", "observation_space", "observe", "image_errors", "ProjectedBoxRenderer",
           "ProjectedFrame"]

OBSERVATION_MODES = ("image", "vector", "state")

#: bounds of the state entries: 10 km, 500 m/s, 4 pi rad, 100 rad/s
_STATE_HIGH = np.array([1e4, 1e4, 1e4, 500.0, 500.0, 500.0, 4 * math.pi, 4 * math.pi, 1e3, 100.0, 100.0, 100.0])


def check_mode(mode: str) -> str:
    if mode not in OBSERVATION_MODES:
        raise ValueError(f"unknown observation mode {mode!r}; allowed: {', '.join(OBSERVATION_MODES)}")
    return mode


def _vector_bounds(width: int, height: int) -> tuple[np.ndarray, np.ndarray]:
    hi = np.concatenate([_STATE_HIGH, [width, height, width, height], [1.0], [width, height]])
    lo = np.concatenate([-_STATE_HIGH, [-width, -height, 0.0, 0.0], [0.0], [-width, -height]])
    return lo.astype(np.float64), hi.astype(np.float64)


def observation_space(mode: str, width: int, height: int) -> Any:
    """The Gymnasium space of ``mode`` for a ``width`` x ``height`` [px] camera."""
    from gymnasium import spaces
    check_mode(mode)
    if mode == "state":
        hi = np.concatenate([_STATE_HIGH, [1e4] * 3, [500.0] * 3])
        return spaces.Box(-hi, hi, dtype=np.float64)
    lo, hi = _vector_bounds(width, height)
    if mode == "vector":
        return spaces.Box(lo, hi, dtype=np.float64)
    return spaces.Dict({
        "image": spaces.Box(0, 255, (height, width, 3), dtype=np.uint8),
        "state": spaces.Box(lo[:12], hi[:12], dtype=np.float64),
        "box": spaces.Box(lo[12:16], hi[12:16], dtype=np.float64),
        "seen": spaces.Box(0.0, 1.0, (1,), dtype=np.float64),
        "errors": spaces.Box(lo[17:], hi[17:], dtype=np.float64),
    })


def image_errors(box: Optional[Sequence[float]], width: int, height: int) -> tuple[float, float]:
    """The distance vector of a box: image centre minus box centre (e_u, e_v) [px], as the
    reference generator's raw errors; (0, 0) without a box."""
    if box is None:
        return 0.0, 0.0
    x, y, w, h = (float(v) for v in box)
    return width / 2.0 - (x + w / 2.0), height / 2.0 - (y + h / 2.0)


def observe(mode: str, state: Sequence[float], box: Optional[Sequence[float]], image: Optional[np.ndarray],
            width: int, height: int, car_rel: Sequence[float] = (), car_vel: Sequence[float] = ()) -> Any:
    """The observation of ``mode`` (see the module doc); ``state`` as float64 exactly."""
    s = np.asarray(state, dtype=np.float64).reshape(12)
    if mode == "state":
        return np.concatenate([s, np.asarray(car_rel, np.float64), np.asarray(car_vel, np.float64)])
    b = np.zeros(4) if box is None else np.asarray(box, dtype=np.float64).reshape(4)
    seen = np.array([0.0 if box is None else 1.0])
    e = np.array(image_errors(box, width, height))
    if mode == "vector":
        return np.concatenate([s, b, seen, e])
    return {"image": np.ascontiguousarray(image, dtype=np.uint8), "state": s, "box": b, "seen": seen, "errors": e}


class ProjectedFrame:
    """A frame without pixels: the boxes of the scene's objects projected with the camera.

    ``bbox(id)``: the axis-aligned box (x, y, w, h) [px, whole pixels] of the object's mesh
    vertices in front of the camera, clipped to the image, or None when it falls outside
    or behind; ``visible_fraction(id)``: 1 with a box (no occlusion is modelled), 0 without;
    ``rgb`` None."""

    rgb = None

    def __init__(self, world: Any, camera: Any) -> None:
        self.world, self.camera = world, camera
        self._boxes: dict = {}

    def bbox(self, object_id: int) -> Optional[tuple[int, int, int, int]]:
        if object_id not in self._boxes:
            self._boxes[object_id] = self._project(object_id)
        return self._boxes[object_id]

    def _project(self, object_id: int) -> Optional[tuple[int, int, int, int]]:
        cam = self.camera
        uv, z = cam.project(self.world.world_vertices(self.world.name_of(object_id)))
        uv = uv[z > 0.05]
        if len(uv) == 0:
            return None
        x0, y0 = np.floor(uv.min(axis=0))
        x1, y1 = np.ceil(uv.max(axis=0))
        x0, y0 = max(int(x0), 0), max(int(y0), 0)
        x1, y1 = min(int(x1), cam.width), min(int(y1), cam.height)
        if x1 <= x0 or y1 <= y0:
            return None
        return (x0, y0, x1 - x0, y1 - y0)

    def visible_fraction(self, object_id: int) -> float:
        return 0.0 if self.bbox(object_id) is None else 1.0


class ProjectedBoxRenderer:
    """A renderer block for the state-only mode: ``render(world, camera)`` -> a
    :class:`ProjectedFrame` (the boxes by projection, no rasterising)."""

    def reset(self) -> None:
        pass

    def render(self, world: Any, camera: Any) -> ProjectedFrame:
        return ProjectedFrame(world, camera)
