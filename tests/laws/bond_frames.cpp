// Frame properties of both bond laws (the cohesive beam and the parallel bond, whose
// measures share laws/bond_frames.hpp): objectivity under large rigid motions, load
// balance of every bond, and the 3D law confined to a plane equals the 2D law.
#include "beam_fixtures.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <utility>

using namespace beamdem;

namespace {

template <class Sp, class Lw>
using law_of = typename Lw::template law<Sp>;
template <class Sp, class Lw>
using law_scene = scene<Sp, bond_forces<law_of<Sp, Lw>>>;

/// A bonded random cluster, then pre-loaded by random displacements and rotations of
/// the order of 1e-3 (strains) and 1e-2 rad.
template <class Sp, class Lw>
law_scene<Sp, Lw> loaded_cluster(unsigned seed, bool preload = true) {
  using S = typename Sp::scalar;
  test::lattice_cluster<Sp> c(5, 4, 3, 2e-3, 1500, seed, 0.15);
  law_scene<Sp, Lw> s{c.p, bond_forces<law_of<Sp, Lw>>(Lw::template make<Sp>())};
  s.template get<bond_forces<law_of<Sp, Lw>>>().connect(s.p, c.pairs);
  std::mt19937_64 gen(seed + 1);
  std::normal_distribution<double> g(0.0, 1.0);
  if (preload)
    for (beamdem::index_t i = 0; i < s.p.size(); ++i) {
      for (int d = 0; d < Sp::dim; ++d) s.p.x(d, i) += S(2e-6 * g(gen));
      const Eigen::Vector3d axis(g(gen), g(gen), g(gen));
      s.p.set_orientation(i, test::turned<Sp>(1e-2 * g(gen), axis));
    }
  s.compute_forces();
  return s;
}

/// Random rigid rotation (angle up to pi) of the given space.
template <class Sp>
typename Sp::orientation random_rotation(std::mt19937_64& gen, double angle) {
  std::normal_distribution<double> g(0.0, 1.0);
  return test::turned<Sp>(angle, Eigen::Vector3d(g(gen), g(gen), g(gen)));
}

template <class Scene>
double max_load(const Scene& s) {
  double m = 0;
  for (const auto& l : std::get<0>(s.effects).b.load)
    m = std::max({m, double(l.f.norm()), double(l.mi.norm()) / 1e-3, double(l.mj.norm()) / 1e-3});
  return m;
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("bond laws: objectivity under large rigid rotations and translations", "[laws]",
                       BEAMDEM_DIMS_AND_LAWS) {
  using Sp = space<D, double>;
  std::mt19937_64 gen(42);
  for (double angle : {0.3, 1.0, 2.0, 3.0, std::numbers::pi}) {
    auto s = loaded_cluster<Sp, Lw>(7);
    const auto Q = random_rotation<Sp>(gen, angle);
    const typename Sp::vector T = test::vec<Sp>(0.37, -1.2, 0.8);
    auto r = s;
    for (beamdem::index_t i = 0; i < r.p.size(); ++i) {
      r.p.x.col(i) = rotate(Q, typename Sp::vector(s.p.x.col(i))) + T;
      r.p.set_orientation(i, Q * s.p.orientation_of(i));
    }
    r.compute_forces();
    const auto& L0 = s.template get<bond_forces<law_of<Sp, Lw>>>().b.load;
    const auto& L1 = r.template get<bond_forces<law_of<Sp, Lw>>>().b.load;
    const double scale = max_load(s);
    REQUIRE(scale > 0);
    double worst = 0;
    const Eigen::Matrix<double, D, D> Rm = matrix(Q);
    for (std::size_t k = 0; k < L0.size(); ++k) {
      worst = std::max(worst, (L1[k].f - Rm * L0[k].f).norm() / scale);
      if constexpr (D == 3) {
        worst = std::max(worst, (L1[k].mi - Rm * L0[k].mi).norm() / 1e-3 / scale);
        worst = std::max(worst, (L1[k].mj - Rm * L0[k].mj).norm() / 1e-3 / scale);
      } else {
        worst = std::max(worst, std::abs(L1[k].mi(0) - L0[k].mi(0)) / 1e-3 / scale);
        worst = std::max(worst, std::abs(L1[k].mj(0) - L0[k].mj(0)) / 1e-3 / scale);
      }
    }
    INFO("rotation angle " << angle << ", worst relative load difference " << worst);
    CHECK(worst < 1e-9);
  }
}

TEMPLATE_TEST_CASE_SIG("bond laws: an unloaded cluster rotated rigidly carries no load", "[laws]",
                       BEAMDEM_DIMS_AND_LAWS) {
  using Sp = space<D, double>;
  std::mt19937_64 gen(3);
  auto s = loaded_cluster<Sp, Lw>(11, false);
  // the load of a unit strain sets the scale of "zero"
  const auto& bf = s.template get<bond_forces<law_of<Sp, Lw>>>();
  const double unit = law_of<Sp, Lw>::stiffness(bf.b.state[0]).axial * bf.b.state[0].L0;
  REQUIRE(s.p.f.norm() < 1e-12 * unit);
  for (double angle : {0.5, 2.5, std::numbers::pi}) {
    const auto Q = random_rotation<Sp>(gen, angle);
    auto r = s;
    for (beamdem::index_t i = 0; i < r.p.size(); ++i) {
      r.p.x.col(i) = rotate(Q, typename Sp::vector(s.p.x.col(i))) + test::vec<Sp>(1, 2, 3);
      r.p.set_orientation(i, Q * s.p.orientation_of(i));
    }
    r.compute_forces();
    CHECK(r.p.f.norm() < 1e-9 * unit);
    CHECK(r.p.t.norm() < 1e-9 * unit * 1e-3);
  }
}

TEMPLATE_TEST_CASE_SIG("bond laws: every bond has zero net force and zero net moment", "[laws]",
                       BEAMDEM_ALL_SPACES_AND_LAWS) {
  using Sp = space<D, S>;
  auto s = loaded_cluster<Sp, Lw>(5);
  const auto& bf = s.template get<bond_forces<law_of<Sp, Lw>>>();
  const double scale = max_load(s);
  const auto P = test::vec<Sp>(0.3, -0.7, 0.2);  // any point
  double worst = 0;
  for (beamdem::index_t k = 0; k < bf.b.size(); ++k) {
    const auto [i, j] = bf.b.ends[static_cast<std::size_t>(k)];
    const auto& l = bf.b.load[static_cast<std::size_t>(k)];
    using V = typename Sp::vector;
    // force: +f on j and -f on i by construction; moment about P of all loads
    const typename Sp::angular M = l.mi + l.mj + cross(V(s.p.x.col(j) - P), V(l.f)) - cross(V(s.p.x.col(i) - P), V(l.f));
    worst = std::max(worst, double(M.norm()) / 1e-3 / scale);
  }
  // about a point 1 m away the two lever-arm terms are 1e3 times the loads: allow their rounding
  CHECK(worst < (sizeof(S) == 4 ? 1e-2 : 1e-10));
  // and the particle sums: total force and moment about the origin of the whole cluster vanish
  typename Sp::vector F = Sp::vector::Zero();
  typename Sp::angular M = Sp::angular::Zero();
  for (beamdem::index_t i = 0; i < s.p.size(); ++i) {
    F += s.p.f.col(i);
    M += s.p.t.col(i) + cross(typename Sp::vector(s.p.x.col(i)), typename Sp::vector(s.p.f.col(i)));
  }
  CHECK(double(F.norm()) < test::tight<S>() * 1e-2 * scale);
  CHECK(double(M.norm()) < test::tight<S>() * 1e-2 * scale * 1e-3);
}

TEMPLATE_TEST_CASE("bond laws: the 3D law confined to the xy plane is the 2D law", "[laws]",
                   (std::pair<float, test::beam_law>), (std::pair<double, test::beam_law>),
                   (std::pair<float, test::bpm_law>), (std::pair<double, test::bpm_law>)) {
  using S = typename TestType::first_type;
  using Lw = typename TestType::second_type;
  using S2 = space<2, S>;
  using S3 = space<3, S>;
  test::lattice_cluster<S2> c(6, 5, 1, 2e-3, 1500, 9, 0.2);
  law_scene<S2, Lw> a{c.p, bond_forces<law_of<S2, Lw>>(Lw::template make<S2>())};
  particles<S3> p3;
  p3.resize(c.p.size());
  for (beamdem::index_t i = 0; i < c.p.size(); ++i)
    p3.set(i, typename S3::vector(c.p.x(0, i), c.p.x(1, i), S(0)), c.p.radius(i), S(1500));
  law_scene<S3, Lw> b{p3, bond_forces<law_of<S3, Lw>>(Lw::template make<S3>())};
  a.template get<bond_forces<law_of<S2, Lw>>>().connect(a.p, c.pairs);
  b.template get<bond_forces<law_of<S3, Lw>>>().connect(b.p, c.pairs);
  std::mt19937_64 gen(1);
  std::normal_distribution<double> g(0.0, 1.0);
  for (beamdem::index_t i = 0; i < a.p.size(); ++i) {
    const S dx = S(2e-6 * g(gen)), dy = S(2e-6 * g(gen)), th = S(1e-2 * g(gen));
    a.p.x(0, i) += dx;
    a.p.x(1, i) += dy;
    b.p.x(0, i) += dx;
    b.p.x(1, i) += dy;
    a.p.set_orientation(i, test::turned<S2>(th));
    b.p.set_orientation(i, test::turned<S3>(th));
  }
  a.compute_forces();
  b.compute_forces();
  const double fs = a.p.f.template cast<double>().cwiseAbs().maxCoeff();
  const double ts = a.p.t.template cast<double>().cwiseAbs().maxCoeff();
  const double tol = sizeof(S) == 4 ? 1e-3 : 1e-9;
  for (beamdem::index_t i = 0; i < a.p.size(); ++i) {
    CHECK(std::abs(double(a.p.f(0, i) - b.p.f(0, i))) < tol * fs);
    CHECK(std::abs(double(a.p.f(1, i) - b.p.f(1, i))) < tol * fs);
    CHECK(std::abs(double(b.p.f(2, i))) < tol * fs);
    CHECK(std::abs(double(a.p.t(0, i) - b.p.t(2, i))) < tol * ts);
    CHECK(std::abs(double(b.p.t(0, i))) + std::abs(double(b.p.t(1, i))) < tol * ts);
  }
  CHECK(std::abs(double(a.stored_energy() - b.stored_energy())) < tol * double(a.stored_energy()));
}
