#!/usr/bin/python3
"""Costs of the Python binding, measured in one process on the same walk:

- a step(0.001) call (one control tick, returning the state dict) versus a tick of the CLI's
  loop (lipwalk.walk runs sim::RunWalk, the loop of `lipwalk walk`), and step(1.0) (1000 ticks
  per call);
- a sweep of seeded walks on a 2-worker local Dask cluster versus serial, in this process.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_bench.py [--seconds 10] [--walks 8]
"""

import argparse
import time

import lipwalk


def per_tick_us(run, ticks):
    start = time.perf_counter()
    run()
    return 1e6 * (time.perf_counter() - start) / ticks


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=10.0, help="simulated seconds per walk")
    parser.add_argument("--walks", type=int, default=8, help="walks in the sweep")
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()

    config = lipwalk.load_config(None, {"sim.duration_s": args.seconds})
    ticks = round(args.seconds / config["control_period_s"])

    def cli_loop():
        lipwalk.walk(config)

    def python_ticks():
        sim = lipwalk.Simulation(config)
        for _ in range(ticks):
            sim.step(0.001)

    def python_seconds():
        sim = lipwalk.Simulation(config)
        while not sim.step(1.0)["done"]:
            pass

    best = {"cli": float("inf"), "step(0.001)": float("inf"), "step(1.0)": float("inf")}
    for _ in range(args.repeats):  # interleaved, the best of each: the machine is shared
        best["cli"] = min(best["cli"], per_tick_us(cli_loop, ticks))
        best["step(0.001)"] = min(best["step(0.001)"], per_tick_us(python_ticks, ticks))
        best["step(1.0)"] = min(best["step(1.0)"], per_tick_us(python_seconds, ticks))
    print(f"walk of {args.seconds:g} s ({ticks} ticks), best of {args.repeats}, us per tick:")
    for name, value in best.items():
        print(f"  {name:12s} {value:8.2f}   x{value / best['cli']:.3f} of the CLI's loop")
    # The call alone: step(0) runs no tick and returns the state dict.
    sim = lipwalk.Simulation(config)
    sim.step(0.5)
    calls = 20000
    call_us = min(per_tick_us(lambda: [sim.step(0.0) for _ in range(calls)], calls)
                  for _ in range(args.repeats))
    print(f"  step(0)      {call_us:8.2f}   the call and its state dict, no tick")

    cases = [lipwalk.load_config(None, {"sim.duration_s": args.seconds, "sim.seed": seed,
                                        "world.sensor_noise": "{encoder_rad: 1e-3}"})
             for seed in range(1, args.walks + 1)]
    import distributed
    start = time.perf_counter()
    serial = lipwalk.sweep(cases, client="serial")
    serial_s = time.perf_counter() - start
    start = time.perf_counter()
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        client.wait_for_workers(2)
        startup_s = time.perf_counter() - start
        start = time.perf_counter()
        parallel = lipwalk.sweep(cases, client=client)
        parallel_s = time.perf_counter() - start
    same = [lipwalk.walk_result(a["summary"]) for a in serial] == \
        [lipwalk.walk_result(b["summary"]) for b in parallel]
    print(f"sweep of {args.walks} walks of {args.seconds:g} s: serial {serial_s:.2f} s, "
          f"2 local workers {parallel_s:.2f} s (+ {startup_s:.2f} s to start the cluster): "
          f"speed-up x{serial_s / parallel_s:.2f} (x{serial_s / (parallel_s + startup_s):.2f} "
          f"with the start); same results: {same}")


if __name__ == "__main__":
    main()
