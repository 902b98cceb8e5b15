#!/usr/bin/python3
"""Plots of a diametral_compression run: the normalised profiles next to the closed form.

usage: /usr/bin/python3 scripts/plot_diametral.py OUT_DIR [PREFIX]

Reads OUT_DIR/profile_x.csv, profile_y.csv and summary.json (written by the
diametral_compression executable) and writes OUT_DIR/profile_x.png, profile_y.png
(or PREFIX_profile_x.png, ... when PREFIX is given, e.g. docs/img/dc_2d). After a run
with --to-failure it also writes fracture_curve.png (force and energies against the
platen displacement) and cracks.png (the broken beams in the x-y plane, coloured by the
time they broke; in 3D the beams of the middle half of the height).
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


def plot_fracture(out, prefix, summary):
    c = load(os.path.join(out, "fracture_curve.csv"))
    R, h = summary["R"], summary["h"]
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    d = 1e6 * c["delta"]
    ax[0].plot(d, c["F"], "-", color="k")
    k = int(np.argmax(c["F"]))
    ax[0].plot(d[k], c["F"][k], "o", color="tab:red", label=f"F_max = {c['F'][k]:.4g} N")
    ax[0].set_xlabel("platen displacement delta (um, each side)")
    ax[0].set_ylabel("F (N)")
    ax[0].legend(fontsize=8)
    ax[0].grid(alpha=0.3)
    for col, lab in (("W", "work W"), ("U", "elastic U"), ("K", "kinetic K"), ("D", "damped D"), ("E_broken", "broken E_b")):
        ax[1].plot(d, c[col], label=lab)
    ax[1].set_xlabel("platen displacement delta (um, each side)")
    ax[1].set_ylabel("energy (J)")
    ax[1].legend(fontsize=8)
    ax[1].grid(alpha=0.3)
    fig.suptitle(f"{summary['dim']}D, {summary['particles']} particles, lambda = {summary.get('lambda', 0):g}: "
                 f"sigma_t = F_max / (pi R h) = {summary.get('sigma_t', float('nan')):.4g} Pa", fontsize=9)
    fig.tight_layout()
    curve = (prefix + "_" if prefix else os.path.join(out, "")) + "fracture_curve.png"
    fig.savefig(curve, dpi=130)
    plt.close(fig)

    b = load(os.path.join(out, "broken_bonds.csv"))
    fig, ax = plt.subplots(figsize=(5.6, 5.2))
    th = np.linspace(0, 2 * np.pi, 400)
    ax.plot(np.cos(th), np.sin(th), "-", color="0.5", lw=0.8)
    lam = summary.get("lambda", 0.0)
    if lam > 0:
        ax.plot(lam * np.cos(th), lam * np.sin(th), "-", color="0.5", lw=0.8)
    if b.size > 0:
        b = np.atleast_1d(b)
        keep = np.abs(b["z"]) <= h / 4 if "z" in b.dtype.names else np.ones(b.size, bool)
        sc = ax.scatter(b["x"][keep] / R, b["y"][keep] / R, c=1e6 * b["time"][keep], s=2, cmap="viridis")
        fig.colorbar(sc, ax=ax, label="time of failure (us)")
        first = np.argsort(b["time"])[: max(1, b.size // 100)]
        ax.plot(b["x"][first] / R, b["y"][first] / R, "x", color="tab:red", ms=4, label="first 1 % to break")
        ax.legend(fontsize=8, loc="upper right")
    ax.set_aspect("equal")
    ax.set_xlim(-1.05, 1.05)
    ax.set_ylim(-1.05, 1.05)
    ax.set_xlabel("x / R (loading axis)")
    ax.set_ylabel("y / R")
    ax.set_title(f"broken beams: {summary.get('broken_bonds', b.size)}" + (" (|z| <= h/4 shown)" if summary["dim"] == 3 else ""),
                 fontsize=9)
    fig.tight_layout()
    cracks = (prefix + "_" if prefix else os.path.join(out, "")) + "cracks.png"
    fig.savefig(cracks, dpi=130)
    plt.close(fig)
    return curve, cracks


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
    if os.path.exists(os.path.join(out, "fracture_curve.csv")) and os.path.exists(os.path.join(out, "broken_bonds.csv")):
        for name in plot_fracture(out, prefix, summary):
            print("  plot        ", name)
    return 0


if __name__ == "__main__":
    sys.exit(main())
