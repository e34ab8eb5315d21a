#!/usr/bin/env bash
# beadpack slider --mu-static/--mu-dynamic/--from-run/--static: the equivalent slider.
set -u
bp="$1"; s="$2"; rm -rf "$s"; mkdir -p "$s"
fail=0
"$bp" slider --mu-static 0.21 --mu-dynamic 0.15 --json >"$s/eq.json" || { echo "FAIL: rc"; fail=1; }
python3 - "$s/eq.json" <<'PY' || fail=1
import json, sys
d = json.load(open(sys.argv[1]))
e = d["equivalent"]
assert abs(e["round_trip_static"] - 1) < 0.02 and abs(e["round_trip_dynamic"] - 1) < 0.02, e
assert abs(e["rising_fraction"] - 0.15 / 0.21) < 1e-12 and abs(e["drop_height"] - 0.15) < 1e-12, e
PY
"$bp" prepare --n 60 --seed 2 -o "$s/pack.h5" --json >/dev/null
"$bp" shear "$s/pack.h5" --inertia 0.05 --strain 0.03 -o "$s/short.h5" --json >/dev/null
bad() { "$bp" "$@" >/dev/null 2>"$s/err"; rc=$?; [ $rc -eq 2 ] && [ "$(wc -l <"$s/err")" -eq 1 ] || { echo "FAIL: '$*' rc=$rc"; cat "$s/err"; fail=1; }; }
bad slider --mu-static 0.1 --mu-dynamic 0.2
bad slider --mu-static -0.1 --mu-dynamic 0.05
bad slider --mu-static 0.2
bad slider --mu-dynamic 0.1 --static "$s/pack.h5"
bad slider --from-run "$s/pack.h5" --mu-static 0.2
bad slider --from-run "$s/short.h5" --mu-static 0.3
bad slider --mu-static 0.2 --mu-dynamic 0.1 --profile sine
bad slider --mu-static 0.2 --mu-dynamic 0.1 --height 0.3
[ $fail -eq 0 ] && echo "equivalent slider CLI: all checks passed"
exit $fail
