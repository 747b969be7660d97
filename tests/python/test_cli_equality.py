"""A Simulation (and walk()) is the CLI's walk, bit for bit: the same configuration and seed give
the log.csv `lipwalk walk` writes, cell for cell at log.csv's precision (6 significant digits,
C++'s default notation = printf's %g), and the same summary.json but for its timing."""

import os

import numpy as np
import pytest

import lipwalk
from lipwalk.sweeps import walk_result
from conftest import read_csv, read_json, run_cli

# 4 s of the demo profile with sensor noise (so that sim.seed matters), a push and a command
# change; short enough for the suite, long enough to take steps (the first at ~3 s).
OVERRIDES = {
    "sim.duration_s": 4.5,
    "sim.seed": 5,
    "world.sensors": "{encoder_noise_rad: 2e-4, joint_velocity_noise_radps: 1e-2, "
                     "imu_tilt_noise_rad: 2e-3, gyro_noise_radps: 1e-2}",
    "disturbances": "[{t_s: 3.7, force_N: [0, 40, 0], duration_s: 0.1}]",
    "command": "[{t_s: 0}, {t_s: 3.0, vx_mps: 0.2}]",
}


def cli_walk(out_dir, overrides):
    args = ["walk", "--out", str(out_dir), "--quiet"]
    for key, value in overrides.items():
        args += ["--set", f"{key}={value}"]
    run_cli(*args)
    return read_csv(out_dir / "log.csv"), read_json(out_dir / "summary.json")


def cell(kind, value):
    if kind == "U":
        return str(value)
    if kind in "iu":
        return str(int(value))
    return "%.6g" % value


def assert_log_is_csv(log, header, rows):
    assert list(log) == header
    assert all(len(log[name]) == len(rows) for name in header)
    for c, name in enumerate(header):
        column = log[name]
        got = [cell(column.dtype.kind, v) for v in column]
        want = [row[c] for row in rows]
        if got != want:
            bad = next(r for r in range(len(rows)) if got[r] != want[r])
            pytest.fail(f"column {name}, row {bad}: binding {got[bad]}, log.csv {want[bad]}")


@pytest.fixture(scope="module")
def cli_run(tmp_path_factory):
    return cli_walk(tmp_path_factory.mktemp("cli"), OVERRIDES)


def test_simulation_log_is_the_cli_log(cli_run):
    (header, rows), summary = cli_run
    sim = lipwalk.Simulation(None, OVERRIDES)
    # Steps of uneven lengths: where the calls fall does not change the walk.
    lengths = [0.001, 0.37, 1.0, 0.129, 2.5, 1.0]
    for seconds in lengths:
        state = sim.step(seconds)
    assert state["done"] and not state["fell"]
    assert len(rows) > 400 and state["steps"] > 0
    assert_log_is_csv(sim.log(), header, rows)
    assert walk_result(sim.finish()) == walk_result(summary)


def test_walk_writes_the_cli_files(cli_run, tmp_path):
    (header, rows), summary = cli_run
    got = lipwalk.walk(None, out_dir=tmp_path, overrides=OVERRIDES)
    assert walk_result(got) == walk_result(summary)
    assert walk_result(read_json(tmp_path / "summary.json")) == walk_result(summary)
    assert read_csv(tmp_path / "log.csv") == (header, rows)
    assert (tmp_path / "config.yaml").is_file()


def test_set_command_and_push_are_a_schedule(tmp_path):
    """A command and a push given from Python at time t walk as a configuration whose schedule
    has them at t (the same t, to the bit: the simulator's clock)."""
    base = {"sim.duration_s": 4.2, "command": "[{t_s: 0}]"}
    sim = lipwalk.Simulation(None, base)
    t_command = sim.step(3.0)["time_s"]
    sim.set_command(0.25, 0.05, 0.1)
    t_push = sim.step(0.5)["time_s"]
    sim.push([0.0, -30.0, 5.0], 0.08)
    sim.step(10.0)
    scheduled = dict(base)
    scheduled["command"] = (f"[{{t_s: 0}}, {{t_s: {t_command!r}, vx_mps: 0.25, vy_mps: 0.05, "
                            f"yaw_rate_radps: 0.1}}]")
    scheduled["disturbances"] = f"[{{t_s: {t_push!r}, force_N: [0, -30, 5], duration_s: 0.08}}]"
    (header, rows), summary = cli_walk(tmp_path, scheduled)
    log = sim.log()
    assert np.any(log["cmd_vx"] == 0.25) and np.any(log["push_fy"] == -30.0)
    assert_log_is_csv(log, header, rows)


def test_reset_repeats_a_seed_and_a_new_seed_changes_the_walk():
    sim = lipwalk.Simulation(None, {**OVERRIDES, "sim.duration_s": 1.0})
    sim.step(1.0)
    first = sim.log()
    sim.reset(seed=5)
    sim.step(1.0)
    again = sim.log()
    sim.reset(seed=6)
    sim.step(1.0)
    other = sim.log()
    assert all(np.array_equal(first[k], again[k]) for k in first)
    assert not np.array_equal(first["q_left_knee"], other["q_left_knee"])  # the noise is seeded
    assert sim.config()["sim"]["seed"] == 6


def test_state_is_the_last_log_row():
    sim = lipwalk.Simulation(None, {"sim.duration_s": 2.0, "sim.log_rate_hz": 1000})
    state = sim.step(1.234)
    log = sim.log()
    for name in ("t", "base_x", "com_z", "lip_y_v", "phi_y", "steps", "stance"):
        assert state[name] == log[name][-1], name
    assert state["ticks"] == len(log["t"]) == 1234
    assert state["base_position_W"][0] == state["base_x"]


def test_step_releases_the_gil():
    """While one thread is inside step(), another runs Python: it gets CPU time through the step.
    Were the GIL held, it would sleep waiting for it (waking only every switch interval, 5 ms,
    for microseconds)."""
    import threading
    import time

    sim = lipwalk.Simulation(None, {"sim.duration_s": 6.0})
    started = threading.Event()
    span = {}

    def walk():
        started.set()
        t0 = time.perf_counter()
        sim.step(5.0)
        span["s"] = time.perf_counter() - t0

    walker = threading.Thread(target=walk)
    walker.start()
    started.wait()
    cpu0 = time.thread_time()  # this thread's CPU time
    count = 0
    while walker.is_alive():
        count += 1
    cpu_s = time.thread_time() - cpu0
    walker.join()
    assert span["s"] > 0.1
    # 5 % of the step's wall time: a spinning thread on a loaded 2-core machine gets more than
    # that; one waiting for the GIL gets almost none.
    assert cpu_s > 0.05 * span["s"], (cpu_s, span, count)
