"""``python -m matfly_core demo``: the headless main job (``make demo``).

The object-tracking example end to end: the blue ESP-on car drives the ISO double lane
change while the drone, starting 4 m up and 15 m behind it, finds it with the shipped Haar
detector (:func:`matfly_core.detect.default.default_detector`: the cascade
``matfly_core/data/cascades/car_following_400x300.xml``, GrabCut-refined), tracks it with CAMShift and follows it for
33 s (:func:`matfly_core.loop.sim.write_flight`). Beside the flight it renders a preview of the
world and the camera (:func:`run_demo`): the start view, its depth and object ids, a
fly-around of the parked car, and a MeshCat scene.

Output folder (``--out``, default ``runs/demo``)::

    log.npz  summary.json  onboard.mp4  replay.html  trajectory.png      (the flight)
    world/start_view.png  world/start_depth.png  world/start_ids.png
    world/flyaround/frame_000.png ...  world/flyaround.mp4  world/scene.html  world/summary.json

Everything is written under a temporary name next to the target and renamed at the end,
replacing the old folder whole, so a rerun never mixes old and new results and an
interrupted run leaves the previous results intact.
"""
from __future__ import annotations

import argparse
import json
import os
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from ..rendering.camera import Camera, CameraMount
from ..common.frames import pose_from_xyz_euler
from ..common.io import check_output_dir, staged_dir

__all__ = ["DemoParams", "run_demo", "run_main_job", "colorize_depth", "colorize_ids",
           "flyaround_poses", "START_POSE"]

#: the drone's start pose: 15 m behind the car (at the origin), 4 m up, facing +X
START_POSE = pose_from_xyz_euler(-15.0, 0.0, 4.0)


@dataclass(frozen=True)
class DemoParams:
    """What the demo renders.

    width, height: onboard image size, pixels (even numbers keep the H.264 video exact).
    frames: number of fly-around frames (one full circle).
    fps: frame rate of the video and of the 3D animation, frames per second.
    radius: fly-around radius around the car, m. altitude: flight height, m.
    seed: seed of the world's roadside clutter.
    """

    width: int = 400
    height: int = 300
    frames: int = 72
    fps: float = 12.0
    radius: float = 15.0
    altitude: float = 4.0
    seed: int = 0

    def __post_init__(self) -> None:
        for name in ("width", "height", "frames"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v <= 0:
                raise ValueError(f"demo {name} must be a positive integer, got {v!r}")
        if self.frames < 2:
            raise ValueError(f"demo frames must be at least 2 (a circle needs frames), got {self.frames!r}")
        for name in ("fps", "radius", "altitude"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v > 0):
                raise ValueError(f"demo {name} must be a positive number, got {v!r}")


# --------------------------------------------------------------------- images
def colorize_depth(depth: np.ndarray, max_depth: float | None = None,
                   sky_rgb: tuple[int, int, int] = (255, 255, 255)) -> np.ndarray:
    """A depth image (H, W) m as RGB (H, W, 3) uint8: matplotlib's "turbo" colour map on
    log depth between the nearest pixel and ``max_depth`` (default: the farthest finite
    pixel), near = blue, far = red; sky (inf) in ``sky_rgb``."""
    from matplotlib import colormaps
    d = np.asarray(depth, dtype=float)
    finite = np.isfinite(d) & (d > 0)
    out = np.empty(d.shape + (3,), dtype=np.uint8)
    out[:] = np.asarray(sky_rgb, dtype=np.uint8)
    if finite.any():
        lo = np.log(d[finite].min())
        hi = np.log(max_depth) if max_depth is not None else np.log(d[finite].max())
        t = (np.log(np.where(finite, d, 1.0)) - lo) / max(hi - lo, 1e-9)
        rgb = colormaps["turbo"](np.clip(t, 0.0, 1.0))[..., :3]
        out[finite] = np.rint(255 * rgb[finite]).astype(np.uint8)
    return out


def id_palette(n: int) -> np.ndarray:
    """``n`` distinct saturated colours (n, 3) uint8, the same for the same index
    (hues spaced by the golden angle)."""
    from matplotlib.colors import hsv_to_rgb
    k = np.arange(n)
    hsv = np.stack([(k * 0.618033988749895) % 1.0, np.where(k % 2, 0.65, 0.95),
                    np.where(k % 3 == 1, 0.75, 0.95)], axis=1)
    return np.rint(255 * hsv_to_rgb(hsv)).astype(np.uint8)


def colorize_ids(ids: np.ndarray, sky_rgb: tuple[int, int, int] = (0, 0, 0)) -> np.ndarray:
    """An object-id image (H, W) int as RGB (H, W, 3) uint8, one colour per id
    (:func:`id_palette`), sky (-1) in ``sky_rgb``."""
    ids = np.asarray(ids)
    out = np.empty(ids.shape + (3,), dtype=np.uint8)
    out[:] = np.asarray(sky_rgb, dtype=np.uint8)
    obj = ids >= 0
    if obj.any():
        pal = id_palette(int(ids.max()) + 1)
        out[obj] = pal[ids[obj]]
    return out


# --------------------------------------------------------------------- flight
def flyaround_poses(frames: int, radius: float = 15.0, altitude: float = 4.0,
                    centre: tuple[float, float] = (0.0, 0.0)) -> np.ndarray:
    """Drone poses (frames, 4, 4) on a circle around ``centre`` (m), facing it, starting
    behind it (at -X) and turning counter-clockwise seen from above; one full turn."""
    phi = np.pi + 2.0 * np.pi * np.arange(frames) / frames
    P = np.empty((frames, 4, 4))
    for k, a in enumerate(phi):
        x, y = centre[0] + radius * np.cos(a), centre[1] + radius * np.sin(a)
        P[k] = pose_from_xyz_euler(x, y, altitude, yaw=a + np.pi)
    return P


def _write_video(path_mp4: Path, frames: list[np.ndarray], fps: float) -> Path:
    """H.264 MP4 (yuv420p, what browsers play) with imageio-ffmpeg, else a GIF."""
    import imageio.v2 as imageio
    try:
        with imageio.get_writer(path_mp4, fps=fps, codec="libx264", pixelformat="yuv420p",
                                macro_block_size=2, quality=8, ffmpeg_log_level="error") as wr:
            for f in frames:
                wr.append_data(f)
        return path_mp4
    except Exception:  # noqa: BLE001 - no ffmpeg: fall back to an animated GIF
        if path_mp4.exists():
            path_mp4.unlink()
        gif = path_mp4.with_suffix(".gif")
        imageio.mimsave(gif, frames, duration=1.0 / fps, loop=0)
        return gif


def run_demo(out: str | os.PathLike = "runs/demo", params: DemoParams = DemoParams(),
             verbose: bool = False, force: bool = False) -> dict:
    """Render the start view and the fly-around, write the folder ``out`` (new, empty or an
    earlier demo's; ``force``: any folder but the current one, :func:`.io.check_output_dir`);
    returns the summary (also written as ``summary.json``)."""
    import imageio.v3 as iio

    from ..rendering.render import render
    from ..rendering.viewer import Viewer
    from ..scenario.scene import default_world

    from ..common.limits import check_frames_fit

    out = check_output_dir(out, "demo", force=force, what="demo folder")
    check_frames_fit(params.width, params.height, kept_frames=params.frames)
    say = print if verbose else (lambda *a, **k: None)
    with staged_dir(out, "demo", force=force) as tmp:
        world = default_world(seed=params.seed)
        car_id = world.object_ids["car"]
        mount = CameraMount()
        camera = Camera(width=params.width, height=params.height)

        # ---- the start view: rgb, depth, ids
        cam0 = mount.place(camera, START_POSE)
        frame = render(world, cam0)
        iio.imwrite(tmp / "start_view.png", frame.rgb)
        iio.imwrite(tmp / "start_depth.png", colorize_depth(frame.depth))
        iio.imwrite(tmp / "start_ids.png", colorize_ids(frame.ids))
        say(f"start view {params.width}x{params.height}: car box {frame.bbox(car_id)}")

        # ---- the fly-around
        poses = flyaround_poses(params.frames, params.radius, params.altitude)
        (tmp / "flyaround").mkdir()
        images, boxes, t_render = [], [], 0.0
        for k, T in enumerate(poses):
            t0 = time.perf_counter()
            fr = render(world, mount.place(camera, T))
            t_render += time.perf_counter() - t0
            images.append(fr.rgb)
            boxes.append(fr.bbox(car_id))
            iio.imwrite(tmp / "flyaround" / f"frame_{k:03d}.png", fr.rgb)
        video = _write_video(tmp / "flyaround.mp4", images, params.fps)
        say(f"fly-around: {params.frames} frames, {1000 * t_render / params.frames:.1f} ms per frame, {video.name}")

        # ---- the 3D scene: world, drone, frustum, the circle, the same flight animated
        viewer = Viewer(live=False)
        viewer.show_world(world)
        viewer.add_drone(pose=START_POSE)
        viewer.add_frustum(cam0, attach_to="drone", length=6.0)
        circle = flyaround_poses(96, params.radius, params.altitude)[:, :3, 3]
        viewer.add_path("flyaround_path", np.vstack([circle, circle[:1]]), color=(255, 60, 200))
        times = np.arange(params.frames + 1) / params.fps
        loop = np.concatenate([poses, poses[:1]])  # back to the start: a seamless loop
        viewer.animate(times, {"drone": loop}, fps=params.fps, repetitions=1000)
        viewer.set_view((-30.0, -24.0, 16.0), (0.0, 0.0, 1.0))
        viewer.save_html(tmp / "scene.html", title="matfly demo: the world and the drone's camera")

        summary = {
            "params": asdict(params),
            "frames": params.frames,
            "fps": params.fps,
            "image_size": [params.width, params.height],
            "triangles": world.triangle_count,
            "objects": world.names,
            "start_pose": START_POSE.tolist(),
            "camera": {"fov_deg": camera.fov_deg, "K": cam0.K.tolist(), "tilt_deg": mount.tilt_deg,
                       "pose": cam0.pose.tolist()},
            "start_car_bbox": frame.bbox(car_id),
            "start_car_visible_fraction": frame.visible_fraction(car_id),
            "flyaround_car_seen_frames": int(sum(b is not None for b in boxes)),
            "render_ms_per_frame": 1000.0 * t_render / params.frames,
            "video": video.name,
            "files": sorted(str(p.relative_to(tmp)) for p in tmp.rglob("*") if p.is_file()
                            and p.parent == tmp) + [f"flyaround/frame_000.png ... frame_{params.frames - 1:03d}.png"],
        }
        summary["files"] = sorted(set(summary["files"]) | {"summary.json"})
        (tmp / "summary.json").write_text(json.dumps(summary, indent=2) + "\n", encoding="utf-8")
    say(f"wrote {out}/")
    return summary


def run_main_job(out: str | os.PathLike = "runs/demo", params: DemoParams = DemoParams(),
                 vision: str = "cascade", duration: float | None = None,
                 verbose: bool = False, force: bool = False) -> dict:
    """The object-tracking flight plus the world preview in ``out`` (see the module doc);
    returns the flight's summary. Bad input fails before anything is flown or written."""
    from .sim import FlightConfig, default_blocks, write_flight

    from ..common.limits import check_frames_fit

    out = check_output_dir(out, "demo", force=force, what="demo folder")
    check_frames_fit(params.width, params.height, kept_frames=params.frames)
    kw = {} if duration is None else {"duration": duration}
    config = FlightConfig(scenario="object_tracking", vision=vision, width=params.width,
                          height=params.height, seed=params.seed, **kw)
    default_blocks(config)                       # validate the whole loop before writing
    with staged_dir(out, "demo", force=force) as tmp:
        result = write_flight(config, tmp, progress=verbose)
        run_demo(tmp / "world", params, verbose=verbose)
    return result.summary


# --------------------------------------------------------------------- command line
def _cmd(args: argparse.Namespace) -> int:
    check_output_dir(args.out, "demo", force=args.force, what="demo folder")
    params = DemoParams(width=args.width, height=args.height, frames=args.frames, fps=args.fps,
                        seed=args.seed)
    if args.preview_only:
        summary = run_demo(args.out, params, verbose=True, force=args.force)
        print(json.dumps({k: summary[k] for k in ("frames", "fps", "triangles", "render_ms_per_frame",
                                                  "start_car_bbox", "video")}))
        return 0
    summary = run_main_job(args.out, params, vision=args.vision, duration=args.duration, verbose=True,
                           force=args.force)
    keys = ("status", "ended_at_s", "sim_s", "wall_s", "tracked_fraction", "standoff_rms_m")
    print(json.dumps({k: summary.get(k) for k in keys}))
    print(f"wrote {args.out}/ (flight: summary.json, log.npz, onboard.mp4, replay.html, "
          f"trajectory.png; world preview: world/)")
    return 0
