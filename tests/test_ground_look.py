"""Tests of the ground's look (matfly_core.rendering.ground_look): the cars' shadows and the ground's texture.

Independent references used here:
- the analytic shadow of a box: with the sun along +x at elevation e, a box
  [x0, x1] x [y0, y1] x [0, h] throws the rectangle [x0 - h / tan e, x1] x [y0, y1];
- a ray-box slab test (does the ray from a ground point towards the sun meet the box?) for
  the shadow polygon of any sun;
- the ray-plane intersection of each pixel's ray with z = 0 (not the renderer's depth) for
  which pixels of a rendered frame lie in the shadow;
- the Lambert shading of the flat ground (ambient only in the shadow).
"""
from __future__ import annotations

import math

import numpy as np
import pytest
import trimesh

from matfly_core.rendering.camera import Camera
from matfly_core.common.frames import pose_from_xyz_euler
from matfly_core.rendering.ground_look import GroundLook, in_convex_polygon, shadow_polygon, texture_image
from matfly_core.training.randomize import REALISTIC, TEXTURED, RandomizeParams, draw_conditions
from matfly_core.rendering.render import Renderer
from matfly_core.scenario.world import Sky, World

BOX = (4.0, 1.8, 1.5)          # length, width, height of the box "car", m


def sun(azimuth_deg: float, elevation_deg: float) -> tuple[float, float, float]:
    a, e = math.radians(azimuth_deg), math.radians(elevation_deg)
    return (math.cos(e) * math.cos(a), math.cos(e) * math.sin(a), math.sin(e))


def box_corners(x0=-2.0, x1=2.0, y0=-0.9, y1=0.9, h=1.5) -> np.ndarray:
    return np.array([[x, y, z] for x in (x0, x1) for y in (y0, y1) for z in (0.0, h)])


def ray_hits_box(p: np.ndarray, s: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Slab test: does the ray p + t s, t > 0, meet the box [lo, hi]? (p: (N, 3))"""
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = (lo[None] - p) / s[None]
        t2 = (hi[None] - p) / s[None]
    tmin = np.nanmax(np.minimum(t1, t2), axis=1)
    tmax = np.nanmin(np.maximum(t1, t2), axis=1)
    return (tmax >= np.maximum(tmin, 0.0))


def test_box_shadow_is_the_analytic_rectangle():
    e = 30.0
    poly = shadow_polygon(box_corners(), sun(0.0, e))
    length = 1.5 / math.tan(math.radians(e))
    xs, ys = poly[:, 0], poly[:, 1]
    assert xs.min() == pytest.approx(-2.0 - length, abs=1e-5) and xs.max() == pytest.approx(2.0, abs=1e-5)
    assert ys.min() == pytest.approx(-0.9, abs=1e-5) and ys.max() == pytest.approx(0.9, abs=1e-5)
    area = 0.5 * abs(np.sum(xs * np.roll(ys, -1) - np.roll(xs, -1) * ys))
    assert area == pytest.approx((4.0 + length) * 1.8, rel=1e-5)


@pytest.mark.parametrize("az, el", [(35.0, 20.0), (140.0, 55.0), (260.0, 75.0), (310.0, 15.0)])
def test_shadow_polygon_agrees_with_ray_casting(az, el):
    s = np.array(sun(az, el))
    poly = shadow_polygon(box_corners(), s)
    rng = np.random.default_rng(1)
    p = np.c_[rng.uniform(-9, 9, 20000), rng.uniform(-9, 9, 20000), np.zeros(20000)]
    hit = ray_hits_box(p, s, np.array([-2.0, -0.9, 0.0]), np.array([2.0, 0.9, 1.5]))
    inside = in_convex_polygon(poly, p[:, 0], p[:, 1])
    assert hit.sum() > 300
    # the only disagreements may sit on the polygon's edge (float32 hull corners)
    assert np.count_nonzero(hit != inside) <= 3


def test_sun_below_horizon_casts_no_shadow():
    assert shadow_polygon(box_corners(), (1.0, 0.0, 0.0)) is None


def flat_world(look: GroundLook | None, sky: Sky) -> tuple[World, int, int]:
    w = World(sky)
    g = trimesh.Trimesh([[-200, -200, 0], [200, -200, 0], [200, 200, 0], [-200, 200, 0]], [[0, 1, 2], [0, 2, 3]],
                        process=False)
    gid = w.add("ground", g, kind="ground", closed=False, color=(120, 120, 120))
    cid = w.add("car", trimesh.creation.box(BOX), pose_from_xyz_euler(0, 0, BOX[2] / 2), kind="car",
                color=(200, 40, 40))
    w.ground_look = look
    return w, gid, cid


def camera_behind() -> Camera:
    return Camera(400, 300).look_at(eye=(-14.0, 3.0, 6.0), target=(-1.0, 0.0, 0.5))


def ground_point_of_pixels(cam: Camera) -> np.ndarray:
    """World point (H, W, 3) where each pixel centre's ray meets z = 0 (NaN above the horizon)."""
    f, (cx, cy) = cam.focal_px, cam.principal_point
    j, i = np.meshgrid(np.arange(cam.width) + 0.5, np.arange(cam.height) + 0.5)
    rays = np.stack([(j - cx) / f, (i - cy) / f, np.ones_like(j)], axis=-1) @ cam.pose[:3, :3].T
    c = cam.pose[:3, 3]
    t = -c[2] / rays[..., 2]
    t[t <= 0] = np.nan
    return c + t[..., None] * rays


def test_rendered_shadow_darkens_exactly_the_analytic_footprint():
    s = sun(0.0, 35.0)
    sky = Sky(sun_direction=s, ambient=0.4)
    cam = camera_behind()
    plain, _, _ = flat_world(None, sky)
    shaded, gid, cid = flat_world(GroundLook(contact_shadow=0.0), sky)
    r = Renderer()
    a, b = r.render(plain, cam), r.render(shaded, cam)
    # depth and ids are the rasteriser's, untouched
    assert np.array_equal(a.depth, b.depth) and np.array_equal(a.ids, b.ids)
    P = ground_point_of_pixels(cam)
    length = BOX[2] / math.tan(math.radians(35.0))
    in_rect = (P[..., 0] >= -2.0 - length) & (P[..., 0] <= 2.0) & (np.abs(P[..., 1]) <= 0.9)
    ground = a.ids == gid
    darker = np.any(b.rgb != a.rgb, axis=2)
    expect = ground & in_rect
    assert expect.sum() > 300
    # agreement but for pixels whose centre lies within 2 cm of the rectangle's edge
    edge = ((np.abs(P[..., 0] - (-2.0 - length)) < 0.02) | (np.abs(P[..., 0] - 2.0) < 0.02)
            | (np.abs(np.abs(P[..., 1]) - 0.9) < 0.02))
    assert np.count_nonzero((darker != expect) & ~edge) == 0
    # ambient only in the shadow: colour x ambient / (ambient + (1 - ambient) sin e)
    factor = 0.4 / (0.4 + 0.6 * math.sin(math.radians(35.0)))
    lit = a.rgb[expect & ~edge].astype(float)
    assert np.abs(b.rgb[expect & ~edge] - np.rint(lit * factor)).max() <= 1
    assert np.array_equal(b.rgb[~ground], a.rgb[~ground])       # the car keeps its colour


def test_contact_shadow_under_the_car():
    sky = Sky(sun_direction=(0.0, 0.0, 1.0), ambient=0.5)      # sun overhead: no cast shadow outside
    cam = camera_behind()
    plain, gid, _ = flat_world(None, sky)
    dark, _, _ = flat_world(GroundLook(cast_shadows=False, contact_shadow=0.5, contact_reach_m=1.0), sky)
    r = Renderer()
    a, b = r.render(plain, cam), r.render(dark, cam)
    P = ground_point_of_pixels(cam)
    ground = a.ids == gid
    dx = np.maximum(np.abs(P[..., 0]) - 2.0, 0.0)
    dy = np.maximum(np.abs(P[..., 1]) - 0.9, 0.0)
    d = np.hypot(dx, dy)
    expect = 1.0 - 0.5 * np.clip(1.0 - d / 1.0, 0.0, 1.0)
    sel = ground & (d < 1.2) & np.isfinite(d)
    assert sel.sum() > 100
    want = np.rint(a.rgb[sel].astype(float) * expect[sel][:, None])
    assert np.abs(b.rgb[sel].astype(float) - want).max() <= 1.0
    far = ground & (d > 1.05)
    assert np.array_equal(b.rgb[far], a.rgb[far])


def test_texture_only_on_the_ground_and_seeded():
    sky = Sky(sun_direction=sun(40.0, 50.0))
    cam = camera_behind()
    look = GroundLook(cast_shadows=False, contact_shadow=0.0, asphalt_texture=0.0, grass_texture=0.2,
                      texture_seed=7)
    w, gid, cid = flat_world(look, sky)
    plain, _, _ = flat_world(None, sky)
    r = Renderer()
    a, b, c = r.render(plain, cam), r.render(w, cam), r.render(w, cam)
    assert np.array_equal(b.rgb, c.rgb)
    car = a.ids == cid
    assert np.array_equal(b.rgb[car], a.rgb[car])
    ground = a.ids == gid
    ratio = b.rgb[ground][:, 0].astype(float) / a.rgb[ground][:, 0]
    assert 0.15 < ratio.std() < 0.25          # the gain's spread, 0.2 (rounded to whole levels)
    w.ground_look = GroundLook(cast_shadows=False, contact_shadow=0.0, grass_texture=0.2, texture_seed=8)
    assert not np.array_equal(r.render(w, cam).rgb, b.rgb)


def test_texture_image_unit_spread_and_tiles():
    t = texture_image(0)
    assert t.shape == (512, 512) and abs(float(t.std()) - 1.0) < 1e-3 and abs(float(t.mean())) < 0.05
    # it tiles: the step across the wrap is like any other step
    inner = np.abs(np.diff(t, axis=1)).mean()
    wrap = np.abs(t[:, 0] - t[:, -1]).mean()
    assert wrap < 1.3 * inner


def test_no_look_is_the_flat_render():
    sky = Sky(sun_direction=sun(10.0, 40.0))
    cam = camera_behind()
    w, _, _ = flat_world(None, sky)
    off = GroundLook(cast_shadows=False, contact_shadow=0.0)
    w2, _, _ = flat_world(off, sky)
    r = Renderer()
    assert np.array_equal(r.render(w, cam).rgb, r.render(w2, cam).rgb)


def test_defaults_draw_no_look_and_realistic_draws_one():
    a = draw_conditions(np.random.default_rng(3))
    assert a.ground_look is None
    b = draw_conditions(np.random.default_rng(3), REALISTIC)
    assert b.ground_look is not None and b.ground_look.cast_shadows
    assert 0.4 <= b.ground_look.contact_shadow <= 0.8
    # the look is drawn after everything else: the rest of the frame's draw is unchanged
    assert (a.body, a.paint, a.color, a.effects) == (b.body, b.paint, b.color, b.effects)
    assert b.row()["shadows"] == 1 and a.row()["shadows"] == 0


@pytest.mark.parametrize("kwargs", [dict(contact_shadow=1.5), dict(asphalt_texture=-0.1), dict(contact_reach_m=0.0),
                                    dict(texture_seed=-1)])
def test_bad_look_values(kwargs):
    with pytest.raises(ValueError, match=list(kwargs)[0]):
        GroundLook(**kwargs)


def test_bad_randomize_ranges():
    with pytest.raises(ValueError, match="contact_shadow"):
        RandomizeParams(contact_shadow=(0.5, 1.2))
    with pytest.raises(ValueError, match="shadows"):
        RandomizeParams(shadows=1)


def test_realistic_variation_draws_the_realistic_look():
    from matfly_core.training.dataset import AcquireParams, frame_conditions
    p = AcquireParams(variation="realistic")
    assert p.randomize == REALISTIC
    r = frame_conditions(AcquireParams(), "pos", 3)
    c = frame_conditions(p, "pos", 3)
    assert c.ground_look is not None and c.car_details and r.ground_look is None and not r.car_details
    assert (c.body, c.paint, c.color, c.sun_azimuth_deg) == (r.body, r.paint, r.color, r.sun_azimuth_deg)


def test_textured_variation_draws_texture_only_and_keeps_flat_ground_among_its_frames():
    from matfly_core.training.dataset import AcquireParams, frame_conditions
    p = AcquireParams(variation="textured")
    assert p.randomize == TEXTURED
    looks = [frame_conditions(p, kind, i) for kind in ("pos", "neg") for i in range(40)]
    assert all(c.ground_look is not None and not c.ground_look.cast_shadows and c.ground_look.contact_shadow == 0
               and not c.car_details for c in looks)
    asphalt = [c.ground_look.asphalt_texture for c in looks]
    assert max(asphalt) <= 0.16 and min(asphalt) < 0.02          # the range starts at flat ground
    r = frame_conditions(AcquireParams(), "pos", 3)
    c = frame_conditions(p, "pos", 3)
    assert (c.body, c.paint, c.color, c.sun_azimuth_deg) == (r.body, r.paint, r.color, r.sun_azimuth_deg)
