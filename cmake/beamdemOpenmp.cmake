# The optional component `openmp`: beamdem's bond, contact and particle loops on OpenMP
# threads (detail/parallel.hpp; results bit-identical for any thread count). The core
# target beamdem::beamdem carries no OpenMP, so a program that does not ask for it gets no
# -fopenmp and no libgomp, and the same loops run serially with the same results. Defines
# the INTERFACE target beamdem::openmp (beamdem::beamdem plus OpenMP::OpenMP_CXX) and sets
# beamdem_openmp_FOUND. Included by beamdem's own build (BEAMDEM_OPENMP=ON) and by the
# installed beamdemConfig.cmake for find_package(beamdem COMPONENTS openmp).
if(NOT TARGET beamdem::openmp)
  find_package(OpenMP QUIET COMPONENTS CXX)
  if(OpenMP_CXX_FOUND)
    add_library(beamdem::openmp INTERFACE IMPORTED)
    set_target_properties(beamdem::openmp PROPERTIES
      INTERFACE_LINK_LIBRARIES "beamdem::beamdem;OpenMP::OpenMP_CXX")
  endif()
endif()
if(TARGET beamdem::openmp)
  set(beamdem_openmp_FOUND TRUE)
else()
  set(beamdem_openmp_FOUND FALSE)
endif()
