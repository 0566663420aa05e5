#!/usr/bin/env bash
# A throw-away single-node Slurm cluster on this machine: munged, slurmctld and slurmd (Debian 12's
# slurm-wlm 22.05 and munge 0.5), run as root without systemd, on the loopback interface only, on
# two free TCP ports, with every file (key, config, state, spool, logs, PIDs) under one folder.
# It is what tests/cluster/slurm_sweep.sh runs tools/cluster/slurm_sweep.py against, and a way to
# try the Slurm sweep on a workstation.
#
#   source tools/cluster/local_slurm.sh
#   local_slurm_start BASE     # exports SLURM_CONF; returns when the node is idle (0) or fails (1)
#   sbatch / squeue / scontrol / scancel ...   # any Slurm client, with SLURM_CONF exported
#   local_slurm_stop BASE      # stops exactly the daemons local_slurm_start started, by their PIDs
#
# or: bash tools/cluster/local_slurm.sh start|stop|status BASE   (then export SLURM_CONF=BASE/etc/slurm.conf)
#
# Contract: start records each daemon's PID in BASE/run/<daemon>.pid as it starts it (munged and
# the Slurm daemons run in the foreground, so the PID is the daemon's own); stop sends TERM to
# those PIDs only, waits up to 15 s, then KILLs what is left, and returns 0 when all are gone.
# Stop first cancels the cluster's jobs and waits (up to 15 s) for them to end, so no job step
# outlives its slurmd. A failed start stops what it had started. Needs root (slurmd runs jobs as their user) and the
# packages slurm-wlm and munge.

# _local_slurm_alive PID: running and not a zombie (a daemon whose starting shell has gone is
# re-parented, and may stay a zombie for a while: kill -0 alone would still see it)
_local_slurm_alive() {
  kill -0 "$1" 2>/dev/null || return 1
  [ "$(awk '{print $3}' "/proc/$1/stat" 2>/dev/null)" != Z ]
}

# _local_slurm_wait SECONDS PID COMMAND...: poll COMMAND every 0.2 s until it succeeds; fail at
# once when the daemon PID has died (a config error), or after SECONDS.
_local_slurm_wait() {
  local deadline=$(($(date +%s) + $1)) pid=$2
  shift 2
  until "$@" > /dev/null 2>&1; do
    _local_slurm_alive "$pid" || { echo "local_slurm: process $pid exited" >&2; return 1; }
    [ "$(date +%s)" -ge "$deadline" ] && { echo "local_slurm: timed out waiting for: $*" >&2; return 1; }
    sleep 0.2
  done
}

# _local_slurm_free_ports N: N distinct free TCP ports on 127.0.0.1 (the kernel picks them)
_local_slurm_free_ports() {
  /usr/bin/python3 - "$1" << 'PY'
import socket, sys
socks = []
for _ in range(int(sys.argv[1])):
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    socks.append(s)
print(" ".join(str(s.getsockname()[1]) for s in socks))
PY
}

_local_slurm_write_conf() {
  local base=$1 ctld_port=$2 slurmd_port=$3 cpus
  cpus=$(nproc)
  cat > "$base/etc/slurm.conf" << EOF
# written by tools/cluster/local_slurm.sh: one node (this machine, as "localhost"), loopback only
ClusterName=cmpc-local
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$base/munge/munge.socket
StateSaveLocation=$base/state
SlurmdSpoolDir=$base/spool
SlurmctldPidFile=$base/run/slurmctld.pidfile
SlurmdPidFile=$base/run/slurmd.pidfile
SlurmctldLogFile=$base/log/slurmctld.log
SlurmdLogFile=$base/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$base/log/jobcomp.txt
MailProg=/bin/true
MpiDefault=none
SwitchType=switch/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
# the default batch_sched_delay=3 adds about a second between array tasks
SchedulerParameters=batch_sched_delay=0
ReturnToService=2
MinJobAge=3600
KillWait=2
InactiveLimit=0
NodeName=localhost NodeAddr=127.0.0.1 NodeHostname=localhost CPUs=$cpus State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO
EOF
}

_local_slurm_node_idle() { [ "$(sinfo -h -n localhost -o %t 2> /dev/null)" = idle ]; }

# _local_slurm_spawn BASE NAME COMMAND...: starts a foreground daemon, records its PID
_local_slurm_spawn() {
  local base=$1 name=$2
  shift 2
  "$@" >> "$base/log/$name.out" 2>&1 &
  echo $! > "$base/run/$name.pid"
}

local_slurm_start() {
  local base=${1:?usage: local_slurm_start BASE} n ports
  case ":$PATH:" in *:/usr/sbin:*) ;; *) PATH=$PATH:/usr/sbin ;; esac
  for n in munged mungekey slurmctld slurmd sinfo; do
    command -v "$n" > /dev/null || {
      echo "local_slurm: $n not found: install the Debian packages slurm-wlm and munge (make deps)" >&2
      return 1
    }
  done
  [ "$(id -u)" -eq 0 ] || { echo "local_slurm: needs root (slurmd runs jobs as their user)" >&2; return 1; }
  [ -e "$base/run" ] && { echo "local_slurm: $base is in use (stop it, or remove the folder)" >&2; return 1; }
  mkdir -p "$base"/{etc,munge,state,spool,run,log} || return 1
  base=$(cd "$base" && pwd)
  chmod 0755 "$base" "$base/munge"   # munged wants the socket's folder searchable by others
  export SLURM_CONF="$base/etc/slurm.conf"

  mungekey -c -f -k "$base/munge/munge.key" > /dev/null && chmod 0400 "$base/munge/munge.key" || return 1
  _local_slurm_spawn "$base" munged munged -F --force --socket="$base/munge/munge.socket" \
    --key-file="$base/munge/munge.key" --pid-file="$base/run/munged.pidfile" \
    --log-file="$base/log/munged.log" --seed-file="$base/munge/munged.seed"
  _local_slurm_wait 15 "$(cat "$base/run/munged.pid")" \
    bash -c "munge -n -S '$base/munge/munge.socket' | unmunge -S '$base/munge/munge.socket'" || {
    echo "local_slurm: munged did not start; $base/log/munged.*:" >&2
    tail -n 5 "$base"/log/munged.* >&2
    local_slurm_stop "$base"
    return 1
  }

  read -r -a ports <<< "$(_local_slurm_free_ports 2)"
  [ "${#ports[@]}" -eq 2 ] || { echo "local_slurm: found no free ports" >&2; local_slurm_stop "$base"; return 1; }
  _local_slurm_write_conf "$base" "${ports[0]}" "${ports[1]}"
  # -D: in the foreground (the recorded PID is the daemon's); -c: no state from an earlier cluster
  _local_slurm_spawn "$base" slurmctld slurmctld -D -c -f "$SLURM_CONF"
  _local_slurm_wait 30 "$(cat "$base/run/slurmctld.pid")" scontrol ping || {
    echo "local_slurm: slurmctld did not start; $base/log/slurmctld.out:" >&2
    tail -n 20 "$base/log/slurmctld.out" >&2
    local_slurm_stop "$base"
    return 1
  }
  _local_slurm_spawn "$base" slurmd slurmd -D -N localhost -f "$SLURM_CONF"
  _local_slurm_wait 60 "$(cat "$base/run/slurmd.pid")" _local_slurm_node_idle || {
    echo "local_slurm: the node did not become idle; $base/log/slurmd.out:" >&2
    sinfo >&2
    tail -n 20 "$base/log/slurmd.out" >&2
    local_slurm_stop "$base"
    return 1
  }
  echo "local_slurm: up in $base (slurmctld on 127.0.0.1:${ports[0]}, slurmd on :${ports[1]}, $(nproc) CPUs);" \
    "export SLURM_CONF=$SLURM_CONF"
}

local_slurm_stop() {
  local base=${1:?usage: local_slurm_stop BASE} n pid pids=() i left
  [ -d "$base/run" ] || return 0
  # cancel what is left and let it end (KillWait: TERM, then KILL after 2 s) while slurmd still
  # runs: a job step whose slurmd is gone keeps running, re-parented, and would be left behind
  if [ -f "$base/etc/slurm.conf" ] && _local_slurm_alive "$(cat "$base/run/slurmctld.pid" 2> /dev/null)"; then
    SLURM_CONF="$base/etc/slurm.conf" scancel --quiet --user=root 2> /dev/null
    for i in $(seq 75); do
      [ -z "$(SLURM_CONF="$base/etc/slurm.conf" squeue -h -o %i 2> /dev/null)" ] && break
      sleep 0.2
    done
  fi
  for n in slurmd slurmctld munged; do
    [ -f "$base/run/$n.pid" ] || continue
    pid=$(cat "$base/run/$n.pid")
    kill -TERM "$pid" 2> /dev/null && pids+=("$pid")
  done
  for i in $(seq 75); do
    left=0
    for pid in "${pids[@]}"; do _local_slurm_alive "$pid" && left=1; done
    [ "$left" -eq 0 ] && break
    sleep 0.2
  done
  left=0
  for pid in "${pids[@]}"; do
    if _local_slurm_alive "$pid"; then
      echo "local_slurm: process $pid ignored TERM for 15 s: killing it" >&2
      kill -KILL "$pid" 2> /dev/null
      left=1
    fi
  done
  [ "${#pids[@]}" -gt 0 ] && wait "${pids[@]}" 2> /dev/null   # reaps them when they are this shell's children
  for pid in "${pids[@]}"; do _local_slurm_alive "$pid" && { echo "local_slurm: process $pid still runs" >&2; left=1; }; done
  rm -f "$base"/run/*.pid
  rmdir "$base/run" 2> /dev/null || rm -rf "$base/run"
  return "$left"
}

local_slurm_status() {
  local base=${1:?usage: local_slurm_status BASE} n pid
  for n in munged slurmctld slurmd; do
    pid=$(cat "$base/run/$n.pid" 2> /dev/null)
    if [ -n "$pid" ] && _local_slurm_alive "$pid"; then echo "$n: running (pid $pid)"; else echo "$n: not running"; fi
  done
  [ -f "$base/etc/slurm.conf" ] && SLURM_CONF="$base/etc/slurm.conf" sinfo 2> /dev/null
  return 0
}

if [ "${BASH_SOURCE[0]}" = "$0" ]; then
  case "${1:-}" in
    start) local_slurm_start "${2:?usage: $0 start BASE}" ;;
    stop) local_slurm_stop "${2:?usage: $0 stop BASE}" ;;
    status) local_slurm_status "${2:?usage: $0 status BASE}" ;;
    *) echo "usage: $0 start|stop|status BASE" >&2; exit 2 ;;
  esac
fi
