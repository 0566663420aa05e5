#!/usr/bin/env bash
# cluster.dask_sweep: a sweep run on a real local Dask cluster (`dask scheduler` and `dask worker`
# with 2 single-thread workers, started by this test on 127.0.0.1 and a free port) by
# tools/cluster/dask_sweep.py equals the same sweep run locally (tests/cluster/compare_sweeps.py:
# runs.csv run by run but wall time, every log.csv byte-identical); shard 3's cmpc is killed
# (SIGKILL) while it runs, and the tool reports it, resubmits shard 3 alone and completes. The
# scheduler and workers are stopped by their PIDs, also when a check fails (trap). Without
# Debian's python3-distributed the test FAILS.
set -u
cmpc="$(realpath "$1")"
python3=/usr/bin/python3
tmp="$(mktemp -d /tmp/cmpc-dask-test.XXXXXX)"
driver_pid=""
worker_pid=""
scheduler_pid=""

# alive and not a zombie
alive() { kill -0 "$1" 2> /dev/null && [ "$(awk '{print $3}' "/proc/$1/stat" 2> /dev/null)" != Z ]; }
# stop PID: TERM, up to 15 s, then KILL; 1 when it needed the KILL
stop() {
  local i
  [ -n "$1" ] || return 0
  kill -TERM "$1" 2> /dev/null
  for i in $(seq 75); do alive "$1" || break; sleep 0.2; done
  alive "$1" && { kill -KILL "$1"; wait "$1" 2> /dev/null; return 1; }
  wait "$1" 2> /dev/null
  return 0
}
cleanup() {
  local rc=$?
  [ -n "$driver_pid" ] && stop "$driver_pid"
  # the worker (and its nannies) first: with the scheduler gone first they wait for it
  stop "$worker_pid" || { echo "FAIL: dask worker ignored TERM"; rc=1; }
  stop "$scheduler_pid" || { echo "FAIL: dask scheduler ignored TERM"; rc=1; }
  [ -n "${KEEP_TMP:-}" ] && echo "kept $tmp" || rm -rf "$tmp"
  exit "$rc"
}
trap cleanup EXIT
trap 'echo "interrupted"; exit 1' INT TERM HUP

command -v dask > /dev/null && "$python3" -c "import distributed" \
  || { echo "FAIL: Dask is missing (the Debian package python3-distributed: make deps)"; exit 1; }
port="$("$python3" -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
dask scheduler --host 127.0.0.1 --port "$port" --no-dashboard > "$tmp/scheduler.log" 2>&1 &
scheduler_pid=$!
dask worker "tcp://127.0.0.1:$port" --nworkers 2 --nthreads 1 --no-dashboard --local-directory "$tmp/worker" \
  > "$tmp/worker.log" 2>&1 &
worker_pid=$!

fail=0
sweep=(scenarios/stand.yaml --runs 16 --vary push,friction --seed 11 --set duration_s=2.5 --set initial=standing
       --set 'expect.windows[0].from_s=1.0' --set 'expect.windows[0].to_s=2.5' --push-window-s 0.8 1.2)
"$cmpc" sweep "${sweep[@]}" --jobs 2 --out "$tmp/local" > "$tmp/local.txt" 2>&1 \
  || { echo "FAIL: local sweep"; cat "$tmp/local.txt"; exit 1; }

timeout 180 "$python3" tools/cluster/dask_sweep.py --scheduler "tcp://127.0.0.1:$port" --wait-workers 2 \
  --out "$tmp/dask" --tasks 4 --cmpc "$cmpc" -- "${sweep[@]}" > "$tmp/driver.txt" 2>&1 &
driver_pid=$!

# the cmpc of shard 3: a descendant of the dask worker this test started
descendants() {
  local pid
  for pid in $(cat "/proc/$1/task/"*/children 2> /dev/null); do echo "$pid"; descendants "$pid"; done
}
killed=""
deadline=$(($(date +%s) + 150))
while [ -z "$killed" ] && alive "$driver_pid" && [ "$(date +%s)" -lt "$deadline" ]; do
  for pid in $(descendants "$worker_pid"); do
    if [ "$(cat "/proc/$pid/comm" 2> /dev/null)" = cmpc ] && tr '\0' ' ' < "/proc/$pid/cmdline" | grep -q -- "--shard 3/4"; then
      kill -KILL "$pid" && killed="$pid" && break
    fi
  done
  [ -n "$killed" ] || sleep 0.1
done
[ -n "$killed" ] || { echo "FAIL: never saw shard 3 running (to kill it)"; fail=1; }
wait "$driver_pid"
rc=$?
driver_pid=""
[ "$rc" -eq 0 ] || { echo "FAIL: dask_sweep.py exited $rc"; fail=1; }
if [ -n "$killed" ]; then
  grep -q "shard 3: FAILED, exit -9" "$tmp/driver.txt" || { echo "FAIL: the killed shard 3 was not reported"; fail=1; }
  grep -q "resubmitting shards 3 " "$tmp/driver.txt" || { echo "FAIL: shard 3 alone was not resubmitted"; fail=1; }
fi
grep -q "all 4 shards complete (16 runs)" "$tmp/driver.txt" || { echo "FAIL: not all shards complete"; fail=1; }
[ "$fail" -eq 0 ] || { cat "$tmp/driver.txt"; tail -n 20 "$tmp/worker.log"; }
"$python3" tests/cluster/compare_sweeps.py "$tmp/local" "$tmp/dask/all" 16 4 || fail=1
[ "$fail" -eq 0 ] && echo "cluster.dask_sweep: OK (shard 3 killed, resubmitted; merged result equals the local sweep)"
exit "$fail"
