#!/usr/bin/env bash
# Validation of procedure Q, athermal quasistatic shear (issue 17; results → docs/validation.md,
# raw JSON in bench/results/quasistatic/).
#   bench/validate-quasistatic.sh BEADPACK OUTDIR [threads]
# Packings from procedure O (kappa2 = 8400, zeta = 0.98, seed 1) at N = 500 and 1372; AQS to a
# strain of 0.5 with dgamma = 1e-4 (N = 500 also with dgamma = 5e-5: convergence in dgamma, and
# at kappa1 = 39000), then `analyze` with the first 0.2 of strain discarded. Paper: mu0* =
# 0.100 ± 0.003 (kappa2), 0.101 ± 0.004 (kappa1), Table V; Phi0 = 0.6398, Table VI.
set -euo pipefail
bp="$1"; out="$2"; threads="${3:-1}"
mkdir -p "$out"
source "$(dirname "$0")/lib.sh"
run "O500-seed1" "$bp" prepare --n 500 --kappa 8400 --zeta 0.98 --seed 1 --threads "$threads" -o "$out/pack500-1.h5"
run "Q500-dg1e-4" "$bp" quasistatic "$out/pack500-1.h5" --strain 0.5 --dgamma 1e-4 --threads "$threads" -o "$out/Q500-dg1e-4.h5"
run "Q500-dg1e-4-analysis" "$bp" analyze "$out/Q500-dg1e-4.h5" --from-strain 0.2
run "O1372-seed1" "$bp" prepare --n 1372 --kappa 8400 --zeta 0.98 --seed 1 --threads "$threads" -o "$out/pack1372-1.h5"
run "Q1372-dg1e-4" "$bp" quasistatic "$out/pack1372-1.h5" --strain 0.5 --dgamma 1e-4 --threads "$threads" -o "$out/Q1372-dg1e-4.h5"
run "Q1372-dg1e-4-analysis" "$bp" analyze "$out/Q1372-dg1e-4.h5" --from-strain 0.2
run "Q500-dg5e-5" "$bp" quasistatic "$out/pack500-1.h5" --strain 0.5 --dgamma 5e-5 --threads "$threads" -o "$out/Q500-dg5e-5.h5"
run "Q500-dg5e-5-analysis" "$bp" analyze "$out/Q500-dg5e-5.h5" --from-strain 0.2
run "O500-kappa39000-seed1" "$bp" prepare --n 500 --kappa 39000 --zeta 0.98 --seed 1 --threads "$threads" -o "$out/pack500-k1-1.h5"
run "Q500-kappa39000-dg1e-4" "$bp" quasistatic "$out/pack500-k1-1.h5" --strain 0.5 --dgamma 1e-4 --threads "$threads" -o "$out/Q500-k1-dg1e-4.h5"
run "Q500-kappa39000-dg1e-4-analysis" "$bp" analyze "$out/Q500-k1-dg1e-4.h5" --from-strain 0.2
echo "all done"
