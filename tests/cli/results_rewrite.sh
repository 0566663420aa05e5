#!/usr/bin/env bash
# tools/results.py (`make results`) rewrites the measured figures between their marker comments
# and nothing else: on canned raw outputs (a suite table and summaries, envelope tables, sweep
# runs.csv files) in a copy of README.md and docs/, then for real on its cheapest part
# (`--only bench` with a short --bench-repeat). Run from a scratch folder: the script finds the
# repository from its own path. The full `make results` takes about an hour and is not run here.
# Usage (from any directory): bash tests/cli/results_rewrite.sh /path/to/cmpc
set -u
CMPC=$(realpath "${1:?usage: results_rewrite.sh /path/to/cmpc}")
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
cd "$TMP" || exit 1
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
mkdir -p root/docs && cp "$ROOT/README.md" root/ && cp "$ROOT"/docs/*.md root/docs/

# Canned raw outputs, as tools/results.py leaves them under --out.
/usr/bin/python3 - "$TMP/canned" <<'PY'
import json, os, sys
out = sys.argv[1]
stamp = {"commit": "c0ffee1", "date": "2026-01-02", "machine": "machine speed: 9.876 ns per step of a dependent multiply-add chain"}
def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)
for part in ("suite", "estimator", "sweeps"):
    write(f"{out}/{part}/stamp.json", json.dumps(stamp))
write(f"{out}/suite/suite.md", "| scenario | result |\n|---|---|\n| canned_scenario | passed |\n")
def summary(vx, roll, median, p99):
    return json.dumps({"max_abs_roll_deg": roll, "windows": [{"vx_mps": vx, "vy_mps": 0.987}],
                       "mpc": {"solve_us": {"median": median, "p99": p99}},
                       "estimator": {"velocity_rms_error_mps": 0.0123, "height_rms_error_m": 0.0456,
                                     "orientation_rms_error_deg": 0.0789, "position_drift_per_m": 0.0042}})
names = ["gallop", "gallop_30radps", "gallop_15radps", "trot_kick", "trot_lateral", "bound", "trot_forward",
         "rough_trot", "slope_trot", "stairs_flying_trot"]
for i, n in enumerate(names):
    write(f"{out}/suite/summaries/{n}.json", summary(2.777, 11.1 + i, 20 + i, 150 + i))
    write(f"{out}/estimator/{n}.json", summary(2.777, 11.1, 20, 150))
# the envelopes: tools/envelope.py's table and levels.json per set
write(f"{out}/envelope/stamp.json", json.dumps(stamp))
gaits = ["trot", "flying_trot", "pace", "bound", "pronk", "gallop", "three_leg"]
head = ("| gait | forward m/s | backward m/s | sideways m/s | turning deg/s | body height m (at the forward limit) "
        "| first level that fell (> 1 of 20) |\n|---|---|---|---|---|---|---|\n")
limits = {"vx": [-1.5, 7.5], "vy": 1.25, "yaw": 360, "height": [0.4, 0.5]}
for name in ("cheetah3", "mini_cheetah", "go2", "gallop_15", "gallop_30"):
    these = ["gallop"] if name.startswith("gallop") else gaits
    write(f"{out}/envelope/{name}.md", head + "".join(f"| {g} | 7.5 | -1.5 | 1.25 | 360 | 0.4-0.5 | vx 8 |\n" for g in these))
    levels = [{"gait": g, "axis": "vx", "level": 8, "survived": 15, "safe": 15, "passed": 10, "runs": 20, "held": False,
               "stop": True}
              for g in these]
    write(f"{out}/envelope/{name}/levels.json", json.dumps({"robot": "cheetah3", "seeds": 20, "min_held": 19, "levels": levels,
                                                            "envelope": {**{g: limits for g in these}, "stand": [0.4, 0.5]}}))
header = ("index,seed,push_t_s,push_impulse_Ns,push_direction,push_fx_body_N,push_fy_body_N,friction,payload_kg,"
          "terrain_seed,survived,completed,fell,fall_time_s,fall_reason,diverged,safe_mode,expect_passed,error,"
          "max_abs_roll_deg,max_abs_pitch_deg,mpc_failures,mpc_qp_failures,mpc_overruns,wall_time_s\n")
row = lambda i, ok: f"{i},1,,,,,,,,,{ok},1,{1 - ok},,,0,0,{ok},0,1,1,0,0,0,1\n"
for name in ("push_kalman", "friction_payload_kalman", "all_kalman", "push_ground_truth",
             "friction_payload_ground_truth", "stairs"):
    write(f"{out}/sweeps/{name}/runs.csv", header + row(0, 1) + row(1, 1) + row(2, 0))
# the friction part: two gaits at their envelope's limit on friction 0.4, fixed and following the felt friction
write(f"{out}/friction/stamp.json", json.dumps(stamp))
for g, v in (("trot", 2.5), ("pace", 2.5)):
    write(f"{out}/friction/{g}.yaml", f"commands:\n  - {{t_s: 2.5, vx_mps: {v:g}, ramp_s: 4.17}}\n")
    for mode, ok in (("false", 0), ("true", 1)):
        write(f"{out}/friction/{g}_{mode}/runs.csv", header + row(0, 1) + row(1, ok) + row(2, ok))
        for i in range(3):
            write(f"{out}/friction/{g}_{mode}/runs/{i}/summary.json", json.dumps({"fell": False, "windows": [{"vx_mps": 1.5 + 0.1 * i}]}))
# the look-ahead study: each horizon's scenario summaries (the gallop falls at k = 32) and sweeps
write(f"{out}/horizons/stamp.json", json.dumps(stamp))
for k in (10, 16, 24, 32):
    for n in ("gallop_30radps", "gallop", "bound", "stairs_flying_trot", "trot_kick"):
        s = json.loads(summary(3.456, 12.3, 40 + k, 400 + k))
        s.update({"fell": n == "gallop_30radps" and k == 32, "fall_time_s": 7.5, "expect": {"passed": True}})
        write(f"{out}/horizons/k{k}/{n}.json", json.dumps(s))
    for name in ("gallop_push", "stairs", "trot_all"):
        write(f"{out}/horizons/k{k}/{name}/runs.csv", header + row(0, 1) + row(1, int(k < 24)) + row(2, 0))
# the random operator: three runs, one fell after a reversal in bound
write(f"{out}/operator/stamp.json", json.dumps(stamp))
op_header = header.rstrip("\n") + (",duration_s,op_terrain,op_gaits,op_events,op_pushes,fall_event,fall_event_gait,"
                                   "fall_event_t_s,fall_event_before_s\n")
op = lambda i, ok, terrain: (row(i, ok).rstrip("\n").replace(",,,,,,,,,", ",,,,,,0.7,,,", 1) +
                             f",25,{terrain},stand+bound,reversal+push,1" +
                             (",,,," if ok else ",reversal,bound,11.5,0.75") + "\n")
write(f"{out}/operator/sweep/runs.csv", op_header + op(0, 1, "flat") + op(1, 0, "flat") + op(2, 1, "slope"))
table = [{"group": "overall", "name": "all", "survived": 2, "runs": 3, "ci95": [0.2077, 0.9385]},
         {"group": "terrain", "name": "flat", "survived": 1, "runs": 2, "ci95": [0.0945, 0.9055]},
         {"group": "terrain", "name": "slope", "survived": 1, "runs": 1, "ci95": [0.2065, 1.0]},
         {"group": "event", "name": "reversal", "survived": 2, "runs": 3, "ci95": [0.2077, 0.9385]}]
write(f"{out}/operator/sweep/sweep.json", json.dumps({"survival": table}))
PY

/usr/bin/python3 "$ROOT/tools/results.py" --render-only --out "$TMP/canned" --root "$TMP/root" > render.log 2>&1 \
  || { fail "render exited $?"; cat render.log; }
grep -q '| canned_scenario | passed |' root/docs/results.md || fail "the suite table was not rewritten"
grep -q '_Measured by `make results` (tools/results.py): commit c0ffee1, 2026-01-02; machine speed 9.88 ns per step' \
  root/docs/results.md || fail "no stamp with the commit and the machine-speed line"
[ "$(grep -c '| gallop | 7.5 | -1.5 | 1.25 | 360 |' root/docs/results.md)" -eq 5 ] || fail "the envelope tables were not rewritten"
grep -q 'top speed 7.5 m/s held on 19+ of 20 seeds (8 m/s: 5 of 20 not safe)' root/README.md || fail "the README's paper table does not quote the envelope"
grep -q '| pace | 2.5 m/s | 1/3 | 3/3 | 1.60 m/s |' root/docs/results.md || fail "the friction table was not rewritten"
grep -q 'survives 2 of 3 runs' root/docs/results.md || fail "the stairs sweep sentence was not rewritten"
grep -q '| trot_forward (1 m/s) | 0.012 | 0.046 | 0.079 | 0.42% |' root/docs/estimation.md \
  || fail "the estimator table was not rewritten"
grep -q '| 2/3 | 20.8-93.9% |' root/docs/reliability.md || fail "the robustness sweeps were not rewritten"
grep -q 'mean 2.78 m/s over the window, max roll 11.1 deg' root/README.md || fail "the README's paper table was not rewritten"
grep -q 'p99 at most 159 us' root/README.md || fail "the README's MPC figure is not the largest p99 of the suite"
grep -q 'trot 7.5, flying trot 7.5' root/README.md || fail "the README's top-speed line was not rewritten"
grep -q '| 10 (0.31 s) | mean 3.46 m/s, roll 12 deg, checks hold |' root/docs/results.md \
  || fail "the horizons table was not rewritten"
grep -q '| 32 (0.99 s) | falls at 7.5 s |' root/docs/results.md || fail "the horizons table does not show the fall"
grep -q '| 72 / 432 |' root/docs/results.md || fail "the horizons table's MPC column is not the kick run's"
grep -q '| 24 | 1/3 survive, 1/3 hold every check |' root/docs/results.md || fail "the horizons sweeps were not rewritten"
grep -q '| terrain `flat` | 1/2 | 50.0 | 9.4-90.5% | 99%: \*\*not met\*\* |' root/docs/reliability.md \
  || fail "the random operator's table was not rewritten"
grep -q '| 1 | flat (0.70) | stand+bound | .* | `reversal` in bound, 0.8 s before |' root/docs/reliability.md \
  || fail "the random operator's failing run was not listed"
# Nothing outside the markers changed, and a second rendering changes nothing.
strip() { sed '/<!-- BEGIN GENERATED by tools\/results.py/,/<!-- END GENERATED/d' "$1"; }
for page in README.md docs/results.md docs/estimation.md docs/reliability.md docs/benchmark.md; do
  cmp -s <(strip "$ROOT/$page") <(strip "root/$page") || fail "$page changed outside its generated blocks"
done
/usr/bin/python3 "$ROOT/tools/results.py" --render-only --out "$TMP/canned" --root "$TMP/root" > render2.log 2>&1
grep -q rewrote render2.log && fail "a second rendering rewrote a page"
/usr/bin/python3 "$ROOT/tools/results.py" --render-only --only nothing --out "$TMP/canned" --root "$TMP/root" \
  > bad.log 2>&1 && fail "an unknown part was accepted"
grep -q "unknown part(s) nothing" bad.log || fail "no message naming the unknown part"

# For real: the benchmark part, 20 updates per case (a rewrite check, not a timing figure).
/usr/bin/python3 "$ROOT/tools/results.py" --only bench --bench-repeat 20 --cmpc "$CMPC" --out "$TMP/real" \
  --root "$TMP/root" > bench.log 2>&1 || { fail "--only bench exited $?"; cat bench.log; }
for c in stand trot bound gallop stand16; do
  for form in "condensed" "stagewise"; do
    grep -Eq "^\| $c, k=[0-9]+ \([0-9]+ / [0-9]+\) \| $form( \(auto\))? \| [0-9.]+ \|" root/docs/benchmark.md \
      || fail "no $form bench row for $c"
    grep -Eq "^\| $c, k=30 \([0-9]+ / [0-9]+\) \| $form( \(auto\))? \| [0-9.]+ \|" root/docs/benchmark.md \
      || fail "no k = 30 $form bench row for $c"
  done
  [ "$(grep -Ec "^\| $c, k=[0-9]+ .*\(auto\)" root/docs/benchmark.md)" -eq 2 ] \
    || fail "$c: not one (auto) row per horizon"
done
grep -q 'bench --repeat 20` and `--horizon 30`.*3 runs back to back' root/docs/benchmark.md || fail "the bench command is not stated"
grep -q '| canned_scenario | passed |' root/docs/results.md || fail "--only bench rewrote the suite table"

[ "$failures" -eq 0 ] && echo "results_rewrite.sh: tools/results.py rewrites every block from its inputs and nothing else"
exit $((failures > 0))
