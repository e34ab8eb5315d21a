#!/usr/bin/env bash
# Validation of procedure Q, athermal quasistatic shear (results → docs/validation.md,
# raw JSON in bench/results/quasistatic/).
#   bench/validate-quasistatic.sh BEADPACK OUTDIR [threads]
# Packings from procedure O (zeta = 0.98, seed 1): N = 500 and 1372 at kappa2 = 8400, N = 500 at
# kappa1 = 39000. AQS to a strain of 0.5; N = 500 at dgamma = 1e-3, 5e-4 and 1e-4 (convergence in
# dgamma), N = 1372 and kappa1 at dgamma = 1e-3. Each Q run is followed by `analyze` with the
# first 0.2 of strain discarded. Paper: mu0* = 0.100 ± 0.003 (kappa2), 0.101 ± 0.004 (kappa1),
# Table V; Phi0 = 0.6405 ± 0.0002 (kappa2), 0.6398 ± 0.0002 (kappa1), Table VI.
# (The session-3 N = 1372 run was stopped with Ctrl-C before 0.5; `quasistatic --resume` continues it.)
set -euo pipefail
bp="$1"; out="$2"; threads="${3:-1}"
mkdir -p "$out"
source "$(dirname "$0")/lib.sh"
q() {  # name, packing, dgamma
  run "$1" "$bp" quasistatic "$out/$2" --strain 0.5 --dgamma "$3" --threads "$threads" -o "$out/$1.h5"
  run "$1-analysis" "$bp" analyze "$out/$1.h5" --from-strain 0.2
}
run "O500-seed1" "$bp" prepare --n 500 --kappa 8400 --zeta 0.98 --seed 1 --threads "$threads" -o "$out/pack500-1.h5"
run "O1372-seed1" "$bp" prepare --n 1372 --kappa 8400 --zeta 0.98 --seed 1 --threads "$threads" -o "$out/pack1372-1.h5"
run "O500-kappa39000-seed1" "$bp" prepare --n 500 --kappa 39000 --zeta 0.98 --seed 1 --threads "$threads" -o "$out/pack500-k1-1.h5"
q Q500-dg1e-3 pack500-1.h5 1e-3
q Q500-dg5e-4 pack500-1.h5 5e-4
q Q500-dg1e-4 pack500-1.h5 1e-4
q Q500-kappa39000-dg1e-3 pack500-k1-1.h5 1e-3
q Q1372-dg1e-3 pack1372-1.h5 1e-3
echo "all done"
