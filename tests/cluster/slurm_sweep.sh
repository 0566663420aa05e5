#!/usr/bin/env bash
# cluster.slurm_sweep: a sweep run as a Slurm job array on a real single-node Slurm cluster
# (munged, slurmctld, slurmd, started by this test on loopback and free ports, in a temp folder)
# by tools/cluster/slurm_sweep.py equals the same sweep run locally:
#   - 32 runs in 4 array tasks (1 CPU each), merged: runs.csv equal to the local sweep's run by run
#     (all columns but the wall-clock ones, mpc_overruns and wall_time_s), every per-run log.csv
#     and the per-run folders byte-identical, sweep.json the same sweep;
#   - array task 3 is killed (SIGKILL to its cmpc process, as the OOM killer would): the tool
#     reports it, resubmits that shard alone, and the result is complete;
#   - run again on the same folder, it submits nothing and merges the same result;
#   - a sweep cmpc refuses (bad input, exit 2 in every task) is reported and not resubmitted.
# The daemons are stopped by their own PIDs, also when the test fails (trap). Without root or the
# packages slurm-wlm and munge the test FAILS: CI installs them (Makefile DEBIAN_PACKAGES).
set -u
cmpc="$(realpath "$1")"
python3=/usr/bin/python3
tmp="$(mktemp -d /tmp/cmpc-slurm-test.XXXXXX)"
driver_pid=""
daemon_pids=()
source tools/cluster/local_slurm.sh

cleanup() {
  local rc=$? pid
  [ -n "$driver_pid" ] && kill "$driver_pid" 2> /dev/null && wait "$driver_pid" 2> /dev/null
  local_slurm_stop "$tmp/slurm" || { echo "FAIL: the Slurm daemons did not stop on TERM"; rc=1; }
  for pid in "${daemon_pids[@]}"; do
    _local_slurm_alive "$pid" && { echo "FAIL: daemon $pid still runs"; rc=1; }
  done
  [ -n "${KEEP_TMP:-}" ] && echo "kept $tmp" || rm -rf "$tmp"
  exit "$rc"
}
trap cleanup EXIT
trap 'echo "interrupted"; exit 1' INT TERM HUP

local_slurm_start "$tmp/slurm" || {
  echo "FAIL: cannot start a local Slurm cluster (needs root and the Debian packages slurm-wlm and munge: make deps)"
  exit 1
}
for f in "$tmp"/slurm/run/*.pid; do daemon_pids+=("$(cat "$f")"); done
[ "${#daemon_pids[@]}" -eq 3 ] || { echo "FAIL: expected 3 daemon PIDs, got ${daemon_pids[*]}"; exit 1; }

fail=0
sweep=(scenarios/stand.yaml --runs 32 --vary push,friction --seed 7 --set duration_s=2.5 --set initial=standing
       --set 'expect.windows[0].from_s=1.0' --set 'expect.windows[0].to_s=2.5' --push-window-s 0.8 1.2)

# the reference: the same sweep, run locally in one process
"$cmpc" sweep "${sweep[@]}" --jobs 2 --out "$tmp/local" > "$tmp/local.txt" 2>&1 \
  || { echo "FAIL: local sweep"; cat "$tmp/local.txt"; exit 1; }

# the Slurm sweep, in the background: task 3 gets killed once it runs
timeout 240 "$python3" tools/cluster/slurm_sweep.py --out "$tmp/cluster" --tasks 4 --cpus-per-task 1 \
  --cmpc "$cmpc" --poll-s 0.2 -- "${sweep[@]}" > "$tmp/driver.txt" 2>&1 &
driver_pid=$!

# the PID of task 3's cmpc process (the job's processes, from slurmd), once it runs
cmpc_pid_of_task() {
  local job pid
  job="$(squeue -h -r -o '%A %K %t' 2> /dev/null | awk -v k="$1" '$2 == k && $3 == "R" {print $1}')"
  [ -n "$job" ] || return 1
  for pid in $(scontrol listpids "$job" 2> /dev/null | awk 'NR > 1 {print $1}'); do
    [ "$(cat "/proc/$pid/comm" 2> /dev/null)" = cmpc ] && { echo "$pid"; return 0; }
  done
  return 1
}
killed=""
deadline=$(($(date +%s) + 180))
while [ -z "$killed" ] && kill -0 "$driver_pid" 2> /dev/null && [ "$(date +%s)" -lt "$deadline" ]; do
  if pid="$(cmpc_pid_of_task 3)"; then
    kill -KILL "$pid" && killed="$pid"
  else
    sleep 0.1
  fi
done
[ -n "$killed" ] || echo "FAIL: never saw array task 3 running (to kill it)"
[ -n "$killed" ] || fail=1
wait "$driver_pid"
rc=$?
driver_pid=""
[ "$rc" -eq 0 ] || { echo "FAIL: slurm_sweep.py exited $rc"; fail=1; }
if [ -n "$killed" ]; then
  grep -q "shard 3: FAILED" "$tmp/driver.txt" || { echo "FAIL: the killed task 3 was not reported as FAILED"; fail=1; }
  grep -q "resubmitting shards 3 " "$tmp/driver.txt" || { echo "FAIL: shard 3 alone was not resubmitted"; fail=1; }
fi
grep -q "all 4 shards complete (32 runs)" "$tmp/driver.txt" || { echo "FAIL: not all shards complete"; fail=1; }
grep -q "shards complete 4/4, running 0, queued 0; runs done 32/32" "$tmp/driver.txt" \
  || { echo "FAIL: no final progress line"; fail=1; }
[ "$fail" -eq 0 ] || cat "$tmp/driver.txt"

# the merged result equals the local sweep: runs.csv (but wall time), per-run folders, sweep.json
"$python3" tests/cluster/compare_sweeps.py "$tmp/local" "$tmp/cluster/all" 32 4 || fail=1

# again on the same folder: nothing to submit, the same merge
timeout 60 "$python3" tools/cluster/slurm_sweep.py --out "$tmp/cluster" --tasks 4 --cpus-per-task 1 \
  --cmpc "$cmpc" --poll-s 0.2 -- "${sweep[@]}" > "$tmp/again.txt" 2>&1 \
  || { echo "FAIL: second slurm_sweep.py"; cat "$tmp/again.txt"; fail=1; }
grep -q "submitted" "$tmp/again.txt" && { echo "FAIL: the second run submitted a job"; cat "$tmp/again.txt"; fail=1; }
submissions="$("$python3" -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["submissions"]))' "$tmp/cluster/cluster.json")"
[ "$submissions" -eq 2 ] || { echo "FAIL: cluster.json lists $submissions submissions, expected 2 (all, then shard 3)"; fail=1; }
# another sweep in the same folder is refused
"$python3" tools/cluster/slurm_sweep.py --out "$tmp/cluster" --tasks 4 --cmpc "$cmpc" -- "${sweep[@]}" --seed 8 \
  > "$tmp/bad.txt" 2>&1
[ $? -eq 2 ] && grep -q "different sweep" "$tmp/bad.txt" || { echo "FAIL: a different sweep in the same --out"; cat "$tmp/bad.txt"; fail=1; }
"$python3" tools/cluster/slurm_sweep.py --out "$tmp/x" --tasks 4 --cmpc "$cmpc" -- "${sweep[@]}" --jobs 2 \
  > "$tmp/bad.txt" 2>&1
[ $? -eq 2 ] && grep -q -- "must not contain --jobs" "$tmp/bad.txt" || { echo "FAIL: --jobs in the sweep"; cat "$tmp/bad.txt"; fail=1; }
# a sweep cmpc refuses (an unknown --set key) fails in every task with exit 2: reported, not resubmitted
timeout 60 "$python3" tools/cluster/slurm_sweep.py --out "$tmp/badset" --tasks 2 --cmpc "$cmpc" --poll-s 0.2 \
  -- scenarios/stand.yaml --runs 2 --set nosuch=1 > "$tmp/bad.txt" 2>&1
[ $? -eq 2 ] && grep -q "not resubmitting" "$tmp/bad.txt" && grep -q "unknown key" "$tmp/bad.txt" \
  && [ "$(grep -c "^submitted" "$tmp/bad.txt")" -eq 1 ] || { echo "FAIL: a bad --set in every task"; cat "$tmp/bad.txt"; fail=1; }
[ "$fail" -eq 0 ] && echo "cluster.slurm_sweep: OK (task 3 killed, resubmitted; merged result equals the local sweep)"
exit "$fail"
