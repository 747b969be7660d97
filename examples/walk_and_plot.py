#!/usr/bin/python3
"""Walk a velocity profile and plot the base velocity against the command, from the arrays of
Simulation.log() (the columns of log.csv).

    PYTHONPATH=build/python /usr/bin/python3 examples/walk_and_plot.py [--quick] [--out FILE]
"""

import argparse

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

import lipwalk  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", default=None, help="YAML configuration (default: the demo)")
    parser.add_argument("--quick", action="store_true", help="8 s instead of the whole profile")
    parser.add_argument("--out", default="walk_velocity.png")
    args = parser.parse_args()

    overrides = {"sim.duration_s": 8, "sim.stop_at_end_s": 0} if args.quick else {}
    sim = lipwalk.Simulation(args.config, overrides)
    state = sim.step(1e6)  # to the end of the profile (or a fall)
    log = sim.log()
    summary = sim.finish()

    fig, ax = plt.subplots(figsize=(8, 3.5))
    ax.plot(log["t"], log["base_vx"], lw=0.8, label="base vx (W)")
    ax.plot(log["t"], log["cmd_applied_vx"], lw=1.5, label="command (applied)")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("velocity [m/s]")
    ax.legend(loc="upper left")
    ax.set_title(f"{summary['steps']} steps, fell: {summary['fell']}")
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"walked {state['time_s']:.1f} s, {summary['steps']} steps; wrote {args.out}")
    return 1 if summary["fell"] else 0


if __name__ == "__main__":
    raise SystemExit(main())
