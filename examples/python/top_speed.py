#!/usr/bin/python3
"""Finds a gait's top speed: runs the gait at increasing commanded forward speeds in a process
pool (one cmpc.run per speed) and reports the fastest that was tracked to within 10% without a fall.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/top_speed.py --gait trot --jobs 2
"""
import argparse
import multiprocessing

import numpy as np

import cmpc


def trial(args):
    gait, speed_mps, duration_s = args
    ramp_s = max(1.0, speed_mps / 1.5)
    scenario = {
        "name": f"{gait}_{speed_mps:.2f}",
        "duration_s": duration_s,
        "initial": "standing",
        "commands": [{"t_s": 0.0, "gait": gait}, {"t_s": 0.5, "vx_mps": speed_mps, "ramp_s": ramp_s}],
        "expect": {"windows": [{"from_s": duration_s - 1.0, "to_s": duration_s}]},
        # a top speed is measured beyond the robot's envelope, which the controller would clamp to
        "controller_overrides": {"transitions.envelope_clamp": False},
    }
    m = cmpc.run(scenario)
    vx = m["windows"][0]["vx_mps"]
    return speed_mps, m["fell"] or not m["completed"], vx


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--gait", default="trot", choices=cmpc.GAITS)
    parser.add_argument("--max-speed", type=float, default=3.0, help="highest speed tried, m/s")
    parser.add_argument("--step", type=float, default=0.25, help="speed step, m/s")
    parser.add_argument("--duration", type=float, default=5.0, help="simulated seconds per trial")
    parser.add_argument("--jobs", type=int, default=2, help="worker processes")
    parser.add_argument("--quick", action="store_true", help="three short trials")
    args = parser.parse_args()
    speeds = np.arange(args.step, args.max_speed + 1e-9, args.step)
    duration = args.duration
    if args.quick:
        speeds, duration = np.array([0.5, 1.0, 1.5]), 2.5

    with multiprocessing.get_context("spawn").Pool(args.jobs) as pool:
        results = pool.map(trial, [(args.gait, float(s), duration) for s in speeds])
    top = None
    for speed, fell, vx in results:
        ok = not fell and abs(vx - speed) <= 0.1 * speed
        print(f"  {args.gait} at {speed:.2f} m/s: {'fell' if fell else f'mean {vx:.2f} m/s'} {'ok' if ok else '-'}")
        if ok and (top is None or speed > top):
            top = speed
    print(f"top speed of {args.gait}: {top:.2f} m/s" if top else f"{args.gait}: no speed was tracked")


if __name__ == "__main__":
    main()
