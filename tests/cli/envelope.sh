#!/usr/bin/env bash
# tools/envelope.py measures a gait's limits on several noise seeds and writes an envelope file the
# controller reads: one gait, two seeds, a tiny grid (in place, 0.5 m/s, one lower body height),
# then a robot file naming the written envelope runs a scenario that asks for a gait the envelope
# does not list (refused: log bit 32) and a speed beyond it (clamped: bit 64). It runs from a
# scratch folder outside the repository.
# Usage (from any directory): bash tests/cli/envelope.sh /path/to/cmpc
set -u
CMPC=$(realpath "${1:?usage: envelope.sh /path/to/cmpc}")
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
cd "$TMP" || exit 1
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

/usr/bin/python3 "$ROOT/tools/envelope.py" --cmpc "$CMPC" --gaits trot --axes vx,height --seeds 2 --min-held 2 \
  --vx-limit 0.5 --height-step 0.1 --jobs 2 --out "$TMP/m" --write "$TMP/env.yaml" --markdown "$TMP/env.md" \
  > "$TMP/m.log" 2>&1 || { fail "envelope.py exit $?"; cat "$TMP/m.log"; }
grep -q '^  trot:$' "$TMP/env.yaml" || { fail "trot is not listed"; cat "$TMP/env.yaml"; }
grep -q '^    vx_mps: \[0, 0.5\]$' "$TMP/env.yaml" || fail "trot's forward limit is not 0.5 (backward not measured: 0)"
grep -q '^seeds: 2$' "$TMP/env.yaml" && grep -q '^min_held: 2$' "$TMP/env.yaml" || fail "seeds and min_held not stated"
grep -q 'gallop' "$TMP/env.yaml" && fail "gallop was not measured and must not be listed"
grep -Eq '^\| trot \| 0.5 / 0.5 \| 0 / not measured \|' "$TMP/env.md" || { fail "markdown row"; cat "$TMP/env.md"; }
[ "$(grep -c '"gait": "trot"' "$TMP/m/levels.json")" -ge 3 ] || fail "levels.json lacks the levels"

# a robot file naming the new envelope: gallop is refused, 2 m/s clamped to 0.5
sed "s|^envelope: .*|envelope: $TMP/env.yaml|" "$ROOT/robots/cheetah3.yaml" > "$TMP/robot.yaml"
cat > "$TMP/refused.yaml" <<YAML
name: refused
robot: $TMP/robot.yaml
duration_s: 4
estimator: ground_truth
initial: standing
commands:
  - {t_s: 0.0, gait: stand}
  - {t_s: 0.5, gait: trot}
  - {t_s: 1.0, gait: gallop, vx_mps: 2.0}
expect:
  no_fall: true
  windows:
    - {from_s: 3.0, to_s: 4.0, vx_mps: [0.4, 0.6]}
YAML
"$CMPC" run "$TMP/refused.yaml" --out "$TMP/r" --log-hz 50 > "$TMP/r.log" 2>&1 || { fail "run exit $?"; cat "$TMP/r.log"; }
/usr/bin/python3 - "$TMP/r/log.csv" <<'PY' || fail "the log does not show the refusal and the clamp"
import csv, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if float(r["t_s"]) >= 1.5]
assert rows and all(r["guard_gait"] == "trot" for r in rows), "gallop was not refused"
assert all(int(r["guard_flags"]) & 32 and int(r["guard_flags"]) & 64 for r in rows), "flags 32 and 64 not set"
assert all(abs(float(r["guard_vx_mps"])) <= 0.5 + 1e-9 for r in rows), "the command left the envelope"
PY

[ "$failures" -eq 0 ] && echo "envelope.sh: all checks passed"
exit $((failures > 0))
