// The LinearSolver layer (solvers/linear_solver.hpp) against exact algebra: a 2D Laplacian
// solved to round-off, the reuse of a factor after rank-one and rank-r changes (conjugate
// gradients preconditioned by the old factor converge in r + 1 iterations: the preconditioned
// operator has at most r + 1 distinct eigenvalues), the fallback to a new factor when too many
// changes accumulate, an indefinite matrix factorised and a singular one refused, and the rigid-body modes of
// integrate/direct_static.hpp as the exact null space of a free lattice's tangent (K Z = 0).
#include "beam_fixtures.hpp"

#include <beamdem/effects/bond_forces.hpp>
#include <beamdem/integrate/direct_static.hpp>
#include <beamdem/scene/scene.hpp>
#include <beamdem/solvers/linear_solver.hpp>

#include <catch2/catch.hpp>

#include <random>

using namespace beamdem;

namespace {

/// The lower triangle of the 5-point Laplacian on an m x m grid (Dirichlet): SPD.
sparse_matrix laplacian(int m, double shift = 0) {
  std::vector<Eigen::Triplet<double>> t;
  const auto id = [m](int i, int j) { return i * m + j; };
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      t.emplace_back(id(i, j), id(i, j), 4 + shift);
      if (i + 1 < m) t.emplace_back(id(i + 1, j), id(i, j), -1);
      if (j + 1 < m) t.emplace_back(id(i, j + 1), id(i, j), -1);
    }
  sparse_matrix K(m * m, m * m);
  K.setFromTriplets(t.begin(), t.end());
  return K;
}

double relative_residual(const sparse_matrix& K, const Eigen::VectorXd& x, const Eigen::VectorXd& g) {
  return (K.selfadjointView<Eigen::Lower>() * x - g).norm() / g.norm();
}

/// K minus the stiffness of the "bond" between dofs a and b (k (e_a - e_b)(e_a - e_b)^T): the
/// rank-one change a removed bond makes.
sparse_matrix remove_link(sparse_matrix K, int a, int b, double k) {
  if (a < b) std::swap(a, b);
  K.coeffRef(a, a) -= k;
  K.coeffRef(b, b) -= k;
  K.coeffRef(a, b) += k;
  return K;
}

}  // namespace

TEST_CASE("eigen_ldlt solves an SPD system to round-off and reports its factor", "[solvers]") {
  const sparse_matrix K = laplacian(30);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n;
  Eigen::VectorXd g(K.rows());
  for (auto& v : g) v = n(rng);
  eigen_ldlt l;
  l.factorize(K);
  const Eigen::VectorXd x = l.solve(g);
  CHECK(relative_residual(K, x, g) < 1e-12);
  const solver_report r = l.report();
  CHECK(r.name == "eigen_ldlt");
  CHECK(r.dofs == K.rows());
  CHECK(r.factor_nonzeros >= K.nonZeros() - K.rows());  // L has at least K's strict lower pattern
  CHECK(r.refactorizations == 1);
  l.factorize(laplacian(30, 1.0));  // same pattern: the ordering is kept
  CHECK(l.report().refactorizations == 2);
}

TEST_CASE("eigen_ldlt factorises a symmetric indefinite matrix and refuses a singular one", "[solvers]") {
  sparse_matrix K = laplacian(6);
  K.coeffRef(7, 7) = -10;  // indefinite, not singular: an LDL^T goes through
  eigen_ldlt l;
  l.factorize(K);
  const Eigen::VectorXd g = Eigen::VectorXd::Ones(K.rows());
  CHECK(relative_residual(K, l.solve(g), g) < 1e-12);
  sparse_matrix Z = laplacian(6);
  for (int k = 0; k < Z.outerSize(); ++k)  // dof 0 without stiffness: an exact zero pivot
    for (sparse_matrix::InnerIterator it(Z, k); it; ++it)
      if (it.row() == 0 || it.col() == 0) it.valueRef() = 0;
  CHECK_THROWS_WITH(l.factorize(Z), Catch::Contains("36-dof") && Catch::Contains("singular"));
}

TEST_CASE("reused_factor: CG on the old factor converges in r + 1 iterations after a rank-r change", "[solvers]") {
  const int m = 40;
  const sparse_matrix K0 = laplacian(m);
  Eigen::VectorXd g = Eigen::VectorXd::Ones(K0.rows());
  reuse_options o;
  o.tolerance = 1e-11;
  o.max_iterations = 12;
  reused_factor<eigen_ldlt> l(o);
  l.factorize(K0);
  CHECK(relative_residual(K0, l.solve(g), g) < 1e-12);
  sparse_matrix K = K0;
  for (int r = 1; r <= 4; ++r) {
    K = remove_link(K, 100 * r, 100 * r + 1, 0.5);  // each change is rank one
    l.update(K);
    const Eigen::VectorXd x = l.solve(g);
    INFO("rank " << r << ": " << l.report().iterations << " CG iterations");
    CHECK(relative_residual(K, x, g) < 1e-10);
    CHECK(l.report().iterations <= r + 1);
    CHECK(l.report().refactorizations == 1);  // still the factor of K0
  }
  CHECK(l.report().reused_solves == 4);
}

TEST_CASE("reused_factor renews the factor when CG needs more than max_iterations", "[solvers]") {
  const sparse_matrix K0 = laplacian(30);
  Eigen::VectorXd g = Eigen::VectorXd::Ones(K0.rows());
  reuse_options o;
  o.max_iterations = 3;
  reused_factor<eigen_ldlt> l(o);
  l.factorize(K0);
  sparse_matrix K = K0;
  for (int k = 0; k < 8; ++k) K = remove_link(K, 31 * k + 5, 31 * k + 6, 0.9);  // rank 8 > 3 + 1
  l.update(K);
  const Eigen::VectorXd x = l.solve(g);
  CHECK(relative_residual(K, x, g) < 1e-12);  // solved on the new factor
  CHECK(l.report().refactorizations == 2);
  CHECK_THROWS_WITH(reused_factor<eigen_ldlt>(reuse_options{0, 3}), Catch::Contains("tolerance = 0"));
}

TEMPLATE_TEST_CASE_SIG("rigid_body_modes span the null space of a free lattice's tangent", "[solvers][direct]",
                       ((int D), D), 2, 3) {
  using Sp = space<D, double>;
  using law = cohesive_beam<Sp>;
  scene<Sp, bond_forces<law>> s{particles<Sp>{}, bond_forces<law>(law(2e9, 0.5, 0.3))};
  const int m = 4, n = D == 2 ? m * m : m * m * m;
  const double R = 1e-3;
  s.p.resize(n);
  std::vector<bond_pair> pairs;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  for (int k = 0; k < n; ++k) {
    const int i = k % m, j = (k / m) % m, l = k / (m * m);
    s.p.set(k, test::vec<Sp>(2 * R * (i + jitter(rng)), 2 * R * (j + jitter(rng)), D == 3 ? 2 * R * (l + jitter(rng)) : 0),
            R, 1500);
  }
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      if ((s.p.x.col(a) - s.p.x.col(b)).norm() < 2.9 * R) pairs.push_back({a, b});  // axes and face diagonals
  s.template get<bond_forces<law>>().connect(s.p, pairs);
  s.prepare();
  std::int64_t nf = 0;
  const auto dof = free_dofs(s.p, nf);
  const auto& b = s.template get<bond_forces<law>>().b;
  const sparse_matrix K = bond_tangent(s.p, b, dof, nf);
  const Eigen::MatrixXd Z = rigid_body_modes(s.p, dof, nf);
  REQUIRE(Z.cols() == Sp::dim + Sp::angular_dim);
  CHECK((Z.transpose() * Z - Eigen::MatrixXd::Identity(Z.cols(), Z.cols())).norm() < 1e-12);
  // K Z against K's own scale: the modes carry no load to the finite differences' accuracy
  const Eigen::MatrixXd KZ = K.selfadjointView<Eigen::Lower>() * Z;
  double kmax = 0;
  for (int k = 0; k < K.outerSize(); ++k)
    for (sparse_matrix::InnerIterator it(K, k); it; ++it) kmax = std::max(kmax, std::abs(it.value()));
  for (int c = 0; c < Z.cols(); ++c) {
    INFO("mode " << c << ": |K z| / max|K| = " << KZ.col(c).norm() / kmax);
    CHECK(KZ.col(c).norm() < 1e-6 * kmax);
  }
  // a deformation mode is not in the null space: a uniform stretch along x loads the bonds
  Eigen::VectorXd stretch = Eigen::VectorXd::Zero(nf);
  for (int i = 0; i < n; ++i) stretch(dof[static_cast<std::size_t>(i) * (Sp::dim + Sp::angular_dim)]) = s.p.x(0, i);
  CHECK((K.selfadjointView<Eigen::Lower>() * stretch).norm() > 1e-3 * kmax * stretch.norm());
}
