"""The block interfaces (matfly_core.blocks) and the loop's use of them.

Independent references: the checked numpy path of the vehicle and controller (the loop's
plain-float path must give the same floats), a flight whose blocks are stripped down to
their interface's methods (it must fly exactly as the full objects: the loop uses nothing
else), and a vehicle that records what the loop hands it (a swapped controller's cap must
reach the rotors).
"""
from __future__ import annotations

import inspect
import math

import numpy as np
import pytest

from matfly_core import blocks as B
from matfly_core.flight_control.controller import FlightController, Reference
from matfly_core.vehicle.drone import DragQuadrotor, Quadrotor, hover_state
from matfly_core.loop.sim import Blocks, FlightConfig, default_blocks, fly
from matfly_core.vision.track import CamShiftTracker
from matfly_core.vision import GroundTruthVision, SelectorVision, load_cascade_detector

SMALL = dict(width=160, height=120)


def test_the_book_blocks_offer_their_interfaces():
    cfg = FlightConfig(duration=1.0, **SMALL)
    b = default_blocks(cfg)
    cases = [(b.scenario, "scenario"), (b.renderer, "renderer"), (b.vision, "vision"),
             (b.reference, "reference"), (b.controller, "controller"), (b.vehicle, "vehicle"),
             (DragQuadrotor(Quadrotor(), 0.01), "vehicle"), (GroundTruthVision(), "vision"),
             (CamShiftTracker(), "tracker"), (load_cascade_detector(None), "detector"),
             (SelectorVision(load_cascade_detector(None)), "vision")]
    for obj, kind in cases:
        B.check_block(obj, kind)                                   # no error
        B.check_block(obj, B.BLOCK_KINDS[kind])                    # the interface itself works too
        assert isinstance(obj, B.BLOCK_KINDS[kind]), (type(obj).__name__, kind)


def test_check_block_names_what_is_missing():
    class OldController:                  # the contract before: a private _update
        def reset(self):
            pass

        def _update(self, s, ref, dt):
            return [0.0] * 4

    with pytest.raises(ValueError, match=r"controller block OldController lacks update\(state, reference, dt\)"):
        B.check_block(OldController(), "controller")

    class Half:
        duration = 3.0
        observe = "not a method"

        def world_at(self, t):
            return None

    with pytest.raises(ValueError, match=r"lacks reset\(\), ground_height\(x, y\), car_pose\(name, t\), cars, followed_car"):
        B.check_block(Half(), "scenario")
    with pytest.raises(ValueError, match=r"lacks reset\(\), observe\(frame, target_id\)"):
        B.check_block(Half(), "vision")          # observe is there but not callable
    with pytest.raises(ValueError, match="unknown block kind 'camera'"):
        B.check_block(Half(), "camera")
    with pytest.raises(ValueError, match="kind must be"):
        B.check_block(Half(), int)


def test_a_bad_block_is_refused_before_flying():
    with pytest.raises(ValueError, match=r"vehicle block object lacks reset\(\), step"):
        fly(FlightConfig(duration=1.0, **SMALL), Blocks(vehicle=object()))


def test_every_interface_and_method_is_documented():
    for name, proto in B.BLOCK_KINDS.items():
        assert proto.__doc__, name
        for meth, _ in inspect.getmembers(proto, inspect.isfunction):
            if meth.startswith("_"):
                continue
            doc = inspect.getdoc(getattr(proto, meth)) or ""
            assert doc, f"{name}.{meth} has no docstring"


@pytest.mark.parametrize("vehicle", [Quadrotor(), DragQuadrotor(Quadrotor(), 0.0065)])
def test_plain_float_step_equals_the_checked_numpy_step(vehicle):
    rng = np.random.default_rng(3)
    s_list = hover_state(1.0, -2.0, 5.0).tolist()
    s_arr = np.array(s_list)
    for k in range(60):
        w = (225.0 + rng.uniform(-30, 30, 4)).tolist()
        for _ in range(5):                                # the loop holds a command for 5 steps
            s_list = vehicle.step(s_list, w, 1e-3)
            s_arr = vehicle.step(s_arr, np.array(w), 1e-3)
            assert type(s_list) is list and isinstance(s_arr, np.ndarray)
            assert s_list == s_arr.tolist()                # the same floats, bit for bit
    with pytest.raises(ValueError, match="rotor_speeds"):
        vehicle.step(s_list, [1.0, 2.0, 3.0], 1e-3)
    with pytest.raises(ValueError, match="dt"):
        vehicle.step(s_list, [225.0] * 4, -1e-3)
    with pytest.raises(ValueError, match="vy"):
        vehicle.step(tuple(s_list[:4]) + (math.nan,) + tuple(s_list[5:]), [225.0] * 4, 1e-3)


def test_plain_float_update_equals_the_checked_numpy_update():
    a, b = FlightController(), FlightController()
    rng = np.random.default_rng(4)
    for _ in range(50):
        s = hover_state(*rng.uniform(-3, 3, 2), 4.0 + rng.uniform(-1, 1))
        s[6:12] = rng.uniform(-0.2, 0.2, 6)
        ref = Reference(*rng.uniform(-5, 5, 3), yaw=rng.uniform(-3, 3))
        w_list = a.update(s.tolist(), ref, 5e-3)
        w_arr = b.update(s, ref, 5e-3)
        assert type(w_list) is list and w_list == w_arr.tolist()
    with pytest.raises(ValueError, match="reference"):
        a.update(s.tolist(), (0.0, 0.0, 4.0), 5e-3)
    with pytest.raises(ValueError, match="dt"):
        a.update(s.tolist(), ref, 0.0)


class _Only:
    """A block stripped down to its interface: the methods and attributes of ``proto``, and
    nothing else of ``obj`` (no ``params``, ``road``, ...; attributes copied as they are now)."""

    def __init__(self, obj, proto):
        for name, value in vars(proto).items():
            if not name.startswith("_") and inspect.isfunction(value):
                setattr(self, name, getattr(obj, name))
        for name in getattr(proto, "__annotations__", {}):
            setattr(self, name, getattr(obj, name))


def test_the_loop_uses_only_the_interfaces():
    cfg = FlightConfig(duration=2.0, **SMALL)
    full = default_blocks(cfg)
    ref = fly(cfg, full)
    kinds = ("scenario", "renderer", "vision", "reference", "controller", "vehicle")
    stripped = Blocks(**{k: _Only(getattr(default_blocks(cfg), k), B.BLOCK_KINDS[k]) for k in kinds})
    res = fly(cfg, stripped)
    assert res.summary["status"] == ref.summary["status"] == "ok"
    for key in ref.log:
        if key in ("timings", "attitude_ref", "saturated"):     # wall clock; `last` copied while None
            continue
        x, y = ref.log[key], res.log[key]
        same = np.array_equal(x, y, equal_nan=True) if x.dtype.kind == "f" else np.array_equal(x, y)
        assert same, key
    assert not res.log["saturated"].any() and np.all(res.log["attitude_ref"] == 0.0)


class CappedController:
    """The book's controller with its rotor speeds capped (a swapped controller block)."""

    def __init__(self, cap):
        self.inner, self.cap = FlightController(gains=FlightConfig().flight_gains), cap

    def reset(self):
        self.inner.reset()

    def update(self, state, reference, dt):
        return [min(w, self.cap) for w in self.inner.update(state, reference, dt)]

    @property
    def last(self):
        return self.inner.last


class RecordingVehicle:
    def __init__(self):
        self.quad, self.max_seen = Quadrotor(), 0.0

    def reset(self):
        self.quad.reset()

    def step(self, state, rotor_speeds, dt):
        self.max_seen = max(self.max_seen, max(rotor_speeds))
        return self.quad.step(state, rotor_speeds, dt)


def test_a_swapped_controller_reaches_the_rotors():
    cfg = FlightConfig(duration=2.0, **SMALL)
    free = RecordingVehicle()
    fly(cfg, Blocks(vehicle=free))
    capped = RecordingVehicle()
    res = fly(cfg, Blocks(controller=CappedController(240.0), vehicle=capped))
    assert free.max_seen > 240.0                      # the book's controller asks for more
    assert capped.max_seen == pytest.approx(240.0)    # the loop passed the capped speeds on
    assert res.summary["status"] == "ok"


def test_the_interfaces_load_no_opencv():
    import subprocess
    import sys
    code = ("import sys, matfly_core.blocks as B; assert 'cv2' not in sys.modules, 'cv2 loaded'; "
            "assert B.TrackResult((1, 2, 3, 4), ((0, 0), (0, 0), 0), 1.0).confidence == 1.0")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


def test_track_result_confidence_is_a_share():
    from matfly_core.blocks import TrackResult
    assert TrackResult((0, 0, 5, 5), ((0, 0), (0, 0), 0), 2.0, confidence=0.25).confidence == 0.25
    for bad in (-0.1, 1.5, math.nan, "high"):
        with pytest.raises(ValueError, match="confidence"):
            TrackResult((0, 0, 5, 5), ((0, 0), (0, 0), 0), 2.0, confidence=bad)


def test_every_loop_block_resets_and_the_controller_reports_last():
    cfg = FlightConfig(duration=1.0, **SMALL)
    b = default_blocks(cfg)
    for kind in ("scenario", "renderer", "vision", "reference", "controller", "vehicle"):
        assert "reset" in B._members(B.BLOCK_KINDS[kind])[0], kind
        B.check_block(getattr(b, kind), kind)
    assert "last" in B._members(B.ControllerBlock)[1]
