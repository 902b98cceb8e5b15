#!/bin/sh
# Regenerates the calibration tables of include/beamdem/calibration/reference_table.hpp
# and the plots of docs/calibration.md.
#
#   scripts/calibration_sweep.sh [BUILD_DIR] [OUT_DIR] [--convergence]
#
# With --convergence it runs the sample-size study of docs/calibration.md instead
# (E_mu = 2.469 GPa, r_mu = 0.5, 3 axes, 5,000 to 200,000 particles; ~30 min loaded).
# BUILD_DIR holds a Release build with the `calibration` example (default build/calib);
# OUT_DIR receives the sweep CSVs and logs (default BUILD_DIR/runs). Prints the C++ rows
# to paste into reference_table.hpp (//T3, //T2 blocks; the deflated 2D rows are in
# sweep2d_deflated_20k.log). One core: about 15 minutes
# (3D: 5 samples of 20,000 particles x 9 r_mu x 3 axes; 2D: the same with 2 axes, for
# the straight and the deflated packing).
set -eu
cd "$(dirname "$0")/.."
build=${1:-build/calib}
out=${2:-$build/runs}
mkdir -p "$out"
exe="$build/examples/calibration"
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
if [ "${3:-}" = "--convergence" ]; then
  for spec in 5000:1 5000:2 5000:3 10000:1 10000:2 10000:3 20000:1 20000:2 20000:3 50000:1 50000:2 100000:1 200000:1; do
    n=${spec%:*}; s=${spec#*:}
    "$exe" --forward --dim 3 --E_mu 2.469e9 --r_mu 0.5 --axes 3 --particles "$n" --seed "$s" \
      --json "$out/conv_${n}_${s}.json" > "$out/conv_${n}_${s}.log"
  done
  /usr/bin/python3 scripts/plot_calibration.py "$out" docs/img/calibration
  exit 0
fi
"$exe" --sweep --dim 3 --particles 20000 --seeds 1,2,3,4,5 --axes 3 --csv "$out/sweep3d_20k.csv" > "$out/sweep3d_20k.log"
"$exe" --sweep --dim 2 --particles 20000 --seeds 1,2,3,4,5 --axes 2 --csv "$out/sweep2d_20k.csv" > "$out/sweep2d_20k.log"
"$exe" --sweep --dim 2 --compress-phi 0.835 --particles 20000 --seeds 1,2,3,4,5 --axes 2 --csv "$out/sweep2d_deflated_20k.csv" > "$out/sweep2d_deflated_20k.log"
/usr/bin/python3 scripts/plot_calibration.py "$out" docs/img/calibration
