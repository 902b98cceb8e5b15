# Tests mirror include/: tests/laws/cohesive_beam.cpp tests include/beamdem/laws/cohesive_beam.hpp.
# Every .cpp below tests/ (except consumer/, failtest/ and odr/) becomes one Catch2 executable,
# so adding a test is adding a file.
find_package(Catch2 2.13 REQUIRED)

option(BEAMDEM_FPE_TRAPS "Trap floating-point invalid/overflow/divide-by-zero in tests" OFF)
# The sanitizer preset's economies (docs/build-cost.md, "What CI spends"): the templated
# tests over two of the four spaces, and the cases tagged [heavy] (physics at sizes the
# Release run checks, whose code paths lighter cases run too) left to the Release run.
option(BEAMDEM_TEST_PAIRWISE_SPACES "Templated tests over (2, float) and (3, double) only" OFF)
option(BEAMDEM_TEST_SKIP_HEAVY "Leave the test cases tagged [heavy] out of ctest" OFF)
set(beamdem_test_args "")
if(BEAMDEM_TEST_SKIP_HEAVY)
  set(beamdem_test_args "~[heavy]")
endif()
# Whole executables of heavy physics: the calibration's virtual tests on full samples (their
# code, FIRE on a bonded packing, runs in the lighter tests too); not built when skipping.
set(beamdem_heavy_tests calibration/isotropy_3d.cpp calibration/verify_2d.cpp calibration/verify_3d.cpp)

add_library(beamdem_catch_main OBJECT main.cpp)
target_link_libraries(beamdem_catch_main PUBLIC beamdem_dev Catch2::Catch2)
if(BEAMDEM_FPE_TRAPS)
  target_compile_definitions(beamdem_catch_main PRIVATE BEAMDEM_FPE_TRAPS=1)
endif()

file(GLOB_RECURSE beamdem_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER beamdem_test_sources EXCLUDE REGEX "/(consumer|failtest|odr)/")
list(REMOVE_ITEM beamdem_test_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
# Tests of optional components, built where the component is found, labelled optional
# (.ci/run runs them after tools/ensure-deps --solvers).
list(REMOVE_ITEM beamdem_test_sources ${CMAKE_CURRENT_SOURCE_DIR}/solvers/cholmod.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/solvers/petsc.cpp)
if(BEAMDEM_TEST_SKIP_HEAVY)
  foreach(heavy ${beamdem_heavy_tests})
    list(REMOVE_ITEM beamdem_test_sources ${CMAKE_CURRENT_SOURCE_DIR}/${heavy})
  endforeach()
endif()
foreach(src ${beamdem_test_sources})
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${src})
  string(REGEX REPLACE "\\.cpp$" "" name ${rel})
  string(REPLACE "/" "_" name ${name})
  add_executable(test_${name} ${src} $<TARGET_OBJECTS:beamdem_catch_main>)
  target_link_libraries(test_${name} PRIVATE beamdem_dev Catch2::Catch2)
  target_include_directories(test_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(BEAMDEM_FPE_TRAPS)
    target_compile_definitions(test_${name} PRIVATE BEAMDEM_FPE_TRAPS=1)
  endif()
  if(BEAMDEM_TEST_PAIRWISE_SPACES)
    target_compile_definitions(test_${name} PRIVATE BEAMDEM_TEST_PAIRWISE_SPACES=1)
  endif()
  add_test(NAME ${name} COMMAND test_${name} ${beamdem_test_args})
endforeach()

if(TARGET beamdem::cholmod)
  add_executable(test_solvers_cholmod solvers/cholmod.cpp $<TARGET_OBJECTS:beamdem_catch_main>)
  target_link_libraries(test_solvers_cholmod PRIVATE beamdem_dev beamdem::cholmod Catch2::Catch2)
  target_include_directories(test_solvers_cholmod PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME solvers_cholmod COMMAND test_solvers_cholmod)
  set_tests_properties(solvers_cholmod PROPERTIES LABELS optional)
endif()
# PETSc's test stays out of a build with FPE traps (the sanitizer preset): the traps and the
# leak checker would test PETSc's, hypre's and OpenMPI's own kernels and start-up, not this
# library; the Release build's optional stage runs it.
if(TARGET beamdem::petsc AND NOT BEAMDEM_FPE_TRAPS)
  add_executable(test_solvers_petsc solvers/petsc.cpp $<TARGET_OBJECTS:beamdem_catch_main>)
  target_link_libraries(test_solvers_petsc PRIVATE beamdem_dev beamdem::petsc Catch2::Catch2)
  target_include_directories(test_solvers_petsc PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME solvers_petsc COMMAND test_solvers_petsc)
  set_tests_properties(solvers_petsc PROPERTIES LABELS optional ENVIRONMENT OMP_NUM_THREADS=1)
  # the [mpi] case on two ranks (--oversubscribe: CI machines may have fewer cores; OpenMPI
  # refuses to start as root, as CI containers run, without the two OMPI_ variables)
  add_test(NAME solvers_petsc_mpi COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe
                                          $<TARGET_FILE:test_solvers_petsc> "[mpi]")
  set_tests_properties(solvers_petsc_mpi PROPERTIES LABELS optional
                       ENVIRONMENT "OMP_NUM_THREADS=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()

# One definition of the bond loop whatever a unit's -march (issue #33): the two units of
# tests/odr, built with -march=x86-64 and -march=native into one executable, must agree on
# detail::batch_width and on the bond loads bit for bit. Both with -ffp-contract=off: a
# fused multiply-add is each unit's own choice and changes the last bits of any arithmetic,
# not the definition under test. Eigen's alignment is pinned on every unit, which Eigen
# asks of units built with different SIMD options (docs/design.md, "Build layout").
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_executable(test_odr_simd odr/main.cpp odr/portable.cpp odr/native.cpp)
  target_link_libraries(test_odr_simd PRIVATE beamdem::beamdem)
  target_compile_options(test_odr_simd PRIVATE -Wall -Wextra -Wpedantic -Werror=psabi -fno-math-errno -ffp-contract=off)
  target_compile_definitions(test_odr_simd PRIVATE EIGEN_MAX_ALIGN_BYTES=${BEAMDEM_SIMD_BYTES}
                                                   EIGEN_MAX_STATIC_ALIGN_BYTES=${BEAMDEM_SIMD_BYTES})
  set_source_files_properties(odr/portable.cpp PROPERTIES COMPILE_OPTIONS -march=x86-64)
  set_source_files_properties(odr/native.cpp PROPERTIES COMPILE_OPTIONS -march=native)
  add_test(NAME odr_simd COMMAND test_odr_simd)
endif()

# ctest -j starts the tests of higher COST first: the longest ones (seconds under the
# sanitizer preset, 2026-12-22) would otherwise start last and finish alone.
foreach(t scenes_diametral_fracture:150 packing_pack:63 packing_surface_correction:59
          scenes_diametral_compression_direct:57 integrate_velocity_verlet:60 scene_determinism:42
          scenes_diametral_compression:32 calibration_verify_2d:39 stress_halo:23 packing_stats:21)
  string(REPLACE ":" ";" tc ${t})
  list(GET tc 0 tname)
  list(GET tc 1 tcost)
  if(TEST ${tname})
    set_tests_properties(${tname} PROPERTIES COST ${tcost})
  endif()
endforeach()

# io/vtp.hpp compresses with zlib only when built with BEAMDEM_WITH_ZLIB (an optional
# dependency of the user's choice); test that path when zlib is on the machine.
find_package(ZLIB QUIET)
if(ZLIB_FOUND)
  target_compile_definitions(test_io_vtp PRIVATE BEAMDEM_WITH_ZLIB=1)
  target_link_libraries(test_io_vtp PRIVATE ZLIB::ZLIB)
endif()

# A reader that is not our own: VTK's Python reader (Debian python3-vtk9, installed by
# tools/ensure-deps) opens the .vtp files and the .pvd series test_io_vtp writes. Always
# registered: without python3-vtk9 it fails and says what to install (a skipped reader
# test would let a broken file format pass unnoticed).
execute_process(COMMAND /usr/bin/python3 -c "import vtkmodules.vtkIOXML" RESULT_VARIABLE beamdem_no_pyvtk
                OUTPUT_QUIET ERROR_QUIET)
if(NOT beamdem_no_pyvtk EQUAL 0)
  message(WARNING "beamdem: /usr/bin/python3 cannot import VTK: io_vtp_reader and example_main_job_vtp will fail "
                  "until python3-vtk9 is installed (tools/ensure-deps)")
endif()
set(vtp_dir ${CMAKE_CURRENT_BINARY_DIR}/vtp_reader)
add_test(NAME io_vtp_reader_files COMMAND test_io_vtp "[reader]")
set_tests_properties(io_vtp_reader_files PROPERTIES ENVIRONMENT BEAMDEM_VTP_READER_DIR=${vtp_dir}
                     FIXTURES_SETUP vtp_reader_files)
add_test(NAME io_vtp_reader COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_vtp.py ${vtp_dir})
set_tests_properties(io_vtp_reader PROPERTIES FIXTURES_REQUIRED vtp_reader_files)

# The package checks below (every header alone, misuse that must not compile, the
# installed package from a consumer) do not depend on the build type: the Release preset
# runs them, the sanitizer preset turns them off (BEAMDEM_BUILD_PACKAGE_TESTS=OFF), which
# saves it about 60 compiles.
option(BEAMDEM_BUILD_PACKAGE_TESTS "Build the header, failtest and consumer checks" ON)
if(NOT BEAMDEM_BUILD_PACKAGE_TESTS)
  return()
endif()

# Every public header compiles on its own: one generated translation unit per header.
file(GLOB_RECURSE beamdem_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/beamdem/*.hpp)
# the optional components' headers: checked by their own tests where the component is found
list(REMOVE_ITEM beamdem_headers ${PROJECT_SOURCE_DIR}/include/beamdem/solvers/cholmod.hpp
            ${PROJECT_SOURCE_DIR}/include/beamdem/solvers/petsc.hpp)
set(header_tus "")
foreach(h ${beamdem_headers})
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR}/include ${h})
  string(REGEX REPLACE "[/.]" "_" id ${rel})
  set(tu ${CMAKE_CURRENT_BINARY_DIR}/headers/${id}.cpp)
  file(CONFIGURE OUTPUT ${tu} CONTENT "#include <${rel}>\n#include <${rel}>  // include guard works\n")
  list(APPEND header_tus ${tu})
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/headers/main.cpp CONTENT "int main() { return 0; }\n")
add_executable(test_headers_standalone ${header_tus} ${CMAKE_CURRENT_BINARY_DIR}/headers/main.cpp)
target_link_libraries(test_headers_standalone PRIVATE beamdem_dev)
add_test(NAME headers_standalone COMMAND test_headers_standalone)

# Misuse must fail to compile, with our message: each failtest/*.cpp is built by ctest
# and the test passes only if the build fails and prints the expected static_assert text
# (the first line "// expect: <text>" of the file).
file(GLOB beamdem_failtests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/failtest/*.cpp)
foreach(src ${beamdem_failtests})
  get_filename_component(name ${src} NAME_WE)
  add_executable(failtest_${name} EXCLUDE_FROM_ALL ${src})
  target_link_libraries(failtest_${name} PRIVATE beamdem::beamdem)
  file(STRINGS ${src} expect_line REGEX "^// expect: " LIMIT_COUNT 1)
  string(REGEX REPLACE "^// expect: " "" expect "${expect_line}")
  add_test(NAME failtest_${name}
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target failtest_${name})
  set_tests_properties(failtest_${name} PROPERTIES PASS_REGULAR_EXPRESSION "${expect}")
endforeach()

# The installed package works for a consumer: install into a scratch prefix, then
# configure, build and run tests/consumer against it with find_package(beamdem CONFIG),
# once on the core target alone (consumer_*: no OpenMP, which tests/consumer checks) and
# once with the component openmp (consumer_openmp_*).
set(consumer_prefix ${CMAKE_CURRENT_BINARY_DIR}/consumer-prefix)
add_test(NAME consumer_install
         COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${consumer_prefix})
set_tests_properties(consumer_install PROPERTIES FIXTURES_SETUP consumer_installed)
foreach(variant consumer:OFF consumer_openmp:ON)
  string(REPLACE ":" ";" v ${variant})
  list(GET v 0 c)
  list(GET v 1 c_openmp)
  add_test(NAME ${c}_build
           COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/consumer
                   -B ${CMAKE_CURRENT_BINARY_DIR}/${c}-build
                   -DCMAKE_PREFIX_PATH=${consumer_prefix} -DCMAKE_BUILD_TYPE=Release
                   -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER} -DBEAMDEM_CONSUMER_OPENMP=${c_openmp})
  add_test(NAME ${c}_compile
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_CURRENT_BINARY_DIR}/${c}-build)
  add_test(NAME ${c}_run COMMAND ${CMAKE_CURRENT_BINARY_DIR}/${c}-build/consumer)
  set_tests_properties(${c}_build PROPERTIES FIXTURES_REQUIRED consumer_installed FIXTURES_SETUP ${c}_configured)
  set_tests_properties(${c}_compile PROPERTIES FIXTURES_REQUIRED ${c}_configured FIXTURES_SETUP ${c}_built)
  set_tests_properties(${c}_run PROPERTIES FIXTURES_REQUIRED ${c}_built)
endforeach()
add_test(NAME readme_snippet
         COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md
                 -DPROGRAM=${CMAKE_CURRENT_SOURCE_DIR}/consumer/main.cpp
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_snippet.cmake)

# The optional 3D finite element reference (tools/fe_reference, docs/fe-reference.md),
# checked against closed forms when configured with -DBEAMDEM_FE_TESTS=ON after
# `tools/ensure-deps --fe` (.ci/run does both after the README's test command); about 45 s.
# Off by default, so the default test run is the same on every machine.
option(BEAMDEM_FE_TESTS "Test the optional FE reference (needs tools/ensure-deps --fe)" OFF)
if(BEAMDEM_FE_TESTS)
  execute_process(COMMAND /usr/bin/python3 -c "import dolfinx, gmsh"
                  RESULT_VARIABLE beamdem_fe_missing OUTPUT_QUIET ERROR_QUIET)
  if(NOT beamdem_fe_missing EQUAL 0)
    message(FATAL_ERROR "BEAMDEM_FE_TESTS=ON: /usr/bin/python3 cannot import dolfinx and gmsh; run tools/ensure-deps --fe")
  endif()
  add_test(NAME fe_reference COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/fe_reference_check)
  set_tests_properties(fe_reference PROPERTIES TIMEOUT 300 ENVIRONMENT "OMP_NUM_THREADS=1" LABELS optional)
endif()
