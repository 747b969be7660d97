#!/usr/bin/env python3
"""Checks one `lipwalk walk` output folder from its log.csv alone (standard library only).

--segment-vx TOL / --segment-vy TOL: for every command segment (from the cmd_vx/cmd_vy columns)
  the mean measured base velocity over its last 10 s is within TOL of the command.
--max-drift M: the base never moves more than M metres horizontally from where it started.
--no-fall: implied by all checks: the torso stays above 0.55 m for the whole configured run.
"""
import argparse
import csv
import json
import math
import sys


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("run_dir")
    parser.add_argument("--segment-vx", type=float)
    parser.add_argument("--segment-vy", type=float)
    parser.add_argument("--max-drift", type=float)
    parser.add_argument("--no-fall", action="store_true")
    args = parser.parse_args()
    with open(f"{args.run_dir}/log.csv") as f:
        rows = [{k: v for k, v in r.items()} for r in csv.DictReader(f)]
    with open(f"{args.run_dir}/config.yaml") as f:
        duration = next(float(l.split(":")[1].split("#")[0]) for l in f if "duration_s:" in l)
    t = [float(r["t"]) for r in rows]
    x = [float(r["base_x"]) for r in rows]
    y = [float(r["base_y"]) for r in rows]
    z = [float(r["base_z"]) for r in rows]
    ok = True
    fell = min(z) < 0.55 or t[-1] < duration - 0.05
    print(f"  simulated {t[-1]:.1f} of {duration:.1f} s, min torso height {min(z):.3f} m, "
          f"fell: {fell}")
    ok &= not fell
    # Segments: runs of constant command.
    segments = []
    start = 0
    for i in range(1, len(rows) + 1):
        if i == len(rows) or (rows[i]["cmd_vx"], rows[i]["cmd_vy"]) != (
                rows[start]["cmd_vx"], rows[start]["cmd_vy"]):
            segments.append((start, i - 1))
            start = i
    for a, b in segments:
        window_start = max(t[a], t[b] - 10.0)
        i0 = next(i for i in range(a, b + 1) if t[i] >= window_start)
        span = t[b] - t[i0]
        if span <= 0:
            continue
        vx = (x[b] - x[i0]) / span
        vy = (y[b] - y[i0]) / span
        cvx = float(rows[a]["cmd_vx"])
        cvy = float(rows[a]["cmd_vy"])
        line = (f"  segment {t[a]:6.1f}-{t[b]:6.1f} s: cmd ({cvx:+.2f}, {cvy:+.2f}) "
                f"mean over last {span:.0f} s ({vx:+.3f}, {vy:+.3f}) m/s")
        good = True
        if args.segment_vx is not None and abs(vx - cvx) > args.segment_vx:
            good = False
        if args.segment_vy is not None and abs(vy - cvy) > args.segment_vy:
            good = False
        print(line + ("" if good else "  <-- out of tolerance"))
        ok &= good
    if args.max_drift is not None:
        drift = max(math.hypot(xi - x[0], yi - y[0]) for xi, yi in zip(x, y))
        print(f"  max horizontal drift {drift:.3f} m (limit {args.max_drift})")
        ok &= drift <= args.max_drift
    print("  PASS" if ok else "  FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
