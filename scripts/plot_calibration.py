#!/usr/bin/python3
"""Curves, fits and tables of the calibration sweep (examples/04_calibration --sweep).

usage: /usr/bin/python3 scripts/plot_calibration.py RUN_DIR [IMG_PREFIX]

Reads RUN_DIR/sweep3d_20k.csv and RUN_DIR/sweep2d_20k.csv (one line per test) and, when
present, RUN_DIR/conv_N_SEED.json (convergence runs). Writes IMG_PREFIX_nu.png (nu_M
against r_mu) and IMG_PREFIX_E.png (E_M / E_mu against r_mu), each with the mean over
seeds, a +-2 standard deviation band, every seed as a dot and the fitted polynomial;
prints the table rows for reference_table.hpp, the fit coefficients and residuals (the
same fits as calibration::fit_table) and the convergence table in Markdown.
"""
import collections
import glob
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def load(path):
    """{(r_mu, E_mu): {seed: (mean nu over axes, mean E_ratio over axes)}}"""
    rows = collections.defaultdict(lambda: collections.defaultdict(list))
    with open(path) as f:
        head = f.readline().strip().split(",")
        for line in f:
            d = dict(zip(head, line.strip().split(",")))
            rows[(float(d["r_mu"]), float(d["E_mu"]))][float(d["seed"])].append((float(d["nu_M"]), float(d["E_ratio"])))
    out = {}
    for k, seeds in rows.items():
        out[k] = {s: tuple(np.mean(v, axis=0)) for s, v in seeds.items()}
    return out


def fits(r, nu, h):
    A = np.vander(nu, 4, increasing=True)
    f = np.linalg.lstsq(A, r, rcond=None)[0]
    B = np.stack([r**2, r**3, r**4], axis=1)
    hc = np.linalg.lstsq(B, h, rcond=None)[0]
    return f, hc


def main():
    run = sys.argv[1]
    prefix = sys.argv[2] if len(sys.argv) > 2 else "docs/img/calibration"
    fig_nu, ax_nu = plt.subplots(figsize=(6, 4.2))
    fig_E, ax_E = plt.subplots(figsize=(6, 4.2))
    for dim, color in ((3, "C0"), (2, "C1")):
        path = os.path.join(run, f"sweep{dim}d_20k.csv")
        if not os.path.exists(path):
            continue
        data = load(path)
        E_base = min(E for (_, E) in data)
        rs = sorted(r for (r, E) in data if E == E_base)
        stats = []
        print(f"// {dim}D rows {{r_mu, nu_M, nu_M_sd, E_M/E_mu, sd}}:")
        for r in rs:
            v = np.array(list(data[(r, E_base)].values()))
            sd = v.std(axis=0, ddof=1) if len(v) > 1 else np.zeros(2)
            stats.append((r, v[:, 0].mean(), sd[0], v[:, 1].mean(), sd[1]))
            print(f"      {{{r:.2f}, {v[:, 0].mean():.6f}, {sd[0]:.6f}, {v[:, 1].mean():.7f}, {sd[1]:.7f}}},")
            ax_nu.plot([r] * len(v), v[:, 0], ".", color=color, alpha=0.5, ms=4)
            ax_E.plot([r] * len(v), v[:, 1], ".", color=color, alpha=0.5, ms=4)
        s = np.array(stats)
        r, nu, nsd, h, hsd = s.T
        f, hc = fits(r, nu, h)
        ef = np.vander(nu, 4, increasing=True) @ f - r
        eh = (np.stack([r**2, r**3, r**4], axis=1) @ hc) / h - 1
        print(f"// {dim}D fit f: r = {' + '.join(f'{c:.5g} nu^{k}' for k, c in enumerate(f))}; "
              f"residual rms {np.sqrt(np.mean(ef**2)):.3g}, max {np.abs(ef).max():.3g} (r_mu)")
        print(f"// {dim}D fit h = E_M/E_mu = r^2 ({hc[0]:.5g} + {hc[1]:.5g} r + {hc[2]:.5g} r^2); "
              f"residual rms {np.sqrt(np.mean(eh**2)):.3g}, max {np.abs(eh).max():.3g} (relative)")
        print(f"// {dim}D achievable nu_M range [{nu.min():.4f}, {nu.max():.4f}]; seed scatter: nu sd {nsd.mean():.4f} "
              f"({100 * np.mean(nsd / nu):.2f} %), E ratio sd {100 * np.mean(hsd / h):.2f} % (mean over r)")
        # E proportional to E_mu
        for (rr, E), seeds in sorted(data.items()):
            if E != E_base:
                s0 = min(seeds)
                base = data[(rr, E_base)][s0][1]
                print(f"// {dim}D r_mu {rr}: E_mu {E:.4g} Pa gives E_M/E_mu {seeds[s0][1]:.6f} (E_mu 1e9: {base:.6f}, "
                      f"ratio {seeds[s0][1] / base:.6f})")
        label = f"{dim}D" + (" (phi 0.64, Z 7.5)" if dim == 3 else " plane stress (phi 0.82, Z 5)")
        ax_nu.fill_between(r, nu - 2 * nsd, nu + 2 * nsd, color=color, alpha=0.25, lw=0)
        ax_nu.plot(r, nu, "o", color=color, ms=4, label=label + ", mean +- 2 sd over 5 seeds")
        nn = np.linspace(nu.min(), nu.max(), 200)
        ax_nu.plot(np.vander(nn, 4, increasing=True) @ f, nn, "-", color=color, lw=1, label=f"{dim}D fit r = f(nu)")
        ax_E.fill_between(r, h - 2 * hsd, h + 2 * hsd, color=color, alpha=0.25, lw=0)
        ax_E.plot(r, h, "o", color=color, ms=4, label=label)
        rr = np.linspace(r.min(), r.max(), 200)
        ax_E.plot(rr, np.stack([rr**2, rr**3, rr**4], axis=1) @ hc, "-", color=color, lw=1, label=f"{dim}D fit 1/g(r)")
    ax_nu.set_xlabel("r_mu")
    ax_nu.set_ylabel("nu_M")
    ax_nu.grid(alpha=0.3)
    ax_nu.legend(fontsize=7)
    ax_nu.set_title("Poisson ratio of the packing vs beam radius")
    fig_nu.tight_layout()
    fig_nu.savefig(prefix + "_nu.png", dpi=120)
    ax_E.set_xlabel("r_mu")
    ax_E.set_ylabel("E_M / E_mu")
    ax_E.grid(alpha=0.3)
    ax_E.legend(fontsize=7)
    ax_E.set_title("Young's modulus of the packing / beam modulus")
    fig_E.tight_layout()
    fig_E.savefig(prefix + "_E.png", dpi=120)

    conv = collections.defaultdict(list)
    for p in glob.glob(os.path.join(run, "conv_*.json")):
        d = json.load(open(p))
        n = int(os.path.basename(p).split("_")[1])
        conv[n].append(d)
    if conv:
        print("\n| requested N | particles | samples | E_M / E_mu (mean, sd) | spread x/y/z | nu_M (mean, sd) | pack s | 3 tests s | wall s |")
        print("|---|---|---|---|---|---|---|---|---|")
        for n in sorted(conv):
            ds = conv[n]
            E = np.array([d["E_M"] / d["E_mu"] for d in ds])
            nu = np.array([d["nu_M"] for d in ds])
            spread = np.mean([max(d["E_M_axes"]) / min(d["E_M_axes"]) - 1 for d in ds])
            sd = lambda x: f"{x.std(ddof=1):.4f}" if len(x) > 1 else "-"
            print(f"| {n} | {int(np.mean([d['particles'] for d in ds]))} | {len(ds)} | {E.mean():.4f}, {sd(E)} | "
                  f"{100 * spread:.1f} % | {nu.mean():.4f}, {sd(nu)} | {np.mean([d['pack_seconds'] for d in ds]):.0f} | "
                  f"{np.mean([d['test_seconds'] for d in ds]):.0f} | {np.mean([d['wall_seconds'] for d in ds]):.0f} |")


if __name__ == "__main__":
    main()
