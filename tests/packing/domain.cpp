#include <beamdem/packing/domain.hpp>
#include <beamdem/packing/prism.hpp>

#include <catch2/catch.hpp>
#include <numbers>

#include "test_support.hpp"

using namespace beamdem;
using S3 = space<3, double>;
using S2 = space<2, double>;

TEST_CASE("box: volume, clearance, normal", "[domain]") {
  const box<S3> b(S3::vector(0, 0, 0), S3::vector(1, 2, 3));
  static_assert(Domain<box<S3>>);
  CHECK(b.volume() == Approx(6));
  CHECK(b.distance(S3::vector(0.5, 1, 1.5)) == Approx(0.5));
  const auto w = b.wall(S3::vector(0.9, 1, 1.5));
  CHECK(w.distance == Approx(0.1));
  CHECK(w.normal == S3::vector(-1, 0, 0));
  CHECK(b.contains(S3::vector(0.5, 1, 1.5), 0.5));
  CHECK_FALSE(b.contains(S3::vector(0.5, 1, 1.5), 0.51));
  CHECK_THROWS_AS(box<S3>(S3::vector(0, 0, 0), S3::vector(1, 0, 1)), error);
}

TEST_CASE("cylinder and disc with a hole", "[domain]") {
  const cylinder<S3> c(2.0, 1.0, 0.25);
  static_assert(Domain<cylinder<S3>>);
  CHECK(c.volume() == Approx(std::numbers::pi * (4 - 0.25)));
  CHECK(c.distance(S3::vector(1.0, 0, 0)) == Approx(0.5));   // hole a = 0.5
  CHECK(c.distance(S3::vector(1.5, 0, 0.4)) == Approx(0.1)); // top face
  CHECK(c.distance(S3::vector(0.2, 0, 0)) < 0);              // in the hole
  CHECK(c.wall(S3::vector(0.7, 0, 0)).normal.isApprox(S3::vector(1, 0, 0)));
  CHECK(c.wall(S3::vector(0, 1.9, 0)).normal.isApprox(S3::vector(0, -1, 0)));
  CHECK_FALSE(c.segment_inside(S3::vector(-1, 0, 0), S3::vector(1, 0, 0)));  // through the hole
  CHECK(c.segment_inside(S3::vector(-1, 0.6, 0), S3::vector(1, 0.6, 0)));
  const disc<double> d(1.0);
  CHECK(d.volume() == Approx(std::numbers::pi));
  CHECK(d.wall(S2::vector(0, 0)).distance == Approx(1));  // centre: any normal, finite
  for (double lambda : {-0.1, 1.0, 1.5}) CHECK_THROWS_AS(disc<double>(1.0, lambda), error);
  CHECK_THROWS_AS(cylinder<S3>(1.0, 0.0), error);
}

TEST_CASE("prism of a Boost.Geometry polygon with a hole matches the cylinder", "[domain]") {
  polygon<double> poly;
  append_circle(poly.outer(), 0.0, 0.0, 2.0, 2000, true);
  poly.inners().emplace_back();
  append_circle(poly.inners().back(), 0.0, 0.0, 0.5, 2000, false);
  const prism<S3> pr(poly, 1.0);
  const cylinder<S3> c(2.0, 1.0, 0.25);
  static_assert(Domain<prism<S3>>);
  CHECK(pr.volume() == Approx(c.volume()).epsilon(1e-5));
  for (const auto& x : {S3::vector(1.0, 0.3, 0.1), S3::vector(1.9, 0.1, -0.2), S3::vector(0.3, 0.2, 0),
                        S3::vector(-1.2, -0.7, 0.45), S3::vector(2.5, 0, 0)}) {
    CHECK(pr.distance(x) == Approx(c.distance(x)).margin(1e-5));
    if (c.distance(x) > 0) CHECK(pr.wall(x).normal.isApprox(c.wall(x).normal, 1e-3));
  }
  CHECK_FALSE(pr.segment_inside(S3::vector(-1, 0, 0), S3::vector(1, 0, 0)));
  CHECK(pr.segment_inside(S3::vector(-1, 0.6, 0), S3::vector(1, 0.6, 0)));
  // 2D: the polygon itself; an L shape cuts the segment across its notch
  polygon<double> L;
  for (auto [x, y] : {std::pair{0., 0.}, {0., 2.}, {1., 2.}, {1., 1.}, {2., 1.}, {2., 0.}, {0., 0.}})
    L.outer().push_back({x, y});
  const prism<S2> l2(L);
  CHECK(l2.volume() == Approx(3));
  CHECK(l2.distance(S2::vector(0.5, 0.5)) == Approx(0.5));
  CHECK(l2.distance(S2::vector(1.5, 1.5)) < 0);
  CHECK_FALSE(l2.segment_inside(S2::vector(0.5, 1.8), S2::vector(1.8, 0.5)));
  CHECK(l2.segment_inside(S2::vector(0.5, 0.5), S2::vector(1.8, 0.5)));
}
