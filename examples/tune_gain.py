#!/usr/bin/python3
"""Tune a gain by a sweep: the neural regulator's learning rate against the mean lateral error
after 10 s, each value walked with three seeds of sensor noise, on Dask (a local cluster of this
machine's cores; --scheduler tcp://host:8786 for a cluster started with dask-scheduler and
dask-worker).

    PYTHONPATH=build/python /usr/bin/python3 examples/tune_gain.py [--quick] [--scheduler ADDR]
"""

import argparse
import statistics

import lipwalk


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="2 values, 1 seed, 12 s walks")
    parser.add_argument("--scheduler", default=None, help="a Dask scheduler's address")
    parser.add_argument("--workers", type=int, default=None, help="local workers (default: cores)")
    args = parser.parse_args()

    rates = [0.0, 0.2] if args.quick else [0.0, 0.05, 0.1, 0.2, 0.3, 0.5]
    seeds = [1] if args.quick else [1, 2, 3]
    cases = []
    for rate in rates:
        for seed in seeds:
            config = lipwalk.load_config(None, {
                "sim.duration_s": 12 if args.quick else 30, "sim.seed": seed,
                "command": "[{t_s: 0}, {t_s: 3, vx_mps: 0.2}]", "sim.stop_at_end_s": 0,
                "regulator.learning_rate": rate,
                "world.sensors": "{encoder_noise_rad: 2e-4, imu_tilt_noise_rad: 2e-3}"})
            cases.append({"name": f"rate {rate} seed {seed}", "info": {"rate": rate},
                          "config": config})
    client = None
    if args.scheduler:
        import distributed
        client = distributed.Client(args.scheduler)
    results = lipwalk.sweep(cases, client=client, n_workers=args.workers)

    print("learning_rate  mean lateral error after 10 s [m]  falls")
    best = None
    for rate in rates:
        runs = [r["summary"] for r in results if r["info"]["rate"] == rate]
        falls = sum(s["fell"] for s in runs)
        error = statistics.mean(s["mean_lateral_error_after_10s"] for s in runs)
        print(f"{rate:13.2f}  {error:33.4f}  {falls:5d}")
        if falls == 0 and (best is None or error < best[1]):
            best = (rate, error)
    if best:
        print(f"best: regulator.learning_rate={best[0]}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
