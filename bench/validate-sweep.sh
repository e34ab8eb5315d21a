#!/usr/bin/env bash
# Validation of `beadpack sweep` (paper Tables III, VI; results → docs/validation.md, section "Sweep").
#   bench/validate-sweep.sh BEADPACK OUTDIR [threads]
# N = 1372, kappa = 8400 (kappa2), zeta = 0.98, seed 1, I in {0.3, 0.1, 0.032, 0.01, 0.0032},
# strain auto (24.8, 19.9, 15.8, 12.6, 10.0): about 30 min on one core at ~6e6
# particle-steps/s. Rerunning resumes (finished points are skipped). The report, its
# figures and the per-point analyses are copied to bench/results/sweep/.
set -euo pipefail
bp="$1"; out="$2"; threads="${3:-1}"
here="$(cd "$(dirname "$0")" && pwd)"
t0=$(date +%s)
OMP_NUM_THREADS="$threads" "$bp" sweep --inertia 0.3,0.1,0.032,0.01,0.0032 --n 1372 --kappa 8400 --zeta 0.98 \
  --seeds 1 --strain auto --threads "$threads" -o "$out"
echo "sweep wall time: $(( $(date +%s) - t0 )) s"
dest="$here/results/sweep"
mkdir -p "$dest/analysis"
cp "$out/report.md" "$out/sweep.json" "$dest/"
cp "$out"/*.png "$dest/" 2>/dev/null || true
for f in "$out"/analysis/*.json; do
  # drop the bulky microstructure histograms; keep the averages
  python3 - "$f" "$dest/analysis/$(basename "$f")" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d.pop("microstructure", None)
json.dump(d, open(sys.argv[2], "w"), indent=1)
PY
done
echo "copied the report to $dest"
