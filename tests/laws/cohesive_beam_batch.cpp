// The SIMD batch path of the 3D cohesive beam (cohesive_beam::batch_loads, used by
// bond_forces when the law has no failure criterion) against the scalar law, bond by
// bond: small deformations (every lane in the batch), large rotations (lanes left to the
// scalar path), broken bonds, a bond count that is not a multiple of the batch width,
// and stiffness-proportional damping.
#include "beam_fixtures.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <bit>
#include <random>

using namespace beamdem;

namespace {

template <class S>
using law3 = cohesive_beam<space<3, S>>;

/// A bonded cluster perturbed by random displacements (relative size `strain`) and
/// rotations (angles of standard deviation `angle` rad).
template <class S>
particles<space<3, S>> perturbed(const test::lattice_cluster<space<3, S>>& c, unsigned seed, double strain, double angle) {
  using Sp = space<3, S>;
  particles<Sp> p = c.p;
  std::mt19937_64 gen(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  for (beamdem::index_t i = 0; i < p.size(); ++i) {
    for (int d = 0; d < 3; ++d) p.x(d, i) += S(2e-3 * strain * g(gen));
    const Eigen::Vector3d axis(g(gen), g(gen), g(gen));
    p.set_orientation(i, (p.orientation_of(i) * test::turned<Sp>(angle * g(gen), axis)).normalized());
  }
  return p;
}

/// Largest difference between bond_forces' loads and the scalar law's, over the largest
/// load (moments scaled by the spacing 2e-3 m), and the number of bonds compared.
template <class S>
double max_difference(const bond_forces<law3<S>>& bf, const particles<space<3, S>>& p) {
  double diff = 0, scale = 0;
  for (beamdem::index_t k = 0; k < bf.b.size(); ++k) {
    const auto& st = bf.b.state[std::size_t(k)];
    const auto& got = bf.b.load[std::size_t(k)];
    bond_load<space<3, S>> want{};
    if (!st.broken) {
      const auto [i, j] = bf.b.ends[std::size_t(k)];
      want = law3<S>::evaluate(st, p.x.col(i), p.x.col(j), p.q.col(i), p.q.col(j));
    }
    scale = std::max({scale, double(want.f.norm()), double(want.mi.norm()) / 2e-3, double(want.mj.norm()) / 2e-3});
    diff = std::max({diff, double((got.f - want.f).norm()), double((got.mi - want.mi).norm()) / 2e-3,
                     double((got.mj - want.mj).norm()) / 2e-3});
  }
  return diff / scale;
}

/// Both paths round differently (fused multiply-adds, operation order). In float the
/// extension delta = L - L0 of a 1e-3 strain keeps only ~3 significant digits of L, so
/// the paths can differ by ~1e-4 of the largest load; in double by ~1e-15.
constexpr double round_off(bool is_float) { return is_float ? 1e-3 : 1e-12; }

}  // namespace

TEMPLATE_TEST_CASE("cohesive_beam batch: SIMD batches equal the scalar law bond by bond", "[laws][simd]", float, double) {
  using S = TestType;
  using Sp = space<3, S>;
  constexpr int W = detail::batch_width<S>;
  STATIC_REQUIRE(bond_forces<law3<S>>::batched);
  STATIC_REQUIRE_FALSE(bond_forces<cohesive_beam<Sp, max_tensile_stress<S>>>::batched);  // failure: scalar path
  test::lattice_cluster<Sp> c(6, 5, 4, 2e-3, 1500, 11, 0.15);
  if (c.pairs.size() % W == 0) c.pairs.pop_back();  // leave a scalar tail
  bond_forces<law3<S>> bf(law3<S>(S(2e9), S(0.5)));
  bf.connect(c.p, c.pairs);
  bf.b.build_adjacency(c.p.size());
  REQUIRE(bf.b.size() % W != 0);
  REQUIRE(bf.b.size() > 20 * W);

  SECTION("small deformations: every lane in the batch") {
    const auto p = perturbed(c, 3, 1e-3, 1e-2);
    bf.template compute_bond_loads<false>(p);
    CHECK(max_difference(bf, p) < round_off(sizeof(S) == 4));
    // the batch kernel itself leaves no lane to the scalar path
    S nL[W][4];
    std::vector<bond_load<Sp>> out(W);
    for (std::size_t k0 = 0; k0 + W <= std::size_t(bf.b.size()); k0 += W)
      REQUIRE(law3<S>::template batch_loads<W>(&bf.b.state[k0], &bf.b.ends[k0], p.x.data(), p.q.data(), out.data(), nL) == 0u);
  }
  SECTION("large rotations: lanes outside the series range fall back to the scalar law") {
    const auto p = perturbed(c, 5, 1e-2, 0.05);
    bf.template compute_bond_loads<false>(p);
    CHECK(max_difference(bf, p) < round_off(sizeof(S) == 4));
    S nL[W][4];
    std::vector<bond_load<Sp>> out(W);
    int left = 0;
    for (std::size_t k0 = 0; k0 + W <= std::size_t(bf.b.size()); k0 += W)
      left += std::popcount(law3<S>::template batch_loads<W>(&bf.b.state[k0], &bf.b.ends[k0], p.x.data(), p.q.data(), out.data(), nL));
    CHECK(left > 0);
    CHECK(left < bf.b.size());
  }
  SECTION("broken bonds carry no load") {
    for (std::size_t k = 0; k < bf.b.state.size(); k += 3) bf.b.state[k].broken = 1;
    const auto p = perturbed(c, 7, 1e-3, 1e-2);
    bf.template compute_bond_loads<false>(p);
    CHECK(max_difference(bf, p) < round_off(sizeof(S) == 4));
    for (std::size_t k = 0; k < bf.b.state.size(); k += 3) {
      CHECK(bf.b.load[k].f.norm() == 0);
      CHECK(bf.b.load[k].mi.norm() == 0);
    }
  }
  SECTION("stiffness-proportional damping is added to the batch lanes") {
    auto p = perturbed(c, 9, 1e-3, 1e-2);
    std::mt19937_64 gen(13);
    std::normal_distribution<double> g(0.0, 1.0);
    for (beamdem::index_t i = 0; i < p.size(); ++i)
      for (int d = 0; d < 3; ++d) p.v(d, i) = S(1e-2 * g(gen)), p.w(d, i) = S(5 * g(gen));
    const S beta = S(1e-7);
    bf.template compute_bond_loads<true>(p, beta);
    double diff = 0, scale = 0;
    for (beamdem::index_t k = 0; k < bf.b.size(); ++k) {
      const auto& st = bf.b.state[std::size_t(k)];
      const auto [i, j] = bf.b.ends[std::size_t(k)];
      const auto d = law3<S>::deform(st, p.x.col(i), p.x.col(j), p.q.col(i), p.q.col(j));
      auto want = law3<S>::loads(st, d.n, d.L, d.delta, d.theta_i, d.theta_j, d.phi);
      const end_rates<Sp> r{p.v.col(i), p.v.col(j), p.w.col(i), p.w.col(j)};
      const auto dl = law3<S>::damping(st, d.n, d.L, r, beta);
      REQUIRE(dl.f.norm() > S(0));
      want.f += dl.f, want.mi += dl.mi, want.mj += dl.mj;
      const auto& got = bf.b.load[std::size_t(k)];
      scale = std::max({scale, double(want.f.norm()), double(want.mi.norm()) / 2e-3});
      diff = std::max({diff, double((got.f - want.f).norm()), double((got.mi - want.mi).norm()) / 2e-3,
                       double((got.mj - want.mj).norm()) / 2e-3});
    }
    CHECK(diff / scale < round_off(sizeof(S) == 4));
  }
}
