// beamdem/packing/pack_options.hpp: the parameters, report and jamming error of pack()
// (packing/pack.hpp), apart from the packer so that callers that only configure or catch
// it need not see its internals.
#pragma once

#include <beamdem/core/error.hpp>
#include <beamdem/core/space.hpp>

#include <concepts>
#include <cstdint>
#include <functional>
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

/// What pack() tells pack_options::progress while it runs. The packing is a sequence of
/// FIRE stages (packing/pack.hpp, step 3): growth stages, each at radii s R with s rising
/// towards 1 by a step that adapts to the cost of the last stage, so their number is not
/// known in advance, then one final stage at s = 1 that relaxes the largest overlap to
/// overlap_tolerance. `fraction` is an estimate of the work done, defined as:
///   - growth stages: growth_share x (phi - phi_start) / (phi_goal - phi_start), phi the
///     fraction of the stage's radii, phi_start that of the first stage;
///   - final stage: growth_share + (1 - growth_share) x log(overlap_start / overlap) /
///     log(overlap_start / overlap_goal), on a log scale because FIRE divides the overlap
///     by a roughly constant factor per iteration, never decreasing within the stage;
///   - 1 at the last call (done), after the deflation and the projection into the body.
/// growth_share = 0.7: the growth stages took 64 to 75 % of the time of 2D packings of
/// 20,000 and 100,000 discs, straight and compressed to 0.835 (2026-12-22). The fraction is
/// an estimate for a progress bar, not a measure: a stage that jams makes it stand still
/// until pack() throws.
struct pack_progress {
  static constexpr double growth_share = 0.7;
  int stage = 0;              ///< FIRE stages begun, from 1 (the last call: the final stage's)
  bool final_stage = false;   ///< the stage at the full radii (s = 1)
  bool done = false;          ///< the last call: pack() has finished; phi is pack_report::phi
  double phi = 0;             ///< fraction of the current radii (with compress_phi: of the compressed ones)
  double phi_goal = 0;        ///< compress_phi when compressing, else target_phi; done: target_phi
  double overlap = 0;         ///< largest overlap (pair or wall) / mean diameter, now
  double overlap_goal = 0;    ///< the stage's tolerance / mean diameter (final stage: overlap_tolerance)
  long iterations = 0;        ///< FIRE iterations of the whole run so far
  double seconds = 0;         ///< since pack() started
  double fraction = 0;        ///< estimate of the work done, in [0, 1] and non-decreasing (see above)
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
  index_t max_particles = 40'000'000;
  bool verbose = false;            ///< one line per stage on stderr
  /// Called while packing (pack_progress): at most once per progress_seconds during the
  /// FIRE stages (the clock is read every 16 iterations), and once at the end with done
  /// set. Empty: not called, and pack() does no extra work.
  std::function<void(const pack_progress&)> progress;
  double progress_seconds = 0.5;   ///< least time between two progress calls (s); 0: every 16 iterations
};

template <std::floating_point S>
struct pack_report {
  index_t particles = 0;
  S phi = 0;            ///< sum of particle volumes / body volume
  S mean_overlap = 0;   ///< mean overlap of overlapping pairs / mean diameter
  S max_overlap = 0;    ///< largest pair overlap / mean diameter
  index_t contacts = 0;   ///< overlapping pairs
  long iterations = 0;  ///< FIRE iterations
  int stages = 0;
  int neighbour_builds = 0;
  double seconds = 0;
};

}  // namespace beamdem
