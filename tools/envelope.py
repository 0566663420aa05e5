#!/usr/bin/python3
"""The operating envelope of a robot, measured on many noise seeds (issue 19).

Usage: /usr/bin/python3 tools/envelope.py [--robot NAME] [--gaits trot,bound,...] [--seeds 20]
           [--min-held 19] [--axes vx,back,vy,yaw,height] [--set KEY=VALUE ...] [--jobs J]
           [--out DIR] [--write FILE] [--markdown FILE] [--cmpc build/cmpc]

For each gait and each axis it runs tools/top_speed.py's scenario (stand, switch to the gait at
2 s, ramp the command at 0.6 m/s^2 or 60 deg/s^2, hold 4 s, measure the last 2 s) with the
envelope clamp off, as a `cmpc sweep --vary noise` of --seeds runs: each run has its own
sensor-noise seed, everything else is the same. A run is safe when it survives (no fall) with
|roll| and |pitch| under 30 deg; it tracks when it also passes the window check (the mean within
10% of the command). Levels are tried outward from 0; an axis stops at its first level on which
fewer than --min-held runs are safe, and its limit (what the controller clamps to) is the last
level before that stop. The table also gives the largest of those levels that tracked on
--min-held runs (bound and gallop track loosely at walking speeds: a level that is safe but
tracks loosely does not stop the axis). The body heights must track to count. The axes:
  vx      forward speeds (the grid --vx-step apart)     back    backward speeds
  vy      sideways speeds                                yaw     turning rates
  height  body heights at the gait's forward limit, down and up from the nominal one (the
          scenario also checks the mean height above the ground is within 10% of the command)
A gait is listed only if it holds in place (a zero command, nominal height) on enough seeds.
The stand's body heights are measured standing still (a stand-up, then the height ramped over
1 s and held 3 s; --no-stand skips it). --reuse takes a level's counts from an earlier run in
--out when its scenario text, seeds and --set are the same (so a grid can be extended, or a
stopped run resumed, without re-running what is done).
--write writes the envelope file (robots/envelopes/NAME.yaml, src/cmpc/config/envelope_file.hpp)
with each listed gait's limits and the entry speeds its transition guard uses (config/gaits.yaml
scaled to the robot as src/cmpc/control/gait_scaling.hpp does); --markdown writes the table
docs/results.md shows. Every level's counts go to DIR/levels.json. Deterministic: the same commit,
robot and options give the same file.
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys

sys.dont_write_bytecode = True  # no __pycache__ in tools/
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tools"))
import top_speed  # noqa: E402  (the scenario text)

GAITS = ["trot", "flying_trot", "pace", "bound", "pronk", "gallop", "three_leg"]
STAND_SCENARIO = """name: envelope_stand_{h:g}
description: "stand at a body height of {h:g} m"
robot: {robot}
duration_s: 6.5
seed: 1
estimator: kalman
initial: lying
commands:
  - {{t_s: 0.0, gait: stand}}
  - {{t_s: 2.5, body_height_m: {h:g}, ramp_s: 1.0}}
expect:
  no_fall: true
  max_abs_roll_deg: 30
  max_abs_pitch_deg: 30
  windows:
    - {{from_s: 4.5, to_s: 6.5, height_m: [{lo:.4g}, {hi:.4g}]}}
controller_overrides:
  transitions.envelope_clamp: false   # measuring the envelope
"""
AXES = ["vx", "back", "vy", "yaw", "height"]
REFERENCE_HEIGHT_M = 0.45  # locomotion.gait_reference_body_height_m (config/controller.yaml)
MAX_TILT_DEG = 30.0        # a safe run's |roll| and |pitch| stay below this (top_speed.py's checks)


def yaml_scalar_lines(path):
    """A minimal reader of the few keys this tool needs from the robot and gait files."""
    with open(path) as f:
        return f.read().splitlines()


def robot_height_m(robot):
    section = None
    for line in yaml_scalar_lines(os.path.join(ROOT, "robots", robot + ".yaml")):
        code = line.split("#")[0].rstrip()
        if code and not code.startswith(" "):
            section = code.split(":")[0].strip()
        s = code.strip()
        if section == "nominal_stance" and s.startswith("body_height_m:"):
            return float(s.split(":")[1])
    sys.exit(f"envelope.py: robots/{robot}.yaml: no nominal_stance.body_height_m")


def entry_speeds(robot_height):
    """Per gait (entry_max_vx_mps, entry_max_vy_mps, entry_max_yaw_rate_dps) of config/gaits.yaml,
    scaled as scale_gait_timing does: speeds x s, yaw rates / s, s = sqrt(h / h_ref)."""
    s = math.sqrt(robot_height / REFERENCE_HEIGHT_M)
    out, gait = {}, None
    for line in yaml_scalar_lines(os.path.join(ROOT, "config", "gaits.yaml")):
        code = line.split("#")[0].rstrip()
        if code.startswith("  ") and not code.startswith("    ") and code.strip().endswith(":"):
            gait = code.strip()[:-1]
            out[gait] = {}
        elif gait and code.strip().startswith("entry_max_"):
            key, value = code.strip().split(":")
            out[gait][key] = float(value)
    return {g: (v["entry_max_vx_mps"] * s, v["entry_max_vy_mps"] * s, v["entry_max_yaw_rate_dps"] / s)
            for g, v in out.items()}


def scenario(gait, axis, level, robot, height):
    """top_speed.py's scenario with the envelope clamp off (and, for the height axis, the body
    height commanded with the speed and checked); the stand's heights standing still."""
    if gait == "stand":
        return STAND_SCENARIO.format(h=level[1], robot=robot, lo=0.9 * level[1], hi=1.1 * level[1])
    if axis == "height":
        speed, h = level
        text = top_speed.scenario_text(gait, "vx", speed, robot) if speed > 0 else top_speed.scenario_text(gait, "vx", 0.5, robot)
        ramp = max(0.5, abs(speed) / 0.6)
        end = 2.5 + ramp + 4.0
        key_line = f"  - {{t_s: 2.5, vx_mps: {speed:g}, body_height_m: {h:g}, ramp_s: {ramp:.2f}}}"
        lines = text.splitlines()
        lines = [key_line if l.startswith("  - {t_s: 2.5,") else l for l in lines]
        lines = [l for l in lines if not l.startswith("duration_s:")]
        lines.insert(3, f"duration_s: {end:.2f}")
        out = []
        for l in lines:
            if l.startswith("    - {from_s:"):
                band = f"vx_mps: [{0.9 * speed:g}, {1.1 * speed:g}], " if speed > 0 else ""
                l = f"    - {{from_s: {end - 2.0:.2f}, to_s: {end:.2f}, {band}height_m: [{0.9 * h:.4g}, {1.1 * h:.4g}]}}"
            out.append(l)
        text = "\n".join(out) + "\n"
    elif level == 0:
        text = top_speed.scenario_text(gait, "vx", 0.0, robot)
        text = "\n".join(l for l in text.splitlines() if not l.startswith("  windows:") and not l.startswith("    - {from_s:")) + "\n"
    else:
        name = {"vx": "vx", "back": "vx", "vy": "vy", "yaw": "yaw"}[axis]
        text = top_speed.scenario_text(gait, name, level, robot)
        if level < 0:  # the window band of a negative command: [1.1 v, 0.9 v]
            text = text.replace(f"[{0.9 * level:g}, {1.1 * level:g}]", f"[{1.1 * level:g}, {0.9 * level:g}]")
    return text  # top_speed.py's scenarios turn the envelope clamp off


def sweep(args, gait, axis, level, height):
    tag = f"{gait}_{axis}_" + (f"{level[0]:g}_{level[1]:g}" if axis == "height" else f"{level:g}")
    path = os.path.join(args.out, tag + ".yaml")
    os.makedirs(args.out, exist_ok=True)
    text = scenario(gait, axis, level, args.robot, height)
    run_dir = os.path.join(args.out, tag)
    if args.reuse and reusable(path, text, os.path.join(run_dir, "runs.csv"), args):
        return counts(args, gait, axis, level, os.path.join(run_dir, "runs.csv"))
    with open(path, "w") as f:
        f.write(text)
    cmd = [args.cmpc, "sweep", path, "--runs", str(args.seeds), "--vary", "noise", "--out", run_dir, "--worst", "0"]
    if args.jobs:
        cmd += ["--jobs", str(args.jobs)]
    for s in args.set:
        cmd += ["--set", s]
    proc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if proc.returncode == 2:
        sys.exit(f"envelope.py: {path}: bad input:\n{proc.stderr}")
    if not os.path.isfile(os.path.join(run_dir, "runs.csv")):
        sys.exit(f"envelope.py: {path}: the sweep wrote no runs.csv:\n{proc.stderr}")
    return counts(args, gait, axis, level, os.path.join(run_dir, "runs.csv"))


def reusable(path, text, runs_csv, args):
    """--reuse: the same scenario text was already swept here with as many seeds (and the same --set)."""
    if not (os.path.isfile(path) and os.path.isfile(runs_csv)):
        return False
    with open(path) as f:
        if f.read() != text:
            return False
    meta = os.path.join(os.path.dirname(runs_csv), "sweep.json")
    if not os.path.isfile(meta):
        return False
    with open(meta) as f:
        m = json.load(f)
    return m.get("runs") == args.seeds and list(m.get("sets", [])) == list(args.set)


def is_safe(row):
    """A runs.csv row of a safe run: it survived with |roll| and |pitch| under MAX_TILT_DEG."""
    return (row["survived"] == "1" and float(row["max_abs_roll_deg"]) < MAX_TILT_DEG
            and float(row["max_abs_pitch_deg"]) < MAX_TILT_DEG)


def counts(args, gait, axis, level, runs_csv):
    with open(runs_csv) as f:
        rows = list(csv.DictReader(f))
    if len(rows) != args.seeds:
        sys.exit(f"envelope.py: {runs_csv}: {len(rows)} runs, expected {args.seeds}")
    survived = sum(r["survived"] == "1" for r in rows)
    safe = sum(is_safe(r) for r in rows)
    passed = sum(r["expect_passed"] == "1" for r in rows)
    tracked = passed >= args.min_held
    return {"gait": gait, "axis": axis, "level": level, "survived": survived, "safe": safe, "passed": passed,
            "runs": args.seeds, "tracked": tracked, "held": tracked if axis == "height" else safe >= args.min_held,
            "stop": safe < args.min_held}


def walk(args, gait, axis, levels, height, record, tracked_out=None):
    """The largest level held before the first stopping level (None when none held); the largest
    level tracked before it goes to tracked_out[0]."""
    best = tracked = None
    for level in levels:
        r = sweep(args, gait, axis, level, height)
        record.append(r)
        shown = f"{level[1]:g} m at {level[0]:g} m/s" if axis == "height" else f"{level:g}"
        print(f"{gait:12s} {axis:6s} {shown:>16s}: {r['passed']:2d}/{r['runs']} pass, {r['safe']:2d} safe, "
              f"{r['survived']:2d} survive" + (" (stop)" if r["stop"] else ""), flush=True)
        if r["stop"]:
            break
        if r["held"]:
            best = level
        if r["tracked"]:
            tracked = level
    if tracked_out is not None:
        tracked_out[0] = tracked
    return best


def grid(step, limit, sign=1.0):
    n = int(round(limit / step))
    return [round(sign * step * k, 6) for k in range(1, n + 1)]


def measure_stand(args, height, record):
    """The stand's body height range (standing still, from the nominal height outward)."""
    step = args.height_step * height / REFERENCE_HEIGHT_M
    down = [(0.0, round(height - step * k, 4)) for k in range(1, 1 + int(0.35 * height / step))]
    up = [(0.0, round(height + step * k, 4)) for k in range(1, 1 + int(0.2 * height / step))]
    lo = walk(args, "stand", "height", down, height, record)
    hi = walk(args, "stand", "height", up, height, record)
    return [lo[1] if lo else height, hi[1] if hi else height]


def measure_gait(args, gait, height, record):
    """The gait's limits, or None when it does not hold in place."""
    r = sweep(args, gait, "in_place", 0, height)
    record.append(r)
    print(f"{gait:12s} in place: {r['passed']:2d}/{r['runs']} pass, {r['safe']:2d} safe, {r['survived']:2d} survive",
          flush=True)
    if not r["held"]:
        return None
    e = {"vx": [0.0, 0.0], "vy": 0.0, "yaw": 0.0, "height": [height, height], "tracked": {}}
    axes = args.axes.split(",")
    t = [None]
    if "vx" in axes:
        e["vx"][1] = walk(args, gait, "vx", grid(args.vx_step, args.vx_limit), height, record, t) or 0.0
        e["tracked"]["vx"] = t[0]
    if "back" in axes:
        e["vx"][0] = walk(args, gait, "back", grid(args.back_step, args.back_limit, -1.0), height, record, t) or 0.0
        e["tracked"]["back"] = t[0]
    if "vy" in axes:
        e["vy"] = walk(args, gait, "vy", grid(args.vy_step, args.vy_limit), height, record, t) or 0.0
        e["tracked"]["vy"] = t[0]
    if "yaw" in axes:
        e["yaw"] = walk(args, gait, "yaw", grid(args.yaw_step, args.yaw_limit), height, record, t) or 0.0
        e["tracked"]["yaw"] = t[0]
    if "height" in axes:
        step = args.height_step * height / REFERENCE_HEIGHT_M
        speed = e["vx"][1]
        down = [(speed, round(height - step * k, 4)) for k in range(1, 1 + int(0.35 * height / step))]
        up = [(speed, round(height + step * k, 4)) for k in range(1, 1 + int(0.2 * height / step))]
        lo = walk(args, gait, "height", down, height, record)
        hi = walk(args, gait, "height", up, height, record)
        e["height"] = [lo[1] if lo else height, hi[1] if hi else height]
    return e


def num(v):
    return f"{v:.3g}" if abs(v) < 100 else f"{v:.0f}"


def envelope_yaml(args, found, entries, height, commit):
    lines = [f"# The operating envelope of {args.robot}: written by tools/envelope.py (do not edit; re-measure with",
             f"# `/usr/bin/python3 tools/envelope.py --robot {args.robot} --write robots/envelopes/{args.robot}.yaml`).",
             f"# Each limit held on at least {args.min_held} of {args.seeds} sensor-noise seeds (Kalman estimator, lying start);",
             "# the transition guard clamps every command to it (src/cmpc/control/envelope.hpp).",
             f"robot: {args.robot}", f"seeds: {args.seeds}", f"min_held: {args.min_held}", f'measured_at: "{commit}"', "gaits:"]
    vx, vy, w = entries["stand"]
    lines.append(f"  stand: {{body_height_m: [{num(found['stand'][0])}, {num(found['stand'][1])}], "
                 f"entry: {{vx_mps: {num(vx)}, vy_mps: {num(vy)}, yaw_rate_dps: {num(w)}}}}}")
    for gait in GAITS:
        e = found.get(gait)
        if not e:
            continue
        vx, vy, w = entries[gait]
        lines += [f"  {gait}:", f"    vx_mps: [{num(e['vx'][0])}, {num(e['vx'][1])}]", f"    vy_mps: {num(e['vy'])}",
                  f"    yaw_rate_dps: {num(e['yaw'])}", f"    body_height_m: [{num(e['height'][0])}, {num(e['height'][1])}]",
                  f"    entry: {{vx_mps: {num(vx)}, vy_mps: {num(vy)}, yaw_rate_dps: {num(w)}}}"]
    return "\n".join(lines) + "\n"


def markdown(args, found, gaits, record):
    lines = ([f"Stand: body heights {found['stand'][0]:g}-{found['stand'][1]:g} m (standing still).", ""] if args.stand else []) + [
        "Each speed: the limit (safe on " + f"{args.min_held} of {args.seeds} seeds) / the largest tracked within 10% on as many "
        "(- none).", "",
        f"| gait | forward m/s | backward m/s | sideways m/s | turning deg/s | body height m (at the forward limit) | first level not safe (fewer than {args.min_held} of {args.seeds}) |",
        "|---|---|---|---|---|---|---|"]
    for gait in gaits:
        stops = [r for r in record if r["gait"] == gait and r["stop"]]
        stop_text = ", ".join((f"{r['axis']} {r['level'][1]:g} m" if r["axis"] == "height" else f"{r['axis']} {r['level']:g}")
                              + f" ({r['safe']})" for r in stops) or "-"
        e = found.get(gait)
        if not e:
            lines.append(f"| {gait} | not listed (does not hold in place) | | | | | {stop_text} |")
            continue
        def pair(limit, axis):
            if axis not in e["tracked"]:
                return f"{limit:g} / not measured"
            t = e["tracked"][axis]
            return f"{limit:g} / {'-' if t is None else format(t, 'g')}"
        lines.append(f"| {gait} | {pair(e['vx'][1], 'vx')} | {pair(e['vx'][0], 'back')} | {pair(e['vy'], 'vy')} | "
                     f"{pair(e['yaw'], 'yaw')} | {e['height'][0]:g}-{e['height'][1]:g} | {stop_text} |")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cmpc", default=os.path.join(ROOT, "build", "cmpc"))
    ap.add_argument("--robot", default="cheetah3")
    ap.add_argument("--gaits", default=",".join(GAITS))
    ap.add_argument("--axes", default=",".join(AXES))
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--min-held", type=int, default=19)
    ap.add_argument("--vx-step", type=float, default=0.5)
    ap.add_argument("--vx-limit", type=float, default=5.0)
    ap.add_argument("--back-step", type=float, default=0.5)
    ap.add_argument("--back-limit", type=float, default=2.0)
    ap.add_argument("--vy-step", type=float, default=0.25)
    ap.add_argument("--vy-limit", type=float, default=2.0)
    ap.add_argument("--yaw-step", type=float, default=60.0)
    ap.add_argument("--yaw-limit", type=float, default=480.0)
    ap.add_argument("--height-step", type=float, default=0.025, help="body height step for Cheetah 3's 0.45 m (scaled)")
    ap.add_argument("--set", action="append", default=[], help="KEY=VALUE for every run (cmpc sweep --set)")
    ap.add_argument("--jobs", type=int, default=0)
    ap.add_argument("--no-stand", dest="stand", action="store_false", help="do not measure the stand's body heights")
    ap.add_argument("--reuse", action="store_true",
                    help="reuse the sweeps of an earlier run in --out whose scenario, seeds and --set are the same "
                         "(the same cmpc binary is your responsibility)")
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "envelope"))
    ap.add_argument("--write", help="write the envelope file here")
    ap.add_argument("--markdown", help="write the table here")
    args = ap.parse_args()
    if not 1 <= args.min_held <= args.seeds:
        sys.exit("envelope.py: --min-held must be in [1, --seeds]")
    gaits = [g for g in args.gaits.split(",") if g]
    for g in gaits:
        if g not in GAITS:
            sys.exit(f"envelope.py: unknown gait '{g}'; expected some of {', '.join(GAITS)}")
    height = robot_height_m(args.robot)
    record, found = [], {}
    for gait in gaits:
        found[gait] = measure_gait(args, gait, height, record)
    found["stand"] = measure_stand(args, height, record) if args.stand else [height, height]
    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "levels.json"), "w") as f:
        json.dump({"robot": args.robot, "seeds": args.seeds, "min_held": args.min_held, "commit": commit,
                   "levels": record, "envelope": found}, f, indent=1)
    table = markdown(args, found, gaits, record)
    print("\n" + table)
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(table)
    if args.write:
        with open(args.write, "w") as f:
            f.write(envelope_yaml(args, found, entry_speeds(height), height, commit))


if __name__ == "__main__":
    main()
