"""The stepping core: a controller block and a vehicle block at their rates, and how a run ends.

Every simulation of the library advances the drone here: the flight's loop
(:func:`matfly_core.loop.sim.fly`), chapter 07's :func:`matfly_core.flight_control.controller.simulate` and chapter
06's :meth:`matfly_core.vehicle.drone.Quadrotor.simulate_open_loop`::

    every control_dt (200 Hz)  controller.update(state, reference, control_dt) -> rotor command
    every dt (1 kHz)           vehicle.step(state, command, dt), the command held
                               (the vehicle's motors follow it: QuadParams.motor_tau)

After every vehicle step the run is checked; it ends :attr:`RunStatus.UNSTABLE` when the
tilt passes ``max_tilt_deg``, the pitch reaches +-90 degrees (where the ZYX Euler angles
are singular), the drone goes below the ground height it is given, or, checked once per
control step, the state stops being finite. :attr:`RunStatus.LOST_TARGET` is the vision
loop's end (no box for too long, :mod:`matfly_core.loop.sim`). A run that ends on a non-finite
state ends on the last finite one.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass
from enum import Enum
from typing import Any, Callable, Optional, Sequence, Union

__all__ = ["RunStatus", "RunEnd", "ControlSample", "Advance", "Stepper", "RotorSchedule", "whole_steps"]


class RunStatus(str, Enum):
    """How a run ended (the ``status`` of a flight's summary and of chapter 07's log)."""

    OK = "ok"
    """it ran its whole duration"""
    UNSTABLE = "unstable"
    """tilt past the limit, a ground hit, or a state that stopped being finite"""
    LOST_TARGET = "lost_target"
    """the vision saw no target for longer than the flight allows"""

    def __str__(self) -> str:
        return self.value


@dataclass(frozen=True)
class RunEnd:
    """The end of a run: ``status``, when [s], and one line for people."""

    status: RunStatus
    t: float
    message: str


@dataclass(slots=True)
class ControlSample:
    """One controller update: time [s], the state it saw (12 floats), the rotor command it
    gave [rad/s] and its output record (the controller's ``last``, e.g. a
    :class:`~matfly_core.blocks.ControlOutput`, or None)."""

    t: float
    state: list
    command: Sequence[float]
    output: Any


@dataclass
class Advance:
    """What :meth:`Stepper.advance` gives back: the ``state`` reached (12 floats), the
    ``end`` of the run if it ended on the way (else None), the control updates made
    (``samples``) and the time spent in the controller and the vehicle [s]."""

    state: list
    end: Optional[RunEnd]
    samples: list
    control_s: float
    vehicle_s: float


def whole_steps(long_dt: float, short_dt: float, what: str) -> int:
    """``long_dt / short_dt`` as a whole number >= 1, or ValueError naming ``what``."""
    n = long_dt / short_dt
    if abs(n - round(n)) > 1e-9 or round(n) < 1:
        raise ValueError(f"{what} must be a whole number >= 1, got {n!r}")
    return int(round(n))


_NAN12 = [math.nan] * 12


class Stepper:
    """Advances ``vehicle`` under ``controller``: the controller every ``control_dt`` [s],
    the vehicle every ``dt`` [s] with the command held (a whole number of vehicle steps per
    control step). ``max_tilt_deg``: the tilt that ends the run [deg] (90: a flipped drone;
    None: no tilt limit, only the pitch singularity). Both blocks follow
    :mod:`matfly_core.blocks` (``reset``, ``update`` and ``last``; ``reset``, ``step``)."""

    def __init__(self, controller: Any, vehicle: Any, dt: float = 1e-3, control_dt: float = 5e-3,
                 max_tilt_deg: Optional[float] = 90.0) -> None:
        self.controller, self.vehicle = controller, vehicle
        self.dt, self.control_dt = float(dt), float(control_dt)
        self.n_sub = whole_steps(self.control_dt, self.dt, "control_dt / dt")
        self.max_tilt_deg = max_tilt_deg
        if max_tilt_deg is None:
            self.cos_limit = -math.inf
        else:
            self.cos_limit = 0.0 if max_tilt_deg >= 90.0 else math.cos(math.radians(max_tilt_deg))

    def reset(self) -> None:
        """Reset both blocks before a new run (integrators, motors)."""
        self.controller.reset()
        self.vehicle.reset()

    def advance(self, state: list, reference: Any, t: float, n_control: int,
                ground_z: float = -math.inf) -> Advance:
        """``n_control`` control steps from ``state`` (12 floats) at time ``t`` [s] towards
        ``reference`` (held); ``ground_z``: the ground height under the drone [m]."""
        update, step = self.controller.update, self.vehicle.step
        h, hc, n_sub, cos_lim = self.dt, self.control_dt, self.n_sub, self.cos_limit
        cos, isfinite = math.cos, math.isfinite
        samples: list = []
        t_ctrl = t_veh = 0.0
        s = state
        for c in range(n_control):
            ta = time.perf_counter()
            cmd = update(s, reference, hc)
            tb = time.perf_counter()
            samples.append(ControlSample(t + c * hc, s, cmd, self.controller.last))
            for j in range(n_sub):
                try:
                    s_new = step(s, cmd, h)
                except (ZeroDivisionError, OverflowError, ValueError):
                    s_new = _NAN12
                c7 = cos(s_new[7])
                if (not cos(s_new[6]) * c7 > cos_lim or not c7 > 1e-9
                        or s_new[2] < ground_z or (j == n_sub - 1 and not isfinite(sum(s_new)))):
                    t_end = t + c * hc + (j + 1) * h
                    if isfinite(sum(s_new)):
                        s = s_new
                    t_veh += time.perf_counter() - tb
                    t_ctrl += tb - ta
                    return Advance(s, self._unstable(s_new, ground_z, t_end), samples, t_ctrl, t_veh)
                s = s_new
            t_veh += time.perf_counter() - tb
            t_ctrl += tb - ta
        return Advance(s, None, samples, t_ctrl, t_veh)

    def _unstable(self, s: Sequence[float], ground_z: float, t: float) -> RunEnd:
        """The :attr:`RunStatus.UNSTABLE` end at ``t`` [s] for the state ``s`` that failed."""
        if not math.isfinite(sum(s)):
            why = "the state stopped being finite (diverged)"
        elif s[2] < ground_z:
            why = f"hit the ground at {-s[5]:.1f} m/s"
        elif not math.cos(s[6]) * math.cos(s[7]) > self.cos_limit:
            c = math.cos(s[6]) * math.cos(s[7])
            tilt = math.degrees(math.acos(max(-1.0, min(1.0, c))))
            why = f"tilt {tilt:.0f} deg passed the {self.max_tilt_deg:g} deg limit"
        else:
            why = "the pitch reached +-90 deg (the Euler angles are singular there)"
        return RunEnd(RunStatus.UNSTABLE, t, f"{why} at t = {t:.3f} s")


class RotorSchedule:
    """Rotor speeds given in advance as a controller block: ``speeds`` (4,) [rad/s] held, or
    a function t [s] -> (4,); ``update`` ignores the state and the reference and counts its
    calls to know the time (call ``reset()`` first, as the stepper does)."""

    last = None

    def __init__(self, speeds: Union[Sequence[float], Callable[[float], Sequence[float]]],
                 check: Callable[[Any], Any]) -> None:
        self.fn = speeds if callable(speeds) else None
        self.check = check
        self.held = None if self.fn else [float(v) for v in check(speeds)]
        self.k = 0

    def reset(self) -> None:
        self.k = 0

    def update(self, state: Sequence[float], reference: Any, dt: float) -> list:
        """The rotor speeds [rad/s] at the k-th call's time k dt."""
        k, self.k = self.k, self.k + 1
        return self.held if self.fn is None else [float(v) for v in self.check(self.fn(k * dt))]
