// beamdem/stress/zhou.hpp: per-particle stress tensors of a bonded packing, the
// symmetrised Zhou (virial) form (docs/model-stress.md, "Halo stress estimator").
//
// A bond b = (i, j) exerts the force f_ij on i (bonds::load holds f_b = f_ji, the force on
// j, so f_ij = -f_b) with branch vector l_ij = x_j - x_i. In the paper's eq. (6),
// f_ij (x) l_ij = f_ji (x) l_ji (both factors change sign), so each end of the bond holds
// half of the bond dipole:
//
//   M_i = 1/2 sum_{j bonded to i} sym(f_ij (x) l_ij)   [N m], sym(A) = (A + A^T) / 2
//
// The sum of M_i over a region divided by its volume is the region's mean stress
// (average-stress theorem; tension positive). `sym` drops the antisymmetric part that a
// beam's shear force carries together with its end moments (the couple stress), which
// is not part of the Cauchy stress. Loads are evaluated from the law at the particles'
// current configuration (elastic part only; damping forces are not stress).
//
// A single particle's stress M_i / V_i (V_i = its volume / phi) is noisy by nature: the
// halo estimator (stress/halo.hpp) sums M_i over a neighbourhood instead.
#pragma once

#include <beamdem/core/bonds.hpp>
#include <beamdem/core/error.hpp>
#include <beamdem/core/particles.hpp>
#include <beamdem/core/space.hpp>
#include <beamdem/detail/parallel.hpp>

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <vector>

namespace beamdem {

/// A symmetric D x D tensor, always in double: stress sums over thousands of particles
/// must not lose digits in float scenes.
template <int D>
using stress_tensor = Eigen::Matrix<double, D, D>;

/// sym(f (x) d): the symmetrised dipole of a force f acting at branch d (N m). With f the
/// force on i and d the branch from i to j, a stretched bond gives a positive (tensile)
/// dipole along d.
template <class Vf, class Vd>
auto bond_dipole(const Vf& f, const Vd& d) {
  constexpr int D = Vf::RowsAtCompileTime;
  const Eigen::Matrix<double, D, 1> fd = f.template cast<double>(), dd = d.template cast<double>();
  const stress_tensor<D> a = fd * dd.transpose();
  return stress_tensor<D>((a + a.transpose()) / 2);
}

/// Per-particle Zhou tensors M_i = 1/2 sum_j sym(f_ij (x) l_ij) [N m] of the unbroken
/// bonds, loads from the law at the current positions and orientations. O(bonds).
template <Space Sp, class Law>
std::vector<stress_tensor<Sp::dim>> zhou_tensors(const particles<Sp>& p, const bonds<Sp, Law>& b) {
  constexpr int D = Sp::dim;
  if (!b.adjacency_valid(p.size())) detail::fail("zhou_tensors: the bond adjacency is not built for ", p.size(), " particles");
  std::vector<stress_tensor<D>> half(static_cast<std::size_t>(b.size()));
  detail::parallel_for(b.size(), [&](std::int64_t k) {
    const auto& st = b.state[static_cast<std::size_t>(k)];
    if (st.broken) {
      half[static_cast<std::size_t>(k)].setZero();
      return;
    }
    const index_t i = b.ends[static_cast<std::size_t>(k)][0], j = b.ends[static_cast<std::size_t>(k)][1];
    const bond_load<Sp> l = Law::evaluate(st, p.x.col(i), p.x.col(j), p.q.col(i), p.q.col(j));
    const typename Sp::vector d = p.x.col(j) - p.x.col(i);
    const typename Sp::vector f_on_i = -l.f;
    half[static_cast<std::size_t>(k)] = bond_dipole(f_on_i, d) / 2;
  });
  std::vector<stress_tensor<D>> M(static_cast<std::size_t>(p.size()));
  detail::parallel_for(p.size(), [&](std::int64_t pi) {
    stress_tensor<D> m = stress_tensor<D>::Zero();
    for (index_t e = b.offset[static_cast<std::size_t>(pi)]; e < b.offset[static_cast<std::size_t>(pi) + 1]; ++e)
      m += half[static_cast<std::size_t>(b.entry[static_cast<std::size_t>(e)] >> 1)];
    M[static_cast<std::size_t>(pi)] = m;
  });
  return M;
}

/// Adds the dipole of an extra pair force (a contact: force f on i by j, branch d = x_j - x_i)
/// to both ends, as zhou_tensors() does for bonds.
template <int D, class Vf, class Vd>
void add_pair_dipole(std::vector<stress_tensor<D>>& M, index_t i, index_t j, const Vf& f, const Vd& d) {
  const stress_tensor<D> h = bond_dipole(f, d) / 2;
  M[static_cast<std::size_t>(i)] += h;
  M[static_cast<std::size_t>(j)] += h;
}

/// Per-particle stress M_i / V_i [Pa] with V_i = v_i / phi, v_i the sphere volume (3D) or,
/// in 2D, the disc area times `thickness` (m) of the body: the particle's share of the
/// body at solid fraction phi. For output and maps; use the halo for quantitative values.
template <Space Sp>
std::vector<stress_tensor<Sp::dim>> particle_stress(const particles<Sp>& p, const std::vector<stress_tensor<Sp::dim>>& M,
                                                    double phi, double thickness = 1.0) {
  if (!(phi > 0 && phi <= 1)) detail::fail("particle_stress: solid fraction phi = ", phi, " must lie in (0, 1]");
  require_positive("particle_stress: thickness (m)", thickness);
  if (M.size() != static_cast<std::size_t>(p.size()))
    detail::fail("particle_stress: ", M.size(), " tensors for ", p.size(), " particles");
  std::vector<stress_tensor<Sp::dim>> s(M.size());
  for (index_t i = 0; i < p.size(); ++i) {
    const double r = double(p.radius(i));
    const double v = Sp::dim == 3 ? 4.0 / 3.0 * std::numbers::pi * r * r * r : std::numbers::pi * r * r * thickness;
    s[static_cast<std::size_t>(i)] = M[static_cast<std::size_t>(i)] * (phi / v);
  }
  return s;
}

}  // namespace beamdem
