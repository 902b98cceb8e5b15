cmake_minimum_required(VERSION 3.20)
project(beamdem_consumer LANGUAGES CXX)
# Two consumers of the installed package (tests/CMakeLists.txt builds both): the default
# one links the core target, which must bring no OpenMP (no lookup, no -fopenmp, no
# libgomp: the program still links, its loops run serially); with
# -DBEAMDEM_CONSUMER_OPENMP=ON it opts in with the component openmp.
option(BEAMDEM_CONSUMER_OPENMP "Link beamdem::openmp (find_package COMPONENTS openmp)" OFF)
if(BEAMDEM_CONSUMER_OPENMP)
  find_package(beamdem CONFIG REQUIRED COMPONENTS openmp)
  set(beamdem_target beamdem::openmp)
else()
  find_package(beamdem CONFIG REQUIRED)
  if(TARGET OpenMP::OpenMP_CXX)
    message(FATAL_ERROR "find_package(beamdem) without COMPONENTS openmp looked up OpenMP")
  endif()
  set(beamdem_target beamdem::beamdem)
endif()
add_executable(consumer main.cpp interface_check.cpp)
target_link_libraries(consumer PRIVATE ${beamdem_target})
target_compile_definitions(consumer PRIVATE BEAMDEM_CONSUMER_OPENMP=$<BOOL:${BEAMDEM_CONSUMER_OPENMP}>)
