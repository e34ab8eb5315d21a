#!/usr/bin/env bash
# The LAMMPS round trip measures LAMMPS's own stress (docs/lammps.md, "Round trip"): a short exported procedure-D
# run (N = 256, kappa = 8400, I = 0.032) in LAMMPS, imported back; the imported run's mean mu
# and Phi must match the time average of LAMMPS's own -pxy/pyy and N pi/6/vol over the same
# frames, within their blocking errors (and per frame to a fraction of a per cent).
# Usage: roundtrip.sh BEADPACK LMP SCRATCH
set -u
bp="$1"; lmp="$2"; s="$3"; rm -rf "$s"; mkdir -p "$s"
"$bp" prepare --n 256 --kappa 8400 --seed 1 -o "$s/pack.h5" >/dev/null 2>"$s/prepare.err" || {
  echo "FAIL: prepare"; tail -2 "$s/prepare.err"; exit 1; }
"$bp" export-lammps "$s/pack.h5" -o "$s/deck" --run shear --inertia 0.032 --strain 0.3 --dump-every-strain 0.004 \
  >/dev/null || { echo "FAIL: export-lammps"; exit 1; }
( cd "$s/deck" && "$lmp" -log log.lammps -screen none -in in.lammps ) || { echo "FAIL: lmp"; tail -5 "$s/deck/log.lammps"; exit 1; }
"$bp" import-lammps "$s/deck/dump.lammpstrj" -o "$s/run.h5" --kappa 8400 --inertia 0.032 --json >"$s/import.json" \
  || { echo "FAIL: import-lammps"; exit 1; }
"$bp" analyze "$s/run.h5" --from-strain 0 --json >"$s/analyze.json" 2>/dev/null || { echo "FAIL: analyze"; exit 1; }
python3 - "$s/deck/log.lammps" "$s/import.json" "$s/analyze.json" "$bp" "$s/run.h5" <<'PY'
import json, math, sys
log, imp, an = sys.argv[1], json.load(open(sys.argv[2])), json.load(open(sys.argv[3]))
rows, head = [], None
for line in open(log):
    f = line.split()
    if f[:2] == ["Step", "Time"]:
        head = f
        continue
    if head and f and f[0] == "Loop":
        head = None
    if head and len(f) == len(head):
        try:
            rows.append(dict(zip(head, map(float, f))))
        except ValueError:
            pass
assert imp["half_step_damping"], "the exported dump must carry fx fy fz"
n = imp["n"]
every = rows[1]["Step"] - rows[0]["Step"]
rows = [r for r in rows if r["Step"] % every == 0]  # the dump's steps (thermo adds the last one)
mu = [-r["Pxy"] / r["Pyy"] for r in rows]
phi = [n * math.pi / 6 / r["Volume"] for r in rows]
def blocking(x):
    # largest standard error over block sizes that leave >= 8 blocks (Flyvbjerg-Petersen)
    best, b = 0.0, 1
    while len(x) // b >= 8:
        m = [sum(x[i * b:(i + 1) * b]) / b for i in range(len(x) // b)]
        mean = sum(m) / len(m)
        var = sum((v - mean) ** 2 for v in m) / (len(m) - 1)
        best = max(best, math.sqrt(var / len(m)))
        b *= 2
    return sum(x) / len(x), best
mu_l, emu_l = blocking(mu)
phi_l, ephi_l = blocking(phi)
frames = imp["frames"]
assert len(rows) == frames, (len(rows), frames)   # thermo and dump at the same steps
mu_i, emu_i, phi_i, ephi_i = an["mu"], an["mu_err"], an["phi"], an["phi_err"]
print("LAMMPS  mu %.5f +- %.5f  phi %.6f +- %.6f  (%d thermo rows)" % (mu_l, emu_l, phi_l, ephi_l, len(rows)))
print("import  mu %.5f +- %.5f  phi %.6f +- %.6f  (%d frames)" % (mu_i, emu_i, phi_i, ephi_i, frames))
# Within the blocking errors, and tighter: both series sample the same instants, so their
# fluctuations are common and a difference of the means is a bias, not noise (the importer
# before the half-step contact velocities gave mu 11 % above LAMMPS's here, ~1.7 blocking errors).
ok = True
if abs(mu_i - mu_l) > min(2 * math.hypot(emu_i, emu_l), max(0.1 * emu_l, 0.002 * mu_l)):
    print("FAIL: mu differs: %.5f vs %.5f" % (mu_i, mu_l)); ok = False
if abs(phi_i - phi_l) > min(2 * math.hypot(ephi_i, ephi_l), 1e-6 * phi_l):
    print("FAIL: phi differs: %.6f vs %.6f" % (phi_i, phi_l)); ok = False
sys.exit(0 if ok else 1)
PY
