#!/usr/bin/python3
"""Markdown table of scripts/micro_strength.sh: micro_strength_table.py OUT_DIR."""
import glob
import json
import os
import sys


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    rows = []
    for path in glob.glob(os.path.join(sys.argv[1], "*.json")):
        with open(path) as f:
            js = json.load(f)
        rows.append((js["dim"], js["particles_requested"], js["weibull_m"], js))
    rows.sort(key=lambda r: (r[0], r[2], r[1]))
    print("| dim | particles | beam strengths | seeds | sigma_peak / sigma_f per seed | mean | sd | CV | first failure / sigma_f | sigma_f for sigma_t = 1.5 MPa | wall (s) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for dim, n, m, js in rows:
        per = ", ".join(f"{x:.4f}" for x in js["peak_ratios"])
        strengths = "equal" if m == 0 else f"Weibull m = {m:g}"
        print(f"| {dim} | {n} | {strengths} | {len(js['peak_ratios'])} | {per} | {js['peak_ratio']:.4f} | "
              f"{js['peak_ratio_sd']:.4f} | {js['peak_ratio_sd'] / js['peak_ratio']:.3f} | {js['first_ratio']:.4f} | "
              f"{js['sigma_f'] / 1e6:.1f} MPa | {js['wall_seconds']:.0f} |")


if __name__ == "__main__":
    main()
