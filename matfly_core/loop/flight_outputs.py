"""What a flight gives back and writes: the log arrays, the summary, the onboard video with its
overlay, the trajectory plot and the MeshCat replay.

A flight folder (:func:`write_files`, called by :func:`matfly_core.loop.sim.write_flight`)::

    log.npz         the time series (:class:`~matfly_core.loop.flight_log.LoopLog`; one row per
                    20 Hz frame, *_fine at 200 Hz)
    summary.json    the figures of the flight (:func:`summarise`)
    onboard.mp4     the onboard frames with the boxes drawn (:func:`draw_overlay`, encoded beside
                    the loop by :class:`matfly_core.loop.recordings.video.OnboardVideo`)
    trajectory.png  car and drone seen from above, stand-off and heights (:func:`plot_trajectory`)
    replay.html     MeshCat replay, a page that needs no server (:func:`save_replay`)
"""
from __future__ import annotations

import json
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Optional

import numpy as np

from ..blocks import Observation
from ..common.boxes import iou as box_iou
from ..vehicle.drone import body_pose
from .flight_log import LoopLog

__all__ = ["FlightResult", "summarise", "json_default", "draw_overlay",
           "plot_trajectory", "save_replay", "write_files", "ReplayScene", "replay_scene",
           "draw_replay"]

@dataclass
class FlightResult:
    """A flight: ``log`` (the :class:`~matfly_core.loop.flight_log.LoopLog`, one row per vision
    frame unless named *_fine),
    ``summary`` (the figures of summary.json), the ``config`` (``sim.FlightConfig``) and the
    ``blocks`` (``sim.Blocks``) flown."""

    config: Any
    log: LoopLog
    summary: dict
    blocks: Any

    @property
    def status(self) -> str:
        return self.summary["status"]


# ----------------------------------------------------------------------------- log, summary
def _stat(a: np.ndarray) -> dict:
    a = a[np.isfinite(a)]
    if a.size == 0:
        return {"mean": None, "median": None, "min": None}
    return {"mean": float(a.mean()), "median": float(np.median(a)), "min": float(a.min())}


def summarise(config: Any, log: LoopLog, status: str, message: str, ended_at: float,
              wall: float, followed: str, car_names: list) -> dict:
    """The figures of a flight (summary.json) from its ``log`` and
    ``config`` (``sim.FlightConfig``): status, tracking (IoU with the true box, which car
    the box sat on), stand-off after 3 s [m], tilt [deg], selector counts, block timings [s]."""
    t = log["t"]
    S = log["drone_state"]
    car = log["car_position"]
    est, truth = log["box_estimate"], log["box_truth"]
    has_est = np.isfinite(est[:, 0])
    has_truth = np.isfinite(truth[:, 0])
    iou = log["iou"]
    dist = np.hypot(car[:, 0] - S[:, 0], car[:, 1] - S[:, 1])
    after = t >= 3.0
    err = dist[after] - config.standoff
    src = log["source"]
    n = len(t)
    # which car the estimated box sits on (best IoU with each car's true box)
    on_car = []
    for k in range(n):
        if not has_est[k]:
            on_car.append("none")
            continue
        scores = [box_iou(est[k], bt) if np.isfinite(bt[0]) else 0.0 for bt in log["boxes_truth"][k]]
        j = int(np.argmax(scores))
        on_car.append(car_names[j] if scores[j] > 0 else "none")
    tail = on_car[-max(1, n // 10):]
    ended_on = max(set(tail), key=tail.count)
    redetect = [(float(t[k]), str(log["reason"][k])) for k in range(1, n) if src[k] == "detector"]
    sim_s = float(ended_at)
    return {
        "status": status,
        "message": message,
        "ended_at_s": sim_s,
        "scenario": config.scenario,
        "vision": config.vision,
        "followed_car": followed,
        "sim_s": sim_s,
        "wall_s": wall,
        "realtime_factor": sim_s / wall if wall > 0 else None,
        "frames": int(n),
        "image_size": [config.width, config.height],
        "tracked_fraction": float(has_est.mean()) if n else 0.0,
        "iou_ok_fraction": float(np.mean(iou[has_truth] >= 0.3)) if has_truth.any() else None,
        "iou": _stat(iou[has_truth]),
        "truth_visible_fraction": float(has_truth.mean()) if n else 0.0,
        "standoff_m": config.standoff,
        "standoff_rms_m": float(np.sqrt(np.mean(err ** 2))) if err.size else None,
        "standoff_max_abs_err_m": float(np.max(np.abs(err))) if err.size else None,
        "standoff_within_3m_fraction": float(np.mean(np.abs(err) <= 3.0)) if err.size else None,
        "standoff_range_m": [float(dist[after].min()), float(dist[after].max())] if err.size else None,
        "max_tilt_deg": float(np.degrees(np.max(np.arccos(np.clip(np.cos(S[:, 6]) * np.cos(S[:, 7]), -1, 1))))),
        "altitude_range_m": [float(S[:, 2].min()), float(S[:, 2].max())],
        "selector": {"detector": int(np.sum(src == "detector")), "tracker": int(np.sum(src == "tracker")),
                     "truth": int(np.sum(src == "truth")), "none": int(np.sum(src == "none"))},
        "redetections": redetect[:50],
        "on_car_fraction": {c: float(np.mean(np.asarray(on_car) == c)) for c in car_names + ["none"]},
        "ended_on_car": ended_on,
        "timings_s": {str(name): float(log.timing(str(name)).sum()) for name in log.timing_names},
        "timings_ms_per_frame": {str(name): float(1000 * log.timing(str(name)).mean())
                                 for name in log.timing_names},
        "config": config.as_dict(),
    }


def json_default(o: Any) -> Any:
    """JSON for what ``json.dumps`` does not know: numpy scalars and arrays, paths, sets."""
    if isinstance(o, (np.floating, np.integer)):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, (Path, frozenset, set, tuple)):
        return list(o) if not isinstance(o, Path) else str(o)
    return str(o)


# ----------------------------------------------------------------------------- video
def draw_overlay(rgb: np.ndarray, obs: Observation, truth: Optional[tuple], t: float) -> np.ndarray:
    """The onboard frame with the true box (green), the estimate (orange: tracker,
    magenta: detector), the distance vector from the image centre to the box centre
    (cyan) and the time [s] and source as text."""
    import cv2
    img = np.ascontiguousarray(rgb.copy())
    H, W = img.shape[:2]
    if truth is not None:
        x, y, w, hh = (int(v) for v in truth)
        cv2.rectangle(img, (x, y), (x + w - 1, y + hh - 1), (40, 220, 40), 1)
    c = (W // 2, H // 2)
    cv2.drawMarker(img, c, (255, 255, 255), cv2.MARKER_CROSS, 10, 1)
    if obs.box is not None:
        x, y, w, hh = (int(v) for v in obs.box)
        col = (255, 60, 255) if obs.source == "detector" else (255, 150, 0)
        cv2.rectangle(img, (x, y), (x + w - 1, y + hh - 1), col, 2)
        bc = (int(round(x + w / 2)), int(round(y + hh / 2)))
        cv2.arrowedLine(img, c, bc, (0, 230, 255), 1, tipLength=0.15)
    cv2.putText(img, f"t={t:5.2f}s {obs.source}", (4, 14), cv2.FONT_HERSHEY_SIMPLEX, 0.4,
                (255, 255, 255), 1, cv2.LINE_AA)
    return img


# ----------------------------------------------------------------------------- plot, replay
def plot_trajectory(result: FlightResult, path: Path) -> Path:
    """The paper's Fig. 12: car and drone paths seen from above, plus the stand-off
    distance and the altitude over time. A bare matplotlib Figure (no pyplot): it needs no
    display, and leaves the notebook's backend (inline plots) as it was."""
    from matplotlib.figure import Figure
    log, cfg = result.log, result.config
    t, S, car = log["t"], log["drone_state"], log["car_position"]
    R = log["reference"]
    fig = Figure(figsize=(9, 7.5), dpi=100)
    ax1, ax2, ax3 = fig.add_subplot(3, 1, 1), fig.add_subplot(3, 1, 2), fig.add_subplot(3, 1, 3)
    names = [str(n) for n in log["car_names"]]
    for j, n in enumerate(names):
        P = log["cars_position"][:, j]
        ax1.plot(P[:, 0], P[:, 1], color="tab:blue" if n == result.summary["followed_car"] else "tab:olive",
                 lw=2, label=f"car {n!r}")
    ax1.plot(R[:, 0], R[:, 1], "--", color="tab:orange", lw=1, label="reference (x_r, y_r)")
    ax1.plot(S[:, 0], S[:, 1], color="tab:red", lw=1.5, label="drone")
    ax1.set_xlabel("X (m)")
    ax1.set_ylabel("Y (m)")
    ax1.set_title(f"{cfg.scenario}, {cfg.vision} vision: {result.summary['status']}")
    ax1.legend(fontsize=7, loc="best")
    dist = np.hypot(car[:, 0] - S[:, 0], car[:, 1] - S[:, 1])
    ax2.axhspan(cfg.standoff - 3, cfg.standoff + 3, color="0.9")
    ax2.plot(t, dist, color="tab:red")
    ax2.axhline(cfg.standoff, color="k", lw=0.8)
    ax2.set_ylabel("stand-off (m)")
    ax3.plot(t, S[:, 2], color="tab:red", label="drone z")
    ax3.plot(t, R[:, 2], "--", color="tab:orange", label="z_r")
    ax3.plot(t, car[:, 2], color="tab:blue", label="car z")
    ax3.set_ylabel("height (m)")
    ax3.set_xlabel("t (s)")
    ax3.legend(fontsize=7)
    # fixed margins: tight_layout would draw the figure once more to measure it (a third of the time)
    fig.subplots_adjust(left=0.08, right=0.98, top=0.96, bottom=0.07, hspace=0.28)
    fig.savefig(path)
    return path


@dataclass(frozen=True)
class ReplayScene:
    """What the MeshCat replay draws, taken from a flight: ``world`` (the scene at t = 0),
    ``times`` [s] of the animation at ``rate`` [Hz], ``drone_poses`` (n, 4, 4) world-from-body
    at those times, ``car_poses`` (name -> (n, 4, 4)), ``camera`` (the camera placed on the
    drone at the first pose), ``paths`` (name -> ((m, 3) points [m], RGB 0-255)), the view
    (``eye``, ``target`` [m]) and the page's ``title``. Plain data: it pickles, so the page
    can be written in another process."""

    world: Any
    times: np.ndarray
    rate: float
    drone_poses: np.ndarray
    car_poses: dict
    camera: Any
    paths: dict
    eye: np.ndarray
    target: np.ndarray
    title: str


def replay_scene(result: FlightResult, rate: float = 10.0) -> ReplayScene:
    """The :class:`ReplayScene` of ``result``: its drone states interpolated at ``rate`` [Hz],
    the scenario's car poses at the same times, the paths flown."""
    log, b = result.log, result.blocks
    sc = b.scenario
    t = log["t"]
    t_end = float(t[-1])
    times = np.arange(0.0, t_end + 1e-9, 1.0 / rate)
    if len(times) < 2:
        times = np.array([0.0, max(t_end, 0.05)])
    S = log["drone_state"]
    Sd = np.column_stack([np.interp(times, t, S[:, i]) for i in range(12)])
    poses = np.stack([body_pose(row) for row in Sd])
    paths = {}
    for j, n in enumerate(log["car_names"]):
        P = log["cars_position"][:, j] + np.array([0, 0, 0.15])
        paths[f"path_{n}"] = (P, (40, 90, 230) if n == result.summary["followed_car"] else (200, 180, 20))
    paths["path_drone"] = (np.asarray(S[:, 0:3]), (230, 40, 40))
    cars = {str(n): np.stack([sc.car_pose(str(n), float(tt)) for tt in times]) for n in log["car_names"]}
    p0 = S[0, 0:3]
    return ReplayScene(world=sc.world_at(0.0), times=times, rate=float(rate), drone_poses=poses, car_poses=cars,
                       camera=b.mount.place(b.camera, poses[0]), paths=paths,
                       eye=p0 + np.array([-12.0, -14.0, 9.0]), target=p0 + np.array([12.0, 0.0, 0.0]),
                       title=f"matfly flight: {result.config.scenario} ({result.config.vision})")


def draw_replay(scene: ReplayScene, path: Path) -> Path:
    """Write ``scene`` as a MeshCat page that needs no server: the world, the drone with its
    camera frustum, the cars, the paths, all animated at the scene's rate."""
    from ..rendering.viewer import Viewer
    v = Viewer(live=False)
    v.show_world(scene.world)
    v.add_drone(pose=scene.drone_poses[0])
    v.add_frustum(scene.camera, attach_to="drone", length=6.0)
    for name, (points, colour) in scene.paths.items():
        v.add_path(name, points, color=colour)
    v.animate(scene.times, {"drone": scene.drone_poses, **scene.car_poses}, fps=scene.rate, repetitions=100)
    v.set_view(scene.eye, scene.target)
    v.save_html(path, title=scene.title)
    return path


def save_replay(result: FlightResult, path: Path, rate: float = 10.0) -> Path:
    """MeshCat static replay: the world, the drone with its camera frustum, the cars,
    the car and drone paths, all animated at ``rate`` [Hz]."""
    return draw_replay(replay_scene(result, rate), path)


def write_files(result: FlightResult, folder: Path, video_s: float = 0.0, plot: bool = True,
                replay: bool = True, drawn: Any = None) -> None:
    """Write ``log.npz``, (``trajectory.png``, ``replay.html``) and ``summary.json`` of
    ``result`` into ``folder``; the summary gains ``output_s`` (``video_s``: the video's
    time [s], and the files') and ``files`` (every file of the folder). ``drawn``: an
    :class:`~matfly_core.loop.after_flight.AfterFlightFiles` already drawing the plot and the
    replay in its own process (``plot`` and ``replay`` are then its own), waited for here."""
    t0 = time.perf_counter()
    np.savez_compressed(folder / "log.npz", **result.log)
    if drawn is not None:
        drawn.wait()
    else:
        if plot:
            plot_trajectory(result, folder / "trajectory.png")
        if replay:
            save_replay(result, folder / "replay.html")
    result.summary["output_s"] = {"video": video_s, "files": time.perf_counter() - t0}
    result.summary["files"] = sorted(p.name for p in folder.iterdir()) + ["summary.json"]
    (folder / "summary.json").write_text(json.dumps(result.summary, indent=2, default=json_default) + "\n",
                                         encoding="utf-8")
