#!/usr/bin/env python3
"""Read a beadpack run file (H5MD 1.1 layout, io/include/beadpack/io/run_file.h) with h5py:
positions, the Lees-Edwards cell and the observables; plot mu(gamma) and Phi(gamma).

    python3 read_run.py run.h5 [mu_phi.png]

Prints a JSON summary on stdout (tests/docs/read_run.sh checks it against `beadpack info`).
"""
import json
import sys

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt  # noqa: E402

path = sys.argv[1]
out = sys.argv[2] if len(sys.argv) > 2 else "mu_phi.png"

with h5py.File(path, "r") as f:
    params = dict(f["parameters"].attrs)              # kappa, zeta, inertia, pressure, n, ...
    part = f["particles/all"]
    positions = part["position/value"][...]           # [frames, N, 3], wrapped into [0, L)
    velocities = part["velocity/value"][...] if "velocity" in part else None
    edges = part["box/edges/value"][...]              # [frames, 3]: L1, L2, L3 (units of a)
    offset = part["box/lees_edwards_offset/value"][...]  # [frames]: image at x2 + L2 shifted by offset along x1
    snapshot_strain = part["strain/value"][...]       # [frames]: accumulated shear strain
    obs = f["observables"]
    gamma = obs["strain/value"][...]                  # [T]
    mu = obs["mu/value"][...]                         # [T]: -sigma12 / sigma22
    phi = obs["phi/value"][...]                       # [T]: packing fraction
    stress = obs["stress/value"][...]                 # [T, 6]: xx yy zz xy xz yz (compression > 0)

# The lattice vectors of the sheared cell of the last snapshot (what OVITO calls the cell matrix).
L1, L2, L3 = edges[-1]
cell = np.array([[L1, 0, 0], [offset[-1], L2, 0], [0, 0, L3]])

fig, (a1, a2) = plt.subplots(2, 1, sharex=True, figsize=(6, 5))
a1.plot(gamma, mu, lw=0.8)
a1.set_ylabel(r"$\mu = -\sigma_{12}/\sigma_{22}$")
a2.plot(gamma, phi, lw=0.8, color="C1")
a2.set_ylabel(r"$\Phi$")
a2.set_xlabel(r"shear strain $\gamma$")
a1.set_title("%s: N = %d, I = %g, kappa = %g" % (path, positions.shape[1], params["inertia"], params["kappa"]))
fig.tight_layout()
fig.savefig(out, dpi=100)

print(json.dumps({
    "n": int(positions.shape[1]),
    "snapshots": int(positions.shape[0]),
    "series_rows": int(len(gamma)),
    "series_strain_range": [float(gamma.min()), float(gamma.max())],
    "snapshot_strain_range": [float(snapshot_strain.min()), float(snapshot_strain.max())],
    "mu_mean": float(mu.mean()),
    "mu_from_stress": float(np.mean(-stress[:, 3] / stress[:, 1])),
    "phi_mean": float(phi.mean()),
    "phi_from_cell": float(positions.shape[1] * np.pi / 6 / np.prod(edges[-1])),
    "cell": cell.tolist(),
    "plot": out,
}))
