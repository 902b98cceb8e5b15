// --solver cholmod in a build without the optional component: a clear error, no CHOLMOD.
#include "../job.hpp"

template <class Sp>
job::bd::diametral_compression_result job::solve_on_cholmod(bd::diametral_compression<Sp>&,
                                                            const std::function<void(const bd::relax_progress&)>&) {
  bd::detail::fail("--solver cholmod: this build has no CHOLMOD (install Debian libsuitesparse-dev, for instance with "
                   "tools/ensure-deps --solvers, and configure again)");
}

template job::bd::diametral_compression_result job::solve_on_cholmod(
    bd::diametral_compression<bd::space<2, double>>&, const std::function<void(const bd::relax_progress&)>&);
template job::bd::diametral_compression_result job::solve_on_cholmod(
    bd::diametral_compression<bd::space<3, double>>&, const std::function<void(const bd::relax_progress&)>&);
