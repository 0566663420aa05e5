#!/usr/bin/env bash
# `cmpc suite DIR` runs every scenario of DIR with a progress line each, prints a table, and exits
# 1 when any fails (0 when all pass).
set -u
cmpc="$1"
dir="$(mktemp -d)"
trap 'rm -rf "$dir" out/suite_ok out/suite_fail' EXIT
fail=0
sed -e 's/^name: stand_up/name: suite_ok/' -e 's/^duration_s: 5/duration_s: 2.2/' -e 's/to_s: 5.0/to_s: 2.2/' \
  scenarios/stand_up.yaml > "$dir/a_ok.yaml"
"$cmpc" suite "$dir" > "$dir/one.txt"
rc=$?
[ "$rc" -eq 0 ] || { echo "FAIL: passing suite exit $rc"; cat "$dir/one.txt"; fail=1; }
sed -e 's/^name: suite_ok/name: suite_fail/' -e 's/^  min_z_m: 0.43/  min_z_m: 0.9/' "$dir/a_ok.yaml" > "$dir/b_fail.yaml"
"$cmpc" suite "$dir" --markdown "$dir/results.md" > "$dir/two.txt"
rc=$?
[ "$rc" -eq 1 ] || { echo "FAIL: failing suite exit $rc"; fail=1; }
grep -q '^\[1/2\] a_ok' "$dir/two.txt" || { echo "FAIL: no progress line"; fail=1; }
grep -Eq '^b_fail +FAILED.*min_z_m' "$dir/two.txt" || { echo "FAIL: table lacks the failed row"; cat "$dir/two.txt"; fail=1; }
grep -q '1 of 2 scenarios passed' "$dir/two.txt" || { echo "FAIL: no total"; fail=1; }
# the markdown table: a header, a separator and one row per scenario with its figures
[ "$(grep -c '^|' "$dir/results.md")" -eq 4 ] || { echo "FAIL: markdown table rows"; cat "$dir/results.md"; fail=1; }
grep -Eq '^\| a_ok \| passed \| -?[0-9]+\.[0-9]{2} \|' "$dir/results.md" || { echo "FAIL: markdown row of a_ok"; cat "$dir/results.md"; fail=1; }
grep -Eq '^\| b_fail \| FAILED \|' "$dir/results.md" || { echo "FAIL: markdown row of b_fail"; fail=1; }
grep -q 'MPC solve us median / p99' "$dir/results.md" || { echo "FAIL: markdown header"; fail=1; }
# --out DIR puts each run under DIR/<name>/, --plots adds its figures
rm "$dir/b_fail.yaml"
"$cmpc" suite "$dir" --out "$dir/results" --plots > "$dir/three.txt"
rc=$?
[ "$rc" -eq 0 ] || { echo "FAIL: suite --out --plots exit $rc"; cat "$dir/three.txt"; fail=1; }
[ -s "$dir/results/suite_ok/summary.json" ] || { echo "FAIL: no summary under --out"; fail=1; }
ls "$dir/results/suite_ok/plots/"*.png > /dev/null 2>&1 || { echo "FAIL: no plots under --out"; fail=1; }
# --jobs 2 runs two at once: the same table and, bit for bit, the same logs
sed -e 's/^name: suite_ok/name: suite_ok2/' "$dir/a_ok.yaml" > "$dir/c_ok.yaml"
"$cmpc" suite "$dir" --out "$dir/seq" > "$dir/seq.txt"
"$cmpc" suite "$dir" --out "$dir/par" --jobs 2 > "$dir/par.txt"
rc=$?
[ "$rc" -eq 0 ] || { echo "FAIL: suite --jobs 2 exit $rc"; cat "$dir/par.txt"; fail=1; }
diff <(sed -n '/^scenario /,$p' "$dir/seq.txt" | awk '{print $1, $2, $3, $4}') \
     <(sed -n '/^scenario /,$p' "$dir/par.txt" | awk '{print $1, $2, $3, $4}') > /dev/null ||
  { echo "FAIL: --jobs 2 table differs"; cat "$dir/seq.txt" "$dir/par.txt"; fail=1; }
for n in suite_ok suite_ok2; do
  cmp -s "$dir/seq/$n/log.csv" "$dir/par/$n/log.csv" || { echo "FAIL: --jobs 2 log of $n differs"; fail=1; }
done
grep -q '2 of 2 scenarios passed' "$dir/par.txt" || { echo "FAIL: --jobs 2 total"; cat "$dir/par.txt"; fail=1; }
rm "$dir/c_ok.yaml"
# --set overrides a field of every scenario: a stricter check fails the passing one
"$cmpc" suite "$dir" --set expect.min_z_m=0.9 > "$dir/four.txt"
rc=$?
[ "$rc" -eq 1 ] || { echo "FAIL: suite --set exit $rc"; cat "$dir/four.txt"; fail=1; }
grep -Eq '^a_ok +FAILED.*min_z_m' "$dir/four.txt" || { echo "FAIL: --set did not reach the scenario"; cat "$dir/four.txt"; fail=1; }
"$cmpc" suite "$dir" --set no_such_key=1 > "$dir/five.txt" 2>&1
grep -q 'BAD INPUT' "$dir/five.txt" || { echo "FAIL: a bad --set key is not bad input"; cat "$dir/five.txt"; fail=1; }
[ "$fail" -eq 0 ] && echo "suite table and exit codes right"
exit "$fail"
