#!/usr/bin/env bash
# The key tables of docs/ (docs/scenarios.md, docs/robot.md, docs/configuration.md) are what the
# binary prints now: `tools/gen_docs.py --check` exits 1 with a diff otherwise (fix: `make docs`).
# Run from a scratch folder: the script finds the repository from its own path.
# Usage (from any directory): bash tests/cli/docs_generated.sh /path/to/cmpc
set -u
CMPC=$(realpath "${1:?usage: docs_generated.sh /path/to/cmpc}")
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
cd "$TMP" || exit 1
/usr/bin/python3 "$ROOT/tools/gen_docs.py" --check --cmpc "$CMPC"
rc=$?
[ "$rc" -eq 0 ] || exit "$rc"

# The check can fail: a copy of the pages with one row changed is stale, and the generator fixes it.
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
mkdir -p "$TMP/root/docs" && cp "$ROOT/README.md" "$TMP/root/" && cp "$ROOT"/docs/*.md "$TMP/root/docs/"
sed -i 's/| `duration_s` | required |/| `duration_s` | 99 |/' "$TMP/root/docs/scenarios.md"
grep -q '| `duration_s` | 99 |' "$TMP/root/docs/scenarios.md" || fail "the row to change is not in docs/scenarios.md"
/usr/bin/python3 "$ROOT/tools/gen_docs.py" --check --cmpc "$CMPC" --root "$TMP/root" > "$TMP/stale.log" 2>&1 \
  && fail "--check passed on a stale page"
grep -q 'docs/scenarios.md differ' "$TMP/stale.log" || { fail "--check did not name the stale page"; cat "$TMP/stale.log"; }
/usr/bin/python3 "$ROOT/tools/gen_docs.py" --cmpc "$CMPC" --root "$TMP/root" > /dev/null || fail "regenerating exited $?"
cmp -s "$ROOT/docs/scenarios.md" "$TMP/root/docs/scenarios.md" || fail "regenerating did not restore the page"
[ "$failures" -eq 0 ] && echo "docs_generated.sh: the generated tables are current and the check catches a stale one"
exit $((failures > 0))
