// beamdem/laws/contact.hpp: the frictional contact law of one touching pair, without
// its neighbour search (effects/contacts.hpp owns the pair list, the histories and the
// bond hand-over). docs/contacts.md states the law in the same symbols.
//
// For a pair (i, j) with d = x_j - x_i, n = d / |d|, touch distance R_c (R_i + R_j, or the
// rest length of the pair's broken bond if shorter) and overlap delta = R_c - |d| > 0:
//   normal    f_n = max(0, k_n delta - c_n v_n),  v_n = (v_j - v_i) . n,
//             c_n = 2 zeta_n sqrt(m_red k_n),      m_red = 1 / (1/m_i + 1/m_j)
//             (a prescribed particle counts as infinitely heavy); no tension: the
//             dashpot never pulls the particles together.
//   tangent   xi  = tangential spring elongation (world frame, per contact history),
//             xi' = (xi - (xi . n) n) |xi| / |xi - (xi . n) n|   (kept in the tangent plane),
//                   3D: then turned about n by psi = (dtheta_i + dtheta_j) . n / 2
//             xi* = xi' + du_t,  du_t = tangential part of the relative displacement of
//                   the contact points since the last evaluation (lever arms on the
//                   mid-step normal, so a rigid turn of the pair shears it by O(a^3) only)
//             f_t = -k_t xi,  k_t = kt_ratio k_n,  |f_t| <= mu f_n (if k_t |xi*| > mu f_n
//                   the spring slides: xi = xi* mu f_n / (k_t |xi*|))
//   loads     force on j: F = f_n n + f_t (-F on i), applied at the overlap centre
//             c = x_i + (R_i - delta_g/2) n (delta_g = R_i + R_j - |d|), so the moments are
//             m_i = -(R_i - delta_g/2) n x f_t,  m_j = -(R_j - delta_g/2) n x f_t.
//   energy    U = k_n delta^2 / 2 + k_t |xi|^2 / 2 (= |f_t|^2 / (2 k_t)).
// No rolling or twisting resistance, no tangential dashpot.
#pragma once

#include <beamdem/core/bonds.hpp>
#include <beamdem/core/space.hpp>

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstdint>

namespace beamdem {

/// Parameters of the contact law (symbols of docs/contacts.md).
template <std::floating_point S>
struct contact_parameters {
  S k_n = S(0);          ///< normal stiffness (N/m), > 0
  S kt_ratio = S(0);     ///< k_t / k_n, >= 0 (0: frictionless)
  S mu = S(0);           ///< Coulomb friction coefficient, >= 0
  S zeta_n = S(0);       ///< normal damping ratio of a pair, in [0, 1)
  S skin = S(0);         ///< Verlet skin (m), >= 0; 0 picks 0.1 x the mean radius at the first build
  int max_contacts = 0;  ///< contacts per particle assumed by stable_dt, >= 0; 0 picks 6 (2D), 12 (3D)
};

/// Per-pair history: the tangential elongation xi and the last overlap and dashpot
/// force (for the trapezoid rule of the dissipated work).
template <Space Sp>
struct contact_history {
  using S = typename Sp::scalar;
  typename Sp::vector xi = Sp::vector::Zero();  ///< tangential spring elongation, world frame (m)
  S overlap = S(0);                             ///< delta at the last evaluation (m)
  S f_d = S(0);                                 ///< normal dashpot force at the last evaluation (N, > 0 repulsive)
  std::uint8_t touching = 0;
  std::uint8_t sliding = 0;
  std::uint8_t was_bonded = 0;  ///< an unbroken bond joined the pair at the last evaluation
};

/// One touching pair at one evaluation, as the law sees it.
template <Space Sp>
struct contact_pair {
  using S = typename Sp::scalar;
  using vector = typename Sp::vector;
  using angular = typename Sp::angular;
  vector d;                 ///< x_j - x_i (m), nonzero
  S R_i, R_j;               ///< radii (m)
  S touch;                  ///< touch distance R_c <= R_i + R_j (m), > |d|
  S inv_m_i, inv_m_j;       ///< inverse masses (0: prescribed)
  S m_i, m_j;               ///< masses (kg): m_red of two prescribed particles
  vector v_i, v_j;          ///< velocities (m/s)
  vector dx_i, dx_j;        ///< displacements since the last evaluation (m)
  angular dth_i, dth_j;     ///< rotation vectors since the last evaluation (rad)
};

/// The contact law (file comment) for one touching pair: writes the loads (force on j,
/// moments on i and j) to `out`, advances the history `h` and returns the work
/// dissipated since the last evaluation (slip, then dashpot; trapezoid rule, J).
/// k_t = kt_ratio k_n is passed precomputed.
template <Space Sp>
typename Sp::scalar contact_law(const contact_parameters<typename Sp::scalar>& prm, typename Sp::scalar k_t,
                                const contact_pair<Sp>& c, contact_history<Sp>& h, bond_load<Sp>& out) {
  using S = typename Sp::scalar;
  using vector = typename Sp::vector;
  using angular = typename Sp::angular;
  const S k_n = prm.k_n, mu = prm.mu, zeta = prm.zeta_n;
  const vector& d = c.d;
  S diss = S(0);
  const S L = std::sqrt(d.squaredNorm());
  const vector n = d / L;
  const S delta = c.touch - L;
  const S dg = c.R_i + c.R_j - L;  // geometric overlap: the contact point is its centre
  const S ri = c.R_i - dg / S(2), rj = c.R_j - dg / S(2);

  // normal: spring + dashpot, no tension
  const S f_e = k_n * delta;
  S f_d = S(0);
  if (zeta > S(0)) {
    const S im = c.inv_m_i + c.inv_m_j;
    const S m_red = im > S(0) ? S(1) / im : c.m_i * c.m_j / (c.m_i + c.m_j);
    const S v_n = (c.v_j - c.v_i).dot(n);
    f_d = std::max(-S(2) * zeta * std::sqrt(m_red * k_n) * v_n, -f_e);
    // dashpot work: mean force of the two evaluations (0 before the first touch) times
    // the approach of the centres over the step, as the integrator's work sum counts it
    diss += (h.f_d + f_d) / S(2) * (c.dx_i - c.dx_j).dot(n);
  }
  const S f_n = f_e + f_d;

  // tangential: incremental spring with Coulomb cap
  vector f_t = vector::Zero();
  std::uint8_t sliding = 0;
  if (k_t > S(0)) {
    vector xi = vector::Zero();
    if (h.touching) {
      const vector xo = h.xi;
      xi = xo - xo.dot(n) * n;  // project onto the current tangent plane, keep the length
      const S a2 = xi.squaredNorm(), o2 = xo.squaredNorm();
      if (a2 > S(0)) xi *= std::sqrt(o2 / a2);
      if constexpr (Sp::dim == 3) {  // and turn it with the pair's mean spin about n
        const S psi = (c.dth_i + c.dth_j).dot(n) / S(2);
        if (psi != S(0)) xi = std::cos(psi) * xi + std::sin(psi) * n.cross(xi);
      }
      // centre -> contact point, on the mid-step normal: a rigid turn of the pair by
      // an angle a per evaluation then moves the contact points apart by O(a^3), not O(a^2)
      const vector dm = d + d - (c.dx_j - c.dx_i);  // d_old + d_new
      const S dm2 = dm.squaredNorm();
      const vector nm = dm2 > S(0) ? vector(dm / std::sqrt(dm2)) : n;
      const vector ci = ri * nm, cj = -rj * nm;
      const vector du = (c.dx_j + cross(angular(c.dth_j), cj)) - (c.dx_i + cross(angular(c.dth_i), ci));
      const vector xi_prev = xi;
      xi += du - du.dot(n) * n;
      const S cap = mu * f_n;
      const S t2 = k_t * k_t * xi.squaredNorm();
      if (t2 > cap * cap) {
        const vector trial = xi;
        xi *= cap / std::sqrt(t2);
        sliding = 1;
        // slip work: mean spring force over the step times the slip xi* - xi
        diss += k_t * (xi_prev + xi).dot(trial - xi) / S(2);
      }
    }
    h.xi = xi;
    f_t = -k_t * xi;
  }

  out.f = f_n * n + f_t;
  out.mi = -ri * cross(n, f_t);
  out.mj = -rj * cross(n, f_t);
  h.overlap = delta;
  h.f_d = f_d;
  h.touching = 1;
  h.sliding = sliding;
  h.was_bonded = 0;
  return diss;
}

}  // namespace beamdem
