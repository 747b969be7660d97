"""lip() and load_config() against the command line, and the errors: the same numbers, the same
messages."""

import json
import os

import pytest

import lipwalk
from conftest import cli_error, run_cli


@pytest.mark.parametrize("args", [{}, {"vx": 0.3}, {"vy": -0.1, "width": 0.3, "z0": 0.8},
                                  {"step_time": 0.45, "vx": -0.2}])
def test_lip_is_the_cli_output(args):
    flags = []
    for key, value in args.items():
        flags += ["--" + key.replace("_", "-"), repr(value)]
    cli = json.loads(run_cli("lip", *flags).stdout)
    assert lipwalk.lip(**args) == cli  # json floats: exact


def test_lip_error_has_the_cli_message():
    with pytest.raises(lipwalk.ConfigError) as error:
        lipwalk.lip(z0=5.0)
    assert str(error.value) == cli_error("lip", "--z0", "5")


def test_config_error_in_a_file_has_the_cli_message(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("sim:\n  duration_s: 5\ngait:\n  step_time_s: 9\n  stepp: 1\n")
    with pytest.raises(lipwalk.ConfigError) as error:
        lipwalk.load_config(str(bad))
    assert str(error.value) == cli_error("walk", "--config", str(bad), "--out",
                                         str(tmp_path / "out"))
    assert str(bad) in str(error.value) and "gait.step_time_s" in str(error.value)


@pytest.mark.parametrize("assignment", ["gait.step_time_s=5", "gait.bogus=1", "sim.seed=-3",
                                        "command=[{t_s: 1}, {t_s: 0}]"])
def test_override_error_has_the_cli_message(assignment, tmp_path):
    key, value = assignment.split("=", 1)
    with pytest.raises(lipwalk.ConfigError) as error:
        lipwalk.load_config(None, {key: value})
    assert str(error.value) == cli_error("walk", "--set", assignment, "--out",
                                         str(tmp_path / "out"))


def test_error_is_a_value_error():
    assert issubclass(lipwalk.ConfigError, ValueError)


def test_effective_config_is_the_cli_config_yaml(tmp_path, source_dir):
    path = os.path.join(source_dir, "configs", "turn.yaml")
    overrides = {"sim.duration_s": 0.05, "gait.step_time_s": 0.32, "sim.seed": 11}
    run_cli("walk", "--config", path, "--out", str(tmp_path), "--quiet",
            *[a for k, v in overrides.items() for a in ("--set", f"{k}={v}")])
    written = (tmp_path / "config.yaml").read_text()
    # config.yaml: a comment line, then ToYaml's text.
    assert lipwalk.config_yaml(path, overrides) == written.split("\n", 1)[1]
    # The dict holds the same configuration: back through the parser, the same text.
    as_dict = lipwalk.load_config(path, overrides)
    assert lipwalk.config_yaml(as_dict) == written.split("\n", 1)[1]
    assert as_dict["gait"]["step_time_s"] == 0.32 and as_dict["sim"]["seed"] == 11


def test_dict_errors_name_the_key():
    config = lipwalk.load_config()
    config["gait"]["step_time_s"] = 2.0
    with pytest.raises(lipwalk.ConfigError, match=r"gait\.step_time_s: 2(\.0)? is out of range"):
        lipwalk.Simulation(config)
    with pytest.raises(lipwalk.ConfigError, match="bogus"):
        lipwalk.Simulation({"bogus": 1})


def test_bad_inputs_of_a_simulation():
    sim = lipwalk.Simulation(None, {"sim.duration_s": 0.1})
    with pytest.raises(lipwalk.ConfigError, match="vx_mps"):
        sim.set_command(float("nan"), 0.0, 0.0)
    with pytest.raises(lipwalk.ConfigError, match="step"):
        sim.step(-1.0)
    with pytest.raises(lipwalk.ConfigError, match="duration_s"):
        sim.push([0.0, 10.0, 0.0], -0.1)
    sim.step(1.0)
    assert sim.state()["done"]
    sim.finish()
    with pytest.raises(lipwalk.RunError, match="reset"):
        sim.step(0.01)
