#!/usr/bin/env bash
# `cmpc qp dump` writes every bench case's condensed QP in the dump format; `cmpc qp solve` reads
# it back and our solvers find the U the dump carries: the active-set ones to 1e-6 relative (they
# land on 1e-12), the interior point to 1e-5 (it stops at a 1e-9 relative residual and gap, which
# along the Hessian's flattest directions leaves 1e-7..1.1e-6 in U; the rotary gallop's case is the
# 1.1e-6, with the objective equal to 4e-14 relative); bad cases exit 2.
# Usage (from the repository root): bash tests/cli/qp_dump.sh /path/to/cmpc
set -u
CMPC=${1:?usage: qp_dump.sh /path/to/cmpc}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

u_line() { awk 'f { print; exit } $1 == "U" { f = 1 }' "$1"; }

for case in stand trot bound gallop stand16; do
  "$CMPC" qp dump --case "$case" --out "$TMP/$case.qp" > "$TMP/$case.log" 2>&1 || { fail "dump $case: exit $?"; cat "$TMP/$case.log"; continue; }
  grep -q '^# cmpc condensed QP' "$TMP/$case.qp" || fail "$case: no header line"
  n=$(awk '$1 == "n" { print $2; exit }' "$TMP/$case.qp")
  m=$(awk '$1 == "m" { print $2; exit }' "$TMP/$case.qp")
  [ "$n" -gt 0 ] && [ "$m" -eq $((5 * n / 3)) ] || fail "$case: n=$n m=$m (5 rows per stance foot expected)"
  for solver in least_distance active_set ipm; do
    "$CMPC" qp solve "$TMP/$case.qp" --solver "$solver" --out "$TMP/$case.$solver.qp" > "$TMP/$case.$solver.log" 2>&1 \
      || { fail "solve $case with $solver: exit $?"; cat "$TMP/$case.$solver.log"; continue; }
    tol=1e-6; [ "$solver" = ipm ] && tol=1e-5
    paste <(u_line "$TMP/$case.qp" | tr ' ' '\n') <(u_line "$TMP/$case.$solver.qp" | tr ' ' '\n') |
      awk -v c="$case" -v s="$solver" -v tol="$tol" '{ d = $1 - $2; if (d < 0) d = -d; if (d > tol * (1 + ($1 < 0 ? -$1 : $1))) bad++ }
                                      END { if (NR == 0 || bad > 0) { print "FAIL: " c " " s ": " bad " of " NR " entries differ"; exit 1 } }' \
      || failures=$((failures + 1))
  done
done
"$CMPC" qp dump --case no_such_case --out "$TMP/x.qp" > "$TMP/bad.log" 2>&1
[ $? -eq 2 ] || fail "unknown case: expected exit 2"
grep -q "no_such_case" "$TMP/bad.log" || fail "unknown case: the message does not name the case"

[ "$failures" -eq 0 ] && echo "qp_dump: all checks passed"
exit $((failures > 0))
