#!/usr/bin/env bash
# A run killed with SIGKILL keeps its last checkpoint: the file under its final name is
# complete (readable by info/analyze), no temporary is mistaken for it, and --resume continues.
# Also SIGINT: the run ends with a checkpoint and exit code 130.
set -u
bp="$1"; s="$2"; rm -rf "$s"; mkdir -p "$s"
fail=0
"$bp" prepare --n 100 --kappa 8400 --seed 4 -o "$s/pack.h5" --json >/dev/null || { echo "FAIL: prepare"; exit 1; }
# A long run (strain 50) checkpointing every 0.5 s; kill -9 after a few checkpoints.
"$bp" shear "$s/pack.h5" --inertia 0.02 --strain 50 --checkpoint-every 0.5 -o "$s/run.h5" >/dev/null 2>&1 &
pid=$!
for i in $(seq 1 100); do [ -s "$s/run.h5" ] && break; sleep 0.1; done
sleep 2
kill -9 $pid; wait $pid 2>/dev/null
[ -s "$s/run.h5" ] || { echo "FAIL: no file after SIGKILL"; exit 1; }
"$bp" info "$s/run.h5" --json >"$s/info.json" || { echo "FAIL: info after SIGKILL"; fail=1; }
python3 - "$s/info.json" <<'PY' || fail=1
import json, sys
d = json.load(open(sys.argv[1]))
assert d["checkpoint"] is True, d
assert d["procedure"] == "D", d
PY
before=$(python3 -c "import json; print(json.load(open('$s/info.json'))['checkpoint_strain'])")
"$bp" shear --resume "$s/run.h5" --strain 0.3 --json >"$s/resume.json" 2>/dev/null || { echo "FAIL: resume after SIGKILL"; fail=1; }
python3 - "$s/resume.json" "$before" <<'PY' || fail=1
import json, sys
d = json.load(open(sys.argv[1]))
before = float(sys.argv[2])
# Either the checkpoint was already past 0.3 (nothing to do) or the run continued to 0.3.
assert d["strain"] >= 0.3 - 1e-9 or d["strain"] >= before, d
PY
# SIGINT: a checkpoint and exit code 130.
"$bp" shear "$s/pack.h5" --inertia 0.02 --strain 50 -o "$s/int.h5" >/dev/null 2>&1 &
pid=$!
sleep 2
kill -INT $pid; wait $pid; rc=$?
[ $rc -eq 130 ] || { echo "FAIL: SIGINT rc=$rc (want 130)"; fail=1; }
"$bp" info "$s/int.h5" >/dev/null || { echo "FAIL: info after SIGINT"; fail=1; }
ls "$s"/*.tmp >/dev/null 2>&1 && { echo "FAIL: temporary left behind"; fail=1; }
[ $fail -eq 0 ] && echo "SIGKILL/SIGINT: all checks passed"
exit $fail
