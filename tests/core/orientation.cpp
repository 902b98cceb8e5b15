// Orientations that cannot lie: a rigid motion of a bonded pair and of a small bonded
// cluster loads no bond of either law (cohesive beam, parallel bond), however many whole turns the 2D angle holds and whatever non-zero
// multiple of the unit quaternion a 3D caller passes; a zero or non-finite orientation is
// refused with the particle and the value (core/particles.hpp set_orientation).
#include "beam_fixtures.hpp"
#include "lattice_fixtures.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <limits>

using namespace beamdem;

namespace {

/// Largest force and torque on any particle (N, N m).
template <class Sp, class BF>
std::pair<double, double> largest_loads(particles<Sp>& p, BF& bf) {
  scene<Sp, BF> s{p, bf};
  s.compute_forces();
  double f = 0, t = 0;
  for (beamdem::index_t i = 0; i < p.size(); ++i) {
    f = std::max(f, double(s.p.f.col(i).norm()));
    t = std::max(t, double(s.p.t.col(i).norm()));
  }
  return {f, t};
}

/// The rigid motion x -> c + R (x - c), q -> R q of every particle, R given in double;
/// 3D orientations passed to set_orientation as `scale` times the unit quaternion.
template <class Sp>
void move_rigidly(particles<Sp>& p, const particles<Sp>& ref, double angle_2d, const Eigen::Quaterniond& R3, double scale) {
  using S = typename Sp::scalar;
  constexpr int D = Sp::dim;
  Eigen::Matrix<double, D, 1> c = Eigen::Matrix<double, D, 1>::Zero();
  for (beamdem::index_t i = 0; i < ref.size(); ++i) c += ref.x.col(i).template cast<double>() / double(ref.size());
  for (beamdem::index_t i = 0; i < ref.size(); ++i) {
    const Eigen::Matrix<double, D, 1> r = ref.x.col(i).template cast<double>() - c;
    if constexpr (D == 2) {
      // the angle as the particle will hold it (rounded to S), and the positions turned by
      // exactly that angle: a rigid motion in S up to the rounding of the positions
      const S a = S(angle_2d);
      const Eigen::Rotation2D<double> Rd{double(a)};
      p.x.col(i) = (c + Rd * r).template cast<S>();
      p.set_orientation(i, typename Sp::orientation(a));
    } else {
      p.x.col(i) = (c + R3 * r).template cast<S>();
      const Eigen::Quaterniond q = R3 * ref.orientation_of(i).template cast<double>();
      p.set_orientation(i, Eigen::Quaternion<S>(Eigen::Matrix<S, 4, 1>((scale * q.coeffs()).template cast<S>())));
    }
  }
}

template <class Sp>
struct bonded_set {
  particles<Sp> p;
  std::vector<bond_pair> pairs;
};

/// A bonded pair, and a 3 x 3 (x 2) jittered cluster with diagonal bonds.
template <class Sp>
std::vector<bonded_set<Sp>> bonded_sets() {
  std::vector<bonded_set<Sp>> out;
  bonded_set<Sp> pair;
  pair.p.add(test::vec<Sp>(0, 0, 0), typename Sp::scalar(0.9e-3), 1500);
  pair.p.add(test::vec<Sp>(1.6e-3, 0.7e-3, -0.4e-3), typename Sp::scalar(1.0e-3), 1500);
  pair.pairs = {{0, 1}};
  out.push_back(pair);
  test::lattice_cluster<Sp> c(3, 3, 2, 2e-3, 1500, 11, 0.1, 1.5);
  out.push_back({c.p, c.pairs});
  return out;
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("orientation: a rigid motion of many whole turns, or a scaled quaternion, loads no bond",
                       "[core][orientation]", BEAMDEM_ALL_SPACES_AND_LAWS) {
  using Sp = space<D, S>;
  const double eps = std::numeric_limits<S>::epsilon();
  for (auto& set : bonded_sets<Sp>()) {
    if constexpr (D == 3) {
      // reference orientations that are not the identity, so the frames r_i matter
      for (beamdem::index_t i = 0; i < set.p.size(); ++i)
        set.p.set_orientation(i, test::turned<Sp>(0.3 + 0.7 * i, Eigen::Vector3d(1, 2 - i, 0.5)));
    }
    bond_forces<typename Lw::template law<Sp>> bf(Lw::template make<Sp>());
    bf.connect(set.p, set.pairs);
    // scale of the loads: a real bending deformation, particle 0 turned by 1e-3 rad
    const double theta = 1e-3;
    particles<Sp> bent = set.p;
    bent.set_orientation(0, typename Sp::orientation(bent.orientation_of(0) * test::turned<Sp>(theta)));
    const auto [f_bend, t_ref] = largest_loads(bent, bf);
    // and a real stretch: a uniform strain of 1e-3
    particles<Sp> stretched = set.p;
    test::strain(stretched, Eigen::Matrix<double, D, D>(theta * Eigen::Matrix<double, D, D>::Identity()));
    const double f_ref = std::max(f_bend, largest_loads(stretched, bf).first);
    REQUIRE(f_ref > 0);
    REQUIRE(t_ref > 0);
    // bound: the loads of a real deformation of 100 eps (a strain of 100 eps, an end
    // rotation of 100 eps rad). Rounding the moved positions strains a bond by about
    // eps |x - c| / L = 2 to 3 eps per end and coordinate, the stored angle or quaternion
    // adds eps, and a particle sums up to 8 bonds: 100 eps leaves a margin, while one
    // wrong turn (the bug this guards against) gives loads of order 1e3 f_ref.
    const double f_tol = 100 * eps / theta * f_ref, t_tol = 100 * eps / theta * t_ref;
    if constexpr (D == 2) {
      for (double turns : {5.0, 100.0, 1e4}) {
        const double angle = 2 * std::numbers::pi * turns + 0.3;
        particles<Sp> moved = set.p;
        move_rigidly(moved, set.p, angle, Eigen::Quaterniond::Identity(), 1);
        // the stored angle is wrapped into (-pi, pi] and is the same rotation
        for (beamdem::index_t i = 0; i < moved.size(); ++i) {
          const double a = double(moved.q(0, i));
          CHECK(a > -std::numbers::pi - 1e-6);
          CHECK(a <= std::numbers::pi + 1e-6);
          // the same rotation: the difference a multiple of 2 pi (in long double: 1e4 turns
          // of the double 2 pi would be off by 2.4e-12)
          const long double two_pi = 2.0L * std::numbers::pi_v<long double>;
          CHECK(double(std::abs(std::remainder((long double)a - (long double)S(angle), two_pi))) < 8 * eps);
        }
        const auto [f, t] = largest_loads(moved, bf);
        INFO("bonds " << set.pairs.size() << ", turns " << turns << ": |f| " << f << " N (bound " << f_tol << "), |t| " << t
                      << " N m (bound " << t_tol << ")");
        CHECK(f <= f_tol);
        CHECK(t <= t_tol);
      }
    } else {
      const Eigen::Quaterniond R(Eigen::AngleAxisd(2.2, Eigen::Vector3d(0.3, -1, 0.6).normalized()));
      for (double scale : {1.0, 2.0, 0.5, 1e-3}) {
        particles<Sp> moved = set.p;
        move_rigidly(moved, set.p, 0, R, scale);
        for (beamdem::index_t i = 0; i < moved.size(); ++i) CHECK(std::abs(double(moved.q.col(i).norm()) - 1) < 4 * eps);
        const auto [f, t] = largest_loads(moved, bf);
        INFO("bonds " << set.pairs.size() << ", quaternion scale " << scale << ": |f| " << f << " N (bound " << f_tol
                      << "), |t| " << t << " N m (bound " << t_tol << ")");
        CHECK(f <= f_tol);
        CHECK(t <= t_tol);
      }
    }
  }
}

TEMPLATE_TEST_CASE_SIG("orientation: a zero or non-finite orientation is refused with the particle and the value",
                       "[core][orientation][errors]", BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
  particles<Sp> p;
  for (int i = 0; i < 4; ++i) p.add(test::vec<Sp>(i, 0, 0), S(0.4), 1500);
  const S nan = std::numeric_limits<S>::quiet_NaN(), inf = std::numeric_limits<S>::infinity();
  if constexpr (D == 2) {
    CHECK_THROWS_WITH(p.set_orientation(2, typename Sp::orientation(nan)),
                      Catch::Contains("particle 2 angle = nan rad must be finite"));
    CHECK_THROWS_WITH(p.set_orientation(3, typename Sp::orientation(-inf)), Catch::Contains("particle 3 angle = -inf"));
  } else {
    CHECK_THROWS_WITH(p.set_orientation(2, typename Sp::orientation(0, 0, 0, 0)),
                      Catch::Contains("particle 2 orientation quaternion (w, x, y, z) = (0, 0, 0, 0)") &&
                          Catch::Contains("must be finite and non-zero"));
    CHECK_THROWS_WITH(p.set_orientation(3, typename Sp::orientation(1, nan, 0, 0)),
                      Catch::Contains("particle 3 orientation quaternion (w, x, y, z) = (1, nan, 0, 0)"));
    CHECK_THROWS_WITH(p.set_orientation(1, typename Sp::orientation(inf, 0, 0, 0)), Catch::Contains("(inf, 0, 0, 0)"));
    // a tiny but non-zero multiple is still a rotation: normalised, not refused
    p.set_orientation(0, typename Sp::orientation(S(1e-30), 0, S(1e-30), 0));
    CHECK(std::abs(double(p.q(3, 0)) - std::sqrt(0.5)) < 1e-6);
    CHECK(std::abs(double(p.q(1, 0)) - std::sqrt(0.5)) < 1e-6);
  }
  CHECK_THROWS_WITH(p.set_orientation(4, particles<Sp>::identity()), Catch::Contains("particle index i = 4"));
  // the refused values left the stored orientations untouched
  for (beamdem::index_t i = 1; i < p.size(); ++i) CHECK(p.q.col(i) == to_coeffs(particles<Sp>::identity()));
}

TEMPLATE_TEST_CASE("wrap_angle: exact to the argument's precision for any number of turns", "[core][orientation]", float,
                   double) {
  using S = TestType;
  const double eps = std::numeric_limits<S>::epsilon();
  for (double turns : {0.0, 0.4, 1.0, 1.49, 5.0, 100.0, 1e4, 1e6}) {
    for (double off : {-3.0, -0.5, 0.25, 3.1}) {
      const S a = S(2 * std::numbers::pi * turns + off);
      const S w = wrap_angle(a);
      // exact reference: the rounded argument reduced in long double
      const long double two_pi = 2.0L * std::numbers::pi_v<long double>;
      const double expect = double(std::remainder((long double)a, two_pi));
      INFO("turns " << turns << ", offset " << off << ": wrapped " << w << ", expected " << expect);
      CHECK(double(w) > -std::numbers::pi_v<S>);
      CHECK(double(w) <= std::numbers::pi_v<S>);
      CHECK(std::abs(double(w) - expect) <= 2 * eps);
    }
  }
}
