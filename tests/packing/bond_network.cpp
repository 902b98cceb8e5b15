#include <beamdem/packing/bond_network.hpp>
#include <beamdem/packing/pack.hpp>
#include <beamdem/packing/stats.hpp>

#include <catch2/catch.hpp>
#include <numeric>

#include "test_support.hpp"

using namespace beamdem;
using S3 = space<3, double>;

namespace {
template <class Sp, class Dom>
void check_network(const particles<Sp>& p, const Dom& body, const bond_network_result<double>& net, double Z) {
  CHECK(net.Z == Approx(Z).margin(0.05));
  CHECK(double(2 * net.pairs.size()) / p.size() == Approx(net.Z));
  CHECK(std::is_sorted(net.pairs.begin(), net.pairs.end()));
  CHECK(std::adjacent_find(net.pairs.begin(), net.pairs.end()) == net.pairs.end());
  beamdem::index crossing = 0, bad = 0;
  for (const auto& [i, j] : net.pairs) {
    bad += !(i < j && j < p.size());
    crossing += !body.segment_inside(p.x.col(i), p.x.col(j));
  }
  CHECK(bad == 0);
  CHECK(crossing == 0);
  const beamdem::index total = std::accumulate(net.histogram.begin(), net.histogram.end(), beamdem::index(0));
  CHECK(total == p.size());
  double sum = 0;
  for (std::size_t k = 0; k < net.histogram.size(); ++k) sum += double(k) * net.histogram[k];
  CHECK(sum / p.size() == Approx(net.Z));
  beamdem::index below = net.histogram.size() > 0 ? net.histogram[0] : 0;
  for (std::size_t k = 1; k < std::min<std::size_t>(3, net.histogram.size()); ++k) below += net.histogram[k];
  CHECK(net.fraction_below_3 == Approx(double(below) / p.size()));
}
}  // namespace

TEST_CASE("bond network hits Z and never crosses the hole (2D)", "[bonds]") {
  const radius_distribution<double> sizes(1.0, 0.3);
  const disc<double> body(35.0, 0.3);
  const auto p = pack(body, sizes);
  const auto net = bond_network(p, body);
  check_network(p, body, net, default_target_Z<2>);
  // (candidates across the hole are rare: a chord of touching neighbours stays outside it)
  const auto again = bond_network(p, body);
  CHECK(again.pairs == net.pairs);
  bond_network_options<double> o;
  o.target_Z = 4.0;
  check_network(p, body, bond_network(p, body, o), 4.0);
  o.target_Z = 40.0;
  o.max_gap = 0.5;
  CHECK_THROWS_AS(bond_network(p, body, o), error);
}

TEST_CASE("bond network hits Z in a 3D tablet with a hole", "[bonds]") {
  const radius_distribution<double> sizes(1.0, 0.3);
  const cylinder<S3> body(18.0, 14.0, 0.3);
  pack_options<double> po;
  po.target_phi = 0.58;  // 0.60 jams in this small body without -march=native rounding (debug preset)
  const auto p = pack(body, sizes, po);
  const auto net = bond_network(p, body);
  check_network(p, body, net, 7.5);
  // without a body the hole test is skipped: there are more short candidates
  const auto free = bond_network(p);
  CHECK(free.Z == Approx(7.5).margin(0.05));
  CHECK(free.gap <= net.gap);
}
