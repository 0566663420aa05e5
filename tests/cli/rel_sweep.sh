#!/usr/bin/env bash
# `cmpc sweep` smoke test: a tiny push sweep on two threads writes runs.csv and sweep.json and
# prints the survival rate with its interval; two shards merge into the same runs as the whole
# sweep; the merge can be run again with its --out folder among the inputs (it is skipped) and
# gathers the per-run folders; bad input exits 2 with a message.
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
strip() { cut -d, -f1-23,26- "$1"; }
diff <(strip "$out/all/runs.csv") <(strip "$out/merged/runs.csv") > /dev/null \
  || { echo "FAIL: merged shards differ from the whole sweep"; diff <(strip "$out/all/runs.csv") <(strip "$out/merged/runs.csv"); fail=1; }
# --payload-max-kg bounds the payload draws (column 9 of runs.csv) and is recorded in sweep.json
"$cmpc" sweep scenarios/stand.yaml --runs 3 --vary payload --payload-max-kg 1.5 --set duration_s=2.5 --set initial=standing \
  --set 'expect.windows[0].from_s=1.0' --set 'expect.windows[0].to_s=2.5' --jobs 2 --out "$out/pl" > /dev/null 2>&1 \
  || { echo "FAIL: payload sweep"; fail=1; }
/usr/bin/python3 - "$out/pl" <<'PY' || fail=1
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1] + "/runs.csv")))
p = [float(r["payload_kg"]) for r in rows]
spec = json.load(open(sys.argv[1] + "/sweep.json"))
ok = len(p) == 3 and all(0 <= x <= 1.5 for x in p) and max(p) > 0 and spec.get("payload_range_kg") == [0.0, 1.5]
print("" if ok else f"FAIL: --payload-max-kg 1.5: payloads {p}, sweep.json range {spec.get('payload_range_kg')}")
sys.exit(0 if ok else 1)
PY
# the README's recipe twice: `--merge DIR/* --out DIR/all` again, with DIR/all in the glob, skips
# DIR/all (it holds the earlier merge) and gives the same result; --gather-runs copies runs/<i>/
mkdir -p "$out/sweep" && cp -r "$out/s1" "$out/s2" "$out/sweep/"
for pass in 1 2; do
  "$cmpc" sweep --merge "$out"/sweep/* --out "$out/sweep/all" --gather-runs > "$out/merge$pass.txt" 2>&1 \
    || { echo "FAIL: merge pass $pass"; cat "$out/merge$pass.txt"; fail=1; }
  diff <(strip "$out/all/runs.csv") <(strip "$out/sweep/all/runs.csv") > /dev/null \
    || { echo "FAIL: merge pass $pass differs from the whole sweep"; fail=1; }
done
grep -q "skipping $out/sweep/all: it is this merge's --out folder" "$out/merge2.txt" \
  || { echo "FAIL: the second merge did not skip its --out folder"; cat "$out/merge2.txt"; fail=1; }
grep -q "2 slices" "$out/merge2.txt" || { echo "FAIL: the second merge did not merge 2 slices"; fail=1; }
for i in 0 1 2; do
  cmp -s "$out/all/runs/$i/log.csv" "$out/sweep/all/runs/$i/log.csv" \
    || { echo "FAIL: --gather-runs: runs/$i/log.csv differs from the whole sweep's"; fail=1; }
done
# a slice that is also the --out folder is refused (the merge would overwrite it); a merged folder
# among the slices of another merge is named as such; --gather-runs without --out; a slice without
# its run folders
"$cmpc" sweep --merge "$out/s1" "$out/s2" --out "$out/s1" > "$out/bad.txt" 2>&1
[ $? -eq 2 ] && grep -q "is a slice and the --out folder" "$out/bad.txt" || { echo "FAIL: merge into a slice"; cat "$out/bad.txt"; fail=1; }
"$cmpc" sweep --merge "$out"/sweep/* --out "$out/other-all" > "$out/bad.txt" 2>&1
[ $? -eq 2 ] && grep -q "sweep/all holds a merged sweep" "$out/bad.txt" || { echo "FAIL: merged folder as a slice"; cat "$out/bad.txt"; fail=1; }
"$cmpc" sweep --merge "$out/s1" "$out/s2" --gather-runs > "$out/bad.txt" 2>&1
[ $? -eq 2 ] && grep -q -- "--gather-runs needs --out" "$out/bad.txt" || { echo "FAIL: --gather-runs without --out"; cat "$out/bad.txt"; fail=1; }
rm -rf "$out/sweep/s2/runs/2"
"$cmpc" sweep --merge "$out/sweep/s1" "$out/sweep/s2" --out "$out/g" --gather-runs > "$out/bad.txt" 2>&1
[ $? -eq 2 ] && grep -q "s2/runs/2/ is missing" "$out/bad.txt" || { echo "FAIL: --gather-runs of a missing run folder"; cat "$out/bad.txt"; fail=1; }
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
