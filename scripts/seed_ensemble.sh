#!/bin/sh
# The 2D Brazilian centre stress over an ensemble of independent packings: the mean over
# seeds, its standard error and the seed-to-seed standard deviation, against Hondros and
# Hondros averaged over the halo (docs/diametral-compression.md, "The ensemble mean").
# A single packing of N discs reads the centre with an error set by its non-affine
# relaxation (the seed scatter); the mean over independent packings shows whether the
# model is also biased at that N.
#
#   [SEEDS="1 2 ... 32"] [SIZES="20000"] [MODES="plain c835"] [JOBS=2] \
#     scripts/seed_ensemble.sh [BUILD_DIR] [OUT_DIR]
#
# plain: the default packing; c835: --compress-phi 0.835 (docs/packing.md). One thread
# per run, JOBS runs at a time; about 15 s per run at 20,000 discs (32 seeds x 2 modes:
# 11 minutes on 2 cores), 90 s at 50,000.
# A run whose JSON exists is kept.
set -eu
cd "$(dirname "$0")/.."
build=${1:-build/release}
out=${2:-$build/seed_ensemble}
seeds=${SEEDS:-$(seq -s ' ' 1 32)}
sizes=${SIZES:-20000}
modes=${MODES:-plain c835}
jobs=${JOBS:-2}
exe="$build/examples/diametral_compression"
[ -x "$exe" ] || { echo "seed_ensemble.sh: $exe not built (tools/test builds it)" >&2; exit 1; }
mkdir -p "$out"
export OMP_NUM_THREADS=1
list="$out/runs.txt"
: > "$list"
for n in $sizes; do for m in $modes; do for s in $seeds; do
  [ -s "$out/bra_${m}_n${n}_s${s}.json" ] || echo "$n $s $m" >> "$list"
done; done; done
# shellcheck disable=SC2016
xargs -r -P "$jobs" -L 1 sh -c '
  n=$0; s=$1; m=$2; c=0; [ "$m" = c835 ] && c=0.835
  b="'"$out"'/bra_${m}_n${n}_s${s}"
  "'"$exe"'" --particles "$n" --seed "$s" --compress-phi "$c" --no-plot --no-vtk \
    --out "$b.d" --json "$b.json.tmp" > "$b.log" 2>&1 && mv "$b.json.tmp" "$b.json" \
    || echo "seed_ensemble.sh: run N=$n seed $s $m failed, see $b.log" >&2' < "$list"
/usr/bin/python3 - "$out" "$sizes" "$modes" <<'PY'
import glob, json, math, re, statistics as st, sys
out, sizes, modes = sys.argv[1], sys.argv[2].split(), sys.argv[3].split()
name = {"plain": "plain", "c835": "`--compress-phi 0.835`"}
print("| discs | packing | seeds | sigma_xx*(0): mean ± 2 s.e. (error) | sigma_yy*(0): mean ± 2 s.e. (error) | sd of one seed, xx / yy | worst seed, xx / yy | Hondros over the halo | wall per run (s) |")
print("|---|---|---|---|---|---|---|---|---|")
for n in sizes:
    for m in modes:
        js = [json.load(open(f)) for f in sorted(glob.glob(f"{out}/bra_{m}_n{n}_s*.json"))]
        if len(js) < 2:
            continue
        xs = [j["sigma_xx_center"] for j in js]; ys = [j["sigma_yy_center"] for j in js]
        k = len(js)
        mx, my, sx, sy = st.mean(xs), st.mean(ys), st.stdev(xs), st.stdev(ys)
        ex, ey = 2 * sx / math.sqrt(k), 2 * sy / math.sqrt(k)
        hx = st.mean(j["sigma_xx_center_theory_halo"] for j in js)
        hy = st.mean(j["sigma_yy_center_theory_halo"] for j in js)
        wx = max(abs(x + 3) / 3 for x in xs); wy = max(abs(y - 1) for y in ys)
        w = st.mean(j["wall_seconds"] for j in js)
        print("| %s | %s | %d | %.3f ± %.3f (%.1f %%) | %.3f ± %.3f (%.1f %%) | %.1f / %.1f %% | %.1f / %.1f %% | %.3f / %.3f | %.0f |" % (
            n, name.get(m, m), k, mx, ex, 100 * abs(mx + 3) / 3, my, ey, 100 * abs(my - 1),
            100 * sx / 3, 100 * sy, 100 * wx, 100 * wy, hx, hy, w))
print()
print("Error against cost: the mean of the first k seeds (in seed order) against -3 / +1, the two")
print("standard errors the seed sd predicts for k seeds, and the wall time of k runs (one thread each).")
print()
print("| discs | packing | k seeds | sigma_xx*(0) mean (error) | sigma_yy*(0) mean (error) | 2 s.e. expected, xx / yy | wall of k runs (s) |")
print("|---|---|---|---|---|---|---|")
for n in sizes:
    for m in modes:
        fs = sorted(glob.glob(f"{out}/bra_{m}_n{n}_s*.json"), key=lambda f: int(re.search(r"_s(\d+)\.json", f).group(1)))
        js = [json.load(open(f)) for f in fs]
        if len(js) < 2:
            continue
        sx = st.stdev(j["sigma_xx_center"] for j in js); sy = st.stdev(j["sigma_yy_center"] for j in js)
        k = 1
        while k <= len(js):
            xs = [j["sigma_xx_center"] for j in js[:k]]; ys = [j["sigma_yy_center"] for j in js[:k]]
            mx, my = st.mean(xs), st.mean(ys)
            print("| %s | %s | %d | %.3f (%.1f %%) | %.3f (%.1f %%) | %.1f / %.1f %% | %.0f |" % (
                n, name.get(m, m), k, mx, 100 * abs(mx + 3) / 3, my, 100 * abs(my - 1),
                200 * sx / 3 / math.sqrt(k), 200 * sy / math.sqrt(k), sum(j["wall_seconds"] for j in js[:k])))
            k *= 2
PY
