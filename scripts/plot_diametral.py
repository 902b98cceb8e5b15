#!/usr/bin/python3
"""Plots of a diametral_compression run: the normalised profiles next to the closed form.

usage: /usr/bin/python3 scripts/plot_diametral.py OUT_DIR [PREFIX]

Reads OUT_DIR/profile_x.csv, profile_y.csv and summary.json (written by the
diametral_compression executable) and writes OUT_DIR/profile_x.png, profile_y.png
(or PREFIX_profile_x.png, ... when PREFIX is given, e.g. docs/img/dc_2d).
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def load(path):
    return np.genfromtxt(path, delimiter=",", names=True)


def plot_profile(out, prefix, axis, summary):
    t = load(os.path.join(out, f"profile_{axis}.csv"))
    names = t.dtype.names
    u = t[names[0]]
    lam0 = summary.get("lambda", 0.0)
    if lam0 > 0:  # break the lines across the hole
        k = int(np.searchsorted(u, 0.0))
        t = np.concatenate([t[:k], np.array([tuple([np.nan] * len(names))], dtype=t.dtype), t[k:]])
        u = t[names[0]]
    comp = "sigma_yy" if axis == "x" else "sigma_xx"
    sym = r"\sigma_{yy}^*" if axis == "x" else r"\sigma_{xx}^*"
    lam = summary.get("lambda", 0.0)
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    theory_label = "ring (Michell series)" if lam > 0 else f"Hondros, alpha = {summary.get('alpha', 0):.3f}"
    dense = np.linspace(u.min(), u.max(), 400)
    ax.plot(u, t[comp + "_theory"], "-", color="k", lw=1.4, label=theory_label)
    ax.plot(u, t[comp + "_theory_halo"], "--", color="tab:blue", lw=1.2, label="same, averaged over the halo")
    if lam == 0:
        ax.plot(u, t[comp + "_point_loads"], ":", color="gray", lw=1.0, label="point loads (paper eq. 7)")
    ax.plot(u, t[comp + "_dem"], "o", ms=3.5, color="tab:red", label="DEM, halo estimator")
    if lam > 0:
        for s in (-lam, lam):
            ax.axvline(s, color="0.8", lw=0.8)
    ax.set_xlabel(("x" if axis == "x" else "y") + " / R")
    ax.set_ylabel(f"${sym}$")
    ax.set_xlim(-1, 1)
    where = "y = 0" if axis == "x" else "x = 0"
    ax.set_title(
        f"{summary['dim']}D, {summary['particles']} particles, lambda = {lam:g}, "
        f"R_h = {summary['halo_ratio']:g} {summary['halo_ratio_of']}; along {where}",
        fontsize=9,
    )
    lo, hi = np.nanpercentile(np.concatenate([t[comp + "_theory"], t[comp + "_dem"]]), [2, 98])
    pad = 0.15 * (hi - lo + 1e-9)
    ax.set_ylim(lo - pad, hi + pad)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    name = (prefix + "_" if prefix else os.path.join(out, "")) + f"profile_{axis}.png"
    fig.savefig(name, dpi=130)
    plt.close(fig)
    del dense
    return name


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    out = sys.argv[1]
    prefix = sys.argv[2] if len(sys.argv) > 2 else ""
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    for axis in ("x", "y"):
        print("  plot        ", plot_profile(out, prefix, axis, summary))
    return 0


if __name__ == "__main__":
    sys.exit(main())
