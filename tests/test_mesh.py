"""The book's own mesh (:class:`matfly_core.scenario.mesh.ColouredMesh`) against trimesh.

Reference: trimesh itself (its watertight and winding tests, ``apply_transform``,
``util.concatenate``, bounds and volume), and the renderer's images of the same world built
of trimesh meshes. The default flight's world is built without importing trimesh or
scipy.spatial (checked in a fresh interpreter's ``sys.modules``).
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import trimesh

from matfly_core.common.frames import pose_from_xyz_euler
from matfly_core.rendering.camera import Camera
from matfly_core.rendering.render import Renderer
from matfly_core.scenario.mesh import ColouredMesh, concatenate, is_mesh
from matfly_core.scenario.scene import default_world
from matfly_core.scenario.world import World

ROOT = Path(__file__).resolve().parents[1]


def _from_trimesh(m: trimesh.Trimesh) -> ColouredMesh:
    return ColouredMesh(np.asarray(m.vertices), np.asarray(m.faces), np.asarray(m.visual.face_colors)[:, :3])


def _trimesh_closed(m: trimesh.Trimesh) -> bool:
    return bool(m.is_watertight and m.is_winding_consistent and m.volume > 0)


def _box(rng) -> trimesh.Trimesh:
    m = trimesh.creation.box(rng.uniform(0.5, 3, 3))
    m.visual.face_colors = np.c_[rng.integers(0, 256, (len(m.faces), 3)), np.full(len(m.faces), 255)]
    return m


def test_closed_agrees_with_trimesh():
    rng = np.random.default_rng(0)
    cases = {}
    for o in default_world(seed=2).objects:
        cases[o.name] = o.mesh.to_trimesh()
    box = _box(rng)
    cases["box"] = box
    cases["box, one face gone"] = trimesh.Trimesh(box.vertices, box.faces[1:], process=False)
    flipped = box.faces.copy()
    flipped[3] = flipped[3, ::-1]
    cases["box, one face flipped"] = trimesh.Trimesh(box.vertices, flipped, process=False)
    cases["box wound inwards"] = trimesh.Trimesh(box.vertices, box.faces[:, ::-1], process=False)
    cases["two boxes"] = trimesh.util.concatenate([box, _box(rng)])
    cases["a face twice"] = trimesh.Trimesh(box.vertices, np.vstack([box.faces, box.faces[:1]]), process=False)
    seen = set()
    for name, m in cases.items():
        m = trimesh.Trimesh(np.asarray(m.vertices), np.asarray(m.faces), process=False)
        ours = ColouredMesh(m.vertices, m.faces, np.zeros((len(m.faces), 3), np.uint8))
        assert ours.is_closed == _trimesh_closed(m), name
        if m.is_watertight and m.is_winding_consistent:   # (trimesh mends the others first)
            assert ours.volume == pytest.approx(m.volume, rel=1e-9, abs=1e-12), name
        seen.add(ours.is_closed)
    assert seen == {True, False}


def test_transform_is_trimeshs_to_the_bit():
    rng = np.random.default_rng(1)
    base = _box(rng)
    transforms = [pose_from_xyz_euler(*rng.uniform(-50, 50, 3), *rng.uniform(-3, 3, 3)) for _ in range(5)]
    transforms += [np.diag([1.0, -1.0, 1.0, 1.0]), np.eye(4), np.diag([2.0, 2.0, 0.5, 1.0])]
    for T in transforms:
        theirs = base.copy()
        theirs.apply_transform(T)
        ours = _from_trimesh(base).apply_transform(T)
        assert np.array_equal(ours.vertices, theirs.vertices)
        assert np.array_equal(ours.faces, theirs.faces)          # a mirror reverses the winding in both
        np.testing.assert_array_equal(ours.bounds, theirs.bounds)
        np.testing.assert_allclose(ours.extents, theirs.extents, rtol=0, atol=1e-12)
        np.testing.assert_array_equal(ours.triangles, theirs.triangles)


def test_round_trip_and_concatenate_match_trimesh():
    rng = np.random.default_rng(2)
    a, b = _box(rng), _box(rng)
    b.apply_translation((5, 0, 0))
    ours = concatenate([_from_trimesh(a), _from_trimesh(b)])
    theirs = trimesh.util.concatenate([a, b])
    assert np.array_equal(ours.vertices, theirs.vertices) and np.array_equal(ours.faces, theirs.faces)
    assert np.array_equal(ours.colors, np.asarray(theirs.visual.face_colors)[:, :3])
    back = ours.to_trimesh()
    assert np.array_equal(back.vertices, ours.vertices) and np.array_equal(back.faces, ours.faces)
    assert np.array_equal(np.asarray(back.visual.face_colors)[:, :3], ours.colors)
    c = ours.copy()
    c.vertices[0] += 1.0
    assert not np.array_equal(c.vertices, ours.vertices)       # an independent copy
    assert is_mesh(ours) and is_mesh(theirs) and not is_mesh(ours.vertices)


def test_a_world_of_either_kind_renders_the_same():
    world = default_world(seed=4)
    twin = World(world.sky)
    for o in world.objects:
        twin.add(o.name, o.mesh.to_trimesh(), o.pose, kind=o.kind, closed=o.closed)
        assert twin.object(o.name).closed == o.closed
    r = Renderer()
    for pose in (pose_from_xyz_euler(-12, 0, 6, 0, 0.35, 0), pose_from_xyz_euler(40, 6, 3, 0, 0.1, -0.6)):
        cam = Camera(width=160, height=120).look_at(pose[:3, 3], (10.0, 0.0, 0.5))
        a, b = r.render(world, cam), r.render(twin, cam)
        assert np.array_equal(a.rgb, b.rgb) and np.array_equal(a.depth, b.depth) and np.array_equal(a.ids, b.ids)
    # a world object made of the book's mesh takes the same closed test as trimesh's default
    w = World()
    box = _box(np.random.default_rng(3))
    w.add("ours", _from_trimesh(box))
    w.add("theirs", box)
    assert w.object("ours").closed == w.object("theirs").closed is True
    assert isinstance(w.mesh("ours"), trimesh.Trimesh)


def test_bad_meshes_are_refused():
    V, F, C = np.zeros((3, 3)), np.array([[0, 1, 2]]), np.zeros((1, 3), np.uint8)
    for args, what in [((V[:, :2], F, C), "vertices"), ((V, F[:, :2], C), "faces"), ((V, F + 1, C), "faces index"),
                       ((V, F, C.astype(float)), "colors"), ((V, F, C[:0]), "colors")]:
        with pytest.raises(ValueError, match=what):
            ColouredMesh(*args)
    with pytest.raises(ValueError, match="4 x 4"):
        ColouredMesh(V, F, C).apply_transform(np.eye(3))
    with pytest.raises(ValueError, match="needs a trimesh.Trimesh or ColouredMesh"):
        World().add("x", V)
    with pytest.raises(ValueError, match="at least one mesh"):
        concatenate([])


def _heavy_modules(code: str) -> set[str]:
    """The trimesh and scipy modules a fresh interpreter holds after ``code``."""
    code += "\nimport json, sys\nprint(json.dumps(sorted(m for m in sys.modules if m.split('.')[0] in ('trimesh', 'scipy'))))\n"
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120,
                       env=os.environ | {"PYTHONPATH": str(ROOT)})
    assert r.returncode == 0, r.stderr
    return set(json.loads(r.stdout))


def test_the_flights_world_needs_no_trimesh():
    """Building and rendering the flights' worlds imports no trimesh, and of scipy only what
    numba loads for the rasteriser's compiled loops (its linear algebra, in the loading thread:
    the same modules as loading the loops alone; none of scipy.spatial and scipy.optimize,
    which trimesh brought)."""
    flight = _heavy_modules("from matfly_core.scenario.scenarios import get_scenario\n"
                            "from matfly_core.rendering.camera import Camera\n"
                            "from matfly_core.rendering.render import Renderer\n"
                            "for name in ('object_tracking', 'two_cars'):\n"
                            "    sc = get_scenario(name)\n"
                            "    r = Renderer()\n"
                            "    r.render(sc.world_at(1.0), Camera(width=80, height=60))\n"
                            "    r.warm_up()\n")
    loops_alone = _heavy_modules("from matfly_core.rendering import raster_kernels\nraster_kernels.warm_up()")
    assert not any(m.split(".")[0] == "trimesh" for m in flight)
    assert flight <= loops_alone, sorted(flight - loops_alone)
    assert not any(m.startswith(("scipy.spatial", "scipy.optimize")) for m in flight)


def test_the_default_detectors_first_box_needs_no_scipy_ndimage():
    """The default detector's first box on a flight's frame (the cascade, then GrabCut) imports
    no scipy.ndimage: the auto-labeller's segmentation needs it, and once loaded with the
    refinement it cost the flight's first frame 0.7 s."""
    first = _heavy_modules("from matfly_core.scenario.scenarios import get_scenario\n"
                           "from matfly_core.rendering.camera import Camera\n"
                           "from matfly_core.rendering.render import Renderer\n"
                           "from matfly_core.detect.default import default_detector\n"
                           "import numpy as np\n"
                           "sc = get_scenario('object_tracking')\n"
                           "frame = Renderer(kernels='numpy').render(sc.world_at(0.0), Camera(width=400, height=300))\n"
                           "det = default_detector()\n"
                           "det.detect(frame.rgb)\n"
                           "from matfly_core.detect.refine import refine_box\n"
                           "refine_box(frame.rgb, (150, 100, 60, 40))\n")
    assert not any(m.startswith("scipy.ndimage") for m in first), sorted(first)
