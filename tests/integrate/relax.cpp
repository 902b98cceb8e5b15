// Quasi-static relaxation (FIRE): a straight chain cantilever under a tip load deflects
// P L^3 / (3 E I), the Euler-Bernoulli result (the beam elements are exact for a cubic
// deflection, so the chain reproduces it up to the relaxation tolerance and the small
// geometric nonlinearity of the load). The tolerance is relative to the starting residual
// by default, the same in any unit of force; the errors.
#include "beam_fixtures.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace beamdem;

// Double precision only: in float, positions 4 cm from the root carry 4e-9 m of round-off,
// i.e. axial force noise k_n * 4e-9 m of the order of the tip load of a slender chain, so
// the equilibrium residual cannot be resolved (float is for dynamics, docs/performance.md).
TEMPLATE_TEST_CASE_SIG("relax: chain cantilever deflects P L^3 / (3 E I)", "[integrate][relax]", ((int D), D), 2, 3) {
  test::chain<D> c;
  const double P = c.tip_load();
  const int dir = D == 3 ? 2 : 1;
  c.load_tip(P, dir);
  relax_options<double> o;
  o.force_scale = P;
  o.tolerance = 1e-6;  // the round-off floor of the residual is ~4e-7 P here
  o.max_steps = 2000000;
  const auto r = relax(c.s, o);
  const double w = c.s.p.x(dir, c.n - 1), w_theory = c.deflection(P);
  INFO("steps " << r.steps << ", residual " << r.residual << ", deflection " << w << " vs " << w_theory);
  CHECK(r.converged);
  CHECK(std::abs(w - w_theory) / w_theory < 0.01);
}

TEST_CASE("relax: a scene that cannot reach equilibrium is an error", "[integrate][relax][errors]") {
  using Sp = space<2, double>;
  using law = cohesive_beam<Sp>;
  scene<Sp, bond_forces<law>, external_loads<Sp>> s{particles<Sp>{}, bond_forces<law>(law(2e9, 0.5)), {}};
  s.p.add(Sp::vector(0, 0), 1e-3, 1500);
  s.p.add(Sp::vector(2e-3, 0), 1e-3, 1500);
  s.get<bond_forces<law>>().connect(s.p, {{0, 1}});
  s.get<external_loads<Sp>>().add(1, Sp::vector(1.0, 0));  // pulls the free pair away: no equilibrium
  relax_options<double> o;
  o.max_steps = 2000;
  CHECK_THROWS_WITH(relax(s, o), Catch::Contains("no equilibrium after max_steps = 2000"));
}

TEST_CASE("relax: below the round-off floor the relaxation stops as stalled, long before max_steps",
          "[integrate][relax][errors]") {
  // the chain above: its residual floor is ~4e-7 P; ask for 1e-10 P
  test::chain<2> c;
  const double P = c.tip_load();
  c.load_tip(P, 1);
  auto& s = c.s;
  relax_options<double> o;
  o.force_scale = P;
  o.tolerance = 1e-10;
  o.max_steps = 5000000;
  o.throw_if_not_converged = false;
  const auto r = relax(s, o);
  INFO("steps " << r.steps << ", best residual " << r.best);
  CHECK(r.stalled);
  CHECK_FALSE(r.converged);
  CHECK(r.steps < 500000);          // a tenth of the budget
  CHECK(r.best > o.tolerance);      // it did stop above the tolerance
  CHECK(r.best < 1e-5);             // ... after reaching the floor, not before
  o.throw_if_not_converged = true;
  CHECK_THROWS_WITH(relax(s, o), Catch::Contains("stalled") && Catch::Contains("stall_steps = 20000"));
  o.stall_steps = -1;
  CHECK_THROWS_WITH(relax(s, o), Catch::Contains("stall_steps = -1 must be >= 0"));
}

// The default force_scale (0) takes the residual of the starting state as the scale, so a
// tolerance means the same in every unit of force. The chain with its stiffness and its tip
// load both multiplied by c (test::chain's stiffness factor) has the same displacements.
// FIRE's arithmetic is then the same up to the rounding of the products by c: by powers of
// two near 1e-6 and 1e6 there is none, and the runs agree bit for bit; by 1e-6 and 1e6
// themselves the ulps of difference grow over the thousands of steps (FIRE's restarts
// amplify them), so the runs agree to the tolerance, in about as many steps. An absolute
// scale of 1 N (the former default) stops the micro-newton chain before its first step
// (its residual, 2e-11 N, is below 1e-6 N) and never reaches the kilo-newton one's.
TEMPLATE_TEST_CASE_SIG("relax: the default tolerance is relative to the starting residual, in any unit of force",
                       "[integrate][relax]", ((int D), D), 2, 3) {
  const int dir = D == 3 ? 2 : 1;
  struct run {
    relax_result<double> r;
    Eigen::Matrix<double, D, Eigen::Dynamic> u;  // displacements / the closed-form tip deflection
    double P;
  };
  const auto relaxed = [&](double c, const relax_options<double>& o) {
    test::chain<D> ch(0, c);
    const auto x0 = ch.s.p.x;
    const double P = ch.tip_load();
    ch.load_tip(P, dir);
    const auto r = relax(ch.s, o);
    return run{r, (ch.s.p.x - x0) / ch.deflection(P), P};
  };
  const auto difference = [](const run& a, const run& b) { return (a.u - b.u).norm() / b.u.norm(); };
  relax_options<double> o;
  o.tolerance = 1e-6;  // the chain's round-off floor is ~4e-7 of its load, above the default 1e-8
  o.max_steps = 2000000;
  o.throw_if_not_converged = false;
  const run micro = relaxed(std::ldexp(1.0, -20), o), kilo = relaxed(std::ldexp(1.0, 20), o);
  INFO("powers of two: steps " << micro.r.steps << " and " << kilo.r.steps << ", residuals " << micro.r.residual
                               << " and " << kilo.r.residual << ", difference " << difference(micro, kilo));
  CHECK(micro.r.converged);
  CHECK(kilo.r.converged);
  CHECK(micro.r.steps > 1000);
  CHECK(micro.r.steps == kilo.r.steps);
  CHECK(micro.r.residual == kilo.r.residual);
  CHECK(difference(micro, kilo) < 1e-12);
  // the scale used is the starting residual: the tip load (the straight chain carries no other)
  CHECK(micro.r.force_scale == Approx(micro.P).epsilon(1e-15));
  CHECK(kilo.r.force_scale == Approx(kilo.P).epsilon(1e-15));
  CHECK(std::abs(kilo.u(dir, test::chain<D>::n - 1) - 1) < 0.01);  // P L^3 / (3 E I)
  const run micro10 = relaxed(1e-6, o), kilo10 = relaxed(1e6, o);
  INFO("1e-6 and 1e6: steps " << micro10.r.steps << " and " << kilo10.r.steps << ", difference "
                              << difference(micro10, kilo10));
  CHECK(micro10.r.converged);
  CHECK(kilo10.r.converged);
  CHECK(std::abs(micro10.r.steps - kilo10.r.steps) < micro10.r.steps / 20);
  CHECK(difference(micro10, kilo10) < 10 * o.tolerance);
  CHECK(difference(micro10, kilo) < 10 * o.tolerance);
  // the former absolute scale: nothing moves in micro-newtons, no equilibrium in kilo-newtons
  o.force_scale = 1;
  const run absolute = relaxed(1e-6, o);
  CHECK(absolute.r.converged);
  CHECK(absolute.r.steps == 0);
  CHECK(absolute.r.force_scale == 1);
  CHECK(absolute.u.norm() == 0.0);
  const run absolute_kilo = relaxed(1e6, o);
  INFO("kilo-newtons against 1 N: best residual " << absolute_kilo.r.best << " N after " << absolute_kilo.r.steps
                                                  << " steps");
  CHECK_FALSE(absolute_kilo.r.converged);
}

TEST_CASE("relax: a start already in equilibrium returns at once; a negative or NaN force_scale is refused",
          "[integrate][relax][errors]") {
  test::chain<3> c;  // straight and unloaded: every force is exactly zero
  const auto x0 = c.s.p.x;
  const auto r = relax(c.s);
  CHECK(r.converged);
  CHECK(r.steps == 0);
  CHECK(r.residual == 0.0);
  CHECK(r.force_scale == 0.0);
  CHECK(c.s.p.x == x0);
  relax_options<double> o;
  o.force_scale = -1;
  CHECK_THROWS_AS(relax(c.s, o), invalid_input);
  CHECK_THROWS_WITH(relax(c.s, o), Catch::Contains("relax: force_scale (N) = -1 must be finite and >= 0"));
  o.force_scale = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(relax(c.s, o), Catch::Contains("relax: force_scale (N) = nan must be finite and >= 0"));
}
