// Per-particle Zhou tensors: sign (tension positive), the split of each bond between its
// ends, symmetry, and the average-stress theorem on a loaded cluster in equilibrium.
#include "beam_fixtures.hpp"
#include "test_support.hpp"

#include <beamdem/stress/zhou.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace beamdem;

TEMPLATE_TEST_CASE_SIG("zhou: a stretched bond is tension along its axis, split between its ends", "[stress][zhou]",
                       BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
  using law = cohesive_beam<Sp>;
  const law l(S(2e9), S(0.5));
  particles<Sp> p;
  p.add(test::vec<Sp>(0, 0, 0), S(1e-3), S(1500));
  p.add(test::vec<Sp>(2e-3, 0, 0), S(1e-3), S(1500));
  bonds<Sp, law> b;
  b.add_all(l, p, {{0, 1}});
  // stretch by 1e-4 of the length (linear: the axial force is k_n times the stretch). The
  // stretched position is rounded to half an ulp of 2e-3 m, so the stretch, and with it
  // the force, is known to eps * 2e-3 / 2e-7 (1.2e-3 in float, 2e-12 in double): 4 of these
  const double stretch = 2e-7, tol = 4 * double(std::numeric_limits<S>::epsilon()) * 2e-3 / stretch;
  p.x(0, 1) += S(stretch);
  const auto M = zhou_tensors(p, b);
  const double N = double(b.state[0].k_n) * stretch;  // tensile force (N)
  for (int k = 0; k < 2; ++k) {
    CHECK(M[k](0, 0) == Approx(0.5 * N * (2e-3 + stretch)).epsilon(tol));  // half the current branch
    CHECK(std::abs(M[k](1, 1)) < 1e-6 * std::abs(M[k](0, 0)));
    CHECK((M[k] - M[k].transpose()).norm() == 0.0);
  }
}

TEST_CASE("zhou: the sum over a cluster in equilibrium is sum F_ext (x) x (average-stress theorem)", "[stress][zhou]") {
  using Sp = space<2, double>;
  using law = cohesive_beam<Sp>;
  test::lattice_cluster<Sp> c(8, 8, 1, 2e-3, 1500, 11);
  using sc = scene<Sp, bond_forces<law>, external_loads<Sp>>;
  sc s{c.p, bond_forces<law>(law(2e9, 0.5)), external_loads<Sp>{}};
  s.get<bond_forces<law>>().connect(s.p, c.pairs);
  // pull the right column along +x, hold the left column: a tension test
  double F = 0;
  for (beamdem::index_t i = 0; i < s.p.size(); ++i) {
    if (i % 8 == 0) s.p.prescribe(i);
    if (i % 8 == 7) s.get<external_loads<Sp>>().add(i, Sp::vector(1e-3, 0)), F += 1e-3;
  }
  relax_options<double> o;
  o.force_scale = F;
  o.tolerance = 1e-8;
  relax(s, o);
  s.compute_forces();
  const auto M = zhou_tensors(s.p, s.get<bond_forces<law>>().b);
  Eigen::Matrix2d sum = Eigen::Matrix2d::Zero(), ext = Eigen::Matrix2d::Zero();
  for (beamdem::index_t i = 0; i < s.p.size(); ++i) {
    sum += M[static_cast<std::size_t>(i)];
    // the force on i from outside the bonds balances the bond force: F_ext = -f_bonds
    Eigen::Vector2d fe = s.p.is_prescribed(i) ? Eigen::Vector2d(-s.p.f.col(i)) : Eigen::Vector2d::Zero();
    if (i % 8 == 7) fe = Eigen::Vector2d(1e-3, 0);
    const Eigen::Matrix2d a = fe * s.p.x.col(i).transpose();
    ext += (a + a.transpose()) / 2;
  }
  INFO("sum M = " << sum << "\nsum F x = " << ext);
  CHECK((sum - ext).norm() < 1e-5 * ext.norm());
  CHECK(sum(0, 0) > 0);  // tension
}
