// The main job's direct path on CHOLMOD (solvers/cholmod.hpp), compiled only where the
// optional component cholmod is found (examples/CMakeLists.txt); cholmod/off.cpp otherwise.
#include "../job.hpp"

#include <beamdem/solvers/cholmod.hpp>

template <class Sp>
job::bd::diametral_compression_result job::solve_on_cholmod(
    bd::diametral_compression<Sp>& test, const std::function<void(const bd::relax_progress&)>& progress) {
  bd::cholmod_llt llt;
  return test.solve(llt, progress);
}

template job::bd::diametral_compression_result job::solve_on_cholmod(
    bd::diametral_compression<bd::space<2, double>>&, const std::function<void(const bd::relax_progress&)>&);
template job::bd::diametral_compression_result job::solve_on_cholmod(
    bd::diametral_compression<bd::space<3, double>>&, const std::function<void(const bd::relax_progress&)>&);
