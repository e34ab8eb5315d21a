#!/usr/bin/env bash
# beadpack sweep / report: bad input (one line, exit 2, nothing overwritten), a tiny sweep
# (N = 80, two I values, small strain), skip of finished points on a rerun, resume of an
# interrupted point, and the report with its figures; --quasistatic: the procedure-Q run of the
# packing (the I = 0 point) in the report, its JSON and fits, skipped when done, resumed when
# extended.
set -u
. "$(dirname "$0")/common.sh" "$@"
D="$scratch/sw"
base=(--n 80 --kappa 8400 --threads 1)
common=("${base[@]}" --strain 0.6)
check_bad_msg "empty list" sweep --inertia "" "${common[@]}" -o "$D"
check_bad_msg "empty entry" sweep --inertia "0.1,,0.05" "${common[@]}" -o "$D"
check_bad_msg "not a number" sweep --inertia "0.1,abc" "${common[@]}" -o "$D"
check_bad_msg "must be > 0" sweep --inertia "0.1,0" "${common[@]}" -o "$D"
check_bad_msg "must be > 0" sweep --inertia "-0.1" "${common[@]}" -o "$D"
check_bad_msg "duplicate" sweep --inertia "0.1,0.10" "${common[@]}" -o "$D"
check_bad_msg "duplicate" sweep --inertia 0.1 --seeds 1,1 "${common[@]}" -o "$D"
check_bad_msg "not a number" sweep --inertia 0.1 --sizes 80,x --kappa 8400 -o "$D"
check_bad_msg "neither 'auto' nor a number" sweep --inertia 0.1 --n 80 --strain fast -o "$D"
check_bad_msg "does not exist" sweep --inertia 0.1 "${common[@]}" -o "$scratch/no/such/dir"
check_bad_msg "no sweep" report "$scratch"
# --quasistatic's options: refused before any work (no folder made).
check_bad_msg "--q-dgamma must be in (0, 0.01]" sweep --inertia 0.1 "${common[@]}" --quasistatic --q-dgamma 0 -o "$D"
check_bad_msg "--q-dgamma must be in (0, 0.01]" sweep --inertia 0.1 "${common[@]}" --quasistatic --q-dgamma 0.02 -o "$D"
check_bad sweep --inertia 0.1 "${common[@]}" --quasistatic --q-dgamma nan -o "$D"
check_bad sweep --inertia 0.1 "${common[@]}" --quasistatic --q-strain -1 -o "$D"
check_bad sweep --inertia 0.1 "${common[@]}" --quasistatic --q-strain 1e5 -o "$D"
check_bad_msg "fewer than 40 steps" sweep --inertia 0.1 "${common[@]}" --quasistatic --q-strain 0.01 -o "$D"
check_bad_msg "belongs to --quasistatic" sweep --inertia 0.1 "${common[@]}" --q-strain 0.1 -o "$D"
[ -e "$D" ] && { echo "FAIL: bad input created $D"; fail=1; }

# A tiny sweep: two points.
"$bp" sweep --inertia 0.2,0.1 "${common[@]}" -o "$D" >"$scratch/out1" 2>"$scratch/err1"; rc=$?
[ $rc -eq 0 ] || { echo "FAIL: sweep rc=$rc"; cat "$scratch/err1"; fail=1; }
grep -q "estimated" "$scratch/err1" || { echo "FAIL: no time estimate"; fail=1; }
for f in sweep.json report.md fig6-mu-vs-I.png fig8-phi-vs-I.png fig13-z-vs-I.png fig16-fabric-vs-I.png \
         runs/N80-s1-I0.2.h5 runs/N80-s1-I0.1.h5 packings/N80-s1.h5; do
  if [ "$f" != "${f%.png}" ] && ! "$bp" --help | grep -q "render"; then continue; fi  # no renderer: no PNGs
  [ -s "$D/$f" ] || { echo "FAIL: missing $D/$f"; fail=1; }
done
grep -q "| 80 | 0.1 |" "$D/report.md" || { echo "FAIL: report lacks the I = 0.1 row"; fail=1; }
grep -q "Eq. 12" "$D/report.md" || { echo "FAIL: report lacks the fit section"; fail=1; }

# Rerun: everything is done, nothing is recomputed or overwritten.
before=$(stat -c %Y "$D/runs/N80-s1-I0.1.h5")
"$bp" sweep --inertia 0.2,0.1 "${common[@]}" -o "$D" >/dev/null 2>"$scratch/err2" || { echo "FAIL: rerun"; fail=1; }
grep -q "2 done" "$scratch/err2" || { echo "FAIL: rerun did not skip the finished points"; cat "$scratch/err2"; fail=1; }
[ "$(stat -c %Y "$D/runs/N80-s1-I0.1.h5")" = "$before" ] || { echo "FAIL: a finished run was rewritten"; fail=1; }

# Another sweep's folder: different kappa → exit 2, nothing touched.
check_bad_msg "holds a sweep with kappa = 8400" sweep --inertia 0.2 --n 80 --kappa 39000 --strain 0.6 -o "$D"
[ "$(stat -c %Y "$D/runs/N80-s1-I0.1.h5")" = "$before" ] || { echo "FAIL: foreign sweep touched a run"; fail=1; }

# Extend one point: interrupt it (SIGINT) mid-way, then resume from its checkpoint.
"$bp" sweep --inertia 0.02 "${base[@]}" --strain 3 --checkpoint-every 1 -o "$D" >/dev/null 2>"$scratch/err3" &
pid=$!
for i in $(seq 1 100); do [ -e "$D/runs/N80-s1-I0.02.h5" ] && break; sleep 0.1; done
sleep 0.5; kill -INT $pid; wait $pid; rc=$?
if [ $rc -eq 130 ]; then
  grep -q "interrupted" "$scratch/err3" || { echo "FAIL: no interruption message"; fail=1; }
  "$bp" sweep --inertia 0.02 "${base[@]}" --strain 3 -o "$D" >/dev/null 2>"$scratch/err4" || { echo "FAIL: resume"; cat "$scratch/err4"; fail=1; }
  grep -q "1 to resume" "$scratch/err4" || { echo "FAIL: interrupted point not resumed"; cat "$scratch/err4"; fail=1; }
elif [ $rc -ne 0 ]; then
  echo "FAIL: interrupted sweep rc=$rc"; cat "$scratch/err3"; fail=1
fi
grep -q "| 80 | 0.02 |" "$D/report.md" || { echo "FAIL: report lacks the extended point"; fail=1; }
# Rebuild the report from the finished runs.
rm -f "$D/report.md"
"$bp" report "$D" >/dev/null 2>"$scratch/err5" || { echo "FAIL: report rc"; cat "$scratch/err5"; fail=1; }
[ -s "$D/report.md" ] || { echo "FAIL: report did not rebuild report.md"; fail=1; }
grep -q "3 lowest I" "$D/report.md" || { echo "FAIL: fit selection not explained"; fail=1; }
# --json: the same results on stdout (and in DIR/report.json), consistent with the report.
"$bp" report "$D" --json >"$scratch/rep.json" 2>"$scratch/err6" || { echo "FAIL: report --json rc"; cat "$scratch/err6"; fail=1; }
python3 - "$scratch/rep.json" "$D/report.json" <<'PY' || fail=1
import json, sys
d = json.load(open(sys.argv[1])); f = json.load(open(sys.argv[2]))
assert d == f, "stdout and report.json differ"
pts = d["points"]
assert {round(p["inertia"], 6) for p in pts} >= {0.1, 0.02}, pts
import math
for p in pts:  # tiny, short test runs: check the record, not the physics
    assert p["n"] == 80 and p["mu_err"] > 0 and p["phi_err"] > 0, p
    assert all(math.isfinite(p[k]) for k in ("mu", "phi", "z", "F12", "strain")), p
assert "80" in d["fits"] and "range" in d["fits"]["80"], d["fits"]
PY

# --quasistatic (docs/validation.md, "Procedure Q"): a tiny sweep of N = 100 (N = 80 above packs as a crystal) with the
# procedure-Q run of its packing, the I = 0 point.
Q="$scratch/swq"
qargs=(--inertia 0.2,0.1,0.05 --n 100 --kappa 8400 --threads 1 --strain 0.6 --quasistatic --q-dgamma 1e-3)
"$bp" sweep "${qargs[@]}" --q-strain 0.04 --dry-run -o "$Q" >/dev/null 2>"$scratch/errq0" || { echo "FAIL: Q dry run"; fail=1; }
grep -q "N100-s1-Q .*40 steps of dgamma 0.001, ~.* FIRE iterations" "$scratch/errq0" || { echo "FAIL: dry run lacks the Q run"; cat "$scratch/errq0"; fail=1; }
[ -e "$Q" ] && { echo "FAIL: the dry run created $Q"; fail=1; }
"$bp" sweep "${qargs[@]}" --q-strain 0.04 --json -o "$Q" >"$scratch/q.json" 2>"$scratch/errq1"; rc=$?
[ $rc -eq 0 ] || { echo "FAIL: sweep --quasistatic rc=$rc"; cat "$scratch/errq1"; fail=1; }
[ -s "$Q/quasistatic/N100-s1.h5" ] || { echo "FAIL: no Q run file"; fail=1; }
grep -q "| 100 | 0 (Q) |" "$Q/report.md" || { echo "FAIL: report lacks the Q row"; fail=1; }
grep -q "## Procedure Q" "$Q/report.md" || { echo "FAIL: report lacks the Q section"; fail=1; }
grep -q "with the Q point (I = 0)" "$Q/report.md" || { echo "FAIL: report lacks the fits with Q"; fail=1; }
# The Q point is analyze's view of the run, averaged from min(0.2, 0.4 γ) = 0.016 (the first row
# there, as the report says).
from=$(python3 -c 'import json,sys; print(repr([p for p in json.load(open(sys.argv[1]))["points"] if p["procedure"] == "Q"][0]["steady_from"]))' "$Q/report.json")
awk -v f="$from" 'BEGIN { exit !(f >= 0.016 - 1e-9 && f < 0.0175) }' || { echo "FAIL: Q window starts at $from"; fail=1; }
"$bp" analyze "$Q/quasistatic/N100-s1.h5" --from-strain "$from" --json >"$scratch/qa.json" 2>/dev/null || { echo "FAIL: analyze Q"; fail=1; }
python3 - "$scratch/q.json" "$Q/report.json" "$scratch/qa.json" <<'PY' || fail=1
import json, math, sys
d = json.load(open(sys.argv[1])); f = json.load(open(sys.argv[2])); a = json.load(open(sys.argv[3]))
assert d == f, "stdout and report.json differ"
q = [p for p in d["points"] if p["procedure"] == "Q"]
assert len(q) == 1 and q[0]["inertia"] == 0 and q[0]["n"] == 100, q
q = q[0]
assert abs(q["mu"] - a["mu"]) < 1e-12 and abs(q["phi"] - a["phi"]) < 1e-12, (q, a["mu"], a["phi"])
assert q["quasistatic"]["stress_drops"] == a["stress_drops"]["count"], (q, a["stress_drops"])
assert q["quasistatic"]["dgamma"] == 1e-3 and q["quasistatic"]["steps"] == 40, q
assert len([p for p in d["points"] if p["procedure"] == "D"]) == 3
w = d["fits"]["100"]["with_q"]
assert w["ok"] and w["inertia_min"] == 0 and w["mu_dof"] == 1, w  # Q + the 3 D points
assert all(math.isfinite(w[k]) for k in ("mu0", "mu0_err", "phi0", "phi0_err")), w
assert d["fits"]["100"]["mu_dof"] == 0 and d["fits"]["100"]["mu0"] != w["mu0"], d["fits"]
PY
# Rerun: the finished Q run is skipped, not rewritten.
qbefore=$(stat -c %Y "$Q/quasistatic/N100-s1.h5")
"$bp" sweep "${qargs[@]}" --q-strain 0.04 -o "$Q" >/dev/null 2>"$scratch/errq2" || { echo "FAIL: Q rerun"; fail=1; }
grep -q "procedure Q (I = 0): 1 run(s) (1 done" "$scratch/errq2" || { echo "FAIL: finished Q run not skipped"; cat "$scratch/errq2"; fail=1; }
[ "$(stat -c %Y "$Q/quasistatic/N100-s1.h5")" = "$qbefore" ] || { echo "FAIL: a finished Q run was rewritten"; fail=1; }
# Another Δγ for the same packing: refused, nothing touched.
qargs5=(--inertia 0.2,0.1,0.05 --n 100 --kappa 8400 --threads 1 --strain 0.6 --quasistatic --q-dgamma 5e-4 --q-strain 0.04)
check_bad_msg "has --q-dgamma 0.001" sweep "${qargs5[@]}" -o "$Q"
[ "$(stat -c %Y "$Q/quasistatic/N100-s1.h5")" = "$qbefore" ] || { echo "FAIL: a refused sweep touched the Q run"; fail=1; }
# A longer --q-strain resumes the Q run from its checkpoint (10 more steps).
"$bp" sweep "${qargs[@]}" --q-strain 0.05 -o "$Q" >/dev/null 2>"$scratch/errq3" || { echo "FAIL: Q extension"; cat "$scratch/errq3"; fail=1; }
grep -q "N100-s1-Q .*(resume)  10 steps" "$scratch/errq3" && grep -q "procedure Q on N100-s1: .*resumed" "$scratch/errq3" \
  || { echo "FAIL: extended Q run not resumed"; cat "$scratch/errq3"; fail=1; }
python3 - "$Q/report.json" <<'PY' || fail=1
import json, sys
q = [p for p in json.load(open(sys.argv[1]))["points"] if p["procedure"] == "Q"][0]
assert abs(q["strain"] - 0.05) < 1e-9 and q["quasistatic"]["steps"] == 50, q
PY
exit $fail
