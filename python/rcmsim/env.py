"""A Gymnasium-style environment over rcmsim.Simulation: follow a path through an incision.

    env = rcmsim.env.RcmPathEnv("scenarios/default.yaml")
    obs, info = env.reset(seed=1)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

It follows Gymnasium's Env API (reset, step, observation_space, action_space, render_mode,
close) without needing gymnasium; when gymnasium is importable the environment is registered
as "rcmsim/RcmPath-v0". docs/python.md describes the observation, the action and the reward.
"""

import numpy as np

from . import Simulation, load_scenario, Scenario


class Box:
    """A box of float64 vectors (Gymnasium's Box in the parts used here): low, high, shape,
    dtype, sample(), contains()."""

    def __init__(self, low, high, seed=None):
        self.low = np.asarray(low, dtype=np.float64)
        self.high = np.asarray(high, dtype=np.float64)
        self.shape = self.low.shape
        self.dtype = np.dtype(np.float64)
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)

    def sample(self):
        low = np.where(np.isfinite(self.low), self.low, -1.0)
        high = np.where(np.isfinite(self.high), self.high, 1.0)
        return self._rng.uniform(low, high).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    def __repr__(self):
        return f"Box({self.shape}, float64)"


# the observation vector: q (n), qd (n), tip - incision estimate (3), tool axis (3),
# nearest path point - tip (3), path tangent there (3), path progress s / length (1)
def _observation_vector(obs):
    return np.concatenate([
        obs.q, obs.qd, obs.tip - obs.incision, obs.axis, obs.path_point - obs.tip,
        obs.path_tangent, [obs.path_s / obs.path_length if obs.path_length > 0 else 0.0],
    ]).astype(np.float64)


class RcmPathEnv:
    """Drive the arm's joint velocities so that the tool tip follows the scenario's path while
    the shaft stays on the incision point.

    action: joint velocity commands (rad/s), one per joint, within the URDF's velocity limits;
    they pass the scenario's command limits (control.limits) like any controller's.
    reward per step (all terms <= 0 but progress):
        - w_rcm * (rcm_error / 1 mm)^2        RCM error, the incision estimate to the axis
        - w_path * (path_error / 1 mm)^2      tip to the path (insertion only)
        + w_progress * 100 * delta(path_s / path length)
        - w_force * (trocar force / 1 N)^2    (dynamic mode)
        - w_limits * (limited step)           the safety net had to change the command
    terminated: the path's end reached or the run aborted (watchdog, failed step);
    truncated: the scenario's duration (or max_time) reached.
    """

    metadata = {"render_modes": []}
    render_mode = None

    def __init__(self, scenario, params=None, max_time=None, w_rcm=1.0, w_path=1.0,
                 w_progress=1.0, w_force=0.1, w_limits=0.1):
        if not isinstance(scenario, Scenario):
            scenario = load_scenario(scenario, params)
        elif params:
            scenario = scenario.with_params(params)
        if max_time is not None:
            scenario = scenario.with_params({"duration": min(float(max_time), 1e9)})
        self.scenario = scenario
        self.sim = Simulation(scenario)
        self.weights = dict(rcm=w_rcm, path=w_path, progress=w_progress, force=w_force,
                            limits=w_limits)
        n = self.sim.arm["dof"]
        qd_max = np.asarray(self.sim.arm["qd_max"], dtype=np.float64)
        self.action_space = Box(-qd_max, qd_max)
        big = np.full(2 * n + 13, np.inf)
        self.observation_space = Box(-big, big)
        self._obs = None
        self._last_progress = 0.0

    def reset(self, seed=None, options=None):
        if seed is not None:
            self.action_space.seed(seed)
        self._obs = self.sim.reset(seed)
        self._last_progress = 0.0
        return _observation_vector(self._obs), self._info(self._obs)

    def step(self, action):
        if self._obs is None:
            raise RuntimeError("call reset() before step()")
        action = np.asarray(action, dtype=np.float64)
        obs = self.sim.step(action)
        self._obs = obs
        metrics = None
        terminated = truncated = False
        if self.sim.done:
            metrics = self.sim.result()
            reached_end = metrics["end_reason"] == "path_end"
            terminated = reached_end or not metrics["completed"]
            truncated = not terminated
        reward = self._reward(obs)
        info = self._info(obs)
        if metrics is not None:
            info["metrics"] = metrics
        return _observation_vector(obs), reward, terminated, truncated, info

    def _reward(self, obs):
        w = self.weights
        d = obs.tip - obs.incision
        rcm = np.linalg.norm(np.cross(d, obs.axis))  # incision estimate to the axis line
        progress = obs.path_s / obs.path_length if obs.path_length > 0 else 0.0
        gained = max(0.0, progress - self._last_progress)
        self._last_progress = max(self._last_progress, progress)
        force = obs.truth.trocar_force_n
        force_term = 0.0 if not np.isfinite(force) else w["force"] * force ** 2
        inserted = float(np.dot(d, obs.axis)) > 0.0 or progress > 0.0
        path_term = w["path"] * (obs.path_distance / 1e-3) ** 2 if inserted else 0.0
        limits_term = w["limits"] if self.sim._sim.last_limited else 0.0
        return float(-w["rcm"] * (rcm / 1e-3) ** 2 - path_term + w["progress"] * 100.0 * gained
                     - force_term - limits_term)

    def _info(self, obs):
        return {"t": obs.t, "k": obs.k, "path_progress": obs.path_s / obs.path_length
                if obs.path_length > 0 else 0.0}

    def render(self):
        return None

    def close(self):
        pass


def _register():
    try:
        import gymnasium
    except ImportError:
        return False
    try:
        gymnasium.register(id="rcmsim/RcmPath-v0", entry_point="rcmsim.env:RcmPathEnv")
    except Exception:  # already registered
        pass
    return True


registered = _register()
