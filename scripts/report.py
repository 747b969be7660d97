#!/usr/bin/python3
"""Plots of one `lipwalk walk` run, from its output folder alone.

Usage: /usr/bin/python3 scripts/report.py RUN_DIR [--portrait-last S]

Reads RUN_DIR/log.csv (and RUN_DIR/summary.json if present) and writes
  RUN_DIR/plots/velocity.png         commanded vs measured base velocity (vx, vy)
  RUN_DIR/plots/phase_portraits.png  hip pitch, hip roll, knee: angle vs velocity, both legs
  RUN_DIR/plots/lateral_lip.png      frontal LIP state (p, v), its target y*, the error ||e||
  RUN_DIR/plots/footsteps.png        stance-foot placements seen from above, with the base path
  RUN_DIR/plots/torques.png          leg joint torques against the motor limits
  RUN_DIR/report.md                  a Markdown page showing them, with a table from summary.json

--portrait-last S: draw the phase portraits over the last S simulated seconds only (default: all
of the stepping part of the run).

Exit codes: 0 written; 2 bad input (no log.csv, missing columns, empty log); 1 a Python module
(matplotlib, numpy) is missing or another failure.

The log helpers (load_log, step_events, ...) use the standard library only, so that
scripts/experiment_results.py can share them without matplotlib.
"""
import argparse
import csv
import json
import math
import os
import sys
import xml.etree.ElementTree as ET

LEG_JOINTS = ["hip_roll", "hip_yaw", "hip_pitch", "knee", "ankle_pitch", "ankle_roll"]
SIDES = ["left", "right"]
PORTRAIT_JOINTS = ["hip_pitch", "hip_roll", "knee"]

# Every log.csv column the report reads, by the header's names (the log has more; its schema is
# sim::LogColumns() in src/sim/walk_log.cc, and test_sim checks that each name here is there).
REQUIRED_COLUMNS = (
    ["t", "base_x", "base_y", "base_vx", "base_vy", "cmd_vx", "cmd_vy",
     "cmd_applied_vx", "cmd_applied_vy", "stance", "steps", "lateral_error",
     "lip_y_p", "lip_y_v", "y_star_p", "y_star_v", "stance_foot_x", "stance_foot_y"]
    + [f"{k}_{s}_{j}" for s in SIDES for j in LEG_JOINTS for k in ("q", "qd", "tau")])

STRING_COLUMNS = {"stance"}

# Digit's motor torque limits (Nm), used only if the model file cannot be read.
FALLBACK_TORQUE_LIMITS = {"hip_roll": 116.7, "hip_yaw": 79.0, "hip_pitch": 217.0, "knee": 231.0,
                          "ankle_pitch": 42.0, "ankle_roll": 42.0}

HERE = os.path.dirname(os.path.abspath(__file__))


class InputError(Exception):
    """Bad input (exit code 2)."""


def load_log(run_dir, required=REQUIRED_COLUMNS):
    """log.csv as {column: list} for the `required` columns, found by the header's names; floats
    except the stance column. Raises InputError."""
    path = os.path.join(run_dir, "log.csv")
    if not os.path.isdir(run_dir):
        raise InputError(f"'{run_dir}' is not a folder (expected the --out folder of "
                         "`lipwalk walk`)")
    if not os.path.isfile(path):
        raise InputError(f"'{path}' does not exist (run `lipwalk walk --out {run_dir}` first)")
    with open(path, newline="") as f:
        reader = csv.reader(f)
        try:
            header = next(reader)
        except StopIteration:
            raise InputError(f"'{path}' is empty (no header row)") from None
        missing = [c for c in required if c not in header]
        if missing:
            raise InputError(f"'{path}' lacks the column(s): {', '.join(missing)}")
        wanted = [(header.index(name), name) for name in dict.fromkeys(required)]
        columns = {name: [] for _, name in wanted}
        for line_no, row in enumerate(reader, start=2):
            if len(row) != len(header):
                if not row:
                    continue
                raise InputError(f"'{path}' line {line_no}: {len(row)} fields, header has "
                                 f"{len(header)}")
            for index, name in wanted:
                value = row[index]
                if name in STRING_COLUMNS:
                    columns[name].append(value)
                else:
                    try:
                        columns[name].append(float(value))
                    except ValueError:
                        raise InputError(f"'{path}' line {line_no}, column {name}: "
                                         f"'{value}' is not a number") from None
    if not columns["t"]:
        raise InputError(f"'{path}' has a header but no rows")
    return columns


def load_summary(run_dir):
    """summary.json as a dict, or None if there is none."""
    path = os.path.join(run_dir, "summary.json")
    if not os.path.isfile(path):
        return None
    with open(path) as f:
        return json.load(f)


def step_events(log):
    """Row indices where the step counter changes (each touchdown once), stepping mode only."""
    steps = log["steps"]
    return [i for i in range(1, len(steps)) if steps[i] != steps[i - 1]]


def mean(values):
    values = list(values)
    return sum(values) / len(values) if values else None


def torque_limits():
    """{joint: limit in Nm} from the shipped model's actuator ctrlrange, and where it came from."""
    model = os.path.join(HERE, "..", "models", "digit_like.xml")
    try:
        root = ET.parse(model).getroot()
        limits = {}
        for motor in root.iter("motor"):
            name = motor.get("name", "")
            for joint in LEG_JOINTS:
                if name == f"left_{joint}" and motor.get("ctrlrange"):
                    lo, hi = (float(v) for v in motor.get("ctrlrange").split())
                    limits[joint] = max(abs(lo), abs(hi))
        if set(limits) == set(LEG_JOINTS):
            return limits, "models/digit_like.xml (actuator ctrlrange)"
    except (OSError, ET.ParseError, ValueError):
        pass
    return dict(FALLBACK_TORQUE_LIMITS), "Digit's motor limits (model file not readable)"


# ---------------------------------------------------------------------------------------------
# Plots (numpy and matplotlib are imported by main()).

def moving_average(np, t, values, window_s):
    """Centered moving average over window_s seconds (time-based, edges use what exists)."""
    t = np.asarray(t)
    values = np.asarray(values)
    cumulative = np.concatenate([[0.0], np.cumsum(values)])
    lo = np.searchsorted(t, t - window_s / 2, side="left")
    hi = np.searchsorted(t, t + window_s / 2, side="right")
    return (cumulative[hi] - cumulative[lo]) / np.maximum(hi - lo, 1)


def full_window_only(np, t, values, window_s):
    """values with NaN where the centered window reaches past either end of the log."""
    t = np.asarray(t)
    out = np.array(values, dtype=float)
    out[(t - window_s / 2 < t[0]) | (t + window_s / 2 > t[-1])] = np.nan
    return out


def plot_velocity(plt, np, log, events, out):
    t = np.asarray(log["t"])
    # Average over one stride (two steps) so that the lateral sway cancels; 1 s without steps.
    # The mean step, not the median: the log's 10 ms samples quantize each step (0.28 or 0.29 s
    # for 0.285 s), and a window a sample off the stride leaves a beat of the sway in the plot.
    if len(events) >= 3:
        step_durations = np.diff(t[events])
        window = 2.0 * float(np.mean(step_durations))
    else:
        window = 1.0
    fig, axes = plt.subplots(2, 1, figsize=(11, 6.5), sharex=True)
    for ax, axis in zip(axes, ("x", "y")):
        measured = full_window_only(np, t, moving_average(np, t, log[f"base_v{axis}"], window),
                                    window)
        ax.plot(t, log[f"cmd_v{axis}"], color="k", lw=1.5, label=f"command v{axis}")
        ax.plot(t, log[f"cmd_applied_v{axis}"], color="0.5", lw=1.2, ls="--",
                label="command applied (start-up, rate limit)")
        ax.plot(t, measured, color="tab:blue", lw=1.2,
                label=f"measured base v{axis}, {window:.2f} s moving average")
        ax.set_ylabel(f"v{axis} (m/s)")
        ax.grid(alpha=0.3)
        ax.legend(loc="best", fontsize=8)
    axes[0].set_title("Commanded vs measured velocity (forward vx, lateral vy; +y left)")
    axes[1].set_xlabel("time (s)")
    save_figure(plt, fig, out)


def plot_phase_portraits(plt, np, log, events, portrait_last, out):
    t = np.asarray(log["t"])
    if portrait_last and portrait_last > 0:
        t0 = t[-1] - portrait_last
        what = f"last {portrait_last:g} s (t = {max(t0, t[0]):.1f} to {t[-1]:.1f} s)"
    else:
        t0 = t[events[0]] if events else t[0]
        what = f"t = {t0:.1f} to {t[-1]:.1f} s (stepping)"
    sel = t >= t0
    fig, axes = plt.subplots(2, 3, figsize=(12, 7.5))
    for r, side in enumerate(SIDES):
        for c, joint in enumerate(PORTRAIT_JOINTS):
            ax = axes[r][c]
            q = np.asarray(log[f"q_{side}_{joint}"])[sel]
            qd = np.asarray(log[f"qd_{side}_{joint}"])[sel]
            color = "tab:blue" if side == "left" else "tab:red"
            ax.plot(q, qd, color=color, lw=0.6, alpha=0.7, label=f"{side} {joint.replace('_', ' ')}")
            if len(q):
                ax.plot(q[-1], qd[-1], "o", color="k", ms=4, label="end of window")
            ax.set_title(f"{side} {joint.replace('_', ' ')}", fontsize=10)
            ax.set_xlabel("angle (rad)")
            ax.set_ylabel("velocity (rad/s)")
            ax.grid(alpha=0.3)
            ax.legend(loc="best", fontsize=7)
    fig.suptitle(f"Joint phase portraits (angle vs velocity), {what}")
    save_figure(plt, fig, out)


def plot_lateral(plt, np, log, events, out):
    t = np.asarray(log["t"])
    fig, axes = plt.subplots(3, 1, figsize=(11, 8.5), sharex=True)
    axes[0].plot(t, log["lip_y_p"], color="tab:blue", lw=0.8, label="p_y: CoM rel. stance foot")
    axes[0].plot(t, log["y_star_p"], color="k", lw=1.0, ls="--",
                 label="target p_y* (pre-impact, P2 orbit)")
    axes[0].set_ylabel("p_y (m)")
    axes[1].plot(t, log["lip_y_v"], color="tab:green", lw=0.8, label="v_y: CoM velocity")
    axes[1].plot(t, log["y_star_v"], color="k", lw=1.0, ls="--", label="target v_y*")
    axes[1].set_ylabel("v_y (m/s)")
    if events:
        te = t[events]
        err = np.asarray(log["lateral_error"])[events]
        axes[2].plot(te, err, ".", color="tab:purple", ms=3, label="||e|| at each touchdown")
        axes[2].plot(te, moving_average(np, te, err, 10.0), color="k", lw=1.3,
                     label="10 s moving mean")
    else:
        axes[2].text(0.5, 0.5, "no steps in this run", transform=axes[2].transAxes,
                     ha="center")
    axes[2].set_ylabel("||e|| (m, m/s)")
    axes[2].set_xlabel("time (s)")
    axes[0].set_title("Frontal (lateral) LIP state, its target and the pre-impact error norm")
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(loc="best", fontsize=8)
    save_figure(plt, fig, out)


def plot_footsteps(plt, np, log, events, out):
    fig, ax = plt.subplots(figsize=(11, 6))
    ax.plot(log["base_x"], log["base_y"], color="0.4", lw=1.0, label="base (torso) path")
    for side, color, label in (("L", "tab:blue", "left foot"), ("R", "tab:red", "right foot")):
        idx = [i for i in events if log["stance"][i] == side]
        ax.plot([log["stance_foot_x"][i] for i in idx], [log["stance_foot_y"][i] for i in idx],
                "o", ms=4, color=color, alpha=0.8, label=f"{label} placement ({len(idx)})")
    ax.plot(log["base_x"][0], log["base_y"][0], "k^", ms=8, label="start")
    ax.plot(log["base_x"][-1], log["base_y"][-1], "ks", ms=7, label="end")
    xs = list(log["base_x"]) + [log["stance_foot_x"][i] for i in events]
    ys = list(log["base_y"]) + [log["stance_foot_y"][i] for i in events]
    span_x = max(xs) - min(xs)
    span_y = max(ys) - min(ys)
    title = "Footstep placements seen from above (stance foot at each touchdown)"
    if span_y > 0 and span_x / span_y <= 8 and span_y / max(span_x, 1e-9) <= 8:
        ax.set_aspect("equal", adjustable="datalim")
    else:
        title += "; axes not to scale"
    ax.set_title(title)
    ax.set_xlabel("x, world (m)")
    ax.set_ylabel("y, world (m), +y left")
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    save_figure(plt, fig, out)


def plot_torques(plt, np, log, limits, limits_source, out):
    t = np.asarray(log["t"])
    fig, axes = plt.subplots(3, 2, figsize=(12, 9), sharex=True)
    saturation = {}
    for k, joint in enumerate(LEG_JOINTS):
        ax = axes[k // 2][k % 2]
        limit = limits[joint]
        for side, color in (("left", "tab:blue"), ("right", "tab:red")):
            tau = np.asarray(log[f"tau_{side}_{joint}"])
            share = float(np.mean(np.abs(tau) >= 0.99 * limit)) if len(tau) else 0.0
            saturation[f"{side}_{joint}"] = share
            ax.plot(t, tau, color=color, lw=0.5, alpha=0.8,
                    label=f"{side} (at limit {100 * share:.1f}% of samples)")
        ax.axhline(limit, color="k", ls="--", lw=1.0, label=f"limit +/-{limit:g} Nm")
        ax.axhline(-limit, color="k", ls="--", lw=1.0)
        ax.set_title(joint.replace("_", " "), fontsize=10)
        ax.set_ylabel("torque (Nm)")
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right", fontsize=7)
    for ax in axes[-1]:
        ax.set_xlabel("time (s)")
    fig.suptitle(f"Leg joint torques commanded, against the motor limits ({limits_source})")
    save_figure(plt, fig, out)
    return saturation


# ---------------------------------------------------------------------------------------------
# The Markdown page.

def save_figure(plt, fig, out):
    """Every figure of the reports the same way: laid out, 110 dpi PNG, closed."""
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def fmt(value, digits=3):
    if value is None:
        return "n/a"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        return f"{value:.{digits}f}"
    return str(value)


def summary_table(summary):
    lines = ["| quantity | value |", "|---|---|"]
    rows = [
        ("fell", fmt(summary.get("fell"))),
        ("fall time (s)", fmt(summary.get("fall_time_s"), 2)),
        ("simulated time (s)", fmt(summary.get("duration_s"), 2)),
        ("steps", fmt(summary.get("steps"))),
        ("max horizontal drift from start (m)", fmt(summary.get("max_horizontal_drift_m"))),
        ("mean lateral error norm \\|\\|e\\|\\| over steps after 10 s",
         fmt(summary.get("mean_lateral_error_after_10s"))),
        ("real-time factor", fmt(summary.get("realtime_factor"), 1)),
    ]
    for key, value in sorted((summary.get("safety") or {}).items()):
        rows.append((f"safety: {key.replace('_', ' ')}", fmt(value)))
    lines += [f"| {a} | {b} |" for a, b in rows]
    segments = summary.get("segments") or []
    if segments:
        lines += ["", "Command segments (measured: displacement over the window, the segment's "
                  "last 10 s or its second half):", "",
                  "| segment (s) | command vx, vy (m/s) | window (s) | measured vx, vy (m/s) | "
                  "error vx, vy (m/s) |", "|---|---|---|---|---|"]
        for s in segments:
            measured = (f"{fmt(s.get('mean_vx_mps'))}, {fmt(s.get('mean_vy_mps'))}"
                        if s.get("complete") else "not reached (run ended)")
            error = (f"{fmt(s.get('error_vx_mps'))}, {fmt(s.get('error_vy_mps'))}"
                     if s.get("complete") else "n/a")
            lines.append(f"| {fmt(s.get('t_start_s'), 1)}-{fmt(s.get('t_end_s'), 1)} | "
                         f"{fmt(s.get('cmd_vx_mps'), 2)}, {fmt(s.get('cmd_vy_mps'), 2)} | "
                         f"{fmt(s.get('window_start_s'), 1)}-{fmt(s.get('t_end_s'), 1)} | "
                         f"{measured} | {error} |")
    return "\n".join(lines)


def write_markdown(run_dir, log, summary, saturation, portrait_note):
    t = log["t"]
    title = os.path.basename(os.path.normpath(os.path.abspath(run_dir)))
    parts = [f"# Run report: {title}", "",
             f"From `{os.path.join(run_dir, 'log.csv')}`: {len(t)} rows, t = {t[0]:.2f} to "
             f"{t[-1]:.2f} s, {int(log['steps'][-1])} steps.", ""]
    if summary is not None:
        parts += ["## Summary (summary.json)", "", summary_table(summary), ""]
    else:
        parts += ["(no summary.json in this folder)", ""]
    worst = max(saturation.items(), key=lambda kv: kv[1]) if saturation else None
    sections = [
        ("Commanded vs measured velocity", "velocity.png",
         "Measured: the base velocity averaged over one stride (two steps), so the lateral sway "
         "cancels."),
        ("Joint phase portraits", "phase_portraits.png", portrait_note),
        ("Lateral LIP states, target and error", "lateral_lip.png",
         "p_y, v_y: the CoM relative to the stance foot; dashed: the pre-impact target of the "
         "P2 orbit; bottom: the pre-impact error norm ||e|| at each touchdown."),
        ("Footstep placements", "footsteps.png",
         "The stance foot at each touchdown (L blue, R red) and the torso's path."),
        ("Torques against limits", "torques.png",
         "Commanded leg torques; dashed lines: the motor limits."
         + (f" Most often at the limit: {worst[0].replace('_', ' ')} "
            f"({100 * worst[1]:.1f}% of samples)." if worst else "")),
    ]
    for heading, png, note in sections:
        parts += [f"## {heading}", "", note, "", f"![{heading}](plots/{png})", ""]
    with open(os.path.join(run_dir, "report.md"), "w") as f:
        f.write("\n".join(parts))


def main(argv=None):
    parser = argparse.ArgumentParser(description="Plots and a Markdown report of one "
                                     "`lipwalk walk` output folder.")
    parser.add_argument("run_dir", help="the --out folder of `lipwalk walk` (holds log.csv)")
    parser.add_argument("--portrait-last", type=float, default=0.0, metavar="S",
                        help="phase portraits over the last S seconds only (default: all)")
    args = parser.parse_args(argv)
    try:
        log = load_log(args.run_dir)
    except InputError as e:
        print(f"report.py: error: {e}", file=sys.stderr)
        return 2
    try:
        import numpy as np
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        print(f"report.py: error: a Python module is missing ({e}); install Debian's "
              "python3-matplotlib and python3-numpy (scripts/install-deps.sh) and run with "
              "/usr/bin/python3", file=sys.stderr)
        return 1
    summary = load_summary(args.run_dir)
    events = step_events(log)
    plots = os.path.join(args.run_dir, "plots")
    os.makedirs(plots, exist_ok=True)
    plot_velocity(plt, np, log, events, os.path.join(plots, "velocity.png"))
    plot_phase_portraits(plt, np, log, events, args.portrait_last,
                         os.path.join(plots, "phase_portraits.png"))
    plot_lateral(plt, np, log, events, os.path.join(plots, "lateral_lip.png"))
    plot_footsteps(plt, np, log, events, os.path.join(plots, "footsteps.png"))
    limits, limits_source = torque_limits()
    saturation = plot_torques(plt, np, log, limits, limits_source,
                              os.path.join(plots, "torques.png"))
    if args.portrait_last > 0:
        portrait_note = f"Angle vs velocity over the last {args.portrait_last:g} s of the run."
    else:
        portrait_note = "Angle vs velocity over the stepping part of the run."
    write_markdown(args.run_dir, log, summary, saturation, portrait_note)
    print(f"report.py: wrote {os.path.join(args.run_dir, 'report.md')} and 5 plots in {plots}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
