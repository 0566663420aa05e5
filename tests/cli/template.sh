#!/usr/bin/env bash
# scenarios/template/TEMPLATE.yaml, the commented scenario with every key, is accepted and passes
# (`cmpc run`, exit 0), and names every key that `cmpc config --scenario` lists: a key added to the
# scenario file's tables without a line in the template fails here.
# Usage (from any directory): bash tests/cli/template.sh /path/to/cmpc
set -u
CMPC=${1:?usage: template.sh /path/to/cmpc}
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
TEMPLATE=$ROOT/scenarios/template/TEMPLATE.yaml
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

"$CMPC" run "$TEMPLATE" --out "$TMP/run" --log-hz 50 > "$TMP/run.log" 2>&1 \
  || { fail "cmpc run TEMPLATE.yaml exited $?"; cat "$TMP/run.log"; }
grep -q "^template: PASSED" "$TMP/run.log" || { fail "the template run did not pass"; cat "$TMP/run.log"; }

keys=$("$CMPC" config --scenario | awk '{print $1}') || fail "cmpc config --scenario exited $?"
for key in $keys; do
  leaf=${key##*.}
  [ "$key" = "controller_overrides.<key>" ] && leaf=controller_overrides
  grep -Eq "(^|[ {,-])$leaf:" "$TEMPLATE" || fail "$key (listed by cmpc config --scenario) is not in $TEMPLATE"
done
for type in slope stairs debris rough; do
  grep -Eq "type: $type\b" "$TEMPLATE" || fail "no terrain feature of type $type in the template"
done

[ "$failures" -eq 0 ] && echo "template.sh: the template runs and names every scenario key"
exit $((failures > 0))
