"""Shared fixtures of the Python tests: the source tree, the rcmsim binary, CLI runs."""
import json
import os
import subprocess

import pytest

SRC = os.environ.get("RCMSIM_SOURCE_DIR",
                     os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
BIN = os.environ.get("RCMSIM_BIN", os.path.join(SRC, "build", "rcmsim"))
SCENARIOS = os.path.join(SRC, "scenarios")
SHIPPED = sorted(f[:-5] for f in os.listdir(SCENARIOS) if f.endswith(".yaml"))
# what differs between two runs of the same binary: the wall clock
WALL_KEYS = {"wall_time_s", "realtime_factor", "plant_wall_time_s", "controller_wall_time_s"}


def scenario_path(name):
    return os.path.join(SCENARIOS, name + ".yaml")


def without_wall(metrics):
    return {k: v for k, v in metrics.items() if k not in WALL_KEYS}


def cli(*args, cwd=None):
    """Runs the rcmsim binary; returns (exit code, stdout, stderr)."""
    p = subprocess.run([BIN, *args], capture_output=True, text=True, cwd=cwd, timeout=600)
    return p.returncode, p.stdout, p.stderr


def cli_run(name, out, *extra):
    code, _, err = cli("run", scenario_path(name), "--out", str(out), "--quiet", "--no-plots",
                       "--no-video", *extra)
    with open(os.path.join(out, "metrics.json")) as f:
        return code, json.load(f)


@pytest.fixture
def default_path():
    return scenario_path("default")
