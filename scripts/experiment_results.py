#!/usr/bin/python3
"""The numbers of one `lipwalk experiment` from its runs' log.csv and summary.json.

Usage: /usr/bin/python3 scripts/experiment_results.py EXPERIMENT_DIR

EXPERIMENT_DIR/experiment.json (written by `lipwalk experiment`) names the experiment and its
runs (sub-folders holding what `lipwalk walk --out` writes). This script writes
EXPERIMENT_DIR/results.json and EXPERIMENT_DIR/report.md (the paper's number beside ours, and
the runs' plots if scripts/report.py drew them). Each number is computed here and only here,
except the per-segment mean velocities, which are the walk runner's (summary.json).

The numbers need only the standard library; the one extra figure (paper-adaptation: the error
with the regulator off and on) is drawn if matplotlib is there, and skipped with a note if not.

Exit codes: 0 written; 2 bad input (no experiment.json, a run's log missing or lacking columns).
"""
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import report  # noqa: E402  (the log helpers; matplotlib is not imported by them)

InputError = report.InputError

# The paper's reported results ("Neural adaptive control of 3D underactuated bipedal walking").
PAPER = {
    "paper-velocity": "vx 0, 0.15, 0.25, 0.3 m/s tracked, changed on the fly (a figure; no "
                      "tracking error is reported)",
    "paper-lateral": "lateral walking shown (a figure; no number is reported)",
    "paper-periodicity": "periodic joint phase portraits at 0.1 m/s after convergence (a "
                         "figure; no number is reported)",
    "paper-adaptation": "lateral ||e|| with the regulator learning: 0.10 at 40 s, 0.06 at 240 s "
                        "(simulation); 0.12 at 80 s -> 0.08 at 276 s on hardware",
    "robustness": "not in the paper; anchor: a Digit simulation study recovered from 15 N*s "
                  "sagittal and 7.5 N*s lateral while stepping",
    "terrain": "not in the paper (it walks flat ground); anchors: blind Digit / ALIP controllers "
               "walk 15-20 deg slopes in simulation",
    "envelope": "not in the paper (it walks at up to 0.3 m/s, straight); anchors: open "
                "controllers and learned Digit policies walk -1.0 to 1.5 m/s, 0.5 m/s sideways, "
                "and turn",
}
# Per envelope direction: the measured quantity compared with its command.
ENVELOPE_AXES = {"forward": "vx", "backward": "vx", "left": "vy", "right": "vy",
                 "turn-left": "yaw_rate", "turn-right": "yaw_rate",
                 "turn-left-walking": "yaw_rate", "turn-right-walking": "yaw_rate"}
ENVELOPE_UNITS = {"vx": "m/s", "vy": "m/s", "yaw_rate": "rad/s"}
PAPER_ADAPTATION = {"error_on_40s": 0.10, "error_on_240s": 0.06}
# The anchor of the robustness issue: a Digit simulation study recovered from these while stepping.
ROBUSTNESS_ANCHOR_NS = {"sagittal": 15.0, "lateral": 7.5}

# Every log.csv column read here, by the header's names (the schema: sim::LogColumns(); test_sim
# checks that each name here is there).
LOG_COLUMNS = (["t", "steps", "base_x", "base_y", "cmd_vx", "lateral_error"]
               + [f"{k}_{s}_{j}" for s in report.SIDES for j in report.PORTRAIT_JOINTS
                  for k in ("q", "qd")])

ADAPTATION_WINDOWS = {"40s": (35.0, 45.0), "240s": (235.0, 245.0)}
PERIODICITY_WINDOW_S = 20.0


def load_pyplot(figure):
    """(pyplot with the Agg backend, numpy, None), or (None, None, the note that `figure` was
    skipped) without matplotlib or numpy: the numbers never depend on them."""
    try:
        import numpy
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        return None, None, f"(the {figure} figure was skipped: {e}; install python3-matplotlib)"
    return plt, numpy, None


def md_escape(text):
    return text.replace("|", "\\|")


def fmt(value, digits=3):
    return report.fmt(value, digits)


def load_runs(exp_dir):
    manifest_path = os.path.join(exp_dir, "experiment.json")
    if not os.path.isfile(manifest_path):
        raise InputError(f"'{manifest_path}' does not exist (run `lipwalk experiment NAME "
                         f"--out {exp_dir}` first)")
    with open(manifest_path) as f:
        manifest = json.load(f)
    runs = {}
    for run in manifest["runs"]:
        run_dir = os.path.join(exp_dir, run["dir"])
        summary = report.load_summary(run_dir)
        if summary is None:
            raise InputError(f"'{run_dir}/summary.json' does not exist")
        runs[run["name"]] = {"spec": run, "dir": run_dir, "log": report.load_log(run_dir, LOG_COLUMNS),
                             "summary": summary}
    return manifest, runs


def run_status(run):
    s = run["summary"]
    return {"fell": bool(s.get("fell")), "fall_time_s": s.get("fall_time_s"),
            "duration_s": s.get("duration_s"), "steps": s.get("steps"),
            "mean_lateral_error_after_10s": s.get("mean_lateral_error_after_10s"),
            "overrides": run["spec"].get("overrides", [])}


def reached(run, t_end):
    """The run simulated up to t_end without falling before it."""
    s = run["summary"]
    fall = s.get("fall_time_s")
    return run["log"]["t"][-1] >= t_end - 0.02 and (not s.get("fell") or fall is None
                                                     or fall > t_end)


# ---------------------------------------------------------------------------------------------
# Per experiment.

def velocity_segments(run, axis):
    """Per command segment: the walk runner's mean velocity over the segment's last 10 s."""
    segments = []
    for s in run["summary"].get("segments", []):
        segments.append({
            "t_start_s": s["t_start_s"], "t_end_s": s["t_end_s"],
            "window_start_s": s["window_start_s"], "complete": bool(s["complete"]),
            "cmd_vx_mps": s["cmd_vx_mps"], "cmd_vy_mps": s["cmd_vy_mps"],
            "mean_vx_mps": s["mean_vx_mps"], "mean_vy_mps": s["mean_vy_mps"],
            "error_vx_mps": s["error_vx_mps"], "error_vy_mps": s["error_vy_mps"]})
    errors = [seg[f"error_v{axis}_mps"] for seg in segments if seg["complete"]]
    rms = math.sqrt(sum(e * e for e in errors) / len(errors)) if errors else None
    return segments, rms


def results_velocity(runs, axis):
    run = runs["walk"]
    segments, rms = velocity_segments(run, axis)
    return {f"segments": segments, f"rms_error_v{axis}_mps": rms,
            "fell": bool(run["summary"].get("fell"))}


def results_periodicity(runs):
    run = runs["walk"]
    log = run["log"]
    t = log["t"]
    s = run["summary"]
    t_end = s["fall_time_s"] if s.get("fell") and s.get("fall_time_s") is not None else t[-1]
    t_start = t_end - PERIODICITY_WINDOW_S
    events = [i for i in report.step_events(log) if t_start <= t[i] <= t_end]
    # A Poincare section at mid-step: the joint state halfway between two touchdowns.
    mids = []
    for a, b in zip(events, events[1:]):
        t_mid = 0.5 * (t[a] + t[b])
        i = min(range(a, b + 1), key=lambda k: abs(t[k] - t_mid))
        mids.append(i)
    rows = [i for i in range(len(t)) if t_start <= t[i] <= t_end]
    per_joint = {}
    sq_q, sq_qd, sq_rel_q, sq_rel_qd, n_pairs = [], [], [], [], 0
    for side in report.SIDES:
        for joint in report.PORTRAIT_JOINTS:
            q = log[f"q_{side}_{joint}"]
            qd = log[f"qd_{side}_{joint}"]
            dq = [q[mids[k + 2]] - q[mids[k]] for k in range(len(mids) - 2)]
            dqd = [qd[mids[k + 2]] - qd[mids[k]] for k in range(len(mids) - 2)]
            n_pairs = len(dq)
            if not dq or not rows:
                per_joint[f"{side}_{joint}"] = None
                continue
            rom_q = max(q[i] for i in rows) - min(q[i] for i in rows)
            rom_qd = max(qd[i] for i in rows) - min(qd[i] for i in rows)
            rms_q = math.sqrt(sum(d * d for d in dq) / len(dq))
            rms_qd = math.sqrt(sum(d * d for d in dqd) / len(dqd))
            per_joint[f"{side}_{joint}"] = {
                "rms_q_rad": rms_q, "rms_qd_radps": rms_qd,
                "range_q_rad": rom_q, "range_qd_radps": rom_qd,
                "relative_q": rms_q / rom_q if rom_q > 0 else None,
                "relative_qd": rms_qd / rom_qd if rom_qd > 0 else None}
            sq_q.append(rms_q ** 2)
            sq_qd.append(rms_qd ** 2)
            if rom_q > 0 and rom_qd > 0:
                sq_rel_q.append((rms_q / rom_q) ** 2)
                sq_rel_qd.append((rms_qd / rom_qd) ** 2)
    step_times = [t[b] - t[a] for a, b in zip(events, events[1:])]
    strides = [step_times[k] + step_times[k + 1] for k in range(len(step_times) - 1)]
    stride_mean = report.mean(strides)
    stride_std = (math.sqrt(sum((x - stride_mean) ** 2 for x in strides) / len(strides))
                  if strides else None)
    i0, i1 = rows[0], rows[-1]
    span = t[i1] - t[i0]
    rms = lambda values: math.sqrt(sum(values) / len(values)) if values else None  # noqa: E731
    return {
        "window_s": [t_start, t_end],
        "steps_in_window": len(events),
        "stride_pairs": n_pairs,
        "periodicity_q_rms_rad": rms(sq_q),
        "periodicity_qd_rms_radps": rms(sq_qd),
        "periodicity_q_relative": rms(sq_rel_q),
        "periodicity_qd_relative": rms(sq_rel_qd),
        "per_joint": per_joint,
        "stride_time_mean_s": stride_mean,
        "stride_time_std_s": stride_std,
        "mean_vx_mps_in_window": (log["base_x"][i1] - log["base_x"][i0]) / span if span > 0
        else None,
        "mean_vy_mps_in_window": (log["base_y"][i1] - log["base_y"][i0]) / span if span > 0
        else None,
        "cmd_vx_mps": log["cmd_vx"][rows[-1]],
        "fell": bool(s.get("fell")),
    }


def window_error(run, window):
    """Mean lateral ||e|| over the touchdowns in [t0, t1], and their count; None if not reached."""
    t0, t1 = window
    log = run["log"]
    if not reached(run, t1):
        return None, 0
    errors = [log["lateral_error"][i] for i in report.step_events(log)
              if t0 <= log["t"][i] <= t1]
    return report.mean(errors), len(errors)


def results_adaptation(runs):
    out = {}
    for tag, name in (("off", "regulator-off"), ("on", "regulator-on")):
        run = runs[name]
        for label, window in ADAPTATION_WINDOWS.items():
            value, count = window_error(run, window)
            out[f"error_{tag}_{label}"] = value
            out[f"steps_{tag}_{label}"] = count
        out[f"fell_{tag}"] = bool(run["summary"].get("fell"))
        out[f"fall_time_{tag}_s"] = run["summary"].get("fall_time_s")
    out["windows_s"] = {k: list(v) for k, v in ADAPTATION_WINDOWS.items()}
    out["paper_error_on_40s"] = PAPER_ADAPTATION["error_on_40s"]
    out["paper_error_on_240s"] = PAPER_ADAPTATION["error_on_240s"]
    for label in ADAPTATION_WINDOWS:
        off, on = out[f"error_off_{label}"], out[f"error_on_{label}"]
        out[f"on_below_off_{label}"] = (on < off) if off is not None and on is not None else None
        out[f"reduction_{label}_percent"] = (100.0 * (1.0 - on / off)
                                             if off and on is not None else None)
    return out


# ---------------------------------------------------------------------------------------------
# The adaptation figure (optional: needs matplotlib).

def plot_adaptation(runs, out_path):
    plt, np, note = load_pyplot("comparison")
    if note:
        return note
    fig, ax = plt.subplots(figsize=(11, 5))
    for name, color in (("regulator-off", "tab:red"), ("regulator-on", "tab:blue")):
        log = runs[name]["log"]
        events = report.step_events(log)
        if not events:
            continue
        te = np.asarray(log["t"])[events]
        err = np.asarray(log["lateral_error"])[events]
        ax.plot(te, err, ".", ms=2, color=color, alpha=0.25)
        ax.plot(te, report.moving_average(np, te, err, 10.0), color=color, lw=1.6,
                label=f"{runs[name]['spec']['label']}: 10 s moving mean of ||e||")
        if runs[name]["summary"].get("fell"):
            ax.axvline(runs[name]["summary"]["fall_time_s"], color=color, ls=":",
                       label=f"{name} fell")
    for label, (t0, t1) in ADAPTATION_WINDOWS.items():
        ax.axvspan(t0, t1, color="0.85", zorder=0)
    ax.plot([40.0, 240.0], [PAPER_ADAPTATION["error_on_40s"], PAPER_ADAPTATION["error_on_240s"]],
            "k*", ms=12, label="paper (simulation, regulator on): 0.10, 0.06")
    ax.set_title("Lateral pre-impact error ||e||, frontal regulator off vs on "
                 "(grey: the 10 s windows)")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("||e|| (m, m/s)")
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    report.save_figure(plt, fig, out_path)
    return None


# ---------------------------------------------------------------------------------------------
# `lipwalk experiment robustness`: no logged runs; experiment.json holds each push trial and each
# mismatch / terrain walk (the runner's summary numbers), and every aggregate is computed here.

def results_robustness(manifest):
    push = manifest["push"]
    survival = {}
    largest_all, largest_any = {}, {}
    for direction in push["directions"]:
        rows = []
        for impulse in push["impulses_Ns"]:
            cell = [t for t in manifest["push_trials"]
                    if t["direction"] == direction and t["impulse_Ns"] == impulse]
            survived = sum(1 for t in cell if not t["fell"])
            phases_fell = [t["push_phase"] for t in cell if t["fell"]]
            rows.append({"impulse_Ns": impulse, "trials": len(cell), "survived": survived,
                         "rate": survived / len(cell) if cell else None,
                         "fell_at_push_phase": phases_fell})
        survival[direction] = rows
        # Largest level whose every trial (and every lower level's) survived.
        best = None
        for row in rows:
            if row["trials"] and row["survived"] == row["trials"]:
                best = row["impulse_Ns"]
            else:
                break
        largest_all[direction] = best
        any_ok = [t["impulse_Ns"] for t in manifest["push_trials"]
                  if t["direction"] == direction and not t["fell"]]
        largest_any[direction] = max(any_ok) if any_ok else None

    cases = {}
    for run in manifest["cases"]:
        entry = cases.setdefault(run["name"], {"group": run["group"], "label": run["label"]})
        mean_vx = run["mean_vx_mps"]
        key = "regulator_on" if run["frontal_regulator"] else "regulator_off"
        entry[key] = {
            "fell": run["fell"], "fall_time_s": run["fall_time_s"],
            "mean_vx_mps": mean_vx,
            "speed_error_mps": (mean_vx - run["cmd_vx_mps"]) if mean_vx is not None else None,
            "mean_vy_mps": run["mean_vy_mps"],
            "lateral_error": run["mean_lateral_error_after_10s"],
            "steps": run["steps"],
            "safety": run["safety"]}
    failing = [name for name, c in cases.items()
               if any(c.get(k, {}).get("fell") for k in ("regulator_on", "regulator_off"))]
    return {"seed": manifest["seed"], "quick": manifest["quick"], "push_setup": push,
            "survival": survival, "largest_survived_all_trials_Ns": largest_all,
            "largest_survived_any_trial_Ns": largest_any,
            "anchor_Ns": ROBUSTNESS_ANCHOR_NS, "cases": cases, "failing_cases": failing,
            "skipped_cases": manifest.get("skipped_cases", [])}


def plot_robustness(results, out_path):
    plt, _, note = load_pyplot("survival")
    if note:
        return note
    fig, ax = plt.subplots(figsize=(8, 4.5))
    styles = {"+x": ("tab:blue", "o"), "-x": ("tab:green", "s"), "+y": ("tab:red", "^"),
              "-y": ("tab:orange", "v")}
    for direction, rows in results["survival"].items():
        color, marker = styles.get(direction, ("k", "x"))
        ax.plot([r["impulse_Ns"] for r in rows], [100.0 * (r["rate"] or 0.0) for r in rows],
                marker=marker, color=color, label=f"push {direction}")
    ax.axvline(ROBUSTNESS_ANCHOR_NS["sagittal"], color="tab:blue", ls=":",
               label="anchor: Digit study, 15 N*s sagittal")
    ax.axvline(ROBUSTNESS_ANCHOR_NS["lateral"], color="tab:red", ls=":",
               label="anchor: Digit study, 7.5 N*s lateral")
    trials = results["push_setup"]["trials_per_level"]
    ax.set_title(f"Push recovery at {results['push_setup']['vx_mps']} m/s: survival over "
                 f"{trials} trials per level (0.1 s pulses, random gait phase)", fontsize=10)
    ax.set_xlabel("impulse on the torso (N*s)")
    ax.set_ylabel("survived (%)")
    ax.set_ylim(-5, 105)
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    report.save_figure(plt, fig, out_path)
    return None


def write_robustness_report(exp_dir, manifest, results):
    push = results["push_setup"]
    lines = ["# Experiment robustness", "", manifest["description"], "",
             f"Reproduce: `lipwalk experiment robustness --out DIR"
             f"{' --quick' if results['quick'] else ''}` (seed {results['seed']}, "
             f"configs/experiments/robustness-push.yaml and robustness.yaml; the results do not "
             f"depend on --threads).", ""]
    if results["quick"]:
        lines += ["**Quick version** (`--quick`): too few trials for rates; a smoke test.", ""]
    lines += ["## Push recovery", "",
              f"Walking at vx {push['vx_mps']} m/s; a {push['duration_s']} s force pulse on the "
              f"torso (impulse = force x {push['duration_s']} s) starting at a uniformly random "
              f"time in [{push['settle_s']}, {push['settle_s'] + push['phase_window_s']}) s (two "
              f"steps: every gait phase of both stances), survived if no fall in the "
              f"{push['survive_s']} s after it. {push['trials_per_level']} trials per level.", ""]
    directions = list(results["survival"])
    lines += ["| impulse (N*s) | " + " | ".join(f"push {d}: survived" for d in directions) + " |",
              "|---|" + "---|" * len(directions)]
    for i, impulse in enumerate(push["impulses_Ns"]):
        cells = []
        for d in directions:
            row = results["survival"][d][i]
            cells.append(f"{row['survived']}/{row['trials']} ({fmt(100.0 * row['rate'], 0)} %)"
                         if row["trials"] else "-")
        lines.append(f"| {fmt(impulse, 1)} | " + " | ".join(cells) + " |")
    lines += ["", "Largest impulse survived in every trial (and at every lower level): " +
              ", ".join(f"{d}: {fmt(results['largest_survived_all_trials_Ns'][d], 1)} N*s"
                        for d in directions) + ".",
              "Largest impulse survived in at least one trial: " +
              ", ".join(f"{d}: {fmt(results['largest_survived_any_trial_Ns'][d], 1)} N*s"
                        for d in directions) + ".",
              f"Anchor (a Digit simulation study, while stepping): "
              f"{ROBUSTNESS_ANCHOR_NS['sagittal']} N*s sagittal, "
              f"{ROBUSTNESS_ANCHOR_NS['lateral']} N*s lateral.", ""]
    lines += image(exp_dir, "plots/survival_vs_impulse.png", "survival vs impulse")
    if results.get("figure_note"):
        lines += [results["figure_note"], ""]
    lines += ["## Model mismatch and terrain", "",
              "vx 0.2 m/s; speed error = mean vx over the last 10 s minus the command; lateral "
              "||e|| = mean frontal pre-impact error over the steps after 10 s. Each case with "
              "the frontal neural regulator on and off. The mismatch is in the simulated world "
              "only (the controller's model is the nominal one); a slope is a mismatch for the "
              "gravity-aligned LIP and the level swing-foot plan.", "",
              "| case | fell (on / off) | speed error on / off (m/s) | lateral \\|\\|e\\|\\| on / off "
              "| mean vy on / off (m/s) |",
              "|---|---|---|---|---|"]

    def fell_text(run):
        if not run:
            return "-"
        return f"FELL at {fmt(run['fall_time_s'], 1)} s" if run["fell"] else "no"

    for name, c in results["cases"].items():
        on, off = c.get("regulator_on", {}), c.get("regulator_off", {})
        lines.append(
            f"| {name}: {md_escape(c['label'])} | {fell_text(on)} / {fell_text(off)} | "
            f"{fmt(on.get('speed_error_mps'))} / {fmt(off.get('speed_error_mps'))} | "
            f"{fmt(on.get('lateral_error'))} / {fmt(off.get('lateral_error'))} | "
            f"{fmt(on.get('mean_vy_mps'))} / {fmt(off.get('mean_vy_mps'))} |")
    failing = results["failing_cases"]
    lines += ["", "Cases that fell: " + (", ".join(failing) if failing else "none") + ".", ""]
    for skipped in results["skipped_cases"]:
        lines += [f"Not run: {skipped['name']} ({md_escape(skipped['reason'])}).", ""]
    lines += ["The numbers are in `results.json`; every trial and walk is in `experiment.json`.",
              ""]
    with open(os.path.join(exp_dir, "report.md"), "w") as f:
        f.write("\n".join(lines))


# `lipwalk experiment terrain`: no logged runs; experiment.json holds every walk (case, seed,
# whether and when it fell, where it ended, the runner's mean velocity over the last 10 s).

def results_terrain(manifest):
    cases = {}
    for spec in manifest["cases"]:
        runs = [r for r in manifest["runs"] if r["case"] == spec["name"]]
        survived = [r for r in runs if not r["fell"]]
        speeds = [r["mean_vx_mps"] for r in survived if r["mean_vx_mps"] is not None]
        cases[spec["name"]] = {
            "group": spec["group"], "label": spec["label"], "trials": len(runs),
            "survived": len(survived),
            "rate": len(survived) / len(runs) if runs else None,
            "mean_vx_mps": sum(speeds) / len(speeds) if speeds else None,
            "fall_times_s": [r["fall_time_s"] for r in runs if r["fell"]],
            "fall_x_m": [r["end_xy_m"][0] for r in runs if r["fell"]],
            "early_touchdowns_mean": (sum(r["early_touchdowns"] for r in runs) / len(runs)
                                      if runs else None),
            "late_touchdowns_mean": (sum(r["safety"]["late_touchdowns"] for r in runs) / len(runs)
                                     if runs else None)}
    failing = [name for name, c in cases.items() if c["survived"] < c["trials"]]
    return {"seed": manifest["seed"], "quick": manifest["quick"],
            "trials_per_case": manifest["trials_per_case"], "cases": cases,
            "failing_cases": failing}


def plot_terrain(results, out_path):
    plt, _, note = load_pyplot("terrain survival")
    if note:
        return note
    names = list(results["cases"])
    rates = [100.0 * (results["cases"][n]["rate"] or 0.0) for n in names]
    fig, ax = plt.subplots(figsize=(9, 4.5))
    ax.bar(range(len(names)), rates, color="tab:blue")
    ax.set_xticks(range(len(names)))
    ax.set_xticklabels(names, rotation=45, ha="right", fontsize=8)
    ax.set_ylabel("survived 30 s (%)")
    ax.set_ylim(0, 105)
    ax.set_title(f"Blind walking at 0.3 m/s: survival over {results['trials_per_case']} seeds "
                 f"per case", fontsize=10)
    ax.grid(alpha=0.3, axis="y")
    fig.tight_layout()
    report.save_figure(plt, fig, out_path)
    return None


def write_terrain_report(exp_dir, manifest, results):
    lines = ["# Experiment terrain", "", manifest["description"], "",
             f"Reproduce: `lipwalk experiment terrain --out DIR --trials "
             f"{results['trials_per_case']}{' --quick' if results['quick'] else ''}` (seeds "
             f"{results['seed']}.., configs/experiments/terrain.yaml and terrain-cases.yaml; the "
             f"results do not depend on --threads).", ""]
    if results["quick"]:
        lines += ["**Quick version** (`--quick`): one seed, 12 s; a smoke test.", ""]
    lines += ["| case | survived | mean vx of survivors (m/s) | falls at t (s) | falls at x (m) "
              "| early / late touchdowns per walk |", "|---|---|---|---|---|---|"]
    for name, c in results["cases"].items():
        times = ", ".join(fmt(t, 1) for t in c["fall_times_s"][:6]) or "-"
        xs = ", ".join(fmt(x, 2) for x in c["fall_x_m"][:6]) or "-"
        lines.append(f"| {name}: {md_escape(c['label'])} | {c['survived']}/{c['trials']} | "
                     f"{fmt(c['mean_vx_mps'])} | {times} | {xs} | "
                     f"{fmt(c['early_touchdowns_mean'], 1)} / {fmt(c['late_touchdowns_mean'], 1)} |")
    lines += [""] + image(exp_dir, "plots/terrain_survival.png", "survival per terrain case")
    if results.get("figure_note"):
        lines += [results["figure_note"], ""]
    failing = results["failing_cases"]
    lines += ["Cases with a fall: " + (", ".join(failing) if failing else "none") + ".", "",
              "The numbers are in `results.json`; every walk is in `experiment.json`.", ""]
    with open(os.path.join(exp_dir, "report.md"), "w") as f:
        f.write("\n".join(lines))


# `lipwalk experiment envelope`: no logged runs; experiment.json holds every walk of the sweep
# (its command, whether it fell, and the walk runner's heading-frame means over the last 10 s).

def envelope_error(run, axis):
    mean = run.get(f"mean_{axis}_mps" if axis != "yaw_rate" else "mean_yaw_rate_radps")
    cmd = run[f"cmd_{axis}_mps" if axis != "yaw_rate" else "cmd_yaw_rate_radps"]
    return None if mean is None else mean - cmd


def mean_or_none(values):
    values = [v for v in values if v is not None]
    return sum(values) / len(values) if values else None


def results_envelope(manifest):
    directions = {}
    for d in manifest["directions"]:
        name = d["name"]
        axis = ENVELOPE_AXES[name]
        runs = [r for r in manifest["runs"] if r["direction"] == name]
        levels = []
        for level in sorted({r["level"] for r in runs}):
            trials = sorted((r for r in runs if r["level"] == level), key=lambda r: r["trial"])
            walked = [r for r in trials if not r["fell"]]
            first = trials[0]
            levels.append({
                "level": level,
                "command": {"vx_mps": first["cmd_vx_mps"], "vy_mps": first["cmd_vy_mps"],
                            "yaw_rate_radps": first["cmd_yaw_rate_radps"]},
                "trials": len(trials), "walked": len(walked),
                "fell": len(walked) < len(trials),
                "fall_times_s": [r["fall_time_s"] for r in trials if r["fell"]],
                "command_starts_s": [r["command_start_s"] for r in trials],
                # Means over the trials that walked (None if none did).
                "mean": {"vx_mps": mean_or_none(r["mean_vx_mps"] for r in walked),
                         "vy_mps": mean_or_none(r["mean_vy_mps"] for r in walked),
                         "yaw_rate_radps": mean_or_none(r["mean_yaw_rate_radps"] for r in walked)},
                "steady_error": mean_or_none(envelope_error(r, axis) for r in walked),
                "steady_error_vx_mps": mean_or_none(envelope_error(r, "vx") for r in walked),
                "steady_error_vy_mps": mean_or_none(envelope_error(r, "vy") for r in walked),
            })
        # The largest level every trial walked, with every smaller level walked by all too.
        largest = None
        for row in levels:
            if row["fell"]:
                break
            largest = row
        first_fall = next((row for row in levels if row["fell"]), None)
        directions[name] = {
            "label": d["label"], "axis": axis, "unit": ENVELOPE_UNITS[axis],
            "largest_walked": None if largest is None else {
                "level": largest["level"], "command": largest["command"],
                "steady_error": largest["steady_error"],
                "steady_error_vx_mps": largest["steady_error_vx_mps"],
                "steady_error_vy_mps": largest["steady_error_vy_mps"]},
            "first_fall": None if first_fall is None else {
                "level": first_fall["level"], "command": first_fall["command"],
                "walked": first_fall["walked"], "trials": first_fall["trials"],
                "fall_times_s": first_fall["fall_times_s"]},
            "max_abs_steady_error_up_to_largest": max(
                (abs(row["steady_error"]) for row in levels
                 if largest and row["level"] <= largest["level"] and
                 row["steady_error"] is not None), default=None),
            "levels": levels,
        }
    return {"quick": manifest["quick"], "hold_s": manifest["hold_s"],
            "trials_per_level": manifest["trials_per_level"],
            "acceleration_limit_mps2": manifest["acceleration_limit_mps2"],
            "yaw_acceleration_limit_radps2": manifest["yaw_acceleration_limit_radps2"],
            "directions": directions}


def plot_envelope(results, out_path):
    plt, _, note = load_pyplot("envelope")
    if note:
        return note
    panels = [("forward / backward", ["forward", "backward"], "vx_mps", "vx (m/s)"),
              ("left / right", ["left", "right"], "vy_mps", "vy (m/s)"),
              ("turning in place", ["turn-left", "turn-right"], "yaw_rate_radps",
               "yaw rate (rad/s)"),
              ("turning at vx 0.5 m/s", ["turn-left-walking", "turn-right-walking"],
               "yaw_rate_radps", "yaw rate (rad/s)")]
    trials = results["trials_per_level"]
    fig, axes = plt.subplots(2, 2, figsize=(10, 8))
    for ax, (title, names, key, label) in zip(axes.flat, panels):
        lo, hi = 0.0, 0.0
        for name in names:
            rows = results["directions"].get(name, {}).get("levels", [])
            every = [r for r in rows if r["walked"] == r["trials"] and r["mean"][key] is not None]
            some = [r for r in rows if 0 < r["walked"] < r["trials"] and
                    r["mean"][key] is not None]
            none = [r for r in rows if r["walked"] == 0]
            ax.plot([r["command"][key] for r in every], [r["mean"][key] for r in every], "o-",
                    color="tab:blue", ms=4)
            ax.plot([r["command"][key] for r in some], [r["mean"][key] for r in some], "s",
                    color="tab:orange", ms=6)
            ax.plot([r["command"][key] for r in none], [0.0] * len(none), "x", color="tab:red",
                    ms=8, mew=2)
            for r in rows:
                lo, hi = min(lo, r["command"][key]), max(hi, r["command"][key])
        ax.plot([lo, hi], [lo, hi], ":", color="gray", label="measured = command")
        ax.plot([], [], "o-", color="tab:blue",
                label=f"all {trials} walked 20 s: mean over the last 10 s")
        if trials > 1:
            ax.plot([], [], "s", color="tab:orange", label="some fell: mean of those that walked")
        ax.plot([], [], "x", color="tab:red", label="all fell (drawn at 0)")
        ax.set_title(title, fontsize=10)
        ax.set_xlabel(f"command {label}")
        ax.set_ylabel(f"measured {label}")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper left")
    fig.suptitle("Speed envelope: each command ramped to at the rate limit, then held "
                 f"({trials} start{'s' if trials > 1 else ''} a level)", fontsize=11)
    report.save_figure(plt, fig, out_path)
    return None


def write_envelope_report(exp_dir, manifest, results):
    trials = results["trials_per_level"]
    lines = ["# Experiment envelope", "", manifest["description"], "",
             f"Reproduce: `lipwalk experiment envelope --out DIR"
             f"{' --quick' if results['quick'] else f' --trials {trials}'}` "
             f"(configs/experiments/envelope.yaml; the "
             f"results do not depend on --threads). Rate limits: "
             f"{results['acceleration_limit_mps2']} m/s^2, "
             f"{results['yaw_acceleration_limit_radps2']} rad/s^2; hold {results['hold_s']} s; "
             + (f"{trials} walks a level (trial k: the command starts k / {trials} of a step "
                f"later, sim.seed + k)." if trials > 1 else "one walk a level."), ""]
    if results["quick"]:
        lines += ["**Quick version** (`--quick`): one level per direction, held 4 s; a smoke "
                  "test, not the envelope.", ""]
    lines += ["| direction | largest command every trial walked (all smaller too) | its steady "
              "error | first level with a fall |", "|---|---|---|---|"]
    for name, d in results["directions"].items():
        largest, fall = d["largest_walked"], d["first_fall"]
        if largest:
            cmd = largest["command"]
            walked = (f"vx {fmt(cmd['vx_mps'], 2)}, vy {fmt(cmd['vy_mps'], 2)}, yaw "
                      f"{fmt(cmd['yaw_rate_radps'], 2)}")
            error = f"{fmt(largest['steady_error'])} {d['unit']}"
        else:
            walked, error = "none", "-"
        fell = (f"level {fmt(fall['level'], 2)}: walked {fall['walked']}/{fall['trials']}, fell at "
                f"{', '.join(fmt(t, 1) for t in fall['fall_times_s'])} s" if fall
                else "none in the sweep")
        lines.append(f"| {name} ({md_escape(d['label'])}) | {walked} | {error} | {fell} |")
    lines += ["", "Steady error: mean over the last 10 s of the hold (heading frame for "
              "velocities; the base's yaw rate) minus the command, averaged over the trials "
              "that walked.", ""]
    lines += image(exp_dir, "plots/envelope.png", "measured vs commanded")
    if results.get("figure_note"):
        lines += [results["figure_note"], ""]
    lines += ["## Every level", "",
              "Steady errors of the other velocity components are in `results.json`.", "",
              "| direction | level | walked | falls at | steady error |", "|---|---|---|---|---|"]
    for name, d in results["directions"].items():
        for row in d["levels"]:
            falls = ", ".join(fmt(t, 1) + " s" for t in row["fall_times_s"]) or "-"
            error = (fmt(row["steady_error"]) + " " + d["unit"]
                     if row["steady_error"] is not None else "-")
            lines.append(f"| {name} | {fmt(row['level'], 2)} | {row['walked']}/{row['trials']} | "
                         f"{falls} | {error} |")
    lines += ["", "The numbers are in `results.json`; every walk is in `experiment.json`.", ""]
    with open(os.path.join(exp_dir, "report.md"), "w") as f:
        f.write("\n".join(lines))


def write_sweep_results(exp_dir, manifest, results, plot, plot_name, write_page):
    """results.json, the figure (plot(results, path) returns a note if it could not draw) and
    report.md (write_page(exp_dir, manifest, results)) of a sweep experiment."""
    os.makedirs(os.path.join(exp_dir, "plots"), exist_ok=True)
    note = plot(results, os.path.join(exp_dir, "plots", plot_name))
    if note:
        results["figure_note"] = note
    with open(os.path.join(exp_dir, "results.json"), "w") as f:
        json.dump(results, f, indent=2)
        f.write("\n")
    write_page(exp_dir, manifest, results)


def main_robustness(exp_dir, manifest):
    results = {"experiment": "robustness", "description": manifest["description"]}
    results.update(results_robustness(manifest))
    write_sweep_results(exp_dir, manifest, results, plot_robustness, "survival_vs_impulse.png",
                        write_robustness_report)
    print(json.dumps({k: results[k] for k in ("largest_survived_all_trials_Ns",
                                              "largest_survived_any_trial_Ns",
                                              "failing_cases")}, indent=2))
    return 0


def main_terrain(exp_dir, manifest):
    results = {"experiment": "terrain", "description": manifest["description"],
               "paper": PAPER["terrain"]}
    results.update(results_terrain(manifest))
    write_sweep_results(exp_dir, manifest, results, plot_terrain, "terrain_survival.png",
                        write_terrain_report)
    print(json.dumps({name: f"{c['survived']}/{c['trials']}"
                      for name, c in results["cases"].items()}, indent=2))
    return 0


def main_envelope(exp_dir, manifest):
    results = {"experiment": "envelope", "description": manifest["description"],
               "paper": PAPER["envelope"]}
    results.update(results_envelope(manifest))
    write_sweep_results(exp_dir, manifest, results, plot_envelope, "envelope.png",
                        write_envelope_report)
    print(json.dumps({name: d["largest_walked"] for name, d in results["directions"].items()},
                     indent=2))
    return 0


# ---------------------------------------------------------------------------------------------
# The Markdown page.

def image(exp_dir, rel, caption):
    if os.path.isfile(os.path.join(exp_dir, rel)):
        return [f"![{caption}]({rel})", ""]
    return [f"({caption}: not drawn; see the messages of `lipwalk experiment`)", ""]


def write_report(exp_dir, manifest, runs, results):
    name = manifest["experiment"]
    lines = [f"# Experiment {name}", "", md_escape(manifest["description"]), "",
             f"Reproduce: `lipwalk experiment {name} --out DIR`"
             + "".join(f" `--set {o}`" for o in manifest.get("overrides", []))
             + f" (configuration `{manifest['config']}`).", "",
             f"Paper: {md_escape(PAPER[name])}.", ""]
    lines += ["## Runs", "", "| run | overrides | simulated (s) | steps | fell | report |",
              "|---|---|---|---|---|---|"]
    for run_name, run in runs.items():
        st = results["runs"][run_name]
        fell = f"yes, at {fmt(st['fall_time_s'], 2)} s" if st["fell"] else "no"
        rep = (f"[{run['spec']['dir']}/report.md]({run['spec']['dir']}/report.md)"
               if os.path.isfile(os.path.join(run["dir"], "report.md")) else "not drawn")
        lines.append(f"| {run_name} | {', '.join(st['overrides']) or '-'} | "
                     f"{fmt(st['duration_s'], 1)} | {st['steps']} | {fell} | {rep} |")
    lines += ["", "## Paper vs ours", ""]
    if name in ("paper-velocity", "paper-lateral"):
        axis = "x" if name == "paper-velocity" else "y"
        lines += [f"Ours: mean base velocity over each segment's last 10 s (or its second half), "
                  "from displacement (the walk runner's summary.json). The paper tracks the "
                  "command (its number is the command).", "",
                  f"| segment (s) | window (s) | paper: command v{axis} (m/s) | "
                  f"ours: mean vx (m/s) | ours: mean vy (m/s) | error v{axis} (m/s) |",
                  "|---|---|---|---|---|---|"]
        for seg in results["segments"]:
            if seg["complete"]:
                ours = (fmt(seg["mean_vx_mps"]), fmt(seg["mean_vy_mps"]),
                        fmt(seg[f"error_v{axis}_mps"]))
            else:
                ours = ("not reached", "not reached", "n/a")
            lines.append(f"| {fmt(seg['t_start_s'], 1)}-{fmt(seg['t_end_s'], 1)} | "
                         f"{fmt(seg['window_start_s'], 1)}-{fmt(seg['t_end_s'], 1)} | "
                         f"{fmt(seg[f'cmd_v{axis}_mps'], 2)} | {ours[0]} | {ours[1]} | "
                         f"{ours[2]} |")
        lines += ["", f"RMS tracking error of v{axis} over the segments: "
                  f"{fmt(results[f'rms_error_v{axis}_mps'])} m/s.", ""]
        lines += image(exp_dir, "walk/plots/velocity.png", "commanded vs measured velocity")
        if name == "paper-lateral":
            lines += image(exp_dir, "walk/plots/footsteps.png", "footsteps")
    elif name == "paper-periodicity":
        w = results["window_s"]
        lines += [f"Window: t = {fmt(w[0], 1)} to {fmt(w[1], 1)} s "
                  f"({results['steps_in_window']} touchdowns). Periodicity: the RMS distance "
                  "between the joint states (hip pitch, hip roll, knee, both legs) sampled at "
                  "mid-step, one stride (two steps) apart; relative: divided by the joint's range "
                  "over the window (0 = a closed orbit).", "",
                  "| quantity | paper | ours |", "|---|---|---|",
                  f"| phase portraits | periodic (closed orbits) | see below |",
                  f"| stride distance, angles (rad RMS) | - | "
                  f"{fmt(results['periodicity_q_rms_rad'], 4)} |",
                  f"| stride distance, velocities (rad/s RMS) | - | "
                  f"{fmt(results['periodicity_qd_rms_radps'], 4)} |",
                  f"| relative to range, angles | - | "
                  f"{fmt(results['periodicity_q_relative'], 4)} |",
                  f"| relative to range, velocities | - | "
                  f"{fmt(results['periodicity_qd_relative'], 4)} |",
                  f"| stride time (s), mean / std | - | {fmt(results['stride_time_mean_s'])} / "
                  f"{fmt(results['stride_time_std_s'], 4)} |",
                  f"| mean vx in the window (m/s; command {fmt(results['cmd_vx_mps'], 2)}) | 0.1 | "
                  f"{fmt(results['mean_vx_mps_in_window'])} |", ""]
        lines += image(exp_dir, "walk/plots/phase_portraits.png", "phase portraits, last 20 s")
    elif name == "paper-adaptation":
        r = results
        lines += ["Ours: mean of the lateral pre-impact error norm ||e|| over the touchdowns in "
                  "a 10 s window centred at 40 s ([35, 45] s) and at 240 s ([235, 245] s); n/a "
                  "if the run fell or ended before the window did.", "",
                  "| lateral \\|\\|e\\|\\| | paper (simulation, regulator on) | ours, regulator "
                  "off | ours, regulator on | on below off |", "|---|---|---|---|---|"]
        for label, paper in (("40s", r["paper_error_on_40s"]),
                             ("240s", r["paper_error_on_240s"])):
            below = r[f"on_below_off_{label}"]
            lines.append(f"| at {label[:-1]} s | {fmt(paper, 2)} | "
                         f"{fmt(r[f'error_off_{label}'])} ({r[f'steps_off_{label}']} steps) | "
                         f"{fmt(r[f'error_on_{label}'])} ({r[f'steps_on_{label}']} steps) | "
                         f"{'n/a' if below is None else ('yes' if below else 'NO')} |")
        lines += ["", f"Fell: regulator off {fmt(r['fell_off'])}, regulator on "
                  f"{fmt(r['fell_on'])}.", ""]
        if results.get("figure_note"):
            lines += [results["figure_note"], ""]
        lines += image(exp_dir, "plots/lateral_error_off_vs_on.png",
                       "lateral error, regulator off vs on")
    lines += ["The numbers are in `results.json`; each run's own plots are in its report.", ""]
    with open(os.path.join(exp_dir, "report.md"), "w") as f:
        f.write("\n".join(lines))


def main(argv):
    if len(argv) != 1:
        print("usage: experiment_results.py EXPERIMENT_DIR", file=sys.stderr)
        return 2
    exp_dir = argv[0]
    manifest_path = os.path.join(exp_dir, "experiment.json")
    if os.path.isfile(manifest_path):
        with open(manifest_path) as f:
            early = json.load(f)
        sweep = {"robustness": main_robustness, "envelope": main_envelope,
                 "terrain": main_terrain}.get(
            early.get("experiment"))
        if sweep:
            try:
                return sweep(exp_dir, early)
            except (KeyError, TypeError, ValueError) as e:
                print(f"experiment_results.py: error: '{manifest_path}' is malformed: {e!r}",
                      file=sys.stderr)
                return 2
    try:
        manifest, runs = load_runs(exp_dir)
    except InputError as e:
        print(f"experiment_results.py: error: {e}", file=sys.stderr)
        return 2
    name = manifest["experiment"]
    if name == "paper-velocity":
        numbers = results_velocity(runs, "x")
    elif name == "paper-lateral":
        numbers = results_velocity(runs, "y")
    elif name == "paper-periodicity":
        numbers = results_periodicity(runs)
    elif name == "paper-adaptation":
        numbers = results_adaptation(runs)
        os.makedirs(os.path.join(exp_dir, "plots"), exist_ok=True)
        note = plot_adaptation(runs, os.path.join(exp_dir, "plots",
                                                  "lateral_error_off_vs_on.png"))
        if note:
            numbers["figure_note"] = note
    else:
        print(f"experiment_results.py: error: unknown experiment '{name}' in experiment.json",
              file=sys.stderr)
        return 2
    results = {"experiment": name, "description": manifest["description"],
               "paper": PAPER[name],
               "runs": {run_name: run_status(run) for run_name, run in runs.items()}}
    results.update(numbers)
    with open(os.path.join(exp_dir, "results.json"), "w") as f:
        json.dump(results, f, indent=2, sort_keys=False)
        f.write("\n")
    write_report(exp_dir, manifest, runs, results)
    print(json.dumps({k: v for k, v in results.items()
                      if k not in ("runs", "segments", "per_joint", "description", "paper")},
                     indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
