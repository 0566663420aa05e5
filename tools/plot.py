#!/usr/bin/python3
"""Figures of one run of `cmpc run`, from DIR/log.csv and DIR/summary.json (DESIGN.md formats).

Usage: /usr/bin/python3 tools/plot.py DIR [--out OUTDIR] [--torque-limit NM] [--speed-limit RADPS] [--quiet]

Writes OUTDIR (default DIR/plots) with one PNG per figure of the paper it mirrors:
  velocity.png         commanded and actual velocity, gaits shaded         (paper Fig. 10)
  orientation.png      roll, pitch, yaw: true and estimated                (Figs. 6, 7)
  forces.png           MPC forces per foot, scheduled stance shaded        (Fig. 9)
  joints.png           joint angles, speeds and torques against limits     (Fig. 8)
  yaw_rate.png         commanded and actual yaw rate, heading              (Fig. 5)
  mpc_solve_times.png  histogram of MPC solve times (DIR/mpc_times.csv)    (Fig. 4)
  path.png             the trunk's path seen from above
Joint limits: --torque-limit/--speed-limit, else summary.json "limits", else robots/cheetah3.yaml.
Exit status: 0 written, 2 missing or malformed log, 1 anything else (e.g. no matplotlib).
Run it with Debian's /usr/bin/python3 (python3-matplotlib); another python3 may lack matplotlib.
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
FIGURES = ["velocity", "orientation", "forces", "joints", "yaw_rate", "mpc_solve_times", "path"]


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
    numeric = [i for i in range(width) if i != gait_col]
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
    log["gait"] = [row[gait_col] for row in body]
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
    """(torque N m, speed rad/s) from robots/cheetah3.yaml next to this script, or the defaults."""
    here = os.path.dirname(os.path.abspath(__file__))
    limits = {"joint_torque_limit_Nm": 250.0, "joint_velocity_limit_radps": 21.0}
    try:
        with open(os.path.join(here, "..", "robots", "cheetah3.yaml")) as f:
            for line in f:
                m = re.match(r"\s*(joint_torque_limit_Nm|joint_velocity_limit_radps)\s*:\s*([0-9.eE+-]+)", line)
                if m:
                    limits[m.group(1)] = float(m.group(2))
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
    import numpy as np
    m = np.asarray(mask) > 0.5
    edges = np.flatnonzero(np.diff(np.concatenate(([0], m.astype(int), [0]))))
    for k, (a, b) in enumerate(zip(edges[0::2], edges[1::2])):
        ax.axvspan(t[a], t[min(b, len(t) - 1)], color=color, alpha=0.25, lw=0, label=label if k == 0 else None)


def heading_velocity(log):
    import numpy as np
    c, s = np.cos(log["yaw_rad"]), np.sin(log["yaw_rad"])
    return c * log["vx_mps"] + s * log["vy_mps"], -s * log["vx_mps"] + c * log["vy_mps"]


def new_figure(plt, rows, cols, title, sharex=True):
    fig, axes = plt.subplots(rows, cols, figsize=FIG_SIZE_IN, dpi=FIG_DPI, sharex=sharex, squeeze=False)
    fig.suptitle(title, fontsize=13)
    return fig, axes


def fig_velocity(plt, log, name):
    t = log["t_s"]
    vx, vy = heading_velocity(log)
    spans = gait_spans(t, log["gait"])
    fig, ax = new_figure(plt, 2, 1, f"{name}: commanded and actual velocity, heading frame (cf. paper Fig. 10)")
    for a, cmd, act, label in ((ax[0][0], log["cmd_vx_mps"], vx, "forward $v_x$"),
                               (ax[1][0], log["cmd_vy_mps"], vy, "lateral $v_y$")):
        shade_gaits(a, spans, label=a is ax[0][0])
        lines = a.plot(t, act, color="tab:blue", lw=1.2, label="actual")
        lines += a.plot(t, cmd, color="black", lw=1.5, ls="--", label="commanded")
        a.set_ylabel(f"{label} [m/s]")
        a.grid(alpha=0.3)
        if a is ax[1][0]:
            a.legend(handles=lines, loc="upper left", fontsize=9)
    ax[0][0].legend(loc="upper left", ncol=5, fontsize=9, title="gaits shaded", title_fontsize=9)
    ax[1][0].set_xlabel("time [s]")
    return fig


def fig_orientation(plt, log, name):
    import numpy as np
    t = log["t_s"]
    fig, ax = new_figure(plt, 3, 1, f"{name}: trunk orientation, Z-Y-X Euler angles (cf. paper Figs. 6, 7)")
    has_est = all(k in log for k in ("est_roll_rad", "est_pitch_rad", "est_yaw_rad"))
    for a, key, label in zip(ax[:, 0], ("roll", "pitch", "yaw"), ("roll", "pitch", "yaw")):
        true = np.degrees(log[f"{key}_rad"])
        if key == "yaw":
            true = np.degrees(np.unwrap(log["yaw_rad"]))
        a.plot(t, true, color="tab:red", lw=1.2, label="true")
        if has_est:
            est = np.degrees(np.unwrap(log[f"est_{key}_rad"]) if key == "yaw" else log[f"est_{key}_rad"])
            a.plot(t, est, color="tab:gray", lw=1.0, ls="--", label="estimated")
        a.set_ylabel(f"{label} [deg]")
        a.grid(alpha=0.3)
        a.legend(loc="upper left", fontsize=9)
    ax[2][0].set_xlabel("time [s]")
    return fig


def fig_forces(plt, log, name):
    t = log["t_s"]
    fig, ax = new_figure(plt, 4, 1, f"{name}: MPC ground reaction forces per foot, world frame (cf. paper Fig. 9)")
    for leg, a in enumerate(ax[:, 0]):
        shade_mask(a, t, log[f"contact_{leg}"], "tab:green", "scheduled stance")
        a.plot(t, log[f"fz_{leg}"], color="tab:blue", lw=1.2, label="$f_z$")
        a.plot(t, log[f"fx_{leg}"], color="tab:orange", lw=0.9, label="$f_x$")
        a.plot(t, log[f"fy_{leg}"], color="tab:purple", lw=0.9, label="$f_y$")
        a.set_ylabel(f"{LEGS[leg]}\n[N]")
        a.grid(alpha=0.3)
    ax[0][0].legend(loc="upper left", ncol=4, fontsize=9)
    ax[3][0].set_xlabel("time [s]")
    return fig


def fig_joints(plt, log, name, torque_limit, speed_limit):
    import numpy as np
    t = log["t_s"]
    fig, ax = new_figure(plt, 3, 4, f"{name}: joint angles, speeds and torques (cf. paper Fig. 8); "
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
            a.grid(alpha=0.3)
            if leg == 0:
                a.set_ylabel(unit)
            if row == 0:
                a.set_title(LEGS[leg], fontsize=10)
            if row == 2:
                a.set_xlabel("time [s]")
    ax[0][0].legend(loc="lower left", fontsize=8)
    ax[1][0].legend(loc="lower left", fontsize=8)
    return fig


def fig_yaw_rate(plt, log, name):
    import numpy as np
    t = log["t_s"]
    fig, ax = new_figure(plt, 2, 1, f"{name}: turning, yaw rate and heading (cf. paper Fig. 5)")
    shade_gaits(ax[0][0], gait_spans(t, log["gait"]))
    ax[0][0].plot(t, np.degrees(log["wz_radps"]), color="tab:blue", lw=1.2, label="actual")
    ax[0][0].plot(t, log["cmd_yaw_rate_dps"], color="black", ls="--", lw=1.5, label="commanded")
    ax[0][0].set_ylabel("yaw rate [deg/s]")
    ax[0][0].legend(loc="upper left", ncol=4, fontsize=9)
    cmd_yaw = log["yaw_rad"][0] + np.concatenate(([0.0], np.cumsum(np.radians(log["cmd_yaw_rate_dps"][:-1])
                                                                    * np.diff(t))))
    ax[1][0].plot(t, np.degrees(np.unwrap(log["yaw_rad"])), color="tab:red", lw=1.2, label="actual heading")
    ax[1][0].plot(t, np.degrees(cmd_yaw), color="black", ls="--", lw=1.2, label="integrated command")
    ax[1][0].set_ylabel("heading (yaw) [deg]")
    ax[1][0].set_xlabel("time [s]")
    ax[1][0].legend(loc="upper left", fontsize=9)
    for a in ax[:, 0]:
        a.grid(alpha=0.3)
    return fig


def load_mpc_times(path):
    """Wall-clock MPC update times [us] from DIR/mpc_times.csv (t_s,mpc_solve_us), or None."""
    import numpy as np
    try:
        data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    except (OSError, ValueError):
        return None
    return data[:, 1] if data.size else np.zeros(0)


def fig_solve_times(plt, log, summary, name, times_us=None):
    import numpy as np
    fig, ax = new_figure(plt, 1, 1, f"{name}: MPC update time, build + solve (cf. paper Fig. 4)", sharex=False)
    a = ax[0][0]
    # mpc_times.csv has every update; older runs (and --timing-in-log) have them in log.csv
    us = times_us if times_us is not None and times_us.size else log["mpc_solve_us"]
    us = us[us > 0]
    if us.size:
        # log-spaced bins: the bulk and the rare slow updates (preemption) both stay visible
        lo, hi = max(float(us.min()), 0.1), float(us.max())
        bins = np.logspace(math.log10(lo), math.log10(max(hi, lo * 1.01)), 60)
        a.hist(us, bins=bins, color="tab:blue", alpha=0.8, label=f"{us.size} updates")
        a.set_xscale("log")
        stats = (summary.get("mpc") or {}).get("solve_us") or {}
        for key, color in (("median", "black"), ("p99", "tab:red")):
            value = stats.get(key)
            if value is None:
                value = float(np.median(us)) if key == "median" else float(np.percentile(us, 99))
            a.axvline(value, color=color, ls="--", label=f"{key} {value:.0f} us")
        a.legend(loc="upper right", fontsize=10)
    else:
        a.text(0.5, 0.5, "no MPC timings (mpc_times.csv missing or empty)", ha="center", va="center",
               transform=a.transAxes, fontsize=14)
    a.set_xlabel("MPC update time [us] (log scale)")
    a.set_ylabel("count")
    a.grid(alpha=0.3)
    return fig


def fig_path(plt, log, name):
    import numpy as np
    fig, ax = new_figure(plt, 1, 1, f"{name}: trunk path seen from above", sharex=False)
    a = ax[0][0]
    x, y = log["x_m"], log["y_m"]
    a.plot(x, y, color="tab:blue", lw=1.5, label="trunk COM")
    step = max(1, len(x) // 25)
    a.quiver(x[::step], y[::step], np.cos(log["yaw_rad"][::step]), np.sin(log["yaw_rad"][::step]), color="tab:gray",
             angles="xy", scale=25, width=0.003, label="heading")
    a.plot(x[0], y[0], "go", label="start")
    a.plot(x[-1], y[-1], "rs", label="end")
    a.set_aspect("equal", adjustable="datalim")
    a.set_xlabel("x [m]")
    a.set_ylabel("y [m]")
    a.grid(alpha=0.3)
    a.legend(loc="best", fontsize=9)
    return fig


def main(argv):
    p = argparse.ArgumentParser(description="PNG figures of a cmpc run (DIR/log.csv, DIR/summary.json)")
    p.add_argument("dir", help="a run's output folder")
    p.add_argument("--out", help="where the PNGs go (default DIR/plots)")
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
    try:
        log = load_log(os.path.join(a.dir, "log.csv"))
    except BadLog as e:
        print(f"plot: bad input: {e}", file=sys.stderr)
        return 2
    summary = load_summary(os.path.join(a.dir, "summary.json"))
    name = summary.get("scenario") or os.path.basename(os.path.normpath(a.dir))
    limits = summary.get("limits") or {}
    file_torque, file_speed = robot_file_limits()
    torque = a.torque_limit or limits.get("joint_torque_limit_Nm") or limits.get("joint_torque_Nm") or file_torque
    speed = a.speed_limit or limits.get("joint_velocity_limit_radps") or limits.get("joint_velocity_radps") or file_speed
    out = a.out or os.path.join(a.dir, "plots")
    os.makedirs(out, exist_ok=True)
    plt.rcParams.update({"axes.titlesize": 10, "axes.labelsize": 10})
    makers = {
        "velocity": lambda: fig_velocity(plt, log, name),
        "orientation": lambda: fig_orientation(plt, log, name),
        "forces": lambda: fig_forces(plt, log, name),
        "joints": lambda: fig_joints(plt, log, name, torque, speed),
        "yaw_rate": lambda: fig_yaw_rate(plt, log, name),
        "mpc_solve_times": lambda: fig_solve_times(plt, log, summary, name,
                                                   load_mpc_times(os.path.join(a.dir, "mpc_times.csv"))),
        "path": lambda: fig_path(plt, log, name),
    }
    for fig_name in FIGURES:
        fig = makers[fig_name]()
        fig.tight_layout(rect=(0, 0, 1, 0.96))
        path = os.path.join(out, fig_name + ".png")
        fig.savefig(path, dpi=FIG_DPI)
        plt.close(fig)
        if not a.quiet:
            print(path)
    if a.quiet:
        print(f"plots: {len(FIGURES)} figures in {out}/")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
