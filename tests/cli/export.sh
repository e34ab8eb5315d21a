#!/usr/bin/env bash
# beadpack export (docs/interop.md): one-line exit-2 errors with nothing left behind; the VTK files
# parse (python3 xml.etree; raw appended arrays decoded by their offsets) with the right
# point/cell counts and values; the XYZ frames give the dump's positions and cell; the dump
# round-trips through import-lammps bit-exactly (export → import → export gives the same text).
set -u
. "$(dirname "$0")/common.sh" "$@"
cd "$scratch" || exit 1
# A small sheared run with snapshots.
small_run 100 0.2 0.05

# ---- bad input: unknown format, frames outside the run, folders that cannot be made
echo "a file" >afile
check_bad export run.h5 -o exp --format nope
check_bad export run.h5 -o exp
check_bad export run.h5 -o exp --format vtk --frames 2:99
check_bad export run.h5 -o exp --format vtk --frames 99
check_bad export run.h5 -o exp --format xyz --frames x:y
check_bad export run.h5 -o exp --format xyz --frames 0:3:0
check_bad export run.h5 -o exp --format vtk --vtk-encoding base85
check_bad export run.h5 -o no/such/folder/exp --format vtk
check_bad export run.h5 -o afile --format xyz
check_bad export run.h5 -o afile/exp --format lammps-dump
check_bad export missing.h5 -o exp --format vtk
check_bad export afile -o exp --format vtk
check_bad export -o exp --format vtk
[ -e exp ] && { echo "FAIL: a failed export left 'exp'"; fail=1; }
ls -a | grep -q partial && { echo "FAIL: a failed export left a temporary folder"; fail=1; }
[ "$(cat afile)" = "a file" ] || { echo "FAIL: the file given as -o was touched"; fail=1; }

# ---- the three formats
"$bp" export run.h5 -o vtk --format vtk --json >vtk.json || { echo "FAIL: export vtk"; fail=1; }
"$bp" export run.h5 -o vtk-ascii --format vtk --vtk-encoding ascii --frames 1:4:2 --json >vtk-ascii.json \
  || { echo "FAIL: export vtk ascii"; fail=1; }
"$bp" export run.h5 -o xyz --format xyz --json >xyz.json || { echo "FAIL: export xyz"; fail=1; }
"$bp" export run.h5 -o dump --format lammps-dump --json >dump.json || { echo "FAIL: export lammps-dump"; fail=1; }
"$bp" export pack.h5 -o packvtk/ --format vtk >/dev/null || { echo "FAIL: export of a packing"; fail=1; }
[ -s packvtk/beads_0000.vtu ] || { echo "FAIL: packing export wrote no beads_0000.vtu"; fail=1; }
# Exporting again into an existing folder replaces its files.
"$bp" export run.h5 -o xyz --format xyz --frames last >/dev/null || { echo "FAIL: re-export into a folder"; fail=1; }
[ "$(grep -c Lattice= xyz/beads.xyz)" = 1 ] || { echo "FAIL: re-export did not replace beads.xyz"; fail=1; }
"$bp" export run.h5 -o xyz --format xyz >/dev/null || fail=1
ls -a | grep -q partial && { echo "FAIL: temporary folder left behind"; fail=1; }

python3 - <<'PY' || fail=1
import json, struct, xml.etree.ElementTree as ET

def vtk(path):
    """Parses a .vtu: XML head (up to the raw block), arrays decoded (raw appended or ascii)."""
    data = open(path, "rb").read()
    cut = data.find(b"<AppendedData")
    blob = b""
    if cut >= 0:
        start = data.index(b"_", cut) + 1
        blob = data[start:data.rindex(b"\n</AppendedData>")]
        head = data[:cut] + b"</VTKFile>"
    else:
        head = data
    root = ET.fromstring(head)
    assert root.get("type") == "UnstructuredGrid" and root.get("header_type") == "UInt64", path
    fmt = {"Float64": "d", "Int32": "i", "Int64": "q", "UInt8": "B"}
    arrays = {}
    for da in root.iter("DataArray"):
        t = da.get("type")
        if da.get("format") == "appended":
            off = int(da.get("offset"))
            (size,) = struct.unpack_from("<Q", blob, off)
            vals = list(struct.unpack_from("<%d%s" % (size // struct.calcsize(fmt[t]), fmt[t]), blob, off + 8))
        else:
            assert da.get("format") == "ascii"
            vals = [float(x) if t == "Float64" else int(x) for x in (da.text or "").split()]
        assert len(vals) % int(da.get("NumberOfComponents")) == 0
        arrays[da.get("Name")] = vals
    piece = root.find("UnstructuredGrid/Piece")
    return int(piece.get("NumberOfPoints")), int(piece.get("NumberOfCells")), arrays

info = json.load(open("vtk.json"))
n = info["n"]
assert n == 100 and info["encoding"] == "raw", info
assert len(info["frames"]) >= 4, "expected 4+ snapshots"
for fr in info["frames"]:
    k = "%04d" % fr["index"]
    npts, ncells, a = vtk("vtk/beads_%s.vtu" % k)
    assert npts == n and ncells == n, (npts, ncells)
    assert len(a["Points"]) == 3 * n and len(a["velocity"]) == 3 * n and len(a["nonaffine_velocity"]) == 3 * n
    assert a["radius"] == [0.5] * n and a["id"] == list(range(n)) and a["types"] == [1] * n
    assert all(0 <= x for x in a["Points"]), "beads inside the cell"
    assert sum(a["contacts"]) == 2 * fr["contacts"] and abs(sum(a["contacts"]) / n - fr["z"]) < 1e-12
    assert a["rattler"] == [int(c == 0) for c in a["contacts"]]
    assert a["TimeValue"] == [fr["time"]] and a["strain"] == [fr["strain"]] and a["step"] == [fr["step"]]
    L = a["cell_edges"]
    assert all(0 <= a["Points"][3 * i + q] < L[q] for i in range(n) for q in range(3))
    gamma = a["shear_rate"][0]
    for i in range(n):  # non-affine velocity: v - gamma_dot (x2 - L2/2) e1
        x2, v1, w1 = a["Points"][3 * i + 1], a["velocity"][3 * i], a["nonaffine_velocity"][3 * i]
        assert abs(w1 - (v1 - gamma * (x2 - L[1] / 2))) < 1e-12
    npts, ncells, f = vtk("vtk/forces_%s.vtu" % k)
    assert ncells == fr["segments"] and npts == 2 * ncells, (npts, ncells, fr)
    assert fr["segments"] > fr["force_lines"] > n, fr  # dense: z > 2; some lines cross a face
    assert f["types"] == [3] * ncells and len(f["F_N"]) == ncells and min(f["F_N"]) > 0
    assert f["connectivity"] == list(range(npts))
    # f = F_N/<F_N>: over the distinct contacts (a split contact repeats its values) the mean is 1.
    lines = {}
    for i, j, F, fn in zip(f["bead_i"], f["bead_j"], f["F_N"], f["f"]):
        lines.setdefault((i, j, F), fn)
    assert len(lines) == fr["force_lines"], (len(lines), fr)
    assert abs(sum(lines.values()) / len(lines) - 1) < 1e-12
    assert abs(f["mean_force"][0] * len(lines) - sum(k[2] for k in lines)) < 1e-9 * sum(k[2] for k in lines)
    npts, ncells, c = vtk("vtk/cell_%s.vtu" % k)
    assert npts == 8 and ncells == 1 and c["types"] == [12]
    assert max(c["Points"][0::3]) == L[0] and max(c["Points"][1::3]) == L[1] and max(c["Points"][2::3]) == L[2]
for part in ("beads", "forces", "cell"):
    root = ET.parse("vtk/%s.pvd" % part).getroot()
    ds = root.findall("Collection/DataSet")
    assert root.get("type") == "Collection" and len(ds) == len(info["frames"])
    t = [float(d.get("timestep")) for d in ds]
    assert t == [fr["time"] for fr in info["frames"]] and t == sorted(t)
    assert [d.get("file") for d in ds] == ["%s_%04d.vtu" % (part, fr["index"]) for fr in info["frames"]]

# ascii and raw encodings hold the same values.
asc = json.load(open("vtk-ascii.json"))
assert [fr["index"] for fr in asc["frames"]] == [1, 3], asc
for fr in asc["frames"]:
    for part in ("beads", "forces", "cell"):
        name = "%s_%04d.vtu" % (part, fr["index"])
        ET.parse("vtk-ascii/" + name)  # well-formed XML as a whole
        r, s = vtk("vtk/" + name), vtk("vtk-ascii/" + name)
        assert r == s, name

# XYZ frames against the dump: same positions, the Lattice as the triclinic box.
def xyz_frames(path):
    lines = open(path).read().split("\n")
    out, i = [], 0
    while i < len(lines) and lines[i].strip():
        m = int(lines[i]); head = lines[i + 1]
        lat = [float(x) for x in head.split('Lattice="')[1].split('"')[0].split()]
        assert "Properties=species:S:1:pos:R:3:radius:R:1:velo:R:3:nonaffine_velo:R:3:contacts:I:1:rattler:I:1" in head
        rows = [l.split() for l in lines[i + 2:i + 2 + m]]
        out.append((lat, rows, head)); i += 2 + m
    return out

def dump_frames(path):
    lines = open(path).read().split("\n")
    out, i = [], 0
    while i < len(lines) and lines[i].strip():
        assert lines[i] == "ITEM: TIME" and lines[i + 2] == "ITEM: TIMESTEP", lines[i:i + 3]
        m = int(lines[i + 5])
        assert lines[i + 6] == "ITEM: BOX BOUNDS xy xz yz pp pp pp"
        box = [l.split() for l in lines[i + 7:i + 10]]
        assert lines[i + 10] == "ITEM: ATOMS id type radius x y z vx vy vz contacts rattler"
        out.append((lines[i + 1], lines[i + 3], box, [l.split() for l in lines[i + 11:i + 11 + m]])); i += 11 + m
    return out

X, D = xyz_frames("xyz/beads.xyz"), dump_frames("dump/beads.lammpstrj")
assert len(X) == len(D) == len(info["frames"])
for (lat, rows, head), (time, step, box, atoms), fr in zip(X, D, info["frames"]):
    assert len(rows) == len(atoms) == n
    xy = float(box[0][2])
    assert lat[3] == xy and lat[4] == float(box[1][1]) and lat[8] == float(box[2][1]), (lat, box)
    assert lat[1:3] == [0, 0] and lat[5:8] == [0, 0, 0]
    assert lat[0] == float(box[0][1]) - max(0, xy) or xy > 0  # xy > 0: L1 checked by the round trip
    assert "Time=%s " % time in head and "Step=%s " % step in head
    for r, at in zip(rows, atoms):
        assert r[0] == "X" and r[1:4] == at[3:6] and r[5:8] == at[6:9] and r[11:13] == at[9:11], (r, at)
    assert sum(int(r[11]) for r in rows) == 2 * fr["contacts"]
PY

# ---- round trip: dump → import-lammps → dump gives the same numbers (positions, velocities, box,
# time, step) character for character, hence bit for bit.
"$bp" import-lammps dump/beads.lammpstrj -o back.h5 --kappa 1000 --inertia 0.05 >/dev/null \
  || { echo "FAIL: import-lammps of the export"; fail=1; }
"$bp" export back.h5 -o dump2 --format lammps-dump >/dev/null || { echo "FAIL: export of the import"; fail=1; }
python3 - <<'PY' || fail=1
a = [l.split() for l in open("dump/beads.lammpstrj").read().split("\n")]
b = [l.split() for l in open("dump2/beads.lammpstrj").read().split("\n")]
assert len(a) == len(b), (len(a), len(b))
atom = lambda l: len(l) == 11 and l[0].isdigit()
diff = [(x, y) for x, y in zip(a, b) if (x[:9] if atom(x) else x) != (y[:9] if atom(y) else y)]
assert not diff, "dump round trip differs: %r" % diff[:3]
counts = sum(1 for x, y in zip(a, b) if atom(x) and x[9:] != y[9:])
# The contact counts are recomputed on import with Δ̇ from the tilt history and no L̇ (a dump holds
# no cell rates), so viscous forces across the faces, and a count, may differ: reported, not asserted.
print("round trip exact over %d lines; recomputed contact counts differ on %d atom lines" % (len(a), counts))
PY
[ $fail -eq 0 ] && echo "export CLI: all checks passed"
exit $fail
