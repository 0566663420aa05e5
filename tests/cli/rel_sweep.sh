#!/usr/bin/env bash
# `cmpc sweep` smoke test: a tiny push sweep on two threads writes runs.csv and sweep.json and
# prints the survival rate with its interval; two shards merge into the same runs as the whole
# sweep; bad input exits 2 with a message.
set -u
cmpc="$1"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
fail=0
common=(scenarios/stand.yaml --runs 3 --vary push --set duration_s=2.5 --set initial=standing
        --set 'expect.windows[0].from_s=1.0' --set 'expect.windows[0].to_s=2.5' --push-window-s 0.8 1.2)
"$cmpc" sweep "${common[@]}" --jobs 2 --out "$out/all" > "$out/all.txt" 2> "$out/all.err"
rc=$?
[ "$rc" -eq 0 ] || { echo "FAIL: sweep exit $rc"; cat "$out/all.txt" "$out/all.err"; fail=1; }
grep -q "survival: [0-9]*/3 = .*95% CI" "$out/all.txt" || { echo "FAIL: no survival line"; cat "$out/all.txt"; fail=1; }
grep -q "worst cases:" "$out/all.txt" || { echo "FAIL: no worst cases"; fail=1; }
grep -q "3/3" "$out/all.err" || { echo "FAIL: no progress"; cat "$out/all.err"; fail=1; }
[ "$(($(wc -l < "$out/all/runs.csv") - 1))" -eq 3 ] || { echo "FAIL: runs.csv rows"; fail=1; }
[ -f "$out/all/sweep.json" ] && [ -f "$out/all/runs/2/summary.json" ] || { echo "FAIL: sweep.json or runs/2"; fail=1; }
# shards 1/2 and 2/2, merged, give the whole sweep's runs (all columns but the wall-clock ones:
# mpc_overruns and wall_time_s)
"$cmpc" sweep "${common[@]}" --jobs 1 --shard 1/2 --out "$out/s1" > /dev/null 2>&1 || { echo "FAIL: shard 1/2"; fail=1; }
"$cmpc" sweep "${common[@]}" --jobs 1 --shard 2/2 --out "$out/s2" > /dev/null 2>&1 || { echo "FAIL: shard 2/2"; fail=1; }
"$cmpc" sweep --merge "$out/s1" "$out/s2" --out "$out/merged" > "$out/merge.txt" 2>&1 \
  || { echo "FAIL: merge"; cat "$out/merge.txt"; fail=1; }
strip() { cut -d, -f1-23 "$1"; }
diff <(strip "$out/all/runs.csv") <(strip "$out/merged/runs.csv") > /dev/null \
  || { echo "FAIL: merged shards differ from the whole sweep"; diff <(strip "$out/all/runs.csv") <(strip "$out/merged/runs.csv"); fail=1; }
# a merge of slices of different sweeps, a bad --vary, a bad --shard: exit 2
"$cmpc" sweep "${common[@]}" --seed 5 --shard 2/2 --out "$out/other" > /dev/null 2>&1
"$cmpc" sweep --merge "$out/s1" "$out/other" > "$out/bad.txt" 2>&1
[ $? -eq 2 ] && grep -q "different sweep" "$out/bad.txt" || { echo "FAIL: mismatched merge"; cat "$out/bad.txt"; fail=1; }
"$cmpc" sweep scenarios/stand.yaml --vary wind > "$out/bad.txt" 2>&1
[ $? -eq 2 ] && grep -q -- "--vary 'wind'" "$out/bad.txt" || { echo "FAIL: bad --vary"; cat "$out/bad.txt"; fail=1; }
"$cmpc" sweep scenarios/stand.yaml --shard 3/2 > "$out/bad.txt" 2>&1
[ $? -eq 2 ] && grep -q -- "--shard" "$out/bad.txt" || { echo "FAIL: bad --shard"; cat "$out/bad.txt"; fail=1; }
"$cmpc" sweep --merge "$out/nowhere" > "$out/bad.txt" 2>&1
[ $? -eq 2 ] || { echo "FAIL: merge of a missing folder"; cat "$out/bad.txt"; fail=1; }
exit $fail
