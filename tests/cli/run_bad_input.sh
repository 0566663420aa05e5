#!/usr/bin/env bash
# Every file in tests/data/scenarios/ is bad input: `cmpc run` exits 2 and its message names the
# file and the field given in the file's "# field:" header (plus the "# message:" text).
set -u
cmpc="$1"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
fail=0
for f in tests/data/scenarios/*.yaml; do
  field="$(sed -n 's/^# field: *//p' "$f" | head -1)"
  message="$(sed -n 's/^# message: *//p' "$f" | head -1)"
  err="$("$cmpc" run "$f" --out "$out/x" 2>&1 >/dev/null)"
  rc=$?
  if [ "$rc" -ne 2 ]; then echo "FAIL $f: exit $rc, expected 2 ($err)"; fail=1; continue; fi
  case "$err" in *"$f"*) ;; *) echo "FAIL $f: message does not name the file: $err"; fail=1 ;; esac
  if [ -n "$field" ]; then
    case "$err" in *"\`$field\`"*) ;; *) echo "FAIL $f: message does not name \`$field\`: $err"; fail=1 ;; esac
  fi
  case "$err" in *"$message"*) ;; *) echo "FAIL $f: message lacks '$message': $err"; fail=1 ;; esac
done
# bad --set assignments and command-line errors
check() {  # expected-rc expected-text args...
  local want="$1" text="$2"; shift 2
  local err; err="$("$cmpc" "$@" 2>&1 >/dev/null)"; local rc=$?
  if [ "$rc" -ne "$want" ]; then echo "FAIL cmpc $*: exit $rc, expected $want ($err)"; fail=1; return; fi
  case "$err" in *"$text"*) ;; *) echo "FAIL cmpc $*: message lacks '$text': $err"; fail=1 ;; esac
}
check 2 '`durationz`: unknown key' run scenarios/stand_up.yaml --out "$out/y" --set durationz=3
check 2 '`commands[4].gait`' run scenarios/stand_up.yaml --out "$out/y" --set 'commands[4].gait=trot'
check 2 '`duration_s`: expected a number' run scenarios/stand_up.yaml --out "$out/y" --set duration_s=abc
check 2 'no such file' run no/such/scenario.yaml --out "$out/y"
# a robot file's error names the robot file and its own line, not the scenario's
check 2 'tests/data/robots/non_scalar_key.yaml:4: field `[1, 2]`: expected a name as the key' \
  run scenarios/stand_up.yaml --out "$out/y" --set robot=../tests/data/robots/non_scalar_key.yaml
check 2 'no such folder' suite no/such/folder
# names longer than the file system allows (ENAMETOOLONG) are bad input too, not an escaping
# std::filesystem error (found by the scenario-loader fuzzer)
long_name="$(printf 'd%.0s' $(seq 300))"
check 2 'no such folder' suite "$long_name"
check 2 'no such folder' plot "$long_name"
check 2 '--out' sweep scenarios/stand.yaml --runs 1 --out "$out/$long_name"
check 2 '' run
# a value given with --set is named by its argument, not by a line of the file
check 2 "scenarios/stand_up.yaml (--set 'commands[0].vx_mps=1e9'): field \`commands[0].vx_mps\`: expected a number in [-10, 10]" \
  run scenarios/stand_up.yaml --out "$out/y" --set 'commands[0].vx_mps=1e9'
check 2 '`robot_overrides.joint_torque_limit_Nm`: expected a number in (0, 5000]' \
  run scenarios/stand_up.yaml --out "$out/y" --set robot_overrides.joint_torque_limit_Nm=1e6
check 2 'has no entry [3] (it has 1; an index equal to that count appends one)' \
  run scenarios/stand_up.yaml --out "$out/y" --set 'commands[3].vx_mps=1'
# implausible robot parameters: a trunk mass in grams, or in tens of grams
sed 's/^  mass_kg: 26.6$/  mass_kg: 26600/' robots/cheetah3.yaml > "$out/grams.yaml"
mass_line=$(grep -n '^  mass_kg: 26.6$' robots/cheetah3.yaml | cut -d: -f1)
check 2 "grams.yaml:$mass_line: field"' `trunk.mass_kg`: expected a number in [0.5, 500] (kg), got 26600' \
  run scenarios/stand_up.yaml --out "$out/y" --set "robot=$out/grams.yaml"
# a robot file naming an envelope that is not there
sed 's|^envelope: .*|envelope: nowhere.yaml|' robots/cheetah3.yaml > "$out/no_envelope.yaml"
check 2 'no_envelope.yaml: field `envelope`: expected an envelope file' \
  run scenarios/stand_up.yaml --out "$out/y" --set "robot=$out/no_envelope.yaml"
sed 's/^  mass_kg: 26.6$/  mass_kg: 0.0266/' robots/cheetah3.yaml > "$out/tiny.yaml"
check 2 'field `trunk.mass_kg`: expected a number in [0.5, 500] (kg)' run scenarios/stand_up.yaml --out "$out/y" \
  --set "robot=$out/tiny.yaml"
# a negative seed: a short message, not the whole range of a double
err="$("$cmpc" run scenarios/stand_up.yaml --seed -1 2>&1 >/dev/null)"; rc=$?
[ "$rc" -eq 2 ] && [ "${#err}" -lt 160 ] && case "$err" in *"expected a number >= 0, got -1"*) true ;; *) false ;; esac ||
  { echo "FAIL --seed -1: exit $rc, message: $err"; fail=1; }
# bench and qp dump name the valid cases; bench prints nothing to stdout before the error
check 2 'no bench case `trott`; expected bound, gallop, go2_trot, mini_trot, stand, stand16 or trot' bench --case trott
[ -z "$("$cmpc" bench --case trott 2>/dev/null)" ] || { echo "FAIL: bench printed a table before the error"; fail=1; }
check 2 'no bench case `trott`' qp dump --case trott --out "$out/x.qp"
"$cmpc" qp dump --help | grep -q 'bound, gallop, go2_trot, mini_trot, stand, stand16 or trot' || { echo "FAIL: qp dump --help lacks the cases"; fail=1; }
check 2 'missing.qp: cannot open the file' qp solve "$out/missing.qp"
[ "$fail" -eq 0 ] && echo "all bad-input cases rejected with exit 2"
exit "$fail"
