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
  beamdem::index_t crossing = 0, bad = 0;
  for (const auto& [i, j] : net.pairs) {
    bad += !(i < j && j < p.size());
    crossing += !body.segment_inside(p.x.col(i), p.x.col(j));
  }
  CHECK(bad == 0);
  CHECK(crossing == 0);
  const beamdem::index_t total = std::accumulate(net.histogram.begin(), net.histogram.end(), beamdem::index_t(0));
  CHECK(total == p.size());
  double sum = 0;
  for (std::size_t k = 0; k < net.histogram.size(); ++k) sum += double(k) * net.histogram[k];
  CHECK(sum / p.size() == Approx(net.Z));
  beamdem::index_t below = net.histogram.size() > 0 ? net.histogram[0] : 0;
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

TEST_CASE("bond network densified with min_bonds: same Z, few particles below 3 bonds", "[bonds]") {
  const radius_distribution<double> sizes(1.0, 0.3);
  const cylinder<S3> body(18.0, 14.0);
  pack_options<double> po;
  po.target_phi = 0.58;
  const auto p = pack(body, sizes, po);
  bond_network_options<double> bo;
  bo.min_bonds = 0;
  const auto by_gap = bond_network(p, body, bo);
  bo.min_bonds = 3;
  const auto dense = bond_network(p, body, bo);
  check_network(p, body, dense, 7.5);
  CHECK(dense.pairs.size() == by_gap.pairs.size());  // the same number of bonds
  // every particle with 3 candidates within the reach has 3 bonds: count those that could
  std::vector<int> cand(std::size_t(p.size()), 0);
  for (beamdem::index_t i = 0; i < p.size(); ++i)
    for (beamdem::index_t j = i + 1; j < p.size(); ++j) {
      const double g = (p.x.col(j) - p.x.col(i)).norm() / (p.radius(i) + p.radius(j)) - 1;
      if (g <= bo.reach && body.segment_inside(p.x.col(i), p.x.col(j))) ++cand[std::size_t(i)], ++cand[std::size_t(j)];
    }
  std::vector<int> deg(std::size_t(p.size()), 0);
  for (const auto& [i, j] : dense.pairs) ++deg[std::size_t(i)], ++deg[std::size_t(j)];
  beamdem::index_t short_of = 0;
  for (std::size_t i = 0; i < deg.size(); ++i) short_of += deg[i] < std::min(3, cand[i]);
  CHECK(short_of == 0);
  CHECK(dense.fraction_below_3 < by_gap.fraction_below_3);
  CHECK(dense.fraction_below_3 < 0.01);
  // asking more than Z allows is an error naming the value
  bo.min_bonds = 8;
  CHECK_THROWS_WITH(bond_network(p, body, bo), Catch::Contains("min_bonds = 8"));
  bo.min_bonds = -1;
  CHECK_THROWS_WITH(bond_network(p, body, bo), Catch::Contains("min_bonds = -1"));
  // a negative target Z is refused, not replaced by the default
  bo.min_bonds = 3;
  bo.target_Z = -2;
  CHECK_THROWS_WITH(bond_network(p, body, bo), Catch::Contains("target Z = -2 must be > 0"));
}
