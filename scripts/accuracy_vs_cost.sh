#!/bin/sh
# Regenerates docs/accuracy-vs-cost.md and docs/img/accuracy_*.png: the errors of the
# normalised centre stresses (no hole) and of K0, K1 (lambda = 0.4) of the main job in
# 2D and 3D against particle count, halo size and relaxation tolerance, each against
# wall time.
#
#   scripts/accuracy_vs_cost.sh [BUILD_DIR] [OUT_DIR] [--quick] [--full]
#
# BUILD_DIR holds a Release build with the `diametral_compression` example (default
# build/release); OUT_DIR receives one JSON summary per run (default BUILD_DIR/accuracy).
# About 40 minutes on 2 cores; --quick stops the 2D particle sweep at 30,000 (about 22
# minutes less); --full adds the 1.4-million-sphere reference tablet with and without
# the hole (about 22 minutes more, 2 GB). The float runs need a build with --float.
set -eu
cd "$(dirname "$0")/.."
build=${1:-build/release}
out=${2:-$build/accuracy}
quick=
full=
for flag in "${3:-}" "${4:-}"; do
  case "$flag" in
    --quick) quick=--quick ;;
    --full) full=--full ;;
    "") ;;
    *) echo "unknown option $flag (expected --quick or --full)" >&2; exit 2 ;;
  esac
done
exe="$build/examples/diametral_compression"
mkdir -p "$out"
# The 2D runs keep the settings their tables were measured with, the 2D defaults before
# commit ca01075 (2026-12-20): FIRE, the straight packing, alpha >= 0.05, the centre's fit over 0.6 R. The
# current 2D defaults are measured in docs/diametral-compression.md, "The 2D defaults".
# Every run, 2D and 3D, puts the halo readings in the summary's sigma_*_center, K0, K1
# (--reading halo), as these tables were measured; the main job's default reading is the
# Michell fit (docs/diametral-compression.md, "Which reading").
old2d="--solver fire --compress-phi 0 --alpha-min 0.05"
run() {  # name, options...; a run whose JSON exists is kept (delete OUT_DIR to redo all)
  name=$1; shift
  [ -f "$out/$name.json" ] && return 0
  case " $* " in
    *" --dim 3 "* | *" --full "*) pre="--reading halo" ;;
    *) pre="$old2d --fit-outer 0 --reading halo" ;;
  esac
  # shellcheck disable=SC2086
  "$exe" --no-plot --no-vtk --out "$out/$name.d" --json "$out/$name.json" $pre "$@" > "$out/$name.log" 2>&1 ||
    echo "run $name failed: see $out/$name.log" >&2
}
sizes="1000 3000 10000 30000 100000"
[ "$quick" = "--quick" ] && sizes="1000 3000 10000 30000"
for n in $sizes; do
  seeds="1 2 3"
  [ "$n" -ge 100000 ] && seeds="1"
  for s in $seeds; do
    run "n_${n}_s${s}" --particles "$n" --seed "$s"
    run "hole_n_${n}_s${s}" --particles "$n" --seed "$s" --lambda 0.4
  done
done
# 200,000 discs, no hole only: about 12 minutes, most of it the relaxation's tail that
# brings the two reactions within F / 200
[ "$quick" = "--quick" ] || run "n_200000_s1" --particles 200000 --seed 1
# (1e-2 is left out: it ends by the balance criterion, |F_1 + F_2| <= F / 200, not by tol)
for t in 1e-3 1e-4 1e-5 1e-6; do run "tol_${t}" --particles 10000 --tolerance "$t"; done
# single against double precision (10,000 discs): float positions at R = 2 cm resolve
# 1.9e-9 m, about the elongation of a beam at the default strain 1e-5, so float needs
# larger strains; a run that cannot reach its tolerance stops at --max-steps (its failure
# is expected and tabulated from the log)
for c in "double 1e-3 1e-4" "double 1e-2 3e-3" "double 1e-3 5e-2" "float 1e-5 1e-4" "float 1e-3 1e-4" "float 1e-3 5e-2" "float 1e-2 3e-3"; do
  set -- $c
  flag=
  [ "$1" = float ] && flag=--float
  run "fp_$1_$2_$3" --particles 10000 --strain "$2" --tolerance "$3" --max-steps 20000 $flag
done
for x in 0.04 0.06 0.08 0.12 0.16 0.24; do run "halo_${x}" --particles 30000 --halo "$x"; done
for x in 0.1 0.2 0.3 0.5; do run "hole_halo_${x}" --particles 30000 --lambda 0.4 --halo "$x"; done
# how the hole is made: packed against the hole wall, beside the drilled holes above
for s in 1 2 3; do run "packed_hole_n_30000_s${s}" --particles 30000 --seed "$s" --lambda 0.4 --packed-hole; done
# the local tensile stress criterion's halo (bond rings): first failure of a run to failure
for s in 1 2 3; do
  for k in 0 2 3 4; do
    run "local_k${k}_s${s}" --particles 3000 --to-failure --alpha 0.17 --seed "$s" --stop-after 30 \
      --criterion local --sigma_f 2e4 --smoothing "$k"
  done
done
# 3D tablets (phi 0.64, or 0.62, 0.60 where a small tablet jams); the halo sweeps read
# the same equilibrium with other halo radii (--halo-sweep)
sweep0=0.04,0.06,0.08,0.12,0.16,0.24
sweep1=0.04,0.06,0.08,0.1,0.15,0.2,0.3
heights=0.2,0.4,0.6,0.8,0.9,0.95,1
for n in 10000 30000 100000 300000; do
  seeds="1 2"
  [ "$n" -ge 100000 ] && seeds="1"
  for s in $seeds; do
    run "d3_n_${n}_s${s}" --dim 3 --particles "$n" --seed "$s" --halo-sweep "$sweep0" --halo-height-sweep "$heights"
    run "d3_hole_n_${n}_s${s}" --dim 3 --particles "$n" --seed "$s" --lambda 0.4 --halo-sweep "$sweep1"
  done
done
if [ "$full" = "--full" ]; then
  run "d3_n_full_s1" --full --halo-sweep "$sweep0" --halo-height-sweep "$heights"
  run "d3_hole_n_full_s1" --full --lambda 0.4 --halo-sweep "$sweep1"
fi
/usr/bin/python3 scripts/accuracy_table.py "$out" docs/accuracy-vs-cost.md docs/img
