#!/usr/bin/python3
"""Run a `cmpc sweep` on a Slurm cluster as a job array, wait for it, resubmit what is missing, merge.

Usage: /usr/bin/python3 tools/cluster/slurm_sweep.py --out DIR --tasks N [--cpus-per-task C]
           [--partition P] [--time LIMIT] [--max-running K] [--sbatch-arg ARG ...] [--cmpc PATH]
           [--resubmits R] [--poll-s S] [--no-gather-runs] [--min-survival F] [--dry-run]
           -- SCENARIO.yaml --runs RUNS [any other `cmpc sweep` option: --vary, --set, --seed, ...]

Everything after `--` is the sweep, exactly as `cmpc sweep` takes it (any scenario, robot via
--set robot=..., --vary, --set, --seed, ranges), without --shard, --jobs, --out, --merge and
--index, which this tool sets. Array task i (1..N) runs

    cmpc sweep SWEEP... --shard i/N --jobs $SLURM_CPUS_PER_TASK --out DIR/shards/.i.JOBID.partial

and, when the shard's runs.csv and sweep.json are written, renames that folder to DIR/shards/i
(one rename: a shard folder is either complete or absent). After the array has finished, a shard
is complete when DIR/shards/i/runs.csv holds every run of its slice; the others (a killed,
cancelled, timed-out or failed task, a lost node) are resubmitted as a smaller array of just those
indices, up to --resubmits times. Then

    cmpc sweep --merge DIR/shards/1 ... DIR/shards/N --out DIR/all --gather-runs

writes DIR/all/runs.csv, DIR/all/sweep.json and DIR/all/runs/<index>/ and prints the survival
report. Running the same command again on the same DIR resumes: it waits for a submission that
is still queued or running, submits only the shards that are missing, and merges. DIR/cluster.json
records the sweep and every submission; a different sweep in the same DIR is refused.

Shards that all end with cmpc's exit 2 (bad input, e.g. a wrong --set) are not resubmitted.

Exit status: 0 merged, complete (and survival >= --min-survival); 1 shards still missing after
the resubmissions, or the merge's exit 1 (survival too low, a run failed with an error); 2 bad
input (here, or cmpc's in every failed task) or a Slurm command that failed.
"""
import argparse
import json
import os
import shlex
import shutil
import subprocess
import sys
import time

sys.dont_write_bytecode = True   # no __pycache__ in the source tree for sweep_shards
from sweep_shards import (EXIT_BAD_INPUT, EXIT_FAILED, EXIT_OK, Failure, array_spec, check_sweep_args, merge,
                          missing_shards, remove_partials, shard_complete, runs_done, sweep_runs)

STATE_FILE = "cluster.json"


def run(cmd, check=True):
    """Runs a command, returns (exit code, stdout, stderr); raises Failure when check and it fails."""
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    except FileNotFoundError:
        raise Failure(f"{cmd[0]}: not found on PATH (run this on a Slurm login node, or install slurm-wlm)")
    if check and p.returncode != 0:
        raise Failure(f"{shlex.join(cmd)} exited {p.returncode}: {p.stderr.strip()}")
    return p.returncode, p.stdout, p.stderr


def task_script(state):
    """The batch script of an array task (DIR/task.sh)."""
    out = state["out"]
    sweep = shlex.join([state["cmpc"], "sweep"] + state["sweep"])
    return f"""#!/bin/bash
# One shard of a cmpc sweep, written by tools/cluster/slurm_sweep.py: array task i runs shard i/{state['tasks']}
# into a private folder and renames it to {out}/shards/i once it is complete.
set -u
i=${{SLURM_ARRAY_TASK_ID:?not a Slurm array task}}
partial={shlex.quote(out)}/shards/.$i.${{SLURM_JOB_ID}}.partial
final={shlex.quote(out)}/shards/$i
cd {shlex.quote(state['cwd'])} || exit 2
rm -rf "$partial"
echo "shard $i/{state['tasks']} on $(hostname), job $SLURM_JOB_ID, ${{SLURM_CPUS_PER_TASK:-1}} CPUs"
{sweep} --shard "$i/{state['tasks']}" --jobs "${{SLURM_CPUS_PER_TASK:-1}}" --out "$partial"
rc=$?
# 0: done; 1: done, but a run failed with an error (it is in runs.csv, the merge reports it)
if [ "$rc" -le 1 ] && [ -s "$partial/runs.csv" ] && [ -s "$partial/sweep.json" ]; then
  rm -rf "$final" && mv "$partial" "$final" && exit 0
fi
echo "shard $i: cmpc sweep exited $rc; $partial is left until the shard is resubmitted" >&2
exit $(( rc == 0 ? 1 : rc ))
"""


def load_state(out):
    path = os.path.join(out, STATE_FILE)
    if not os.path.exists(path):
        return None
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        raise Failure(f"{path}: not a {STATE_FILE} of slurm_sweep.py ({e}): use another --out or remove it")


def save_state(state):
    path = os.path.join(state["out"], STATE_FILE)
    with open(path + ".tmp", "w", encoding="utf-8") as f:
        json.dump(state, f, indent=2)
        f.write("\n")
    os.replace(path + ".tmp", path)


# --- Slurm -------------------------------------------------------------------------------------------

def sbatch_command(state, opts, indices):
    out = state["out"]
    array = array_spec(indices) + (f"%{opts.max_running}" if opts.max_running else "")
    cmd = ["sbatch", "--parsable", f"--array={array}", f"--cpus-per-task={opts.cpus_per_task}",
           f"--job-name={opts.job_name or 'cmpc-sweep'}", f"--chdir={state['cwd']}",
           f"--output={os.path.join(out, 'logs', '%A_%a.out')}"]
    if opts.partition:
        cmd.append(f"--partition={opts.partition}")
    if opts.time:
        cmd.append(f"--time={opts.time}")
    cmd += opts.sbatch_arg or []
    return cmd + [os.path.join(out, "task.sh")]


def submit(state, opts, indices):
    remove_partials(opts.out, indices)   # what dead tasks of these shards left (their logs stay in logs/)
    _, stdout, _ = run(sbatch_command(state, opts, indices))
    job = stdout.strip().split(";")[0]   # --parsable: "JOBID" or "JOBID;CLUSTER"
    if not job.isdigit():
        raise Failure(f"sbatch printed '{stdout.strip()}': expected a job id")
    state["submissions"].append({"job": job, "shards": indices, "time": time.strftime("%Y-%m-%dT%H:%M:%S")})
    save_state(state)
    print(f"submitted job array {job}: shards {array_spec(indices)} of {state['tasks']} "
          f"({opts.cpus_per_task} CPUs per task)", flush=True)
    return job


def queued_tasks(job):
    """{array task id: squeue state} of the tasks of `job` still pending or running ({} when none)."""
    rc, stdout, stderr = run(["squeue", "-h", "-r", "-j", job, "-o", "%K %t"], check=False)
    if rc != 0:
        if "Invalid job id" in stderr:   # finished long enough ago that slurmctld forgot it
            return {}
        raise Failure(f"squeue -j {job} exited {rc}: {stderr.strip()}")
    tasks = {}
    for line in stdout.splitlines():
        fields = line.split()
        if len(fields) == 2 and fields[0].isdigit():
            tasks[int(fields[0])] = fields[1]
    return tasks


def task_outcomes(job):
    """{array task id: 'STATE exit X:Y'} from scontrol, while slurmctld still knows the job."""
    rc, stdout, _ = run(["scontrol", "-o", "show", "job", job], check=False)
    outcomes = {}
    for line in stdout.splitlines() if rc == 0 else []:
        fields = dict(f.split("=", 1) for f in line.split() if "=" in f)
        if fields.get("ArrayTaskId", "").isdigit():
            outcomes[int(fields["ArrayTaskId"])] = f"{fields.get('JobState', '?')} exit {fields.get('ExitCode', '?')}"
    return outcomes


def wait_for(job, state, opts, runs):
    """Polls until no task of `job` is pending or running, with a progress line on stderr."""
    tty = sys.stderr.isatty()
    start, transient = time.monotonic(), 0
    last_shards, last_print = None, 0.0   # not on a terminal: a line when the shard counts change, or every 30 s
    while True:
        try:
            queued = queued_tasks(job)
            transient = 0
        except Failure:
            transient += 1            # slurmctld busy or restarting: try again for a while
            if transient * opts.poll_s > 120:
                raise
            queued = None
        if queued is not None:
            running = sum(1 for s in queued.values() if s != "PD")   # R, or CG (completing), ...
            complete = sum(1 for i in range(1, state["tasks"] + 1) if shard_complete(opts.out, i, runs, state["tasks"]))
            shards = (f"job {job}: shards complete {complete}/{state['tasks']}, running {running}, "
                      f"queued {len(queued) - running}")
            now = time.monotonic()
            line = f"{shards}; runs done {runs_done(opts.out, runs, state['tasks'])}/{runs}; elapsed {now - start:.0f} s"
            if tty:
                sys.stderr.write("\r" + line + "  ")
            elif shards != last_shards or now - last_print >= 30 or not queued:
                sys.stderr.write(line + "\n")
                last_shards, last_print = shards, now
            sys.stderr.flush()
            if not queued:
                if tty:
                    sys.stderr.write("\n")
                return
        time.sleep(opts.poll_s)


# --- the whole run -----------------------------------------------------------------------------------

def prepare(opts, sweep_args):
    out = opts.out
    cmpc = shutil.which(opts.cmpc) if os.sep not in opts.cmpc else opts.cmpc
    if not cmpc or not os.access(cmpc, os.X_OK):
        raise Failure(f"--cmpc {opts.cmpc}: not an executable (give the path of the cmpc binary)")
    state = {"sweep": sweep_args, "tasks": opts.tasks, "cmpc": os.path.abspath(cmpc), "cwd": os.getcwd(),
             "out": out, "submissions": []}
    old = load_state(out)
    if old is not None:
        for key in ("sweep", "tasks", "cmpc", "cwd"):
            if old.get(key) != state[key]:
                raise Failure(f"{out}/{STATE_FILE}: this folder holds a different sweep ({key}: "
                              f"{json.dumps(old.get(key))}, now {json.dumps(state[key])}): use another --out")
        state["submissions"] = old.get("submissions", [])
    if not opts.dry_run:
        try:
            os.makedirs(os.path.join(out, "shards"), exist_ok=True)
            os.makedirs(os.path.join(out, "logs"), exist_ok=True)
        except OSError as e:
            raise Failure(f"--out {out}: {e}")
        save_state(state)
        with open(os.path.join(out, "task.sh"), "w", encoding="utf-8") as f:
            f.write(task_script(state))
        os.chmod(os.path.join(out, "task.sh"), 0o755)
    return state


def explain(opts, job, missing):
    """Prints why the shards of `job` in `missing` did not complete; returns their Slurm outcomes."""
    outcomes = task_outcomes(job)
    for i in missing:
        log = os.path.join(opts.out, "logs", f"{job}_{i}.out")
        tail = ""
        if os.path.exists(log):
            with open(log, encoding="utf-8", errors="replace") as f:   # the last line of cmpc (not of task.sh)
                lines = [x.rstrip() for x in f if x.strip() and not x.startswith(f"shard {i}: cmpc sweep exited")]
            last = lines[-1] if lines else "(empty)"
            tail = f"; log {log}: {last[:200]}{'...' if len(last) > 200 else ''}"
        print(f"  shard {i}: {outcomes.get(i, 'no Slurm record')}{tail}", flush=True)
    return outcomes


def main_with(opts, sweep_args):
    check_sweep_args(sweep_args)
    runs = sweep_runs(sweep_args)
    if opts.tasks > runs:
        raise Failure(f"--tasks {opts.tasks}: more tasks than the sweep's {runs} runs")
    state = prepare(opts, sweep_args)
    if opts.dry_run:
        print(shlex.join(sbatch_command(state, opts, list(range(1, opts.tasks + 1)))))
        print(task_script(state), end="")
        return EXIT_OK
    # a submission of an earlier invocation still queued or running: wait for it first
    if state["submissions"] and queued_tasks(state["submissions"][-1]["job"]):
        job = state["submissions"][-1]["job"]
        print(f"job array {job} (submitted earlier) is still queued or running: waiting for it", flush=True)
        wait_for(job, state, opts, runs)
    attempts = 0
    while True:
        missing = missing_shards(opts.out, runs, state["tasks"])
        if not missing:
            break
        if state["submissions"] and attempts > 0:
            job = state["submissions"][-1]["job"]
            print(f"job array {job}: {len(missing)} shard(s) did not complete:", flush=True)
            outcomes = explain(opts, job, missing)
            if all(outcomes.get(i, "").endswith("exit 2:0") for i in missing):   # cmpc's bad input: would fail again
                print("every missing shard ended with cmpc's exit 2 (bad input; see the logs): not resubmitting",
                      flush=True)
                return EXIT_BAD_INPUT
        if attempts > opts.resubmits:
            print(f"giving up after {opts.resubmits} resubmission(s): shards {array_spec(missing)} missing; "
                  f"run the same command again to resubmit them", flush=True)
            return EXIT_FAILED
        if attempts > 0:
            print(f"resubmitting shards {array_spec(missing)} (resubmission {attempts} of {opts.resubmits})", flush=True)
        job = submit(state, opts, missing)
        wait_for(job, state, opts, runs)
        attempts += 1
    print(f"all {state['tasks']} shards complete ({runs} runs)", flush=True)
    return merge(state["cmpc"], opts.out, state["tasks"], opts.gather_runs, opts.min_survival)


def parse(argv):
    if "--" in argv:
        k = argv.index("--")
        own, sweep_args = argv[:k], argv[k + 1:]
    else:
        own, sweep_args = argv, []
    p = argparse.ArgumentParser(
        prog="slurm_sweep.py", description="Run a cmpc sweep as a Slurm job array: submit, wait, resubmit what is "
        "missing, merge.", usage="%(prog)s --out DIR --tasks N [options] -- SCENARIO.yaml --runs RUNS [sweep options]",
        epilog="Everything after -- goes to `cmpc sweep` (not --shard, --jobs, --out, --merge, --index). "
        "Exit: 0 merged and complete, 1 shards missing or the merge's 1, 2 bad input or a Slurm error.")
    p.add_argument("--out", required=True, help="output folder (shards/, logs/, all/, cluster.json); "
                   "on a shared file system that every node sees")
    p.add_argument("--tasks", type=int, required=True, help="array tasks = shards of the sweep")
    p.add_argument("--cpus-per-task", type=int, default=1, help="CPUs per task; each task runs that many "
                   "runs at once (cmpc sweep --jobs)")
    p.add_argument("--partition", help="sbatch --partition")
    p.add_argument("--time", help="sbatch --time: a task's time limit (e.g. 30:00); a task over it is "
                   "resubmitted, so give it room")
    p.add_argument("--max-running", type=int, help="at most this many tasks at once (--array=...%%K)")
    p.add_argument("--job-name", help="sbatch --job-name (default cmpc-sweep)")
    p.add_argument("--sbatch-arg", action="append", help="one more sbatch option, e.g. --sbatch-arg=--account=X "
                   "(repeatable)")
    p.add_argument("--cmpc", default="cmpc", help="the cmpc binary (on a path every node sees; default: cmpc on PATH)")
    p.add_argument("--resubmits", type=int, default=2, help="resubmissions of missing shards (default 2)")
    p.add_argument("--poll-s", type=float, default=5.0, help="seconds between squeue polls (default 5)")
    p.add_argument("--no-gather-runs", dest="gather_runs", action="store_false",
                   help="merge runs.csv only, not the per-run folders runs/<index>/")
    p.add_argument("--min-survival", type=float, help="the merge exits 1 below this survival fraction")
    p.add_argument("--dry-run", action="store_true", help="print the sbatch command and the task script only")
    opts = p.parse_args(own)
    for name in ("tasks", "cpus_per_task"):
        if getattr(opts, name) < 1:
            p.error(f"--{name.replace('_', '-')} {getattr(opts, name)}: expected a whole number >= 1")
    if opts.resubmits < 0 or opts.poll_s <= 0 or (opts.max_running is not None and opts.max_running < 1):
        p.error("--resubmits >= 0, --poll-s > 0 and --max-running >= 1 expected")
    opts.out = os.path.abspath(opts.out)
    return opts, sweep_args


def main(argv):
    opts, sweep_args = parse(argv)
    try:
        return main_with(opts, sweep_args)
    except Failure as e:
        print(f"slurm_sweep.py: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("\nslurm_sweep.py: interrupted; submitted jobs keep running (scancel them, or run the same "
              "command again to wait for them and merge)", file=sys.stderr)
        return EXIT_FAILED


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
