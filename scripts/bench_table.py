#!/usr/bin/python3
"""Markdown tables from Google Benchmark JSON output of bench_beam_kernel / bench_scene_overhead.

Usage:
  bench_beam_kernel --benchmark_repetitions=3 --benchmark_out=kernel.json --benchmark_out_format=json
  bench_scene_overhead --benchmark_repetitions=3 --benchmark_out=scene.json --benchmark_out_format=json
  scripts/bench_table.py kernel.json [scene.json ...]

Per benchmark the median over repetitions is used. The bandwidth fraction is the kernel's
bytes_per_second (bytes_per_bond x bond-steps/s) over the best stream_triad_double
bytes_per_second found in the files (the machine's measured streaming bandwidth).
"""
import json
import statistics
import sys
from collections import defaultdict


def load(paths):
    runs = defaultdict(list)  # (kernel, threads) -> list of iteration runs
    contexts = []
    for path in paths:
        with open(path) as fh:
            data = json.load(fh)
        contexts.append((path, data.get("context", {})))
        for b in data["benchmarks"]:
            if b.get("run_type", "iteration") != "iteration":
                continue
            name = b.get("run_name", b["name"]).replace("/real_time", "")
            kernel, _, threads = name.partition("/threads:")
            runs[(kernel, int(threads or 1))].append(b)
    return runs, contexts


def median(bs, key):
    vals = [b[key] for b in bs if key in b]
    return statistics.median(vals) if vals else float("nan")


def main(argv):
    if len(argv) < 2:
        print(__doc__)
        return 2
    runs, contexts = load(argv[1:])
    triad = [median(bs, "bytes_per_second") for (k, _), bs in runs.items() if k == "stream_triad_double"]
    bw = max(triad) if triad else float("nan")

    for path, ctx in contexts:
        la = ctx.get("load_avg", [])
        print(f"- `{path}`: {ctx.get('date', '?')}, {ctx.get('num_cpus', '?')} CPUs, "
              f"load average {', '.join(f'{x:.2f}' for x in la)}")
    print()
    if triad:
        for (k, t), bs in sorted(runs.items()):
            if k == "stream_triad_double":
                print(f"- stream triad, {t} thread(s): {median(bs, 'bytes_per_second') / 1e9:.1f} GB/s")
        print(f"- machine bandwidth used for the fraction: {bw / 1e9:.1f} GB/s\n")

    # cpu ratio: main-thread CPU time at 1 thread over that at t threads. On a loaded machine
    # (threads preempted, real time inflated) it shows how evenly the work divides; it
    # includes OpenMP barrier spinning, so it is a lower bound on the idle-machine speed-up.
    print("| benchmark | OpenMP threads | bond-steps/s (M) | per thread (M) | speed-up | cpu ratio | bytes/bond | GB/s | bandwidth fraction | reps |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for (k, t), bs in sorted(runs.items()):
        if k == "stream_triad_double":
            continue
        rate = median(bs, "items_per_second")
        one = runs.get((k, 1))
        speed = rate / median(one, "items_per_second") if one else float("nan")
        cpu = median(one, "cpu_time") / median(bs, "cpu_time") if one else float("nan")
        bpb = median(bs, "bytes_per_bond")
        gbs = rate * bpb
        print(f"| {k} | {t} | {rate / 1e6:.2f} | {rate / t / 1e6:.2f} | {speed:.2f} | {cpu:.2f} | {bpb:.0f} | "
              f"{gbs / 1e9:.2f} | {gbs / bw:.3f} | {len(bs)} |")

    hand = {t: median(bs, "items_per_second") for (k, t), bs in runs.items() if k == "hand_loop_3d_double"}
    if hand:
        print("\n| scene vs hand loop (3D double) | OpenMP threads | bond-steps/s (M) | time / hand loop |")
        print("|---|---:|---:|---:|")
        for k in ("hand_loop_3d_double", "scene_bonds_only_3d_double", "scene_with_unused_effects_3d_double"):
            for t in sorted(hand):
                bs = runs.get((k, t))
                if not bs:
                    continue
                rate = median(bs, "items_per_second")
                print(f"| {k} | {t} | {rate / 1e6:.2f} | {hand[t] / rate:.3f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
