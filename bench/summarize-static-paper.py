#!/usr/bin/env python3
"""Procedure S with the paper's protocol: Table VII, Eq. 20, Fig. 10, Fig. 11 and the S rows of
Table VIII from the runs of bench/validate-static-paper.sh (docs/validation.md).

  bench/summarize-static-paper.py [RESULTDIR] [--runs RUNDIR] [--figures]

RESULTDIR (default bench/results/static-paper) holds S<N>-k<kappa>-s<seed>.json (`static --json`)
and -analysis.json (`analyze --json`). With --runs, the run files RUNDIR/S....h5 are read (h5py)
and each sample's equilibrated increments (τ, Φ, z, p_n, edges) are written to
RESULTDIR/S...-increments.json, which later calls read instead. --figures writes fig10.png and
fig11.png into RESULTDIR (matplotlib). Markdown goes to stdout."""
import glob, json, math, os, sys

args = [a for a in sys.argv[1:]]
runs = None
if "--runs" in args:
    k = args.index("--runs"); runs = args[k + 1]; del args[k:k + 2]
figures = "--figures" in args
args = [a for a in args if a != "--figures"]
res = args[0] if args else os.path.join(os.path.dirname(os.path.abspath(__file__)), "results", "static-paper")

# Paper values. Table VII: mean and SD of mu_stat over samples (κ1 and κ2 together).
PAPER_T7 = {256: (0.246, 0.022), 500: (0.210, 0.007), 1372: (0.169, 0.004)}
# Eq. 20: mu_stat = mu_inf + d N^(-1/2), mu_inf = 0.091 ± 0.009, d = 2.87 ± 0.32.
PAPER_EQ20 = (0.091, 0.009, 2.87, 0.32)
# Table VIII, S rows (N = 4000, five samples): p_n in % for n = 0, 4, 5, ..., 10 (p1 = p2 = p3 = 0).
PAPER_T8_S = {39000: [1.3, 10.8, 22.7, 29.1, 23.1, 10.2, 2.5, 0.3], 8400: [1.2, 9.3, 21.6, 29.4, 23.7, 11.4, 3.0, 0.3]}
PAPER_T8_S_ERR = {39000: [0.2, 0.4, 0.5, 0.8, 0.5, 0.5, 0.1, 0.1], 8400: [0.2, 0.4, 0.8, 0.7, 0.4, 0.3, 0.2, 0.1]}
PN_INDEX = [0, 4, 5, 6, 7, 8, 9, 10]


def d_top_percentile():
    """μ*,100 of our D runs (Fig. 10's crosses) from the Table IV preset report, I = 0.0032."""
    out = {}
    rep = os.path.join(os.path.dirname(os.path.abspath(__file__)), "results", "presets", "table4", "report.md")
    if not os.path.exists(rep):
        return out
    head = None
    for line in open(rep):
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if head is None and "μ*,100" in cells and "N" in cells:
            head = cells
            continue
        if head and len(cells) == len(head) and cells[0].isdigit():
            row = dict(zip(head, cells))
            if abs(float(row["I"]) - 0.0032) < 1e-9:
                out[int(row["N"])] = float(row["μ*,100"])
    return out


def increments(name):
    """Per equilibrated increment: tau, phi, z, p_n (fractions), L — from the run file or its cache."""
    cache = os.path.join(res, name + "-increments.json")
    run = os.path.join(runs, name + ".h5") if runs else None
    if run and os.path.exists(run):
        import h5py
        with h5py.File(run, "r") as f:
            g = f["observables/increments"]
            inc = {k: g[k]["value"][()].tolist() for k in ("tau", "phi", "z", "pn", "L", "strain")}
        json.dump(inc, open(cache, "w"))
        return inc
    if os.path.exists(cache):
        return json.load(open(cache))
    return None


rows, samples = [], []
for f in sorted(glob.glob(os.path.join(res, "S*-k*-s*.json"))):
    if f.endswith("-analysis.json") or f.endswith("-increments.json"):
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
    # A crystal "held" τ only if an equilibrated increment was crystallised (summarizeStatic).
    held = [r for r in log if r["crystallised"] and r["equilibrated"]]
    d["mu_stat_crystal"] = d["tau_max"] if held else None
    rejam = [r["tau"] for r in log if r["equilibrated"] and r["flowed"]]
    cryst = next((r["tau"] for r in log if r["crystallised"]), None)
    last = log[-1]
    inc = increments(name)
    if inc is None and d.get("phi_curve"):  # run file gone: Φ(τ) from the static JSON, no p_n
        inc = {"tau": [t for t, _ in d["phi_curve"]], "phi": [v for _, v in d["phi_curve"]], "pn": None}
    # Φ range and p_n at τ_max of the random packing (the increment where tau == mu_stat).
    phi_rng, pn_at = None, None
    if inc:
        rnd = [i for i, t in enumerate(inc["tau"]) if t <= d["mu_stat"] + 1e-9]
        if rnd:
            phi_rng = (min(inc["phi"][i] for i in rnd), max(inc["phi"][i] for i in rnd))
            pn_at = [100 * inc["pn"][rnd[-1]][m] for m in PN_INDEX] if inc.get("pn") else None
    samples.append(dict(n=n, kappa=kappa, seed=seed, mu=d["mu_stat"], first=d["mu_first_flow"], inc=inc, pn=pn_at,
                        crystal=cryst))
    fail = "τ = %.3f: %s (%d steps, strain %.1f)" % (last["tau"], last["failure"].split(":")[0] or "—", last["steps"],
                                                      last["strain"])
    rows.append((n, kappa, seed, d["mu_stat"], d["mu_first_flow"], ", ".join("%.3f" % t for t in rejam) or "none",
                 ("at τ = %.3f, held to %.3f" % (cryst, d["mu_stat_crystal"]) if d["mu_stat_crystal"] is not None
                  else "in the failing flow at τ = %.3f" % cryst) if cryst is not None else "no", fail,
                 "%.5f–%.5f" % phi_rng if phi_rng else "—", d["_wall_seconds_last_leg"] / 60))

print("| N | κ | seed | μ_stat | μ_first_flow | re-jammed at τ | crystallised | failing increment | Φ over the random increments | wall (last leg) |")
print("|---|---|---|---|---|---|---|---|---|---|")
for r in rows:
    print("| %d | %d | %d | **%.3f** | %.3f | %s | %s | %s | %s | %.0f min |" % r)

by_n = {}
for s in samples:
    by_n.setdefault(s["n"], []).append(s["mu"])
d100 = d_top_percentile()
print()
print("| N | samples | ⟨μ_stat⟩ ± s.e.m. | SD | paper (Table VII) ⟨μ_stat⟩, SD | D runs' μ*,100 (I = 0.0032) |")
print("|---|---|---|---|---|---|")
stats = {}
for n in sorted(by_n):
    v = by_n[n]; m = sum(v) / len(v)
    sd = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1)) if len(v) > 1 else float("nan")
    stats[n] = (m, sd / math.sqrt(len(v)) if len(v) > 1 else float("nan"), len(v))
    print("| %d | %d | %.3f ± %s | %s | %.3f, %.3f | %s |" % (
        n, len(v), m, "%.3f" % stats[n][1] if len(v) > 1 else "—", "%.3f" % sd if len(v) > 1 else "—",
        *PAPER_T7.get(n, (float("nan"),) * 2), "%.4f" % d100[n] if n in d100 else "—"))

# Eq. 20 on the samples (each sample one point; least squares in x = N^(-1/2)).
xs = [s["n"] ** -0.5 for s in samples]; ys = [s["mu"] for s in samples]
fit = None
if len(set(xs)) >= 2 and len(xs) >= 3:
    npts = len(xs); mx = sum(xs) / npts; my = sum(ys) / npts
    sxx = sum((x - mx) ** 2 for x in xs); sxy = sum((x - mx) * (y - my) for x, y in zip(xs, ys))
    dd = sxy / sxx; mu_inf = my - dd * mx
    resid = sum((y - mu_inf - dd * x) ** 2 for x, y in zip(xs, ys)) / (npts - 2)
    fit = (mu_inf, math.sqrt(resid * (1 / npts + mx * mx / sxx)), dd, math.sqrt(resid / sxx), npts)
    print()
    print("Eq. 20 fit on %d samples (sizes %s): μ∞ = %.3f ± %.3f, d = %.2f ± %.2f (paper μ∞ = %.3f ± %.3f, d = %.2f ± %.2f)"
          % (npts, ", ".join(str(n) for n in sorted(by_n)), fit[0], fit[1], fit[2], fit[3], *PAPER_EQ20))

# Table VIII S rows: p_n at τ_max of the random packings, averaged per κ.
print()
print("| p_n at τ_max (%) | samples | " + " | ".join("p%d" % m for m in PN_INDEX) + " |")
print("|---|---|" + "---|" * len(PN_INDEX))
for kappa in sorted({s["kappa"] for s in samples}):
    pns = [s["pn"] for s in samples if s["kappa"] == kappa and s["pn"]]
    if pns:
        mean = [sum(p[m] for p in pns) / len(pns) for m in range(len(PN_INDEX))]
        print("| ours, κ = %d | %d | " % (kappa, len(pns)) + " | ".join("%.1f" % v for v in mean) + " |")
    if kappa in PAPER_T8_S:
        print("| paper S, κ = %d (N = 4000) | 5 | " % kappa +
              " | ".join("%.1f ± %.1f" % (v, e) for v, e in zip(PAPER_T8_S[kappa], PAPER_T8_S_ERR[kappa])) + " |")

if figures:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    plt.rcParams.update({"font.size": 13})
    fig, ax = plt.subplots(figsize=(7, 5))
    X = [0, 1 / math.sqrt(200)]
    ax.plot(X, [PAPER_EQ20[0] + PAPER_EQ20[2] * x for x in X], "k-", lw=1, label="paper Eq. 20")
    ax.errorbar([n ** -0.5 for n in PAPER_T7], [v[0] for v in PAPER_T7.values()], yerr=[v[1] for v in PAPER_T7.values()],
                fmt="ks", mfc="none", capsize=4, label="paper Table VII (mean, SD)")
    for kappa, mk in ((39000, "o"), (8400, "^")):
        sel = [s for s in samples if s["kappa"] == kappa]
        ax.plot([s["n"] ** -0.5 for s in sel], [s["mu"] for s in sel], mk, color="tab:blue", alpha=0.6,
                label="ours, κ = %d (samples)" % kappa)
    ax.errorbar([n ** -0.5 for n in stats], [stats[n][0] for n in stats],
                yerr=[0 if math.isnan(stats[n][1]) else stats[n][1] for n in stats], fmt="D", color="tab:red",
                capsize=4, label="ours, mean ± s.e.m.")
    if fit:
        ax.plot(X, [fit[0] + fit[2] * x for x in X], "--", color="tab:red", lw=1, label="ours, Eq. 20 fit")
    if d100:
        ax.plot([n ** -0.5 for n in d100], list(d100.values()), "x", color="tab:green", ms=10, mew=2,
                label="ours, D μ*,100 (I = 0.0032)")
    ax.set_xlabel("N$^{-1/2}$"); ax.set_ylabel("μ_stat")
    ax.set_xlim(0, 0.07); ax.set_ylim(0.05, 0.3)
    ax.set_title("Fig. 10: μ_stat against N (procedure S, paper's protocol)")
    ax.legend(fontsize=9, loc="lower right")
    fig.tight_layout(); fig.savefig(os.path.join(res, "fig10.png"), dpi=110)
    fig, ax = plt.subplots(figsize=(7, 5))
    for s in samples:
        if s["inc"]:
            ax.plot(s["inc"]["tau"], s["inc"]["phi"], ".-", lw=1, ms=3,
                    label="N = %d, κ = %d, seed %d" % (s["n"], s["kappa"], s["seed"]))
            if s["crystal"] is not None:
                ax.axvline(s["crystal"], color=ax.lines[-1].get_color(), ls=":", lw=1)
    ax.set_xlabel("τ / P"); ax.set_ylabel("Φ")
    ax.set_title("Fig. 11: Φ over the increments (dotted: crystallised)")
    ax.legend(fontsize=8)
    fig.tight_layout(); fig.savefig(os.path.join(res, "fig11.png"), dpi=110)
    print("\nfigures: %s, %s" % (os.path.join(res, "fig10.png"), os.path.join(res, "fig11.png")), file=sys.stderr)
