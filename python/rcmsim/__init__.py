"""rcmsim: a simulation testbed for remote-centre-of-motion (RCM) control, from Python.

The C++ library does the work; this package is its bindings and a thin layer of Python
(docs/python.md)::

    import rcmsim
    s = rcmsim.load_scenario("scenarios/default.yaml", params={"control.beta": -5})
    r = rcmsim.run(s)                      # a Result: metrics dict, timeseries numpy columns
    print(r.metrics["insertion"]["rcm_error_m"]["max"], r.timeseries["rcm_error_m"].max())

Units are SI everywhere (m, rad, s, N), as in the scenario files and the CSV columns.
"""

import csv as _csv
import json as _json
import math as _math
import os as _os
import tempfile as _tempfile
import threading as _threading

import numpy as _np

from . import _rcmsim
from .errors import RcmsimError, RunAborted, ScenarioError

__version__ = _rcmsim.__version__

Scenario = _rcmsim.Scenario
Observation = _rcmsim.Observation
Truth = _rcmsim.Truth

__all__ = [
    "__version__", "Scenario", "Observation", "Truth", "Result", "Simulation",
    "BuiltinController", "ScenarioError", "RunAborted", "RcmsimError", "load_scenario", "run",
    "sweep", "compare", "model_dir",
]


def model_dir():
    """The folder of the shipped models: $RCMSIM_MODEL_DIR, else the installed
    <prefix>/share/rcmsim/models of this package's prefix, else the source tree's."""
    env = _os.environ.get("RCMSIM_MODEL_DIR")
    if env:
        return env
    here = _os.path.dirname(_os.path.abspath(__file__))
    # <prefix>/lib/python3.X/dist-packages/rcmsim -> <prefix>/share/rcmsim/models
    installed = _os.path.normpath(_os.path.join(here, "..", "..", "..", "..", "share", "rcmsim",
                                                "models"))
    source = getattr(_rcmsim, "_source_model_dir", "")
    for d in (installed, source):
        if d and _os.path.isfile(_os.path.join(d, "arm.urdf")):
            return d
    return ""


def _yaml_value(value):
    """A Python value as the YAML text of a --param value."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if value is None:
        return "null"
    if isinstance(value, (int, _np.integer)):
        return str(int(value))
    if isinstance(value, (float, _np.floating)):
        v = float(value)
        if not _math.isfinite(v):
            return ".nan" if v != v else (".inf" if v > 0 else "-.inf")
        return repr(v)
    if isinstance(value, (list, tuple, _np.ndarray)):
        return "[" + ", ".join(_yaml_value(v) for v in list(value)) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k}: {_yaml_value(v)}" for k, v in value.items()) + "}"
    return str(value)


def _params(params):
    if params is None:
        return []
    if not isinstance(params, dict):
        raise TypeError("params must be a dict of key -> value, e.g. {'control.beta': -5}")
    return [(str(k), _yaml_value(v)) for k, v in params.items()]


def load_scenario(path, params=None):
    """Loads a scenario file with the command line's strict validation; `params` are its
    --param overrides ({"control.beta": -5}). Raises ScenarioError (file, key, line)."""
    return _rcmsim._load_scenario(_os.fspath(path), _params(params))


def _with_params(self, params):
    """A new scenario: this one with more overrides on top (the same checks as load_scenario)."""
    return _rcmsim._with_params(self, _params(params))


Scenario.with_params = _with_params


class Result:
    """One run: `metrics` (metrics.json as a dict, null as None), `timeseries` (column name ->
    float64 array, timeseries.csv's columns; empty fields are NaN), `completed`, `abort_reason`,
    `exit_code` (as `rcmsim run` exits: 0, 3, 4, or 130/143 when interrupted), `interrupted`,
    `out` (the run folder, or None)."""

    def __init__(self, raw, out):
        self.metrics = _json.loads(raw["metrics_json"])
        rows = raw["rows"]
        self.timeseries = {name: _np.ascontiguousarray(rows[:, j])
                           for j, name in enumerate(raw["columns"])}
        self.exit_code = int(raw["exit_code"])
        self.interrupted = bool(raw["interrupted"])
        self.summary = raw["summary"]
        self.out = out

    @property
    def completed(self):
        return bool(self.metrics["completed"])

    @property
    def abort_reason(self):
        return self.metrics["abort_reason"]

    def __repr__(self):
        return (f"<rcmsim.Result {self.metrics['scenario']!r} exit {self.exit_code}, "
                f"{len(self.timeseries.get('t_s', []))} rows>")


def _in_main_thread():
    return _threading.current_thread() is _threading.main_thread()


def run(scenario, out=None, video=False, plots=False, max_time=None, controller=None,
        progress=False, raise_on_abort=False, max_csv_bytes=2e9):
    """Runs `scenario` (a Scenario, or a path) to its end and returns a Result.

    out: a run folder to write as `rcmsim run --out` does (None: nothing is written); video and
    plots need it. controller: an object with reset(info) and step(obs) -> qd_cmd (rad/s, one
    per joint), called every control period instead of the scenario's control.method; its
    commands pass the same command limits, watchdog and metrics. Ctrl-C ends the run cleanly and
    raises KeyboardInterrupt, the partial result in its `result` attribute. raise_on_abort:
    raise RunAborted (with the result) when the run did not complete. max_csv_bytes: the
    budget of out's timeseries.csv (as rcmsim run --max-csv-bytes; refused before the run).
    """
    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario)
    if max_time is not None:
        max_time = float(max_time)
    raw = _rcmsim._run(scenario, "" if out is None else _os.fspath(out), bool(video), bool(plots),
                       max_time, controller, model_dir(), _in_main_thread(), bool(progress),
                       float(max_csv_bytes))
    result = Result(raw, None if out is None else _os.fspath(out))
    if result.interrupted:
        exc = KeyboardInterrupt()
        exc.result = result
        raise exc
    if raise_on_abort and not result.completed:
        raise RunAborted("run aborted: " + str(result.abort_reason), result)
    return result


class Simulation:
    """One scenario stepped from Python, one control period a step.

    reset(seed=None) -> Observation starts an episode; step(qd_cmd) -> Observation applies a
    command (rad/s, one per joint) through the scenario's command limits, or step() lets the
    scenario's own controller command (one or the other in an episode); `done`, `time`,
    `result()` (the metrics dict), `arm` and `info` (what a controller's reset gets).
    """

    def __init__(self, scenario):
        if not isinstance(scenario, Scenario):
            scenario = load_scenario(scenario)
        self.scenario = scenario
        self._sim = _rcmsim._Simulation(scenario, model_dir())
        self.info = self._sim.info()
        self.arm = {k: self.info[k] for k in
                    ("dof", "joint_names", "q_min", "q_max", "qd_max", "qdd_max", "qddd_max")}
        self.observation = self._sim.observation

    def reset(self, seed=None):
        if seed is not None:
            seed = int(seed)
        self.observation = self._sim.reset(seed)
        return self.observation

    def step(self, qd_cmd=None):
        self.observation = self._sim.step(qd_cmd)
        return self.observation

    @property
    def done(self):
        return self._sim.done

    @property
    def time(self):
        return self._sim.time

    def result(self):
        """The episode's metrics so far (final once done), as metrics.json has them."""
        return _json.loads(self._sim.metrics_json())

    def exit_code(self):
        return self._sim.exit_code()


class BuiltinController:
    """The scenario's own controller (control.method) as a Python controller: step(obs) gives
    the command the shipped method computes from the observation alone."""

    def __init__(self, simulation):
        self._policy = _rcmsim._BuiltinPolicy(simulation._sim)

    def reset(self, info=None):
        self._policy.reset(info)

    def step(self, obs):
        return self._policy.step(obs)


def _read_table(path):
    """A CSV table as column -> numpy array (float64 where every cell is a number or empty)."""
    with open(path, newline="") as f:
        lines = [ln for ln in f if not ln.startswith("#")]
    reader = _csv.reader(lines)
    header = next(reader)
    rows = list(reader)
    table = {}
    for j, name in enumerate(header):
        cells = [r[j] if j < len(r) else "" for r in rows]
        try:
            table[name] = _np.array([float(c) if c != "" else _np.nan for c in cells],
                                    dtype=_np.float64)
        except ValueError:
            table[name] = _np.array(cells, dtype=object)
    return table


def _command(name, args):
    code, out, err = _rcmsim._command(name, args)
    if code in (130, 143):  # Ctrl-C or SIGTERM: the command ended cleanly, then this
        raise KeyboardInterrupt(err.strip())
    if code in (1, 2):
        message = err.strip().splitlines()[-1] if err.strip() else f"rcmsim {name} failed"
        raise ScenarioError(message.replace("rcmsim: error: ", ""))
    return code, out, err


def _table_command(name, args, jobs, out):
    """Runs `rcmsim NAME ARGS --out DIR` (DIR: `out`, or a temporary folder) and reads its
    NAME.csv."""
    with _tempfile.TemporaryDirectory(prefix=f"rcmsim-{name}-") as tmp:
        folder = tmp if out is None else _os.fspath(out)
        args = args + ["--out", folder, "--quiet", "--no-plots"]
        if jobs:
            args += ["--jobs", str(int(jobs))]
        _command(name, args)
        return _read_table(_os.path.join(folder, name + ".csv"))


def _scenario_args(scenario):
    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario)
    if not _os.path.isfile(scenario.source):
        raise ScenarioError(f"{scenario.source}: sweeps and comparisons need a scenario file")
    args = [scenario.source]
    return scenario, args


def sweep(scenario, axes, jobs=None, out=None):
    """Runs a parameter grid as `rcmsim sweep` does and returns sweep.csv's rows as a dict of
    numpy columns. axes: key -> list of values ({"control.lambda": [5, 10, 20]}); the scenario's
    own params are applied to every point. out: keep the sweep folder there (None: a temporary
    one). Failed points are rows with a non-zero `status`."""
    scenario, args = _scenario_args(scenario)
    if not isinstance(axes, dict) or not axes:
        raise ValueError("axes must be a non-empty dict of key -> list of values")
    for key, values in axes.items():
        values = list(values)
        if not values:
            raise ValueError(f"sweep axis {key}: no values")
        args += ["--param", f"{key}=" + ",".join(_yaml_value(v) for v in values)]
    for key, value in scenario.params:
        args += ["--set", f"{key}={value}"]
    return _table_command("sweep", args, jobs, out)


def compare(scenario, methods=None, jobs=None, out=None, max_time=None):
    """Runs the scenario once per controller method as `rcmsim compare` does and returns
    compare.csv's rows (one per method) as a dict of numpy columns."""
    scenario, args = _scenario_args(scenario)
    for key, value in scenario.params:
        args += ["--param", f"{key}={value}"]
    if methods is not None:
        args += ["--methods", ",".join(methods)]
    if max_time is not None:
        args += ["--max-time", repr(float(max_time))]
    return _table_command("compare", args, jobs, out)
