"""rcmsim.Simulation stepped from Python, and the Gymnasium-style environment."""
import numpy as np
import pytest

import rcmsim
import rcmsim.env
from conftest import cli_run, scenario_path, without_wall


def test_stepped_by_hand_it_is_the_run():
    s = rcmsim.load_scenario(scenario_path("default"))
    sim = rcmsim.Simulation(s)
    sim.reset()
    while not sim.done:
        sim.step()
    assert without_wall(sim.result()) == without_wall(rcmsim.run(s).metrics)
    assert sim.exit_code() == 0
    assert sim.arm["dof"] == 7 and len(sim.arm["qd_max"]) == 7
    with pytest.raises(ValueError, match="episode is over"):
        sim.step()


def test_bad_commands_raise_and_leave_the_episode_as_it_was():
    sim = rcmsim.Simulation(scenario_path("default"))
    o = sim.reset()
    for bad in (np.zeros(6), np.full(7, np.nan), None if False else "x"):
        with pytest.raises(ValueError):
            sim.step(bad)
    assert sim.time == 0.0 and sim.observation.k == o.k
    o1 = sim.step(np.zeros(7))
    assert o1.k == 1
    with pytest.raises(RuntimeError):
        sim.step()  # the built-in controller and outside commands do not mix in one episode
    with pytest.raises(ValueError):
        sim.reset(-1)


def rollout(env, policy, seed):
    obs, info = env.reset(seed=seed)
    observations, rewards = [obs], []
    while True:
        obs, reward, terminated, truncated, info = env.step(policy(obs))
        observations.append(obs)
        rewards.append(reward)
        if terminated or truncated:
            return np.array(observations), np.array(rewards), info


def test_the_built_in_controller_as_a_policy_reaches_the_paths_end_with_the_clis_metrics(tmp_path):
    code, cli_metrics = cli_run("default", tmp_path)
    env = rcmsim.env.RcmPathEnv(scenario_path("default"))
    policy = rcmsim.BuiltinController(env.sim)
    policy.reset(env.sim.info)
    last = {}

    def act(_):
        return policy.step(env.sim.observation)

    _, rewards, info = rollout(env, act, seed=None)
    m = info["metrics"]
    assert m["end_reason"] == "path_end" and m["completed"]
    assert m["insertion"] == cli_metrics["insertion"]
    # the shipped method fades its last motion out at the path's end (settle_steps)
    settle = cli_metrics["command"]["settle_steps"]
    assert m["control_steps"] == cli_metrics["control_steps"] - settle
    assert {**m["command"], "settle_steps": 0} == {**cli_metrics["command"], "settle_steps": 0}
    assert m["approach"]["duration_s"] == cli_metrics["approach"]["duration_s"]
    assert np.all(np.isfinite(rewards))
    assert env.observation_space.shape == (2 * 7 + 13,)
    assert env.action_space.shape == (7,) and env.action_space.dtype == np.float64


def test_a_thousand_random_actions_give_finite_observations():
    env = rcmsim.env.RcmPathEnv(scenario_path("default"))
    obs, _ = env.reset(seed=3)
    steps = 0
    while steps < 1000:
        action = env.action_space.sample()
        assert env.action_space.contains(action)
        obs, reward, terminated, truncated, info = env.step(action)
        assert np.all(np.isfinite(obs)) and np.isfinite(reward)
        steps += 1
        if terminated or truncated:
            obs, _ = env.reset(seed=3 + steps)
    assert obs.shape == env.observation_space.shape


def test_the_same_seed_gives_the_same_episode():
    params = {"sensing.joint_noise_std": 1e-5, "duration": 0.5}
    env = rcmsim.env.RcmPathEnv(scenario_path("default"), params=params)
    policy = rcmsim.BuiltinController(env.sim)

    def act(_):
        return policy.step(env.sim.observation)

    runs = []
    for seed in (7, 7, 8):
        policy.reset()
        runs.append(rollout(env, act, seed))
    assert np.array_equal(runs[0][0], runs[1][0]) and np.array_equal(runs[0][1], runs[1][1])
    assert not np.array_equal(runs[0][0], runs[2][0])
