"""The environment's reward: one number per frame in 0..1, from four terms in 0..1.

    reward = 1 - 0.4 standoff - 0.4 place - 0.1 tilt - 0.1 effort

* ``standoff``: |horizontal drone-car distance - stand-off| / stand-off (the flight's
  ``standoff``, 15 m), capped at 1 - the distance the book's loop holds;
* ``place``: how far the followed car's true box centre sits from the image centre,
  hypot(du / (W/2), dv / (H/2)) capped at 1, and 1 when the car is not in view - the
  eye-in-hand camera must keep it in sight;
* ``tilt``: the drone's tilt / the tilt that ends the episode (25 degrees by default, the
  speed_change envelope: past it the fixed camera loses the car), capped at 1;
* ``effort``: the mean squared deviation of the rotor commands from hover, over
  (omega_max - hover)^2, capped at 1.

So a frame is worth between 0 (everything at its worst) and 1 (at the stand-off, car
centred, level, hovering rotors). The episode ends (``terminated``) when the target is lost
(no box for ``lost_timeout_s``), the tilt passes its limit, the drone hits the ground or the
state diverges; it is truncated at the scenario's end.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional, Sequence

__all__ = ["RewardWeights", "reward_terms", "reward"]


@dataclass(frozen=True)
class RewardWeights:
    """The weights of the four terms (their sum is the reward's range below 1)."""

    standoff: float = 0.4
    place: float = 0.4
    tilt: float = 0.1
    effort: float = 0.1


def reward_terms(state: Sequence[float], car_xy: Sequence[float], standoff: float,
                 truth_box: Optional[Sequence[float]], width: int, height: int, tilt_limit_deg: float,
                 command: Optional[Sequence[float]], hover: float, omega_max: float) -> dict:
    """The four terms (see the module doc), each in 0..1."""
    d = math.hypot(car_xy[0] - state[0], car_xy[1] - state[1])
    stand = min(abs(d - standoff) / standoff, 1.0)
    if truth_box is None:
        place = 1.0
    else:
        x, y, w, h = truth_box
        du, dv = (x + w / 2.0 - width / 2.0) / (width / 2.0), (y + h / 2.0 - height / 2.0) / (height / 2.0)
        place = min(math.hypot(du, dv), 1.0)
    c = max(-1.0, min(1.0, math.cos(state[6]) * math.cos(state[7])))
    tilt = min(math.degrees(math.acos(c)) / tilt_limit_deg, 1.0)
    if command is None:
        effort = 0.0
    else:
        effort = min(sum((w - hover) ** 2 for w in command) / (4.0 * (omega_max - hover) ** 2), 1.0)
    return {"standoff": stand, "place": place, "tilt": tilt, "effort": effort,
            "distance_m": d}


def reward(terms: dict, weights: RewardWeights = RewardWeights()) -> float:
    """1 minus the weighted terms."""
    return 1.0 - (weights.standoff * terms["standoff"] + weights.place * terms["place"]
                  + weights.tilt * terms["tilt"] + weights.effort * terms["effort"])
