#!/usr/bin/python3
"""The convex MPC alone on a hand-made state: the robot standing still, then pushed sideways at
0.5 m/s, in a trot's contact pattern. Prints the first step's ground reaction forces per foot.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/mpc_alone.py
"""
import argparse

import numpy as np

import cmpc

LEGS = ["front right", "front left", "hind right", "hind left"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="(accepted for the example test; it is quick anyway)")
    parser.parse_args()

    mpc = cmpc.Mpc(gait="trot")  # config/controller.yaml's MPC, the trot's horizon and step
    k, dt = mpc.horizon, mpc.dt_s
    height = 0.45
    # the 13-state of eq. (17): rpy, position, angular velocity (world), velocity (world), -g
    x0 = cmpc.make_state(rpy_rad=[0, 0, 0], p_world_m=[0, 0, height], omega_world_radps=[0, 0, 0],
                         v_world_mps=[0, 0.5, 0])
    # reference: hold the height, come back to rest (the state after each step)
    reference = np.tile(cmpc.make_state([0, 0, 0], [0, 0, height], [0, 0, 0], [0, 0, 0]), (k, 1))
    # feet relative to the COM, world frame (legs 0 FR, 1 FL, 2 HR, 3 HL), the same over the horizon
    feet_now = np.array([[0.34, -0.2, -height], [0.34, 0.2, -height], [-0.34, -0.2, -height], [-0.34, 0.2, -height]])
    feet = np.tile(feet_now, (k, 1, 1))
    # trot: FR+HL in stance for the first half of the horizon, FL+HR for the second
    contacts = np.zeros((k, 4))
    contacts[: k // 2, [0, 3]] = 1
    contacts[k // 2:, [1, 2]] = 1

    out = mpc.solve(x0, reference, contacts, feet)
    print(f"MPC: horizon {k} x {dt * 1000:.1f} ms, status {out['status']}, {out['iterations']} QP iterations, "
          f"{out['solve_us']:.0f} us solve")
    for leg, f in enumerate(out["f_world_N"]):
        print(f"  {LEGS[leg]:<12} f_world_N = [{f[0]:7.1f} {f[1]:7.1f} {f[2]:7.1f}]")
    total = out["f_world_N"].sum(axis=0)
    print(f"  total vertical force {total[2]:.1f} N (weight {mpc.params['mass_kg'] * 9.8:.1f} N), "
          f"lateral {total[1]:.1f} N (braking the 0.5 m/s sideways motion)")
    print(f"  predicted lateral speed after the horizon: {out['states'][-1, 10]:.3f} m/s")
    assert out["status"] == "ok"


if __name__ == "__main__":
    main()
