"""``matfly/FollowCar-v0``: the book's flight as a Gymnasium environment.

One step is one camera frame (20 Hz, 0.05 s of flight): the action is flown for the frame
by the flight's own stepper (controller at 200 Hz, the quad-rotor at 1 kHz), then the next
frame is rendered and seen by the vision block. The frames are stepped by
:class:`matfly_core.loop.sim.FlightRun`, the object :func:`~matfly_core.loop.sim.fly` loops
over: the scenario, the car, the camera, the renderer, the vision and the vehicle are the
book's own, so the book's loop played through this environment as a policy
(:class:`matfly_core.envs.policies.BookLoopPolicy`) flies exactly the trajectory of ``fly``.

Spaces: :mod:`matfly_core.envs.actions` (levels ``reference``, ``attitude``, ``rotors``) and
:mod:`matfly_core.envs.observation` (modes ``image``, ``vector``, ``state``); the reward,
termination and truncation: :mod:`matfly_core.envs.reward`.

Options (constructor): ``scenario``, ``car_color``, ``car_model``, ``effects``, ``seed``
(the world's clutter seed), ``vision``, ``tracker``, ``duration``, ``width``/``height`` (the
onboard image, 64 x 48 up to 800 x 600), or a whole ``config``
(:class:`~matfly_core.loop.sim.FlightConfig`, the same names as ``fly``'s options).
``randomize`` (default True): ``reset(seed=s)`` draws the world's clutter seed and a start
offset of the drone (up to +-2 m along the road, +-1 m across, +-0.5 m up) from ``s``, so
seeds are distinct episodes and the same seed is the same episode, bit for bit; False
flies the configuration as given (``fly``'s start). ``reset(options=...)`` takes
``world_seed`` (int) and ``start_offset`` ((3,) m) to set them.

``render_mode="rgb_array"``: ``render()`` gives the onboard view (``render_view="onboard"``)
or a chase camera 8 m behind and 3 m above the drone (``"chase"``); :meth:`FollowCarEnv.meshcat_replay`
writes an ended episode's MeshCat replay (the page ``fly`` writes).
"""
from __future__ import annotations

import math
from dataclasses import replace
from typing import Any, Optional

import numpy as np
import gymnasium as gym

from ..block_data import Reference, ReferenceOutput
from ..loop.sim import Blocks, FlightConfig, FlightRun, default_blocks, start_state
from ..vehicle.drone import QuadParams
from ..vehicle.stepping import RunStatus
from .actions import action_space, check_level, controller_for, reference_from_action
from .observation import ProjectedBoxRenderer, check_mode, image_errors, observation_space, observe
from .reward import RewardWeights, reward, reward_terms

__all__ = ["FollowCarEnv", "ENV_ID", "TILT_LIMIT_DEG", "RENDER_VIEWS", "episode_start", "offset_start"]

ENV_ID = "matfly/FollowCar-v0"
#: the tilt that ends an episode [deg]: the speed_change envelope (the fixed camera looks
#: 15 degrees down; past 25 degrees of pitch the car leaves its view)
TILT_LIMIT_DEG = 25.0
RENDER_VIEWS = ("onboard", "chase")
_MIN_SIZE, _MAX_SIZE = (64, 48), (800, 600)


def episode_start(rng: np.random.Generator, world_seed: int, randomize: bool,
                  options: Optional[dict]) -> tuple[int, np.ndarray]:
    """A reset's world seed and the drone's start offset [m] (see the module doc): drawn from
    ``rng`` when ``randomize`` (the world seed, then up to +-2 m along the road, +-1 m across,
    +-0.5 m up), else ``world_seed`` and none; ``options`` (``world_seed``, ``start_offset``)
    override either."""
    options = dict(options or {})
    unknown = set(options) - {"world_seed", "start_offset"}
    if unknown:
        raise ValueError(f"unknown reset option(s) {sorted(unknown)}; allowed: world_seed, start_offset")
    offset = np.zeros(3)
    if randomize:
        world_seed = int(rng.integers(0, 2 ** 31 - 1))
        offset = rng.uniform([-2.0, -1.0, -0.5], [2.0, 1.0, 0.5])
    return (int(options.get("world_seed", world_seed)),
            np.asarray(options.get("start_offset", offset), float).reshape(3))


def offset_start(state: list, offset: np.ndarray) -> list:
    """The 12-state ``state`` moved by ``offset`` (3,) [m]."""
    return [state[0] + float(offset[0]), state[1] + float(offset[1]), state[2] + float(offset[2])] + state[3:]


class FollowCarEnv(gym.Env):
    """Follow the car with the drone's own camera (see the module doc for every option)."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 20}

    def __init__(self, action_level: str = "reference", observation: str = "image", width: int = 64,
                 height: int = 48, scenario: str = "object_tracking", car_color: Optional[tuple] = None,
                 car_model: Optional[str] = None, effects: Any = None, seed: int = 0,
                 vision: str = "ground_truth", tracker: Optional[str] = None, duration: Optional[float] = None,
                 config: Optional[FlightConfig] = None, tilt_limit_deg: float = TILT_LIMIT_DEG,
                 randomize: bool = True, render_mode: Optional[str] = None, render_view: str = "onboard",
                 reward_weights: RewardWeights = RewardWeights()) -> None:
        self.level, self.mode = check_level(action_level), check_mode(observation)
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"unknown render_mode {render_mode!r}; allowed: rgb_array (or None)")
        if render_view not in RENDER_VIEWS:
            raise ValueError(f"unknown render_view {render_view!r}; allowed: {', '.join(RENDER_VIEWS)}")
        if config is None:
            extra = {"tracker": tracker} if tracker is not None else {}
            config = FlightConfig.for_scenario(scenario, vision=vision, width=width, height=height, seed=seed,
                                               car_color=car_color, car_model=car_model, effects=effects,
                                               duration=duration, **extra)
        elif not isinstance(config, FlightConfig):
            raise ValueError(f"config must be a FlightConfig, got {type(config).__name__}")
        if not (_MIN_SIZE[0] <= config.width <= _MAX_SIZE[0] and _MIN_SIZE[1] <= config.height <= _MAX_SIZE[1]):
            raise ValueError(f"image size {config.width} x {config.height} px; allowed: 64 x 48 up to 800 x 600")
        self.config = config.with_(unstable_tilt_deg=float(tilt_limit_deg))
        self.tilt_limit_deg = float(tilt_limit_deg)
        self.randomize, self.render_mode, self.render_view = bool(randomize), render_mode, render_view
        self.weights = reward_weights
        self.params = QuadParams()
        self.action_space = action_space(self.level, self.params, self.config.flight_gains)
        self.observation_space = observation_space(self.mode, self.config.width, self.config.height)
        self._blocks: dict = {}        # world seed -> the blocks (built once, reset by every run)
        self.run: Optional[FlightRun] = None
        self._chase = None

    # --------------------------------------------------------------------- episode
    def _blocks_for(self, world_seed: int) -> tuple[FlightConfig, Blocks]:
        cfg = self.config if world_seed == self.config.seed else self.config.with_(seed=world_seed)
        if world_seed not in self._blocks:
            given = Blocks(controller=controller_for(self.level, self.params, cfg.flight_gains),
                           renderer=ProjectedBoxRenderer() if self.mode == "state" else None)
            if len(self._blocks) >= 8:                  # a few worlds kept, not every seed's
                self._blocks.pop(next(iter(self._blocks)))
            self._blocks[world_seed] = default_blocks(cfg, given)
        return cfg, self._blocks[world_seed]

    def reset(self, *, seed: Optional[int] = None, options: Optional[dict] = None) -> tuple[Any, dict]:
        super().reset(seed=seed)
        world_seed, offset = episode_start(self.np_random, self.config.seed, self.randomize, options)
        cfg, blocks = self._blocks_for(world_seed)
        self.run = run = FlightRun(cfg, blocks, occlusion=False)
        if np.any(offset != 0.0):
            run.state = offset_start(start_state(cfg, blocks.scenario), offset)
        self.hover = math.sqrt(self.params.m * self.params.g / (4.0 * self.params.b))
        self._obs_box = run.observe().box
        self._return = 0.0
        self._car_cache: tuple = (math.nan, None)
        self._steps = 0
        self._last_rout: Optional[ReferenceOutput] = None
        info = {"t": 0.0, "world_seed": world_seed, "start_offset": offset.tolist()}
        obs = self._observation()
        if run.pending_end is not None:                 # ends at its first frame (no box at all)
            run.advance(self._hold_output())
        return obs, info

    def step(self, action: Any) -> tuple[Any, float, bool, bool, dict]:
        run = self.run
        if run is None:
            raise RuntimeError("call reset() before step()")
        if run.end is not None:
            raise RuntimeError(f"the episode has ended ({run.end.status}); call reset()")
        a = np.clip(np.asarray(action, dtype=np.float64).reshape(self.action_space.shape),
                    self.action_space.low, self.action_space.high)
        if self.level == "reference":
            rout = self._output(reference_from_action(a))
            command = None
        else:
            rout, command = self._hold_output(), a.tolist()
        self._last_rout = rout
        end = run.advance(rout, command)
        if end is None:
            self._obs_box = run.observe().box
            if run.pending_end is not None:
                end = run.advance(rout)
        obs = self._observation()
        terms = self._terms()
        r = reward(terms, self.weights)
        self._return += r
        self._steps += 1
        terminated = end is not None and end.status != RunStatus.OK
        truncated = end is not None and end.status == RunStatus.OK
        info = {"t": run.t_last + run.clock.dt_frame if end is None else float(end.t),
                "reward_terms": terms, "seen": self._obs_box is not None}
        if end is not None:
            info["status"], info["message"] = str(end.status), end.message
            info["summary"] = run.result().summary
            info["episode_return"], info["episode_steps"] = self._return, self._steps
        return obs, r, terminated, truncated, info

    # ------------------------------------------------------------------ internals
    def _output(self, ref: Reference) -> ReferenceOutput:
        """The frame's record for the log: the action's reference and the raw image errors."""
        box = self._obs_box
        e_u, e_v = image_errors(box, self.config.width, self.config.height)
        return ReferenceOutput(ref, box is None, 0.0, e_u if box is not None else math.nan,
                               e_v if box is not None else math.nan)

    def _hold_output(self) -> ReferenceOutput:
        s = self.run.state
        if self._last_rout is not None:
            return self._last_rout
        return self._output(Reference(s[0], s[1], s[2], s[8]))

    def _car(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """The followed car's position [m] and velocity [m/s] at ``t`` (a 0.05 s difference)."""
        sc, dt = self.run.blocks.scenario, self.config.vision_dt
        p = self._car_at(t)
        if t >= dt:
            return p, (p - sc.car_pose(sc.followed_car, t - dt)[:3, 3]) / dt
        return p, (sc.car_pose(sc.followed_car, t + dt)[:3, 3] - p) / dt

    def _car_at(self, t: float) -> np.ndarray:
        if self._car_cache[0] != t:
            sc = self.run.blocks.scenario
            self._car_cache = (t, sc.car_pose(sc.followed_car, t)[:3, 3])
        return self._car_cache[1]

    def _observation(self) -> Any:
        run, cfg = self.run, self.config
        if self.mode == "state":            # the car when the drone is where it is: the frame, or the end
            p, v = self._car(run.t if run.end is None else float(run.end.t))
            s = run.state
            return observe("state", s, None, None, cfg.width, cfg.height,
                           (p[0] - s[0], p[1] - s[1], p[2] - s[2]), v)
        frame = run.frame
        image = frame.rgb if frame is not None else self._last_image
        self._last_image = image
        return observe(self.mode, run.state, self._obs_box, image, cfg.width, cfg.height)

    def _terms(self) -> dict:
        run = self.run
        frame = run.frame
        t = run.t if frame is not None else run.t_last
        car = self._car_at(t)
        truth = frame.bbox(run.cars.target_id) if frame is not None else None
        if frame is None and run.log.rows["box_truth"]:
            last = run.log.rows["box_truth"][-1]
            truth = None if math.isnan(last[0]) else last
        return reward_terms(run.state, car, self.config.standoff, truth, self.config.width, self.config.height,
                            self.tilt_limit_deg, run.command, self.hover, self.params.omega_max)

    # ------------------------------------------------------------------- viewing
    def render(self) -> Optional[np.ndarray]:
        """The onboard view or the chase camera's (H, W, 3) uint8 (``render_mode="rgb_array"``)."""
        if self.render_mode is None or self.run is None:
            return None
        from ..rendering.camera import Camera
        from ..rendering.render import Renderer
        run, cfg = self.run, self.config
        world = run.blocks.scenario.world_at(run.t if run.frame is not None else run.t_last)
        if self.render_view == "onboard":
            if run.frame is not None and run.frame.rgb is not None:
                return run.frame.rgb.copy()
            from ..vehicle.drone import body_pose
            cam = run.blocks.mount.place(Camera(width=cfg.width, height=cfg.height), body_pose(run.state))
        else:
            s = run.state
            c, sn = math.cos(s[8]), math.sin(s[8])
            eye = (s[0] - 8.0 * c, s[1] - 8.0 * sn, s[2] + 3.0)
            cam = Camera(width=cfg.width, height=cfg.height).look_at(eye, (s[0] + 4.0 * c, s[1] + 4.0 * sn, s[2] - 1.0))
        if self._chase is None:
            self._chase = Renderer()
        return self._chase.render(world, cam).rgb.copy()

    def meshcat_replay(self, path: Any) -> Any:
        """The ended episode as a MeshCat page (the world, the drone with its camera frustum,
        the cars and their paths, animated; no server needed): ``fly``'s ``replay.html``
        (:func:`matfly_core.loop.flight_outputs.save_replay`) written to ``path``."""
        from pathlib import Path
        from ..loop.flight_outputs import save_replay
        if self.run is None or self.run.end is None:
            raise RuntimeError("the MeshCat replay is of an ended episode: step until it ends")
        return save_replay(self.run.result(), Path(path))

    def close(self) -> None:
        self.run, self._blocks, self._chase = None, {}, None
