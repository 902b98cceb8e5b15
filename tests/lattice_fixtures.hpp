// Lattice fixtures shared by the stress and failure tests: an affine strain of a
// particle set and the exact stress of an infinite square (cubic) lattice of beams with
// axis and face-diagonal bonds under that strain.
#pragma once

#include <beamdem/core/bonds.hpp>
#include <beamdem/core/particles.hpp>
#include <beamdem/laws/cohesive_beam.hpp>
#include <beamdem/stress/zhou.hpp>

#include <Eigen/Core>
#include <cmath>
#include <vector>

namespace beamdem::test {

/// Strains the lattice affinely, x -> (I + eps) x, no rotations.
template <class Sp>
void strain(particles<Sp>& p, const Eigen::Matrix<double, Sp::dim, Sp::dim>& eps) {
  for (beamdem::index_t i = 0; i < p.size(); ++i) {
    const Eigen::Matrix<double, Sp::dim, 1> x = p.x.col(i).template cast<double>();
    p.x.col(i) = (x + eps * x).template cast<typename Sp::scalar>();
  }
}

/// The exact stress of the infinite lattice under eps: the dipoles of the bonds of one
/// unit cell (each direction once) over the cell volume s^D, from the same law.
template <class Sp>
stress_tensor<Sp::dim> lattice_stress(const cohesive_beam<Sp>& law, double s, const Eigen::Matrix<double, Sp::dim, Sp::dim>& eps) {
  constexpr int D = Sp::dim;
  std::vector<Eigen::Matrix<double, D, 1>> dirs;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      for (int k = (D == 3 ? -1 : 0); k <= (D == 3 ? 1 : 0); ++k) {
        Eigen::Matrix<double, D, 1> d;
        d(0) = i, d(1) = j;
        if constexpr (D == 3) d(2) = k;
        const double n2 = d.squaredNorm();
        if (n2 == 0 || n2 > 2.01) continue;
        // one of each +- pair: first non-zero component positive
        int first = 0;
        while (d(first) == 0) ++first;
        if (d(first) < 0) continue;
        dirs.push_back(d * s);
      }
  stress_tensor<D> sum = stress_tensor<D>::Zero();
  for (const auto& d : dirs) {
    particles<Sp> two;
    two.resize(2);
    two.set(0, Sp::vector::Zero(), typename Sp::scalar(0.45 * s), 1500);
    two.set(1, d.template cast<typename Sp::scalar>(), typename Sp::scalar(0.45 * s), 1500);
    bonds<Sp, cohesive_beam<Sp>> b;
    b.add_all(law, two, {{0, 1}});
    strain(two, eps);
    const auto M = zhou_tensors(two, b);
    sum += M[0] + M[1];
  }
  return sum / std::pow(s, D);
}

}  // namespace beamdem::test
