#!/usr/bin/env bash
# Validation of procedure S and the microstructure (paper §II B, §IV; results → docs/validation.md).
#   bench/validate-static.sh BEADPACK OUTDIR [threads]
# The capped protocol of session 2 (budget 4e6 steps, an increment straining more than 0.5 fails):
# both rules are opt-in now (the paper's protocol is bench/validate-static-paper.sh), so they are
# written out here to reproduce the numbers of docs/validation.md "Procedure S: mu_stat and ...".
# S: N = 500, kappa = 8400, zeta = 0.98, seeds 1-4 (paper Table VII: mu_stat = 0.210 ± 0.007);
#    p1 = p2 = p3 = 0 at every equilibrated tau; Phi(tau) flat (Fig. 11).
# Force distribution of the S states vs a D run at I = 0.0032 (KS test, §IV B).
# Bond order of the isotropic packings (Appendix C: ~12 % hcp-like, no fcc-like).
set -euo pipefail
bp="$1"; out="$2"; threads="${3:-1}"
capped=(--max-steps-per-increment 4000000 --max-strain-per-increment 0.5)
mkdir -p "$out"
source "$(dirname "$0")/lib.sh"
for seed in 1 2 3 4; do
  run "O500-seed$seed" "$bp" prepare --n 500 --kappa 8400 --zeta 0.98 --seed "$seed" --threads "$threads" -o "$out/pack500-$seed.h5"
  run "O500-seed$seed-analysis" "$bp" analyze "$out/pack500-$seed.h5"
done
run "D500-I0.0032" "$bp" shear "$out/pack500-1.h5" --inertia 0.0032 --strain 2 --snapshot-every-strain 0.1 --start rest --threads "$threads" -o "$out/D500-I0.0032.h5"
run "D500-I0.0032-analysis" "$bp" analyze "$out/D500-I0.0032.h5" --from-strain 0.5
for seed in 1 2 3 4; do
  run "S500-seed$seed" "$bp" static "$out/pack500-$seed.h5" --threads "$threads" "${capped[@]}" -o "$out/S500-$seed.h5"
  run "KS-S500-seed$seed-vs-D" "$bp" compare "$out/S500-$seed.h5" "$out/D500-I0.0032.h5" --from-strain 0.5
  run "S500-$seed-analysis" "$bp" analyze "$out/S500-$seed.h5"   # per-increment Φ, z, p_n
done
# Protocol sensitivity of mu_stat (docs/validation.md): strain cap and budget, then delta tau.
for seed in 4 2; do
  run "S500-seed$seed-cap2" "$bp" static "$out/pack500-$seed.h5" --threads "$threads" --max-strain-per-increment 2 \
      --max-steps-per-increment 20000000 -o "$out/S500-$seed-cap2.h5"
done
run "S500-seed4-dtau0.0025" "$bp" static "$out/pack500-4.h5" --threads "$threads" "${capped[@]}" --dtau 0.0025 -o "$out/S500-4-dtau0.0025.h5"
# Stiffness: kappa1 = 39000 packings, seeds 1-4 (Table VII mixes kappa1 and kappa2 samples).
for seed in 1 2 3 4; do
  run "O500-kappa39000-seed$seed" "$bp" prepare --n 500 --kappa 39000 --zeta 0.98 --seed "$seed" --threads "$threads" -o "$out/pack500-k1-$seed.h5"
  run "S500-kappa39000-seed$seed" "$bp" static "$out/pack500-k1-$seed.h5" --threads "$threads" "${capped[@]}" -o "$out/S500-k1-$seed.h5"
done
echo "all done"
