#!/usr/bin/env bash
# `cmpc run --video`: off-screen (no display, no GPU), 30 fps; ffprobe finds the frame count and
# duration of the run (3 s -> 90 frames); the frames are not blank; OSMesa works as well as EGL;
# no ffmpeg or a bad size is a clear error; a video into a folder that does not exist creates it
# (a file in the way is a clear error before any simulation); the log is the same with a video.
set -u
cmpc="$1"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
fail=0
run_args=(run scenarios/stand_up.yaml --set 'expect.windows=[]' --set expect.min_z_m=0 --video-size 320x240)

probe() {  # file -> "frames width height rate duration"
  local s f
  s="$(ffprobe -v error -count_frames -select_streams v:0 \
        -show_entries stream=nb_read_frames,width,height,avg_frame_rate -of default=nw=1:nk=0 "$1")"
  f="$(ffprobe -v error -show_entries format=duration -of default=nw=1:nk=1 "$1")"
  echo "$(echo "$s" | sed -n 's/^nb_read_frames=//p') $(echo "$s" | sed -n 's/^width=//p') \
$(echo "$s" | sed -n 's/^height=//p') $(echo "$s" | sed -n 's/^avg_frame_rate=//p') $f"
}

env -u DISPLAY "$cmpc" "${run_args[@]}" --set duration_s=3 --out "$out/egl" --video "$out/egl.mp4" \
  > "$out/egl.txt" 2> "$out/egl.err"
rc=$?
[ "$rc" -eq 0 ] || { echo "FAIL: run --video exit $rc"; cat "$out/egl.txt" "$out/egl.err"; fail=1; }
read -r frames width height rate duration <<< "$(probe "$out/egl.mp4")"
[ "$frames" = 90 ] || { echo "FAIL: $frames frames in a 3 s video at 30 fps, expected 90"; fail=1; }
[ "$width x $height" = "320 x 240" ] || { echo "FAIL: video is ${width}x${height}, expected 320x240"; fail=1; }
[ "$rate" = "30/1" ] || { echo "FAIL: frame rate $rate, expected 30/1"; fail=1; }
awk -v d="$duration" 'BEGIN { exit !(d > 2.95 && d < 3.05) }' || { echo "FAIL: duration $duration s, expected 3"; fail=1; }
grep -q 'video \[#*\] 90/90 frames' "$out/egl.err" || { echo "FAIL: no progress bar"; cat "$out/egl.err"; fail=1; }
grep -q "video: .*egl.mp4 (90 frames" "$out/egl.txt" || { echo "FAIL: the summary does not name the video"; fail=1; }
grep -o "rendered at [0-9.]* fps" "$out/egl.txt"

# a frame of the video is not blank (the robot standing on the grid)
ffmpeg -v error -y -ss 2.5 -i "$out/egl.mp4" -frames:v 1 "$out/frame.png" \
  && /usr/bin/python3 -c "
import sys, matplotlib.image as m
img = m.imread(sys.argv[1])[:, :, :3]
sys.exit(0 if img.shape[:2] == (240, 320) and img.std() > 0.03 else 1)" "$out/frame.png" \
  || { echo "FAIL: the video frame at 2.5 s is blank or missing"; fail=1; }

# OSMesa, forced (EGL is the default)
CMPC_GL_BACKEND=osmesa env -u DISPLAY "$cmpc" "${run_args[@]}" --set duration_s=1 --out "$out/osm" \
  --video "$out/osm.mp4" > "$out/osm.txt" 2> "$out/osm.err"
rc=$?
[ "$rc" -eq 0 ] || { echo "FAIL: OSMesa run --video exit $rc"; cat "$out/osm.err"; fail=1; }
grep -q "osmesa" "$out/osm.err" || { echo "FAIL: CMPC_GL_BACKEND=osmesa did not use OSMesa"; cat "$out/osm.err"; fail=1; }
read -r frames width height rate duration <<< "$(probe "$out/osm.mp4")"
[ "$frames" = 30 ] || { echo "FAIL: OSMesa: $frames frames in 1 s, expected 30"; fail=1; }

# a folder that does not exist is created, as --out does; the log does not change with a video
"$cmpc" "${run_args[@]}" --set duration_s=1 --out "$out/novideo" > /dev/null 2>&1
env -u DISPLAY "$cmpc" "${run_args[@]}" --set duration_s=1 --out "$out/newdir" --video "$out/new/sub/v.mp4" \
  > "$out/newdir.txt" 2> "$out/newdir.err"
rc=$?
[ "$rc" -eq 0 ] || { echo "FAIL: --video into a new folder exit $rc"; cat "$out/newdir.txt" "$out/newdir.err"; fail=1; }
[ -s "$out/new/sub/v.mp4" ] || { echo "FAIL: no video in the new folder"; fail=1; }
grep -q "PASSED\|passed" "$out/newdir.txt" || { echo "FAIL: no summary after --video into a new folder"; cat "$out/newdir.txt"; fail=1; }
grep -qi "broken pipe" "$out/newdir.err" && { echo "FAIL: broken pipe"; cat "$out/newdir.err"; fail=1; }
cmp -s "$out/novideo/log.csv" "$out/newdir/log.csv" || { echo "FAIL: log.csv differs with --video"; fail=1; }
touch "$out/afile"
"$cmpc" "${run_args[@]}" --set duration_s=1 --out "$out/blocked" --video "$out/afile/v.mp4" > /dev/null 2> "$out/blocked.err"
rc=$?
[ "$rc" -eq 1 ] || { echo "FAIL: --video under a file exit $rc, expected 1"; fail=1; }
grep -q "cannot create the folder .*afile" "$out/blocked.err" || { echo "FAIL: no clear message for a folder in the way"; cat "$out/blocked.err"; fail=1; }
[ ! -e "$out/blocked/log.csv" ] || { echo "FAIL: ran the scenario although the video folder could not be made"; fail=1; }

# --no-overlay (once `cmpc run` has it): the top-left corner of a frame loses the text
if "$cmpc" run --help | grep -q -- "--no-overlay"; then
  for o in with without; do
    flag=""; [ "$o" = without ] && flag="--no-overlay"
    env -u DISPLAY "$cmpc" "${run_args[@]}" --set duration_s=0.5 --out "$out/ov-$o" --video "$out/ov-$o.mp4" $flag \
      > /dev/null 2>&1 || { echo "FAIL: --video $flag"; fail=1; }
    ffmpeg -v error -y -ss 0.4 -i "$out/ov-$o.mp4" -frames:v 1 "$out/ov-$o.png"
  done
  /usr/bin/python3 -c "
import sys, matplotlib.image as m
a, b = m.imread(sys.argv[1])[:60, :160, :3], m.imread(sys.argv[2])[:60, :160, :3]
sys.exit(0 if abs(a - b).mean() > 0.01 else 1)" "$out/ov-with.png" "$out/ov-without.png" \
    || { echo "FAIL: --no-overlay did not remove the overlay"; fail=1; }
fi

# no ffmpeg on PATH: exit 1 before simulating, with a message that says so
PATH=/nonexistent "$cmpc" "${run_args[@]}" --set duration_s=1 --out "$out/noff" --video "$out/no.mp4" \
  > /dev/null 2> "$out/noff.err"
rc=$?
[ "$rc" -eq 1 ] || { echo "FAIL: without ffmpeg exit $rc, expected 1"; fail=1; }
grep -q "ffmpeg is not on PATH" "$out/noff.err" || { echo "FAIL: no clear message without ffmpeg"; cat "$out/noff.err"; fail=1; }
[ ! -e "$out/noff/log.csv" ] || { echo "FAIL: ran the scenario although the video could not be made"; fail=1; }
"$cmpc" "${run_args[@]}" --video "$out/odd.mp4" --video-size 321x240 > /dev/null 2> "$out/odd.err"
rc=$?
[ "$rc" -eq 2 ] || { echo "FAIL: odd --video-size exit $rc, expected 2"; fail=1; }

[ "$fail" -eq 0 ] && echo "90 frames, 3.0 s, 30 fps, 320x240 (EGL); 30 frames with OSMesa; new folders made;" \
  "the log unchanged by the video; clear errors"
exit "$fail"
