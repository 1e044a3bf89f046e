"""Frame acquisition: the training images of the car detector, on disk.

Positives (paper, section "Frames acquisition", eq. 1). MAT-Fly's VR world has y up and
puts the drone on a hemisphere of radius r around the parked car:

    y = r cos(beta),   x = r sin(beta) sin(alpha),   z = r sin(beta) cos(alpha)

with alpha in [0, 2 pi] (101 steps of pi/50) and beta in [0, pi/2] (26 steps of pi/50).
Our world is Z up (X along the road, Y left). We map the paper's axes (x, y, z) to ours
(Y, Z, X) -- a cyclic permutation, so a proper rotation that keeps the handedness and the
sense in which alpha turns -- and the camera centre is

    eye = c + r (sin(beta) cos(alpha), sin(beta) sin(alpha), cos(beta))

where c is the centre of the car's bounding box (about 0.7 m above the ground) and the
camera looks at c (``Camera.look_at``). beta = 0 is straight above the car, beta = pi/2
the horizon ring at the car's mid height; alpha = 0 is in front of the car (it faces +X),
alpha = pi/2 on its left. Image "up" is the direction of decreasing beta (towards the
zenith); at the pole it is the limit of that direction, so the 101 frames of beta = 0 turn
with alpha like a yawing drone instead of being 101 copies. The frames are numbered like
the drone's spiral: ``index = i_beta * alpha_steps + i_alpha``.

Negatives: ``negatives_ratio`` per positive, the same world, from camera poses drawn with
the seed over the scene (heights 2-30 m, 5-40 m from what the camera looks at: road,
cones, clutter or sky), with no car pixel: a pose whose view cone may hold the car's
bounding sphere is redrawn before rendering, and a rendered frame whose id image holds a
car id is redrawn too.

Three variations (``AcquireParams.variation``):

- ``"randomized"`` (the default): every frame, positive or negative, is rendered in its
  own seeded draw of :mod:`matfly_core.training.randomize`: the car's paint (at the market shares
  of new cars) and body (sedan, hatchback, estate, SUV, pick-up), the sun and the ambient
  light, the clutter layout, and the camera's effects (noise, blur, vignetting, exposure,
  gamma, JPEG). The hemisphere is centred on each frame's car; negatives hide the car (so
  they may look at the empty road where the car parks). Labels stay exact (the
  renderer's ids, taken before the effects), and each frame's draw is written beside it
  (the condition columns of ``labels_truth.csv`` and ``negatives.csv``).
- ``"paper"``: the paper's set, one blue sedan in the default world of ``seed``, clean
  frames.
- ``"realistic"``: the randomised set with the ground's look of a photograph on top
  (:data:`matfly_core.training.randomize.REALISTIC`: the car's cast and contact shadows, textured
  asphalt and grass; :mod:`matfly_core.rendering.ground_look`).
- ``"textured"``: the randomised set with textured asphalt and grass only, from flat on
  (:data:`matfly_core.training.randomize.TEXTURED`).

On disk (:func:`acquire`), a folder a person can browse::

    positives/000000.png ...   negatives/000000.png ...
    labels_truth.csv           path, index, alpha, beta, x, y, w, h, cx, cy, visible_fraction, pixels,
                               and the frame's conditions (body, paint, color_r/g/b, sun, ambient,
                               clutter_seed, noise_sigma, blur_sigma, vignetting, exposure, gamma,
                               jpeg_quality)
    positives.info             OpenCV style: "positives/000000.png 1 x y w h"
    negatives.txt              one negative path a line
    negatives.csv              path, index, group and the frame's conditions
    meta.json                  parameters, camera, car, poses, seed, versions, fingerprint

It is written into ``DIR/.partial-<hash>/`` and moved into place at the end;
``meta.json`` arrives last and marks the dataset complete. An interrupted run with the same
parameters resumes from the chunks already written (their PNG hashes are verified); a
folder holding a different dataset is refused unless ``force``. Frames are rendered by a
process pool (fork, or spawn inside a Jupyter kernel); every frame depends only on its
index and the seed, so the bytes do not depend on the number of workers.
"""
from __future__ import annotations

import argparse
import csv
import hashlib
import io
import json
import os
import shutil
import time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Callable

import cv2
import numpy as np

from ..rendering.camera import Camera
from ..common.io import atomic_write_bytes, atomic_write_text, check_output_dir, write_marker
from .randomize import CONDITION_COLUMNS, PAINT_SOURCE, REALISTIC, TEXTURED, ConditionedWorlds, RandomizeParams, \
    draw_conditions, paper_conditions
from ..common.workers import worker_pool

__all__ = [
    "AcquireParams", "hemisphere_grid", "hemisphere_eyes", "car_sphere", "positive_camera",
    "positive_cameras", "negative_camera", "frustum_may_contain_sphere", "acquire",
    "load_meta", "read_truth", "DATASET_FORMAT", "VARIATIONS", "frame_conditions",
]

DATASET_FORMAT = "matfly-dataset/2"
#: the training sets :func:`acquire` can render (see the module docstring)
VARIATIONS = ("randomized", "paper", "realistic", "textured")
#: the variations whose randomised draw is not the defaults': variation -> its draw
VARIATION_DRAWS = {"realistic": REALISTIC, "textured": TEXTURED}
CHUNK = 32                     # frames per chunk of work (and per resume record)
#: PNG settings: zlib level 1 with the "sub" filter (a noisy randomised frame: 3.8 ms and 129 KB,
#: against 5.5 ms and 141 KB with level 3 unfiltered; lossless either way)
PNG_PARAMS = [cv2.IMWRITE_PNG_COMPRESSION, 1, cv2.IMWRITE_PNG_FILTER, cv2.IMWRITE_PNG_FILTER_SUB]
_DATASET_ITEMS = ("positives", "negatives", "labels_truth.csv", "positives.info", "negatives.txt",
                  "negatives.csv", "meta.json")
_LABEL_ITEMS = ("labels_auto.csv", "labels_auto_bth.csv", "labels_auto_otsu.csv",
                "labels_auto_fixed.csv", "scores.json")


# ============================================================================ parameters
@dataclass(frozen=True)
class AcquireParams:
    """What to acquire.

    radius: hemisphere radius r, metres (paper: 15).
    alpha_steps: samples of alpha over [0, 2 pi], both ends included (paper: 101).
    beta_steps: samples of beta over [0, pi/2], both ends included (paper: 26).
    negatives_ratio: negatives per positive (paper: 4, the 1:4 ratio).
    width, height: image size, pixels (default 400 x 300; the paper's camera is 800 x 600).
    fov_deg: field of view across the shorter side, degrees (45, the VRML default).
    seed: seed of the world's clutter and of the negative poses.
    min_camera_height: lowest camera centre above the ground, metres (the hemisphere is
        centred on the car's mid height, so the default radius never reaches it).
    neg_height: range of negative camera heights above the ground, metres.
    neg_distance: range of horizontal distances from a negative camera to what it looks at, m.
    car_name: name of the car object in the world.
    variation: "randomized" (each frame its own draw of paint, body, light, clutter and
        camera effects: :attr:`randomize`), "paper" (one blue sedan, clean frames) or
        "realistic" (randomised, with :data:`~matfly_core.training.randomize.REALISTIC` as
        ``randomize`` when that is left at its defaults) or "textured" (likewise with
        :data:`~matfly_core.training.randomize.TEXTURED`).
    randomize: the ranges of the randomised draws (:class:`matfly_core.training.randomize.RandomizeParams`).
    """

    radius: float = 15.0
    alpha_steps: int = 101
    beta_steps: int = 26
    negatives_ratio: int = 4
    width: int = 400
    height: int = 300
    fov_deg: float = 45.0
    seed: int = 0
    min_camera_height: float = 0.5
    neg_height: tuple[float, float] = (2.0, 30.0)
    neg_distance: tuple[float, float] = (5.0, 40.0)
    car_name: str = "car"
    variation: str = "randomized"
    randomize: RandomizeParams = RandomizeParams()

    def __post_init__(self) -> None:
        if self.variation not in VARIATIONS:
            raise ValueError(f"variation must be one of {', '.join(VARIATIONS)}, got {self.variation!r}")
        if not isinstance(self.randomize, RandomizeParams):
            raise ValueError(f"randomize must be a RandomizeParams, got {type(self.randomize).__name__}")
        if self.variation in VARIATION_DRAWS and self.randomize == RandomizeParams():
            object.__setattr__(self, "randomize", VARIATION_DRAWS[self.variation])
        if not (isinstance(self.radius, (int, float)) and np.isfinite(self.radius) and self.radius > 0):
            raise ValueError(f"radius must be a positive distance in metres, got {self.radius!r}")
        for name in ("alpha_steps", "beta_steps"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < 1:
                raise ValueError(f"{name} must be a whole number of samples >= 1, got {v!r}")
        r = self.negatives_ratio
        if isinstance(r, bool) or not isinstance(r, (int, np.integer)) or r < 0:
            raise ValueError(f"negatives_ratio must be a whole number >= 0, got {r!r}")
        if isinstance(self.seed, bool) or not isinstance(self.seed, (int, np.integer)) or self.seed < 0:
            raise ValueError(f"seed must be a non-negative integer, got {self.seed!r}")
        for name in ("neg_height", "neg_distance"):
            lo, hi = getattr(self, name)
            if not (np.isfinite(lo) and np.isfinite(hi) and 0 < lo <= hi):
                raise ValueError(f"{name} must be a range 0 < low <= high (m), got {(lo, hi)!r}")
            object.__setattr__(self, name, (float(lo), float(hi)))
        if not (np.isfinite(self.min_camera_height) and self.min_camera_height >= 0):
            raise ValueError(f"min_camera_height must be >= 0 m, got {self.min_camera_height!r}")
        self.camera()  # validates width, height, fov

    @property
    def n_positives(self) -> int:
        return int(self.alpha_steps) * int(self.beta_steps)

    @property
    def n_negatives(self) -> int:
        return self.n_positives * int(self.negatives_ratio)

    def camera(self) -> Camera:
        """The camera (pose unset)."""
        return Camera(width=self.width, height=self.height, fov_deg=self.fov_deg)


# ============================================================================ positives
def hemisphere_grid(alpha_steps: int = 101, beta_steps: int = 26) -> tuple[np.ndarray, np.ndarray]:
    """``(alpha, beta)`` (N,) radians for every positive, in acquisition order
    (``index = i_beta * alpha_steps + i_alpha``: beta from the zenith down to the horizon,
    alpha once around at each beta, as the drone's spiral)."""
    if alpha_steps < 1 or beta_steps < 1:
        raise ValueError(f"alpha_steps and beta_steps must be >= 1, got {alpha_steps}, {beta_steps}")
    a = np.linspace(0.0, 2.0 * np.pi, int(alpha_steps)) if alpha_steps > 1 else np.zeros(1)
    b = np.linspace(0.0, np.pi / 2.0, int(beta_steps)) if beta_steps > 1 else np.zeros(1)
    bb, aa = np.meshgrid(b, a, indexing="ij")
    return aa.ravel(), bb.ravel()


def hemisphere_eyes(alpha: np.ndarray, beta: np.ndarray, radius: float,
                    centre=(0.0, 0.0, 0.0)) -> np.ndarray:
    """Camera centres (N, 3), world frame: ``centre + r (sin b cos a, sin b sin a, cos b)``.

    This is paper eq. (1) with the paper's (x, y, z) (y up) read as our (Y, Z, X) (Z up).
    """
    a, b = np.asarray(alpha, dtype=float), np.asarray(beta, dtype=float)
    d = np.stack([np.sin(b) * np.cos(a), np.sin(b) * np.sin(a), np.cos(b)], axis=-1)
    return np.asarray(centre, dtype=float) + float(radius) * d


def paper_eq1(alpha, beta, radius: float) -> np.ndarray:
    """Paper eq. (1) as printed, in MAT-Fly's VR axes (x, y, z), y up: (N, 3)."""
    a, b = np.asarray(alpha, dtype=float), np.asarray(beta, dtype=float)
    return radius * np.stack([np.sin(b) * np.sin(a), np.cos(b), np.sin(b) * np.cos(a)], axis=-1)


def _image_up(alpha: float, beta: float) -> np.ndarray:
    """Tangent of the meridian towards the zenith (the direction of decreasing beta)."""
    return np.array([-np.cos(beta) * np.cos(alpha), -np.cos(beta) * np.sin(alpha), np.sin(beta)])


def car_sphere(world, car_name: str = "car") -> tuple[np.ndarray, float]:
    """``(centre, radius)``: centre of the car's axis-aligned bounding box (world, m) and the
    largest distance of a car vertex from it (its bounding sphere)."""
    v = world.world_vertices(car_name)
    c = 0.5 * (v.min(axis=0) + v.max(axis=0))
    return c, float(np.linalg.norm(v - c, axis=1).max())


def positive_camera(camera: Camera, alpha: float, beta: float, radius: float, centre,
                    min_height: float = 0.5) -> Camera:
    """``camera`` on the hemisphere at (alpha, beta), aimed at ``centre``."""
    centre = np.asarray(centre, dtype=float)
    eye = hemisphere_eyes(alpha, beta, radius, centre)
    eye[2] = max(eye[2], min_height)
    return camera.look_at(eye, centre, up=_image_up(alpha, beta))


def _check_radius(params: AcquireParams, worlds: "ConditionedWorlds") -> None:
    """ValueError when the hemisphere's radius puts the camera inside one of the bodies drawn."""
    near = params.camera().near
    for body in params.randomize.bodies:
        v = np.asarray(worlds.car_mesh(body, (128, 128, 128)).vertices)
        c = 0.5 * (v.min(axis=0) + v.max(axis=0))
        rad = float(np.linalg.norm(v - c, axis=1).max())
        if params.radius <= rad + near:
            raise ValueError(f"radius {params.radius!r} m puts the camera inside the {body} (its bounding radius "
                             f"is {rad:.2f} m); use a radius above {rad + near:.2f} m")


def positive_cameras(world, params: AcquireParams = AcquireParams()) -> list[Camera]:
    """Every positive camera of ``params`` around the car of ``world``.

    Raises ValueError when the radius puts the camera inside the car's bounding sphere.
    """
    centre, rad = car_sphere(world, params.car_name)
    cam = params.camera()
    if params.radius <= rad + cam.near:
        raise ValueError(f"radius {params.radius!r} m puts the camera inside the car "
                         f"(its bounding radius is {rad:.2f} m); use a radius above {rad + cam.near:.2f} m")
    alphas, betas = hemisphere_grid(params.alpha_steps, params.beta_steps)
    return [positive_camera(cam, a, b, params.radius, centre, params.min_camera_height)
            for a, b in zip(alphas, betas)]


# ============================================================================ negatives
def frustum_may_contain_sphere(camera: Camera, centre, radius: float) -> bool:
    """Conservative test: False only when the sphere is certainly outside the view cone
    (behind the near plane or outside one of the four side planes)."""
    p = camera.to_camera(np.asarray(centre, dtype=float).reshape(1, 3))[0]
    if p[2] < camera.near - radius:
        return False
    f = camera.focal_px
    xl, yl = 0.5 * camera.width / f, 0.5 * camera.height / f
    for n in ((-1.0, 0.0, xl), (1.0, 0.0, xl), (0.0, -1.0, yl), (0.0, 1.0, yl)):
        n = np.asarray(n) / np.linalg.norm(n)
        if float(n @ p) < -radius:
            return False
    return True


def _scene_targets(world, car_name: str) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Surfaces a negative camera may look at, by group (road, cone, clutter): the group's
    triangles (T, 3, 3) in world coordinates and their cumulative area (T,) for sampling
    points uniformly over the surface."""
    groups: dict[str, list[np.ndarray]] = {"road": [], "cone": [], "clutter": []}
    for o in world.objects:
        if o.name == car_name or o.kind == "car" or not o.visible:
            continue
        kind = o.kind.lower()
        if kind in ("ground", "sky", "terrain"):
            continue
        tri = np.asarray(world.mesh(o.name).triangles, dtype=float)
        if kind.startswith("road") or kind in ("lane", "marking", "line"):
            groups["road"].append(tri)
        elif kind.startswith("cone"):
            groups["cone"].append(tri)
        else:
            groups["clutter"].append(tri)
    out = {}
    for g, tris in groups.items():
        if tris:
            tri = np.concatenate(tris)
            area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
            out[g] = (tri, np.cumsum(area))
    return out


class _NegativeSampler:
    """Draws negative cameras; the k-th negative's draws depend only on (seed, k)."""

    WEIGHTS = {"road": 0.3, "cone": 0.2, "clutter": 0.3, "sky": 0.2}

    def __init__(self, world, params: AcquireParams):
        self.params = params
        self.camera = params.camera()
        self.car_centre, self.car_radius = car_sphere(world, params.car_name)
        self.car_ids = {o.id for o in world.objects if o.name == params.car_name or o.kind == "car"}
        self.targets = _scene_targets(world, params.car_name)
        if self.targets:
            allp = np.concatenate([tri.reshape(-1, 3) for tri, _ in self.targets.values()])
            self.lo, self.hi = allp[:, :2].min(axis=0), allp[:, :2].max(axis=0)
        else:
            self.lo, self.hi = np.array([-50.0, -50.0]), np.array([50.0, 50.0])
        self.groups = [g for g in self.WEIGHTS if g == "sky" or g in self.targets]
        w = np.array([self.WEIGHTS[g] for g in self.groups])
        self.p = w / w.sum()

    def draw(self, rng: np.random.Generator) -> tuple[Camera, str]:
        """One candidate camera (not yet checked against the car)."""
        pr = self.params
        group = self.groups[int(rng.choice(len(self.groups), p=self.p))]
        z = rng.uniform(*pr.neg_height)
        if group == "sky":
            xy = rng.uniform(self.lo, self.hi)
            az, el = rng.uniform(0, 2 * np.pi), rng.uniform(np.radians(2), np.radians(30))
            eye = np.array([xy[0], xy[1], z])
            target = eye + np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
        else:
            tri, cum = self.targets[group]
            t = tri[min(int(np.searchsorted(cum, rng.uniform(0.0, cum[-1]))), len(tri) - 1)]
            u, v = rng.uniform(size=2)
            if u + v > 1.0:                      # uniform point in the triangle
                u, v = 1.0 - u, 1.0 - v
            target = t[0] + u * (t[1] - t[0]) + v * (t[2] - t[0])
            target[2] = max(target[2], 0.0)
            d, az = rng.uniform(*pr.neg_distance), rng.uniform(0, 2 * np.pi)
            eye = np.array([target[0] + d * np.cos(az), target[1] + d * np.sin(az), z])
        return self.camera.look_at(eye, target), group


def negative_camera(sampler: _NegativeSampler, seed: int, k: int, attempt: int = 0,
                    avoid_car: bool = True) -> tuple[Camera, str, int]:
    """The k-th negative's first candidate, from draw ``attempt`` on, whose view cone cannot
    hold the car (any candidate when ``avoid_car`` is False: the car is hidden):
    ``(camera, group, attempt)``."""
    rng = np.random.default_rng([int(seed), 7919, int(k)])
    n = 0
    while True:
        cam, group = sampler.draw(rng)
        if n >= attempt and (not avoid_car or
                             not frustum_may_contain_sphere(cam, sampler.car_centre, sampler.car_radius)):
            return cam, group, n
        n += 1
        if n > attempt + 10000:
            raise RuntimeError(f"could not draw a car-free negative camera for frame {k}")


# ============================================================================ hashing
def world_hash(world) -> str:
    """sha256 of every object's name, kind, visibility, pose, vertices, faces and colours."""
    h = hashlib.sha256()
    for o in world.objects:
        h.update(f"{o.name}|{o.id}|{o.kind}|{o.visible}|{o.closed}".encode())
        for a in (np.asarray(o.pose, dtype=np.float64), np.asarray(o.mesh.vertices, dtype=np.float64),
                  np.asarray(o.mesh.faces, dtype=np.int64), np.asarray(o.colors, dtype=np.uint8)):
            h.update(np.ascontiguousarray(a).tobytes())
    sky = world.sky
    h.update(repr((sky.horizon, sky.zenith, sky.sun_direction, sky.ambient)).encode())
    return h.hexdigest()


def _versions() -> dict:
    from .. import __version__
    return {"matfly_core": __version__, "numpy": np.__version__, "opencv": cv2.__version__,
            "format": DATASET_FORMAT}


def _code_sha(renderer) -> str:
    """sha256 of the sources that make a frame: this module, the randomised draws, the car
    bodies, the camera effects, and the renderer's module."""
    import sys
    h = hashlib.sha256(Path(__file__).read_bytes())
    from . import randomize
    from ..rendering import effects, ground_look
    from ..scenario import car_bodies
    for module in (randomize, car_bodies, effects, ground_look):
        h.update(Path(module.__file__).read_bytes())
    mod = sys.modules.get(getattr(renderer, "__module__", ""), None)
    f = getattr(mod, "__file__", None)
    if f and Path(f).is_file():
        h.update(Path(f).read_bytes())
    return h.hexdigest()


def _fingerprint(params: AcquireParams, whash: str, renderer_name: str) -> str:
    doc = {"params": asdict(params), "world": whash, "versions": _versions(), "renderer": renderer_name}
    return hashlib.sha256(json.dumps(doc, sort_keys=True).encode()).hexdigest()


# ============================================================================ workers
_STATE: dict = {}   # set in the parent before the pool forks; read by the workers


def _init_worker(state: dict) -> None:
    """Pool initializer for spawned workers (:func:`.workers.worker_pool`): the parent's state."""
    _STATE.clear()
    _STATE.update(state)


def _png_bytes(rgb: np.ndarray) -> bytes:
    ok, buf = cv2.imencode(".png", cv2.cvtColor(np.ascontiguousarray(rgb), cv2.COLOR_RGB2BGR), PNG_PARAMS)
    if not ok:
        raise RuntimeError("PNG encoding failed")
    return buf.tobytes()


def _write_png(path: Path, data: bytes) -> str:
    atomic_write_bytes(path, data)
    return hashlib.sha256(data).hexdigest()


def frame_conditions(params: AcquireParams, kind: str, k: int):
    """The :class:`~matfly_core.training.randomize.Conditions` of frame ``k`` of kind "pos" or "neg":
    a seeded draw for the randomised set (a function of (seed, kind, k) only), the paper's
    fixed conditions otherwise."""
    if params.variation == "paper":
        return paper_conditions(params.seed)
    rng = np.random.default_rng([int(params.seed), 104729, 0 if kind == "pos" else 1, int(k)])
    return draw_conditions(rng, params.randomize, params.seed)


def _sampler(layout: int) -> "_NegativeSampler":
    """The negative sampler of a clutter layout (built on first use, per process)."""
    st = _STATE
    s = st["samplers"].get(layout)
    if s is None:
        s = st["samplers"][layout] = _NegativeSampler(st["worlds"].layout(layout), st["params"])
    return s


def _render_chunk(chunk: tuple[str, int, int]) -> dict:
    """Render frames [start, stop) of kind "pos" or "neg" into the partial folder and write
    the chunk's record (atomically, after its PNGs); returns the record."""
    kind, start, stop = chunk
    st = _STATE
    params: AcquireParams = st["params"]
    render, part, car = st["render"], st["partial"], params.car_name
    paper = params.variation == "paper"
    frames = []
    for k in range(start, stop):
        cond = frame_conditions(params, kind, k)
        if paper:
            world = st["world"]
        else:
            world = st["worlds"].world(cond)
            world.set_visible(car, kind == "pos")
        if kind == "pos":
            if paper:
                cam = st["pos_cameras"][k]
            else:
                centre, _ = car_sphere(world, car)
                cam = positive_camera(st["camera"], st["alphas"][k], st["betas"][k], params.radius, centre,
                                      params.min_camera_height)
            fr = render(world, cam)
            car_id = int(world.object_ids[car])
            box = fr.bbox(car_id)
            rec = dict(index=k, path=f"positives/{k:06d}.png",
                       box=None if box is None else [int(v) for v in box],
                       visible_fraction=float(fr.visible_fraction(car_id)),
                       pixels=int(np.count_nonzero(fr.ids == car_id)))
        else:
            sampler = st["sampler"] if paper else _sampler(cond.clutter_seed)
            attempt = 0
            while True:
                cam, group, attempt = negative_camera(sampler, params.seed, k, attempt, avoid_car=paper)
                fr = render(world, cam)
                if not np.isin(fr.ids, list(sampler.car_ids)).any():
                    break
                attempt += 1   # a car pixel after all: redraw
            rec = dict(index=k, path=f"negatives/{k:06d}.png", group=group, attempt=int(attempt))
        rec["pose"] = [float(v) for v in cam.pose.ravel()]
        rec["conditions"] = cond.row()
        rgb = cond.effects.apply(fr.rgb) if cond.effects.active else fr.rgb
        data = _png_bytes(rgb)
        rec["sha256"] = _write_png(part / rec["path"], data)
        rec["bytes"] = len(data)
        frames.append(rec)
    record = {"kind": kind, "start": start, "stop": stop, "frames": frames}
    atomic_write_text(part / "chunks" / f"{kind}-{start:06d}.json", json.dumps(record))
    return record


def _verified(part: Path, chunk: tuple[str, int, int]) -> dict | None:
    """The chunk's record when it and all its PNGs are present and intact, else None."""
    kind, start, stop = chunk
    f = part / "chunks" / f"{kind}-{start:06d}.json"
    if not f.is_file():
        return None
    try:
        rec = json.loads(f.read_text())
        if rec.get("stop") != stop or len(rec["frames"]) != stop - start:
            return None
        for fr in rec["frames"]:
            p = part / fr["path"]
            if not p.is_file() or p.stat().st_size != fr["bytes"]:
                return None
            if hashlib.sha256(p.read_bytes()).hexdigest() != fr["sha256"]:
                return None
        return rec
    except (ValueError, KeyError, OSError):
        return None


# ============================================================================ output files
def _truth_csv(params: AcquireParams, recs: list[dict]) -> str:
    alphas, betas = hemisphere_grid(params.alpha_steps, params.beta_steps)
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["path", "index", "alpha", "beta", "x", "y", "w", "h", "cx", "cy", "visible_fraction",
                "pixels", *CONDITION_COLUMNS])
    for r in recs:
        k = r["index"]
        if r["box"] is None:
            box = ["", "", "", "", "", ""]
        else:
            x, y, bw, bh = r["box"]
            box = [x, y, bw, bh, f"{x + bw / 2:.1f}", f"{y + bh / 2:.1f}"]
        w.writerow([r["path"], k, f"{alphas[k]:.6f}", f"{betas[k]:.6f}", *box,
                    f"{r['visible_fraction']:.4f}", r["pixels"], *(r["conditions"][c] for c in CONDITION_COLUMNS)])
    return buf.getvalue()


def _negatives_csv(recs: list[dict]) -> str:
    """path, index, group and the frame's conditions (the car is hidden: body and paint
    name the car that stayed out of view)."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["path", "index", "group", *CONDITION_COLUMNS])
    for r in recs:
        w.writerow([r["path"], r["index"], r["group"], *(r["conditions"][c] for c in CONDITION_COLUMNS)])
    return buf.getvalue()


def _info_txt(recs: list[dict]) -> str:
    return "".join(f"{r['path']} 1 {r['box'][0]} {r['box'][1]} {r['box'][2]} {r['box'][3]}\n"
                   for r in recs if r["box"] is not None)


def _meta(params, fingerprint, whash, renderer_name, world, pos_recs, neg_recs) -> dict:
    cam = params.camera()
    centre, rad = car_sphere(world, params.car_name)
    alphas, betas = hemisphere_grid(params.alpha_steps, params.beta_steps)
    groups: dict[str, int] = {}
    for r in neg_recs:
        groups[r["group"]] = groups.get(r["group"], 0) + 1
    return {
        "format": DATASET_FORMAT,
        "fingerprint": fingerprint,
        "params": asdict(params),
        "versions": _versions(),
        "renderer": renderer_name,
        "world_sha256": whash,
        "camera": {"width": cam.width, "height": cam.height, "fov_deg": cam.fov_deg,
                   "K": cam.K.tolist(), "axes": "OpenCV (x right, y down, z forward)",
                   "pose": "world from camera, 4x4 row-major"},
        "car": ({"name": params.car_name, "id": int(world.object_ids[params.car_name]),
                 "centre": [float(v) for v in centre], "bounding_radius": rad} if params.variation == "paper" else
                {"name": params.car_name, "id": int(world.object_ids[params.car_name]),
                 "bodies": list(params.randomize.bodies),
                 "centre": "each frame's car: the hemisphere is centred on its bounding box"}),
        "hemisphere": "eye = car centre + r (sin b cos a, sin b sin a, cos b), world Z up; "
                      "paper eq. (1) with its (x, y, z) read as our (Y, Z, X)",
        "variation": params.variation,
        "conditions": ("paper: the blue sedan in the default world of the seed, clean frames"
                       if params.variation == "paper" else
                       "randomized: each frame's draw (matfly_core.training.randomize) in the condition columns of "
                       "labels_truth.csv and negatives.csv; paints at the shares of " + PAINT_SOURCE),
        "counts": {"positives": len(pos_recs), "negatives": len(neg_recs),
                   "positives_without_car_pixels": sum(r["box"] is None for r in pos_recs),
                   "negative_groups": groups,
                   "negative_redraws": int(sum(r["attempt"] for r in neg_recs))},
        "poses": {
            "positives": [{"alpha": float(alphas[r["index"]]), "beta": float(betas[r["index"]]),
                           "pose": [round(float(v), 9) for v in r["pose"]]}
                          for r in pos_recs],
            "negatives": [{"group": r["group"], "pose": [round(v, 9) for v in r["pose"]]}
                          for r in neg_recs],
        },
    }


def load_meta(root: str | Path) -> dict:
    """``meta.json`` of a complete dataset (ValueError if the folder holds none)."""
    f = Path(root) / "meta.json"
    if not f.is_file():
        raise ValueError(f"{str(root)!r} holds no complete dataset (no meta.json)")
    return json.loads(f.read_text())


def read_truth(root: str | Path) -> list[dict]:
    """Rows of ``labels_truth.csv`` with "box" as (x, y, w, h) or None."""
    from .labelling import read_boxes_csv
    return read_boxes_csv(Path(root) / "labels_truth.csv")


# ============================================================================ acquire
def _progress(total: int, desc: str, enabled: bool, initial: int = 0):
    from tqdm.auto import tqdm
    return tqdm(total=total, initial=initial, desc=desc, unit="frame", disable=not enabled,
                smoothing=0.1)


def _clean_partials(out: Path, keep: str) -> None:
    for p in out.glob(".partial-*"):
        if p.name != keep and p.is_dir() and (p / "PARTIAL").is_file():
            shutil.rmtree(p)


def _finalise(out: Path, part: Path) -> None:
    """Move the finished dataset from ``part`` into ``out``; meta.json last."""
    for name in _DATASET_ITEMS + _LABEL_ITEMS:   # the old dataset's files (force) and its labels
        p = out / name
        if p.is_dir():
            shutil.rmtree(p)
        elif p.exists():
            p.unlink()
    for name in _DATASET_ITEMS:
        if name != "meta.json":
            os.replace(part / name, out / name)
    os.replace(part / "meta.json", out / "meta.json")
    shutil.rmtree(part)


def _is_dataset(folder: Path) -> bool:
    """A dataset (or the resumable start of one) made before folders got their marker."""
    return (folder / "meta.json").is_file() or any(p.is_dir() and (p / "PARTIAL").is_file()
                                                    for p in folder.glob(".partial-*"))


def check_dataset_folder(out: str | Path, force: bool = False) -> Path:
    """``out`` as a Path if ``acquire`` may write a dataset there: new, empty, or a dataset
    (:func:`.io.check_output_dir`; ``force``: a folder of other files too, which stay)."""
    return check_output_dir(out, "acquire", force=force, what="dataset folder", adopt=_is_dataset,
                            force_option="--force to write the dataset beside them")


def acquire(out: str | Path, params: AcquireParams = AcquireParams(), workers: int | None = None,
            force: bool = False, progress: bool = True,
            world_factory: Callable[[int], object] | None = None,
            renderer: Callable | None = None) -> dict:
    """Render the dataset of ``params`` into folder ``out`` and return its meta.

    workers: processes (default: every core); 1 renders in this process.
    force: replace a different dataset already in ``out`` (it stays intact until the new one
        is complete).
    world_factory(seed) -> World (default :func:`matfly_core.scenario.scene.default_world`) and
    renderer(world, camera) -> Frame (default :func:`matfly_core.rendering.render.render`) can be
    swapped (tests, other scenes). Returns the meta dict (also in ``out/meta.json``).
    """
    from ..common.limits import check_dataset_fits, check_frames_fit
    out = check_dataset_folder(out, force)
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int) or workers < 1):
        raise ValueError(f"workers must be a whole number >= 1, got {workers!r}")
    n_procs = int(workers if workers is not None else (os.cpu_count() or 1))
    check_frames_fit(params.width, params.height, processes=n_procs)
    check_dataset_fits(out, params.n_positives + params.n_negatives, params.width, params.height)
    if world_factory is None:
        from ..scenario.scene import default_world as world_factory
    if renderer is None:
        from ..rendering.render import render as renderer
    renderer_name = f"{getattr(renderer, '__module__', '?')}.{getattr(renderer, '__qualname__', '?')}"
    worlds = layouts = None
    if params.variation == "paper":
        world = world_factory(params.seed)
        if params.car_name not in world:
            raise ValueError(f"the world has no object named {params.car_name!r}")
        pos_cams = positive_cameras(world, params)     # checks the radius
        whash = world_hash(world)
    else:
        worlds = ConditionedWorlds(world_factory, params.car_name)
        layouts = [int(params.seed) * 1000 + j for j in range(params.randomize.clutter_layouts)]
        world = worlds.layout(layouts[0])
        _check_radius(params, worlds)
        pos_cams = None
        h = hashlib.sha256()
        for seed in layouts:                            # every layout, built once here (forked workers share them)
            h.update(world_hash(worlds.layout(seed)).encode())
        whash = h.hexdigest()
    fp = _fingerprint(params, whash, renderer_name)

    meta_file = out / "meta.json"
    if meta_file.is_file():
        try:
            old = json.loads(meta_file.read_text())
        except ValueError:
            old = {}
        if old.get("fingerprint") == fp:
            return old                             # already complete: nothing to do
        if not force:
            raise ValueError(f"{str(out)!r} already holds a different dataset (fingerprint "
                             f"{str(old.get('fingerprint'))[:12]}, this one {fp[:12]}); "
                             f"choose another folder or pass --force to replace it")
    elif any((out / n).exists() for n in _DATASET_ITEMS) and not force:
        raise ValueError(f"{str(out)!r} holds dataset files but no meta.json (not made by acquire, or "
                         f"damaged); choose another folder or pass --force to replace them")

    # the partial folder is named by the fingerprint *and* the code that renders, so a run
    # resumed after the library changed restarts instead of mixing old and new frames
    part = out / f".partial-{hashlib.sha256((fp + _code_sha(renderer)).encode()).hexdigest()[:16]}"
    out.mkdir(parents=True, exist_ok=True)
    write_marker(out, "acquire")
    _clean_partials(out, keep=part.name)
    for sub in ("positives", "negatives", "chunks"):
        (part / sub).mkdir(parents=True, exist_ok=True)
    atomic_write_text(part / "PARTIAL", fp + "\n")

    tasks = [("pos", s, min(s + CHUNK, params.n_positives)) for s in range(0, params.n_positives, CHUNK)]
    tasks += [("neg", s, min(s + CHUNK, params.n_negatives)) for s in range(0, params.n_negatives, CHUNK)]
    records: dict[tuple[str, int], dict] = {}
    todo = []
    for t in tasks:
        rec = _verified(part, t)
        if rec is None:
            todo.append(t)
        else:
            records[(t[0], t[1])] = rec
    total = params.n_positives + params.n_negatives
    done = sum(t[2] - t[1] for t in tasks if (t[0], t[1]) in records)

    _STATE.clear()
    alphas, betas = hemisphere_grid(params.alpha_steps, params.beta_steps)
    _STATE.update(params=params, world=world, render=renderer, partial=part, pos_cameras=pos_cams,
                  worlds=worlds, samplers={}, camera=params.camera(), alphas=alphas, betas=betas)
    if params.variation == "paper":
        _STATE["sampler"] = _NegativeSampler(world, params)
    else:
        for seed in layouts:
            _sampler(seed)
    n_workers = min(n_procs, max(1, len(todo)))
    bar = _progress(total, "acquire", progress, initial=done)
    try:
        if n_workers == 1 or not todo:
            for t in todo:
                rec = _render_chunk(t)
                records[(t[0], t[1])] = rec
                bar.update(t[2] - t[1])
        else:
            with worker_pool(n_workers, _init_worker, _STATE) as pool:
                for rec in pool.imap_unordered(_render_chunk, todo, chunksize=1):
                    records[(rec["kind"], rec["start"])] = rec
                    bar.update(rec["stop"] - rec["start"])
    finally:
        bar.close()
        _STATE.clear()

    pos = [fr for t in tasks if t[0] == "pos" for fr in records[(t[0], t[1])]["frames"]]
    neg = [fr for t in tasks if t[0] == "neg" for fr in records[(t[0], t[1])]["frames"]]
    atomic_write_text(part / "labels_truth.csv", _truth_csv(params, pos))
    atomic_write_text(part / "positives.info", _info_txt(pos))
    atomic_write_text(part / "negatives.txt", "".join(f"{r['path']}\n" for r in neg))
    atomic_write_text(part / "negatives.csv", _negatives_csv(neg))
    meta = _meta(params, fp, whash, renderer_name, world, pos, neg)
    atomic_write_text(part / "meta.json", json.dumps(meta, indent=1))
    shutil.rmtree(part / "chunks")
    (part / "PARTIAL").unlink()
    _finalise(out, part)
    return meta


# ============================================================================ CLI
def _cmd_acquire(args: argparse.Namespace) -> int:
    from ..common.limits import check_frames_fit
    check_dataset_folder(args.out, args.force)
    check_frames_fit(args.width, args.height, processes=args.workers or os.cpu_count() or 1)
    params = AcquireParams(radius=args.radius, alpha_steps=args.alpha_steps, beta_steps=args.beta_steps,
                           negatives_ratio=args.negatives_ratio, width=args.width, height=args.height,
                           fov_deg=args.fov, seed=args.seed, variation=args.variation)
    t0 = time.perf_counter()
    meta = acquire(args.out, params, workers=args.workers, force=args.force, progress=not args.quiet)
    dt = time.perf_counter() - t0
    c = meta["counts"]
    n = c["positives"] + c["negatives"]
    print(f"dataset in {args.out}: {c['positives']} positives + {c['negatives']} negatives "
          f"({params.width}x{params.height}) in {dt:.1f} s ({n / max(dt, 1e-9):.1f} frames/s)")
    return 0
