#!/usr/bin/env bash
# `cmpc view` under a virtual display (Xvfb): keys sent with xdotool make the robot trot forward
# and then change gait; a screenshot of the window is not blank; the viewer's --log shows that
# the robot moved forward and changed gait; Backspace resets and the exit line counts from the
# reset; Esc quits with exit 0.
set -u
cmpc="$1"
out="$(mktemp -d)"
xvfb_pid="" view_pid=""
cleanup() {
  [ -n "$view_pid" ] && kill "$view_pid" 2>/dev/null
  [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null
  rm -rf "$out"
}
trap cleanup EXIT
fail=0
for tool in Xvfb xdotool import; do
  command -v "$tool" > /dev/null || { echo "FAIL: $tool is not installed (make deps installs it)"; exit 1; }
done

# without a display: a clear error, exit 1; --help lists the keys and the gamepad mapping
env -u DISPLAY "$cmpc" view --duration 1 > /dev/null 2> "$out/nodisplay.err"
rc=$?
[ "$rc" -eq 1 ] || { echo "FAIL: without a display exit $rc, expected 1"; fail=1; }
grep -q "no display" "$out/nodisplay.err" || { echo "FAIL: no clear message without a display"; cat "$out/nodisplay.err"; fail=1; }
"$cmpc" view --help > "$out/help.txt"
for w in "Up / W" "Q / E" "PgUp" "0 .. 7" "three_leg" "push" "Space" "Backspace" "left stick" "right stick"; do
  grep -q "$w" "$out/help.txt" || { echo "FAIL: view --help lacks '$w'"; fail=1; }
done

# a virtual display on a free number (Xvfb writes the number it took to fd 3)
Xvfb -displayfd 3 -screen 0 800x600x24 -nolisten tcp 3> "$out/display" 2> "$out/xvfb.err" &
xvfb_pid=$!
for _ in $(seq 100); do [ -s "$out/display" ] && break; sleep 0.1; done
[ -s "$out/display" ] || { echo "FAIL: Xvfb did not start"; cat "$out/xvfb.err"; exit 1; }
export DISPLAY=":$(head -1 "$out/display")"

log="$out/view.csv"
"$cmpc" view --log "$log" --duration 40 --size 640x480 --msaa 0 > "$out/view.txt" 2>&1 &
view_pid=$!

# the simulated time of the last log row (the log is flushed row by row)
sim_time() { tail -1 "$log" 2>/dev/null | cut -d, -f1; }
wait_sim() {  # wait until the simulation reaches $1 s (wall-clock limit: 150 s)
  local deadline=$((SECONDS + 150)) t
  while [ "$SECONDS" -lt "$deadline" ]; do
    kill -0 "$view_pid" 2>/dev/null || { echo "FAIL: the viewer exited early"; cat "$out/view.txt"; return 1; }
    t="$(sim_time)"
    case "$t" in [0-9]*) awk -v t="$t" -v x="$1" 'BEGIN { exit !(t >= x) }' && return 0 ;; esac
    sleep 0.2
  done
  echo "FAIL: simulated time stuck at $(sim_time) s, waiting for $1 s"
  return 1
}
keys() { xdotool windowfocus "$wid" 2>/dev/null; xdotool key --delay 80 "$@"; }

wid="$(timeout 30 xdotool search --sync --onlyvisible --name 'cmpc view' | head -1)"
[ -n "$wid" ] || { echo "FAIL: no 'cmpc view' window"; cat "$out/view.txt"; exit 1; }
xdotool mousemove --window "$wid" 320 240

wait_sim 2.0 || exit 1            # stood up
t0="$(sim_time)"
keys 1                            # trot
keys Up Up Up Up Up               # 0.5 m/s forward
wait_sim "$(awk -v t="$t0" 'BEGIN { print t + 4.0 }')" || exit 1
keys 3                            # gait change: pace
wait_sim "$(awk -v t="$t0" 'BEGIN { print t + 5.5 }')" || exit 1
import -window root "$out/shot.png" 2> "$out/import.err" || { echo "FAIL: import"; cat "$out/import.err"; fail=1; }
keys BackSpace                    # reset: the exit line counts from here
sleep 1
keys Escape
for _ in $(seq 100); do kill -0 "$view_pid" 2>/dev/null || break; sleep 0.1; done
if kill -0 "$view_pid" 2>/dev/null; then
  echo "FAIL: Esc did not quit the viewer"; fail=1
else
  wait "$view_pid"; rc=$?; view_pid=""
  [ "$rc" -eq 0 ] || { echo "FAIL: the viewer exited with $rc"; cat "$out/view.txt"; fail=1; }
fi

# the exit line: simulated and wall time since the reset (about 1 s, not the 8 s before it), the
# real-time factor and the frame rate
exit_line="$(grep "s simulated in" "$out/view.txt")"
echo "$exit_line" | grep -q "x real time, [0-9.]* fps, since the last reset" \
  || { echo "FAIL: exit line: $exit_line"; cat "$out/view.txt"; fail=1; }
awk -v t="$(echo "$exit_line" | sed -n 's/^cmpc view: \([0-9.]*\) s simulated in \([0-9.]*\) s.*/\2/p')" \
  'BEGIN { exit !(t > 0.3 && t < 6) }' || { echo "FAIL: the wall time after the reset is not ~1 s: $exit_line"; fail=1; }
"$cmpc" view --quality 9 > /dev/null 2>&1
[ $? -eq 2 ] || { echo "FAIL: --quality 9 is not bad input"; fail=1; }

/usr/bin/python3 - "$out/shot.png" "$log" <<'PY' || fail=1
import csv, sys
import matplotlib.image as mpimg
bad = 0
img = mpimg.imread(sys.argv[1])[:, :, :3]
if img.std() < 0.03:
    print(f"FAIL: the screenshot is blank (std {img.std():.4f})"); bad = 1
rows = list(csv.DictReader(open(sys.argv[2])))
events = " ".join(r["event"] for r in rows if r["event"])
for e in ("gait:trot", "faster", "gait:pace", "reset", "quit"):
    if e not in events:
        print(f"FAIL: the log has no '{e}' event (events: {events})"); bad = 1
trot = [r for r in rows if r["gait"] == "trot"]
pace = [r for r in rows if r["gait"] == "pace"]
if not trot or not pace:
    print(f"FAIL: gaits seen: {sorted(set(r['gait'] for r in rows))}, expected trot then pace"); bad = 1
else:
    dx = float(pace[-1]["x_m"]) - float(trot[0]["x_m"])
    vmax = max(float(r["cmd_vx_mps"]) for r in rows)
    print(f"moved {dx:.2f} m forward; commanded up to {vmax:.2f} m/s; trot then pace")
    if dx < 0.8:
        print(f"FAIL: moved only {dx:.2f} m forward"); bad = 1
    if abs(vmax - 0.5) > 1e-6:
        print(f"FAIL: commanded vx peaked at {vmax}, expected 0.5"); bad = 1
    if float(trot[0]["t_s"]) > float(pace[0]["t_s"]):
        print("FAIL: pace came before trot"); bad = 1
if any(r["fallen"] == "1" for r in rows):
    print("FAIL: the robot fell"); bad = 1
sys.exit(bad)
PY

[ "$fail" -eq 0 ] && echo "viewer: window, keys, screenshot, forward motion, gait change, reset and exit line all seen"
exit "$fail"
