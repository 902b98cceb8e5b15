#!/bin/sh
# Tablet strength against the hole ratio lambda and against the Weibull modulus m of the
# beam strengths (issue 6, docs/strength.md): runs the main job to failure on small 2D
# discs (rigid platens, no contacts, the default beam strength and loading rate), then
# tabulates and plots them (scripts/strength_table.py -> docs/img/strength_*.png).
# Crack initiation against lambda: the local tensile stress criterion (contact half-angle
# 0.17, stopped after 10 broken beams): the first-failure load against 1 / K0.
#
#   scripts/strength_sweep.sh [BUILD_DIR] [OUT_DIR] [PARTICLES] [SEEDS]
#
# Defaults: build/release, BUILD_DIR/strength, 3000, "1 2 3" (lambda: 6 x 3 runs; Weibull:
# 5 moduli x 5 seeds; initiation: 6 x 3 runs; about 16 minutes on one core). A run whose
# JSON exists is kept.
set -eu
cd "$(dirname "$0")/.."
build=${1:-build/release}
out=${2:-$build/strength}
n=${3:-3000}
seeds=${4:-"1 2 3"}
# The runs keep the settings this script's tables were measured with, the 2D defaults
# before commit ca01075 (2026-12-20; FIRE, the straight packing, alpha >= 0.05, the library's fit region);
# they are also the 3D defaults. The current 2D defaults: docs/diametral-compression.md,
# "The 2D defaults". --reading halo: the summary's sigma_*_center, K0, K1 are the halo
# readings these tables were made of (the main job's default reading is the Michell fit;
# docs/diametral-compression.md, "Which reading").
pinned="--solver fire --compress-phi 0 --alpha-min 0.05 --fit-outer 0 --reading halo"
exe="$build/examples/diametral_compression"
mkdir -p "$out"
run() {
  name=$1
  shift
  [ -f "$out/$name.json" ] && return 0
  # shellcheck disable=SC2086
  "$exe" $pinned --particles "$n" --to-failure "$@" --no-plot --no-vtk --out "$out/$name.d" --json "$out/$name.json" \
    > "$out/$name.log" 2>&1 || echo "run $name failed: see $out/$name.log" >&2
}
for s in $seeds; do
  for l in 0 0.1 0.2 0.3 0.4 0.5; do run "lambda_n${n}_l${l}_s${s}" --lambda "$l" --seed "$s"; done
done
for s in $seeds; do
  for l in 0 0.1 0.2 0.3 0.4 0.5; do
    run "initiation_n${n}_l${l}_s${s}" --lambda "$l" --seed "$s" --criterion local --sigma_f 2e4 --alpha 0.17 --stop-after 10
  done
done
for s in 1 2 3 4 5; do
  for m in 0 3 6 12 24; do run "weibull_n${n}_m${m}_s${s}" --weibull-m "$m" --seed "$s"; done
done
/usr/bin/python3 scripts/strength_table.py "$out" "$n"
