// The main job's direct path on PETSc's CG with GAMG (solvers/petsc.hpp), compiled only
// where the optional component petsc is found (examples/CMakeLists.txt); petsc/off.cpp
// otherwise. PETSc reads PETSC_OPTIONS (prefix -beamdem_, docs/solvers.md), and is
// finalised at the program's exit. Under `mpirun -np N` every rank runs the whole job
// (the same packing from the same seed, replicated) and the solves are split across the
// ranks (petsc_options::distributed); every rank prints and writes the same results.
#include "../job.hpp"

#include <beamdem/solvers/petsc.hpp>

#include <cstdio>

template <class Sp>
job::bd::diametral_compression_result job::solve_on_petsc(
    bd::diametral_compression<Sp>& test, const std::function<void(const bd::relax_progress&)>& progress) {
  static bd::petsc_environment petsc;  // destroyed at exit, after the solver below
  int ranks = 1;
  MPI_Comm_size(PETSC_COMM_WORLD, &ranks);
  bd::petsc_options o;
  o.distributed = ranks > 1;
  bd::petsc_gamg cg(o);
  const auto res = test.solve(cg, progress);
  const auto r = cg.report();
  std::printf("\n               %s on %d rank%s: block size %d, %lld multigrid nonzeros, last solve %d CG iterations "
              "to %.1e, set-up %.2f s, copy %.2f s, CG %.2f s\n",
              r.name.c_str(), ranks, ranks > 1 ? "s" : "", cg.block_size(), static_cast<long long>(r.factor_nonzeros),
              r.iterations, r.residual, r.factor_seconds, r.analyse_seconds, r.solve_seconds);
  return res;
}

template job::bd::diametral_compression_result job::solve_on_petsc(
    bd::diametral_compression<bd::space<2, double>>&, const std::function<void(const bd::relax_progress&)>&);
template job::bd::diametral_compression_result job::solve_on_petsc(
    bd::diametral_compression<bd::space<3, double>>&, const std::function<void(const bd::relax_progress&)>&);
