#!/usr/bin/env bash
# beadpack export-lammps / import-lammps: one-line exit-2 errors on bad input, the deck and
# data file written, and an export → (synthetic LAMMPS dumps) → import → analyze round trip
# with a tilt flip. Needs no lmp (the LAMMPS cross-check is tests/lammps_crosscheck.cpp).
set -u
. "$(dirname "$0")/common.sh" "$@"

# A small packing (not necessarily equilibrated: exit code 3 is fine here).
"$bp" prepare --n 64 --kappa 1000 --max-steps 3000 -o "$scratch/pack.h5" >/dev/null 2>&1
[ -f "$scratch/pack.h5" ] || { echo "FAIL: prepare wrote no packing"; exit 1; }

# ---- export-lammps
check_bad export-lammps "$scratch/missing.h5" -o "$scratch/deck"
echo "not hdf5" >"$scratch/foreign.h5"
check_bad export-lammps "$scratch/foreign.h5" -o "$scratch/deck"
check_bad export-lammps "$scratch/pack.h5" -o "$scratch/no/such/folder"
check_bad export-lammps "$scratch/pack.h5" -o "$scratch/deck" --run sideways
check_bad export-lammps "$scratch/pack.h5" -o "$scratch/deck" --dt -1
check_bad export-lammps "$scratch/pack.h5" -o "$scratch/deck" --inertia nan
check_bad export-lammps "$scratch/pack.h5" -o "$scratch/deck" --snapshot 99
check_bad export-lammps "$scratch/pack.h5"
for run in none prepare shear; do
  "$bp" export-lammps "$scratch/pack.h5" -o "$scratch/deck-$run" --run $run --json >"$scratch/export-$run.json" \
    || { echo "FAIL: export --run $run"; fail=1; }
  for f in data.lammps in.settings in.lammps; do
    [ -s "$scratch/deck-$run/$f" ] || { echo "FAIL: export --run $run wrote no $f"; fail=1; }
  done
done
grep -q "fix shear all deform 1 xy erate" "$scratch/deck-shear/in.lammps" || { echo "FAIL: shear deck lacks fix deform"; fail=1; }
grep -q "remap v" "$scratch/deck-shear/in.lammps" || { echo "FAIL: shear deck lacks remap v"; fail=1; }
grep -q "nph/sphere y" "$scratch/deck-shear/in.lammps" || { echo "FAIL: shear deck lacks sigma22 control"; fail=1; }
grep -q "nph/sphere x .* y .* z .*couple none" "$scratch/deck-prepare/in.lammps" || { echo "FAIL: prepare deck lacks stress control"; fail=1; }
grep -q "^pair_coeff \* \* hertz .* damping tsuji" "$scratch/deck-none/in.settings" || { echo "FAIL: pair_coeff"; fail=1; }
python3 - "$scratch/export-none.json" "$scratch/deck-none/data.lammps" <<'PY' || fail=1
import json, math, sys
d = json.load(open(sys.argv[1]))
E = 1000 ** 1.5
assert abs(d["kn"] / (2 * E / 3) - 1) < 1e-15, d["kn"]
assert abs(d["tsuji_alpha"] - 2 * 0.98) < 1e-15, d["tsuji_alpha"]
assert d["n"] == 64
lines = open(sys.argv[2]).read().split("\n")
assert "64 atoms" in lines
tilt = [l for l in lines if l.endswith("xy xz yz")]
assert len(tilt) == 1, "triclinic box line"
atoms = lines[lines.index("Atoms # sphere") + 2:][:64]
for a in atoms:
    f = a.split()
    assert f[2] == "1" and abs(float(f[3]) * math.pi / 6 - 1) < 1e-15, a  # d = 1, m = 1
PY

# ---- synthetic dumps from the exported data file: 20 frames sheared by 0.1 L1 each,
# tilt flipped by -L1 past L1/2 as LAMMPS does, split over two files (last frame repeated).
python3 - "$scratch/deck-none/data.lammps" "$scratch" <<'PY' || fail=1
import sys
lines = open(sys.argv[1]).read().split("\n")
L = [float(next(l for l in lines if l.endswith(ax + "lo " + ax + "hi")).split()[1]) for ax in "xyz"]
i = lines.index("Atoms # sphere") + 2
atoms = [l.split() for l in lines[i:] if l.strip()][:64]
def frame(k):
    xy = 0.1 * L[0] * k
    xy -= L[0] * round(xy / L[0])  # flip into [-L1/2, L1/2]
    out = ["ITEM: TIMESTEP", str(100 * k), "ITEM: TIME", repr(0.05 * k), "ITEM: NUMBER OF ATOMS", "64",
           "ITEM: BOX BOUNDS xy xz yz pp pp pp",
           "%r %r %r" % (min(0.0, xy), L[0] + max(0.0, xy), xy), "0 %r 0" % L[1], "0 %r 0" % L[2],
           "ITEM: ATOMS id type x y z vx vy vz"]
    for a in reversed(atoms):  # unsorted ids
        out.append("%s 1 %s %s %s 0 0 0" % (a[0], a[4], a[5], a[6]))
    return "\n".join(out) + "\n"
open(sys.argv[2] + "/a.lammpstrj", "w").write("".join(frame(k) for k in range(0, 11)))
open(sys.argv[2] + "/b.lammpstrj", "w").write("".join(frame(k) for k in range(10, 20)))
good = frame(0)
open(sys.argv[2] + "/truncated.lammpstrj", "w").write(good[: len(good) // 2])
first = good.split("\n")[11].split()
bad = " ".join(first[:2] + ["1.2.3"] + first[3:])
open(sys.argv[2] + "/nonnum.lammpstrj", "w").write(good.replace(" ".join(first), bad, 1))
open(sys.argv[2] + "/nocols.lammpstrj", "w").write(good.replace("id type x y z", "id type x y q"))
open(sys.argv[2] + "/foreign.lammpstrj", "w").write("LAMMPS data file\n\n64 atoms\n")
PY
python3 - "$scratch" <<'PY' || fail=1
import sys  # a 65-atom frame for the N-mismatch check
s = open(sys.argv[1] + "/a.lammpstrj").read().split("ITEM: TIMESTEP")[1]
s = "ITEM: TIMESTEP" + s.replace("ITEM: NUMBER OF ATOMS\n64", "ITEM: NUMBER OF ATOMS\n65")
s = s.rstrip("\n") + "\n65 1 0.5 0.5 0.5 0 0 0\n"
open(sys.argv[1] + "/n65.lammpstrj", "w").write(s.replace("TIMESTEP\n0", "TIMESTEP\n5000"))
PY

check_bad import-lammps "$scratch/missing.lammpstrj" -o "$scratch/run.h5"
check_bad import-lammps "$scratch/foreign.lammpstrj" -o "$scratch/run.h5"
check_bad import-lammps "$scratch/truncated.lammpstrj" -o "$scratch/run.h5"
check_bad import-lammps "$scratch/nonnum.lammpstrj" -o "$scratch/run.h5"
check_bad import-lammps "$scratch/nocols.lammpstrj" -o "$scratch/run.h5"
check_bad import-lammps "$scratch/a.lammpstrj" "$scratch/n65.lammpstrj" -o "$scratch/run.h5"
check_bad import-lammps "$scratch/a.lammpstrj" -o "$scratch/no/such/run.h5"
check_bad import-lammps "$scratch/a.lammpstrj" -o "$scratch/run.h5" --kappa 0
check_bad import-lammps -o "$scratch/run.h5"
[ -e "$scratch/run.h5" ] && { echo "FAIL: a failed import left run.h5"; fail=1; }

"$bp" import-lammps "$scratch/a.lammpstrj" "$scratch/b.lammpstrj" -o "$scratch/run.h5" --kappa 1000 --json \
  >"$scratch/import.json" || { echo "FAIL: import"; fail=1; }
"$bp" analyze "$scratch/run.h5" --json >"$scratch/analyze.json" || { echo "FAIL: analyze of the import"; fail=1; }
"$bp" info "$scratch/run.h5" >/dev/null || { echo "FAIL: info of the import"; fail=1; }
python3 - "$scratch/import.json" "$scratch/analyze.json" "$scratch/deck-none/data.lammps" <<'PY' || fail=1
import json, sys
imp = json.load(open(sys.argv[1])); an = json.load(open(sys.argv[2]))
lines = open(sys.argv[3]).read().split("\n")
L1, L2 = (float(next(l for l in lines if l.endswith(ax + "lo " + ax + "hi")).split()[1]) for ax in "xy")
assert imp["frames"] == 20, imp            # the repeated frame at the file boundary counted once
assert imp["n"] == 64
# 19 increments of 0.1 L1, flips removed: strain 1.9 L1 / L2
assert abs(imp["strain"][1] - 1.9 * L1 / L2) < 1e-9, (imp["strain"], L1, L2)
assert abs(imp["strain"][0]) < 1e-12
assert an["procedure"] == "imported" and an["n"] == 64
PY
[ $fail -eq 0 ] && echo "lammps CLI: all checks passed"
exit $fail
