#!/usr/bin/env bash
# beadpack render: PNG, frame folder and MP4 outputs; one-line exit-2 errors, no partial output.
set -u
. "$(dirname "$0")/common.sh" "$@"
cd "$scratch" || exit 1
# A small sheared run with snapshots (and the packing it started from).
small_run 100 0.3 0.05

check_bad render run.h5 --view nope -o a.png
check_bad render run.h5 --size 0x720 -o a.png
check_bad render run.h5 --size 9000x100 -o a.png
check_bad render run.h5 --size 1280 -o a.png
check_bad render run.h5 --size 12x34x5 -o a.png
check_bad render run.h5 --frames 99 -o a.png
check_bad render run.h5 --frames 2:99 -o frames/
check_bad render run.h5 --frames x:y -o frames/
check_bad render run.h5 --frames all -o a.png
check_bad render run.h5 -o no/such/folder/a.png
check_bad render run.h5 -o a.gif
check_bad render run.h5 --size 641x480 -o odd.mp4
check_bad render missing.h5 -o a.png
check_bad render run.h5 --view slider -o a.png
check_bad render run.h5 --hold -1 -o h.mp4
check_bad render run.h5 --hold nan -o h.mp4
check_bad render run.h5 --hold 1 -o a.png
check_bad render run.h5 --fps 0 -o h.mp4
ls a.png odd.mp4 frames >/dev/null 2>&1 && { echo "FAIL: partial output left behind"; fail=1; }
ls ./*.tmp ./*.part.mp4 >/dev/null 2>&1 && { echo "FAIL: temporary files left behind"; fail=1; }

# One frame, PNG: deterministic bytes.
"$bp" render run.h5 --view dashboard --size 640x360 -o d1.png || { echo "FAIL: dashboard png"; fail=1; }
"$bp" render run.h5 --view dashboard --size 640x360 -o d2.png || fail=1
cmp -s d1.png d2.png || { echo "FAIL: same input gave different PNG bytes"; fail=1; }
for v in packing forces profile bands series; do
  "$bp" render run.h5 --view $v --size 320x240 -o $v.png || { echo "FAIL: view $v"; fail=1; }
done
"$bp" render pack.h5 --view series --size 320x240 -o series_pack.png || { echo "FAIL: series of a packing"; fail=1; }
# Frame folder.
"$bp" render run.h5 --view forces --size 160x120 --frames 0:6:2 -o frames/ || { echo "FAIL: frames dir"; fail=1; }
[ "$(ls frames | wc -l)" -eq 3 ] || { echo "FAIL: expected 3 frames in frames/"; ls frames; fail=1; }
# MP4 with the requested frame count and size.
if command -v ffprobe >/dev/null; then
  "$bp" render run.h5 --view packing --size 320x240 --frames all --orbit 5 -o m.mp4 || { echo "FAIL: mp4"; fail=1; }
  n=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 m.mp4)
  wh=$(ffprobe -v error -select_streams v:0 -show_entries stream=width,height -of csv=p=0 m.mp4)
  snaps=$("$bp" info run.h5 | awk '/^ *snapshots/ {print $2 + 0; exit}')
  [ "$n" = "$snaps" ] || { echo "FAIL: mp4 has $n frames, expected $snaps"; fail=1; }
  [ "$wh" = "320,240" ] || { echo "FAIL: mp4 size $wh"; fail=1; }
  # --fps and --hold set the movie's length: every snapshot stays --hold seconds on screen; the
  # series view works from frame 0 (no samples yet at the first snapshot).
  "$bp" render run.h5 --view series --size 320x240 --fps 10 --hold 0.5 -o hold.mp4 || { echo "FAIL: series mp4 with --hold"; fail=1; }
  n=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 hold.mp4)
  dur=$(ffprobe -v error -show_entries format=duration -of csv=p=0 hold.mp4)
  [ "$n" = "$((snaps * 5))" ] || { echo "FAIL: --hold 0.5 --fps 10 gave $n frames, expected $((snaps * 5))"; fail=1; }
  awk -v d="$dur" -v e="$snaps" 'BEGIN { exit !(d > 0.5 * e - 0.15 && d < 0.5 * e + 0.15) }' \
    || { echo "FAIL: --hold 0.5 movie lasts $dur s, expected $(awk -v e="$snaps" 'BEGIN{print 0.5*e}') s"; fail=1; }
  "$bp" render run.h5 --view series --size 320x240 --frames 0 -o series0.png || { echo "FAIL: series view at frame 0"; fail=1; }
  "$bp" render --slider --size 320x240 --live-frames 6 --fps 12 --hold 0.25 -o slider_hold.mp4 || { echo "FAIL: slider --hold"; fail=1; }
  n=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 slider_hold.mp4)
  [ "$n" = "18" ] || { echo "FAIL: --slider --live-frames 6 --fps 12 --hold 0.25 gave $n frames, expected 18"; fail=1; }
  # Without ffmpeg in PATH: a clear message and PNG frames instead.
  PATH=/nonexistent "$(command -v "$bp" || echo "$bp")" render run.h5 --view profile --size 160x120 -o nf.mp4 2>err
  grep -q "ffmpeg not found" err || { echo "FAIL: no ffmpeg message"; cat err; fail=1; }
  [ -d nf_frames ] && [ "$(ls nf_frames | wc -l)" -eq "$snaps" ] || { echo "FAIL: PNG fallback frames"; fail=1; }
fi

# --view analogy on a procedure-Q run (docs/validation.md, "Procedure Q"): the equivalent slider's μ_D is μ_Q (no steady
# part to detect in a short Q run: that refused it before), and the drops are analyze's — each one
# a slider fall, the slider's period their mean spacing.
"$bp" prepare --n 100 --seed 1 -o p.h5 >/dev/null 2>&1 || { echo "FAIL: prepare p.h5"; exit 1; }
"$bp" quasistatic p.h5 --strain 0.05 --dgamma 1e-3 -o q.h5 >/dev/null 2>&1 || { echo "FAIL: quasistatic q.h5"; exit 1; }
"$bp" render q.h5 --view analogy --mu-static 0.2 --size 640x360 -o qa.png 2>qerr || { echo "FAIL: analogy on a Q run"; cat qerr; fail=1; }
[ -s qa.png ] || { echo "FAIL: no analogy frame of the Q run"; fail=1; }
drops=$("$bp" analyze q.h5 --json 2>/dev/null | python3 -c 'import json,sys; print(json.load(sys.stdin)["stress_drops"]["count_whole_run"])')
[ "${drops:-0}" -ge 2 ] || { echo "FAIL: the Q run has ${drops:-no} stress drops (the test needs a few)"; fail=1; }
grep -q "analogy on a procedure-Q run: $drops stress drops (analyze's definition, $drops up to the last frame)" qerr \
  || { echo "FAIL: the analogy's drops are not analyze's $drops"; cat qerr; fail=1; }
falls=$(sed -n 's/.*the slider fell \([0-9]*\) times.*/\1/p' qerr)
[ -n "$falls" ] && [ "$falls" -ge $((drops - 1)) ] && [ "$falls" -le $((drops + 1)) ] \
  || { echo "FAIL: the slider fell ${falls:-?} times for $drops stress drops"; fail=1; }
[ $fail -eq 0 ] && echo "render CLI: all checks passed"
exit $fail
