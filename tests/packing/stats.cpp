#include <beamdem/packing/bond_network.hpp>
#include <beamdem/packing/pack.hpp>
#include <beamdem/packing/stats.hpp>

#include <catch2/catch.hpp>

#include "test_support.hpp"

using namespace beamdem;
using S2 = space<2, double>;
using S3 = space<3, double>;

TEST_CASE("fabric anisotropy of known bond sets", "[stats]") {
  particles<S3> p;
  p.resize(4);
  p.set(0, S3::vector(0, 0, 0), 0.5, 1);
  p.set(1, S3::vector(1, 0, 0), 0.5, 1);
  p.set(2, S3::vector(0, 1, 0), 0.5, 1);
  p.set(3, S3::vector(0, 0, 1), 0.5, 1);
  CHECK(fabric(p, {{0, 1}, {0, 2}, {0, 3}}).anisotropy == Approx(0).margin(1e-12));
  CHECK(fabric(p, {{0, 1}}).anisotropy == Approx(std::sqrt(2.0)));
  const auto f = fabric(p, {{0, 1}, {0, 2}});
  CHECK(f.tensor.trace() == Approx(1));
}

TEST_CASE("size and overlap statistics, wall profile", "[stats]") {
  particles<S2> p;
  p.resize(2);
  p.set(0, S2::vector(0, 0), 1.0, 1);
  p.set(1, S2::vector(1.9, 0), 1.0, 1);
  const auto o = overlap_statistics(p);
  CHECK(o.contacts == 1);
  CHECK(o.max == Approx(0.05));
  CHECK(size_statistics(p).cv == Approx(0));

  const radius_distribution<double> sizes(1.0, 0.3);
  const disc<double> body(40.0);
  const auto q = pack(body, sizes);
  const auto prof = wall_profile(q, body, 1.0, 10);
  REQUIRE(prof.phi.size() == 10);
  CHECK(prof.phi[0] < 0.7);                          // the wall layer is looser
  CHECK(prof.phi[9] == Approx(0.82).margin(0.05));   // bulk
}

TEST_CASE("a large 3D packing is isotropic", "[stats][slow]") {
  // >= 100,000 particles (fewer under sanitizers). phi 0.58 keeps the test fast; the
  // structure is the same random packing (the example measures 0.64).
  const double n = 100000 * std::max(0.2, test::scale());
  const radius_distribution<double> sizes(1.0, 0.3);
  const double R = std::cbrt(n * 4.0 / 3.0 * sizes.moment(3) / 0.58 / 0.8);
  const cylinder<S3> body(R, 0.8 * R);
  pack_options<double> o;
  o.target_phi = 0.58;
  const auto p = pack(body, sizes, o);
  CHECK(p.size() >= 0.99 * n);
  const auto net = bond_network(p, body);
  const auto f = fabric(p, net.pairs);
  INFO("particles " << p.size() << " anisotropy " << f.anisotropy);
  CHECK(f.anisotropy < 0.05);
  CHECK(net.Z == Approx(7.5).margin(0.05));
}
