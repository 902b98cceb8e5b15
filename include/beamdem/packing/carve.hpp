// beamdem/packing/carve.hpp: cut a body out of a bulk packing.
//
// carve(p, body) keeps the particles whose centres lie in `body` (clearance >= 0) and
// drops the rest. It is the discrete analogue of machining: a hole drilled in a tablet
// leaves the surface particles straddling the cut (centres inside, spheres reaching into
// the hole), with the bulk structure right up to the cut. Packing against a wall instead
// (pack() on the holed body) orders a layer of particles along it, which is softer than
// the bulk and moves the stress peak away from the hole (docs/diametral-compression.md,
// "How the hole is made"). Surfaces carved this way are rough on the particle scale; the
// halo estimator clips to the exact body either way.
#pragma once

#include <beamdem/core/particles.hpp>
#include <beamdem/core/space.hpp>

#include <vector>

namespace beamdem {

/// Indices of the particles of p whose centres lie in `body` (Domain: body.distance(x)
/// >= 0), increasing. O(N).
template <Space Sp, class Dom>
std::vector<index_t> carve_indices(const particles<Sp>& p, const Dom& body) {
  std::vector<index_t> keep;
  keep.reserve(static_cast<std::size_t>(p.size()));
  for (index_t i = 0; i < p.size(); ++i)
    if (body.distance(typename Sp::vector(p.x.col(i))) >= 0) keep.push_back(i);
  return keep;
}

/// The particles of p whose centres lie in `body`, in their original order. O(N).
template <Space Sp, class Dom>
particles<Sp> carve(const particles<Sp>& p, const Dom& body) {
  return subset(p, carve_indices(p, body));
}

}  // namespace beamdem
