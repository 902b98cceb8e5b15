# ctest example_diametral_compression: runs the main job (EXE) on small tablets in OUT and
# checks what scripts rely on. The summary's headline keys (sigma_*_center, K0, K1) are
# the reading --reading names: the Michell fit by default, the halo with --reading halo.
# The halo sweep must reproduce, at the default halo, exactly the halo reading (*_halo:
# same equilibrium, same estimator); the closed form averaged over a larger halo must move
# away from the point value in the known direction.
cmake_minimum_required(VERSION 3.20)

function(run_job name)
  execute_process(COMMAND ${EXE} --no-plot --no-vtk --out ${OUT}/${name} --json ${OUT}/${name}.json ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name}: exit status ${rc}\n${out}\n${err}")
  endif()
  file(READ ${OUT}/${name}.json js)
  set(js "${js}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()

# The sweep repeats the same arithmetic on the same data: the JSON text must be identical.
function(expect_same what a b)
  if(NOT a STREQUAL b)
    message(FATAL_ERROR "${what}: ${a} differs from ${b}")
  endif()
endfunction()

# A positive decimal number as an integer count of millionths (CMake's math is integer only).
function(to_micro value out)
  if(NOT value MATCHES "^([0-9]+)(\\.([0-9]*))?$")
    message(FATAL_ERROR "to_micro: ${value} is not a positive decimal")
  endif()
  set(int "${CMAKE_MATCH_1}")
  string(SUBSTRING "${CMAKE_MATCH_3}000000" 0 6 frac)
  # (math reads leading zeros as decimal)
  math(EXPR v "${int} * 1000000 + ${frac}")
  set(${out} ${v} PARENT_SCOPE)
endfunction()

function(index_of list value out)
  string(JSON n LENGTH "${js}" ${list})
  math(EXPR last "${n} - 1")
  foreach(i RANGE ${last})
    string(JSON v GET "${js}" ${list} ${i})
    if(v EQUAL value)
      set(${out} ${i} PARENT_SCOPE)
      return()
    endif()
  endforeach()
  message(FATAL_ERROR "${list} has no entry ${value}")
endfunction()

file(REMOVE_RECURSE ${OUT})

# 2D, no hole, with a radius sweep that contains the default 0.08
run_job(disc --particles 2000 --halo-sweep 0.05,0.08,0.2)
foreach(key dim particles bonds lambda F sigma_xx_center sigma_yy_center sigma_xx_center_theory
            sigma_yy_center_theory equilibrium_residual wall_seconds halo_sweep_ratio)
  string(JSON v ERROR_VARIABLE e GET "${js}" ${key})
  if(e)
    message(FATAL_ERROR "disc: summary.json lacks ${key}")
  endif()
endforeach()
# the trace check: finite numbers (the summary refuses a non-finite one), the load's trace
# near -2 (stuck zones read it 1 to 3 % low), the uniform arc's -2 alpha / sin(alpha) below -2
# (docs/diametral-compression.md, "The trace check")
foreach(key trace_load trace_arc trace_error_fit trace_error_halo)
  string(JSON v ERROR_VARIABLE e GET "${js}" ${key})
  string(JSON type ERROR_VARIABLE e2 TYPE "${js}" ${key})
  if(e OR NOT type STREQUAL "NUMBER")
    message(FATAL_ERROR "disc: summary.json lacks the number ${key} (${e}, type ${type})")
  endif()
  set(${key} ${v})
endforeach()
foreach(key trace_flagged_fit trace_flagged_halo)
  string(JSON type ERROR_VARIABLE e TYPE "${js}" ${key})
  if(e OR NOT type STREQUAL "BOOLEAN")
    message(FATAL_ERROR "disc: summary.json lacks the flag ${key} (${e}, type ${type})")
  endif()
endforeach()
if(NOT trace_load LESS -1.8 OR NOT trace_load GREATER -2.2 OR NOT trace_arc LESS -2)
  message(FATAL_ERROR "disc: trace_load ${trace_load} (expected -2 +- 10 %), trace_arc ${trace_arc} (expected below -2)")
endif()
# provenance: the commit is 40 hex digits (with -dirty) or unknown, never empty
string(JSON commit GET "${js}" git_commit)
string(REGEX REPLACE "-dirty$" "" hex "${commit}")
string(LENGTH "${hex}" n_hex)
if(NOT commit STREQUAL "unknown" AND NOT (hex MATCHES "^[0-9a-f]+$" AND n_hex EQUAL 40))
  message(FATAL_ERROR "disc: git_commit '${commit}' is neither a commit nor unknown")
endif()
index_of(halo_sweep_ratio 0.08 i)
foreach(k sigma_xx_center sigma_yy_center)
  string(JSON main GET "${js}" ${k}_halo)
  string(JSON swept GET "${js}" halo_sweep_${k} ${i})
  expect_same("disc: halo_sweep_${k} at 0.08" "${swept}" "${main}")
  string(JSON main GET "${js}" ${k}_theory_halo)
  string(JSON swept GET "${js}" halo_sweep_${k}_theory_halo ${i})
  expect_same("disc: halo_sweep_${k}_theory_halo at 0.08" "${swept}" "${main}")
endforeach()
# the Michell fit reads the centre of the arc-loaded Hondros field exactly (its n = 0, 2
# modes; tests/stress/michell_fit.cpp): to 1e-3 here
string(JSON arc GET "${js}" sigma_yy_center_theory_arc)
string(JSON fitted GET "${js}" sigma_yy_center_fit_theory)
string(JSON dem ERROR_VARIABLE e GET "${js}" sigma_xx_center_fit)
if(e)
  message(FATAL_ERROR "disc: summary.json lacks sigma_xx_center_fit")
endif()
# the headline keys are the fit's by default
string(JSON reading GET "${js}" reading)
foreach(k sigma_xx_center sigma_yy_center)
  string(JSON headline GET "${js}" ${k})
  string(JSON by_fit GET "${js}" ${k}_fit)
  expect_same("disc: ${k} (reading ${reading}) against ${k}_fit" "${headline}" "${by_fit}")
endforeach()
if(NOT reading STREQUAL "fit")
  message(FATAL_ERROR "disc: reading ${reading} (expected fit, the default)")
endif()
# a guard against null or nonsense (a NaN is refused by the JSON writer, but a wrong sign
# or a zero would pass the comparisons above): Hondros within the scatter of 2,000 discs;
# the accuracy itself is tested in tests/scenes/diametral_compression.cpp
string(JSON sxx GET "${js}" sigma_xx_center)
string(JSON syy GET "${js}" sigma_yy_center)
if(sxx GREATER -2.25 OR sxx LESS -3.75 OR syy LESS 0.75 OR syy GREATER 1.25)
  message(FATAL_ERROR "disc: sigma* ${sxx}, ${syy} (expected -3 +- 25 %, 1 +- 25 %)")
endif()
to_micro("${arc}" a_u)
to_micro("${fitted}" f_u)
math(EXPR diff "${f_u} - ${a_u}")
string(REGEX REPLACE "^-" "" diff "${diff}")
if(diff GREATER 1000)
  message(FATAL_ERROR "disc: Hondros through the Michell fit, sigma_yy* = ${fitted}, differs from its centre value ${arc}")
endif()
# the 2D defaults (docs/diametral-compression.md, "The 2D defaults"): the direct solve, the
# deflated packing with the beams of its own shipped calibration, the Michell fit over
# r <= 0.8 R, a contact half-angle of at least 0.025 (3 mean diameters at 2,000 discs)
string(JSON solver GET "${js}" solver)
string(JSON cphi GET "${js}" compress_phi)
string(JSON calp GET "${js}" calibration_packing)
string(JSON fo GET "${js}" fit_outer_radius)
string(JSON R GET "${js}" R)
string(JSON alpha GET "${js}" alpha)
string(JSON d GET "${js}" mean_diameter)
to_micro("${fo}" fo_u)
to_micro("${R}" R_u)
math(EXPR fo_pc "100 * ${fo_u} / ${R_u}")
to_micro("${alpha}" alpha_u)
to_micro("${d}" d_u)
math(EXPR floor_u "3000000 * ${d_u} / ${R_u}")
if(NOT solver STREQUAL "direct" OR NOT cphi EQUAL 0.835 OR NOT calp MATCHES "deflated from 0.835" OR NOT fo_pc EQUAL 80
   OR alpha_u LESS 25000 OR alpha_u LESS floor_u)
  message(FATAL_ERROR "disc: the 2D defaults: solver ${solver}, compress_phi ${cphi}, calibration of (${calp}), "
                      "fit r_out ${fo} m of R ${R} m, alpha ${alpha} with 3 d / R = ${floor_u} micro (expected direct, "
                      "0.835, a deflated table, 0.8 R, alpha >= 0.025 and >= 3 d / R)")
endif()
# Hondros over a halo of 0.2 R is less compressive than over 0.05 R (|sigma_xx| falls off the centre)
string(JSON small GET "${js}" halo_sweep_sigma_xx_center_theory_halo 0)
string(JSON large GET "${js}" halo_sweep_sigma_xx_center_theory_halo 2)
if(NOT large GREATER small)
  message(FATAL_ERROR "disc: Hondros averaged over 0.2 R (${large}) should exceed over 0.05 R (${small})")
endif()

# 3D with a hole, radius and height sweeps containing the defaults (0.1 a, 0.8 h); the
# headline K0, K1 read through the halo (--reading halo)
run_job(ring3d --dim 3 --particles 3000 --lambda 0.4 --halo-sweep 0.1,0.3 --halo-height-sweep 0.4,0.8 --reading halo)
# the trace identity does not hold with a hole: no trace keys
foreach(key trace_load trace_arc trace_error_fit trace_error_halo trace_flagged_fit trace_flagged_halo)
  string(JSON v ERROR_VARIABLE e GET "${js}" ${key})
  if(NOT e)
    message(FATAL_ERROR "ring3d: summary.json holds ${key} = ${v}, which a tablet with a hole has no identity for")
  endif()
endforeach()
string(JSON reading GET "${js}" reading)
if(NOT reading STREQUAL "halo")
  message(FATAL_ERROR "ring3d: reading ${reading} (expected halo, as asked)")
endif()
foreach(k K0 K1)
  string(JSON main GET "${js}" ${k})
  string(JSON halo GET "${js}" ${k}_halo)
  expect_same("ring3d: ${k} (--reading halo) against ${k}_halo" "${main}" "${halo}")
endforeach()
foreach(list halo_sweep halo_height_sweep)
  if(list STREQUAL halo_sweep)
    index_of(${list}_ratio 0.1 i)
  else()
    index_of(${list}_ratio 0.8 i)
  endif()
  foreach(k K0 K1)
    string(JSON main GET "${js}" ${k}_halo)
    string(JSON swept GET "${js}" ${list}_${k} ${i})
    expect_same("ring3d: ${list}_${k} at the default halo" "${swept}" "${main}")
  endforeach()
endforeach()
# the boundary-corrected halo: its sweep entry at 0.1 a is the main reading, and the ring
# seen through it lies closer to the ring's point value than the ring seen through the mean
index_of(halo_sweep_ratio 0.1 i)
foreach(k K0 K1)
  string(JSON main GET "${js}" ${k}_linear)
  string(JSON swept GET "${js}" halo_sweep_${k}_linear ${i})
  expect_same("ring3d: halo_sweep_${k}_linear at the default halo" "${swept}" "${main}")
  string(JSON point GET "${js}" ${k}_theory)
  string(JSON mean GET "${js}" ${k}_theory_halo)
  string(JSON lin GET "${js}" ${k}_linear_theory_halo)
  if(NOT lin GREATER mean OR NOT lin LESS point)
    message(FATAL_ERROR "ring3d: the ring through the linear halo (${k} ${lin}) should lie between the mean (${mean}) and the point value (${point})")
  endif()
endforeach()

# the Michell fit at the hole: the ring through the same fit (same annulus and modes) returns the
# ring's point values to its truncation, 1e-3 (tests/stress/hole_fit.cpp)
foreach(k K0 K1)
  string(JSON point GET "${js}" ${k}_theory)
  string(JSON fitted GET "${js}" ${k}_fit_theory)
  string(JSON dem ERROR_VARIABLE e GET "${js}" ${k}_fit)
  if(e)
    message(FATAL_ERROR "ring3d: summary.json lacks ${k}_fit")
  endif()
  to_micro("${point}" p_u)
  to_micro("${fitted}" f_u)
  math(EXPR diff "${f_u} - ${p_u}")
  string(REGEX REPLACE "^-" "" diff "${diff}")
  math(EXPR limit "${p_u} / 1000")
  if(diff GREATER limit)
    message(FATAL_ERROR "ring3d: the ring through the hole-edge fit, ${k} = ${fitted}, is not within 1e-3 of its point value ${point}")
  endif()
endforeach()
foreach(bad "--fit-outer;0.3" "--fit-modes;0" "--reading;median")
  execute_process(COMMAND ${EXE} --no-plot --no-vtk --lambda 0.4 ${bad} --out ${OUT}/bad
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "must lie in|must be fit or halo")
    message(FATAL_ERROR "${bad} should be refused with its limit; got status ${rc}: ${err}")
  endif()
endforeach()

# the hole is drilled by default, and a 3,000-sphere tablet cannot reach phi 0.64: the
# packing steps down and the summary says to what
string(JSON hole GET "${js}" hole)
string(JSON phi_target GET "${js}" phi_target)
if(NOT hole STREQUAL "carved" OR NOT phi_target LESS 0.64 OR NOT phi_target GREATER_EQUAL 0.6)
  message(FATAL_ERROR "ring3d: hole ${hole} (expected carved), phi_target ${phi_target} (expected 0.62 or 0.60)")
endif()

# single precision: the run completes at a strain float can resolve, and the centre is
# still the Hondros one within the scatter of 1,000 discs
run_job(disc_float --float --particles 1000 --strain 1e-2 --tolerance 3e-3)
# (1,000 discs jam before the deflated packing's 0.835: packed straight, with the straight
# packing's calibration, and a note says so)
string(JSON calp GET "${js}" calibration_packing)
string(JSON cphi GET "${js}" compress_phi)
if(NOT cphi EQUAL 0 OR calp MATCHES "deflated" OR NOT err MATCHES "jams in this disc")
  message(FATAL_ERROR "disc_float: compress_phi ${cphi}, calibration of (${calp}), stderr ${err} (expected the "
                      "straight packing, its calibration, and a note)")
endif()
string(JSON precision GET "${js}" precision)
string(JSON sxx GET "${js}" sigma_xx_center)
string(JSON syy GET "${js}" sigma_yy_center)
if(NOT precision STREQUAL "float" OR sxx GREATER -2.25 OR sxx LESS -3.75 OR syy LESS 0.75 OR syy GREATER 1.25)
  message(FATAL_ERROR "disc_float: precision ${precision}, sigma* ${sxx}, ${syy} (expected float, -3 +- 25 %, 1 +- 25 %)")
endif()
execute_process(COMMAND ${EXE} --no-plot --no-vtk --float --to-failure --out ${OUT}/bad
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "double precision only")
  message(FATAL_ERROR "--float --to-failure should be refused; got status ${rc}: ${err}")
endif()
execute_process(COMMAND ${EXE} --no-plot --no-vtk --to-failure --sprung-platens --out ${OUT}/bad
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "--sprung-platens with --to-failure needs --contacts")
  message(FATAL_ERROR "--sprung-platens without --contacts should be refused; got status ${rc}: ${err}")
endif()
# --sprung-platens on the elastic solve: the summary says so, the energy closes with the
# springs' energy (U / (F d_p) = 1, Clapeyron), and the 3D direct path refuses it
run_job(sprung --particles 2000 --solver direct --sprung-platens)
string(JSON platens GET "${js}" platens)
string(JSON er GET "${js}" energy_ratio)
to_micro(${er} er_micro)
if(NOT platens STREQUAL "sprung" OR er_micro LESS 999000 OR er_micro GREATER 1001000)
  message(FATAL_ERROR "--sprung-platens: platens = ${platens}, energy_ratio = ${er} (expected sprung, 1 within 1e-3)")
endif()
execute_process(COMMAND ${EXE} --no-plot --no-vtk --dim 3 --particles 2000 --solver direct --sprung-platens --out ${OUT}/bad
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "sprung platens on the direct solver need dimension 2, not 3")
  message(FATAL_ERROR "--dim 3 --solver direct --sprung-platens should be refused; got status ${rc}: ${err}")
endif()
execute_process(COMMAND ${EXE} --no-plot --no-vtk --to-failure --criterion rankine --out ${OUT}/bad
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "--criterion rankine: must be beam or local")
  message(FATAL_ERROR "--criterion rankine should be refused; got status ${rc}: ${err}")
endif()
execute_process(COMMAND ${EXE} --no-plot --no-vtk --to-failure --stop-after -1 --out ${OUT}/bad
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "--stop-after -1: must be >= 0")
  message(FATAL_ERROR "--stop-after -1 should be refused; got status ${rc}: ${err}")
endif()
execute_process(COMMAND ${EXE} --no-plot --no-vtk --to-failure --criterion local --smoothing 9 --out ${OUT}/bad
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "--smoothing 9: the local criterion's bond rings must lie in \\[0, 8\\]")
  message(FATAL_ERROR "--smoothing 9 should be refused; got status ${rc}: ${err}")
endif()
# an equilibrium out of reach within the step budget is an error naming both
execute_process(COMMAND ${EXE} --no-plot --no-vtk --particles 1000 --solver fire --tolerance 1e-8 --max-steps 300 --out ${OUT}/bad
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "no equilibrium after max_steps = 300" OR NOT err MATCHES "tolerance 1e-08")
  message(FATAL_ERROR "--max-steps 300 --tolerance 1e-8 should fail naming the budget and the tolerance; got status ${rc}: ${err}")
endif()

# the direct quasi-static path: it reaches a far tighter equilibrium than FIRE's default
# 1e-4 F, reports its factorisation in the summary, and reads the Hondros centre within the
# scatter of 2,000 discs (its agreement with FIRE: tests/scenes/diametral_compression_direct.cpp);
# a bad solver name is refused
run_job(disc_direct --particles 2000 --solver direct)
foreach(key solver direct_dofs direct_factor_nonzeros direct_assemble_seconds direct_factor_seconds direct_floating)
  string(JSON v ERROR_VARIABLE e GET "${js}" ${key})
  if(e)
    message(FATAL_ERROR "disc_direct: summary.json lacks ${key}")
  endif()
endforeach()
string(JSON solver GET "${js}" solver)
string(JSON res GET "${js}" equilibrium_residual)
string(JSON sxx GET "${js}" sigma_xx_center)
string(JSON syy GET "${js}" sigma_yy_center)
if(NOT solver STREQUAL "direct" OR res GREATER 1e-6 OR sxx GREATER -2.25 OR sxx LESS -3.75 OR syy LESS 0.75
   OR syy GREATER 1.25)
  message(FATAL_ERROR "disc_direct: solver ${solver}, residual ${res}, sigma* ${sxx}, ${syy} (expected direct, <= 1e-6, "
                      "-3 +- 25 %, 1 +- 25 %)")
endif()
execute_process(COMMAND ${EXE} --no-plot --no-vtk --solver cholesky --out ${OUT}/bad
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "--solver cholesky: must be fire, direct, cholmod or gamg")
  message(FATAL_ERROR "--solver cholesky should be refused; got status ${rc}: ${err}")
endif()

# a dimension other than 2 or 3 is refused before anything else (it used to reach the
# calibration lookup with no table)
execute_process(COMMAND ${EXE} --no-plot --no-vtk --dim 4 --out ${OUT}/bad
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--dim = 4 is out of range: it must lie in \\[2, 3\\]")
  message(FATAL_ERROR "--dim 4 should be refused with status 2; got status ${rc}: ${err}")
endif()
# a contact half-angle floor outside (0, 1.5) rad is refused before packing
execute_process(COMMAND ${EXE} --no-plot --no-vtk --alpha-min 0 --out ${OUT}/bad
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "--alpha-min 0: the half-angle floor must lie in \\(0, 1.5\\) rad" OR out MATCHES "packing")
  message(FATAL_ERROR "--alpha-min 0 should fail before packing; got status ${rc}: ${out} ${err}")
endif()
# a bad list is an error naming the option
execute_process(COMMAND ${EXE} --no-plot --no-vtk --out ${OUT}/bad --halo-sweep 0.1,x
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "--halo-sweep")
  message(FATAL_ERROR "--halo-sweep 0.1,x should fail naming the option; got status ${rc}: ${err}")
endif()
# a halo larger than the body is refused, not clipped silently
execute_process(COMMAND ${EXE} --no-plot --no-vtk --particles 1000 --out ${OUT}/bad --halo-sweep 1.5
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "R_h")
  message(FATAL_ERROR "--halo-sweep 1.5 should fail naming R_h; got status ${rc}: ${err}")
endif()
# sweeps are checked before any work
execute_process(COMMAND ${EXE} --no-plot --no-vtk --out ${OUT}/bad --halo-height-sweep 0.5
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "needs --dim 3" OR out MATCHES "packing")
  message(FATAL_ERROR "--halo-height-sweep in 2D should fail before packing; got status ${rc}: ${out} ${err}")
endif()
execute_process(COMMAND ${EXE} --no-plot --no-vtk --dim 3 --out ${OUT}/bad --halo-height-sweep 0,0.5
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "must lie in")
  message(FATAL_ERROR "--halo-height-sweep 0 should fail; got status ${rc}: ${err}")
endif()
# --Z sets the bond network's mean cardinal number 2 bonds / particles, with a note that
# the beams keep the default calibration; a negative Z is refused
execute_process(COMMAND ${EXE} --no-plot --no-vtk --particles 2000 --Z 6 --out ${OUT}/z6 --json ${OUT}/z6.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT err MATCHES "note: --Z 6: the beams keep the calibration made at Z = 5")
  message(FATAL_ERROR "--Z 6 should run and note the calibration; got status ${rc}: ${err}")
endif()
file(READ ${OUT}/z6.json js)
string(JSON nb GET "${js}" bonds)
string(JSON np GET "${js}" particles)
math(EXPR dev "200 * ${nb} - 600 * ${np}")
if(dev GREATER np OR dev LESS -${np})
  message(FATAL_ERROR "--Z 6: ${nb} bonds on ${np} particles, 2 bonds / particles differs from 6 by more than 0.01")
endif()
execute_process(COMMAND ${EXE} --no-plot --no-vtk --out ${OUT}/bad --Z -1
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "--Z = -1 is out of range: it must be > 0" OR out MATCHES "packing")
  message(FATAL_ERROR "--Z -1 should fail before packing; got status ${rc}: ${out} ${err}")
endif()
# --min-bonds: a negative count is refused before packing; a count the target Z cannot
# hold is an error naming both
execute_process(COMMAND ${EXE} --no-plot --no-vtk --out ${OUT}/bad --min-bonds -1
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "--min-bonds -1: must be >= 0" OR out MATCHES "packing")
  message(FATAL_ERROR "--min-bonds -1 should fail before packing; got status ${rc}: ${out} ${err}")
endif()
execute_process(COMMAND ${EXE} --no-plot --no-vtk --particles 1000 --min-bonds 5 --out ${OUT}/bad
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "min_bonds = 5 alone needs [0-9]+ bonds, more than the [0-9]+ of target Z = 5")
  message(FATAL_ERROR "--min-bonds 5 at Z = 5 should fail naming both; got status ${rc}: ${err}")
endif()
# a hole whose halo holds (almost) no particle is flagged, not reported as a value quietly
execute_process(COMMAND ${EXE} --no-plot --no-vtk --particles 1000 --lambda 0.05 --out ${OUT}/sparse
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT err MATCHES "warning: a halo at the hole edge holds only")
  message(FATAL_ERROR "a 1,000-disc tablet with lambda = 0.05 should warn about its empty halo; got status ${rc}: ${err}")
endif()
# --surface-correction: a drilled 2D ring stiffens a few beams at the cut, none softer,
# and the summary says how many; without the flag the summary says off; with a packed
# hole the option is refused (nothing was cut)
string(JSON sc GET "${js}" surface_correction)
if(sc)
  message(FATAL_ERROR "z6: surface_correction is ${sc} without --surface-correction")
endif()
run_job(ring_sc --particles 2000 --lambda 0.4 --surface-correction)
string(JSON sc GET "${js}" surface_correction)
string(JSON nlost GET "${js}" surface_correction_lost_bonds)
string(JSON nsc GET "${js}" surface_correction_beams_scaled)
string(JSON fmean GET "${js}" surface_correction_mean_factor)
string(JSON nb GET "${js}" bonds)
math(EXPR tenth "${nb} / 10")
if(NOT sc OR NOT nlost GREATER 0 OR NOT nsc GREATER 0 OR NOT nsc LESS tenth OR NOT fmean GREATER 1)
  message(FATAL_ERROR "ring_sc: surface_correction ${sc}, ${nlost} lost bonds, ${nsc} of ${nb} beams scaled by ${fmean} on average")
endif()
execute_process(COMMAND ${EXE} --no-plot --no-vtk --particles 1000 --lambda 0.4 --packed-hole --surface-correction
                        --out ${OUT}/bad
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "surface_correction needs a drilled hole")
  message(FATAL_ERROR "--packed-hole --surface-correction should be refused; got status ${rc}: ${err}")
endif()
# --law bpm: the same test on parallel bonds, calibrated first on a sample of the run's
# packing; the virtual test at the returned parameters gives nu_M within the calibration's
# 1e-3, the work of the platens is the stored energy (Clapeyron), and the centre lies
# within the guard above. In 3D the bonds are given (no calibration: seconds)
run_job(bpm --particles 2000 --law bpm)
string(JSON law GET "${js}" law)
string(JSON cal GET "${js}" bpm_calibrated)
string(JSON nu GET "${js}" bpm_calibration_nu_M)
string(JSON er GET "${js}" energy_ratio)
string(JSON sxx GET "${js}" sigma_xx_center)
string(JSON syy GET "${js}" sigma_yy_center)
string(JSON emu ERROR_VARIABLE e GET "${js}" E_mu)
if(NOT law STREQUAL "bpm" OR NOT cal OR nu LESS 0.239 OR nu GREATER 0.241 OR er LESS 0.999 OR er GREATER 1.001
   OR sxx GREATER -2.25 OR sxx LESS -3.75 OR syy LESS 0.75 OR syy GREATER 1.25 OR NOT e)
  message(FATAL_ERROR "bpm: law ${law}, calibrated ${cal}, nu_M ${nu}, energy_ratio ${er}, sigma* ${sxx}, ${syy}, "
                      "E_mu '${emu}' (expected bpm, true, 0.24 +- 1e-3, 1 +- 1e-3, -3 and 1 +- 25 %, no E_mu)")
endif()
run_job(bpm3d --dim 3 --particles 1500 --law bpm --E_c 1e10 --kn_over_ks 2.5)
string(JSON cal GET "${js}" bpm_calibrated)
string(JSON ec GET "${js}" E_c)
string(JSON er GET "${js}" energy_ratio)
if(cal OR NOT ec EQUAL 10000000000 OR er LESS 0.99 OR er GREATER 1.01)
  message(FATAL_ERROR "bpm3d: calibrated ${cal}, E_c ${ec}, energy_ratio ${er} (expected false, 1e10 as given, 1 +- 1e-2)")
endif()
foreach(bad "--law spring" "--law bpm --to-failure" "--law bpm --float" "--E_c 1e9" "--law bpm --E_c 1e9")
  separate_arguments(args UNIX_COMMAND "${bad}")
  execute_process(COMMAND ${EXE} --no-plot --no-vtk --particles 500 ${args} --out ${OUT}/bad
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "error: --")
    message(FATAL_ERROR "${bad} should be refused with status 2 and an error naming the option; got ${rc}: ${err}")
  endif()
endforeach()
message(STATUS "main job checks passed")
