"""Tests of matfly_core.scenario.car_bodies: the body styles against their real cars' figures, the
painting of a user's model, the named colours.

Independent references: the manufacturers' length / width / height quoted in the module
table (to 1 cm), trimesh's own watertightness and volume, and the renderer's id image."""
from __future__ import annotations

import numpy as np
import pytest
import trimesh

from matfly_core.scenario.car_bodies import (BODIES, BODY_SPECS, CAR_COLORS, body_size, find_car_model, load_car_model,
                                    make_car, paint_body, parse_car_color)
from matfly_core.scenario.scene import SEDAN_SIZE, make_sedan
from matfly_core.scenario.world import World

#: (length, width, height) m of the real cars named in the module table
REAL = {"sedan": (4.70, 1.80, 1.45), "hatchback": (4.28, 1.79, 1.46), "estate": (4.69, 1.83, 1.47),
        "suv": (4.60, 1.86, 1.69), "pickup": (5.33, 1.86, 1.82)}


@pytest.mark.parametrize("body", BODIES)
def test_each_body_has_its_real_cars_size_and_is_a_closed_solid(body):
    m = make_car(body, (120, 130, 140))
    ext = m.extents
    L, W, H = REAL[body]
    assert abs(ext[0] - L) <= 0.02 and abs(ext[1] - W) <= 0.02 and abs(ext[2] - H) <= 0.02, ext
    assert body_size(body) == pytest.approx((L, W, H), abs=1e-9)
    assert m.is_watertight and m.volume > 0                        # back faces may be culled
    lo = m.bounds[0]
    assert abs(lo[2]) < 1e-9 and abs(m.bounds[0][0] + m.bounds[1][0]) < 0.05   # on the ground, centred
    assert 250 <= len(m.faces) <= 400                              # low-poly, about the sedan's count


def test_the_sedan_is_the_papers_car_byte_for_byte():
    a, b = make_car("sedan", (30, 80, 200)), make_sedan((30, 80, 200))
    assert np.array_equal(a.vertices, b.vertices) and np.array_equal(a.faces, b.faces)
    assert tuple(SEDAN_SIZE) == REAL["sedan"]


def test_paint_and_bad_bodies():
    m = make_car("suv", (10, 200, 30))
    colours = {tuple(c) for c in np.asarray(m.visual.face_colors)[:, :3]}
    assert (10, 200, 30) in colours and len(colours) >= 5          # body, glass, tyres, rims, lights
    with pytest.raises(ValueError, match="unknown car body"):
        make_car("limousine")
    with pytest.raises(ValueError, match="0..255"):
        make_car("suv", (300, 0, 0))
    assert set(BODY_SPECS) | {"sedan"} == set(BODIES)


def test_paint_body_repaints_the_colour_covering_most_surface():
    m = make_car("hatchback", (200, 30, 30))
    p = paint_body(m, (0, 255, 0))
    before, after = np.asarray(m.visual.face_colors)[:, :3], np.asarray(p.visual.face_colors)[:, :3]
    body = np.all(before == (200, 30, 30), axis=1)
    assert np.all(after[body] == (0, 255, 0)) and np.array_equal(after[~body], before[~body])


def test_a_users_model_is_loaded_scaled_painted_and_keeps_the_car_pose(tmp_path):
    w = World()
    w.add("car", make_car("sedan"), kind="car", closed=True)
    T = np.eye(4)
    T[:3, 3] = (5.0, 1.0, 0.0)
    w.set_pose("car", T)
    oid = load_car_model(w, "car", "coupe.glb", length_m=4.70, color=CAR_COLORS["white"])
    assert w.object("car").kind == "car" and w.object_ids["car"] == oid
    v = w.world_vertices("car")
    assert abs((v[:, 0].max() - v[:, 0].min()) - 4.70) < 1e-6       # scaled to the sedan's length
    assert abs(v[:, 2].min()) < 1e-9 and abs(0.5 * (v[:, 0].max() + v[:, 0].min()) - 5.0) < 1e-6
    assert (240, 240, 238) in {tuple(c) for c in w.object("car").colors}
    bad = tmp_path / "bad.obj"
    bad.write_text("this is not a mesh")
    with pytest.raises(ValueError, match="does not exist"):
        find_car_model(tmp_path / "missing.glb")
    with pytest.raises(ValueError):
        load_car_model(w, "car", str(bad))


def test_named_colours():
    assert parse_car_color("white") == CAR_COLORS["white"] == (240, 240, 238)
    assert parse_car_color(" 12, 34,56 ") == (12, 34, 56)
    for bad in ("mauve", "1,2", "1,2,300", "a,b,c"):
        with pytest.raises(ValueError, match="car colour"):
            parse_car_color(bad)


def test_details_add_a_dark_underbody_and_bumper_below_the_rear_plate():
    """with_details keeps the car's own faces and adds two closed boxes: the underbody
    between 6 cm and the body's floor, and the bumper strip behind the rear face; checked
    against the body's profile figures (BODY_SPECS) and the boxes' signed volume."""
    from matfly_core.scenario.car_bodies import BODY_SPECS, make_car, with_details
    for body in ("sedan", "hatchback", "pickup"):
        base = make_car(body, (200, 30, 30))
        m = with_details(base, body)
        n = len(base.faces)
        assert np.array_equal(np.asarray(m.faces[:n]), np.asarray(base.faces))
        assert np.array_equal(np.asarray(m.visual.face_colors[:n]), np.asarray(base.visual.face_colors))
        extra = trimesh.Trimesh(m.vertices, m.faces[n:], process=False)
        assert len(m.faces) - n == 24                       # two boxes of 12 triangles
        assert extra.volume > 0                             # outward wound: culling stays safe
        used = np.unique(m.faces[n:])
        z = np.asarray(m.vertices)[used, 2]
        floor = 0.20 if body == "sedan" else min(zz for _, zz in BODY_SPECS[body].profile)
        assert z.min() == pytest.approx(0.06) and z.max() <= floor + 0.12 + 1e-9
        x = np.asarray(m.vertices)[used, 0]
        assert x.min() < np.asarray(base.vertices)[:, 0].min()     # the bumper stands proud at the rear
