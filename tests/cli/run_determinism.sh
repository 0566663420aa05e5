#!/usr/bin/env bash
# The same scenario and seed give a byte-identical log.csv (with sensor noise, terrain, a push),
# by default; the wall-clock MPC times go to mpc_times.csv; --timing-in-log puts them in log.csv's
# mpc_solve_us column, and then the logs agree everywhere else.
set -u
cmpc="$1"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
scenario=scenarios/stand_near_terrain.yaml
args=(--set duration_s=2.5 --set 'disturbances=[{t_s: 2.0, type: push, force_N: [0, 300, 0], duration_s: 0.1}]')
for run in a b; do
  "$cmpc" run "$scenario" --out "$out/$run" "${args[@]}" >/dev/null 2>&1
  "$cmpc" run "$scenario" --out "$out/timed_$run" --timing-in-log "${args[@]}" >/dev/null 2>&1
done
"$cmpc" run "$scenario" --out "$out/seed9" --seed 9 "${args[@]}" >/dev/null 2>&1
fail=0
[ -s "$out/a/log.csv" ] || { echo "FAIL: no log.csv"; exit 1; }
cmp -s "$out/a/log.csv" "$out/b/log.csv" || { echo "FAIL: logs of the same scenario and seed differ"; fail=1; }
col="$(head -1 "$out/a/log.csv" | tr ',' '\n' | grep -n '^mpc_solve_us$' | cut -d: -f1)"
[ -n "$col" ] || { echo "FAIL: no mpc_solve_us column"; exit 1; }
cut -d, -f"$col" "$out/a/log.csv" | tail -n +2 | sort -u | grep -qvE '^0(\.0*)?$' && { echo "FAIL: default log has timings"; fail=1; }
cut -d, -f"$col" "$out/timed_a/log.csv" | tail -n +2 | sort -u | grep -qvE '^0(\.0*)?$' || { echo "FAIL: --timing-in-log wrote no timings"; fail=1; }
cut -d, -f"$col" --complement "$out/timed_a/log.csv" > "$out/pa.csv"
cut -d, -f"$col" --complement "$out/timed_b/log.csv" > "$out/pb.csv"
cmp -s "$out/pa.csv" "$out/pb.csv" || { echo "FAIL: --timing-in-log logs differ outside mpc_solve_us"; fail=1; }
# mpc_times.csv: a header and one row per MPC update, as many as summary.json counts
rows=$(($(wc -l < "$out/a/mpc_times.csv") - 1))
solves="$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['mpc']['solves'])" "$out/a/summary.json")"
[ "$(head -1 "$out/a/mpc_times.csv")" = "t_s,mpc_solve_us" ] || { echo "FAIL: mpc_times.csv header"; fail=1; }
[ "$rows" -gt 20 ] && [ "$rows" -eq "$solves" ] || { echo "FAIL: mpc_times.csv has $rows rows, summary counts $solves updates"; fail=1; }
cmp -s "$out/a/log.csv" "$out/seed9/log.csv" && { echo "FAIL: another seed gives the same log (noise not seeded?)"; fail=1; }
# Nothing may depend on what the heap held before (uninitialised memory): glibc's MALLOC_PERTURB_
# fills every allocation with a given byte; the stairs (terrain, debris, the Kalman estimator)
# must give the same log whatever the byte.
for byte in 0 85 170; do
  MALLOC_PERTURB_=$byte "$cmpc" run scenarios/stairs_flying_trot.yaml --out "$out/perturb$byte" --set duration_s=4 \
    --log-hz 100 >/dev/null 2>&1
done
for byte in 85 170; do
  cmp -s "$out/perturb0/log.csv" "$out/perturb$byte/log.csv" \
    || { echo "FAIL: MALLOC_PERTURB_=$byte changes the log: uninitialised memory is read"; fail=1; }
done
# ... and a sweep's runs do not depend on which runs shared a worker before them
sweep=(scenarios/stairs_flying_trot.yaml --runs 4 --vary terrain_seed --set duration_s=7)
"$cmpc" sweep "${sweep[@]}" --jobs 1 --out "$out/sweep1" >/dev/null 2>&1
"$cmpc" sweep "${sweep[@]}" --jobs 2 --out "$out/sweep2" >/dev/null 2>&1
diff <(cut -d, -f1-23 "$out/sweep1/runs.csv") <(cut -d, -f1-23 "$out/sweep2/runs.csv") > /dev/null \
  || { echo "FAIL: a sweep's runs differ between --jobs 1 and --jobs 2"; fail=1; }
[ "$fail" -eq 0 ] && echo "logs are byte-identical across runs ($(wc -l < "$out/a/log.csv") rows, $rows MPC updates timed)"
exit "$fail"
