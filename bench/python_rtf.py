#!/usr/bin/python3
"""Real-time factor of a 10 s trot driven from Python, against `cmpc run` of the same scenario
(docs/python.md "Speed"). A benchmark, not a test: the figures depend on the machine and its load.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_rtf.py --cmpc build/cmpc [--repeat 7]

Python drives the session with the scenario's command, fetched in Python (scheduled_command())
and passed to step(command, ticks): 1 tick per call and 20 ticks per call, each also with a
sample() (the state as numpy arrays) after every call. `cmpc run` logs every tick to memory and
writes log.csv after the run (outside its timed loop). Runs alternate so that a change in the
machine's load hits every variant alike; the best (least disturbed) and the median of --repeat runs
are reported, each against the same statistic of `cmpc run`.
"""
import argparse
import json
import os
import pathlib
import statistics
import subprocess
import tempfile
import time

import cmpc

ROOT = pathlib.Path(__file__).resolve().parents[1]
SCENARIO = str(ROOT / "scenarios" / "trot_forward.yaml")
SETS = ["duration_s=10"]


def cli_rtf(binary, out_dir):
    args = [binary, "run", SCENARIO, "--out", out_dir] + [a for s in SETS for a in ("--set", s)]
    subprocess.run(args, check=False, capture_output=True, cwd=ROOT)
    with open(os.path.join(out_dir, "summary.json")) as f:
        return json.load(f)["realtime_factor"]


def python_rtf(ticks_per_call, with_sample):
    session = cmpc.Session(SCENARIO, overrides=SETS)
    total = round(session.scenario.duration_s / cmpc.TICK_PERIOD_S)
    start = time.perf_counter()
    done = 0
    while done < total:
        n = min(ticks_per_call, total - done)
        if session.step(session.scheduled_command(), n) != "ok":
            break
        if with_sample:
            session.sample()
        done += n
    wall = time.perf_counter() - start
    return session.time_s / wall


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cmpc", default=str(ROOT / "build" / "cmpc"), help="the cmpc binary")
    parser.add_argument("--repeat", type=int, default=7)
    args = parser.parse_args()
    variants = [("cmpc run", None), ("Python, 1 tick per step", (1, False)),
                ("Python, 1 tick per step + sample()", (1, True)), ("Python, 20 ticks per step", (20, False)),
                ("Python, 20 ticks per step + sample()", (20, True))]
    results = {name: [] for name, _ in variants}
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(args.repeat):
            for name, v in variants:
                results[name].append(cli_rtf(args.cmpc, tmp) if v is None else python_rtf(*v))
    best, median = max(results["cmpc run"]), statistics.median(results["cmpc run"])
    print(f"10 s trot (scenarios/trot_forward.yaml, duration_s=10), {args.repeat} runs each: real-time factor")
    print(f"  {'':<38} {'best':>6} {'':>9} {'median':>7}")
    for name, _ in variants:
        b, m = max(results[name]), statistics.median(results[name])
        print(f"  {name:<38} {b:6.2f} ({100 * b / best:5.1f}%) {m:7.2f} ({100 * m / median:5.1f}%)")


if __name__ == "__main__":
    main()
