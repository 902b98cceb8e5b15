// beamdem/packing/stats.hpp: statistics of a packing and its bond network.
//
//   volume_fraction      sum of particle volumes (areas in 2D) / body volume
//   wall_profile         volume fraction against the distance to the nearest wall,
//                        measured on a regular lattice of probe points (deterministic)
//   size_statistics      mean radius, realised CV (population), min, max
//   overlap_statistics   mean and max contact overlap / mean diameter
//   fabric               F = <n n> over bonds (n the unit bond direction) and the
//                        anisotropy |F - tr(F)/D I| / |tr(F)/D I| (Frobenius norms):
//                        0 for isotropic directions, sqrt(D - 1) for aligned ones
// Z mean and histogram: coordination() in bond_network.hpp.
#pragma once

#include <beamdem/core/bonds.hpp>
#include <beamdem/core/cell_grid.hpp>
#include <beamdem/core/particles.hpp>
#include <beamdem/packing/domain.hpp>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

namespace beamdem {

template <Space Sp>
double particle_volume(typename Sp::scalar R) {
  const double r = double(R);
  return Sp::dim == 3 ? 4.0 / 3.0 * std::numbers::pi * r * r * r : std::numbers::pi * r * r;
}

template <Space Sp, Domain Dom>
double volume_fraction(const particles<Sp>& p, const Dom& domain) {
  double v = 0;
  for (index_t i = 0; i < p.size(); ++i) v += particle_volume<Sp>(p.radius(i));
  return v / double(domain.volume());
}

struct size_stats {
  double mean = 0, cv = 0, min = 0, max = 0;
};

template <Space Sp>
size_stats size_statistics(const particles<Sp>& p) {
  size_stats s;
  const index_t n = p.size();
  if (n == 0) return s;
  double m = 0;
  s.min = s.max = double(p.radius(0));
  for (index_t i = 0; i < n; ++i) {
    m += double(p.radius(i));
    s.min = std::min(s.min, double(p.radius(i)));
    s.max = std::max(s.max, double(p.radius(i)));
  }
  m /= n;
  double v = 0;
  for (index_t i = 0; i < n; ++i) v += (double(p.radius(i)) - m) * (double(p.radius(i)) - m);
  s.mean = m;
  s.cv = std::sqrt(v / n) / m;
  return s;
}

struct overlap_stats {
  double mean = 0, max = 0;  ///< over overlapping pairs, / mean diameter
  index_t contacts = 0;        ///< overlapping pairs
};

template <Space Sp>
overlap_stats overlap_statistics(const particles<Sp>& p) {
  using S = typename Sp::scalar;
  overlap_stats o;
  const index_t n = p.size();
  if (n < 2) return o;
  const auto sz = size_statistics(p);
  cell_grid<Sp> grid(p.x, S(2 * sz.max));
  double sum = 0;
  for (index_t i = 0; i < n; ++i)
    grid.for_each_within(p.x.col(i), S(double(p.radius(i)) + sz.max), [&](index_t j, S r2) {
      if (j <= i) return;
      const double ov = double(p.radius(i)) + double(p.radius(j)) - std::sqrt(double(r2));
      if (ov > 0) sum += ov, o.max = std::max(o.max, ov), ++o.contacts;
    });
  const double d = 2 * sz.mean;
  o.mean = o.contacts ? sum / o.contacts / d : 0;
  o.max /= d;
  return o;
}

struct wall_profile_result {
  std::vector<double> distance;  ///< bin centres: distance to the nearest wall (m)
  std::vector<double> phi;       ///< volume fraction in the bin
  std::vector<std::int64_t> probes;
};

/// Volume fraction against wall distance, bins [k w, (k+1) w), k < bins. Probes lie on a
/// regular lattice of spacing min(w / 2, mean radius / 3), coarsened to at most
/// max_probes points in the bounding box.
template <Space Sp, Domain Dom>
wall_profile_result wall_profile(const particles<Sp>& p, const Dom& domain, double bin_width, int bins,
                                 std::int64_t max_probes = 4'000'000) {
  using S = typename Sp::scalar;
  using vector = typename Sp::vector;
  constexpr int D = Sp::dim;
  require_positive("wall_profile bin width", bin_width);
  if (bins < 1) detail::fail("wall_profile: bins = ", bins, " must be >= 1");
  const auto sz = size_statistics(p);
  const auto bb = domain.bounds();
  double h = std::min(bin_width / 2, sz.mean / 3);
  double vol = 1;
  for (int d = 0; d < D; ++d) vol *= double(bb.hi(d) - bb.lo(d));
  h = std::max(h, std::pow(vol / double(max_probes), 1.0 / D));
  std::array<std::int64_t, 3> m{1, 1, 1};
  for (int d = 0; d < D; ++d) m[d] = std::max<std::int64_t>(1, std::int64_t(double(bb.hi(d) - bb.lo(d)) / h));
  cell_grid<Sp> grid(p.x, S(2 * sz.max));
  wall_profile_result r;
  std::vector<std::int64_t> solid(bins, 0);
  r.probes.assign(bins, 0);
  const std::int64_t total = m[0] * m[1] * m[2];
  for (std::int64_t k = 0; k < total; ++k) {
    const std::int64_t ix = k % m[0], iy = (k / m[0]) % m[1], iz = k / (m[0] * m[1]);
    const std::int64_t idx[3] = {ix, iy, iz};
    vector q;
    for (int d = 0; d < D; ++d)
      q(d) = S(double(bb.lo(d)) + (double(idx[d]) + 0.5) * double(bb.hi(d) - bb.lo(d)) / double(m[d]));
    const double dist = double(domain.distance(q));
    if (dist < 0) continue;
    const auto bin = static_cast<std::int64_t>(dist / bin_width);
    if (bin >= bins) continue;
    ++r.probes[bin];
    bool covered = false;
    grid.for_each_within(q, S(sz.max), [&](index_t j, S r2) {
      covered = covered || r2 <= p.radius(j) * p.radius(j);
    });
    solid[bin] += covered;
  }
  for (int b = 0; b < bins; ++b) {
    r.distance.push_back((b + 0.5) * bin_width);
    r.phi.push_back(r.probes[b] ? double(solid[b]) / double(r.probes[b]) : 0.0);
  }
  return r;
}

template <Space Sp>
struct fabric_result {
  Eigen::Matrix<double, Sp::dim, Sp::dim> tensor = Eigen::Matrix<double, Sp::dim, Sp::dim>::Zero();
  double anisotropy = 0;
};

template <Space Sp>
fabric_result<Sp> fabric(const particles<Sp>& p, const std::vector<bond_pair>& pairs) {
  constexpr int D = Sp::dim;
  fabric_result<Sp> f;
  for (const auto& b : pairs) {
    const Eigen::Matrix<double, D, 1> d = (p.x.col(b[1]) - p.x.col(b[0])).template cast<double>();
    const double l2 = d.squaredNorm();
    if (l2 > 0) f.tensor += d * d.transpose() / l2;
  }
  if (pairs.empty()) return f;
  f.tensor /= double(pairs.size());
  const double iso = f.tensor.trace() / D;
  const Eigen::Matrix<double, D, D> dev = f.tensor - iso * Eigen::Matrix<double, D, D>::Identity();
  f.anisotropy = dev.norm() / (iso * std::sqrt(double(D)));
  return f;
}

}  // namespace beamdem
