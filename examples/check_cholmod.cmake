# ctest example_main_job_cholmod (label optional, where the component cholmod is found):
# the main job on the same small 2D disc with --solver direct (eigen_ldlt) and --solver
# cholmod must reach the same equilibrium: the two backends solve the same linear systems,
# so the load F and the centre stresses agree to the Newton tolerance (1e-6 relative here),
# and the summary names the backend.
cmake_minimum_required(VERSION 3.20)
foreach(s direct cholmod)
  execute_process(COMMAND ${EXE} --particles 3000 --solver ${s} --no-plot --no-vtk --out ${OUT}/${s}
                          --json ${OUT}/${s}.json
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "diametral_compression --solver ${s}: exit status ${rc}\n${out}\n${err}")
  endif()
  file(READ ${OUT}/${s}.json js_${s})
endforeach()
string(JSON backend GET "${js_cholmod}" direct_backend)
if(NOT backend STREQUAL "cholmod_llt")
  message(FATAL_ERROR "--solver cholmod ran on '${backend}', not cholmod_llt")
endif()
foreach(key F sigma_xx_center sigma_yy_center sigma_xx_center_halo sigma_yy_center_halo)
  string(JSON a GET "${js_direct}" ${key})
  string(JSON b GET "${js_cholmod}" ${key})
  # CMake has no floating-point arithmetic: awk compares
  execute_process(COMMAND awk "BEGIN { d = (${a}) - (${b}); if (d < 0) d = -d; s = (${a}); if (s < 0) s = -s; exit !(d <= 1e-6 * s) }"
                  RESULT_VARIABLE same)
  if(NOT same EQUAL 0)
    message(FATAL_ERROR "${key}: direct ${a}, cholmod ${b}: differ by more than 1e-6 relative")
  endif()
  message(STATUS "${key}: direct ${a}, cholmod ${b}")
endforeach()
