"""Test views drawn apart from :mod:`matfly_core.training.flight_views`: other poses, aim points and sizes.

A detector tuned while looking at one set of test views may fit that set. These views are
drawn another way, so that the figures of ``score-detector`` can be checked on frames
nobody looked at while building the detector:

- the car anywhere on the road (x 0-600 m, either lane +-0.6 m, heading +-10 degrees);
- the camera not on the drone's mount but placed with ``look_at``: 6-32 m behind the car
  on the ground, 1.5-10 m up, up to 46 degrees off straight behind, aimed at a point drawn
  in a 3 m x 2 m x 1.2 m box around the car's centre (so the car sits anywhere in the
  frame), rolled +-6 degrees;
- kept when the car's tight box is 18-170 px wide, 3 px off every image edge and at least
  70 % visible;
- worlds of clutter seeds from :data:`APART_SEED_BASE` (20 000) on, away from the training
  layouts (below 10 000) and from ``flight_views``' (10 000 on);
- bodies: any of :mod:`matfly_core.scenario.car_bodies` or :func:`user_pickup`, a pick-up built
  the way a user would (boxes for the cab, an open bed behind it, cylinders for wheels),
  which the training never saw.

Car-free views are the same poses with the car hidden. :func:`score_apart` gives the hit
rate (IoU >= 0.5 with the renderer's tight box, the rule of ``score-detector``) per view
sector and the share of car-free views with a box.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any, Optional

import numpy as np
import trimesh

from ..rendering.camera import Camera
from ..training.flight_views import SECTORS, sector_of
from ..common.frames import pose_from_xyz_euler, rot_z
from ..rendering.render import Renderer
from ..rendering.effects import Effects

__all__ = ["APART_SEED_BASE", "ApartCondition", "APART_CONDITIONS", "user_pickup", "apart_views", "score_apart"]

#: first clutter seed of these views' worlds
APART_SEED_BASE = 20_000


def _colored(mesh: trimesh.Trimesh, rgb) -> trimesh.Trimesh:
    mesh.visual = trimesh.visual.ColorVisuals(mesh, face_colors=np.tile([*rgb, 255], (len(mesh.faces), 1)))
    return mesh


def user_pickup(color=(235, 235, 230)) -> trimesh.Trimesh:
    """A pick-up as a user might build it from primitives: a 5.2 m chassis, a cab with a
    dark windscreen band, an open load bed (floor and four walls) behind the cab, and four
    cylinder wheels. Local frame: footprint centred on the origin, x forward, z up."""
    parts = []

    def box(lo, hi, rgb):
        lo, hi = np.asarray(lo, float), np.asarray(hi, float)
        m = trimesh.creation.box(hi - lo)
        m.apply_translation((lo + hi) / 2)
        parts.append(_colored(m, rgb))

    dark, glass = (25, 25, 28), (40, 48, 60)
    box((-2.6, -0.9, 0.45), (2.6, 0.9, 1.0), color)                 # chassis and lower body
    box((-0.2, -0.85, 1.0), (1.6, 0.85, 1.35), glass)               # window band of the cab
    box((-0.25, -0.87, 1.35), (1.5, 0.87, 1.85), color)             # cab roof block
    box((-2.6, -0.9, 1.0), (-0.3, -0.82, 1.45), color)              # bed walls
    box((-2.6, 0.82, 1.0), (-0.3, 0.9, 1.45), color)
    box((-2.6, -0.82, 1.0), (-2.52, 0.82, 1.45), color)
    box((-2.65, -0.7, 0.55), (-2.6, 0.7, 0.7), dark)                # rear bumper
    for x in (-1.6, 1.55):
        for y in (-0.78, 0.78):
            w = trimesh.creation.cylinder(radius=0.4, height=0.28, sections=12)
            w.apply_transform(trimesh.transformations.rotation_matrix(math.pi / 2, (1, 0, 0)))
            w.apply_translation((x, y, 0.4))
            parts.append(_colored(w, (20, 20, 22)))
    m = trimesh.util.concatenate(parts)
    return m


@dataclass(frozen=True)
class ApartCondition:
    """A car's look in these views: body style (or ``"user_pickup"``), paint RGB and the
    camera's effects (fresh noise per view)."""

    name: str
    body: str = "sedan"
    color: tuple[int, int, int] = (30, 80, 200)
    effects: Effects = Effects()


#: the conditions reported: the blue car clean and through a noisy camera, black, white,
#: and the user's pick-up (white, a bed behind its cab)
APART_CONDITIONS: dict[str, ApartCondition] = {c.name: c for c in (
    ApartCondition("blue"),
    ApartCondition("blue_noisy", effects=Effects(noise_sigma=6.0, blur_sigma=1.0)),
    ApartCondition("black", color=(22, 22, 24)),
    ApartCondition("white", color=(240, 240, 238)),
    ApartCondition("user_pickup", body="user_pickup", color=(235, 235, 230)),
)}


@dataclass
class ApartView:
    rgb: np.ndarray
    truth: Optional[tuple[int, int, int, int]]
    offset_deg: float
    sector: str


def _world(seed: int, cond: ApartCondition):
    from ..scenario.car_bodies import make_car
    from ..scenario.scene import default_world
    w = default_world(seed)
    mesh = user_pickup(cond.color) if cond.body == "user_pickup" else make_car(cond.body, cond.color)
    w.replace("car", mesh, closed=cond.body != "user_pickup")
    return w


def apart_views(condition: ApartCondition | str, n: int, seed: int = 0, negatives: bool = False,
                worlds: int = 6) -> list[ApartView]:
    """``n`` views of ``condition`` (seeded: the same arguments give the same images)."""
    cond = APART_CONDITIONS[condition] if isinstance(condition, str) else condition
    renderer = Renderer()
    cam0 = Camera(400, 300)
    built: dict[int, Any] = {}
    out = []
    for i in range(int(n)):
        wseed = APART_SEED_BASE + 100 * int(seed) + i % worlds
        if wseed not in built:
            built[wseed] = _world(wseed, cond)
        w = built[wseed]
        car_id = int(w.object_ids["car"])
        rng = np.random.default_rng([int(seed), 6151, i])
        for _ in range(300):
            yaw = math.radians(rng.uniform(-10, 10))
            cx, cy = float(rng.uniform(0, 600)), float(rng.choice((0.0, 3.5)) + rng.uniform(-0.6, 0.6))
            T = pose_from_xyz_euler(cx, cy, 0.0, yaw=yaw)
            w.set_pose("car", T)
            w.set_visible("car", True)
            off = float(rng.uniform(-46, 46))
            d, h = float(rng.uniform(6, 32)), float(rng.uniform(1.5, 10))
            b = yaw + math.pi + math.radians(off)
            eye = (cx + d * math.cos(b), cy + d * math.sin(b), h)
            aim = np.array([cx, cy, 0.7]) + rot_z(yaw) @ rng.uniform([-1.5, -1.0, -0.6], [1.5, 1.0, 0.6])
            roll = math.radians(rng.uniform(-6, 6))
            cam = cam0.look_at(eye, aim)
            P = cam.pose.copy()
            c, s = math.cos(roll), math.sin(roll)
            P[:3, :2] = P[:3, :2] @ np.array([[c, s], [-s, c]])
            cam = cam.with_pose(P)
            fr = renderer.render(w, cam)
            box = fr.bbox(car_id)
            if box is None or not 18 <= box[2] <= 170:
                continue
            x, y, bw, bh = box
            if x < 3 or y < 3 or x + bw > 397 or y + bh > 297 or fr.visible_fraction(car_id) < 0.7:
                continue
            break
        else:
            raise RuntimeError(f"no apart view found (view {i})")
        if negatives:
            w.set_visible("car", False)
            fr = renderer.render(w, cam)
            box = None
        fx = replace(cond.effects, seed=int(rng.integers(2 ** 31)))
        rgb = fx.apply(fr.rgb) if fx.active else fr.rgb
        out.append(ApartView(rgb, None if box is None else tuple(int(v) for v in box), off, sector_of(off)))
    return out


def score_apart(detector: Any, n: int = 200, seed: int = 0, conditions=tuple(APART_CONDITIONS),
                min_iou: float = 0.5, negatives: int | None = None) -> dict:
    """Hit rate per condition and sector, and the share of car-free views with a box."""
    from .evaluate import iou
    from .views_eval import locator
    locate = locator(detector, "strongest" if hasattr(detector, "detect_scored") else "max")
    res: dict = {}
    for name in conditions:
        rows = []
        for v in apart_views(name, n, seed):
            box = locate(v.rgb)
            rows.append((v.sector, box is not None and iou(box, v.truth) >= min_iou, v.truth[2]))
        r = {"n": len(rows), "hit_rate": float(np.mean([h for _, h, _ in rows]))}
        for lo, hi in SECTORS:
            sec = f"{lo:g}-{hi:g}"
            hs = [h for s, h, _ in rows if s == sec]
            r[sec] = float(np.mean(hs)) if hs else None
        res[name] = r
    negs = apart_views("blue", negatives or n, seed + 1, negatives=True)
    res["car_free"] = {"n": len(negs), "false_frames": float(np.mean([locate(v.rgb) is not None for v in negs]))}
    return res
