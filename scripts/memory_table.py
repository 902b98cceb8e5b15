#!/usr/bin/python3
"""Runs the main job over particle counts, dimensions and solvers and prints the table of
docs/performance.md, "Memory": the peak resident memory each run measured against the
estimate it was admitted on (scenes/memory_estimate.hpp). Each run's summary.json holds
both (peak_memory_bytes, memory_estimate_bytes); the runs are kept in OUT_DIR.

usage: memory_table.py MAIN_JOB OUT_DIR [--large]
  --large adds 2D 300,000 and 3D 100,000 (about 5 minutes on 2 cores)
"""
import json
import os
import subprocess
import sys

exe, out = sys.argv[1], sys.argv[2]
cases = [("2", "direct", 20000), ("2", "direct", 100000), ("2", "fire", 20000),
         ("3", "fire", 5000), ("3", "fire", 20000), ("3", "direct", 5000), ("3", "direct", 20000)]
if "--large" in sys.argv[3:]:
    cases += [("2", "direct", 300000), ("3", "fire", 100000)]
os.makedirs(out, exist_ok=True)
print("| dim | solver | particles | measured peak (MB) | estimate (MB) | estimate / measured |")
print("|---|---|---:|---:|---:|---:|")
for dim, solver, n in cases:
    tag = f"{dim}d_{solver}_{n}"
    js = os.path.join(out, tag + ".json")
    subprocess.run([exe, "--dim", dim, "--solver", solver, "--particles", str(n), "--no-plot", "--no-vtk",
                    "--out", os.path.join(out, tag), "--json", js], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(js) as f:
        s = json.load(f)
    peak, est = s["peak_memory_bytes"], s["memory_estimate_bytes"]
    print(f"| {dim}D | {solver} | {s['particles']:,} | {peak / 1e6:.0f} | {est / 1e6:.0f} | {est / peak:.2f} |",
          flush=True)
