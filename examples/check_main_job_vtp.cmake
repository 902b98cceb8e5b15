# ctest example_main_job_vtp: the main job's VTK XML files opened by VTK's own reader
# (scripts/check_main_job_vtp.py on Debian's /usr/bin/python3 with python3-vtk9): the
# solved state and the time series of a small 2D run to failure, and the solved state of a
# small 3D tablet (the six independent tensor components). Its 2D series is the input of
# example_main_job_paraview (scripts/paraview_fracture.py), where pvbatch is found.
cmake_minimum_required(VERSION 3.20)

function(run_job dir)
  execute_process(COMMAND ${EXE} --no-plot --out ${OUT}/${dir} ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${dir}: exit status ${rc}\n${out}\n${err}")
  endif()
endfunction()

function(check dir)
  execute_process(COMMAND /usr/bin/python3 ${SCRIPTS}/check_main_job_vtp.py ${OUT}/${dir} ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${out}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "check_main_job_vtp.py ${dir}: exit status ${rc}\n${out}\n${err}")
  endif()
endfunction()

file(REMOVE_RECURSE ${OUT})
run_job(fracture_2d --particles 600 --to-failure --snapshots 4)
check(fracture_2d --series)
run_job(static_3d --dim 3 --particles 1500)
check(static_3d)

