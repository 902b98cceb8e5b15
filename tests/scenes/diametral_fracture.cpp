// The diametral compression test driven to failure (scenes/diametral_fracture.hpp) on a
// small 2D disc: the energy balance W = U + K + D + E_b closes at every output point, the
// run ends with a load drop and never produces NaN, the peak load is proportional to the
// beam strength (linear elastic up to the first failures, quasi-static loading), runs are
// reproducible, the local tensile stress criterion starts the crack in the central
// tension band, and bad options are errors.
#include "test_support.hpp"

#include <beamdem/analytic/brazilian_disc.hpp>
#include <beamdem/effects/contacts.hpp>
#include <beamdem/scenes/diametral_fracture.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

using namespace beamdem;
using Sp = space<2, double>;

namespace {
diametral_compression_options tablet_2d(long n) {
  diametral_compression_options o;
  o.particles = static_cast<long>(n * std::max(0.5, test::scale()));
  o.E_mu = 37e9;  // about the calibrated lactose beams (docs/calibration.md)
  o.r_mu = 0.45;
  return o;
}
}  // namespace

TEST_CASE("diametral_fracture: energy balance at every output point of a run to failure", "[scenes][fracture]") {
  const diametral_compression<Sp> t(tablet_2d(2000));
  diametral_fracture<Sp> f(t, max_tensile_stress<double>(20e6));
  const auto r = f.run();
  INFO("F_max " << r.F_max << " N, broken " << r.broken_bonds << ", steps " << r.steps << ", error " << r.energy_balance_error);
  REQUIRE(r.failed);
  CHECK(r.broken_bonds > 0);
  CHECK(r.curve.size() > 20);
  for (const auto& q : r.curve) {
    CHECK(q.balance_error() < 0.02);
    CHECK(std::isfinite(q.F));
  }
  CHECK(r.energy_balance_error < 0.02);
  // the load dropped: the last point is below half the peak, after the peak
  CHECK(r.curve.back().F < 0.5 * r.F_max);
  CHECK(r.sigma_t == Approx(r.F_max / (std::numbers::pi * t.options().R * t.options().h)));
  const auto& p = f.get_scene().p;
  CHECK(p.size() == t.reference_particles().size());
  for (beamdem::index_t i = 0; i < p.size(); ++i) REQUIRE(std::isfinite(p.x.col(i).squaredNorm() + p.v.col(i).squaredNorm()));
  // the platens pushed: their work is positive and the elastic energy peaked before failure
  CHECK(r.curve.back().W > 0);
}

TEST_CASE("diametral_fracture: the energy balance closes with post-failure contacts", "[scenes][fracture][contacts][heavy]") {
  // contacts take over broken pairs at the beam's rest length; a packing overlap must not
  // inject energy (it did: 7 % at 3,000 discs when the touch distance was R_i + R_j)
  const diametral_compression<Sp> t(tablet_2d(1500));
  const auto& o = t.options();
  const double d = t.mean_diameter(), ab = o.r_mu * d / 2;
  contact_parameters<double> cp;
  cp.k_n = o.E_mu * std::numbers::pi * ab * ab / d;  // a beam of the mean size
  cp.kt_ratio = 0.5;
  cp.mu = 0.5;
  diametral_fracture<Sp, max_tensile_stress<double>, contacts<Sp>> f(t, max_tensile_stress<double>(20e6), {},
                                                                     contacts<Sp>(cp));
  const auto r = f.run();
  const auto& c = f.get_scene().template get<contacts<Sp>>();
  INFO("F_max " << r.F_max << " N, broken " << r.broken_bonds << ", steps " << r.steps << ", error "
                << r.energy_balance_error << ", contacts " << c.contact_count() << ", inherited "
                << c.inherited_energy << " J, dissipated " << c.dissipated << " J");
  REQUIRE(r.failed);
  CHECK(r.broken_bonds > 0);
  CHECK(c.contact_count() > 0);  // the fragments do touch
  for (const auto& q : r.curve) {
    CHECK(q.balance_error() < 0.02);
    CHECK(std::isfinite(q.F));
  }
  const auto& p = f.get_scene().p;
  for (beamdem::index_t i = 0; i < p.size(); ++i) REQUIRE(std::isfinite(p.x.col(i).squaredNorm() + p.v.col(i).squaredNorm()));
}

TEST_CASE("diametral_fracture: sprung platens load the zones as a uniform traction, and the balance closes",
          "[scenes][fracture][contacts]") {
  // The springs hold energy (1/2 k |s|^2, in U); the zone particles are free, so they move
  // against each other, which a rigid punch forbids; the work of the platens still equals
  // U + K + D + E_b at every output point.
  const diametral_compression<Sp> t(tablet_2d(1500));
  const auto& o = t.options();
  const double d = t.mean_diameter(), ab = o.r_mu * d / 2;
  contact_parameters<double> cp;
  cp.k_n = o.E_mu * std::numbers::pi * ab * ab / d;
  cp.kt_ratio = 0.5;
  cp.mu = 0.5;
  fracture_options fo;
  fo.sprung_platens = true;
  diametral_fracture<Sp, max_tensile_stress<double>, contacts<Sp>> f(t, max_tensile_stress<double>(20e6), fo,
                                                                     contacts<Sp>(cp));
  const auto r = f.run();
  INFO("F_max " << r.F_max << " N, first failure " << r.F_first << " N, broken " << r.broken_bonds << ", error "
                << r.energy_balance_error);
  REQUIRE(r.failed);
  CHECK(r.F_first > 0);
  for (const auto& q : r.curve) {
    CHECK(q.balance_error() < 0.02);
    REQUIRE(std::isfinite(q.F));
  }
  const auto& s = f.get_scene();
  const auto& dg = s.template get<driven_groups<Sp>>();
  const auto x0 = t.reference_particles().x;
  for (const auto& g : dg.groups) {
    REQUIRE(g.spring > 0);
    double lo = 1e300, hi = -1e300;
    for (const auto i : g.members) {
      CHECK_FALSE(s.p.is_prescribed(i));
      const double u = s.p.x(0, i) - x0(0, i);
      lo = std::min(lo, u), hi = std::max(hi, u);
    }
    CHECK(hi - lo > 1e-3 * std::abs(g.displacement(0)));  // not a rigid punch
  }
  const auto& p = s.p;
  for (beamdem::index_t i = 0; i < p.size(); ++i) REQUIRE(std::isfinite(p.x.col(i).squaredNorm() + p.v.col(i).squaredNorm()));
}

TEST_CASE("diametral_fracture: the first-failure load is proportional to the beam strength", "[scenes][fracture][heavy]") {
  // Up to the first failure the response is linear in the platen displacement; with
  // quasi-static loading (rate << 1 per transit) doubling every strength doubles the
  // displacement and the load at which the same beam breaks first. (The peak after it
  // is not exactly proportional: the damage then grows dynamically.)
  const diametral_compression<Sp> t(tablet_2d(1500));
  // The lag of the damped dynamics behind the static response makes the ratio 2.04 at
  // rate 1e-5, 2.010 at 3e-6 and 2.003 at 1e-6 (1,500 discs, packer before 58efe04);
  // with the faster packer's (equally valid) packing, 1.958 at 3e-6 and 1.985 at 1e-6.
  fracture_options o;
  o.rate = 1e-6;
  o.stop_after_broken = 1;
  diametral_fracture<Sp> a(t, max_tensile_stress<double>(10e6), o), b(t, max_tensile_stress<double>(20e6), o);
  const auto ra = a.run(), rb = b.run();
  INFO("first failure at F " << ra.F_first << " and " << rb.F_first << " N, delta " << ra.delta_first << ", " << rb.delta_first
                               << "; F_max " << ra.F_max << ", " << rb.F_max);
  CHECK(rb.F_first / ra.F_first == Approx(2).epsilon(0.02));
  CHECK(rb.delta_first / ra.delta_first == Approx(2).epsilon(0.02));
  CHECK(ra.F_max >= ra.F_first);
  CHECK(ra.broken_bonds == 1);
  REQUIRE(!a.bonds_effect().broken_log.empty());
  REQUIRE(!b.bonds_effect().broken_log.empty());
  CHECK(a.bonds_effect().broken_log.front().bond == b.bonds_effect().broken_log.front().bond);
}

TEST_CASE("diametral_fracture: with the local tensile stress criterion the crack starts in the central tension band",
          "[scenes][fracture][local][heavy]") {
  // Hondros (arc load, the scene's contact half-angle) puts the largest principal tension
  // sigma_1 at the centre and keeps it within 12 % of that along the middle half of the
  // loading diameter; it is compressive near the loads, where the beam criterion
  // (max_tensile_stress) breaks its first beams (docs/strength.md). Here, for three
  // packings: the first broken beam lies where sigma_1 >= 0.75 of its maximum, and the first
  // 30 run along the loading diameter (mean |y| < 0.1 R, every |y| < 0.3 R) in its central
  // part (mean |x| < 0.4 R).
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    auto o = tablet_2d(3000);
    o.seed = seed;
    o.alpha = 0.17;
    const diametral_compression<Sp> t(o);
    const auto& p0 = t.reference_particles();
    double area = 0;
    for (beamdem::index_t i = 0; i < p0.size(); ++i) area += std::numbers::pi * p0.radius(i) * p0.radius(i);
    const double R = o.R, phi = area / (std::numbers::pi * R * R);
    fracture_options fo;
    fo.stop_after_broken = 30;
    diametral_fracture<Sp, local_tensile_stress<double>> f(t, local_tensile_stress<double>(2e4, phi, o.h, 3), fo);
    const auto r = f.run();
    const auto& log = f.bonds_effect().broken_log;
    REQUIRE(log.size() >= 30);
    const analytic::brazilian_disc<double> hondros(R, o.h, 1.0, t.alpha());
    const auto sigma_1 = [&](double x, double y) {
      const auto s = hondros.normalised_stress(x, y);
      return 0.5 * (s.xx + s.yy) + std::hypot(0.5 * (s.xx - s.yy), s.xy);
    };
    const double s1_max = sigma_1(0, 0);
    double mean_x = 0, mean_y = 0, max_y = 0;
    for (std::size_t k = 0; k < 30; ++k) {
      const double ax = std::abs(double(log[k].position(0))) / R, ay = std::abs(double(log[k].position(1))) / R;
      mean_x += ax / 30, mean_y += ay / 30, max_y = std::max(max_y, ay);
    }
    const double x1 = double(log[0].position(0)), y1 = double(log[0].position(1));
    INFO("seed " << seed << ": first break at (" << x1 / R << ", " << y1 / R << ") R, sigma_1 / max "
                 << sigma_1(x1, y1) / s1_max << ", F_first " << r.F_first << " N; first 30: mean |x| " << mean_x
                 << " R, mean |y| " << mean_y << " R, max |y| " << max_y << " R");
    CHECK(sigma_1(x1, y1) >= 0.75 * s1_max);
    CHECK(mean_y < 0.1);
    CHECK(max_y < 0.3);
    CHECK(mean_x < 0.4);
    CHECK(r.energy_balance_error < 0.02);
  }
}

TEST_CASE("diametral_fracture: runs are reproducible", "[scenes][fracture]") {
  const diametral_compression<Sp> t(tablet_2d(800));
  diametral_fracture<Sp> a(t, max_tensile_stress<double>(20e6)), b(t, max_tensile_stress<double>(20e6));
  const auto ra = a.run(), rb = b.run();
  CHECK(ra.F_max == rb.F_max);
  CHECK(ra.broken_bonds == rb.broken_bonds);
  CHECK(ra.steps == rb.steps);
}

namespace {
struct stop_here {};
bool same_point(const fracture_point& a, const fracture_point& b) {
  return a.time == b.time && a.delta == b.delta && a.F == b.F && a.F_left == b.F_left && a.F_right == b.F_right && a.W == b.W &&
         a.U == b.U && a.K == b.K && a.D == b.D && a.E_broken == b.E_broken && a.broken == b.broken;
}
}  // namespace

TEST_CASE("diametral_fracture: a run resumed from a checkpoint ends bit for bit as the run never stopped",
          "[scenes][fracture][checkpoint]") {
  // beams break on both sides of the checkpoint, and the local criterion's smoothing and
  // the damping's dissipation carry over: every evolving value must be in the file
  const diametral_compression<Sp> t(tablet_2d(800));
  const std::string path =
      (std::filesystem::temp_directory_path() / ("beamdem_test_fracture_checkpoint_" + std::to_string(::getpid()) + ".bmds")).string();
  const std::string run = "tablet 800, sigma_f 20e6";
  diametral_fracture<Sp> whole(t, max_tensile_stress<double>(20e6));
  const auto rw = whole.run();
  REQUIRE(rw.failed);
  REQUIRE(rw.curve.size() > 10);
  // stopped at the output point after the first breakage, or two thirds down the curve
  std::size_t at = 0;
  while (at + 1 < rw.curve.size() && rw.curve[at].broken == 0) ++at;
  at = std::min(at + 1, rw.curve.size() * 2 / 3);
  INFO("checkpoint at point " << at << " of " << rw.curve.size() << ", " << rw.curve[at].broken << " beams broken");
  {
    diametral_fracture<Sp> first(t, max_tensile_stress<double>(20e6));
    std::size_t k = 0;
    CHECK_THROWS_AS(first.run([&](const fracture_point&) {
      if (k++ == at) {
        first.save_checkpoint(path, run);
        throw stop_here{};
      }
    }),
                    stop_here);
  }
  diametral_fracture<Sp> second(t, max_tensile_stress<double>(20e6));
  second.load_checkpoint(path, run);
  CHECK(second.result_so_far().curve.size() == at + 1);
  std::size_t seen = 0;
  const auto rr = second.run([&](const fracture_point&) { ++seen; });
  CHECK(seen == rw.curve.size() - at - 1);  // progress sees only the new points
  REQUIRE(rr.curve.size() == rw.curve.size());
  for (std::size_t k = 0; k < rw.curve.size(); ++k) REQUIRE(same_point(rr.curve[k], rw.curve[k]));
  CHECK(rr.F_max == rw.F_max);
  CHECK(rr.F_first == rw.F_first);
  CHECK(rr.delta_at_peak == rw.delta_at_peak);
  CHECK(rr.steps == rw.steps);
  CHECK(rr.broken_bonds == rw.broken_bonds);
  CHECK(rr.energy_balance_error == rw.energy_balance_error);
  const auto& pw = whole.get_scene().p;
  const auto& pr = second.get_scene().p;
  CHECK(pw.x == pr.x);
  CHECK(pw.v == pr.v);
  CHECK(pw.q == pr.q);
  // another run's fingerprint, a corrupt file and a missing one are refused before anything is restored
  diametral_fracture<Sp> third(t, max_tensile_stress<double>(20e6));
  CHECK_THROWS_WITH(third.load_checkpoint(path, "tablet 900"), Catch::Contains("was written by another run") &&
                                                                   Catch::Contains("tablet 800") && Catch::Contains("tablet 900"));
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(100);
    f.put('x');
  }
  CHECK_THROWS_WITH(third.load_checkpoint(path, run), Catch::Contains("checksum"));
  std::filesystem::remove(path);
  CHECK_THROWS_AS(third.load_checkpoint(path, run), invalid_input);
}

TEST_CASE("diametral_compression: a tablet built from its saved packing is the tablet that was packed",
          "[scenes][fracture][checkpoint]") {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("beamdem_test_tablet_packing_" + std::to_string(::getpid()) + ".bmdp")).string();
  for (const double lambda : {0.0, 0.3}) {
    INFO("lambda " << lambda);
    auto o = tablet_2d(lambda > 0 ? 1200 : 800);
    o.lambda = lambda;
    o.surface_correction = lambda > 0;
    o.save_packing_file = path;
    const diametral_compression<Sp> packed(o);
    o.save_packing_file.clear();
    o.packing_file = path;
    const diametral_compression<Sp> loaded(o);
    const auto pa = packed.reference_particles(), pb = loaded.reference_particles();
    REQUIRE(pa.size() == pb.size());
    CHECK(pa.x == pb.x);
    CHECK(pa.radius.isApprox(pb.radius, 0));
    CHECK(pa.group == pb.group);
    CHECK(packed.network().pairs == loaded.network().pairs);
    CHECK(packed.network().Z == loaded.network().Z);
    CHECK(packed.alpha() == loaded.alpha());
    // the same tablet loads to the same peak, bit for bit
    diametral_fracture<Sp> fa(packed, max_tensile_stress<double>(20e6)), fb(loaded, max_tensile_stress<double>(20e6));
    if (lambda == 0) CHECK(fa.run().F_max == fb.run().F_max);
    // another body, or a count that sets another mean radius, is refused by name
    auto other = o;
    other.R = 0.5 * o.R;
    CHECK_THROWS_WITH(diametral_compression<Sp>(other), Catch::Contains("outside the body") && Catch::Contains(path));
    other = o;
    other.particles = 4 * o.particles;
    CHECK_THROWS_WITH(diametral_compression<Sp>(other), Catch::Contains("mean radius") && Catch::Contains("at most 5 %"));
  }
  std::filesystem::remove(path);
  auto o = tablet_2d(800);
  o.packing_file = path;
  CHECK_THROWS_AS(diametral_compression<Sp>(o), invalid_input);
}

TEST_CASE("diametral_fracture: bad options are errors naming the value", "[scenes][fracture][errors]") {
  const diametral_compression<Sp> t(tablet_2d(800));
  const max_tensile_stress<double> c(20e6);
  fracture_options o;
  o.rate = 0;
  CHECK_THROWS_WITH((diametral_fracture<Sp>(t, c, o)), Catch::Contains("rate") && Catch::Contains("= 0"));
  o = {};
  o.zeta = 1;
  CHECK_THROWS_WITH((diametral_fracture<Sp>(t, c, o)), Catch::Contains("zeta = 1 must lie in [0, 1)"));
  o = {};
  o.dt_fraction = 1.5;
  CHECK_THROWS_WITH((diametral_fracture<Sp>(t, c, o)), Catch::Contains("dt_fraction = 1.5 must be <= 1"));
  o = {};
  o.stop_after_broken = -1;
  CHECK_THROWS_WITH((diametral_fracture<Sp>(t, c, o)), Catch::Contains("stop_after_broken = -1 must be >= 0"));
  o = {};
  o.drop = 1;
  CHECK_THROWS_WITH((diametral_fracture<Sp>(t, c, o)), Catch::Contains("drop = 1 must lie in (0, 1)"));
  CHECK_THROWS_WITH(max_tensile_stress<double>(-1e6), Catch::Contains("sigma_f (Pa) = -1000000") || Catch::Contains("sigma_f (Pa) = -1e+06"));
}
