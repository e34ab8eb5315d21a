#!/usr/bin/env bash
# beadpack static (procedure S) on a small packing: JSON keys, the per-increment record in
# `analyze`, consistency between the two; bad input → one line on stderr, exit 2.
set -u
bp="$1"; s="$2"; rm -rf "$s"; mkdir -p "$s"
fail=0
"$bp" prepare --n 80 --kappa 8400 --seed 2 -o "$s/pack.h5" --json >/dev/null 2>"$s/prep.err" || { echo "FAIL: prepare rc=$?"; cat "$s/prep.err"; exit 1; }
"$bp" static "$s/pack.h5" --dtau 0.04 --max-steps-per-increment 400000 -o "$s/S.h5" --json >"$s/S.json" 2>"$s/S.err" \
  || { echo "FAIL: static rc=$?"; tail -3 "$s/S.err"; fail=1; }
"$bp" analyze "$s/S.h5" --json >"$s/A.json" 2>"$s/A.err" || { echo "FAIL: analyze rc=$?"; cat "$s/A.err"; fail=1; }
python3 - "$s/S.json" "$s/A.json" <<'PY' || fail=1
import json, sys
S = json.load(open(sys.argv[1])); A = json.load(open(sys.argv[2]))
for k in ["mu_stat", "increments", "phi_curve", "z_final", "p_n_final", "F12_final", "tau_max", "complete"]:
    assert k in S, "static --json lacks " + k
assert S["complete"] and S["increments"] >= 2, S
assert abs(S["mu_stat"] - S["tau_max"]) < 1e-12                      # P = 1
taus = [t for t, _ in S["phi_curve"]]
assert taus[0] == 0 and all(abs(b - a - 0.04) < 1e-9 for a, b in zip(taus, taus[1:])), taus
assert abs(taus[-1] - S["tau_max"]) < 1e-12
inc = A["increments"]
assert len(inc) == S["increments"], (len(inc), S["increments"])
for (t, phi), r in zip(S["phi_curve"], inc):
    assert abs(r["tau"] - t) < 1e-12 and abs(r["phi"] - phi) < 1e-12, (t, phi, r)
assert abs(sum(S["p_n_final"]) - 1) < 1e-9
assert isinstance(A["p123_zero_at_every_increment"], bool)
lo, hi = A["phi_increment_range"]
assert lo <= min(p for _, p in S["phi_curve"]) + 1e-15 and hi >= max(p for _, p in S["phi_curve"]) - 1e-15
PY
bad() { "$bp" "$@" >"$s/bad.out" 2>"$s/bad.err"; rc=$?
  if [ $rc -ne 2 ] || [ "$(wc -l <"$s/bad.err")" -ne 1 ]; then echo "FAIL: '$*' rc=$rc"; cat "$s/bad.err"; fail=1; fi
  [ -e "$s/bad.h5" ] && { echo "FAIL: '$*' left an output file"; fail=1; rm -f "$s/bad.h5"; }; }
bad static "$s/pack.h5" --dtau 0 -o "$s/bad.h5"
bad static "$s/pack.h5" --dtau -0.01 -o "$s/bad.h5"
bad static "$s/pack.h5" --dtau nan -o "$s/bad.h5"
bad static "$s/pack.h5" --max-steps-per-increment 0 -o "$s/bad.h5"
bad static "$s/S.h5" -o "$s/bad.h5"                 # an S run, not an equilibrated packing
bad static "$s/missing.h5" -o "$s/bad.h5"
printf 'not hdf5' >"$s/foreign.h5"; bad static "$s/foreign.h5" -o "$s/bad.h5"
exit $fail
