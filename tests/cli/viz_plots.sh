#!/usr/bin/env bash
# `cmpc run --plots` and `cmpc plot DIR`: every figure is written, is a valid PNG of the expected
# size (1100 x 700) and is not blank; a missing or malformed log is bad input (exit 2).
set -u
cmpc="$1"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
fail=0
figures="velocity orientation forces joints yaw_rate mpc_solve_times path"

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
grep -q "plots: 7 figures" "$out/run.txt" || { echo "FAIL: run --plots does not report the figures"; cat "$out/run.txt"; fail=1; }
pngs=""
for f in $figures; do pngs="$pngs $out/run/plots/$f.png"; done
check_pngs $pngs || fail=1

# cmpc plot on an existing run, elsewhere, with a limit override
"$cmpc" plot "$out/run" --out "$out/again" --speed-limit 30 > "$out/plot.txt" 2>&1
rc=$?
[ "$rc" -eq 0 ] || { echo "FAIL: cmpc plot exit $rc"; cat "$out/plot.txt"; fail=1; }
[ "$(ls "$out/again"/*.png 2>/dev/null | wc -l)" -eq 7 ] || { echo "FAIL: cmpc plot --out wrote $(ls "$out/again" | wc -l) files"; fail=1; }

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
"$cmpc" plot --help | grep -q "velocity.png" || { echo "FAIL: plot --help does not list the figures"; fail=1; }

[ "$fail" -eq 0 ] && echo "7 figures written, valid PNGs of 1100x700, not blank; bad logs give exit 2"
exit "$fail"
