#!/usr/bin/env bash
# beadpack render --live (simulate and film in one go) and --slider (the toy model).
set -u
bp="$1"; s="$2"; rm -rf "$s"; mkdir -p "$s"
fail=0
"$bp" prepare --n 60 --kappa 8400 --seed 3 -o "$s/pack.h5" --json >/dev/null || { echo "FAIL: prepare"; fail=1; }
"$bp" render --live "$s/pack.h5" --inertia 0.05 --strain 0.05 --live-frames 3 --size 320x240 --view dashboard -o "$s/live.mp4" 2>/dev/null || { echo "FAIL: --live"; fail=1; }
"$bp" render --slider --profile sawtooth --live-frames 5 --size 320x240 -o "$s/slider.mp4" 2>/dev/null || { echo "FAIL: --slider"; fail=1; }
"$bp" render --slider --profile sine --size 320x240 -o "$s/slider.png" 2>/dev/null || { echo "FAIL: --slider png"; fail=1; }
[ -s "$s/slider.png" ] || { echo "FAIL: no slider.png"; fail=1; }
for f in live:3 slider:5; do
  name=${f%%:*}; want=${f##*:}
  n=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$s/$name.mp4" 2>/dev/null)
  [ "$n" = "$want" ] || { echo "FAIL: $name.mp4 has '$n' frames, want $want"; fail=1; }
done
bad() { "$bp" "$@" >/dev/null 2>"$s/err"; rc=$?; [ $rc -eq 2 ] && [ "$(wc -l <"$s/err")" -eq 1 ] || { echo "FAIL: '$*' rc=$rc"; cat "$s/err"; fail=1; }; }
bad render --live "$s/pack.h5" --strain 0.1 -o "$s/x.mp4"
bad render --live "$s/pack.h5" --inertia 0.05 -o "$s/x.mp4"
bad render --live "$s/live.mp4" --inertia 0.05 --strain 0.1 -o "$s/x.mp4"
bad render --slider --profile bogus -o "$s/x.mp4"
bad render --slider --height -1 -o "$s/x.mp4"
bad render --slider "$s/pack.h5" -o "$s/x.mp4"
[ -e "$s/x.mp4" ] && { echo "FAIL: partial output left"; fail=1; }
[ $fail -eq 0 ] && echo "render --live/--slider: all checks passed"
exit $fail
