#!/usr/bin/env bash
# Validation of procedures O and D against the paper (paper §II B, Table IV; results → docs/validation.md).
#   bench/validate-procedures.sh BEADPACK OUTDIR [threads]
# O: N = 1372, kappa = 39000, zeta = 0.98, seeds 1-3 (paper: Phi_iso = 0.6397 - 0.15/sqrt(N),
#    z* in [5.95, 6.2], p1 = p2 = p3 = 0).
# D: seed 1 sheared at I = 0.032 and 0.0032 (Table IV), plus delta/2 and M/1000 at I = 0.032.
# Each step writes OUTDIR/<name>.json (the command's --json output plus the command line and
# wall time); bench/validation-table.py turns them into the markdown table.
set -euo pipefail
bp="$1"; out="$2"; threads="${3:-1}"
mkdir -p "$out"
source "$(dirname "$0")/lib.sh"
for seed in 1 2 3; do
  run "O-seed$seed" "$bp" prepare --n 1372 --kappa 39000 --zeta 0.98 --seed "$seed" --threads "$threads" -o "$out/pack-$seed.h5"
done
run "D-I0.032" "$bp" shear "$out/pack-1.h5" --inertia 0.032 --strain 4 --threads "$threads" --snapshot-every-strain 1 -o "$out/D-I0.032.h5"
run "D-I0.032-analysis" "$bp" analyze "$out/D-I0.032.h5"
run "D-I0.0032" "$bp" shear "$out/pack-1.h5" --inertia 0.0032 --strain 2.5 --threads "$threads" --snapshot-every-strain 0.5 -o "$out/D-I0.0032.h5"
run "D-I0.0032-analysis" "$bp" analyze "$out/D-I0.0032.h5"
run "D-I0.032-halfdelta" "$bp" shear "$out/pack-1.h5" --inertia 0.032 --strain 3 --delta 0.025 --threads "$threads" -o "$out/D-I0.032-halfdelta.h5"
run "D-I0.032-halfdelta-analysis" "$bp" analyze "$out/D-I0.032-halfdelta.h5"
run "D-I0.032-M1e-3" "$bp" shear "$out/pack-1.h5" --inertia 0.032 --strain 3 --cell-mass 0.001 --threads "$threads" -o "$out/D-I0.032-M1e-3.h5"
run "D-I0.032-M1e-3-analysis" "$bp" analyze "$out/D-I0.032-M1e-3.h5"
echo "all done"
