"""What the cluster drivers (slurm_sweep.py, dask_sweep.py) share: the sweep's shards and their folders.

A sweep of RUNS runs in N shards: shard i (1..N) is `cmpc sweep ... --shard i/N`, the runs
[RUNS*(i-1)/N, RUNS*i/N) (cmpc's scenario::shard_range). A shard runs into DIR/shards/.i.TAG.partial
and is renamed to DIR/shards/i when cmpc has written its runs.csv and sweep.json, so DIR/shards/i is
complete or absent; it counts as complete when its runs.csv holds every run of the slice. The
merge is `cmpc sweep --merge DIR/shards/1 ... DIR/shards/N --out DIR/all [--gather-runs]`.
"""
import os
import shlex
import shutil
import subprocess

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT = 0, 1, 2
# options of `cmpc sweep` the drivers set themselves
RESERVED = ("--shard", "--jobs", "--out", "--merge", "--index", "--gather-runs")


class Failure(Exception):
    """A bad input or a cluster command that failed: the message says which, exit 2."""


def shard_range(runs, index, count):
    """Runs [lo, hi) of shard `index` (0-based) of `count`: as cmpc's scenario::shard_range."""
    return runs * index // count, runs * (index + 1) // count


def sweep_runs(sweep_args):
    """The --runs of the sweep (cmpc's default 10 when absent)."""
    runs = "10"
    for k, arg in enumerate(sweep_args):
        if arg == "--runs" and k + 1 < len(sweep_args):
            runs = sweep_args[k + 1]
        elif arg.startswith("--runs="):
            runs = arg.split("=", 1)[1]
    try:
        value = int(runs)
    except ValueError:
        value = 0
    if value < 1:
        raise Failure(f"the sweep's --runs '{runs}': expected a whole number >= 1")
    return value


def check_sweep_args(sweep_args):
    if not sweep_args or sweep_args[0].startswith("-"):
        raise Failure("expected the sweep after `--`: SCENARIO.yaml --runs N [cmpc sweep options]")
    for arg in sweep_args:
        if arg.split("=", 1)[0] in RESERVED:
            raise Failure(f"the sweep after `--` must not contain {arg.split('=', 1)[0]}: "
                          f"this tool sets {', '.join(RESERVED)}")


# --- the output folder -------------------------------------------------------------------------------

def shard_dir(out, i):
    return os.path.join(out, "shards", str(i))


def shard_complete(out, i, runs, tasks):
    """True when DIR/shards/i/ holds sweep.json and a runs.csv with every run of shard i."""
    d = shard_dir(out, i)
    if not os.path.isfile(os.path.join(d, "sweep.json")):
        return False
    try:
        with open(os.path.join(d, "runs.csv"), encoding="utf-8") as f:
            rows = sum(1 for line in f if line.strip()) - 1
    except OSError:
        return False
    lo, hi = shard_range(runs, i - 1, tasks)
    return rows == hi - lo


def runs_done(out, runs, tasks):
    """Runs finished so far: complete shards, plus the run folders of shards in progress."""
    done = 0
    for i in range(1, tasks + 1):
        if shard_complete(out, i, runs, tasks):
            lo, hi = shard_range(runs, i - 1, tasks)
            done += hi - lo
    shards = os.path.join(out, "shards")
    for name in os.listdir(shards) if os.path.isdir(shards) else []:
        if name.startswith(".") and name.endswith(".partial"):
            runs_dir = os.path.join(shards, name, "runs")
            done += len(os.listdir(runs_dir)) if os.path.isdir(runs_dir) else 0
    return min(done, runs)


def missing_shards(out, runs, tasks):
    """The shards (1-based) of DIR/shards/ that are not complete."""
    return [i for i in range(1, tasks + 1) if not shard_complete(out, i, runs, tasks)]


def remove_partials(out, indices):
    """Removes DIR/shards/.i.*.partial of the shards in `indices` (what dead attempts left)."""
    shards = os.path.join(out, "shards")
    for name in os.listdir(shards) if os.path.isdir(shards) else []:
        parts = name.split(".")
        if name.endswith(".partial") and len(parts) >= 3 and parts[1].isdigit() and int(parts[1]) in indices:
            shutil.rmtree(os.path.join(shards, name), ignore_errors=True)


def array_spec(indices):
    """[1, 2, 3, 5] -> '1-3,5'."""
    parts, k = [], 0
    while k < len(indices):
        j = k
        while j + 1 < len(indices) and indices[j + 1] == indices[j] + 1:
            j += 1
        parts.append(str(indices[k]) if j == k else f"{indices[k]}-{indices[j]}")
        k = j + 1
    return ",".join(parts)


def merge(cmpc, out, tasks, gather_runs, min_survival):
    """Runs cmpc sweep --merge of all shards into DIR/all (its report on stdout); returns its exit code."""
    cmd = [cmpc, "sweep", "--merge"] + [shard_dir(out, i) for i in range(1, tasks + 1)]
    cmd += ["--out", os.path.join(out, "all")]
    if gather_runs:
        cmd.append("--gather-runs")
    if min_survival is not None:
        cmd += ["--min-survival", str(min_survival)]
    print("merging: " + shlex.join(cmd), flush=True)
    return subprocess.run(cmd).returncode
