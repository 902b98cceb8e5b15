// beamdem/integrate/linear_tangent.hpp: the exact tangent of the bonds at the stress-free
// rest state, the stiffness of the linear elastic lattice (the quasi-static fracture path's
// K, scenes/quasi_static_fracture.hpp), for any BondLaw (laws/bond_law.hpp).
//
// Linearity. The bonds are linearised about the rest state: for a bond of rest chord
// L0 n0 and end displacements (u_i, theta_i), (u_j, theta_j), the law's
// linear_deformation gives its deformation to first order (both laws shipped:
//   delta = n0 . (u_j - u_i),   chord rotation c = n0 x (u_j - u_i) / L0,
//   bending theta_e = theta_e - c (2D), the part of theta_e normal to n0 less c (3D),
//   twist phi = n0 . (theta_j - theta_i) (3D)),
// and the loads are the law's loads() of those deformations at the rest chord:
// the tangent of the law at rest, exactly (bond_tangent's finite differences agree to
// their truncation, ~1e-11 of |K|; the tests compare them). K is assembled from these elements,
// so removing a bond removes exactly what it added.
#pragma once

#include <beamdem/core/bonds.hpp>
#include <beamdem/core/particles.hpp>
#include <beamdem/core/space.hpp>
#include <beamdem/laws/bond_law.hpp>
#include <beamdem/solvers/linear_solver.hpp>

#include <Eigen/Core>
#include <Eigen/Sparse>

#include <cstdint>
#include <vector>

namespace beamdem {

namespace detail {

/// The linearised bond of one law at rest (see the header's comment).
template <Space Sp, BondLaw Law>
struct linear_beam {
  using S = typename Sp::scalar;
  using vector = typename Sp::vector;
  using angular = typename Sp::angular;
  static constexpr int D = Sp::dim, A = Sp::angular_dim, B = D + A, E = 2 * B;
  using element = Eigen::Matrix<double, E, 1>;

  /// Deformation, to first order, of the bond of state st, rest chord L n, under the end
  /// displacements ue (u_i, theta_i, u_j, theta_j): the law's linear_deformation.
  static typename Law::deformation deform(const typename Law::state& st, const vector& n, S L, const element& ue) {
    const vector du = (ue.template segment<D>(B) - ue.template segment<D>(0)).template cast<S>();
    const angular ti = ue.template segment<A>(D).template cast<S>(), tj = ue.template segment<A>(B + D).template cast<S>();
    return Law::linear_deformation(st, n, L, du, ti, tj);
  }
  /// Generalised loads (f_i, m_i, f_j, m_j) of a deformation.
  static element loads(const typename Law::state& st, const typename Law::deformation& d) {
    const bond_load<Sp> l = Law::loads(st, d);
    element g;
    g.template segment<D>(0) = (-l.f).template cast<double>();
    g.template segment<A>(D) = l.mi.template cast<double>();
    g.template segment<D>(B) = l.f.template cast<double>();
    g.template segment<A>(B + D) = l.mj.template cast<double>();
    return g;
  }
  /// Strain energy of a deformation (J), the law's, in double where the law offers it.
  static double energy(const typename Law::state& st, const typename Law::deformation& d) {
    if constexpr (requires { Law::template strain_energy<double>(st, d); })
      return Law::template strain_energy<double>(st, d);
    else
      return double(Law::strain_energy(st, d));
  }
  /// Element stiffness -d(loads)/d(ue), column by column.
  static Eigen::Matrix<double, E, E> stiffness(const typename Law::state& st, const vector& n, S L) {
    Eigen::Matrix<double, E, E> K;
    for (int c = 0; c < E; ++c) {
      element e = element::Zero();
      e(c) = 1;
      K.col(c) = -loads(st, deform(st, n, L, e));
    }
    return 0.5 * (K + K.transpose());
  }
};

}  // namespace detail

/// Lower triangle of the linearised bonds' stiffness at rest over the free dofs numbered
/// by free_dofs (the tangent bond_tangent approximates by finite differences there).
template <Space Sp, BondLaw Law>
sparse_matrix linear_bond_tangent(const particles<Sp>& p, const bonds<Sp, Law>& b, const std::vector<std::int64_t>& dof,
                                  std::int64_t n_free) {
  using lb = detail::linear_beam<Sp, Law>;
  constexpr int B = lb::B, E = lb::E;
  std::vector<Eigen::Triplet<double, std::int64_t>> trip;
  trip.reserve(static_cast<std::size_t>(b.size()) * (E * (E + 1) / 2));
  for (index_t k = 0; k < b.size(); ++k) {
    const auto& st = b.state[static_cast<std::size_t>(k)];
    if (st.broken) continue;
    const index_t ends[2] = {b.ends[static_cast<std::size_t>(k)][0], b.ends[static_cast<std::size_t>(k)][1]};
    const typename Sp::vector dx = p.x.col(ends[1]) - p.x.col(ends[0]);
    const auto L = dx.norm();
    const auto Ke = lb::stiffness(st, typename Sp::vector(dx / L), L);
    for (int c = 0; c < E; ++c) {
      const std::int64_t dc = dof[static_cast<std::size_t>(ends[c / B]) * B + c % B];
      if (dc < 0) continue;
      for (int r = 0; r < E; ++r) {
        const std::int64_t dr = dof[static_cast<std::size_t>(ends[r / B]) * B + r % B];
        if (dr >= dc) trip.emplace_back(dr, dc, Ke(r, c));
      }
    }
  }
  sparse_matrix M(n_free, n_free);
  M.setFromTriplets(trip.begin(), trip.end());
  return M;
}

}  // namespace beamdem
