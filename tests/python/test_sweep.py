"""lipwalk.sweep: the same results on a 2-worker local Dask cluster as one after the other in
this process, in the order of the cases, and equal to the same walks run alone."""

import json
import os

import pytest

import lipwalk
from lipwalk.sweeps import walk_result
from conftest import SOURCE_DIR, read_json, run_cli

distributed = pytest.importorskip("distributed")


def short_cases():
    """Seeded walks that differ: sensor noise and a push, three seeds and two push sizes."""
    cases = []
    for seed in (1, 2, 3):
        for force in (20.0, 60.0):
            config = lipwalk.load_config(None, {
                "sim.duration_s": 4.0, "sim.seed": seed,
                "command": "[{t_s: 0}, {t_s: 3, vx_mps: 0.2}]",
                "world.sensors": "{encoder_noise_rad: 2e-4, imu_tilt_noise_rad: 2e-3}",
                "disturbances": f"[{{t_s: 3.5, force_N: [0, {force}, 0], duration_s: 0.1}}]"})
            cases.append({"name": f"seed {seed} push {force}", "info": {"seed": seed},
                          "config": config})
    return cases


@pytest.fixture(scope="module")
def serial():
    return lipwalk.sweep(short_cases(), client="serial")


def test_two_local_workers_equal_serial(serial):
    parallel = lipwalk.sweep(short_cases(), n_workers=2)
    assert [r["name"] for r in parallel] == [c["name"] for c in short_cases()]
    assert [walk_result(r["summary"]) for r in parallel] == \
        [walk_result(r["summary"]) for r in serial]
    # The cases differ, so equal lists are not equal by accident.
    distinct = {json.dumps(walk_result(r["summary"]), sort_keys=True) for r in serial}
    assert len(distinct) == len(serial)


def test_a_client_runs_the_same_code(serial):
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        results = lipwalk.sweep(short_cases()[:2], client=client)
    assert [walk_result(r["summary"]) for r in results] == \
        [walk_result(r["summary"]) for r in serial[:2]]


def test_a_sweep_result_is_the_walk_alone(serial):
    case = short_cases()[3]
    assert walk_result(lipwalk.walk(case["config"])) == walk_result(serial[3]["summary"])


def test_experiment_cases_are_the_cli_experiments():
    robustness = lipwalk.robustness_cases(quick=True)
    pushes = [c for c in robustness if c["info"]["kind"] == "push"]
    # --quick: 1 trial at 5 and 30 N*s in each of +x, -x, +y; push times in the two-step window.
    assert [(c["info"]["direction"], c["info"]["impulse_Ns"]) for c in pushes] == \
        [(d, i) for d in ("+x", "-x", "+y") for i in (5.0, 30.0)]
    for c in pushes:
        (push,) = c["config"]["disturbances"]
        assert push["t_s"] == c["info"]["push_time_s"]
        assert 6.0 <= push["t_s"] < 6.6
    cases = [c for c in robustness if c["info"]["kind"] == "case"]
    assert cases and len(cases) % 2 == 0
    assert {c["config"]["footstep"]["frontal"]["adapt"] for c in cases} == {True, False}
    envelope = lipwalk.envelope_cases(quick=True)
    assert len({c["info"]["direction"] for c in envelope}) == len(envelope) == 8
    # The same seed draws the same push times; another seed others.
    again = lipwalk.robustness_cases(quick=True)
    other = lipwalk.robustness_cases(quick=True, overrides={"sim.seed": 2})
    times = [c["info"]["push_time_s"] for c in pushes]
    assert [c["info"]["push_time_s"] for c in again[:len(pushes)]] == times
    assert [c["info"]["push_time_s"] for c in other[:len(pushes)]] != times


def test_envelope_experiment_through_a_sweep_is_the_cli_experiment(tmp_path):
    """`lipwalk experiment envelope --quick` (2 threads) and its cases on 2 Dask workers: the
    same runs, the same outcomes and the same measured velocities, to the bit."""
    run_cli("experiment", "envelope", "--quick", "--out", str(tmp_path), "--quiet")
    cli_runs = read_json(tmp_path / "experiment.json")["runs"]
    results = lipwalk.sweep(lipwalk.envelope_cases(quick=True), n_workers=2)
    rows = lipwalk.envelope_rows(results)
    keys = list(rows[0])
    assert [{k: r[k] for k in keys} for r in cli_runs] == rows


def test_envelope_results_count_a_level_walked_only_when_every_trial_walked():
    """scripts/experiment_results.py on a made-up sweep of two levels, three trials each: the
    level where one trial fell is the first fall, not the largest walked, and the steady error
    is the mean of the trials that walked."""
    import importlib.util
    spec = importlib.util.spec_from_file_location(
        "experiment_results", os.path.join(SOURCE_DIR, "scripts", "experiment_results.py"))
    results_module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(results_module)

    def run(level, trial, fell, mean_vx):
        return {"direction": "forward", "level": level, "trial": trial,
                "command_start_s": 3.0 + 0.1 * trial, "cmd_vx_mps": level, "cmd_vy_mps": 0.0,
                "cmd_yaw_rate_radps": 0.0, "fell": fell, "fall_time_s": 9.5 if fell else None,
                "mean_vx_mps": None if fell else mean_vx, "mean_vy_mps": None if fell else 0.0,
                "mean_yaw_rate_radps": None if fell else 0.0}

    manifest = {"quick": False, "hold_s": 20.0, "trials_per_level": 3,
                "acceleration_limit_mps2": 0.5, "yaw_acceleration_limit_radps2": 1.0,
                "directions": [{"name": "forward", "label": "vx > 0"}],
                "runs": [run(0.3, 2, True, None), run(0.2, 0, False, 0.21),
                         run(0.2, 1, False, 0.23), run(0.3, 0, False, 0.31),
                         run(0.2, 2, False, 0.22), run(0.3, 1, False, 0.33)]}
    forward = results_module.results_envelope(manifest)["directions"]["forward"]
    assert forward["largest_walked"]["level"] == 0.2
    assert abs(forward["largest_walked"]["steady_error"] - 0.02) < 1e-12
    assert forward["first_fall"] == {
        "level": 0.3, "command": {"vx_mps": 0.3, "vy_mps": 0.0, "yaw_rate_radps": 0.0},
        "walked": 2, "trials": 3, "fall_times_s": [9.5]}
    (_, partial) = forward["levels"]
    assert abs(partial["mean"]["vx_mps"] - 0.32) < 1e-12
    assert partial["command_starts_s"] == [3.0, 3.1, 3.2]
