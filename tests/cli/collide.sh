#!/usr/bin/env bash
# beadpack collide: JSON keys, help, and one-line exit-2 errors on bad input.
set -u
. "$(dirname "$0")/common.sh" "$@"
check_bad collide --zeta -1
check_bad collide --kappa 0
check_bad collide --velocity nan
check_bad collide --velocity 1e400
check_bad collide --velocity abc
check_bad collide --damping linear
check_bad collide --no-such-flag
check_bad no-such-command
"$bp" --help >/dev/null || { echo "FAIL: --help"; fail=1; }
"$bp" collide --help | grep -q -- "--zeta" || { echo "FAIL: collide --help"; fail=1; }
"$bp" collide --json >"$scratch/c.json" || { echo "FAIL: collide --json rc"; fail=1; }
python3 - "$scratch/c.json" <<'PY' || fail=1
import json, sys
d = json.load(open(sys.argv[1]))
for k in ("restitution", "contact_time", "max_deflection"):
    assert k in d, k
assert abs(d["restitution"] - 3.3e-3) < 5e-5, d["restitution"]
assert d["max_deflection"] > 0 and d["contact_time"] > 0
PY
[ $fail -eq 0 ] && echo "collide CLI: all checks passed"
exit $fail
