#!/usr/bin/env bash
# Forced MPC faults from the command line land in summary.json: overruns (a 1 ns time budget) and
# QP failures (qp_max_iterations 1 with f_min_N 300: many rows active at once; infeasible QPs from
# faults.infeasible_qp_*) are counted and, persisting, end in the safe damping mode; a brief run of
# infeasible QPs is counted and does not.
set -u
cmpc="$1"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
fail=0
base=(scenarios/stand.yaml --set duration_s=1.5 --set initial=standing --log-hz 10)
"$cmpc" run "${base[@]}" --out "$out/ok" > /dev/null
python3=/usr/bin/python3
get() { "$python3" -c "import json,sys; j=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$@"; }
[ "$(get "$out/ok/summary.json" "j['safety']['safe_mode']")" = "False" ] || { echo "FAIL: safe mode in a clean run"; fail=1; }
[ "$(get "$out/ok/summary.json" "j['mpc']['qp_failures'] + j['mpc']['overruns']")" = "0" ] || { echo "FAIL: faults in a clean run"; fail=1; }
"$cmpc" run "${base[@]}" --out "$out/overrun" --set controller_overrides.safety.mpc_time_budget_us=0.001 > "$out/overrun.txt"
# the console says when the safe mode latched and why
grep -Eq '^  SAFE MODE latched at [0-9.]+ s \(mpc_fault\)' "$out/overrun.txt" ||
  { echo "FAIL: the console does not show the safe mode"; cat "$out/overrun.txt"; fail=1; }
[ "$(get "$out/overrun/summary.json" "j['safety']['safe_mode_reason']")" = "mpc_fault" ] || { echo "FAIL: overruns did not damp"; fail=1; }
[ "$(get "$out/overrun/summary.json" "j['mpc']['overruns'] >= 5")" = "True" ] || { echo "FAIL: overruns not counted"; fail=1; }
"$cmpc" run "${base[@]}" --out "$out/qp" --set controller_overrides.mpc.qp_max_iterations=1 \
  --set controller_overrides.mpc.f_min_N=300 > /dev/null
[ "$(get "$out/qp/summary.json" "j['mpc']['qp_failures'] >= 5")" = "True" ] || { echo "FAIL: QP failures not counted"; fail=1; }
[ "$(get "$out/qp/summary.json" "j['safety']['safe_mode']")" = "True" ] || { echo "FAIL: QP failures did not damp"; fail=1; }
"$cmpc" run "${base[@]}" --out "$out/infeasible_brief" --set controller_overrides.faults.infeasible_qp_first_update=10 \
  --set controller_overrides.faults.infeasible_qp_updates=3 > /dev/null
[ "$(get "$out/infeasible_brief/summary.json" "j['mpc']['qp_failures']")" = "3" ] || { echo "FAIL: 3 infeasible QPs not counted"; fail=1; }
[ "$(get "$out/infeasible_brief/summary.json" "j['safety']['safe_mode']")" = "False" ] || { echo "FAIL: a brief QP failure damped"; fail=1; }
"$cmpc" run "${base[@]}" --out "$out/infeasible" --set controller_overrides.faults.infeasible_qp_first_update=10 \
  --set controller_overrides.faults.infeasible_qp_updates=100000 > /dev/null
[ "$(get "$out/infeasible/summary.json" "j['mpc']['qp_failures'] >= 5")" = "True" ] || { echo "FAIL: infeasible QPs not counted"; fail=1; }
[ "$(get "$out/infeasible/summary.json" "j['safety']['safe_mode_reason']")" = "mpc_fault" ] || { echo "FAIL: infeasible QPs did not damp"; fail=1; }
"$cmpc" run "${base[@]}" --set controller_overrides.safety.bogus=1 > "$out/bad.txt" 2>&1
[ $? -eq 2 ] && grep -q "safety.bogus" "$out/bad.txt" || { echo "FAIL: unknown safety key"; cat "$out/bad.txt"; fail=1; }
exit $fail
