// beamdem/core/bonds.hpp: the bond list of one bond law, with per-bond law state, the
// loads of the last evaluation, and a CSR particle -> (bond, side) adjacency.
//
// Forces are computed per bond into `load` (no scattering), then gathered per particle
// through the adjacency in a fixed order: no atomics, and bit-identical results for any
// thread count (docs/design.md, "Performance shape").
#pragma once

#include <beamdem/core/error.hpp>
#include <beamdem/core/particles.hpp>
#include <beamdem/core/space.hpp>
#include <beamdem/detail/parallel.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace beamdem {

/// Loads one bond exerts, in the world frame: force `f` on particle j (and -f on i),
/// moment `mi` on i and `mj` on j. Moment balance: mi + mj + (x_j - x_i) x f = 0.
template <Space Sp>
struct bond_load {
  typename Sp::vector f = Sp::vector::Zero();
  typename Sp::angular mi = Sp::angular::Zero();
  typename Sp::angular mj = Sp::angular::Zero();
  template <class Archive>
  void fields(Archive& a) {  // io/checkpoint.hpp
    a(f, mi, mj);
  }
};

/// A pair of particle indices (i, j), i != j.
using bond_pair = std::array<index_t, 2>;

namespace detail {
/// The first pair that repeats an earlier one, in either order: {earlier, later} bond
/// indices, or {-1, -1}. O(M log M); for bond lists not (yet) in a bonds<> (files).
inline std::array<std::int64_t, 2> find_duplicate_pair(const std::vector<bond_pair>& pairs) {
  std::vector<std::array<std::int64_t, 3>> key(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k)
    key[k] = {std::min(pairs[k][0], pairs[k][1]), std::max(pairs[k][0], pairs[k][1]), std::int64_t(k)};
  std::sort(key.begin(), key.end());
  std::array<std::int64_t, 2> found{-1, -1};
  for (std::size_t k = 1; k < key.size(); ++k)
    if (key[k][0] == key[k - 1][0] && key[k][1] == key[k - 1][1] && (found[1] < 0 || key[k][2] < found[1]))
      found = {key[k - 1][2], key[k][2]};
  return found;
}
}  // namespace detail

/// Adds pair loads to the particles through a CSR adjacency: the entries of particle p
/// are [offset[p], offset[p+1]), each 2 * pair + side (side 0: p is i, 1: p is j). Every
/// particle sums its own entries in order: no atomics, the same sums for any thread
/// count. Shared by bond_forces and contacts.
template <Space Sp>
void gather_pair_loads(particles<Sp>& p, const std::vector<index_t>& offset, const std::vector<index_t>& entry,
                       const std::vector<bond_load<Sp>>& load) {
  using vector = typename Sp::vector;
  using angular = typename Sp::angular;
  constexpr int D = Sp::dim, A = Sp::angular_dim;
  // raw pointers taken once, as a hand-written loop would (bench/scene_overhead.cpp)
  const index_t* off = offset.data();
  const index_t* ent = entry.data();
  const bond_load<Sp>* ld = load.data();
  typename Sp::scalar* f = p.f.data();
  typename Sp::scalar* t = p.t.data();
  detail::parallel_for(p.size(), [=](std::int64_t pi) {
    vector fi = vector::Zero();
    angular ti = angular::Zero();
    for (index_t e = off[pi]; e < off[pi + 1]; ++e) {
      const index_t code = ent[e];
      const bond_load<Sp>& l = ld[code >> 1];
      if (code & 1) {
        fi += l.f;
        ti += l.mj;
      } else {
        fi -= l.f;
        ti += l.mi;
      }
    }
    Eigen::Map<vector>(f + D * pi) += fi;
    Eigen::Map<angular>(t + A * pi) += ti;
  });
}

template <Space Sp, class Law>
struct bonds {
  using space_type = Sp;
  using law_type = Law;
  using state_type = typename Law::state;

  std::vector<bond_pair> ends;        ///< (i, j) of each bond
  std::vector<state_type> state;      ///< per-bond law state (rest length, frames, broken flag)
  std::vector<bond_load<Sp>> load;    ///< loads of the last evaluation
  std::vector<index_t> offset;          ///< CSR: entries of particle p are [offset[p], offset[p+1])
  std::vector<index_t> entry;           ///< CSR entry = 2 * bond + side (side 0: particle is i, 1: j)

  index_t size() const { return static_cast<index_t>(ends.size()); }

  /// Creates the bond (i, j) in the particles' current configuration, which becomes its
  /// stress-free reference state. Call build_adjacency() after the last add().
  index_t add(const Law& law, const particles<Sp>& p, index_t i, index_t j) {
    require_index("bond end i", i, p.size());
    require_index("bond end j", j, p.size());
    if (i == j) detail::fail("bond of particle ", i, " to itself: i = j = ", i, " (ends must differ)");
    state.push_back(law.make_state(p, i, j));
    ends.push_back({i, j});
    load.emplace_back();
    adjacency_valid_ = false;
    return size() - 1;
  }

  /// Adds every pair, then builds the adjacency.
  void add_all(const Law& law, const particles<Sp>& p, const std::vector<bond_pair>& pairs) {
    ends.reserve(ends.size() + pairs.size());
    state.reserve(state.size() + pairs.size());
    load.reserve(load.size() + pairs.size());
    for (const auto& [i, j] : pairs) add(law, p, i, j);
    build_adjacency(p.size());
  }

  /// Builds the CSR adjacency; entries of a particle are in increasing bond order.
  void build_adjacency(index_t n_particles) {
    offset.assign(static_cast<std::size_t>(n_particles) + 1, 0);
    for (const auto& e : ends)
      for (index_t s = 0; s < 2; ++s) {
        require_index("bond end", e[s], n_particles);
        ++offset[static_cast<std::size_t>(e[s]) + 1];
      }
    for (std::size_t k = 1; k < offset.size(); ++k) offset[k] += offset[k - 1];
    entry.resize(2 * ends.size());
    std::vector<index_t> fill(offset.begin(), offset.end() - 1);
    for (index_t b = 0; b < size(); ++b)
      for (index_t s = 0; s < 2; ++s)
        entry[static_cast<std::size_t>(fill[static_cast<std::size_t>(ends[b][s])]++)] = 2 * b + s;
    require_distinct_pairs(n_particles);
    adjacency_valid_ = true;
    n_particles_ = n_particles;
  }

  bool adjacency_valid(index_t n_particles) const { return adjacency_valid_ && n_particles_ == n_particles; }

  /// Number of bonds of particle p (cardinal number), broken ones included.
  index_t degree(index_t p) const { return offset[p + 1] - offset[p]; }

private:
  /// Two bonds between the same particles, (i, j) twice or (i, j) and (j, i), would add
  /// their stiffnesses (a beam twice or three times as stiff as its material says):
  /// refused, naming both bonds. O(bonds) with one mark per particle, on the CSR just built.
  void require_distinct_pairs(index_t n_particles) const {
    std::vector<index_t> seen_by(static_cast<std::size_t>(n_particles), -1), seen_bond(static_cast<std::size_t>(n_particles), -1);
    for (index_t p = 0; p < n_particles; ++p)
      for (index_t e = offset[static_cast<std::size_t>(p)]; e < offset[static_cast<std::size_t>(p) + 1]; ++e) {
        const index_t code = entry[static_cast<std::size_t>(e)], b = code >> 1;
        const std::size_t other = static_cast<std::size_t>(ends[static_cast<std::size_t>(b)][1 - (code & 1)]);
        if (seen_by[other] == p) {
          const auto& a = ends[static_cast<std::size_t>(seen_bond[other])];
          const auto& c = ends[static_cast<std::size_t>(b)];
          detail::fail("bonds: bond ", b, " (", c[0], ", ", c[1], ") duplicates bond ", seen_bond[other], " (", a[0], ", ",
                       a[1], "): each pair of particles may be bonded once (a repeated or reversed pair would add its "
                       "stiffness again)");
        }
        seen_by[other] = p;
        seen_bond[other] = b;
      }
  }

  bool adjacency_valid_ = false;
  index_t n_particles_ = -1;
};

/// Mean axial stiffness k_n of the unbroken bonds (N/m), the unit of the sprung platens'
/// stiffness; a network without bonds is an error.
template <Space Sp, class Law>
double mean_axial_stiffness(const bonds<Sp, Law>& b) {
  double sum = 0;
  index_t n = 0;
  for (index_t k = 0; k < b.size(); ++k) {
    if (b.state[static_cast<std::size_t>(k)].broken) continue;
    sum += double(Law::stiffness(b.state[static_cast<std::size_t>(k)]).axial);
    ++n;
  }
  if (!(n > 0 && sum > 0)) detail::fail("mean_axial_stiffness: the tablet has no unbroken bonds");
  return sum / double(n);
}

/// Membership of the largest cluster the pairs link among n particles (1: in it), by
/// union-find with path halving; ties go to the cluster that reached the size first.
inline std::vector<char> largest_cluster(index_t n, const std::vector<bond_pair>& pairs) {
  const auto u = [](index_t i) { return static_cast<std::size_t>(i); };
  std::vector<index_t> root(u(n));
  for (index_t i = 0; i < n; ++i) root[u(i)] = i;
  const auto find = [&](index_t i) {
    while (root[u(i)] != i) i = root[u(i)] = root[u(root[u(i)])];
    return i;
  };
  for (const auto& e : pairs) root[u(find(e[0]))] = find(e[1]);
  std::vector<index_t> size(u(n), 0);
  index_t best = -1;
  for (index_t i = 0; i < n; ++i) {
    root[u(i)] = find(i);
    if (++size[u(root[u(i)])] > (best < 0 ? 0 : size[u(best)])) best = root[u(i)];
  }
  std::vector<char> in(u(n), 0);
  for (index_t i = 0; i < n; ++i) in[u(i)] = root[u(i)] == best;
  return in;
}

}  // namespace beamdem
