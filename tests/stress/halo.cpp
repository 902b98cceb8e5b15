// Halo stress estimator: exact clipped volumes (tablet, box, polygon prism), the imposed
// stress of a homogeneously strained bonded body (interior and next to the rim, the hole
// and the faces) and of a uniform field in a box (at its corners, edges and faces), O(N)
// sums against a brute-force scan, and errors for bad halos and probes.
#include "beam_fixtures.hpp"

#include <beamdem/packing/prism.hpp>
#include "lattice_fixtures.hpp"
#include "test_support.hpp"

#include <beamdem/analytic/brazilian_disc.hpp>
#include <beamdem/core/cell_grid.hpp>
#include <beamdem/stress/halo.hpp>
#include <beamdem/stress/zhou.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <type_traits>
#include <vector>

using namespace beamdem;
using test::lattice_stress;
using test::strain;

TEST_CASE("halo: circle overlap areas are exact", "[stress][halo]") {
  const double pi = std::numbers::pi;
  CHECK(circle_overlap_area(3.0, 1.0, 2.0) == 0.0);             // touching from outside
  CHECK(circle_overlap_area(0.5, 1.0, 2.0) == Approx(pi));       // small inside big
  CHECK(circle_overlap_area(1.0, 1.0, 2.0) == Approx(pi));       // internally tangent
  // two unit circles at distance 1: 2 pi / 3 - sqrt(3) / 2
  CHECK(circle_overlap_area(1.0, 1.0, 1.0) == Approx(2 * pi / 3 - std::sqrt(3.0) / 2).epsilon(1e-14));
  // against a fine midpoint-rule integration of the lens
  std::mt19937_64 g(3);
  std::uniform_real_distribution<double> u(0.1, 2.0);
  for (int t = 0; t < 20; ++t) {
    const double r1 = u(g), r2 = u(g), d = u(g) * 1.5;
    const int n = 20000;
    double A = 0;
    const double x0 = -r1, dx = 2 * r1 / n;
    for (int k = 0; k < n; ++k) {  // strips of circle 1, intersected with circle 2 (exact chords)
      const double x = x0 + (k + 0.5) * dx;
      const double h1 = std::sqrt(std::max(0.0, r1 * r1 - x * x));
      const double q = r2 * r2 - (x - d) * (x - d);
      if (q <= 0) continue;
      const double h2 = std::sqrt(q);
      A += std::max(0.0, std::min(h1, h2) - std::max(-h1, -h2)) * dx;
    }
    INFO("r1 " << r1 << " r2 " << r2 << " d " << d);
    CHECK(circle_overlap_area(d, r1, r2) == Approx(A).epsilon(1e-4).margin(1e-9));
  }
}

TEST_CASE("halo: clipped areas match the analytic halo quadrature", "[stress][halo]") {
  // analytic::halo_average integrates 1 over (halo disc) /\ (disc R) \ (hole a) by
  // adaptive quadrature: an independent computation of the same area.
  const double R = 1.0, a = 0.3, Rh = 0.12;
  auto one = [](double, double) { return analytic::plane_stress<double>{1, 1, 0}; };
  for (const auto& c : std::vector<std::array<double, 2>>{{0.0, 0.0}, {0.95, 0.0}, {0.0, 0.31}, {0.3, 0.0}, {0.7, 0.69}, {-0.2, -0.25}}) {
    const double rc = std::hypot(c[0], c[1]);
    const double aa = rc < a ? 0.0 : a;  // the centre test point lies in the hole only for a = 0
    const auto m = analytic::halo_average(one, analytic::disc_body<double>{R, aa}, c[0], c[1], Rh, 1.0, 1e-12);
    INFO("centre (" << c[0] << ", " << c[1] << ")");
    CHECK(halo_clipped_area(c[0], c[1], Rh, R, aa) == Approx(m.area).epsilon(1e-9));
  }
}

namespace {

/// A square (cubic) lattice of equal spheres, spacing s, cut to the tablet: every site
/// whose Voronoi cell (cube of edge s, volume s^D per particle) has its centre in the body,
/// so that the cells tile the body up to a staircase whose area error averages out (the
/// midpoint rule); h is a multiple of s so the faces are tiled exactly. Bonds to the
/// neighbours closer than 1.5 s (axes and face diagonals).
template <class Sp>
struct lattice_tablet {
  particles<Sp> p;
  std::vector<bond_pair> pairs;
  lattice_tablet(double R, double h, double a, double s) {
    constexpr int D = Sp::dim;
    const int n = static_cast<int>(std::ceil(R / s)) + 1;
    const int nz = D == 3 ? static_cast<int>(std::ceil(h / (2 * s))) + 1 : 0;
    std::vector<typename Sp::vector> xs;
    for (int k = -nz; k <= nz; ++k)
      for (int j = -n; j <= n; ++j)
        for (int i = -n; i <= n; ++i) {
          // lattice offset by s/2 so that cells, not centres, meet the axes
          const double x = (i + 0.5) * s, y = (j + 0.5) * s, z = (k + 0.5) * s;
          const double r = std::hypot(x, y);
          if (r > R || r < a) continue;
          if (D == 3 && std::abs(z) > h / 2) continue;
          xs.push_back(test::vec<Sp>(x, y, z));
        }
    p.resize(static_cast<beamdem::index_t>(xs.size()));
    for (beamdem::index_t q = 0; q < p.size(); ++q) p.set(q, xs[static_cast<std::size_t>(q)], typename Sp::scalar(0.45 * s), 1500);
    cell_grid<Sp> grid(p.x, typename Sp::scalar(1.5 * s));
    for (beamdem::index_t q = 0; q < p.size(); ++q)
      grid.for_each_within(p.x.col(q), typename Sp::scalar(1.5 * s), [&](beamdem::index_t o, auto) {
        if (o > q) pairs.push_back({q, o});
      });
  }
};

template <class Sp>
void check_homogeneous(double R, double h, double a, double s, double Rh, double hh) {
  constexpr int D = Sp::dim;
  using law = cohesive_beam<Sp>;
  lattice_tablet<Sp> t(R, h, a, s);
  const law l(typename Sp::scalar(2.469e9), typename Sp::scalar(0.5));
  bonds<Sp, law> b;
  b.add_all(l, t.p, t.pairs);
  Eigen::Matrix<double, D, D> eps = Eigen::Matrix<double, D, D>::Zero();
  eps(0, 0) = -1e-5, eps(1, 1) = 0.4e-5, eps(0, 1) = eps(1, 0) = 0.3e-5;
  if constexpr (D == 3) eps(2, 2) = 0.2e-5, eps(1, 2) = eps(2, 1) = -0.2e-5;
  strain(t.p, eps);
  // 2D: the estimator divides areas by the thickness h as well
  const stress_tensor<D> target = lattice_stress<Sp>(l, s, eps) / (D == 2 ? h : 1.0);
  const double scale = target.norm();
  const auto M = zhou_tensors(t.p, b);
  cylinder<Sp> body = [&] {
    if constexpr (D == 3) return cylinder<Sp>(typename Sp::scalar(R), typename Sp::scalar(h), typename Sp::scalar(a / R));
    else return cylinder<Sp>(typename Sp::scalar(R), typename Sp::scalar(a / R));
  }();
  const halo_estimator<Sp> est(body, {Rh, hh}, t.p, M, h);
  const auto all = est.at_particles(t.p);
  double worst_in = 0, worst_edge = 0;
  int n_in = 0, n_edge = 0;
  std::vector<double> edge_errors;
  for (beamdem::index_t i = 0; i < t.p.size(); ++i) {
    const double r = std::hypot(double(t.p.x(0, i)), double(t.p.x(1, i)));
    double clear = std::min(R - r, a > 0 ? r - a : 1e300);
    double zclear = D == 3 ? h / 2 - std::abs(double(t.p.x(D - 1, i))) : 1e300;
    const double err = (all[static_cast<std::size_t>(i)].stress - target).norm() / scale;
    const bool interior = clear > Rh + s && zclear > hh / 2 + s;
    if (interior) worst_in = std::max(worst_in, err), ++n_in;
    else worst_edge = std::max(worst_edge, err), ++n_edge, edge_errors.push_back(err);
  }
  std::sort(edge_errors.begin(), edge_errors.end());
  const double edge95 = edge_errors.empty() ? 0 : edge_errors[edge_errors.size() * 95 / 100];
  INFO(D << "D lattice: " << t.p.size() << " particles, " << n_in << " interior / " << n_edge
          << " boundary halos; worst relative error " << worst_in << " interior, " << worst_edge
          << " boundary (95th percentile " << edge95 << ")");
  CHECK(n_in > 0);
  CHECK(n_edge > 0);
  CHECK(worst_in < 0.02);
  // next to the rim, the hole and the faces: 95 % of the halos within 5 %; the worst are
  // halos on the corners of the lattice's staircase cut, where the cells do not tile the body
  CHECK(edge95 < 0.05);
  CHECK(worst_edge < 0.10);
}

}  // namespace

TEST_CASE("halo: imposed stress of a homogeneously strained disc with a hole (2D)", "[stress][halo]") {
  using Sp = space<2, double>;
  check_homogeneous<Sp>(1.0, 0.1, 0.25, 1.0 / 60, 0.25, 0);
}

TEST_CASE("halo: imposed stress of a homogeneously strained tablet with a hole (3D)", "[stress][halo]") {
  using Sp = space<3, double>;
  check_homogeneous<Sp>(1.5, 1.2, 0.3, 1.0 / 30, 12.5 / 30, 17.0 / 30);
}

TEST_CASE("halo: the column sums equal a brute-force scan", "[stress][halo]") {
  using Sp = space<3, double>;
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> u(-1, 1);
  particles<Sp> p;
  const double R = 1, h = 0.6, a = 0.2;
  std::vector<Sp::vector> xs;
  while (xs.size() < 4000) {
    const Sp::vector x(u(g), u(g), 0.3 * u(g));
    const double r = std::hypot(x(0), x(1));
    if (r < R && r > a) xs.push_back(x);
  }
  p.resize(static_cast<beamdem::index_t>(xs.size()));
  std::vector<stress_tensor<3>> M(xs.size());
  for (beamdem::index_t i = 0; i < p.size(); ++i) {
    p.set(i, xs[static_cast<std::size_t>(i)], 0.01, 1000);
    Eigen::Matrix3d m = Eigen::Matrix3d::Random();
    M[static_cast<std::size_t>(i)] = (m + m.transpose()) / 2;
  }
  const cylinder<Sp> body(R, h, a / R);
  const double Rh = 0.17, hh = 0.25;
  const halo_estimator<Sp> est(body, {Rh, hh}, p, M);
  for (const auto& c : std::vector<Sp::vector>{{0.5, 0.1, 0.0}, {0.9, -0.3, 0.28}, {0.0, 0.2, -0.3}, {-0.61, 0.55, 0.1}}) {
    stress_tensor<3> sum = stress_tensor<3>::Zero();
    beamdem::index_t n = 0;
    for (beamdem::index_t i = 0; i < p.size(); ++i)
      if (std::hypot(p.x(0, i) - c(0), p.x(1, i) - c(1)) <= Rh && std::abs(p.x(2, i) - c(2)) <= hh / 2)
        sum += M[static_cast<std::size_t>(i)], ++n;
    const auto v = est.at(c);
    const double H = std::min(c(2) + hh / 2, h / 2) - std::max(c(2) - hh / 2, -h / 2);
    CHECK(v.count == n);
    CHECK(v.volume == Approx(halo_clipped_area(c(0), c(1), Rh, R, a) * H).epsilon(1e-12));
    CHECK((v.stress * v.volume - sum).norm() < 1e-10 * (1 + sum.norm()));
  }
}

TEST_CASE("halo: bad halos and probes are errors", "[stress][halo][errors]") {
  using Sp3 = space<3, double>;
  using Sp2 = space<2, double>;
  particles<Sp3> p3;
  p3.add(Sp3::vector(0.5, 0, 0), 0.01, 1000);
  std::vector<stress_tensor<3>> M3(1, stress_tensor<3>::Identity());
  const cylinder<Sp3> tab(1.0, 0.5, 0.2);
  CHECK_THROWS_WITH(halo_estimator<Sp3>(tab, {1.2, 0.4}, p3, M3), Catch::Contains("not smaller than the body radius"));
  CHECK_THROWS_WITH(halo_estimator<Sp3>(tab, {0.1, 0.6}, p3, M3), Catch::Contains("exceeds the body height"));
  CHECK_THROWS_WITH(halo_estimator<Sp3>(tab, {0.0, 0.4}, p3, M3), Catch::Contains("R_h"));
  const halo_estimator<Sp3> e3(tab, {0.1, 0.4}, p3, M3);
  CHECK_THROWS_WITH(e3.at(Sp3::vector(1.1, 0, 0)), Catch::Contains("lies outside the body"));
  CHECK_THROWS_WITH(e3.at(Sp3::vector(0.1, 0, 0)), Catch::Contains("lies outside the body"));  // in the hole
  CHECK_THROWS_WITH(e3.at(Sp3::vector(0.5, 0, 0.3)), Catch::Contains("lies outside the body"));
  CHECK_NOTHROW(e3.at(Sp3::vector(0.2, 0, 0.25)));  // on the hole edge and the top face
  particles<Sp2> p2;
  p2.add(Sp2::vector(0.5, 0), 0.01, 1000);
  const disc<double> d(1.0);
  CHECK_THROWS_WITH(halo_estimator<Sp2>(d, {0.1, 0}, p2, std::vector<stress_tensor<2>>{}), Catch::Contains("Zhou tensors for 1 particles"));
  const halo_estimator<Sp2> e2(d, {0.1, 0}, p2, std::vector<stress_tensor<2>>(1, stress_tensor<2>::Identity()), 0.02);
  CHECK_THROWS_WITH(e2.at(Sp2::vector(0.8, 0.7)), Catch::Contains("lies outside the body"));
  // a particle set with a point outside the body is refused too
  particles<Sp2> out;
  out.add(Sp2::vector(1.5, 0), 0.01, 1000);
  CHECK_THROWS_WITH(e2.at_particles(out), Catch::Contains("lies outside the body"));
}

// ----------------------------------------------------------------- other bodies

namespace {

/// Area and moments of disc(c, R_h) /\ {inside(x, y)} about c, midpoint rule on n x n.
template <class Inside>
clipped_moments grid_clip(double cx, double cy, double Rh, Inside inside, int n) {
  clipped_moments m;
  const double h = 2 * Rh / n, dA = h * h;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double ex = -Rh + (i + 0.5) * h, ey = -Rh + (j + 0.5) * h;
      if (ex * ex + ey * ey > Rh * Rh || !inside(cx + ex, cy + ey)) continue;
      m.area += dA;
      m.first += dA * Eigen::Vector2d(ex, ey);
      m.second += dA * (Eigen::Matrix2d() << ex * ex, ex * ey, ex * ey, ey * ey).finished();
    }
  return m;
}

template <class Sp>
typename Sp::vector pt(double x, double y, double z = 0) {
  return test::vec<Sp>(x, y, z);
}

template <class Sp>
box<Sp> make_box(double x0, double y0, double z0, double x1, double y1, double z1) {
  return box<Sp>(pt<Sp>(x0, y0, z0), pt<Sp>(x1, y1, z1));
}

/// One particle and its tensor: estimators built only for their clipped volumes.
template <class Sp>
struct one_particle {
  particles<Sp> p;
  std::vector<stress_tensor<Sp::dim>> M;
  explicit one_particle(const typename Sp::vector& x) : M(1, stress_tensor<Sp::dim>::Identity()) {
    p.add(x, typename Sp::scalar(0.01), typename Sp::scalar(1000));
  }
};

/// An L-shaped (non-convex) polygon with a square hole, in the Boost default orientation
/// (clockwise outer ring) or reversed; and its point-in-body test.
polygon<double> notched_plate(bool reversed) {
  polygon<double> g;
  for (auto [x, y] : {std::pair{0., 0.}, {0., 2.}, {1., 2.}, {1., 1.}, {2., 1.}, {2., 0.}, {0., 0.}}) g.outer().push_back({x, y});
  auto& hole = g.inners().emplace_back();
  for (auto [x, y] : {std::pair{0.3, 0.3}, {0.7, 0.3}, {0.7, 0.7}, {0.3, 0.7}, {0.3, 0.3}}) hole.push_back({x, y});
  if (reversed) {
    std::reverse(g.outer().begin(), g.outer().end());
    std::reverse(hole.begin(), hole.end());
  }
  return g;
}
bool in_notched_plate(double x, double y) {
  const bool outer = x >= 0 && y >= 0 && x <= 2 && y <= 2 && !(x > 1 && y > 1);
  const bool hole = x > 0.3 && x < 0.7 && y > 0.3 && y < 0.7;
  return outer && !hole;
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("halo: a halo clipped to a box has the closed-form volume", "[stress][halo][box]",
                       BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
  const double pi = std::numbers::pi, r = 0.25;
  // box [0, 2] x [0, 1] (x [-0.5, 0.5] in 3D)
  const box<Sp> b = make_box<Sp>(0, 0, -0.5, 2, 1, 0.5);
  const halo_clip<box<Sp>> clip(b);
  // the float spaces store the box in float: its corners 0, 1, 2 are exact all the same
  CHECK(clip.area(1.0, 0.5, r) == Approx(pi * r * r).epsilon(1e-14));      // inside
  CHECK(clip.area(0.0, 0.0, r) == Approx(pi * r * r / 4).epsilon(1e-14));  // on a corner
  CHECK(clip.area(2.0, 1.0, r) == Approx(pi * r * r / 4).epsilon(1e-14));
  CHECK(clip.area(1.0, 0.0, r) == Approx(pi * r * r / 2).epsilon(1e-14));  // on an edge
  CHECK(clip.area(2.0, 0.5, r) == Approx(pi * r * r / 2).epsilon(1e-14));
  CHECK(clip.area(1.0, 0.5, 3.0) == Approx(2.0).epsilon(1e-14));           // covers the box
  CHECK(clip.area(0.3, 0.8, 5.0) == Approx(2.0).epsilon(1e-14));
  CHECK(std::abs(clip.area(-1.0, 0.5, r)) <= 1e-14 * pi * r * r);  // far outside: the edges' terms cancel to round-off
  // a disc over one edge, its centre d inside: the circular segment cut off is missing
  const double d = 0.1, seg = r * r * std::acos(d / r) - d * std::sqrt(r * r - d * d);
  CHECK(clip.area(1.0, d, r) == Approx(pi * r * r - seg).epsilon(1e-13));
  CHECK(halo_clipped_area(b, 0.0, 0.0, r) == clip.area(0.0, 0.0, r));
  // the estimator's volume: the area times the height overlap (2D: the thickness)
  const one_particle<Sp> one(pt<Sp>(1, 0.5, 0));
  const double hh = 0.4, t = 0.03;
  const halo_estimator<Sp, box<Sp>> est(b, {r, hh}, one.p, one.M, t);
  const double H_mid = D == 3 ? hh : t, H_face = D == 3 ? hh / 2 : t;
  CHECK(est.clipped_volume(pt<Sp>(1, 0.5, 0)) == Approx(pi * r * r * H_mid).epsilon(1e-13));
  CHECK(est.clipped_volume(pt<Sp>(0, 0, 0)) == Approx(pi * r * r / 4 * H_mid).epsilon(1e-13));
  CHECK(est.clipped_volume(pt<Sp>(1, 1, 0)) == Approx(pi * r * r / 2 * H_mid).epsilon(1e-13));
  // 3D: on the top face too (a box corner: an eighth of the halo)
  CHECK(est.clipped_volume(pt<Sp>(2, 1, 0.5)) == Approx(pi * r * r / 4 * H_face).epsilon(1e-13));
  CHECK(est.clipped_volume(pt<Sp>(1, 0.5, -0.5)) == Approx(pi * r * r * H_face).epsilon(1e-13));
  // moments: exact, against a fine grid
  for (const auto& c : std::vector<std::array<double, 2>>{{0.0, 0.0}, {0.1, 0.93}, {1.0, 0.05}, {1.9, 0.5}}) {
    const clipped_moments m = clip.moments(c[0], c[1], r);
    const clipped_moments g = grid_clip(c[0], c[1], r, [](double x, double y) { return x >= 0 && x <= 2 && y >= 0 && y <= 1; }, 1000);
    INFO("c = (" << c[0] << ", " << c[1] << ")");
    CHECK(m.area == Approx(clip.area(c[0], c[1], r)).epsilon(1e-14));
    CHECK(m.area == Approx(g.area).epsilon(1e-3));
    CHECK((m.first - g.first).norm() / std::pow(r, 3) < 1e-3);
    CHECK((m.second - g.second).norm() / std::pow(r, 4) < 1e-3);
  }
  // a halo inside the box: the disc's own moments
  const clipped_moments in = clip.moments(1.0, 0.5, r);
  CHECK(in.first.norm() < 1e-15);
  CHECK(in.second(0, 0) == Approx(pi * std::pow(r, 4) / 4).epsilon(1e-13));
  CHECK(in.second(1, 1) == Approx(pi * std::pow(r, 4) / 4).epsilon(1e-13));
  CHECK(std::abs(in.second(0, 1)) < 1e-15);
}

TEMPLATE_TEST_CASE_SIG("halo: a halo clipped to a polygon prism matches grid integration and the box",
                       "[stress][halo][prism]", BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
  const auto make = [](const polygon<double>& g) {
    if constexpr (D == 3) return prism<Sp>(g, S(1));
    else return prism<Sp>(g);
  };
  // a square polygon reads as the box, to rounding
  polygon<double> sq;
  for (auto [x, y] : {std::pair{0., 0.}, {0., 1.}, {1., 1.}, {1., 0.}, {0., 0.}}) sq.outer().push_back({x, y});
  const halo_clip<prism<Sp>> csq(make(sq));
  const halo_clip<box<Sp>> cbox(make_box<Sp>(0, 0, -0.5, 1, 1, 0.5));
  std::mt19937_64 g(17);
  std::uniform_real_distribution<double> u(-0.2, 1.2), ur(0.05, 0.8);
  for (int k = 0; k < 50; ++k) {
    const double cx = u(g), cy = u(g), r = ur(g);
    CHECK(std::abs(csq.area(cx, cy, r) - cbox.area(cx, cy, r)) <= 1e-12 * r * r);
    const clipped_moments a = csq.moments(cx, cy, r), b = cbox.moments(cx, cy, r);
    CHECK((a.first - b.first).norm() <= 1e-12 * r * r * r);
    CHECK((a.second - b.second).norm() <= 1e-12 * r * r * r * r);
  }
  // a non-convex polygon with a hole, in either ring orientation, against a fine grid
  const halo_clip<prism<Sp>> plate(make(notched_plate(false))), reversed(make(notched_plate(true)));
  std::uniform_real_distribution<double> uc(-0.1, 2.1);
  int tried = 0;
  while (tried < 12) {
    const double cx = uc(g), cy = uc(g), r = 0.1 + 0.3 * ur(g);
    if (!in_notched_plate(cx, cy)) continue;
    ++tried;
    const clipped_moments m = plate.moments(cx, cy, r);
    const clipped_moments ref = grid_clip(cx, cy, r, in_notched_plate, 1500);
    INFO("c = (" << cx << ", " << cy << "), R_h = " << r);
    CHECK(m.area == Approx(ref.area).epsilon(1e-3));
    CHECK(plate.area(cx, cy, r) == Approx(m.area).epsilon(1e-13));
    CHECK(reversed.area(cx, cy, r) == Approx(m.area).epsilon(1e-13));
    CHECK((m.first - ref.first).norm() / std::pow(r, 3) < 1e-3);
    CHECK((m.second - ref.second).norm() / std::pow(r, 4) < 1e-3);
  }
  // closed forms on the polygon: the re-entrant corner (1, 1) sees three quarters of the
  // disc, the hole's corner (0.3, 0.3) three quarters, an edge half, a disc covering all the
  // area (the float spaces store 0.3 and 0.7 rounded to float)
  const double pi = std::numbers::pi, r = 0.2, tol = std::is_same_v<S, float> ? 1e-6 : 1e-13;
  CHECK(plate.area(1.0, 1.0, r) == Approx(3 * pi * r * r / 4).epsilon(1e-13));
  CHECK(plate.area(double(S(0.3)), double(S(0.3)), 0.1) == Approx(3 * pi * 0.01 / 4).epsilon(1e-13));
  CHECK(plate.area(1.5, 0.0, r) == Approx(pi * r * r / 2).epsilon(1e-13));
  CHECK(plate.area(1.0, 1.0, 3.0) == Approx(3 - 0.16).epsilon(tol));
  // a fine regular polygon reads as the tablet's lens
  polygon<double> round;
  append_circle(round.outer(), 0.0, 0.0, 1.0, 4096, true);
  const halo_clip<prism<Sp>> cr(make(round));
  const double n_gon = 4096 / (2 * pi) * std::sin(2 * pi / 4096);  // inscribed area / pi
  CHECK(cr.area(0.9, 0.2, 0.3) == Approx(halo_clipped_area(0.9, 0.2, 0.3, 1.0, 0.0)).epsilon(1e-5));
  CHECK(cr.area(0.0, 0.0, 2.0) == Approx(pi * n_gon).epsilon(std::is_same_v<S, float> ? 1e-6 : 1e-12));
  // the estimator over the prism: the area times the height overlap
  const one_particle<Sp> one(pt<Sp>(0.5, 0.5, 0));
  const halo_estimator<Sp, prism<Sp>> est(make(notched_plate(false)), {r, 0.6}, one.p, one.M, 0.05);
  const double H = D == 3 ? 0.3 : 0.05;  // centred on the top face in 3D
  CHECK(est.clipped_volume(pt<Sp>(1, 1, 0.5)) == Approx(3 * pi * r * r / 4 * H).epsilon(1e-12));
  CHECK_THROWS_WITH(est.at(pt<Sp>(0.5, 0.5, 0)), Catch::Contains("lies outside the body"));  // in the hole
  CHECK_THROWS_WITH(est.at(pt<Sp>(1.5, 1.5, 0)), Catch::Contains("lies outside the body"));  // in the notch
  CHECK_NOTHROW(est.at(pt<Sp>(1, 1, 0)));
}

TEMPLATE_TEST_CASE_SIG("halo: a uniform field in a box reads right at its corners, edges and faces",
                       "[stress][halo][box]", BEAMDEM_ALL_SPACES) {
  // Particles on a cubic lattice of spacing s whose cells tile the box exactly, each with
  // the Zhou tensor of a uniform stress field: M_i = sigma s^D (2D: sigma s^2 t). The halo
  // sum is sigma times the cells whose centres fall in the halo, which the clipped volume
  // matches up to the lattice's count of a disc (~1e-3 at R_h = 40 s); without the
  // clipping the corner would read a quarter (3D: an eighth) of sigma.
  using Sp = space<D, S>;
  const double s = 0.01, t = 0.02, Lx = 1.2, Ly = 0.8, Lz = 0.6;
  const box<Sp> b = make_box<Sp>(0, 0, 0, Lx, Ly, Lz);
  stress_tensor<D> sigma;
  if constexpr (D == 2) sigma << -3e6, 1e6, 1e6, 2e6;
  else sigma << -3e6, 1e6, 0.5e6, 1e6, 2e6, -0.7e6, 0.5e6, -0.7e6, 1.5e6;
  const double cell = D == 3 ? s * s * s : s * s * t;
  particles<Sp> p;
  const int nx = int(std::lround(Lx / s)), ny = int(std::lround(Ly / s)), nz = D == 3 ? int(std::lround(Lz / s)) : 1;
  p.resize(beamdem::index_t(nx) * ny * nz);
  beamdem::index_t q = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) p.set(q++, pt<Sp>((i + 0.5) * s, (j + 0.5) * s, (k + 0.5) * s), S(0.45 * s), 1500);
  const std::vector<stress_tensor<D>> M(static_cast<std::size_t>(p.size()), sigma * cell);
  const double Rh = 40 * s, hh = 40 * s;
  const halo_estimator<Sp, box<Sp>> est(b, {Rh, hh}, p, M, t);
  const double zm = D == 3 ? Lz / 2 : 0;
  const std::vector<typename Sp::vector> probes{
      pt<Sp>(0.6, 0.4, zm),   pt<Sp>(0, 0, zm),     pt<Sp>(Lx, Ly, zm), pt<Sp>(0.6, 0, zm),
      pt<Sp>(Lx, 0.4, zm),    pt<Sp>(0.1, 0.05, zm), pt<Sp>(0, 0, 0),    pt<Sp>(Lx, 0.4, Lz),
      pt<Sp>(0.6, 0.4, Lz),   pt<Sp>(0.3, 0.7, 0.1)};
  const auto plain = est.at_points(probes), linear = est.at_points_linear(probes);
  for (std::size_t k = 0; k < probes.size(); ++k) {
    INFO("probe " << k << ": (" << probes[k].transpose() << "), " << plain[k].count << " particles");
    CHECK((plain[k].stress - sigma).norm() / sigma.norm() < 3e-3);
    CHECK((linear[k].stress - sigma).norm() / sigma.norm() < 3e-3);
  }
  // the corner's halo holds a quarter (3D on a face: an eighth) of the full halo's volume
  const double full = std::numbers::pi * Rh * Rh * (D == 3 ? hh : t);
  CHECK(plain[1].volume == Approx(full / 4).epsilon(1e-12));
  if constexpr (D == 3) CHECK(plain[6].volume == Approx(full / 8).epsilon(1e-12));
}

TEST_CASE("halo: a homogeneously strained bonded box reads its stress at the corners and edges (2D)",
          "[stress][halo][box]") {
  // The bonded square lattice of the tablet test, cut to a box whose cells it tiles
  // exactly: the Zhou tensors of a real bond network, whose surface particles lack their
  // outward bonds (the ~0.5 s / R_h deficit of "What sets the boundary error").
  using Sp = space<2, double>;
  const double s = 1.0 / 60, t = 0.1, Lx = 1.0, Ly = 0.6, Rh = 15 * s;
  particles<Sp> p;
  const int nx = int(std::lround(Lx / s)), ny = int(std::lround(Ly / s));
  p.resize(beamdem::index_t(nx) * ny);
  for (int j = 0, q = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) p.set(q++, Sp::vector((i + 0.5) * s, (j + 0.5) * s), 0.45 * s, 1500);
  std::vector<bond_pair> pairs;
  cell_grid<Sp> grid(p.x, 1.5 * s);
  for (beamdem::index_t q = 0; q < p.size(); ++q)
    grid.for_each_within(p.x.col(q), 1.5 * s, [&](beamdem::index_t o, auto) {
      if (o > q) pairs.push_back({q, o});
    });
  const cohesive_beam<Sp> l(2.469e9, 0.5);
  bonds<Sp, cohesive_beam<Sp>> b;
  b.add_all(l, p, pairs);
  Eigen::Matrix2d eps;
  eps << -1e-5, 0.3e-5, 0.3e-5, 0.4e-5;
  const box<Sp> body(Sp::vector(0, 0), Sp::vector(Lx, Ly));  // the reference configuration's box
  strain(p, eps);
  const stress_tensor<2> target = lattice_stress<Sp>(l, s, eps) / t;
  const halo_estimator<Sp, box<Sp>> est(body, {Rh, 0}, p, zhou_tensors(p, b), t);
  // probes on the reference box (the strain of 1e-5 moves the boundary by 1e-5 m at most)
  const std::vector<Sp::vector> inner{{0.5, 0.3}, {0.35, 0.25}}, rim{{0, 0}, {Lx, Ly}, {0.5, 0}, {Lx, 0.3}, {0.1, 0.05}};
  for (const auto& c : inner) CHECK((est.at(c).stress - target).norm() / target.norm() < 0.02);
  for (const auto& c : rim) {
    const auto v = est.at(c);
    INFO("probe (" << c.transpose() << "), " << v.count << " particles");
    CHECK((v.stress - target).norm() / target.norm() < 0.10);
  }
}
