// beamdem/core/bonds.hpp: the bond list of one bond law, with per-bond law state, the
// loads of the last evaluation, and a CSR particle -> (bond, side) adjacency.
//
// Forces are computed per bond into `load` (no scattering), then gathered per particle
// through the adjacency in a fixed order: no atomics, and bit-identical results for any
// thread count (DESIGN.md, "Performance shape").
#pragma once

#include <beamdem/core/error.hpp>
#include <beamdem/core/particles.hpp>
#include <beamdem/core/space.hpp>
#include <beamdem/detail/parallel.hpp>

#include <array>
#include <vector>

namespace beamdem {

/// Loads one bond exerts, in the world frame: force `f` on particle j (and -f on i),
/// moment `mi` on i and `mj` on j. Moment balance: mi + mj + (x_j - x_i) x f = 0.
template <Space Sp>
struct bond_load {
  typename Sp::vector f = Sp::vector::Zero();
  typename Sp::angular mi = Sp::angular::Zero();
  typename Sp::angular mj = Sp::angular::Zero();
};

/// A pair of particle indices (i, j), i != j.
using bond_pair = std::array<index, 2>;

/// Adds pair loads to the particles through a CSR adjacency: the entries of particle p
/// are [offset[p], offset[p+1]), each 2 * pair + side (side 0: p is i, 1: p is j). Every
/// particle sums its own entries in order: no atomics, the same sums for any thread
/// count. Shared by bond_forces and contacts.
template <Space Sp>
void gather_pair_loads(particles<Sp>& p, const std::vector<index>& offset, const std::vector<index>& entry,
                       const std::vector<bond_load<Sp>>& load) {
  using vector = typename Sp::vector;
  using angular = typename Sp::angular;
  constexpr int D = Sp::dim, A = Sp::angular_dim;
  // raw pointers taken once, as a hand-written loop would (bench/scene_overhead.cpp)
  const index* off = offset.data();
  const index* ent = entry.data();
  const bond_load<Sp>* ld = load.data();
  typename Sp::scalar* f = p.f.data();
  typename Sp::scalar* t = p.t.data();
  detail::parallel_for(p.size(), [=](std::int64_t pi) {
    vector fi = vector::Zero();
    angular ti = angular::Zero();
    for (index e = off[pi]; e < off[pi + 1]; ++e) {
      const index code = ent[e];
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
  std::vector<index> offset;          ///< CSR: entries of particle p are [offset[p], offset[p+1])
  std::vector<index> entry;           ///< CSR entry = 2 * bond + side (side 0: particle is i, 1: j)

  index size() const { return static_cast<index>(ends.size()); }

  /// Creates the bond (i, j) in the particles' current configuration, which becomes its
  /// stress-free reference state. Call build_adjacency() after the last add().
  index add(const Law& law, const particles<Sp>& p, index i, index j) {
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
  void build_adjacency(index n_particles) {
    offset.assign(static_cast<std::size_t>(n_particles) + 1, 0);
    for (const auto& e : ends)
      for (index s = 0; s < 2; ++s) {
        require_index("bond end", e[s], n_particles);
        ++offset[static_cast<std::size_t>(e[s]) + 1];
      }
    for (std::size_t k = 1; k < offset.size(); ++k) offset[k] += offset[k - 1];
    entry.resize(2 * ends.size());
    std::vector<index> fill(offset.begin(), offset.end() - 1);
    for (index b = 0; b < size(); ++b)
      for (index s = 0; s < 2; ++s)
        entry[static_cast<std::size_t>(fill[static_cast<std::size_t>(ends[b][s])]++)] = 2 * b + s;
    adjacency_valid_ = true;
    n_particles_ = n_particles;
  }

  bool adjacency_valid(index n_particles) const { return adjacency_valid_ && n_particles_ == n_particles; }

  /// Number of bonds of particle p (cardinal number), broken ones included.
  index degree(index p) const { return offset[p + 1] - offset[p]; }

private:
  bool adjacency_valid_ = false;
  index n_particles_ = -1;
};

}  // namespace beamdem
