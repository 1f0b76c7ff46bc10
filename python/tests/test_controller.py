"""A controller written in Python: scored like the shipped ones, and bad ones refused cleanly."""
import os
import sys

import numpy as np
import pytest

import rcmsim
from conftest import SRC, cli_run, scenario_path, without_wall

sys.path.insert(0, os.path.join(SRC, "examples", "python"))
import dls_rcm_controller  # noqa: E402


class Replay:
    """The scenario's own controller, given as a Python controller."""

    def __init__(self, scenario):
        self.sim = rcmsim.Simulation(scenario)
        self.inner = rcmsim.BuiltinController(self.sim)
        self.info = None

    def reset(self, info):
        self.info = info
        self.inner.reset(info)

    def step(self, obs):
        return self.inner.step(obs)


@pytest.mark.parametrize("limits", ["enforce", "report"])
def test_the_shipped_method_from_python_is_scored_like_the_shipped_method(limits, tmp_path):
    s = rcmsim.load_scenario(scenario_path("default"), {"control.limits": limits})
    inside = rcmsim.run(s)
    replay = Replay(s)
    outside = rcmsim.run(s, controller=replay)
    assert outside.metrics["controller"] == "external"
    a, b = without_wall(inside.metrics), without_wall(outside.metrics)
    for key in ("insertion", "end_reason"):
        assert a[key] == b[key], key
    # the shipped method fades its last motion out at the path's end (settle_steps); an
    # outside controller's commands are taken as they are
    settle = a["command"]["settle_steps"]
    assert a["control_steps"] - settle == b["control_steps"] - b["command"]["settle_steps"]
    assert {**a["command"], "settle_steps": 0} == {**b["command"], "settle_steps": 0}
    # the approach's end to the bit; its last |TR| is the external controller's own forward
    # kinematics of the same joints (summed in another order)
    assert a["approach"]["duration_s"] == b["approach"]["duration_s"]
    assert a["approach"]["final_tip_to_incision_m"] == pytest.approx(
        b["approach"]["final_tip_to_incision_m"], rel=1e-12)
    assert replay.info["dof"] == 7 and len(replay.info["joint_names"]) == 7
    assert replay.info["path_points"].shape[1] == 3


def test_a_python_controller_is_admissible_on_sharp_corners_in_enforce_mode():
    s = rcmsim.load_scenario(scenario_path("sharp_corners"), {"control.limits": "enforce"})
    r = rcmsim.run(s, controller=dls_rcm_controller.DlsRcmController())
    c = r.metrics["command"]
    assert c["limits"] == "enforce"
    assert c["admissible"] is True
    assert max(c["max_velocity_ratio"], c["max_acceleration_ratio"], c["max_jerk_ratio"]) <= 1 + 1e-9
    assert r.completed and r.metrics["end_reason"] == "path_end"
    # the same command in report mode is measured by the same monitor, not changed
    rep = rcmsim.run(s.with_params({"control.limits": "report"}),
                     controller=dls_rcm_controller.DlsRcmController())
    assert rep.metrics["command"]["limited_steps"] == 0
    assert rep.metrics["command"]["max_acceleration_ratio"] > c["max_acceleration_ratio"]


def test_the_observation_is_what_a_robot_measures():
    seen = []

    class Probe:
        def reset(self, info):
            self.dof = info["dof"]

        def step(self, obs):
            seen.append(obs)
            return np.zeros(self.dof)

    rcmsim.run(rcmsim.load_scenario(scenario_path("breathing"), {"duration": 0.05}),
               controller=Probe())
    o = seen[-1]
    assert o.q.shape == (7,) and o.qd.shape == (7,)
    assert o.J_tip.shape == (6, 7) and o.J_flange.shape == (6, 7)
    assert abs(np.linalg.norm(o.axis) - 1.0) < 1e-12
    # the tip Jacobian is the flange's, moved to the tip along the axis
    assert np.allclose(o.J_tip[3:], o.J_flange[3:])
    assert o.k == len(seen) - 1 and abs(o.t - 0.001 * o.k) < 1e-12
    # with tracker noise the estimate is not the truth, and the truth is kept apart
    assert not np.array_equal(o.incision, o.truth.incision)
    assert np.isfinite(o.truth.trocar_force_n)


def test_the_tip_jacobian_is_the_tips_velocity_by_finite_differences():
    sim = rcmsim.Simulation(rcmsim.load_scenario(scenario_path("default"),
                                                 {"mode": "kinematic", "kinematic.integration": "joint"}))
    o0 = sim.reset()
    qd = np.linspace(-0.05, 0.05, 7)
    o1 = sim.step(qd)
    dt = o1.t - o0.t
    v_fd = (o1.tip - o0.tip) / dt
    v_J = o0.J_tip[:3] @ ((o1.q - o0.q) / dt)
    assert np.linalg.norm(v_fd - v_J) < 1e-3 * max(np.linalg.norm(v_J), 1e-9) + 1e-9


class Bad:
    def __init__(self, make):
        self.make = make

    def reset(self, info):
        self.dof = info["dof"]

    def step(self, obs):
        return self.make(self.dof, obs)


def test_a_controller_that_raises_ends_the_run_and_its_exception_is_raised(tmp_path):
    class Boom(Exception):
        pass

    def boom(dof, obs):
        if obs.k == 20:
            raise Boom("at step 20")
        return np.zeros(dof)

    with pytest.raises(Boom, match="at step 20"):
        rcmsim.run(scenario_path("default"), controller=Bad(boom), out=tmp_path / "run")
    assert (tmp_path / "run" / "metrics.json").exists()  # the run closed its outputs


@pytest.mark.parametrize("make, message", [
    (lambda n, o: None, "the command is None"),
    (lambda n, o: np.zeros(n + 1), r"shape \(8,\): expected \(7,\)"),
    (lambda n, o: np.zeros((n, 1)), r"shape \(7, 1\)"),
    (lambda n, o: np.array([0, 0, np.nan, 0, 0, 0, 0]), "joint 3 is nan"),
    (lambda n, o: np.array([0, np.inf, 0, 0, 0, 0, 0]), "joint 2 is inf"),
    (lambda n, o: np.array(["a"] * n), "numeric array"),
    (lambda n, o: "fast", "numeric array"),
])
def test_a_bad_command_raises_value_error(make, message):
    with pytest.raises(ValueError, match=message):
        rcmsim.run(scenario_path("default"), controller=Bad(make))


def test_lists_ints_and_strided_arrays_are_commands():
    for make in (lambda n, o: [0.0] * n, lambda n, o: np.zeros(n, dtype=np.int32),
                 lambda n, o: np.zeros(2 * n)[::2], lambda n, o: np.zeros(n, dtype=np.float32)):
        r = rcmsim.run(rcmsim.load_scenario(scenario_path("default"), {"duration": 0.02}),
                       controller=Bad(make))
        assert r.completed and r.metrics["control_steps"] == 21
