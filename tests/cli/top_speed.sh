#!/usr/bin/env bash
# tools/top_speed.py sweeps a gait's commanded speed and tabulates the top speed held: one gait,
# two speeds (both held by a trot), then a speed it cannot reach (it falls) ends the sweep. It runs
# from a scratch folder outside the repository: the script finds its repository from its own path.
# Usage (from any directory): bash tests/cli/top_speed.sh /path/to/cmpc
set -u
CMPC=$(realpath "${1:?usage: top_speed.sh /path/to/cmpc}")
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
cd "$TMP" || exit 1
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

/usr/bin/python3 "$ROOT/tools/top_speed.py" --cmpc "$CMPC" --gaits trot --speeds 0.5,1.0 --out "$TMP/a" --markdown "$TMP/a.md" \
  > "$TMP/a.log" 2>&1 || { fail "sweep exit $?"; cat "$TMP/a.log"; }
grep -Eq '^\| trot \| 1 \| 0\.9[0-9] \|' "$TMP/a.md" || { fail "trot row: top 1 m/s held, mean 0.9x"; cat "$TMP/a.md"; }
[ -f "$TMP/a/trot_vx_1/summary.json" ] || fail "no run folder per speed"
/usr/bin/python3 "$ROOT/tools/top_speed.py" --cmpc "$CMPC" --gaits trot --speeds 6.0,7.0 --out "$TMP/b" --markdown "$TMP/b.md" \
  > "$TMP/b.log" 2>&1 || fail "sweep b exit $?"
grep -Eq '^\| trot \| none \| .* \| 6 \| - \|$' "$TMP/b.md" || { fail "6 m/s trot must fall and end the sweep"; cat "$TMP/b.md"; }
[ -d "$TMP/b/trot_vx_7" ] && fail "the sweep went on after a fall"

[ "$failures" -eq 0 ] && echo "top_speed.sh: all checks passed"
exit $((failures > 0))
