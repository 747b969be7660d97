#!/usr/bin/env python3
"""Checks one `lipwalk walk` output folder from its log.csv alone (standard library only).

--segment-vx TOL / --segment-vy TOL: for every command segment (from the cmd_vx, cmd_vy and
  cmd_yaw_rate columns) the mean measured base velocity over its last 10 s, in the heading frame
  (the `heading` column; the world frame without turning), is within TOL of the command.
--max-drift M: the base never moves more than M metres horizontally from where it started.
--segment-yaw FRACTION: for every segment with a yaw-rate command, the base's heading (unwrapped
  base_yaw) changes over the segment by the command x its duration, within FRACTION of that.
--max-heading-error RAD: in every segment without a yaw-rate command, each 10 s window's mean
  base_yaw (the mean over whole strides: the torso yaws back and forth every step) stays within
  RAD of the commanded heading (the heading column), from 10 s into the segment to its end.
--no-fall: implied by all checks: the torso stays above 0.55 m for the whole configured run.
"""
import argparse
import csv
import json
import math
import sys

# Every log.csv column read here, by the header's names (the schema: sim::LogColumns(); test_sim
# checks that each name here is there).
LOG_COLUMNS = ("t", "base_x", "base_y", "base_z", "heading", "base_yaw", "cmd_vx", "cmd_vy",
               "cmd_yaw_rate")

def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("run_dir")
    parser.add_argument("--segment-vx", type=float)
    parser.add_argument("--segment-vy", type=float)
    parser.add_argument("--max-drift", type=float)
    parser.add_argument("--segment-yaw", type=float)
    parser.add_argument("--max-heading-error", type=float)
    parser.add_argument("--no-fall", action="store_true")
    args = parser.parse_args()
    with open(f"{args.run_dir}/log.csv", newline="") as f:
        reader = csv.DictReader(f)
        missing = [c for c in LOG_COLUMNS if c not in (reader.fieldnames or [])]
        if missing:
            print(f"  {args.run_dir}/log.csv lacks the column(s): {', '.join(missing)}")
            return 2
        # Only the declared columns are kept: reading another one fails here, not silently.
        rows = [{k: r[k] for k in LOG_COLUMNS} for r in reader]
    with open(f"{args.run_dir}/config.yaml") as f:
        duration = next(float(l.split(":")[1].split("#")[0]) for l in f if "duration_s:" in l)
    t = [float(r["t"]) for r in rows]
    x = [float(r["base_x"]) for r in rows]
    y = [float(r["base_y"]) for r in rows]
    z = [float(r["base_z"]) for r in rows]
    heading = [float(r["heading"]) for r in rows]
    yaw = [float(r["base_yaw"]) for r in rows]
    for i in range(1, len(yaw)):  # unwrap
        yaw[i] = yaw[i - 1] + math.remainder(yaw[i] - yaw[i - 1], 2.0 * math.pi)
    ok = True
    fell = min(z) < 0.55 or t[-1] < duration - 0.05
    print(f"  simulated {t[-1]:.1f} of {duration:.1f} s, min torso height {min(z):.3f} m, "
          f"fell: {fell}")
    ok &= not fell
    # Segments: runs of constant command.
    segments = []
    start = 0
    for i in range(1, len(rows) + 1):
        key = ("cmd_vx", "cmd_vy", "cmd_yaw_rate")
        if i == len(rows) or [rows[i][k] for k in key] != [rows[start][k] for k in key]:
            segments.append((start, i - 1))
            start = i
    for a, b in segments:
        window_start = max(t[a], t[b] - 10.0)
        i0 = next(i for i in range(a, b + 1) if t[i] >= window_start)
        span = t[b] - t[i0]
        if span <= 0:
            continue
        # Displacement in the heading frame (the world frame when not turning).
        vx = vy = 0.0
        for k in range(i0, b):
            c, s_ = math.cos(heading[k]), math.sin(heading[k])
            dx, dy = x[k + 1] - x[k], y[k + 1] - y[k]
            vx += (c * dx + s_ * dy) / span
            vy += (-s_ * dx + c * dy) / span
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
        cyaw = float(rows[a]["cmd_yaw_rate"])
        if args.segment_yaw is not None and cyaw != 0.0:
            expected = cyaw * (t[b] - t[a])
            turned = yaw[b] - yaw[a]
            good = abs(turned - expected) <= args.segment_yaw * abs(expected)
            print(f"  segment {t[a]:6.1f}-{t[b]:6.1f} s: yaw rate {cyaw:+.2f} rad/s: heading "
                  f"changed {turned:+.3f} rad, expected {expected:+.3f} (tolerance "
                  f"{100 * args.segment_yaw:.0f} %)" + ("" if good else "  <-- out of tolerance"))
            ok &= good
        if args.max_heading_error is not None and cyaw == 0.0 and t[b] - t[a] < 10.0:
            print(f"  segment {t[a]:6.1f}-{t[b]:6.1f} s: shorter than 10 s, heading not checked")
        elif args.max_heading_error is not None and cyaw == 0.0:
            worst = 0.0
            i0 = next((i for i in range(a, b + 1) if t[i] >= t[a] + 10.0), None)
            j = a
            window_sum = 0.0  # of yaw - heading over rows j..i, slid along with the window
            for i in range(a, b + 1):
                window_sum += yaw[i] - heading[i]
                while t[j] < t[i] - 10.0:
                    window_sum -= yaw[j] - heading[j]
                    j += 1
                if i0 is not None and i >= i0:
                    worst = max(worst, abs(window_sum / (i - j + 1)))
            good = worst <= args.max_heading_error
            print(f"  segment {t[a]:6.1f}-{t[b]:6.1f} s: largest |10 s mean of base yaw - "
                  f"heading| {worst:.3f} rad (limit {args.max_heading_error})"
                  + ("" if good else "  <-- out of tolerance"))
            ok &= good
    if args.max_drift is not None:
        drift = max(math.hypot(xi - x[0], yi - y[0]) for xi, yi in zip(x, y))
        print(f"  max horizontal drift {drift:.3f} m (limit {args.max_drift})")
        ok &= drift <= args.max_drift
    print("  PASS" if ok else "  FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
