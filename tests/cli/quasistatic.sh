#!/usr/bin/env bash
# beadpack quasistatic (procedure Q) on a small packing: JSON keys, the run file read by
# `analyze` (stress drops, iterations), --resume continues to a larger strain with the same
# series, Ctrl-C keeps a checkpoint; bad input → one line on stderr, exit 2.
set -u
bp="$1"; s="$2"; rm -rf "$s"; mkdir -p "$s"
fail=0
"$bp" prepare --n 80 --kappa 8400 --seed 2 -o "$s/pack.h5" --json >/dev/null 2>"$s/prep.err" || { echo "FAIL: prepare rc=$?"; cat "$s/prep.err"; exit 1; }
"$bp" quasistatic "$s/pack.h5" --strain 0.03 --dgamma 1e-3 -o "$s/Q.h5" --json >"$s/Q.json" 2>"$s/Q.err" \
  || { echo "FAIL: quasistatic rc=$?"; tail -3 "$s/Q.err"; fail=1; }
"$bp" quasistatic --resume "$s/Q.h5" --strain 0.05 --json >"$s/R.json" 2>"$s/R.err" \
  || { echo "FAIL: resume rc=$?"; tail -3 "$s/R.err"; fail=1; }
"$bp" analyze "$s/Q.h5" --json >"$s/A.json" 2>"$s/A.err" || { echo "FAIL: analyze rc=$?"; cat "$s/A.err"; fail=1; }
"$bp" analyze "$s/Q.h5" >"$s/A.txt" 2>&1 || { echo "FAIL: analyze (text)"; fail=1; }
grep -q "stress drops" "$s/A.txt" || { echo "FAIL: analyze text lacks the stress drops"; fail=1; }
"$bp" info "$s/Q.h5" >"$s/info.txt" 2>&1 || { echo "FAIL: info"; fail=1; }
python3 - "$s/Q.json" "$s/R.json" "$s/A.json" <<'PY' || fail=1
import json, sys
Q = json.load(open(sys.argv[1])); R = json.load(open(sys.argv[2])); A = json.load(open(sys.argv[3]))
for k in ["mu", "mu_err", "phi", "phi_err", "z", "steps", "iterations_mean", "iterations_max", "not_converged", "wall_s"]:
    assert k in Q, "quasistatic --json lacks " + k
assert Q["steps"] == 30 and R["steps"] == 50, (Q["steps"], R["steps"])
assert Q["not_converged"] == 0 and R["not_converged"] == 0
assert Q["iterations_max"] >= Q["iterations_mean"] > 0
assert 0 < R["mu"] < 0.5 and 0.55 < R["phi"] < 0.7 and 4 < R["z"] < 8, R
assert A["procedure"] == "Q" and abs(A["mu"] - R["mu"]) < 1e-12
sd = A["stress_drops"]
for k in ["count", "per_unit_strain", "dmu", "energy_released_per_bead", "moved_beads", "dmu_histogram"]:
    assert k in sd, "stress_drops lacks " + k
assert sum(sd["dmu_histogram"]["counts"]) <= sd["count"]
q = A["quasistatic"]
assert q["elastic_steps_whole_run"] + q["plastic_steps_whole_run"] == 50
# The unsuffixed counts cover the analysis window (the steady part), as the drop statistics do.
assert 0 < q["elastic_steps"] + q["plastic_steps"] <= 50
PY
# Ctrl-C: the run stops after the current step with a readable checkpoint, and resumes.
"$bp" quasistatic "$s/pack.h5" --strain 5 --dgamma 1e-3 -o "$s/I.h5" --json >"$s/I.json" 2>"$s/I.err" &
pid=$!; sleep 3; kill -INT $pid; wait $pid; rc=$?
[ $rc -eq 130 ] || { echo "FAIL: interrupted run rc=$rc"; tail -3 "$s/I.err"; fail=1; }
python3 -c "import json,sys; j=json.load(open('$s/I.json')); assert j['interrupted'] and 0 < j['steps'] < 5000, j" || fail=1
"$bp" quasistatic --resume "$s/I.h5" --strain 0.06 --json >"$s/I2.json" 2>"$s/I2.err"; rc=$?
if [ $rc -ne 0 ]; then
  # Interrupted beyond 0.06 already: nothing to do is fine too.
  grep -q "nothing to do" "$s/I2.err" || { echo "FAIL: resume after interrupt rc=$rc"; tail -3 "$s/I2.err"; fail=1; }
fi
bad() { "$bp" "$@" >"$s/bad.out" 2>"$s/bad.err"; rc=$?
  if [ $rc -ne 2 ] || [ "$(wc -l <"$s/bad.err")" -ne 1 ]; then echo "FAIL: '$*' rc=$rc"; cat "$s/bad.err"; fail=1; fi
  [ -e "$s/bad.h5" ] && { echo "FAIL: '$*' left an output file"; fail=1; rm -f "$s/bad.h5"; }; }
bad quasistatic "$s/pack.h5" --strain 0.1 --dgamma 0 -o "$s/bad.h5"
bad quasistatic "$s/pack.h5" --strain 0.1 --dgamma -1e-4 -o "$s/bad.h5"
bad quasistatic "$s/pack.h5" --strain 0.1 --dgamma nan -o "$s/bad.h5"
bad quasistatic "$s/pack.h5" --strain 0.1 --dgamma inf -o "$s/bad.h5"
bad quasistatic "$s/pack.h5" --strain 0.1 --dgamma 0.02 -o "$s/bad.h5"
bad quasistatic "$s/pack.h5" --strain 0.1 -o "$s/bad.h5"
bad quasistatic "$s/pack.h5" --strain 0 --dgamma 1e-3 -o "$s/bad.h5"
bad quasistatic "$s/pack.h5" --strain -1 --dgamma 1e-3 -o "$s/bad.h5"
bad quasistatic "$s/pack.h5" --strain 0.1 --dgamma 1e-3 --force-tol 0 -o "$s/bad.h5"
bad quasistatic "$s/pack.h5" --strain 0.1 --dgamma 1e-3 --stress-tol -1 -o "$s/bad.h5"
bad quasistatic "$s/pack.h5" --strain 0.1 --dgamma 1e-3 -o "$s"
bad quasistatic "$s/Q.h5" --strain 0.1 --dgamma 1e-3 -o "$s/bad.h5"    # a Q run, not a packing
bad quasistatic "$s/missing.h5" --strain 0.1 --dgamma 1e-3 -o "$s/bad.h5"
printf 'not hdf5' >"$s/foreign.h5"; bad quasistatic "$s/foreign.h5" --strain 0.1 --dgamma 1e-3 -o "$s/bad.h5"
bad quasistatic --resume "$s/pack.h5" --strain 0.1
bad quasistatic --resume "$s/Q.h5" --dgamma 1e-3
# --force accepts a packing that is not procedure O's (here the Q run's state).
"$bp" quasistatic "$s/Q.h5" --force --strain 0.002 --dgamma 1e-3 -o "$s/F.h5" --json >/dev/null 2>"$s/F.err" \
  || { echo "FAIL: --force rc=$?"; tail -2 "$s/F.err"; fail=1; }
exit $fail
