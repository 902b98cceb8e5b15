# ctest example_main_job_gamg (label optional, where the component petsc is found): the
# main job on the same small 3D tablet with --solver direct (eigen_ldlt, a direct factor)
# and --solver gamg (PETSc's CG with GAMG to a relative residual of 1e-10) must reach the
# same equilibrium: both run modified Newton on the same rest tangent to the same residual
# (tolerance / 100 = 1e-6 F), so the load F and the centre stresses agree to about that
# (1e-6 relative here; they agreed to 1e-11 on 2026-12-22), and the summary names the backend.
# With -DMPIEXEC=... (ctest example_main_job_gamg_mpi): --solver gamg on one rank against
# the same under `mpirun -np 2`, every rank packing the same tablet and the solves split
# across the two (the same tolerance; 1e-11 on 2026-12-22).
cmake_minimum_required(VERSION 3.20)
set(common --dim 3 --particles 3000 --no-plot --no-vtk)
if(DEFINED MPIEXEC)
  set(runs one two)
  set(cmd_one ${EXE} ${common} --solver gamg)
  set(cmd_two ${MPIEXEC} -n 2 --oversubscribe ${EXE} ${common} --solver gamg)
else()
  set(runs one two)
  set(cmd_one ${EXE} ${common} --solver direct)
  set(cmd_two ${EXE} ${common} --solver gamg)
endif()
foreach(s ${runs})
  execute_process(COMMAND ${cmd_${s}} --out ${OUT}/${s} --json ${OUT}/${s}.json
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${cmd_${s}}: exit status ${rc}\n${out}\n${err}")
  endif()
  file(READ ${OUT}/${s}.json js_${s})
endforeach()
string(JSON backend GET "${js_two}" direct_backend)
string(JSON solver GET "${js_two}" solver)
if(NOT backend STREQUAL "petsc_gamg" OR NOT solver STREQUAL "gamg")
  message(FATAL_ERROR "--solver gamg ran on '${backend}' (solver '${solver}'), not petsc_gamg")
endif()
if(DEFINED MPIEXEC AND NOT out MATCHES "petsc_gamg on 2 ranks")
  message(FATAL_ERROR "the mpirun -np 2 run did not solve on 2 ranks:\n${out}")
endif()
foreach(key F sigma_xx_center sigma_yy_center sigma_xx_center_halo sigma_yy_center_halo)
  string(JSON a GET "${js_one}" ${key})
  string(JSON b GET "${js_two}" ${key})
  # CMake has no floating-point arithmetic: awk compares
  execute_process(COMMAND awk "BEGIN { d = (${a}) - (${b}); if (d < 0) d = -d; s = (${a}); if (s < 0) s = -s; exit !(d <= 1e-6 * s) }"
                  RESULT_VARIABLE same)
  if(NOT same EQUAL 0)
    message(FATAL_ERROR "${key}: ${cmd_one}: ${a}, ${cmd_two}: ${b}: differ by more than 1e-6 relative")
  endif()
  message(STATUS "${key}: ${a} (first run), ${b} (second)")
endforeach()
