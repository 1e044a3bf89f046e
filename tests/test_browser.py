"""Real-browser test of the viewer: the static HTML opened in headless Chromium.

The page (default world + drone + camera frustum, MeshCat inlined, no server) is
screenshotted with software WebGL (SwiftShader), and the picture must show the scene:
not blank, and the car drawn in its own colour where it should be.

Independent references: the car's expected pixel colours come from its face colours and
normals (trimesh) under the lighting model of ``Sky`` (ambient + Lambert sun, which the
viewer sets up in three.js); the car's expected place in the picture comes from our own
pinhole ``Camera`` placed like the viewer's 3D camera (same eye, target and vertical
field of view); and a second screenshot with the car hidden must lack those colours.

Skips (with the reason printed) when Chromium is missing, unless
``MATFLY_REQUIRE_BROWSER=1`` (CI), where a missing browser fails.
"""
from __future__ import annotations

import os

import numpy as np
import pytest

from matfly_core.rendering.camera import Camera, CameraMount
from matfly_core.common.frames import pose_from_xyz_euler
from matfly_core.rendering.viewer import CHROMIUM_FLAG_SETS, Viewer, browser_screenshot, find_chromium

pytestmark = pytest.mark.browser

W, H = 800, 600
EYE, TARGET = (-24.0, -10.0, 8.0), (-6.0, 0.0, 1.0)
VIEW_FOV_DEG = 50.0  # the viewer's 3D camera (vertical = across the shorter side here)
CAR_RGB = (30, 80, 200)


def require_chromium() -> str:
    exe = find_chromium()
    if exe is None:
        reason = "headless Chromium not found (apt-get install chromium); browser test skipped"
        if os.environ.get("MATFLY_REQUIRE_BROWSER", "") == "1":
            pytest.fail(reason.replace("skipped", "but MATFLY_REQUIRE_BROWSER=1"))
        print(reason)
        pytest.skip(reason)
    return exe


def build_world():
    try:
        from matfly_core.scenario.scene import default_world
        return default_world(seed=0, car_color=CAR_RGB)
    except ImportError:  # scene builders not there: a small world with a blue car-like box
        import trimesh
        from matfly_core.scenario.world import World
        w = World()
        g = trimesh.creation.box((80.0, 80.0, 0.02))
        g.apply_translation((0, 0, -0.01))
        w.add("ground", g, color=(90, 140, 60), kind="ground")
        car = trimesh.creation.box((4.7, 1.8, 1.45))
        car.apply_translation((0, 0, 0.725))
        w.add("car", car, color=CAR_RGB, kind="car")
        return w


def scene_html(world, path) -> None:
    v = Viewer(live=False)
    v.show_world(world)
    T_drone = pose_from_xyz_euler(-15.0, 0.0, 4.0)
    v.add_drone(pose=T_drone)
    v.add_frustum(CameraMount().place(Camera(), T_drone), attach_to="drone", length=10.0)
    v.set_view(EYE, TARGET)
    v.save_html(path)


def shoot(exe: str, html, png) -> np.ndarray:
    import imageio.v3 as iio
    last = None
    for flags in CHROMIUM_FLAG_SETS:  # WebGL must come up with SwiftShader in one of them
        browser_screenshot(html, png, W, H, budget_ms=5000, flags=flags, chromium=exe)
        img = iio.imread(png)[..., :3].astype(float)
        last = img
        if img.std() > 8.0:
            return img
    return last


def expected_car_colours(world) -> np.ndarray:
    """Shaded colours (K, 3) of the car's body faces under the Sky's lighting model."""
    obj = world.object("car")
    mesh = world.mesh("car")  # world coordinates: normals at the pose
    n = mesh.face_normals
    sun = np.asarray(world.sky.sun_direction)
    cos = n @ sun
    lit = np.maximum(cos, 0.0) if obj.closed else np.abs(cos)
    factor = world.sky.ambient + (1.0 - world.sky.ambient) * lit
    cols = obj.colors.astype(float)
    body = np.linalg.norm(cols - np.asarray(CAR_RGB, float), axis=1) < 40.0
    assert body.sum() >= 4, "the car has no faces of its body colour"
    return np.unique(np.rint(cols[body] * factor[body, None]), axis=0)


def colour_mask(img: np.ndarray, colours: np.ndarray, tol: float = 7.0) -> np.ndarray:
    d = np.abs(img[:, :, None, :] - colours[None, None, :, :]).max(axis=-1)
    return (d <= tol).any(axis=-1)


def test_static_html_draws_the_scene_in_headless_chromium(tmp_path):
    exe = require_chromium()
    world = build_world()
    html, png = tmp_path / "scene.html", tmp_path / "scene.png"
    scene_html(world, html)
    img = shoot(exe, html, png)
    print(f"screenshot: {png}")

    # not blank: a real picture has structure
    assert img.shape[:2] == (H, W)
    assert img.std() > 15.0, f"screenshot looks blank (pixel std {img.std():.1f})"

    # the car, in its own shaded colours, where the camera model says it is
    colours = expected_car_colours(world)
    mask = colour_mask(img, colours)
    view_cam = Camera(width=W, height=H, fov_deg=VIEW_FOV_DEG).look_at(EYE, TARGET)
    uv, _ = view_cam.project(world.world_vertices("car"))
    x0, y0 = np.floor(uv.min(axis=0)).astype(int) - 3
    x1, y1 = np.ceil(uv.max(axis=0)).astype(int) + 3
    inside = mask[max(y0, 0):y1, max(x0, 0):x1].sum()
    total = mask.sum()
    box_area = (x1 - x0) * (y1 - y0)
    print(f"car-coloured pixels: {total}, inside the projected car box: {inside} (box area {box_area})")
    assert inside >= 0.15 * box_area, "too few car-coloured pixels where the car should be"
    assert inside >= 0.9 * total, "car-coloured pixels outside the car's projected box"

    # and those colours come from the car: hide it and they are gone
    world.set_visible("car", False)
    html2, png2 = tmp_path / "no_car.html", tmp_path / "no_car.png"
    scene_html(world, html2)
    img2 = shoot(exe, html2, png2)
    assert img2.std() > 15.0
    assert colour_mask(img2, colours).sum() < 0.05 * inside
