#!/usr/bin/env bash
# beadpack bench: JSON keys and consistency on a small given packing; bad input → exit 2.
set -u
bp="$1"; s="$2"; rm -rf "$s"; mkdir -p "$s"
fail=0
"$bp" prepare --n 200 --kappa 8400 --seed 3 -o "$s/pack.h5" --json >/dev/null 2>&1
rc=$?; [ $rc -eq 0 ] || [ $rc -eq 3 ] || { echo "FAIL: prepare rc=$rc"; exit 1; }
"$bp" bench --packing "$s/pack.h5" --steps 300 --repeat 2 --threads 2 --json >"$s/b.json" 2>"$s/b.err" || { echo "FAIL: bench rc=$?"; cat "$s/b.err"; fail=1; }
python3 - "$s/b.json" <<'PY' || fail=1
import json, sys
d = json.load(open(sys.argv[1]))
for k in ["particle_steps_per_s", "steps_per_s", "n", "threads", "dt", "phase_seconds", "pairs_per_bead", "bytes_per_bead", "repeat"]:
    assert k in d, "missing key " + k
assert d["n"] == 200 and d["threads"] == 2 and d["steps"] == 300 and d["repeat"] == 2, d
assert abs(d["particle_steps_per_s"] - d["steps_per_s"] * d["n"]) < 1e-6 * d["particle_steps_per_s"]
assert abs(d["steps"] / d["steps_per_s"] - d["wall_seconds"]) < 1e-9 * d["wall_seconds"] + 1e-12
ph = d["phase_seconds"]
assert set(ph) == {"forces", "integrate", "neighbor"} and all(v >= 0 for v in ph.values())
assert sum(ph.values()) <= d["wall_seconds"] * 1.05, (ph, d["wall_seconds"])
# a packing at z ≈ 6 has several list pairs per bead; the engine holds well under 1 KB per bead
assert 2.0 < d["pairs_per_bead"] < 20.0, d["pairs_per_bead"]
assert 100.0 < d["bytes_per_bead"] < 1024.0, d["bytes_per_bead"]
PY
bad() { "$bp" "$@" >"$s/bad.out" 2>"$s/bad.err"; rc=$?
  if [ $rc -ne 2 ] || [ "$(wc -l <"$s/bad.err")" -ne 1 ]; then echo "FAIL: '$*' rc=$rc"; cat "$s/bad.err"; fail=1; fi; }
bad bench --steps 0 --packing "$s/pack.h5"
bad bench --threads 0 --packing "$s/pack.h5"
bad bench --repeat 0 --packing "$s/pack.h5"
bad bench --dt nan --packing "$s/pack.h5"
bad bench --packing "$s/missing.h5"
bad bench --bogus
bad bench --experiment npt --packing "$s/pack.h5"
bad bench --simd avx1024 --packing "$s/pack.h5"
"$bp" bench --packing "$s/pack.h5" --steps 100 --experiment nve --json >"$s/nve.json" 2>/dev/null || { echo "FAIL: bench --experiment nve"; fail=1; }
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert d['experiment']=='nve' and d['steps']==100, d" "$s/nve.json" || fail=1
# the kernel path: "auto" reports the path it resolved to; every path this CPU runs is accepted
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert d['simd'] in d['simd_available'] and d['simd'] != 'auto' and d['simd_available'][-1] == 'scalar', d" "$s/b.json" || fail=1
for p in $(python3 -c "import json,sys; print(' '.join(json.load(open(sys.argv[1]))['simd_available']))" "$s/b.json"); do
  "$bp" bench --packing "$s/pack.h5" --steps 50 --simd "$p" --json >"$s/simd.json" 2>/dev/null || { echo "FAIL: bench --simd $p"; fail=1; }
  python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert d['simd']==sys.argv[2] and d['contacts'] > 0, d" "$s/simd.json" "$p" || fail=1
done
exit $fail
