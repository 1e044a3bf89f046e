"""A flight as a Rerun recording (``rerun-sdk``, one ``.rrd`` file).

Entities (world Z up; timelines ``flight_time`` [s] and ``frame``)::

    /world/scene/<object>            the world's static meshes (road, cones, clutter, ...), once
    /world/cars/<name>               each car's pose (Transform3D, every frame) and its mesh
    /world/drone                     the drone's pose (world -> base_link), every frame
    /world/drone/camera              the camera mount (base_link -> camera, once) and its Pinhole (K)
    /world/drone/camera/image        the onboard image (JPEG, EncodedImage)
        .../box_estimate, box_truth  the estimated (orange/magenta) and true (green) boxes
        .../distance_vector          image centre -> box centre (cyan)
    /world/paths/drone, /cars/<name> the paths so far (LineStrips3D, every second)
    /plots/standoff_m                horizontal drone-to-followed-car distance
    /plots/range_m                   the reference generator's range estimate
    /plots/image_error_px            e_u, e_v (the distance vector)
    /plots/reference_position_m, reference_yaw_rad, reference_velocity_m_s    the reference
    /plots/drone_position_m, drone_velocity_m_s, drone_attitude_rad, drone_rates_rad_s
                                     the drone's 12-state (float64: the transforms are float32)
    /plots/rotor_speeds_rad_s        rotor 1..4, commanded
    /flight/info                     the flight's configuration (JSON text, static)
    /plots/selector_source           0 none, 1 detector, 2 tracker, 3 truth
    /vision/selector                 the selector's decision as a text log

The recording carries its layout (:func:`flight_blueprint`): the viewer opens on the 3D
world, the onboard image and four plots. Rerun's own threads batch and write the file; this
recorder runs in a process of its own beside the loop (:mod:`.process`).
"""
from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any

import numpy as np

from .poses import quat_from_matrix
from ..flight_outputs import json_default
from .stream import FlightInfo, FrameSample, info_json

__all__ = ["RerunRecorder", "SOURCE_CODES", "TIMELINE", "APPLICATION_ID", "flight_blueprint"]

#: the numeric code of each selector source on /plots/selector_source
SOURCE_CODES = {"none": 0, "detector": 1, "tracker": 2, "truth": 3}
TIMELINE = "flight_time"
APPLICATION_ID = "matfly"
#: frames sent together (1 s at 20 Hz): the recording on disk is at most this far behind the loop
BATCH_FRAMES = 20
#: the plots with several lines, and their names
SERIES = {"/plots/image_error_px": ("e_u", "e_v"), "/plots/reference_position_m": ("x_r", "y_r", "z_r"),
          "/plots/reference_velocity_m_s": ("vx_r", "vy_r"), "/plots/drone_position_m": ("x", "y", "z"),
          "/plots/drone_velocity_m_s": ("vx", "vy", "vz"), "/plots/drone_attitude_rad": ("phi", "theta", "psi"),
          "/plots/drone_rates_rad_s": ("p", "q", "r"),
          "/plots/rotor_speeds_rad_s": ("rotor 1", "rotor 2", "rotor 3", "rotor 4")}


def flight_blueprint(start: Any = (0.0, 0.0, 0.0)) -> Any:
    """The layout the viewer opens the flight with: the 3D world beside the onboard image
    (with its boxes), and under them the stand-off, the image errors, the rotor speeds and
    the selector's source over the flight's time. The 3D eye starts behind and above the
    drone's ``start`` position [m] (as the MeshCat replay's) and follows the drone."""
    import rerun.blueprint as rrb
    p0 = np.asarray(start, float)
    eye = rrb.archetypes.EyeControls3D(position=p0 + np.array([-12.0, -14.0, 9.0]),
                                       look_target=p0 + np.array([12.0, 0.0, 0.0]), eye_up=(0.0, 0.0, 1.0),
                                       tracking_entity="/world/drone")
    return rrb.Blueprint(
        rrb.Vertical(
            rrb.Horizontal(rrb.Spatial3DView(origin="/world", name="world", eye_controls=eye),
                           rrb.Spatial2DView(origin="/world/drone/camera/image", name="onboard camera"),
                           column_shares=[3, 2]),
            rrb.Horizontal(rrb.TimeSeriesView(origin="/plots/standoff_m", name="stand-off (m)"),
                           rrb.TimeSeriesView(origin="/plots/image_error_px", name="image error (px)"),
                           rrb.TimeSeriesView(origin="/plots/rotor_speeds_rad_s", name="rotor speeds (rad/s)"),
                           rrb.TimeSeriesView(origin="/plots/selector_source", name="selector source")),
            row_shares=[3, 2]),
        collapse_panels=True)


def _transform(rr: Any, T: np.ndarray) -> Any:
    return rr.Transform3D(translation=T[:3, 3], quaternion=rr.Quaternion(xyzw=quat_from_matrix(T)))


def _mesh(rr: Any, obj: Any, world_pose: bool) -> Any:
    V = np.asarray(obj.mesh.vertices, np.float32)
    if world_pose:
        V = (V @ obj.pose[:3, :3].T.astype(np.float32)) + obj.pose[:3, 3].astype(np.float32)
    F = np.asarray(obj.mesh.faces, np.uint32)
    # per-face colours: rerun colours vertices, so every face gets its own three vertices
    Vf = V[F].reshape(-1, 3)
    cols = np.repeat(np.asarray(obj.colors, np.uint8), 3, axis=0)
    return rr.Mesh3D(vertex_positions=Vf, triangle_indices=np.arange(len(Vf), dtype=np.uint32).reshape(-1, 3),
                     vertex_colors=cols)


class RerunRecorder:
    """Write a flight's :class:`FrameSample` stream to the Rerun file ``path``.

    Samples are sent a second at a time (:data:`BATCH_FRAMES`) as columns
    (``send_columns``: one call an entity, not one a frame and entity, which costs
    0.1-0.4 ms each); ``close()`` sends the rest, so the file holds every frame."""

    def __init__(self, path: str | Path, info: FlightInfo) -> None:
        import rerun as rr
        self.rr, self.path, self.info = rr, Path(path), info
        name = f"{info.scenario}-{info.vision}-seed{info.config.get('seed', 0)}"
        # the recording id names this flight's configuration: the viewer merges recordings that share one
        digest = hashlib.sha256(json.dumps(info.config, sort_keys=True, default=json_default).encode()).hexdigest()
        self.rec = rr.RecordingStream(APPLICATION_ID, recording_id=f"{name}-{digest[:12]}", send_properties=False)
        self.rec.save(self.path)
        self.rec.send_recording_name(name)
        self.paths: dict[str, list] = {"drone": []} | {n: [] for n in info.car_names}
        self.pending: list[FrameSample] = []
        self._static()
        self.frames = 0

    def _static(self) -> None:
        rr, rec, info = self.rr, self.rec, self.info
        rec.log("/world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
        for obj in info.world.objects:
            if obj.name in info.car_names:
                rec.log(f"/world/cars/{obj.name}/mesh", _mesh(rr, obj, world_pose=False), static=True)
            elif obj.visible:
                rec.log(f"/world/scene/{obj.name}", _mesh(rr, obj, world_pose=True), static=True)
        rec.log("/world/drone/body", rr.Boxes3D(half_sizes=[[0.25, 0.25, 0.05]], colors=[(230, 40, 40)]),
                static=True)
        rec.log("/world/drone/camera", _transform(rr, info.T_body_camera), static=True)
        rec.log("/world/drone/camera", rr.Pinhole(image_from_camera=info.K, resolution=[info.width, info.height],
                                                  camera_xyz=rr.ViewCoordinates.RDF, image_plane_distance=2.0),
                static=True)
        rec.log("/flight/info", rr.TextDocument(json.dumps(info_json(info), default=json_default),
                                                media_type="text/plain"), static=True)
        for entity, names in SERIES.items():
            rec.log(entity, rr.SeriesLines(names=list(names)), static=True)

    def __call__(self, s: FrameSample) -> None:
        if self.frames == 0:
            self.rec.send_blueprint(flight_blueprint(s.drone_state[:3]), make_active=True, make_default=True)
        self.pending.append(s)
        self.paths["drone"].append(s.drone_state[:3])
        for n, P in zip(self.info.car_names, s.car_poses):
            self.paths[n].append(P[:3, 3])
        self.frames += 1
        if len(self.pending) >= BATCH_FRAMES:
            self._send()

    def _send(self) -> None:
        """Send the pending frames as columns, then the paths so far."""
        rr, rec, info, S = self.rr, self.rec, self.info, self.pending
        if not S:
            return
        self.pending = []
        t = np.array([s.t for s in S])
        idx = [rr.TimeColumn(TIMELINE, duration=t), rr.TimeColumn("frame", sequence=np.array([s.k for s in S]))]

        def send(entity: str, columns: Any) -> None:
            rec.send_columns(entity, indexes=idx, columns=columns)

        def transforms(Ts: list) -> Any:
            return rr.Transform3D.columns(translation=np.array([T[:3, 3] for T in Ts]),
                                          quaternion=np.array([quat_from_matrix(T) for T in Ts]))

        send("/world/drone", transforms([s.T_world_body for s in S]))
        for j, n in enumerate(info.car_names):
            send(f"/world/cars/{n}", transforms([s.car_poses[j] for s in S]))
        img = "/world/drone/camera/image"
        send(img, rr.EncodedImage.columns(blob=[s.jpeg() for s in S], media_type=["image/jpeg"] * len(S)))

        def boxes(entity: str, bs: list, colors: list, labels: list) -> None:
            have = [b is not None for b in bs]
            B = np.array([b for b in bs if b is not None], float).reshape(-1, 4)
            cols = rr.Boxes2D.columns(centers=B[:, :2] + B[:, 2:] / 2, half_sizes=B[:, 2:] / 2,
                                      colors=[c for c, h in zip(colors, have) if h],
                                      labels=[lab for lab, h in zip(labels, have) if h])
            send(entity, cols.partition(np.asarray(have, int)))

        boxes(f"{img}/box_truth", [s.box_truth for s in S], [(40, 220, 40)] * len(S), ["truth"] * len(S))
        est = [s.box_estimate for s in S]
        boxes(f"{img}/box_estimate", est, [(255, 60, 255) if s.source == "detector" else (255, 150, 0) for s in S],
              [s.source for s in S])
        have = np.array([b is not None for b in est], int)
        cx, cy = info.K[0, 2], info.K[1, 2]
        vec = np.array([(b[0] + b[2] / 2 - cx, b[1] + b[3] / 2 - cy) for b in est if b is not None]).reshape(-1, 2)
        send(f"{img}/distance_vector", rr.Arrows2D.columns(origins=np.tile([cx, cy], (len(vec), 1)), vectors=vec,
                                                            colors=[(0, 230, 255)] * len(vec)).partition(have))
        jf = info.car_names.index(info.followed_car)
        car = np.array([s.car_poses[jf][:3, 3] for s in S])
        X = np.array([s.drone_state for s in S])
        R = np.array([s.reference for s in S])
        series = {
            "/plots/standoff_m": np.hypot(car[:, 0] - X[:, 0], car[:, 1] - X[:, 1]),
            "/plots/range_m": np.array([s.range_m for s in S]),
            "/plots/image_error_px": np.array([(s.e_u, s.e_v) for s in S]),
            "/plots/reference_position_m": R[:, 0:3],
            "/plots/reference_yaw_rad": R[:, 3],
            "/plots/reference_velocity_m_s": R[:, 4:6],
            "/plots/drone_position_m": X[:, 0:3],
            "/plots/drone_velocity_m_s": X[:, 3:6],
            "/plots/drone_attitude_rad": X[:, 6:9],
            "/plots/drone_rates_rad_s": X[:, 9:12],
            "/plots/rotor_speeds_rad_s": np.array([s.rotor_speeds for s in S]),
            "/plots/selector_source": np.array([SOURCE_CODES.get(s.source, -1) for s in S], float),
        }
        for entity, v in series.items():
            send(entity, rr.Scalars.columns(scalars=v))
        send("/vision/selector", rr.TextLog.columns(
            text=[f"{s.source}: {s.reason}" + (f" [{','.join(s.flags)}]" if s.flags else "") for s in S]))
        rec.set_time(TIMELINE, duration=float(t[-1]))
        rec.set_time("frame", sequence=int(S[-1].k))
        rec.log("/world/paths/drone", rr.LineStrips3D([np.asarray(self.paths["drone"])], colors=[(230, 40, 40)]))
        for n in info.car_names:
            col = (40, 90, 230) if n == info.followed_car else (200, 180, 20)
            rec.log(f"/world/paths/cars/{n}", rr.LineStrips3D([np.asarray(self.paths[n])], colors=[col]))

    def close(self) -> None:
        """Send the frames still pending, then flush and close the file."""
        try:
            self._send()
        finally:
            self.rec.flush()
            self.rec.disconnect()
