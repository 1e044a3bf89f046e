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
   a few pixels to tens of pixels across), taken at an offset drawn from ``texture_seed``
   and quantised to :data:`TEXTURE_LEVELS` levels, so that the renderer draws it as extra
   rows of its colour table (:func:`textured_index`) instead of a pass over the RGB image.
   The noise lives in the image, not on the road: a detector sees one frame at a time.

A ground pixel's world point comes from its depth: ``P = C + z R (x_n, y_n, 1)`` with
``x_n = (j + 0.5 - c_x) / f``, ``y_n = (i + 0.5 - c_y) / f``. Shadows are computed only in
the image box of the shadow and footprint polygons (the whole frame when one of their
corners lies behind the camera). :class:`GroundLook` is off in the default world
(``World.ground_look`` is None); the randomised training sets switch it on
(:class:`matfly_core.training.randomize.RandomizeParams`).
"""
from __future__ import annotations

import math
import weakref
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

__all__ = ["GroundLook", "shadow_polygon", "footprint", "in_convex_polygon", "apply_ground_look",
           "RECEIVER_KINDS", "CASTER_KINDS", "texture_image", "textured_index", "TEXTURE_LEVELS"]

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
    """The convex polygon in counter-clockwise order (x right, y up): the turn at its
    first corner tells (a hull has no collinear corners)."""
    if len(poly) < 3:
        return poly
    (x0, y0), (x1, y1), (x2, y2) = poly[0], poly[1], poly[2]
    turn = (x1 - x0) * (y2 - y1) - (y1 - y0) * (x2 - x1)
    return poly if turn >= 0 else poly[::-1].copy()


def footprint(points_local: np.ndarray) -> tuple[float, float, float, float]:
    """(x_min, x_max, y_min, y_max) of points (N, 3) in their own frame, m: the footprint
    rectangle of a car (its local frame has x forward, y left, z up)."""
    p = np.asarray(points_local, dtype=np.float64)
    return float(p[:, 0].min()), float(p[:, 0].max()), float(p[:, 1].min()), float(p[:, 1].max())


def in_convex_polygon(poly: np.ndarray, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Boolean mask: the points (x, y) inside (or on the edge of) the counter-clockwise
    convex polygon ``poly`` (M, 2): on the left of every edge (all edges at once)."""
    a = np.asarray(poly, dtype=np.float64)
    b = np.concatenate([a[1:], a[:1]])
    ex, ey = (b[:, 0] - a[:, 0])[:, None], (b[:, 1] - a[:, 1])[:, None]
    x, y = np.asarray(x, dtype=np.float64), np.asarray(y, dtype=np.float64)
    flat = ex * (y.reshape(1, -1) - a[:, 1:2]) >= ey * (x.reshape(1, -1) - a[:, 0:1])
    return flat.all(axis=0).reshape(np.shape(x))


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
    sx, sy, sz = (float(v) for v in sky.sun_direction)
    sz /= math.sqrt(sx * sx + sy * sy + sz * sz)
    lit = sky.ambient + (1.0 - sky.ambient) * max(0.0, sz)
    in_shadow = sky.ambient / lit if lit > 0 else 1.0
    for c in casters:
        if c.shadow is not None:
            factor[in_convex_polygon(c.shadow, x, y)] = in_shadow
        if look.contact_shadow > 0:
            x0, x1, y0, y1 = c.rect
            dx_w, dy_w = x - c.t[0], y - c.t[1]
            # R^T (P - t), then the distance outside the footprint rectangle (0 inside)
            ox = np.abs(c.R[0, 0] * dx_w + c.R[1, 0] * dy_w - 0.5 * (x0 + x1)) - 0.5 * (x1 - x0)
            oy = np.abs(c.R[0, 1] * dx_w + c.R[1, 1] * dy_w - 0.5 * (y0 + y1)) - 0.5 * (y1 - y0)
            d = np.hypot(np.maximum(ox, 0.0), np.maximum(oy, 0.0))
            d *= look.contact_shadow / look.contact_reach_m
            factor *= np.clip(d + (1.0 - look.contact_shadow), None, 1.0)    # 1 - contact (1 - d / reach)^+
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


#: grey levels of the texture: the noise is quantised to this many levels (bin centres
#: from -2.5 to +2.5 standard deviations), so a textured pixel is one row of a colour table
TEXTURE_LEVELS = 24
_LEVEL_VALUES = np.linspace(-2.5, 2.5, TEXTURE_LEVELS)
_LEVEL_VALUES32 = _LEVEL_VALUES.astype(np.float32)


@lru_cache(maxsize=2)
def _tiled_levels(ny: int, nx: int) -> np.ndarray:
    """:func:`texture_image` quantised to :data:`TEXTURE_LEVELS` levels (uint8), tiled."""
    step = _LEVEL_VALUES[1] - _LEVEL_VALUES[0]
    q = np.clip(np.rint((texture_image(0) - _LEVEL_VALUES[0]) / step), 0, TEXTURE_LEVELS - 1).astype(np.int32)
    return np.tile(q, (ny, nx))


@lru_cache(maxsize=1024)
def _texture_offset(seed: int) -> tuple[int, int]:
    """Row and column (px) where a frame's texture starts in the tiled noise image."""
    oy, ox = np.random.default_rng([seed, 5923]).integers(0, _TEXTURE_SIZE, size=2)
    return int(oy), int(ox)


_SLOTS: "weakref.WeakKeyDictionary" = weakref.WeakKeyDictionary()


def _row_slots(world, face_object: np.ndarray, n_rows: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """For a colour table of ``n_rows`` rows whose first ``len(face_object)`` are faces:
    (the row of each row's first textured copy, -1 for rows that take no texture; the rows
    of the receivers; True where a receiver is road or paint), cached per world revision."""
    got = _SLOTS.get(world)
    if got is None or got[0] != (world.revision, n_rows):
        receivers, road = _receiver_tables(world)
        recv_face = receivers[face_object + 1]
        rows = np.flatnonzero(recv_face)
        slot = np.full(n_rows, -1, np.int32)
        slot[rows] = np.arange(len(rows)) * TEXTURE_LEVELS + n_rows   # first copy's row
        got = _SLOTS[world] = ((world.revision, n_rows), slot, rows, road[face_object[rows] + 1])
    return got[1], got[2], got[3]


#: the last textured colour table (a flight's frames share one look and one table)
_COPIES: dict = {}


def _textured_table(table: np.ndarray, rows: np.ndarray, road: np.ndarray, look: GroundLook) -> np.ndarray:
    """``table`` followed by :data:`TEXTURE_LEVELS` shaded copies of each receiver row."""
    strength = np.where(road, np.float32(look.asphalt_texture), np.float32(look.grass_texture))
    gains = np.maximum(strength[:, None] * _LEVEL_VALUES32[None, :] + np.float32(1.0), 0.0)    # (R, K)
    copies = table[rows].astype(np.float32)[:, None, :] * gains[:, :, None]
    copies += np.float32(0.5)                                   # rounded to the nearest whole level
    np.minimum(copies, np.float32(255.0), out=copies)
    return np.concatenate([table, copies.astype(np.uint8).reshape(-1, 3)])


def textured_index(index: np.ndarray, table: np.ndarray, face_object: np.ndarray, world,
                   look: GroundLook) -> tuple[np.ndarray, np.ndarray]:
    """The ground's texture as colour-table rows: for every receiver face (ground, road,
    paint) :data:`TEXTURE_LEVELS` copies of its colour times ``1 + strength * n`` (n the
    level's noise value; strength ``asphalt_texture`` on road and paint,
    ``grass_texture`` on the ground) are appended to ``table`` (rows, 3) uint8, and every
    receiver pixel of ``index`` (H, W) is sent to the copy of its noise level at its pixel
    (:func:`texture_image` at the offset drawn from ``texture_seed``), in place. Returns
    (index, new table); with no texture, the inputs."""
    if look.asphalt_texture <= 0 and look.grass_texture <= 0:
        return index, table
    H, W = index.shape
    slot, rows, road = _row_slots(world, face_object, len(table))
    if len(rows) == 0:
        return index, table
    key = (id(table), len(table), look.asphalt_texture, look.grass_texture)
    if _COPIES.get("key") == key and _COPIES.get("table") is table:
        new_table = _COPIES["new"]
    else:
        new_table = _textured_table(table, rows, road, look)
        _COPIES.update(key=key, table=table, new=new_table)
    oy, ox = _texture_offset(int(look.texture_seed))
    levels = _tiled_levels(H // _TEXTURE_SIZE + 2, W // _TEXTURE_SIZE + 2)[oy:oy + H, ox:ox + W]
    first = slot[index]                      # int32: the pixel's first copy, or -1
    textured = first >= 0
    first += levels
    np.copyto(index, first, where=textured)
    return index, new_table


def apply_ground_look(rgb: np.ndarray, depth: np.ndarray, ids: np.ndarray, camera, world,
                      look: GroundLook) -> np.ndarray:
    """The frame's RGB (H, W, 3) uint8 with the cars' shadows, drawn into ``rgb`` itself
    (returned). The texture is put in before, by :func:`textured_index`."""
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
                    rr, cc = rows[dark], cols[dark]
                    out[rr, cc] = np.rint(out[rr, cc] * factor[dark, None]).astype(np.uint8)
    return out
