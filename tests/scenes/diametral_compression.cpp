// The diametral compression scene on small 2D discs: equilibrium checks, linearity of the
// normalised field in the platen displacement, centre stresses and stress concentration
// factors near the closed forms (loose bounds: a few thousand discs are noisy; the
// example diametral_compression and docs/diametral-compression.md measure the accuracy),
// and errors for bad input and an unreachable equilibrium; the trace check (the centre
// trace the platens' load implies, scenes/readings.hpp); the same test on parallel
// bonds (laws/parallel_bond.hpp): the scene is templated on the bond law.
#include "test_support.hpp"

#include <beamdem/analytic/brazilian_disc.hpp>
#include <beamdem/analytic/ring.hpp>
#include <beamdem/laws/parallel_bond.hpp>
#include <beamdem/scenes/diametral_compression.hpp>
#include <beamdem/scenes/readings.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <utility>

using namespace beamdem;
using Sp = space<2, double>;

namespace {
diametral_compression_options small(long n, double lambda = 0) {
  diametral_compression_options o;
  // not below half size under sanitizers: the platens sit one particle radius inside
  // the rim, which biases the whole-disc mean by about r/R
  o.particles = static_cast<long>(n * std::max(0.5, test::scale())) + 300;
  o.lambda = lambda;
  o.tolerance = 1e-5;
  return o;
}

/// The checks every solved solid disc passes, whatever its bond law: a balanced, converged
/// equilibrium, Clapeyron (U = F delta: linear), the centre near Hondros through a 0.2 R
/// halo, and the average-stress theorem. Returns the solve and the sum of the Zhou
/// tensors' xx components.
template <class Test>
std::pair<diametral_compression_result, double> check_solved_disc(Test& t) {
  const auto r = t.solve();
  INFO("F " << r.F << " balance " << r.balance << " residual " << r.residual << " steps " << r.steps);
  CHECK(r.balance < 0.01);
  CHECK(r.residual <= 1e-5);
  CHECK(r.elastic_energy / r.work == Approx(1).epsilon(2e-3));  // linear: U = F delta
  const double p = t.stress_unit(r.F);
  const auto c = t.halo({0.2 * t.options().R, 0}).at(Sp::vector::Zero());
  const auto th = analytic::brazilian_disc<double>(t.options().R, t.options().h, r.F, t.alpha()).halo(0, 0, 0.2 * t.options().R);
  INFO("centre sigma* " << c.stress(0, 0) / p << ", " << c.stress(1, 1) / p << " vs halo theory " << th.stress.xx / p << ", "
                        << th.stress.yy / p << " (" << c.count << " particles)");
  // the tolerances are the scatter of a 0.2 R halo (about 170 discs) over packings: seeds
  // 1 to 6 of this disc read sigma_xx* within 9.7 % and sigma_yy* within 12.9 % of the
  // closed form averaged over the same halo (2026-12-22)
  CHECK(c.stress(0, 0) / p == Approx(th.stress.xx / p).epsilon(0.1));
  CHECK(c.stress(1, 1) / p == Approx(th.stress.yy / p).epsilon(0.15));
  // the whole disc, average-stress theorem: at equilibrium the Zhou tensors sum to the
  // virial of the external forces, sum_i M_i = sum_i x_i (x) f_ext_i, whatever the bond
  // law. The platen forces act on the driven particle centres (f_ext = -f, f the bond
  // force they carry); the free particles carry only the relaxation residual.
  const auto M = t.zhou();
  const auto& q = t.get_scene().p;
  double sxx = 0, virial = 0;
  for (const auto& m : M) sxx += m(0, 0);
  for (beamdem::index_t i = 0; i < q.size(); ++i) virial -= q.x(0, i) * q.f(0, i);
  CHECK(sxx == Approx(virial).epsilon(1e-3));
  return {r, sxx};
}
}  // namespace

TEST_CASE("diametral_compression: a 2D disc reaches a checked equilibrium near Hondros", "[scenes][diametral]") {
  diametral_compression<Sp> t(small(4000));
  CHECK(t.driven(t.left_group) > 0);
  CHECK(t.driven(t.right_group) > 0);
  const auto [r, sxx] = check_solved_disc(t);
  const double p = t.stress_unit(r.F);
  const auto M = t.zhou();
  // and with point forces -+F on the rim at x = -+R the mean would be sigma_xx* = -2
  // exactly; the driven centres sit about one mean radius inside the rim, which lowers
  // the lever arm 2R by about a diameter
  const double V = t.body().volume() * t.options().h, bias = t.mean_diameter() / t.options().R;
  INFO("mean sigma_xx* " << sxx / V / p << ", d/R " << bias);
  CHECK(sxx / V / p <= -2 * (1 - 1.5 * bias));
  CHECK(sxx / V / p >= -2 * (1 + 0.01));
  // the trace check: the load's lever form sum_k x_k . f_k / (R F) is the whole disc's
  // mean trace, which the Zhou tensors give independently (conservation, not the formula
  // against itself); T*_load moves the same forces out to the rim, which deepens it by
  // the driven centres' depth, under 1.5 d / R
  double trace = 0;
  for (const auto& m : M) trace += m(0, 0) + m(1, 1);
  const auto lt = load_trace(t, r.F);
  INFO("T*_load " << lt.load << ", lever form " << lt.lever << ", Zhou mean trace " << trace / V / p);
  CHECK(lt.lever == Approx(trace / V / p).epsilon(1e-3));
  CHECK(lt.lever / lt.load < 1);
  CHECK(lt.lever / lt.load > 1 - 1.5 * bias);
  // the fit's centre trace against T*_load: seeds 1 to 8 of this disc (4,300 discs, the
  // fit over r <= 0.6 R) read it within 11.5 % (seed 3; 1.2 % at seed 1, the default),
  // the sanitizer preset's 2,300 discs within 6.0 % (2026-12-25); the halo scatters to
  // 39 % on the same runs
  const diametral_reader<Sp> rd(t, r.F, reading_options{});
  const auto cr = rd.centre();
  INFO("fit trace " << cr.fit.xx + cr.fit.yy << ", error " << cr.trace_fit.relative << "; halo trace error "
                    << cr.trace_halo.relative);
  CHECK(cr.load.load == lt.load);
  CHECK(cr.trace_fit.absolute == Approx(cr.fit.xx + cr.fit.yy - lt.load).margin(1e-12));
  CHECK(cr.trace_fit.relative == Approx(cr.trace_fit.absolute / std::abs(lt.load)).margin(1e-12));
  CHECK(std::abs(cr.trace_fit.relative) < 0.18);
  CHECK(cr.trace_arc == Approx(-2 * t.alpha() / std::sin(t.alpha())));
}

TEST_CASE("diametral_compression: sprung platens' load implies the uniform arc's centre trace to O(alpha^2)",
          "[scenes][diametral]") {
  // the springs spread a force along x over the zone, uniform per particle width, so
  // T*_load = -2 <cos theta> = -2 sin(alpha) / alpha to the zone's discreteness, 2 alpha^2
  // / 3 above the radial pressure's -2 alpha / sin(alpha) (seeds 1 to 6: within 7e-4, 0.11
  // alpha^2, of -2 sin(alpha) / alpha at alpha 0.079, 2026-12-25); stuck zones read 1 to 3 % lower
  auto o = small(4000);
  o.platens = diametral_compression_options::platen_kind::sprung;
  diametral_compression<Sp> t(o);
  const auto r = t.solve();
  const double a = t.alpha(), arc = -2 * a / std::sin(a);
  const auto lt = load_trace(t, r.F);
  INFO("alpha " << a << ", T*_load " << lt.load << ", arc " << arc << ", -2 sin(alpha) / alpha " << -2 * std::sin(a) / a);
  CHECK(std::abs(lt.load - arc) < a * a);
  CHECK(lt.load > arc);
  CHECK(lt.load == Approx(-2 * std::sin(a) / a).margin(0.25 * a * a));
  const auto M = t.zhou();
  double trace = 0;
  for (const auto& m : M) trace += m(0, 0) + m(1, 1);
  CHECK(lt.lever == Approx(trace / (o.R * r.F)).epsilon(1e-3));  // the springs' share is taken out
}

TEST_CASE("diametral_compression: a loose residual tolerance still ends with balanced reactions", "[scenes][diametral]") {
  // At a fixed residual norm the net residual force, F_left + F_right, grows with the
  // particle count: the relaxation goes on until the reactions balance within half the
  // allowed imbalance (statics: the two reactions of a body at rest are equal and opposite)
  auto o = small(4000);
  o.tolerance = 3e-2;
  diametral_compression<Sp> t(o);
  const auto r = t.solve();
  INFO("F " << r.F << " balance " << r.balance << " residual " << r.residual << " steps " << r.steps);
  CHECK(r.residual <= 3e-2);
  CHECK(r.balance <= 0.5 * o.balance_tolerance);
}

TEST_CASE("diametral_compression: the normalised field does not depend on the displacement", "[scenes][diametral]") {
  auto o = small(1500);
  diametral_compression<Sp> a(o);
  const auto ra = a.solve();
  const stress_tensor<2> sa = a.halo({0.25 * o.R, 0}).at(Sp::vector::Zero()).stress / a.stress_unit(ra.F);
  o.strain = 3e-5;
  diametral_compression<Sp> b(o);
  const auto rb = b.solve();
  const stress_tensor<2> sb = b.halo({0.25 * o.R, 0}).at(Sp::vector::Zero()).stress / b.stress_unit(rb.F);
  CHECK(rb.F / ra.F == Approx(3).epsilon(1e-3));
  CHECK((sa - sb).norm() < 2e-3 * sa.norm());
}

TEST_CASE("diametral_compression: K0 and K1 of a 2D disc with a hole", "[scenes][diametral]") {
  diametral_compression<Sp> t(small(6000, 0.4));
  const auto r = t.solve();
  const double p = t.stress_unit(r.F), a = 0.4 * t.options().R, Rh = 0.3 * a;
  const auto h = t.halo({Rh, 0});
  const auto v = h.at_points({Sp::vector(a, 0), Sp::vector(-a, 0), Sp::vector(0, a), Sp::vector(0, -a)});
  const double K0 = 0.5 * (v[0].stress(1, 1) + v[1].stress(1, 1)) / p, K1 = -0.5 * (v[2].stress(0, 0) + v[3].stress(0, 0)) / p;
  const analytic::ring<double> ring(t.options().R, t.options().h, r.F, 0.4);
  const double K0h = ring.halo(a, 0, Rh, 1e-7).stress.yy / p, K1h = -ring.halo(0, a, Rh, 1e-7).stress.xx / p;
  INFO("K0 " << K0 << " (halo theory " << K0h << "), K1 " << K1 << " (halo theory " << K1h << ")");
  CHECK(r.balance < 0.01);
  CHECK_THROWS_WITH(load_trace(t, r.F), Catch::Contains("solid tablet, not lambda = 0.4"));
  // seeds 1 to 6 of this disc (6,300 particles): K0 within 5.8 %, K1 within 7.4 % of the
  // ring averaged over the same 0.3 a halo (2026-12-22); the sanitizer preset's half-size
  // disc (3,300) scatters more (K0 19 % off at seed 1), so it keeps 25 %
  const double k_tol = test::scale() < 1 ? 0.25 : 0.1;
  CHECK(K0 == Approx(K0h).epsilon(k_tol));
  CHECK(K1 == Approx(K1h).epsilon(k_tol));
  // at every particle: the estimator is binned at the reference positions, where the
  // body is defined, so a particle carved at the hole's edge that the load moves into
  // the hole is still a valid probe there
  const auto ref = t.reference_particles();
  const auto all = h.at_particles(ref);
  const halo_estimator<Sp> explicit_ref(t.body(), {Rh, 0}, ref, t.zhou(), t.options().h);
  CHECK(all.size() == std::size_t(ref.size()));
  bool same = true, finite = true;
  for (beamdem::index_t i = 0; i < ref.size(); i += 97) {
    const auto e = explicit_ref.at(ref.x.col(i));
    same = same && e.count == all[std::size_t(i)].count && (e.stress - all[std::size_t(i)].stress).norm() <= 1e-12 * (1 + e.stress.norm());
    finite = finite && all[std::size_t(i)].stress.allFinite();
  }
  CHECK(same);
  CHECK(finite);
}

TEST_CASE("diametral_compression: a drilled hole cuts through particles, a packed one is walled", "[scenes][diametral]") {
  for (const bool carve : {true, false}) {
    auto o = small(2000, 0.3);
    o.carve_hole = carve;
    diametral_compression<Sp> t(o);
    const auto& q = t.get_scene().p;
    const double a = 0.3 * o.R;
    beamdem::index_t inside = 0, reaching = 0;
    for (beamdem::index_t i = 0; i < q.size(); ++i) {
      const double r = q.x.col(i).norm();
      inside += r < a;
      reaching += r - q.radius(i) < a - 1e-3 * t.mean_diameter();
    }
    INFO((carve ? "carved" : "packed") << ": " << q.size() << " particles, " << reaching << " reach into the hole");
    CHECK(inside == 0);
    if (carve)  // about n 2 pi a <R> of them (tests/packing/carve.cpp): 23 here
      CHECK(reaching > 0.25 * 2 * std::numbers::pi * a / t.mean_diameter());
    else
      CHECK(reaching == 0);
    CHECK(std::abs(q.size() - o.particles) < 0.08 * o.particles);  // the count asked is the holed body's
  }
}

TEST_CASE("diametral_compression: a thin ring and a run larger than the memory are refused before packing",
          "[scenes][diametral][errors]") {
  auto o = small(2000, 0.99);  // the ring is 0.01 R wide: under 2 mean diameters
  CHECK_THROWS_AS(diametral_compression<Sp>(o), invalid_input);
  CHECK_THROWS_WITH(diametral_compression<Sp>(o), Catch::Contains("lambda = 0.99") && Catch::Contains("mean diameters wide"));
  // a billion discs, or a drilled hole whose whole tablet holds 50 million: packing them
  // would take hours, so the refusal must come before any packing
  o = small(500);
  o.particles = 1000000000;
  o.memory_limit = 24e9;
  CHECK_THROWS_AS(diametral_compression<Sp>(o), invalid_input);
  CHECK_THROWS_WITH(diametral_compression<Sp>(o), Catch::Contains("1000000000 particles packed") &&
                                                      Catch::Contains("24 GB are available (memory_limit)"));
  o = small(500, 0.999);
  o.particles = 100000;  // not scaled: refused before packing, whatever the preset
  o.memory_limit = 24e9;
  CHECK_THROWS_WITH(diametral_compression<Sp>(o), Catch::Contains("then drilled to lambda = 0.999"));
  // the limit is the caller's: 1 MB is less than any packing
  o = small(500);
  o.memory_limit = 1e6;
  CHECK_THROWS_WITH(diametral_compression<Sp>(o), Catch::Contains("memory_limit"));
  o.memory_limit = -1;
  CHECK_THROWS_WITH(diametral_compression<Sp>(o), Catch::Contains("memory_limit = -1"));
  // the machine's memory is read, and a small run passes under it
  CHECK(available_memory() > 1e8);
  o = small(500);
  CHECK_NOTHROW(diametral_compression<Sp>(o));
}

TEST_CASE("diametral_compression: bad input and no equilibrium are errors", "[scenes][diametral][errors]") {
  auto o = small(500);
  o.lambda = 1.0;
  CHECK_THROWS_WITH(diametral_compression<Sp>(o), Catch::Contains("lambda = 1 must lie in [0, 1)"));
  o.lambda = -0.1;
  CHECK_THROWS_WITH(diametral_compression<Sp>(o), Catch::Contains("lambda = -0.1 must lie in [0, 1)"));
  o = small(500);
  o.max_steps = 50;
  diametral_compression<Sp> t(o);
  CHECK_THROWS_WITH(t.solve(), Catch::Contains("no equilibrium after max_steps = 50"));
  o = small(500);
  o.alpha = 1e-4;  // narrower than a particle: nobody to drive
  CHECK_THROWS_WITH(diametral_compression<Sp>(o), Catch::Contains("contact zone is empty"));
  o = small(500);
  o.alpha_min = 0;
  CHECK_THROWS_WITH(diametral_compression<Sp>(o), Catch::Contains("alpha_min = 0 rad must be > 0"));
  // the default half-angle is max(alpha_min, asin(3 d / R)): a floor above 3 d / R is taken
  o = small(500);
  o.alpha_min = 0.4;
  CHECK(diametral_compression<Sp>(o).alpha() == 0.4);
  o = small(500);
  o.platens = diametral_compression_options::platen_kind::sprung;
  o.platen_stiffness = -2;
  CHECK_THROWS_WITH(diametral_compression<Sp>(o), Catch::Contains("platen_stiffness") && Catch::Contains("-2"));
}

TEST_CASE("diametral_compression: on parallel bonds, a checked equilibrium near Hondros and the average-stress theorem",
          "[scenes][diametral][bpm]") {
  using bpm = parallel_bond<Sp>;
  // E_c and k_n / k_s near the calibration of 2D lactose (docs/laws.md); the normalised
  // field does not depend on E_c, and the closed form not on the Poisson ratio (2D)
  diametral_compression<Sp, bpm> t(small(4000), bpm(2e10, 1.0, 2.5));
  check_solved_disc(t);  // the beam's checks, on the same disc
  // the law has no surface correction: asking for it is refused, not ignored
  auto o = small(500, 0.3);
  o.surface_correction = true;
  CHECK_THROWS_WITH((diametral_compression<Sp, bpm>(o, bpm(2e10, 1.0, 2.5))),
                    Catch::Contains("surface_correction needs a law with uniaxial_energy"));
}
