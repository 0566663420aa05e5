#!/usr/bin/env bash
# The same scenario and seed give byte-identical log.csv (with sensor noise, terrain, a push):
# with --deterministic the whole file; without it, everything but the wall-clock timing column.
set -u
cmpc="$1"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
scenario=scenarios/stand_near_terrain.yaml
args=(--set duration_s=2.5 --set 'disturbances=[{t_s: 2.0, type: push, force_N: [0, 300, 0], duration_s: 0.1}]')
for run in a b; do
  "$cmpc" run "$scenario" --out "$out/$run" --deterministic "${args[@]}" >/dev/null 2>&1
  "$cmpc" run "$scenario" --out "$out/plain_$run" "${args[@]}" >/dev/null 2>&1
done
"$cmpc" run "$scenario" --out "$out/seed9" --deterministic --seed 9 "${args[@]}" >/dev/null 2>&1
fail=0
[ -s "$out/a/log.csv" ] || { echo "FAIL: no log.csv"; exit 1; }
cmp -s "$out/a/log.csv" "$out/b/log.csv" || { echo "FAIL: --deterministic logs differ"; fail=1; }
col="$(head -1 "$out/plain_a/log.csv" | tr ',' '\n' | grep -n '^mpc_solve_us$' | cut -d: -f1)"
cut -d, -f"$col" --complement "$out/plain_a/log.csv" > "$out/pa.csv"
cut -d, -f"$col" --complement "$out/plain_b/log.csv" > "$out/pb.csv"
cmp -s "$out/pa.csv" "$out/pb.csv" || { echo "FAIL: logs differ outside mpc_solve_us"; fail=1; }
cmp -s "$out/a/log.csv" "$out/seed9/log.csv" && { echo "FAIL: another seed gives the same log (noise not seeded?)"; fail=1; }
[ "$fail" -eq 0 ] && echo "logs are byte-identical across runs ($(wc -l < "$out/a/log.csv") rows)"
exit "$fail"
