#!/usr/bin/env bash
# The exports open in the readers the viewers use: VTK's own XML reader (what ParaView runs) reads
# the raw and ascii .vtu files with the counts, arrays and time written, and ASE's extended-XYZ
# reader gets the frames, the sheared cell and the columns. Registered only when python3 has vtk
# and ase (tests/CMakeLists.txt; tools/install-deps --dev installs python3-vtk9 python3-ase).
set -u
bp="$1"; py="$2"; scratch="$3"; rm -rf "$scratch"; mkdir -p "$scratch"; cd "$scratch" || exit 1
"$bp" prepare --n 64 --kappa 1000 --max-steps 200000 -o pack.h5 >/dev/null 2>&1
[ -f pack.h5 ] || { echo "FAIL: prepare"; exit 1; }
"$bp" shear pack.h5 --inertia 0.05 --strain 0.15 --snapshot-every-strain 0.05 -o run.h5 >/dev/null 2>&1 \
  || { echo "FAIL: shear"; exit 1; }
"$bp" export run.h5 -o raw --format vtk --json >raw.json || { echo "FAIL: export vtk"; exit 1; }
"$bp" export run.h5 -o ascii --format vtk --vtk-encoding ascii >/dev/null || { echo "FAIL: export vtk ascii"; exit 1; }
"$bp" export run.h5 -o xyz --format xyz >/dev/null || { echo "FAIL: export xyz"; exit 1; }
"$py" - <<'PY' || exit 1
import json
import ase.io
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy as v2n

info = json.load(open("raw.json"))
n = info["n"]

def read(path):
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    assert r.GetErrorCode() == 0, path
    return r

for fr in info["frames"]:
    k = "%04d" % fr["index"]
    for enc in ("raw", "ascii"):
        rb = read("%s/beads_%s.vtu" % (enc, k))
        g = rb.GetOutput()
        assert g.GetNumberOfPoints() == n and g.GetNumberOfCells() == n, enc
        pd = g.GetPointData()
        assert np.all(v2n(pd.GetArray("radius")) == 0.5)
        assert v2n(pd.GetArray("contacts")).sum() == 2 * fr["contacts"]
        assert v2n(pd.GetArray("nonaffine_velocity")).shape == (n, 3)
        times = rb.GetOutputInformation(0).Get(vtk.vtkStreamingDemandDrivenPipeline.TIME_STEPS())
        assert times == (fr["time"],), (times, fr["time"])
        gf = read("%s/forces_%s.vtu" % (enc, k)).GetOutput()
        assert gf.GetNumberOfCells() == fr["segments"] and gf.GetNumberOfPoints() == 2 * fr["segments"]
        assert set(v2n(gf.GetCellTypesArray()).tolist()) == {vtk.VTK_LINE}
        assert np.all(v2n(gf.GetCellData().GetArray("F_N")) > 0)
        gc = read("%s/cell_%s.vtu" % (enc, k)).GetOutput()
        assert gc.GetNumberOfCells() == 1 and gc.GetCellType(0) == vtk.VTK_HEXAHEDRON
        L = v2n(gc.GetFieldData().GetArray("cell_edges"))[0]
        assert np.allclose(np.array(gc.GetBounds()), [0, L[0], 0, L[1], 0, L[2]], rtol=0, atol=0)

frames = ase.io.read("xyz/beads.xyz", index=":")
assert len(frames) == len(info["frames"])
for a, fr in zip(frames, info["frames"]):
    assert len(a) == n and a.pbc.all()
    assert a.info["Step"] == fr["step"] and a.info["Strain"] == fr["strain"]
    c = a.cell[:]
    assert c[1][0] == a.info["lees_edwards_offset"] and c[0][1] == c[0][2] == c[1][2] == c[2][0] == c[2][1] == 0
    assert (a.positions >= 0).all() and (a.positions < np.diag(c)).all()
    assert a.arrays["contacts"].sum() == 2 * fr["contacts"] and set(a.arrays["radius"]) == {0.5}
    assert a.arrays["velo"].shape == (n, 3) and a.arrays["nonaffine_velo"].shape == (n, 3)
PY
echo "interop viewers: all checks passed"
