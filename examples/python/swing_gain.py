#!/usr/bin/python3
"""Tries custom swing-leg gains in a loop: the swing PD's natural frequency (eq. 3,
leg_control.swing_natural_frequency_hz) as a controller override of a trot, and what it does to
speed tracking, body roll and pitch.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/swing_gain.py
"""
import argparse

import cmpc


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--gains-hz", type=float, nargs="+", default=[4.0, 7.0, 10.0, 14.0, 20.0])
    parser.add_argument("--quick", action="store_true", help="two gains, short runs")
    args = parser.parse_args()
    gains, duration = (args.gains_hz, 5.0) if not args.quick else ([6.0, 12.0], 2.0)
    base = {
        "name": "swing_gain",
        "duration_s": duration,
        "initial": "standing",
        "commands": [{"t_s": 0.0, "gait": "trot"}, {"t_s": 0.3, "vx_mps": 1.0, "ramp_s": 0.7}],
        "expect": {"windows": [{"from_s": duration - 1.0, "to_s": duration}]},
    }
    print(f"{'swing f_n Hz':>13} {'mean vx m/s':>12} {'max |roll| deg':>15} {'max |pitch| deg':>16}  fell")
    for f_hz in gains:
        m = cmpc.run({**base, "controller_overrides": {"leg_control": {"swing_natural_frequency_hz": f_hz}}})
        w = m["windows"][0]
        print(f"{f_hz:13.1f} {w['vx_mps']:12.2f} {m['max_abs_roll_deg']:15.2f} {m['max_abs_pitch_deg']:16.2f}  "
              f"{'yes' if m['fell'] else 'no'}")


if __name__ == "__main__":
    main()
