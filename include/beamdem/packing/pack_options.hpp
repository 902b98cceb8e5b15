// beamdem/packing/pack_options.hpp: the parameters, report and jamming error of pack()
// (packing/pack.hpp), apart from the packer so that callers that only configure or catch
// it need not see its internals.
#pragma once

#include <beamdem/core/error.hpp>
#include <beamdem/core/space.hpp>

#include <concepts>
#include <cstdint>
#include <string>

namespace beamdem {

/// Default target fraction. 3D: 0.64 (the reference tablet). 2D: 0.82 area fraction of
/// discs, which, like 0.64 in 3D, lies about 0.02 to 0.03 below random close packing of
/// polydisperse discs (~0.84 to 0.85 at CV 0.2 to 0.3; monodisperse discs crystallise at
/// 0.9069): dense, disordered, and reachable without jamming (docs/packing.md).
template <int D>
inline constexpr double default_target_phi = D == 3 ? 0.64 : 0.82;

/// Thrown by pack() when the target fraction is not reached: the packing jammed below
/// (or with too much overlap at) the target, or the iteration budget ran out. A caller may
/// retry a lower target; phi_reached is where the packing stopped.
class pack_jammed : public error {
public:
  pack_jammed(const std::string& what, double phi_at_stop) : error(what), phi_reached(phi_at_stop) {}
  double phi_reached;
};

template <std::floating_point S>
struct pack_options {
  S target_phi = S(0);             ///< volume (3D) or area (2D) fraction; 0: default_target_phi<D>
  /// > target_phi: compress to this fraction, then shrink every radius by
  /// (target_phi / compress_phi)^(1/D) about its centre. Below jamming a packing relaxed
  /// to zero overlap keeps the density fluctuations of its random start (voids); packed
  /// near jamming and deflated, the structure is homogeneous and every near contact gets
  /// the same relative gap (docs/packing.md, "Compress, then deflate"). 0: off.
  S compress_phi = S(0);
  std::uint64_t seed = 1;          ///< seeds the sizes and the initial positions
  S density = S(1500);             ///< particle density rho (kg/m^3)
  std::int32_t group = 0;          ///< group id of every particle
  S overlap_tolerance = S(1e-3);   ///< final max overlap (pair or wall) / mean diameter
  long max_iterations = 200000;    ///< FIRE iteration budget of the whole run
  index max_particles = 40'000'000;
  bool verbose = false;            ///< one line per stage on stderr
};

template <std::floating_point S>
struct pack_report {
  index particles = 0;
  S phi = 0;            ///< sum of particle volumes / body volume
  S mean_overlap = 0;   ///< mean overlap of overlapping pairs / mean diameter
  S max_overlap = 0;    ///< largest pair overlap / mean diameter
  index contacts = 0;   ///< overlapping pairs
  long iterations = 0;  ///< FIRE iterations
  int stages = 0;
  int neighbour_builds = 0;
  double seconds = 0;
};

}  // namespace beamdem
