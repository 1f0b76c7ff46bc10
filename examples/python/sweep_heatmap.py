#!/usr/bin/env python3
"""Sweep two gains from Python and draw the RCM error as a heatmap with matplotlib.

    PYTHONPATH=build/python python3 examples/python/sweep_heatmap.py [SCENARIO] [OUT.png]
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import rcmsim


def main(path="scenarios/default.yaml", out="sweep_python.png", lambdas=(10, 20, 40),
         betas=(-2, -5, -10), jobs=2):
    rows = rcmsim.sweep(rcmsim.load_scenario(path),
                        {"control.lambda": list(lambdas), "control.beta": list(betas)}, jobs=jobs)
    grid = np.full((len(betas), len(lambdas)), np.nan)
    for lam, beta, status, err in zip(rows["control.lambda"], rows["control.beta"],
                                      rows["status"], rows["rcm_error_max_m"]):
        if status == 0 or status == 4:  # ran to its end (4: an expect threshold missed)
            grid[list(betas).index(beta), list(lambdas).index(lam)] = 1e6 * err
    fig, ax = plt.subplots(figsize=(5, 4))
    im = ax.imshow(grid, origin="lower", cmap="viridis")
    ax.set_xticks(range(len(lambdas)), [str(v) for v in lambdas])
    ax.set_yticks(range(len(betas)), [str(v) for v in betas])
    ax.set_xlabel("control.lambda (1/s)")
    ax.set_ylabel("control.beta (1/s)")
    fig.colorbar(im, label="RCM error max (um)")
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    print(f"{out}: {len(rows['status'])} points")
    return rows


if __name__ == "__main__":
    main(*sys.argv[1:3])
