"""The per-frame stream every recording is written from: one :class:`FrameSample` a vision
frame (20 Hz), and the :class:`FlightInfo` that does not change during a flight.

Frames and units (the book's conventions, which are also ROS's REP 103 / REP 105):
world = ``map`` (ENU-like: X along the road, Y left, Z up, metres); drone body =
``base_link`` (x forward, y left, z up); camera = ``camera_optical_frame`` (OpenCV: x right,
y down, z forward). Poses are 4 x 4 parent-from-child transforms in metres. Boxes are
(x, y, w, h) in pixels, OpenCV style; None where there is no box.
"""
from __future__ import annotations

import math
import threading
from dataclasses import dataclass, field
from typing import Any, Optional, Sequence

import numpy as np

__all__ = ["FrameSample", "FlightInfo", "sample_from_record", "flight_info", "info_json", "encode_jpeg",
           "JPEG_QUALITY"]

#: JPEG quality of the onboard image in the recordings (cv2 scale 0-100)
JPEG_QUALITY = 90


def encode_jpeg(rgb: np.ndarray, quality: int = JPEG_QUALITY) -> bytes:
    """``rgb`` (H, W, 3) uint8 as JPEG bytes (OpenCV's encoder; it releases the GIL). The
    channels are swapped by ``cv2.cvtColor`` (0.05 ms at 400 x 300), not by a reversed numpy
    view made contiguous (1.5 ms: three times the encoding itself)."""
    import cv2
    bgr = cv2.cvtColor(np.ascontiguousarray(rgb, dtype=np.uint8), cv2.COLOR_RGB2BGR)
    ok, buf = cv2.imencode(".jpg", bgr, [cv2.IMWRITE_JPEG_QUALITY, int(quality)])
    if not ok:
        raise ValueError("the onboard image could not be JPEG-encoded")
    return buf.tobytes()


@dataclass(frozen=True)
class FrameSample:
    """One vision frame of a flight, as the recordings write it.

    k: frame index; t: flight time [s]; image: the onboard image, RGB uint8 (H, W, 3);
    box_estimate: the vision block's box of the followed car [px] or None; box_truth: its
    true box [px] or None; boxes_truth: every car's true box [px] (None: not in view), in
    ``FlightInfo.car_names`` order; source, reason, flags: the target selector's decision
    ("truth" | "detector" | "tracker" | "none", one line, the criteria that fired);
    e_u, e_v: the distance vector, image centre to box centre [px] (NaN: no box);
    range_m: the estimated slant range [m]; lost: no box this frame;
    drone_state: the 12-state (x, y, z [m], vx, vy, vz world [m/s], phi, theta, psi ZYX
    Euler [rad], p, q, r body rates [rad/s]); rotor_speeds: the 4 commanded rotor speeds
    held over the last control step [rad/s] (NaN before the first command);
    K: camera intrinsics 3 x 3 [px]; T_world_body, T_world_camera: 4 x 4 poses [m];
    car_poses: (n_cars, 4, 4) world-from-car poses [m]; reference: (x_r, y_r, z_r [m],
    yaw_r [rad], vx_r, vy_r [m/s]) of the reference generator.
    """

    k: int
    t: float
    image: np.ndarray
    box_estimate: Optional[tuple]
    box_truth: Optional[tuple]
    boxes_truth: tuple
    source: str
    reason: str
    flags: tuple
    e_u: float
    e_v: float
    range_m: float
    lost: bool
    drone_state: tuple
    rotor_speeds: tuple
    K: np.ndarray
    T_world_body: np.ndarray
    T_world_camera: np.ndarray
    car_poses: np.ndarray
    reference: tuple
    _jpeg: dict = field(default_factory=dict, repr=False, compare=False)
    _lock: Any = field(default_factory=threading.Lock, repr=False, compare=False)

    def jpeg(self, quality: int = JPEG_QUALITY) -> bytes:
        """The image as JPEG bytes, encoded once and shared by every writer."""
        with self._lock:
            data = self._jpeg.get(quality)
            if data is None:
                data = self._jpeg[quality] = encode_jpeg(self.image, quality)
            return data

    @property
    def time_ns(self) -> int:
        """``t`` in integer nanoseconds (the stamp of every message of this frame)."""
        return int(round(self.t * 1e9))


@dataclass(frozen=True)
class FlightInfo:
    """What a recording needs once: ``world`` (the scene at t = 0, a
    :class:`matfly_core.scenario.world.World`), ``car_names`` and ``followed_car``, the image
    ``width`` x ``height`` [px], ``K`` [px], ``T_body_camera`` (the camera mount, 4 x 4 [m]),
    ``vision_dt`` [s], ``scenario`` and ``vision`` (names) and ``config`` (the
    ``FlightConfig.as_dict()``)."""

    world: Any
    car_names: tuple
    followed_car: str
    width: int
    height: int
    K: np.ndarray
    T_body_camera: np.ndarray
    vision_dt: float
    scenario: str
    vision: str
    config: dict


def _box(b: Any) -> Optional[tuple]:
    return None if b is None else tuple(float(v) for v in b)


def sample_from_record(record: Any, copy_image: bool = True) -> FrameSample:
    """The :class:`FrameSample` of the loop's frame ``record`` (a
    :class:`~matfly_core.loop.flight_log.FrameRecord`: the state the frame was taken in, the
    rendered frame, the placed camera, the vision's observation, every car's true box, the
    reference generator's output, the cars' poses and the last rotor command). The image is
    copied (writers read it on their own threads) unless ``copy_image`` is False: for writers
    that copy it themselves before the loop goes on."""
    from ...vehicle.drone import body_pose
    obs, rout, cam = record.observation, record.reference, record.camera
    ref = rout.reference
    command = record.rotor_command
    rgb = record.frame.rgb
    return FrameSample(
        k=int(record.k), t=float(record.t), image=np.array(rgb, np.uint8) if copy_image else np.asarray(rgb, np.uint8),
        box_estimate=_box(obs.box), box_truth=_box(record.truth),
        boxes_truth=tuple(_box(b) for b in record.truth_boxes), source=str(obs.source), reason=str(obs.reason),
        flags=tuple(sorted(obs.flags)), e_u=float(rout.e_u), e_v=float(rout.e_v),
        range_m=float(rout.range_m), lost=bool(rout.lost), drone_state=tuple(float(v) for v in record.state),
        rotor_speeds=(math.nan,) * 4 if command is None else tuple(float(v) for v in command),
        K=np.asarray(cam.K, float), T_world_body=np.array(body_pose(record.state), float),
        T_world_camera=np.array(cam.pose, float), car_poses=np.array(record.car_poses, float).reshape(-1, 4, 4),
        reference=(ref.x, ref.y, ref.z, ref.yaw, ref.vx, ref.vy))


def flight_info(config: Any, blocks: Any) -> FlightInfo:
    """The :class:`FlightInfo` of a flight of ``config`` (``sim.FlightConfig``) with its
    filled-in ``blocks`` (``sim.Blocks``)."""
    sc = blocks.scenario
    return FlightInfo(world=sc.world_at(0.0), car_names=tuple(str(n) for n in sc.cars),
                      followed_car=str(sc.followed_car), width=int(blocks.camera.width),
                      height=int(blocks.camera.height), K=np.asarray(blocks.camera.K, float),
                      T_body_camera=np.asarray(blocks.mount.T_body_camera, float), vision_dt=float(config.vision_dt),
                      scenario=str(config.scenario), vision=str(config.vision), config=config.as_dict())


def info_json(info: FlightInfo) -> dict:
    """What a recording keeps of ``info`` as plain JSON values (the world apart)."""
    return {"car_names": list(info.car_names), "followed_car": info.followed_car, "width": info.width,
            "height": info.height, "K": info.K.tolist(), "T_body_camera": info.T_body_camera.tolist(),
            "vision_dt": info.vision_dt, "scenario": info.scenario, "vision": info.vision, "config": info.config}
