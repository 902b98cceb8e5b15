// Calibration in 2D (plane stress, thickness one mean diameter; calibration/elastic.hpp):
// the shipped 2D tables (phi 0.82, Z 5.0, CV 0.3, packed straight or deflated from 0.835)
// calibrate beams that reproduce the target on independent samples (seeds 1001, 1002), and
// fits and the calibrate() round trip reproduce the tables' own points.
//
// Why this sample size suffices: 2D samples of the table's size (about 20,000 discs) relax
// in 700 to 1,000 FIRE steps (2 to 5 s per test, loaded machine: the file takes 30 to 90 s); the two-axis mean of one sample scatters by
// about 1 % over seeds (docs/calibration.md), so the check uses 2 independent samples and
// their mean, which halves the variance, against the 2 % bound.
#include <beamdem/calibration/elastic.hpp>
#include <beamdem/calibration/reference_table.hpp>

#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace beamdem;
namespace cal = beamdem::calibration;

TEST_CASE("polynomial fits recover a polynomial and calibrate() inverts the table", "[calibration][fit]") {
  std::vector<double> x, y;
  for (int k = 0; k < 9; ++k) x.push_back(0.2 + 0.1 * k), y.push_back(x.back() * x.back() * (0.3 - 0.1 * x.back()));
  const auto c = cal::polyfit(x, y, 3, 2);
  CHECK(c[0] == Approx(0.3).margin(1e-12));
  CHECK(c[1] == Approx(-0.1).margin(1e-12));
  CHECK(c[2] == Approx(0).margin(1e-12));
  for (const cal::table* tp : {&cal::reference_table(2), &cal::reference_table(3), &cal::deflated_table_2d()}) {
    const auto& t = *tp;
    const cal::fit F = cal::fit_table(t);
    INFO(t.packing.str() << ": f rms " << F.f_rms << " h rms " << F.h_rms);
    // the lookup by description finds each table, and only its own
    REQUIRE(cal::shipped_table(t.packing) == tp);
    CHECK(F.f_max < 0.02);   // r_mu
    // relative; the deflated table's unweighted fit misses its r_mu = 0.2 point by 1.2 %
    // (nu_M 0.45) and every other point by at most 0.21 %
    CHECK(F.h_max < (tp == &cal::deflated_table_2d() ? 0.015 : 0.01));
    for (const auto& pt : t.points) {
      const auto b = cal::calibrate(1e9, std::clamp(pt.nu_M, F.nu_min, F.nu_max), F);
      CHECK(b.r_mu == Approx(pt.r_mu).margin(0.02));
      CHECK(1e9 / b.E_mu == Approx(pt.E_ratio).epsilon(0.03));
    }
  }
}

namespace {
// tolerance: the relaxation's residual / reaction. 1e-4 instead of the table's 1e-5 moves
// E_M by 0.03 %, nu_M by 0.2 % on the straight packing and saves a third of the steps
void verify_on_independent_samples(const cal::table& t, double tolerance) {
  const cal::fit F = cal::fit_table(t);
  INFO(t.packing.str());
  const beamdem::index_t n = test::scale() < 1 ? 2000 : t.particles;
  const double tol = test::scale() < 1 ? 0.08 : 0.02;
  const double nu_mid = 0.5 * (F.nu_min + F.nu_max);
  std::vector<cal::sample<2>> samples;
  for (std::uint64_t seed : {1001u, 1002u}) samples.push_back(cal::make_sample<2>(t.packing, n, seed));
  for (auto [E_M, nu_M] : {std::pair{5.1e9, nu_mid}, {1e9, F.nu_min + 0.8 * (F.nu_max - F.nu_min)}}) {
    const auto b = cal::calibrate(E_M, nu_M, F);
    double E = 0, nu = 0;
    for (const auto& s : samples)
      for (int a = 0; a < 2; ++a) {
        cal::elastic_options o;
        o.axis = a;
        o.tolerance = tolerance;
        const auto r = cal::elastic_test(s, b.E_mu, b.r_mu, o);
        REQUIRE(r.converged);
        CHECK(std::abs(r.energy_balance) < 1e-3);
        CHECK(r.kinetic_ratio < 2e-3);  // K / U is 2e-4 to 7e-4 at 1e-4, 2e-8 at 1e-5
        E += r.E_M / 4;
        nu += r.nu_M / 4;
      }
    INFO("target E_M " << E_M << " nu_M " << nu_M << ": E_mu " << b.E_mu << " r_mu " << b.r_mu << " -> " << E << " " << nu);
    CHECK(std::abs(E / E_M - 1) < tol);
    CHECK(std::abs(nu / nu_M - 1) < tol);
  }
}
}  // namespace

TEST_CASE("calibrated beams reproduce E_M and nu_M on independent 2D samples", "[calibration][2d]") {
  verify_on_independent_samples(cal::reference_table(2), 1e-4);
}

TEST_CASE("the deflated 2D packing's table reproduces E_M and nu_M on independent samples", "[calibration][2d][deflated]") {
  // the samples are deflated as the table's were: make_sample packs to compress_phi and
  // shrinks the radii back to phi
  REQUIRE(cal::deflated_table_2d().packing.compress_phi > cal::deflated_table_2d().packing.phi);
  // at 1e-4 one deflated sample stops with |U / W - 1| = 1.02e-3, above the 1e-3 that
  // tells an equilibrium here: relax to the table's own 1e-5
  verify_on_independent_samples(cal::deflated_table_2d(), 1e-5);
}
