// The optional CHOLMOD backend (solvers/cholmod.hpp), built where the component is found
// (tools/ensure-deps --solvers) and run in the `optional` label: the same system as the
// default backend to round-off, the fill it reports, the refusal of an indefinite matrix,
// its factor reused after a rank-one change, and the direct static path on it against the
// Euler-Bernoulli cantilever.
#include <beamdem/solvers/cholmod.hpp>  // first: the header stands alone

#include "beam_fixtures.hpp"

#include <beamdem/effects/bond_forces.hpp>
#include <beamdem/effects/external_loads.hpp>
#include <beamdem/integrate/direct_static.hpp>
#include <beamdem/scene/scene.hpp>

#include <catch2/catch.hpp>

using namespace beamdem;

namespace {
sparse_matrix grid_laplacian(int m) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      const int k = i * m + j;
      t.emplace_back(k, k, 4);
      if (i + 1 < m) t.emplace_back(k + m, k, -1);
      if (j + 1 < m) t.emplace_back(k + 1, k, -1);
    }
  sparse_matrix K(m * m, m * m);
  K.setFromTriplets(t.begin(), t.end());
  return K;
}
}  // namespace

TEST_CASE("cholmod_llt solves as eigen_ldlt does, to round-off", "[solvers][cholmod]") {
  const sparse_matrix K = grid_laplacian(60);
  Eigen::VectorXd g = Eigen::VectorXd::LinSpaced(K.rows(), -1, 2);
  cholmod_llt c;
  eigen_ldlt e;
  c.factorize(K);
  e.factorize(K);
  const Eigen::VectorXd xc = c.solve(g), xe = e.solve(g);
  CHECK((K.selfadjointView<Eigen::Lower>() * xc - g).norm() < 1e-12 * g.norm());
  CHECK((xc - xe).norm() < 1e-12 * xe.norm());
  CHECK(c.report().name == "cholmod_llt");
  CHECK(c.report().factor_nonzeros >= K.nonZeros());
  c.factorize(K);  // same pattern: analysis reused
  CHECK(c.report().refactorizations == 2);
}

TEST_CASE("cholmod_llt refuses an indefinite matrix", "[solvers][cholmod]") {
  sparse_matrix K = grid_laplacian(8);
  K.coeffRef(20, 20) = -3;
  cholmod_llt c;
  CHECK_THROWS_WITH(c.factorize(K), Catch::Contains("64-dof") && Catch::Contains("not positive definite"));
}

TEST_CASE("reused_factor<cholmod_llt> converges in two iterations after a rank-one change", "[solvers][cholmod]") {
  const sparse_matrix K0 = grid_laplacian(40);
  sparse_matrix K = K0;
  K.coeffRef(501, 501) -= 0.7, K.coeffRef(500, 500) -= 0.7, K.coeffRef(501, 500) += 0.7;
  Eigen::VectorXd g = Eigen::VectorXd::Ones(K.rows());
  reused_factor<cholmod_llt> l;
  l.factorize(K0);
  l.update(K);
  const Eigen::VectorXd x = l.solve(g);
  CHECK((K.selfadjointView<Eigen::Lower>() * x - g).norm() < 1e-9 * g.norm());
  CHECK(l.report().iterations <= 2);
}

TEST_CASE("direct_static on cholmod_llt: a chain cantilever deflects P L^3 / (3 E I)", "[solvers][cholmod]") {
  test::chain<2> ch;  // tests/beam_fixtures.hpp
  const double P = ch.tip_load();
  ch.load_tip(P, 1);
  direct_static_options<double> o;
  o.force_scale = P;
  o.tolerance = 1e-6;
  cholmod_llt c;
  const auto r = direct_static(ch.s, ch.b(), o, c);
  CHECK(r.converged);
  CHECK(r.solver == "cholmod_llt");
  CHECK(ch.s.p.x(1, ch.n - 1) == Approx(ch.deflection(P)).epsilon(1e-3));
}
