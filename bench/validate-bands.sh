#!/usr/bin/env bash
# Validation of the shear-band measurements against the paper (docs/bands.md; results →
# docs/validation.md, "Shear bands"). Figs. 3-5: N = 1372, κ2 = 8400, ζ = 0.98, one packing,
# steady shear at I = 3.2e-2, 3.2e-3, 3.2e-4 (snapshots dense enough for Fig. 5's windows).
#   bench/validate-bands.sh BEADPACK OUTDIR [stage]
# (run the low stage under `nice -n 5`.)
# stage: pack | start (I = 3.2e-2 from rest and affine) | mid (I = 3.2e-3) | low (I = 3.2e-4, long: resumable with
#   `beadpack shear --resume OUTDIR/D-I0.00032.h5 --strain G`) | analyse (profiles, JSON).
# Each step writes OUTDIR/<name>.json (command --json output + command line + wall time).
set -euo pipefail
bp="$1"; out="$2"; stage="${3:-all}"
mkdir -p "$out"
source "$(dirname "$0")/lib.sh"
if [ "$stage" = pack ] || [ "$stage" = all ]; then
  run "O-1372-k8400" "$bp" prepare --n 1372 --kappa 8400 --zeta 0.98 --seed 1 --threads 1 -o "$out/pack.h5"
fi
# I = 3.2e-2 is the affine-start run of the "start" stage below (strain 2, snapshots every 0.01).
if [ "$stage" = mid ] || [ "$stage" = all ]; then
  run "D-I0.0032" "$bp" shear "$out/pack.h5" --inertia 0.0032 --strain 1.5 --start affine --snapshot-every-strain 0.002 --threads 1 -o "$out/D-I0.0032.h5"
fi
if [ "$stage" = low ] || [ "$stage" = all ]; then
  run "D-I0.00032" "$bp" shear "$out/pack.h5" --inertia 0.00032 --strain 3 --snapshot-every-strain 0.002 --start rest --threads 1 --checkpoint-every 120 -o "$out/D-I0.00032.h5"
fi
if [ "$stage" = analyse ] || [ "$stage" = all ]; then
  for I in ${BANDS_I:-0.032 0.0032 0.00032}; do
    f="$out/D-I$I.h5"
    [ "$I" = 0.032 ] && f="$out/D-I0.032-start-affine.h5"
    [ -n "${BANDS_LOW_FILE:-}" ] && [ "$I" = 0.00032 ] && f="$BANDS_LOW_FILE"  # a copy of the run in progress
    [ -s "$f" ] || { echo "skip I = $I (no $f)"; continue; }
    run "D-I$I-analysis" "$bp" analyze "$f" --no-microstructure
    # Fig. 4: two instantaneous profiles at random times of the steady part (seeded: repeatable).
    read -r g1 g2 < <(python3 - "$out/D-I$I-analysis.json" "$I" <<'PY'
import json, random, sys
a = json.load(open(sys.argv[1])); lo, hi = a["steady_from_strain"], a["strain_range"][1]
r = random.Random(int(float(sys.argv[2]) * 1e6))
print(*sorted(round(r.uniform(lo, hi), 3) for _ in range(2)))
PY
)
    run "profile-I$I-a" "$bp" profile "$f" --at-strain "$g1"
    run "profile-I$I-b" "$bp" profile "$f" --at-strain "$g2"
    # Fig. 5: from the most localized instant, the windows 0.004, 0.02, 0.1 after it.
    for w in 0 0.004 0.02 0.1; do
      run "fig5-I$I-w$w" "$bp" profile "$f" --most-localized --window "$w"
    done
  done
fi
# The start of procedure D (docs/validation.md, "Starting procedure D"): the same packing at
# I = 0.032 to strain 2, beads at rest vs on the affine flow.
if [ "$stage" = start ] || [ "$stage" = all ]; then
  for s in rest affine; do
    run "D-I0.032-start-$s" "$bp" shear "$out/pack.h5" --inertia 0.032 --strain 2 --start "$s" --snapshot-every-strain 0.01 --threads 1 -o "$out/D-I0.032-start-$s.h5"
    run "D-I0.032-start-$s-analysis" "$bp" analyze "$out/D-I0.032-start-$s.h5" --from-strain 1
  done
fi
