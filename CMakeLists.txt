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

# Bytes per SIMD batch of the bond loop (detail::simd_bytes, laws/cohesive_beam.hpp): one
# value for every unit of every program that uses the target, exported with it, so that
# units built with different -march still see one definition of the bond loop (issue #33).
# Default: the widest vector register under the flags of our own Release targets
# (-march=native, beamdem_dev below), found once at the first configure; set 16 for an
# install meant for other machines (every x86-64 and AArch64 has 16-byte registers).
if(NOT DEFINED CACHE{BEAMDEM_SIMD_BYTES})
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_QUIET ON)
  if(CMAKE_BUILD_TYPE STREQUAL "Release")
    set(CMAKE_REQUIRED_FLAGS -march=native)
  endif()
  check_cxx_source_compiles("#ifndef __AVX512F__\n#error no AVX-512\n#endif\nint main() {}" BEAMDEM_TARGET_AVX512F)
  check_cxx_source_compiles("#ifndef __AVX__\n#error no AVX\n#endif\nint main() {}" BEAMDEM_TARGET_AVX)
  unset(CMAKE_REQUIRED_FLAGS)
  set(beamdem_simd_default 16)
  if(BEAMDEM_TARGET_AVX512F)
    set(beamdem_simd_default 64)
  elseif(BEAMDEM_TARGET_AVX)
    set(beamdem_simd_default 32)
  endif()
  set(BEAMDEM_SIMD_BYTES ${beamdem_simd_default} CACHE STRING
      "Bytes per SIMD batch of bond loads (16, 32 or 64), one value for every unit using beamdem")
  set_property(CACHE BEAMDEM_SIMD_BYTES PROPERTY STRINGS 16 32 64)
endif()
if(NOT BEAMDEM_SIMD_BYTES MATCHES "^(16|32|64)$")
  message(FATAL_ERROR "beamdem: BEAMDEM_SIMD_BYTES = ${BEAMDEM_SIMD_BYTES} must be 16, 32 or 64")
endif()
message(STATUS "beamdem: SIMD batches of ${BEAMDEM_SIMD_BYTES} bytes (BEAMDEM_SIMD_BYTES)")
target_compile_definitions(beamdem INTERFACE BEAMDEM_SIMD_BYTES=${BEAMDEM_SIMD_BYTES})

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
