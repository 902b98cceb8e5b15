// calibration::tension_strength: the quasi-static tension test to the peak that turns a
// macroscopic tensile strength into a beam strength. Against the fibre bundle: k parallel,
// unconnected chains of beams, stretched between the platens, share the load equally
// while intact, each breaks at its weakest beam, so with chain strengths sorted
// s_(1) <= ... <= s_(k) (in units of sigma_f S) the i-th event carries (k - i + 1) s_(i)
// S / A and the peak is the largest of these. On a packed sample: sigma_f and E_mu cancel
// out, the peak is not below the first failure, the curve ends by the stop rule, and bad
// input is an error. Then the elastic virtual test over both bond laws.
#include "test_support.hpp"

#include <beamdem/calibration/elastic.hpp>
#include <beamdem/calibration/parallel_bond.hpp>
#include <beamdem/calibration/strength.hpp>
#include <beamdem/laws/failure.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

using namespace beamdem;
namespace cal = beamdem::calibration;

namespace {

constexpr double R = 1.0, r_mu = 0.5, E_mu = 1e9;

/// k chains of m touching discs along x, 4 R apart in y, no bonds between chains.
cal::sample<2> bundle(int k, int m) {
  cal::sample<2> s;
  for (int c = 0; c < k; ++c)
    for (int i = 0; i < m; ++i) {
      s.p.add(space<2, double>::vector(2 * R * i, 4 * R * c), R, 1000);
      if (i > 0) s.pairs.push_back({beamdem::index_t(c * m + i - 1), beamdem::index_t(c * m + i)});
    }
  s.lo = space<2, double>::vector(-R, -2 * R);
  s.hi = space<2, double>::vector(2 * R * (m - 1) + R, 4 * R * (k - 1) + 2 * R);
  s.mean_radius = R;
  return s;
}

}  // namespace

TEST_CASE("tension_strength: parallel chains break as the fibre bundle", "[calibration][strength]") {
  const int k = 6, m = 5;
  const auto smp = bundle(k, m);
  const double a = r_mu * R, S = std::numbers::pi * a * a;
  const double A = (smp.hi(1) - smp.lo(1)) * 2 * R;  // 2D: width times one mean diameter
  SECTION("equal beams: all chains at once, the peak is the first failure") {
    cal::strength_options o;
    o.stop_fraction = 0.01;
    const auto r = cal::tension_strength(smp, E_mu, r_mu, {}, o);
    CHECK(r.first_ratio == Approx(k * S / A).epsilon(1e-4));
    CHECK(r.peak_ratio == Approx(k * S / A).epsilon(1e-4));
    CHECK(r.events_to_peak == 1);
  }
  SECTION("scattered beams: the events follow the sorted chain strengths") {
    const auto c = weibull_factors<double>(smp.pairs.size(), 3.0, 7);
    std::vector<double> chain(k);
    for (int ch = 0; ch < k; ++ch)
      chain[ch] = *std::min_element(c.begin() + ch * (m - 1), c.begin() + (ch + 1) * (m - 1));
    std::vector<double> sorted = chain;
    std::sort(sorted.begin(), sorted.end());
    double peak = 0;
    for (int i = 0; i < k; ++i) peak = std::max(peak, (k - i) * sorted[i] * S / A);
    cal::strength_options o;
    o.stop_fraction = 1e-3;
    const auto r = cal::tension_strength(smp, E_mu, r_mu, c, o);
    REQUIRE(r.curve.size() >= std::size_t(1));
    CHECK(r.first_ratio == Approx(k * sorted[0] * S / A).epsilon(1e-4));
    CHECK(r.peak_ratio == Approx(peak).epsilon(1e-4));
    // every chain breaks once: k events, then nothing is in tension
    CHECK(r.events == k);
    CHECK(r.separated);
    for (int i = 0; i < k && i < int(r.curve.size()); ++i) {
      CHECK(r.curve[i].stress_ratio == Approx((k - i) * sorted[i] * S / A).epsilon(1e-4));
      // the strain at the event: sigma_f c / E_mu for the weakest intact beam (sigma_f = E_mu)
      CHECK(r.curve[i].strain == Approx(sorted[i]).epsilon(1e-3));
    }
  }
}

TEST_CASE("tension_strength: a packed 2D sample, sigma_f and E_mu cancel out", "[calibration][strength]") {
  const auto pd = cal::packing_description::reference(2);
  const auto smp = cal::make_sample<2>(pd, 600, 11);
  cal::strength_options o;
  const auto r = cal::tension_strength(smp, 10e9, 0.6, {}, o);
  const auto r2 = cal::tension_strength(smp, 25e9, 0.6, {}, o);
  INFO("peak " << r.peak_ratio << " after " << r.events_to_peak << " of " << r.events << " events; first " << r.first_ratio);
  CHECK(r.first_ratio > 0);
  CHECK(r.peak_ratio >= r.first_ratio);
  CHECK(r.events >= r.events_to_peak);
  CHECK(r.worst_residual <= o.tolerance);
  // ended by the stop rule or by separation
  REQUIRE(!r.curve.empty());
  CHECK((r.separated || r.curve.back().stress_ratio < o.stop_fraction * r.peak_ratio));
  CHECK(r2.peak_ratio == Approx(r.peak_ratio).epsilon(1e-4));
  CHECK(r2.events_to_peak == r.events_to_peak);
  // the calibration inverts the ratio
  CHECK(cal::beam_strength_for(2e6, r) * r.peak_ratio == Approx(2e6));
  for (const auto& e : r.curve) {
    REQUIRE(std::isfinite(e.stress_ratio));
    REQUIRE(e.stress_ratio > 0);
  }
}

// The elastic virtual test (calibration/elastic.hpp) templated on the law and the scalar.
// On the fibre bundle the chains are springs in series: each bond stretches by eps L0, the
// platen force is k K_n eps L0 over the section A = (4 R k) (2 R), so the reaction modulus
// is K_n / (4 R), K_n = k_n A_b the law's normal spring: E_mu pi (r_mu R)^2 / L0 (beam),
// E_c pi (lambda R)^2 / L0 (parallel bond).
TEMPLATE_TEST_CASE("elastic_test_with: the fibre bundle's modulus is K_n / (4 R), either law, float or double",
                   "[calibration]", float, double) {
  using S = TestType;
  const auto smp = bundle(4, 6);
  cal::elastic_options o;
  o.interior_margin = 0.5;  // every chain in the strain fit
  o.stress_from_reaction = true;
  o.tolerance = sizeof(S) == 4 ? 1e-4 : 1e-7;
  o.max_steps = 50000;
  const double L0 = 2 * R, lambda = 0.7;
  const double Kn_beam = E_mu * std::numbers::pi * (r_mu * R) * (r_mu * R) / L0;
  const double Kn_bpm = E_mu * std::numbers::pi * (lambda * R) * (lambda * R) / L0;
  const double tol = sizeof(S) == 4 ? 1e-3 : 1e-6;
  const auto rb = cal::elastic_test<2, S>(smp, E_mu, r_mu, o);
  const auto rp = cal::elastic_test_bpm<2, S>(smp, E_mu, lambda, 2.5, o);
  for (const auto& [r, Kn] : {std::pair{rb, Kn_beam}, std::pair{rp, Kn_bpm}}) {
    INFO("E_M " << r.E_M << " (closed form " << Kn / (4 * R) << "), axial strain " << r.strain_axial << ", residual "
                << r.residual);
    CHECK(r.strain_axial == Approx(o.strain).epsilon(tol));
    CHECK(r.E_M == Approx(Kn / (4 * R)).epsilon(tol));
    CHECK(std::abs(r.energy_balance) < 10 * tol);
  }
}

TEST_CASE("elastic_test_bpm: a packed 2D sample, linear in E_c, nu_M set by k_n / k_s", "[calibration]") {
  const auto smp = cal::make_sample<2>(cal::packing_description::reference(2), 600, 11);
  const auto r = cal::elastic_test_bpm(smp, 1e9, 1.0, 2.5);
  const auto r3 = cal::elastic_test_bpm(smp, 3e9, 1.0, 2.5);
  INFO("E_M / E_c " << r.E_ratio << ", nu_M " << r.nu_M << ", U / W - 1 " << r.energy_balance);
  REQUIRE(r.converged);
  // every spring is proportional to E_c: the test is linear
  CHECK(r3.E_ratio == Approx(r.E_ratio).epsilon(1e-6));
  CHECK(r3.nu_M == Approx(r.nu_M).epsilon(1e-6));
  // at equilibrium the platens' work is the strain energy
  CHECK(std::abs(r.energy_balance) < 1e-3);
  // softer shear springs let the sample contract more: nu_M grows with k_n / k_s
  const auto r1 = cal::elastic_test_bpm(smp, 1e9, 1.0, 1.0), r10 = cal::elastic_test_bpm(smp, 1e9, 1.0, 10.0);
  CHECK(r1.nu_M < r.nu_M);
  CHECK(r.nu_M < r10.nu_M);
  // the normal springs carry most of the stiffness and scale with the area, lambda^2
  const auto rh = cal::elastic_test_bpm(smp, 1e9, 0.5, 2.5);
  CHECK(r.E_ratio / rh.E_ratio > 3);
  CHECK(r.E_ratio / rh.E_ratio < 5);
}

TEST_CASE("calibrate_bpm: finds k_n / k_s and E_c for a target (E_M, nu_M) on the sample", "[calibration]") {
  const auto smp = cal::make_sample<2>(cal::packing_description::reference(2), 600, 11);
  const auto p = cal::calibrate_bpm(smp, 2e9, 0.25);
  INFO("E_c " << p.E_c << ", k_n / k_s " << p.kn_over_ks << " after " << p.tests << " tests");
  CHECK(p.check.E_M == Approx(2e9).epsilon(1e-6));
  CHECK(std::abs(p.check.nu_M - 0.25) <= 1e-3);
  CHECK(p.lambda == 1);
  CHECK_THROWS_WITH(cal::calibrate_bpm(smp, 2e9, 0.7), Catch::Contains("nu_M = 0.7 lies outside ["));
  CHECK_THROWS_WITH(cal::calibrate_bpm(smp, -1.0, 0.25), Catch::Contains("E_M (Pa) = -1"));
}

TEST_CASE("tension_strength: bad input is an error naming the value", "[calibration][strength][errors]") {
  const auto smp = bundle(2, 3);
  cal::strength_options o;
  o.strain = -1e-4;
  CHECK_THROWS_WITH(cal::tension_strength(smp, E_mu, r_mu, {}, o), Catch::Contains("strain = -1e-04"));
  o = {};
  o.stop_fraction = 1.5;
  CHECK_THROWS_WITH(cal::tension_strength(smp, E_mu, r_mu, {}, o), Catch::Contains("stop_fraction = 1.5"));
  CHECK_THROWS_WITH(cal::tension_strength(smp, E_mu, r_mu, std::vector<double>(3, 1.0)), Catch::Contains("3 strength factors for 4 bonds"));
  CHECK_THROWS_WITH(cal::tension_strength(smp, E_mu, r_mu, std::vector<double>{1, 1, -2, 1}),
                    Catch::Contains("strength factor") && Catch::Contains("-2"));
  cal::strength_result none;
  CHECK_THROWS_WITH(cal::beam_strength_for(2e6, none), Catch::Contains("no peak"));
  CHECK_THROWS_WITH(cal::beam_strength_for(-1, none), Catch::Contains("sigma_t") && Catch::Contains("-1"));
}
