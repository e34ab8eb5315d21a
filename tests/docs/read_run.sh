#!/usr/bin/env bash
# docs/examples/read_run.py (quoted in docs/interop.md) runs on a fresh sheared run: its summary
# agrees with `beadpack info --json`, mu and Phi agree with the stress and the cell, and the plot is
# written. Registered only when python3 has h5py, numpy and matplotlib (tests/CMakeLists.txt).
set -u
bp="$1"; py="$2"; example="$3"; scratch="$4"; rm -rf "$scratch"; mkdir -p "$scratch"; cd "$scratch" || exit 1
"$bp" prepare --n 64 --kappa 1000 --max-steps 200000 -o pack.h5 >/dev/null 2>&1
[ -f pack.h5 ] || { echo "FAIL: prepare"; exit 1; }
"$bp" shear pack.h5 --inertia 0.05 --strain 0.1 --snapshot-every-strain 0.05 -o run.h5 >/dev/null 2>&1 \
  || { echo "FAIL: shear"; exit 1; }
# The listing in docs/interop.md is the example file itself.
python3 - "$example" "$(dirname "$example")/../interop.md" <<'PY' || exit 1
import sys
code, doc = open(sys.argv[1]).read(), open(sys.argv[2]).read()
begin = doc.index("<!-- read_run.py: begin")
block = doc[doc.index("```python\n", begin) + 10:doc.index("```\n<!-- read_run.py: end -->")]
assert block == code, "docs/interop.md's listing differs from docs/examples/read_run.py"
PY
"$bp" info run.h5 --json >info.json || { echo "FAIL: info"; exit 1; }
"$py" "$example" run.h5 plot.png >summary.json || { echo "FAIL: $example"; exit 1; }
python3 - <<'PY' || exit 1
import json, os
s, i = json.load(open("summary.json")), json.load(open("info.json"))
for k in ("n", "snapshots", "series_rows", "series_strain_range", "snapshot_strain_range"):
    assert s[k] == i[k], (k, s[k], i[k])
assert s["n"] == 64 and s["snapshots"] >= 2 and s["series_rows"] > 10, s
assert abs(s["mu_mean"] - s["mu_from_stress"]) < 1e-12, s
# Phi of the series at the last row vs the last snapshot's cell: both of the final state.
assert 0.5 < s["phi_from_cell"] < 0.7 and abs(s["phi_mean"] - s["phi_from_cell"]) < 0.02, s
L1, L2, L3 = s["cell"][0][0], s["cell"][1][1], s["cell"][2][2]
assert abs(s["cell"][1][0]) <= 0.6 * L1, s["cell"]
assert os.path.getsize("plot.png") > 10000 and open("plot.png", "rb").read(8) == b"\x89PNG\r\n\x1a\n"
PY
echo "docs read_run: all checks passed"
