"""Tests of matfly_core.training.dataset: the hemisphere, the negatives, the folder on disk.

Independent references: paper eq. (1) as printed (with the axis permutation written here),
the camera's projection of the car's vertices (for the truth box), re-rendering the
negatives from the poses in meta.json, byte comparison of runs with 1 and 2 workers.
"""
from __future__ import annotations

import csv
import json

import numpy as np
import pytest
import trimesh

from matfly_core.training import dataset as D
from matfly_core.cli import main
from matfly_core.rendering.render import render
from matfly_core.scenario.world import World


def tiny_world(seed: int = 0) -> World:
    """A small scene: ground, a road, a box car at the origin, cones, a few blocks."""
    w = World()
    quad = lambda x0, x1, y0, y1, z: trimesh.Trimesh(  # noqa: E731
        vertices=[[x0, y0, z], [x1, y0, z], [x1, y1, z], [x0, y1, z]], faces=[[0, 1, 2], [0, 2, 3]])
    w.add("ground", quad(-300, 300, -300, 300, 0.0), kind="ground", color=(90, 140, 70))
    w.add("road", quad(-100, 250, -4, 4, 0.01), kind="road", color=(62, 62, 66))
    car = trimesh.creation.box(extents=(4.7, 1.8, 1.45))
    car.apply_translation((0, 0, 0.725))
    w.add("car", car, kind="car", color=(30, 80, 200))
    rng = np.random.default_rng(seed)
    for i in range(4):
        T = np.eye(4)
        T[:3, 3] = (20 + 5 * i, 3.0 * (-1) ** i, 0)
        w.add(f"cone{i}", trimesh.creation.cone(radius=0.2, height=0.7), pose=T, kind="cone",
              color=(240, 110, 20))
    for i in range(3):
        b = trimesh.creation.box(extents=(2, 2, 4))
        b.apply_translation((0, 0, 2))
        T = np.eye(4)
        T[:3, 3] = (rng.uniform(-40, 80), rng.choice([-1, 1]) * rng.uniform(12, 30), 0)
        w.add(f"block{i}", b, pose=T, kind="tree", color=(40, 90, 40))
    return w


SMALL = D.AcquireParams(alpha_steps=6, beta_steps=4, negatives_ratio=2, width=80, height=60, variation="paper")


def folder_bytes(root):
    return {str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


# ------------------------------------------------------------------ hemisphere
def test_hemisphere_is_paper_eq1_with_axes_permuted():
    a, b = D.hemisphere_grid(101, 26)
    assert len(a) == 2626
    assert np.allclose(np.diff(np.unique(a)), np.pi / 50) and np.allclose(np.diff(np.unique(b)), np.pi / 50)
    ours = D.hemisphere_eyes(a, b, 15.0)
    paper = D.paper_eq1(a, b, 15.0)            # (x, y, z), y up
    P = np.array([[0, 0, 1], [1, 0, 0], [0, 1, 0]])   # ours = P @ paper: X = z, Y = x, Z = y
    assert np.linalg.det(P) == pytest.approx(1.0)      # a rotation: handedness kept
    assert np.allclose(ours, paper @ P.T)
    assert np.allclose(np.linalg.norm(ours, axis=1), 15.0)
    assert np.all(ours[:, 2] >= -1e-9)                   # upper hemisphere
    # order: beta outer (zenith first), alpha inner
    assert b[0] == 0 and b[101] == pytest.approx(np.pi / 50) and a[1] == pytest.approx(np.pi / 50)


def test_positive_cameras_aim_at_the_car_centre():
    w = tiny_world()
    cams = D.positive_cameras(w, SMALL)
    centre, _ = D.car_sphere(w)
    assert np.allclose(centre, (0, 0, 0.725))
    for cam in cams:
        uv, depth = cam.project(centre[None])
        assert np.allclose(uv[0], (40, 30), atol=1e-6)
        assert depth[0] == pytest.approx(SMALL.radius)
        assert cam.position[2] >= SMALL.min_camera_height
    # the 6 frames at the zenith turn with alpha (a yawing drone), not 6 copies
    assert len({tuple(np.round(c.pose[:3, 0], 6)) for c in cams[:5]}) == 5


def test_bad_parameters_are_refused():
    with pytest.raises(ValueError, match="inside the car"):
        D.positive_cameras(tiny_world(), D.AcquireParams(radius=2.0))
    with pytest.raises(ValueError, match="alpha_steps"):
        D.AcquireParams(alpha_steps=0)
    with pytest.raises(ValueError, match="beta_steps"):
        D.AcquireParams(beta_steps=0)
    with pytest.raises(ValueError, match="radius"):
        D.AcquireParams(radius=-1.0)


# ------------------------------------------------------------------ the folder
@pytest.fixture(scope="module")
def small_dataset(tmp_path_factory):
    root = tmp_path_factory.mktemp("ds") / "one"
    D.acquire(root, SMALL, workers=1, progress=False, world_factory=tiny_world)
    return root


def test_folder_layout_and_truth(small_dataset):
    root = small_dataset
    meta = json.loads((root / "meta.json").read_text())
    assert meta["counts"]["positives"] == 24 and meta["counts"]["negatives"] == 48
    assert len(list((root / "positives").glob("*.png"))) == 24
    assert len(list((root / "negatives").glob("*.png"))) == 48
    assert not list(root.glob(".partial-*"))
    info = (root / "positives.info").read_text().splitlines()
    rows = list(csv.DictReader(open(root / "labels_truth.csv")))
    assert len(info) == len(rows) == 24
    w = tiny_world()
    car = w.world_vertices("car")
    cams = D.positive_cameras(w, SMALL)
    for line, row, cam in zip(info, rows, cams):
        path, count, x, y, bw, bh = line.split()
        assert path == row["path"] and count == "1"
        assert (x, y, bw, bh) == (row["x"], row["y"], row["w"], row["h"])
        # the truth box lies inside the box of the projected car corners (no occluder)
        uv, _ = cam.project(car)
        x, y, bw, bh = int(x), int(y), int(bw), int(bh)
        assert uv[:, 0].min() - 1 <= x and x + bw <= uv[:, 0].max() + 1
        assert uv[:, 1].min() - 1 <= y and y + bh <= uv[:, 1].max() + 1
        assert bw >= 0.8 * (uv[:, 0].max() - uv[:, 0].min())
        assert float(row["visible_fraction"]) > 0.98   # at most a sliver under the road
    assert (root / "negatives.txt").read_text().splitlines()[0] == "negatives/000000.png"


def test_negatives_hold_no_car_pixel(small_dataset):
    import cv2
    meta = json.loads((small_dataset / "meta.json").read_text())
    w = tiny_world()
    cam = SMALL.camera()
    car_id = w.object_ids["car"]
    for k, rec in enumerate(meta["poses"]["negatives"]):
        fr = render(w, cam.with_pose(np.array(rec["pose"]).reshape(4, 4)))
        assert not np.any(fr.ids == car_id)
        img = cv2.cvtColor(cv2.imread(str(small_dataset / f"negatives/{k:06d}.png")), cv2.COLOR_BGR2RGB)
        assert np.abs(img.astype(int) - fr.rgb).max() <= 1  # the recorded pose is the image's


def test_one_and_two_workers_write_the_same_bytes(small_dataset, tmp_path):
    D.acquire(tmp_path / "two", SMALL, workers=2, progress=False, world_factory=tiny_world)
    assert folder_bytes(tmp_path / "two") == folder_bytes(small_dataset)


def test_interrupted_run_resumes_and_matches_a_clean_run(small_dataset, tmp_path):
    calls = {"n": 0}

    def flaky(world, camera):
        calls["n"] += 1
        if calls["n"] > 40:
            raise KeyboardInterrupt("simulated interruption")
        return render(world, camera)

    flaky.__module__, flaky.__qualname__ = render.__module__, render.__qualname__  # same fingerprint
    out = tmp_path / "resumed"
    with pytest.raises(KeyboardInterrupt):
        D.acquire(out, SMALL, workers=1, progress=False, world_factory=tiny_world, renderer=flaky)
    assert not (out / "meta.json").exists() and len(list(out.glob(".partial-*"))) == 1
    calls["n"] = -10 ** 9
    D.acquire(out, SMALL, workers=1, progress=False, world_factory=tiny_world, renderer=flaky)
    assert calls["n"] + 10 ** 9 < 72          # the chunks already written were not rendered again
    assert folder_bytes(out) == folder_bytes(small_dataset)


def test_a_different_dataset_is_refused_unless_forced(small_dataset, tmp_path):
    out = tmp_path / "x"
    D.acquire(out, SMALL, workers=1, progress=False, world_factory=tiny_world)
    (out / "labels_auto.csv").write_text("old labels\n")
    other = D.AcquireParams(alpha_steps=3, beta_steps=2, negatives_ratio=1, width=80, height=60, variation="paper")
    with pytest.raises(ValueError, match="different dataset"):
        D.acquire(out, other, workers=1, progress=False, world_factory=tiny_world)
    assert folder_bytes(out)["meta.json"] == folder_bytes(small_dataset)["meta.json"]  # untouched
    D.acquire(out, other, workers=1, progress=False, world_factory=tiny_world, force=True)
    meta = json.loads((out / "meta.json").read_text())
    assert meta["counts"]["positives"] == 6
    assert len(list((out / "positives").glob("*.png"))) == 6     # nothing of the old one left
    assert not (out / "labels_auto.csv").exists()
    # the same parameters again: already complete, nothing rewritten
    before = folder_bytes(out)
    D.acquire(out, other, workers=1, progress=False, world_factory=tiny_world)
    assert folder_bytes(out) == before


def test_stray_files_without_meta_are_refused(tmp_path):
    out = tmp_path / "stray"
    (out / "positives").mkdir(parents=True)
    with pytest.raises(ValueError, match="holds files not written by `acquire`"):
        D.acquire(out, SMALL, workers=1, progress=False, world_factory=tiny_world)


def test_cli_acquire_on_the_default_world(tmp_path):
    out = tmp_path / "cli"
    args = ["acquire", "--out", str(out), "--alpha-steps", "3", "--beta-steps", "2",
            "--negatives-ratio", "1", "--width", "64", "--height", "48", "--workers", "1", "--quiet"]
    assert main(args) == 0
    meta = json.loads((out / "meta.json").read_text())
    assert meta["counts"] == {**meta["counts"], "positives": 6, "negatives": 6}
    assert meta["params"]["seed"] == 0 and meta["car"]["name"] == "car"
    assert main(["acquire", "--out", str(tmp_path / "bad"), "--radius", "1.0", "--quiet"]) == 2
    assert main(["acquire", "--out", str(tmp_path / "bad"), "--alpha-steps", "0", "--quiet"]) == 2
