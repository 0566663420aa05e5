#!/usr/bin/env bash
# `cmpc run` writes summary.json with every field of docs/outputs.md and log.csv with every
# column; exit 0 when the expectations hold, 1 when one fails; --log-hz decimates.
set -u
cmpc="$1"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
fail=0
"$cmpc" run scenarios/stand_up.yaml --out "$out/ok" --set duration_s=2.5 --set 'expect.windows[0].to_s=2.5' > "$out/ok.txt"
rc=$?
[ "$rc" -eq 0 ] || { echo "FAIL: stand_up (2.5 s) exit $rc"; cat "$out/ok.txt"; fail=1; }
grep -q "stand_up: PASSED" "$out/ok.txt" || { echo "FAIL: no human summary"; fail=1; }
for key in '"scenario"' '"completed"' '"fell"' '"fall_time_s"' '"sim_time_s"' '"wall_time_s"' '"realtime_factor"' \
           '"max_abs_roll_deg"' '"max_abs_pitch_deg"' '"final_position_m"' '"peak"' '"windows"' '"mpc"' '"solves"' \
           '"solve_us"' '"median"' '"p99"' '"failures"' '"estimator"' '"velocity_rms_error_mps"' \
           '"height_rms_error_m"' '"expect"' '"passed"' '"checks"' '"name"' '"value"'; do
  grep -q "$key" "$out/ok/summary.json" || { echo "FAIL: summary.json lacks $key"; fail=1; }
done
header="$(head -1 "$out/ok/log.csv")"
for c in t_s gait cmd_vx_mps cmd_vy_mps cmd_yaw_rate_dps x_m y_m z_m roll_rad pitch_rad yaw_rad vx_mps vy_mps vz_mps \
         wx_radps wy_radps wz_radps est_x_m est_z_m est_roll_rad est_vx_mps est_wz_radps contact_0 contact_3 \
         touchdown_0 touchdown_3 fx_0 fy_0 fz_0 fz_3 q_0 q_11 dq_0 dq_11 tau_0 tau_11 mpc_solve_us; do
  case ",$header," in *",$c,"*) ;; *) echo "FAIL: log.csv lacks column $c"; fail=1 ;; esac
done
rows="$(($(wc -l < "$out/ok/log.csv") - 1))"
[ "$rows" -eq 2500 ] || { echo "FAIL: $rows rows at 1 kHz over 2.5 s, expected 2500"; fail=1; }
"$cmpc" run scenarios/stand_up.yaml --out "$out/hz" --set duration_s=1 --log-hz 100 >/dev/null
rows="$(($(wc -l < "$out/hz/log.csv") - 1))"
[ "$rows" -eq 100 ] || { echo "FAIL: --log-hz 100 gave $rows rows over 1 s"; fail=1; }
# an expectation that cannot hold: exit 1, the check is named
"$cmpc" run scenarios/stand_up.yaml --out "$out/fail" --set duration_s=2.5 --set 'expect.windows[0].to_s=2.5' \
  --set expect.min_x_m=5 > "$out/fail.txt"
rc=$?
[ "$rc" -eq 1 ] || { echo "FAIL: failing expectation gave exit $rc"; fail=1; }
grep -q "FAILED min_x_m" "$out/fail.txt" || { echo "FAIL: the failed check is not named"; cat "$out/fail.txt"; fail=1; }
grep -q '"passed": false' "$out/fail/summary.json" || { echo "FAIL: summary.json does not record the failure"; fail=1; }
# an output that cannot be written (summary.json is a folder): exit 1, the file is named
mkdir -p "$out/unwritable/summary.json"
"$cmpc" run scenarios/stand.yaml --out "$out/unwritable" --set duration_s=0.2 > /dev/null 2> "$out/unwritable.err"
rc=$?
[ "$rc" -eq 1 ] || { echo "FAIL: an unwritable summary.json gave exit $rc"; fail=1; }
grep -q "cannot write $out/unwritable/summary.json" "$out/unwritable.err" \
  || { echo "FAIL: the unwritable file is not named"; cat "$out/unwritable.err"; fail=1; }
"$cmpc" run --help > /dev/null || { echo "FAIL: run --help"; fail=1; }
[ "$fail" -eq 0 ] && echo "outputs complete, exit codes right"
exit "$fail"
