#!/usr/bin/python3
"""Drives the robot with a scripted operator (stand, trot forward, turn, stop) from Python, one
Session.step per 20 ms, and plots the commanded and measured forward speed and yaw rate.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/scripted_operator.py --out out/operator.png
"""
import argparse
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import cmpc  # noqa: E402


def operator(t_s, height_m):
    """The script: the command at time t_s."""
    if t_s < 0.5:
        return cmpc.Command(gait="stand", body_height_m=height_m)
    if t_s < 3.0:
        return cmpc.Command(gait="trot", vx_mps=min(1.0, t_s - 0.5), body_height_m=height_m)
    if t_s < 5.0:
        return cmpc.Command(gait="trot", vx_mps=0.8, yaw_rate_radps=0.6, body_height_m=height_m)
    return cmpc.Command(gait="trot", body_height_m=height_m)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/scripted_operator.png", help="figure file")
    parser.add_argument("--duration", type=float, default=6.0, help="simulated seconds")
    parser.add_argument("--quick", action="store_true", help="2 simulated seconds")
    args = parser.parse_args()
    duration = 2.0 if args.quick else args.duration

    session = cmpc.Session({"name": "scripted", "duration_s": duration, "initial": "standing"})
    h = session.nominal_body_height_m
    ticks_per_step = 20
    t, cmd_vx, vx, cmd_wz, wz = [], [], [], [], []
    while session.time_s < duration - 1e-9:
        command = operator(session.time_s, h)
        if session.step(command, ticks_per_step) != "ok" or session.fall()["fell"]:
            break
        k = session.sample()
        yaw = k["truth"]["rpy_rad"][2]
        v = k["truth"]["v_world_mps"]
        t.append(k["t_s"])
        cmd_vx.append(command.vx_mps)
        vx.append(math.cos(yaw) * v[0] + math.sin(yaw) * v[1])  # heading frame
        cmd_wz.append(command.yaw_rate_radps)
        wz.append(k["truth"]["omega_world_radps"][2])

    fig, (a, b) = plt.subplots(2, 1, sharex=True, figsize=(7, 5))
    a.plot(t, cmd_vx, "--", label="commanded")
    a.plot(t, vx, label="true")
    a.set_ylabel("forward speed, m/s")
    a.legend()
    b.plot(t, cmd_wz, "--", label="commanded")
    b.plot(t, wz, label="true")
    b.set_ylabel("yaw rate, rad/s")
    b.set_xlabel("time, s")
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    fig.savefig(args.out, dpi=80)
    print(f"{len(t)} steps to t = {t[-1]:.2f} s, fell: {session.fall()['fell']}, "
          f"mean forward speed over the last second {np.mean(vx[-50:]):.2f} m/s; figure: {args.out}")


if __name__ == "__main__":
    main()
