"""snookie.env: reproducible resets from a field spec, observations in their space, termination
at a contact, truncation at the limit, and the vector environment against single ones."""

import numpy as np
import pytest

import snookie
from snookie.env import AvoidanceEnv, Box, VectorEnv


@pytest.fixture
def walls(worlds):
    return str(worlds / "fields" / "avoidance_walls_compensated.yaml")


def test_reset_is_reproducible_and_draws_the_batch_world(walls):
    env = AvoidanceEnv(walls, time_limit=2.0)
    obs_a, info_a = env.reset(seed=3)
    actions = [env.action_space.sample() for _ in range(40)]
    traj_a = [env.step(a)[0] for a in actions]
    obs_b, info_b = env.reset(seed=3)
    traj_b = [env.step(a)[0] for a in actions]
    assert info_a == info_b
    assert not np.array_equal(traj_a[0], traj_a[-1])  # each step returns its own array
    np.testing.assert_array_equal(obs_a, obs_b)
    np.testing.assert_array_equal(np.array(traj_a), np.array(traj_b))
    # The episode's world is the batch's run: the same wall as FieldSpec.world gives.
    spec = snookie.FieldSpec.load(walls)
    expected = spec.world(info_a["point"], info_a["run"]).resolved_yaml()
    assert env.simulation.world.resolved_yaml().split("simulation:")[0] == \
        expected.split("simulation:")[0]
    # A named run.
    _, info = env.reset(options={"point": 0, "run": 7})
    assert (info["point"], info["run"]) == (0, 7)


def test_a_random_policy_for_a_thousand_steps(walls):
    env = AvoidanceEnv(walls, time_limit=3.0)
    obs, _ = env.reset(seed=1)
    assert env.observation_space.contains(obs)
    episodes = 0
    for _ in range(1000):
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        assert env.observation_space.contains(obs)
        assert np.isfinite(reward)
        if terminated or truncated:
            episodes += 1
            obs, _ = env.reset()
    assert episodes >= 2  # 300 ticks an episode


def test_truncated_at_the_time_limit(walls):
    env = AvoidanceEnv(walls, time_limit=0.5)
    env.reset(seed=2)
    flags = [env.step([0.0, 0.1])[2:4] for _ in range(50)]
    assert flags[-1] == (False, True)
    assert not any(t or u for t, u in flags[:-1])
    assert env.simulation.time == pytest.approx(0.5)


def test_terminated_at_a_contact_then_reset(walls):
    env = AvoidanceEnv(walls, action="thrusters", time_limit=60.0)
    env.reset(seed=4)
    full_ahead = [1.0, 1.0, 1.0, 1.0, 0.0, 0.0]
    total = 0.0
    for _ in range(6000):
        _, reward, terminated, truncated, info = env.step(full_ahead)
        total += reward
        if terminated or truncated:
            break
    assert terminated and info["outcome"] == "collision"
    assert total < 0  # the collision outweighs a metre or two of progress
    obs, info = env.reset()
    assert info["outcome"] == "ok" and env.simulation.time == 0


def test_the_vector_env_equals_single_envs(walls):
    vec = VectorEnv(2, walls, threads=2, time_limit=1.0)
    singles = [AvoidanceEnv(walls, time_limit=1.0) for _ in range(2)]
    obs, infos = vec.reset(seed=10)
    for i, env in enumerate(singles):
        o, info = env.reset(seed=10 + i)
        np.testing.assert_array_equal(obs[i], o)
        assert infos[i] == info
    rng = np.random.default_rng(0)
    for _ in range(100):
        actions = np.column_stack([rng.uniform(-0.3, 0.3, 2), rng.uniform(0.05, 0.15, 2)])
        obs, rewards, term, trunc, infos = vec.step(actions)
        for i, env in enumerate(singles):
            o, r, t, u, info = env.step(actions[i])
            np.testing.assert_array_equal(obs[i], o)
            assert rewards[i] == r and term[i] == t and trunc[i] == u and infos[i] == info
    assert trunc.all()  # both reached the 1 s limit at the 100th tick
    assert [info["outcome"] for info in infos] == [env.simulation.result.label for env in singles]
    obs, rewards, term, trunc, infos = vec.step(np.zeros((2, 2)))  # auto-reset
    assert not trunc.any() and all(info["time"] == 0 for info in infos)


def test_the_box_space_without_gymnasium():
    box = Box([0.0, -1.0], [1.0, 1.0], seed=5)
    x = box.sample()
    assert box.contains(x) and not box.contains([2.0, 0.0]) and box.shape == (2,)
