#!/usr/bin/env bash
# `cmpc config` lists exactly the keys of config/controller.yaml (every leaf, dotted; the MPC
# weights as one key) and the per-gait keys of config/gaits.yaml, each with a form and a doc.
# Usage (from the repository root): bash tests/cli/config_list.sh /path/to/cmpc
set -u
CMPC=${1:?usage: config_list.sh /path/to/cmpc}
out="$("$CMPC" config)" || { echo "FAIL: cmpc config exited $?"; exit 1; }
python3 - "$out" <<'PY'
import sys, yaml
listed = [line.split()[0] for line in sys.argv[1].splitlines()]
def leaves(node, prefix):
    for key, value in node.items():
        path = f"{prefix}.{key}" if prefix else key
        if isinstance(value, dict) and path != "mpc.weights":
            yield from leaves(value, path)
        else:
            yield path
expected = list(leaves(yaml.safe_load(open("config/controller.yaml")), ""))
gait = yaml.safe_load(open("config/gaits.yaml"))["gaits"]["trot"]
expected += [f"gaits.<name>.{k}" for k in gait]
bad = []
if sorted(listed) != sorted(expected):
    bad.append(f"listed but not in the files: {sorted(set(listed) - set(expected))}; "
               f"in the files but not listed: {sorted(set(expected) - set(listed))}")
if any(len(line.split()) < 4 for line in sys.argv[1].splitlines()):
    bad.append("a key without unit, form or doc")
for b in bad:
    print("FAIL:", b)
sys.exit(1 if bad else 0)
PY
rc=$?
[ "$rc" -eq 0 ] && echo "cmpc config lists every key of config/controller.yaml and config/gaits.yaml"
exit "$rc"
