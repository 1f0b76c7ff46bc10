#!/usr/bin/env python3
"""The Python API's speed on a scenario (docs/performance.md): rcmsim.run against the command
line, and Simulation.step driven from a Python loop.

    PYTHONPATH=build/python python3 bench/python_bench.py [SCENARIO] [--repeat N] [--bin build/rcmsim]

Prints medians (min..max) of N repeats. The per-step overhead is the Python loop's time per
step minus the C++ step's (rcmsim.run's wall time per step).
"""
import argparse
import os
import statistics
import subprocess
import tempfile
import time

import numpy as np

import rcmsim


def spread(xs):
    return f"{statistics.median(xs):.4f} ({min(xs):.4f}..{max(xs):.4f})"


def main():
    p = argparse.ArgumentParser()
    p.add_argument("scenario", nargs="?", default="scenarios/default.yaml")
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--bin", default="build/rcmsim")
    a = p.parse_args()
    s = rcmsim.load_scenario(a.scenario)

    cli, py_run, steps = [], [], 0
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(a.repeat):
            t0 = time.perf_counter()
            subprocess.run([a.bin, "run", a.scenario, "--out", tmp, "--quiet", "--no-plots",
                            "--no-video"], check=False, capture_output=True)
            cli.append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            r = rcmsim.run(s)
            py_run.append(time.perf_counter() - t0)
            steps = r.metrics["control_steps"]
    sim_time = r.metrics["sim_time_s"]
    print(f"scenario {s.name}: {steps} control steps, {sim_time:.3f} s simulated")
    print(f"rcmsim run (process, CSV written)   : {spread(cli)} s")
    print(f"rcmsim.run (in memory)              : {spread(py_run)} s  "
          f"({100 * (statistics.median(py_run) / statistics.median(cli) - 1):+.1f} % of the CLI)")

    # Simulation.step from a Python loop: a trivial numpy policy (hold still), and the built-in
    # controller stepped from Python (step() with no command)
    for label, policy in (("step(np.zeros(n)) loop", "zeros"), ("step() loop, built-in", None)):
        walls, n_steps = [], 0
        for _ in range(a.repeat):
            sim = rcmsim.Simulation(s)
            sim.reset()
            zeros = np.zeros(sim.arm["dof"])
            n_steps = 0
            t0 = time.perf_counter()
            while not sim.done:
                sim.step(zeros if policy else None)
                n_steps += 1
            walls.append(time.perf_counter() - t0)
        w = statistics.median(walls)
        per_step = 1e6 * w / n_steps
        rtf = n_steps * s.to_dict()["control"]["period"] / w
        print(f"Simulation.{label:28s}: {per_step:.2f} us per step, {rtf:.1f}x real time "
              f"({n_steps} steps; median of {a.repeat})")
    # a Python controller through rcmsim.run: the observation built, obj.step called, the
    # command checked, every step
    class Hold:
        def reset(self, info):
            self.zeros = np.zeros(info["dof"])

        def step(self, obs):
            return self.zeros

    walls = []
    for _ in range(a.repeat):
        t0 = time.perf_counter()
        r_hold = rcmsim.run(s, controller=Hold())
        walls.append(time.perf_counter() - t0)
    n_hold = r_hold.metrics["control_steps"]
    w = statistics.median(walls)
    print(f"rcmsim.run(controller=obj)          : {1e6 * w / n_hold:.2f} us per step, "
          f"{n_hold * s.to_dict()['control']['period'] / w:.1f}x real time ({n_hold} steps)")
    per_step_cpp = 1e6 * statistics.median(py_run) / steps
    print(f"rcmsim.run per step (C++ loop)      : {per_step_cpp:.2f} us")


if __name__ == "__main__":
    main()
