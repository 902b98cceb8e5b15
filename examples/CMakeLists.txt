# One executable per examples/<NN_name>/main.cpp, named after the folder without its
# number (examples/01_single_beam -> single_beam), plus the main job diametral_compression.
# The other .cpp files of a folder are its further translation units (the main job's one
# per dimension and scalar, the calibration's virtual tests one per dimension: 04_calibration
# is main.cpp, virtual_tests_2.cpp, virtual_tests_3.cpp), which keeps each compile under a
# minute and 1.5 GB.
file(GLOB beamdem_examples CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/main.cpp)
foreach(src ${beamdem_examples})
  get_filename_component(dir ${src} DIRECTORY)
  get_filename_component(name ${dir} NAME)
  string(REGEX REPLACE "^[0-9]+_" "" name ${name})
  file(GLOB srcs CONFIGURE_DEPENDS ${dir}/*.cpp)
  add_executable(${name} ${srcs})
  target_link_libraries(${name} PRIVATE beamdem_dev)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
# The main job's --solver cholmod: one unit of its own, on CHOLMOD where the optional
# component is found (so finding it later rebuilds that unit alone), else a stub that says
# how to get it.
set(dc_dir ${CMAKE_CURRENT_SOURCE_DIR}/05_diametral_compression)
if(TARGET beamdem::cholmod)
  add_library(diametral_compression_cholmod OBJECT ${dc_dir}/cholmod/on.cpp)
  target_link_libraries(diametral_compression_cholmod PRIVATE beamdem_dev beamdem::cholmod)
  # the libraries only: CHOLMOD's include path on the other units would rebuild them all
  target_link_libraries(diametral_compression PRIVATE ${BEAMDEM_CHOLMOD_LIBRARY} ${BEAMDEM_SUITESPARSECONFIG_LIBRARY})
else()
  add_library(diametral_compression_cholmod OBJECT ${dc_dir}/cholmod/off.cpp)
  target_link_libraries(diametral_compression_cholmod PRIVATE beamdem_dev)
endif()
target_include_directories(diametral_compression_cholmod PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_sources(diametral_compression PRIVATE $<TARGET_OBJECTS:diametral_compression_cholmod>)
# The commit in summary.json: cmake/git_commit.cmake runs at every build and rewrites the
# header only when the commit (or its -dirty mark) changes; only provenance.cpp includes it.
set(beamdem_git_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(beamdem_git_commit
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${beamdem_git_dir}/beamdem_git_commit.hpp
                          -P ${PROJECT_SOURCE_DIR}/cmake/git_commit.cmake
                  BYPRODUCTS ${beamdem_git_dir}/beamdem_git_commit.hpp VERBATIM)
add_dependencies(diametral_compression beamdem_git_commit)
set_source_files_properties(${dc_dir}/provenance.cpp PROPERTIES INCLUDE_DIRECTORIES ${beamdem_git_dir})
# --solver gamg: the same on PETSc (petsc/on.cpp, the optional component petsc), else a stub.
if(TARGET beamdem::petsc)
  add_library(diametral_compression_petsc OBJECT ${dc_dir}/petsc/on.cpp)
  target_link_libraries(diametral_compression_petsc PRIVATE beamdem_dev beamdem::petsc)
  target_link_libraries(diametral_compression PRIVATE ${BEAMDEM_PETSC_LINK_LIBRARIES} MPI::MPI_CXX)
else()
  add_library(diametral_compression_petsc OBJECT ${dc_dir}/petsc/off.cpp)
  target_link_libraries(diametral_compression_petsc PRIVATE beamdem_dev)
endif()
target_include_directories(diametral_compression_petsc PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_sources(diametral_compression PRIVATE $<TARGET_OBJECTS:diametral_compression_petsc>)

if(BEAMDEM_BUILD_TESTS)
  # The main job end to end on small tablets: exit status, summary.json keys, the halo
  # sweeps against the main reading, and a bad option list (check_main_job.cmake).
  add_test(NAME example_diametral_compression
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:diametral_compression>
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/check_main_job
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_main_job.cmake)
  set_tests_properties(example_diametral_compression PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1)
  # cmake/git_commit.cmake: the checkout's commit, "unknown" outside a checkout, and no
  # rewrite when nothing changed (check_git_commit.cmake)
  add_test(NAME git_commit_header
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DSCRIPT=${PROJECT_SOURCE_DIR}/cmake/git_commit.cmake
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/check_git_commit -P ${CMAKE_CURRENT_SOURCE_DIR}/check_git_commit.cmake)
endif()

if(BEAMDEM_BUILD_TESTS)
  # The main job's stress.vtp and fracture.pvd opened by VTK's own reader, always run (it
  # fails, saying so, where /usr/bin/python3 lacks python3-vtk9: tools/ensure-deps installs
  # it); the ParaView script too, where pvbatch is found (check_main_job_vtp.cmake).
  set(vtp_out ${CMAKE_CURRENT_BINARY_DIR}/check_main_job_vtp)
  add_test(NAME example_main_job_vtp
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:diametral_compression> -DSCRIPTS=${PROJECT_SOURCE_DIR}/scripts
                   -DOUT=${vtp_out} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_main_job_vtp.cmake)
  set_tests_properties(example_main_job_vtp PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1 FIXTURES_SETUP main_job_vtp)
  # A 2D run to failure stopped by SIGTERM (and SIGKILL) at random moments: every file in
  # --out complete and valid or absent, the static summary kept (scripts/check_sigterm.py
  # prints the seed of its moments; --seed S replays them)
  add_test(NAME example_main_job_sigterm
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_sigterm.py $<TARGET_FILE:diametral_compression>
                   ${CMAKE_CURRENT_BINARY_DIR}/check_sigterm)
  set_tests_properties(example_main_job_sigterm PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1 TIMEOUT 300)
  # The same run stopped by SIGTERM and resumed from its checkpoint, on the packing the first
  # run saved: the summary, the loading curve, the broken bonds and the snapshots equal the
  # uninterrupted run's bit for bit (scripts/check_resume.py; --seed S replays the moment)
  add_test(NAME example_main_job_resume
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_resume.py $<TARGET_FILE:diametral_compression>
                   ${CMAKE_CURRENT_BINARY_DIR}/check_resume)
  set_tests_properties(example_main_job_resume PROPERTIES ENVIRONMENT OMP_NUM_THREADS=2 TIMEOUT 300)
  # ParaView on that series: spheres by radius, coloured by a tensor component, the broken
  # bonds; the script checks what the pipeline sees and writes a picture. Debian's pvbatch
  # needs an X display, so it runs under xvfb-run, whose Xvfb must not reset when its first
  # client leaves (-noreset: without it a third of the runs lost the display, "bad X server
  # connection"); without either program the test is off (tools/ensure-deps --paraview
  # installs both). Label optional: not every machine has it.
  find_program(BEAMDEM_PVBATCH pvbatch)
  find_program(BEAMDEM_XVFB_RUN xvfb-run)
  # pvbatch runs its script on the paraview Python package (Debian's python3-paraview, which
  # another install can remove: it conflicts with python3-vtk9), looked for at every configure
  set(paraview_python 1)
  if(BEAMDEM_PVBATCH)
    execute_process(COMMAND /usr/bin/python3 -c "import importlib.util, sys; sys.exit(importlib.util.find_spec('paraview') is None)"
                    RESULT_VARIABLE paraview_python OUTPUT_QUIET ERROR_QUIET)
  endif()
  if(BEAMDEM_PVBATCH AND NOT paraview_python EQUAL 0)
    message(STATUS "beamdem: pvbatch found without its Python package (python3-paraview), the ParaView script test "
                   "(scripts/paraview_fracture.py) is off; tools/ensure-deps --paraview installs it")
  elseif(BEAMDEM_PVBATCH AND BEAMDEM_XVFB_RUN)
    add_test(NAME example_main_job_paraview
             COMMAND ${BEAMDEM_XVFB_RUN} -a -s "-noreset -screen 0 1280x1024x24" ${BEAMDEM_PVBATCH} ${PROJECT_SOURCE_DIR}/scripts/paraview_fracture.py
                     ${vtp_out}/fracture_2d/fracture.pvd ${vtp_out}/fracture_2d.png XX)
    set_tests_properties(example_main_job_paraview PROPERTIES FIXTURES_REQUIRED main_job_vtp LABELS optional)
  elseif(BEAMDEM_PVBATCH)
    message(STATUS "beamdem: xvfb-run not found (Debian's pvbatch needs an X display), the ParaView script test "
                   "(scripts/paraview_fracture.py) is off; tools/ensure-deps --paraview installs it")
  else()
    message(STATUS "beamdem: pvbatch not found, the ParaView script test (scripts/paraview_fracture.py) is off; "
                   "tools/ensure-deps --paraview installs it")
  endif()
endif()

if(BEAMDEM_BUILD_TESTS)
  # The tutorial reads the same centre as the main job on the same small disc (check_tutorial.cmake).
  add_test(NAME example_tutorial
           COMMAND ${CMAKE_COMMAND} -DTUTORIAL=$<TARGET_FILE:tutorial> -DEXE=$<TARGET_FILE:diametral_compression>
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/check_tutorial
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_tutorial.cmake)
  set_tests_properties(example_tutorial PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1)
endif()

if(BEAMDEM_BUILD_TESTS AND TARGET beamdem::cholmod)
  # --solver cholmod against --solver direct on the same disc (check_cholmod.cmake).
  add_test(NAME example_main_job_cholmod
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:diametral_compression>
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/check_cholmod -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cholmod.cmake)
  set_tests_properties(example_main_job_cholmod PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1 LABELS optional)
endif()

if(BEAMDEM_BUILD_TESTS AND TARGET beamdem::petsc)
  # --solver gamg against --solver direct on the same 3D tablet (check_gamg.cmake).
  add_test(NAME example_main_job_gamg
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:diametral_compression>
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/check_gamg -P ${CMAKE_CURRENT_SOURCE_DIR}/check_gamg.cmake)
  set_tests_properties(example_main_job_gamg PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1 LABELS optional)
  # --solver gamg on one rank against mpirun -np 2 (OpenMPI refuses root without the OMPI_ pair)
  add_test(NAME example_main_job_gamg_mpi
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:diametral_compression> -DMPIEXEC=${MPIEXEC_EXECUTABLE}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/check_gamg_mpi -P ${CMAKE_CURRENT_SOURCE_DIR}/check_gamg.cmake)
  set_tests_properties(example_main_job_gamg_mpi PROPERTIES LABELS optional
                       ENVIRONMENT "OMP_NUM_THREADS=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()

if(BEAMDEM_BUILD_TESTS)
  # The micro strength calibration end to end on one small 2D sample (a few seconds).
  add_test(NAME example_calibration_strength
           COMMAND calibration --strength --dim 2 --particles 600 --seeds 11 --sigma_t 1e6
                   --json ${CMAKE_CURRENT_BINARY_DIR}/calibration_strength.json)
  set_tests_properties(example_calibration_strength PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1
                       PASS_REGULAR_EXPRESSION "sigma_f = sigma_t / ratio = [0-9.e+]+ Pa")
endif()

if(BEAMDEM_BUILD_TESTS)
  # Every example against a table of bad command lines (exit 2, the option named, before
  # any work), its --help and --version, and run_program against shell metacharacters
  # (check_bad_input.cmake). Each case exits before packing: the test takes seconds.
  add_executable(spawn_check common/spawn_check.cpp)
  target_link_libraries(spawn_check PRIVATE beamdem_dev)
  target_include_directories(spawn_check PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME example_bad_input
           COMMAND ${CMAKE_COMMAND} -DVERSION=${PROJECT_VERSION}
                   -DVERSION_HEADER=${PROJECT_SOURCE_DIR}/include/beamdem/version.hpp
                   -DSINGLE_BEAM=$<TARGET_FILE:single_beam> -DCANTILEVER=$<TARGET_FILE:cantilever>
                   -DPACKING=$<TARGET_FILE:packing> -DCALIBRATION=$<TARGET_FILE:calibration>
                   -DANALYTIC_TABLES=$<TARGET_FILE:analytic_tables>
                   -DMAIN_JOB=$<TARGET_FILE:diametral_compression> -DSPAWN_CHECK=$<TARGET_FILE:spawn_check>
                   -DQUASI_STATIC_FRACTURE=$<TARGET_FILE:quasi_static_fracture>
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/check_bad_input
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_input.cmake)
  set_tests_properties(example_bad_input PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1 TIMEOUT 120)
  # One spelling per quantity and one --dim default across the examples' --help
  # (check_cli.cmake). The tutorial is left out: it takes one positional argument and no
  # options, by design (one screen of the library's public headers).
  add_test(NAME example_cli_convention
           COMMAND ${CMAKE_COMMAND} -DCLI_HEADER=${CMAKE_CURRENT_SOURCE_DIR}/common/cli.hpp
                   "-DEXES=single_beam=$<TARGET_FILE:single_beam>;cantilever=$<TARGET_FILE:cantilever>;packing=$<TARGET_FILE:packing>;calibration=$<TARGET_FILE:calibration>;diametral_compression=$<TARGET_FILE:diametral_compression>;quasi_static_fracture=$<TARGET_FILE:quasi_static_fracture>;analytic_tables=$<TARGET_FILE:analytic_tables>"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
endif()
