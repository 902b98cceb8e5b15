// Beam failure criteria against the closed-form beam stresses, and a breakage cascade
// that must stay finite and conserve momentum.
#include "beam_fixtures.hpp"
#include "test_support.hpp"

#include <beamdem/laws/failure.hpp>
#include <catch2/catch.hpp>
#include <limits>

using namespace beamdem;

namespace {

template <class Sp, class F>
struct breakable_beam {
  using S = typename Sp::scalar;
  using law = cohesive_beam<Sp, F>;
  static constexpr double R = 1e-3, E = 2e9, r_mu = 0.5, L = 2 * R;
  scene<Sp, bond_forces<law>> s;
  breakable_beam(F f) : s{particles<Sp>{}, bond_forces<law>(law(S(E), S(r_mu), S(0.3), std::move(f)))} {
    s.p.add(test::vec<Sp>(0, 0, 0), S(R), S(1500));
    s.p.add(test::vec<Sp>(L, 0, 0), S(R), S(1500));
    bf().connect(s.p, {{0, 1}});
    s.compute_forces();
  }
  bond_forces<law>& bf() { return s.template get<bond_forces<law>>(); }
};

}  // namespace

TEMPLATE_TEST_CASE_SIG("max_tensile_stress: a stretched beam breaks at N/S = sigma_f", "[laws][failure]",
                       BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
  const double sigma_f = 5e6, E = 2e9, L = 2e-3, a = 0.5e-3;
  const double delta_f = sigma_f * L / E;  // N/S = E delta / L
  for (double ratio : {0.98, 1.02}) {
    breakable_beam<Sp, max_tensile_stress<S>> b{max_tensile_stress<S>{S(sigma_f)}};
    b.s.p.x(0, 1) += S(ratio * delta_f);
    b.s.compute_forces();
    if (ratio < 1) {
      CHECK(b.bf().broken_count() == 0);
      CHECK(b.s.p.f.norm() > 0);
    } else {
      REQUIRE(b.bf().broken_count() == 1);
      CHECK(b.s.p.f.norm() == 0);  // a broken beam carries nothing
      const auto& rec = b.bf().broken_log[0];
      CHECK(rec.mode == failure_mode::tension);
      const double k_n = E * std::numbers::pi * a * a / L, d = ratio * delta_f;
      CHECK(std::abs(rec.energy - 0.5 * k_n * d * d) / (0.5 * k_n * d * d) < (sizeof(S) == 4 ? 1e-2 : 1e-6));
      CHECK(std::abs(double(rec.position(0)) - (L + d) / 2) < 1e-6 * L);
      b.s.compute_forces();  // stays broken, recorded once
      CHECK(b.bf().broken_count() == 1);
    }
  }
}

TEMPLATE_TEST_CASE_SIG("max_tensile_stress: a bent beam breaks at |M| a / I = sigma_f", "[laws][failure]",
                       BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
  const double sigma_f = 5e6, E = 2e9, L = 2e-3, a = 0.5e-3;
  const double theta_f = sigma_f * L / (4 * E * a);  // M_i = 4 E I theta / L at the turned end
  for (double ratio : {0.98, 1.02}) {
    breakable_beam<Sp, max_tensile_stress<S>> b{max_tensile_stress<S>{S(sigma_f)}};
    b.s.p.set_orientation(0, test::turned<Sp>(ratio * theta_f));
    b.s.compute_forces();
    CHECK(b.bf().broken_count() == (ratio < 1 ? 0 : 1));
  }
}

TEMPLATE_TEST_CASE_SIG("tensile_shear: a sheared beam breaks in shear at |V|/S = tau_f", "[laws][failure]",
                       BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
  const double E = 2e9, L = 2e-3, a = 0.5e-3, I = std::numbers::pi * std::pow(a, 4) / 4;
  const double Sa = std::numbers::pi * a * a, tau_f = 1e5;
  // transverse offset v: V = 12 E I v / L^3, end moments 6 E I v / L^2 (sigma = M a / I)
  const double v_f = tau_f * Sa * L * L * L / (12 * E * I);
  const double sigma_at_vf = 6 * E * I * v_f / (L * L) * a / I;
  for (double ratio : {0.98, 1.02}) {
    breakable_beam<Sp, tensile_shear<S>> b{tensile_shear<S>{S(10 * sigma_at_vf), S(tau_f)}};
    b.s.p.x(1, 1) += S(ratio * v_f);
    b.s.compute_forces();
    REQUIRE(b.bf().broken_count() == (ratio < 1 ? 0 : 1));
    if (ratio > 1) CHECK(b.bf().broken_log[0].mode == failure_mode::shear);
  }
}

TEST_CASE("failure: bad strengths and Weibull moduli are errors", "[laws][failure][errors]") {
  CHECK_THROWS_WITH(max_tensile_stress<double>(-1e6), Catch::Contains("sigma_f (Pa) = -1e+06") && Catch::Contains("> 0"));
  CHECK_THROWS_WITH(tensile_shear<double>(1e6, 0.0), Catch::Contains("tau_f (Pa) = 0"));
  CHECK_THROWS_WITH(weibull_factors<double>(10, 0.0, 1), Catch::Contains("Weibull modulus m = 0"));
  CHECK_THROWS_WITH(weibull_factors<double>(10, -2.0, 1), Catch::Contains("Weibull modulus m = -2"));
  // tiny moduli: refused with the limit, not NaN or zero factors
  for (double m : {0.999, 0.1, 1e-3, 1e-300})
    CHECK_THROWS_WITH(weibull_factors<double>(10, m, 1), Catch::Contains("Weibull modulus m = ") && Catch::Contains("must be >= 1"));
  CHECK_THROWS_WITH(weibull_factors<float>(10, 1e-3f, 1), Catch::Contains("m = 0.001 must be >= 1"));
}

TEMPLATE_TEST_CASE("weibull_factors: finite and positive from the limit m = 1 to the largest moduli", "[laws][failure]",
                   float, double) {
  using S = TestType;
  // m = 1 is the exponential law: mean 1, standard deviation 1
  const auto f = weibull_factors<S>(200000, S(1), 3);
  double mean = 0, var = 0;
  for (S v : f) {
    REQUIRE(std::isfinite(double(v)));
    REQUIRE(v > S(0));
    mean += double(v);
  }
  mean /= double(f.size());
  for (S v : f) var += (double(v) - mean) * (double(v) - mean);
  CHECK(std::abs(mean - 1) < 1e-2);
  CHECK(std::abs(std::sqrt(var / double(f.size())) - 1) < 2e-2);
  // a huge modulus: no scatter, every factor 1 (Gamma(1 + 1/m) -> 1, u^(1/m) -> 1)
  for (S v : weibull_factors<S>(1000, std::numeric_limits<S>::max(), 3)) CHECK(std::abs(double(v) - 1) < 1e-6);
}

TEST_CASE("weibull_factors: unit mean, the modulus sets the scatter, reproducible", "[laws][failure]") {
  for (double m : {3.0, 10.0}) {
    const auto f = weibull_factors<double>(200000, m, 7);
    double mean = 0, var = 0;
    for (double v : f) mean += v;
    mean /= double(f.size());
    for (double v : f) var += (v - mean) * (v - mean);
    const double cv = std::sqrt(var / double(f.size())) / mean;
    // Weibull CV = sqrt(Gamma(1 + 2/m) / Gamma(1 + 1/m)^2 - 1)
    const double g1 = std::tgamma(1 + 1 / m), g2 = std::tgamma(1 + 2 / m);
    CHECK(std::abs(mean - 1) < 5e-3);
    CHECK(std::abs(cv - std::sqrt(g2 / (g1 * g1) - 1)) < 5e-3);
    CHECK(f == weibull_factors<double>(200000, m, 7));
    CHECK(f != weibull_factors<double>(200000, m, 8));
  }
}

namespace {

/// An exploding lattice cluster (radial velocity, strain rate 2000/s) whose beams break
/// within a few steps under `crit`, integrated at dt_fraction of the critical step.
template <class Sp, class Crit>
void check_cascade(Crit crit, double dt_fraction) {
  constexpr int D = Sp::dim;
  using law = cohesive_beam<Sp, Crit>;
  test::lattice_cluster<Sp> c(D == 2 ? 80 : 18, D == 2 ? 80 : 18, 18, 2e-3, 1500, 12, 0.1);
  scene<Sp, bond_forces<law>> s{c.p, bond_forces<law>(law(2e9, 0.5, 0.3, std::move(crit)))};
  auto& bf = s.template get<bond_forces<law>>();
  bf.connect(s.p, c.pairs);
  // an explosive radial velocity field: strain rate 2000/s breaks the beams within a few steps
  typename Sp::vector centre = Sp::vector::Zero();
  for (beamdem::index_t i = 0; i < s.p.size(); ++i) centre += s.p.x.col(i) / double(s.p.size());
  for (beamdem::index_t i = 0; i < s.p.size(); ++i) s.p.v.col(i) = 2000.0 * (s.p.x.col(i) - centre);
  auto momentum = [&] {
    typename Sp::vector P = Sp::vector::Zero();
    for (beamdem::index_t i = 0; i < s.p.size(); ++i) P += s.p.mass(i) * s.p.v.col(i);
    return P;
  };
  const auto P0 = momentum();
  double pscale = 0;
  for (beamdem::index_t i = 0; i < s.p.size(); ++i) pscale += s.p.mass(i) * s.p.v.col(i).norm();
  velocity_verlet vv(s, dt_fraction * s.critical_dt());
  vv.run(std::max<std::int64_t>(50, std::int64_t(400 * test::scale())));
  INFO("broken " << bf.broken_count() << " of " << bf.b.size());
  CHECK(bf.broken_count() > 1000);
  CHECK(s.p.x.allFinite());
  CHECK(s.p.v.allFinite());
  CHECK((momentum() - P0).norm() < 1e-12 * pscale);
  // every breakage recorded once, in bond order within a step
  std::vector<int> seen(static_cast<std::size_t>(bf.b.size()), 0);
  for (const auto& r : bf.broken_log) ++seen[static_cast<std::size_t>(r.bond)];
  CHECK(*std::max_element(seen.begin(), seen.end()) == 1);
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("failure: a breakage cascade stays finite and conserves momentum", "[laws][failure]",
                       ((int D), D), 2, 3) {
  check_cascade<space<D, double>>(max_tensile_stress<double>(2e6), 0.5);
}

TEMPLATE_TEST_CASE_SIG("failure: a local tensile stress cascade at 0.95 of the critical step stays finite and conserves momentum",
                       "[laws][failure][local]", ((int D), D), 2, 3) {
  // 2D: a monolayer as thick as the lattice spacing
  check_cascade<space<D, double>>(local_tensile_stress<double>(5e5, 0.6, 2e-3, 3), 0.95);
}
