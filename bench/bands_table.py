#!/usr/bin/env python3
"""Tables for docs/validation.md, "Shear bands", from the JSON of bench/validate-bands.sh.
   bench/bands_table.py OUTDIR"""
import glob, json, os, sys

out = sys.argv[1]
def load(name):
    p = os.path.join(out, name + ".json")
    return json.load(open(p)) if os.path.exists(p) else None

print("| I | strain (steady from) | L ± err (from) | δe_c/(m a² γ̇²) ± err | I·δe_c/(m a² γ̇²) | μ* ± err | wall |")
print("|---|---|---|---|---|---|---|")
for I, run in (("0.032", "D-I0.032-start-affine"), ("0.0032", "D-I0.0032"), ("0.00032", "D-I0.00032")):
    a, r = load(f"D-I{I}-analysis"), load(run)
    if not a:
        continue
    wall = r["_wall_seconds"] if r and "_wall_seconds" in r else float("nan")
    print(f"| {I} | {a['strain_range'][1]:.2f} ({a['steady_from_strain']:.2f}) | "
          f"{a['localization']:.3f} ± {a['localization_err']:.3f} ({a['localization_from']}, {a['localization_samples']}) | "
          f"{a['fluct_energy']:.4g} ± {a['fluct_energy_err']:.2g} | {float(I) * a['fluct_energy']:.3g} | "
          f"{a['mu']:.4f} ± {a['mu_err']:.4f} | {wall:.0f} s |")
print()
print("| profile | strain | window | snapshots | L | PR | backflow | band (x2/L2, width a) |")
print("|---|---|---|---|---|---|---|---|")
for p in sorted(glob.glob(os.path.join(out, "profile-*.json")) + glob.glob(os.path.join(out, "fig5-*.json"))):
    d = json.load(open(p)); l = d["localization"]
    band = f"{l['position']:.3f}, {l['width']:.2f}" if l["band"] else "—"
    print(f"| {os.path.basename(p)[:-5]} | {d['strain']:.3f} | {d['window']:.3f} | {d['snapshots_averaged']} | "
          f"{l['index']:.3f} | {l['participation']:.2f} | {l['backflow']:.3f} | {band} |")
