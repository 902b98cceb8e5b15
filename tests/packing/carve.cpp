// carve(): a hole cut out of a bulk packing keeps exactly the particles whose centres lie
// in the holed body, with all their columns.
#include <beamdem/packing/carve.hpp>
#include <beamdem/packing/domain.hpp>
#include <beamdem/packing/pack.hpp>

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

using namespace beamdem;
using S2 = space<2, double>;
using S3 = space<3, double>;

TEST_CASE("carve keeps the particles whose centres lie in the body", "[pack][carve]") {
  const radius_distribution<double> sizes(1.0, 0.3);
  const double R = 40, lambda = 0.3, a = lambda * R;
  const disc<double> bulk_body(R, 0.0);
  pack_options<double> o;
  o.seed = 5;
  particles<S2> bulk = pack(bulk_body, sizes, o);
  bulk.group[0] = 7;  // a column that must travel with its particle
  const disc<double> holed(R, lambda);
  const particles<S2> p = carve(bulk, holed);

  beamdem::index_t expected = 0;
  for (beamdem::index_t i = 0; i < bulk.size(); ++i) expected += bulk.x.col(i).norm() >= a;
  REQUIRE(p.size() == expected);
  REQUIRE(p.size() < bulk.size());
  // Every survivor is a bulk particle with the same radius, mass and inertia, in order.
  beamdem::index_t j = 0, straddling = 0;
  for (beamdem::index_t i = 0; i < bulk.size(); ++i) {
    if (bulk.x.col(i).norm() < a) continue;
    REQUIRE(p.x.col(j) == bulk.x.col(i));
    CHECK(p.radius(j) == bulk.radius(i));
    CHECK(p.mass(j) == bulk.mass(i));
    CHECK(p.inertia(j) == bulk.inertia(i));
    CHECK(p.inv_mass(j) == bulk.inv_mass(i));
    CHECK(p.group[static_cast<std::size_t>(j)] == bulk.group[static_cast<std::size_t>(i)]);
    straddling += p.x.col(j).norm() - p.radius(j) < a;
    ++j;
  }
  // The cut runs through particles: those with centres in [a, a + R_i] reach into the
  // hole, about n 2 pi a <R> of them, n = phi / (pi <R^2>) the number density (18 here).
  const double expect = 0.82 / (std::numbers::pi * sizes.moment(2)) * 2 * std::numbers::pi * a * sizes.moment(1);
  INFO(straddling << " particles reach into the hole, about " << expect << " expected");
  CHECK(straddling > 0.4 * expect);
  CHECK(straddling < 1.6 * expect);
  // Solid area removed = hole area times the fraction, within the discreteness of the cut.
  const double removed = double(bulk.size() - p.size()) * std::numbers::pi * sizes.moment(2);
  CHECK(removed == Approx(0.82 * std::numbers::pi * a * a).epsilon(0.15));
}

TEST_CASE("carve in 3D and of an empty result", "[pack][carve]") {
  const radius_distribution<double> sizes(1.0, 0.3);
  pack_options<double> o;
  o.target_phi = 0.55;
  const particles<S3> bulk = pack(cylinder<S3>(12.0, 8.0), sizes, o);
  const particles<S3> p = carve(bulk, cylinder<S3>(12.0, 8.0, 0.4));
  for (beamdem::index_t i = 0; i < p.size(); ++i) CHECK(std::hypot(p.x(0, i), p.x(1, i)) >= 0.4 * 12.0);
  CHECK(p.size() < bulk.size());
  // A body that misses every centre leaves nothing, without error.
  const particles<S3> none = carve(bulk, box<S3>(S3::vector(100, 100, 100), S3::vector(101, 101, 101)));
  CHECK(none.size() == 0);
  CHECK_THROWS_AS(subset(bulk, {0, bulk.size()}), error);
}
