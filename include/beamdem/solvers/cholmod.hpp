// beamdem/solvers/cholmod.hpp: the supernodal sparse Cholesky of SuiteSparse's CHOLMOD as
// a LinearSolver backend (solvers/linear_solver.hpp), through Eigen's CholmodSupport.
//
// The optional component `cholmod` of the package: `find_package(beamdem COMPONENTS
// cholmod)` and link `beamdem::cholmod`, which brings CHOLMOD (Debian libsuitesparse-dev;
// tools/ensure-deps --solvers installs it with OpenBLAS, without which the supernodal
// kernels run on the reference BLAS). Only a translation unit that includes this header
// needs it: nothing else in the library refers to it.
//
// CHOLMOD orders the matrix itself (it tries AMD and, when the fill is large, METIS nested
// dissection, and keeps the better), then factorises supernode by supernode with dense
// BLAS-3 updates: the same arithmetic as a simplicial LDL^T with far fewer cache misses,
// and the fill of a nested-dissection ordering on a 2D lattice is O(n log n) against AMD's
// larger one. It is an LL^T: an indefinite or singular matrix stops the factorisation at
// the first non-positive pivot, reported here as an error naming the column.
#pragma once

#include <beamdem/solvers/linear_solver.hpp>

#include <Eigen/CholmodSupport>

namespace beamdem {

class cholmod_llt {
public:
  cholmod_llt() {
    llt_.cholmod().supernodal = CHOLMOD_SUPERNODAL;
    llt_.cholmod().final_ll = 1;
    llt_.cholmod().print = 0;  // no CHOLMOD warnings on stderr: factorize() throws with the status instead
  }
  void factorize(const sparse_matrix& K, const Eigen::MatrixXd& /*Z, unused by a direct solver*/ = {}) {
    detail::analyse_and_factorize(llt_, K, pattern_, analysed_, r_);
    if (llt_.info() != Eigen::Success || llt_.cholmod().status != CHOLMOD_OK)
      detail::fail("cholmod_llt: the factorisation of the ", K.rows(), "-dof matrix failed (CHOLMOD status ",
                   llt_.cholmod().status, ", Eigen info ", int(llt_.info()),
                   "): not positive definite (a mechanism, or a floating cluster left untied) or out of memory");
    r_.name = "cholmod_llt";
    r_.dofs = K.rows();
    r_.matrix_nonzeros = K.nonZeros();
    r_.factor_nonzeros = static_cast<std::int64_t>(llt_.cholmod().lnz);
    ++r_.refactorizations;
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& g) {
    const auto t = std::chrono::steady_clock::now();
    Eigen::VectorXd x = llt_.solve(g);
    r_.solve_seconds += detail::seconds_since(t);
    if (llt_.info() != Eigen::Success) detail::fail("cholmod_llt: the solve failed (Eigen info ", int(llt_.info()), ")");
    r_.iterations = 0;
    return x;
  }
  solver_report report() const { return r_; }

private:
  Eigen::CholmodSupernodalLLT<sparse_matrix, Eigen::Lower> llt_;
  sparse_matrix pattern_;
  bool analysed_ = false;
  solver_report r_;
};
static_assert(LinearSolver<cholmod_llt>);

}  // namespace beamdem
