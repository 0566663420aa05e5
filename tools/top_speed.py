#!/usr/bin/python3
"""Top speed per gait: the fastest commanded speed each gait holds without falling.

Usage: /usr/bin/python3 tools/top_speed.py [--cmpc build/cmpc] [--robot NAME] [--gaits trot,bound,...]
           [--axis vx|vy|yaw] [--speeds 1.0,1.5,...] [--set KEY=VALUE ...] [--out DIR] [--markdown FILE]

For each gait and each speed (ascending) it writes a scenario: stand, switch to the gait at 2 s,
ramp the command to the speed at 0.6 m/s^2 (60 deg/s^2 for yaw), hold it 4 s, and measure the
last 2 s. A speed is held when the robot did not fall, |roll| and |pitch| stayed below 30 deg,
and the window's mean speed is within 10% of the command. The gait's top speed is the highest
speed held; --robot names the robot file (robots/NAME.yaml, default cheetah3). The sweep of a gait stops at its first fall (a speed tracked outside 10% without a
fall does not stop it: bound and gallop track loosely at walking speeds). Extra
--set assignments go to every run (e.g. --set robot_overrides.joint_velocity_limit_radps=30
or --set estimator=ground_truth). Runs are deterministic, so the table is reproducible.
The runs turn the robot's envelope clamp off (a top speed is measured, not the clamp):
tools/envelope.py measures the published limits on 20 noise seeds with these scenarios.
The defaults (build/cmpc, out/top_speed) are in the repository holding this script, so it runs from
any directory.
"""
import argparse
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_SPEEDS = {
    "vx": [0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0],
    "vy": [0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0],
    "yaw": [60, 120, 180, 240, 300, 360, 420, 480],
}
UNITS = {"vx": "m/s", "vy": "m/s", "yaw": "deg/s"}
KEYS = {"vx": "vx_mps", "vy": "vy_mps", "yaw": "yaw_rate_dps"}


def scenario_text(gait, axis, speed, robot="cheetah3"):
    accel = 60.0 if axis == "yaw" else 0.6
    ramp_s = max(0.5, abs(speed) / accel)
    end_s = 2.5 + ramp_s + 4.0
    key = KEYS[axis]
    return f"""name: top_{gait}_{axis}_{speed:g}
description: "{gait} at {speed:g} {UNITS[axis]} ({axis})"
robot: {robot}
duration_s: {end_s:.2f}
seed: 1
estimator: kalman
initial: lying
commands:
  - {{t_s: 0.0, gait: stand}}
  - {{t_s: 2.0, gait: {gait}}}
  - {{t_s: 2.5, {key}: {speed:g}, ramp_s: {ramp_s:.2f}}}
expect:
  no_fall: true
  max_abs_roll_deg: 30
  max_abs_pitch_deg: 30
  windows:
    - {{from_s: {end_s - 2.0:.2f}, to_s: {end_s:.2f}, {key}: [{0.9 * speed:g}, {1.1 * speed:g}]}}
controller_overrides:
  transitions.envelope_clamp: false   # measuring beyond the robot's envelope
"""


def run(cmpc, gait, axis, speed, sets, out_dir, robot="cheetah3"):
    os.makedirs(out_dir, exist_ok=True)
    path = os.path.join(out_dir, f"{gait}_{axis}_{speed:g}.yaml")
    with open(path, "w") as f:
        f.write(scenario_text(gait, axis, speed, robot))
    run_dir = os.path.join(out_dir, f"{gait}_{axis}_{speed:g}")
    cmd = [cmpc, "run", path, "--out", run_dir, "--log-hz", "50"]
    for s in sets:
        cmd += ["--set", s]
    proc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if proc.returncode == 2:
        sys.exit(f"top_speed.py: {path}: bad input:\n{proc.stderr}")
    with open(os.path.join(run_dir, "summary.json")) as f:
        s = json.load(f)
    window = s["windows"][0] if s.get("windows") else {}
    return {
        "held": proc.returncode == 0,
        "fell": s["fell"],
        "mean": window.get(KEYS[axis]),
        "peak": s.get("peak", {}).get(KEYS[axis]),
        "roll": s["max_abs_roll_deg"],
        "pitch": s["max_abs_pitch_deg"],
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cmpc", default=os.path.join(ROOT, "build", "cmpc"), help="the cmpc binary (default build/cmpc)")
    ap.add_argument("--robot", default="cheetah3", help="the robot (robots/NAME.yaml; default cheetah3)")
    ap.add_argument("--gaits", default="trot,flying_trot,pace,bound,gallop,three_leg")
    ap.add_argument("--axis", choices=sorted(KEYS), default="vx")
    ap.add_argument("--speeds", help="comma-separated ascending speeds (m/s or deg/s)")
    ap.add_argument("--set", action="append", default=[], help="KEY=VALUE for every run (cmpc run --set)")
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "top_speed"), help="run folders (default out/top_speed)")
    ap.add_argument("--markdown", help="also write the table as markdown")
    args = ap.parse_args()
    speeds = [float(v) for v in args.speeds.split(",")] if args.speeds else DEFAULT_SPEEDS[args.axis]
    unit = UNITS[args.axis]
    lines = [f"| gait | top {args.axis} held {unit} | window mean {unit} | peak {unit} | max abs roll deg | max abs pitch deg | fell at {unit} | tracked outside 10% {unit} |",
             "|---|---|---|---|---|---|---|---|"]
    for gait in args.gaits.split(","):
        best, best_result, failed, loose = None, None, "-", []
        for speed in speeds:
            r = run(args.cmpc, gait, args.axis, speed, args.set, args.out, args.robot)
            why = "held" if r["held"] else ("fell" if r["fell"] else "not tracked")
            print(f"{gait:12s} {args.axis} {speed:6g} {unit}: {why:11s} mean {r['mean']} peak {r['peak']} "
                  f"roll {r['roll']:.1f} pitch {r['pitch']:.1f}", flush=True)
            if r["fell"]:
                failed = f"{speed:g}"
                break
            if not r["held"]:
                loose.append(f"{speed:g}")
            if r["held"]:
                best, best_result = speed, r
        if best is None:
            lines.append(f"| {gait} | none | - | - | - | - | {failed} | {', '.join(loose) or '-'} |")
        else:
            b = best_result
            f = ".0f" if args.axis == "yaw" else ".2f"
            lines.append(f"| {gait} | {best:g} | {b['mean']:{f}} | {b['peak']:{f}} | {b['roll']:.1f} | {b['pitch']:.1f} | {failed} | {', '.join(loose) or '-'} |")
    table = "\n".join(lines) + "\n"
    print("\n" + table)
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(table)


if __name__ == "__main__":
    main()
