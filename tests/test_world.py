"""The World container (matfly_core.scenario.world) and the default scene (matfly_core.scenario.scene).

References: poses are checked against plain numpy homogeneous products written here;
the gate table against matfly-facts.md ("The scene", copied below); sizes against the
Skoda Octavia figures of the brief (4.7 x 1.8 x 1.45 m); closedness against trimesh's
own watertight / winding / volume tests; file round trips against trimesh's loaders.
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import trimesh

from matfly_core.scenario import scene
from matfly_core.common.frames import pose_from_xyz_euler
from matfly_core.scenario.scene import default_world
from matfly_core.scenario.world import Sky, World, face_colors, paint

ROOT = Path(__file__).resolve().parents[1]

# matfly-facts.md, "The scene": (x from, x to, lateral centre, width)
FACTS_GATES = [(143.408, 158.408, 0.0, 2.72), (188.408, 213.408, 3.5, 2.92), (238.408, 268.408, 0.0, 3.12)]
CLUTTER = ("trees", "buildings", "rail", "parked")


def _box(extents=(1.0, 2.0, 3.0), rgb=(200, 10, 10)) -> trimesh.Trimesh:
    return paint(trimesh.creation.box(extents=extents), rgb)


def _quad() -> trimesh.Trimesh:
    return trimesh.Trimesh([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], [[0, 1, 2], [0, 2, 3]], process=False)


@pytest.fixture(scope="module")
def world() -> World:
    return scene.build_default_world(seed=0)


def _components(mesh: trimesh.Trimesh) -> list[trimesh.Trimesh]:
    """Connected parts (faces sharing vertex indices), found with scipy's csgraph."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    F = np.asarray(mesh.faces)
    n = len(mesh.vertices)
    rows, cols = np.r_[F[:, 0], F[:, 1]], np.r_[F[:, 1], F[:, 2]]
    _, label = connected_components(coo_matrix((np.ones(len(rows)), (rows, cols)), shape=(n, n)), directed=False)
    face_label = label[F[:, 0]]
    parts = []
    for k in np.unique(face_label):
        used, local = np.unique(F[face_label == k], return_inverse=True)
        parts.append(trimesh.Trimesh(mesh.vertices[used], local.reshape(-1, 3), process=False))
    return parts


# ============================================================== the World container
def test_add_remove_ids_and_names():
    w = World()
    a = w.add("a", _box(), kind="prop")
    b = w.add("b", _box(), pose=pose_from_xyz_euler(1, 2, 3), kind="car")
    c = w.add("c", _quad(), kind="ground")
    assert (a, b, c) == (0, 1, 2)
    assert w.object_ids == {"a": 0, "b": 1, "c": 2}
    assert w.names == ["a", "b", "c"] and len(w) == 3 and "b" in w
    assert w.name_of(1) == "b" and w.ids_of_kind("car") == [1]
    rev = w.revision
    w.remove("b")
    assert w.revision > rev
    assert w.object_ids == {"a": 0, "c": 2}  # the others keep their ids
    assert w.add("d", _box()) == 3  # ids are never reused
    with pytest.raises(ValueError, match="unknown object id"):
        w.name_of(1)
    assert w.triangle_count == 12 + 2 + 12


def test_closed_flag_defaults_to_watertight_outward():
    w = World()
    w.add("box", _box())
    w.add("quad", _quad())
    w.add("quad_forced", _quad(), closed=True)
    assert w.object("box").closed and not w.object("quad").closed and w.object("quad_forced").closed


def test_add_rejects_bad_input():
    w = World()
    w.add("a", _box())
    with pytest.raises(ValueError, match="'a' is already in the world"):
        w.add("a", _box())
    with pytest.raises(ValueError, match="non-empty string"):
        w.add("", _box())
    with pytest.raises(ValueError, match="at least one face"):
        w.add("empty", trimesh.Trimesh())
    bad = _box()
    bad.vertices[0, 0] = np.nan
    with pytest.raises(ValueError, match="non-finite"):
        w.add("nan", bad)
    with pytest.raises(ValueError, match="0..255"):
        w.add("red", _box(), color=(300, 0, 0))


def test_set_pose_rejects_nan_non_rotation_and_wrong_shape():
    w = World()
    w.add("box", _box())
    T = np.eye(4)
    T[0, 3] = np.nan
    with pytest.raises(ValueError, match=r"pose of 'box'.*NaN"):
        w.set_pose("box", T)
    S = np.diag([2.0, 1.0, 1.0, 1.0])  # a scale, not a rotation
    with pytest.raises(ValueError, match=r"pose of 'box'.*not a rotation"):
        w.set_pose("box", S)
    with pytest.raises(ValueError, match=r"pose of 'box'.*4x4.*\(3, 3\)"):
        w.set_pose("box", np.eye(3))
    assert np.array_equal(w.pose("box"), np.eye(4))  # unchanged after the failures
    with pytest.raises(ValueError, match="pose of 'other'"):
        w.add("other", _box(), pose=S)


def test_unknown_name_lists_the_known_names():
    w = World()
    w.add("car", _box())
    w.add("ground", _quad())
    for call in (lambda: w.set_pose("truck", np.eye(4)), lambda: w.mesh("truck"), lambda: w.remove("truck"),
                 lambda: w.pose("truck"), lambda: w.set_visible("truck", False), lambda: w.object("truck")):
        with pytest.raises(ValueError, match=r"unknown object name 'truck'.*car, ground"):
            call()


def test_mesh_in_world_coordinates_is_the_pose_times_the_local_vertices():
    w = World()
    box = _box()
    w.add("box", box)
    T = pose_from_xyz_euler(3.0, -2.0, 1.5, 0.3, -0.2, 1.1)
    rev = w.pose_revision
    w.set_pose("box", T)
    assert w.pose_revision > rev
    local_h = np.c_[box.vertices, np.ones(len(box.vertices))]
    expected = (T @ local_h.T).T[:, :3]  # homogeneous product, written out
    np.testing.assert_allclose(w.mesh("box").vertices, expected, atol=1e-12)
    np.testing.assert_allclose(w.world_vertices("box"), expected, atol=1e-12)
    np.testing.assert_allclose(w.object("box").mesh.vertices, box.vertices)  # local mesh untouched
    m = w.mesh("box")
    m.vertices[:] = 0.0  # a copy: editing it leaves the world alone
    np.testing.assert_allclose(w.world_vertices("box"), expected, atol=1e-12)
    p = w.pose("box")
    p[0, 3] = 99.0
    assert w.pose("box")[0, 3] == pytest.approx(3.0)


def test_copy_is_independent():
    w = World()
    w.add("a", _box())
    w.add("b", _box())
    w.meta["gates"] = [1, 2]
    c = w.copy()
    c.set_pose("a", pose_from_xyz_euler(5, 0, 0))
    c.set_visible("b", False)
    c.remove("b")
    c.add("new", _quad())
    c.meta["gates"].append(3)
    assert np.array_equal(w.pose("a"), np.eye(4)) and w.object("b").visible
    assert w.names == ["a", "b"] and c.names == ["a", "new"]
    assert w.meta["gates"] == [1, 2]
    assert c.object_ids["new"] == 2  # ids continue from the original's counter


def test_set_visible_hides_triangles():
    w = World()
    w.add("a", _box())
    w.add("b", _quad())
    rev = w.pose_revision
    w.set_visible("a", False)
    assert w.pose_revision > rev and not w.object("a").visible
    assert w.triangle_count == 2
    w.set_visible("a", True)
    assert w.triangle_count == 14


def test_paint_face_colors_and_sky_validation():
    m = paint(trimesh.creation.box(), (10, 20, 30))
    assert np.all(face_colors(m) == (10, 20, 30)) and face_colors(m).dtype == np.uint8
    with pytest.raises(ValueError, match="3 values"):
        paint(trimesh.creation.box(), (1, 2))
    s = Sky(sun_direction=(0, 0, 5))
    assert s.sun_direction == (0.0, 0.0, 1.0)
    with pytest.raises(ValueError, match="sun_direction"):
        Sky(sun_direction=(0, 0, 0))
    with pytest.raises(ValueError, match="ambient"):
        Sky(ambient=1.5)


# ============================================================== the default world
def test_default_world_has_the_named_objects(world):
    for name, kind in [("ground", "ground"), ("road", "road"), ("lane_markings", "marking"),
                       ("cones", "cone"), ("trees", "tree"), ("buildings", "building"),
                       ("rail", "rail"), ("parked", "parked"), ("car", "car")]:
        assert world.object(name).kind == kind, name
    assert world.ids_of_kind("car") == [world.object_ids["car"]]
    assert np.array_equal(world.pose("car"), np.eye(4))
    assert default_world(seed=0).names == world.names  # scene.default_world delegates here


def test_closed_objects_are_watertight_and_wound_outwards(world):
    # reference: trimesh's own watertightness and winding tests on each object's trimesh
    for o in world.objects:
        if o.closed:
            m = world.mesh(o.name)
            assert m.is_watertight and m.is_winding_consistent, o.name
            for part in _components(m):  # every part closed with outward normals
                assert part.volume > 0, o.name
    assert world.object("car").closed and not world.object("ground").closed


def test_car_size_orientation_and_colours(world):
    car = world.mesh("car")
    lo, hi = car.bounds
    L, W, H = hi - lo
    for got, want in zip((L, W, H), scene.SEDAN_SIZE):
        assert abs(got - want) <= 0.05 * want, (got, want)
    assert lo[2] == pytest.approx(0.0, abs=1e-9)  # tyres on the ground
    assert abs(lo[0] + hi[0]) < 1e-9 and abs(lo[1] + hi[1]) < 1e-9  # origin at the footprint centre
    cols = world.object("car").colors
    centres = car.triangles_center
    body = np.all(cols == (30, 80, 200), axis=1)
    assert body.sum() > 0.1 * len(cols)
    head = np.all(cols == scene._HEAD, axis=1)
    tail = np.all(cols == scene._TAIL, axis=1)
    glass = np.all(cols == scene._GLASS, axis=1)
    assert head.any() and tail.any() and glass.any()
    assert centres[head, 0].min() > 2.0 and centres[tail, 0].max() < -2.0  # faces +X
    assert centres[glass, 2].min() > 0.85  # windows above the belt line
    tyres = np.all(cols == scene._TYRE, axis=1)
    assert centres[tyres, 2].max() < 0.7 and len(_components(trimesh.Trimesh(
        car.vertices, car.faces[tyres], process=False))) >= 4
    red = scene.make_sedan((200, 0, 0))
    assert np.sum(np.all(face_colors(red) == (200, 0, 0), axis=1)) == body.sum()
    with pytest.raises(ValueError, match="car colour"):
        scene.make_sedan((0, 0, 256))


def test_add_car_puts_a_second_car_where_asked():
    w = World()
    T = pose_from_xyz_euler(5.0, 2.0, 0.0, yaw=0.3)
    i = scene.add_car(w, "car2", (200, 30, 30), pose=T)
    assert w.object("car2").kind == "car" and w.object_ids["car2"] == i
    c = w.world_vertices("car2").mean(axis=0)
    assert np.hypot(c[0] - 5.0, c[1] - 2.0) < 0.3


def test_gates_match_the_facts_table():
    assert len(scene.GATES) == 3
    for g, (x0, x1, yc, width) in zip(scene.GATES, FACTS_GATES):
        assert (g.x_from, g.x_to, g.y_centre, g.width) == (x0, x1, yc, width)
        assert g.y_left == pytest.approx(yc + width / 2) and g.y_right == pytest.approx(yc - width / 2)
        assert g.contains((x0 + x1) / 2, yc) and not g.contains(x1 + 1, yc)
    assert [g.length for g in scene.GATES] == pytest.approx([15.0, 25.0, 30.0])
    with pytest.raises(Exception):
        scene.GATES[0].width = 3.0  # frozen


def test_cones_stand_on_the_gate_edges(world):
    cones = [c for c in _components(world.mesh("cones"))]
    assert len(world.object("cones").mesh.faces) == 16 * len(cones)
    bases = []
    for c in cones:
        v = c.vertices
        assert v[:, 2].min() == pytest.approx(0.0) and v[:, 2].max() == pytest.approx(scene.CONE_HEIGHT)
        bases.append(v[np.abs(v[:, 2]) < 1e-9, :2].mean(axis=0))
    bases = np.asarray(bases)
    used = np.zeros(len(bases), bool)
    for g in scene.GATES:
        for y in (g.y_left, g.y_right):
            on = (np.abs(bases[:, 1] - y) < 1e-6) & (bases[:, 0] > g.x_from - 1e-6) & (bases[:, 0] < g.x_to + 1e-6)
            xs = np.sort(bases[on, 0])
            assert xs[0] == pytest.approx(g.x_from) and xs[-1] == pytest.approx(g.x_to)
            assert np.diff(xs).max() <= scene.CONE_SPACING + 1e-9
            used |= on
    assert used.all()  # no stray cone off the gate edges
    np.testing.assert_allclose(np.asarray(world.meta["cone_positions"]), scene.cone_positions())
    colours = world.object("cones").colors
    orange = np.all(colours == scene._CONE_ORANGE, axis=1).mean()
    white = np.all(colours == scene._CONE_WHITE, axis=1).mean()
    assert orange > 0.5 and white > 0.2 and orange + white == pytest.approx(1.0)


def test_road_lanes_and_markings(world):
    road = world.mesh("road")
    lo, hi = road.bounds
    assert lo[0] <= -50 and hi[0] >= 600
    assert lo[1] == pytest.approx(-1.9) and hi[1] == pytest.approx(5.6)
    assert np.allclose(road.vertices[:, 2], 0.02)
    for yc in (0.0, 3.5):  # both lane centres on the asphalt, with room for the car
        assert lo[1] + 0.9 < yc < hi[1] - 0.9
    for g in scene.GATES:  # every gate lies on the road
        assert lo[1] < g.y_right and g.y_left < hi[1] and lo[0] < g.x_from and g.x_to < hi[0]
    marks = world.mesh("lane_markings")
    assert np.allclose(marks.vertices[:, 2], 0.03)
    assert marks.bounds[0][1] > lo[1] and marks.bounds[1][1] < hi[1]
    centre = np.abs(marks.triangles_center[:, 1] - 1.75) < 0.1
    assert 20 < centre.sum() < len(marks.faces)  # dashes plus solid edge lines
    assert np.all(face_colors(world.object("road").mesh).max(axis=1) < 90)  # dark asphalt
    meta = world.meta
    assert meta["lane_centres"] == [0.0, 3.5] and meta["seed"] == 0
    assert meta["road"]["x_from"] == lo[0] and meta["road"]["x_to"] == hi[0]
    assert [(g["x_from"], g["x_to"], g["y_centre"], g["width"]) for g in meta["gates"]] == FACTS_GATES


def test_ground_is_flat_wide_and_not_one_colour(world):
    g = world.mesh("ground")
    assert np.all(g.vertices[:, 2] == 0.0)
    lo, hi = g.bounds
    assert lo[0] <= -400 and hi[0] >= 1000 and lo[1] <= -400 and hi[1] >= 400
    assert np.all(g.face_normals[:, 2] > 0.999)  # faces up
    cols = world.object("ground").colors.astype(float)
    assert len(np.unique(cols, axis=0)) > 50
    assert np.all(cols[:, 1] >= cols[:, 2])  # greens and browns, never blue
    assert cols[:, 1].mean() > cols[:, 0].mean()


def test_clutter_keeps_off_the_road_and_the_gates(world):
    for name in CLUTTER:
        v = world.world_vertices(name)
        assert np.all(np.abs(v[:, 1] - 1.85) > 6.0), name
        assert np.all(v[:, 2] >= -1e-9), name
        assert np.all(np.hypot(v[:, 0], v[:, 1]) > 20.0), name  # clear of the frame-acquisition hemisphere
        for g in scene.GATES:
            inside = (v[:, 0] >= g.x_from) & (v[:, 0] <= g.x_to) & (v[:, 1] >= g.y_right) & (v[:, 1] <= g.y_left)
            assert not inside.any(), name
    assert len(_components(world.mesh("buildings"))) >= 4
    assert len(_components(world.mesh("trees"))) >= 40  # trunk + crown per tree
    near = [np.abs(c.vertices[:, 1] - 1.85).min() < 25 for c in _components(world.mesh("trees"))]
    assert sum(near) >= 10  # some close enough to show in negative images


@pytest.mark.parametrize("car_color", [(30, 80, 200), (236, 236, 232), (185, 40, 34), (150, 152, 158)])
def test_parked_objects_are_not_in_the_car_colour(car_color):
    w = scene.build_default_world(seed=3, car_color=car_color)
    cols = w.object("parked").colors.astype(float)
    assert np.linalg.norm(cols - np.asarray(car_color, float), axis=1).min() > 50
    assert np.all(w.object("car").colors[np.all(scene.make_sedan(car_color).visual.face_colors[:, :3]
                                                == car_color, axis=1)] == car_color)


def test_same_seed_same_world_other_seed_moves_the_clutter():
    a, b, c = (scene.build_default_world(seed=s) for s in (5, 5, 6))
    assert a.names == b.names == c.names
    for oa, ob in zip(a.objects, b.objects):
        assert np.array_equal(oa.mesh.vertices, ob.mesh.vertices) and np.array_equal(oa.colors, ob.colors)
        assert np.array_equal(oa.pose, ob.pose)
    for name in CLUTTER[:2] + ("parked",):
        va, vc = a.object(name).mesh.vertices, c.object(name).mesh.vertices
        assert va.shape != vc.shape or not np.allclose(va, vc), name
    for name in ("road", "lane_markings", "cones", "car"):  # the course itself does not move
        assert np.array_equal(a.object(name).mesh.vertices, c.object(name).mesh.vertices)
    assert c.meta["seed"] == 6


def test_bad_seed_and_colour_are_refused():
    for seed in (-1, 1.5, "0", True):
        with pytest.raises(ValueError, match="seed"):
            scene.build_default_world(seed=seed)
    with pytest.raises(ValueError, match="car_color"):
        scene.build_default_world(car_color=(0, 0))


def test_triangle_budget(world):
    assert world.triangle_count <= 2500
    assert len(world.object("car").mesh.faces) <= 400
    assert len(scene.make_cone().faces) <= 16
    rng = np.random.default_rng(0)
    for conifer in (True, False):
        assert len(scene.make_tree(rng, conifer=conifer).faces) <= 20
    for _ in range(20):
        assert len(scene.make_building(rng).faces) <= 24
        assert len(scene.make_tree(rng).faces) <= 20
    for seed in range(1, 4):
        assert scene.build_default_world(seed=seed).triangle_count <= 2500


def test_quadrotor_plus_configuration_with_a_red_front_rotor():
    q = scene.make_quadrotor(arm=0.23)
    assert q.is_watertight and q.is_winding_consistent
    lo, hi = q.bounds
    assert hi[0] == pytest.approx(0.23 * 1.45) and lo[1] == pytest.approx(-0.23 * 1.45)
    red = np.all(face_colors(q) == (220, 30, 30), axis=1)
    assert red.any() and q.triangles_center[red, 0].min() > 0.1
    assert np.abs(q.triangles_center[red, 1]).max() < 0.12
    assert len(q.faces) < 400
    with pytest.raises(ValueError, match="arm"):
        scene.make_quadrotor(arm=0)


# ============================================================== files
@pytest.mark.parametrize("suffix", [".glb", ".obj"])
def test_load_model_round_trip(tmp_path, suffix):
    sedan = scene.make_sedan((30, 80, 200))
    path = scene.export_model(sedan, tmp_path / f"car{suffix}")
    w = World()
    i = w.load_model("mine", path, pose=pose_from_xyz_euler(10, 0, 0))
    o = w.object("mine")
    assert o.kind == "car" and w.object_ids["mine"] == i and not o.closed
    assert len(o.mesh.faces) == len(sedan.faces)
    np.testing.assert_allclose(o.mesh.bounds, sedan.bounds, atol=1e-3)  # size and +X forward kept
    assert {tuple(c) for c in o.colors} == {tuple(c) for c in face_colors(sedan)}
    head = np.all(o.colors == scene._HEAD, axis=1)
    assert o.mesh.triangles_center[head, 0].min() > 2.0  # still facing +X
    assert w.world_vertices("mine")[:, 0].min() == pytest.approx(10 + sedan.bounds[0][0], abs=1e-3)
    w.load_model("scaled", path, length_m=2 * sedan.extents[0])
    assert w.object("scaled").mesh.extents[0] == pytest.approx(2 * sedan.extents[0], rel=1e-6)


def test_load_model_bad_files(tmp_path):
    w = World()
    with pytest.raises(ValueError, match="does not exist"):
        w.load_model("x", tmp_path / "none.glb")
    junk = tmp_path / "junk.glb"
    junk.write_bytes(b"not a model")
    with pytest.raises(ValueError, match="junk.glb"):
        w.load_model("x", junk)
    with pytest.raises(ValueError, match="not supported"):
        scene.export_model(scene.make_cone(), tmp_path / "cone.fbx")


def test_committed_assets_match_the_code():
    from matfly_core.common.resources import data_file
    assert data_file("params/scene.json") == ROOT / "matfly_core" / "data" / "params" / "scene.json"
    params = json.loads(data_file("params/scene.json").read_text())
    assert params == json.loads(json.dumps(scene.scene_params()))  # rebuilt after every change
    for g, row in zip(scene.GATES, params["gates"]):
        assert (row["x_from"], row["x_to"], row["y_centre"], row["width"]) == (g.x_from, g.x_to, g.y_centre, g.width)
        assert row["y_left"] == pytest.approx(g.y_left) and row["y_right"] == pytest.approx(g.y_right)
    assert params["lane_centres"] == list(scene.ROAD.lane_centres)
    w = World()
    for name, size in (("sedan", scene.SEDAN_SIZE), ("cone", None), ("quadrotor", None)):
        path = data_file(f"models/{name}.glb")
        assert path.is_file() and path.stat().st_size < 100_000
        w.load_model(name, path)
        if size:
            np.testing.assert_allclose(w.object(name).mesh.extents, size, rtol=0.05)
    assert w.object("cone").mesh.extents[2] == pytest.approx(scene.CONE_HEIGHT)
