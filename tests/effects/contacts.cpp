// contacts<Sp>: post-failure frictional contacts, against closed-form impact mechanics
// (Hertz-free linear spring-dashpot), a quasi-static friction experiment, bond
// exclusion, energy balances of granular collisions, objectivity, errors and determinism.
#include "beam_fixtures.hpp"
#include "test_support.hpp"

#include <beamdem/effects/contacts.hpp>
#include <catch2/catch.hpp>

#include <cstring>
#include <numbers>
#include <random>
#if defined(_OPENMP)
#include <omp.h>
#endif

using namespace beamdem;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double R0 = 1e-3, rho0 = 2500, k_n0 = 1e4;

template <class Sp>
using contact_scene = scene<Sp, contacts<Sp>>;

template <class Sp>
contacts<Sp>& cont(contact_scene<Sp>& s) {
  return s.template get<contacts<Sp>>();
}

template <class Sp>
contact_parameters<typename Sp::scalar> params(double k_n, double kt_ratio = 0, double mu = 0, double zeta = 0) {
  using S = typename Sp::scalar;
  contact_parameters<S> c;
  c.k_n = S(k_n);
  c.kt_ratio = S(kt_ratio);
  c.mu = S(mu);
  c.zeta_n = S(zeta);
  return c;
}

/// A unit direction that is not a coordinate axis (catches axis-aligned shortcuts).
template <class Sp>
typename Sp::vector oblique() {
  if constexpr (Sp::dim == 2)
    return test::vec<Sp>(0.6, 0.8);
  else
    return test::vec<Sp>(1.0 / 3, 2.0 / 3, 2.0 / 3);
}

double sphere_mass(double R, double rho) { return 4.0 / 3.0 * pi * rho * R * R * R; }

struct collision_result {
  double e;            ///< |relative normal speed after| / before
  double duration;     ///< time with overlap > 0 (s)
  double K0, K1;       ///< kinetic energy before and after (J)
  double dissipated;   ///< contacts::dissipated after (J)
  double momentum_err; ///< |P1 - P0| / |P0| (free pair)
  double max_w;        ///< largest angular speed seen (rad/s)
};

/// Head-on impact of two equal spheres (or of one on a fixed sphere) at relative speed
/// 2 v0 (v0), along an oblique line, integrated with velocity Verlet at dt = t_c * dt_ratio
/// with t_c = pi sqrt(m_red / k_n).
template <class Sp>
collision_result collide(const contact_parameters<typename Sp::scalar>& prm, bool fixed_partner, double dt_ratio) {
  using S = typename Sp::scalar;
  const double v0 = 0.1, m = sphere_mass(R0, rho0);
  const double m_red = fixed_partner ? m : m / 2;
  const double t_c = pi * std::sqrt(m_red / double(prm.k_n));
  const double dt = t_c * dt_ratio;
  const double v_rel = fixed_partner ? v0 : 2 * v0;
  const auto u = oblique<Sp>();
  contact_scene<Sp> s{particles<Sp>{}, contacts<Sp>(prm)};
  s.p.add(typename Sp::vector(S(0.3e-3) * u), S(R0), S(rho0));
  s.p.add(typename Sp::vector(S(0.3e-3 + 2 * R0 + 20 * dt * v_rel) * u), S(R0), S(rho0));
  if (fixed_partner) {
    s.p.prescribe(0);
  } else {
    s.p.v.col(0) = S(v0) * u;
  }
  s.p.v.col(1) = S(-v0) * u;
  auto momentum = [&] { return (s.p.mass(0) * s.p.v.col(0) + s.p.mass(1) * s.p.v.col(1)).template cast<double>(); };
  const auto P0 = momentum();
  collision_result r{};
  r.K0 = double(s.kinetic_energy());
  velocity_verlet vv(s, S(dt));
  std::int64_t in_contact = 0;
  bool seen = false;
  for (std::int64_t k = 0; k < std::int64_t(100 / dt_ratio); ++k) {
    vv.step();
    const bool touching = cont(s).contact_count() > 0;
    in_contact += touching;
    seen = seen || touching;
    r.max_w = std::max(r.max_w, double(s.p.w.norm()));
    if (seen && !touching) break;
  }
  r.duration = double(in_contact) * dt;
  r.e = double((s.p.v.col(1) - s.p.v.col(0)).dot(u)) / v_rel;
  r.K1 = double(s.kinetic_energy());
  r.dissipated = double(cont(s).dissipated);
  r.momentum_err = fixed_partner ? 0.0 : (momentum() - P0).norm() / (2 * m * v0);
  return r;
}

/// Restitution of the no-tension linear spring-dashpot (the contact ends when the force,
/// not the overlap, returns to zero): with delta = A exp(-zeta w t) sin(w_d t) the force
/// -m delta'' vanishes at w_d t* = pi - 2 asin(zeta), where delta' = -e v0 with
/// e = exp(-zeta w t*).
double restitution_no_tension(double zeta) {
  return std::exp(-zeta * (pi - 2 * std::asin(zeta)) / std::sqrt(1 - zeta * zeta));
}

/// Particles on a jittered lattice of spacing 2.3 R (not touching), radii in
/// [0.85, 1.1] R, with random velocities plus a converging field: they collide many times.
template <class Sp>
particles<Sp> gas(int nside, unsigned seed, double v0) {
  using S = typename Sp::scalar;
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int nz = Sp::dim == 3 ? nside : 1;
  const double h = 2.3 * R0;
  particles<Sp> p;
  p.resize(nside * nside * nz);
  beamdem::index_t k = 0;
  const double c = (nside - 1) * h / 2;
  for (int iz = 0; iz < nz; ++iz)
    for (int iy = 0; iy < nside; ++iy)
      for (int ix = 0; ix < nside; ++ix, ++k) {
        const double R = R0 * (0.975 + 0.125 * u(gen));
        const auto x = test::vec<Sp>(h * ix + 0.02 * R0 * u(gen), h * iy + 0.02 * R0 * u(gen),
                                     Sp::dim == 3 ? h * iz + 0.02 * R0 * u(gen) : 0.0);
        p.set(k, x, S(R), S(rho0));
        const auto centre = test::vec<Sp>(c, c, Sp::dim == 3 ? c : 0.0);
        p.v.col(k) = -S(v0 / c) * (x - centre);
        for (int d = 0; d < Sp::dim; ++d) p.v(d, k) += S(v0 * u(gen));
      }
  return p;
}

/// Overlapping pairs by brute force, O(N^2).
template <class Sp>
beamdem::index_t brute_force_contacts(const particles<Sp>& p) {
  beamdem::index_t n = 0;
  for (beamdem::index_t i = 0; i < p.size(); ++i)
    for (beamdem::index_t j = i + 1; j < p.size(); ++j) {
      const auto L = (p.x.col(j) - p.x.col(i)).norm();
      n += L < p.radius(i) + p.radius(j);
    }
  return n;
}

/// Rotation of the space by `angle` (about a generic axis in 3D).
template <class Sp>
Eigen::Matrix<typename Sp::scalar, Sp::dim, Sp::dim> rotation(double angle, Eigen::Vector3d axis = {1, 2, 3}) {
  using S = typename Sp::scalar;
  if constexpr (Sp::dim == 2)
    return Eigen::Rotation2D<S>(S(angle)).toRotationMatrix();
  else
    return Eigen::AngleAxis<S>(S(angle), axis.normalized().cast<S>()).toRotationMatrix();
}

}  // namespace

// ------------------------------------------------------------------ 1. elastic impact

TEMPLATE_TEST_CASE_SIG("contacts: undamped head-on impact rebounds at the impact speed after pi sqrt(m_red/k_n)",
                       "[effects][contacts]", BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
  const double tol_E = sizeof(S) == 4 ? 1e-3 : 1e-6;
  for (bool fixed : {false, true}) {
    INFO((fixed ? "on a fixed sphere" : "two free spheres"));
    const auto r = collide<Sp>(params<Sp>(k_n0), fixed, 1.0 / 4000);
    const double m_red = fixed ? sphere_mass(R0, rho0) : sphere_mass(R0, rho0) / 2;
    const double t_c = pi * std::sqrt(m_red / k_n0);
    CHECK(std::abs(r.K1 - r.K0) / r.K0 < tol_E);
    CHECK(std::abs(r.e - 1) < tol_E);
    CHECK(std::abs(r.duration - t_c) / t_c < 0.02);
    CHECK(r.dissipated == 0);
    CHECK(r.max_w == 0);  // frictionless and head-on: no spin
    CHECK(r.momentum_err < (sizeof(S) == 4 ? 1e-5 : 1e-12));
  }
}

// ------------------------------------------------------------------ 2. restitution

TEMPLATE_TEST_CASE_SIG("contacts: the dashpot gives the closed-form coefficient of restitution", "[effects][contacts]",
                       BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
  for (double zeta : {0.05, 0.2, 0.5}) {
    INFO("zeta_n = " << zeta);
    const auto r = collide<Sp>(params<Sp>(k_n0, 0, 0, zeta), false, 1.0 / 2000);
    // the textbook value, for an overlap-ended contact: within 2% for light damping
    if (zeta < 0.1) CHECK(std::abs(r.e - std::exp(-zeta * pi / std::sqrt(1 - zeta * zeta))) / r.e < 0.02);
    // the no-tension contact of the code, at any damping
    CHECK(std::abs(r.e - restitution_no_tension(zeta)) / restitution_no_tension(zeta) < 2e-3);
    // the kinetic energy lost is the dashpot work
    CHECK(std::abs((r.K0 - r.K1) - r.dissipated) / r.K0 < (sizeof(S) == 4 ? 2e-3 : 1e-4));
  }
  // a restitution coefficient asked for is the one obtained
  for (double e : {0.3, 0.6, 0.9}) {
    const S zeta = contacts<Sp>::zeta_for_restitution(S(e));
    const auto r = collide<Sp>(params<Sp>(k_n0, 0, 0, double(zeta)), true, 1.0 / 2000);
    CHECK(std::abs(r.e - e) / e < 3e-3);
  }
}

// ------------------------------------------------------------------ 3. friction

TEMPLATE_TEST_CASE_SIG("contacts: tangential force k_t s up to mu f_n, and the slip work", "[effects][contacts]",
                       BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
  using vector = typename Sp::vector;
  const double delta0 = 1e-5, kt_ratio = 0.5, mu = 0.4;
  const double L0 = 2 * R0 - delta0, k_t = kt_ratio * k_n0, f_n = k_n0 * delta0, cap = mu * f_n;
  const double s_c = cap / k_t;  // slip starts at this tangential travel
  const double tol = sizeof(S) == 4 ? 2e-3 : 1e-6;

  SECTION("sliding around a fixed sphere at constant overlap") {
    contact_scene<Sp> s{particles<Sp>{}, contacts<Sp>(params<Sp>(k_n0, kt_ratio, mu))};
    s.p.add(vector::Zero(), S(R0), S(rho0));
    s.p.add(test::vec<Sp>(L0, 0, 0), S(R0), S(rho0));
    s.p.prescribe(0);
    s.p.prescribe(1);
    s.compute_forces();
    const double U0 = double(s.stored_energy());
    CHECK(std::abs(U0 - 0.5 * k_n0 * delta0 * delta0) / U0 < tol);
    const int steps = 4000;
    const double s_total = 4 * s_c, dphi = s_total / L0 / steps;
    double W = 0, worst_ft = 0, worst_fn = 0, worst_torque = 0, worst_dir = 0;
    Eigen::VectorXd F_prev = s.p.f.col(1).template cast<double>();
    for (int k = 1; k <= steps; ++k) {
      const double phi = k * dphi;
      const vector x_old = s.p.x.col(1);
      s.p.x.col(1) = test::vec<Sp>(L0 * std::cos(phi), L0 * std::sin(phi), 0);
      s.compute_forces();
      const Eigen::VectorXd F = s.p.f.col(1).template cast<double>();
      W -= 0.5 * (F_prev + F).dot((s.p.x.col(1) - x_old).template cast<double>());  // the driver holds j
      F_prev = F;
      const Eigen::VectorXd n = s.p.x.col(1).template cast<double>() / L0;
      Eigen::VectorXd t = Eigen::VectorXd::Zero(D);
      t(0) = -std::sin(phi);
      t(1) = std::cos(phi);
      const double fn = F.dot(n);
      const Eigen::VectorXd ft = F - fn * n;
      const double expected = std::min(k_t * L0 * phi, cap);
      worst_fn = std::max(worst_fn, std::abs(fn - f_n) / f_n);
      worst_ft = std::max(worst_ft, std::abs(ft.norm() - expected) / cap);
      worst_dir = std::max(worst_dir, std::abs(ft.dot(t) + ft.norm()) / cap);  // opposes the motion
      // moments of the force at the overlap centre c = x_i + (R - delta/2) n, on both spheres
      const double lever = R0 - delta0 / 2;
      const auto torque_j = cross(vector((-lever * n).template cast<S>()), vector(ft.template cast<S>()));
      const auto torque_i = cross(vector((lever * n).template cast<S>()), vector((-ft).template cast<S>()));
      worst_torque = std::max(worst_torque, double((s.p.t.col(1) - torque_j).norm() / S(lever * cap)));
      worst_torque = std::max(worst_torque, double((s.p.t.col(0) - torque_i).norm() / S(lever * cap)));
    }
    CHECK(worst_fn < tol);
    CHECK(worst_ft < tol);
    CHECK(worst_dir < tol);
    CHECK(worst_torque < tol);
    const double U = double(s.stored_energy()), Dw = double(cont(s).dissipated);
    // closed forms: stored U0 + cap^2 / (2 k_t), slip work cap (s_total - s_c)
    CHECK(std::abs(U - U0 - cap * cap / (2 * k_t)) / (cap * cap / (2 * k_t)) < (sizeof(S) == 4 ? 5e-3 : 1e-6));
    CHECK(std::abs(Dw - cap * (s_total - s_c)) / (cap * s_total) < 1e-3);
    // the work balance W = dU + dissipated
    CHECK(std::abs(W - cap * (s_total - s_c / 2)) / (cap * s_total) < 1e-3);
    CHECK(std::abs(W - (U - U0) - Dw) / (cap * s_total) < (sizeof(S) == 4 ? 2e-3 : 1e-6));
  }

  SECTION("spinning in place: the contact point travels (R - delta/2) alpha") {
    contact_scene<Sp> s{particles<Sp>{}, contacts<Sp>(params<Sp>(k_n0, kt_ratio, mu))};
    s.p.add(vector::Zero(), S(R0), S(rho0));
    s.p.add(test::vec<Sp>(L0, 0, 0), S(R0), S(rho0));
    s.compute_forces();
    const double lever = R0 - delta0 / 2, alpha = 0.5 * s_c / lever;  // half way to slip
    const int steps = 200;
    for (int k = 1; k <= steps; ++k) {
      s.p.set_orientation(1, test::turned<Sp>(alpha * k / steps));
      s.compute_forces();
    }
    // j's contact point -lever x moves by -lever alpha y: f_t = +k_t lever alpha y on j,
    // moment on j -k_t lever^2 alpha z (opposing the spin), on i -k_t lever^2 alpha z
    const double ft = k_t * lever * alpha, m = k_t * lever * lever * alpha;
    CHECK(std::abs(double(s.p.f(1, 1)) - ft) / ft < tol);
    CHECK(std::abs(double(s.p.f(1, 0)) + ft) / ft < tol);
    const int z = D == 2 ? 0 : 2;
    CHECK(std::abs(double(s.p.t(z, 1)) + m) / m < tol);
    CHECK(std::abs(double(s.p.t(z, 0)) + m) / m < tol);
    CHECK(cont(s).dissipated == 0);
    if constexpr (D == 3) {  // a spin about the normal meets no resistance (no twisting torque)
      contact_scene<Sp> s2{particles<Sp>{}, contacts<Sp>(params<Sp>(k_n0, kt_ratio, mu))};
      s2.p.add(vector::Zero(), S(R0), S(rho0));
      s2.p.add(test::vec<Sp>(L0, 0, 0), S(R0), S(rho0));
      s2.compute_forces();
      s2.p.set_orientation(1, test::turned<Sp>(0.3, Eigen::Vector3d::UnitX()));
      s2.compute_forces();
      CHECK(s2.p.t.norm() < S(1e-6 * m));
      CHECK(std::abs(double(s2.p.f(0, 1)) - f_n) / f_n < tol);
    }
  }
}

// ------------------------------------------------------------------ 4. bonds

TEMPLATE_TEST_CASE_SIG("contacts: an intact bond switches the contact off, a broken one on", "[effects][contacts]",
                       BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
  using law = cohesive_beam<Sp>;
  const double d01 = 1.9 * R0, d12 = 1.95 * R0;  // both pairs overlap
  const double tol = sizeof(S) == 4 ? 1e-4 : 1e-9;
  const double f12 = k_n0 * (2 * R0 - d12);
  const double te = sizeof(S) == 4 ? 2e-3 : 1e-8;  // loads from a small displacement e
  auto setup = [&](auto& s, auto& bf) {
    s.p.add(test::vec<Sp>(0, 0, 0), S(R0), S(rho0));
    s.p.add(test::vec<Sp>(d01, 0, 0), S(R0), S(rho0));
    s.p.add(test::vec<Sp>(d01 + d12, 0, 0), S(R0), S(rho0));
    bf.connect(s.p, {{1, 0}});  // stress-free at this overlap (L0 = d01 < 2 R0); ends in either order
    s.compute_forces();
    CHECK(s.p.f.col(0).norm() < S(tol * f12));                          // bonded: no contact force
    CHECK(std::abs(double(s.p.f(0, 2)) - f12) / f12 < tol);             // unbonded neighbour pushed
    CHECK(std::abs(double(s.p.f(0, 1)) + f12) / f12 < tol);
  };
  auto check = [&](auto& s, auto& bf) {
    auto& c = s.template get<contacts<Sp>>();
    SECTION("broken at rest: the faces touch where the beam was, stress-free") {
      setup(s, bf);
      bf.b.state[0].broken = 1;
      s.compute_forces();  // the packing overlap 2 R0 - L0 must not push the pair apart
      CHECK(s.p.f.col(0).norm() < S(tol * f12));
      CHECK(std::abs(double(s.stored_energy()) - 0.5 * f12 * f12 / k_n0) / (0.5 * f12 * f12 / k_n0) < tol);
      CHECK(std::abs(double(c.inherited_energy)) < tol * 0.5 * f12 * f12 / k_n0);
      // closing the crack by e compresses the contact by e (touch distance L0, not 2 R0)
      const double e = 0.01 * R0;
      s.p.x(0, 0) += S(e);
      s.compute_forces();
      CHECK(std::abs(double(s.p.f(0, 0)) + k_n0 * e) / (k_n0 * e) < te);
      // opened, the pair carries nothing
      s.p.x(0, 0) -= S(3 * e);
      s.compute_forces();
      CHECK(s.p.f.col(0).norm() < S(tol * f12));
    }
    SECTION("broken while compressed: the contact carries the compression on, and inherits its energy") {
      setup(s, bf);
      const double e = 0.02 * R0;
      s.p.x(0, 0) += S(e);  // the beam is shortened by e
      s.compute_forces();
      CHECK(c.contact_count() == 1);  // only the unbonded pair
      bf.b.state[0].broken = 1;
      s.compute_forces();
      const double f01 = k_n0 * e, U01 = 0.5 * k_n0 * e * e;
      CHECK(std::abs(double(s.p.f(0, 0)) + f01) / f01 < te);
      CHECK(std::abs(double(c.inherited_energy) - U01) / U01 < te);
      CHECK(std::abs(double(s.stored_energy()) - (U01 + 0.5 * f12 * f12 / k_n0)) / U01 < te);
      s.compute_forces();  // inherited once, at the break only
      CHECK(std::abs(double(c.inherited_energy) - U01) / U01 < te);
    }
  };
  SECTION("bonds listed first") {
    scene<Sp, bond_forces<law>, contacts<Sp>> s{particles<Sp>{}, bond_forces<law>(law(S(2e9), S(0.5))),
                                                contacts<Sp>(params<Sp>(k_n0, 0.5, 0.3))};
    check(s, s.template get<bond_forces<law>>());
  }
  SECTION("contacts listed first") {
    scene<Sp, contacts<Sp>, bond_forces<law>> s{particles<Sp>{}, contacts<Sp>(params<Sp>(k_n0, 0.5, 0.3)),
                                                bond_forces<law>(law(S(2e9), S(0.5)))};
    check(s, s.template get<bond_forces<law>>());
  }
}

// ------------------------------------------------------------------ 5. energy balance

TEMPLATE_TEST_CASE_SIG("contacts: granular collisions close the energy balance", "[effects][contacts]",
                       BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
  const int nside = D == 2 ? 12 : 5;
  const double tol = 1e-3;
  struct variant {
    const char* name;
    double kt_ratio, mu, zeta;
  };
  for (const variant v : {variant{"elastic, frictionless", 0, 0, 0}, variant{"friction", 0.5, 0.5, 0},
                          variant{"friction and dashpot", 0.5, 0.5, 0.3}}) {
    INFO(v.name);
    contact_scene<Sp> s{gas<Sp>(nside, 11, 0.1), contacts<Sp>(params<Sp>(k_n0, v.kt_ratio, v.mu, v.zeta))};
    // the balance error is the integrator's, O(dt^2): 7e-4 at 0.1 dt_crit, 1.5e-4 at 0.05
    velocity_verlet vv(s, S(0.05) * s.critical_dt());
    const double E0 = double(s.total_energy());
    auto momentum = [&] {
      Eigen::VectorXd P = Eigen::VectorXd::Zero(D);
      for (beamdem::index_t i = 0; i < s.p.size(); ++i) P += double(s.p.mass(i)) * s.p.v.col(i).template cast<double>();
      return P;
    };
    double pscale = 0;
    for (beamdem::index_t i = 0; i < s.p.size(); ++i) pscale += double(s.p.mass(i) * s.p.v.col(i).norm());
    const auto P0 = momentum();
    const std::int64_t steps = 12000;  // not scaled: fewer steps see no collisions (a small cluster, so cheap under sanitizers)
    double worst = 0;
    std::int64_t contact_steps = 0;
    beamdem::index_t oracle_mismatch = 0;
    for (std::int64_t k = 0; k < steps; ++k) {
      vv.step();
      contact_steps += cont(s).contact_count();
      const double balance = double(s.total_energy()) + double(cont(s).dissipated);
      worst = std::max(worst, std::abs(balance - E0) / E0);
      if (k % 1000 == 999) oracle_mismatch += std::abs(cont(s).contact_count() - brute_force_contacts(s.p));
    }
    INFO("contact-steps " << contact_steps << ", list builds " << cont(s).builds() << ", dissipated / E0 "
                          << double(cont(s).dissipated) / E0 << ", worst balance error " << worst);
    CHECK(contact_steps > 20 * s.p.size());  // the particles really collide, many times
    CHECK(cont(s).builds() < steps / 10);    // and the Verlet list is reused
    CHECK(oracle_mismatch == 0);             // no touching pair is missed by the list
    CHECK(worst < tol);
    CHECK((momentum() - P0).norm() < (sizeof(S) == 4 ? 1e-5 : 1e-12) * pscale);
    if (v.mu > 0) CHECK(double(cont(s).dissipated) > 0.02 * E0);
    if (v.mu == 0 && v.zeta == 0) CHECK(cont(s).dissipated == 0);
  }
}

// ------------------------------------------------------------------ 6. objectivity

TEMPLATE_TEST_CASE_SIG("contacts: a rotated configuration gives rotated loads", "[effects][contacts]",
                       BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
  using vector = typename Sp::vector;
  using angular = typename Sp::angular;
  // float: positions of 2e-3 m resolve 2.4e-10 m, against 4e-8 m increments
  const double tol = sizeof(S) == 4 ? 1e-2 : 1e-9;
  const auto Q = rotation<Sp>(0.7);
  std::mt19937_64 gen(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  // a central sphere and a ring (3D: and two caps) of overlapping neighbours
  particles<Sp> p;
  p.add(vector::Zero(), S(R0), S(rho0));
  for (int k = 0; k < 6; ++k)
    p.add(test::vec<Sp>(1.98 * R0 * std::cos(k * pi / 3), 1.98 * R0 * std::sin(k * pi / 3), 0), S(R0 * (1 + 0.05 * u(gen))),
          S(rho0));
  if constexpr (D == 3) {
    p.add(test::vec<Sp>(0, 0, 1.97 * R0), S(R0), S(rho0));
    p.add(test::vec<Sp>(0, 0, -1.97 * R0), S(R0), S(rho0));
  }
  const auto prm = params<Sp>(k_n0, 0.8, 0.3, 0.2);
  contact_scene<Sp> a{p, contacts<Sp>(prm)}, b{p, contacts<Sp>(prm)};
  for (beamdem::index_t i = 0; i < p.size(); ++i) b.p.x.col(i) = Q * p.x.col(i);
  // random displacement and rotation rates per particle, applied for many evaluations
  std::vector<vector> dx(p.size());
  std::vector<angular> w(p.size());
  for (beamdem::index_t i = 0; i < p.size(); ++i) {
    for (int d = 0; d < D; ++d) dx[i](d) = S(4e-8 * u(gen));
    for (int d = 0; d < Sp::angular_dim; ++d) w[i](d) = S(4e-5 * u(gen));
  }
  double worst_f = 0, worst_t = 0, worst_E = 0;
  bool slid = false;
  for (int step = 0; step < 400; ++step) {
    for (beamdem::index_t i = 0; i < p.size(); ++i) {
      a.p.x.col(i) += dx[i];
      a.p.v.col(i) = S(1e7) * dx[i];  // 0.4 m/s: dashpot forces ~ 10% of the spring's
      a.p.set_orientation(i, advance(a.p.orientation_of(i), w[i], S(1)));
      b.p.x.col(i) = Q * a.p.x.col(i);
      b.p.v.col(i) = Q * a.p.v.col(i);
      if constexpr (D == 2) {
        b.p.q.col(i) = a.p.q.col(i);
        b.p.q(0, i) = wrap_angle(S(a.p.q(0, i) + S(0.7)));
      } else {
        b.p.set_orientation(i, (typename Sp::orientation(Q) * a.p.orientation_of(i)).normalized());
      }
    }
    a.compute_forces();
    b.compute_forces();
    const double fs = double(a.p.f.cwiseAbs().maxCoeff()), ts = double(a.p.t.cwiseAbs().maxCoeff()) + 1e-30;
    for (beamdem::index_t i = 0; i < p.size(); ++i) {
      worst_f = std::max(worst_f, double((b.p.f.col(i) - Q * a.p.f.col(i)).norm()) / fs);
      if constexpr (D == 2)
        worst_t = std::max(worst_t, double((b.p.t.col(i) - a.p.t.col(i)).norm()) / ts);
      else
        worst_t = std::max(worst_t, double((b.p.t.col(i) - Q * a.p.t.col(i)).norm()) / ts);
    }
    worst_E = std::max(worst_E, std::abs(double(b.stored_energy() - a.stored_energy())) / double(a.stored_energy()));
    cont(a).for_each_contact(a, [&](const auto& c) { slid = slid || c.sliding; });
  }
  CHECK(slid);  // the history went through stick and slip
  CHECK(cont(a).dissipated > 0);
  CHECK(worst_f < tol);
  CHECK(worst_t < tol);
  CHECK(worst_E < tol);
  CHECK(std::abs(double(cont(b).dissipated - cont(a).dissipated)) / double(cont(a).dissipated) < tol);
}

TEMPLATE_TEST_CASE_SIG("contacts: a loaded contact turned rigidly carries its tangential force along",
                       "[effects][contacts]", BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
  using vector = typename Sp::vector;
  const double delta0 = 1e-5, L0 = 2 * R0 - delta0;
  std::vector<Eigen::Vector3d> axes{Eigen::Vector3d::UnitZ()};
  if constexpr (D == 3) axes = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), Eigen::Vector3d(1, 2, 3).normalized()};
  for (const auto& axis : axes) {
    INFO("axis " << axis.transpose());
    contact_scene<Sp> s{particles<Sp>{}, contacts<Sp>(params<Sp>(k_n0, 0.5, 0.4))};
    s.p.add(vector::Zero(), S(R0), S(rho0));
    s.p.add(test::vec<Sp>(L0, 0, 0), S(R0), S(rho0));
    s.compute_forces();
    // load the spring tangentially (stick): j moved by 2 um along y, then z (3D)
    for (int k = 1; k <= 20; ++k) {
      s.p.x(1, 1) = S(1e-7 * k);
      if constexpr (D == 3) s.p.x(2, 1) = S(0.5e-7 * k);
      s.compute_forces();
    }
    const vector F0 = s.p.f.col(1);
    const vector x0 = s.p.x.col(0), x1 = s.p.x.col(1), mid = (x0 + x1) / S(2);
    const double angle = pi / 2;
    const int steps = 2000;
    for (int k = 1; k <= steps; ++k) {
      const auto Qk = rotation<Sp>(angle * k / steps, axis);
      s.p.x.col(0) = mid + Qk * (x0 - mid);
      s.p.x.col(1) = mid + Qk * (x1 - mid);
      for (beamdem::index_t i = 0; i < 2; ++i) s.p.set_orientation(i, test::turned<Sp>(angle * k / steps, axis));
      s.compute_forces();
    }
    const vector expected = rotation<Sp>(angle, axis) * F0;
    INFO("F0 " << F0.transpose() << "  F " << s.p.f.col(1).transpose() << "  expected " << expected.transpose());
    CHECK(double((s.p.f.col(1) - expected).norm() / F0.norm()) < (sizeof(S) == 4 ? 2e-3 : 1e-4));
    CHECK(cont(s).dissipated == 0);
  }
}

// ------------------------------------------------------------------ 7. errors, time step, threads

TEST_CASE("contacts: bad parameters are errors naming the value and the limit", "[effects][contacts][errors]") {
  using Sp = space<3, double>;
  auto make = [](double k_n, double kt, double mu, double zeta) { return contacts<Sp>(params<Sp>(k_n, kt, mu, zeta)); };
  CHECK_THROWS_WITH(make(0, 0, 0, 0), Catch::Contains("k_n (N/m) = 0") && Catch::Contains("> 0"));
  CHECK_THROWS_WITH(make(-1e4, 0, 0, 0), Catch::Contains("k_n (N/m) = -10000"));
  CHECK_THROWS_WITH(make(std::nan(""), 0, 0, 0), Catch::Contains("k_n") && Catch::Contains("finite"));
  CHECK_THROWS_WITH(make(1e4, -0.5, 0, 0), Catch::Contains("kt_ratio = k_t / k_n = -0.5") && Catch::Contains(">= 0"));
  CHECK_THROWS_WITH(make(1e4, 0.5, -0.3, 0), Catch::Contains("mu = -0.3") && Catch::Contains(">= 0"));
  CHECK_THROWS_WITH(make(1e4, 0.5, 0.3, 1.0), Catch::Contains("zeta_n = 1") && Catch::Contains("[0, 1)"));
  CHECK_THROWS_WITH(make(1e4, 0.5, 0.3, -0.1), Catch::Contains("zeta_n = -0.1") && Catch::Contains("[0, 1)"));
  auto p = params<Sp>(1e4);
  p.skin = -0.25;
  CHECK_THROWS_WITH(contacts<Sp>(p), Catch::Contains("skin (m) = -0.25") && Catch::Contains(">= 0"));
  p.skin = 0;
  p.max_contacts = -2;
  CHECK_THROWS_WITH(contacts<Sp>(p), Catch::Contains("max_contacts = -2") && Catch::Contains(">= 0"));
  CHECK_THROWS_WITH(contacts<Sp>::zeta_for_restitution(0.1), Catch::Contains("e = 0.1") && Catch::Contains("1]"));
  CHECK_THROWS_WITH(contacts<Sp>::zeta_for_restitution(1.5), Catch::Contains("e = 1.5"));
  CHECK_NOTHROW(make(1e4, 0, 0, 0));
}

TEMPLATE_TEST_CASE_SIG("contacts: stable_dt bounds the highest contact frequency", "[effects][contacts]",
                       BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
  // the bound does not depend on the current contacts: one sphere is enough to state it
  const int z = D == 2 ? 6 : 12;
  contact_scene<Sp> s{particles<Sp>{}, contacts<Sp>(params<Sp>(k_n0, 0.5, 0.5))};
  s.p.add(Sp::vector::Zero(), S(R0), S(rho0));
  const double m = sphere_mass(R0, rho0);
  const double dt = double(s.critical_dt());
  // single-pair undamped normal mode: w^2 = 2 k_n / m, so dt <= 2 / w = sqrt(2 m / k_n)
  CHECK(dt <= std::sqrt(2 * m / k_n0) * (1 + 1e-6));
  // the bound for z contacts, normal and tangential (k_t (1/m + R^2/I) = 3.5 k_t / m)
  const double w2 = 2 * z * std::max(k_n0 / m, 0.5 * k_n0 * 3.5 / m);
  CHECK(std::abs(dt - 2 / std::sqrt(w2)) / dt < 1e-5);
  // the dashpot shortens it: 2 / (sqrt(W^2 + G^2/4) + G/2), G = 2 z zeta sqrt(2 k_n / m)
  contact_scene<Sp> sd{particles<Sp>{}, contacts<Sp>(params<Sp>(k_n0, 0.5, 0.5, 0.2))};
  sd.p.add(Sp::vector::Zero(), S(R0), S(rho0));
  const double G = 2 * z * 0.2 * std::sqrt(2 * k_n0 / m);
  CHECK(std::abs(double(sd.critical_dt()) - 2 / (std::sqrt(w2 + G * G / 4) + G / 2)) / dt < 1e-5);
  // a scene of prescribed particles only has no contact bound
  s.p.prescribe(0);
  CHECK(std::isinf(double(s.critical_dt())));
}

TEMPLATE_TEST_CASE_SIG("contacts: 1 and 2 threads give bit-identical states", "[effects][contacts][openmp]",
                       BEAMDEM_ALL_SPACES) {
#if !defined(_OPENMP)
  SKIP("built without OpenMP");
#else
  using Sp = space<D, S>;
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    // above detail::parallel_threshold particles and pairs, so the loops really run on 2 threads
    contact_scene<Sp> s{gas<Sp>(D == 2 ? 70 : 17, 3, 2.0), contacts<Sp>(params<Sp>(k_n0, 0.5, 0.5, 0.2))};
    velocity_verlet vv(s, S(0.2) * s.critical_dt());
    vv.run(150);  // not scaled: fewer steps bring no contacts
    return std::tuple{s.p, s.total_energy(), cont(s).dissipated, cont(s).contact_count()};
  };
  const auto [a, ea, da, ca] = run(1);
  const auto [b, eb, db, cb] = run(2);
  omp_set_num_threads(2);
  REQUIRE(a.size() > 4096);
  INFO("contacts " << ca);
  CHECK(ca > 100);
  CHECK(ca == cb);
  CHECK(std::memcmp(a.x.data(), b.x.data(), sizeof(S) * a.x.size()) == 0);
  CHECK(std::memcmp(a.v.data(), b.v.data(), sizeof(S) * a.v.size()) == 0);
  CHECK(std::memcmp(a.q.data(), b.q.data(), sizeof(S) * a.q.size()) == 0);
  CHECK(std::memcmp(a.w.data(), b.w.data(), sizeof(S) * a.w.size()) == 0);
  CHECK(std::memcmp(&ea, &eb, sizeof(S)) == 0);
  CHECK(std::memcmp(&da, &db, sizeof(S)) == 0);
#endif
}
