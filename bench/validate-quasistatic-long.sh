#!/usr/bin/env bash
# Procedure Q, second campaign (docs/validation.md "Procedure Q"): N = 1372 to a strain
# of 1 for κ2 (seeds 1, 2) and κ1 (seed 1), the N = 500 κ1 run continued to 0.5, and a force- and
# stress-tolerance convergence run (10⁻⁵ instead of 10⁻⁴) at N = 500.
#   bench/validate-quasistatic-long.sh BEADPACK RUNDIR OUTDIR
# RUNDIR (outside the work tree) holds the packings and run files; OUTDIR the JSON (command and
# wall time in each). Q runs checkpoint every 120 s: stop the script at will and rerun it — a run
# file that exists is resumed (`quasistatic --resume`), finished steps are skipped. The packings are
# those of procedure S's validation (bench/validate-static-paper.sh: prepare --zeta 0.98) and of
# bench/validate-quasistatic.sh; the seed-1 κ2 and the κ1 N = 500 runs start from the session-3
# checkpoints in bench/checkpoints/quasistatic/ (copy them into RUNDIR).
set -euo pipefail
bp="$1"; runs="$2"; out="$3"
mkdir -p "$runs" "$out"
source "$(dirname "$0")/lib.sh"
pack() {  # file, n, kappa, seed
  [ -s "$runs/$1" ] || run "O-$1" "$bp" prepare --n "$2" --kappa "$3" --zeta 0.98 --seed "$4" --threads 1 -o "$runs/$1"
}
q() {  # name, packing, strain, extra options...
  local name="$1" packing="$2" strain="$3"; shift 3
  if [ -s "$runs/$name.h5" ]; then
    run "$name" "$bp" quasistatic --resume "$runs/$name.h5" --strain "$strain"
  else
    run "$name" "$bp" quasistatic "$runs/$packing" --strain "$strain" --dgamma 1e-3 --threads 1 "$@" -o "$runs/$name.h5"
  fi
  run "$name-analysis" "$bp" analyze "$runs/$name.h5" --from-strain 0.2
}
pack pack1372-k8400-s2.h5 1372 8400 2
pack pack1372-k39000-s1.h5 1372 39000 1
pack pack500-1.h5 500 8400 1
q Q1372-dg1e-3 pack1372-1.h5 1.0
q Q500-k1-dg1e-3 pack500-k1-1.h5 0.5
q Q1372-k39000-s1 pack1372-k39000-s1.h5 1.0
q Q1372-k8400-s2 pack1372-k8400-s2.h5 1.0
q Q500-tol1e-5 pack500-1.h5 0.5 --force-tol 1e-5 --stress-tol 1e-5
echo "all done"
