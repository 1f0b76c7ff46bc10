#!/usr/bin/env python3
"""Run a scenario from Python and plot its RCM and path errors with matplotlib.

    PYTHONPATH=build/python python3 examples/python/run_and_plot.py [SCENARIO] [OUT.png]
"""
import sys

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt
import numpy as np

import rcmsim


def main(path="scenarios/default.yaml", out="errors_python.png"):
    result = rcmsim.run(rcmsim.load_scenario(path))
    ts = result.timeseries
    inserting = ts["phase"] >= 1  # the errors are defined from the insertion on
    t = ts["t_s"][inserting]
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(t, 1e6 * ts["rcm_error_m"][inserting], label="RCM error")
    ax.plot(t, 1e6 * ts["path_error_m"][inserting], label="path error")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("error (um)")
    ax.set_title(f"{result.metrics['scenario']}: RCM max "
                 f"{1e6 * result.metrics['insertion']['rcm_error_m']['max']:.2f} um")
    ax.legend()
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    print(f"{out}: {int(np.count_nonzero(inserting))} insertion samples, exit {result.exit_code}")
    return result


if __name__ == "__main__":
    main(*sys.argv[1:3])
