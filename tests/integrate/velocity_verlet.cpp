// Velocity Verlet on bonded clusters: energy conservation at half the critical step,
// detected instability above it, time-step errors, and Rayleigh damping against the
// logarithmic decrement of a damped oscillator.
#include "beam_fixtures.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#if defined(BEAMDEM_FPE_TRAPS) && defined(__GLIBC__)
#include <fenv.h>
#endif

using namespace beamdem;

namespace {

template <class Sp, class... Extra>
using beam_scene = scene<Sp, bond_forces<cohesive_beam<Sp>>, Extra...>;

/// A bonded cluster (jittered lattice, face and in-plane diagonal neighbours) released
/// with a smooth velocity field: a long-wave shear and a twist, as a tablet ringing after
/// impact. Energy sits in the resolved (low) modes, as in the physical runs.
template <class Sp>
beam_scene<Sp> ringing_cluster(int n, unsigned seed, double cut_over_h = 1.5) {
  using S = typename Sp::scalar;
  const double h = 2e-3;
  test::lattice_cluster<Sp> c(n, n, n, h, 1500, seed, 0.1, cut_over_h);
  beam_scene<Sp> s{c.p, bond_forces<cohesive_beam<Sp>>(cohesive_beam<Sp>(S(2e9), S(0.5)))};
  s.template get<bond_forces<cohesive_beam<Sp>>>().connect(s.p, c.pairs);
  const double Lx = n * h;
  for (beamdem::index_t i = 0; i < s.p.size(); ++i) {
    const double x = s.p.x(0, i) / Lx, y = s.p.x(1, i) / Lx;
    s.p.v(1, i) = S(0.05 * std::sin(std::numbers::pi * x));
    s.p.v(0, i) = S(0.03 * std::cos(std::numbers::pi * y));
    if constexpr (Sp::dim == 3) s.p.v(2, i) = S(0.02 * std::sin(2 * std::numbers::pi * x * y));
  }
  return s;
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("velocity_verlet: undamped cluster at half the critical step conserves energy", "[integrate]",
                       ((int D), D), 2, 3) {
  using Sp = space<D, double>;
  // 3D: face neighbours only (cut 1.2 h, 3 bonds per particle) keeps the 100,000 steps
  // of 2,197 particles near a minute; beams carry bending, so the lattice is stable
  auto s = ringing_cluster<Sp>(D == 2 ? 45 : 13, 17, D == 2 ? 1.5 : 1.2);
  REQUIRE(s.p.size() >= 2000);
  velocity_verlet vv(s, 0.5 * s.critical_dt());
  const double E0 = s.total_energy();
  REQUIRE(E0 > 0);
  const std::int64_t steps = std::max<std::int64_t>(2000, std::int64_t(100000 * test::scale()));
  double worst = 0, first_half = 0, second_half = 0;
  const int blocks = 100;
  for (int b = 0; b < blocks; ++b) {
    vv.run(steps / blocks);
    const double err = std::abs(s.total_energy() - E0) / E0;
    worst = std::max(worst, err);
    (b < blocks / 2 ? first_half : second_half) = std::max(b < blocks / 2 ? first_half : second_half, err);
  }
  INFO("particles " << s.p.size() << ", steps " << steps << ", worst relative energy error " << worst
                    << ", first half " << first_half << ", second half " << second_half);
  CHECK(worst < 1e-3);
  // bounded, no secular drift: the second half of the run is no worse than twice the first
  CHECK(second_half < 2 * first_half + 1e-6);
}

TEMPLATE_TEST_CASE_SIG("velocity_verlet: an undamped bonded pair and a small cluster keep their energy, either law",
                       "[integrate]", BEAMDEM_DIMS_AND_LAWS) {
  using Sp = space<D, double>;
  using law = typename Lw::template law<Sp>;
  using vector = typename Sp::vector;
  // the pair: released stretched, sheared and spinning, so that every spring works
  scene<Sp, bond_forces<law>> pair{particles<Sp>{}, bond_forces<law>(Lw::template make<Sp>())};
  pair.p.add(test::vec<Sp>(0, 0, 0), 1e-3, 1500);
  pair.p.add(test::vec<Sp>(2e-3, 0, 0), 0.8e-3, 1500);
  pair.template get<bond_forces<law>>().connect(pair.p, {{0, 1}});
  pair.p.x(0, 1) += 2e-6;
  pair.p.v.col(1) = vector(test::vec<Sp>(0.01, 0.02, -0.015));
  pair.p.w(0, 0) = 5;
  if constexpr (D == 3) pair.p.w.col(1) = Eigen::Vector3d(8, -3, 2);
  // the cluster: a jittered lattice ringing in its low modes
  test::lattice_cluster<Sp> c(D == 2 ? 12 : 6, D == 2 ? 12 : 6, 6, 2e-3, 1500, 5, 0.1);
  scene<Sp, bond_forces<law>> cluster{c.p, bond_forces<law>(Lw::template make<Sp>())};
  cluster.template get<bond_forces<law>>().connect(cluster.p, c.pairs);
  for (beamdem::index_t i = 0; i < cluster.p.size(); ++i) {
    cluster.p.v(1, i) = 0.05 * std::sin(std::numbers::pi * cluster.p.x(0, i) / 0.024);
    cluster.p.w(0, i) = 10 * std::cos(std::numbers::pi * cluster.p.x(1, i) / 0.024);
  }
  // The pair's energy sits in its stiffest modes, where Verlet's energy error is of order
  // (omega dt)^2 / 8: at 0.02 of the critical step, ~2e-4. The cluster's sits in its low
  // modes, so half the critical step keeps it within 1e-3.
  for (auto* s : {&pair, &cluster}) {
    s->prepare();
    velocity_verlet vv(*s, (s == &pair ? 0.02 : 0.5) * s->critical_dt());
    const double E0 = s->total_energy();
    REQUIRE(E0 > 0);
    double worst = 0, first_half = 0, second_half = 0;
    const int blocks = 50;
    const std::int64_t steps = std::max<std::int64_t>(1000, std::int64_t(20000 * test::scale()));
    for (int b = 0; b < blocks; ++b) {
      vv.run(steps / blocks);
      const double err = std::abs(s->total_energy() - E0) / E0;
      worst = std::max(worst, err);
      (b < blocks / 2 ? first_half : second_half) = std::max(b < blocks / 2 ? first_half : second_half, err);
    }
    INFO("particles " << s->p.size() << ", worst relative energy error " << worst << ", halves " << first_half << ", "
                      << second_half);
    CHECK(worst < 1e-3);
    CHECK(second_half < 2 * first_half + 1e-6);
  }
}

TEMPLATE_TEST_CASE_SIG("velocity_verlet: 1.5x the critical step is detected as unstable", "[integrate][errors]",
                       BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
#if defined(BEAMDEM_FPE_TRAPS) && defined(__GLIBC__)
  // this run diverges on purpose: the integrator, not the trap, must report it
  const int traps = fedisableexcept(FE_ALL_EXCEPT);
#endif
  auto s = ringing_cluster<Sp>(D == 2 ? 20 : 8, 5);
  const S dt = S(1.5) * s.critical_dt();
  velocity_verlet vv(s, dt, dt_check::allow_above_critical, growth_check::watch, float_dynamics::accept_heating);
  CHECK_THROWS_WITH(vv.run(100000), Catch::Contains("unstable integration") && Catch::Contains("dt / dt_crit = 1.5"));
#if defined(BEAMDEM_FPE_TRAPS) && defined(__GLIBC__)
  feclearexcept(FE_ALL_EXCEPT);
  feenableexcept(traps);
#endif
}

TEMPLATE_TEST_CASE_SIG("velocity_verlet: the time step is checked", "[integrate][errors]", BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
  auto s = ringing_cluster<Sp>(4, 1);
  const S dtc = s.critical_dt();
  REQUIRE(std::isfinite(dtc));
  CHECK_THROWS_WITH(velocity_verlet(s, S(0)), Catch::Contains("time step dt (s) = 0") && Catch::Contains("> 0"));
  CHECK_THROWS_WITH(velocity_verlet(s, S(-1e-9)), Catch::Contains("dt (s) = -1e-09"));
  CHECK_THROWS_WITH(velocity_verlet(s, S(1.01) * dtc), Catch::Contains("exceeds the critical step estimate") &&
                                                            Catch::Contains("allow_above_critical"));
  CHECK_NOTHROW(velocity_verlet(s, S(0.99) * dtc));
  CHECK_NOTHROW(velocity_verlet(s, S(1.2) * dtc, dt_check::allow_above_critical));
}

TEMPLATE_TEST_CASE_SIG("velocity_verlet: a rigidly spinning cluster keeps its shape and energy", "[integrate]",
                       BEAMDEM_ALL_SPACES) {
  // large rigid rotation: many full turns; the co-rotational beam must not load up
  using Sp = space<D, S>;
  using V = typename Sp::vector;
  test::lattice_cluster<Sp> c(4, 4, 3, 2e-3, 1500, 2, 0.1);
  beam_scene<Sp> s{c.p, bond_forces<cohesive_beam<Sp>>(cohesive_beam<Sp>(S(2e9), S(0.5)))};
  s.template get<bond_forces<cohesive_beam<Sp>>>().connect(s.p, c.pairs);
  V centre = V::Zero();
  for (beamdem::index_t i = 0; i < s.p.size(); ++i) centre += s.p.x.col(i) / S(s.p.size());
  typename Sp::angular w;
  if constexpr (D == 2) w(0) = S(200);
  else w = typename Sp::angular(S(60), S(-120), S(150));
  for (beamdem::index_t i = 0; i < s.p.size(); ++i) {
    s.p.w.col(i) = w;
    s.p.v.col(i) = cross(w, V(s.p.x.col(i) - centre));
  }
  // a rigid motion does not heat (nothing deforms), so the float step limit is waived
  velocity_verlet vv(s, S(0.3) * s.critical_dt(), dt_check::enforce, growth_check::watch, float_dynamics::accept_heating);
  const double E0 = s.total_energy();
  const double period = 2 * std::numbers::pi / double(w.norm());
  const double turns = D == 2 ? 3 : 1;
  const std::int64_t steps = std::int64_t(turns * std::max(0.2, test::scale()) * period / double(vv.dt()));
  vv.run(steps);
  // full turns: kinetic energy of the rigid rotation is kept and almost none goes
  // into the bonds (the centrifugal stretch is (w R)^2 rho / E ~ 1e-8)
  CHECK(std::abs(s.total_energy() - E0) / E0 < (sizeof(S) == 4 ? 1e-2 : 1e-5));
  CHECK(s.stored_energy() / E0 < (sizeof(S) == 4 ? 1e-2 : 1e-5));
  CHECK(s.p.x.allFinite());
}

namespace {
/// One beam between two 1 mm spheres 2 mm apart, end 0 clamped, in a damped scene.
using damped_beam = beam_scene<space<3, double>, rayleigh_damping<space<3, double>>>;
/// Builds it, undamped; omega receives the axial angular frequency (rad/s).
damped_beam make_damped_beam(double& omega) {
  using Sp = space<3, double>;
  using law = cohesive_beam<Sp>;
  damped_beam s{particles<Sp>{}, bond_forces<law>(law(2e9, 0.5)), rayleigh_damping<Sp>{}};
  s.p.add(Sp::vector(0, 0, 0), 1e-3, 1500);
  s.p.add(Sp::vector(2e-3, 0, 0), 1e-3, 1500);
  s.p.prescribe(0);
  auto& bf = s.get<bond_forces<law>>();
  bf.connect(s.p, {{0, 1}});
  omega = std::sqrt(bf.b.state[0].k_n / s.p.mass(1));
  return s;
}
}  // namespace

TEST_CASE("rayleigh_damping: logarithmic decrement of a damped beam", "[integrate][damping]") {
  using Sp = space<3, double>;
  for (int mode = 0; mode < 3; ++mode) {  // mass-proportional, stiffness-proportional, both
    for (double zeta : {0.02, 0.1}) {
      double omega = 0;
      damped_beam s = make_damped_beam(omega);
      auto& rd = s.get<rayleigh_damping<Sp>>();
      rd = mode == 0   ? rayleigh_damping<Sp>::mass_proportional(zeta, omega)
           : mode == 1 ? rayleigh_damping<Sp>::stiffness_proportional(zeta, omega)
                       : rayleigh_damping<Sp>::from_ratio(zeta, 0.5 * omega, 2 * omega);
      const double z = rd.ratio(omega);
      s.p.x(0, 1) += 1e-6;
      const double dt = 2 * std::numbers::pi / omega / 400;
      velocity_verlet vv(s, dt);
      std::vector<double> peaks;
      double prev2 = s.p.x(0, 1) - 2e-3, prev1 = prev2;
      for (int k = 0; k < 400 * 6 && peaks.size() < 4; ++k) {
        vv.step();
        const double u = s.p.x(0, 1) - 2e-3;
        if (k > 1 && prev1 > prev2 && prev1 >= u) {
          // parabola through the three samples around the maximum
          const double a = 0.5 * (prev2 - 2 * prev1 + u), b = 0.5 * (u - prev2);
          peaks.push_back(prev1 - b * b / (4 * a));
        }
        prev2 = prev1;
        prev1 = u;
      }
      REQUIRE(peaks.size() >= 3);
      const double delta = std::log(peaks[0] / peaks[1]);
      const double zeta_measured = delta / std::sqrt(4 * std::numbers::pi * std::numbers::pi + delta * delta);
      INFO("mode " << mode << ", requested zeta " << z << ", measured " << zeta_measured);
      CHECK(std::abs(zeta_measured - z) / z < 0.05);
    }
  }
}

TEST_CASE("rayleigh_damping: the tracked dissipation closes the energy balance", "[integrate][damping]") {
  // a free axial oscillation decays: E(0) = K + U + dissipated at every step, to O(dt^2)
  using Sp = space<3, double>;
  using V = Sp::vector;
  double omega = 0;
  damped_beam s = make_damped_beam(omega);
  auto& rd = s.get<rayleigh_damping<Sp>>();
  rd = rayleigh_damping<Sp>::mass_proportional(0.05, omega);
  rd.track_dissipation = true;
  s.p.x(0, 1) += 1e-6;
  s.p.v(1, 1) = 1e-6 * omega;  // a transverse velocity too: the rotation is damped as well
  velocity_verlet vv(s, 2 * std::numbers::pi / omega / 400);
  const double E0 = s.total_energy();
  double worst = 0;
  for (int k = 0; k < 4000; ++k) {
    vv.step();
    worst = std::max(worst, std::abs(s.total_energy() + rd.dissipated - E0) / E0);
  }
  INFO("dissipated " << rd.dissipated / E0 << " of E0, worst balance error " << worst);
  CHECK(rd.dissipated / E0 > 0.9);  // ten periods at zeta 0.05 remove almost all of it
  CHECK(worst < 1e-3);
  // a prescribed particle gets no damping force (its motion is imposed)
  s.p.v.col(0) = V(1, 0, 0);
  s.compute_forces();
  const V f0 = s.p.f.col(0);
  rd.alpha = 0;
  s.compute_forces();
  CHECK((s.p.f.col(0) - f0).norm() == 0);
}

TEST_CASE("rayleigh_damping: bad ratios are errors", "[damping][errors]") {
  using R = rayleigh_damping<space<2, double>>;
  CHECK_THROWS_WITH(R::from_ratio(-0.1, 1, 2), Catch::Contains("zeta = -0.1") && Catch::Contains("[0, 1)"));
  CHECK_THROWS_WITH(R::mass_proportional(1.5, 1), Catch::Contains("zeta = 1.5"));
  CHECK_THROWS_WITH(R::stiffness_proportional(0.1, 0), Catch::Contains("omega (rad/s) = 0"));
  CHECK_THROWS_WITH(R(-1.0, 0.0), Catch::Contains("alpha = -1"));
}

// ---------------------------------------------------------------- energy-growth monitor

TEMPLATE_TEST_CASE_SIG("velocity_verlet: an unstable step is stopped within 20 steps of the instability's start",
                       "[integrate][errors][growth]", BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
#if defined(BEAMDEM_FPE_TRAPS) && defined(__GLIBC__)
  const int traps = fedisableexcept(FE_ALL_EXCEPT);  // the run diverges on purpose
#endif
  for (double ratio : {1.35, 2.0}) {
    auto s = ringing_cluster<Sp>(D == 2 ? 12 : 6, 5);
    velocity_verlet vv(s, S(ratio) * s.critical_dt(), dt_check::allow_above_critical, growth_check::watch);
    const double E0 = double(s.total_energy());
    // start of the instability: the first step whose total energy is 10 % off E0 (an
    // undriven, undamped cluster conserves E to 1e-3 at a stable step, the test above)
    std::int64_t start = -1;
    std::string what;
    try {
      for (int k = 0; k < 200000; ++k) {
        vv.step();
        const double E = double(s.total_energy());
        if (start < 0 && !(std::abs(E - E0) <= 0.1 * E0)) start = s.steps;
      }
    } catch (const error& e) {
      what = e.what();
    }
    INFO("dt / dt_crit " << ratio << ": instability starts at step " << start << ", run stopped at step " << s.steps
                         << ": " << what);
    REQUIRE(start >= 0);
    CHECK(s.steps - start <= 20);
    CHECK_THAT(what, Catch::Contains("kinetic energy grew") && Catch::Contains("at step " + std::to_string(s.steps)) &&
                         Catch::Contains("dt_crit = ") && Catch::Contains("dt / dt_crit = "));
  }
#if defined(BEAMDEM_FPE_TRAPS) && defined(__GLIBC__)
  feclearexcept(FE_ALL_EXCEPT);
  feenableexcept(traps);
#endif
}

TEMPLATE_TEST_CASE_SIG("velocity_verlet: the energy-growth monitor never stops a stable run, driven or damped",
                       "[integrate][growth]", BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
  using V = typename Sp::vector;
  const std::int64_t steps = std::max<std::int64_t>(1000, std::int64_t((D == 2 ? 20000 : 8000) * test::scale()));
  // undamped ringing at 0.95 dt_crit
  {
    auto s = ringing_cluster<Sp>(D == 2 ? 12 : 6, 3);
    velocity_verlet vv(s, S(0.95) * s.critical_dt(), dt_check::enforce, growth_check::watch);
    CHECK_NOTHROW(vv.run(steps));
  }
  // a cluster at rest struck by a platen: one face driven at 1 m/s from the first step
  // (kinetic energy from 0 to a wave in a few steps), with Rayleigh damping
  {
    using scene_t = beam_scene<Sp, driven_groups<Sp>, rayleigh_damping<Sp>>;
    const double h = 2e-3;
    const int n = D == 2 ? 12 : 6;
    test::lattice_cluster<Sp> c(n, n, n, h, 1500, 9, 0.1, 1.5);
    for (beamdem::index_t i = 0; i < c.p.size(); ++i)
      if (c.p.x(0, i) < S(0.5 * h)) c.p.group[std::size_t(i)] = 1;
    driven_groups<Sp> dg;
    V v = V::Zero();
    v(0) = S(1);
    dg.add(1, v);
    const double omega = 2 * std::numbers::pi * 1150 / (2 * n * h);  // lowest mode, roughly
    scene_t s{c.p, bond_forces<cohesive_beam<Sp>>(cohesive_beam<Sp>(S(2e9), S(0.5))), dg,
              rayleigh_damping<Sp>::from_ratio(S(0.05), S(omega), S(20 * omega))};
    s.template get<bond_forces<cohesive_beam<Sp>>>().connect(s.p, c.pairs);
    velocity_verlet vv(s, S(0.95) * s.critical_dt(), dt_check::enforce, growth_check::watch);
    CHECK_NOTHROW(vv.run(steps));
    CHECK(s.kinetic_energy() > 0);
  }
}

TEST_CASE("velocity_verlet: growth_check::off leaves only the finiteness check", "[integrate][errors][growth]") {
  using Sp = space<2, double>;
#if defined(BEAMDEM_FPE_TRAPS) && defined(__GLIBC__)
  const int traps = fedisableexcept(FE_ALL_EXCEPT);
#endif
  auto s = ringing_cluster<Sp>(12, 5);
  velocity_verlet vv(s, 2.0 * s.critical_dt(), dt_check::allow_above_critical, growth_check::off);
  CHECK_THROWS_WITH(vv.run(100000), Catch::Contains("non-finite state"));
  CHECK(s.steps > 40);  // the monitor would have stopped it within 20 (test above)
#if defined(BEAMDEM_FPE_TRAPS) && defined(__GLIBC__)
  feclearexcept(FE_ALL_EXCEPT);
  feenableexcept(traps);
#endif
}

TEST_CASE("velocity_verlet: a NaN set by the caller below the critical step is named as an input, not a step",
          "[integrate][errors]") {
  using Sp = space<2, double>;
#if defined(BEAMDEM_FPE_TRAPS) && defined(__GLIBC__)
  const int traps = fedisableexcept(FE_ALL_EXCEPT);
#endif
  auto s = ringing_cluster<Sp>(6, 3);
  velocity_verlet vv(s, 0.5 * s.critical_dt());
  vv.run(10);
  s.p.v(0, 7) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(vv.run(10), Catch::Contains("particle 7 has a non-finite") && Catch::Contains("non-finite input") &&
                                    !Catch::Contains("reduce dt"));
#if defined(BEAMDEM_FPE_TRAPS) && defined(__GLIBC__)
  feclearexcept(FE_ALL_EXCEPT);
  feenableexcept(traps);
#endif
}

// ---------------------------------------------------------------- float dynamics

TEMPLATE_TEST_CASE_SIG("velocity_verlet: float dynamics at 0.5 dt_crit keep their energy within 5 % over the allowed steps",
                       "[integrate][float]", ((int D), D), 2, 3) {
  // a ringing cluster whose coordinates reach 2 cm while its vibrations are 1e-8 m: float
  // positions alone (ulp 1.9e-9 m) lost the increments, and E / E0 grew to 5.6 in 1e5
  // steps; with the compensated drift and chords (particles::x_lo) only the orientations'
  // rounding is left, which float_undamped_max_steps bounds
  using Sp = space<D, float>;
  auto s = ringing_cluster<Sp>(D == 2 ? 10 : 5, 17);
  velocity_verlet vv(s, 0.5f * s.critical_dt());
  const double E0 = s.total_energy();
  const std::int64_t steps = std::max<std::int64_t>(2000, std::int64_t(double(float_undamped_max_steps) * test::scale()));
  double worst = 0;
  const int blocks = 20;
  for (int b = 0; b < blocks; ++b) {
    vv.run(steps / blocks);
    worst = std::max(worst, std::abs(s.total_energy() - E0) / E0);
  }
  INFO("particles " << s.p.size() << ", steps " << vv.taken() << ", worst |E - E0| / E0 " << worst);
  CHECK(worst < 0.05);
  // and no further: the next run is refused up front, with the reason
  CHECK_THROWS_WITH(vv.run(float_undamped_max_steps), Catch::Contains("undamped float run of") &&
                                                          Catch::Contains("float_undamped_max_steps") &&
                                                          Catch::Contains("accept_heating"));
  if (steps == float_undamped_max_steps) CHECK_THROWS_WITH(vv.step(), Catch::Contains("exceeds float_undamped_max_steps"));
  // accepted by the caller, or damped: no limit (a ringing pair, cheap)
  auto pair = ringing_cluster<Sp>(2, 3);
  velocity_verlet vv2(pair, 0.5f * pair.critical_dt(), dt_check::enforce, growth_check::watch,
                      float_dynamics::accept_heating);
  CHECK_NOTHROW(vv2.run(float_undamped_max_steps + 1));
  beam_scene<Sp, rayleigh_damping<Sp>> damped{pair.p, pair.template get<bond_forces<cohesive_beam<Sp>>>(),
                                              rayleigh_damping<Sp>(10.0f, 0.0f)};
  velocity_verlet vv3(damped, 0.5f * damped.critical_dt());
  CHECK_NOTHROW(vv3.run(float_undamped_max_steps + 1));
}
