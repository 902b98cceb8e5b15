# One Google Benchmark executable per bench/*.cpp (bench/beam_kernel.cpp -> bench_beam_kernel).
find_package(benchmark REQUIRED)
file(GLOB beamdem_benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${beamdem_benches})
  get_filename_component(name ${src} NAME_WE)
  add_executable(bench_${name} ${src})
  target_link_libraries(bench_${name} PRIVATE beamdem_dev benchmark::benchmark)
  target_include_directories(bench_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()

# bench/solvers.cpp also times the optional CHOLMOD backend where the component is found.
if(TARGET beamdem::cholmod)
  target_link_libraries(bench_solvers PRIVATE beamdem::cholmod)
  target_compile_definitions(bench_solvers PRIVATE BEAMDEM_BENCH_CHOLMOD=1)
endif()
# ... and the optional PETSc backend (GAMG and BoomerAMG on the 3D tangent).
if(TARGET beamdem::petsc)
  target_link_libraries(bench_solvers PRIVATE beamdem::petsc)
  target_compile_definitions(bench_solvers PRIVATE BEAMDEM_BENCH_PETSC=1)
endif()
