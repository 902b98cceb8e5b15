// The direct quasi-static path (integrate/direct_static.hpp) against Euler-Bernoulli closed
// forms: a chain cantilever under a tip load (deflection P L^3 / (3 E I), rotation
// P L^2 / (2 E I): the beam elements are exact for the cubic), a chain twisted at its tip
// (torque G J theta / L, rotation linear along the chain), the same cantilever after a
// large rigid rotation (objectivity of the finite-difference tangent around turned
// orientations), floating clusters, the tolerance relative to the starting residual by
// default (the same in any unit of force), and the errors.
#include "beam_fixtures.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>
#include <vector>

using namespace beamdem;

using test::chain;

TEMPLATE_TEST_CASE_SIG("direct_static: chain cantilever deflects P L^3 / (3 E I) and turns P L^2 / (2 E I)",
                       "[integrate][direct]", ((int D), D), 2, 3) {
  chain<D> c;
  using Sp = typename chain<D>::Sp;
  const double P = 1e-4 * 3 * c.EI / (c.L * c.L);  // tip deflection 1e-4 L: geometrically linear
  const int dir = D == 3 ? 2 : 1;
  typename Sp::vector F = Sp::vector::Zero();
  F(dir) = P;
  c.s.template get<external_loads<Sp>>().add(chain<D>::n - 1, F);
  direct_static_options<double> o;
  o.force_scale = P;
  o.tolerance = 1e-6;  // the round-off floor of the residual is ~5e-7 P here (tests/integrate/relax.cpp)
  const auto r = direct_static(c.s, c.b(), o);
  const int tip = chain<D>::n - 1;
  const double w = c.s.p.x(dir, tip), w_theory = P * c.L * c.L * c.L / (3 * c.EI);
  // tip rotation about -y (3D: a deflection along +z turns the tip about -y) or +z (2D)
  double theta;
  if constexpr (D == 2)
    theta = c.s.p.q(0, tip);
  else
    theta = -Eigen::AngleAxisd(c.s.p.orientation_of(tip)).angle() *
            Eigen::AngleAxisd(c.s.p.orientation_of(tip)).axis().y();
  const double theta_theory = P * c.L * c.L / (2 * c.EI);
  INFO("iterations " << r.iterations << ", residual " << r.residual << ", w " << w << " vs " << w_theory
                     << ", theta " << theta << " vs " << theta_theory);
  CHECK(r.converged);
  CHECK(r.iterations <= 6);
  CHECK(r.dofs == (chain<D>::n - 1) * (D == 2 ? 3 : 6));
  CHECK(r.floating == 0);
  // geometric nonlinearity of a 1e-4 L deflection: relative terms ~1e-8; the rest is the
  // finite-difference tangent, which only sets the Newton rate, not the answer
  CHECK(std::abs(w - w_theory) / w_theory < 1e-5);
  CHECK(std::abs(theta - theta_theory) / theta_theory < 1e-5);
  // every node on the cubic w(x) = P x^2 (3 L - x) / (6 E I)
  for (int k = 1; k < chain<D>::n; ++k) {
    const double x = 2 * chain<D>::R * k, wk = P * x * x * (3 * c.L - x) / (6 * c.EI);
    CHECK(std::abs(c.s.p.x(dir, k) - wk) < 1e-5 * w_theory);
  }
}

TEMPLATE_TEST_CASE_SIG("direct_static: direct_static(scene, options) takes relax's argument order and the scene's bonds",
                       "[integrate][direct]", ((int D), D), 2, 3) {
  // the same solve through both forms, bit for bit; and relax(scene, options) on the same
  // scene reaches the same deflection (one convention for both quasi-static paths)
  chain<D> a, b, c;
  const double P = a.tip_load();
  const int dir = D == 3 ? 2 : 1;
  for (auto* x : {&a, &b, &c}) x->load_tip(P, dir);
  direct_static_options<double> o;
  o.force_scale = P;
  o.tolerance = 1e-6;
  const auto ra = direct_static(a.s, a.b(), o);
  const auto rb = direct_static(b.s, o);
  eigen_ldlt solver;
  const auto rc = direct_static(c.s, o, solver);
  CHECK(ra.iterations == rb.iterations);
  CHECK(a.s.p.x == b.s.p.x);
  CHECK(a.s.p.q == b.s.p.q);
  CHECK(a.s.p.x == c.s.p.x);
  CHECK(rc.converged);
  chain<D> d;
  d.load_tip(P, dir);
  relax_options<double> ro;
  ro.force_scale = P;
  ro.tolerance = 1e-6;
  const auto rd = relax(d.s, ro);
  CHECK(rd.converged);
  const int tip = chain<D>::n - 1;
  CHECK(std::abs(d.s.p.x(dir, tip) - a.s.p.x(dir, tip)) < 1e-4 * a.deflection(P));
}

TEST_CASE("direct_static: a chain twisted at its tip carries G J theta / L, its rotation linear", "[integrate][direct]") {
  chain<3> c;
  using Sp = chain<3>::Sp;
  const int tip = chain<3>::n - 1;
  const double theta = 1e-4;
  c.s.p.prescribe(tip);
  c.s.p.set_orientation(tip, test::turned<Sp>(theta, Eigen::Vector3d::UnitX()));
  const double G = chain<3>::E / (2 * (1 + chain<3>::nu)), GJ = G * test::section(chain<3>::r_mu * chain<3>::R).J;
  const double T = GJ * theta / c.L;
  direct_static_options<double> o;
  o.force_scale = T / chain<3>::R;  // the residual counts torques over the radius
  o.tolerance = 1e-9;
  const auto r = direct_static(c.s, c.b(), o);
  CHECK(r.converged);
  INFO("tip torque " << c.s.p.t(0, tip) << " vs " << -T);
  CHECK(std::abs(c.s.p.t(0, tip) + T) / T < 1e-6);  // the body resists the twist
  for (int k = 1; k < tip; ++k) {
    const Eigen::AngleAxisd aa(c.s.p.orientation_of(k));
    const double tk = aa.angle() * aa.axis().x();
    CHECK(std::abs(tk - theta * k / tip) < 1e-6 * theta);
    CHECK(std::abs(c.s.p.x(1, k)) + std::abs(c.s.p.x(2, k)) < 1e-12 * c.L);  // no coupling to bending
  }
}

TEMPLATE_TEST_CASE_SIG("direct_static: a cantilever turned by a large rigid rotation deflects the same (objectivity)",
                       "[integrate][direct]", ((int D), D), 2, 3) {
  chain<D> c;
  using Sp = typename chain<D>::Sp;
  // turn the bonded, stress-free chain rigidly: positions about the root, orientations too
  const auto Q = test::turned<Sp>(2.5, Eigen::Vector3d(1, -2, 3));
  const Eigen::Matrix<double, D, D> Rm = Q.toRotationMatrix();
  const auto x0 = c.s.p.x;
  for (beamdem::index_t k = 0; k < c.s.p.size(); ++k) {
    c.s.p.x.col(k) = Rm * x0.col(k);
    if constexpr (D == 2) c.s.p.q(0, k) = 2.5;
    else c.s.p.set_orientation(k, Q * c.s.p.orientation_of(k));
  }
  const double P = 1e-4 * 3 * c.EI / (c.L * c.L);
  const int dir = D == 3 ? 2 : 1;
  typename Sp::vector F = Sp::vector::Zero();
  F(dir) = P;
  c.s.template get<external_loads<Sp>>().add(chain<D>::n - 1, Rm * F);
  direct_static_options<double> o;
  o.force_scale = P;
  o.tolerance = 1e-6;  // the round-off floor of the residual is ~5e-7 P here (tests/integrate/relax.cpp)
  const auto r = direct_static(c.s, c.b(), o);
  CHECK(r.converged);
  const int tip = chain<D>::n - 1;
  const typename Sp::vector u = Rm.transpose() * (c.s.p.x.col(tip) - Rm * x0.col(tip));
  const double w_theory = P * c.L * c.L * c.L / (3 * c.EI);
  INFO("tip displacement in the turned frame " << u.transpose() << ", theory " << w_theory);
  CHECK(std::abs(u(dir) - w_theory) / w_theory < 1e-5);
  CHECK(std::abs(u(0)) < 1e-3 * w_theory);  // axial shortening is second order (~1e-4 w)
}

TEST_CASE("direct_static: floating clusters are tied, counted and relax to their rest shape", "[integrate][direct]") {
  chain<2> c(4);  // a bonded row of three and one lone particle, detached from the chain
  using Sp = chain<2>::Sp;
  const int n = chain<2>::n;
  const double rest = (c.s.p.x.col(n + 1) - c.s.p.x.col(n)).norm();
  c.s.p.x(0, n + 1) += 0.01 * rest;  // stretch the detached row's first beam by 1 %
  const auto lone = c.s.p.x.col(n + 3).eval();
  const double P = 1e-4 * 3 * c.EI / (c.L * c.L);
  c.s.get<external_loads<Sp>>().add(n - 1, Sp::vector(0, P));
  direct_static_options<double> o;
  o.force_scale = P;
  o.tolerance = 1e-6;
  const auto r = direct_static(c.s, c.b(), o);
  CHECK(r.converged);
  CHECK(r.floating == 4);
  CHECK(std::abs((c.s.p.x.col(n + 1) - c.s.p.x.col(n)).norm() - rest) < 1e-6 * 0.01 * rest);
  CHECK(std::abs((c.s.p.x.col(n + 2) - c.s.p.x.col(n + 1)).norm() - rest) < 1e-6 * 0.01 * rest);
  CHECK((c.s.p.x.col(n + 3) - lone).norm() == 0.0);
  const double w_theory = P * c.L * c.L * c.L / (3 * c.EI);
  CHECK(std::abs(c.s.p.x(1, n - 1) - w_theory) / w_theory < 1e-5);
}

// Two particles joined by one beam along x, each the only member of a sprung platen
// (driven_groups::add_sprung) of stiffness k, the platens moved by +d and -d: nothing is
// prescribed, the springs hold the body (mark_held) and enter the tangent
// (add_stiffness). Springs and beam in series: each end moves by u = k d / (k + 2 k_n),
// with k_n = E S / L, and the load is F = k (d - u) = 2 k k_n d / (k + 2 k_n). (2D: in 3D
// the two particles could turn together about the beam's axis, a mode no spring on a
// mean position holds.)
TEST_CASE("direct_static: a beam between two sprung platens carries the series load, nothing prescribed",
          "[integrate][direct]") {
  constexpr int D = 2;
  using Sp = space<D, double>;
  using law = cohesive_beam<Sp>;
  using sc = scene<Sp, bond_forces<law>, driven_groups<Sp>>;
  const double R = 1e-3, E = 2e9, r_mu = 0.5, L = 2 * R;
  const double kn = E * test::section(r_mu * R).S / L;
  const double k = GENERATE(0.3, 1.0, 5.0) * kn;
  const double d = 1e-5 * L;
  particles<Sp> p;
  p.resize(2);
  p.set(0, test::vec<Sp>(0, 0, 0), R, 1500);
  p.set(1, test::vec<Sp>(L, 0, 0), R, 1500);
  p.group[0] = 1;
  p.group[1] = 2;
  driven_groups<Sp> dg;
  dg.add_sprung(1, Sp::vector::Zero(), k);
  dg.add_sprung(2, Sp::vector::Zero(), k);
  sc s(std::move(p), bond_forces<law>(law(E, r_mu, 0.3)), std::move(dg));
  s.template get<bond_forces<law>>().connect(s.p, std::vector<bond_pair>{{0, 1}});
  s.prepare();
  auto& g = s.template get<driven_groups<Sp>>();
  g[1].displacement(0) = d;
  g[2].displacement(0) = -d;
  direct_static_options<double> o;
  o.force_scale = k * d;
  o.tolerance = 1e-9;  // the round-off floor: positions ~ L carry 1e-16 L, ~1e-11 of d
  const auto r = direct_static(s, s.template get<bond_forces<law>>().b, o);
  const double u = k * d / (k + 2 * kn), F = 2 * k * kn * d / (k + 2 * kn);
  INFO("k / k_n " << k / kn << ": u0 " << s.p.x(0, 0) << ", u1 " << s.p.x(0, 1) - L << ", theory " << u);
  CHECK(r.converged);
  CHECK(r.floating == 0);
  CHECK(r.iterations <= 3);  // the tangent is exact for the linear springs and the beam
  CHECK(s.p.x(0, 0) == Approx(u).epsilon(1e-6));
  CHECK(s.p.x(0, 1) - L == Approx(-u).epsilon(1e-6));
  CHECK(g[2].reaction(0) == Approx(F).epsilon(1e-6));
  CHECK(g[1].reaction(0) == Approx(-F).epsilon(1e-6));
  for (int c = 1; c < D; ++c) CHECK(std::abs(s.p.x(c, 0)) + std::abs(s.p.x(c, 1)) < 1e-12 * d);
  // Clapeyron: beam and springs store the platens' work F d (each platen F d / 2)
  CHECK(double(s.stored_energy()) == Approx(F * d).epsilon(1e-5));
}

// The default force_scale (0) takes the residual of the starting state as the scale
// (integrate/direct_static.hpp), so a tolerance means the same in every unit of force: the
// chain with its stiffness and its tip load multiplied by 1e-6 (micro-newtons) and by 1e6
// (kilo-newtons) has the same displacements, and Newton on an LDLT factor takes the same
// iterations to the same field, to round-off (the factor and the loads scale together).
// An absolute scale of 1 N (the former default) stops the micro-newton chain before its
// first iteration and never reaches the kilo-newton one's equilibrium.
TEMPLATE_TEST_CASE_SIG("direct_static: the default tolerance is relative to the starting residual, in any unit of force",
                       "[integrate][direct]", ((int D), D), 2, 3) {
  const int dir = D == 3 ? 2 : 1;
  struct run {
    direct_static_result r;
    Eigen::Matrix<double, D, Eigen::Dynamic> u;  // displacements / the closed-form tip deflection
    double P;
  };
  const auto solved = [&](double c, const direct_static_options<double>& o) {
    chain<D> ch(0, c);
    const auto x0 = ch.s.p.x;
    const double P = ch.tip_load();
    ch.load_tip(P, dir);
    const auto r = direct_static(ch.s, ch.b(), o);
    return run{r, (ch.s.p.x - x0) / ch.deflection(P), P};
  };
  direct_static_options<double> o;
  o.tolerance = 1e-6;  // the chain's round-off floor is ~5e-7 of its load, above the default 1e-8
  o.throw_if_not_converged = false;
  const run micro = solved(1e-6, o), kilo = solved(1e6, o);
  const double diff = (micro.u - kilo.u).norm() / kilo.u.norm();
  INFO("iterations " << micro.r.iterations << " and " << kilo.r.iterations << ", residuals " << micro.r.residual
                     << " and " << kilo.r.residual << ", difference of the normalised fields " << diff);
  CHECK(micro.r.converged);
  CHECK(kilo.r.converged);
  CHECK(micro.r.iterations >= 2);
  CHECK(micro.r.iterations == kilo.r.iterations);
  CHECK(micro.r.residual == Approx(kilo.r.residual).epsilon(1e-6));
  CHECK(diff < 1e-13);
  CHECK(micro.r.force_scale == Approx(micro.P).epsilon(1e-15));  // the starting residual: the tip load
  CHECK(kilo.r.force_scale == Approx(kilo.P).epsilon(1e-15));
  CHECK(std::abs(kilo.u(dir, chain<D>::n - 1) - 1) < 1e-5);  // P L^3 / (3 E I)
  // the former absolute scale
  o.force_scale = 1;
  const run absolute = solved(1e-6, o);
  CHECK(absolute.r.converged);
  CHECK(absolute.r.iterations == 0);
  CHECK(absolute.r.force_scale == 1);
  CHECK(absolute.u.norm() == 0.0);
  const run absolute_kilo = solved(1e6, o);
  INFO("kilo-newtons against 1 N: residual " << absolute_kilo.r.residual << " N after " << absolute_kilo.r.iterations
                                             << " iterations");
  CHECK_FALSE(absolute_kilo.r.converged);
}

TEST_CASE("direct_static: a start already in equilibrium returns converged after 0 iterations",
          "[integrate][direct]") {
  chain<3> c;  // straight and unloaded: every force is exactly zero
  const auto x0 = c.s.p.x;
  const auto r = direct_static(c.s, c.b());
  CHECK(r.converged);
  CHECK(r.iterations == 0);
  CHECK(r.residual == 0.0);
  CHECK(r.force_scale == 0.0);
  CHECK(r.dofs == (chain<3>::n - 1) * 6);  // the tangent was still assembled and factorised
  CHECK(c.s.p.x == x0);
}

TEST_CASE("direct_static: bad input and unreachable equilibria are errors", "[integrate][direct][errors]") {
  chain<2> c;
  using Sp = chain<2>::Sp;
  direct_static_options<double> o;
  SECTION("nothing prescribed") {
    c.s.p.release(0);
    CHECK_THROWS_WITH(direct_static(c.s, c.b(), o), Catch::Contains("no particle is prescribed"));
  }
  SECTION("bad options") {
    o.force_scale = -1;
    CHECK_THROWS_AS(direct_static(c.s, c.b(), o), invalid_input);
    CHECK_THROWS_WITH(direct_static(c.s, c.b(), o),
                      Catch::Contains("direct_static: force_scale (N) = -1 must be finite and >= 0"));
    o.force_scale = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_WITH(direct_static(c.s, c.b(), o),
                      Catch::Contains("direct_static: force_scale (N) = nan must be finite and >= 0"));
    o.force_scale = 0;
    o.tolerance = -1;
    CHECK_THROWS_WITH(direct_static(c.s, c.b(), o), Catch::Contains("tolerance"));
    o.tolerance = 1e-8;
    o.max_iterations = 0;
    CHECK_THROWS_WITH(direct_static(c.s, c.b(), o), Catch::Contains("max_iterations = 0"));
  }
  SECTION("far from linear: the start tangent does not reach equilibrium in the budget") {
    const double P = 0.5 * 3 * c.EI / (c.L * c.L);  // linear theory: tip deflection L / 2
    c.s.get<external_loads<Sp>>().add(chain<2>::n - 1, Sp::vector(0, P));
    o.force_scale = P;
    o.max_iterations = 3;
    CHECK_THROWS_WITH(direct_static(c.s, c.b(), o), Catch::Contains("after 3 Newton iterations"));
  }
}

TEMPLATE_TEST_CASE_SIG("direct_static: the progress hook sees each phase once, in order, and changes nothing",
                       "[integrate][direct][progress]", ((int D), D), 2, 3) {
  chain<D> quiet, watched;
  const double P = quiet.tip_load();
  quiet.load_tip(P, 1);
  watched.load_tip(P, 1);
  direct_static_options<double> o;
  o.force_scale = P;
  o.tolerance = 1e-6;
  eigen_ldlt a, b;
  const auto r0 = direct_static(quiet.s, quiet.b(), o, a);
  std::vector<static_progress> calls;
  o.progress = [&](const static_progress& e) { calls.push_back(e); };
  const auto r1 = direct_static(watched.s, watched.b(), o, b);
  // nothing changes with the hook: the same state bit for bit
  CHECK((quiet.s.p.x.array() == watched.s.p.x.array()).all());
  CHECK((quiet.s.p.q.array() == watched.s.p.q.array()).all());
  CHECK(r0.iterations == r1.iterations);
  CHECK(r0.residual == r1.residual);
  CHECK(r0.factor_nonzeros == r1.factor_nonzeros);
  // begin and end of each phase once, in the order they run; nothing between another's
  const std::vector<static_phase> order{static_phase::assembly, static_phase::analysis, static_phase::factorisation,
                                        static_phase::solve};
  std::vector<static_phase> begun, ended;
  for (std::size_t k = 0; k < calls.size(); ++k) {
    const auto& e = calls[k];
    INFO("call " << k << ": " << name_of(e.phase) << (e.done ? " end" : "") << ", fraction " << e.fraction);
    if (k > 0 && calls[k - 1].phase == e.phase) {
      CHECK(e.seconds >= calls[k - 1].seconds);
      CHECK(e.fraction >= calls[k - 1].fraction);
      CHECK(!calls[k - 1].done);
    } else {
      CHECK(!e.done);  // a phase starts with its begin
      CHECK(e.fraction == 0);
      begun.push_back(e.phase);
    }
    if (e.done) {
      CHECK(e.fraction == 1);
      ended.push_back(e.phase);
    }
    if (e.phase == static_phase::solve) CHECK(e.target == o.tolerance);
  }
  CHECK(begun == order);
  CHECK(ended == order);
  // the factorisation's estimate: eigen_ldlt analyses first, so it has one
  const auto f = std::find_if(calls.begin(), calls.end(), [](const static_progress& e) {
    return e.phase == static_phase::factorisation && !e.done;
  });
  REQUIRE(f != calls.end());
  CHECK(f->eta >= 0);
  // the solve reports each Newton iteration, with its residual
  const auto solves = std::count_if(calls.begin(), calls.end(), [](const static_progress& e) {
    return e.phase == static_phase::solve && !e.done && e.fraction > 0;
  });
  CHECK(solves >= r1.iterations);
  CHECK(calls[calls.size() - 2].residual == r1.residual);
  // on a held factor only the solve runs
  calls.clear();
  o.reuse_factor = true;
  watched.load_tip(P, 1);  // twice the load
  direct_static(watched.s, watched.b(), o, b);
  REQUIRE(!calls.empty());
  for (const auto& e : calls) CHECK(e.phase == static_phase::solve);
}
