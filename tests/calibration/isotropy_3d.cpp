// Isotropy and quasi-static checks of the virtual test: tension along x, y and z of one
// 3D reference sample gives E_M within 3 % of each other (and nu_M within 3 %), the
// equilibrium is static (strain energy = platen work, reactions balance), and the test is
// linear: E_M is proportional to E_mu, tension and compression agree.
//
// Why this sample size suffices: at 30,000 particles the fit region (farther than 2 mean
// diameters from every face) holds about 17,000 particles; the axis-to-axis spread of E_M
// measured over seeds at 20,000 particles is 1.3 to 1.5 % (docs/calibration.md), and it
// falls as 1 / sqrt(N), so 3 % is about three standard deviations of the spread.
#include <beamdem/calibration/elastic.hpp>

#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace beamdem;
namespace cal = beamdem::calibration;

TEST_CASE("tension along x, y, z gives the same E_M and nu_M", "[calibration][isotropy]") {
  const beamdem::index_t n = test::scale() < 1 ? 3000 : 30000;
  const auto s = cal::make_sample<3>(cal::packing_description::reference(3), n, 2001);
  const double E_mu = 2.469e9, r_mu = 0.5;
  std::vector<double> E, nu;
  for (int a = 0; a < 3; ++a) {
    cal::elastic_options o;
    o.axis = a;
    const auto r = cal::elastic_test(s, E_mu, r_mu, o);
    INFO("axis " << a << ": E_M " << r.E_M << " nu_M " << r.nu_M << " steps " << r.steps << " residual " << r.residual
                 << " U/W - 1 " << r.energy_balance);
    REQUIRE(r.converged);
    CHECK(r.residual <= 1.1 * o.tolerance);
    CHECK(std::abs(r.energy_balance) < 1e-3);
    CHECK(r.reaction_balance < 1e-3);
    CHECK(r.interior > n / 3);
    E.push_back(r.E_M);
    nu.push_back(r.nu_M);
  }
  const double tol = test::scale() < 1 ? 0.1 : 0.03;
  INFO("E_M " << E[0] << " " << E[1] << " " << E[2] << ", nu_M " << nu[0] << " " << nu[1] << " " << nu[2]);
  CHECK(*std::max_element(E.begin(), E.end()) / *std::min_element(E.begin(), E.end()) - 1 < tol);
  CHECK(*std::max_element(nu.begin(), nu.end()) / *std::min_element(nu.begin(), nu.end()) - 1 < tol);

  {  // linear: E_M proportional to E_mu, compression = tension (same sample, axis x)
    cal::elastic_options o;
    const auto r1 = cal::elastic_test(s, E_mu, r_mu, o);
    const auto r10 = cal::elastic_test(s, 10 * E_mu, r_mu, o);
    o.strain = -1e-4;
    const auto rc = cal::elastic_test(s, E_mu, r_mu, o);
    CHECK(r10.E_M / r1.E_M == Approx(10).epsilon(1e-3));
    CHECK(r10.nu_M == Approx(r1.nu_M).epsilon(1e-3));
    CHECK(rc.E_M == Approx(r1.E_M).epsilon(2e-3));
    CHECK(rc.nu_M == Approx(r1.nu_M).epsilon(2e-3));
  }
}

TEST_CASE("the virtual test rejects bad options with the value and the limit", "[calibration][errors]") {
  const auto s = cal::make_sample<2>(cal::packing_description::reference(2), 500, 1);
  cal::elastic_options o;
  o.axis = 2;
  CHECK_THROWS_WITH(cal::elastic_test(s, 1e9, 0.5, o), Catch::Contains("axis = 2 must lie in [0, 2)"));
  o.axis = 0;
  o.strain = 0.1;
  CHECK_THROWS_WITH(cal::elastic_test(s, 1e9, 0.5, o), Catch::Contains("strain = 0.1 must be nonzero with |strain| <= 0.01"));
  CHECK_THROWS_WITH(cal::make_sample<3>(cal::packing_description::reference(2), 5000, 1),
                    Catch::Contains("description dim = 2 but the sample has D = 3"));
}
