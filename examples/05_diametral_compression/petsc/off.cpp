// --solver gamg in a build without the optional component: a clear error, no PETSc.
#include "../job.hpp"

template <class Sp>
job::bd::diametral_compression_result job::solve_on_petsc(bd::diametral_compression<Sp>&,
                                                          const std::function<void(const bd::relax_progress&)>&) {
  bd::detail::fail("--solver gamg: this build has no PETSc (install Debian petsc-dev, for instance with "
                   "tools/ensure-deps --solvers, and configure again)");
}

template job::bd::diametral_compression_result job::solve_on_petsc(
    bd::diametral_compression<bd::space<2, double>>&, const std::function<void(const bd::relax_progress&)>&);
template job::bd::diametral_compression_result job::solve_on_petsc(
    bd::diametral_compression<bd::space<3, double>>&, const std::function<void(const bd::relax_progress&)>&);
