"""lipwalk from Python: the LIP numbers, the configuration, walks a tick at a time, and sweeps
of seeded walks on Dask.

    import lipwalk
    cfg = lipwalk.load_config("configs/demo.yaml", overrides={"sim.duration_s": 5})
    sim = lipwalk.Simulation(cfg)
    state = sim.step(1.0)           # one simulated second; the GIL is released meanwhile
    log = sim.log()                 # numpy arrays named like log.csv's columns
    summary = lipwalk.walk(cfg)     # the dict summary.json holds

Everything runs the command line's own code (the compiled `_lipwalk`), so a walk here is the
walk `lipwalk walk` runs for the same configuration and seed. Bad input raises ConfigError
(a ValueError) with the command line's message.
"""

import json
import os

# An installed package (P/lib/python3/dist-packages/lipwalk) finds its data (models, configs) in
# P/share/lipwalk, as the installed binary does; read once, before the first walk.
_installed_data = os.path.normpath(
    os.path.join(os.path.dirname(__file__), "..", "..", "..", "..", "share", "lipwalk"))
if not os.environ.get("LIPWALK_DATA_DIR") and os.path.isdir(os.path.join(_installed_data, "models")):
    os.environ["LIPWALK_DATA_DIR"] = _installed_data

from . import _lipwalk  # noqa: E402
from ._lipwalk import ConfigError, RunError  # noqa: E402,F401
from . import sweeps  # noqa: E402,F401
from .sweeps import sweep, robustness_cases, envelope_cases, envelope_rows, walk_result  # noqa: E402,F401,E501

InputError = ConfigError  # the C++ name of the same error

__all__ = ["lip", "load_config", "Simulation", "walk", "sweep", "robustness_cases",
           "envelope_cases", "envelope_rows", "walk_result", "log_columns", "ConfigError", "RunError"]


def _assignment(key, value):
    """`key=value` as the CLI's --set takes it: a str is YAML text as typed, anything else JSON."""
    if isinstance(value, str):
        return f"{key}={value}"
    return f"{key}={json.dumps(value)}"


def _overrides(overrides):
    if overrides is None:
        return []
    if isinstance(overrides, dict):
        return [_assignment(k, v) for k, v in overrides.items()]
    return [str(o) for o in overrides]  # "key=value" strings, as on the command line


def _resolve(config=None, overrides=None):
    """A _lipwalk.Config from None (the demo profile), a YAML path, a dict (as load_config
    returns; missing keys take their defaults, as in a file) or a Config."""
    extra = _overrides(overrides)
    if isinstance(config, _lipwalk.Config):
        if not extra:
            return config
        config = config.to_dict()
    if config is None or isinstance(config, (str, os.PathLike)):
        path = "" if config is None else os.fspath(config)
        return _lipwalk.resolve_config(path, False, [], extra, "")
    if isinstance(config, dict):
        # JSON is YAML: every value goes through the configuration's parser and its checks.
        top = [f"{k}={json.dumps(v)}" for k, v in config.items()]
        return _lipwalk.resolve_config("", True, top, extra, "config")
    raise TypeError(f"config: expected None, a path, a dict or a Config, got {type(config).__name__}")


def load_config(path=None, overrides=None):
    """The effective configuration as a dict: the file (None: the demo profile), then each
    override ({"gait.step_time_s": 0.32} or ["gait.step_time_s=0.32"], like --set)."""
    return _resolve(path, overrides).to_dict()


def config_yaml(config=None, overrides=None):
    """The effective configuration as the YAML text `lipwalk walk` writes to config.yaml."""
    return _resolve(config, overrides).to_yaml()


def lip(z0=None, step_time=None, vx=None, vy=None, width=None):
    """The dict `lipwalk lip` prints (same defaults, same range checks and messages)."""
    d = _lipwalk.LIP_DEFAULTS
    pick = lambda value, key: d[key] if value is None else float(value)  # noqa: E731
    return _lipwalk.lip(pick(z0, "z0"), pick(step_time, "step_time"), pick(vx, "vx"),
                        pick(vy, "vy"), pick(width, "width"))


class Simulation(_lipwalk.Simulation):
    """One walk in MuJoCo under the walking controller, a tick at a time.

    reset(seed=None): start over (seed: sim.seed, the sensor noise and terrain); set_command(vx,
    vy=0, yaw_rate=0): the command from now on (replaces the schedule); push(force_N, duration_s):
    a force on the torso (world frame, N) from now; step(seconds): walk that long (or until the
    walk ends: its sim.duration_s, a fall) and return the state; log(): the log's columns as
    numpy arrays; finish(): the summary dict (then reset() to walk again).
    """

    def __init__(self, config=None, overrides=None):
        super().__init__(_resolve(config, overrides))


def walk(config=None, out_dir=None, overrides=None):
    """A whole walk, as `lipwalk walk` runs it; returns summary.json's dict. With out_dir, writes
    log.csv, summary.json and config.yaml there."""
    return _lipwalk.walk(_resolve(config, overrides), "" if out_dir is None else os.fspath(out_dir))


def log_columns():
    """The names of log.csv's columns, in order."""
    return list(_lipwalk.log_columns())
