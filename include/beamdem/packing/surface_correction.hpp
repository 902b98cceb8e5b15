// beamdem/packing/surface_correction.hpp: give the particles at a cut the stiffness the cut
// took from them (docs/model.md, "Surface correction at a cut").
//
// Cutting a body out of a bonded packing (a drilled hole, packing/carve.hpp) leaves the
// particles at the cut with neighbours on one side only: a skin softer than the bulk, which
// lowers the stress the halo reads there (docs/diametral-compression.md, "The skin"). The
// energy-based surface correction of peridynamics (Le and Bobaru, "Surface corrections for
// peridynamic models in elasticity and fracture", Comput. Mech. 61, 2018) restores it:
//   - the uncut body is bonded with the same network; its bonds with one end cut away are
//     the bonds the surviving end lost;
//   - for a particle i and a unit direction t, W_i(t) is the energy of i's beams under the
//     affine strain t (x) t with rotations held (Law::uniaxial_energy), and
//     c_i(t) = (W_i(t) + W_lost_i(t)) / W_i(t);  c_i = 1 exactly if i lost nothing;
//   - the beam (i, j) of rest direction n has its stiffnesses scaled by
//     (c_i(n) + c_j(n)) / 2 (Law::scale_stiffness).
// Beams between two particles that lost nothing are untouched, bit for bit. The scaled
// beams are stiffer, so the critical time step (scene::critical_dt, computed from the
// states) shrinks with them. Any bond law with those two static members can be corrected.
#pragma once

#include <beamdem/core/bonds.hpp>
#include <beamdem/core/error.hpp>
#include <beamdem/core/particles.hpp>
#include <beamdem/core/space.hpp>

#include <algorithm>
#include <vector>

namespace beamdem {

/// What restore_cut_stiffness changed.
struct surface_correction_report {
  index_t lost_bonds = 0;         ///< bonds of the uncut network with one end cut away
  index_t skin_particles = 0;     ///< survivors that lost at least one bond
  index_t beams_scaled = 0;       ///< survivor beams with a factor != 1
  double mean_factor = 1;       ///< mean factor over the scaled beams
  double max_factor = 1;        ///< largest factor
};

/// Scales the beams `b` of the cut body `cut` by the energy-based surface correction.
///   full:       the particles before the cut, in the stress-free state the bonds were made in
///   full_pairs: the bond network of the uncut body (indices into full)
///   kept:       full index of each particle of `cut`, increasing (carve_indices)
///   cut:        the survivors, in the order of `kept`; b's bonds index them
/// Throws if kept and cut disagree in size, order or positions.
template <class Law, Space Sp>
surface_correction_report restore_cut_stiffness(const Law& law, const particles<Sp>& full,
                                                const std::vector<bond_pair>& full_pairs,
                                                const std::vector<index_t>& kept, const particles<Sp>& cut,
                                                bonds<Sp, Law>& b) {
  using S = typename Sp::scalar;
  using vector = typename Sp::vector;
  if (static_cast<index_t>(kept.size()) != cut.size())
    detail::fail("restore_cut_stiffness: kept lists ", kept.size(), " particles, the cut body has ", cut.size());
  std::vector<index_t> to_cut(static_cast<std::size_t>(full.size()), -1);
  for (std::size_t k = 0; k < kept.size(); ++k)
    if (kept[k] < 0 || kept[k] >= full.size() || (k > 0 && kept[k] <= kept[k - 1]))
      detail::fail("restore_cut_stiffness: kept[", k, "] = ", kept[k], " must be increasing and in [0, ", full.size(), ")");
  for (std::size_t k = 0; k < kept.size(); ++k) {
    const index_t i = kept[k];
    const S tol = S(1e-9) * std::max(S(1), full.x.col(i).cwiseAbs().maxCoeff());
    if ((full.x.col(i) - cut.x.col(static_cast<index_t>(k))).cwiseAbs().maxCoeff() > tol)
      detail::fail("restore_cut_stiffness: particle ", k, " of the cut body is not at full particle ", i,
                   " (the cut must keep positions)");
    to_cut[static_cast<std::size_t>(i)] = static_cast<index_t>(k);
  }
  if (!b.adjacency_valid(cut.size())) b.build_adjacency(cut.size());

  struct lost_beam {
    vector n;
    typename Law::state s;
  };
  surface_correction_report rep;
  std::vector<std::vector<lost_beam>> lost(static_cast<std::size_t>(cut.size()));
  for (const auto& [i, j] : full_pairs) {
    const index_t ci = to_cut[static_cast<std::size_t>(i)], cj = to_cut[static_cast<std::size_t>(j)];
    if ((ci >= 0) == (cj >= 0)) continue;  // both kept, or both cut away
    const vector n = (full.x.col(j) - full.x.col(i)).normalized();
    lost[static_cast<std::size_t>(ci >= 0 ? ci : cj)].push_back({n, law.make_state(full, i, j)});
    ++rep.lost_bonds;
  }
  auto direction = [&](index_t bond) {
    return vector((cut.x.col(b.ends[bond][1]) - cut.x.col(b.ends[bond][0])).normalized());
  };
  auto c_of = [&](index_t i, const vector& t) -> double {
    const auto& li = lost[static_cast<std::size_t>(i)];
    if (li.empty()) return 1.0;
    double W = 0, Wl = 0;
    for (index_t e = b.offset[static_cast<std::size_t>(i)]; e < b.offset[static_cast<std::size_t>(i) + 1]; ++e) {
      const index_t bond = b.entry[static_cast<std::size_t>(e)] >> 1;
      W += double(Law::uniaxial_energy(b.state[bond], direction(bond), t));
    }
    for (const auto& l : li) Wl += double(Law::uniaxial_energy(l.s, l.n, t));
    return W > 0 ? (W + Wl) / W : 1.0;  // no energy along t left to scale
  };
  for (std::size_t i = 0; i < lost.size(); ++i) rep.skin_particles += !lost[i].empty();
  std::vector<double> factor(static_cast<std::size_t>(b.size()), 1.0);  // all read before any is applied
  for (index_t bond = 0; bond < b.size(); ++bond) {
    const vector n = direction(bond);
    factor[static_cast<std::size_t>(bond)] = 0.5 * (c_of(b.ends[bond][0], n) + c_of(b.ends[bond][1], n));
  }
  double sum = 0;
  for (index_t bond = 0; bond < b.size(); ++bond) {
    const double f = factor[static_cast<std::size_t>(bond)];
    if (f == 1.0) continue;
    Law::scale_stiffness(b.state[bond], S(f));
    ++rep.beams_scaled;
    sum += f;
    rep.max_factor = std::max(rep.max_factor, f);
  }
  if (rep.beams_scaled > 0) rep.mean_factor = sum / double(rep.beams_scaled);
  return rep;
}

}  // namespace beamdem
