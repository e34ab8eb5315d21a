#!/usr/bin/env bash
# beadpack profile (and the localization series of shear/analyze): JSON/CSV keys and
# normalisation, windows, tall cells, one-line exit-2 errors.
set -u
. "$(dirname "$0")/common.sh" "$@"
cd "$scratch" || exit 1
small_run 120 0.2 0.01

"$bp" profile run.h5 --at-strain 0.1 --window 0.05 --json >p.json || { echo "FAIL: profile --json"; fail=1; }
"$bp" profile run.h5 --at-strain 0.1 --json --slice-width 0.5 >p2.json || { echo "FAIL: profile --slice-width"; fail=1; }
"$bp" profile run.h5 --csv >p.csv || { echo "FAIL: profile --csv"; fail=1; }
"$bp" analyze run.h5 --json >a.json || { echo "FAIL: analyze"; fail=1; }
python3 - <<'PY' || fail=1
import json, math
p = json.load(open("p.json")); p2 = json.load(open("p2.json")); a = json.load(open("a.json"))
for k in ("x2", "v1", "rate", "strain", "window", "localization"):
    assert k in p, k
n = len(p["x2"])
assert n == p["slices"] and len(p["v1"]) == n and len(p["rate"]) == n, p
assert all(0 < x < 1 for x in p["x2"]), p["x2"]
assert abs(sum(p["rate"]) / n - 1) < 1e-9, sum(p["rate"]) / n   # rates average to 1 exactly
assert abs(p["strain"] - 0.1) < 0.006 and abs(p["window"] - 0.05) < 0.006, (p["strain"], p["window"])
assert p["snapshots_averaged"] == 6, p["snapshots_averaged"]
assert len(p2["x2"]) == round(p2["L2"] / 0.5), (len(p2["x2"]), p2["L2"])
assert 0 <= p["localization"]["index"] <= 1
for k in ("localization", "localization_err"):
    assert k in a and math.isfinite(a[k]), (k, a.get(k))
assert 0 < a["localization"] < 1 and a["localization_err"] >= 0, a["localization"]
PY
[ "$(head -1 p.csv)" = "x2_over_L2,v1_over_rate_L2,rate_over_shear_rate" ] || { echo "FAIL: csv header"; fail=1; }
[ "$(wc -l <p.csv)" -ge 4 ] || { echo "FAIL: csv rows"; fail=1; }

check_bad profile run.h5 --slice-width 0
check_bad profile run.h5 --slice-width -1
check_bad profile run.h5 --slice-width 1000
check_bad profile run.h5 --slice-width nan
check_bad profile run.h5 --window -0.1
check_bad profile run.h5 --window 5
check_bad profile run.h5 --at-strain 3
check_bad profile run.h5 --at-strain -1
check_bad profile run.h5 --at-strain 0.19 --window 0.1
check_bad profile run.h5 --snapshot 999
check_bad profile run.h5 --json --csv
check_bad profile pack.h5 --json
check_bad profile missing.h5

# A tall cell: prepare --aspect 1,3,1, sheared; profile and analyze work on it.
check_bad prepare --n 50 --aspect 1,0,1 -o bad.h5
check_bad prepare --n 50 --aspect 1,3 -o bad.h5
check_bad prepare --n 50 --aspect 1,nan,1 -o bad.h5
check_bad prepare --n 50 --aspect 1,-3,1 -o bad.h5
check_bad prepare --n 50 --aspect a,b,c -o bad.h5
ls bad.h5 >/dev/null 2>&1 && { echo "FAIL: partial output"; fail=1; }
"$bp" prepare --n 150 --kappa 1000 --aspect 1,3,1 --max-steps 600000 -o tall.h5 --json >tall-pack.json 2>/dev/null \
  || { echo "FAIL: tall prepare"; fail=1; }
"$bp" shear tall.h5 --inertia 0.05 --strain 0.1 --snapshot-every-strain 0.02 -o tall-run.h5 >/dev/null 2>&1 \
  || { echo "FAIL: tall shear"; fail=1; }
"$bp" profile tall-run.h5 --json >tall.json || { echo "FAIL: tall profile"; fail=1; }
python3 - <<'PY' || fail=1
import json
p = json.load(open("tall-pack.json")); t = json.load(open("tall.json"))
L = p["L"]
assert L[1] > 2.2 * L[0] and L[1] > 2.2 * L[2], L      # tall along x2
assert len(t["x2"]) == round(t["L2"]), (len(t["x2"]), t["L2"])
PY
[ $fail -eq 0 ] && echo "profile CLI: all checks passed"
exit $fail
