"""Tests of the software rasteriser (matfly_core.rendering.render).

Independent references used here:
- ``Camera.project`` (the pinhole equations) for where an object must appear;
- ``Camera.unproject`` and the analytic ray-plane intersection for depth;
- a brute-force per-pixel point-in-triangle test (a second implementation) for coverage;
- a separate Sutherland-Hodgman near-plane clipper for the hull of clipped triangles;
- the sky's definition (horizon/zenith colours) for the gradient.
"""
from __future__ import annotations

import numpy as np
import pytest
import trimesh
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from matfly_core.rendering.camera import Camera, CameraMount
from matfly_core.common.frames import euler_zyx_to_matrix, pose_from_xyz_euler, transform
from matfly_core.rendering.render import Effects, Frame, Renderer, render
from matfly_core.scenario.world import Sky, World

CAR = (4.7, 1.8, 1.45)


# ----------------------------------------------------------------- helpers
def triangle_mesh(vertices, faces=((0, 1, 2),)) -> trimesh.Trimesh:
    return trimesh.Trimesh(np.asarray(vertices, float), np.asarray(faces), process=False)


def ground_grid(half: float = 200.0, n: int = 8) -> trimesh.Trimesh:
    """A flat square grid at z = 0 (shared edges), counter-clockwise seen from above."""
    xs = np.linspace(-half, half, n + 1)
    X, Y = np.meshgrid(xs, xs, indexing="ij")
    verts = np.c_[X.ravel(), Y.ravel(), np.zeros(X.size)]
    a = (np.arange(n)[:, None] * (n + 1) + np.arange(n)[None, :]).ravel()
    faces = np.concatenate([np.c_[a, a + n + 1, a + n + 2], np.c_[a, a + n + 2, a + 1]])
    return trimesh.Trimesh(verts, faces, process=False)


def box_world() -> World:
    """Ground plus a box 'car' at the origin and a few other boxes away from it."""
    w = World()
    w.add("ground", ground_grid(), kind="ground", closed=False, color=(80, 140, 60))
    w.add("car", trimesh.creation.box(CAR), pose_from_xyz_euler(0, 0, CAR[2] / 2), kind="car",
          color=(30, 80, 200))
    w.add("shed", trimesh.creation.box((3, 3, 3)), pose_from_xyz_euler(30, 15, 1.5), color=(150, 90, 60))
    w.add("shed2", trimesh.creation.box((2, 6, 2)), pose_from_xyz_euler(-30, -20, 1.0), color=(160, 160, 160))
    return w


def pixel_box_of_points(uv: np.ndarray) -> tuple[float, float, float, float]:
    """(x0, y0, x1, y1) continuous extent of projected points."""
    return uv[:, 0].min(), uv[:, 1].min(), uv[:, 0].max(), uv[:, 1].max()


def assert_box_matches(frame: Frame, oid: int, verts: np.ndarray, tol: float = 1.5) -> None:
    uv, depth = frame.camera.project(verts)
    assert np.all(depth > frame.camera.near)
    x0, y0, x1, y1 = pixel_box_of_points(uv)
    box = frame.bbox(oid)
    assert box is not None
    x, y, w, h = box
    # the pixels' box spans [x, x + w) in continuous coordinates
    assert abs(x - x0) <= tol and abs(y - y0) <= tol, (box, (x0, y0, x1, y1))
    assert abs(x + w - x1) <= tol and abs(y + h - y1) <= tol, (box, (x0, y0, x1, y1))


# ---------------------------------------------------------------- geometry
@pytest.mark.parametrize("eye, size", [((-15.0, 0.0, 4.0), (320, 240)), ((-8.0, 6.0, 3.0), (400, 300)),
                                       ((5.0, -9.0, 6.0), (320, 240)), ((9.0, 2.0, 1.2), (640, 480))])
def test_car_box_matches_projected_vertices(eye, size):
    """Reference: Camera.project of the car mesh's vertices (nothing hides the car)."""
    w = box_world()
    cam = Camera(*size).look_at(eye, (0.0, 0.0, 0.7))
    frame = render(w, cam)
    oid = w.object_ids["car"]
    assert frame.visible_fraction(oid) == pytest.approx(1.0)
    assert_box_matches(frame, oid, w.world_vertices("car"))


def test_drone_start_view_box_and_mount():
    """The drone's start pose (4 m up, 15 m behind the car) through the camera mount."""
    w = box_world()
    cam = CameraMount().place(Camera(400, 300), pose_from_xyz_euler(-15, 0, 4))
    frame = render(w, cam)
    oid = w.object_ids["car"]
    assert_box_matches(frame, oid, w.world_vertices("car"))
    x, y, bw, bh = frame.bbox(oid)
    assert abs(x + bw / 2 - 200) < 3                       # centred horizontally (yaw 0)


def test_default_world_car_box():
    """Same check on the book's default world (skipped while matfly_core.scenario.scene is missing)."""
    pytest.importorskip("matfly_core.scenario.scene")
    from matfly_core.scenario.scene import default_world
    w = default_world(0)
    oid = w.object_ids["car"]
    for pose in (pose_from_xyz_euler(-15, 0, 4), pose_from_xyz_euler(-10, 5, 3, yaw=-0.4)):
        cam = CameraMount().place(Camera(400, 300), pose)
        frame = render(w, cam)
        assert frame.visible_fraction(oid) > 0.99   # nothing hides the car from here
        assert_box_matches(frame, oid, w.world_vertices("car"))


def test_ground_pixels_back_project_to_z0():
    """Reference: Camera.unproject of frame.depth; ground points must have z = 0 (1 cm)."""
    w = box_world()
    for cam in (CameraMount().place(Camera(320, 240), pose_from_xyz_euler(-15, 0, 4)),
                Camera(320, 240).look_at((-40, 30, 12), (20, -10, 0))):
        frame = render(w, cam)
        ground = frame.ids == w.object_ids["ground"]
        assert ground.sum() > 1000
        pts = cam.unproject(frame.depth)[ground]
        assert np.abs(pts[:, 2]).max() < 0.01


def test_default_world_ground_back_projects():
    pytest.importorskip("matfly_core.scenario.scene")
    from matfly_core.scenario.scene import default_world
    w = default_world(0)
    cam = CameraMount().place(Camera(320, 240), pose_from_xyz_euler(-15, 0, 4))
    frame = render(w, cam)
    ground = frame.ids == w.object_ids["ground"]
    assert ground.sum() > 100
    assert np.abs(cam.unproject(frame.depth)[ground][:, 2]).max() < 0.01


# ---------------------------------------------------------------- coverage
def brute_force_coverage(uv: np.ndarray, width: int, height: int) -> np.ndarray:
    """Second implementation: every pixel centre tested against the three edge functions."""
    jj, ii = np.meshgrid(np.arange(width) + 0.5, np.arange(height) + 0.5)
    e = []
    for k in range(3):
        a, b = uv[k], uv[(k + 1) % 3]
        e.append((b[0] - a[0]) * (ii - a[1]) - (b[1] - a[1]) * (jj - a[0]))
    e = np.stack(e)
    return np.all(e > 0, axis=0) | np.all(e < 0, axis=0)


def test_single_triangle_coverage_equals_brute_force():
    rng = np.random.default_rng(7)
    cam = Camera(96, 72)                      # identity pose: camera frame = world frame
    renderer = Renderer()
    for _ in range(60):
        z = rng.uniform(1.0, 20.0, 3)
        xy = rng.uniform(-0.6, 0.6, (3, 2)) * z[:, None]
        verts = np.c_[xy, z]
        w = World()
        w.add("t", triangle_mesh(verts), closed=False, color=(200, 200, 200))
        frame = renderer.render(w, cam)
        uv, _ = cam.project(verts)
        expected = brute_force_coverage(uv, cam.width, cam.height)
        np.testing.assert_array_equal(frame.ids == 0, expected)


def test_shared_edges_are_watertight():
    """Two triangles of a quad: every pixel of the quad exactly once (no crack, no double)."""
    rng = np.random.default_rng(3)
    cam = Camera(80, 60)
    for _ in range(20):
        angles = np.sort(rng.uniform(0, 2 * np.pi, 4))           # on a circle: convex
        centre, radius = rng.uniform(-1, 1, 2), rng.uniform(0.5, 2.5)
        quad = np.c_[centre + radius * np.c_[np.cos(angles), np.sin(angles)], np.full(4, 5.0)]
        w = World()
        w.add("a", triangle_mesh(quad[[0, 1, 2]]), closed=False, color=(255, 0, 0))
        w.add("b", triangle_mesh(quad[[0, 2, 3]]), closed=False, color=(0, 255, 0))
        frame = render(w, cam)
        covered = int((frame.ids >= 0).sum())
        assert frame.unoccluded_pixel_count(0) + frame.unoccluded_pixel_count(1) == covered


def test_no_cracks_in_ground_grid_clipped_at_near_plane():
    """A level camera 2 m over a grid: every pixel below the horizon is ground."""
    w = World()
    w.add("ground", ground_grid(500.0, 20), closed=False, color=(90, 150, 70))
    cam = CameraMount(tilt_deg=0.0).place(Camera(160, 120), pose_from_xyz_euler(3.3, -7.1, 2.0, yaw=0.3))
    frame = render(w, cam)
    rows_below = np.arange(cam.height) + 0.5 > cam.height / 2 + 1
    assert np.all(frame.ids[rows_below] == 0)


# --------------------------------------------------------------- occlusion
def test_near_box_hides_far_box():
    w = World()
    w.add("far", trimesh.creation.box((4, 4, 4)), pose_from_xyz_euler(0, 0, 20), color=(255, 0, 0))
    w.add("near", trimesh.creation.box((1, 1, 1)), pose_from_xyz_euler(0, 0, 10), color=(0, 0, 255))
    cam = Camera(120, 90)              # at the origin looking along +Z of the world
    frame = render(w, cam)
    near_id, far_id = w.object_ids["near"], w.object_ids["far"]
    assert frame.ids[45, 60] == near_id
    assert frame.depth[45, 60] == pytest.approx(9.5, abs=1e-4)
    assert frame.pixel_count(far_id) > 0
    # the far box is drawn only outside the near box's silhouette
    assert frame.visible_fraction(far_id) < 0.9
    alone = World()
    alone.add("far", trimesh.creation.box((4, 4, 4)), pose_from_xyz_euler(0, 0, 20), color=(255, 0, 0))
    far_alone = render(alone, cam).ids == 0
    both = (frame.ids == near_id) & far_alone
    assert both.sum() > 0 and frame.unoccluded_pixel_count(far_id) == far_alone.sum()


def test_intersecting_planes_exact_depth():
    """Two crossing planes: each pixel shows the nearer one, depth = ray-plane intersection."""
    w = World()
    big = 50.0
    # plane A: z = 10 + 0.5 x ; plane B: z = 10 - 0.3 y (both facing the camera)
    sq = np.array([[-big, -big], [big, -big], [big, big], [-big, big]])
    a = np.c_[sq, 10 + 0.5 * sq[:, 0]]
    b = np.c_[sq, 10 - 0.3 * sq[:, 1]]
    w.add("A", triangle_mesh(a, [[0, 1, 2], [0, 2, 3]]), closed=False, color=(255, 0, 0))
    w.add("B", triangle_mesh(b, [[0, 1, 2], [0, 2, 3]]), closed=False, color=(0, 255, 0))
    cam = Camera(100, 80)
    frame = render(w, cam)
    rays = cam.pixel_rays()                         # z = 1 directions
    za = 10 / (1 - 0.5 * rays[..., 0])
    zb = 10 / (1 + 0.3 * rays[..., 1])
    za[za <= 0], zb[zb <= 0] = np.inf, np.inf
    expect = np.minimum(za, zb)
    np.testing.assert_allclose(frame.depth, expect, rtol=2e-5)
    clear = np.abs(za - zb) > 1e-3 * expect
    np.testing.assert_array_equal(frame.ids[clear], np.where(za < zb, 0, 1)[clear])


# ----------------------------------------------------------- near plane, culling
def test_ground_behind_camera_is_clipped_with_correct_depth():
    """A plane passing behind a level camera 2 m up: depth = 2 f / (v - cy) (analytic)."""
    w = World()
    w.add("ground", triangle_mesh([[-1e5, -1e5, 0], [1e5, -1e5, 0], [0, 1e5, 0]]), closed=False,
          color=(100, 100, 100))
    cam = CameraMount(tilt_deg=0.0, offset=(0, 0, 0)).place(Camera(200, 150), pose_from_xyz_euler(0, 0, 2))
    frame = render(w, cam)
    v = np.arange(cam.height) + 0.5
    below = v > cam.height / 2
    expect = 2.0 * cam.focal_px / (v[below] - cam.height / 2)
    got = frame.depth[below]
    np.testing.assert_allclose(got, np.repeat(expect[:, None], cam.width, axis=1), rtol=1e-5)
    assert np.all(np.isinf(frame.depth[~below]))
    assert np.all(got >= cam.near)


def test_back_faces_culled_only_for_closed_meshes():
    inside = Camera(80, 60)                         # at the centre of a 10 m box
    for closed, expect_drawn in ((True, False), (False, True)):
        w = World()
        w.add("room", trimesh.creation.box((10, 10, 10)), closed=closed, color=(120, 120, 120))
        frame = render(w, inside)
        assert bool((frame.ids == 0).all()) is expect_drawn
        assert bool((frame.ids == -1).all()) is not expect_drawn


def test_open_mesh_two_sided_shading():
    sky = Sky(sun_direction=(0, 0, -1), ambient=0.2)       # the sun straight under us
    tri = [[-5, -5, 10], [5, -5, 10], [0, 5, 10]]
    cam = Camera(60, 40)
    for order, closed in (([0, 1, 2], False), ([0, 2, 1], False)):
        w = World(sky)
        w.add("t", triangle_mesh(tri, [order]), closed=closed, color=(200, 100, 0))
        frame = render(w, cam)
        # the face normal is +-z in the world: |n . sun| = 1 either way
        assert tuple(frame.rgb[20, 30]) == (200, 100, 0)


def test_lambert_shading_of_closed_box():
    sky = Sky(sun_direction=(0, 0, 1), ambient=0.4)
    w = World(sky)
    w.add("box", trimesh.creation.box((2, 2, 2)), pose_from_xyz_euler(0, 0, 0), color=(100, 200, 50))
    cam = Camera(100, 100).look_at((3, 0.5, 6), (0, 0, 0))
    frame = render(w, cam)
    colours = {tuple(c) for c in frame.rgb[frame.ids == 0]}
    assert (100, 200, 50) in colours                # top face, n . sun = 1
    assert (40, 80, 20) in colours                  # side faces, n . sun = 0 -> ambient only


# --------------------------------------------------------------------- sky
def test_sky_gradient_any_tilt():
    sky = Sky(horizon=(200, 220, 240), zenith=(20, 60, 200))
    w = World(sky)
    w.add("speck", triangle_mesh([[1000, 0, -500], [1000, 1, -500], [1000, 0, -499]]), closed=False)
    up = Camera(64, 48).look_at((0, 0, 0), (0, 0, 10), up=(1, 0, 0))
    f_up = render(w, up)
    assert np.abs(f_up.rgb[24, 32].astype(int) - sky.zenith).max() <= 2
    level = CameraMount(tilt_deg=0.0, offset=(0, 0, 0)).place(Camera(64, 48), pose_from_xyz_euler(0, 0, 0))
    f_level = render(w, level)
    assert np.abs(f_level.rgb[40].astype(int) - sky.horizon).max() == 0          # below the horizon
    col = f_level.rgb[:24, 10].astype(int)
    assert np.all(np.diff(col[:, 0]) >= 0)        # brighter red towards the horizon
    # any tilt and roll: colour = horizon + max(0, sin(elevation of the ray)) (zenith - horizon)
    for roll, pitch in ((np.pi / 2, -0.3), (0.7, -0.9), (-2.0, 0.4)):
        cam = Camera(64, 48).with_pose(transform(euler_zyx_to_matrix(roll, pitch, 0.5)
                                                 @ np.array([[0, 0, 1], [-1, 0, 0], [0, -1, 0.0]])))
        d = cam.pixel_rays() @ cam.pose[:3, :3].T
        sin_elev = np.clip(d[..., 2] / np.linalg.norm(d, axis=-1), 0, 1)
        expect = np.array(sky.horizon) + sin_elev[..., None] * (np.array(sky.zenith) - np.array(sky.horizon))
        got = render(w, cam).rgb.astype(float)
        assert np.abs(got - expect).max() <= 1.0
    assert np.all(f_up.ids == -1) and np.all(np.isinf(f_up.depth))


# ------------------------------------------------------------ frame queries
def test_bbox_none_for_absent_object_and_hidden_object():
    w = box_world()
    cam = Camera(160, 120).look_at((0, 40, 5), (0, 80, 0))        # looking away from the car
    frame = render(w, cam)
    assert frame.bbox(w.object_ids["car"]) is None
    assert frame.pixel_count(w.object_ids["car"]) == 0
    assert frame.visible_fraction(w.object_ids["car"]) == 0.0
    assert frame.bbox(999) is None
    cam2 = Camera(160, 120).look_at((-15, 0, 4), (0, 0, 0.7))
    assert render(w, cam2).bbox(w.object_ids["car"]) is not None
    w.set_visible("car", False)
    assert render(w, cam2).bbox(w.object_ids["car"]) is None
    with pytest.raises(ValueError, match="object_id"):
        frame.bbox("car")


def test_visible_fraction_half_hidden():
    w = World()
    w.add("target", triangle_mesh([[-1, -1, 10], [1, -1, 10], [1, 1, 10], [-1, 1, 10]],
                                  [[0, 1, 2], [0, 2, 3]]), closed=False, color=(255, 0, 0))
    w.add("wall", triangle_mesh([[-3, -3, 5], [0, -3, 5], [0, 3, 5], [-3, 3, 5]],
                                [[0, 1, 2], [0, 2, 3]]), closed=False, color=(0, 0, 255))
    frame = render(w, Camera(200, 200))
    assert frame.visible_fraction(w.object_ids["target"]) == pytest.approx(0.5, abs=0.02)
    assert frame.visible_fraction(w.object_ids["wall"]) == 1.0


def test_moving_objects_updates_cached_render():
    w = box_world()
    r = Renderer()
    cam = Camera(160, 120).look_at((-15, 0, 4), (0, 0, 0.7))
    oid = w.object_ids["car"]
    x1 = r.render(w, cam).bbox(oid)[0]
    w.set_pose("car", pose_from_xyz_euler(0, 2, CAR[2] / 2))     # 2 m to the left
    f2 = r.render(w, cam)
    assert f2.bbox(oid)[0] < x1 - 5
    assert_box_matches(f2, oid, w.world_vertices("car"))
    w.add("extra", trimesh.creation.box((1, 1, 1)), pose_from_xyz_euler(-5, 0, 0.5))
    f3 = r.render(w, cam)
    assert f3.pixel_count(w.object_ids["extra"]) > 0


# ----------------------------------------------------------------- effects
def test_effects_off_by_default_and_seeded():
    w = box_world()
    cam = Camera(160, 120).look_at((-15, 0, 4), (0, 0, 0.7))
    plain = render(w, cam)
    again = render(w, cam, Effects())
    assert np.array_equal(plain.rgb, again.rgb)
    fx = Effects(noise_sigma=4.0, blur_sigma=0.8, vignetting=0.3, seed=5)
    a, b = render(w, cam, fx), render(w, cam, fx)
    assert np.array_equal(a.rgb, b.rgb)
    assert not np.array_equal(a.rgb, plain.rgb)
    assert not np.array_equal(render(w, cam, Effects(noise_sigma=4.0, seed=6)).rgb,
                              render(w, cam, Effects(noise_sigma=4.0, seed=5)).rgb)
    assert np.array_equal(a.depth, plain.depth) and np.array_equal(a.ids, plain.ids)
    # vignetting darkens the corners, not the centre
    v = render(w, cam, Effects(vignetting=0.5)).rgb.astype(int)
    assert v[0, 0].sum() < plain.rgb[0, 0].astype(int).sum()
    assert abs(v[60, 80].sum() - plain.rgb[60, 80].astype(int).sum()) <= 3


@pytest.mark.parametrize("kwargs, name", [({"noise_sigma": -1}, "noise_sigma"), ({"blur_sigma": np.nan}, "blur_sigma"),
                                          ({"vignetting": 2}, "vignetting"), ({"seed": -3}, "seed")])
def test_effects_bad_values(kwargs, name):
    with pytest.raises(ValueError, match=name):
        Effects(**kwargs)


# --------------------------------------------------------------- bad input
def test_bad_input_names_the_argument():
    w = box_world()
    with pytest.raises(ValueError, match="world"):
        render("not a world", Camera())
    with pytest.raises(ValueError, match="camera"):
        render(w, np.eye(4))
    with pytest.raises(ValueError, match="effects"):
        render(w, Camera(), effects={"noise_sigma": 1})


def test_frame_types():
    w = box_world()
    frame = render(w, Camera(64, 48).look_at((-15, 0, 4), (0, 0, 0)))
    assert frame.rgb.shape == (48, 64, 3) and frame.rgb.dtype == np.uint8 and frame.rgb.flags.c_contiguous
    assert frame.depth.shape == (48, 64) and frame.depth.dtype == np.float32
    assert frame.ids.shape == (48, 64) and frame.ids.dtype == np.int32
    assert np.all(np.isinf(frame.depth[frame.ids == -1]))
    assert np.all(np.isfinite(frame.depth[frame.ids >= 0]))


# ------------------------------------------------------ property tests (hypothesis)
NEAR = 0.05
PROP_CAM = Camera(48, 36, fov_deg=60.0, near=NEAR, far=1e7)


def clip_polygon_near(tri: np.ndarray, near: float) -> np.ndarray:
    """Sutherland-Hodgman: the part of a triangle (camera frame) with z >= near."""
    out = []
    for k in range(3):
        a, b = tri[k], tri[(k + 1) % 3]
        ina, inb = a[2] >= near, b[2] >= near
        if ina:
            out.append(a)
        if ina != inb:
            t = (near - a[2]) / (b[2] - a[2])
            p = a + t * (b - a)
            p[2] = near
            out.append(p)
    return np.array(out).reshape(-1, 3)


def distance_to_convex_polygon(points: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """Distance (px) of each point to the convex polygon ``poly`` (0 inside)."""
    if len(poly) == 1:
        return np.linalg.norm(points - poly[0], axis=1)
    crosses, dists = [], []
    for k in range(len(poly)):
        a, b = poly[k], poly[(k + 1) % len(poly)]
        e = b - a
        q = points - a
        crosses.append(e[0] * q[:, 1] - e[1] * q[:, 0])
        L2 = float(e @ e)
        t = np.clip((q @ e) / L2, 0, 1) if L2 > 0 else np.zeros(len(points))
        dists.append(np.linalg.norm(q - t[:, None] * e, axis=1))
    c = np.array(crosses)
    inside = np.all(c >= 0, axis=0) | np.all(c <= 0, axis=0)
    return np.where(inside, 0.0, np.min(dists, axis=0))


coord = st.floats(min_value=-1e4, max_value=1e4, allow_nan=False, allow_infinity=False)
depth_coord = st.floats(min_value=-50.0, max_value=1e4, allow_nan=False, allow_infinity=False)
vertex = st.tuples(coord, coord, depth_coord)


@st.composite
def triangles(draw):
    kind = draw(st.sampled_from(["random", "small", "tiny", "zero_area", "collinear", "huge",
                                 "crossing", "behind", "outside"]))
    v = np.array(draw(st.lists(vertex, min_size=3, max_size=3)), dtype=float)
    if kind == "small":
        v = v / 1e3 + np.array([0, 0, 5.0])
    elif kind == "tiny":
        c = np.array([draw(st.floats(-1, 1)), draw(st.floats(-1, 1)), draw(st.floats(0.5, 10))])
        v = c + (v / 1e4) * draw(st.sampled_from([1e-3, 1e-6, 1e-9]))
    elif kind == "zero_area":
        v[2] = v[draw(st.integers(0, 1))]
    elif kind == "collinear":
        t = draw(st.floats(-2, 2))
        v[2] = v[0] + t * (v[1] - v[0])
    elif kind == "huge":
        v = v * 1e3
    elif kind == "crossing":
        v[:, 2] = [draw(st.floats(-20, NEAR * 0.999)), draw(st.floats(NEAR, 50)),
                   draw(st.floats(-5, 50))]
    elif kind == "behind":
        v[:, 2] = -np.abs(v[:, 2]) - 0.01
    elif kind == "outside":
        v[:, 0] = np.abs(v[:, 0]) + 10 * np.abs(v[:, 2]) + 1
    return v


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(tri=triangles(), closed=st.booleans())
def test_property_pixels_inside_projected_hull(tri, closed):
    w = World()
    w.add("t", triangle_mesh(tri), closed=closed, color=(255, 255, 255))
    frame = render(w, PROP_CAM)
    covered = np.argwhere(frame.ids == 0)
    if len(covered) == 0:
        return
    poly = clip_polygon_near(tri, NEAR)
    assert len(poly) >= 3, "pixels drawn for a triangle entirely behind the near plane"
    uv, _ = PROP_CAM.project(poly)
    centres = covered[:, ::-1] + 0.5
    scale = 1.0 + np.abs(uv).max()
    dist = distance_to_convex_polygon(centres, uv)
    assert dist.max() <= 1e-6 + 1e-9 * scale, (kind_of(tri), dist.max())
    d = frame.depth[frame.ids == 0]
    assert np.all(np.isfinite(d)) and np.all(d >= NEAR * (1 - 1e-5))
    assert np.all(frame.ids[frame.ids != 0] == -1)


def kind_of(tri: np.ndarray) -> str:
    return f"triangle {tri.tolist()}"


def test_renderer_cache_across_worlds_and_sky_changes():
    """One Renderer, two worlds in turn, and a new sky: each frame as if rendered fresh."""
    a, b = box_world(), box_world()
    b.set_pose("car", pose_from_xyz_euler(0, -3, CAR[2] / 2))
    cam = Camera(160, 120).look_at((-15, 0, 4), (0, 0, 0.7))
    shared = Renderer()
    for _ in range(2):
        for w in (a, b):
            np.testing.assert_array_equal(shared.render(w, cam).rgb, Renderer().render(w, cam).rgb)
    a.sky = Sky(ambient=1.0)                      # fully ambient: faces show their base colour
    frame = shared.render(a, cam)
    assert tuple(frame.rgb[frame.ids == a.object_ids["car"]][0]) == (30, 80, 200)
    np.testing.assert_array_equal(frame.rgb, Renderer().render(a, cam).rgb)


def test_fragment_chunks_give_the_same_frame(monkeypatch):
    """Fragments are generated in chunks; tiny chunks must give the identical frame."""
    import matfly_core.rendering.render as render_module
    w = box_world()
    cam = CameraMount().place(Camera(160, 120), pose_from_xyz_euler(-15, 0, 4))
    whole = Renderer().render(w, cam)
    monkeypatch.setattr(render_module, "_CHUNK", 997)
    monkeypatch.setattr(render_module, "_ARANGES", [np.arange(0, dtype=np.int32),
                                                    np.arange(0, dtype=np.float32)])
    chunked = Renderer().render(w, cam)
    np.testing.assert_array_equal(whole.rgb, chunked.rgb)
    np.testing.assert_array_equal(whole.depth, chunked.depth)
    np.testing.assert_array_equal(whole.ids, chunked.ids)


def test_objects_beyond_far_plane_are_culled():
    w = World()
    w.add("box", trimesh.creation.box((10, 10, 10)), pose_from_xyz_euler(0, 0, 100))
    assert render(w, Camera(40, 30, far=50.0)).pixel_count(0) == 0
    assert render(w, Camera(40, 30, far=500.0)).pixel_count(0) > 0


def test_each_effect_against_an_independent_formula():
    """Blur: scipy.ndimage.gaussian_filter (truncate 3, mirrored edges); exposure and gamma:
    255 (g x / 255) ** gamma by hand; noise: its standard deviation; JPEG: OpenCV's own
    decoder round trip changes the image but keeps its mean."""
    from scipy import ndimage
    rng = np.random.default_rng(0)
    img = rng.integers(20, 235, (40, 50, 3)).astype(np.uint8)
    ref = np.stack([ndimage.gaussian_filter(img[..., c].astype(np.float64), 1.2, mode="mirror", truncate=3.0)
                    for c in range(3)], axis=-1)
    assert np.abs(Effects(blur_sigma=1.2).apply(img).astype(int) - np.rint(ref)).max() <= 1
    tone = Effects(exposure=1.3, gamma=0.8).apply(img).astype(float)
    assert np.abs(tone - np.rint(255 * np.clip(1.3 * img / 255.0, 0, 1) ** 0.8)).max() <= 1
    flat = np.full((200, 200, 3), 128, np.uint8)
    assert abs(Effects(noise_sigma=6, seed=1).apply(flat).astype(float).std() - 6.0) < 0.2
    j = Effects(jpeg_quality=40).apply(img)
    assert not np.array_equal(j, img) and abs(j.astype(float).mean() - img.astype(float).mean()) < 3
    assert Effects.parse("noise=6, blur=1,jpeg=70,seed=3") == Effects(noise_sigma=6, blur_sigma=1, jpeg_quality=70, seed=3)
    for bad, msg in (("fog=1", "KEY=VALUE"), ("noise=a", "not a number"), ("jpeg=2.5", "whole number"),
                     ("jpeg=200", "jpeg_quality"), ("exposure=0", "exposure")):
        with pytest.raises(ValueError, match=msg):
            Effects.parse(bad)


def test_unoccluded_count_is_the_object_rendered_alone_in_the_flight_world():
    """An object's pixels "if nothing else were drawn" (counted from its own spans of the
    frame) against a second render of a world that holds that object alone, from cameras
    low and high, near the cars (clipped at the near plane) and with cars cut by the edge."""
    from matfly_core.scenario.scene import default_world
    world = default_world()
    rng = np.random.default_rng(11)
    cam0 = Camera(160, 120)
    car = world.object("car").pose[:3, 3]
    checked = 0
    for _ in range(12):
        xyz = car + np.r_[rng.uniform(-12, 2), rng.uniform(-4, 4), rng.uniform(0.3, 9)]
        cam = CameraMount(tilt_deg=float(rng.uniform(0, 45))).place(
            cam0, pose_from_xyz_euler(*xyz, yaw=float(rng.uniform(-0.6, 0.6))))
        frame = render(world, cam)
        for name in ("car", "cones", "road"):
            o = world.object(name)
            alone = World()
            alone.add(name, o.mesh, o.pose, closed=o.closed)
            expected = int((render(alone, cam).ids >= 0).sum())
            assert frame.unoccluded_pixel_count(world.object_ids[name]) == expected, name
            checked += expected > 0
    assert checked >= 12
