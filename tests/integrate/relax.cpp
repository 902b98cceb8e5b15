// Quasi-static relaxation (FIRE): a straight chain cantilever under a tip load deflects
// P L^3 / (3 E I), the Euler-Bernoulli result (the beam elements are exact for a cubic
// deflection, so the chain reproduces it up to the relaxation tolerance and the small
// geometric nonlinearity of the load).
#include "beam_fixtures.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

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
