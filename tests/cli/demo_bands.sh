#!/usr/bin/env bash
# beadpack demo --bands, short and headless: the movie and the PNG are written, and the
# localization index of a low-I run exceeds that of a high-I run (same small soft tall cell).
set -u
bp="$1"; scratch="$2"; rm -rf "$scratch"; mkdir -p "$scratch"
fail=0
common=(--bands --n 200 --kappa 1000 --strain 0.15 --frames 4 --size 320x240)
"$bp" demo "${common[@]}" --inertia 0.001 -o "$scratch/low" --json >"$scratch/low.json" 2>"$scratch/err" \
  || { echo "FAIL: demo --bands (low I) rc"; cat "$scratch/err"; fail=1; }
"$bp" demo "${common[@]}" --inertia 0.1 -o "$scratch/high" --json >"$scratch/high.json" 2>"$scratch/err" \
  || { echo "FAIL: demo --bands (high I) rc"; cat "$scratch/err"; fail=1; }
for d in low high; do
  [ -s "$scratch/$d/shear-bands.png" ] || { echo "FAIL: no $d/shear-bands.png"; fail=1; }
  if command -v ffprobe >/dev/null; then
    n=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$scratch/$d/shear-bands.mp4")
    [ "$n" = "4" ] || { echo "FAIL: $d/shear-bands.mp4 has '$n' frames"; fail=1; }
  fi
done
python3 - "$scratch/low.json" "$scratch/high.json" <<'PY' || fail=1
import json, sys
lo, hi = (json.load(open(p)) for p in sys.argv[1:3])
for d in (lo, hi):
    assert d["bands"] and d["L"][1] > 2.2 * d["L"][0], d["L"]       # a tall 1:3:1 cell
    assert 0 <= d["localization"] <= 1, d["localization"]
print("localization: I = 0.001 -> %.3f, I = 0.1 -> %.3f" % (lo["localization"], hi["localization"]))
assert lo["localization"] > hi["localization"] + 0.05, (lo["localization"], hi["localization"])
PY
[ $fail -eq 0 ] && echo "demo --bands CLI: all checks passed"
exit $fail
