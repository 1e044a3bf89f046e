"""The software rasteriser: World + Camera -> Frame (rgb, depth, object ids).

Numpy (OpenCV only to drop the padding byte of the colour look-up), and every step works
on *all* triangles (or all fragments) at once, so that Python runs a fixed number of array
operations per frame, whatever the scene. The same steps also run as compiled loops, a
triangle or a pixel at a time (:mod:`.raster_kernels`, numba, about five times faster at
400 x 300), with the same arithmetic, so both give the same bits; a :class:`Renderer` uses
them once they are loaded (``Renderer(kernels=...)``; built ahead of time by ``make setup``,
:mod:`matfly_core.common.ahead_of_time`, they are there from the first frame).

The pipeline, for one frame
---------------------------
1. **To the camera.**  Every vertex p_w goes to camera coordinates
   ``p_c = R^T (p_w - t)`` (``R, t`` = ``camera.pose``; OpenCV axes: x right, y down,
   z forward along the optical axis).
2. **Cull.**  A triangle is dropped when all three vertices lie outside one plane of
   the view frustum (behind the near plane, beyond the far plane, or beyond one of
   the four side planes ``x = +-z W/(2f)``, ``y = +-z H/(2f)``), or, for closed meshes,
   when it faces away from the camera: with its normal ``n = (p1 - p0) x (p2 - p0)``
   (outward for counter-clockwise winding), it is a back face when ``n . p0 > 0``
   (the camera centre, the origin, is behind its plane).  A triangle with
   ``n . p0 = 0`` is seen edge-on and covers no pixel.  The far plane only culls
   whole triangles (a triangle reaching past it is drawn entirely).
3. **Clip at the near plane** ``z = near``.  Projection divides by z, so every point
   must have ``z >= near > 0``.  A triangle with one vertex behind becomes a
   quadrilateral (two triangles), one with two vertices behind a smaller triangle.
   A new vertex on an edge from a front vertex F to a behind vertex B is
   ``F + (z_F - near) / (z_F - z_B) (B - F)``.
4. **Project.**  ``u = f x / z + W/2``, ``v = f y / z + H/2`` (pixels).
5. **Depth plane.**  A triangle lies in the plane ``n . p = d`` (camera frame, d = n . p0).
   A pixel (u, v) sees the point ``p = z (x_n, y_n, 1)`` with ``x_n = (u - cx)/f``,
   ``y_n = (v - cy)/f``, so ``1 / z = (n_x x_n + n_y y_n + n_z) / d``: the inverse depth
   is *linear* in the pixel coordinates, ``1/z = a u + b v + c``.  This is what makes
   the depth perspective-correct; a, b, c come from the 3-D plane, so they are exact
   for clipped pieces too.
6. **Rows.**  Pixel (i, j) has its centre at (j + 0.5, i + 0.5) and is covered when
   that centre is inside the projected triangle.  With the vertices sorted by v
   (v0 <= v1 <= v2), row i is crossed when ``v0 <= i + 0.5 < v2``:
   ``i`` from ``ceil(v0 - 0.5)`` to ``ceil(v2 - 0.5) - 1``.  ``np.repeat`` expands
   every triangle into its (triangle, row) pairs.
7. **Spans.**  On the centre line y of a row, the triangle covers the x interval
   between the long edge (v0 -> v2) and one short edge (v0 -> v1 above v1, v1 -> v2
   below).  An edge from (xa, ya) to (xb, yb), ya < yb, crosses y at
   ``xa + (y - ya) (xb - xa) / (yb - ya)``; it is always evaluated from its upper end,
   so two triangles sharing an edge compute the very same crossing and no pixel on
   the seam is lost or drawn twice.  The row covers columns j with
   ``x_left <= j + 0.5 < x_right`` (left edge and top included, right and bottom
   excluded: the top-left rule).
8. **Fragments.**  The spans are expanded into one fragment per covered pixel with
   ``np.repeat`` (one value per span) and an ``arange`` (a "segmented arange"); each
   fragment gets its pixel index and its depth ``z = 1 / (w0 + a k)`` in float32,
   with w0 the span's 1/z at its first pixel and k = 0, 1, 2, ... along the span.
9. **Depth test.**  A fragment's key is the 64-bit integer ``bits(z) << 32 | face``.
   A positive float32's bit pattern orders like its value, so the smallest key of a
   pixel is its nearest fragment, and ``np.minimum.at(keys, pixel, key)`` is the whole
   z-buffer: depth, face (hence colour and object id) in one pass.
10. **Shade and sky.**  Faces are flat shaded with Lambert's law,
    ``colour * (ambient + (1 - ambient) max(0, n . sun))`` (``|n . sun|`` for open
    meshes, which are seen from both sides), computed once per pose, not per frame.
    A sky pixel gets ``horizon + s (zenith - horizon)`` with ``s = max(0, sin(e))``,
    e the elevation of its ray in the world (so it is right for any camera tilt and
    roll; below the horizon it is the horizon colour).
11. **Ground look** (when ``world.ground_look`` is set): the cars' cast and contact
    shadows and the ground's texture, on the RGB only (:mod:`matfly_core.rendering.ground_look`).

Use :func:`render` (a shared :class:`Renderer` that caches each world's arrays), or
your own :class:`Renderer` (one per thread). Programs that render many frames go
faster after :func:`tune_malloc`.
"""
from __future__ import annotations

import functools
import sys
import weakref
from dataclasses import dataclass

import cv2
import numpy as np

from ..common import ahead_of_time
from ..common.compiled import BackgroundModule
from .camera import Camera
from .effects import Effects
from ..scenario.world import World

__all__ = ["render", "Renderer", "Frame", "Effects", "tune_malloc"]

#: face number of "no face" (sky) in a key's low half
_NO_FACE = 0xFFFFFFFF
#: key of a pixel no fragment reached: depth +inf, no face. Every fragment is nearer.
_EMPTY = np.uint64((int(np.float32(np.inf).view(np.uint32)) << 32) | _NO_FACE)
#: number of sky colours in the gradient table
_SKY_LEVELS = 256
#: the Renderer's ways of computing fragments and pixels
_KERNEL_CHOICES = ("auto", "compiled", "numpy")


# --------------------------------------------------------------------------- frame
class Frame:
    """One rendered image with its ground truth.

    rgb: (H, W, 3) uint8 colour image.
    depth: (H, W) float32 distance along the optical axis, metres (``np.inf`` for sky).
    ids: (H, W) int32 object id of every pixel (-1 for sky).
    camera: the :class:`~matfly_core.rendering.camera.Camera` it was rendered with.

    Frames come from :func:`render`; ``solo_counter(object_id)`` is the renderer's
    callback that counts an object's pixels when it is drawn alone.
    """

    def __init__(self, rgb: np.ndarray, depth: np.ndarray, ids: np.ndarray, camera: Camera,
                 solo_counter=None) -> None:
        self.rgb = rgb
        self.depth = depth
        self.ids = ids
        self.camera = camera
        self._solo_counter = solo_counter
        self._solo: dict[int, int] = {}

    def __repr__(self) -> str:
        h, w = self.ids.shape
        return f"Frame({w}x{h}, {len(np.unique(self.ids[self.ids >= 0]))} objects visible)"

    @staticmethod
    def _check_id(object_id) -> int:
        if isinstance(object_id, bool) or not isinstance(object_id, (int, np.integer)):
            raise ValueError(f"object_id must be an integer object id, got {object_id!r}")
        return int(object_id)

    def pixel_count(self, object_id: int) -> int:
        """Number of pixels showing object ``object_id``."""
        return int(np.count_nonzero(self.ids == self._check_id(object_id)))

    def bbox(self, object_id: int) -> tuple[int, int, int, int] | None:
        """Tight box ``(x, y, w, h)`` (pixels, OpenCV style) of the object's pixels, or None.

        x, y: column and row of the top-left pixel; w, h: width and height in pixels,
        so the box covers columns x .. x + w - 1 and rows y .. y + h - 1.
        """
        mask = self.ids == self._check_id(object_id)
        cols = np.flatnonzero(mask.any(axis=0))
        if len(cols) == 0:
            return None
        rows = np.flatnonzero(mask.any(axis=1))
        return int(cols[0]), int(rows[0]), int(cols[-1] - cols[0] + 1), int(rows[-1] - rows[0] + 1)

    def unoccluded_pixel_count(self, object_id: int) -> int:
        """Pixels the object would cover if nothing else were drawn (from its own spans, cached)."""
        oid = self._check_id(object_id)
        if oid not in self._solo:
            self._solo[oid] = 0 if self._solo_counter is None else int(self._solo_counter(oid))
        return self._solo[oid]

    def visible_fraction(self, object_id: int) -> float:
        """Visible pixels / pixels the object would cover alone (0.0 when it covers none).

        1.0 means nothing hides the object; 0.5 that half of it is hidden by others.
        Objects cut by the image border count only their pixels inside the image.
        """
        alone = self.unoccluded_pixel_count(object_id)
        return 0.0 if alone == 0 else self.pixel_count(object_id) / alone


# ------------------------------------------------------------------ cached arrays
@dataclass(frozen=True)
class _Geometry:
    """Every object's mesh merged into flat float32/int32 arrays (one per world revision).

    Object k owns vertices ``vslices[k]`` and faces ``fslices[k]`` of the merged arrays;
    ``faces`` index the merged vertex array.
    """

    names: tuple[str, ...]
    object_ids: np.ndarray         # (K,) int32
    vslices: tuple[slice, ...]
    fslices: tuple[slice, ...]
    local_vertices: np.ndarray     # (V, 3) float32, each object in its own frame
    faces: np.ndarray              # (3, F) int32 into the merged vertices, one row per corner
    face_object: np.ndarray        # (F,) int32 object id of each face
    face_closed: np.ndarray        # (F,) bool: back faces may be culled
    colors: np.ndarray             # (F, 3) float32 base colour 0-255
    local_normals: np.ndarray      # (F, 3) float32 unit normals (object frame)


@dataclass(frozen=True)
class _Posed:
    """The geometry at one set of poses: world vertices and shaded colours.

    A new snapshot is made whenever a pose or a visibility changes (never edited in
    place), so a :class:`Frame` may keep one for its lazy ``visible_fraction``.
    """

    poses: tuple[np.ndarray, ...]
    visible: tuple[bool, ...]
    sky: object                    # the world's Sky the colours were shaded with
    world_vertices: np.ndarray     # (3, V) float64: rows x, y, z (contiguous)
    face_rgb: np.ndarray           # (F, 3) uint8 shaded colours
    faces_drawn: np.ndarray | None  # face indices of visible objects (None: all)


def _build_geometry(world: World) -> _Geometry:
    objs = world.objects
    verts, faces, fobj, fclosed, cols, normals, vsl, fsl = [], [], [], [], [], [], [], []
    nv = nf = 0
    for o in objs:
        v = np.asarray(o.mesh.vertices, dtype=np.float64)
        f = np.asarray(o.mesh.faces, dtype=np.int64)
        tri = v[f]
        n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        length = np.linalg.norm(n, axis=1, keepdims=True)
        n = np.divide(n, length, out=np.zeros_like(n), where=length > 0)
        verts.append(v)
        faces.append(f + nv)
        fobj.append(np.full(len(f), o.id, dtype=np.int32))
        fclosed.append(np.full(len(f), bool(o.closed)))
        cols.append(np.asarray(o.colors, dtype=np.float32).reshape(len(f), 3))
        normals.append(n)
        vsl.append(slice(nv, nv + len(v)))
        fsl.append(slice(nf, nf + len(f)))
        nv += len(v)
        nf += len(f)

    def cat(parts, dtype, shape):
        return np.concatenate(parts).astype(dtype) if parts else np.zeros(shape, dtype)

    return _Geometry(
        names=tuple(o.name for o in objs),
        object_ids=np.array([o.id for o in objs], dtype=np.int32),
        vslices=tuple(vsl), fslices=tuple(fsl),
        local_vertices=cat(verts, np.float32, (0, 3)),
        faces=np.ascontiguousarray(cat(faces, np.int32, (0, 3)).T),
        face_object=cat(fobj, np.int32, (0,)),
        face_closed=cat(fclosed, bool, (0,)),
        colors=cat(cols, np.float32, (0, 3)),
        local_normals=cat(normals, np.float32, (0, 3)),
    )


def _shade(colors: np.ndarray, normals_world: np.ndarray, closed: np.ndarray, sky) -> np.ndarray:
    """Flat Lambert shading (uint8): ``colour * (ambient + (1 - ambient) * lit)``,

    ``lit = max(0, n . sun)`` for closed meshes and ``|n . sun|`` for open (two-sided) ones.
    """
    sun = np.asarray(sky.sun_direction, dtype=np.float32)
    cos = normals_world @ sun
    lit = np.where(closed, np.maximum(cos, 0.0), np.abs(cos))
    factor = sky.ambient + (1.0 - sky.ambient) * lit
    return np.clip(np.rint(colors * factor[:, None]), 0, 255).astype(np.uint8)


# ----------------------------------------------------------------- rasterisation
#: index orders that rotate a triangle's corners so that corner k comes first
_ROTATIONS = np.array([[0, 1, 2], [1, 2, 0], [2, 0, 1]])


def _cut(front: np.ndarray, back: np.ndarray, near: float) -> np.ndarray:
    """Point (N, 3) where the edge front -> back crosses z = near, evaluated from the
    front end (so two triangles sharing the edge compute the very same point)."""
    t = (front[:, 2] - near) / (front[:, 2] - back[:, 2])
    p = front + t[:, None] * (back - front)
    p[:, 2] = near
    return p


def _clip_near(tri: np.ndarray, src: np.ndarray, near: float) -> tuple[np.ndarray, np.ndarray]:
    """Clip camera-frame triangles (T, 3, 3) that cross the plane z = near.

    Each triangle has one or two corners behind the plane. Its corners are rotated
    (keeping the winding) so that corner A is the odd one out; with cut points P on
    A-B and Q on A-C:
    - one corner behind (A): the visible part is the quadrilateral P, B, C, Q, drawn
      as the triangles (P, B, C) and (P, C, Q);
    - two corners behind (B, C): the visible part is the triangle (A, P, Q).
    Returns the triangles and, for each, its entry of ``src`` (the triangle it came from).
    """
    behind = tri[:, :, 2] < near
    one = behind.sum(axis=1) == 1
    odd = np.where(one, np.argmax(behind, axis=1), np.argmin(behind, axis=1))
    tri = tri[np.arange(len(tri))[:, None], _ROTATIONS[odd]]
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    # the cut points P on A-B and Q on A-C, both in one call: each edge from its front end
    one3 = one[None, :, None]
    bc = tri[:, 1:].transpose(1, 0, 2)                          # (2, n, 3): B, C
    front, back = np.where(one3, bc, a), np.where(one3, a, bc)
    p, q = _cut(front.reshape(-1, 3), back.reshape(-1, 3), near).reshape(2, -1, 3)
    first = np.where(one[:, None, None], np.stack([p, b, c], axis=1), np.stack([a, p, q], axis=1))
    second = np.stack([p[one], c[one], q[one]], axis=1)
    return np.concatenate([first, second]), np.concatenate([src, src[one]])


def _sort_by_v(u: list[np.ndarray], v: list[np.ndarray]) -> None:
    """Sort the three vertices of every triangle by v (in place on the column lists).

    A three-element sorting network: compare-and-swap (0, 1), (1, 2), (0, 1).
    """
    for i, j in ((0, 1), (1, 2), (0, 1)):
        swap = v[j] < v[i]
        u[i], u[j] = np.where(swap, u[j], u[i]), np.where(swap, u[i], u[j])
        v[i], v[j] = np.where(swap, v[j], v[i]), np.where(swap, v[i], v[j])


#: fragments are generated in chunks of about this many (a chunk may exceed it by one
#: image row); this bounds the memory and keeps the float32 offsets exact (float32
#: holds every integer up to 2**24)
_CHUNK = 1 << 20
_ARANGES = [np.arange(0, dtype=np.int32), np.arange(0, dtype=np.float32)]


def _arange(count: int) -> tuple[np.ndarray, np.ndarray]:
    """0, 1, ..., count - 1 as int32 and as float32 (views of buffers kept between frames)."""
    if count > len(_ARANGES[0]):
        n = max(count, 2 * len(_ARANGES[0]), 1 << 16)
        _ARANGES[0] = np.arange(n, dtype=np.int32)
        _ARANGES[1] = _ARANGES[0].astype(np.float32)
    return _ARANGES[0][:count], _ARANGES[1][:count]
_LO, _HI = (0, 1) if sys.byteorder == "little" else (1, 0)   # 32-bit halves of a uint64


def _rasterise(Vw: np.ndarray, faces: np.ndarray, face_idx: np.ndarray | None,
               face_closed: np.ndarray, camera: Camera, keys: np.ndarray) -> "_Spans | None":
    """Z-buffer the triangles ``faces[face_idx]`` (all when None) of world vertices ``Vw`` (3, V).

    faces: (3, F) int32 vertex indices (one row per corner); keys: (H*W,) uint64 output,
    afterwards each pixel holds ``bits(depth) << 32 | face`` of its nearest fragment,
    or ``_EMPTY``. Returns the spans drawn (None when no triangle covers a pixel). The
    numbers in the comments are the steps of the module docstring. (The numpy path;
    :func:`.raster_kernels.rasterise` is the same arithmetic as compiled loops.)
    """
    W, H = camera.width, camera.height
    f = camera.focal_px
    cx, cy = 0.5 * W, 0.5 * H
    near, far = camera.near, camera.far
    keys.fill(_EMPTY)

    # 1. vertices to the camera frame: p_c = R^T (p_w - t), then their pixels
    #    (written out per coordinate, no BLAS call, into the rows of one array: a
    #    triangle's corners are then one gather each, all three coordinates at once)
    R, t = camera.pose[:3, :3], camera.pose[:3, 3]
    dx, dy, dz = Vw[0] - t[0], Vw[1] - t[1], Vw[2] - t[2]
    n_vert = Vw.shape[1]
    P = np.empty((3, n_vert))
    P[0] = R[0, 0] * dx + R[1, 0] * dy + R[2, 0] * dz
    P[1] = R[0, 1] * dx + R[1, 1] * dy + R[2, 1] * dz
    P[2] = R[0, 2] * dx + R[1, 2] * dy + R[2, 2] * dz
    X, Y, Z = P
    UV = np.empty((2, n_vert))
    with np.errstate(divide="ignore", invalid="ignore"):
        UV[0] = f * X / Z + cx      # only used where Z >= near
        UV[1] = f * Y / Z + cy

    # 2. frustum culling with outcodes: one bit per frustum plane a vertex is outside of;
    #    a triangle whose three vertices share a bit lies entirely outside that plane
    kx, ky = cx / f, cy / f
    kxz, kyz = kx * Z, ky * Z
    out = np.empty((6, n_vert), dtype=bool)                 # row k is bit k of the outcode
    np.less(Z, near, out=out[0])
    np.greater(Z, far, out=out[1])
    np.greater(X, kxz, out=out[2])
    np.less(X, -kxz, out=out[3])
    np.greater(Y, kyz, out=out[4])
    np.less(Y, -kyz, out=out[5])
    code = np.packbits(out, axis=0, bitorder="little")[0]
    tri_faces = faces if face_idx is None else faces[:, face_idx]
    inside = np.bitwise_and.reduce(code[tri_faces], axis=0) == 0
    src = np.flatnonzero(inside) if face_idx is None else face_idx[inside]
    corner = faces[:, src]                                  # (3, n) vertex indices

    # the plane n . p = d of each triangle (camera frame), n = (p1 - p0) x (p2 - p0)
    p0 = P[:, corner[0]]
    (x0, y0, z0), (ax, ay, az), (bx, by, bz) = p0, P[:, corner[1]] - p0, P[:, corner[2]] - p0
    plane = np.empty((4, len(src)))
    plane[0] = ay * bz - az * by
    plane[1] = az * bx - ax * bz
    plane[2] = ax * by - ay * bx
    nx, ny, nz = plane[:3]
    plane[3] = nx * x0 + ny * y0 + nz * z0
    d = plane[3]
    # back faces of closed meshes (d > 0: the camera is behind the plane) and edge-on
    # triangles (d == 0: zero area on screen) are dropped
    keep = (d != 0) & ~(face_closed[src] & (d > 0))
    src, corner, plane = src[keep], corner[:, keep], plane[:, keep]
    nx, ny, nz, d = plane
    if len(src) == 0:
        return None

    # 5. inverse-depth plane 1/z = a u + b v + c of each triangle (exact for clipped pieces)
    pa = nx / (f * d)
    pb = ny / (f * d)
    pc = nz / d - pa * cx - pb * cy

    # 3. near-plane clipping, only for the triangles that cross it; 4. projection
    crossing = (np.bitwise_or.reduce(code[corner], axis=0) & 1) != 0
    whole = ~crossing
    uv = UV[:, corner[:, whole]]                            # (2, 3, n): u and v of each corner
    local = np.flatnonzero(whole)               # which kept triangle each screen triangle is
    if crossing.any():
        ci = np.flatnonzero(crossing)
        tri = P[:, corner[:, ci]].transpose(2, 1, 0)        # (n, corner, xyz)
        tri, ci = _clip_near(tri, ci, near)
        uvc = np.empty((2, 3, len(ci)))
        uvc[0] = (f * tri[:, :, 0] / tri[:, :, 2] + cx).T
        uvc[1] = (f * tri[:, :, 1] / tri[:, :, 2] + cy).T
        uv = np.concatenate([uv, uvc], axis=2)
        local = np.concatenate([local, ci])
    u, v = list(uv[0]), list(uv[1])

    # 6. rows: with v0 <= v1 <= v2, rows i with v0 <= i + 0.5 < v2
    _sort_by_v(u, v)
    r0 = np.clip(np.ceil(v[0] - 0.5), 0, H).astype(np.int64)
    r1 = np.clip(np.ceil(v[2] - 0.5), 0, H).astype(np.int64)
    n_rows = r1 - r0
    # a triangle may still miss the image sideways (the outcodes test one plane at a time)
    umin = np.minimum(np.minimum(u[0], u[1]), u[2])
    umax = np.maximum(np.maximum(u[0], u[1]), u[2])
    busy = np.flatnonzero((n_rows > 0) & (umax >= 0.5) & (umin <= W - 0.5))
    if len(busy) == 0:
        return None
    (ux0, ux1, ux2), (vy0, vy1, vy2) = [c[busy] for c in u], [c[busy] for c in v]
    r0, n_rows, local = r0[busy], n_rows[busy], local[busy]

    # per-triangle edge slopes du/dv; every (triangle, row) pair gets a copy (np.repeat)
    with np.errstate(divide="ignore", invalid="ignore"):
        s02 = (ux2 - ux0) / (vy2 - vy0)
        s01 = np.where(vy1 > vy0, (ux1 - ux0) / (vy1 - vy0), 0.0)
        s12 = np.where(vy2 > vy1, (ux2 - ux1) / (vy2 - vy1), 0.0)
    first = np.cumsum(n_rows) - n_rows
    row = np.arange(int(n_rows.sum())) - np.repeat(first - r0, n_rows)
    yc = row + 0.5
    px0, py0, px1, py1, ps02, ps01, ps12, qa, qb, qc = [
        np.repeat(c, n_rows) for c in (ux0, vy0, ux1, vy1, s02, s01, s12, pa[local], pb[local], pc[local])]

    # 7. spans [x_left, x_right) on the row's centre line; every edge evaluated from its
    #    upper end, so neighbours sharing an edge get the identical crossing
    x_long = px0 + (yc - py0) * ps02
    x_short = np.where(yc < py1, px0 + (yc - py0) * ps01, px1 + (yc - py1) * ps12)
    j0 = np.clip(np.ceil(np.minimum(x_long, x_short) - 0.5), 0, W).astype(np.int64)
    j1 = np.clip(np.ceil(np.maximum(x_long, x_short) - 0.5), 0, W).astype(np.int64)
    has = np.flatnonzero(j1 > j0)
    if len(has) == 0:
        return None
    j0, n_px, row, yc = j0[has], (j1 - j0)[has], row[has], yc[has]
    # per span: 1/z at its first pixel centre, its step per pixel d(1/z)/du, its face
    w_first = (qa[has] * (j0 + 0.5) + qb[has] * yc + qc[has]).astype(np.float32)
    w_step = qa[has].astype(np.float32)
    face = src[np.repeat(local, n_rows)[has]].astype(np.uint32)
    pixel_first = row * W + j0

    # 8. fragments, a chunk of spans at a time (np.repeat of one value per span is a
    #    fast fill; separate contiguous arrays beat one repeated table here)
    ends = np.cumsum(n_px)
    cuts = np.searchsorted(ends, np.arange(_CHUNK, ends[-1], _CHUNK), side="right")
    for lo, hi in zip(np.r_[0, cuts], np.r_[cuts, len(n_px)]):
        if hi <= lo:
            continue
        n = n_px[lo:hi]
        count = int(n.sum())
        start = np.cumsum(n) - n            # first fragment of each span in this chunk
        index_i, index_f = _arange(count)
        # segmented arange: fragment k of the chunk is pixel pixel_first + (k - start)
        pixel = np.repeat((pixel_first[lo:hi] - start).astype(np.int32), n)
        pixel += index_i
        depth = index_f - np.repeat(start.astype(np.float32), n)   # 0, 1, 2, ... per span
        depth *= np.repeat(w_step[lo:hi], n)
        depth += np.repeat(w_first[lo:hi], n)          # 1/z, linear along the span
        np.divide(np.float32(1.0), depth, out=depth)  # z along the optical axis
        # 9. depth test on the key bits(z) << 32 | face, written as two 32-bit halves
        key = np.empty(count, dtype=np.uint64)
        halves = key.view(np.uint32).reshape(count, 2)
        halves[:, _HI] = depth.view(np.uint32)
        halves[:, _LO] = np.repeat(face[lo:hi], n)
        np.minimum.at(keys, pixel, key)
    return _Spans(row, j0, n_px, face)


@dataclass(frozen=True)
class _Spans:
    """The spans one rasterisation drew: span s covers columns ``j0[s] .. j0[s] + n_px[s] - 1``
    of row ``row[s]`` with face ``face[s]`` (every fragment, before the depth test)."""

    row: np.ndarray
    j0: np.ndarray
    n_px: np.ndarray
    face: np.ndarray

    def covered_pixels(self, faces: slice, width: int) -> int:
        """Pixels the faces ``faces`` cover, hidden or not: the union of their spans, row
        by row (spans sorted by row and start; a span counts its columns past the furthest
        end of the spans before it in its row)."""
        pick = np.flatnonzero((self.face >= faces.start) & (self.face < faces.stop))
        if len(pick) == 0:
            return 0
        row, j0 = self.row[pick], self.j0[pick]
        order = np.lexsort((j0, row))
        # a row's columns as one number line, rows 'width + 1' apart: no span reaches the next row
        start = row[order] * (width + 1) + j0[order]
        end = start + self.n_px[pick][order]
        reach = np.maximum.accumulate(end)
        before = np.concatenate([start[:1], reach[:-1]])
        return int(np.maximum(end - np.maximum(start, before), 0).sum())


# ----------------------------------------------------------------------- renderer
class Renderer:
    """A rasteriser that keeps a world's arrays between frames.

    The merged geometry (local vertices, faces, colours, normals as float32/int32
    arrays) is rebuilt only when ``world.revision`` changes (objects added or removed),
    world vertices and shaded colours only for objects whose pose changed (or all of
    them when ``world.sky`` changes), and the per-frame buffers are reused, so
    rendering many frames of one world is fast. Each world seen is cached (weakly:
    a world that is deleted leaves the cache). Not thread-safe: use one Renderer per
    thread.
    """

    def __init__(self, kernels: str = "auto") -> None:
        """kernels: how the fragments and pixels are computed: ``"compiled"`` (the loops of
        :mod:`.raster_kernels`, numba; the first frame waits for them), ``"numpy"``
        (whole-array passes: the reference) or ``"auto"`` (numpy until the compiled loops are
        loaded in the background, then those; at once where they were built ahead of time,
        :mod:`matfly_core.common.ahead_of_time`; numpy alone when numba cannot be imported).
        Every way gives the same images, to the bit, so a flight does not depend on when
        the switch came."""
        if kernels not in _KERNEL_CHOICES:
            raise ValueError(f"kernels must be one of {', '.join(map(repr, _KERNEL_CHOICES))}, got {kernels!r}")
        self.kernels = kernels
        #: world -> [revision, geometry, pose_revision, posed snapshot]
        self._worlds: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()
        self._buffers: dict[tuple[str, int], np.ndarray] = {}
        self._sky_rays: dict[tuple, tuple] = {}
        self._table_cache = None

    # -------------------------------------------------------------- caching
    def _scene(self, world: World) -> tuple[_Geometry, _Posed]:
        entry = self._worlds.get(world)
        if entry is None or entry[0] != world.revision:
            entry = [world.revision, _build_geometry(world), None, None]
            self._worlds[world] = entry
        _, geom, pose_revision, posed = entry
        if posed is None or pose_revision != world.pose_revision or posed.sky != world.sky:
            entry[3] = self._update_poses(world, geom, posed)
            entry[2] = world.pose_revision
        return geom, entry[3]

    @staticmethod
    def _update_poses(world: World, g: _Geometry, old: _Posed | None) -> _Posed:
        objs = world.objects
        if old is None or old.sky != world.sky:
            Vw = np.empty((3, len(g.local_vertices)), dtype=np.float64)
            rgb = np.empty((g.faces.shape[1], 3), dtype=np.uint8)
            changed = range(len(objs))
        else:
            Vw, rgb = old.world_vertices.copy(), old.face_rgb.copy()
            changed = [k for k, o in enumerate(objs) if not np.array_equal(o.pose, old.poses[k])]
        for k in changed:
            T = objs[k].pose
            vs, fs = g.vslices[k], g.fslices[k]
            Vw[:, vs] = T[:3, :3] @ g.local_vertices[vs].T.astype(np.float64) + T[:3, 3:4]
            normals = g.local_normals[fs] @ T[:3, :3].T.astype(np.float32)
            rgb[fs] = _shade(g.colors[fs], normals, g.face_closed[fs], world.sky)
        visible = tuple(bool(o.visible) for o in objs)
        if all(visible):
            drawn = None
        else:
            drawn = np.concatenate([np.arange(g.fslices[k].start, g.fslices[k].stop)
                                    for k in range(len(objs)) if visible[k]] or [np.zeros(0, int)])
        return _Posed(poses=tuple(o.pose.copy() for o in objs), visible=visible, sky=world.sky,
                      world_vertices=Vw, face_rgb=rgb, faces_drawn=drawn)

    def _keys(self, n: int, purpose: str = "frame") -> np.ndarray:
        """A key buffer of n pixels kept between frames (one per purpose)."""
        buf = self._buffers.get((purpose, n))
        if buf is None:
            buf = self._buffers[(purpose, n)] = np.empty(n, dtype=np.uint64)
        return buf

    def _rays(self, camera: Camera) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The sky's per-pixel terms (float32, cached per image size and focal length):
        x_j (W,), y_i (H,) and ``255 / |(x_j, y_i, 1)|`` (H, W)."""
        key = (camera.width, camera.height, camera.focal_px)
        rays = self._sky_rays.get(key)
        if rays is None:
            f, (cx, cy) = camera.focal_px, camera.principal_point
            xn = (np.arange(camera.width) + 0.5 - cx) / f
            yn = (np.arange(camera.height) + 0.5 - cy) / f
            inv_len = 1.0 / np.sqrt(xn[None, :] ** 2 + yn[:, None] ** 2 + 1.0)
            rays = self._sky_rays[key] = (xn.astype(np.float32), yn.astype(np.float32),
                                          (inv_len * (_SKY_LEVELS - 1)).astype(np.float32))
        return rays

    def _sky_levels(self, camera: Camera, row0: int, row1: int) -> np.ndarray:
        """Sky gradient level 0..255 of the pixels of rows row0..row1-1 (int array):
        ``255 * max(0, sin(elevation))`` of each pixel's ray in the world.

        The ray of pixel (i, j) is ``R (x_j, y_i, 1)`` (camera axes to world), so the
        sine of its elevation is ``(R[2,0] x_j + R[2,1] y_i + R[2,2]) / |(x_j, y_i, 1)|``.
        """
        xn, yn, scaled_inv_len = self._rays(camera)
        r = camera.pose[2, :3].astype(np.float32)   # world z of the camera axes
        level = r[0] * xn[None, :] + (r[1] * yn[row0:row1, None] + r[2])
        level *= scaled_inv_len[row0:row1]
        np.clip(level, 0.0, _SKY_LEVELS - 1, out=level)
        level += 0.5
        return level.astype(np.intp)

    def _decode(self, keys: np.ndarray, camera: Camera, n_faces: int,
                id_table: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """depth (H, W) float32, colour-table row (H, W) intp and id (H, W) int32 of every
        pixel, from the keys (numpy). The two 32-bit halves of a key are the depth bits and
        the face; an empty pixel's key holds depth +inf and _NO_FACE, and its row is
        ``n_faces`` + its sky level."""
        H, W = camera.height, camera.width
        halves = keys.view(np.uint32).reshape(H, W, 2)
        depth = halves[:, :, _HI].view(np.float32).copy()
        index = halves[:, :, _LO].astype(np.intp)   # row of the colour and id tables
        sky = index == _NO_FACE
        sky_rows = np.flatnonzero(sky.any(axis=1))
        if len(sky_rows):                            # sky pixels index the gradient levels
            r0, r1 = sky_rows[0], sky_rows[-1] + 1
            levels = self._sky_levels(camera, r0, r1) + n_faces
            np.copyto(index[r0:r1], levels, where=sky[r0:r1])
        ids = np.empty((H, W), dtype=np.int32)
        np.take(id_table, index, out=ids, mode="clip")
        return depth, index, ids

    def _rasterise_compiled(self, kernels, posed: _Posed, g: _Geometry, camera: Camera,
                            keys: np.ndarray) -> "_Spans | None":
        """:func:`_rasterise` by :func:`.raster_kernels.rasterise` (the span buffer kept
        between frames, grown and the frame drawn again when it overflows)."""
        drawn = posed.faces_drawn
        face_idx = np.zeros(0, np.int64) if drawn is None else drawn.astype(np.int64, copy=False)
        R = np.ascontiguousarray(camera.pose[:3, :3], dtype=np.float64)
        t = np.ascontiguousarray(camera.pose[:3, 3], dtype=np.float64)
        while True:
            buf = self._buffers.get(("spans", 0))
            if buf is None:
                buf = self._buffers[("spans", 0)] = np.empty((1 << 14, 4), dtype=np.int64)
            keys.fill(_EMPTY)
            n = kernels.rasterise(keys, posed.world_vertices, g.faces, face_idx, drawn is None, g.face_closed,
                                  R, t, float(camera.focal_px), camera.width, camera.height,
                                  float(camera.near), float(camera.far), buf)
            if n <= len(buf):
                break
            self._buffers[("spans", 0)] = np.empty((2 * n, 4), dtype=np.int64)
        if n == 0:
            return None
        sp = buf[:n]
        return _Spans(sp[:, 0].copy(), sp[:, 1].copy(), sp[:, 2].copy(), sp[:, 3].astype(np.uint32))

    def _decode_compiled(self, kernels, keys: np.ndarray, camera: Camera, n_faces: int,
                         id_table: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """:meth:`_decode` in one compiled pass (:func:`.raster_kernels.decode_keys`)."""
        H, W = camera.height, camera.width
        xn, yn, scaled_inv_len = self._rays(camera)
        r = camera.pose[2, :3].astype(np.float32)
        depth = np.empty((H, W), dtype=np.float32)
        index = np.empty((H, W), dtype=np.intp)
        ids = np.empty((H, W), dtype=np.int32)
        kernels.decode_keys(keys, W, H, n_faces, xn, yn, scaled_inv_len, r[0], r[1], r[2], id_table,
                            depth, index, ids)
        return depth, index, ids

    def _tables(self, world: World, g: _Geometry, posed: _Posed) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Colour (F + 256, 3), id (F + 256,) and packed colour (:func:`_colour_words`) tables:
        the faces, then the sky levels."""
        cached = self._table_cache
        if cached is None or cached[0] is not posed or cached[1] != world.sky:
            rgb = np.concatenate([posed.face_rgb, _sky_gradient(world.sky)])
            ids = np.concatenate([g.face_object, np.full(_SKY_LEVELS, -1, np.int32)])
            cached = self._table_cache = (posed, world.sky, rgb, ids, _colour_words(rgb))
        return cached[2], cached[3], cached[4]

    def _compiled(self):
        """:mod:`.raster_kernels` when this frame uses them, else None (the numpy path)."""
        if self.kernels == "numpy":
            return None
        required = self.kernels == "compiled"
        return _COMPILED.get(wait=required, required=required)

    def warm_up(self) -> bool:
        """Load the compiled loops now (a program that times its frames calls this first);
        True when they are in use (False: ``kernels="numpy"`` or no numba)."""
        return self.kernels != "numpy" and _COMPILED.get(wait=True, required=self.kernels == "compiled") is not None

    # --------------------------------------------------------------- render
    def reset(self) -> None:
        """Nothing to forget between flights (the caches follow the world they were made for)."""

    def render(self, world: World, camera: Camera, effects: Effects | None = None) -> Frame:
        """Render ``world`` seen by ``camera``; see the module docstring for the steps."""
        if not isinstance(world, World):
            raise ValueError(f"render needs a matfly_core.scenario.world.World as world, got {type(world).__name__}")
        if not isinstance(camera, Camera):
            raise ValueError(f"render needs a matfly_core.rendering.camera.Camera as camera, got {type(camera).__name__}")
        if effects is not None and not isinstance(effects, Effects):
            raise ValueError(f"effects must be None or a matfly_core.rendering.render.Effects, got {type(effects).__name__}")
        g, posed = self._scene(world)
        H, W = camera.height, camera.width
        keys = self._keys(H * W)
        kernels = self._compiled()
        if kernels is not None:
            spans = self._rasterise_compiled(kernels, posed, g, camera, keys)
        else:
            spans = _rasterise(posed.world_vertices, g.faces, posed.faces_drawn, g.face_closed, camera, keys)
        rgb_table, id_table, words = self._tables(world, g, posed)
        if kernels is not None:
            depth, index, ids = self._decode_compiled(kernels, keys, camera, g.faces.shape[1], id_table)
        else:
            depth, index, ids = self._decode(keys, camera, g.faces.shape[1], id_table)
        look = world.ground_look
        if look is not None:                         # the ground's texture: extra colour rows
            from .ground_look import textured_index
            index, textured = textured_index(index, rgb_table, g.face_object, world, look)
            if textured is not rgb_table:
                rgb_table, words = textured, None   # packed below, where the numpy path needs it
        if kernels is not None:
            rgb = np.empty((H, W, 3), dtype=np.uint8)
            kernels.lookup_rgb(np.ascontiguousarray(rgb_table), index, rgb)
        else:
            rgb = _colour_pixels(_colour_words(rgb_table) if words is None else words, index)
        if look is not None:                         # the cars' shadows on the ground (RGB only)
            from .ground_look import apply_ground_look
            rgb = apply_ground_look(rgb, depth, ids, camera, world, look)
        if effects is not None and effects.active:
            rgb = effects.apply(rgb)

        def solo_count(object_id: int) -> int:
            """Pixels of ``object_id`` drawn alone (same snapshot, same camera): the union of
            its own spans of this frame, which do not depend on the other triangles."""
            k = np.flatnonzero(g.object_ids == object_id)
            if len(k) == 0 or not posed.visible[k[0]] or spans is None:
                return 0                        # not in the world, hidden, or nothing drawn
            return spans.covered_pixels(g.fslices[k[0]], W)

        return Frame(rgb, depth, ids, camera, solo_count)


#: the rasteriser's compiled loops: built ahead of time (given at once), else loaded in the background
#: on the first frame (about a second: numba's import and its cache; meanwhile numpy draws the same bits)
_COMPILED = BackgroundModule(f"{__package__}.raster_kernels", ahead_of_time=ahead_of_time.load)


def _colour_words(rgb_table: np.ndarray) -> np.ndarray:
    """The colour table (rows, 3) uint8 as one 32-bit word a row (its RGB and a zero byte)."""
    words = np.zeros((len(rgb_table), 4), dtype=np.uint8)
    words[:, :3] = rgb_table
    return words.view(np.uint32).reshape(-1)


def _colour_pixels(words: np.ndarray, index: np.ndarray) -> np.ndarray:
    """(H, W, 3) uint8 image of the colour-table rows ``index`` (H, W), the table packed by
    :func:`_colour_words`: each pixel is looked up as one word, then OpenCV drops the fourth
    byte: the same pixels as ``rgb_table[index]``, six times faster than numpy's three-byte
    rows."""
    packed = np.take(words, index, mode="clip")
    return cv2.cvtColor(packed.view(np.uint8).reshape(*index.shape, 4), cv2.COLOR_RGBA2RGB)


def _sky_gradient(sky) -> np.ndarray:
    """(256, 3) uint8 colours from the horizon (level 0) to the zenith (level 255), read-only."""
    return _gradient(tuple(float(v) for v in sky.horizon), tuple(float(v) for v in sky.zenith))


@functools.lru_cache(maxsize=32)
def _gradient(horizon: tuple, zenith: tuple) -> np.ndarray:
    t = np.linspace(0.0, 1.0, _SKY_LEVELS)[:, None]
    h = np.asarray(horizon, dtype=float)
    z = np.asarray(zenith, dtype=float)
    g = np.clip(np.rint(h + t * (z - h)), 0, 255).astype(np.uint8)
    g.flags.writeable = False
    return g


_DEFAULT = Renderer()


def tune_malloc() -> bool:
    """Ask glibc to keep freed memory in the process (Linux; returns True when applied).

    Each frame allocates and frees some large temporary arrays (the fragments). By
    default glibc hands such memory back to the operating system, and the next frame
    pays page faults to get it again; keeping it (raising ``M_MMAP_THRESHOLD`` and
    ``M_TRIM_THRESHOLD`` to 1 GiB, like the environment variables
    ``MALLOC_MMAP_THRESHOLD_`` / ``MALLOC_TRIM_THRESHOLD_``) renders faster. The cost:
    the process keeps its peak heap size. Call it once in programs that render many
    frames (benchmarks, dataset generation); it changes the whole process.
    """
    import ctypes
    try:
        libc = ctypes.CDLL("libc.so.6")
        M_TRIM_THRESHOLD, M_MMAP_THRESHOLD = -1, -3
        ok = libc.mallopt(M_MMAP_THRESHOLD, 1 << 30) == 1
        return bool(ok and libc.mallopt(M_TRIM_THRESHOLD, 1 << 30) == 1)
    except (OSError, AttributeError):
        return False


def render(world: World, camera: Camera, effects: Effects | None = None) -> Frame:
    """Render ``world`` seen by ``camera`` into a :class:`Frame` (rgb, depth, ids).

    effects: optional :class:`Effects` (noise, blur, vignetting) applied to the RGB
    image only. Uses a shared :class:`Renderer`, which caches the world's arrays.
    """
    return _DEFAULT.render(world, camera, effects)
