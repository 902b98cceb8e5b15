#!/bin/sh
# K0 and K1 of ONE run against the ring, over several packings (2D, drilled hole with
# the surface correction, R_h = 0.1 a, the direct solver): per lambda the linear halo's
# reading of each seed against the ring's point values, their mean, what the linear halo
# reads on the ring's own field (its bias as an estimator), and the mean halo against
# the ring averaged over the same halo (docs/diametral-compression.md, "A million discs").
#
#   [SEEDS="1 2 3"] [LAMBDAS="0.2 0.3 0.4 0.5"] [N=1000000] [JOBS=2] \
#     scripts/k_seeds.sh [BUILD_DIR] [OUT_DIR]
#
# One thread per run, JOBS runs at a time. At a million discs a run takes 6 to 14
# minutes and 5 GB (12 runs, JOBS=2: about an hour and 11 GB). A run whose JSON exists
# is kept.
set -eu
cd "$(dirname "$0")/.."
build=${1:-build/release}
out=${2:-$build/k_seeds}
seeds=${SEEDS:-1 2 3}
lambdas=${LAMBDAS:-0.2 0.3 0.4 0.5}
n=${N:-1000000}
jobs=${JOBS:-2}
exe="$build/examples/diametral_compression"
[ -x "$exe" ] || { echo "k_seeds.sh: $exe not built (tools/test builds it)" >&2; exit 1; }
mkdir -p "$out"
export OMP_NUM_THREADS=1
list="$out/runs.txt"
: > "$list"
for l in $lambdas; do for s in $seeds; do
  [ -s "$out/n${n}_l${l}_s${s}.json" ] || echo "$l $s" >> "$list"
done; done
# shellcheck disable=SC2016
xargs -r -P "$jobs" -L 1 sh -c '
  l=$0; s=$1; b="'"$out"'/n'"$n"'_l${l}_s${s}"
  "'"$exe"'" --particles '"$n"' --lambda "$l" --seed "$s" --surface-correction --solver direct \
    --no-plot --no-vtk --out "$b.d" --json "$b.json.tmp" > "$b.log" 2>&1 && mv "$b.json.tmp" "$b.json" \
    || echo "k_seeds.sh: run lambda $l seed $s failed, see $b.log" >&2' < "$list"
/usr/bin/python3 - "$out" "$n" "$lambdas" "$seeds" <<'PY'
import json, statistics as st, sys
out, n, lambdas, seeds = sys.argv[1], sys.argv[2], sys.argv[3].split(), sys.argv[4].split()
print("| lambda | ring K0, K1 | seeds | particles per halo | K0 / ring, linear halo, by seed "
      "| K1 / ring, linear halo, by seed | mean K0, K1 / ring (linear halo) "
      "| the ring through the linear halo / ring, K0, K1 | mean K0, K1 / ring over the halo (mean halo) "
      "| wall per run (s) |")
print("|---|---|---|---|---|---|---|---|---|---|")
for l in lambdas:
    v = []
    for s in seeds:
        try:
            v.append(json.load(open(f"{out}/n{n}_l{l}_s{s}.json")))
        except OSError:
            pass
    if not v:
        continue
    k0 = [d["K0_linear"] / d["K0_theory"] for d in v]
    k1 = [d["K1_linear"] / d["K1_theory"] for d in v]
    m0 = [d["K0"] / d["K0_theory_halo"] for d in v]
    m1 = [d["K1"] / d["K1_theory_halo"] for d in v]
    d0 = v[0]
    nh = [p for d in v for p in d["K_halo_particles"]]
    walls = [d["wall_seconds"] for d in v]
    print(f"| {l} | {d0['K0_theory']:.2f}, {d0['K1_theory']:.2f} | {len(v)} | {min(nh)}-{max(nh)} | "
          + ", ".join(f"{x:.2f}" for x in k0) + " | " + ", ".join(f"{x:.2f}" for x in k1) + " | "
          f"{st.mean(k0):.2f}, {st.mean(k1):.2f} | "
          f"{d0['K0_linear_theory_halo'] / d0['K0_theory']:.2f}, {d0['K1_linear_theory_halo'] / d0['K1_theory']:.2f} | "
          f"{st.mean(m0):.2f}, {st.mean(m1):.2f} | {min(walls):.0f}-{max(walls):.0f} |")
PY
