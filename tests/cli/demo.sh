#!/usr/bin/env bash
# beadpack demo (small): the movie and the summary PNG are written and the numbers printed.
set -u
bp="$1"; scratch="$2"; rm -rf "$scratch"; mkdir -p "$scratch"
fail=0
"$bp" demo --n 60 --strain 0.1 --inertia 0.05 --frames 4 --size 320x240 -o "$scratch/out" --json >"$scratch/d.json" 2>"$scratch/err" || { echo "FAIL: demo rc"; cat "$scratch/err"; fail=1; }
python3 - "$scratch/d.json" <<'PY' || fail=1
import json, sys
d = json.load(open(sys.argv[1]))
for k in ("mu", "mu_err", "phi", "phi_err", "z", "z_err", "movie", "summary"):
    assert k in d, k
assert 0.0 < d["mu"] < 1.0 and 0.5 < d["phi"] < 0.7 and d["frames"] == 4, d
PY
[ -s "$scratch/out/summary.png" ] || { echo "FAIL: no summary.png"; fail=1; }
if command -v ffprobe >/dev/null; then
  n=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$scratch/out/demo.mp4")
  [ "$n" = "4" ] || { echo "FAIL: demo.mp4 has '$n' frames"; fail=1; }
fi
"$bp" demo --size 13x7 -o "$scratch/bad" >/dev/null 2>"$scratch/err2"; rc=$?
[ $rc -eq 2 ] && [ "$(wc -l <"$scratch/err2")" -eq 1 ] || { echo "FAIL: bad --size rc=$rc"; fail=1; }
[ $fail -eq 0 ] && echo "demo CLI: all checks passed"
exit $fail
