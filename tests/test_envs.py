"""matfly/FollowCar-v0: Gymnasium's own checker, the book's loop through the environment
against ``fly``, the action levels against the hover physics, the projected boxes against the
renderer's, reproducible resets, and the async vector environment."""
from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")

from gymnasium.utils.env_checker import check_env  # noqa: E402

import matfly_core.envs as E  # noqa: E402
from matfly_core.envs.policies import BookLoopPolicy, RandomPolicy, play  # noqa: E402
from matfly_core.loop.sim import FlightConfig, fly  # noqa: E402
from matfly_core.vehicle.drone import QuadParams  # noqa: E402

SMALL = dict(width=64, height=48)


@pytest.mark.parametrize("level", E.ACTION_LEVELS)
@pytest.mark.parametrize("mode", E.OBSERVATION_MODES)
def test_gymnasium_env_checker_passes(level, mode):
    """Against Gymnasium's own checker (spaces, reset/step API, seeding determinism, render)."""
    env = gymnasium.make(E.ENV_ID, action_level=level, observation=mode, duration=1.0,
                         render_mode="rgb_array", **SMALL)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")          # its advice to normalise Box actions to [-1, 1]
        check_env(env.unwrapped)
    assert env.observation_space.contains(env.reset(seed=3)[0])
    frame = env.render()
    assert frame.shape == (48, 64, 3) and frame.dtype == np.uint8


@pytest.mark.parametrize("scenario,vision,duration,size", [("object_tracking", "ground_truth", 6.0, (64, 48)),
                                                            ("two_cars", "cascade", 3.0, (200, 150))])
def test_book_loop_through_the_env_flies_what_fly_flies(scenario, vision, duration, size):
    """Against fly(): the book's reference generator as a policy on the environment's
    observations gives fly's trajectory with the same configuration (to 1e-9), every frame
    (with the renderer's boxes, and with the cascade detector and its tracker)."""
    env = E.make(scenario=scenario, vision=vision, duration=duration, randomize=False,
                 width=size[0], height=size[1])
    ep = play(env, BookLoopPolicy(env), seed=0)
    res = fly(env.unwrapped.config)
    assert ep.states.shape == res.log.drone_state.shape
    assert np.max(np.abs(ep.states - res.log.drone_state)) <= 1e-9
    assert ep.status == res.summary["status"] == "ok"
    assert ep.summary["standoff_rms_m"] == pytest.approx(res.summary["standoff_rms_m"], abs=1e-9)
    assert 0.0 < ep.episode_return <= ep.steps


def test_book_loop_ends_where_fly_ends_when_the_car_is_lost():
    """Against fly(): a start 80 m up loses the car; both end "lost_target" at the same frame."""
    cfg = FlightConfig(duration=4.0, start_height=80.0, **SMALL)
    env = E.make(config=cfg, randomize=False)
    ep = play(env, BookLoopPolicy(env), seed=0)
    res = fly(env.unwrapped.config)
    assert ep.status == res.summary["status"] == "lost_target"
    assert np.max(np.abs(ep.states - res.log.drone_state)) <= 1e-9


def test_reset_with_a_seed_replays_the_episode_bit_for_bit():
    """Against itself: the same seed (random actions seeded alike) gives the same bytes; another
    seed another world and start."""
    def run(seed):
        env = E.make(action_level="attitude", observation="vector", duration=1.0, **SMALL)
        obs, info = env.reset(seed=seed)
        pol = RandomPolicy(env, seed=7)
        out = [obs]
        for _ in range(10):
            obs, r, term, trunc, _ = env.step(pol.act(obs))
            out.append(np.append(obs, r))
            if term or trunc:
                break
        return info, np.concatenate(out)
    (i1, a), (i2, b), (i3, c) = run(5), run(5), run(6)
    assert a.tobytes() == b.tobytes() and i1 == i2
    assert i3["world_seed"] != i1["world_seed"] and not np.array_equal(a[:19], c[:19])


def test_hover_commands_hold_the_drone():
    """Against the hover physics: thrust m g (attitude level) and rotor speeds
    sqrt(m g / 4 b) (rotor level) keep a level drone at its height (no climb, no drift)."""
    p = QuadParams()
    hover = math.sqrt(p.m * p.g / (4 * p.b))
    for level, action in (("attitude", [0.0, 0.0, 0.0, p.m * p.g]), ("rotors", [hover] * 4)):
        env = E.make(action_level=level, observation="state", duration=2.0, randomize=False, **SMALL)
        obs, _ = env.reset(seed=0)
        z0 = obs[2]
        for _ in range(20):
            obs, r, term, trunc, info = env.step(np.array(action))
        assert not term
        assert abs(obs[2] - z0) < 1e-6 and np.max(np.abs(obs[3:6])) < 1e-6, level
        assert info["reward_terms"]["effort"] == pytest.approx(0.0, abs=1e-12)


def test_attitude_level_pitches_the_drone_forward():
    """Against the thrust direction R e_z: a pitch command of +5 degrees with thrust
    m g / cos 5 deg accelerates the drone along +X (forward) at about g tan 5 deg."""
    p = QuadParams()
    th = math.radians(5.0)
    env = E.make(action_level="attitude", observation="state", duration=2.0, randomize=False, **SMALL)
    obs, _ = env.reset(seed=0)
    for _ in range(20):                                     # 1 s
        obs, *_ = env.step(np.array([0.0, th, 0.0, p.m * p.g / math.cos(th)]))
    assert obs[7] == pytest.approx(th, abs=0.01)
    assert obs[3] == pytest.approx(p.g * math.tan(th) * 1.0, rel=0.15)   # the attitude settles in ~0.2 s


def test_projected_boxes_hold_the_rendered_car():
    """Against the renderer's ids: the state mode's projected box of the car contains the
    tight box of its rendered pixels (the mesh's hull covers every pixel it draws)."""
    from matfly_core.envs.observation import ProjectedFrame
    from matfly_core.loop.sim import default_blocks, start_state
    from matfly_core.rendering.camera import Camera
    from matfly_core.vehicle.drone import body_pose
    cfg = FlightConfig(width=160, height=120)
    b = default_blocks(cfg)
    world = b.scenario.world_at(3.0)
    cam = b.mount.place(Camera(width=160, height=120), body_pose(start_state(cfg, b.scenario)))
    tid = world.object_ids[b.scenario.followed_car]
    x, y, w, h = b.renderer.render(world, cam).bbox(tid)
    X, Y, W, H = ProjectedFrame(world, cam).bbox(tid)
    assert X <= x and Y <= y and X + W >= x + w and Y + H >= y + h
    assert W * H <= 2.0 * w * h


def test_async_vector_env_steps_two_processes():
    """Against the single environment: two async workers (make_vec) step, and each one's
    first observation is the single environment's with the same seed."""
    kw = dict(action_level="reference", observation="vector", duration=1.0, **SMALL)
    vec = gymnasium.make_vec(E.ENV_ID, num_envs=2, vectorization_mode="async", **kw)
    try:
        obs, info = vec.reset(seed=[11, 12])
        assert obs.shape == (2, 19)
        single = E.make(**kw).reset(seed=12)[0]
        assert np.array_equal(obs[1], single)
        for _ in range(5):
            obs, r, term, trunc, info = vec.step(vec.action_space.sample())
        assert obs.shape == (2, 19) and r.shape == (2,)
    finally:
        vec.close()


@pytest.mark.parametrize("kw,what", [(dict(action_level="wheels"), "action level"),
                                     (dict(observation="sound"), "observation mode"),
                                     (dict(width=32, height=24), "image size"),
                                     (dict(render_mode="human"), "render_mode")])
def test_bad_options_name_what_is_allowed(kw, what):
    with pytest.raises(ValueError, match=what):
        E.FollowCarEnv(**kw)


def test_relative_and_absolute_references_are_inverse():
    """Against itself: the network's heading-frame outputs turned back give the world reference."""
    from matfly_core.envs.cloning import absolute_reference, relative_reference
    rng = np.random.default_rng(3)
    for _ in range(20):
        s = np.concatenate([rng.uniform(-50, 50, 3), np.zeros(5), [rng.uniform(-3, 3)], np.zeros(3)])
        a = np.concatenate([s[:3] + rng.uniform(-20, 20, 3), [s[8] + rng.uniform(-3, 3)], rng.uniform(-25, 25, 2)])
        assert np.allclose(absolute_reference(relative_reference(a, s), s), a, atol=1e-9)


def test_the_network_fits_a_linear_map_as_least_squares_does():
    """Against numpy's least squares: on a noiseless linear map the MLP's fit reaches the
    least-squares residual (zero) to within 1 % of the targets' variance (an untrained or
    wrongly trained network stays near 100 %)."""
    from matfly_core.envs.cloning import MLP
    rng = np.random.default_rng(0)
    X = rng.normal(size=(2000, 15))
    A = rng.normal(size=(15, 6)) * 0.1
    Y = X @ A
    resid = np.mean((X @ np.linalg.lstsq(X, Y, rcond=None)[0] - Y) ** 2)
    net = MLP(seed=1)
    loss = net.fit(X, Y, epochs=80)[-1]
    assert resid < 1e-20 and loss < 1e-2 * Y.var()


def test_the_network_gradients_are_the_finite_differences():
    """Against central finite differences of the mean squared error, weight by weight."""
    from matfly_core.envs.cloning import MLP
    rng = np.random.default_rng(4)
    net = MLP(sizes=(5, 7, 3), seed=2)
    X, Y = rng.normal(size=(9, 5)), rng.normal(size=(9, 3))
    grads = net._grads(X, Y)                     # the inputs are already standardised (mean 0, std 1)
    params = net.W + net.b
    for p, g in zip(params, grads):
        for idx in [tuple(rng.integers(0, n) for n in p.shape) for _ in range(4)]:
            old = p[idx]
            p[idx] = old + 1e-6
            up = np.mean(np.sum((net(X) - Y) ** 2, axis=1))
            p[idx] = old - 1e-6
            down = np.mean(np.sum((net(X) - Y) ** 2, axis=1))
            p[idx] = old
            assert g[idx] == pytest.approx((up - down) / 2e-6, rel=1e-5, abs=1e-8)


def test_learn_follow_writes_its_figures_and_refuses_a_foreign_folder(tmp_path):
    """Against the episodes it played: learn.json's completed counts and Wilson intervals
    are those of its own episode list (matfly_core.common.binomial); a folder of other files is
    refused with exit 2 and left as it was."""
    import json
    import subprocess
    import sys
    from matfly_core.common.binomial import wilson_interval
    out = tmp_path / "lf"
    r = subprocess.run([sys.executable, "-m", "matfly_core", "learn-follow", "--out", str(out), "--duration", "1.5",
                        "--train", "1", "--eval", "2", "--dagger-rounds", "1", "--epochs", "3"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    doc = json.loads((out / "learn.json").read_text())
    for name, rate in doc["rates"].items():
        eps = doc["episodes"][name]
        k = sum(e["status"] == "ok" for e in eps)
        assert (rate["completed"], rate["episodes"]) == (k, len(eps)) == (k, 2)
        assert rate["wilson95"] == pytest.approx(list(wilson_interval(k, 2)))
    assert set(np.load(out / "policy.npz").files) >= {"mean", "std", "W0", "b0"}
    foreign = tmp_path / "mine"
    foreign.mkdir()
    (foreign / "notes.txt").write_text("keep")
    r = subprocess.run([sys.executable, "-m", "matfly_core", "learn-follow", "--out", str(foreign), "--duration", "1"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1
    assert [p.name for p in foreign.iterdir()] == ["notes.txt"]


def test_chase_view_and_meshcat_replay(tmp_path):
    """Against the onboard frame: the chase camera's image differs from it (another viewpoint,
    same size); an ended episode's MeshCat replay is fly's replay page (a MeshCat HTML file)."""
    env = E.make(duration=0.5, render_mode="rgb_array", render_view="chase", randomize=False, **SMALL)
    obs, _ = env.reset(seed=0)
    chase = env.render()
    assert chase.shape == obs["image"].shape and not np.array_equal(chase, obs["image"])
    with pytest.raises(RuntimeError, match="ended episode"):
        env.unwrapped.meshcat_replay(tmp_path / "early.html")
    play(env, BookLoopPolicy(env), seed=0)
    page = env.unwrapped.meshcat_replay(tmp_path / "replay.html")
    assert "meshcat" in page.read_text().lower()
