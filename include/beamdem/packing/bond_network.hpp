// beamdem/packing/bond_network.hpp: beams between near neighbours, with the interaction
// distance chosen so that the mean cardinal number Z = 2 bonds / particles hits a target.
//
// Particles i, j are bonded when |x_i - x_j| <= (R_i + R_j)(1 + g): the gap g is scaled
// by the pair's size, so small and large particles get the same relative reach. Z(g) is
// a non-decreasing step function; instead of bisecting on g, the candidate pairs within
// a generous g_max are sorted by their own g_ij = |x_i - x_j| / (R_i + R_j) - 1 (ties by
// (i, j)) and the first M = round(Z N / 2) are kept: the exact limit of the bisection,
// so |Z - target| <= 1 / N. The reported gap is the midpoint between the last kept and
// the first rejected g_ij. Pairs whose centre segment leaves the body (crosses a hole or
// a notch: Domain::segment_inside) are never candidates.
#pragma once

#include <beamdem/core/bonds.hpp>
#include <beamdem/core/cell_grid.hpp>
#include <beamdem/core/error.hpp>
#include <beamdem/core/particles.hpp>
#include <beamdem/packing/domain.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace beamdem {

/// Default target cardinal number. 3D: 7.5 (the reference). 2D: 5.0, the same ratio
/// (1.25) to the isostatic count of frictionless discs (2D = 4) as 7.5 to that of
/// spheres (2D = 6) (docs/packing.md).
template <int D>
inline constexpr double default_target_Z = D == 3 ? 7.5 : 5.0;

/// Default densification: every particle first takes its 3 nearest candidates (so that
/// almost none has fewer than 3 bonds, the paper's concern), then the bonds go by gap.
inline constexpr int default_min_bonds = 3;

template <std::floating_point S>
struct bond_network_options {
  S target_Z = S(0);   ///< mean cardinal number; 0: default_target_Z<D>
  S max_gap = S(1.0);  ///< give up (error) if the target needs g > max_gap
  /// Densification that favours under-bonded particles: before the bonds are filled by
  /// gap, every particle first takes its nearest candidates (by g, up to `reach`) until it
  /// has min_bonds; the mean Z is still the target. 0: bonds by gap only.
  int min_bonds = default_min_bonds;
  S reach = S(0.3);  ///< largest g of a bond taken for min_bonds
};

template <std::floating_point S>
struct bond_network_result {
  std::vector<bond_pair> pairs;   ///< (i, j), i < j, sorted by i then j
  S gap = 0;                      ///< interaction distance factor g
  S Z = 0;                        ///< realised 2 bonds / particles
  std::vector<index_t> histogram;   ///< histogram[k]: particles with k bonds
  S fraction_below_3 = 0;         ///< particles with fewer than 3 bonds / particles
  index_t excluded = 0;             ///< candidate pairs rejected because they leave the body
};

/// Z histogram and mean of a bond list over n particles.
template <std::floating_point S = double>
void coordination(const std::vector<bond_pair>& pairs, index_t n, std::vector<index_t>& histogram, S& Z, S& below3) {
  std::vector<index_t> deg(static_cast<std::size_t>(n), 0);
  for (const auto& b : pairs) ++deg[b[0]], ++deg[b[1]];
  index_t mx = 0;
  for (auto k : deg) mx = std::max(mx, k);
  histogram.assign(static_cast<std::size_t>(mx) + 1, 0);
  index_t low = 0;
  for (auto k : deg) ++histogram[k], low += k < 3;
  Z = n ? S(2.0 * double(pairs.size()) / double(n)) : S(0);
  below3 = n ? S(double(low) / double(n)) : S(0);
}

namespace detail {
template <class S>
struct bond_candidate {
  S g;
  index_t i, j;
  bool operator<(const bond_candidate& o) const { return g != o.g ? g < o.g : i != o.i ? i < o.i : j < o.j; }
};
template <Space Sp>
struct everywhere {  // the whole space: no walls, no holes
  using S = typename Sp::scalar;
  using space_type = Sp;
  S volume() const { return S(1); }
  S distance(const typename Sp::vector&) const { return std::numeric_limits<S>::max(); }
  wall_point<Sp> wall(const typename Sp::vector&) const { return {std::numeric_limits<S>::max(), Sp::vector::Zero()}; }
  bool contains(const typename Sp::vector&, S) const { return true; }
  aabb<Sp> bounds() const { return {Sp::vector::Zero(), Sp::vector::Zero()}; }
  bool segment_inside(const typename Sp::vector&, const typename Sp::vector&) const { return true; }
  template <class F>
  void walls(const typename Sp::vector&, S, F&&) const {}
  };
}  // namespace detail

/// Bonds for the packing p in the body `domain` (segment test against holes).
template <Space Sp, Domain Dom>
bond_network_result<typename Sp::scalar> bond_network(const particles<Sp>& p, const Dom& domain,
                                                       const bond_network_options<typename Sp::scalar>& opt = {}) {
  using S = typename Sp::scalar;
  constexpr int D = Sp::dim;
  const index_t n = p.size();
  if (!(opt.target_Z >= S(0)))  // 0 asks for the default; a negative or NaN Z is not silently replaced by it
    detail::fail("bond_network: target Z = ", opt.target_Z, " must be > 0 (0: the default ", default_target_Z<D>, ")");
  const double Zt = opt.target_Z > S(0) ? double(opt.target_Z) : default_target_Z<D>;
  require_positive("bond_network target Z", Zt);
  require_positive("bond_network max gap", opt.max_gap);
  bond_network_result<S> res;
  if (n < 2) detail::fail("bond_network: ", n, " particles; it needs at least 2");
  const std::size_t M = static_cast<std::size_t>(std::llround(Zt * double(n) / 2));
  S rmax = 0;
  for (index_t i = 0; i < n; ++i) rmax = std::max(rmax, p.radius(i));
  std::vector<S> clearance(static_cast<std::size_t>(n));
  BEAMDEM_DETAIL_OMP_FOR
  for (index_t i = 0; i < n; ++i) clearance[i] = domain.distance(p.x.col(i));

  constexpr index_t block = 4096;
  const index_t nb = (n + block - 1) / block;
  std::vector<detail::bond_candidate<S>> cand;
  std::vector<index_t> excluded_in(static_cast<std::size_t>(nb));
  if (opt.min_bonds < 0) detail::fail("bond_network: min_bonds = ", opt.min_bonds, " must be >= 0");
  if (opt.min_bonds > 0) require_positive("bond_network reach", opt.reach);
  S gmax = std::min(opt.min_bonds > 0 ? std::max(S(0.1), opt.reach) : S(0.1), opt.max_gap);
  for (;;) {
    cell_grid<Sp> grid(p.x, S(2) * rmax * (S(1) + gmax));
    std::vector<std::vector<detail::bond_candidate<S>>> local(static_cast<std::size_t>(nb));
    BEAMDEM_DETAIL_OMP_FOR
    for (index_t b = 0; b < nb; ++b) {
      auto& out = local[static_cast<std::size_t>(b)];
      index_t ex = 0;
      for (index_t i = b * block; i < std::min(n, (b + 1) * block); ++i) {
        const auto xi = p.x.col(i);
        const S ri = p.radius(i);
        grid.for_each_within(xi, (ri + rmax) * (S(1) + gmax), [&](index_t j, S r2) {
          if (j <= i) return;
          const S sum = ri + p.radius(j);
          const S g = std::sqrt(r2) / sum - S(1);
          if (g > gmax) return;
          // fast path: a segment shorter than the clearance of one end stays in the body
          const S len = std::sqrt(r2);
          if (clearance[i] < len && clearance[j] < len && !domain.segment_inside(xi, p.x.col(j))) {
            ++ex;
            return;
          }
          out.push_back({g, i, j});
        });
      }
      excluded_in[b] = ex;
    }
    std::size_t total = 0;
    for (const auto& l : local) total += l.size();
    if (total >= M || gmax >= opt.max_gap) {
      cand.clear();
      cand.reserve(total);
      for (const auto& l : local) cand.insert(cand.end(), l.begin(), l.end());
      res.excluded = 0;
      for (auto e : excluded_in) res.excluded += e;
      if (total < M)
        detail::fail("bond_network: target Z = ", Zt, " needs more bonds (", M, ") than pairs within gap g = ", gmax,
                     " (", total, "); the packing is too loose or max_gap too small");
      break;
    }
    gmax = std::min(gmax * S(2), opt.max_gap);
  }
  if (opt.min_bonds > 0) {
    // 1. in order of gap, a pair is kept while one of its ends has fewer than min_bonds;
    // 2. the remaining bonds up to M go by gap among the others
    std::sort(cand.begin(), cand.end());
    std::vector<int> deg(static_cast<std::size_t>(n), 0);
    std::vector<detail::bond_candidate<S>> kept, rest;
    kept.reserve(M);
    for (const auto& c : cand) {
      if (c.g <= opt.reach && (deg[c.i] < opt.min_bonds || deg[c.j] < opt.min_bonds)) {
        ++deg[c.i], ++deg[c.j];
        kept.push_back(c);
      } else {
        rest.push_back(c);
      }
    }
    if (kept.size() > M)
      detail::fail("bond_network: min_bonds = ", opt.min_bonds, " alone needs ", kept.size(), " bonds, more than the ", M,
                   " of target Z = ", Zt, "; lower min_bonds or raise Z");
    const std::size_t fill = M - kept.size();
    res.gap = fill == 0 ? S(0) : fill < rest.size() ? (rest[fill - 1].g + rest[fill].g) / 2 : rest.back().g;
    kept.insert(kept.end(), rest.begin(), rest.begin() + static_cast<std::ptrdiff_t>(std::min(fill, rest.size())));
    cand.swap(kept);
  } else if (M < cand.size()) {
    std::nth_element(cand.begin(), cand.begin() + static_cast<std::ptrdiff_t>(M), cand.end());
    // cand[M] is the smallest rejected; the kept ones are [0, M)
    S last = -std::numeric_limits<S>::max();
    for (std::size_t k = 0; k < M; ++k) last = std::max(last, cand[k].g);
    res.gap = M ? (last + cand[M].g) / 2 : cand[M].g;
    cand.resize(M);
  } else {
    S last = 0;
    for (const auto& c : cand) last = std::max(last, c.g);
    res.gap = last;
  }
  res.pairs.resize(cand.size());
  for (std::size_t k = 0; k < cand.size(); ++k) res.pairs[k] = {cand[k].i, cand[k].j};
  std::sort(res.pairs.begin(), res.pairs.end());
  coordination<S>(res.pairs, n, res.histogram, res.Z, res.fraction_below_3);
  return res;
}

/// Bonds without a body (no hole test): every pair within the chosen gap.
template <Space Sp>
bond_network_result<typename Sp::scalar> bond_network(const particles<Sp>& p,
                                                       const bond_network_options<typename Sp::scalar>& opt = {}) {
  return bond_network(p, detail::everywhere<Sp>{}, opt);
}

}  // namespace beamdem
