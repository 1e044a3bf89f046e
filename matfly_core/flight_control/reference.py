"""The image-based reference generator (paper Sec. V-A, Fig. 10), in a coherent frame.

It turns the target's box in the onboard image into a :class:`~matfly_core.flight_control.controller.Reference`
(position, yaw, velocity feed-forward) for the flight controller, once per vision frame
(20 Hz, dt = 0.05 s; every integral is forward Euler at that step, as in MAT-Fly).

Paper's scheme, read in our world frame (X road, Y left, Z up) and in the *heading frame*
of the drone (forward h = (cos psi, sin psi, 0), left l = (-sin psi, cos psi, 0)):

**Attitude part** (PI on the distance vector, image centre minus box centre):

    psi_r   = psi_0 + K_P_psi e_u + K_I_psi sum(e_u) dt        yaw reference [rad]
    theta_r =         K_P_th  e_v + K_I_th  sum(e_v) dt        line-of-sight elevation correction [rad]

**Position part**:

    (e_x, e_y) = stand-off point - drone, in the heading frame [m]   (paper: e_x = A_ref - A [px^2])
    x_r  = K_P_x e_x + K_I_x sum(e_x) dt             metres ahead of the drone (along h), |x_r| <= max_offset_m
    y_r  = K_P_y e_y + K_I_y sum(e_y) dt             metres to its left (along l), |y_r| <= max_offset_m
    z_r  = z_0 + K_P_z theta_r + K_I_z sum(theta_r) dt + K_D_z d(theta_r)/dt     altitude [m]

    reference position = drone + x_r h + y_r l (horizontal), altitude z_r, yaw psi_r,
    velocity feed-forward = the target's estimated world velocity.

How the image errors are measured (the coherent part, not MAT-Fly's mixed VR axes):

* ``e_u, e_v`` are taken in a *level virtual camera*: the box centre's pixel is turned
  into a ray with the camera's intrinsics, rotated into the world with the drone's full
  attitude (``derotate=True``) and re-projected into a camera that has the same heading
  and the mount's 15 degree tilt but no roll or pitch. Without it, every forward pitch of
  the drone (it accelerates nose down) moves the car up in the image and the altitude loop
  would climb. ``derotate=False`` uses the raw pixels (the paper).
* Pixels are measured at the paper's 800 x 600 focal length (724.3 px), i.e. scaled by
  ``f_800 / f``, so one gain set means the same at any image size.
* Distance: the box area A shrinks as 1/range^2, so ``range = r_ref sqrt(A_ref / A)``;
  ``A_ref`` is either given (px^2 at 800 x 600, scaled by W H / (800 600); MAT-Fly's 30000)
  or, by default, calibrated on the first box, when the drone is at the paper's start
  (``d_ref`` = 15 m behind the car). Calibrating in the vision's own measure matters: a
  CAMShift window is ~1.46 x the area of the tight box (``matfly_core.vision.track``), a fixed
  A_ref would then put the drone 1.2 x too far. The default cue is the box *height*
  (``range = r_ref h_ref / h``, i.e. the same formula with A = h^2): it does not grow when
  the car is seen obliquely (``ReferenceGains.range_cue``). A box cut by the image edge
  keeps the predicted range. ``d_fwd, d_left`` are the horizontal components of
  range x ray in the heading frame.
* Stand-off point: d_ref behind the target estimate along its estimated velocity (the
  line of sight while the target is slow); x_r, y_r are the forward and left components of
  the offset to it, each bounded by ``max_offset_m``.
* Target estimate: drone position + the horizontal (d_fwd, d_left), filtered by an
  alpha-beta filter; its velocity is the feed-forward (the car drives at 22 m/s: without
  it the position loops would trail by metres).

Target lost (no box): the references coast on the target's last estimated velocity for
``coast_s`` seconds (the integrators frozen), then hold; ``ReferenceOutput.lost`` says so.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace
from typing import NamedTuple, Optional, Sequence

import numpy as np

from ..block_data import Reference, ReferenceOutput
from ..rendering.camera import Camera, CameraMount
from ..common.frames import euler_zyx_to_matrix

__all__ = ["ReferenceGains", "ReferenceGenerator", "ReferenceOutput", "F_PAPER_PX", "PAPER_AREA_REF", "RANGE_CUES"]

#: what the reference generator can read the range from (ReferenceGains.range_cue)
RANGE_CUES = ("area", "height", "ground")

#: focal length of the paper's 800 x 600, 45 degree camera [px]
F_PAPER_PX = Camera.paper().focal_px
#: MAT-Fly's reference box area at 800 x 600 [px^2]
PAPER_AREA_REF = 30000.0

_FLOATS = ("kp_psi", "ki_psi", "kp_theta", "ki_theta", "kp_x", "ki_x", "kp_y", "ki_y",
           "kp_z", "ki_z", "kd_z", "ff_alpha", "ff_beta", "integral_limit", "coast_s", "max_offset_m", "trail_speed", "ff_max_accel", "range_gate",
           "ground_z_m")


@dataclass(frozen=True)
class ReferenceGains:
    """Gains of the reference generator (see the module doc for the loops).

    Pixel errors are in pixels of the 800 x 600 level virtual camera; "m/m" gains act on
    metres of distance error. The defaults are the book's set, tuned for this drone
    (control.FlightGains.default) and its 20 Hz camera; :meth:`paper` is the paper's set.
    """

    kp_psi: float = 0.5 / F_PAPER_PX
    """yaw P [rad/px]: 0.5 / f_800, i.e. half the bearing at once (a unit gain on the
    bearing, 1 / f_800, makes the yaw loop ring against the yaw PD's 3.4 rad/s)."""
    ki_psi: float = 2.0 / F_PAPER_PX
    """yaw I [rad/(px s)]: 2 / f_800; with the P part the loop's pole is at 2 / 1.5 =
    1.3 rad/s (below the yaw PD), and a car turning at 0.3 rad/s is followed with a
    bearing lag of 0.15 rad (20 px at 400 x 300, far from the image edge)."""
    kp_theta: float = 1.0 / F_PAPER_PX
    """line-of-sight elevation P [rad/px]: 1 / f_800 makes theta_r the elevation error
    itself (small-angle geometry)."""
    ki_theta: float = 0.0
    """elevation I [rad/(px s)]: 0, the altitude loop below integrates already (two
    chained integrators ring: the paper's set has a 0.2 damping ratio)."""
    kp_x: float = 0.5
    """forward P [m/m]: 0.5, half the stand-off error per reference. With 1 (the stand-off
    point itself) the backstepping's ~2 1/s^2 position gain meets the range noise of the
    boxes and the pitch rides the 15 degree limit in the lane change (measured: pitch
    +-15 deg, stand-off 12.8..21.2 m; with 0.5 and the height cue 14.1..17.5 m)."""
    ki_x: float = 0.3
    """forward I [1/s]: removes the steady lag while the car accelerates (the filtered
    velocity feed-forward trails an accelerating car); measured on the ground-truth
    object_tracking flight: stand-off RMS 1.45 m with 0.1, 1.11 m with 0.3."""
    kp_y: float = 0.5
    """lateral P [m/m]: 0.5, as kp_x (the same backstepping constants on y)."""
    ki_y: float = 0.0
    """lateral I [1/s]: 0 (the yaw loop's integral already removes a steady bearing)."""
    kp_z: float = 7.5
    """altitude P [m/rad]: half of d_ref (15 m), i.e. half the small-angle height change."""
    ki_z: float = 15.0
    """altitude I [m/(rad s)]: d_ref x 1 rad/s: the altitude follows the line of sight
    with a 1 s time constant (the altitude PD is at 3 rad/s)."""
    kd_z: float = 0.0
    """altitude D [m s/rad]: 0, the box centre jitters by a pixel per frame and its
    20 Hz derivative would shake the altitude."""
    x_error: str = "distance"
    """"distance" (d_fwd - d_ref, m, the book) or "area" (A_ref - A in px^2 at 800 x 600,
    the paper)."""
    range_cue: str = "height"
    """what the range is read from: "area" (``range = r_ref sqrt(A_ref / A)``, the paper's
    cue), "height" (``r_ref h_ref / h``, the default: the box height does not grow when
    the car is seen obliquely, while the width takes the car's side in; in the lane change
    the drone lags sideways, sees the car at up to 25 degrees, and the area cue then reads
    the range 25 % short, the height cue a few %) or "ground" (where the ray through the
    middle of the box's bottom edge meets the flat ground, ``ground_z_m``, seen from the
    drone's own height and attitude: the range then does not depend on the box's size, only
    on where its bottom edge lies; a box 20 % too tall reads the range 20 % short with the
    height cue, a few % with this one. It needs flat ground: on a hilly road the slope in
    front of the drone reads as range)."""
    ground_z_m: float = 0.0
    """the height of the flat ground the "ground" range cue assumes [m] (the world's z of
    the road of object_tracking and two_cars)."""
    derotate: bool = True
    """measure e_u, e_v in the level virtual camera (True) or raw (False, the paper)."""
    feedforward: bool = True
    """add the estimated target velocity as velocity feed-forward."""
    ff_alpha: float = 0.2
    """alpha of the target's alpha-beta filter [-] (position correction share)."""
    ff_beta: float = 0.02
    """beta of the target's alpha-beta filter [-] (velocity correction share); with
    alpha 0.35 a critically-damped-like filter of ~0.4 s time constant at 20 Hz that
    averages the area-based range noise (+-6 % per frame for a CAMShift window)."""
    ff_max_accel: float = 4.0
    """bound on the change of the estimated target velocity [m/s^2]: 4 m/s^2 (0.4 g) is
    more than the car does; it keeps a burst of box-size noise from reaching the
    backstepping's velocity term (gain 2.5 1/s) as a jump of several m/s."""
    range_gate: float = 0.15
    """a range measurement more than this share away from the predicted range is
    replaced by the prediction for that frame [-]: at 20 Hz the true range changes by a
    few % per frame, while a CAMShift window lagging a pitch-induced image motion reads
    it 20-50 % off (measured in the two_cars flight)."""
    gate_frames: int = 6
    """at most this many frames in a row are gated (0.3 s at 20 Hz), so that the range
    estimate re-locks on the measurements when the prediction has drifted."""
    integral_limit: float = 1e6
    """bound on each integral (anti-windup), in the integral's own unit"""
    coast_s: float = 1.0
    """after losing the target, move the references with its last velocity this long [s]"""
    trail_speed: float = 2.0
    """above this estimated target speed [m/s] the stand-off point lies d_ref behind the
    target along its velocity (the drone trails the car on its track); below it, along
    the line of sight. With the line of sight alone, the yaw loop and the range loop are
    satisfied anywhere on a circle round the car, and the drone drifts sideways in turns."""
    max_offset_m: float = 2.5
    """bound on the forward and lateral offsets x_r, y_r [m]: a wrong range (a box cut by
    the image edge, a window grabbing background) then asks for at most 2.5 m of
    correction (~5 m/s^2 through the backstepping gains, beyond the 15 degree tilt limit)
    instead of an unbounded jump."""

    def __post_init__(self) -> None:
        for name in _FLOATS:
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise ValueError(f"ReferenceGains.{name} must be a finite number, got {v!r}")
            if name in ("integral_limit", "max_offset_m", "ff_max_accel", "range_gate") and v <= 0:
                raise ValueError(f"ReferenceGains.{name} must be > 0, got {v!r}")
            if name == "coast_s" and v < 0:
                raise ValueError(f"ReferenceGains.coast_s must be >= 0 s, got {v!r}")
        if isinstance(self.gate_frames, bool) or not isinstance(self.gate_frames, int) or self.gate_frames < 0:
            raise ValueError(f"gate_frames must be an integer >= 0, got {self.gate_frames!r}")
        if not (0.0 < self.ff_alpha <= 1.0 and 0.0 <= self.ff_beta <= 2.0):
            raise ValueError(f"ff_alpha must be in (0, 1] and ff_beta in [0, 2], got "
                             f"{self.ff_alpha!r}, {self.ff_beta!r}")
        if self.range_cue not in RANGE_CUES:
            raise ValueError(f"range_cue must be one of {', '.join(RANGE_CUES)}, got {self.range_cue!r}")
        if self.x_error not in ("distance", "area"):
            raise ValueError(f"x_error must be 'distance' or 'area', got {self.x_error!r}")

    @classmethod
    def paper(cls) -> "ReferenceGains":
        """The paper's printed set (Fig. 10): K_P_psi 1e-5, K_I_psi 1e-3, K_P_theta 1e-5,
        K_I_theta 1e-3 (rad/px), K_P_x 1e-6, K_I_x 6e-6 (on the area error, m/px^2),
        K_P_y 1e-2, K_I_y 1e-2, K_P_z 15, K_I_z 57.5, K_D_z 3.75; raw pixels, no
        feed-forward. Read in these units K_P_z = 15 m/rad is the small-angle geometry at
        the 15 m stand-off. The x gains are tiny because MAT-Fly integrated the drone for
        10 s per 0.05 s frame (a defect): in real time this set trails the car."""
        return cls(kp_psi=1e-5, ki_psi=1e-3, kp_theta=1e-5, ki_theta=1e-3, kp_x=1e-6, ki_x=6e-6,
                   kp_y=1e-2, ki_y=1e-2, kp_z=15.0, ki_z=57.5, kd_z=3.75, x_error="area", range_cue="area",
                   derotate=False, feedforward=False, max_offset_m=1e6,
                   range_gate=1e6, ff_max_accel=1e6)

    def with_(self, **changes) -> "ReferenceGains":
        """A copy with some fields changed (validated again)."""
        bad = set(changes) - {f.name for f in fields(self)}
        if bad:
            raise ValueError(f"unknown reference gain(s) {sorted(bad)}")
        return replace(self, **changes)


class ReferenceGenerator:
    """``step(state, box) -> ReferenceOutput`` once per vision frame.

    camera: the onboard camera (intrinsics; its pose is ignored); mount: how it sits on
    the drone; gains: :class:`ReferenceGains`; d_ref: stand-off, horizontal [m];
    area_ref: reference box area in px^2 *at 800 x 600* (scaled to the image), or None to
    calibrate on the first box assuming the drone starts ``d_ref`` behind the target;
    dt: vision step [s].
    """

    def __init__(self, camera: Camera, mount: CameraMount = CameraMount(),
                 gains: ReferenceGains | None = None, d_ref: float = 15.0,
                 area_ref: float | None = None, dt: float = 0.05) -> None:
        if not isinstance(camera, Camera):
            raise ValueError(f"camera must be a Camera, got {type(camera).__name__}")
        self.gains = gains if gains is not None else ReferenceGains()
        if not isinstance(self.gains, ReferenceGains):
            raise ValueError(f"gains must be ReferenceGains, got {type(self.gains).__name__}")
        for name, v in (("d_ref", d_ref), ("dt", dt)):
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise ValueError(f"{name} must be a finite number > 0, got {v!r}")
        if area_ref is not None and not (math.isfinite(area_ref) and area_ref > 0):
            raise ValueError(f"area_ref must be None or a finite area > 0 px^2, got {area_ref!r}")
        self.camera, self.mount = camera, mount
        self.d_ref, self.dt = float(d_ref), float(dt)
        self.f = float(camera.focal_px)
        self.scale_px = F_PAPER_PX / self.f                     # px -> px at 800 x 600
        self.scale_area = (800.0 * 600.0) / (camera.width * camera.height)
        self.area_ref_800 = area_ref
        self.R_bc = mount.T_body_camera[:3, :3]
        self.t_bc = mount.T_body_camera[:3, 3]
        self.tilt = math.radians(mount.tilt_deg)
        self.reset()

    def reset(self) -> None:
        """Forget everything (integrators, target estimate, calibration)."""
        self.started = False
        self.psi0 = self.z0 = 0.0
        self.I_u = self.I_v = self.I_x = self.I_y = self.I_th = 0.0
        self.theta_prev: float | None = None
        self.area_ref: float | None = (None if self.area_ref_800 is None
                                       else self.area_ref_800 / self.scale_area)
        self.range_ref: float | None = None
        self.ground_offset: float | None = None       # the "ground" cue's calibration [m]
        self.target_xy: np.ndarray | None = None
        self.target_v = np.zeros(2)
        self.target_z = math.nan
        self.lost_for = 0.0
        self.gated = 0
        self.last: Reference | None = None
        self.psi_r = 0.0
        self.z_r = 0.0

    # ------------------------------------------------------------------ geometry
    def _ray(self, state: Sequence[float], u: float, v: float) -> tuple[np.ndarray, np.ndarray]:
        """(camera centre, unit world ray) through pixel (u, v) for the drone state;
        without derotation the drone is taken level (roll = pitch = 0)."""
        phi, th, psi = (state[6], state[7], state[8]) if self.gains.derotate else (0.0, 0.0, state[8])
        R_wb = euler_zyx_to_matrix(phi, th, psi)
        cx, cy = self.camera.principal_point
        d_cam = np.array([(u - cx) / self.f, (v - cy) / self.f, 1.0])
        ray = R_wb @ (self.R_bc @ d_cam)
        C = np.asarray(state[0:3], float) + R_wb @ self.t_bc
        return C, ray / np.linalg.norm(ray)

    def _clamp(self, v: float) -> float:
        lim = self.gains.integral_limit
        return min(max(v, -lim), lim)

    # ---------------------------------------------------------------------- step
    def step(self, state: Sequence[float], box: Optional[Sequence[float]]) -> ReferenceOutput:
        """One 20 Hz step: ``state`` the drone's 12-state, ``box`` (x, y, w, h) [px] or None."""
        s = [float(v) for v in np.asarray(state, float).reshape(12)]
        if not all(math.isfinite(v) for v in s):
            raise ValueError("state must be 12 finite numbers")
        if not self.started:
            self.started = True
            self.psi0, self.z0 = s[8], s[2]
            self.psi_r, self.z_r = s[8], s[2]
        b = _usable_box(box)
        if b is None:
            return self._coast(s)
        x, y, w, h = (float(v) for v in b)
        sight = self._sight(s, x, y, w, h)
        cue = self.gains.range_cue
        if cue == "ground":
            rng = self._ground_range(s, sight, x + w / 2.0, y + h, self._cut(x, y, w, h))
        else:
            rng = self._range(sight, w * h if cue == "area" else h * h, self._cut(x, y, w, h))
        d_left = self._follow_target(sight, rng)
        theta_r = self._attitude_part(sight)
        e_x, e_y = self._position_errors(s, sight, w * h, d_left)
        ref = self._position_part(s, sight, theta_r, e_x, e_y)
        return ReferenceOutput(ref, False, 0.0, sight.e_u_raw, sight.e_v_raw, sight.e_u, sight.e_v, rng,
                               (float(self.target_xy[0]), float(self.target_xy[1]), self.target_z),
                               (float(self.target_v[0]), float(self.target_v[1])), theta_r, w * h)

    def _sight(self, s: list[float], x: float, y: float, w: float, h: float) -> "_Sight":
        """Where the box centre lies: the raw distance vector [px], the one measured (in
        the level virtual camera or raw, at 800 x 600 px), the bearing and elevation [rad]."""
        u, v = x + w / 2.0, y + h / 2.0
        W, H = self.camera.width, self.camera.height
        e_u_raw, e_v_raw = W / 2.0 - u, H / 2.0 - v
        C, ray = self._ray(s, u, v)
        ch, sh = math.cos(s[8]), math.sin(s[8])
        fwd = ray[0] * ch + ray[1] * sh
        left = -ray[0] * sh + ray[1] * ch
        up = ray[2]
        horiz = math.hypot(fwd, left)
        bearing = math.atan2(left, fwd)
        elev = math.atan2(up, horiz)                       # < 0: below the horizon
        if self.gains.derotate:
            e_u = F_PAPER_PX * math.tan(bearing)
            e_v = F_PAPER_PX * math.tan(elev + self.tilt)
        else:
            e_u, e_v = e_u_raw * self.scale_px, e_v_raw * self.scale_px
        return _Sight(e_u_raw, e_v_raw, e_u, e_v, C, ch, sh, bearing, elev)

    def _cut(self, x: float, y: float, w: float, h: float) -> bool:
        """The box touches the image edge (the car is partly outside: the box is too small)."""
        return x <= 0 or y <= 0 or x + w >= self.camera.width or y + h >= self.camera.height

    def _range(self, sight: "_Sight", size: float, cut: bool) -> float:
        """The slant range [m] from the box ``size`` (area or height^2, px^2), calibrated
        on the first box, gated against the predicted range."""
        if self.area_ref is None:
            self.area_ref = size
        if self.range_ref is None:
            # the reference area is seen at d_ref horizontally, along this first ray
            self.range_ref = self.d_ref / max(math.cos(sight.elev), 1e-3)
        return self._gated(sight, self.range_ref * math.sqrt(self.area_ref / size), cut)

    def _gated(self, sight: "_Sight", rng: float, cut: bool) -> float:
        """``rng`` [m], or the range predicted from the target estimate while there is one: a
        box cut by the image edge is too small, and a range jumping by more than range_gate in
        one frame is a window that lags a fast image motion (the eye-in-hand camera pitches):
        the prediction is kept for that frame (at most gate_frames frames in a row, then the
        measurement is believed again)."""
        g = self.gains
        if self.target_xy is not None and self.lost_for <= g.coast_s:
            C = sight.C
            pred = self.target_xy + self.target_v * self.dt
            rng_pred = math.hypot(pred[0] - C[0], pred[1] - C[1]) / max(math.cos(sight.elev), 1e-3)
            if (cut or abs(rng - rng_pred) > g.range_gate * rng_pred) and self.gated < g.gate_frames:
                self.gated += 1
                return rng_pred
            self.gated = 0
        return rng

    def _ground_range(self, s: list[float], sight: "_Sight", u: float, v: float, cut: bool) -> float:
        """The slant range [m] along the box centre's ray from where the ray through the box's
        bottom-edge pixel (``u``, ``v``) meets the ground z = ``ground_z_m``: its horizontal
        distance, plus the offset that makes the first box read ``d_ref`` (the car's half length
        and the box's own margin below the wheels), through the centre ray's elevation. A ray at
        or above the horizon, or a box cut by the image edge, keeps the predicted range (as the
        other cues' gate does)."""
        C, ray = self._ray(s, u, v)                              # C: the camera centre, sight.C
        down = -ray[2]
        cos_e = max(math.cos(sight.elev), 1e-3)
        if down > 1e-3:
            d_ground = (C[2] - self.gains.ground_z_m) / down * math.hypot(ray[0], ray[1])
            if self.ground_offset is None:
                self.ground_offset = self.d_ref - d_ground      # from the first box [m]
            measured = (d_ground + self.ground_offset) / cos_e
        else:
            measured = math.inf
        if self.ground_offset is None:                           # the first box looks above the horizon
            self.ground_offset = 0.0
            measured = self.d_ref / cos_e
        rng = self._gated(sight, measured, cut)                  # an infinite range is always gated
        return rng if math.isfinite(rng) else self.d_ref / cos_e

    def _follow_target(self, sight: "_Sight", rng: float) -> float:
        """Update the target estimate (alpha-beta filter on the horizontal position) from
        the measured range and bearing; returns the target's offset to the left [m]."""
        g, dt, elev, C, ch, sh = self.gains, self.dt, sight.elev, sight.C, sight.ch, sight.sh
        d_h = rng * math.cos(elev)
        d_fwd, d_left = d_h * math.cos(sight.bearing), d_h * math.sin(sight.bearing)
        meas = np.array([C[0] + d_fwd * ch - d_left * sh, C[1] + d_fwd * sh + d_left * ch])
        if self.target_xy is None or self.lost_for > g.coast_s + 1e-9:
            self.target_xy, self.target_v = meas, (self.target_v if self.target_xy is not None
                                                   else np.zeros(2))
        else:
            pred = self.target_xy + self.target_v * dt
            r = meas - pred
            self.target_xy = pred + g.ff_alpha * r
            dv = (g.ff_beta / dt) * r
            n = float(np.hypot(*dv))
            if n > g.ff_max_accel * dt:             # no car changes speed faster
                dv *= g.ff_max_accel * dt / n
            self.target_v = self.target_v + dv
        self.target_z = C[2] + rng * math.sin(elev)
        self.lost_for = 0.0
        return d_left

    def _attitude_part(self, sight: "_Sight") -> float:
        """The PI on the distance vector: sets the yaw reference, returns theta_r [rad]."""
        g, dt = self.gains, self.dt
        self.I_u = self._clamp(self.I_u + sight.e_u * dt)
        self.I_v = self._clamp(self.I_v + sight.e_v * dt)
        self.psi_r = self.psi0 + g.kp_psi * sight.e_u + g.ki_psi * self.I_u
        return g.kp_theta * sight.e_v + g.ki_theta * self.I_v

    def _position_errors(self, s: list[float], sight: "_Sight", area: float, d_left: float) -> tuple[float, float]:
        """(e_x, e_y): forward and left errors, metres to the stand-off point in the heading
        frame ("distance"), or the paper's area error [px^2 at 800 x 600] and left offset."""
        if self.gains.x_error != "distance":
            return (self.area_ref - area) * self.scale_area, d_left
        # forward error from the filtered target (less noise than the raw range)
        # stand-off point: d_ref behind the target along its estimated velocity (the
        # line of sight while it is slow), so the drone trails the car on its track
        rel = self.target_xy - np.array(s[0:2])
        speed = float(np.hypot(*self.target_v))
        if speed > self.gains.trail_speed:
            u_dir = self.target_v / speed
        else:
            u_dir = rel / max(float(np.hypot(*rel)), 1e-6)
        off = rel - self.d_ref * u_dir
        ch, sh = sight.ch, sight.sh
        return off[0] * ch + off[1] * sh, -off[0] * sh + off[1] * ch

    def _position_part(self, s: list[float], sight: "_Sight", theta_r: float, e_x: float, e_y: float) -> Reference:
        """The PI(D) loops on the position errors and theta_r: the reference (kept as ``last``)."""
        g, dt = self.gains, self.dt
        self.I_x = self._clamp(self.I_x + e_x * dt)
        self.I_y = self._clamp(self.I_y + e_y * dt)
        self.I_th = self._clamp(self.I_th + theta_r * dt)
        d_th = 0.0 if self.theta_prev is None else (theta_r - self.theta_prev) / dt
        self.theta_prev = theta_r
        m = g.max_offset_m
        x_r = min(max(g.kp_x * e_x + g.ki_x * self.I_x, -m), m)
        y_r = min(max(g.kp_y * e_y + g.ki_y * self.I_y, -m), m)
        self.z_r = self.z0 + g.kp_z * theta_r + g.ki_z * self.I_th + g.kd_z * d_th
        ch, sh = sight.ch, sight.sh
        ref_x = s[0] + x_r * ch - y_r * sh
        ref_y = s[1] + x_r * sh + y_r * ch
        vx, vy = (float(self.target_v[0]), float(self.target_v[1])) if g.feedforward else (0.0, 0.0)
        ref = Reference(ref_x, ref_y, self.z_r, self.psi_r, vx, vy)
        self.last = ref
        return ref

    def _coast(self, s: list[float]) -> ReferenceOutput:
        """No box: move the last reference with the target's velocity for coast_s, then hold."""
        g, dt = self.gains, self.dt
        self.lost_for += dt
        if self.last is None:
            ref = Reference(s[0], s[1], s[2], s[8])
            self.last = ref
            return ReferenceOutput(ref, True, self.lost_for)
        last = self.last
        if self.lost_for <= g.coast_s + 1e-9 and g.feedforward and self.target_xy is not None:
            vx, vy = float(self.target_v[0]), float(self.target_v[1])
            self.target_xy = self.target_xy + self.target_v * dt
            ref = Reference(last.x + vx * dt, last.y + vy * dt, last.z, last.yaw, vx, vy)
        else:
            ref = Reference(last.x, last.y, last.z, last.yaw)
        self.last = ref
        tgt = (math.nan,) * 3 if self.target_xy is None else (
            float(self.target_xy[0]), float(self.target_xy[1]), self.target_z)
        return ReferenceOutput(ref, True, self.lost_for, target=tgt,
                               target_velocity=(ref.vx, ref.vy))


class _Sight(NamedTuple):
    """The box centre as the generator reads it (see :meth:`ReferenceGenerator._sight`)."""

    e_u_raw: float
    e_v_raw: float
    e_u: float
    e_v: float
    C: np.ndarray
    ch: float
    sh: float
    bearing: float
    elev: float


def _usable_box(box: Optional[Sequence[float]]) -> Optional[np.ndarray]:
    """``box`` as 4 floats if it is a finite box with a width and a height, else None."""
    if box is None:
        return None
    b = np.asarray(box, float).reshape(-1)
    if b.shape != (4,) or not np.all(np.isfinite(b)) or b[2] <= 0 or b[3] <= 0:
        return None
    return b
