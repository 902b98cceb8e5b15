# The optional component `petsc` (solvers/petsc.hpp): PETSc's conjugate gradients with
# algebraic multigrid, from Debian petsc-dev (PETSc 3.18 on OpenMPI in Debian 12), found
# with pkg-config (PETSc ships a petsc.pc, no CMake package) and MPI
# (PETSc's headers include mpi.h, which petsc.pc does not locate). Defines the INTERFACE
# target beamdem::petsc (beamdem::beamdem, PETSc and MPI) and sets beamdem_petsc_FOUND.
# MPI is looked up for C++ (beamdem is a C++ project: FindMPI's C component would need
# the C language enabled), without the deprecated MPI C++ bindings.
# Only PETSc's include directories and libraries are taken from petsc.pc, not its other
# compile flags (Debian's adds -D_FORTIFY_SOURCE=2, a warning in a build without -O).
# Included by beamdem's own build and by the installed beamdemConfig.cmake.
if(NOT TARGET beamdem::petsc)
  find_package(PkgConfig QUIET)
  if(PKG_CONFIG_FOUND)
    pkg_check_modules(BEAMDEM_PETSC QUIET petsc)
  endif()
  # MPI only with PETSc: a machine with Debian's openmpi-bin but not libopenmpi-dev has
  # mpicxx without mpi.h, and FindMPI's test project then stops the configure with an error
  if(BEAMDEM_PETSC_FOUND)
    set(MPI_CXX_SKIP_MPICXX ON)
    find_package(MPI QUIET COMPONENTS CXX)
  endif()
  if(BEAMDEM_PETSC_FOUND AND MPI_CXX_FOUND)
    add_library(beamdem::petsc INTERFACE IMPORTED)
    set_target_properties(beamdem::petsc PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES "${BEAMDEM_PETSC_INCLUDE_DIRS}"
      INTERFACE_LINK_LIBRARIES "beamdem::beamdem;${BEAMDEM_PETSC_LINK_LIBRARIES};MPI::MPI_CXX")
  endif()
endif()
if(TARGET beamdem::petsc)
  set(beamdem_petsc_FOUND TRUE)
else()
  set(beamdem_petsc_FOUND FALSE)
endif()
