#!/usr/bin/env bash
# `cmpc qp solve` on the hand-written QPs of tests/data/qp: exit codes, printed status,
# error messages that name file and line, and U in the OUT file against known solutions.
# Usage (from the repository root): bash tests/cli/qp_solve.sh /path/to/cmpc
set -u
CMPC=${1:?usage: qp_solve.sh /path/to/cmpc}
DATA=tests/data/qp
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
failures=0

fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# run NAME EXPECTED_EXIT ARGS...: runs cmpc, keeps stdout+stderr in $TMP/NAME.log
run() {
  local name=$1 expected=$2
  shift 2
  "$CMPC" "$@" >"$TMP/$name.log" 2>&1
  local rc=$?
  if [ "$rc" -ne "$expected" ]; then
    fail "$name: exit $rc, expected $expected"
    sed 's/^/    /' "$TMP/$name.log"
  fi
}

expect_text() {  # expect_text NAME TEXT
  grep -qF -- "$2" "$TMP/$1.log" || { fail "$1: output lacks '$2'"; sed 's/^/    /' "$TMP/$1.log"; }
}

# check_u FILE TOL V1 V2 ...: the line after 'U' in FILE holds the expected numbers
check_u() {
  local file=$1 tol=$2
  shift 2
  [ -f "$file" ] || { fail "$file not written"; return; }
  local u
  u=$(awk 'found { print; exit } $1 == "U" { found = 1 }' "$file")
  [ -n "$u" ] || { fail "$file has no U block"; return; }
  awk -v u="$u" -v want="$*" -v tol="$tol" 'BEGIN {
        n = split(u, got, " "); k = split(want, exp_, " ");
        if (n != k) { print "    U has " n " numbers, expected " k; exit 1 }
        for (i = 1; i <= n; i++) {
          d = got[i] - exp_[i]; if (d < 0) d = -d;
          if (d > tol) { print "    U[" i "] = " got[i] ", expected " exp_[i]; exit 1 }
        }
      }' || fail "$file: U differs from the known solution"
}

# check_u_like FILE REF TOL: the U blocks of FILE and REF agree to TOL relative (inf-norm, to max(1, |U_ref|))
check_u_like() {
  local file=$1 ref=$2 tol=$3
  [ -f "$file" ] || { fail "$file not written"; return; }
  local u v
  u=$(awk 'found { print; exit } $1 == "U" { found = 1 }' "$file")
  v=$(awk 'found { print; exit } $1 == "U" { found = 1 }' "$ref")
  awk -v u="$u" -v v="$v" -v tol="$tol" 'BEGIN {
        n = split(u, got, " "); k = split(v, want, " ");
        if (n != k || n == 0) { print "    U has " n " numbers, expected " k; exit 1 }
        scale = 1; worst = 0;
        for (i = 1; i <= n; i++) { a = want[i] < 0 ? -want[i] : want[i]; if (a > scale) scale = a }
        for (i = 1; i <= n; i++) { d = got[i] - want[i]; if (d < 0) d = -d; if (d > worst) worst = d }
        if (worst > tol * scale) { print "    max |U - U_ref| = " worst ", allowed " tol * scale; exit 1 }
      }' || fail "$file: U differs from $ref"
}

# check_number NAME KEY VALUE TOL: the line 'KEY: x' of the log has |x - VALUE| <= TOL
check_number() {
  awk -v key="$2:" -v want="$3" -v tol="$4" '$1 == key { d = $2 - want; if (d < 0) d = -d; ok = d <= tol }
      END { exit ok ? 0 : 1 }' "$TMP/$1.log" || { fail "$1: $2 is not $3"; sed 's/^/    /' "$TMP/$1.log"; }
}

for solver in least_distance active_set ipm; do
  tol=1e-9
  [ "$solver" = ipm ] && tol=1e-6
  run "optimal_$solver" 0 qp solve "$DATA/optimal_small.txt" --out "$TMP/optimal_$solver.txt" --solver "$solver"
  expect_text "optimal_$solver" "status: optimal"
  check_number "optimal_$solver" objective -4.74 1e-8
  expect_text "optimal_$solver" "solve time:"
  expect_text "optimal_$solver" "stationarity:"
  check_u "$TMP/optimal_$solver.txt" "$tol" 0.6 0.4 2
  # the OUT file is itself a valid input that solves to the same point
  run "reread_$solver" 0 qp solve "$TMP/optimal_$solver.txt" --solver "$solver"

  run "scaled_$solver" 0 qp solve "$DATA/badly_scaled.txt" --out "$TMP/scaled_$solver.txt" --solver "$solver"
  expect_text "scaled_$solver" "status: optimal"
  check_u "$TMP/scaled_$solver.txt" "$tol" 0.5 1 2

  run "degenerate_$solver" 0 qp solve "$DATA/degenerate.txt" --out "$TMP/degenerate_$solver.txt" --solver "$solver"
  expect_text "degenerate_$solver" "status: optimal"
  check_u "$TMP/degenerate_$solver.txt" "$tol" 0 0 0

  run "infeasible_$solver" 1 qp solve "$DATA/infeasible.txt" --out "$TMP/none.txt" --solver "$solver"
  expect_text "infeasible_$solver" "status: infeasible"
  [ -f "$TMP/none.txt" ] && fail "infeasible_$solver: OUT written for an infeasible QP"
  run "bounds_$solver" 1 qp solve "$DATA/infeasible_bounds.txt" --solver "$solver"
  expect_text "bounds_$solver" "status: infeasible"
done

# Ill-conditioned and badly scaled QPs (H condition 1e6..1e9, rows scaled over 1e-6..1e6, near
# dependent rows; the U block of each file is the reference answer): every solver is either
# optimal and right (exit 0, U to 1e-6 relative), or says it is not (exit 1, a non-optimal
# status, no OUT). Never optimal and wrong. The default solver must get them right.
for file in ill_conditioned_hessian ill_conditioned_tridiagonal ill_conditioned_scaled_rows \
            badly_scaled_rows near_dependent_rows; do
  for solver in least_distance active_set ipm; do
    name="${file}_$solver"
    rm -f "$TMP/$name.txt"
    "$CMPC" qp solve "$DATA/$file.txt" --out "$TMP/$name.txt" --solver "$solver" >"$TMP/$name.log" 2>&1
    rc=$?
    if [ "$rc" -eq 0 ]; then
      expect_text "$name" "status: optimal"
      check_u_like "$TMP/$name.txt" "$DATA/$file.txt" 1e-6
      # optimal promises residuals within the solvers' tolerances (1e-9)
      awk '/^(stationarity|primal infeasibility|dual infeasibility|complementarity):/ {
             if ($NF + 0 > 1e-9) { print "    " $0 " above 1e-9"; bad = 1 } } END { exit bad }' \
          "$TMP/$name.log" || fail "$name: optimal with residuals above the tolerance"
    elif [ "$rc" -eq 1 ]; then
      grep -qE "status: (numerical_failure|iteration_limit)" "$TMP/$name.log" ||
        { fail "$name: exit 1 without a numerical status"; sed 's/^/    /' "$TMP/$name.log"; }
      expect_text "$name" "primal infeasibility:"
      [ -f "$TMP/$name.txt" ] && fail "$name: OUT written for a non-optimal result"
      [ "$solver" = least_distance ] && fail "$name: the default solver did not recover the accuracy"
    else
      fail "$name: exit $rc"
      sed 's/^/    /' "$TMP/$name.log"
    fi
  done
done

# a numerical failure (H not positive definite) is not optimal: exit 1, residuals printed
for solver in least_distance active_set ipm; do
  run "indefinite_$solver" 1 qp solve "$DATA/not_positive_definite.txt" --out "$TMP/indefinite.txt" --solver "$solver"
  expect_text "indefinite_$solver" "status: numerical_failure"
  expect_text "indefinite_$solver" "stationarity:"
  [ -f "$TMP/indefinite.txt" ] && fail "indefinite_$solver: OUT written for a numerical failure"
done

run default 0 qp solve "$DATA/optimal_small.txt"
expect_text default "solver: least_distance"

run cap 1 qp solve "$DATA/optimal_small.txt" --max-iterations 1
expect_text cap "status: iteration_limit"

run rows 2 qp solve "$DATA/malformed_row_count.txt"
expect_text rows "malformed_row_count.txt:6: H row 2 has 3 numbers, expected 2"
run asym 2 qp solve "$DATA/malformed_asymmetric.txt"
expect_text asym "malformed_asymmetric.txt:6: H is not symmetric"
run nan 2 qp solve "$DATA/malformed_not_a_number.txt"
expect_text nan "malformed_not_a_number.txt:8: g, entry 2: 'zero' is not a number"
run missing 2 qp solve "$DATA/malformed_missing_block.txt"
expect_text missing "malformed_missing_block.txt:13: unexpected end of file, expected 'ub'"
run nofile 2 qp solve "$TMP/does_not_exist.txt"
expect_text nofile "cannot open the file"
run badsolver 2 qp solve "$DATA/optimal_small.txt" --solver simplex

if [ "$failures" -ne 0 ]; then
  echo "qp_solve.sh: $failures check(s) failed"
  exit 1
fi
echo "qp_solve.sh: all checks passed"
