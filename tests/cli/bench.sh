#!/usr/bin/env bash
# `cmpc bench` runs every canonical case with every solver and reports what it claims to: a row
# per case and QP form (condensed, and stage-wise with the least-distance solver) with the
# problem's size, the update's percentiles and the machine's noise floor, the same in --json;
# the stage-wise optimum equals the condensed one to 1e-8 on every case (at the case's horizon and
# at k = 30), `auto` picks one form per case; unknown cases, solvers and forms exit 2. No timing is asserted (that is the bench's
# job, not a test's): only that the numbers are there, positive and ordered.
# Usage (from the repository root): bash tests/cli/bench.sh /path/to/cmpc
set -u
CMPC=${1:?usage: bench.sh /path/to/cmpc}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

for solver in least_distance active_set ipm; do
  "$CMPC" bench --repeat 30 --solver "$solver" --json "$TMP/$solver.json" > "$TMP/$solver.txt" 2>&1 \
    || { fail "bench --solver $solver: exit $?"; cat "$TMP/$solver.txt"; continue; }
  grep -q "machine (med/p99)" "$TMP/$solver.txt" || fail "$solver: no machine-floor column in the table"
  grep -Eq "^machine speed: [0-9.]+ ns per step" "$TMP/$solver.txt" || fail "$solver: no machine speed line"
  python3 - "$TMP/$solver.json" "$solver" <<'PY' || failures=$((failures + 1))
import json, sys
report = json.load(open(sys.argv[1]))
solver = sys.argv[2]
expected = ["bound", "gallop", "go2_trot", "mini_trot", "stand", "stand16", "trot"]
forms = ["condensed", "stagewise"] if solver == "least_distance" else ["condensed"]
bad = []
if not report.get("machine_ns_per_chain_step", 0) > 0:
    bad.append("no machine_ns_per_chain_step")
for form in forms:
    names = sorted(c["name"] for c in report["cases"] if c["structure"] == form)
    if names != expected:
        bad.append(f"{form}: cases {names}, expected {expected}")
for name in expected:
    picks = [c["structure"] for c in report["cases"] if c["name"] == name and c["auto_choice"]]
    if len(picks) != 1:
        bad.append(f"{name}: auto picks {picks}, expected exactly one form")
for c in report["cases"]:
    if not c["difference_to_condensed"] <= 1e-8:
        bad.append(f"{c['name']} {c['structure']}: optimum {c['difference_to_condensed']} from the condensed one")
sizes = {"stand": (120, 200, 10), "stand16": (192, 320, 16), "trot": (60, 100, 10)}
for c in report["cases"]:
    if c["solver"] != solver:
        bad.append(f"{c['name']}: solver {c['solver']}")
    if c["name"] in sizes and (c["variables"], c["constraints"], c["horizon"]) != sizes[c["name"]]:
        bad.append(f"{c['name']}: size {c['variables']}/{c['constraints']}/k={c['horizon']}")
    for key in ("build_us", "solve_us", "total_us", "machine_floor_us"):
        p = c[key]
        if not (0 < p["median"] <= p["p90"] <= p["p99"]):
            bad.append(f"{c['name']} {key}: percentiles {p} not positive and ordered")
    if c["total_us"]["median"] < c["solve_us"]["median"]:
        bad.append(f"{c['name']}: total median below the solve median")
for b in bad:
    print(f"FAIL: {solver}: {b}")
sys.exit(1 if bad else 0)
PY
done

"$CMPC" bench --case no_such_case --repeat 5 > "$TMP/bad.txt" 2>&1
[ $? -eq 2 ] || fail "unknown case: expected exit 2"
grep -q "no_such_case" "$TMP/bad.txt" || fail "unknown case: the message does not name the case"
"$CMPC" bench --solver simplex --repeat 5 > "$TMP/bad2.txt" 2>&1
[ $? -ne 0 ] || fail "unknown solver accepted"
"$CMPC" bench --structure pyramid --repeat 5 > "$TMP/bad4.txt" 2>&1
[ $? -ne 0 ] || fail "unknown structure accepted"
"$CMPC" bench --case stand --structure stagewise --solver active_set --repeat 5 > "$TMP/bad5.txt" 2>&1
[ $? -eq 2 ] || fail "stagewise with active_set: expected exit 2"
grep -q "least_distance" "$TMP/bad5.txt" || fail "stagewise with active_set: the message does not name the solver it needs"
# k = 30 (the long-horizon goal of issue 21): both forms, the same optimum on every case
"$CMPC" bench --horizon 30 --repeat 5 --json "$TMP/k30.json" > "$TMP/k30.txt" 2>&1 || fail "bench --horizon 30"
python3 - "$TMP/k30.json" <<'PY' || failures=$((failures + 1))
import json, sys
cases = json.load(open(sys.argv[1]))["cases"]
bad = [f"{c['name']} {c['structure']}: k={c['horizon']}, diff {c['difference_to_condensed']}" for c in cases
       if c["horizon"] != 30 or not c["difference_to_condensed"] <= 1e-8]
if sorted({c["structure"] for c in cases}) != ["condensed", "stagewise"] or len(cases) != 14:
    bad.append(f"{len(cases)} rows, forms {sorted({c['structure'] for c in cases})}")
for b in bad:
    print(f"FAIL: --horizon 30: {b}")
sys.exit(1 if bad else 0)
PY
for form in condensed stagewise auto; do
  "$CMPC" bench --case gallop --structure $form --repeat 5 --json "$TMP/$form.json" > /dev/null 2>&1 || fail "--structure $form"
  python3 -c "import json,sys; c=json.load(open('$TMP/$form.json'))['cases']; sys.exit(0 if len(c)==1 and ('$form'=='auto' or c[0]['structure']=='$form') else 1)" \
    || fail "--structure $form: not one row of that form"
done
"$CMPC" bench --case trot --horizon 16 --repeat 5 --json "$TMP/k16.json" > /dev/null 2>&1 || fail "trot --horizon 16"
python3 -c "import json,sys; c=json.load(open('$TMP/k16.json'))['cases']; sys.exit(0 if all(x['horizon']==16 for x in c) else 1)" \
  || fail "--horizon 16 not applied"

# a case poses its robot's problem: the Mini Cheetah's trot is not Cheetah 3's (its own MPC body and
# f_max, Froude-scaled step, feet); a case naming a robot without a file exits 2 naming the field
"$CMPC" qp dump --case trot --out "$TMP/trot.qp" > /dev/null 2>&1 || fail "qp dump trot"
"$CMPC" qp dump --case mini_trot --out "$TMP/mini.qp" > /dev/null 2>&1 || fail "qp dump mini_trot"
cmp -s "$TMP/trot.qp" "$TMP/mini.qp" && fail "mini_trot poses the same QP as trot"
sed 's/^robot: go2/robot: nosuch/' bench/cases/go2_trot.yaml > "$TMP/bad_robot.yaml"
"$CMPC" bench --case "$TMP/bad_robot.yaml" --repeat 5 > "$TMP/bad3.txt" 2>&1
[ $? -eq 2 ] || fail "a case with an unknown robot: expected exit 2"
grep -q "robot.*robots/nosuch.yaml" "$TMP/bad3.txt" || { fail "unknown robot: the message does not name it"; cat "$TMP/bad3.txt"; }

[ "$failures" -eq 0 ] && echo "bench.sh: all checks passed"
exit $((failures > 0))
