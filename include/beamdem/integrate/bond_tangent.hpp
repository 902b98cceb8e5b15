// beamdem/integrate/bond_tangent.hpp: the pieces of a static solve on the bond network
// that do not depend on the solver: the numbering of the free degrees of freedom
// (free_dofs), the tangent stiffness of the unbroken bonds by central differences of
// the law (bond_tangent; integrate/direct_static.hpp explains the perturbations), the
// particles no chain of bonds holds (floating_particles) and the rigid-body modes of the
// free dofs (rigid_body_modes), the near-null space a multigrid backend needs. Used by
// direct_static and by the quasi-static fracture path (scenes/quasi_static_fracture.hpp).
#pragma once

#include <beamdem/core/bonds.hpp>
#include <beamdem/core/error.hpp>
#include <beamdem/core/particles.hpp>
#include <beamdem/core/space.hpp>
#include <beamdem/laws/bond_law.hpp>
#include <beamdem/solvers/linear_solver.hpp>

#include <Eigen/Sparse>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

namespace beamdem {

namespace detail {

/// Turns orientation coefficients by the rotation vector th (world frame), as drift() does.
template <Space Sp, class Q, class Th>
auto turned(const Q& q, const Th& th) {
  using S = typename Sp::scalar;
  Eigen::Matrix<S, Sp::orientation_dim, 1> r = q;
  if constexpr (Sp::dim == 2) {
    r(0) = wrap_angle(S(q(0) + th(0)));
  } else {
    const typename Sp::orientation o(q(3), q(0), q(1), q(2));
    r = advance(o, typename Sp::angular(th), S(1)).coeffs();
  }
  return r;
}

}  // namespace detail

/// Free degree of freedom of each (particle, component), -1 when prescribed; components
/// 0..D-1 translation, D.. rotation.
template <Space Sp>
std::vector<std::int64_t> free_dofs(const particles<Sp>& p, std::int64_t& count) {
  constexpr int D = Sp::dim, A = Sp::angular_dim, B = D + A;
  std::vector<std::int64_t> dof(static_cast<std::size_t>(p.size()) * B, -1);
  count = 0;
  for (index_t i = 0; i < p.size(); ++i) {
    const bool tr = p.inv_mass(i) != 0, rot = tr && p.inv_inertia(i) != 0;
    for (int c = 0; c < B; ++c)
      if (c < D ? tr : rot) dof[static_cast<std::size_t>(i) * B + c] = count++;
  }
  return dof;
}

/// Tangent stiffness K_ff (lower triangle, symmetrised) of the unbroken bonds at the
/// particles' current configuration, over the free dofs numbered by free_dofs(); the dofs
/// of the particles flagged in `tied` get a diagonal spring of tie times the mean diagonal
/// (of the translation or rotation dofs).
/// `done`, if set, is called with the share of the bonds assembled after every 16,384.
template <Space Sp, BondLaw Law>
sparse_matrix bond_tangent(const particles<Sp>& p, const bonds<Sp, Law>& b,
                                         const std::vector<std::int64_t>& dof, std::int64_t n_free,
                                         const std::vector<char>& tied = {}, double tie = 0,
                                         const std::function<void(double)>& done = {}) {
  using S = typename Sp::scalar;
  using vector = typename Sp::vector;
  constexpr int D = Sp::dim, A = Sp::angular_dim, B = D + A, E = 2 * B, O = Sp::orientation_dim;
  using coeffs = Eigen::Matrix<S, O, 1>;
  using angular = typename Sp::angular;
  const S step = std::cbrt(std::numeric_limits<S>::epsilon());
  std::vector<Eigen::Triplet<double, std::int64_t>> trip;
  trip.reserve(static_cast<std::size_t>(b.size()) * (E * (E + 1) / 2));
  Eigen::Matrix<double, E, E> K;
  Eigen::Matrix<double, E, 1> gp, gm;
  double diagonal[2] = {0, 0};  // rotation, translation dofs (their units differ)
  std::int64_t count[2] = {0, 0};
  constexpr index_t chunk = 16384;  // bonds between two calls of done
  for (index_t k0 = 0; k0 < b.size(); k0 += chunk) {
    const index_t k1 = std::min<index_t>(b.size(), k0 + chunk);
    for (index_t k = k0; k < k1; ++k) {
      const auto& st = b.state[static_cast<std::size_t>(k)];
      if (st.broken) continue;
      const index_t ends[2] = {b.ends[static_cast<std::size_t>(k)][0], b.ends[static_cast<std::size_t>(k)][1]};
      const vector x0[2] = {p.x.col(ends[0]), p.x.col(ends[1])};
      const coeffs q0[2] = {p.q.col(ends[0]), p.q.col(ends[1])};
      const S hx = step * (x0[1] - x0[0]).norm(), hr = step;
      auto loads = [&](const vector* x, const coeffs* q, Eigen::Matrix<double, E, 1>& g) {
        const bond_load<Sp> l = Law::evaluate(st, x[0], x[1], q[0], q[1]);
        g.template segment<D>(0) = (-l.f).template cast<double>();
        g.template segment<A>(D) = l.mi.template cast<double>();
        g.template segment<D>(B) = l.f.template cast<double>();
        g.template segment<A>(B + D) = l.mj.template cast<double>();
      };
      for (int c = 0; c < E; ++c) {
        const int e = c / B, m = c % B;
        vector x[2] = {x0[0], x0[1]};
        coeffs q[2] = {q0[0], q0[1]};
        S h;
        if (m < D) {
          h = hx;
          x[e](m) += h;
          loads(x, q, gp);
          x[e](m) -= 2 * h;
          loads(x, q, gm);
        } else {
          h = hr;
          angular th = angular::Zero();
          th(m - D) = h;
          q[e] = detail::turned<Sp>(q0[e], th);
          loads(x, q, gp);
          q[e] = detail::turned<Sp>(q0[e], angular(-th));
          loads(x, q, gm);
        }
        K.col(c) = -(gp - gm) / (2 * double(h));
      }
      const Eigen::Matrix<double, E, E> Ks = 0.5 * (K + K.transpose());
      for (int c = 0; c < E; ++c) {
        const std::int64_t dc = dof[static_cast<std::size_t>(ends[c / B]) * B + c % B];
        if (dc < 0) continue;
        for (int r = 0; r < E; ++r) {
          const std::int64_t dr = dof[static_cast<std::size_t>(ends[r / B]) * B + r % B];
          if (dr >= dc) trip.emplace_back(dr, dc, Ks(r, c));
          if (dr == dc) diagonal[r % B < D] += Ks(r, c), ++count[r % B < D];
        }
      }
    }
    if (done) done(double(k1) / double(b.size()));
  }
  if (!tied.empty()) {
    const double spring[2] = {tie * diagonal[0] / double(std::max<std::int64_t>(count[0], 1)),
                              tie * diagonal[1] / double(std::max<std::int64_t>(count[1], 1))};
    for (index_t i = 0; i < p.size(); ++i)
      if (tied[static_cast<std::size_t>(i)])
        for (int c = 0; c < B; ++c) {
          const std::int64_t d = dof[static_cast<std::size_t>(i) * B + c];
          if (d >= 0) trip.emplace_back(d, d, spring[c < D]);
        }
  }
  sparse_matrix M(n_free, n_free);
  M.setFromTriplets(trip.begin(), trip.end());
  return M;
}

/// Flags the free particles no chain of unbroken bonds links to a particle with a
/// prescribed translation, or to one flagged in `held` (tied to the ground by an effect,
/// as a sprung platen's members are): such a cluster makes the tangent singular. Walks the
/// bonds' CSR adjacency (built by bonds::build_adjacency, which scene::prepare ensures).
template <Space Sp, class Law>
std::vector<char> floating_particles(const particles<Sp>& p, const bonds<Sp, Law>& b,
                                     const std::vector<char>& held = {}) {
  const index_t n = p.size();
  if (!b.adjacency_valid(n)) detail::fail("floating_particles: the bonds' adjacency is not built for ", n, " particles");
  if (!held.empty() && held.size() != static_cast<std::size_t>(n))
    detail::fail("floating_particles: held has ", held.size(), " flags for ", n, " particles");
  std::vector<char> seen(static_cast<std::size_t>(n), 0);
  std::vector<index_t> stack;
  for (index_t i = 0; i < n; ++i)
    if (p.inv_mass(i) == 0 || (!held.empty() && held[static_cast<std::size_t>(i)])) {
      seen[static_cast<std::size_t>(i)] = 1;
      stack.push_back(i);
    }
  while (!stack.empty()) {
    const index_t i = stack.back();
    stack.pop_back();
    for (index_t e = b.offset[static_cast<std::size_t>(i)]; e < b.offset[static_cast<std::size_t>(i) + 1]; ++e) {
      const index_t entry = b.entry[static_cast<std::size_t>(e)], k = entry / 2;
      if (b.state[static_cast<std::size_t>(k)].broken) continue;
      const index_t j = b.ends[static_cast<std::size_t>(k)][1 - entry % 2];
      if (!seen[static_cast<std::size_t>(j)]) {
        seen[static_cast<std::size_t>(j)] = 1;
        stack.push_back(j);
      }
    }
  }
  for (auto& f : seen) f = !f;
  return seen;
}

/// Rigid-body modes of the free dofs (the near-null space of a tangent with nothing held):
/// D translations, then the A rotations about the free particles' centroid, u = w x (x - c)
/// with theta = w; n_free rows, D + A orthonormalised columns.
template <Space Sp>
Eigen::MatrixXd rigid_body_modes(const particles<Sp>& p, const std::vector<std::int64_t>& dof, std::int64_t n_free) {
  constexpr int D = Sp::dim, A = Sp::angular_dim, B = D + A;
  Eigen::MatrixXd Z = Eigen::MatrixXd::Zero(n_free, B);
  Eigen::Matrix<double, D, 1> c = Eigen::Matrix<double, D, 1>::Zero();
  double n = 0;
  for (index_t i = 0; i < p.size(); ++i)
    if (p.inv_mass(i) != 0) c += p.x.col(i).template cast<double>(), n += 1;
  if (n > 0) c /= n;
  for (index_t i = 0; i < p.size(); ++i) {
    const Eigen::Matrix<double, D, 1> r = p.x.col(i).template cast<double>() - c;
    const auto d = [&](int comp) { return dof[static_cast<std::size_t>(i) * B + comp]; };
    for (int k = 0; k < D; ++k)
      if (d(k) >= 0) Z(d(k), k) = 1;
    if constexpr (D == 2) {  // w = e_z: u = (-r_y, r_x), theta = 1
      if (d(0) >= 0) Z(d(0), 2) = -r(1);
      if (d(1) >= 0) Z(d(1), 2) = r(0);
      if (d(2) >= 0) Z(d(2), 2) = 1;
    } else {
      for (int k = 0; k < 3; ++k) {
        Eigen::Vector3d w = Eigen::Vector3d::Zero();
        w(k) = 1;
        const Eigen::Vector3d u = w.cross(r);
        for (int m = 0; m < 3; ++m)
          if (d(m) >= 0) Z(d(m), D + k) = u(m);
        if (d(D + k) >= 0) Z(d(D + k), D + k) = 1;
      }
    }
  }
  for (int k = 0; k < B; ++k) {  // Gram-Schmidt: AMG's coarse spaces want a well-conditioned basis
    for (int m = 0; m < k; ++m) Z.col(k) -= Z.col(m).dot(Z.col(k)) * Z.col(m);
    const double nk = Z.col(k).norm();
    if (nk > 0) Z.col(k) /= nk;
  }
  return Z;
}

}  // namespace beamdem
