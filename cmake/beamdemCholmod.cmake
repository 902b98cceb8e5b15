# The optional component `cholmod` (solvers/cholmod.hpp): SuiteSparse's CHOLMOD, from Debian
# libsuitesparse-dev, which ships no CMake package of its own in Debian 12 (SuiteSparse
# 5.12), so it is found by header and library. Defines the INTERFACE target
# beamdem::cholmod (beamdem::beamdem plus CHOLMOD) and sets beamdem_cholmod_FOUND.
# Included by beamdem's own build and by the installed beamdemConfig.cmake.
if(NOT TARGET beamdem::cholmod)
  find_path(BEAMDEM_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  find_library(BEAMDEM_CHOLMOD_LIBRARY cholmod)
  find_library(BEAMDEM_SUITESPARSECONFIG_LIBRARY suitesparseconfig)
  mark_as_advanced(BEAMDEM_CHOLMOD_INCLUDE_DIR BEAMDEM_CHOLMOD_LIBRARY BEAMDEM_SUITESPARSECONFIG_LIBRARY)
  if(BEAMDEM_CHOLMOD_INCLUDE_DIR AND BEAMDEM_CHOLMOD_LIBRARY AND BEAMDEM_SUITESPARSECONFIG_LIBRARY)
    add_library(beamdem::cholmod INTERFACE IMPORTED)
    set_target_properties(beamdem::cholmod PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES "${BEAMDEM_CHOLMOD_INCLUDE_DIR}"
      INTERFACE_LINK_LIBRARIES "beamdem::beamdem;${BEAMDEM_CHOLMOD_LIBRARY};${BEAMDEM_SUITESPARSECONFIG_LIBRARY}")
  endif()
endif()
if(TARGET beamdem::cholmod)
  set(beamdem_cholmod_FOUND TRUE)
else()
  set(beamdem_cholmod_FOUND FALSE)
endif()
