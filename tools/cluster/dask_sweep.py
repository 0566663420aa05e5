#!/usr/bin/python3
"""Run a `cmpc sweep` on a Dask cluster: one Dask task per shard, resubmit what is missing, merge.

Usage: /usr/bin/python3 tools/cluster/dask_sweep.py --scheduler tcp://HOST:8786 --out DIR --tasks N
           [--cpus-per-task C] [--cmpc PATH] [--resubmits R] [--wait-workers K] [--no-gather-runs]
           [--min-survival F] -- SCENARIO.yaml --runs RUNS [any other `cmpc sweep` option]

The Python sibling of slurm_sweep.py (Debian's python3-distributed): the sweep after `--` is cut
into N shards as there; task i runs on some worker

    cmpc sweep SWEEP... --shard i/N --jobs C --out DIR/shards/.i.dask-ATTEMPT.partial

and renames the folder to DIR/shards/i once complete. Start the workers with `--nthreads 1` (one
shard at a time) and give each C cores (`--cpus-per-task`, cmpc's --jobs); DIR, the cmpc binary
and the folder this is started from must be the same paths on every worker. A shard whose cmpc
was killed or failed, or whose worker died, is listed and resubmitted, up to --resubmits times;
then the shards are merged into DIR/all (runs.csv, sweep.json, runs/<index>/) and the report is
printed. Running it again on the same DIR submits only the missing shards; DIR/dask.json records
the sweep, and a different sweep in the same DIR is refused.

Exit status: 0 merged, complete (and survival >= --min-survival); 1 shards still missing, or the
merge's exit 1; 2 bad input (here, or cmpc's in every failed shard: not resubmitted), or no
scheduler / workers.
"""
import argparse
import json
import os
import shutil
import sys

sys.dont_write_bytecode = True   # no __pycache__ in the source tree for sweep_shards
from sweep_shards import (EXIT_BAD_INPUT, EXIT_FAILED, Failure, array_spec, check_sweep_args, merge,
                          missing_shards, remove_partials, sweep_runs)

STATE_FILE = "dask.json"


def run_shard(cmpc, cwd, sweep, out, i, tasks, jobs, attempt):
    """On a worker: shard i of the sweep into DIR/shards/i. Returns (i, exit code, last stderr line)."""
    import os
    import shutil
    import subprocess
    partial = os.path.join(out, "shards", f".{i}.dask-{attempt}.partial")
    final = os.path.join(out, "shards", str(i))
    shutil.rmtree(partial, ignore_errors=True)
    p = subprocess.run([cmpc, "sweep"] + sweep + ["--shard", f"{i}/{tasks}", "--jobs", str(jobs), "--out", partial],
                       cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    errors = [line for line in p.stderr.splitlines() if line.strip() and "survived" not in line]
    complete = all(os.path.isfile(os.path.join(partial, f)) and os.path.getsize(os.path.join(partial, f)) > 0
                   for f in ("runs.csv", "sweep.json"))
    if p.returncode in (0, 1) and complete:   # 1: a run failed with an error (in runs.csv; the merge reports it)
        shutil.rmtree(final, ignore_errors=True)
        os.rename(partial, final)
        return i, 0, ""
    return i, p.returncode, errors[-1] if errors else ""


def prepare(opts, sweep_args):
    cmpc = shutil.which(opts.cmpc) if os.sep not in opts.cmpc else opts.cmpc
    if not cmpc or not os.access(cmpc, os.X_OK):
        raise Failure(f"--cmpc {opts.cmpc}: not an executable (give the path of the cmpc binary)")
    state = {"sweep": sweep_args, "tasks": opts.tasks, "cmpc": os.path.abspath(cmpc), "cwd": os.getcwd()}
    path = os.path.join(opts.out, STATE_FILE)
    if os.path.exists(path):
        try:
            with open(path, encoding="utf-8") as f:
                old = json.load(f)
        except (OSError, ValueError) as e:
            raise Failure(f"{path}: not a {STATE_FILE} of dask_sweep.py ({e}): use another --out or remove it")
        for key in state:
            if old.get(key) != state[key]:
                raise Failure(f"{path}: this folder holds a different sweep ({key}: {json.dumps(old.get(key))}, "
                              f"now {json.dumps(state[key])}): use another --out")
    try:
        os.makedirs(os.path.join(opts.out, "shards"), exist_ok=True)
        with open(path, "w", encoding="utf-8") as f:
            json.dump(state, f, indent=2)
            f.write("\n")
    except OSError as e:
        raise Failure(f"--out {opts.out}: {e}")
    return state


def run_shards(client, state, opts, indices, attempt):
    """Submits the shards in `indices`, prints a line as each ends; returns {shard: why it failed}."""
    from distributed import as_completed
    futures = [client.submit(run_shard, state["cmpc"], state["cwd"], state["sweep"], opts.out, i, state["tasks"],
                             opts.cpus_per_task, attempt, key=f"cmpc-shard-{i}-attempt-{attempt}", pure=False)
               for i in indices]
    print(f"submitted shards {array_spec(indices)} of {state['tasks']} ({len(client.scheduler_info()['workers'])} "
          f"workers)", flush=True)
    failed, done = {}, 0
    for future in as_completed(futures):
        done += 1
        try:
            i, rc, why = future.result()
        except Exception as e:  # the worker died (KilledWorker), or the task could not run
            i, rc, why = indices[futures.index(future)], None, f"{type(e).__name__}: {e}"
        if rc == 0:
            print(f"shard {i}: complete ({done}/{len(indices)})", flush=True)
        else:
            failed[i] = (f"exit {rc}" if rc is not None else "lost") + (f" ({why})" if why else "")
            print(f"shard {i}: FAILED, {failed[i]} ({done}/{len(indices)})", flush=True)
    return failed


def main_with(opts, sweep_args):
    check_sweep_args(sweep_args)
    runs = sweep_runs(sweep_args)
    if opts.tasks > runs:
        raise Failure(f"--tasks {opts.tasks}: more tasks than the sweep's {runs} runs")
    state = prepare(opts, sweep_args)
    missing = missing_shards(opts.out, runs, opts.tasks)
    if missing:
        try:
            from distributed import Client
        except ImportError:
            raise Failure("the Python module distributed is missing: install Debian's python3-distributed")
        try:
            client = Client(opts.scheduler, timeout=opts.connect_timeout_s)
        except OSError as e:
            raise Failure(f"--scheduler {opts.scheduler}: cannot connect ({e})")
        with client:
            if opts.wait_workers:
                try:
                    client.wait_for_workers(opts.wait_workers, timeout=opts.connect_timeout_s)
                except Exception:
                    raise Failure(f"--wait-workers {opts.wait_workers}: fewer workers joined {opts.scheduler} "
                                  f"within {opts.connect_timeout_s} s")
            for attempt in range(opts.resubmits + 1):
                if attempt > 0:
                    print(f"resubmitting shards {array_spec(missing)} (resubmission {attempt} of {opts.resubmits})",
                          flush=True)
                remove_partials(opts.out, missing)
                failed = run_shards(client, state, opts, missing, attempt)
                missing = missing_shards(opts.out, runs, opts.tasks)
                if not missing:
                    break
                if all(failed.get(i, "").startswith("exit 2 ") or failed.get(i) == "exit 2" for i in missing):
                    print("every missing shard ended with cmpc's exit 2 (bad input): not resubmitting", flush=True)
                    return EXIT_BAD_INPUT
            if missing:
                print(f"giving up after {opts.resubmits} resubmission(s): shards {array_spec(missing)} missing; "
                      f"run the same command again to resubmit them", flush=True)
                return EXIT_FAILED
    print(f"all {opts.tasks} shards complete ({runs} runs)", flush=True)
    return merge(state["cmpc"], opts.out, opts.tasks, opts.gather_runs, opts.min_survival)


def parse(argv):
    k = argv.index("--") if "--" in argv else len(argv)
    own, sweep_args = argv[:k], argv[k + 1:]
    p = argparse.ArgumentParser(
        prog="dask_sweep.py", description="Run a cmpc sweep on a Dask cluster: one task per shard, resubmit what is "
        "missing, merge.", usage="%(prog)s --scheduler ADDR --out DIR --tasks N [options] -- SCENARIO.yaml --runs RUNS "
        "[sweep options]",
        epilog="Everything after -- goes to `cmpc sweep` (not --shard, --jobs, --out, --merge, --index). "
        "Exit: 0 merged and complete, 1 shards missing or the merge's 1, 2 bad input or no scheduler.")
    p.add_argument("--scheduler", required=True, help="the Dask scheduler, e.g. tcp://127.0.0.1:8786")
    p.add_argument("--out", required=True, help="output folder (shards/, all/, dask.json), the same path on every worker")
    p.add_argument("--tasks", type=int, required=True, help="shards of the sweep, one Dask task each")
    p.add_argument("--cpus-per-task", type=int, default=1, help="cmpc sweep --jobs of each shard (default 1)")
    p.add_argument("--cmpc", default="cmpc", help="the cmpc binary (default: cmpc on PATH)")
    p.add_argument("--resubmits", type=int, default=2, help="resubmissions of missing shards (default 2)")
    p.add_argument("--wait-workers", type=int, default=0, help="wait until this many workers have joined")
    p.add_argument("--connect-timeout-s", type=float, default=60.0, help="for the scheduler and --wait-workers")
    p.add_argument("--no-gather-runs", dest="gather_runs", action="store_false",
                   help="merge runs.csv only, not the per-run folders runs/<index>/")
    p.add_argument("--min-survival", type=float, help="the merge exits 1 below this survival fraction")
    opts = p.parse_args(own)
    if opts.tasks < 1 or opts.cpus_per_task < 1 or opts.resubmits < 0 or opts.wait_workers < 0:
        p.error("--tasks >= 1, --cpus-per-task >= 1, --resubmits >= 0 and --wait-workers >= 0 expected")
    opts.out = os.path.abspath(opts.out)
    return opts, sweep_args


def main(argv):
    opts, sweep_args = parse(argv)
    try:
        return main_with(opts, sweep_args)
    except Failure as e:
        print(f"dask_sweep.py: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
