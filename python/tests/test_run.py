"""rcmsim.run: the command line's run, to the bit, as a dict and numpy columns."""
import csv
import math
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

import rcmsim
from conftest import SHIPPED, SRC, cli_run, scenario_path, without_wall


@pytest.mark.parametrize("name", SHIPPED)
def test_metrics_equal_the_command_lines_to_the_bit(name, tmp_path):
    code, cli_metrics = cli_run(name, tmp_path)
    r = rcmsim.run(rcmsim.load_scenario(scenario_path(name)))
    assert without_wall(r.metrics) == without_wall(cli_metrics)
    assert r.exit_code == code
    assert r.completed == cli_metrics["completed"]
    assert r.abort_reason == cli_metrics["abort_reason"]
    assert r.out is None


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return header, [[float(c) if c != "" else math.nan for c in row] for row in body]


@pytest.mark.parametrize("name", ["default", "breathing"])
def test_the_timeseries_is_the_csv(name, tmp_path):
    cli_run(name, tmp_path)
    header, body = read_csv(os.path.join(tmp_path, "timeseries.csv"))
    r = rcmsim.run(scenario_path(name))
    assert list(r.timeseries) == header
    for j, column in enumerate(header):
        a = r.timeseries[column]
        assert a.dtype == np.float64 and a.flags.c_contiguous
        b = np.array([row[j] for row in body])
        assert np.array_equal(a, b, equal_nan=True), column


def test_out_writes_the_command_lines_folder(tmp_path):
    cli_dir, py_dir = tmp_path / "cli", tmp_path / "py"
    cli_run("default", cli_dir, "--max-time", "12")
    r = rcmsim.run(scenario_path("default"), out=py_dir, max_time=12)
    assert sorted(os.listdir(py_dir)) == sorted(os.listdir(cli_dir))
    with open(cli_dir / "timeseries.csv") as a, open(py_dir / "timeseries.csv") as b:
        assert a.read() == b.read()
    assert r.out == str(py_dir)
    with pytest.raises(ValueError):
        rcmsim.run(scenario_path("default"), video=True)
    with pytest.raises(ValueError):
        rcmsim.run(scenario_path("default"), max_time=-1)


def test_out_has_the_command_lines_csv_budget(tmp_path):
    # docs/hardening.md: run(out=) checks the CSV budget before the run, as `rcmsim run` does;
    # default.yaml's CSV is about 15 MB
    with pytest.raises(rcmsim.ScenarioError) as e:
        rcmsim.run(scenario_path("default"), out=tmp_path / "small", max_csv_bytes=1e6)
    assert "output.log_every" in str(e.value) and "over the budget of 0.001 GB" in str(e.value)
    assert not (tmp_path / "small").exists()
    # without out= nothing is written, so there is no CSV to budget
    r = rcmsim.run(scenario_path("default"), max_time=0.01, max_csv_bytes=1e6)
    assert r.exit_code in (0, 4)


def test_an_abort_is_a_result_and_raise_on_abort_raises(tmp_path):
    s = rcmsim.load_scenario(scenario_path("default"), {"watchdog.rcm_error_limit": 1e-7})
    r = rcmsim.run(s)
    assert not r.completed and r.exit_code == 3
    assert "watchdog" in r.abort_reason or "RCM" in r.abort_reason
    with pytest.raises(rcmsim.RunAborted) as e:
        rcmsim.run(s, raise_on_abort=True)
    assert e.value.result.abort_reason == r.abort_reason
    assert e.value.exit_code == 3 and not e.value.result.completed


def test_ctrl_c_ends_the_run_cleanly_and_raises_keyboard_interrupt(tmp_path):
    # a long run in a child python, interrupted once it is under way
    script = (
        "import rcmsim, sys\n"
        "s = rcmsim.load_scenario(sys.argv[1], {'duration': 50000, 'path.points': "
        "[[0,0,0],[0,0,-0.01],[0.001,0,-0.01]], 'control.v_tissue': 1e-7,"
        " 'output.log_every': 1000})\n"
        "print('started', flush=True)\n"
        "try:\n"
        "    rcmsim.run(s, out=sys.argv[2])\n"
        "except KeyboardInterrupt as e:\n"
        "    r = e.result\n"
        "    print('interrupted', r.exit_code, r.abort_reason, r.metrics['completed'], flush=True)\n"
    )
    env = dict(os.environ)
    p = subprocess.Popen([sys.executable, "-c", script, scenario_path("default"),
                          str(tmp_path / "out")], stdout=subprocess.PIPE, text=True, env=env)
    assert p.stdout.readline().strip() == "started"
    time.sleep(1.5)
    p.send_signal(signal.SIGINT)
    out, _ = p.communicate(timeout=60)
    assert p.returncode == 0
    assert out.strip() == "interrupted 130 interrupted False"
    # the folder holds the run up to then, as the command line leaves it
    assert (tmp_path / "out" / "metrics.json").exists()
    assert (tmp_path / "out" / "timeseries.csv").exists()
