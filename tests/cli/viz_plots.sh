#!/usr/bin/env bash
# `cmpc run --plots` and `cmpc plot DIR`: every figure is written, is a valid PNG of the expected
# size (1100 x 700) and is not blank; a missing or malformed log is bad input (exit 2). A push
# (summary.json "disturbances") changes every time figure; a 10 Hz log gets a warning; --format
# svg and pdf write those formats.
set -u
cmpc="$1"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
fail=0
figures="velocity orientation height estimation_error forces joints yaw_rate mpc_solve_times path"
time_figures="velocity orientation height estimation_error forces joints yaw_rate"

# checks PNGs: signature, IHDR size, decodable, pixel variance (a blank figure has none)
check_pngs() {
  /usr/bin/python3 - "$@" <<'PY'
import struct, sys
import matplotlib.image as mpimg
bad = 0
for path in sys.argv[1:]:
    try:
        with open(path, "rb") as f:
            head = f.read(24)
    except OSError as e:
        print(f"FAIL: {path}: {e}"); bad = 1; continue
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        print(f"FAIL: {path}: not a PNG"); bad = 1; continue
    w, h = struct.unpack(">II", head[16:24])
    if (w, h) != (1100, 700):
        print(f"FAIL: {path}: {w}x{h}, expected 1100x700"); bad = 1
    img = mpimg.imread(path)[:, :, :3]
    if img.std() < 0.02 or (img < 0.9).mean() < 0.01:
        print(f"FAIL: {path}: blank (std {img.std():.4f})"); bad = 1
sys.exit(bad)
PY
}

"$cmpc" run scenarios/stand_up.yaml --out "$out/run" --set duration_s=2.5 --set 'expect.windows[0].to_s=2.5' \
  --log-hz 250 --plots > "$out/run.txt" 2>&1
rc=$?
[ "$rc" -eq 0 ] || { echo "FAIL: run --plots exit $rc"; cat "$out/run.txt"; fail=1; }
grep -q "plots: 9 figures" "$out/run.txt" || { echo "FAIL: run --plots does not report the figures"; cat "$out/run.txt"; fail=1; }
pngs=""
for f in $figures; do pngs="$pngs $out/run/plots/$f.png"; done
check_pngs $pngs || fail=1

# cmpc plot on an existing run, elsewhere, with a limit override
"$cmpc" plot "$out/run" --out "$out/again" --speed-limit 30 > "$out/plot.txt" 2>&1
rc=$?
[ "$rc" -eq 0 ] || { echo "FAIL: cmpc plot exit $rc"; cat "$out/plot.txt"; fail=1; }
[ "$(ls "$out/again"/*.png 2>/dev/null | wc -l)" -eq 9 ] || { echo "FAIL: cmpc plot --out wrote $(ls "$out/again" | wc -l) files"; fail=1; }
grep -q "warning" "$out/plot.txt" && { echo "FAIL: a 250 Hz log got a warning"; cat "$out/plot.txt"; fail=1; }

# other formats: SVG and PDF files with their signatures
for fmt in svg pdf; do
  "$cmpc" plot "$out/run" --out "$out/$fmt" --format "$fmt" > "$out/$fmt.txt" 2>&1 \
    || { echo "FAIL: cmpc plot --format $fmt"; cat "$out/$fmt.txt"; fail=1; }
  [ "$(ls "$out/$fmt"/*."$fmt" 2>/dev/null | wc -l)" -eq 9 ] || { echo "FAIL: --format $fmt wrote $(ls "$out/$fmt")"; fail=1; }
done
head -c 300 "$out/svg/velocity.svg" | grep -q "<svg" || { echo "FAIL: velocity.svg is not SVG"; fail=1; }
head -c 5 "$out/pdf/velocity.pdf" | grep -q "%PDF" || { echo "FAIL: velocity.pdf is not PDF"; fail=1; }
"$cmpc" plot "$out/run" --format gif > /dev/null 2>&1
[ $? -eq 2 ] || { echo "FAIL: --format gif is not bad input"; fail=1; }

# a push: recorded in summary.json and marked on every time figure (they differ from the same
# figures without it); the path shows it as well
"$cmpc" run scenarios/trot_kick.yaml --out "$out/kick" --set duration_s=5.6 --set 'expect.windows=[]' \
  --log-hz 100 > "$out/kick.txt" 2>&1 || { echo "FAIL: trot_kick run"; cat "$out/kick.txt"; fail=1; }
/usr/bin/python3 - "$out/kick" <<'PY' || fail=1
import json, shutil, sys
d = sys.argv[1]
s = json.load(open(f"{d}/summary.json"))
p = s.get("disturbances")
if p != [{"t_s": 5.0, "duration_s": 0.1, "force_N": [0.0, 650.0, 0.0], "frame": "world"}]:
    print(f"FAIL: summary.json disturbances {p}"); sys.exit(1)
s["disturbances"] = []
shutil.copytree(d, d + "-nopush")
json.dump(s, open(d + "-nopush/summary.json", "w"))
PY
"$cmpc" plot "$out/kick" > /dev/null 2>&1 && "$cmpc" plot "$out/kick-nopush" > /dev/null 2>&1 \
  || { echo "FAIL: plotting the pushed run"; fail=1; }
/usr/bin/python3 - "$out/kick/plots" "$out/kick-nopush/plots" $time_figures path <<'PY' || fail=1
import sys
import matplotlib.image as mpimg
a, b, bad = sys.argv[1], sys.argv[2], 0
for f in sys.argv[3:]:
    x, y = mpimg.imread(f"{a}/{f}.png")[:, :, :3], mpimg.imread(f"{b}/{f}.png")[:, :, :3]
    changed = (abs(x - y).sum(axis=2) > 0.1).mean()
    if changed < 0.001:
        print(f"FAIL: {f}.png does not show the push ({changed:.5f} of the pixels differ)"); bad = 1
sys.exit(bad)
PY

# a sweep-rate log (10 Hz): the figures are written, with a warning that names the rate
"$cmpc" run scenarios/stand_up.yaml --out "$out/slow" --set duration_s=2.5 --set 'expect.windows[0].to_s=2.5' \
  --log-hz 10 > /dev/null 2>&1
"$cmpc" plot "$out/slow" > "$out/slow.txt" 2>&1 || { echo "FAIL: plotting a 10 Hz log"; cat "$out/slow.txt"; fail=1; }
grep -q "warning: .*10 Hz" "$out/slow.txt" || { echo "FAIL: no warning for a 10 Hz log"; cat "$out/slow.txt"; fail=1; }

# bad input: exit 2 with a message naming the problem
expect_bad() {  # name, dir, expected words in the message
  "$cmpc" plot "$2" > "$out/bad.txt" 2>&1
  local rc=$?
  [ "$rc" -eq 2 ] || { echo "FAIL: $1: exit $rc, expected 2"; cat "$out/bad.txt"; fail=1; }
  grep -q "$3" "$out/bad.txt" || { echo "FAIL: $1: message lacks '$3'"; cat "$out/bad.txt"; fail=1; }
}
expect_bad "no folder" "$out/nothing-here" "no such folder"
mkdir -p "$out/empty" "$out/header" "$out/garbage" "$out/short"
expect_bad "no log.csv" "$out/empty" "log.csv: no such file"
head -1 "$out/run/log.csv" > "$out/header/log.csv"
expect_bad "header only" "$out/header" "data row"
printf 'a,b,c\n1,2,3\n4,5,6\n' > "$out/garbage/log.csv"
expect_bad "not a cmpc log" "$out/garbage" "missing column"
head -5 "$out/run/log.csv" > "$out/short/log.csv"
sed -n 6p "$out/run/log.csv" | cut -d, -f1-10 >> "$out/short/log.csv"
expect_bad "truncated row" "$out/short" "line 6"
"$cmpc" plot --help | grep -q "estimation_error" || { echo "FAIL: plot --help does not list the figures"; fail=1; }

[ "$fail" -eq 0 ] && echo "9 figures written, valid PNGs of 1100x700, not blank; svg and pdf; pushes marked;" \
  "a 10 Hz log warned about; bad logs give exit 2"
exit "$fail"
