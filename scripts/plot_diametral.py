#!/usr/bin/python3
"""Plots of a diametral_compression run: the normalised stresses next to the closed form.

usage: /usr/bin/python3 scripts/plot_diametral.py OUT_DIR [PREFIX]

All stresses are normalised, sigma* = sigma pi R h / F (h the thickness the 2D run is
normalised by). Reads OUT_DIR/profile_x.csv, profile_y.csv, summary.json and, when it is
there, stress.vtp (written by the diametral_compression executable), and writes into
OUT_DIR (or as PREFIX_NAME.png when PREFIX is given, e.g. docs/img/dc_2d):

- profile_x.png, profile_y.png: sigma_xx* and sigma_yy* along y = 0 and along x = 0, the
  DEM's halo reading beside the closed form (Hondros, or the ring with a hole), the same
  averaged over the halo, the point-load field, and the DEM's Michell fit over the region
  it was fitted on (the columns sigma_xx_fit, sigma_yy_fit; files written before those
  columns show the fit's centre or hole-edge reading from summary.json only; the fit is
  made for the centre or the hole's edge and swings near its outer radius). A halo that
  held no particle (halo_particles 0) reads 0 in the CSV: it is left out, not drawn as 0.
- field.png: sigma_xx*, sigma_yy* and the largest principal stress sigma_1* of every
  particle (the halo stress where stress.vtp carries it, else the particle's own Zhou
  stress), the particles drawn as circles of their radius; in 3D those of the middle slab
  |z| <= one mean diameter. Diverging colours centred on 0, limited to the 1st and 99th
  percentiles.
- after a run with --to-failure: fracture_curve.png (force and energies against the
  platen displacement) and cracks.png (the broken beams, coloured by the time they broke,
  over the particles in grey; in 3D the beams of |z| <= h/4 over the middle slab).
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import EllipseCollection, LineCollection  # noqa: E402
from matplotlib.colors import TwoSlopeNorm  # noqa: E402

STAR = r"\,\pi R h / F"


def load(path):
    return np.genfromtxt(path, delimiter=",", names=True)


def out_name(out, prefix, name):
    return (prefix + "_" if prefix else os.path.join(out, "")) + name


def sym(comp):
    return {"sigma_xx": r"\sigma_{xx}^*", "sigma_yy": r"\sigma_{yy}^*", "sigma_1": r"\sigma_1^*"}[comp]


def star_label(comp):
    """The axis label that defines the normalised stress."""
    return f"${sym(comp)} = {sym(comp)[:-2]}{STAR}$"


def column(t, name):
    return np.asarray(t[name], float) if name in t.dtype.names else None


def plot_profile(out, prefix, axis, summary):
    t = load(os.path.join(out, f"profile_{axis}.csv"))
    names = t.dtype.names
    u = np.asarray(t[names[0]], float)
    lam = summary.get("lambda", 0.0)
    main = "sigma_yy" if axis == "x" else "sigma_xx"
    empty = column(t, "halo_particles")
    empty = empty == 0 if empty is not None else np.zeros(u.size, bool)  # an empty halo reads 0: no data
    if lam > 0:  # break the lines across the hole
        k = int(np.searchsorted(u, 0.0))
        u = np.concatenate([u[:k], [np.nan], u[k:]])
        empty = np.concatenate([empty[:k], [True], empty[k:]])

    def col(name):
        c = column(t, name)
        if c is None:
            return None
        if lam > 0:
            c = np.concatenate([c[:k], [np.nan], c[k:]])
        return c

    fig, axes = plt.subplots(1, 2, figsize=(11.5, 4.3))
    where = "y = 0" if axis == "x" else "x = 0"
    theory_label = "ring (Michell series)" if lam > 0 else f"Hondros, alpha = {summary.get('alpha', 0):.3f} rad"
    for ax, comp in zip(axes, ("sigma_xx", "sigma_yy")):
        dem, th, thh, pl, fit = (col(comp + s) for s in ("_dem", "_theory", "_theory_halo", "_point_loads", "_fit"))
        shown = []
        if th is not None:
            ax.plot(u, th, "-", color="k", lw=1.4, label=theory_label)
            shown.append(th)
        if thh is not None:
            ax.plot(u, thh, "--", color="tab:blue", lw=1.2, label="same, averaged over the halo")
        if pl is not None and lam == 0:
            ax.plot(u, pl, ":", color="gray", lw=1.0, label="point loads (paper eq. 7)")
        if fit is not None and np.isfinite(fit).any():
            r_out = summary.get("fit_outer_radius", float("nan")) / summary["R"]
            ax.plot(u, fit, "-", color="tab:green", lw=2.0, alpha=0.8,
                    label=f"DEM, Michell fit ({summary.get('fit_modes', '?')} modes, r <= {r_out:.2g} R)")
        elif "fit_outer_radius" in summary:  # older files: the fit's reading only
            pts = fit_readings(summary, axis, comp)
            if pts:
                ax.plot(*zip(*pts), "D", color="tab:green", ms=6, label="DEM, Michell fit (summary.json)")
        if dem is not None:
            d = np.where(empty, np.nan, dem)
            n_empty = int(np.sum(empty & np.isfinite(u)))
            left_out = f" ({n_empty} empty halo{'s' if n_empty > 1 else ''} left out)" if n_empty else ""
            ax.plot(u, d, "o", ms=3.5, color="tab:red", label="DEM, halo estimator" + left_out)
            shown.append(d)
        if not shown:
            ax.text(0.5, 0.5, f"no {comp} columns in profile_{axis}.csv", ha="center", va="center", transform=ax.transAxes)
        else:
            vals = np.concatenate(shown)
            lo, hi = np.nanpercentile(vals, [2, 98])
            pad = 0.15 * (hi - lo + 1e-9)
            ax.set_ylim(lo - pad, hi + pad)
            ax.legend(fontsize=7)
        if lam > 0:
            for s in (-lam, lam):
                ax.axvline(s, color="0.8", lw=0.8)
        ax.axhline(0, color="0.85", lw=0.6, zorder=0)
        ax.set_xlabel(("x" if axis == "x" else "y") + f" / R, along {where}")
        ax.set_ylabel(star_label(comp))
        ax.set_xlim(-1, 1)
        ax.grid(alpha=0.3)
    fig.suptitle(
        f"{summary['dim']}D, {summary['particles']} particles, lambda = {lam:g}, "
        f"R_h = {summary['halo_ratio']:g} {summary['halo_ratio_of']}; along {where}",
        fontsize=9,
    )
    fig.tight_layout()
    name = out_name(out, prefix, f"profile_{axis}.png")
    fig.savefig(name, dpi=130)
    plt.close(fig)
    return name


def fit_readings(summary, axis, comp):
    """The Michell fit's readings that summary.json holds, as (position / R, sigma*) on this
    profile: the centre without a hole, K0 = sigma_yy*(+-a, 0) and K1 = -sigma_xx*(0, +-a)
    with one."""
    lam = summary.get("lambda", 0.0)
    if lam == 0:
        v = summary.get(comp + "_center_fit")
        return [(0.0, v)] if v is not None else []
    if axis == "x" and comp == "sigma_yy" and "K0_fit" in summary:
        return [(-lam, summary["K0_fit"]), (lam, summary["K0_fit"])]
    if axis == "y" and comp == "sigma_xx" and "K1_fit" in summary:
        return [(-lam, -summary["K1_fit"]), (lam, -summary["K1_fit"])]
    return []


def read_particles(path, summary):
    """Positions / R, radii / R and the normalised stress tensors (n x 3 x 3) of stress.vtp,
    with the name of the estimator; None without the file or VTK's reader."""
    if not os.path.exists(path):
        return None
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    try:
        import vtp_reader
    except SystemExit as e:  # the reader exits naming the package it lacks
        print(f"  (no field plots: {e})")
        return None
    d = vtp_reader.read(path)
    pd = d.GetPointData()
    R = summary["R"]
    x = vtp_reader.vtk_to_numpy(d.GetPoints().GetData()) / R
    r = vtp_reader.vtk_to_numpy(pd.GetArray("radius")) / R
    which = "halo_stress_star" if pd.GetArray("halo_stress_star") is not None else "zhou_stress_star"
    s = vtp_reader.vtk_to_numpy(pd.GetArray(which)).reshape(-1, 3, 3)
    p = pd.GetArray(which + "_principal")
    s1 = vtp_reader.vtk_to_numpy(p)[:, 0] if p is not None else None
    return x, r, s, s1, which


def middle_slab(x, summary):
    """The particles drawn in a plane figure: all in 2D, |z| <= one mean diameter in 3D."""
    if summary["dim"] == 2:
        return np.ones(len(x), bool), ""
    d = summary["mean_diameter"] / summary["R"]
    return np.abs(x[:, 2]) <= d, f"; |z| <= {summary['mean_diameter'] * 1e3:.2g} mm (one mean diameter)"


def circles(ax, x, r, **kw):
    c = EllipseCollection(2 * r, 2 * r, np.zeros_like(r), units="xy", offsets=x[:, :2],
                          offset_transform=ax.transData, **kw)
    ax.add_collection(c)
    return c


def diverging_norm(v):
    lo, hi = np.nanpercentile(v, [1, 99])
    if lo < 0 < hi:
        return TwoSlopeNorm(vcenter=0.0, vmin=lo, vmax=hi)
    m = max(abs(lo), abs(hi), 1e-12)
    return TwoSlopeNorm(vcenter=0.0, vmin=-m, vmax=m)


def disc_outline(ax, lam):
    th = np.linspace(0, 2 * np.pi, 400)
    ax.plot(np.cos(th), np.sin(th), "-", color="0.4", lw=0.7)
    if lam > 0:
        ax.plot(lam * np.cos(th), lam * np.sin(th), "-", color="0.4", lw=0.7)


def plot_field(out, prefix, summary, parts):
    x, r, s, s1, which = parts
    keep, slab = middle_slab(x, summary)
    x, r, s = x[keep], r[keep], s[keep]
    if s1 is None:
        s1 = np.linalg.eigvalsh(s if summary["dim"] == 3 else s[:, :2, :2])[:, -1]
    else:
        s1 = s1[keep]
    fields = (("sigma_xx", s[:, 0, 0]), ("sigma_yy", s[:, 1, 1]), ("sigma_1", s1))
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.9))
    for ax, (comp, v) in zip(axes, fields):
        c = circles(ax, x, r, cmap="RdBu_r", norm=diverging_norm(v), linewidths=0)
        c.set_array(v)
        disc_outline(ax, summary.get("lambda", 0.0))
        fig.colorbar(c, ax=ax, shrink=0.85, label=star_label(comp))
        ax.set_aspect("equal")
        ax.set_xlim(-1.05, 1.05)
        ax.set_ylim(-1.05, 1.05)
        ax.set_xlabel("x / R (loading axis)")
        ax.set_ylabel("y / R")
        ax.set_title(f"${sym(comp)}$", fontsize=10)
    est = "halo stress at each particle" if which.startswith("halo") else "each particle's own (Zhou) stress"
    fig.suptitle(f"{summary['dim']}D, {summary['particles']} particles, lambda = {summary.get('lambda', 0):g}: "
                 f"{est} in the solved static state (stress.vtp {which}){slab};\ncolours centred on 0, "
                 "1st to 99th percentile", fontsize=9)
    fig.tight_layout()
    name = out_name(out, prefix, "field.png")
    fig.savefig(name, dpi=130)
    plt.close(fig)
    return name


def plot_fracture(out, prefix, summary, parts):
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
    curve = out_name(out, prefix, "fracture_curve.png")
    fig.savefig(curve, dpi=130)
    plt.close(fig)

    b = np.atleast_1d(load(os.path.join(out, "broken_bonds.csv")))
    fig, ax = plt.subplots(figsize=(6.4, 5.6))
    lam = summary.get("lambda", 0.0)
    slab = ""
    if parts is not None:
        x, r = parts[0], parts[1]
        keep, slab = middle_slab(x, summary)
        circles(ax, x[keep], r[keep], facecolors="0.85", edgecolors="0.6", linewidths=0.3)
    disc_outline(ax, lam)
    if b.size > 0 and b.dtype.names and "time" in b.dtype.names:
        keep = np.abs(b["z"]) <= h / 4 if "z" in b.dtype.names else np.ones(b.size, bool)
        bt = 1e6 * b["time"][keep]
        if parts is not None and "i" in b.dtype.names:  # each broken beam from particle to particle
            x = parts[0]
            seg = np.stack([x[b["i"][keep].astype(int), :2], x[b["j"][keep].astype(int), :2]], axis=1)
            lc = LineCollection(seg, cmap="viridis", linewidths=1.6)
            lc.set_array(bt)
            ax.add_collection(lc)
            sc = lc
        else:
            sc = ax.scatter(b["x"][keep] / R, b["y"][keep] / R, c=bt, s=2, cmap="viridis")
        fig.colorbar(sc, ax=ax, shrink=0.85, label="time of failure (us)")
        first = np.argsort(b["time"])[: max(1, b.size // 100)]
        ax.plot(b["x"][first] / R, b["y"][first] / R, "x", color="tab:red", ms=5, mew=1.5, label="first 1 % to break")
        ax.legend(fontsize=8, loc="upper right")
    ax.set_aspect("equal")
    ax.set_xlim(-1.05, 1.05)
    ax.set_ylim(-1.05, 1.05)
    ax.set_xlabel("x / R (loading axis)")
    ax.set_ylabel("y / R")
    n = summary.get("broken_bonds", b.size)
    if summary["dim"] == 3:
        title = (f"broken beams: {n}, those of |z| <= h/4 drawn,\nover the particles of "
                 f"|z| <= {summary['mean_diameter'] * 1e3:.2g} mm (one mean diameter)")
    else:
        title = f"broken beams: {n}, from particle to particle"
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    cracks = out_name(out, prefix, "cracks.png")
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
    parts = read_particles(os.path.join(out, "stress.vtp"), summary)
    if parts is not None:
        print("  plot        ", plot_field(out, prefix, summary, parts))
    if os.path.exists(os.path.join(out, "fracture_curve.csv")) and os.path.exists(os.path.join(out, "broken_bonds.csv")):
        for name in plot_fracture(out, prefix, summary, parts):
            print("  plot        ", name)
    return 0


if __name__ == "__main__":
    sys.exit(main())
