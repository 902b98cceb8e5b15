// beamdem/scenes/saved_packing.hpp: a tablet's packing read back from a file
// (io/packing_file.hpp) instead of packed, for diametral_compression_options::packing_file:
// the particles are checked against the body and against the mean radius the options
// set, and the pack report is rebuilt from them (particles, phi) as pack() computes it.
#pragma once

#include <beamdem/core/bonds.hpp>
#include <beamdem/core/error.hpp>
#include <beamdem/core/particles.hpp>
#include <beamdem/io/packing_file.hpp>
#include <beamdem/packing/domain.hpp>
#include <beamdem/packing/pack_options.hpp>

#include <chrono>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace beamdem::detail {

/// The particles of a packing file, checked against the body and the mean radius the
/// options set (options::packing_file); its bonds into `pairs`.
template <Space Sp>
particles<Sp> load_saved_packing(const std::string& path, const cylinder<Sp>& b, double mean_r,
                                 std::vector<bond_pair>& pairs, pack_report<typename Sp::scalar>* report) {
  constexpr int D = Sp::dim;
  const auto t0 = std::chrono::steady_clock::now();
  packing_data<Sp> d;
  try {
    d = load_packing<Sp>(path);
  } catch (const invalid_input&) {
    throw;
  } catch (const error& e) {
    std::string what = e.what();
    if (what.rfind("beamdem: ", 0) == 0) what.erase(0, 9);  // refuse() adds it again
    detail::refuse("diametral_compression: packing_file: ", what);
  }
  const auto& p = d.particles;
  if (p.size() == 0) detail::refuse("diametral_compression: packing_file ", path, " holds no particles");
  double sum_r = 0, vol = 0;
  for (index_t i = 0; i < p.size(); ++i) {
    const double r = double(p.radius(i));
    if (double(b.distance(p.x.col(i))) < r * (1 - 1e-9))
      detail::refuse("diametral_compression: packing_file ", path, ": particle ", i, " (radius ", r, " m) reaches ",
                     r - double(b.distance(p.x.col(i))), " m outside the body (R = ", double(b.radius()),
                     " m): a packing of another body");
    sum_r += r;
    vol += D == 3 ? 4.0 / 3.0 * std::numbers::pi * r * r * r : std::numbers::pi * r * r;
  }
  const double mean = sum_r / double(p.size());
  if (std::abs(mean / mean_r - 1) > 0.05)
    detail::refuse("diametral_compression: packing_file ", path, ": mean radius ", mean, " m, but the options' particle "
                   "count sets ", mean_r, " m (", std::abs(mean / mean_r - 1) * 100, " % off, at most 5 %): pass the "
                   "particle count of the run that saved it (", p.size(), " particles in the file)");
  if (report) {
    *report = {};
    report->particles = p.size();
    report->phi = typename Sp::scalar(vol / double(b.volume()));
    report->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  pairs = std::move(d.bonds);
  return std::move(d.particles);
}

}  // namespace beamdem::detail
