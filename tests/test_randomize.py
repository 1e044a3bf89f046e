"""Tests of matfly_core.training.randomize and the randomised training set.

Independent references: the market shares quoted from the colour report (PAINTS), the
renderer itself (a frame re-rendered from the conditions written beside its label gives
the same bytes), byte comparison of runs with 1 and 2 workers."""
from __future__ import annotations

import csv
import json
from dataclasses import replace

import cv2
import numpy as np
import pytest

from matfly_core.training import dataset as D
from matfly_core.training.randomize import (CONDITION_COLUMNS, PAINTS, ConditionedWorlds, RandomizeParams, draw_conditions,
                                   draw_paint)
from matfly_core.rendering.render import render


def test_paints_are_drawn_at_their_market_shares():
    rng = np.random.default_rng(0)
    n = 20000
    names = [draw_paint(rng)[0] for _ in range(n)]
    for p in PAINTS:
        got = names.count(p.name) / n
        sd = np.sqrt(p.share * (1 - p.share) / n)
        assert abs(got - p.share) < 5 * sd + 1e-3, (p.name, got, p.share)
    assert abs(sum(p.share for p in PAINTS) - 1.0) < 1e-9


def test_each_family_stays_in_its_shades():
    rng = np.random.default_rng(1)
    for _ in range(500):
        name, rgb = draw_paint(rng)
        hsv = cv2.cvtColor(np.uint8([[rgb]]), cv2.COLOR_RGB2HSV)[0, 0].astype(int)
        if name == "white":
            assert hsv[2] >= 220 and hsv[1] <= 20
        if name == "black":
            assert hsv[2] <= 45
        if name in ("red", "blue", "yellow_gold"):
            assert hsv[1] >= 130          # saturated paints


def test_draws_are_seeded_and_in_range():
    p = RandomizeParams()
    a = [draw_conditions(np.random.default_rng([3, k]), p, 2) for k in range(300)]
    b = [draw_conditions(np.random.default_rng([3, k]), p, 2) for k in range(300)]
    assert a == b
    assert {c.body for c in a} == set(p.bodies)
    assert all(2000 <= c.clutter_seed < 2000 + p.clutter_layouts for c in a)
    assert all(p.sun_elevation_deg[0] <= c.sun_elevation_deg <= p.sun_elevation_deg[1] for c in a)
    noisy = np.mean([c.effects.noise_sigma > 0 for c in a])
    assert abs(noisy - p.noise_share) < 0.1
    assert all(c.effects.noise_sigma == 0 or p.noise_sigma[0] <= c.effects.noise_sigma <= p.noise_sigma[1] for c in a)
    assert all(c.effects.jpeg_quality == 0 or 50 <= c.effects.jpeg_quality <= 95 for c in a)
    assert set(a[0].row()) == set(CONDITION_COLUMNS)
    with pytest.raises(ValueError, match="limousine"):
        RandomizeParams(bodies=("limousine",))
    with pytest.raises(ValueError, match="noise_share"):
        RandomizeParams(noise_share=2.0)


def test_a_dressed_world_keeps_its_car_id_and_its_layout():
    worlds = ConditionedWorlds()
    conds = [draw_conditions(np.random.default_rng([0, k])) for k in range(6)]
    ids = set()
    for c in conds:
        w = worlds.world(c)
        ids.add(w.object_ids["car"])
        assert w.sky.ambient == pytest.approx(c.ambient)
        cols = {tuple(int(v) for v in x) for x in w.object("car").colors}
        assert tuple(c.color) in cols
    assert len(ids) == 1


SMALL = D.AcquireParams(alpha_steps=6, beta_steps=3, negatives_ratio=1, width=96, height=72)


@pytest.fixture(scope="module")
def random_set(tmp_path_factory):
    root = tmp_path_factory.mktemp("rand") / "one"
    D.acquire(root, SMALL, workers=1, progress=False)
    return root


def test_the_randomised_set_writes_each_frames_draw_and_reproduces_it(random_set):
    meta = json.loads((random_set / "meta.json").read_text())
    assert meta["variation"] == "randomized" and meta["params"]["variation"] == "randomized"
    rows = list(csv.DictReader(open(random_set / "labels_truth.csv")))
    negs = list(csv.DictReader(open(random_set / "negatives.csv")))
    assert len(rows) == SMALL.n_positives and len(negs) == SMALL.n_negatives
    assert len({r["paint"] for r in rows}) > 1 and len({r["body"] for r in rows}) > 1
    worlds = ConditionedWorlds()
    for k in (0, 7, 13):
        cond = D.frame_conditions(SMALL, "pos", k)
        assert {c: str(v) for c, v in cond.row().items()} == {c: rows[k][c] for c in CONDITION_COLUMNS}
        w = worlds.world(cond)
        cam = SMALL.camera().with_pose(np.array(meta["poses"]["positives"][k]["pose"]).reshape(4, 4))
        fr = render(w, cam)
        img = cv2.cvtColor(cv2.imread(str(random_set / rows[k]["path"])), cv2.COLOR_BGR2RGB)
        assert np.array_equal(img, cond.effects.apply(fr.rgb) if cond.effects.active else fr.rgb)
        box = fr.bbox(w.object_ids["car"])
        assert box == tuple(int(rows[k][c]) for c in "xywh")           # the label is the renderer's box


def test_randomised_negatives_hide_the_car_and_workers_do_not_change_bytes(random_set, tmp_path):
    meta = json.loads((random_set / "meta.json").read_text())
    worlds = ConditionedWorlds()
    for k, rec in enumerate(meta["poses"]["negatives"][:4]):
        w = worlds.world(D.frame_conditions(SMALL, "neg", k))
        w.set_visible("car", False)
        fr = render(w, SMALL.camera().with_pose(np.array(rec["pose"]).reshape(4, 4)))
        assert not np.any(fr.ids == w.object_ids["car"])
    D.acquire(tmp_path / "two", SMALL, workers=2, progress=False)
    a = {p.relative_to(random_set): p.read_bytes() for p in random_set.rglob("*") if p.is_file()}
    b = {p.relative_to(tmp_path / "two"): p.read_bytes() for p in (tmp_path / "two").rglob("*") if p.is_file()}
    assert a == b


def test_variation_is_checked_and_on_the_command_line(tmp_path):
    from matfly_core.cli import main
    with pytest.raises(ValueError, match="variation"):
        D.AcquireParams(variation="fancy")
    assert main(["acquire", "--out", str(tmp_path / "p"), "--alpha-steps", "2", "--beta-steps", "2",
                 "--negatives-ratio", "1", "--width", "64", "--height", "48", "--workers", "1", "--quiet",
                 "--variation", "paper"]) == 0
    assert json.loads((tmp_path / "p" / "meta.json").read_text())["variation"] == "paper"
    assert replace(SMALL, seed=1) != SMALL
