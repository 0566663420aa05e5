#!/usr/bin/env bash
# A simulation that diverges (an absurd push): `cmpc run` exits 1, and summary.json records the
# divergence with the state before it (MuJoCo resets its data on a bad step: the run must not
# report the reset state), MuJoCo's warning, and no crash.
set -u
cmpc="$1"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
"$cmpc" run scenarios/stand_up.yaml --out "$out/r" --set duration_s=1 \
  --set 'disturbances=[{t_s: 0.5, type: push, force_N: [0, 0, 1e30], duration_s: 0.1}]' > "$out/stdout" 2>&1
rc=$?
if [ "$rc" -ne 1 ]; then echo "FAIL: exit $rc, expected 1"; cat "$out/stdout"; exit 1; fi
grep -q DIVERGED "$out/stdout" || { echo "FAIL: the terminal summary does not say DIVERGED"; cat "$out/stdout"; exit 1; }
/usr/bin/python3 - "$out/r/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
errors = []
if s["diverged"] is not True: errors.append("diverged is not true")
if s["completed"] is not False: errors.append("completed is not false")
if not 0.49 <= s["sim_time_s"] <= 0.61: errors.append(f"sim_time_s {s['sim_time_s']}, expected the push time 0.5-0.6 s")
if s["realtime_factor"] <= 0: errors.append("realtime_factor is 0")
# at 0.5 s the robot is still rising from lying (trunk z ~0.14 m); MuJoCo's reset state is the
# model's initial pose (z 0.45 m)
if not s["final_position_m"][2] < 0.3: errors.append(f"final z {s['final_position_m'][2]}: the reset state, not the last good one")
if not any("QACC" in w for w in s.get("warnings", [])): errors.append(f"no MuJoCo warning recorded: {s.get('warnings')}")
if errors:
    print("FAIL:", "; ".join(errors)); sys.exit(1)
print("divergence recorded: t =", s["sim_time_s"], "s, z =", s["final_position_m"][2], "m")
PY
