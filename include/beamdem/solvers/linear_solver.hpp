// beamdem/solvers/linear_solver.hpp: the contract of a sparse symmetric positive definite
// solver behind the quasi-static paths (integrate/direct_static.hpp, the fracture path), the
// default backend on Eigen alone, and the reuse of a factor after a low-rank change.
//
// A backend L models `LinearSolver` when, for K the lower triangle (column-major, int
// indices) of a symmetric positive definite matrix over the free dofs and Z a dense basis
// of its near-null space (the rigid-body modes of the free particles: D + A columns, which
// direct factorisations ignore and algebraic multigrid uses to build its coarse spaces):
//   - `l.factorize(K, Z)` prepares solves with K (a factorisation, or a preconditioner's
//     set-up); it throws beamdem::error, naming the size and the cause, when K is singular
//     (or indefinite, for a backend that needs a definite one). A second call with the same
//     sparsity pattern may reuse the ordering.
//   - `l.solve(g)` returns x with K x = g, to round-off for a direct backend and to the
//     backend's own relative tolerance for an iterative one, which throws if it does not
//     converge (the message gives the iterations, the residual and the tolerance).
//   - `l.report()` returns a solver_report: the backend's name, the factor's nonzeros (or
//     the preconditioner's operator complexity for multigrid), iterations of the last solve
//     and the time of each phase.
// Optional, for progress reports (direct_static_options::progress): `l.analyse(K)` runs
// the symbolic analysis alone (factorize then skips it for a matrix of that pattern), and
// `l.factor_seconds_estimate()` predicts the time of the next factorisation (< 0: none).
// The backends:
//   - eigen_ldlt (here): Eigen's SimplicialLDLT with AMD ordering; no dependency beyond
//     Eigen, the default build's backend. Memory and time grow with the fill of a column-
//     by-column factorisation. An LDL^T also factorises a symmetric indefinite matrix
//     (only an exact zero pivot stops it): the finite-difference tangent of a prestressed
//     floating cluster, tied by a weak spring, is indefinite on the cluster's rigid
//     rotation, and modified Newton still converges on it.
//   - cholmod_llt (solvers/cholmod.hpp, the optional component `cholmod`): SuiteSparse's
//     supernodal Cholesky through Eigen's CholmodSupport, with CHOLMOD's ordering (AMD or
//     METIS nested dissection, whichever fills less) and dense BLAS-3 kernels.
#pragma once

#include <beamdem/core/error.hpp>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <chrono>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <string>

namespace beamdem {

/// Figures of a backend's last factorisation and solve.
struct solver_report {
  std::string name;                  ///< backend, e.g. "eigen_ldlt"
  std::int64_t dofs = 0;             ///< order of K
  std::int64_t matrix_nonzeros = 0;  ///< lower triangle of K
  std::int64_t factor_nonzeros = 0;  ///< of the factor L (0 for an iterative backend)
  int iterations = 0;                ///< of the last solve (0 for a direct one)
  int refactorizations = 0;          ///< reused_factor: factorisations done so far
  int reused_solves = 0;             ///< reused_factor: solves on a factor of an older K
  double residual = 0;               ///< ||K x - g|| / ||g|| of the last solve, when computed
  double analyse_seconds = 0, factor_seconds = 0, solve_seconds = 0;  ///< cumulated
};

/// Sparse matrix type of the contract: lower triangle, column-major, int indices.
using sparse_matrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

template <class L>
concept LinearSolver = requires(L l, const sparse_matrix& K, const Eigen::MatrixXd& Z, const Eigen::VectorXd& g) {
  l.factorize(K, Z);                                        // set up solves with K (throws if it cannot)
  { l.solve(g) } -> std::convertible_to<Eigen::VectorXd>;  // x with K x = g
  { l.report() } -> std::convertible_to<solver_report>;    // name, fill, iterations, times
};

namespace detail {
inline double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}
/// True when A and B have the same sparsity pattern (a symbolic analysis is reusable).
inline bool same_pattern(const sparse_matrix& A, const sparse_matrix& B) {
  if (A.rows() != B.rows() || A.cols() != B.cols() || A.nonZeros() != B.nonZeros()) return false;
  for (Eigen::Index c = 0; c <= A.cols(); ++c)
    if (A.outerIndexPtr()[c] != B.outerIndexPtr()[c]) return false;
  for (Eigen::Index k = 0; k < A.nonZeros(); ++k)
    if (A.innerIndexPtr()[k] != B.innerIndexPtr()[k]) return false;
  return true;
}
/// A direct factorisation F (Eigen's sparse-solver interface) of K: the symbolic analysis
/// again only when K's pattern differs from the last one's, both phases timed into r.
template <class F>
void analyse_and_factorize(F& f, const sparse_matrix& K, sparse_matrix& pattern, bool& analysed, solver_report& r) {
  auto t = std::chrono::steady_clock::now();
  if (!analysed || !same_pattern(K, pattern)) {
    f.analyzePattern(K);
    pattern = K;
    analysed = true;
    r.analyse_seconds += seconds_since(t);
    t = std::chrono::steady_clock::now();
  }
  f.factorize(K);
  r.factor_seconds += seconds_since(t);
}
}  // namespace detail

/// The default backend: Eigen's simplicial LDL^T with an AMD ordering.
class eigen_ldlt {
public:
  /// Rate of the factorisation, in multiply-adds sum_k c_k^2 (c_k the nonzeros of column k
  /// of L below the diagonal) per second, that factor_seconds_estimate() assumes until this
  /// object has timed one of its own: the tangents of diametral tests of 20,000 and
  /// 100,000 discs (2D) and 20,000 spheres (3D; 250 s) factorised at 1.2 to 1.8e9 on one
  /// core of the 2026-12-22 test machine while a build shared its two cores, and 100,000
  /// discs at 2.7e9 on its own, so a first estimate is within a factor of 2 there, and off
  /// by the ratio of another machine's speed elsewhere.
  static constexpr double default_rate = 2e9;

  /// The AMD ordering and the symbolic factorisation of K's pattern (done again only when
  /// the pattern changes); then factor_seconds_estimate() predicts the factorisation.
  void analyse(const sparse_matrix& K) {
    if (analysed_ && detail::same_pattern(K, pattern_)) return;
    const auto t = std::chrono::steady_clock::now();
    ldlt_.analyzePattern(K);
    pattern_ = K;
    analysed_ = true;
    r_.analyse_seconds += detail::seconds_since(t);
    flops_ = ldlt_.predicted_flops();
  }
  /// Seconds the next factorisation should take: the multiply-adds of the analysed pattern
  /// over the rate this object last measured (default_rate before its first); < 0 before
  /// any analysis.
  double factor_seconds_estimate() const { return analysed_ ? flops_ / rate_ : -1.0; }

  void factorize(const sparse_matrix& K, const Eigen::MatrixXd& /*Z, unused by a direct solver*/ = {}) {
    analyse(K);
    const double f0 = r_.factor_seconds;
    detail::analyse_and_factorize(ldlt_, K, pattern_, analysed_, r_);
    const double took = r_.factor_seconds - f0;
    if (took > 0.1 && flops_ > 0) rate_ = flops_ / took;  // shorter ones time the clock, not the kernel
    if (ldlt_.info() != Eigen::Success)
      detail::fail("eigen_ldlt: the factorisation of the ", K.rows(), "-dof matrix failed (info ", int(ldlt_.info()),
                   "): a zero pivot, singular stiffness (a mechanism, or a floating cluster left untied)");
    r_.name = "eigen_ldlt";
    r_.dofs = K.rows();
    r_.matrix_nonzeros = K.nonZeros();
    r_.factor_nonzeros = ldlt_.matrixL().nestedExpression().nonZeros();
    ++r_.refactorizations;
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& g) {
    const auto t = std::chrono::steady_clock::now();
    Eigen::VectorXd x = ldlt_.solve(g);
    r_.solve_seconds += detail::seconds_since(t);
    r_.iterations = 0;
    return x;
  }
  solver_report report() const { return r_; }

private:
  // Eigen's LDL^T, with the column counts its symbolic analysis leaves in the factor's
  // column pointers (before the numeric factorisation, which matrixL() would require)
  struct ldlt_type : Eigen::SimplicialLDLT<sparse_matrix, Eigen::Lower, Eigen::AMDOrdering<int>> {
    double predicted_flops() const {
      const auto* Lp = this->m_matrix.outerIndexPtr();
      double f = 0;
      for (Eigen::Index k = 0; k < this->m_matrix.outerSize(); ++k) {
        const double c = double(Lp[k + 1] - Lp[k]);
        f += c * c;
      }
      return f;
    }
  };
  ldlt_type ldlt_;
  sparse_matrix pattern_;
  bool analysed_ = false;
  double flops_ = 0, rate_ = default_rate;
  solver_report r_;
};
static_assert(LinearSolver<eigen_ldlt>);

/// Options of reused_factor.
struct reuse_options {
  double tolerance = 1e-10;  ///< relative residual ||K x - g|| / ||g|| of the preconditioned CG
  int max_iterations = 30;   ///< CG iterations before the factor is renewed and the solve done on it
};

/// Solves with a matrix that changes by low-rank steps (a bond removed, a few bonds
/// softened) without a new factorisation at every change: the factor of the last
/// factorised matrix K0 preconditions conjugate gradients on the current K. For
/// K = K0 - U U^T of rank r, K0^-1 K has r + 1 distinct eigenvalues at most, so CG
/// converges in r + 1 iterations in exact arithmetic; when it takes more than
/// max_iterations (many changes accumulated), the current K is factorised and solved
/// directly. `update(K)` records the current matrix; `solve(g)` solves with it.
template <LinearSolver Base>
class reused_factor {
public:
  explicit reused_factor(reuse_options o = {}) : o_(o) {
    require_positive("reused_factor: tolerance", o_.tolerance);
    if (!(o_.max_iterations >= 1)) detail::fail("reused_factor: max_iterations = ", o_.max_iterations, " must be >= 1");
  }
  /// Factorises K (the start, or a forced refresh).
  void factorize(const sparse_matrix& K, const Eigen::MatrixXd& Z = {}) {
    K_ = K;
    Z_ = Z;
    base_.factorize(K, Z);
    fresh_ = true;
  }
  /// The current matrix; the factor stays that of the last factorised one.
  void update(const sparse_matrix& K) {
    if (!factored()) return factorize(K, Z_);
    if (K.rows() != K_.rows()) detail::fail("reused_factor: update to ", K.rows(), " dofs from ", K_.rows());
    K_ = K;
    fresh_ = false;
  }
  bool factored() const { return base_.report().refactorizations > 0; }
  Eigen::VectorXd solve(const Eigen::VectorXd& g) {
    if (!factored()) detail::fail("reused_factor: solve before factorize");
    if (fresh_) {
      last_iterations_ = 0;
      return base_.solve(g);
    }
    const auto t = std::chrono::steady_clock::now();
    const double inner0 = base_.report().solve_seconds;  // the base counts its own solves
    const auto cg_time = [&] { return detail::seconds_since(t) - (base_.report().solve_seconds - inner0); };
    const double gn = g.norm();
    Eigen::VectorXd x = Eigen::VectorXd::Zero(g.size());
    if (gn == 0) return x;
    const auto A = K_.selfadjointView<Eigen::Lower>();
    Eigen::VectorXd r = g, z = base_.solve(r), p = z, Ap(g.size());
    double rz = r.dot(z);
    for (int it = 1; it <= o_.max_iterations; ++it) {
      Ap.noalias() = A * p;
      const double alpha = rz / p.dot(Ap);
      x += alpha * p;
      r -= alpha * Ap;
      const double rn = r.norm() / gn;
      if (!std::isfinite(rn)) detail::fail("reused_factor: non-finite residual after ", it, " CG iterations");
      if (rn <= o_.tolerance) {
        last_iterations_ = it;
        last_residual_ = rn;
        ++reused_;
        cg_seconds_ += cg_time();
        return x;
      }
      z = base_.solve(r);
      const double rz_new = r.dot(z);
      p = z + (rz_new / rz) * p;
      rz = rz_new;
    }
    // too many changes since the factor: renew it on the current K
    cg_seconds_ += cg_time();
    last_iterations_ = o_.max_iterations;
    base_.factorize(K_, Z_);
    fresh_ = true;
    return base_.solve(g);
  }
  solver_report report() const {
    solver_report r = base_.report();
    r.name = "reused_factor<" + r.name + ">";
    r.iterations = last_iterations_;
    r.reused_solves = reused_;
    r.residual = last_residual_;
    r.solve_seconds += cg_seconds_;
    return r;
  }
  Base& base() { return base_; }  ///< the backend (its own options, say)

private:
  reuse_options o_;
  Base base_;
  sparse_matrix K_;
  Eigen::MatrixXd Z_;
  bool fresh_ = false;
  int last_iterations_ = 0, reused_ = 0;
  double last_residual_ = 0, cg_seconds_ = 0;
};

}  // namespace beamdem
