"""Read a recording back into the flight's arrays, whatever its format.

:func:`read` gives one row a frame (the rows of ``log.npz`` that have an image)::

    format          "rerun" | "rosbag"
    t, frame        flight time [s] (from the messages' stamps / the flight_time timeline), index
    drone_state     (n, 12) x, y, z, vx, vy, vz (world), phi, theta, psi, p, q, r  [m, m/s, rad, rad/s]
    T_world_body    (n, 4, 4) world -> base_link;  T_world_camera (n, 4, 4) world -> camera
    T_body_camera   (4, 4) the mount;  K (3, 3) [px];  width, height [px]
    car_names, followed_car;  car_poses (n, n_cars, 4, 4);  cars_position (n, n_cars, 3)
    box_estimate, box_truth   (n, 4) x, y, w, h [px], NaN where there is none
    source          (n,) the selector's source ("truth", "detector", "tracker", "none")
    e_u, e_v        (n,) [px];  range_m (n,) [m];  reference (n, 6);  rotor_speeds (n, 4) [rad/s]
    info            the flight's configuration (dict)
    images          (n, H, W, 3) uint8 RGB, decoded from the JPEGs (only with ``images=True``)

Rerun keeps transforms as float32 (its Transform3D components): ``T_world_body``,
``T_world_camera`` and ``car_poses`` read from an ``.rrd`` are exact to float32 rounding
(relative 6e-8), ``drone_state`` is the float64 the plots carry. A bag keeps float64.
"""
from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from .poses import pose_from_quat

__all__ = ["read", "read_rerun", "read_rosbag", "find_recording"]


def find_recording(path: str | Path) -> tuple[str, Path]:
    """(format, path) of the recording at ``path``: an ``.rrd`` file, a bag folder (with
    ``metadata.yaml``) or its ``.mcap``, or a flight folder holding ``flight.rrd`` or
    ``rosbag/`` (the bag first). ValueError naming ``path`` otherwise."""
    p = Path(path)
    if p.is_file() and p.suffix == ".rrd":
        return "rerun", p
    if p.is_file() and p.suffix == ".mcap" and (p.parent / "metadata.yaml").is_file():
        return "rosbag", p.parent
    if p.is_dir():
        if (p / "metadata.yaml").is_file():
            return "rosbag", p
        if (p / "rosbag" / "metadata.yaml").is_file():
            return "rosbag", p / "rosbag"
        if (p / "flight.rrd").is_file():
            return "rerun", p / "flight.rrd"
    raise ValueError(f"no recording at {str(p)!r}: expected a .rrd file, a ROS 2 bag folder (metadata.yaml) "
                     "or a flight folder with flight.rrd or rosbag/")


def read(path: str | Path, images: bool = False) -> dict:
    """The flight's arrays (module doc) from the recording at ``path`` (:func:`find_recording`)."""
    fmt, p = find_recording(path)
    return read_rerun(p, images) if fmt == "rerun" else read_rosbag(p, images)


def _decode(jpegs: list) -> np.ndarray:
    import cv2
    return np.stack([cv2.cvtColor(cv2.imdecode(np.frombuffer(j, np.uint8), cv2.IMREAD_COLOR), cv2.COLOR_BGR2RGB)
                     for j in jpegs])


def _finish(out: dict, info: dict, jpegs: list, images: bool) -> dict:
    """The fields every format derives the same way."""
    out["info"] = info
    out["car_names"] = list(info["car_names"])
    out["followed_car"] = info["followed_car"]
    out["K"] = np.asarray(info["K"], float)
    out["T_body_camera"] = np.asarray(info["T_body_camera"], float)
    out["width"], out["height"] = int(info["width"]), int(info["height"])
    out["cars_position"] = out["car_poses"][:, :, :3, 3]
    out["T_world_camera"] = out["T_world_body"] @ out["T_body_camera"]
    out["jpeg_bytes"] = np.array([len(j) for j in jpegs], int)
    if images:
        out["images"] = _decode(jpegs)
    return out


# ----------------------------------------------------------------------------- rerun
def _rerun_columns(path: Path) -> tuple[dict, dict]:
    """(temporal, static): entity -> {column: list of values}, rows in frame order."""
    import pyarrow as pa
    from rerun.chunk import RrdReader
    temporal: dict[str, dict[str, list]] = {}
    static: dict[str, dict[str, list]] = {}
    for chunk in RrdReader(path).stream():
        batch = chunk.to_record_batch()
        into = static if chunk.is_static else temporal
        cols = into.setdefault(chunk.entity_path, {})
        for name, column in zip(batch.schema.names, batch.columns):
            if name in ("rerun.controls.RowId", "log_time", "log_tick"):
                continue
            if pa.types.is_duration(column.type):        # the flight_time timeline, as int ns
                column = column.cast(pa.int64())
            cols.setdefault(name, []).extend(column.to_pylist())
    for cols in temporal.values():
        if "frame" in cols:
            order = np.argsort(cols["frame"], kind="stable")
            for name in cols:
                cols[name] = [cols[name][i] for i in order]
    return temporal, static


def _rerun_poses(cols: dict) -> np.ndarray:
    q = [v[0] for v in cols["Transform3D:quaternion"]]
    p = [v[0] for v in cols["Transform3D:translation"]]
    return np.stack([pose_from_quat(np.asarray(pi, float), np.asarray(qi, float)) for pi, qi in zip(p, q)])


def _rerun_boxes(cols: dict) -> np.ndarray:
    out = np.full((len(cols["frame"]), 4), np.nan)
    for k, (c, h) in enumerate(zip(cols.get("Boxes2D:centers", []), cols.get("Boxes2D:half_sizes", []))):
        if c:
            (cx, cy), (hx, hy) = c[0], h[0]
            out[k] = (cx - hx, cy - hy, 2 * hx, 2 * hy)
    return out


def read_rerun(path: str | Path, images: bool = False) -> dict:
    """The flight's arrays from the Rerun file ``path``, read with rerun's own reader
    (``rerun.chunk.RrdReader``: the file's chunks as Arrow record batches)."""
    temporal, static = _rerun_columns(Path(path))
    info = json.loads(static["/flight/info"]["TextDocument:text"][0][0])
    drone = temporal["/world/drone"]
    frame = np.asarray(drone["frame"], int)
    t = np.asarray(drone["flight_time"], np.int64) / 1e9

    def P(entity: str) -> np.ndarray:             # a plot's values, (n, lines)
        return np.array([list(v) for v in temporal[entity]["Scalars:scalars"]], float)

    state = np.hstack([P("/plots/drone_position_m"), P("/plots/drone_velocity_m_s"), P("/plots/drone_attitude_rad"),
                       P("/plots/drone_rates_rad_s")])
    img = temporal["/world/drone/camera/image"]
    jpegs = [bytes(b[0]) for b in img["EncodedImage:blob"]]
    sel = temporal["/plots/selector_source"]
    codes = {0: "none", 1: "detector", 2: "tracker", 3: "truth"}
    err = P("/plots/image_error_px")
    ref = np.hstack([P("/plots/reference_position_m"), np.array([v[0] for v in temporal["/plots/reference_yaw_rad"]
                                                                 ["Scalars:scalars"]])[:, None],
                     P("/plots/reference_velocity_m_s")])
    out = {
        "format": "rerun", "t": t, "frame": frame, "drone_state": state,
        "T_world_body": _rerun_poses(drone),
        "car_poses": np.stack([_rerun_poses(temporal[f"/world/cars/{n}"]) for n in info["car_names"]], axis=1),
        "box_estimate": _rerun_boxes(temporal["/world/drone/camera/image/box_estimate"]),
        "box_truth": _rerun_boxes(temporal["/world/drone/camera/image/box_truth"]),
        "source": np.array([codes.get(int(v[0]), "?") for v in sel["Scalars:scalars"]]),
        "e_u": err[:, 0], "e_v": err[:, 1],
        "range_m": np.array([v[0] for v in temporal["/plots/range_m"]["Scalars:scalars"]], float),
        "reference": ref, "rotor_speeds": P("/plots/rotor_speeds_rad_s"),
        "selector": np.array([v[0] for v in temporal["/vision/selector"]["TextLog:text"]]),
        "pinhole_K": np.asarray(static["/world/drone/camera"]["Pinhole:image_from_camera"][0][0],
                                float).reshape(3, 3).T,
    }
    return _finish(out, info, jpegs, images)


# ----------------------------------------------------------------------------- rosbag
def _stamp(msg: Any) -> int:
    return int(msg.header.stamp.sec) * 1_000_000_000 + int(msg.header.stamp.nanosec)


def _pose(p: Any) -> np.ndarray:
    return pose_from_quat((p.position.x, p.position.y, p.position.z),
                          (p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w))


def _tf(tf: Any) -> np.ndarray:
    tr, q = tf.transform.translation, tf.transform.rotation
    return pose_from_quat((tr.x, tr.y, tr.z), (q.x, q.y, q.z, q.w))


def _det_box(d: Any) -> tuple:
    b = d.bbox
    return (b.center.position.x - b.size_x / 2, b.center.position.y - b.size_y / 2, b.size_x, b.size_y)


def read_rosbag(path: str | Path, images: bool = False) -> dict:
    """The flight's arrays from the ROS 2 bag folder ``path``, read with rosbags' reader."""
    from rosbags.rosbag2 import Reader

    from ...common.frames import matrix_to_euler_zyx
    from .rosbag import typestore
    ts = typestore()
    msgs: dict[str, list] = {}
    with Reader(Path(path)) as reader:
        info = json.loads(reader.storage.metadata.custom["matfly.flight"])
        for conn, _t, raw in reader.messages():
            msgs.setdefault(conn.topic, []).append(ts.deserialize_cdr(raw, conn.msgtype))
    odom = msgs["/drone/odometry"]
    t_ns = np.array([_stamp(m) for m in odom], np.int64)
    T_wb = np.stack([_pose(m.pose.pose) for m in odom])
    state = np.zeros((len(odom), 12))
    for k, m in enumerate(odom):
        R = T_wb[k, :3, :3]
        lin, ang = m.twist.twist.linear, m.twist.twist.angular
        state[k, 0:3] = T_wb[k, :3, 3]
        state[k, 3:6] = R @ np.array([lin.x, lin.y, lin.z])
        state[k, 6:9] = matrix_to_euler_zyx(R)
        state[k, 9:12] = (ang.x, ang.y, ang.z)
    names = info["car_names"]
    car_poses = np.stack([np.stack([_pose(m.pose) for m in msgs[f"/cars/{n}/pose"]]) for n in names], axis=1)
    est = np.full((len(odom), 4), np.nan)
    src = []
    for k, m in enumerate(msgs["/vision/detections"]):
        if m.detections:
            est[k] = _det_box(m.detections[0])
            src.append(m.detections[0].id)
        else:
            src.append("none")
    truth = np.full((len(odom), 4), np.nan)
    for k, m in enumerate(msgs["/vision/ground_truth"]):
        for d in m.detections:
            if d.id == info["followed_car"]:
                truth[k] = _det_box(d)
    dv = msgs["/vision/distance_vector"]
    ref = [(m.pose.position.x, m.pose.position.y, m.pose.position.z, matrix_to_euler_zyx(_pose(m.pose)[:3, :3])[2])
           for m in msgs["/control/reference"]]
    vel = [(m.twist.linear.x, m.twist.linear.y) for m in msgs["/control/reference_velocity"]]
    tf_static = {(tf.header.frame_id, tf.child_frame_id): _tf(tf)
                 for m in msgs.get("/tf_static", []) for tf in m.transforms}
    cam_info = msgs["/camera/camera_info"]
    out = {
        "format": "rosbag", "t": t_ns / 1e9, "frame": np.arange(len(odom)), "drone_state": state,
        "T_world_body": T_wb, "car_poses": car_poses, "box_estimate": est, "box_truth": truth,
        "source": np.array(src), "e_u": np.array([m.vector.x for m in dv]), "e_v": np.array([m.vector.y for m in dv]),
        "range_m": np.array([m.vector.z for m in dv]),
        "reference": np.hstack([np.array(ref).reshape(-1, 4), np.array(vel).reshape(-1, 2)]),
        "rotor_speeds": np.array([list(m.velocity) for m in msgs["/drone/rotor_speeds"]], float),
        "selector": np.array([m.data for m in msgs["/vision/selector"]]),
        "camera_info_K": np.array([np.asarray(m.k, float).reshape(3, 3) for m in cam_info]),
        "tf_static": tf_static,
    }
    jpegs = [bytes(np.asarray(m.data, np.uint8)) for m in msgs["/camera/image/compressed"]]
    return _finish(out, info, jpegs, images)
