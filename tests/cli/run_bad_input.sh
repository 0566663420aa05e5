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
[ "$fail" -eq 0 ] && echo "all bad-input cases rejected with exit 2"
exit "$fail"
