"""A flight as a ROS 2 bag with MCAP storage (a folder: ``metadata.yaml`` beside the
``.mcap``, as ``ros2 bag record -s mcap`` leaves it), written with ``rosbags``' writer (no
ROS install; the messages serialised to CDR by :mod:`.cdr`, checked against rosbags' own
serialiser), standard message types only (the flight's configuration as JSON in
``metadata.yaml``'s custom data, key ``matfly.flight``), and a Foxglove layout beside it
(:mod:`matfly_core.loop.recordings.foxglove`).

Frames (REP 103 / REP 105): ``map`` = the world (X along the road, Y left, Z up);
``base_link`` = the drone body (x forward, y left, z up); ``camera_optical_frame`` = the
camera (x right, y down, z forward); one frame per car, named after it. Every message of a
frame is stamped with the flight time ``t`` (from 0 s: simulated time). Topics:

=============================  ==============================  ==========================================
topic                          type                            carries
=============================  ==============================  ==========================================
/camera/image/compressed       sensor_msgs/CompressedImage     onboard image, JPEG
/camera/camera_info            sensor_msgs/CameraInfo          K, P (no distortion), image size
/camera/image_markers          visualization_msgs/ImageMarker  true box (green), estimate (orange),
                                                               distance vector (cyan), on the image
/tf                            tf2_msgs/TFMessage              map -> base_link, map -> each car
/tf_static                     tf2_msgs/TFMessage              base_link -> camera_optical_frame (once)
/drone/odometry                nav_msgs/Odometry               pose in map, twist in base_link
/drone/rotor_speeds            sensor_msgs/JointState          velocity = commanded rotor speeds [rad/s]
/cars/<name>/pose              geometry_msgs/PoseStamped       each car's pose in map
/vision/detections             vision_msgs/Detection2DArray    the estimated box; id = selector source
/vision/ground_truth           vision_msgs/Detection2DArray    every car's true box in view; id = car
/vision/distance_vector        geometry_msgs/Vector3Stamped    x = e_u, y = e_v [px], z = range [m]
/vision/selector               std_msgs/String                 "source: reason [flags]"
/control/reference             geometry_msgs/PoseStamped       x_r, y_r, z_r, yaw_r in map
/control/reference_velocity    geometry_msgs/TwistStamped      vx_r, vy_r in map
=============================  ==============================  ==========================================

``vision_msgs`` (4.x, as in ROS 2 Humble and Jazzy) is not in rosbags' typestore: its
definitions are registered here (:data:`VISION_MSGS`).
"""
from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from .cdr import CdrWriter
from .poses import quat_from_matrix
from ..flight_outputs import json_default
from .stream import FlightInfo, FrameSample, info_json

__all__ = ["RosbagRecorder", "typestore", "VISION_MSGS", "TOPICS", "MAP", "BASE_LINK", "CAMERA_FRAME"]

MAP, BASE_LINK, CAMERA_FRAME = "map", "base_link", "camera_optical_frame"

#: vision_msgs 4.1 (ROS 2 Humble / Jazzy), the messages a Detection2DArray is made of
VISION_MSGS = {
    "vision_msgs/msg/Point2D": "float64 x\nfloat64 y\n",
    "vision_msgs/msg/Pose2D": "vision_msgs/Point2D position\nfloat64 theta\n",
    "vision_msgs/msg/BoundingBox2D": "vision_msgs/Pose2D center\nfloat64 size_x\nfloat64 size_y\n",
    "vision_msgs/msg/ObjectHypothesis": "string class_id\nfloat64 score\n",
    "vision_msgs/msg/ObjectHypothesisWithPose":
        "vision_msgs/ObjectHypothesis hypothesis\ngeometry_msgs/PoseWithCovariance pose\n",
    "vision_msgs/msg/Detection2D":
        "std_msgs/Header header\nvision_msgs/ObjectHypothesisWithPose[] results\n"
        "vision_msgs/BoundingBox2D bbox\nstring id\n",
    "vision_msgs/msg/Detection2DArray": "std_msgs/Header header\nvision_msgs/Detection2D[] detections\n",
}

#: fixed topics -> message type (plus one ``/cars/<name>/pose`` PoseStamped a car)
TOPICS = {
    "/camera/image/compressed": "sensor_msgs/msg/CompressedImage",
    "/camera/camera_info": "sensor_msgs/msg/CameraInfo",
    "/camera/image_markers": "visualization_msgs/msg/ImageMarker",
    "/tf": "tf2_msgs/msg/TFMessage",
    "/tf_static": "tf2_msgs/msg/TFMessage",
    "/drone/odometry": "nav_msgs/msg/Odometry",
    "/drone/rotor_speeds": "sensor_msgs/msg/JointState",
    "/vision/detections": "vision_msgs/msg/Detection2DArray",
    "/vision/ground_truth": "vision_msgs/msg/Detection2DArray",
    "/vision/distance_vector": "geometry_msgs/msg/Vector3Stamped",
    "/vision/selector": "std_msgs/msg/String",
    "/control/reference": "geometry_msgs/msg/PoseStamped",
    "/control/reference_velocity": "geometry_msgs/msg/TwistStamped",
}

_TYPESTORE = None


def typestore() -> Any:
    """rosbags' ROS 2 Jazzy typestore with :data:`VISION_MSGS` registered (built once)."""
    global _TYPESTORE
    if _TYPESTORE is None:
        from rosbags.typesys import Stores, get_types_from_msg, get_typestore
        ts = get_typestore(Stores.ROS2_JAZZY)
        types: dict = {}
        for name, text in VISION_MSGS.items():
            types.update(get_types_from_msg(text, name))
        ts.register(types)
        _TYPESTORE = ts
    return _TYPESTORE


def _latched_qos() -> list:
    """The QoS ``ros2 bag`` gives /tf_static (transient local: late joiners get it)."""
    from rosbags.interfaces import Qos, QosDurability, QosHistory, QosLiveliness, QosReliability, QosTime
    zero = QosTime(0, 0)
    return [Qos(QosHistory.KEEP_LAST, 1, QosReliability.RELIABLE, QosDurability.TRANSIENT_LOCAL, zero, zero,
                QosLiveliness.AUTOMATIC, zero, False)]


def _pose(w: CdrWriter, P: np.ndarray) -> None:
    """A ``geometry_msgs/Pose`` of the 4 x 4 pose ``P`` [m]: position, then the quaternion
    (a ``Transform`` is laid out the same: translation, rotation)."""
    p = P[:3, 3]
    w.float64(float(p[0]), float(p[1]), float(p[2]), *quat_from_matrix(P))


_NO_COVARIANCE = np.zeros(36)
_IDENTITY = np.eye(4)
#: the markers' colours (r, g, b, a in 0-1): true box, detector's box, tracker's box, distance vector
_GREEN, _MAGENTA, _ORANGE, _CYAN, _WHITE = ((r / 255, g / 255, b / 255, 1.0) for r, g, b in
                                            ((40, 220, 40), (255, 60, 255), (255, 150, 0), (0, 230, 255),
                                             (255, 255, 255)))


def _tf_message(t_ns: int, transforms: list) -> bytes:
    """A ``tf2_msgs/TFMessage`` of (parent, child, 4 x 4 pose) triples."""
    w = CdrWriter()
    w.uint32(len(transforms))
    for parent, child, P in transforms:
        w.header(t_ns, parent)
        w.string(child)
        _pose(w, P)
    return w.bytes()


def _stamped_pose(t_ns: int, frame: str, P: np.ndarray) -> bytes:
    """A ``geometry_msgs/PoseStamped``."""
    w = CdrWriter()
    w.header(t_ns, frame)
    _pose(w, P)
    return w.bytes()


def _stamped_vectors(t_ns: int, frame: str, *vectors: tuple) -> bytes:
    """A ``Vector3Stamped`` (one vector) or a ``TwistStamped`` (linear, angular)."""
    w = CdrWriter()
    w.header(t_ns, frame)
    w.float64(*(float(v) for vec in vectors for v in vec))
    return w.bytes()


def _detections(t_ns: int, items: list) -> bytes:
    """A ``vision_msgs/Detection2DArray`` of (box (x, y, w, h) [px], id) pairs: each one
    hypothesis "car" of score 1 with no 3-D pose (identity, zero covariance)."""
    w = CdrWriter()
    w.header(t_ns, CAMERA_FRAME)
    w.uint32(len(items))
    for (x, y, bw, bh), ident in items:
        w.header(t_ns, CAMERA_FRAME)
        w.uint32(1)                              # results: one ObjectHypothesisWithPose
        w.string("car")
        w.float64(1.0)
        _pose(w, _IDENTITY)
        w.float64_array(_NO_COVARIANCE)
        w.float64(float(x + bw / 2), float(y + bh / 2), 0.0, float(bw), float(bh))   # centre, theta, size
        w.string(ident)
    return w.bytes()


class RosbagRecorder:
    """Write a flight's :class:`FrameSample` stream into the bag folder ``path`` (it must
    not exist; rosbags writes ``metadata.yaml`` when closed, the ``.mcap`` as it goes). The
    messages are serialised by :mod:`.cdr`; rosbags' writer lays out the bag, its MCAP
    schemas (from its typestore) and its index."""

    def __init__(self, path: str | Path, info: FlightInfo) -> None:
        from rosbags.rosbag2 import StoragePlugin, Writer
        self.path, self.info = Path(path), info
        self.ts = typestore()
        self.writer = Writer(self.path, version=9, storage_plugin=StoragePlugin.MCAP)
        self.writer.set_custom_data("matfly.flight", json.dumps(info_json(info), default=json_default))
        self.writer.open()
        self.conn = {}
        for topic, msgtype in TOPICS.items():
            qos = _latched_qos() if topic == "/tf_static" else ()
            self.conn[topic] = self.writer.add_connection(topic, msgtype, typestore=self.ts, offered_qos_profiles=qos)
        self.car_topics = [f"/cars/{n}/pose" for n in info.car_names]
        for topic in self.car_topics:
            self.conn[topic] = self.writer.add_connection(topic, "geometry_msgs/msg/PoseStamped", typestore=self.ts)
        K = info.K
        self._K = np.asarray(K, float).reshape(9)
        self._P = np.array([K[0, 0], 0.0, K[0, 2], 0.0, 0.0, K[1, 1], K[1, 2], 0.0, 0.0, 0.0, 1.0, 0.0])
        self._lifetime_ns = int(round(info.vision_dt * 1e9))
        self.frames = 0

    def _write(self, topic: str, t_ns: int, data: bytes) -> None:
        self.writer.write(self.conn[topic], t_ns, data)

    def _camera_info(self, t_ns: int) -> bytes:
        """``sensor_msgs/CameraInfo``: K, P = [K | 0], no distortion (plumb_bob, d = 0), R = I."""
        info, w = self.info, CdrWriter()
        w.header(t_ns, CAMERA_FRAME)
        w.uint32(info.height)
        w.uint32(info.width)
        w.string("plumb_bob")
        w.float64_sequence(np.zeros(5))
        w.float64(*self._K)
        w.float64(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0)
        w.float64(*self._P)
        w.uint32(0)                              # binning_x, binning_y
        w.uint32(0)
        for _ in range(4):                       # roi: the whole image (x_offset, y_offset, height, width 0)
            w.uint32(0)
        w.uint8(False)                           # roi.do_rectify
        return w.bytes()

    def _markers(self, s: FrameSample, t_ns: int) -> bytes:
        """One ``visualization_msgs/ImageMarker`` LINE_LIST on the image: true box (green),
        estimate (orange: tracker, magenta: detector) and the distance vector from the
        image centre (cyan)."""
        segs: list = []

        def rect(box: tuple, rgba: tuple) -> None:
            x, y, w, h = box
            c = [(x, y), (x + w, y), (x + w, y + h), (x, y + h)]
            segs.extend((c[i], c[(i + 1) % 4], rgba) for i in range(4))

        if s.box_truth is not None:
            rect(s.box_truth, _GREEN)
        if s.box_estimate is not None:
            rect(s.box_estimate, _MAGENTA if s.source == "detector" else _ORANGE)
            x, y, w, h = s.box_estimate
            segs.append(((self.info.K[0, 2], self.info.K[1, 2]), (x + w / 2, y + h / 2), _CYAN))
        w = CdrWriter()
        w.header(t_ns, CAMERA_FRAME)
        w.string("matfly")
        w.int32(0)                               # id
        w.int32(_LINE_LIST)                      # type
        w.int32(0)                               # action: ADD
        w.float64(0.0, 0.0, 0.0)                 # position
        w.float32(2.0)                           # scale: line width [px]
        w.float32(*_WHITE)                       # outline_color
        w.uint8(0)                               # filled
        w.float32(*_WHITE)                       # fill_color
        w.time(self._lifetime_ns)                # lifetime: one vision frame
        w.uint32(2 * len(segs))                  # points
        for a, b, _ in segs:
            w.float64(float(a[0]), float(a[1]), 0.0, float(b[0]), float(b[1]), 0.0)
        w.uint32(2 * len(segs))                  # outline_colors, one a point
        for _, _, rgba in segs:
            w.float32(*rgba)
            w.float32(*rgba)
        return w.bytes()

    def _odometry(self, s: FrameSample, t_ns: int) -> bytes:
        """``nav_msgs/Odometry``: the pose in ``map``, the twist in ``base_link`` (REP 105)."""
        x = s.drone_state
        v_body = s.T_world_body[:3, :3].T @ np.asarray(x[3:6], float)
        w = CdrWriter()
        w.header(t_ns, MAP)
        w.string(BASE_LINK)
        _pose(w, s.T_world_body)
        w.float64_array(_NO_COVARIANCE)
        w.float64(float(v_body[0]), float(v_body[1]), float(v_body[2]), float(x[9]), float(x[10]), float(x[11]))
        w.float64_array(_NO_COVARIANCE)
        return w.bytes()

    def _rotor_speeds(self, s: FrameSample, t_ns: int) -> bytes:
        """``sensor_msgs/JointState``: velocity = the commanded rotor speeds [rad/s]."""
        w = CdrWriter()
        w.header(t_ns, BASE_LINK)
        w.string_sequence(_ROTORS)
        w.float64_sequence(())                   # position
        w.float64_sequence(s.rotor_speeds)       # velocity
        w.float64_sequence(())                   # effort
        return w.bytes()

    def __call__(self, s: FrameSample) -> None:
        t_ns = s.time_ns
        if self.frames == 0:
            self._write("/tf_static", t_ns, _tf_message(t_ns, [(BASE_LINK, CAMERA_FRAME, self.info.T_body_camera)]))
        w = CdrWriter()
        w.header(t_ns, CAMERA_FRAME)
        w.string("jpeg")
        w.uint8_sequence(s.jpeg())
        self._write("/camera/image/compressed", t_ns, w.bytes())
        self._write("/camera/camera_info", t_ns, self._camera_info(t_ns))
        self._write("/camera/image_markers", t_ns, self._markers(s, t_ns))
        tfs = [(MAP, BASE_LINK, s.T_world_body)] + [(MAP, n, P) for n, P in zip(self.info.car_names, s.car_poses)]
        self._write("/tf", t_ns, _tf_message(t_ns, tfs))
        self._write("/drone/odometry", t_ns, self._odometry(s, t_ns))
        self._write("/drone/rotor_speeds", t_ns, self._rotor_speeds(s, t_ns))
        for topic, P in zip(self.car_topics, s.car_poses):
            self._write(topic, t_ns, _stamped_pose(t_ns, MAP, P))
        est = [] if s.box_estimate is None else [(s.box_estimate, s.source)]
        self._write("/vision/detections", t_ns, _detections(t_ns, est))
        truth = [(b, n) for n, b in zip(self.info.car_names, s.boxes_truth) if b is not None]
        self._write("/vision/ground_truth", t_ns, _detections(t_ns, truth))
        self._write("/vision/distance_vector", t_ns,
                    _stamped_vectors(t_ns, CAMERA_FRAME, (s.e_u, s.e_v, s.range_m)))
        flags = f" [{','.join(s.flags)}]" if s.flags else ""
        w = CdrWriter()
        w.string(f"{s.source}: {s.reason}{flags}")
        self._write("/vision/selector", t_ns, w.bytes())
        ref = s.reference
        Pr = np.eye(4)
        Pr[:3, :3] = [[math.cos(ref[3]), -math.sin(ref[3]), 0.0], [math.sin(ref[3]), math.cos(ref[3]), 0.0],
                      [0.0, 0.0, 1.0]]
        Pr[:3, 3] = ref[:3]
        self._write("/control/reference", t_ns, _stamped_pose(t_ns, MAP, Pr))
        self._write("/control/reference_velocity", t_ns,
                    _stamped_vectors(t_ns, MAP, (ref[4], ref[5], 0.0), (0.0, 0.0, 0.0)))
        self.frames += 1

    def close(self) -> None:
        """Finish the ``.mcap`` (its index) and write ``metadata.yaml``."""
        self.writer.close()


_ROTORS = tuple(f"rotor_{i + 1}" for i in range(4))
#: visualization_msgs/ImageMarker's LINE_LIST
_LINE_LIST = 2
