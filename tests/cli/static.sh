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
for k in ["mu_stat", "mu_first_flow", "crystallised", "mu_stat_crystal", "increment_log", "increments", "phi_curve",
          "z_final", "p_n_final", "F12_final", "tau_max", "complete"]:
    assert k in S, "static --json lacks " + k
assert S["complete"] and S["increments"] >= 2, S
log = S["increment_log"]
assert len(log) == S["increments"] + 1 and not log[-1]["equilibrated"] and all(r["equilibrated"] for r in log[:-1])
assert log[-1]["steps"] == 400000 and S["max_strain_per_increment"] is None   # the paper's rule: budget only
if S["crystallised"]:                                                # P = 1
    first = next(r["tau"] for r in log if r["crystallised"])
    assert abs(S["mu_stat"] - (first - 0.04)) < 1e-12 and abs(S["mu_stat_crystal"] - S["tau_max"]) < 1e-12, S
else:
    assert abs(S["mu_stat"] - S["tau_max"]) < 1e-12 and S["mu_stat_crystal"] is None
assert S["mu_first_flow"] <= S["mu_stat"] + 1e-12 or S["crystallised"]
for r in log:
    assert r["flowed"] == (abs(r["strain"]) > 0.5) and r["rejammed"] == (r["flowed"] and r["equilibrated"])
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
# Interrupted (SIGINT) inside an increment, then --resume: the same run as without the stop.
"$bp" static "$s/pack.h5" --dtau 0.1 --max-steps-per-increment 300000 -o "$s/U.h5" --json >"$s/U.json" 2>/dev/null || { echo "FAIL: static U"; fail=1; }
"$bp" static "$s/pack.h5" --dtau 0.1 --max-steps-per-increment 300000 --checkpoint-every 0.2 -o "$s/R.h5" --json >"$s/R1.json" 2>/dev/null &
pid=$!; sleep 1.5; kill -INT $pid; wait $pid; rc=$?
if [ $rc -ne 130 ]; then echo "FAIL: interrupted static rc=$rc (expected 130: did it finish within 1.5 s?)"; fail=1; fi
"$bp" static --resume "$s/R.h5" --json >"$s/R2.json" 2>"$s/R2.err" || { echo "FAIL: static --resume"; cat "$s/R2.err"; fail=1; }
python3 - "$s/U.json" "$s/R2.json" <<'PY' || fail=1
import json, sys
U = json.load(open(sys.argv[1])); R = json.load(open(sys.argv[2]))
assert R["complete"] and not R["interrupted"], R
for k in ["mu_stat", "tau_max", "mu_first_flow", "z_final", "F12_final", "strain_final", "phi_curve"]:
    assert U[k] == R[k], (k, U[k], R[k])                                   # bit-identical
assert [r["steps"] for r in U["increment_log"]] == [r["steps"] for r in R["increment_log"]]
PY
# Opt-in --stop-at-crystal: with a threshold every packing passes (random packings hold ≈ 12 %
# hcp-like beads), the run ends at τ = 0 as a crystal: mu_stat 0, the crystal's τ_max unmeasured.
"$bp" static "$s/pack.h5" --dtau 0.04 --crystal-threshold 0.001 --stop-at-crystal -o "$s/C.h5" --json >"$s/C.json" 2>/dev/null \
  || { echo "FAIL: static --stop-at-crystal"; fail=1; }
"$bp" analyze "$s/C.h5" --json >"$s/CA.json" 2>/dev/null || { echo "FAIL: analyze C.h5"; fail=1; }
python3 - "$s/C.json" "$s/CA.json" <<'PY' || fail=1
import json, sys
C = json.load(open(sys.argv[1])); A = json.load(open(sys.argv[2]))
assert C["complete"] and C["stop_at_crystal"] and C["stopped_at_crystal"], C
assert C["increments"] == 1 and len(C["increment_log"]) == 1 and C["increment_log"][0]["crystallised"], C["increment_log"]
assert C["mu_stat"] == 0 and C["mu_stat_crystal"] is None and C["crystallised"], C
assert A["stopped_at_crystal"] and A["mu_stat_crystal"] is None and A["mu_stat"] == 0, A
PY
# compare leaves crystallised S increments out unless --with-crystal: C.h5 holds only one.
"$bp" compare "$s/C.h5" "$s/S.h5" --json >/dev/null 2>"$s/cmp.err"; rc=$?
[ $rc -eq 2 ] && grep -q "with-crystal" "$s/cmp.err" || { echo "FAIL: compare of an all-crystal S run rc=$rc"; cat "$s/cmp.err"; fail=1; }
"$bp" compare "$s/C.h5" "$s/S.h5" --with-crystal --json >"$s/cmp.json" 2>"$s/cmp.err" || { echo "FAIL: compare --with-crystal"; cat "$s/cmp.err"; fail=1; }
python3 - "$s/cmp.json" "$s/S.json" <<'PY' || fail=1
import json, sys
K = json.load(open(sys.argv[1])); S = json.load(open(sys.argv[2]))
assert K["a"]["snapshots"] == 1 and K["a"]["crystal_skipped"] == 0, K
assert K["b"]["snapshots"] == S["increments"] and K["b"]["crystal_skipped"] == 0, K      # --with-crystal: all
assert 0 <= K["statistic"] <= 1 and 0 <= K["p_value"] <= 1, K
PY
"$bp" compare "$s/S.h5" "$s/S.h5" --json >"$s/cmp2.json" 2>"$s/cmp.err" || { echo "FAIL: compare S S"; cat "$s/cmp.err"; fail=1; }
python3 - "$s/cmp2.json" "$s/S.json" <<'PY' || fail=1
import json, sys
K = json.load(open(sys.argv[1])); S = json.load(open(sys.argv[2]))
ncr = sum(1 for r in S["increment_log"] if r["equilibrated"] and r["crystallised"])
assert K["a"]["crystal_skipped"] == ncr and K["a"]["snapshots"] == S["increments"] - ncr, (K, ncr)
assert K["statistic"] == 0, K                                              # a run against itself
PY
"$bp" static --resume "$s/C.h5" >/dev/null 2>"$s/bad.err"; rc=$?
[ $rc -eq 2 ] && grep -q "finished" "$s/bad.err" || { echo "FAIL: resuming a run stopped at its crystal rc=$rc"; fail=1; }
bad() { "$bp" "$@" >"$s/bad.out" 2>"$s/bad.err"; rc=$?
  if [ $rc -ne 2 ] || [ "$(wc -l <"$s/bad.err")" -ne 1 ]; then echo "FAIL: '$*' rc=$rc"; cat "$s/bad.err"; fail=1; fi
  [ -e "$s/bad.h5" ] && { echo "FAIL: '$*' left an output file"; fail=1; rm -f "$s/bad.h5"; }; }
bad static "$s/pack.h5" --dtau 0 -o "$s/bad.h5"
bad static "$s/pack.h5" --dtau -0.01 -o "$s/bad.h5"
bad static "$s/pack.h5" --dtau nan -o "$s/bad.h5"
bad static "$s/pack.h5" --max-steps-per-increment 0 -o "$s/bad.h5"
bad static "$s/pack.h5" --max-steps-per-increment 1.5 -o "$s/bad.h5"
bad static "$s/pack.h5" --max-steps-per-increment -3 -o "$s/bad.h5"
bad static "$s/pack.h5" --dtau 1 -o "$s/bad.h5"
bad static "$s/pack.h5" --dtau inf -o "$s/bad.h5"
bad static "$s/pack.h5" --crystal-threshold 0 -o "$s/bad.h5"
bad static "$s/pack.h5" --crystal-threshold 1 -o "$s/bad.h5"
bad static "$s/pack.h5" --crystal-threshold nan -o "$s/bad.h5"
bad static "$s/pack.h5" --max-strain-per-increment 0 -o "$s/bad.h5"
bad static --resume "$s/S.h5"                       # finished: nothing to resume
bad static --resume "$s/pack.h5"                    # not an S run
bad static --resume "$s/R.h5" --dtau 0.01           # settings are the run's own
bad static "$s/pack.h5" -o "$s/bad.h5" --resume "$s/R.h5"
bad static "$s/S.h5" -o "$s/bad.h5"                 # an S run, not an equilibrated packing
bad static "$s/missing.h5" -o "$s/bad.h5"
printf 'not hdf5' >"$s/foreign.h5"; bad static "$s/foreign.h5" -o "$s/bad.h5"
exit $fail
