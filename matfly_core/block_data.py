"""The data the blocks of the loop pass to each other (:mod:`matfly_core.blocks` re-exports it).

=====================  ==============================  =====================================
data                   made by                         read by
=====================  ==============================  =====================================
:data:`Box`            detector, tracker, vision       reference generator, the log
:class:`TrackResult`   tracker (``init``, ``update``)  the vision's target selector
:class:`Observation`   vision (``observe``)            the loop, the reference generator
:class:`Reference`     reference generator             controller
:class:`ReferenceOutput`  reference generator (``step``)  the loop, the log
:class:`ControlOutput`    controller (``last``)           the log
=====================  ==============================  =====================================

Units: pixels for boxes, SI for the rest. This module needs numpy only (no OpenCV), so
that the interfaces can be read and checked without the vision's libraries.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Optional

from numpy.typing import ArrayLike

from .common.boxes import Box
from .common.checks import check_number

__all__ = ["Box", "RotatedRect", "TrackResult", "Observation", "Reference", "ReferenceOutput",
           "ControlOutput"]

RotatedRect = tuple[tuple[float, float], tuple[float, float], float]
"""OpenCV ``RotatedRect``: ``((cx, cy), (w, h), angle_deg)``."""


@dataclass(frozen=True)
class TrackResult:
    """One CAMShift step.

    box: the new search window ``(x, y, w, h)``, pixels: the tracker's box estimate, the
        axis-aligned extent of +-2 sigma of the colour blob + 2 px (15 % wider than a
        uniformly coloured rectangle; on the rendered car seen from 15 m behind over the
        double lane change: 1.46 +- 0.13 times the tight box's area, its centre 4 px
        lower, since the mask keeps the painted body and drops glass and tyres).
    rotated_rect: ``((cx, cy), (w, h), angle_deg)`` as ``cv2.CamShift`` returns it.
    mass: back-projection mass in ``box``, ``sum(P) / 255`` (pixels at full probability).
    flags: quality flags: ``"no_mass"`` (nothing target-coloured near the window: the
        rotated rect is empty), ``"touches_border"`` (the window reaches the image edge).
    confidence: how much the tracker trusts this box, 0 (not at all) to 1 (fully; the
        default, for a tracker that does not say).
    """

    box: Box
    rotated_rect: RotatedRect
    mass: float
    flags: frozenset = field(default_factory=frozenset)
    confidence: float = 1.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "confidence", check_number("TrackResult.confidence", self.confidence, 0.0, 1.0))


@dataclass
class Observation:
    """What the vision block saw in one frame.

    box: the followed car's box (x, y, w, h) px, or None (not seen); source: "truth" |
    "detector" | "tracker" | "none"; reason: one line for people; flags: the selector's
    criteria that fired; detection: the fused detector box on detector frames (px);
    t_detect, t_track: time spent detecting and tracking this frame [s] (the log's timings).
    """

    box: Optional[tuple]
    source: str
    reason: str = ""
    flags: frozenset = frozenset()
    detection: Optional[tuple] = None
    t_detect: float = 0.0
    t_track: float = 0.0


@dataclass(slots=True)
class Reference:
    """What the drone should do: position [m], yaw [rad], and optional feed-forward
    velocities [m/s], accelerations [m/s^2] and yaw rate [rad/s] (world frame).

    (A plain slots dataclass, not frozen: one is made per control step, and a frozen
    one costs about twice as much to build. Treat it as a value.)"""

    x: float
    y: float
    z: float
    yaw: float = 0.0
    vx: float = 0.0
    vy: float = 0.0
    vz: float = 0.0
    ax: float = 0.0
    ay: float = 0.0
    az: float = 0.0
    yaw_rate: float = 0.0

    def __post_init__(self) -> None:
        try:
            total = (self.x + self.y + self.z + self.yaw + self.vx + self.vy + self.vz
                     + self.ax + self.ay + self.az + self.yaw_rate)
            ok = math.isfinite(total)
        except TypeError:
            ok = False
        if not ok:                       # rare path: say which one
            for name in self.__slots__:
                v = getattr(self, name)
                if not isinstance(v, (int, float)) or not math.isfinite(v):
                    raise ValueError(f"Reference.{name} must be a finite number, got {v!r}")

    @classmethod
    def hold(cls, state: ArrayLike) -> "Reference":
        """Hold the position and heading of a 12-state."""
        from .vehicle.drone import check_state
        s = check_state(state)
        return cls(float(s[0]), float(s[1]), float(s[2]), float(s[8]))


@dataclass
class ReferenceOutput:
    """One reference-generator step.

    reference: what the flight controller tracks; lost: no box this frame;
    lost_for: seconds since the last box; e_u, e_v: distance vector in px of the image
    (raw, NaN when lost); e_u_virtual, e_v_virtual: in px of the 800 x 600 level camera;
    range_m: estimated slant range; target: filtered target estimate (x, y, z) [m];
    target_velocity: (vx, vy) [m/s]; theta_r [rad]; area: box area [px^2].
    """

    reference: Reference
    lost: bool
    lost_for: float
    e_u: float = math.nan
    e_v: float = math.nan
    e_u_virtual: float = math.nan
    e_v_virtual: float = math.nan
    range_m: float = math.nan
    target: tuple = (math.nan, math.nan, math.nan)
    target_velocity: tuple = (0.0, 0.0)
    theta_r: float = 0.0
    area: float = math.nan


@dataclass(slots=True)
class ControlOutput:
    """One controller update: thrust [N], torques [N m], the attitude references [rad]
    the position law asked for, and whether the mixer clipped a rotor."""

    u_T: float
    u_phi: float
    u_theta: float
    u_psi: float
    phi_ref: float
    theta_ref: float
    saturated: bool


#: the vision modes of a flight: the renderer's true boxes, or the cascade with its tracker
VISION_MODES = ("ground_truth", "cascade")
