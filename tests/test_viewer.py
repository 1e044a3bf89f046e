"""Tests of matfly_core.rendering.viewer (the MeshCat recorder; no server is ever started here).

Independent references: the recorded bytes are decoded with umsgpack (the wire format of
MeshCat) and compared with trimesh's own world-space triangles (``World.mesh``), with
``Camera.project`` (frustum corners must land on the image corners), with scipy's
``Rotation`` (animation quaternions) and with the frames module's ``rot_x`` (the view
camera's Y-up frame).
"""
from __future__ import annotations

import base64
import re

import numpy as np
import pytest
import trimesh
import umsgpack
from scipy.spatial.transform import Rotation

from matfly_core.rendering.camera import Camera, CameraMount
from matfly_core.common.frames import pose_from_xyz_euler, rot_x
from matfly_core.rendering.viewer import Viewer, meshcat_js_path, rgb_to_int
from matfly_core.scenario.world import World

CAR_RGB = (30, 80, 200)


@pytest.fixture(autouse=True)
def no_server(monkeypatch):
    """Any attempt to start MeshCat's server fails the test."""
    import meshcat.servers.zmqserver as zs
    import meshcat.visualizer as mv

    def boom(*a, **k):
        raise AssertionError("a MeshCat server was started under test")
    monkeypatch.setattr(zs, "start_zmq_server_as_subprocess", boom)
    monkeypatch.setattr(mv, "start_zmq_server_as_subprocess", boom)


def small_world() -> World:
    w = World()
    g = trimesh.creation.box((40.0, 40.0, 0.02))
    g.apply_translation((0, 0, -0.01))
    w.add("ground", g, color=(90, 140, 60), kind="ground")
    car = trimesh.creation.box((4.7, 1.8, 1.45))
    car.apply_translation((0, 0, 0.725))
    w.add("car", car, color=CAR_RGB, kind="car", pose=pose_from_xyz_euler(2.0, 1.0, 0.0, yaw=0.3))
    cone = trimesh.creation.cone(radius=0.2, height=0.7, sections=12)
    w.add("cone", cone, color=(255, 120, 0), kind="cone", pose=pose_from_xyz_euler(10, 3, 0))
    return w


def decoded(viewer: Viewer) -> list[dict]:
    return [umsgpack.unpackb(c) for c in viewer.commands()]


def find(cmds: list[dict], kind: str, path: str, prop: str | None = None) -> list[dict]:
    return [c for c in cmds if c["type"] == kind and c.get("path") == path
            and (prop is None or c.get("property") == prop)]


def unpack_array(packed: dict) -> np.ndarray:
    ext = packed["array"]
    dtype = {0x17: np.float32, 0x16: np.uint32, 0x12: np.uint8, 0x15: np.int32}[ext.type]
    return np.frombuffer(ext.data, dtype=dtype).reshape(-1, packed["itemSize"])


def column_major(matrix_list) -> np.ndarray:
    return np.asarray(matrix_list, dtype=float).reshape(4, 4).T


def test_default_viewer_is_a_recorder_under_test():
    v = Viewer()
    assert not v.live and v.vis is None and v.url() is None
    assert len(v.commands()) > 0  # lights, background, view


def test_show_world_sends_the_same_triangles_and_colours_as_the_world():
    w = small_world()
    v = Viewer()
    v.show_world(w)
    cmds = decoded(v)
    for obj in w.objects:
        path = f"/meshcat/world/{obj.name}"
        (so,) = find(cmds, "set_object", path)
        (st,) = find(cmds, "set_transform", path)
        geom = so["object"]["geometries"][0]
        pos = unpack_array(geom["data"]["attributes"]["position"]).astype(float)
        col = unpack_array(geom["data"]["attributes"]["color"])
        idx = unpack_array(geom["data"]["index"])
        T = column_major(st["matrix"])
        world_tri = (pos[idx.reshape(-1)] @ T[:3, :3].T + T[:3, 3]).reshape(-1, 3, 3)
        ref = w.mesh(obj.name).triangles  # trimesh applies the pose itself
        np.testing.assert_allclose(world_tri, ref, atol=1e-4)
        # every vertex of a face carries that face's colour (vertices are unshared)
        per_face = col.reshape(-1, 3, 3)
        np.testing.assert_allclose(per_face, np.repeat(obj.colors[:, None, :] / 255.0, 3, axis=1), atol=1e-6)
        mat = so["object"]["materials"][0]
        assert mat["type"] == "MeshLambertMaterial" and mat["vertexColors"]


def test_hidden_objects_are_not_shown_and_set_pose_moves():
    w = small_world()
    w.set_visible("cone", False)
    v = Viewer()
    v.show_world(w)
    assert "cone" not in v.names and "car" in v.names
    assert not find(decoded(v), "set_object", "/meshcat/world/cone")
    T = pose_from_xyz_euler(5, -2, 0, yaw=1.0)
    v.set_pose("car", T)
    (st,) = find(decoded(v), "set_transform", "/meshcat/world/car")  # latest state only
    np.testing.assert_allclose(column_major(st["matrix"]), T, atol=1e-12)
    w.remove("ground")
    v.show_world(w)  # showing the world again drops what left it
    assert "ground" not in v.names and not find(decoded(v), "set_object", "/meshcat/world/ground")


def test_frustum_corners_project_to_the_image_corners():
    cam = Camera(width=400, height=300, fov_deg=45).look_at((-15, 0, 4), (0, 0, 0.7))
    v = Viewer()
    v.add_frustum(cam, length=5.0)
    (so,) = find(decoded(v), "set_object", "/meshcat/camera")
    (st,) = find(decoded(v), "set_transform", "/meshcat/camera")
    pts = unpack_array(so["object"]["geometries"][0]["data"]["attributes"]["position"]).astype(float)
    T = column_major(st["matrix"])
    world = pts @ T[:3, :3].T + T[:3, 3]
    # the first 8 points are (centre, corner) pairs
    centres, corners = world[0:8:2], world[1:8:2]
    np.testing.assert_allclose(centres, np.tile(cam.position, (4, 1)), atol=1e-6)
    uv, depth = cam.project(corners)
    np.testing.assert_allclose(uv, [[0, 0], [400, 0], [400, 300], [0, 300]], atol=1e-3)
    np.testing.assert_allclose(depth, 5.0, atol=1e-5)


def test_frustum_attached_to_the_drone_composes_to_the_camera_pose():
    Td = pose_from_xyz_euler(-15, 0, 4, yaw=0.2)
    cam = CameraMount().place(Camera(), Td)
    v = Viewer()
    v.add_drone(pose=Td)
    v.add_frustum(cam, attach_to="drone")
    cmds = decoded(v)
    (st,) = find(cmds, "set_transform", "/meshcat/drone/camera")
    (sd,) = find(cmds, "set_transform", "/meshcat/drone")
    np.testing.assert_allclose(column_major(sd["matrix"]) @ column_major(st["matrix"]), cam.pose, atol=1e-9)
    assert find(cmds, "set_object", "/meshcat/drone")


def test_drone_is_the_scenes_quadrotor_drawn_without_trimesh():
    # reference: make_quadrotor's own trimesh mesh (the same vertices and face colours)
    from matfly_core.scenario.scene import make_quadrotor
    v = Viewer()
    v.add_drone(arm=0.3)
    (obj,) = find(decoded(v), "set_object", "/meshcat/drone")
    m = make_quadrotor(0.3)
    assert m.bounds[1, 0] == pytest.approx(0.3 + 0.45 * 0.3, abs=1e-6)     # rotor disc of radius 0.45 arm
    attrs = obj["object"]["geometries"][0]["data"]["attributes"]
    pos = unpack_array(attrs["position"]).astype(float)
    np.testing.assert_allclose(pos, m.vertices[m.faces].reshape(-1, 3), atol=1e-6)   # a vertex per corner
    col = unpack_array(attrs["color"])
    np.testing.assert_allclose(col[::3] * 255, np.asarray(m.visual.face_colors)[:, :3], atol=0.01)


def test_animation_keyframes_keep_times_and_poses():
    v = Viewer()
    v.add_drone()
    t = np.array([0.0, 0.5, 1.25, 2.0])
    P = np.stack([pose_from_xyz_euler(k, 2 * k, 4, yaw=0.4 * k, pitch=0.1) for k in range(4)])
    v.animate(t, {"drone": P}, fps=20, repetitions=3)
    cmds = decoded(v)
    assert cmds[-1]["type"] == "set_animation"  # replayed after the objects exist
    (anim,) = cmds[-1]["animations"]
    assert anim["path"] == "/meshcat/drone"
    clip = anim["clip"]
    tracks = {tr["name"]: tr for tr in clip["tracks"]}
    times = np.array([k["time"] for k in tracks[".position"]["keys"]]) / clip["fps"]
    np.testing.assert_allclose(times, t)
    np.testing.assert_allclose([k["value"] for k in tracks[".position"]["keys"]], P[:, :3, 3], atol=1e-12)
    q = np.array([k["value"] for k in tracks[".quaternion"]["keys"]])  # three.js order x, y, z, w
    ref = Rotation.from_matrix(P[:, :3, :3]).as_quat()
    np.testing.assert_allclose(np.abs(np.sum(q * ref, axis=1)), 1.0, atol=1e-9)  # same rotation (+-q)
    assert cmds[-1]["options"] == {"play": True, "repetitions": 3}


def test_set_view_puts_the_orbit_camera_at_the_eye():
    v = Viewer()
    eye, target = np.array([-10.0, -6.0, 5.0]), np.array([1.0, 2.0, 0.5])
    v.set_view(eye, target)
    cmds = decoded(v)
    (root,) = find(cmds, "set_transform", "/meshcat")
    (sp,) = find(cmds, "set_property", "/Cameras/default/rotated/<object>", "position")
    # the scene is shifted so the target sits at MeshCat's origin (what the orbit camera
    # looks at); the camera sits in a child frame turned +90 degrees about x ("rotated")
    shift = column_major(root["matrix"])
    np.testing.assert_allclose(shift[:3, :3], np.eye(3))
    np.testing.assert_allclose(shift[:3, 3], -target)
    np.testing.assert_allclose(rot_x(np.pi / 2) @ np.asarray(sp["value"]), eye - target, atol=1e-12)
    assert v.view[0].tolist() == eye.tolist()


def test_lighting_matches_the_renderer_model():
    w = small_world()
    v = Viewer()
    v.show_world(w)
    cmds = decoded(v)
    (amb,) = find(cmds, "set_property", "/Lights/AmbientLight/<object>", "intensity")
    (sun,) = find(cmds, "set_property", "/Lights/FillLight/<object>", "intensity")
    (pos,) = find(cmds, "set_property", "/Lights/FillLight/<object>", "position")
    assert amb["value"] == pytest.approx(w.sky.ambient)
    assert sun["value"] == pytest.approx(1 - w.sky.ambient)
    d = np.asarray(pos["value"]) / np.linalg.norm(pos["value"])
    np.testing.assert_allclose(d, w.sky.sun_direction, atol=1e-9)


def test_paths_points_triad_and_delete():
    v = Viewer()
    pts = np.c_[np.linspace(0, 10, 5), np.zeros(5), np.ones(5)]
    v.add_path("track", pts, color=(255, 0, 0))
    v.add_points("hits", pts, color=(0, 0, 255))
    v.add_triad("world_frame", scale=2.0)
    cmds = decoded(v)
    (line,) = find(cmds, "set_object", "/meshcat/track")
    assert line["object"]["object"]["type"] == "Line"
    assert line["object"]["materials"][0]["color"] == 0xFF0000
    got = unpack_array(line["object"]["geometries"][0]["data"]["attributes"]["position"])
    np.testing.assert_allclose(got, pts, atol=1e-6)
    assert find(cmds, "set_object", "/meshcat/hits")[0]["object"]["object"]["type"] == "Points"
    v.delete("track")
    assert "track" not in v.names
    cmds = decoded(v)
    assert not find(cmds, "set_object", "/meshcat/track") and find(cmds, "delete", "/meshcat/track")


def test_static_html_is_self_contained_and_replays_the_commands(tmp_path):
    w = small_world()
    v = Viewer()
    v.show_world(w)
    v.add_drone(pose=pose_from_xyz_euler(-15, 0, 4))
    html = v.static_html()
    assert meshcat_js_path().read_text(encoding="utf-8")[:2000] in html
    assert not re.search(r"<script[^>]+src=", html)  # nothing to fetch
    blobs = re.findall(r'^"([A-Za-z0-9+/=]+)",?$', html, flags=re.M)
    assert [base64.b64decode(b) for b in blobs] == v.commands()
    out = v.save_html(tmp_path / "sub" / "scene.html")
    assert out.read_text(encoding="utf-8") == html
    assert not [p for p in out.parent.iterdir() if p.name != "scene.html"]  # no temp left


def test_live_mode_sends_what_it_records():
    class FakeWindow:
        def __init__(self):
            self.sent = []

        def send(self, cmd):
            self.sent.append(umsgpack.packb(cmd.lower()))

    class FakeVis:
        window = FakeWindow()

    v = Viewer(live=False)
    v.vis = FakeVis()
    v.show_world(small_world())
    sent = [umsgpack.unpackb(b) for b in FakeVis.window.sent]
    rec = decoded(v)
    for c in rec:
        if c["type"] == "set_object":
            assert c in sent


@pytest.mark.parametrize("call", [
    lambda v: v.set_pose("nobody", np.eye(4)),
    lambda v: v.set_pose("drone", np.full((4, 4), np.nan)),
    lambda v: v.set_pose("drone", np.diag([2.0, 1, 1, 1])),
    lambda v: v.add_path("p", np.zeros((1, 3))),
    lambda v: v.add_points("p", np.zeros((3, 2))),
    lambda v: v.animate([0.0, 0.0], {"drone": np.stack([np.eye(4)] * 2)}),
    lambda v: v.animate([0.0, 1.0], {"drone": np.stack([np.eye(4)] * 3)}),
    lambda v: v.animate([0.0, 1.0], {"ghost": np.stack([np.eye(4)] * 2)}),
    lambda v: v.set_view((0, 0, 0), (0, 0, 0)),
    lambda v: v.add_drone("d2", arm=-1.0),
    lambda v: v.add_frustum(Camera(), length=0.0),
])
def test_bad_input_raises_value_error(call):
    v = Viewer()
    v.add_drone()
    with pytest.raises(ValueError):
        call(v)


def test_rgb_to_int():
    assert rgb_to_int((30, 80, 200)) == 0x1E50C8
    with pytest.raises(ValueError):
        rgb_to_int((0, 0, 300))


def test_demo_writes_a_complete_folder_and_replaces_the_old_one(tmp_path):
    """The demo at a small size: every file, a video with every frame, and a rerun that
    leaves no file of the previous run (reference: the files the run itself lists)."""
    import json

    import imageio.v3 as iio

    from matfly_core.cli import main
    from matfly_core.loop.demo import START_POSE, DemoParams, run_demo
    from matfly_core.common.io import write_marker

    out = tmp_path / "demo"
    out.mkdir()
    write_marker(out, "demo")                          # an older demo's folder: replaced whole
    (out / "stale.txt").write_text("from an older run")
    summary = run_demo(out, DemoParams(width=96, height=72, frames=6, fps=6))
    names = {p.name for p in out.iterdir()}
    assert "stale.txt" not in names
    assert {"start_view.png", "start_depth.png", "start_ids.png", "scene.html", "summary.json",
            "flyaround"} <= names
    assert summary["video"] in names
    assert len(list((out / "flyaround").glob("frame_*.png"))) == 6
    assert iio.imread(out / "start_view.png").shape == (72, 96, 3)
    on_disk = json.loads((out / "summary.json").read_text())
    assert on_disk["frames"] == 6 and on_disk["triangles"] > 0
    assert on_disk["start_pose"] == START_POSE.tolist()
    assert on_disk["start_car_bbox"] is not None  # the car is in the start view
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # no temp folder left
    html = (out / "scene.html").read_text()
    blobs = re.findall(r'^"([A-Za-z0-9+/=]+)",?$', html, flags=re.M)
    anim = umsgpack.unpackb(base64.b64decode(blobs[-1]))  # the fly-around, replayed last
    assert anim["type"] == "set_animation"
    keys = anim["animations"][0]["clip"]["tracks"][0]["keys"]
    assert len(keys) == 7  # 6 frames and the return to the start
    # bad input through the command line: a clear error, exit code 2
    assert main(["demo", "--out", str(tmp_path / "bad"), "--frames", "1"]) == 2
    assert not (tmp_path / "bad").exists()
