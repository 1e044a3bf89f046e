"""The state-only environment for many drones at once: a Gymnasium ``VectorEnv`` stepped in numpy.

``gymnasium.make_vec("matfly/FollowCar-v0", num_envs=N, vectorization_mode="vector_entry_point",
observation="state")`` (or :class:`BatchedFollowCarEnv` directly) gives N copies of
:class:`~matfly_core.envs.follow_car.FollowCarEnv` in ``state`` mode, stepped together in one
process: the flight controller (:class:`~matfly_core.flight_control.batched.BatchedFlightController`),
the quad-rotor (:class:`~matfly_core.vehicle.batched.BatchedQuadrotor`), the stepper's end
checks, the car's box projected with each drone's camera, the observation and the reward
are numpy operations on columns, one column a drone. The scalar environment spends its
0.05 s step on 10 controller updates and 50 vehicle steps in Python; here one numpy
operation does them for every drone, so the batch steps many times faster per drone.

It is the same environment, not a model of it: same options, spaces, seeds, episodes,
reward, termination and truncation as N ``FollowCarEnv(observation="state")`` in a
``SyncVectorEnv`` (autoreset ``NEXT_STEP``, env i seeded ``seed + i``), and its observations,
rewards and ends agree with theirs to rounding (``tests/test_envs_batched.py``). What it
leaves out: the flight log (``info`` has ``t``, ``seen``, ``distance_m``, and at an
episode's end ``status``, ``episode_return`` and ``episode_steps``, not the flight's
summary), rendering, the ``image`` and ``vector`` observations (they rasterise: use
``vectorization_mode="async"``) and motor lag.

What a reset costs: a world seed met for the first time builds its scenario (about 55 ms for
``object_tracking``, 0.6 s for ``speed_change``'s hilly road); the batch keeps the last 64. With
``randomize`` (the default) every episode draws a new world seed, as the scalar environment does;
``randomize=False`` or ``reset(options={"world_seed": s})`` keeps one world and makes resets cheap.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Optional, Sequence

import numpy as np
import gymnasium as gym
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from ..common.frames import euler_zyx_matrices
from ..flight_control.batched import BatchedFlightController
from ..loop.sim import start_state
from ..rendering.camera import Camera, CameraMount
from ..vehicle.batched import BatchedQuadrotor
from ..vehicle.stepping import RunStatus, Stepper
from .follow_car import FollowCarEnv, episode_start, offset_start

__all__ = ["BatchedFollowCarEnv"]


@dataclass
class _Track:
    """What the batch needs of one world: the followed car's poses at every frame
    (n_frames + 2, 4, 4), its mesh in its own frame (V, 3), the drone's start state, the
    scenario (the road for the ground height, the car at other times)."""

    poses: np.ndarray
    vertices: np.ndarray
    start: list
    scenario: Any


class BatchedFollowCarEnv(VectorEnv):
    """``num_envs`` state-only :class:`FollowCarEnv` stepped as one batch (module doc);
    every other keyword is :class:`FollowCarEnv`'s (``observation`` must be ``"state"``)."""

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": []}

    def __init__(self, num_envs: int = 16, observation: str = "state", **options: Any) -> None:
        if isinstance(num_envs, bool) or not isinstance(num_envs, (int, np.integer)) or num_envs < 1:
            raise ValueError(f"num_envs must be a whole number >= 1, got {num_envs!r}")
        if observation != "state":
            raise ValueError(f"the batched environment has only the 'state' observation, got {observation!r}; "
                             "the camera modes rasterise: use gymnasium.make_vec(..., vectorization_mode='async')")
        if options.get("render_mode") is not None:
            raise ValueError(f"the batched environment does not render (render_mode {options['render_mode']!r}); "
                             "render one FollowCarEnv instead")
        self.proto = proto = FollowCarEnv(observation="state", **options)
        self.config, self.level, self.params = proto.config, proto.level, proto.params
        self.num_envs = n = int(num_envs)
        self.single_observation_space, self.single_action_space = proto.observation_space, proto.action_space
        self.observation_space = batch_space(self.single_observation_space, n)
        self.action_space = batch_space(self.single_action_space, n)
        self.render_mode = None
        cfg = self.config
        self.vehicle = BatchedQuadrotor(self.params, cfg.air_drag_cda)
        self.controller = BatchedFlightController(n, self.params, cfg.flight_gains)
        self.stepper = Stepper(None, None, cfg.dt, cfg.control_dt, cfg.unstable_tilt_deg)   # its end messages
        self.dt_frame = cfg.vision_dt
        self.n_control = round(cfg.vision_dt / cfg.control_dt)
        self.hover = math.sqrt(self.params.m * self.params.g / (4.0 * self.params.b))
        self.T_body_camera = CameraMount().T_body_camera      # the loop's default mount and camera
        self.focal_px = Camera(width=cfg.width, height=cfg.height).focal_px
        self._tracks: dict = {}
        self._rng: list = [None] * n
        self.S = np.zeros((12, n))
        self.k = np.zeros(n, dtype=np.int64)
        self.no_box = np.zeros(n, dtype=np.int64)
        self.truth = np.full((4, n), np.nan)              # the followed car's last true box (x, y, w, h) [px]
        self.command = np.full((4, n), np.nan)            # the last rotor command [rad/s] (NaN: none yet)
        self.yaw_ref = np.full(n, np.nan)                 # the attitude level's held heading [rad]
        self.hint = np.zeros(n, dtype=np.int64)           # each drone's road search start (hilly road)
        self.track_of: list = [None] * n
        self.returns, self.steps = np.zeros(n), np.zeros(n, dtype=np.int64)
        self._autoreset = np.zeros(n, dtype=bool)
        self._started = False

    # ------------------------------------------------------------------ the worlds
    def _track(self, world_seed: int) -> _Track:
        if world_seed not in self._tracks:
            cfg, blocks = self.proto._blocks_for(world_seed)
            sc = blocks.scenario
            n_frames = int(math.floor(float(cfg.duration if cfg.duration is not None else sc.duration)
                                      / self.dt_frame + 1e-9))
            if n_frames < 1:
                raise ValueError(f"the episode is shorter than one frame ({self.dt_frame} s)")
            times = np.arange(n_frames + 2) * self.dt_frame
            vertices = np.asarray(sc.world.object(sc.followed_car).mesh.vertices, float)    # the car's own frame
            if len(self._tracks) >= 64:
                self._tracks.pop(next(iter(self._tracks)))
            self._tracks[world_seed] = _Track(sc.car_poses(sc.followed_car, times), vertices,
                                              start_state(cfg, sc), sc)
            self.n_frames = n_frames
        return self._tracks[world_seed]

    # --------------------------------------------------------------------- reset
    def reset(self, *, seed: Optional[int | Sequence[Optional[int]]] = None,
              options: Optional[dict] = None) -> tuple[np.ndarray, dict]:
        n = self.num_envs
        if seed is None or isinstance(seed, (int, np.integer)):
            seeds = [None] * n if seed is None else [int(seed) + i for i in range(n)]
        else:
            seeds = list(seed)
            if len(seeds) != n:
                raise ValueError(f"reset got {len(seeds)} seeds for {n} environments")
        infos: dict = {}
        for i in range(n):
            infos = self._add_info(infos, self._reset_one(i, seeds[i], options), i)
        self._autoreset[:] = False
        self._started = True
        return self._observations(np.arange(n), {}), infos

    def _reset_one(self, i: int, seed: Optional[int], options: Optional[dict]) -> dict:
        if seed is not None or self._rng[i] is None:
            self._rng[i], _ = seeding.np_random(seed)
        world_seed, offset = episode_start(self._rng[i], self.config.seed, self.proto.randomize, options)
        track = self._track(world_seed)
        self.track_of[i] = track
        self.S[:, i] = offset_start(list(track.start), offset) if np.any(offset != 0.0) else track.start
        mask = np.zeros(self.num_envs, dtype=bool)
        mask[i] = True
        self.controller.reset(mask)
        self.k[i], self.hint[i], self.returns[i], self.steps[i] = 0, 0, 0.0, 0
        self.command[:, i], self.yaw_ref[i] = np.nan, np.nan
        box = self._boxes(np.array([i]))[:, 0]
        self.truth[:, i] = box
        self.no_box[i] = 1 if np.isnan(box[0]) else 0
        return {"t": 0.0, "world_seed": world_seed, "start_offset": offset.tolist()}

    # ---------------------------------------------------------------------- step
    def step(self, actions: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict]:
        if not self._started:
            raise RuntimeError("call reset() before step()")
        n, cfg = self.num_envs, self.config
        space = self.single_action_space
        A = np.clip(np.asarray(actions, dtype=np.float64).reshape((n,) + space.shape), space.low, space.high).T
        again = self._autoreset.copy()
        run = ~again
        rewards = np.zeros(n)
        term, trunc = np.zeros(n, dtype=bool), np.zeros(n, dtype=bool)
        infos: dict = {}
        ends: dict = {}
        if run.any():
            ends = self._fly(A, run)
            self._frame_ends(ends)
            idx = np.flatnonzero(run)
            rewards[idx], terms = self._rewards(idx)
            self.returns[idx] += rewards[idx]
            self.steps[idx] += 1
            t = np.where(run, (self.k - 1) * self.dt_frame + self.dt_frame, 0.0)
            dist = np.zeros(n)
            dist[idx] = terms
            infos = {"t": t, "_t": run.copy(), "seen": run & (self.no_box == 0), "_seen": run.copy(),
                     "distance_m": dist, "_distance_m": run.copy()}
            for i, (status, t_end, message) in ends.items():
                t[i] = t_end
                term[i], trunc[i] = status != RunStatus.OK, status == RunStatus.OK
                infos = self._add_info(infos, {"status": str(status), "message": message,
                                               "episode_return": float(self.returns[i]),
                                               "episode_steps": int(self.steps[i])}, i)
        for i in np.flatnonzero(again):          # after the flight: the batch's controller ran on every column
            infos = self._add_info(infos, self._reset_one(i, None, None), i)
        obs = self._observations(np.arange(n), self._obs_times(ends))
        self._autoreset = term | trunc
        return obs, rewards, term, trunc, infos

    def _commands(self, S: np.ndarray, A: np.ndarray, hc: float) -> np.ndarray:
        """The rotor speeds (4, N) [rad/s] of the actions (6 or 4, N) for the states S (12, N)."""
        if self.level == "reference":
            return self.controller.update(S, A, hc)
        if self.level == "rotors":
            return A
        roll, pitch, yaw_rate, thrust = A
        unset = np.isnan(self.yaw_ref)
        self.yaw_ref[unset] = S[8, unset]
        self.yaw_ref = self.yaw_ref + yaw_rate * hc
        e_psi = np.mod(self.yaw_ref - S[8] + math.pi, 2.0 * math.pi) - math.pi
        max_thrust = self.params.max_thrust
        sat = ~((thrust >= 0.0) & (thrust <= max_thrust))
        u_T = np.minimum(np.maximum(thrust, 0.0), max_thrust)
        return self.controller.inner(S, u_T, roll, pitch, e_psi, yaw_rate, sat)[0]

    def _fly(self, A: np.ndarray, run: np.ndarray) -> dict:
        """One frame of flight for the columns of ``run`` (the stepper's loops, batched):
        {column: (status, t [s], message)} of those that ended on the way ("unstable")."""
        cfg, st = self.config, self.stepper
        h, hc, n_sub, cos_lim = cfg.dt, cfg.control_dt, st.n_sub, st.cos_limit
        t0 = self.k * self.dt_frame
        ground = np.array([self._ground(i) if run[i] else -math.inf for i in range(self.num_envs)])
        alive = run.copy()
        ends: dict = {}
        S = self.S
        with np.errstate(all="ignore"):
            for c in range(self.n_control):
                W = self._commands(S, A, hc)
                self.command[:, alive] = W[:, alive]
                inputs = self.vehicle.inputs(W)
                for j in range(n_sub):
                    S_new = self.vehicle.step(S, W, h, inputs, checked=False)
                    c6, c7 = np.cos(S_new[6:8])
                    bad = ~(c6 * c7 > cos_lim) | ~(c7 > 1e-9) | (S_new[2] < ground)
                    if j == n_sub - 1:
                        bad |= ~np.isfinite(S_new.sum(axis=0))
                    bad &= alive
                    for i in np.flatnonzero(bad):
                        t_end = float(t0[i] + c * hc + (j + 1) * h)
                        s_new = S_new[:, i].tolist()
                        finite = math.isfinite(sum(s_new))
                        end = st._unstable(s_new, float(ground[i]), t_end)
                        ends[i] = (end.status, t_end, end.message)
                        if finite:
                            S[:, i] = S_new[:, i]
                        alive[i] = False
                    if alive.all():
                        S = S_new
                    else:
                        S[:, alive] = S_new[:, alive]
        self.S = S
        self._alive = alive
        return ends

    def _ground(self, i: int) -> float:
        """The ground's height [m] under drone ``i`` (``Scenario.ground_height``, its own search start)."""
        road = self.track_of[i].scenario.road
        if road is None:
            return 0.0
        s_c, _, self.hint[i] = road.project(float(self.S[0, i]), float(self.S[1, i]), int(self.hint[i]))
        return float(np.interp(s_c, road.s, road.z))

    def _frame_ends(self, ends: dict) -> None:
        """The next frame of the drones still flying: the car's true box, the lost-target and
        last-frame ends (:func:`matfly_core.loop.sim.frame_end`)."""
        idx = np.flatnonzero(self._alive)
        if len(idx) == 0:
            return
        self.k[idx] += 1
        boxes = self._boxes(idx)
        self.truth[:, idx] = boxes
        seen = ~np.isnan(boxes[0])
        self.no_box[idx] = np.where(seen, 0, self.no_box[idx] + 1)
        lost_max = int(math.floor(self.config.lost_timeout_s / self.dt_frame + 1e-9))
        for j, i in enumerate(idx):
            t = float(self.k[i] * self.dt_frame)
            if self.no_box[i] > lost_max:
                ends[i] = (RunStatus.LOST_TARGET, t, f"no target box for {self.no_box[i] * self.dt_frame:.2f} s "
                           f"(> {self.config.lost_timeout_s:g} s) at t = {t:.2f} s")
            elif self.k[i] == self.n_frames:
                ends[i] = (RunStatus.OK, t, "flight completed")

    # ------------------------------------------------------------ what is seen
    def _boxes(self, idx: np.ndarray) -> np.ndarray:
        """The followed car's true boxes (4, len(idx)) (x, y, w, h) [whole px], NaN where it is
        out of view: its mesh projected with each drone's camera
        (:class:`~matfly_core.envs.observation.ProjectedFrame`, batched)."""
        cfg = self.config
        S = self.S[:, idx]
        R_wb = euler_zyx_matrices(S[6], S[7], S[8])
        T_bc = self.T_body_camera
        R_wc = R_wb @ T_bc[:3, :3]
        t_wc = R_wb @ T_bc[:3, 3] + S[0:3].T
        poses = np.stack([self.track_of[i].poses[min(int(self.k[i]), len(self.track_of[i].poses) - 1)] for i in idx])
        V = self.track_of[idx[0]].vertices
        P = V @ np.transpose(poses[:, :3, :3], (0, 2, 1)) + poses[:, None, :3, 3]        # (n, V, 3) world
        pc = (P - t_wc[:, None, :]) @ R_wc                                               # (n, V, 3) camera
        z = pc[..., 2]
        f = self.focal_px
        front = z > 0.05
        with np.errstate(divide="ignore", invalid="ignore"):
            u = f * pc[..., 0] / z + 0.5 * cfg.width
            v = f * pc[..., 1] / z + 0.5 * cfg.height
        inf = np.inf
        x0 = np.floor(np.where(front, u, inf).min(axis=1))
        y0 = np.floor(np.where(front, v, inf).min(axis=1))
        x1 = np.ceil(np.where(front, u, -inf).max(axis=1))
        y1 = np.ceil(np.where(front, v, -inf).max(axis=1))
        any_front = front.any(axis=1)
        x0, y0 = np.maximum(x0, 0.0), np.maximum(y0, 0.0)
        x1, y1 = np.minimum(x1, cfg.width), np.minimum(y1, cfg.height)
        ok = any_front & (x1 > x0) & (y1 > y0)
        out = np.stack([x0, y0, x1 - x0, y1 - y0])
        out[:, ~ok] = np.nan
        return out

    def _obs_times(self, ends: dict) -> dict:
        """{column: t [s]} of the columns whose drone is not at a frame's time (an unstable end)."""
        return {i: e[1] for i, e in ends.items() if e[0] == RunStatus.UNSTABLE}

    def _car(self, i: int, t: Optional[float]) -> tuple[np.ndarray, np.ndarray]:
        """Car ``i``'s position [m] and velocity [m/s] at its frame (or at ``t`` [s]), as
        :meth:`FollowCarEnv._car` (a 0.05 s difference)."""
        tr, dt = self.track_of[i], self.dt_frame
        if t is None:
            k = int(self.k[i])
            P = tr.poses[:, :3, 3]
            return P[k], (P[k] - P[k - 1]) / dt if k >= 1 else (P[1] - P[0]) / dt
        sc = tr.scenario
        p = sc.car_pose(sc.followed_car, t)[:3, 3]
        if t >= dt:
            return p, (p - sc.car_pose(sc.followed_car, t - dt)[:3, 3]) / dt
        return p, (sc.car_pose(sc.followed_car, t + dt)[:3, 3] - p) / dt

    def _observations(self, idx: np.ndarray, times: dict) -> np.ndarray:
        out = np.empty((self.num_envs, 18))
        S = self.S
        for i in idx:
            p, v = self._car(i, times.get(i))
            out[i, :12] = S[:, i]
            out[i, 12:15] = (p[0] - S[0, i], p[1] - S[1, i], p[2] - S[2, i])
            out[i, 15:18] = v
        return out

    def _rewards(self, idx: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The rewards (:mod:`matfly_core.envs.reward`) of the columns ``idx`` and their
        horizontal distances to the car [m]."""
        cfg, w = self.config, self.proto.weights
        S = self.S[:, idx]
        car = np.stack([self.track_of[i].poses[int(self.k[i]), :3, 3] for i in idx])     # at the last frame
        d = np.hypot(car[:, 0] - S[0], car[:, 1] - S[1])
        stand = np.minimum(np.abs(d - cfg.standoff) / cfg.standoff, 1.0)
        x, y, bw, bh = self.truth[:, idx]
        W, H = cfg.width, cfg.height
        du, dv = (x + bw / 2.0 - W / 2.0) / (W / 2.0), (y + bh / 2.0 - H / 2.0) / (H / 2.0)
        place = np.where(np.isnan(x), 1.0, np.minimum(np.hypot(du, dv), 1.0))
        c = np.maximum(-1.0, np.minimum(1.0, np.cos(S[6]) * np.cos(S[7])))
        tilt = np.minimum(np.degrees(np.arccos(c)) / self.proto.tilt_limit_deg, 1.0)
        cmd = self.command[:, idx]
        effort = np.minimum(((cmd - self.hover) ** 2).sum(axis=0) / (4.0 * (self.params.omega_max - self.hover) ** 2),
                            1.0)
        effort = np.where(np.isnan(cmd[0]), 0.0, effort)
        r = 1.0 - (w.standoff * stand + w.place * place + w.tilt * tilt + w.effort * effort)
        return r, d

    def close_extras(self, **kwargs: Any) -> None:
        self.proto.close()
        self._tracks = {}
