"""A flight as a ROS 2 bag with MCAP storage (a folder: ``metadata.yaml`` beside the
``.mcap``, as ``ros2 bag record -s mcap`` leaves it), written with ``rosbags`` (no ROS
install), standard message types only (the flight's configuration as JSON in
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


class _Msgs:
    """Builders of the standard messages from numpy values."""

    def __init__(self, ts: Any) -> None:
        self.ts = ts
        T = ts.types
        self.Time, self.Header = T["builtin_interfaces/msg/Time"], T["std_msgs/msg/Header"]
        self.Vector3, self.Point, self.Quaternion = (T["geometry_msgs/msg/Vector3"], T["geometry_msgs/msg/Point"],
                                                     T["geometry_msgs/msg/Quaternion"])
        self.T = T
        self._no_pose = None

    def header(self, t_ns: int, frame: str) -> Any:
        return self.Header(stamp=self.Time(sec=t_ns // 1_000_000_000, nanosec=t_ns % 1_000_000_000), frame_id=frame)

    def quat(self, R: np.ndarray) -> Any:
        x, y, z, w = quat_from_matrix(R)
        return self.Quaternion(x=x, y=y, z=z, w=w)

    def pose(self, P: np.ndarray) -> Any:
        p = P[:3, 3]
        return self.T["geometry_msgs/msg/Pose"](position=self.Point(x=float(p[0]), y=float(p[1]), z=float(p[2])),
                                                orientation=self.quat(P))

    def transform(self, t_ns: int, parent: str, child: str, P: np.ndarray) -> Any:
        p = P[:3, 3]
        tf = self.T["geometry_msgs/msg/Transform"](
            translation=self.Vector3(x=float(p[0]), y=float(p[1]), z=float(p[2])), rotation=self.quat(P))
        return self.T["geometry_msgs/msg/TransformStamped"](header=self.header(t_ns, parent), child_frame_id=child,
                                                            transform=tf)

    def detection(self, t_ns: int, box: tuple, ident: str, class_id: str, score: float) -> Any:
        T = self.T
        x, y, w, h = box
        center = T["vision_msgs/msg/Pose2D"](position=T["vision_msgs/msg/Point2D"](x=x + w / 2, y=y + h / 2), theta=0.0)
        if self._no_pose is None:               # a 2-D detection has no 3-D pose: identity, zero covariance
            self._no_pose = T["geometry_msgs/msg/PoseWithCovariance"](pose=self.pose(np.eye(4)),
                                                                      covariance=np.zeros(36))
        hyp = T["vision_msgs/msg/ObjectHypothesisWithPose"](
            hypothesis=T["vision_msgs/msg/ObjectHypothesis"](class_id=class_id, score=score), pose=self._no_pose)
        return T["vision_msgs/msg/Detection2D"](header=self.header(t_ns, CAMERA_FRAME), results=[hyp],
                                                bbox=T["vision_msgs/msg/BoundingBox2D"](center=center, size_x=w,
                                                                                       size_y=h), id=ident)


_COLORS: dict = {}


def _color(ts: Any, rgb: tuple) -> Any:
    c = _COLORS.get(rgb)
    if c is None:
        c = _COLORS[rgb] = ts.types["std_msgs/msg/ColorRGBA"](r=rgb[0] / 255, g=rgb[1] / 255, b=rgb[2] / 255, a=1.0)
    return c


class RosbagRecorder:
    """Write a flight's :class:`FrameSample` stream into the bag folder ``path`` (it must
    not exist; rosbags writes ``metadata.yaml`` when closed, the ``.mcap`` as it goes)."""

    def __init__(self, path: str | Path, info: FlightInfo) -> None:
        from rosbags.rosbag2 import StoragePlugin, Writer
        self.path, self.info = Path(path), info
        self.ts = typestore()
        self.m = _Msgs(self.ts)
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
        self.frames = 0

    def _write(self, topic: str, t_ns: int, msg: Any) -> None:
        self.writer.write(self.conn[topic], t_ns, self.ts.serialize_cdr(msg, msg.__msgtype__))

    def _camera_info(self, t_ns: int) -> Any:
        info, T = self.info, self.ts.types
        K = info.K
        P = np.array([K[0, 0], 0.0, K[0, 2], 0.0, 0.0, K[1, 1], K[1, 2], 0.0, 0.0, 0.0, 1.0, 0.0])
        roi = T["sensor_msgs/msg/RegionOfInterest"](x_offset=0, y_offset=0, height=0, width=0, do_rectify=False)
        return T["sensor_msgs/msg/CameraInfo"](header=self.m.header(t_ns, CAMERA_FRAME), height=info.height,
                                               width=info.width, distortion_model="plumb_bob", d=np.zeros(5),
                                               k=K.reshape(9).astype(float), r=np.eye(3).reshape(9), p=P,
                                               binning_x=0, binning_y=0, roi=roi)

    def _markers(self, s: FrameSample, t_ns: int) -> Any:
        """One LINE_LIST on the image: true box (green), estimate (orange: tracker, magenta:
        detector) and the distance vector from the image centre (cyan)."""
        T = self.ts.types
        pts, cols = [], []

        def seg(a: tuple, b: tuple, rgb: tuple) -> None:
            for p in (a, b):
                pts.append(T["geometry_msgs/msg/Point"](x=float(p[0]), y=float(p[1]), z=0.0))
                cols.append(_color(self.ts, rgb))

        def rect(box: tuple, rgb: tuple) -> None:
            x, y, w, h = box
            c = [(x, y), (x + w, y), (x + w, y + h), (x, y + h)]
            for i in range(4):
                seg(c[i], c[(i + 1) % 4], rgb)

        if s.box_truth is not None:
            rect(s.box_truth, (40, 220, 40))
        if s.box_estimate is not None:
            rect(s.box_estimate, (255, 60, 255) if s.source == "detector" else (255, 150, 0))
            x, y, w, h = s.box_estimate
            seg((self.info.K[0, 2], self.info.K[1, 2]), (x + w / 2, y + h / 2), (0, 230, 255))
        white = _color(self.ts, (255, 255, 255))
        dur = T["builtin_interfaces/msg/Duration"](sec=0, nanosec=int(round(self.info.vision_dt * 1e9)))
        M = T["visualization_msgs/msg/ImageMarker"]
        return M(
            header=self.m.header(t_ns, CAMERA_FRAME), ns="matfly", id=0, type=M.LINE_LIST, action=M.ADD,
            position=T["geometry_msgs/msg/Point"](x=0.0, y=0.0, z=0.0), scale=2.0, outline_color=white,
            filled=0, fill_color=white, lifetime=dur, points=pts, outline_colors=cols)

    def __call__(self, s: FrameSample) -> None:
        T, m, t_ns = self.ts.types, self.m, s.time_ns
        if self.frames == 0:
            tf = m.transform(t_ns, BASE_LINK, CAMERA_FRAME, self.info.T_body_camera)
            self._write("/tf_static", t_ns, T["tf2_msgs/msg/TFMessage"](transforms=[tf]))
        self._write("/camera/image/compressed", t_ns, T["sensor_msgs/msg/CompressedImage"](
            header=m.header(t_ns, CAMERA_FRAME), format="jpeg", data=np.frombuffer(s.jpeg(), np.uint8)))
        self._write("/camera/camera_info", t_ns, self._camera_info(t_ns))
        self._write("/camera/image_markers", t_ns, self._markers(s, t_ns))
        tfs = [m.transform(t_ns, MAP, BASE_LINK, s.T_world_body)]
        tfs += [m.transform(t_ns, MAP, n, P) for n, P in zip(self.info.car_names, s.car_poses)]
        self._write("/tf", t_ns, T["tf2_msgs/msg/TFMessage"](transforms=tfs))
        x = s.drone_state
        R = s.T_world_body[:3, :3]
        v_body = R.T @ np.asarray(x[3:6])
        cov = np.zeros(36)
        odom = T["nav_msgs/msg/Odometry"](
            header=m.header(t_ns, MAP), child_frame_id=BASE_LINK,
            pose=T["geometry_msgs/msg/PoseWithCovariance"](pose=m.pose(s.T_world_body), covariance=cov),
            twist=T["geometry_msgs/msg/TwistWithCovariance"](
                twist=T["geometry_msgs/msg/Twist"](linear=m.Vector3(x=float(v_body[0]), y=float(v_body[1]),
                                                                    z=float(v_body[2])),
                                                   angular=m.Vector3(x=x[9], y=x[10], z=x[11])), covariance=cov))
        self._write("/drone/odometry", t_ns, odom)
        self._write("/drone/rotor_speeds", t_ns, T["sensor_msgs/msg/JointState"](
            header=m.header(t_ns, BASE_LINK), name=[f"rotor_{i + 1}" for i in range(4)],
            position=np.zeros(0), velocity=np.asarray(s.rotor_speeds, float), effort=np.zeros(0)))
        for topic, P in zip(self.car_topics, s.car_poses):
            self._write(topic, t_ns, T["geometry_msgs/msg/PoseStamped"](header=m.header(t_ns, MAP), pose=m.pose(P)))
        est = [] if s.box_estimate is None else [m.detection(t_ns, s.box_estimate, s.source, "car", 1.0)]
        self._write("/vision/detections", t_ns, T["vision_msgs/msg/Detection2DArray"](
            header=m.header(t_ns, CAMERA_FRAME), detections=est))
        truth = [m.detection(t_ns, b, n, "car", 1.0) for n, b in zip(self.info.car_names, s.boxes_truth)
                 if b is not None]
        self._write("/vision/ground_truth", t_ns, T["vision_msgs/msg/Detection2DArray"](
            header=m.header(t_ns, CAMERA_FRAME), detections=truth))
        self._write("/vision/distance_vector", t_ns, T["geometry_msgs/msg/Vector3Stamped"](
            header=m.header(t_ns, CAMERA_FRAME), vector=m.Vector3(x=s.e_u, y=s.e_v, z=s.range_m)))
        flags = f" [{','.join(s.flags)}]" if s.flags else ""
        self._write("/vision/selector", t_ns, T["std_msgs/msg/String"](data=f"{s.source}: {s.reason}{flags}"))
        ref = s.reference
        Pr = np.eye(4)
        Pr[:3, :3] = [[math.cos(ref[3]), -math.sin(ref[3]), 0.0], [math.sin(ref[3]), math.cos(ref[3]), 0.0],
                      [0.0, 0.0, 1.0]]
        Pr[:3, 3] = ref[:3]
        self._write("/control/reference", t_ns, T["geometry_msgs/msg/PoseStamped"](header=m.header(t_ns, MAP),
                                                                                   pose=m.pose(Pr)))
        self._write("/control/reference_velocity", t_ns, T["geometry_msgs/msg/TwistStamped"](
            header=m.header(t_ns, MAP), twist=T["geometry_msgs/msg/Twist"](
                linear=m.Vector3(x=ref[4], y=ref[5], z=0.0), angular=m.Vector3(x=0.0, y=0.0, z=0.0))))
        self.frames += 1

    def close(self) -> None:
        """Finish the ``.mcap`` (its index) and write ``metadata.yaml``."""
        self.writer.close()
