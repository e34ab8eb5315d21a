#!/usr/bin/env bash
# Two-thread scaling of the engine in short interleaved rounds (docs/benchmarks.md, session 7).
#   bench/thread-scaling.sh BEADPACK ROUNDS STEPS OUT.json [pinned]
# Each round: `bench --experiment nve --simd avx2` with one thread and with two, back to back
# (order alternating). With `pinned`: one thread on vCPU 0, one thread on vCPU 1 and two threads
# on both (taskset), to separate the code's scaling from a difference in speed between vCPUs.
set -euo pipefail
B="$1"; R="${2:-15}"; S="${3:-2000}"; out="${4:-scaling.json}"; mode="${5:-}"
"$B" bench --experiment nve --steps 200 --simd avx2 --json >/dev/null  # builds the cached packing
python3 - "$B" "$R" "$S" "$out" "$mode" <<'PY'
import json, os, statistics, subprocess, sys
B, R, S, out, mode = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4], sys.argv[5]
def run(t, cpus=None):
    cmd = ([ "taskset", "-c", cpus] if cpus else []) + [B, "bench", "--experiment", "nve", "--steps", str(S),
           "--simd", "avx2", "--threads", str(t), "--json"]
    return json.loads(subprocess.run(cmd, capture_output=True, text=True, check=True).stdout)["steps_per_s"]
rows = []
for k in range(R):
    if mode == "pinned":
        a, b, c = run(1, "0"), run(1, "1"), run(2, "0,1")
        rows.append({"t1_cpu0": a, "t1_cpu1": b, "t2": c, "t2_over_t1_slower": c / min(a, b), "t2_over_t1_faster": c / max(a, b)})
        print(f"round {k+1}: cpu0 {a:.0f} cpu1 {b:.0f} two {c:.0f} steps/s", flush=True)
    else:
        order = (1, 2) if k % 2 == 0 else (2, 1)
        res = {t: run(t) for t in order}
        rows.append({"t1": res[1], "t2": res[2], "ratio": res[2] / res[1], "load": os.getloadavg()[0]})
        print(f"round {k+1}: t1 {res[1]:.0f} t2 {res[2]:.0f} steps/s ratio {res[2]/res[1]:.3f}", flush=True)
summary = {"command": " ".join(["bench/thread-scaling.sh", "B", str(R), str(S), "OUT", mode]).strip(), "rounds": rows}
for key in ("ratio", "t2_over_t1_slower", "t2_over_t1_faster"):
    if key in rows[0]: summary["median_" + key] = statistics.median(r[key] for r in rows)
json.dump(summary, open(out, "w"), indent=1)
print({k: v for k, v in summary.items() if k.startswith("median")})
PY
