"""The study grid: keys read from the dataclasses, values parsed and checked before anything
runs, run ids that are a hash of the whole configuration.

References: the dataclasses' own field lists (``dataclasses.fields``), the configurations
built directly with ``FlightConfig.for_scenario``, and an independent re-computation of the
run id (hashlib over ``json.dumps``) plus the same id computed in a fresh interpreter.
"""
from __future__ import annotations

import dataclasses
import hashlib
import json
import os
import subprocess
import sys
from dataclasses import fields

import pytest

from matfly_core.loop import sim
from matfly_core.flight_control.controller import FlightGains
from matfly_core.flight_control.reference import ReferenceGains
from matfly_core.scenario.scenarios import SCENARIOS
from matfly_core.loop.sim import FlightConfig
from matfly_core.sweep import Grid, known_keys, run_id
from matfly_core.vision import DEFAULT_CASCADE


def test_every_flightconfig_field_and_scenario_parameter_is_a_key():
    keys = known_keys()
    for f in fields(FlightConfig):
        if f.name != "scenario_params":
            assert keys[f.name].target == "config", f.name
    for name, (cls, _build) in SCENARIOS.items():
        for f in fields(cls):
            assert f.name in keys, (name, f.name)
            if f.name not in {g.name for g in fields(FlightConfig)}:
                assert keys[f.name].target == "scenario" and name in keys[f.name].scenarios


def test_a_new_flightconfig_field_is_a_key_without_code_change(monkeypatch):
    # a FlightConfig grown by one field (as a later version may add one)
    Grown = dataclasses.make_dataclass("FlightConfig", [("wind", str, dataclasses.field(default="calm")),
                                                        ("gusts", bool, dataclasses.field(default=False))],
                                       bases=(FlightConfig,), frozen=True)
    monkeypatch.setattr(sim, "FlightConfig", Grown)
    runs = Grid.parse("wind=calm,breeze gusts=true,false seed=3").runs()
    assert sorted((r.config.wind, r.config.gusts) for r in runs) == [
        ("breeze", False), ("breeze", True), ("calm", False), ("calm", True)]
    assert len({r.run_id for r in runs}) == 4
    assert all(isinstance(r.config, Grown) and r.config.seed == 3 for r in runs)


def test_car_colours_and_camera_effects_are_keys():
    from matfly_core.rendering.effects import Effects
    runs = Grid.parse("car_color=white,black,'200,30,30' effects=none,'noise=6,blur=1' seed=0").runs()
    got = sorted((r.labels["car_color"], r.labels["effects"], r.config.car_color, r.config.effects) for r in runs)
    assert len(got) == 6 and len({r.run_id for r in runs}) == 6
    assert ("white", "none", (240, 240, 238), None) in got
    assert ("200,30,30", "noise=6,blur=1", (200, 30, 30), Effects(noise_sigma=6, blur_sigma=1)) in got
    with pytest.raises(ValueError, match="car colour"):
        Grid.parse("car_color=mauve").runs()
    with pytest.raises(ValueError, match="effect"):
        Grid.parse("effects='fog=1'").runs()


def test_values_ranges_tuples_and_the_runs_they_make():
    g = Grid.parse("scenario=two_cars seed=0..2 duration=1..2:0.5 offset=side,[0.5,0,-2.5] standoff='15'")
    assert g.labels() == {"scenario": ["two_cars"], "seed": [0, 1, 2], "duration": [1.0, 1.5, 2.0],
                          "offset": ["side", "[0.5, 0.0, -2.5]"], "standoff": [15.0]}
    runs = g.runs()
    assert len(runs) == 3 * 3 * 2
    r = runs[-1]
    expected = FlightConfig.for_scenario("two_cars", seed=2, duration=2.0, standoff=15.0,
                                         scenario_params={"offset": (0.5, 0.0, -2.5)})
    assert r.config == expected and r.run_id == run_id(expected)
    assert Grid.parse("duration=0..0.3:0.1").labels()["duration"] == [0.0, 0.1, 0.2, 0.3]
    assert Grid.parse("esp=true,off mu='0.9'").labels() == {"esp": [True, False], "mu": [0.9]}
    assert Grid.parse("seed=0,0,1,0..1").labels() == {"seed": [0, 1]}          # repeats once
    assert Grid.parse("area_ref=none,1000").labels() == {"area_ref": ["none", 1000.0]}


def test_gain_sets_by_name():
    runs = {(r.labels["scenario"], r.labels["reference_gains"], r.labels["flight_gains"]): r.config
            for r in Grid.parse("scenario=object_tracking,speed_change gains=default,paper "
                                "flight_gains=default,paper vision=cascade").runs()}
    assert runs[("object_tracking", "paper", "default")].reference_gains == ReferenceGains.paper()
    assert runs[("object_tracking", "default", "default")].reference_gains == sim.default_reference_gains("cascade")
    # the paper's flight gains keep each scenario's tilt limit (15 deg, 85 deg for the speed change)
    book_ot = FlightConfig.for_scenario("object_tracking").flight_gains
    book_sc = FlightConfig.for_scenario("speed_change").flight_gains
    assert runs[("object_tracking", "default", "default")].flight_gains == book_ot
    assert runs[("speed_change", "default", "default")].flight_gains == book_sc
    assert runs[("object_tracking", "default", "paper")].flight_gains == FlightGains.paper().with_(max_tilt_deg=15.0)
    assert runs[("speed_change", "default", "paper")].flight_gains == FlightGains.paper().with_(max_tilt_deg=85.0)
    # a JSON object of fields
    (r,) = Grid.parse('reference_gains={"kp_x":0.4}').runs()
    assert r.config.reference_gains == ReferenceGains(kp_x=0.4)


def test_a_scenario_parameter_applies_to_its_scenarios_only():
    runs = Grid.parse("scenario=object_tracking,two_cars offset=side,ahead").runs()
    # object_tracking has no offset: its two combinations are one flight
    assert len(runs) == 3
    ot = [r for r in runs if r.config.scenario == "object_tracking"]
    assert len(ot) == 1 and ot[0].labels["offset"] is None and ot[0].config.scenario_params == {}


def test_toml_spec_is_the_same_study(tmp_path):
    spec = tmp_path / "study.toml"
    spec.write_text('[grid]\nscenario = ["object_tracking", "two_cars"]\nseed = "0..2"\n'
                    'vision = "cascade,ground_truth"\ngains = ["default", "paper"]\nduration = 2\n'
                    'offset = [[0.5, 0, -2.5], "side"]\n')
    a = Grid.from_toml(spec)
    b = Grid.parse("scenario=object_tracking,two_cars seed=0..2 vision=cascade,ground_truth "
                   "gains=default,paper duration=2 offset=[0.5,0,-2.5],side")
    assert a.labels() == b.labels()
    assert [r.run_id for r in a.runs()] == [r.run_id for r in b.runs()]


@pytest.mark.parametrize("text, words", [
    ("sonar=1", ["unknown grid key 'sonar'", "allowed:", "vision", "offset"]),
    ("vision=sonar", ["grid key 'vision'", "unknown vision mode 'sonar'", "allowed: ground_truth, cascade,",
                      "module:Class"]),
    ("seed=5..2", ["grid key 'seed'", "empty range '5..2'"]),
    ("duration=3..1:0.5", ["grid key 'duration'", "empty range"]),
    ("seed=1.5", ["grid key 'seed'", "'1.5' is not an integer"]),
    ("esp=maybe", ["'maybe' is not a boolean"]),
    ("gains=mine", ["'mine' is not a ReferenceGains", "default, paper"]),
    ("duration=200", ["duration=200", "(0, 120]"]),
    ("offset=side", ["'offset' is a parameter of scenario(s) two_cars", "object_tracking"]),
    ("scenario_params=x", ["not sweepable"]),
    ("seed=1 seed=2", ["given twice"]),
    ("seed=", ["has no value"]),
    ("seed", ["is not key=values"]),
    ("", ["the grid is empty"]),
])
def test_bad_grids_name_the_bad_key_or_value(text, words):
    with pytest.raises(ValueError) as e:
        Grid.parse(text).runs()
    msg = str(e.value)
    assert "\n" not in msg
    for w in words:
        assert w in msg, (w, msg)


def test_run_id_is_the_hash_of_the_whole_configuration():
    cfg = FlightConfig.for_scenario("two_cars", vision="cascade", seed=4, duration=5.0,
                                    scenario_params={"offset": "side"})
    params = SCENARIOS["two_cars"][0](seed=4, duration=5.0, offset="side")
    shipped = hashlib.sha256(DEFAULT_CASCADE.read_bytes()).hexdigest()
    doc = {"flight": cfg.as_dict(), "scenario": {**dataclasses.asdict(params), "__class__": "TwoCarsParams"},
           "detector_sha256": shipped}
    expected = hashlib.sha256(json.dumps(doc, sort_keys=True, separators=(",", ":")).encode()).hexdigest()[:16]
    assert run_id(cfg) == expected
    # every change of the configuration changes it
    others = [cfg.with_(seed=5), cfg.with_(standoff=14.0), cfg.with_(vision="ground_truth"),
              cfg.with_(reference_gains=ReferenceGains.paper()), cfg.with_(scenario_params={"offset": "ahead"}),
              cfg.with_(flight_gains=cfg.flight_gains.with_(max_tilt_deg=16.0))]
    assert len({run_id(c) for c in others} | {run_id(cfg)}) == len(others) + 1


def test_run_id_knows_the_cascade_files_content(tmp_path):
    # a cascade retrained in place (same path, other bytes) is another run: a resumed study never mixes them
    xml = tmp_path / "mine.xml"
    xml.write_bytes(DEFAULT_CASCADE.read_bytes())
    cfg = FlightConfig.for_scenario("object_tracking", vision="cascade", detector=str(xml))
    before = run_id(cfg)
    assert before == run_id(cfg.with_(detector=str(xml)))
    xml.write_bytes(DEFAULT_CASCADE.read_bytes().replace(b"</opencv_storage>", b"<!-- retrained -->\n</opencv_storage>"))
    assert run_id(cfg) != before
    # the true boxes load no cascade, so their id neither reads nor needs the file
    assert run_id(cfg.with_(vision="ground_truth", detector=str(tmp_path / "missing.xml")))
    with pytest.raises(ValueError, match="not found"):
        run_id(cfg.with_(detector=str(tmp_path / "missing.xml")))


def test_run_id_is_the_same_in_another_interpreter():
    cfg = FlightConfig.for_scenario("speed_change", vision="cascade", seed=2)
    code = ("from matfly_core.loop.sim import FlightConfig; from matfly_core.sweep import run_id; "
            "print(run_id(FlightConfig.for_scenario('speed_change', vision='cascade', seed=2)))")
    env = dict(os.environ, PYTHONHASHSEED="12345")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True,
                         cwd="/")
    assert out.stdout.strip() == run_id(cfg)
