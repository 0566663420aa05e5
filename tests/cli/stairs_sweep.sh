#!/usr/bin/env bash
# The blind stairs (scenarios/stairs_flying_trot.yaml) on more than its one committed seed: a
# 20-run sweep with random debris layouts and sensor noise (deterministic: the sweep is seeded)
# must keep at least 70% of the runs on their feet (measured 90%; 100 runs: see the scenario's
# header). A controller change that makes the descent fragile fails here even when the committed
# seed still passes.
set -u
cmpc="$1"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
"$cmpc" sweep scenarios/stairs_flying_trot.yaml --runs 20 --vary terrain_seed --jobs 2 --min-survival 0.7 \
  > "$out/sweep.txt" 2> /dev/null
rc=$?
cat "$out/sweep.txt"
[ "$rc" -eq 0 ] || { echo "FAIL: stairs survival below 70% (exit $rc)"; exit 1; }
echo "stairs sweep survival at or above 70%"
