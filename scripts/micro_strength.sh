#!/bin/sh
# Micro strength calibration (issue 6, docs/calibration.md "Micro strength"): the ratio
# sigma_peak / sigma_f of the quasi-static tension test to the peak
# (calibration/strength.hpp), over seeds, against sample size, in 2D and 3D, with equal
# and Weibull beam strengths; then a Markdown table (scripts/micro_strength_table.py).
#
#   scripts/micro_strength.sh [BUILD_DIR] [OUT_DIR]
#
# Defaults: build/release, BUILD_DIR/micro_strength (about 25 minutes on one core). A run
# whose JSON exists is kept.
set -eu
cd "$(dirname "$0")/.."
build=${1:-build/release}
out=${2:-$build/micro_strength}
exe="$build/examples/calibration"
mkdir -p "$out"
run() {
  name=$1
  shift
  [ -f "$out/$name.json" ] && return 0
  "$exe" --strength --seeds 1,2,3 "$@" --json "$out/$name.json" > "$out/$name.log" 2>&1 ||
    echo "run $name failed: see $out/$name.log" >&2
}
for n in 1000 2000 5000; do run "d2_n$n" --dim 2 --particles "$n"; done
run d2_n2000_m6 --dim 2 --particles 2000 --weibull-m 6
run d3_n3000 --dim 3 --particles 3000
run d3_n10000 --dim 3 --particles 10000
/usr/bin/python3 scripts/micro_strength_table.py "$out"
