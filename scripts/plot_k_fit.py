#!/usr/bin/python3
"""K0 and K1 from the Michell fit against lambda, beside the ring solution: one series per
LABEL=GLOB (JSON summaries of the main job; runs at the same lambda are averaged, the
error bar is the sd of one run). Run with Debian's /usr/bin/python3.

usage: plot_k_fit.py PNG LABEL=GLOB [LABEL=GLOB ...]
e.g.   plot_k_fit.py docs/img/k_fit_vs_lambda.png \\
         "2D, 20,000 discs=build/release/k_seeds/n20000_fit_l*.json" \\
         "3D, 300,000 spheres=build/release/lambda_sweep/d3_n300000_l*.json"
"""
import collections
import glob
import json
import os
import statistics as st
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

png, series = sys.argv[1], sys.argv[2:]
if not series:
    sys.exit(__doc__)
fig, ax = plt.subplots(1, 2, figsize=(10, 4))
theory = {}
markers = "osD^v"
for m, spec in enumerate(series):
    label, pattern = spec.split("=", 1)
    by = collections.defaultdict(list)
    for f in glob.glob(pattern):
        with open(f) as fh:
            d = json.load(fh)
        if "K0_fit" in d:
            by[d["lambda"]].append(d)
            theory[d["lambda"]] = (d["K0_theory"], d["K1_theory"])
    if not by:
        sys.exit(f"no runs with K0_fit match {pattern}")
    lam = sorted(by)
    for i, k in enumerate(("K0", "K1")):
        mean = [st.mean(d[k + "_fit"] for d in by[x]) for x in lam]
        sd = [st.stdev([d[k + "_fit"] for d in by[x]]) if len(by[x]) > 1 else 0 for x in lam]
        n = max(len(v) for v in by.values())
        ax[i].errorbar([x + 0.004 * m for x in lam], mean, yerr=sd, fmt=markers[m % len(markers)], capsize=3,
                       label=f"DEM, Michell fit: {label}" + (f" ({n} seeds, sd of one run)" if n > 1 else ""))
lt = sorted(theory)
for i, k in enumerate(("K0", "K1")):
    ax[i].plot(lt, [theory[x][i] for x in lt], "k-", label="ring (point value)")
    ax[i].plot(lt, [0.9 * theory[x][i] for x in lt], "k:", lw=0.8, label="ring +- 10 %")
    ax[i].plot(lt, [1.1 * theory[x][i] for x in lt], "k:", lw=0.8)
    ax[i].set_xlabel("lambda = a / R")
    ax[i].set_ylabel(k)
    ax[i].grid(alpha=0.3)
    ax[i].legend(fontsize=8)
fig.suptitle("Stress concentration at the hole from the Michell fit of the whole annulus", fontsize=9)
fig.tight_layout()
os.makedirs(os.path.dirname(png) or ".", exist_ok=True)
fig.savefig(png, dpi=110)
print(png)
