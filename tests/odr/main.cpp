// test_odr_simd: see unit.hpp. Exit status 0 when both units agree, 1 otherwise.
#include "unit.hpp"

#include <cstdio>
#include <cstring>

using namespace beamdem;
using namespace beamdem::odr_test;

namespace {

/// Deterministic jitter in [-1/2, 1/2) from integers alone (no libm, no distribution).
double jitter(unsigned k) {
  k = (k ^ 61u) ^ (k >> 16);
  k *= 9u;
  k ^= k >> 4;
  k *= 0x27d4eb2du;
  k ^= k >> 15;
  return double(k % 100000u) / 100000.0 - 0.5;
}

}  // namespace

int main() {
  // a 4 x 4 x 3 lattice of 1 mm spheres bonded up to the face diagonals, then displaced
  // (1e-3 of the spacing) and turned (about 1e-2 rad): every angle in the batch's range
  particles<Sp> p;
  const double h = 2e-3;
  for (int z = 0; z < 3; ++z)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x) p.add(Sp::vector(x * h, y * h, z * h), 1e-3 * (1 + 0.1 * jitter(unsigned(p.size()))), 1500);
  std::vector<bond_pair> pairs;
  for (index_t i = 0; i < p.size(); ++i)
    for (index_t j = i + 1; j < p.size(); ++j)
      if ((p.x.col(j) - p.x.col(i)).norm() < 1.5 * h) pairs.push_back({i, j});
  if (pairs.size() % 8 == 0) pairs.pop_back();  // a scalar tail at every width
  bond_forces<law> bf(law(2e9, 0.5));
  bf.connect(p, pairs);
  for (index_t i = 0; i < p.size(); ++i) {
    const unsigned s = 7u * unsigned(i);
    for (int d = 0; d < 3; ++d) p.x(d, i) += 1e-3 * h * jitter(s + unsigned(d));
    const Eigen::Vector3d axis(jitter(s + 3), jitter(s + 4), 0.5 + jitter(s + 5));
    p.set_orientation(i, p.orientation_of(i) * Eigen::Quaterniond(Eigen::AngleAxisd(2e-2 * jitter(s + 6), axis.normalized())));
  }

  const unit_result a = run_portable(bf, p), b = run_native(bf, p);
  std::printf("batch_width<float>: %d and %d, batch_width<double>: %d and %d (BEAMDEM_SIMD_BYTES = %d), %zu bonds\n",
              a.width_float, b.width_float, a.width_double, b.width_double, BEAMDEM_SIMD_BYTES, pairs.size());
  const auto same = [](const std::vector<double>& u, const std::vector<double>& v) {
    return u.size() == v.size() && std::memcmp(u.data(), v.data(), u.size() * sizeof(double)) == 0;
  };
  bool ok = a.width_float == b.width_float && a.width_double == b.width_double;
  ok = ok && a.width_double == BEAMDEM_SIMD_BYTES / 8 && a.bond_forces_loads.size() == 9 * pairs.size();
  const bool loads_same = same(a.bond_forces_loads, b.bond_forces_loads) && same(a.own_loads, b.own_loads) &&
                          same(a.own_loads, a.bond_forces_loads);
  std::printf("bond loads bit-identical across the units and loops: %s\n", loads_same ? "yes" : "no");
  return ok && loads_same ? 0 : 1;
}
