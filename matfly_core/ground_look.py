"""What the ground shows around a car in a photograph: its shadows and the road's grain.

A rendered car floats: its body is lit, the road under it is as bright as anywhere, and
the asphalt is one flat grey. In a photograph of a car the darkest thing in the picture is
the band under it (the shadow on the road, the tyres, the underbody), and the road around
it has grain, patches and wear. A cascade trained on renders learns neither. This module
adds them to a rendered frame, on the RGB image only (depth and ids stay the rasteriser's):

1. **Cast shadow.** A ground point P is in a car's shadow when the ray ``P + t s`` (t > 0,
   s the unit sun direction) meets the car. For the car's convex hull this is: P lies
   inside the hull's projection along s onto the ground plane z = 0, the convex polygon of
   the points ``p - (p_z / s_z) s`` of the car's vertices (:func:`shadow_polygon`). A shadowed
   point keeps only its ambient light: its colour is multiplied by
   ``ambient / (ambient + (1 - ambient) s_z)``, the ratio of the flat ground's Lambert
   shading without and with the sun (render.py, step 10).
2. **Contact shadow.** Right under the car the ground sees almost no sky: its colour is
   multiplied by ``1 - contact`` inside the car's footprint rectangle, the darkening fading
   linearly to nothing ``contact_reach_m`` outside it (a cheap ambient occlusion).
3. **Texture.** Road pixels get a gain ``1 + asphalt_texture * N``, grass pixels
   ``1 + grass_texture * N``, N a fixed noise image of unit spread (fine grain plus patches
   a few pixels to tens of pixels across), taken at an offset drawn from ``texture_seed``.
   The noise lives in the image, not on the road: a detector sees one frame at a time.

A ground pixel's world point comes from its depth: ``P = C + z R (x_n, y_n, 1)`` with
``x_n = (j + 0.5 - c_x) / f``, ``y_n = (i + 0.5 - c_y) / f``. Shadows are computed only in
the image box of the shadow and footprint polygons (the whole frame when one of their
corners lies behind the camera). :class:`GroundLook` is off in the default world
(``World.ground_look`` is None); the randomised training sets switch it on
(:class:`matfly_core.randomize.RandomizeParams`).
"""
from __future__ import annotations

import math
import weakref
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

__all__ = ["GroundLook", "shadow_polygon", "footprint", "in_convex_polygon", "apply_ground_look",
           "RECEIVER_KINDS", "CASTER_KINDS", "texture_image"]

#: object kinds that receive shadows and texture (the flat ground, the road, its paint)
RECEIVER_KINDS = ("ground", "road", "marking")
#: object kinds that cast shadows (each car is one object: its hull is the car's)
CASTER_KINDS = ("car",)
#: kinds whose pixels take the asphalt texture (the rest of the receivers take the grass one)
_ROAD_KINDS = ("road", "marking")
#: side of the square noise image, px (larger than any frame it is laid on is not needed:
#: it tiles)
_TEXTURE_SIZE = 512


def _unit(name: str, v: float) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or not 0.0 <= v <= 1.0:
        raise ValueError(f"GroundLook {name} must be a number in [0, 1], got {v!r}")
    return float(v)


@dataclass(frozen=True)
class GroundLook:
    """The ground's look around cars (see the module doc). cast_shadows: the sun's shadow
    of every car; contact_shadow: darkening under the car, 0-1 (0: none);
    contact_reach_m: how far outside the footprint it fades out, m; asphalt_texture,
    grass_texture: spread of the texture's gain on road and on grass pixels, 0-1 (0: flat);
    texture_seed: where in the noise image a frame's texture is taken."""

    cast_shadows: bool = True
    contact_shadow: float = 0.6
    contact_reach_m: float = 0.4
    asphalt_texture: float = 0.0
    grass_texture: float = 0.0
    texture_seed: int = 0

    def __post_init__(self) -> None:
        _unit("contact_shadow", self.contact_shadow)
        _unit("asphalt_texture", self.asphalt_texture)
        _unit("grass_texture", self.grass_texture)
        r = self.contact_reach_m
        if isinstance(r, bool) or not isinstance(r, (int, float)) or not math.isfinite(r) or not 0.0 < r <= 5.0:
            raise ValueError(f"GroundLook contact_reach_m must be in (0, 5] m, got {r!r}")
        s = self.texture_seed
        if isinstance(s, bool) or not isinstance(s, (int, np.integer)) or s < 0:
            raise ValueError(f"GroundLook texture_seed must be a whole number >= 0, got {s!r}")


def shadow_polygon(points_world: np.ndarray, sun_direction) -> np.ndarray | None:
    """Convex polygon (M, 2), counter-clockwise, of the shadow on the plane z = 0 of the
    points (N, 3) (their hull) lit from the unit direction ``sun_direction`` (towards the
    sun); None when the sun is at or below the horizon."""
    import cv2
    s = np.asarray(sun_direction, dtype=np.float64)
    if s[2] <= 1e-6:
        return None
    p = np.asarray(points_world, dtype=np.float64)
    q = p[:, :2] - (p[:, 2:3] / s[2]) * s[None, :2]
    hull = cv2.convexHull(q.astype(np.float32), clockwise=False, returnPoints=True).reshape(-1, 2)
    return _ccw(hull.astype(np.float64))


def _ccw(poly: np.ndarray) -> np.ndarray:
    """The polygon in counter-clockwise order (x right, y up)."""
    x, y = poly[:, 0], poly[:, 1]
    area2 = float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))
    return poly if area2 >= 0 else poly[::-1].copy()


def footprint(points_local: np.ndarray) -> tuple[float, float, float, float]:
    """(x_min, x_max, y_min, y_max) of points (N, 3) in their own frame, m: the footprint
    rectangle of a car (its local frame has x forward, y left, z up)."""
    p = np.asarray(points_local, dtype=np.float64)
    return float(p[:, 0].min()), float(p[:, 0].max()), float(p[:, 1].min()), float(p[:, 1].max())


def in_convex_polygon(poly: np.ndarray, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Boolean mask: the points (x, y) inside (or on the edge of) the counter-clockwise
    convex polygon ``poly`` (M, 2): on the left of every edge."""
    inside = np.ones(np.shape(x), dtype=bool)
    m = len(poly)
    for k in range(m):
        ax, ay = poly[k]
        bx, by = poly[(k + 1) % m]
        inside &= (bx - ax) * (y - ay) - (by - ay) * (x - ax) >= 0
    return inside


@lru_cache(maxsize=4)
def texture_image(seed: int = 0) -> np.ndarray:
    """(512, 512) float32 noise of unit standard deviation that tiles: fine grain (one
    pixel), mottling (about 4 px) and patches (about 24 px), summed with weights 0.5, 0.3,
    0.2 of variance, each made by a periodic (wrap-around) Gaussian blur of white noise."""
    import cv2
    rng = np.random.default_rng([int(seed), 77813])
    n = _TEXTURE_SIZE
    out = np.zeros((n, n), np.float64)
    for sigma, weight in ((0.0, 0.5), (4.0, 0.3), (24.0, 0.2)):
        z = rng.standard_normal((n, n))
        if sigma:
            pad = int(3 * sigma) + 1
            z = cv2.GaussianBlur(np.pad(z, pad, mode="wrap"), (0, 0), sigma)[pad:-pad, pad:-pad]
        out += math.sqrt(weight) * (z - z.mean()) / z.std()
    return (out / out.std()).astype(np.float32)


@lru_cache(maxsize=4)
def _tiled_texture(ny: int, nx: int) -> np.ndarray:
    """:func:`texture_image` repeated ny x nx times (a frame is a slice of it, no copy)."""
    return np.tile(texture_image(0), (ny, nx))


def _kind_table(world, kinds) -> np.ndarray:
    """Boolean table indexed by object id + 1 (id -1, the sky, at 0): the objects of ``kinds``."""
    objs = world.objects
    table = np.zeros(max([o.id for o in objs], default=-1) + 2, dtype=bool)
    for o in objs:
        if o.kind in kinds:
            table[o.id + 1] = True
    return table


def _image_box(camera, polys_xy: list[np.ndarray]) -> tuple[int, int, int, int]:
    """Rows and columns (r0, r1, c0, c1) of the image box that holds the ground polygons;
    the whole image when a corner lies behind the camera."""
    H, W = camera.height, camera.width
    P = np.concatenate(polys_xy)
    Pw = np.c_[P, np.zeros(len(P))]
    R, t = camera.pose[:3, :3], camera.pose[:3, 3]
    pc = (Pw - t) @ R
    if np.any(pc[:, 2] <= camera.near):
        return 0, H, 0, W
    f, (cx, cy) = camera.focal_px, camera.principal_point
    u = f * pc[:, 0] / pc[:, 2] + cx
    v = f * pc[:, 1] / pc[:, 2] + cy
    c0, c1 = int(np.clip(np.floor(u.min()), 0, W)), int(np.clip(np.ceil(u.max()) + 1, 0, W))
    r0, r1 = int(np.clip(np.floor(v.min()), 0, H)), int(np.clip(np.ceil(v.max()) + 1, 0, H))
    return r0, r1, c0, c1


def _ground_points(camera, depth: np.ndarray, rows: np.ndarray, cols: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """World x, y (m) of the pixels (rows, cols) from their depth along the optical axis."""
    f, (cx, cy) = camera.focal_px, camera.principal_point
    z = depth[rows, cols].astype(np.float64)
    xn = (cols + 0.5 - cx) / f
    yn = (rows + 0.5 - cy) / f
    R, t = camera.pose[:3, :3], camera.pose[:3, 3]
    x = t[0] + z * (R[0, 0] * xn + R[0, 1] * yn + R[0, 2])
    y = t[1] + z * (R[1, 0] * xn + R[1, 1] * yn + R[1, 2])
    return x, y


@dataclass(frozen=True)
class _Caster:
    """One car as the shadows need it: its shadow polygon (world xy, None: no sun or off),
    its footprint rectangle (local x0, x1, y0, y1, m) and its pose (R, t)."""

    shadow: np.ndarray | None
    rect: tuple[float, float, float, float]
    R: np.ndarray
    t: np.ndarray


_FOOTPRINTS: dict = {}


def _casters(look: GroundLook, world) -> list[_Caster]:
    s = np.asarray(world.sky.sun_direction, dtype=np.float64)
    s = s / np.linalg.norm(s)
    out = []
    for o in world.objects:
        if o.kind not in CASTER_KINDS or not o.visible:
            continue
        key = id(o.mesh)
        got = _FOOTPRINTS.get(key)
        if got is None or got[0] is not o.mesh:
            got = _FOOTPRINTS[key] = (o.mesh, footprint(np.asarray(o.mesh.vertices)))
            if len(_FOOTPRINTS) > 64:
                _FOOTPRINTS.pop(next(iter(_FOOTPRINTS)))
        poly = shadow_polygon(world.world_vertices(o.name), s) if look.cast_shadows else None
        out.append(_Caster(poly, got[1], o.pose[:3, :3], o.pose[:3, 3]))
    return out


def shade_factors(look: GroundLook, sky, casters: list[_Caster], x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """The shadows' colour factor (0-1) at ground points (x, y), m, under ``sky``."""
    factor = np.ones(np.shape(x), dtype=np.float64)
    s = np.asarray(sky.sun_direction, dtype=np.float64)
    s = s / np.linalg.norm(s)
    lit = sky.ambient + (1.0 - sky.ambient) * max(0.0, float(s[2]))
    in_shadow = sky.ambient / lit if lit > 0 else 1.0
    for c in casters:
        if c.shadow is not None:
            factor[in_convex_polygon(c.shadow, x, y)] *= in_shadow
        if look.contact_shadow > 0:
            x0, x1, y0, y1 = c.rect
            dx_w, dy_w = x - c.t[0], y - c.t[1]
            qx = c.R[0, 0] * dx_w + c.R[1, 0] * dy_w     # R^T (P - t), x and y rows
            qy = c.R[0, 1] * dx_w + c.R[1, 1] * dy_w
            ox = np.maximum(np.maximum(x0 - qx, qx - x1), 0.0)
            oy = np.maximum(np.maximum(y0 - qy, qy - y1), 0.0)
            occl = look.contact_shadow * np.clip(1.0 - np.hypot(ox, oy) / look.contact_reach_m, 0.0, 1.0)
            factor *= 1.0 - occl
    return factor


def _ground_polygons(look: GroundLook, casters: list[_Caster]) -> list[np.ndarray]:
    """Every ground polygon the shadows may darken (shadow hulls and grown footprints), world xy."""
    polys = []
    for c in casters:
        if c.shadow is not None:
            polys.append(c.shadow)
        if look.contact_shadow > 0:
            x0, x1, y0, y1 = c.rect
            r = look.contact_reach_m
            corners = np.array([[x0 - r, y0 - r], [x1 + r, y0 - r], [x1 + r, y1 + r], [x0 - r, y1 + r]])
            polys.append(corners @ c.R[:2, :2].T + c.t[:2])
    return polys


_TABLES: "weakref.WeakKeyDictionary" = weakref.WeakKeyDictionary()


def _receiver_tables(world) -> tuple[np.ndarray, np.ndarray]:
    """(receivers, road) tables by object id + 1, cached per world and revision."""
    got = _TABLES.get(world)
    if got is None or got[0] != world.revision:
        got = _TABLES[world] = (world.revision, _kind_table(world, RECEIVER_KINDS), _kind_table(world, _ROAD_KINDS))
    return got[1], got[2]


def apply_ground_look(rgb: np.ndarray, depth: np.ndarray, ids: np.ndarray, camera, world,
                      look: GroundLook) -> np.ndarray:
    """The frame's RGB (H, W, 3) uint8 with the cars' shadows and the ground's texture
    (a new array; ``rgb`` is not changed)."""
    import cv2
    out = rgb
    sky = world.sky
    receivers, road = _receiver_tables(world)
    casters = _casters(look, world)
    polys = _ground_polygons(look, casters)
    if polys:
        r0, r1, c0, c1 = _image_box(camera, polys)
        if r1 > r0 and c1 > c0:
            sub = receivers[ids[r0:r1, c0:c1] + 1]
            rows, cols = np.nonzero(sub)
            if len(rows):
                rows, cols = rows + r0, cols + c0
                x, y = _ground_points(camera, depth, rows, cols)
                factor = shade_factors(look, sky, casters, x, y)
                dark = factor < 1.0
                if dark.any():
                    out = rgb.copy()
                    rr, cc = rows[dark], cols[dark]
                    out[rr, cc] = np.rint(out[rr, cc] * factor[dark, None]).astype(np.uint8)
    if look.asphalt_texture > 0 or look.grass_texture > 0:
        H, W = ids.shape
        rng = np.random.default_rng([int(look.texture_seed), 5923])
        oy, ox = (int(v) for v in rng.integers(0, _TEXTURE_SIZE, size=2))
        noise = _tiled_texture(H // _TEXTURE_SIZE + 2, W // _TEXTURE_SIZE + 2)[oy:oy + H, ox:ox + W]
        table = np.zeros(len(receivers), np.float32)
        table[road] = look.asphalt_texture
        table[receivers & ~road] = look.grass_texture
        strength = table[ids + 1]
        gain = cv2.add(cv2.multiply(strength, noise), 1.0)          # 1 + strength N, float32
        out = cv2.multiply(out, cv2.merge([gain, gain, gain]), dtype=cv2.CV_8U)   # rounded, saturated
    return out
