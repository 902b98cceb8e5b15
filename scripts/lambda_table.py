#!/usr/bin/python3
"""Table (markdown, on stdout) and plot of K0, K1 against lambda from the JSON summaries
written by scripts/lambda_sweep.sh. Run with Debian's /usr/bin/python3.

usage: lambda_table.py RUN_DIR NAME_PREFIX PNG
"""
import glob
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

run_dir, prefix, png = sys.argv[1:4]
runs = []
for f in glob.glob(os.path.join(run_dir, prefix + "*.json")):
    with open(f) as fh:
        runs.append(json.load(fh))
runs.sort(key=lambda d: d["lambda"])
if not runs:
    sys.exit(f"no runs {prefix}*.json in {run_dir}")


def at(d, key, x):
    r = d.get("halo_sweep_ratio", [])
    return d["halo_sweep_" + key][r.index(x)] if x in r else float("nan")


d0 = runs[0]
print(f"{d0['dim']}D, about {d0['particles']} particles, phi {d0['phi']:.2f}; K at R_h = 0.1 a "
      "(DEM / ring in brackets), and at R_h = 0.3 a against the ring averaged over that halo.")
print()
print("| lambda | a / d | particles in the 0.1 a halo | K0 | K1 | ring K0, K1 | ring over the 0.1 a halo | "
      "K0, K1 at 0.3 a | ring over the 0.3 a halo | wall (s) |")
print("|---|---|---|---|---|---|---|---|---|---|")
for d in runs:
    a_d = d["lambda"] * d["R"] / d["mean_diameter"]
    print(f"| {d['lambda']:g} | {a_d:.1f} | {int(d['K_halo_particles'][0])} "
          f"| {d['K0']:.2f} ({d['K0'] / d['K0_theory']:.2f}) | {d['K1']:.2f} ({d['K1'] / d['K1_theory']:.2f}) "
          f"| {d['K0_theory']:.2f}, {d['K1_theory']:.2f} | {d['K0_theory_halo']:.2f}, {d['K1_theory_halo']:.2f} "
          f"| {at(d, 'K0', 0.3):.2f}, {at(d, 'K1', 0.3):.2f} "
          f"| {at(d, 'K0_theory_halo', 0.3):.2f}, {at(d, 'K1_theory_halo', 0.3):.2f} | {d['wall_seconds']:.0f} |")

def table(intro, header, rows):
    """A markdown table after a blank line, its intro line and a blank line."""
    print()
    print(intro)
    print()
    print(header)
    print("|" + "---|" * (header.count("|") - 1))
    for r in rows:
        print(r)


lin = [d for d in runs if "K0_linear" in d]
if lin:
    table("Boundary-corrected (local linear) halo, R_h = 0.1 a and 0.2 a (DEM / ring point value in brackets; "
          "the ring seen through the same estimator beside it):",
          "| lambda | K0 at 0.1 a | K1 at 0.1 a | ring through it | K0 at 0.2 a | K1 at 0.2 a | ring through it |",
          [f"| {d['lambda']:g} | {d['K0_linear']:.2f} ({d['K0_linear'] / d['K0_theory']:.2f}) "
           f"| {d['K1_linear']:.2f} ({d['K1_linear'] / d['K1_theory']:.2f}) "
           f"| {d['K0_linear_theory_halo']:.2f}, {d['K1_linear_theory_halo']:.2f} "
           f"| {at(d, 'K0_linear', 0.2):.2f} ({at(d, 'K0_linear', 0.2) / d['K0_theory']:.2f}) "
           f"| {at(d, 'K1_linear', 0.2):.2f} ({at(d, 'K1_linear', 0.2) / d['K1_theory']:.2f}) "
           f"| {at(d, 'K0_linear_theory_halo', 0.2):.2f}, {at(d, 'K1_linear_theory_halo', 0.2):.2f} |" for d in lin])

fit = [d for d in runs if "K0_fit" in d]
if fit:
    table("Michell fit over a <= r <= r_out (stress/michell_fit.hpp; DEM / ring point value in brackets; "
          "the ring through the same fit beside it):",
          "| lambda | r_out / R | particles fitted | K0_fit | K1_fit | ring through the fit |",
          [f"| {d['lambda']:g} | {d['fit_outer_radius'] / d['R']:.2f} | {d['fit_particles']} "
           f"| {d['K0_fit']:.2f} ({d['K0_fit'] / d['K0_theory']:.3f}) "
           f"| {d['K1_fit']:.2f} ({d['K1_fit'] / d['K1_theory']:.3f}) "
           f"| {d['K0_fit_theory']:.2f}, {d['K1_fit_theory']:.2f} |" for d in fit])

lam = [d["lambda"] for d in runs]
fig, ax = plt.subplots(1, 2, figsize=(10, 4))
for i, k in enumerate(("K0", "K1")):
    ax[i].plot(lam, [d[k + "_theory"] for d in runs], "k-", label="ring (point value)")
    ax[i].plot(lam, [d[k + "_theory_halo"] for d in runs], "k--", label="ring over the 0.1 a halo")
    ax[i].plot(lam, [d[k] for d in runs], "o", color="tab:red", label="DEM, R_h = 0.1 a")
    ax[i].plot(lam, [at(d, k, 0.3) for d in runs], "s", color="tab:blue", mfc="none", label="DEM, R_h = 0.3 a")
    ax[i].plot(lam, [at(d, k + "_theory_halo", 0.3) for d in runs], ":", color="tab:blue", label="ring over the 0.3 a halo")
    if lin:
        ax[i].plot([d["lambda"] for d in lin], [d[k + "_linear"] for d in lin], "^", color="tab:green",
                   label="DEM, boundary-corrected, 0.1 a")
        ax[i].plot([d["lambda"] for d in lin], [d[k + "_linear_theory_halo"] for d in lin], "-.", color="tab:green",
                   label="ring through the boundary-corrected 0.1 a halo")
    if fit:
        ax[i].plot([d["lambda"] for d in fit], [d[k + "_fit"] for d in fit], "D", color="tab:purple",
                   label="DEM, Michell fit")
    ax[i].set_xlabel("lambda = a / R")
    ax[i].set_ylabel(k)
    ax[i].grid(alpha=0.3)
    ax[i].legend(fontsize=8)
fig.suptitle(f"{d0['dim']}D, about {d0['particles']} particles: stress concentration against hole size", fontsize=9)
fig.tight_layout()
os.makedirs(os.path.dirname(png) or ".", exist_ok=True)
fig.savefig(png, dpi=110)
print()
print(f"![K0 and K1 against lambda]({os.path.relpath(png, 'docs')})")
