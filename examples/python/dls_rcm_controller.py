#!/usr/bin/env python3
"""A damped-least-squares RCM controller in numpy, run on a scenario and scored by rcmsim.

Two tasks are stacked and solved together: the shaft point at the incision moves only along
the shaft (its lateral error decays at k_rcm), and the tool tip moves to the incision (outside
the body) or along the path at the tissue speed (inside). The command passes the scenario's
command limits, watchdog and metrics like the shipped controllers' (docs/python.md).

    PYTHONPATH=build/python python3 examples/python/dls_rcm_controller.py [scenarios/default.yaml]
"""
import sys

import numpy as np

import rcmsim


def skew(r):
    return np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])


class DlsRcmController:
    def __init__(self, k_rcm=20.0, k_tip=2.0, k_path=5.0, damping=1e-3, v_approach=0.01,
                 a_tip=0.02):
        self.k_rcm, self.k_tip, self.k_path = k_rcm, k_tip, k_path
        self.damping, self.v_approach = damping, v_approach
        self.a_tip = a_tip  # m/s^2: the tip's velocity changes no faster (corners, phases)

    def reset(self, info):
        self.v_tissue = info["v_tissue"]  # m/s, the scenario's tissue speed
        self.inserting = False            # latched once the tip is at the incision
        self.dt = info["period"]
        self.v_prev = np.zeros(3)

    def step(self, obs):
        a, p_T, p_R = obs.axis, obs.tip, obs.incision
        depth = float(np.dot(p_T - p_R, a))  # m, tip past the incision along the shaft
        P = np.eye(3) - np.outer(a, a)       # projects across the shaft
        e = P @ (p_R - p_T)                  # the incision's offset from the shaft line
        # velocity of the shaft point at the incision: v_T + w x (p_P - p_T), p_P = p_T - depth a
        J_v, J_w = obs.J_tip[:3], obs.J_tip[3:]
        J_P = J_v + skew(depth * a) @ J_w
        self.inserting = self.inserting or np.linalg.norm(p_R - p_T) < 2e-4 or depth > 0.0
        if not self.inserting:  # approach: tip to the incision, at most v_approach
            v_T = self.k_tip * (p_R - p_T)
            speed = np.linalg.norm(v_T)
            v_T *= min(1.0, self.v_approach / max(speed, 1e-12))
        else:  # insertion: along the path, pulled back onto it
            v_T = self.v_tissue * obs.path_tangent + self.k_path * (obs.path_point - p_T)
            if obs.path_s >= obs.path_length - 1e-6:
                v_T = self.k_path * (obs.path_point - p_T)
        dv = v_T - self.v_prev
        v_T = self.v_prev + dv * min(1.0, self.a_tip * self.dt / max(np.linalg.norm(dv), 1e-12))
        self.v_prev = v_T
        A = np.vstack([P @ J_P, J_v])
        b = np.concatenate([self.k_rcm * e, v_T])
        return A.T @ np.linalg.solve(A @ A.T + self.damping ** 2 * np.eye(6), b)


def main(path):
    result = rcmsim.run(rcmsim.load_scenario(path), controller=DlsRcmController())
    m = result.metrics
    print(f"{m['scenario']}: exit {result.exit_code}, completed {result.completed}, "
          f"end {m['end_reason']}")
    ins = m["insertion"]
    if ins is not None:
        print(f"  RCM error max {ins['rcm_error_m']['max'] * 1e6:.1f} um, "
              f"path error rms {ins['path_error_m']['rms'] * 1e6:.1f} um")
    c = m["command"]
    print(f"  admissible {c['admissible']}, safety net {c['limited_steps']} steps")
    return result


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "scenarios/default.yaml")
