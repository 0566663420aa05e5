#!/usr/bin/python3
"""Figures of one run of `cmpc run`, from DIR/log.csv, DIR/summary.json and DIR/mpc_times.csv
(formats: docs/visualisation.md).

Usage: /usr/bin/python3 tools/plot.py DIR [--out OUTDIR] [--format png|pdf|svg]
                                          [--torque-limit NM] [--speed-limit RADPS] [--quiet]

Writes OUTDIR (default DIR/plots) with one file per figure, most mirroring a figure of the paper:
  velocity          commanded and actual velocity, gaits shaded                  (paper Fig. 10)
  orientation       roll, pitch, yaw: true and estimated                         (Figs. 6, 7)
  height            trunk height with the terrain under it; height above it, flight phases
  estimation_error  estimate minus truth: velocity, height, orientation
  forces            MPC forces per foot, scheduled stance and the start-up shaded (Fig. 9)
  joints            joint angles, speeds and torques against limits              (Fig. 8)
  yaw_rate          commanded and actual yaw rate, heading                       (Fig. 5)
  mpc_solve_times   histogram of MPC update times (DIR/mpc_times.csv)            (Fig. 4)
  path              the trunk's path seen from above
Pushes (summary.json "disturbances") are marked on every time plot and on the path.
Joint limits: --torque-limit/--speed-limit, else summary.json "limits", else robots/cheetah3.yaml.
A log written at less than 50 rows per second (a sweep's runs: 10 Hz) gets a warning.
Exit status: 0 written, 2 missing or malformed log, 1 anything else (e.g. no matplotlib).
Run it with Debian's /usr/bin/python3 (python3-matplotlib); another python3 may lack matplotlib.
Works from any directory.
"""
import argparse
import csv
import json
import math
import os
import re
import sys

FIG_SIZE_IN = (11.0, 7.0)   # at FIG_DPI: every PNG is 1100 x 700 pixels
FIG_DPI = 100
LEGS = ["front right", "front left", "hind right", "hind left"]
JOINTS = ["ab/ad", "hip", "knee"]
GAIT_COLORS = {"stand": "#dddddd", "trot": "#cfe3ff", "flying_trot": "#b8f0c8", "pace": "#ffe0b3",
               "bound": "#f5c6cb", "pronk": "#e2cff5", "gallop": "#fff3a6", "three_leg": "#c9f1f1"}
REQUIRED = (["t_s", "gait", "cmd_vx_mps", "cmd_vy_mps", "cmd_yaw_rate_dps", "x_m", "y_m", "z_m", "roll_rad",
             "pitch_rad", "yaw_rad", "vx_mps", "vy_mps", "wz_radps", "mpc_solve_us"]
            + [f"{p}{i}" for p in ("contact_", "fx_", "fy_", "fz_") for i in range(4)]
            + [f"{p}{j}" for p in ("q_", "dq_", "tau_") for j in range(12)])
FIGURES = ["velocity", "orientation", "height", "estimation_error", "forces", "joints", "yaw_rate",
           "mpc_solve_times", "path"]
FORMATS = ("png", "pdf", "svg")
MIN_FULL_RATE_HZ = 50.0     # below this a log cannot show stance phases, forces or swings
PUSH_COLOR = "tab:red"
STARTUP_COLOR = "#999999"


class BadLog(Exception):
    """A missing or malformed log.csv (exit 2)."""


def load_log(path):
    """Columns of log.csv as numpy arrays (gait as a list of names)."""
    import numpy as np
    if not os.path.isfile(path):
        raise BadLog(f"{path}: no such file (run `cmpc run SCENARIO --out DIR` first)")
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise BadLog(f"{path}: empty file, expected a header line and rows")
    header = rows[0]
    missing = [c for c in REQUIRED if c not in header]
    if missing:
        raise BadLog(f"{path}: not a cmpc log.csv: missing column(s) {', '.join(missing[:6])}"
                     + (" ..." if len(missing) > 6 else ""))
    body = rows[1:]
    if len(body) < 2:
        raise BadLog(f"{path}: {len(body)} data row(s), expected at least 2")
    width = len(header)
    gait_col = header.index("gait")
    names = [i for i in (gait_col, header.index("guard_gait") if "guard_gait" in header else None) if i is not None]
    numeric = [i for i in range(width) if i not in names]
    values = []
    for n, row in enumerate(body, start=2):
        if len(row) != width:
            raise BadLog(f"{path}: line {n} has {len(row)} fields, the header has {width}")
        try:
            values.append([float(row[i]) for i in numeric])
        except ValueError as e:
            raise BadLog(f"{path}: line {n}: {e}") from None
    table = np.array(values, dtype=float)
    log = {header[i]: table[:, k] for k, i in enumerate(numeric)}
    for i in names:  # gait names
        log[header[i]] = [row[i] for row in body]
    if not np.all(np.diff(log["t_s"]) > 0):
        raise BadLog(f"{path}: t_s does not increase from row to row")
    return log


def load_summary(path):
    if not os.path.isfile(path):
        return {}
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        print(f"plot: warning: {path}: {e}; going on without it", file=sys.stderr)
        return {}


def robot_file_limits():
    """(torque N m, speed rad/s) from robots/cheetah3.yaml next to this script (the largest joint's), or the defaults."""
    here = os.path.dirname(os.path.abspath(__file__))
    limits = {"joint_torque_limit_Nm": 250.0, "joint_velocity_limit_radps": 21.0}
    try:
        with open(os.path.join(here, "..", "robots", "cheetah3.yaml")) as f:
            for line in f:
                # a number or a list [ab/ad, hip, knee]: the largest (the plots draw one line)
                m = re.match(r"\s*(joint_torque_limit_Nm|joint_velocity_limit_radps)\s*:\s*\[?([0-9.eE+, -]+)", line)
                if m:
                    limits[m.group(1)] = max(float(x) for x in m.group(2).split(",") if x.strip())
    except OSError:
        pass
    return limits["joint_torque_limit_Nm"], limits["joint_velocity_limit_radps"]


def gait_spans(t, gaits):
    """[(start, end, gait)] of consecutive equal gait names."""
    spans, start = [], 0
    for i in range(1, len(gaits) + 1):
        if i == len(gaits) or gaits[i] != gaits[start]:
            spans.append((t[start], t[i] if i < len(gaits) else t[-1], gaits[start]))
            start = i
    return spans


def shade_gaits(ax, spans, label=True):
    seen = set()
    for a, b, g in spans:
        ax.axvspan(a, b, color=GAIT_COLORS.get(g, "#eeeeee"), alpha=0.6, lw=0,
                   label=g if label and g not in seen else None)
        seen.add(g)


def shade_mask(ax, t, mask, color, label):
    """Shades the time intervals where mask is true."""
    for k, (a, b) in enumerate(mask_spans(t, mask)):
        ax.axvspan(a, b, color=color, alpha=0.25, lw=0, label=label if k == 0 else None)


def mask_spans(t, mask):
    """[(start, end)] of the time intervals where mask is true."""
    import numpy as np
    m = np.asarray(mask) > 0.5
    edges = np.flatnonzero(np.diff(np.concatenate(([0], m.astype(int), [0]))))
    return [(t[a], t[min(b, len(t) - 1)]) for a, b in zip(edges[0::2], edges[1::2])]


def load_pushes(summary):
    """[(t_s, duration_s, force_N (3 floats), frame)] from summary.json "disturbances" ([] when absent)."""
    pushes = []
    for d in summary.get("disturbances") or []:
        try:
            f = [float(x) for x in d["force_N"]]
            pushes.append((float(d["t_s"]), float(d.get("duration_s", 0.1)), f, str(d.get("frame", "world"))))
        except (KeyError, TypeError, ValueError):
            print(f"plot: warning: summary.json: disturbance {d!r} is not {{t_s, duration_s, force_N: [x, y, z]}}; "
                  "not marked", file=sys.stderr)
    return pushes


def push_text(push):
    t, _, f, frame = push
    mag = math.sqrt(sum(x * x for x in f))
    axis = max(range(3), key=lambda i: abs(f[i]))
    return f"push {mag:.0f} N {'+' if f[axis] >= 0 else '-'}{'xyz'[axis]} ({frame}) at {t:g} s"


def mark_pushes(ax, pushes, label=True, annotate=False):
    """A red band over each push (at least 1 % of the axis wide, so a 0.1 s push shows on a 20 s plot)."""
    if not pushes:
        return
    lo, hi = ax.get_xlim()
    for k, p in enumerate(pushes):
        t, dur = p[0], p[1]
        ax.axvspan(t, t + max(dur, 0.01 * (hi - lo)), color=PUSH_COLOR, alpha=0.35, lw=0, zorder=1.5,
                   label=("push" if len(pushes) == 1 else "pushes") if label and k == 0 else None)
        if annotate:
            ax.annotate(push_text(p).split(" at ")[0], xy=(t + max(dur, 0.01 * (hi - lo)), 0.0),
                        xycoords=("data", "axes fraction"), xytext=(3, 3), textcoords="offset points", ha="left",
                        va="bottom", fontsize=8, color=PUSH_COLOR, zorder=10,
                        bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none", alpha=0.8))
    ax.set_xlim(lo, hi)


def shade_startup(ax, log, label=True):
    """Grey hatching over the start-up (stand-up controller, not the MPC), when the log has standing_up."""
    if "standing_up" not in log:
        return
    for k, (a, b) in enumerate(mask_spans(log["t_s"], log["standing_up"])):
        ax.axvspan(a, b, facecolor="none", edgecolor=STARTUP_COLOR, hatch="///", lw=0,
                   label="start-up (stand-up controller)" if label and k == 0 else None)


def after_startup(log):
    """Boolean mask of the rows after the start-up (all rows when the log has no standing_up)."""
    import numpy as np
    if "standing_up" not in log:
        return np.ones(len(log["t_s"]), dtype=bool)
    return log["standing_up"] < 0.5


def log_rate_hz(log):
    import numpy as np
    dt = float(np.median(np.diff(log["t_s"])))
    return 1.0 / dt if dt > 0 else float("inf")


def heading_velocity(log):
    import numpy as np
    c, s = np.cos(log["yaw_rad"]), np.sin(log["yaw_rad"])
    return c * log["vx_mps"] + s * log["vy_mps"], -s * log["vx_mps"] + c * log["vy_mps"]


class Run:
    """What every figure draws from: the log, summary.json, the pushes and the scenario's name."""

    def __init__(self, log, summary, name):
        self.log, self.summary, self.name = log, summary, name
        self.t = log["t_s"]
        self.pushes = load_pushes(summary)
        rate = log_rate_hz(log)
        self.note = f" [log at {rate:.0f} Hz: undersampled]" if rate < MIN_FULL_RATE_HZ else ""


def new_figure(plt, run, rows, cols, title, sharex=True):
    fig, axes = plt.subplots(rows, cols, figsize=FIG_SIZE_IN, dpi=FIG_DPI, sharex=sharex, squeeze=False)
    fig.suptitle(f"{run.name}: {title}{run.note}", fontsize=13)
    if sharex:
        for a in axes.flat:
            a.set_xlim(run.t[0], run.t[-1])
    return fig, axes


def finish_time_axes(run, axes, legend_axis=None, **legend):
    """Marks the pushes on every time axis (named in the legend of legend_axis), grids them."""
    for i, a in enumerate(axes):
        mark_pushes(a, run.pushes, label=a is legend_axis, annotate=i == 0)
        a.grid(alpha=0.3)
    if legend_axis is not None:
        legend_axis.legend(**legend)


def fig_velocity(plt, run):
    log, t = run.log, run.t
    vx, vy = heading_velocity(log)
    spans = gait_spans(t, log["gait"])
    fig, ax = new_figure(plt, run, 2, 1, "commanded and actual velocity, heading frame (cf. paper Fig. 10)")
    for a, cmd, act, label in ((ax[0][0], log["cmd_vx_mps"], vx, "forward $v_x$"),
                               (ax[1][0], log["cmd_vy_mps"], vy, "lateral $v_y$")):
        shade_gaits(a, spans, label=a is ax[0][0])
        a.plot(t, act, color="tab:blue", lw=1.2, label="actual" if a is ax[1][0] else None)
        a.plot(t, cmd, color="black", lw=1.5, ls="--", label="commanded" if a is ax[1][0] else None)
        a.set_ylabel(f"{label} [m/s]")
    ax[0][0].legend(loc="upper left", ncol=5, fontsize=9, title="gaits shaded", title_fontsize=9)
    finish_time_axes(run, ax[:, 0], ax[1][0], loc="upper left", fontsize=9, ncol=3)
    ax[1][0].set_xlabel("time [s]")
    return fig


def fig_orientation(plt, run):
    import numpy as np
    log, t = run.log, run.t
    fig, ax = new_figure(plt, run, 3, 1, "trunk orientation, Z-Y-X Euler angles (cf. paper Figs. 6, 7)")
    has_est = all(k in log for k in ("est_roll_rad", "est_pitch_rad", "est_yaw_rad"))
    for a, key in zip(ax[:, 0], ("roll", "pitch", "yaw")):
        true = np.degrees(np.unwrap(log["yaw_rad"]) if key == "yaw" else log[f"{key}_rad"])
        a.plot(t, true, color="tab:red", lw=1.2, label="true")
        if has_est:
            est = np.degrees(np.unwrap(log[f"est_{key}_rad"]) if key == "yaw" else log[f"est_{key}_rad"])
            a.plot(t, est, color="tab:gray", lw=1.0, ls="--", label="estimated")
        a.set_ylabel(f"{key} [deg]")
    finish_time_axes(run, ax[:, 0], ax[0][0], loc="upper left", fontsize=9, ncol=3)
    ax[2][0].set_xlabel("time [s]")
    return fig


def fig_height(plt, run):
    """Trunk COM height in the world with the terrain under it, and the height above the terrain."""
    import numpy as np
    log, t = run.log, run.t
    z = log["z_m"]
    ground = log["terrain_z_m"] if "terrain_z_m" in log else np.zeros_like(z)
    fig, ax = new_figure(plt, run, 2, 1, "trunk height and the terrain under it")
    a = ax[0][0]
    shade_gaits(a, gait_spans(t, log["gait"]))
    bottom = min(float(ground.min()), float(z.min())) - 0.05
    a.fill_between(t, bottom, ground, color="#8c6d46", alpha=0.55, lw=0, step="post",
                   label="terrain under the trunk")
    a.plot(t, z, color="tab:blue", lw=1.2, label="trunk COM $z$ (true)")
    if "est_z_m" in log:
        a.plot(t, log["est_z_m"], color="tab:gray", lw=1.0, ls="--", label="estimated")
    top = max(float(z.max()), float(ground.max()), float(log["est_z_m"].max()) if "est_z_m" in log else 0.0)
    a.set_ylim(bottom, top + 0.2 * (top - bottom))  # room for the legend
    a.set_ylabel("world $z$ [m]")
    a.legend(loc="upper left", ncol=6, fontsize=8)
    b = ax[1][0]
    above = z - ground
    contacts = [k for k in (f"true_contact_{i}" for i in range(4)) if k in log]
    if len(contacts) == 4:
        flight = (sum(log[k] for k in contacts) < 0.5) & after_startup(log)  # lying down is not a flight
        shade_mask(b, t, flight, "tab:cyan", "all feet off the ground")
    b.plot(t, above, color="tab:blue", lw=1.2, label="trunk COM above the terrain")
    b.plot(t, log["cmd_body_height_m"], color="black", lw=1.2, ls="--", label="commanded body height")
    b.set_ylabel("height above terrain [m]")
    lo, hi = b.get_ylim()
    b.set_ylim(lo, hi + 0.15 * (hi - lo))
    b.set_xlabel("time [s]")
    finish_time_axes(run, ax[:, 0], b, loc="lower right", fontsize=8, ncol=4)
    return fig


def robust_limit(values, mask):
    """A symmetric y-limit that shows the values in mask (e.g. after the start-up), ignoring rare spikes."""
    import numpy as np
    v = np.abs(values[mask]) if mask.any() else np.abs(values)
    hi = float(np.percentile(v, 99.5)) if v.size else 0.0
    return 1.3 * hi if hi > 0 else 1.0


def fig_estimation_error(plt, run):
    """Estimate minus truth: velocity (world frame), height (world z), orientation (Euler angles)."""
    import numpy as np
    log, t = run.log, run.t
    est = (run.summary.get("estimator") or {})
    kind = est.get("kind", "")
    fig, ax = new_figure(plt, run, 3, 1, "state estimate minus truth" + (f" ({kind} estimator)" if kind else ""))
    needed = [f"est_{k}" for k in ("vx_mps", "vy_mps", "vz_mps", "z_m", "roll_rad", "pitch_rad", "yaw_rad")]
    if not all(k in log for k in needed):
        ax[1][0].text(0.5, 0.5, "no estimate columns (est_*) in log.csv", ha="center", va="center",
                      transform=ax[1][0].transAxes, fontsize=14)
        return fig
    scored = after_startup(log)

    def rms(key, scale=1.0, unit=""):
        v = est.get(key)
        return f", RMS {v * scale:.3g} {unit}".rstrip() if isinstance(v, (int, float)) else ""

    panels = (
        (ax[0][0], "velocity [m/s]", [(log["est_vx_mps"] - log["vx_mps"], "$v_x$", "tab:blue"),
                                      (log["est_vy_mps"] - log["vy_mps"], "$v_y$", "tab:orange"),
                                      (log["est_vz_mps"] - log["vz_mps"], "$v_z$", "tab:green")],
         "world frame" + rms("velocity_rms_error_mps", 1.0, "m/s")),
        (ax[1][0], "height [mm]", [(1e3 * (log["est_z_m"] - log["z_m"]), "$z$", "tab:blue")],
         "trunk COM, world $z$" + rms("height_rms_error_m", 1e3, "mm")),
        (ax[2][0], "orientation [deg]", [
            (np.degrees(log["est_roll_rad"] - log["roll_rad"]), "roll", "tab:blue"),
            (np.degrees(log["est_pitch_rad"] - log["pitch_rad"]), "pitch", "tab:orange"),
            (np.degrees(np.angle(np.exp(1j * (log["est_yaw_rad"] - log["yaw_rad"])))), "yaw", "tab:green")],
         "Z-Y-X Euler angles" + rms("orientation_rms_error_deg", 1.0, "deg")),
    )
    for a, ylabel, series, title in panels:
        shade_startup(a, log, label=a is ax[0][0])
        lim = 0.0
        for values, label, color in series:
            a.plot(t, values, color=color, lw=1.0, label=label)
            lim = max(lim, robust_limit(values, scored))
        a.axhline(0.0, color="black", lw=0.8)
        a.set_ylim(-lim, lim)
        a.set_ylabel(ylabel)
        a.set_title(title, fontsize=9, loc="right")
        a.legend(loc="upper right", ncol=len(series), fontsize=8)
    if kind == "ground_truth":
        ax[1][0].text(0.5, 0.5, "ground-truth estimator: the estimate is the truth", ha="center", va="center",
                      transform=ax[1][0].transAxes, fontsize=13)
    finish_time_axes(run, ax[:, 0], ax[0][0], loc="upper left", fontsize=8, ncol=2)
    ax[0][0].legend(loc="upper left", fontsize=8, ncol=5)
    ax[2][0].set_xlabel("time [s]  (the start-up, hatched, is not part of the RMS figures)")
    return fig


def fig_forces(plt, run):
    log, t = run.log, run.t
    fig, ax = new_figure(plt, run, 4, 1, "MPC ground reaction forces per foot, world frame (cf. paper Fig. 9)")
    scored = after_startup(log)
    for leg, a in enumerate(ax[:, 0]):
        shade_mask(a, t, log[f"contact_{leg}"], "tab:green", "scheduled stance")
        shade_startup(a, log)
        a.plot(t, log[f"fz_{leg}"], color="tab:blue", lw=1.2, label="$f_z$")
        a.plot(t, log[f"fx_{leg}"], color="tab:orange", lw=0.9, label="$f_x$")
        a.plot(t, log[f"fy_{leg}"], color="tab:purple", lw=0.9, label="$f_y$")
        a.set_ylabel(f"{LEGS[leg]}\n[N]")
        if scored.any():  # the y-range of the MPC's forces, not of the start-up's
            lo = min(float(log[f"f{c}_{leg}"][scored].min()) for c in "xyz")
            hi = float(log[f"fz_{leg}"][scored].max())
            pad = 0.08 * (hi - lo + 1.0)
            a.set_ylim(lo - pad, hi + pad)
    finish_time_axes(run, ax[:, 0], ax[0][0], loc="upper left", ncol=6, fontsize=8)
    ax[3][0].set_xlabel("time [s]")
    return fig


def fig_joints(plt, run, torque_limit, speed_limit):
    import numpy as np
    log, t = run.log, run.t
    fig, ax = new_figure(plt, run, 3, 4, f"joint angles, speeds and torques (cf. paper Fig. 8); "
                         f"limits {torque_limit:g} N m, {speed_limit:g} rad/s")
    colors = ["tab:blue", "tab:orange", "tab:green"]
    for leg in range(4):
        for row, (prefix, unit) in enumerate((("q_", "angle [rad]"), ("dq_", "speed [rad/s]"),
                                              ("tau_", "torque [N m]"))):
            a = ax[row][leg]
            for j in range(3):
                a.plot(t, log[f"{prefix}{leg * 3 + j}"], color=colors[j], lw=0.9, label=JOINTS[j])
            limit = speed_limit if prefix == "dq_" else torque_limit if prefix == "tau_" else None
            if limit is not None:
                for s in (1, -1):
                    a.axhline(s * limit, color="red", ls="--", lw=1.0, label="limit" if s > 0 else None)
                peak = max(np.max(np.abs(log[f"{prefix}{leg * 3 + j}"])) for j in range(3))
                a.set_ylim(-1.15 * max(limit, peak), 1.15 * max(limit, peak))
            mark_pushes(a, run.pushes, label=False)
            a.grid(alpha=0.3)
            if leg == 0:
                a.set_ylabel(unit)
            if row == 0:
                a.set_title(LEGS[leg], fontsize=10)
            if row == 2:
                a.set_xlabel("time [s]")
    ax[0][0].legend(loc="lower left", fontsize=8)
    ax[1][0].legend(loc="lower left", fontsize=8)
    if run.pushes:
        fig.text(0.99, 0.005, "red bands: " + "; ".join(push_text(p) for p in run.pushes[:3]), ha="right",
                 va="bottom", fontsize=8, color=PUSH_COLOR)
    return fig


def fig_yaw_rate(plt, run):
    import numpy as np
    log, t = run.log, run.t
    fig, ax = new_figure(plt, run, 2, 1, "turning, yaw rate and heading (cf. paper Fig. 5)")
    shade_gaits(ax[0][0], gait_spans(t, log["gait"]))
    ax[0][0].plot(t, np.degrees(log["wz_radps"]), color="tab:blue", lw=1.2, label="actual")
    ax[0][0].plot(t, log["cmd_yaw_rate_dps"], color="black", ls="--", lw=1.5, label="commanded")
    ax[0][0].set_ylabel("yaw rate [deg/s]")
    cmd_yaw = log["yaw_rad"][0] + np.concatenate(([0.0], np.cumsum(np.radians(log["cmd_yaw_rate_dps"][:-1])
                                                                    * np.diff(t))))
    ax[1][0].plot(t, np.degrees(np.unwrap(log["yaw_rad"])), color="tab:red", lw=1.2, label="actual heading")
    ax[1][0].plot(t, np.degrees(cmd_yaw), color="black", ls="--", lw=1.2, label="integrated command")
    ax[1][0].set_ylabel("heading (yaw) [deg]")
    ax[1][0].set_xlabel("time [s]")
    ax[1][0].legend(loc="upper left", fontsize=9)
    finish_time_axes(run, ax[:, 0], ax[0][0], loc="upper left", ncol=5, fontsize=9)
    return fig


def load_mpc_times(path):
    """Wall-clock MPC update times [us] from DIR/mpc_times.csv (t_s,mpc_solve_us), or None."""
    import numpy as np
    try:
        data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    except (OSError, ValueError):
        return None
    return data[:, 1] if data.size else np.zeros(0)


def log_ticks(lo, hi):
    """Tick positions for a log axis over [lo, hi]: 1-2-5 steps, finer when that gives fewer than 5."""
    for mantissas in ((1, 2, 5), (1, 1.5, 2, 3, 5, 7), (1, 1.2, 1.5, 2, 2.5, 3, 4, 5, 6, 7, 8, 9)):
        ticks = [m * 10.0 ** k for k in range(math.floor(math.log10(lo)) - 1, math.ceil(math.log10(hi)) + 1)
                 for m in mantissas]
        ticks = [x for x in ticks if lo <= x <= hi]
        if len(ticks) >= 5:
            break
    return ticks


def fig_solve_times(plt, run, times_us=None):
    import numpy as np
    from matplotlib.ticker import FixedLocator, FuncFormatter, NullFormatter
    fig, ax = new_figure(plt, run, 1, 1, "MPC update time, build + solve (cf. paper Fig. 4)", sharex=False)
    a = ax[0][0]
    # mpc_times.csv has every update; older runs (and --timing-in-log) have them in log.csv
    us = times_us if times_us is not None and times_us.size else run.log["mpc_solve_us"]
    us = us[us > 0]
    if us.size:
        # log-spaced bins: the bulk and the rare slow updates (preemption) both stay visible
        lo, hi = max(float(us.min()), 0.1), float(us.max())
        hi = max(hi, lo * 1.5)
        bins = np.logspace(math.log10(lo), math.log10(hi), 60)
        a.hist(us, bins=bins, color="tab:blue", alpha=0.8, label=f"{us.size} updates")
        a.set_xscale("log")
        a.set_xlim(lo / 1.1, hi * 1.1)
        a.xaxis.set_major_locator(FixedLocator(log_ticks(lo / 1.1, hi * 1.1)))
        a.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
        a.xaxis.set_minor_formatter(NullFormatter())
        stats = (run.summary.get("mpc") or {}).get("solve_us") or {}
        for key, color in (("median", "black"), ("p99", "tab:red"), ("max", "tab:gray")):
            value = stats.get(key)
            if value is None:
                value = {"median": float(np.median(us)), "p99": float(np.percentile(us, 99)),
                         "max": float(us.max())}[key]
            a.axvline(value, color=color, ls="--" if key != "max" else ":", label=f"{key} {value:.0f} us")
        a.legend(loc="upper right", fontsize=10)
    else:
        a.text(0.5, 0.5, "no MPC timings (mpc_times.csv missing or empty)", ha="center", va="center",
               transform=a.transAxes, fontsize=14)
    a.set_xlabel("MPC update time [us] (log scale)")
    a.set_ylabel("count")
    a.grid(alpha=0.3, which="major")
    return fig


def fig_path(plt, run):
    import numpy as np
    log = run.log
    fig, ax = new_figure(plt, run, 1, 1, "trunk path seen from above", sharex=False)
    a = ax[0][0]
    x, y = log["x_m"], log["y_m"]
    a.plot(x, y, color="tab:blue", lw=1.5, label="trunk COM")
    step = max(1, len(x) // 25)
    a.quiver(x[::step], y[::step], np.cos(log["yaw_rad"][::step]), np.sin(log["yaw_rad"][::step]), color="tab:gray",
             angles="xy", scale=25, width=0.003, label="heading")
    a.plot(x[0], y[0], "go", label="start")
    a.plot(x[-1], y[-1], "rs", label="end")
    span = max(float(np.ptp(x)), float(np.ptp(y)), 0.5)
    for k, (t0, _, f, frame) in enumerate(run.pushes):
        i = min(int(np.searchsorted(run.t, t0)), len(x) - 1)
        fx, fy = f[0], f[1]
        if frame == "body":  # yaw only: the arrow is drawn in the x-y plane
            c, s = math.cos(log["yaw_rad"][i]), math.sin(log["yaw_rad"][i])
            fx, fy = c * f[0] - s * f[1], s * f[0] + c * f[1]
        n = math.hypot(fx, fy)
        if n > 0:
            a.annotate("", xy=(x[i], y[i]), xytext=(x[i] - 0.15 * span * fx / n, y[i] - 0.15 * span * fy / n),
                       arrowprops=dict(arrowstyle="-|>", color=PUSH_COLOR, lw=2))
        a.plot(x[i], y[i], "o", color=PUSH_COLOR, ms=5, label=("push (arrow: its direction)" if k == 0 else None))
    a.set_aspect("equal", adjustable="datalim")
    a.set_xlabel("x [m]")
    a.set_ylabel("y [m]")
    a.grid(alpha=0.3)
    a.legend(loc="best", fontsize=9)
    return fig


def main(argv):
    p = argparse.ArgumentParser(description="Figures of a cmpc run (DIR/log.csv, DIR/summary.json)")
    p.add_argument("dir", help="a run's output folder")
    p.add_argument("--out", help="where the figures go (default DIR/plots)")
    p.add_argument("--format", default="png", choices=FORMATS, help="file format (default png)")
    p.add_argument("--torque-limit", type=float, help="joint torque limit [N m]")
    p.add_argument("--speed-limit", type=float, help="joint speed limit [rad/s]")
    p.add_argument("--quiet", action="store_true", help="print one line instead of every file")
    a = p.parse_args(argv)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        print(f"plot: error: {e}; install Debian's python3-matplotlib and run with /usr/bin/python3",
              file=sys.stderr)
        return 1
    log_path = os.path.join(a.dir, "log.csv")
    try:
        log = load_log(log_path)
    except BadLog as e:
        print(f"plot: bad input: {e}", file=sys.stderr)
        return 2
    summary = load_summary(os.path.join(a.dir, "summary.json"))
    name = summary.get("scenario") or os.path.basename(os.path.normpath(a.dir))
    run = Run(log, summary, name)
    rate = log_rate_hz(log)
    if rate < MIN_FULL_RATE_HZ:
        print(f"plot: warning: {log_path}: one row every {1.0 / rate:.3g} s ({rate:.3g} Hz; a sweep logs its runs "
              f"at 10 Hz): stance phases, forces, swings and solve times are undersampled and the figures will "
              f"mislead; for full-rate figures re-run the scenario with `cmpc run SCENARIO --out DIR` (1000 Hz) "
              f"or --log-hz 250", file=sys.stderr)
    limits = summary.get("limits") or {}
    file_torque, file_speed = robot_file_limits()
    torque = a.torque_limit or limits.get("joint_torque_limit_Nm") or limits.get("joint_torque_Nm") or file_torque
    speed = a.speed_limit or limits.get("joint_velocity_limit_radps") or limits.get("joint_velocity_radps") or file_speed
    out = a.out or os.path.join(a.dir, "plots")
    os.makedirs(out, exist_ok=True)
    plt.rcParams.update({"axes.titlesize": 10, "axes.labelsize": 10, "hatch.color": STARTUP_COLOR,
                         "svg.fonttype": "none"})
    makers = {
        "velocity": lambda: fig_velocity(plt, run),
        "orientation": lambda: fig_orientation(plt, run),
        "height": lambda: fig_height(plt, run),
        "estimation_error": lambda: fig_estimation_error(plt, run),
        "forces": lambda: fig_forces(plt, run),
        "joints": lambda: fig_joints(plt, run, torque, speed),
        "yaw_rate": lambda: fig_yaw_rate(plt, run),
        "mpc_solve_times": lambda: fig_solve_times(plt, run, load_mpc_times(os.path.join(a.dir, "mpc_times.csv"))),
        "path": lambda: fig_path(plt, run),
    }
    for fig_name in FIGURES:
        fig = makers[fig_name]()
        fig.tight_layout(rect=(0, 0.015, 1, 0.96))
        path = os.path.join(out, f"{fig_name}.{a.format}")
        fig.savefig(path, dpi=FIG_DPI)
        plt.close(fig)
        if not a.quiet:
            print(path)
    if a.quiet:
        print(f"plots: {len(FIGURES)} figures ({a.format}) in {out}/")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
