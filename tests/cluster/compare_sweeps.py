#!/usr/bin/python3
"""compare_sweeps.py LOCAL MERGED RUNS SLICES: the merged result of a sweep run on a cluster equals
the same sweep run locally. runs.csv: RUNS rows, equal run by run in every column but the
wall-clock ones (mpc_overruns, wall_time_s); every run's log.csv byte-identical, its summary.json
present; sweep.json the same sweep (the merge adds merged_slices = SLICES). Exit 1 on a difference."""
import csv, filecmp, json, os, sys
local, merged = sys.argv[1:3]
runs, slices = int(sys.argv[3]), int(sys.argv[4])
wall_clock = {"mpc_overruns", "wall_time_s"}
def rows(d):
    with open(os.path.join(d, "runs.csv"), newline="") as f:
        return [{k: v for k, v in r.items() if k not in wall_clock} for r in csv.DictReader(f)]
a, b = rows(local), rows(merged)
bad = 0
if len(a) != runs or len(b) != runs:
    print(f"FAIL: runs.csv rows: local {len(a)}, merged {len(b)} (expected {runs})"); bad = 1
for ra, rb in zip(a, b):
    if ra != rb:
        print(f"FAIL: run {ra['index']} differs:\n  local  {ra}\n  merged {rb}"); bad = 1
identical = 0
for r in a:
    for name in ("log.csv", "summary.json"):
        pa, pb = (os.path.join(d, "runs", r["index"], name) for d in (local, merged))
        if not os.path.exists(pb):
            print(f"FAIL: {pb} missing"); bad = 1
        elif name == "log.csv" and not filecmp.cmp(pa, pb, shallow=False):
            print(f"FAIL: runs/{r['index']}/log.csv differs from the local run's"); bad = 1
        elif name == "log.csv":
            identical += 1
ja, jb = (json.load(open(os.path.join(d, "sweep.json"))) for d in (local, merged))
if jb.pop("merged_slices", None) != slices or ja != jb:
    print(f"FAIL: sweep.json: local {ja}, merged {jb} (+ merged_slices {slices} expected)"); bad = 1
print(f"runs.csv: {len(b)} rows equal to the local sweep's; log.csv byte-identical: {identical}/{len(a)}")
sys.exit(bad)
