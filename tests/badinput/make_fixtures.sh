#!/usr/bin/env bash
# Fixtures of the bad-input corpus: a small equilibrated packing, a short shear run, damaged
# run files (badinput_fixtures), LAMMPS dumps good and bad, profile tables, TOML presets.
# Usage: make_fixtures.sh BEADPACK BADINPUT_FIXTURES OUTDIR   (a few seconds)
set -euo pipefail
bp="$1"; helper="$2"; f="$3"
mkdir -p "$f"
"$bp" prepare --n 32 --kappa 1000 --seed 3 -o "$f/pack.h5" >/dev/null 2>"$f/prepare.log" || {
  echo "make_fixtures: prepare failed"; cat "$f/prepare.log"; exit 1; }
"$bp" shear "$f/pack.h5" --inertia 0.1 --strain 0.2 --snapshot-every-strain 0.05 -o "$f/run.h5" >/dev/null 2>&1
rm -f "$f/prepare.log"
[ -n "$helper" ] && "$helper" "$f/pack.h5" "$f"
printf 'not an HDF5 file\n' >"$f/foreign.h5"
: >"$f/empty.h5"
head -c $(( $(stat -c %s "$f/pack.h5") / 2 )) "$f/pack.h5" >"$f/truncated.h5"
ln -sfn "$f/pack.h5" "$f/pack-link.h5"  # -f: the fixtures may be remade in place

# LAMMPS dumps: 20 frames of the packing sheared affinely, and damaged variants.
"$bp" export-lammps "$f/pack.h5" -o "$f/deck" --run none >/dev/null
python3 - "$f/deck/data.lammps" "$f" <<'PY'
import sys
lines = open(sys.argv[1]).read().split("\n")
L = [float(next(l for l in lines if l.endswith(ax + "lo " + ax + "hi")).split()[1]) for ax in "xyz"]
i = lines.index("Atoms # sphere") + 2
atoms = [l.split() for l in lines[i:] if l.strip()][:32]
def frame(k, mutate=None):
    xy = 0.02 * L[1] * k
    xy -= L[0] * round(xy / L[0])
    out = ["ITEM: TIMESTEP", str(100 * k), "ITEM: TIME", repr(0.2 * k), "ITEM: NUMBER OF ATOMS", "32",
           "ITEM: BOX BOUNDS xy xz yz pp pp pp",
           "%r %r %r" % (min(0.0, xy), L[0] + max(0.0, xy), xy), "0 %r 0" % L[1], "0 %r 0" % L[2],
           "ITEM: ATOMS id type x y z vx vy vz"]
    for a in atoms:
        out.append("%s 1 %s %s %s 0 0 0" % (a[0], a[4], a[5], a[6]))
    s = "\n".join(out) + "\n"
    return mutate(s) if mutate else s
good = "".join(frame(k) for k in range(20))
d = sys.argv[2] + "/"
open(d + "dump.lammpstrj", "w").write(good)
first_atom = frame(0).split("\n")[11]
f = first_atom.split()
def atom_with(k, v):
    g = list(f); g[k] = v; return " ".join(g)
bad = {
    "dump_nan.lammpstrj": good.replace(first_atom, atom_with(2, "nan"), 1),
    "dump_inf.lammpstrj": good.replace(first_atom, atom_with(3, "inf"), 1),
    "dump_huge.lammpstrj": good.replace(first_atom, atom_with(2, "1e308"), 1),
    "dump_far.lammpstrj": good.replace(first_atom, atom_with(4, "1e9"), 1),
    "dump_fastv.lammpstrj": good.replace(first_atom, atom_with(5, "1e200"), 1),
    "dump_over.lammpstrj": good.replace(first_atom, atom_with(2, "1e400"), 1),
    "dump_text.lammpstrj": good.replace(first_atom, atom_with(2, "abc"), 1),
    "dump_trunc.lammpstrj": good[: len(good) // 2 + 7],
    "dump_nocols.lammpstrj": good.replace("id type x y z", "id type x y q"),
    "dump_noid.lammpstrj": good.replace("id type x y z", "ident type x y z"),
    "dump_dupid.lammpstrj": good.replace("\n2 1 ", "\n1 1 ", 1),
    "dump_id0.lammpstrj": good.replace("\n2 1 ", "\n0 1 ", 1),
    "dump_id99.lammpstrj": good.replace("\n2 1 ", "\n99 1 ", 1),
    "dump_natoms0.lammpstrj": good.replace("NUMBER OF ATOMS\n32", "NUMBER OF ATOMS\n0", 1),
    "dump_natomsneg.lammpstrj": good.replace("NUMBER OF ATOMS\n32", "NUMBER OF ATOMS\n-5", 1),
    "dump_natomsbig.lammpstrj": good.replace("NUMBER OF ATOMS\n32", "NUMBER OF ATOMS\n99999999999", 1),
    "dump_step.lammpstrj": good.replace("TIMESTEP\n0", "TIMESTEP\n-1", 1),
    "dump_time.lammpstrj": good.replace("TIME\n0.0", "TIME\nnan", 1),
    "dump_box.lammpstrj": good.replace("0 %r 0" % L[1], "5 1 0", 1),
    "dump_boxnan.lammpstrj": good.replace("0 %r 0" % L[2], "0 nan 0", 1),
    "dump_boxhuge.lammpstrj": good.replace("0 %r 0" % L[2], "0 1e300 0", 1),
    "dump_xz.lammpstrj": good.replace("0 %r 0" % L[1], "0 %r 0.5" % L[1], 1),
    "dump_fields.lammpstrj": good.replace(first_atom, first_atom + " 7", 1),
    "dump_noheader.lammpstrj": "\n".join(good.split("\n")[2:]),
    "dump_binary.lammpstrj": "\x00\x01\x02" * 100,
    "dump_nonl.lammpstrj": good.rstrip("\n")[:-3],
    "dump_n33.lammpstrj": good + frame(20).replace("ATOMS\n32", "ATOMS\n33").rstrip("\n") + "\n33 1 0.5 0.5 0.5 0 0 0\n",
    "dump_crlf.lammpstrj": good.replace("\n", "\r\n").replace(first_atom, atom_with(2, "x1"), 1),
    "dump_empty.lammpstrj": "",
    "dump_blank.lammpstrj": "\n\n\n",
}
for name, text in bad.items():
    open(d + name, "w").write(text)
# Profile tables (slider --profile table:FILE)
open(d + "table.csv", "w").write("x,h\n0,0\n0.25,0.05\n0.5,0.1\n0.75,0.05\n1,0\n")
tables = {
    "table_nan.csv": "0,0\n0.25,nan\n0.5,0.1\n0.75,0\n",
    "table_inf.csv": "0,0\n0.25,inf\n0.5,0.1\n0.75,0\n",
    "table_huge.csv": "0,0\n0.25,1e308\n0.5,0.1\n0.75,0\n",
    "table_flat.csv": "0,0\n0.25,0\n0.5,0\n0.75,0\n",
    "table_short.csv": "0,0\n0.5,0.1\n",
    "table_decreasing.csv": "0,0\n0.5,0.1\n0.25,0.05\n0.75,0\n",
    "table_text.csv": "0,0\n0.25,abc\n0.5,0.1\n0.75,0\n",
    "table_3cols.csv": "0,0,1\n0.25,0.1,1\n0.5,0.1,1\n0.75,0,1\n",
    "table_empty.csv": "",
    "table_binary.csv": "\x00\xff" * 64,
    "table_widex.csv": "0,0\n1e300,0.1\n2e300,0.1\n3e300,0\n",
}
for name, text in tables.items():
    open(d + name, "w").write(text)
# TOML presets (--preset PATH.toml)
presets = {
    "preset_malformed.toml": "title = \"x\"\n[packing\nn = 3\n",
    "preset_nan.toml": "title = \"x\"\n[material]\nkappa = nan\n",
    "preset_inf.toml": "title = \"x\"\n[material]\nkappa = inf\n",
    "preset_neg.toml": "title = \"x\"\n[cell]\nn = -3\n",
    "preset_huge.toml": "title = \"x\"\n[cell]\nn = 100000000000\n",
    "preset_type.toml": "title = \"x\"\n[cell]\nn = \"many\"\n",
    "preset_key.toml": "title = \"x\"\n[cell]\nbogus = 1\n",
    "preset_empty.toml": "",
    "preset_binary.toml": "\x00\x01\x02\x03",
    "preset_inertia.toml": "title = \"x\"\n[sweep]\ninertia = [1e300]\n",
}
for name, text in presets.items():
    open(d + name, "w").write(text)
PY
rm -rf "$f/deck"
chmod -R a-w "$f"/*.h5 "$f"/*.lammpstrj "$f"/*.csv "$f"/*.toml 2>/dev/null || true
