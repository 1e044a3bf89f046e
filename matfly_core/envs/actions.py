"""The environment's three action levels, each a ``Box`` in physical units.

=============  ====================================================  ==============================
level          the action (units)                                    what flies it (1 kHz vehicle)
=============  ====================================================  ==============================
``reference``  x, y, z [m], yaw [rad], vx, vy [m/s] (world frame):   the book's flight controller
               what the reference generator gives the controller     (backstepping + attitude PD)
``attitude``   roll, pitch [rad], yaw rate [rad/s], thrust [N]        :class:`AttitudeController`:
                                                                     the controller's inner loops
``rotors``     the four rotor speeds [rad/s]                          :class:`RotorCommand`: straight
                                                                     into the vehicle
=============  ====================================================  ==============================

Each level's controller block is advanced by the flight's own stepper
(:class:`matfly_core.vehicle.stepping.Stepper`: 200 Hz control, 1 kHz dynamics, the command
held for the 0.05 s frame). Actions are clipped to their bounds.
"""
from __future__ import annotations

import math
from typing import Any, Sequence

import numpy as np

from ..block_data import Reference
from ..flight_control.controller import FlightController, FlightGains
from ..vehicle.drone import QuadParams

__all__ = ["ACTION_LEVELS", "action_space", "AttitudeController", "RotorCommand", "controller_for",
           "reference_from_action", "action_from_reference", "REFERENCE_FIELDS"]

#: the action levels, from the highest (the references) to the lowest (the rotors)
ACTION_LEVELS = ("reference", "attitude", "rotors")

#: the reference action's entries (world frame): x, y, z [m], yaw [rad], vx, vy [m/s]
REFERENCE_FIELDS = ("x", "y", "z", "yaw", "vx", "vy")

#: bounds of the reference action: 10 km of road either way, -50..500 m of altitude, two
#: turns of yaw either way, 60 m/s (above the speed_change car's 37 m/s)
_REF_LOW = np.array([-1e4, -1e4, -50.0, -4 * math.pi, -60.0, -60.0])
_REF_HIGH = np.array([1e4, 1e4, 500.0, 4 * math.pi, 60.0, 60.0])
#: the attitude action's yaw-rate bound [rad/s] (a half turn per second)
MAX_YAW_RATE = math.pi


def action_space(level: str, params: QuadParams, gains: FlightGains) -> Any:
    """The ``gymnasium.spaces.Box`` of ``level`` for the airframe ``params`` (float64):
    reference (6), attitude (4: roll and pitch within the controller's tilt limit
    ``gains.max_tilt_deg``, yaw rate within +-pi rad/s, thrust 0..the rotors' maximum), rotors
    (4: omega_min..omega_max)."""
    from gymnasium import spaces
    check_level(level)
    if level == "reference":
        return spaces.Box(_REF_LOW, _REF_HIGH, dtype=np.float64)
    if level == "attitude":
        tilt = math.radians(gains.max_tilt_deg)
        return spaces.Box(np.array([-tilt, -tilt, -MAX_YAW_RATE, 0.0]),
                          np.array([tilt, tilt, MAX_YAW_RATE, params.max_thrust]), dtype=np.float64)
    return spaces.Box(np.full(4, params.omega_min), np.full(4, params.omega_max), dtype=np.float64)


def check_level(level: str) -> str:
    if level not in ACTION_LEVELS:
        raise ValueError(f"unknown action level {level!r}; allowed: {', '.join(ACTION_LEVELS)}")
    return level


def reference_from_action(a: Sequence[float]) -> Reference:
    """The controller's :class:`~matfly_core.blocks.Reference` of a reference action."""
    x, y, z, yaw, vx, vy = (float(v) for v in a)
    return Reference(x, y, z, yaw, vx, vy)


def action_from_reference(ref: Reference) -> np.ndarray:
    """The reference action (6,) of a :class:`~matfly_core.blocks.Reference` (its position,
    yaw and horizontal velocity: what the reference generator sets)."""
    return np.array([ref.x, ref.y, ref.z, ref.yaw, ref.vx, ref.vy], dtype=np.float64)


class AttitudeController:
    """The flight controller's inner loops as a controller block: ``update(state, command,
    dt)`` with ``command`` = (roll [rad], pitch [rad], yaw rate [rad/s], thrust [N]) -> the
    4 rotor speeds [rad/s].

    Roll and pitch are the attitude PD's references (the same PD and mixer as
    :class:`~matfly_core.flight_control.controller.FlightController`, whose position law they
    replace); the yaw rate is integrated into a held heading (the yaw PD's reference, its
    rate the feed-forward), which starts at the drone's heading after ``reset``; the thrust
    is clipped to 0..``max_thrust``."""

    def __init__(self, params: QuadParams | None = None, gains: FlightGains | None = None) -> None:
        self.inner = FlightController(params, gains)
        self.max_thrust = self.inner.params.max_thrust
        self.yaw_ref: float | None = None
        self.last = None

    def reset(self) -> None:
        self.inner.reset()
        self.yaw_ref, self.last = None, None

    def update(self, state: Sequence[float], command: Sequence[float], dt: float) -> list[float]:
        roll, pitch, yaw_rate, thrust = (float(v) for v in command)
        if self.yaw_ref is None:
            self.yaw_ref = float(state[8])
        self.yaw_ref += yaw_rate * dt
        e_psi = (self.yaw_ref - state[8] + math.pi) % (2.0 * math.pi) - math.pi
        sat = not 0.0 <= thrust <= self.max_thrust
        u_T = min(max(thrust, 0.0), self.max_thrust)
        w = self.inner._attitude(state, u_T, roll, pitch, e_psi, yaw_rate, sat)
        self.last = self.inner.last
        return w


class RotorCommand:
    """The rotor speeds [rad/s] of the action as a controller block: ``update`` returns the
    command (4 floats) as it is (the action was clipped to the rotors' range)."""

    last = None

    def reset(self) -> None:
        pass

    def update(self, state: Sequence[float], command: Sequence[float], dt: float) -> list[float]:
        return [float(v) for v in command]


def controller_for(level: str, params: QuadParams, gains: FlightGains) -> Any:
    """The controller block that flies ``level`` (None for "reference": the flight's own)."""
    check_level(level)
    if level == "attitude":
        return AttitudeController(params, gains)
    if level == "rotors":
        return RotorCommand()
    return None
