"""Scenarios from Python: the command line's loader, its errors and overrides."""
import os

import pytest

import rcmsim
from conftest import SRC, scenario_path


def test_version_is_the_projects():
    with open(os.path.join(SRC, "CMakeLists.txt")) as f:
        text = f.read()
    version = text.split("project(rcmsim VERSION ", 1)[1].split()[0]
    assert rcmsim.__version__ == version


def test_load_applies_params_and_with_params_returns_a_new_scenario(default_path):
    s = rcmsim.load_scenario(default_path, params={"control.beta": -5, "output.plots": False})
    d = s.to_dict()
    assert d["control"]["beta"] == -5
    assert d["output"]["plots"] is False
    assert s.params == [("control.beta", "-5"), ("output.plots", "false")]
    t = s.with_params({"control.lambda": 12.5, "trocar.position": [0.55, 0.0, 0.26]})
    assert t.to_dict()["control"]["lambda"] == 12.5
    assert t.to_dict()["trocar"]["position"] == [0.55, 0.0, 0.26]
    assert t.to_dict()["control"]["beta"] == -5  # the earlier params stay
    assert s.to_dict()["control"]["lambda"] != 12.5  # the first one is unchanged
    t.validate()
    assert "control:" in t.to_yaml()


def test_a_bad_value_raises_the_command_lines_message(default_path):
    with pytest.raises(rcmsim.ScenarioError) as e:
        rcmsim.load_scenario(default_path, params={"control.beta": 5})
    assert str(e.value) == (default_path + ": control.beta: 5 must be < 0 1/s (set by --param)")
    assert e.value.key == "control.beta"
    assert e.value.file == default_path
    assert e.value.exit_code == 2
    assert isinstance(e.value, ValueError)


def test_a_file_error_names_its_line(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\npath:\n  points: [[0, 0, 0], [0, 0, -0.01]\n")
    with pytest.raises(rcmsim.ScenarioError) as e:
        rcmsim.load_scenario(bad)
    assert e.value.line is not None and e.value.line >= 3
    with pytest.raises(rcmsim.ScenarioError) as e:
        rcmsim.load_scenario(tmp_path / "missing.yaml")
    assert "cannot read the scenario file" in str(e.value)
    with pytest.raises(rcmsim.ScenarioError) as e:
        rcmsim.load_scenario(scenario_path("default"), params={"control.lamda": 3})
    assert "did you mean" in str(e.value)
    with pytest.raises(TypeError):
        rcmsim.load_scenario(scenario_path("default"), params=[("control.beta", -5)])


def test_every_shipped_scenario_loads_and_round_trips():
    for name in ("default", "ur5e", "csv_path", "helix"):
        s = rcmsim.load_scenario(scenario_path(name))
        d = s.to_dict()
        assert d["name"] == s.name
        assert isinstance(d["control"]["period"], float)
