"""Render speed: our rasteriser against pybullet's TinyRenderer, same meshes, same camera.

The scene is ``default_world(0)`` seen from the drone's start pose (4 m up, 15 m behind
the car at the origin, yaw 0, the camera on the standard mount). For each image size
both renderers draw the same frame repeatedly, in alternating batches, and the best
batch of each counts (the machine is shared, so the best batch is the least disturbed).
Frames per second are measured in *CPU time of this process* (``time.process_time``)
with BLAS/OpenMP limited to one thread, i.e. on one core.

TinyRenderer gets the world's meshes in world coordinates, one visual shape per object
and face colour (a pybullet visual shape has a single colour), and OpenGL view and
projection matrices built from our camera. A check that both images agree (the car's
pixels overlap) makes the comparison fair; its IoU is reported as a row.

Our rasteriser's compiled loops (:mod:`matfly_core.rendering.raster_kernels`, the default)
are also timed against its numpy path in the same alternating batches (rows "compiled
loops / numpy path"; the two draw the same bits).

Peak memory: the largest tracemalloc peak of one render, and the process's peak RSS.

Our frame rate is measured twice: first with glibc's default malloc settings (in
``extra["fps_default_malloc"]``), then after :func:`matfly_core.rendering.render.tune_malloc`
(freed memory kept in the process), which is the row's value; TinyRenderer runs in the
same tuned process.
"""
from __future__ import annotations

import os
import resource
import sys
import time
import tracemalloc

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402

from . import Row  # noqa: E402
from ..rendering.camera import Camera, CameraMount  # noqa: E402
from ..common.frames import pose_from_xyz_euler  # noqa: E402
from ..rendering.render import Renderer, tune_malloc  # noqa: E402
from ..scenario.world import World  # noqa: E402

SIZES = [(320, 240), (400, 300), (640, 480), (800, 600)]
#: ours / TinyRenderer frame rate to reach (TinyRenderer draws about 21 fps at 320 x 240 and
#: 5.4 fps at 640 x 480 here): 6x is about 130 fps, 7.8 ms a frame, under half of the 16.7 ms a
#: frame may take in a flight 3x faster than real time; 8x at 640 x 480 is about 43 fps, the
#: paper-size dataset (13,130 frames) in about 5 minutes of one core at that size
TARGETS = {(320, 240): 6.0, (640, 480): 8.0}
START_POSE = pose_from_xyz_euler(-15.0, 0.0, 4.0)


def standin_world() -> World:
    """A ~1,500-triangle stand-in when matfly_core.scenario.scene is not there: ground grid, road,
    a box 'car' at the origin, boxes and cones."""
    import trimesh
    w = World()
    xs, ys = np.linspace(-120, 600, 25), np.linspace(-200, 200, 17)
    X, Y = np.meshgrid(xs, ys, indexing="ij")
    verts = np.c_[X.ravel(), Y.ravel(), np.zeros(X.size)]
    a = (np.arange(len(xs) - 1)[:, None] * len(ys) + np.arange(len(ys) - 1)[None, :]).ravel()
    faces = np.concatenate([np.c_[a, a + len(ys), a + len(ys) + 1], np.c_[a, a + len(ys) + 1, a + 1]])
    w.add("ground", trimesh.Trimesh(verts, faces, process=False), kind="ground", closed=False,
          color=(75, 135, 62))
    w.add("road", trimesh.creation.box((650, 7, 0.02)), pose_from_xyz_euler(275, 0, 0.01),
          kind="road", color=(60, 60, 65))
    w.add("car", trimesh.creation.box((4.7, 1.8, 1.45)), pose_from_xyz_euler(0, 0, 0.725),
          kind="car", color=(30, 80, 200))
    rng = np.random.default_rng(0)
    for k in range(30):
        w.add(f"box{k}", trimesh.creation.box(rng.uniform(2, 10, 3)),
              pose_from_xyz_euler(rng.uniform(0, 300), rng.choice([-1, 1]) * rng.uniform(10, 60), 2,
                                  yaw=rng.uniform(0, 3)), kind="building", color=rng.integers(80, 220, 3))
    for k in range(24):
        w.add(f"cone{k}", trimesh.creation.cone(0.2, 0.7, sections=16),
              pose_from_xyz_euler(15 + 5 * (k // 2), (-1) ** k * 2.5, 0), kind="cone", color=(250, 120, 20))
    return w


def bench_world() -> tuple[World, str]:
    try:
        from ..scenario.scene import default_world
        return default_world(0), "default_world(0)"
    except ModuleNotFoundError as exc:
        if exc.name != "matfly_core.scenario.scene":
            raise
        return standin_world(), "stand-in world (matfly_core.scenario.scene missing)"


# ----------------------------------------------------------------- TinyRenderer
class TinyRenderer:
    """pybullet's TinyRenderer loaded with the world's meshes (world coordinates)."""

    def __init__(self, world: World) -> None:
        import pybullet as p
        self.p = p
        self.client = p.connect(p.DIRECT)
        self.body_object: dict[int, int] = {}     # pybullet body -> our object id
        for o in world.objects:
            if not o.visible:
                continue
            verts = world.world_vertices(o.name)
            faces = np.asarray(o.mesh.faces)
            for colour in np.unique(o.colors, axis=0):
                f = faces[(o.colors == colour).all(axis=1)]
                used, inverse = np.unique(f, return_inverse=True)
                shape = p.createVisualShape(p.GEOM_MESH, vertices=verts[used].tolist(),
                                            indices=inverse.reshape(-1).tolist(),
                                            rgbaColor=[*(colour / 255.0), 1.0],
                                            physicsClientId=self.client)
                body = p.createMultiBody(baseMass=0, baseVisualShapeIndex=shape,
                                         physicsClientId=self.client)
                self.body_object[body] = o.id

    @staticmethod
    def matrices(camera: Camera) -> tuple[list, list]:
        """OpenGL view and projection matrices (column-major lists) of our camera.

        OpenGL's camera looks down its -z with y up: our OpenCV axes with y and z flipped.
        """
        T = camera.pose.copy()
        T[:3, 1] *= -1.0
        T[:3, 2] *= -1.0
        view = np.linalg.inv(T)
        import pybullet as p
        proj = p.computeProjectionMatrixFOV(camera.fov_y_deg, camera.width / camera.height,
                                            camera.near, camera.far)
        return view.T.reshape(-1).tolist(), list(proj)

    def render(self, camera: Camera):
        view, proj = self.matrices(camera)
        return self.p.getCameraImage(camera.width, camera.height, view, proj,
                                     renderer=self.p.ER_TINY_RENDERER, physicsClientId=self.client)

    def object_ids(self, image) -> np.ndarray:
        """Our object id of every pixel of a getCameraImage result (-1: nothing)."""
        w, h, seg = image[0], image[1], np.reshape(np.asarray(image[4]), (image[1], image[0]))
        body = np.where(seg >= 0, seg & ((1 << 24) - 1), -1)
        lut = np.full(max(self.body_object, default=0) + 2, -1, dtype=np.int64)
        for b, oid in self.body_object.items():
            lut[b] = oid
        return np.where(body >= 0, lut[np.clip(body, 0, len(lut) - 1)], -1).reshape(h, w)

    def close(self) -> None:
        self.p.disconnect(physicsClientId=self.client)


def _best_fps(fn, frames: int, batches: int) -> float:
    """Best frames per CPU second over ``batches`` batches of ``frames`` calls."""
    best = 0.0
    for _ in range(batches):
        t0 = time.process_time()
        for _ in range(frames):
            fn()
        dt = time.process_time() - t0
        best = max(best, frames / max(dt, 1e-9))
    return best


#: the realistic set's look may cost at most this factor on the plain frame's time (the
#: dataset of the realistic variation renders within 1.3x of the randomised one's time)
LOOK_MAX_SLOWDOWN = 1.3


def realistic_look_row(world: World, renderer: Renderer, mount: CameraMount, rounds: int, quick: bool) -> Row:
    """The 400 x 300 frame with the realistic set's look (the car's cast and contact shadows,
    textured asphalt and grass, the under-car details) against the same frame plain, in
    alternating batches of one process (peer: the plain frame)."""
    from ..scenario.car_bodies import with_details
    from ..rendering.ground_look import GroundLook
    look_world = world.copy()
    if "car" in look_world:
        look_world.replace("car", with_details(look_world.mesh("car"), "sedan"), closed=True)
    look_world.ground_look = GroundLook(contact_shadow=0.6, asphalt_texture=0.1, grass_texture=0.15, texture_seed=1)
    camera = mount.place(Camera(400, 300), START_POSE)
    renderer.render(world, camera)
    renderer.render(look_world, camera)
    frames = 12 if quick else 40
    plain = look = 0.0
    for _ in range(rounds):
        plain = max(plain, _best_fps(lambda: renderer.render(world, camera), frames, 1))
        look = max(look, _best_fps(lambda: renderer.render(look_world, camera), frames, 1))
    ratio = look / plain
    return Row("render", "400x300 realistic look", "fps", look, "frames/s", peer="the same frame plain",
               peer_value=plain, ratio=ratio, target=f">= {1 / LOOK_MAX_SLOWDOWN:.2f}x (within {LOOK_MAX_SLOWDOWN:g}x its time)",
               ok=bool(ratio >= 1 / LOOK_MAX_SLOWDOWN),
               extra={"time_factor": round(plain / look, 3)})


def run(quick: bool = False) -> list[Row]:
    world, world_name = bench_world()
    renderer = Renderer()
    compiled = renderer.warm_up()
    numpy_path = Renderer(kernels="numpy")
    mount = CameraMount()
    rounds = 2 if quick else 6
    # first our frame rate with glibc's default malloc settings (reported as extra) ...
    default_malloc = {}
    for (W, H) in SIZES:
        camera = mount.place(Camera(W, H), START_POSE)
        renderer.render(world, camera)
        frames = max(3, int((12 if quick else 30) * 320 * 240 / (W * H)))
        default_malloc[(W, H)] = max(_best_fps(lambda: renderer.render(world, camera), frames, 1)
                                     for _ in range(max(2, rounds // 2)))
    # ... then with freed memory kept in the process, for both renderers
    malloc_tuned = tune_malloc()
    try:
        tiny = TinyRenderer(world)
    except ImportError:
        tiny = None
        print("[bench render] pybullet is not installed: TinyRenderer not measured, "
              "only our frame rates are reported (pip install pybullet)")
    rows: list[Row] = []
    common = {"world": world_name, "triangles": world.triangle_count,
              "clock": "process CPU time, best batch", "malloc_tuned": malloc_tuned}
    peak_traced = 0
    for (W, H) in SIZES:
        camera = mount.place(Camera(W, H), START_POSE)
        frame = renderer.render(world, camera)                  # warm the caches
        numpy_path.render(world, camera)
        ours_frames = max(3, int((12 if quick else 40) * 320 * 240 / (W * H)))
        ours = tr = plain_numpy = 0.0
        if tiny is not None:
            tiny.render(camera)
            tiny_frames = max(1, int((2 if quick else 6) * 320 * 240 / (W * H)))
        for _ in range(rounds):                                 # alternate, keep the best
            ours = max(ours, _best_fps(lambda: renderer.render(world, camera), ours_frames, 1))
            if compiled:
                plain_numpy = max(plain_numpy, _best_fps(lambda: numpy_path.render(world, camera), ours_frames, 1))
            if tiny is not None:
                tr = max(tr, _best_fps(lambda: tiny.render(camera), tiny_frames, 1))
        if compiled:
            rows.append(Row("render", f"{W}x{H} compiled loops / numpy path", "fps", ours, "frames/s",
                            peer="the numpy path (the same bits)", peer_value=plain_numpy, ratio=ours / plain_numpy,
                            extra={"ms_per_frame": round(1e3 / ours, 2), "numpy_ms_per_frame": round(1e3 / plain_numpy, 2)}))
        tracemalloc.start()
        renderer.render(world, camera)
        peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        peak_traced = max(peak_traced, peak)
        target = TARGETS.get((W, H))
        extra = dict(common, peak_traced_MB=round(peak / 2**20, 1),
                     fps_default_malloc=round(default_malloc[(W, H)], 1))
        if tiny is None:
            rows.append(Row("render", f"{W}x{H}", "fps", ours, "frames/s", extra=extra))
            continue
        ratio = ours / tr
        rows.append(Row("render", f"{W}x{H}", "fps", ours, "frames/s", peer="TinyRenderer",
                        peer_value=tr, ratio=ratio,
                        target=None if target is None else f">= {target:g}x TinyRenderer",
                        ok=None if target is None else bool(ratio >= target), extra=extra))

    # fairness check: the two images show the car in the same place
    if tiny is not None:
        camera = mount.place(Camera(640, 480), START_POSE)
        ours_ids = renderer.render(world, camera).ids
        tiny_ids = tiny.object_ids(tiny.render(camera))
        car = world.object_ids.get("car")
        a, b = ours_ids == car, tiny_ids == car
        iou = float((a & b).sum() / max(1, (a | b).sum()))
        same = float((ours_ids == tiny_ids).mean())
        rows.append(Row("render", "640x480 vs TinyRenderer", "car mask IoU", iou, "",
                        target=">= 0.8 (same image)", ok=bool(iou >= 0.8),
                        extra={"pixels_with_same_object": round(same, 3)}))
        tiny.close()
    rows.append(realistic_look_row(world, renderer, mount, rounds, quick))
    maxrss_kb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    rows.append(Row("render", "peak memory", "tracemalloc peak of one render (800x600)",
                    peak_traced / 2**20, "MB", extra={"process_maxrss_MB": round(maxrss_kb / 1024, 1)}))
    return rows


if __name__ == "__main__":  # pragma: no cover
    from . import format_table
    print(format_table(run(quick="--quick" in sys.argv)))
