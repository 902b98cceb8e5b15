#!/usr/bin/python3
"""Tables and plots of the strength study (scripts/strength_sweep.sh, docs/strength.md).

    strength_table.py OUT_DIR PARTICLES

Reads OUT_DIR/lambda_n<N>_l<lambda>_s<seed>.json and OUT_DIR/weibull_n<N>_m<m>_s<seed>.json
(the main job's summaries), prints two Markdown tables and writes
docs/img/strength_vs_lambda.png and docs/img/strength_vs_weibull.png.

Strength against lambda: F_max and the first-failure load F_first, as seed means, over
those of the disc without a hole, beside 1 / K0 of the ring: the ratio if the tablet broke
when the tension at the hole's edge (K0, at P0 on the loading diameter) reached the
tension that breaks the disc without a hole at its centre (sigma_yy* = 1).
Each run's first broken beam is placed at the zones, the hole or the bulk.
Crack initiation (OUT_DIR/initiation_n<N>_l<lambda>_s<seed>.json, the local tensile
stress criterion, stopped after 10 broken beams): the same first-failure ratio, with the
place of the first break.
Weibull: the coefficient of variation of F_max and F_first over seeds against m (m = 0:
all beams equal, the scatter of the packing alone).
"""
import glob
import json
import math
import os
import re
import sys


def load(pattern, regex):
    runs = {}
    for path in sorted(glob.glob(pattern)):
        m = re.search(regex, os.path.basename(path))
        if not m:
            continue
        with open(path) as f:
            js = json.load(f)
        js["first_break"] = first_break(js, path)
        runs.setdefault(float(m.group(1)), []).append(js)
    return runs


def first_break(js, path_json):
    """Where the first beam broke: 'zone' (|x| > 0.8 R, at the loaded rim), 'hole' (within
    two mean diameters of the hole's edge) or 'bulk'; from the run's broken_bonds.csv."""
    csv_path = path_json[:-len(".json")] + ".d/broken_bonds.csv"
    try:
        with open(csv_path) as f:
            head = f.readline().strip().split(",")
            row = f.readline().strip().split(",")
    except OSError:
        return "?"
    if len(row) < 3:
        return "?"
    x, y = float(row[head.index("x")]), float(row[head.index("y")])
    R, a, d = js["R"], js["lambda"] * js["R"], js["mean_diameter"]
    if abs(x) > 0.8 * R:
        return "zone"
    if a > 0 and math.hypot(x, y) < a + 2 * d:
        return "hole"
    return "bulk"


def mean(xs):
    return sum(xs) / len(xs)


def sd(xs):
    if len(xs) < 2:
        return float("nan")
    mu = mean(xs)
    return math.sqrt(sum((x - mu) ** 2 for x in xs) / (len(xs) - 1))


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    out, n = sys.argv[1], sys.argv[2]
    lam = load(os.path.join(out, f"lambda_n{n}_l*_s*.json"), r"_l([0-9.]+)_s\d+\.json$")
    wei = load(os.path.join(out, f"weibull_n{n}_m*_s*.json"), r"_m([0-9.]+)_s\d+\.json$")
    ini = load(os.path.join(out, f"initiation_n{n}_l*_s*.json"), r"_l([0-9.]+)_s\d+\.json$")
    rows_i = {}
    if 0.0 in ini:
        f0 = mean([j["F_first"] for j in ini[0.0]])
        print(f"Crack initiation against lambda, local tensile stress criterion ({n} discs, alpha 0.17, "
              f"{len(ini[0.0])} seeds; ratios to lambda = 0)\n")
        print("| lambda | seeds | F_first (N) | sd | F_first / F_first(0) | 1 / K0 ring | ratio x K0 | first break (per seed) | wall (s) |")
        print("|---|---|---|---|---|---|---|---|---|")
        for l in sorted(ini):
            js = ini[l]
            Ff = [j["F_first"] for j in js]
            k0 = mean([j["K0_theory"] for j in js]) if l > 0 else 1.0
            rows_i[l] = mean(Ff) / f0
            print(f"| {l:g} | {len(js)} | {mean(Ff):.2f} | {sd(Ff):.2f} | {mean(Ff) / f0:.3f} | "
                  f"{(f'{1 / k0:.3f}' if l > 0 else '1')} | {mean(Ff) / f0 * k0:.2f} | "
                  f"{', '.join(j['first_break'] for j in js)} | {mean([j['wall_seconds'] for j in js]):.0f} |")
        print()
    rows_l = []
    if 0.0 in lam:
        F0 = mean([j["F_max"] for j in lam[0.0]])
        f0 = mean([j["F_first"] for j in lam[0.0]])
        print(f"Strength against lambda ({n} discs, {len(lam[0.0])} seeds; means over seeds, ratios to lambda = 0)\n")
        print("| lambda | seeds | F_max (N) | sd | F_max / F_max(0) | F_first (N) | F_first / F_first(0) | 1 / K0 ring | first break (per seed) | broken beams | worst balance | wall (s) |")
        print("|---|---|---|---|---|---|---|---|---|---|---|---|")
        for l in sorted(lam):
            js = lam[l]
            Fm = [j["F_max"] for j in js]
            Ff = [j["F_first"] for j in js]
            k0 = mean([j["K0_theory"] for j in js]) if l > 0 else float("nan")
            rows_l.append((l, mean(Fm) / F0, sd(Fm) / F0, mean(Ff) / f0, 1 / k0 if l > 0 else 1.0))
            inv0 = f"{1 / k0:.3f}" if l > 0 else "1"
            print(f"| {l:g} | {len(js)} | {mean(Fm):.2f} | {sd(Fm):.2f} | {mean(Fm) / F0:.3f} | {mean(Ff):.2f} | "
                  f"{mean(Ff) / f0:.3f} | {inv0} | {', '.join(j['first_break'] for j in js)} | {mean([j['broken_bonds'] for j in js]):.0f} | "
                  f"{max(j['energy_balance_error'] for j in js):.1e} | {mean([j['wall_seconds'] for j in js]):.0f} |")
        print()
    rows_w = []
    if wei:
        print(f"Strength scatter against the Weibull modulus m ({n} discs, lambda 0; m = 0: equal beams)\n")
        print("| m | seeds | F_max mean (N) | F_max CV | F_first mean (N) | F_first CV | first break at the zones | broken beams |")
        print("|---|---|---|---|---|---|---|---|")
        for m in sorted(wei, key=lambda x: (x == 0, x)):
            js = wei[m]
            Fm = [j["F_max"] for j in js]
            Ff = [j["F_first"] for j in js]
            rows_w.append((m, mean(Fm), sd(Fm) / mean(Fm), mean(Ff), sd(Ff) / mean(Ff)))
            print(f"| {'equal' if m == 0 else f'{m:g}'} | {len(js)} | {mean(Fm):.2f} | {sd(Fm) / mean(Fm):.3f} | "
                  f"{mean(Ff):.2f} | {sd(Ff) / mean(Ff):.3f} | {sum(j['first_break'] == 'zone' for j in js)} of {len(js)} | "
                  f"{mean([j['broken_bonds'] for j in js]):.0f} |")
        print()
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib missing: no plots (apt install python3-matplotlib)", file=sys.stderr)
        return
    os.makedirs("docs/img", exist_ok=True)
    if rows_l:
        fig, ax = plt.subplots(figsize=(5.5, 4))
        ls = [r[0] for r in rows_l]
        ax.errorbar(ls, [r[1] for r in rows_l], yerr=[0 if math.isnan(r[2]) else r[2] for r in rows_l], marker="o", capsize=3, label="F_max / F_max(0), beam criterion")
        ax.plot(ls, [r[3] for r in rows_l], "s--", label="F_first / F_first(0), beam criterion")
        if rows_i:
            li = sorted(rows_i)
            ax.plot(li, [rows_i[l] for l in li], "^-", color="C2", label="F_first / F_first(0), local criterion")
        ax.plot(ls, [r[4] for r in rows_l], "k:", label="1 / K0 (ring)")
        ax.set_xlabel("lambda = a / R")
        ax.set_ylabel("breaking load / without hole")
        ax.set_ylim(bottom=0)
        ax.legend(fontsize=8)
        ax.set_title(f"2D disc, {n} particles, seed means")
        fig.tight_layout()
        fig.savefig("docs/img/strength_vs_lambda.png", dpi=120)
    if rows_w:
        fig, ax = plt.subplots(figsize=(5.5, 4))
        ms = [r[0] for r in rows_w if r[0] > 0]
        ax.plot(ms, [r[2] for r in rows_w if r[0] > 0], "o-", label="CV of F_max")
        ax.plot(ms, [r[4] for r in rows_w if r[0] > 0], "s--", label="CV of F_first")
        eq = [r for r in rows_w if r[0] == 0]
        if eq:
            ax.axhline(eq[0][2], color="C0", ls=":", label="CV of F_max, equal beams")
        ax.set_xscale("log")
        ax.set_xlabel("Weibull modulus m of the beam strengths")
        ax.set_ylabel("coefficient of variation over seeds")
        ax.legend(fontsize=8)
        ax.set_title(f"2D disc, {n} particles, no hole")
        fig.tight_layout()
        fig.savefig("docs/img/strength_vs_weibull.png", dpi=120)


if __name__ == "__main__":
    main()
