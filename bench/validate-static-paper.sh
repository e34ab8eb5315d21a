#!/usr/bin/env bash
# Procedure S with the paper's protocol (§II B 3): budget 5e7 steps per increment, no flow cap;
# Table VII (mu_stat at N = 256, 500, 1372) and Fig. 10, κ1 and κ2 halves as the paper mixes them.
#   bench/validate-static-paper.sh BEADPACK RUNDIR RESULTDIR SAMPLE...
# SAMPLE = N:kappa:seed (e.g. 500:8400:1). Packings and run files live in RUNDIR (outside the
# work tree: runs last hours); each run checkpoints every 120 s and this script resumes an
# unfinished one (`beadpack static --resume`), so it can be stopped and restarted at will.
# Finished runs leave RESULTDIR/S<N>-k<kappa>-s<seed>.json (the static --json plus the command
# and the wall time of the last leg) and RESULTDIR/S...-analysis.json (`beadpack analyze`).
# STATIC_EXTRA (environment) adds options to every `static` call, e.g. the opt-in
# STATIC_EXTRA=--stop-at-crystal (docs/validation.md; allowed when resuming too).
set -uo pipefail
source "$(dirname "$0")/lib.sh"  # stamp_json
bp="$1"; runs="$2"; res="$3"; shift 3
mkdir -p "$runs" "$res"
for sample in "$@"; do
  IFS=: read -r n kappa seed <<<"$sample"
  name="S$n-k$kappa-s$seed"
  pack="$runs/pack$n-k$kappa-s$seed.h5"; run="$runs/$name.h5"
  [ -s "$res/$name.json" ] && { echo "skip $name (done)"; continue; }
  if [ ! -s "$pack" ]; then
    echo "prepare $pack"
    "$bp" prepare --n "$n" --kappa "$kappa" --zeta 0.98 --seed "$seed" -o "$pack" --json >"$res/O$n-k$kappa-s$seed.json" \
      || { echo "FAILED prepare $sample"; continue; }
  fi
  t0=$(date +%s)
  if [ -s "$run" ]; then
    echo "resume $name"; cmd=("$bp" static --resume "$run" ${STATIC_EXTRA:-} --json)
  else
    echo "start $name"; cmd=("$bp" static "$pack" --threads 1 ${STATIC_EXTRA:-} -o "$run" --json)
  fi
  "${cmd[@]}" >"$res/$name.tmp"; rc=$?
  if [ $rc -ne 0 ]; then echo "stopped $name rc=$rc (resume by running this script again)"; rm -f "$res/$name.tmp"; exit $rc; fi
  stamp_json "$res/$name.tmp" "$res/$name.json" "$t0" "$(date +%s)" _wall_seconds_last_leg "${cmd[*]}"
  "$bp" analyze "$run" --json >"$res/$name-analysis.json" 2>/dev/null || true
done
echo "all done"
