// Calibration acceptance, 3D reference packing (phi 0.64, Z 7.5, CV 0.3): the beam
// parameters that calibrate() returns from the shipped table reproduce the target E_M and
// nu_M within 2 % on an independent sample (seed 1001; the table used seeds 1 to 5),
// for the lactose tablet (5.1 GPa, 0.24) and two other pairs inside the range.
//
// Why this sample size suffices: the verification sample has the table's size (about
// 20,000 particles), so both carry the same (small) size bias and the check measures the
// calibration itself. At that size the three-axis mean of one sample scatters over seeds
// by about 0.3 % in E_M / E_mu and 0.4 % in nu_M (docs/calibration.md, "Scatter"), and
// the fits add at most 0.5 %: the 2 % bound is several standard deviations away. 3D tests
// converge in about 300 FIRE steps from the affine start, so the file runs in ~30 s.
#include <beamdem/calibration/elastic.hpp>
#include <beamdem/calibration/reference_table.hpp>

#include "test_support.hpp"

#include <catch2/catch.hpp>

using namespace beamdem;
namespace cal = beamdem::calibration;

namespace {
struct three_axes {
  double E_M = 0, nu_M = 0;
};
three_axes measure(const cal::sample<3>& s, double E_mu, double r_mu) {
  three_axes m;
  for (int a = 0; a < 3; ++a) {
    cal::elastic_options o;
    o.axis = a;
    const auto r = cal::elastic_test(s, E_mu, r_mu, o);
    REQUIRE(r.converged);
    CHECK(std::abs(r.energy_balance) < 1e-3);  // static: strain energy = platen work
    CHECK(r.kinetic_ratio < 1e-4);             // and no motion left
    CHECK(r.reaction_balance < 1e-3);
    m.E_M += r.E_M / 3;
    m.nu_M += r.nu_M / 3;
  }
  return m;
}
}  // namespace

TEST_CASE("calibrated beams reproduce E_M and nu_M on an independent 3D sample", "[calibration][3d]") {
  const auto& t = cal::reference_table(3);
  REQUIRE(t.points.size() >= 9);
  const cal::fit F = cal::fit_table(t);
  const beamdem::index_t n = test::scale() < 1 ? 4000 : t.particles;
  const auto s = cal::make_sample<3>(t.packing, n, 1001);
  CHECK(s.phi == Approx(0.64).margin(0.002));
  CHECK(s.Z == Approx(7.5).margin(0.01));
  const double tol = test::scale() < 1 ? 0.06 : 0.02;
  // the reference material, then one soft and one stiff, and a nu near each end of the range
  const double nu_lo = F.nu_min + 0.2 * (F.nu_max - F.nu_min), nu_hi = F.nu_min + 0.8 * (F.nu_max - F.nu_min);
  for (auto [E_M, nu_M] : {std::pair{5.1e9, 0.24}, {1.0e9, nu_hi}, {20e9, nu_lo}}) {
    const auto b = cal::calibrate(E_M, nu_M, F);
    const auto m = measure(s, b.E_mu, b.r_mu);
    INFO("target E_M " << E_M << " nu_M " << nu_M << ": E_mu " << b.E_mu << " r_mu " << b.r_mu << " -> E_M " << m.E_M
                       << " nu_M " << m.nu_M);
    CHECK(std::abs(m.E_M / E_M - 1) < tol);
    CHECK(std::abs(m.nu_M / nu_M - 1) < tol);
  }
}

TEST_CASE("a target nu_M outside the achievable range is an error stating the range", "[calibration][errors]") {
  const auto& t = cal::reference_table(3);
  const cal::fit F = cal::fit_table(t);
  CHECK_THROWS_WITH(cal::calibrate(5.1e9, 0.45, F), Catch::Contains("nu_M = 0.45 is outside the achievable range [") &&
                                                        Catch::Contains("3D, phi 0.64, Z 7.5, CV 0.3"));
  CHECK_THROWS_WITH(cal::calibrate(5.1e9, -0.2, t), Catch::Contains("outside the achievable range"));
  CHECK_THROWS_WITH(cal::calibrate(-1.0, 0.24, F), Catch::Contains("E_M (Pa) = -1 must be finite and > 0"));
  // no table for another packing
  cal::packing_description other = t.packing;
  other.Z = 6.2;
  CHECK_THROWS_WITH(cal::calibrate(5.1e9, 0.24, other), Catch::Contains("no shipped calibration table"));
  CHECK_NOTHROW(cal::calibrate(5.1e9, 0.24, t.packing));
}
