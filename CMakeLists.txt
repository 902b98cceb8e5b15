cmake_minimum_required(VERSION 3.20)
project(beamdem VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Header-only DEM with cohesive Euler-Bernoulli beam bonds")

set(BEAMDEM_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(BEAMDEM_TOP_LEVEL ON)
endif()

option(BEAMDEM_BUILD_TESTS "Build the tests" ${BEAMDEM_TOP_LEVEL})
option(BEAMDEM_BUILD_EXAMPLES "Build the examples" ${BEAMDEM_TOP_LEVEL})
option(BEAMDEM_BUILD_BENCH "Build the Google Benchmark targets" ${BEAMDEM_TOP_LEVEL})
option(BEAMDEM_OPENMP "Build the tests, examples and benches on beamdem::openmp (OpenMP threads)" ON)

if(BEAMDEM_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

add_library(beamdem INTERFACE)
add_library(beamdem::beamdem ALIAS beamdem)
target_compile_features(beamdem INTERFACE cxx_std_20)
target_include_directories(beamdem INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(beamdem INTERFACE Eigen3::Eigen Boost::headers)

# OpenMP is the component `openmp` (beamdem::openmp), not part of beamdem::beamdem: a
# consumer opts in with find_package(beamdem COMPONENTS openmp). Our own targets use it
# when BEAMDEM_OPENMP is ON (through beamdem_dev, below).
if(BEAMDEM_OPENMP)
  include(cmake/beamdemOpenmp.cmake)
  if(NOT beamdem_openmp_FOUND)
    message(FATAL_ERROR "beamdem: BEAMDEM_OPENMP=ON but the compiler has no OpenMP (GCC's libgomp); "
                        "install it or configure with -DBEAMDEM_OPENMP=OFF")
  endif()
endif()

# Optional solver backends, each an INTERFACE target when its library is on the machine
# (tools/ensure-deps --solvers installs them); the default build needs none of them.
include(cmake/beamdemCholmod.cmake)
if(beamdem_cholmod_FOUND)
  message(STATUS "beamdem: CHOLMOD found, component cholmod (solvers/cholmod.hpp) on")
else()
  message(STATUS "beamdem: CHOLMOD not found (Debian libsuitesparse-dev; tools/ensure-deps --solvers), component cholmod off")
endif()
include(cmake/beamdemPetsc.cmake)
if(beamdem_petsc_FOUND)
  message(STATUS "beamdem: PETSc ${BEAMDEM_PETSC_VERSION} found, component petsc (solvers/petsc.hpp) on")
else()
  message(STATUS "beamdem: PETSc or MPI not found (Debian petsc-dev; tools/ensure-deps --solvers), component petsc off")
endif()

install(TARGETS beamdem EXPORT beamdemTargets)
install(DIRECTORY include/beamdem DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT beamdemTargets NAMESPACE beamdem::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/beamdem)
configure_package_config_file(cmake/beamdemConfig.cmake.in
  ${PROJECT_BINARY_DIR}/beamdemConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/beamdem)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/beamdemConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/beamdemConfig.cmake ${PROJECT_BINARY_DIR}/beamdemConfigVersion.cmake
              cmake/beamdemCholmod.cmake cmake/beamdemPetsc.cmake cmake/beamdemOpenmp.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/beamdem)

# Warnings and flags for our own targets (not propagated to users).
add_library(beamdem_dev INTERFACE)
target_link_libraries(beamdem_dev INTERFACE beamdem::beamdem)
if(BEAMDEM_OPENMP)
  target_link_libraries(beamdem_dev INTERFACE beamdem::openmp)
endif()
target_compile_options(beamdem_dev INTERFACE -Wall -Wextra -Wpedantic -Wno-maybe-uninitialized -fno-math-errno
  $<$<CONFIG:Release>:-march=native>)

if(BEAMDEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BEAMDEM_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(BEAMDEM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
