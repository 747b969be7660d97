"""Sweeps of independent seeded walks on Dask (python3-distributed).

Each case is a configuration (a dict as load_config returns, or a path) or a dict {"name", "info",
"config"} (as robustness_cases / envelope_cases return). A walk depends only on its
configuration (its seeds are in it), so the results are the same on 1 worker or 100, in any
order; they come back in the order of the cases.

    results = lipwalk.sweep(cases)                    # a local cluster on this machine's cores
    client = distributed.Client("tcp://host:8786")    # or: a cluster (dask-scheduler/-worker)
    results = lipwalk.sweep(cases, client=client)
    results = lipwalk.sweep(cases, client="serial")   # in this process, no Dask
"""

import os

from . import _lipwalk

# Keys of a summary that measure the machine, not the walk (they differ between any two runs).
SUMMARY_TIMING_KEYS = ("wall_time_s", "realtime_factor", "controller_share", "physics_share")
SAFETY_TIMING_KEYS = ("tick_overruns", "max_tick_ms")


def _case_config(case):
    if isinstance(case, dict) and "config" in case and set(case) <= {"name", "info", "config"}:
        return case["config"]
    return case


def run_case(case):
    """One case's walk (what each Dask task runs): {"name", "info", "summary"}."""
    from . import walk  # here, so that a worker process imports the package itself
    summary = walk(_case_config(case))
    name = case.get("name") if isinstance(case, dict) and "config" in case else None
    info = case.get("info") if isinstance(case, dict) and "config" in case else None
    return {"name": name, "info": info, "summary": summary}


def walk_result(summary):
    """A summary without its timing (wall clock, shares, overruns): what a walk did, equal for
    equal walks on any machine."""
    out = {k: v for k, v in summary.items() if k not in SUMMARY_TIMING_KEYS}
    if "safety" in out:
        out["safety"] = {k: v for k, v in out["safety"].items() if k not in SAFETY_TIMING_KEYS}
    return out


def sweep(cases, client=None, n_workers=None):
    """Runs every case's walk; returns [{"name", "info", "summary"}] in the order of the cases.

    client: None -> a LocalCluster of n_workers processes (default: this machine's cores), one
    thread each (a walk is single-threaded), closed at the end; a distributed.Client -> its
    cluster; "serial" -> one after the other in this process.
    """
    cases = list(cases)
    if client == "serial":
        return [run_case(c) for c in cases]
    own = None
    if client is None:
        import distributed
        workers = n_workers or os.cpu_count() or 1
        # The worker processes import this package from where this process found it (it may be
        # on sys.path only, not on PYTHONPATH).
        here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
        path = os.pathsep.join(p for p in (here, os.environ.get("PYTHONPATH")) if p)
        cluster = distributed.LocalCluster(n_workers=workers, threads_per_worker=1,
                                           processes=True, dashboard_address=None,
                                           env={"PYTHONPATH": path})
        own = (cluster, distributed.Client(cluster))
        client = own[1]
    try:
        # pure=False: each case is its own task even when two cases are equal.
        futures = client.map(run_case, cases, pure=False)
        return client.gather(futures)
    finally:
        if own is not None:
            own[1].close()
            own[0].close()


def robustness_cases(quick=False, overrides=None):
    """The walks of `lipwalk experiment robustness` (push trials, then mismatch / terrain cases
    with the frontal regulator on and off), built by the same code; quick: its --quick."""
    from . import _overrides
    return list(_lipwalk.robustness_cases(_overrides(overrides), bool(quick)))


def envelope_cases(quick=False, overrides=None, trials=None):
    """The walks of `lipwalk experiment envelope` (per direction, level and trial), built by the
    same code; quick: its --quick; trials: its --trials (None: its default)."""
    from . import _overrides
    trials = _lipwalk.ENVELOPE_TRIALS if trials is None else int(trials)
    return list(_lipwalk.envelope_cases(_overrides(overrides), bool(quick), trials))


def envelope_rows(results):
    """The rows of `lipwalk experiment envelope`'s experiment.json "runs" from a sweep of
    envelope_cases(): per run its command, whether it fell, and the last segment's means (None
    when the walk ended before that segment's window did)."""
    rows = []
    for result in results:
        info, summary = result["info"], result["summary"]
        segment = summary["segments"][-1]
        rows.append({
            "direction": info["direction"], "level": info["level"], "trial": info["trial"],
            "command_start_s": info["command_start_s"],
            "cmd_vx_mps": info["cmd_vx_mps"], "cmd_vy_mps": info["cmd_vy_mps"],
            "cmd_yaw_rate_radps": info["cmd_yaw_rate_radps"],
            "duration_s": info["duration_s"], "fell": summary["fell"],
            "fall_time_s": summary["fall_time_s"],
            "window_s": [segment["window_start_s"], segment["t_end_s"]],
            "mean_vx_mps": segment["mean_vx_mps"], "mean_vy_mps": segment["mean_vy_mps"],
            "mean_yaw_rate_radps": segment["mean_yaw_rate_radps"], "steps": summary["steps"]})
    return rows
