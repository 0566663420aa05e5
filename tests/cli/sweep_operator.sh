#!/usr/bin/env bash
# `cmpc sweep --vary operator` (the random operator, docs/reliability.md): the suite's short one.
# Four random-operator runs of scenarios/trot_forward.yaml (Cheetah 3, Kalman estimator, lying
# start; 20-40 s each, drawn inside robots/envelopes/cheetah3.yaml, so a new envelope draws new
# programs: base seed 5 is one whose four all survive on the measured envelope and felt-friction
# limits of 76c9df2; seeds 6-12 hold a fall, a finding for docs/reliability.md, not for this test) as two shards: every run
# survives (the runs are deterministic, so this is a pass/fail claim on these four programs), the
# merge keeps the tags, and sweep.json's survival table adds up (terrain rows to the runs, every
# gait and event row within them); `--index K` re-runs run K alone and gets the same result;
# bad combinations, an unknown --operator-terrain class and a robot without an envelope file exit 2
# with a message (the classes it chooses: tests/scenario/operator_program_test.cpp).
set -u
cmpc="$1"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
fail=0
common=(scenarios/trot_forward.yaml --runs 4 --vary operator --seed 5)
"$cmpc" sweep "${common[@]}" --shard 1/2 --jobs 2 --out "$out/s1" > "$out/s1.txt" 2>&1 &
"$cmpc" sweep "${common[@]}" --shard 2/2 --jobs 1 --out "$out/s2" > "$out/s2.txt" 2>&1
wait $! || true
"$cmpc" sweep --merge "$out/s1" "$out/s2" --out "$out/all" --min-survival 1.0 > "$out/all.txt" 2>&1
rc=$?
[ "$rc" -eq 0 ] || { echo "FAIL: not every operator run survived (exit $rc)"; cat "$out/s1.txt" "$out/s2.txt" "$out/all.txt"; fail=1; }
grep -q "survival: 4/4" "$out/all.txt" || { echo "FAIL: no survival line 4/4"; cat "$out/all.txt"; fail=1; }
grep -q "survival by group" "$out/all.txt" && grep -q "  terrain:" "$out/all.txt" && grep -q "  event:" "$out/all.txt" \
  || { echo "FAIL: no survival table per gait, terrain and event"; cat "$out/all.txt"; fail=1; }
/usr/bin/python3 - "$out" <<'PY' || fail=1
import csv, json, sys
out = sys.argv[1]
rows = list(csv.DictReader(open(out + "/all/runs.csv")))
bad = []
if [r["index"] for r in rows] != ["0", "1", "2", "3"]:
    bad.append(f"merged runs {[r['index'] for r in rows]}")
for r in rows:
    if r["op_terrain"] not in ("flat", "low_friction", "slope", "rough", "debris"):
        bad.append(f"run {r['index']}: terrain '{r['op_terrain']}'")
    if "stand" not in r["op_gaits"].split("+") or not r["op_events"]:
        bad.append(f"run {r['index']}: gaits '{r['op_gaits']}', events '{r['op_events']}'")
    if not 20 <= float(r["duration_s"]) <= 40 or not r["friction"]:
        bad.append(f"run {r['index']}: duration {r['duration_s']}, friction {r['friction']}")
table = json.load(open(out + "/all/sweep.json"))["survival"]
overall = [t for t in table if t["group"] == "overall"]
n = len(rows)
if len(overall) != 1 or overall[0]["runs"] != n or overall[0]["survived"] != sum(r["survived"] == "1" for r in rows):
    bad.append(f"overall row {overall}")
terrain = [t for t in table if t["group"] == "terrain"]
if sum(t["runs"] for t in terrain) != n or sum(t["survived"] for t in terrain) != overall[0]["survived"]:
    bad.append(f"terrain rows do not add up: {terrain}")
for group, column in (("gait", "op_gaits"), ("event", "op_events")):
    for t in (t for t in table if t["group"] == group):
        runs = [r for r in rows if t["name"] in r[column].split("+")]
        if t["runs"] != len(runs) or t["survived"] != sum(r["survived"] == "1" for r in runs):
            bad.append(f"{group} row {t} but runs.csv has {len(runs)} runs")
        if not t["ci95"][0] <= t["survived"] / t["runs"] <= t["ci95"][1]:
            bad.append(f"{group} row {t}: interval")
for b in bad:
    print("FAIL: " + b)
sys.exit(1 if bad else 0)
PY
# --index re-runs one run alone: the same program (timeline printed) and the same result
"$cmpc" sweep "${common[@]}" --index 1 --out "$out/one" > "$out/one.txt" 2>&1 || { echo "FAIL: --index 1"; cat "$out/one.txt"; fail=1; }
grep -q "^timeline:" "$out/one.txt" || { echo "FAIL: --index prints no timeline"; cat "$out/one.txt"; fail=1; }
/usr/bin/python3 - "$out" <<'PY' || fail=1
import json, sys
out = sys.argv[1]
a, b = json.load(open(out + "/s1/runs/1/summary.json")), json.load(open(out + "/one/summary.json"))
keys = ("fell", "sim_time_s", "max_abs_roll_deg", "max_abs_pitch_deg", "final_position_m")
diff = [k for k in keys if a[k] != b[k]]
print("FAIL: --index 1 differs from the sweep's run 1 in " + ", ".join(diff) if diff else "", end="")
sys.exit(1 if diff else 0)
PY
# bad input: operator with push; an unknown terrain class; a robot without an envelope file
"$cmpc" sweep "${common[@]}" --operator-terrain ice > "$out/bad.txt" 2>&1
[ $? -eq 2 ] && grep -q -- "--operator-terrain 'ice'" "$out/bad.txt" || { echo "FAIL: --operator-terrain ice"; cat "$out/bad.txt"; fail=1; }
"$cmpc" sweep scenarios/trot_forward.yaml --vary operator,push --runs 1 > "$out/bad.txt" 2>&1
[ $? -eq 2 ] && grep -q "noise and payload only" "$out/bad.txt" || { echo "FAIL: --vary operator,push"; cat "$out/bad.txt"; fail=1; }
grep -v '^envelope:' robots/mini_cheetah.yaml > "$out/no_envelope.yaml"
"$cmpc" sweep scenarios/mini_cheetah/trot_forward.yaml --vary operator --runs 1 --set "robot=$out/no_envelope.yaml" > "$out/bad.txt" 2>&1
[ $? -eq 2 ] && grep -q "has no envelope file" "$out/bad.txt" || { echo "FAIL: a robot without an envelope"; cat "$out/bad.txt"; fail=1; }
[ "$fail" -eq 0 ] && sed -n 2,3p "$out/all.txt"
exit $fail
