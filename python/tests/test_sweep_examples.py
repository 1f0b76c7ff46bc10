"""rcmsim.sweep and rcmsim.compare give the command line's rows; every example runs."""
import os
import subprocess
import sys

import numpy as np
import pytest

import rcmsim
from conftest import SRC, cli, scenario_path

EXAMPLES = os.path.join(SRC, "examples", "python")


def read(path):
    with open(path) as f:
        return f.read()


def test_sweep_gives_the_rows_of_rcmsim_sweep(tmp_path):
    s = rcmsim.load_scenario(scenario_path("default"), {"duration": 12})
    rows = rcmsim.sweep(s, {"control.lambda": [10, 20], "control.beta": [-5.0]}, jobs=2,
                        out=tmp_path / "py")
    cli("sweep", scenario_path("default"), "--param", "control.lambda=10,20",
        "--param", "control.beta=-5.0", "--set", "duration=12", "--out", str(tmp_path / "cli"),
        "--quiet", "--no-plots", "--jobs", "1")
    assert read(tmp_path / "py" / "sweep.csv") == read(tmp_path / "cli" / "sweep.csv")
    assert list(rows["control.lambda"]) == [10.0, 20.0]
    assert rows["rcm_error_max_m"].dtype == np.float64
    assert set(rows["status"]) <= {0.0, 4.0}


def test_compare_gives_the_rows_of_rcmsim_compare(tmp_path):
    s = rcmsim.load_scenario(scenario_path("default"))
    rows = rcmsim.compare(s, methods=["task_priority", "weighted"], max_time=5, out=tmp_path / "py")
    cli("compare", scenario_path("default"), "--methods", "task_priority,weighted",
        "--max-time", "5.0", "--out", str(tmp_path / "cli"), "--quiet", "--no-plots")
    strip = lambda text: [ln.rsplit(",", 2)[0] for ln in text.splitlines()]  # wall-time columns
    assert strip(read(tmp_path / "py" / "compare.csv")) == strip(read(tmp_path / "cli" / "compare.csv"))
    assert list(rows["method"]) == ["task_priority", "weighted"]


def test_a_misspelled_sweep_axis_raises_scenario_error_before_anything_runs(tmp_path):
    with pytest.raises(rcmsim.ScenarioError, match="sweep axis control.lamda"):
        rcmsim.sweep(scenario_path("default"), {"control.lamda": [1, 2]}, out=tmp_path / "x")
    assert not (tmp_path / "x" / "sweep.csv").exists()


def run_example(name, *args, cwd):
    env = dict(os.environ, MPLBACKEND="Agg")
    p = subprocess.run([sys.executable, os.path.join(EXAMPLES, name), *args], cwd=cwd,
                       capture_output=True, text=True, env=env, timeout=600)
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_the_examples_run(tmp_path):
    out = run_example("dls_rcm_controller.py", scenario_path("default"), cwd=tmp_path)
    assert "admissible True" in out
    out = run_example("run_and_plot.py", scenario_path("default"), str(tmp_path / "e.png"),
                      cwd=tmp_path)
    assert (tmp_path / "e.png").stat().st_size > 10000
    out = run_example("sweep_heatmap.py", scenario_path("default"), str(tmp_path / "s.png"),
                      cwd=tmp_path)
    assert "9 points" in out and (tmp_path / "s.png").stat().st_size > 5000
