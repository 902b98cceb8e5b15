// driven_groups<Sp>: rigid and sprung platens. A sprung platen on a group of free,
// unbonded particles is a driven oscillator with a closed form: the spring extension
// s = d_p - (u - u_0) obeys s'' = -omega^2 s with omega^2 = k sum_i w_i^2 / m_i, so with
// the platen at speed v from s = 0, s(t) = (v / omega) sin(omega t). The traction is
// uniform (member i feels w_i k s, w_i proportional to R_i in 2D, R_i^2 in 3D), the work
// of the platen equals spring plus kinetic energy, the time-step bound covers the mode,
// and bad stiffnesses are errors.
#include "test_support.hpp"

#include <beamdem/effects/driven_groups.hpp>
#include <beamdem/integrate/velocity_verlet.hpp>
#include <beamdem/scene/scene.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace beamdem;

namespace {

template <int D>
struct sprung_case {
  using Sp = space<D, double>;
  using vector = typename Sp::vector;
  using scene_t = scene<Sp, driven_groups<Sp>>;
  static constexpr double k = 2e3, v = 1e-3, rho = 2000;

  static scene_t make(const vector& velocity) {
    particles<Sp> p;
    const double radii[] = {1e-3, 2e-3, 1.5e-3};
    for (int i = 0; i < 3; ++i) {
      vector x = vector::Zero();
      x(0) = 5e-3 * i;
      x(1) = 1e-3 * i * i;
      p.add(x, radii[i], rho, 1);
    }
    p.add(vector::Constant(1.0), 1e-3, rho, 0);  // not a member: never loaded
    driven_groups<Sp> dg;
    dg.add_sprung(1, velocity, k);
    return scene_t(std::move(p), std::move(dg));
  }
};

template <int D>
void check_oscillator() {
  using C = sprung_case<D>;
  using vector = typename C::vector;
  vector velocity = vector::Zero();
  velocity(0) = C::v;
  velocity(1) = -0.5 * C::v;  // the spring acts in every direction
  auto s = C::make(velocity);
  s.prepare();
  auto& g = s.template get<driven_groups<typename C::Sp>>()[1];
  // weights: projected widths, summing to 1
  double wsum = 0, om2 = 0;
  for (std::size_t k = 0; k < g.members.size(); ++k) {
    const double R = s.p.radius(g.members[k]);
    const double expect = D == 2 ? R / 4.5e-3 : R * R / (1e-6 + 4e-6 + 2.25e-6);
    CHECK(g.weight[k] == Approx(expect).epsilon(1e-12));
    wsum += g.weight[k];
    om2 += C::k * g.weight[k] * g.weight[k] / s.p.mass(g.members[k]);
  }
  CHECK(wsum == Approx(1).epsilon(1e-12));
  const double omega = std::sqrt(om2);
  // the step bound covers the group's mode (2 / omega is the exact limit of this mode)
  const double dt_crit = s.critical_dt();
  CHECK(dt_crit <= 2 / omega);
  CHECK(dt_crit > 0.2 / omega);
  const double dt = 0.01 / omega;
  velocity_verlet<typename C::scene_t> vv(s, dt);
  const double speed = velocity.norm();
  double worst = 0, worst_energy = 0;
  for (int n = 1; n <= 1500; ++n) {
    vv.step();
    const double t = n * dt;
    const double s_exact = speed / omega * std::sin(omega * t);
    worst = std::max(worst, std::abs(g.stretch.norm() - std::abs(s_exact)) / (speed / omega));
    // uniform traction: member i feels w_i k s, the reaction is -k s
    for (std::size_t k = 0; k < g.members.size(); ++k) {
      const vector f = s.p.f.col(g.members[k]);
      REQUIRE((f - g.weight[k] * C::k * g.stretch).norm() <= 1e-12 * (1 + f.norm()));
    }
    REQUIRE((g.reaction + C::k * g.stretch).norm() <= 1e-12 * C::k * (1e-12 + g.stretch.norm()));
    CHECK(s.p.f.col(3).norm() == 0);
    // work of the platen = spring energy + kinetic energy
    const double E = double(s.stored_energy() + s.kinetic_energy());
    if (g.work > 0) worst_energy = std::max(worst_energy, std::abs(g.work - E) / (0.5 * C::k * std::pow(speed / omega, 2)));
  }
  INFO("omega " << omega << ", dt " << dt);
  CHECK(worst < 1e-3);
  CHECK(worst_energy < 1e-3);
  // the particles rotate freely and were never prescribed
  for (const auto i : g.members) CHECK_FALSE(s.p.is_prescribed(i));
}

}  // namespace

TEST_CASE("driven_groups: a sprung platen on free particles is the closed-form oscillator", "[effects][driven]") {
  SECTION("2D") { check_oscillator<2>(); }
  SECTION("3D") { check_oscillator<3>(); }
}

TEST_CASE("driven_groups: a rigid platen prescribes its group, a sprung one releases it", "[effects][driven]") {
  using Sp = space<2, double>;
  using vector = Sp::vector;
  particles<Sp> p;
  p.add(vector(0, 0), 1e-3, 2000, 1);
  p.add(vector(1e-2, 0), 1e-3, 2000, 2);
  p.prescribe(1);  // as a test that held it rigid hands it over
  driven_groups<Sp> dg;
  dg.add(1, vector(1e-3, 0));
  dg.add_sprung(2, vector(-1e-3, 0), 10.0);
  scene<Sp, driven_groups<Sp>> s(std::move(p), std::move(dg));
  s.prepare();
  CHECK(s.p.is_prescribed(0));
  CHECK_FALSE(s.p.is_prescribed(1));
  CHECK(s.stored_energy() == 0);
}

TEST_CASE("driven_groups: bad sprung platens are errors naming the value", "[effects][driven][errors]") {
  using Sp = space<2, double>;
  using vector = Sp::vector;
  driven_groups<Sp> dg;
  CHECK_THROWS_WITH(dg.add_sprung(1, vector(1, 0), 0.0), Catch::Contains("stiffness k") && Catch::Contains("0"));
  CHECK_THROWS_WITH(dg.add_sprung(1, vector(1, 0), -5.0), Catch::Contains("stiffness k") && Catch::Contains("-5"));
  CHECK_THROWS_WITH(dg.add_sprung(1, vector(1, 0), std::nan("")), Catch::Contains("stiffness k"));
  dg.add_sprung(1, vector(1, 0), 1.0);
  CHECK_THROWS_WITH(dg.add_sprung(1, vector(1, 0), 1.0), Catch::Contains("driven twice"));
}
