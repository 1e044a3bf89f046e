"""The rasteriser as compiled loops (numba), with the numpy path's arithmetic, operation for operation.

:mod:`.render` draws a frame with numpy: a fixed number of whole-array passes over all the
triangles, then over all their rows, spans and fragments (``np.repeat`` of every span value,
a segmented ``arange``, the ``minimum.at`` z-buffer), then the decoding of the keys (depth,
face, sky level, id, colour). Here the same steps are loops, a triangle or a pixel at a time,
with the very same float64 and float32 operations in the same order (no fast-math, no fused
multiply-add), so the images are equal to the bit (``tests/test_raster_kernels.py`` compares
them with the numpy path on random views, clipped ones included, and on the book's flights):

- :func:`rasterise`, steps 1-9: vertices to the camera and their outcodes; per triangle the
  culling, the inverse-depth plane, the near-plane clipping; per row the span between the
  long and the short edge; per fragment k the inverse depth ``float32(k) * w_step + w_first``,
  the depth ``1 / that`` (float32) and the key ``bits(z) << 32 | face``, kept when it is
  smaller than the pixel's;
- :func:`decode_keys`, step 10: the key's halves give the depth and the face; a sky pixel's
  colour row is its gradient level ``255 max(0, sin(elevation))`` (float32, as
  :meth:`.render.Renderer._sky_levels`), then the id table is read;
- :func:`lookup_rgb`: the colour of every pixel's table row.

Compiled on first use and cached on disk beside this file (``make setup`` compiles them, as
it writes the library's bytecode: ``python -m matfly_core.rendering.raster_kernels``);
``nogil``, so another thread's work goes on meanwhile.
"""
from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["rasterise", "decode_keys", "lookup_rgb", "warm_up"]

_NO_FACE = np.uint64(0xFFFFFFFF)


@njit(cache=True, nogil=True)
def _span_rows(keys, u0, v0, u1, v1, u2, v2, pa, pb, pc, face, W, H, spans, count):  # pragma: no cover
    """Steps 6-9 for one screen triangle (corners in any order): its spans, depth-tested into
    ``keys`` and appended to ``spans`` (rows: row, j0, n_px, face) from row ``count`` on;
    returns the new count (past the capacity: counted, not stored)."""
    # 6. sort the corners by v (the sorting network of render._sort_by_v: swap when v[j] < v[i])
    if v1 < v0:
        u0, u1, v0, v1 = u1, u0, v1, v0
    if v2 < v1:
        u1, u2, v1, v2 = u2, u1, v2, v1
    if v1 < v0:
        u0, u1, v0, v1 = u1, u0, v1, v0
    r0 = np.ceil(v0 - 0.5)
    r0 = min(max(r0, 0.0), float(H))
    r1 = np.ceil(v2 - 0.5)
    r1 = min(max(r1, 0.0), float(H))
    ra, rb = np.int64(r0), np.int64(r1)
    if rb <= ra:
        return count
    umin = min(min(u0, u1), u2)
    umax = max(max(u0, u1), u2)
    if not (umax >= 0.5 and umin <= W - 0.5):
        return count
    s02 = (u2 - u0) / (v2 - v0)
    s01 = (u1 - u0) / (v1 - v0) if v1 > v0 else 0.0
    s12 = (u2 - u1) / (v2 - v1) if v2 > v1 else 0.0
    ws = np.float32(pa)
    low = np.uint64(face)
    scratch = np.empty(1, dtype=np.float32)
    bits = scratch.view(np.uint32)
    one = np.float32(1.0)
    cap = spans.shape[0]
    for row in range(ra, rb):
        # 7. the span [x_left, x_right) on the row's centre line, each edge from its upper end
        yc = row + 0.5
        x_long = u0 + (yc - v0) * s02
        if yc < v1:
            x_short = u0 + (yc - v0) * s01
        else:
            x_short = u1 + (yc - v1) * s12
        a = np.ceil(min(x_long, x_short) - 0.5)
        b = np.ceil(max(x_long, x_short) - 0.5)
        j0 = np.int64(min(max(a, 0.0), float(W)))
        j1 = np.int64(min(max(b, 0.0), float(W)))
        if j1 <= j0:
            continue
        if count < cap:
            spans[count, 0] = row
            spans[count, 1] = j0
            spans[count, 2] = j1 - j0
            spans[count, 3] = face
        count += 1
        # 8-9. the fragments: inverse depth linear along the span, the key's depth test
        wf = np.float32(pa * (j0 + 0.5) + pb * yc + pc)
        p0 = row * W + j0
        for k in range(j1 - j0):
            w = np.float32(k) * ws
            w = w + wf
            scratch[0] = one / w
            key = (np.uint64(bits[0]) << np.uint64(32)) | low
            p = p0 + k
            if key < keys[p]:
                keys[p] = key
    return count


@njit(cache=True, nogil=True)
def _cut(fx, fy, fz, bx, by, bz, near):  # pragma: no cover - compiled
    """The point where the edge front -> back crosses z = near, from the front end (render._cut)."""
    t = (fz - near) / (fz - bz)
    return fx + t * (bx - fx), fy + t * (by - fy), near


@njit(cache=True, nogil=True)
def rasterise(keys, Vw, faces, face_idx, all_faces, face_closed, R, t, f, W, H, near, far,
              spans):  # pragma: no cover - compiled
    """Steps 1-9 of :mod:`.render` for every triangle (``faces[:, face_idx]``, or all when
    ``all_faces``) of the world vertices ``Vw`` (3, V) seen from the camera at rotation ``R``,
    position ``t`` (world from camera), focal ``f`` px, image W x H, planes ``near``/``far``.

    The z-buffer goes into ``keys`` (already filled with the empty key); the spans drawn into
    ``spans`` (capacity, 4): row, first column, pixels, face. Returns the number of spans
    (more than the capacity: the caller grows ``spans`` and draws again)."""
    cx, cy = 0.5 * W, 0.5 * H
    n_vert = Vw.shape[1]
    P = np.empty((3, n_vert))
    UV = np.empty((2, n_vert))
    code = np.empty(n_vert, dtype=np.uint8)
    kx, ky = cx / f, cy / f
    for i in range(n_vert):
        # 1. to the camera frame and the pixels (written as render._rasterise writes them)
        dx, dy, dz = Vw[0, i] - t[0], Vw[1, i] - t[1], Vw[2, i] - t[2]
        X = R[0, 0] * dx + R[1, 0] * dy + R[2, 0] * dz
        Y = R[0, 1] * dx + R[1, 1] * dy + R[2, 1] * dz
        Z = R[0, 2] * dx + R[1, 2] * dy + R[2, 2] * dz
        P[0, i], P[1, i], P[2, i] = X, Y, Z
        if Z != 0.0:
            UV[0, i] = f * X / Z + cx
            UV[1, i] = f * Y / Z + cy
        else:
            UV[0, i] = 0.0
            UV[1, i] = 0.0
        # 2. the outcode: one bit per frustum plane the vertex is outside of
        kxz, kyz = kx * Z, ky * Z
        c = 0
        if Z < near:
            c |= 1
        if Z > far:
            c |= 2
        if X > kxz:
            c |= 4
        if X < -kxz:
            c |= 8
        if Y > kyz:
            c |= 16
        if Y < -kyz:
            c |= 32
        code[i] = c
    n_tri = faces.shape[1] if all_faces else len(face_idx)
    count = 0
    for n in range(n_tri):
        fi = n if all_faces else face_idx[n]
        i0, i1, i2 = faces[0, fi], faces[1, fi], faces[2, fi]
        if (code[i0] & code[i1] & code[i2]) != 0:
            continue
        # the plane n . p = d of the triangle (camera frame)
        x0, y0, z0 = P[0, i0], P[1, i0], P[2, i0]
        ax, ay, az = P[0, i1] - x0, P[1, i1] - y0, P[2, i1] - z0
        bx, by, bz = P[0, i2] - x0, P[1, i2] - y0, P[2, i2] - z0
        nx = ay * bz - az * by
        ny = az * bx - ax * bz
        nz = ax * by - ay * bx
        d = nx * x0 + ny * y0 + nz * z0
        if d == 0.0 or (face_closed[fi] and d > 0.0):
            continue
        # 5. the inverse-depth plane 1/z = pa u + pb v + pc
        pa = nx / (f * d)
        pb = ny / (f * d)
        pc = nz / d - pa * cx - pb * cy
        if ((code[i0] | code[i1] | code[i2]) & 1) == 0:
            count = _span_rows(keys, UV[0, i0], UV[1, i0], UV[0, i1], UV[1, i1], UV[0, i2], UV[1, i2],
                               pa, pb, pc, fi, W, H, spans, count)
            continue
        # 3. near-plane clipping (render._clip_near): rotate so that the odd corner comes first
        b0, b1, b2 = P[2, i0] < near, P[2, i1] < near, P[2, i2] < near
        one = (np.int64(b0) + np.int64(b1) + np.int64(b2)) == 1
        if one:
            odd = 0 if b0 else (1 if b1 else 2)
        else:
            odd = 0 if not b0 else (1 if not b1 else 2)
        ia, ib, ic = (i0, i1, i2) if odd == 0 else ((i1, i2, i0) if odd == 1 else (i2, i0, i1))
        Ax, Ay, Az = P[0, ia], P[1, ia], P[2, ia]
        Bx, By, Bz = P[0, ib], P[1, ib], P[2, ib]
        Cx, Cy, Cz = P[0, ic], P[1, ic], P[2, ic]
        if one:            # A behind: the quadrilateral P, B, C, Q as (P, B, C) and (P, C, Q)
            px, py, pz = _cut(Bx, By, Bz, Ax, Ay, Az, near)
            qx, qy, qz = _cut(Cx, Cy, Cz, Ax, Ay, Az, near)
            count = _span_rows(keys, f * px / pz + cx, f * py / pz + cy, f * Bx / Bz + cx, f * By / Bz + cy,
                               f * Cx / Cz + cx, f * Cy / Cz + cy, pa, pb, pc, fi, W, H, spans, count)
            count = _span_rows(keys, f * px / pz + cx, f * py / pz + cy, f * Cx / Cz + cx, f * Cy / Cz + cy,
                               f * qx / qz + cx, f * qy / qz + cy, pa, pb, pc, fi, W, H, spans, count)
        else:              # B and C behind: the triangle A, P, Q
            px, py, pz = _cut(Ax, Ay, Az, Bx, By, Bz, near)
            qx, qy, qz = _cut(Ax, Ay, Az, Cx, Cy, Cz, near)
            count = _span_rows(keys, f * Ax / Az + cx, f * Ay / Az + cy, f * px / pz + cx, f * py / pz + cy,
                               f * qx / qz + cx, f * qy / qz + cy, pa, pb, pc, fi, W, H, spans, count)
    return count


@njit(cache=True, nogil=True)
def decode_keys(keys, width, height, n_faces, sky_x, sky_y, sky_scale, r0, r1, r2, id_table,
                depth, index, ids):  # pragma: no cover - compiled
    """Split ``keys`` (H*W,) into ``depth`` (H, W) float32, ``index`` (H, W) intp (the
    colour-table row: the face, or ``n_faces`` + the sky level) and ``ids`` (H, W) int32.

    sky_x (W,), sky_y (H,), sky_scale (H, W): the rays' float32 terms of
    :meth:`.render.Renderer._sky_levels`; r0, r1, r2: the world z of the camera's axes
    (float32)."""
    scratch = np.empty(1, dtype=np.uint32)
    as_float = scratch.view(np.float32)
    top = np.float32(255.0)
    zero = np.float32(0.0)
    half = np.float32(0.5)
    for i in range(height):
        row_term = r1 * sky_y[i] + r2
        for j in range(width):
            key = keys[i * width + j]
            scratch[0] = np.uint32(key >> np.uint64(32))
            depth[i, j] = as_float[0]
            low = key & _NO_FACE
            if low == _NO_FACE:
                level = r0 * sky_x[j] + row_term
                level = level * sky_scale[i, j]
                if level < zero:
                    level = zero
                elif level > top:
                    level = top
                level = level + half
                row = n_faces + np.intp(level)
            else:
                row = np.intp(low)
            index[i, j] = row
            ids[i, j] = id_table[row]


@njit(cache=True, nogil=True)
def lookup_rgb(table, index, rgb):  # pragma: no cover - compiled
    """``rgb[i, j] = table[index[i, j]]`` for a (rows, 3) uint8 table (rows clipped, as
    ``np.take(..., mode="clip")``)."""
    last = table.shape[0] - 1
    for i in range(index.shape[0]):
        for j in range(index.shape[1]):
            r = index[i, j]
            if r < 0:
                r = 0
            elif r > last:
                r = last
            rgb[i, j, 0] = table[r, 0]
            rgb[i, j, 1] = table[r, 1]
            rgb[i, j, 2] = table[r, 2]


def warm_up() -> None:
    """Call every loop once on a 2 x 1 frame, with the types :mod:`.render` passes, so that
    they are compiled (or loaded from the cache) before the first real frame."""
    keys = np.full(2, np.uint64(0xFFFFFFFF) | (np.uint64(np.float32(np.inf).view(np.uint32)) << np.uint64(32)))
    vertices = np.array([[-1.0, 1.0, 0.0], [-1.0, -1.0, 1.0], [2.0, 2.0, 2.0]])   # one triangle 2 m ahead
    for face_idx, every in ((np.zeros(0, np.int64), True), (np.zeros(1, np.int64), False)):
        rasterise(keys, vertices, np.array([[0], [1], [2]], dtype=np.int32), face_idx, every, np.zeros(1, np.bool_),
                  np.eye(3), np.zeros(3), 1.0, 2, 1, 0.1, 100.0, np.empty((4, 4), np.int64))
    depth, index, ids = np.empty((1, 2), np.float32), np.empty((1, 2), np.intp), np.empty((1, 2), np.int32)
    decode_keys(keys, 2, 1, 1, np.zeros(2, np.float32), np.zeros(1, np.float32), np.ones((1, 2), np.float32),
                np.float32(0.0), np.float32(0.0), np.float32(1.0), np.zeros(257, np.int32), depth, index, ids)
    lookup_rgb(np.zeros((257, 3), np.uint8), index, np.empty((1, 2, 3), np.uint8))


if __name__ == "__main__":          # `python -m matfly_core.rendering.raster_kernels`: compile into the cache
    from matfly_core.rendering import raster_kernels   # the library's module, not this __main__ copy
    raster_kernels.warm_up()
