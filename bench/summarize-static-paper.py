#!/usr/bin/env python3
"""Table of the procedure-S runs in bench/results/static-paper (docs/validation.md, Table VII).
   bench/summarize-static-paper.py [RESULTDIR]  -> markdown on stdout"""
import glob, json, math, os, sys

res = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "results", "static-paper")
paper = {256: (0.246, 0.022), 500: (0.210, 0.007), 1372: (0.169, 0.004)}  # Table VII: mean, SD
rows, by_n = [], {}
for f in sorted(glob.glob(os.path.join(res, "S*-k*-s*.json"))):
    if f.endswith("-analysis.json"):
        continue
    d = json.load(open(f))
    name = os.path.basename(f)[:-5]
    n, k, s = name[1:].split("-")
    n, kappa, seed = int(n), int(k[1:]), int(s[1:])
    log = d["increment_log"]
    # Crystallised = fcc-like + hcp-like fraction above the threshold (engine bondOrder). Runs made
    # before that rule was fixed (session 3's first binary used max(fcc, hcp)) are re-judged here
    # from their stored fractions, and mu_stat recomputed as summarizeStatic does.
    thr = d.get("crystal_threshold", 0.3)
    for r in log:
        r["crystallised"] = r["fcc_fraction"] + r["hcp_fraction"] > thr
    seen = False
    for r in log:
        seen = seen or r["crystallised"]
        if not r["equilibrated"]:
            break
        if not seen:
            d["mu_stat"] = r["tau"]
    if any(r["crystallised"] for r in log):
        d["mu_stat_crystal"] = d["tau_max"]
    rejam = [r["tau"] for r in log if r["equilibrated"] and r["flowed"]]
    cryst = next((r["tau"] for r in log if r["crystallised"]), None)
    last = log[-1]
    a = os.path.join(res, name + "-analysis.json")
    phi = json.load(open(a)).get("phi_random_increment_range") if os.path.exists(a) else None
    rows.append((n, kappa, seed, d["mu_stat"], d["mu_first_flow"], ", ".join("%.3f" % t for t in rejam) or "none",
                 "at τ = %.3f, held to %.3f" % (cryst, d["mu_stat_crystal"]) if cryst is not None else "no",
                 "τ = %.3f: %s (%d steps, strain %.1f)" % (last["tau"], last["failure"].split(":")[0], last["steps"], last["strain"]),
                 "%.5f–%.5f" % tuple(phi) if phi else "—", d["_wall_seconds_last_leg"] / 60))
    by_n.setdefault(n, []).append(d["mu_stat"])
print("| N | κ | seed | μ_stat | μ_first_flow | re-jammed at τ | crystallised | failing increment | Φ over the random increments | wall (last leg) |")
print("|---|---|---|---|---|---|---|---|---|---|")
for r in rows:
    print("| %d | %d | %d | **%.3f** | %.3f | %s | %s | %s | %s | %.0f min |" % r)
print()
print("| N | samples | ⟨μ_stat⟩ ± s.e.m. | SD | paper (Table VII) ⟨μ_stat⟩, SD |")
print("|---|---|---|---|---|")
for n in sorted(by_n):
    v = by_n[n]; m = sum(v) / len(v)
    sd = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1)) if len(v) > 1 else float("nan")
    print("| %d | %d | %.3f ± %s | %s | %.3f, %.3f |" % (n, len(v), m, "%.3f" % (sd / math.sqrt(len(v))) if len(v) > 1 else "—",
                                                      "%.3f" % sd if len(v) > 1 else "—", *paper.get(n, (float("nan"),) * 2)))
