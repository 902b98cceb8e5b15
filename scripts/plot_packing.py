#!/usr/bin/python3
"""Pictures of a 2D packing written by examples/03_packing (packing.txt).

usage: /usr/bin/python3 scripts/plot_packing.py OUT_DIR [IMG_PREFIX]
writes IMG_PREFIX_disc.png (discs coloured by Z, bonds as lines, zoom inset) and
IMG_PREFIX_Z.png (Z histogram). IMG_PREFIX defaults to docs/img/packing.
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import LineCollection, PatchCollection
from matplotlib.patches import Circle


def read(path):
    parts, bonds, section = [], [], None
    with open(path) as f:
        for line in f:
            if line.startswith("# dim"):
                dim = int(line.split()[2])
            elif line.startswith("# particles:"):
                section = "p"
            elif line.startswith("# bonds:"):
                section = "b"
            elif not line.startswith("#") and line.strip():
                (parts if section == "p" else bonds).append([float(v) for v in line.split()])
    p = np.array(parts)
    b = np.array(bonds, dtype=int).reshape(-1, 2)
    return dim, p[:, :dim], p[:, dim], b


def main():
    out = sys.argv[1]
    prefix = sys.argv[2] if len(sys.argv) > 2 else "docs/img/packing"
    dim, x, r, b = read(out + "/packing.txt")
    if dim != 2:
        sys.exit("plot_packing.py draws 2D packings")
    z = np.bincount(b.ravel(), minlength=len(r))
    R = np.max(np.hypot(x[:, 0], x[:, 1]) + r)

    fig, axes = plt.subplots(1, 2, figsize=(13, 6.2))
    for ax, zoom in zip(axes, (False, True)):
        if zoom:  # around the hole
            w = 0.25 * R
            sel = (np.abs(x[:, 0]) < w) & (np.abs(x[:, 1]) < w)
        else:
            sel = np.ones(len(r), bool)
        patches = [Circle(c, rr) for c, rr in zip(x[sel], r[sel])]
        pc = PatchCollection(patches, cmap="viridis", edgecolor="none")
        pc.set_array(np.clip(z[sel], 0, 9))
        pc.set_clim(0, 9)
        ax.add_collection(pc)
        if zoom:
            keep = sel[b[:, 0]] & sel[b[:, 1]]
            segs = np.stack([x[b[keep, 0]], x[b[keep, 1]]], axis=1)
            ax.add_collection(LineCollection(segs, colors="k", linewidths=0.5))
            ax.set_xlim(-w, w)
            ax.set_ylim(-w, w)
            ax.set_title("zoom on the hole: bonds as lines")
        else:
            ax.set_xlim(-R, R)
            ax.set_ylim(-R, R)
            ax.set_title(f"{len(r)} discs, {len(b)} bonds, Z = {2 * len(b) / len(r):.3f}")
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
    fig.colorbar(pc, ax=axes, label="bonds per particle Z", shrink=0.8)
    fig.savefig(prefix + "_disc.png", dpi=110)

    fig, ax = plt.subplots(figsize=(6, 4))
    h = np.bincount(z)
    ax.bar(np.arange(len(h)), h / len(r) * 100, color="C0")
    ax.axvline(2 * len(b) / len(r), color="C3", ls="--", label=f"mean Z = {2 * len(b) / len(r):.3f}")
    ax.set_xlabel("bonds per particle Z")
    ax.set_ylabel("particles (%)")
    ax.set_title(f"Z histogram; fewer than 3 bonds: {np.mean(z < 3) * 100:.2f} %")
    ax.legend()
    fig.tight_layout()
    fig.savefig(prefix + "_Z.png", dpi=110)


if __name__ == "__main__":
    main()
