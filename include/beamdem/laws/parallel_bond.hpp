// beamdem/laws/parallel_bond.hpp: the parallel bond of the bonded-particle model (BPM) of
// Potyondy and Cundall (2004), in total (objective) form. docs/laws.md, "Parallel bond",
// states the equations below in the same symbols and says when to choose it over the beam.
//
// Parameters (symbols of docs/laws.md):
//   E_c         modulus of the bond (Pa): k_n = E_c / L0, the normal stiffness per area (Pa/m)
//   kn_over_ks  stiffness ratio k_n / k_s, so k_s = k_n / kn_over_ks (Pa/m)
//   lambda      bond radius multiplier, R_b = lambda min(R_i, R_j)
//   A = pi R_b^2, I = pi R_b^4 / 4, J = 2 I: the bond's circular cross-section
//   l_i = R_i + g0 / 2, l_j = L0 - l_i: lever arms from the centres to the contact point,
//       g0 = L0 - R_i - R_j the gap at creation (Potyondy and Cundall's contact point)
// Springs: K_n = k_n A (normal), K_s = k_s A (shear), K_b = k_n I (bending), K_t = k_s J
// (twisting, 3D).
//
// Kinematics: the end frames of laws/bond_frames.hpp, as for the beam: the stretch
// delta = L - L0, the end rotations theta_i, theta_j relative to the chord n and the twist
// phi. From them, the bond's measures
//   u_s     = l_i theta_i + l_j theta_j   (shear displacement of the contact point, turned
//                                          by a quarter turn about n: |u_s| is its length)
//   theta_b = theta_j - theta_i           (relative rotation, bending)
// are what the springs resist. They are functions of the current positions and
// orientations (total form), so a rigid motion of any size leaves them unchanged.
// Loads (moments on i and j, force f on j, -f on i):
//   m_i = -K_s l_i u_s + K_b theta_b + K_t phi n
//   m_j = -K_s l_j u_s - K_b theta_b - K_t phi n
//   f   = -K_n delta n + n x (m_i + m_j) / L
// so that m_i + m_j + (x_j - x_i) x f = 0 exactly. Strain energy
//   U = K_n delta^2 / 2 + K_s |u_s|^2 / 2 + K_b |theta_b|^2 / 2 + K_t phi^2 / 2.
// Stresses on the cross-section (Potyondy and Cundall, eq. 8, tension > 0):
//   sigma = K_n delta / A + K_b |theta_b| R_b / I,   tau = K_s |u_s| / A + K_t |phi| R_b / J.
#pragma once

#include <beamdem/core/bonds.hpp>
#include <beamdem/core/error.hpp>
#include <beamdem/core/particles.hpp>
#include <beamdem/core/space.hpp>
#include <beamdem/laws/bond_frames.hpp>
#include <beamdem/laws/bond_law.hpp>
#include <beamdem/laws/failure.hpp>
#include <beamdem/laws/failure_criterion.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <utility>

namespace beamdem {

/// Per-bond reference state of the parallel bond.
template <Space Sp>
struct parallel_bond_state;

template <std::floating_point S>
struct parallel_bond_state<space<2, S>> {
  S L0;                ///< rest length (m)
  S k_n, k_s;          ///< normal and shear stiffness per area (Pa/m)
  S R_b, A, I;         ///< bond radius (m), cross-section area (m^2) and second moment (m^4)
  S l_i, l_j;          ///< lever arms of the contact point from the centres (m)
  S alpha_i, alpha_j;  ///< bond direction in the body frames of i and j (rad)
  std::uint8_t broken = 0;
};

template <std::floating_point S>
struct parallel_bond_state<space<3, S>> {
  S L0, k_n, k_s, R_b, A, I, l_i, l_j;
  Eigen::Quaternion<S> r_i, r_j;  ///< reference frames in the body frames of i and j
  std::uint8_t broken = 0;
};

/// The parallel bond of Potyondy and Cundall (2004), a BondLaw (laws/bond_law.hpp).
template <Space Sp, class Failure = no_failure>
  requires FailureCriterion<Failure, typename Sp::scalar>
class parallel_bond {
public:
  using space_type = Sp;
  using failure_type = Failure;
  static constexpr bool can_break = Failure::enabled;
  using S = typename Sp::scalar;
  using vector = typename Sp::vector;
  using angular = typename Sp::angular;
  using state = parallel_bond_state<Sp>;
  static constexpr int D = Sp::dim;

  /// E_c (Pa) > 0, lambda > 0, kn_over_ks > 0 (docs/laws.md).
  parallel_bond(S E_c, S lambda, S kn_over_ks, Failure f = {})
      : failure(std::move(f)), E_c_(E_c), lambda_(lambda), ratio_(kn_over_ks) {
    require_positive("parallel_bond: bond modulus E_c (Pa)", E_c);
    require_positive("parallel_bond: bond radius multiplier lambda", lambda);
    require_positive("parallel_bond: stiffness ratio kn_over_ks = k_n / k_s", kn_over_ks);
  }

  Failure failure;  ///< failure criterion (laws/failure.hpp)

  S E_c() const { return E_c_; }
  S lambda() const { return lambda_; }
  S kn_over_ks() const { return ratio_; }

  /// Reference state of the bond (i, j) in the particles' current configuration.
  state make_state(const particles<Sp>& p, index_t i, index_t j) const {
    const vector dx = p.chord(i, j);
    const S L0 = dx.norm();
    if (!(L0 > S(0)) || !std::isfinite(L0))
      detail::fail("parallel_bond: rest length L0 = ", L0, " of bond (", i, ", ", j, ") must be finite and > 0");
    const S Ri = p.radius(i), Rj = p.radius(j);
    const S l_i = Ri + (L0 - Ri - Rj) / S(2);
    if (!(l_i > S(0) && l_i < L0))
      detail::fail("parallel_bond: contact point of bond (", i, ", ", j, ") at l_i = ", l_i, " m from i must lie inside ",
                   "(0, L0 = ", L0, "): one particle lies (almost) inside the other");
    constexpr S pi = std::numbers::pi_v<S>;
    state s{};
    s.L0 = L0;
    s.k_n = E_c_ / L0;
    s.k_s = s.k_n / ratio_;
    s.R_b = lambda_ * std::min(Ri, Rj);
    s.A = pi * s.R_b * s.R_b;
    s.I = pi * s.R_b * s.R_b * s.R_b * s.R_b / S(4);
    s.l_i = l_i;
    s.l_j = L0 - l_i;
    detail::make_end_frames(s, p, i, j, dx);
    return s;
  }

  /// Springs of one bond: K_n = k_n A, K_s = k_s A, K_b = k_n I, K_t = k_s J (N/m, N m).
  static S normal_spring(const state& s) { return s.k_n * s.A; }
  static S shear_spring(const state& s) { return s.k_s * s.A; }
  static S bending_spring(const state& s) { return s.k_n * s.I; }
  static S twisting_spring(const state& s) { return s.k_s * S(2) * s.I; }

  /// Generalised deformations of one bond: chord n, length L, stretch delta = L - L0, end
  /// rotations theta_i, theta_j relative to the chord, twist phi (0 in 2D).
  struct deformation {
    vector n;
    S L, delta;
    angular theta_i, theta_j;
    S phi;
    /// u_s = l_i theta_i + l_j theta_j: the contact point's shear displacement, turned a
    /// quarter turn about n.
    angular shear(const state& s) const { return s.l_i * theta_i + s.l_j * theta_j; }
    /// theta_b = theta_j - theta_i: the relative (bending) rotation.
    angular bend() const { return theta_j - theta_i; }
  };

  static deformation deform_chord(const state& s, const vector& dx, const auto& qi, const auto& qj) {
    deformation d;
    detail::end_frame_angles<Sp>(s, dx, qi, qj, d);
    d.delta = d.L - s.L0;
    return d;
  }
  static deformation deform(const state& s, const vector& xi, const vector& xj, const auto& qi, const auto& qj) {
    return deform_chord(s, vector(xj - xi), qi, qj);
  }

  /// The deformation, to first order, of small end displacements du = u_j - u_i and end
  /// rotations ti, tj of a bond at chord n, length L (linear_bond_tangent).
  static deformation linear_deformation(const state&, const vector& n, S L, const vector& du, const angular& ti,
                                        const angular& tj) {
    deformation d;
    d.delta = detail::linear_end_frame_angles<Sp>(n, L, du, ti, tj, d);
    return d;
  }

  /// Loads of a deformation (see the header's comment), in the world frame.
  static bond_load<Sp> loads(const state& s, const deformation& d) {
    const angular us = d.shear(s), tb = d.bend();
    const S Ks = shear_spring(s), Kb = bending_spring(s);
    bond_load<Sp> out;
    out.mi = -Ks * s.l_i * us + Kb * tb;
    out.mj = -Ks * s.l_j * us - Kb * tb;
    if constexpr (D == 3) {
      const S Ktphi = twisting_spring(s) * d.phi;
      out.mi += Ktphi * d.n;
      out.mj -= Ktphi * d.n;
    }
    const angular msum = out.mi + out.mj;
    const S Kn = normal_spring(s);
    if constexpr (D == 2)
      out.f = -Kn * d.delta * d.n - (msum(0) / d.L) * perp(d.n);
    else
      out.f = -Kn * d.delta * d.n + d.n.cross(msum) / d.L;
    return out;
  }

  static bond_load<Sp> evaluate(const state& s, const vector& xi, const vector& xj, const auto& qi, const auto& qj) {
    return loads(s, deform(s, xi, xj, qi, qj));
  }

  /// Stiffness-proportional damping loads beta K v: the springs applied to the rates of
  /// the deformations under the end velocities r, at chord n, length L.
  static bond_load<Sp> damping(const state& s, const vector& n, S L, const end_rates<Sp>& r, S beta) {
    const vector dv = r.vj - r.vi;
    const angular c = cross(n, dv) / L;  // rate of rotation of the chord
    deformation d;
    d.n = n;
    d.L = L;
    d.delta = beta * n.dot(dv);
    if constexpr (D == 2) {
      d.theta_i = beta * (r.wi - c);
      d.theta_j = beta * (r.wj - c);
      d.phi = S(0);
    } else {
      const vector ai = r.wi - c, aj = r.wj - c;
      d.theta_i = beta * (ai - n * n.dot(ai));
      d.theta_j = beta * (aj - n * n.dot(aj));
      d.phi = beta * n.dot(r.wj - r.wi);
    }
    return loads(s, d);
  }

  /// Strain energy of a deformation (J), computed in R.
  template <class R = S>
  static R strain_energy(const state& s, const deformation& d) {
    R U = R(0.5) * R(normal_spring(s)) * R(d.delta) * R(d.delta) +
          R(0.5) * R(shear_spring(s)) * R(d.shear(s).squaredNorm()) +
          R(0.5) * R(bending_spring(s)) * R(d.bend().squaredNorm());
    if constexpr (D == 3) U += R(0.5) * R(twisting_spring(s)) * R(d.phi) * R(d.phi);
    return U;
  }
  static S energy_chord(const state& s, const vector& dx, const auto& qi, const auto& qj) {
    return strain_energy(s, deform_chord(s, dx, qi, qj));
  }
  static S energy(const state& s, const vector& xi, const vector& xj, const auto& qi, const auto& qj) {
    return energy_chord(s, vector(xj - xi), qi, qj);
  }

  /// Magnitudes of the linearised stiffness (the step bound): K_n; K_s; K_s max(l);
  /// K_s max(l)^2 + K_b; |K_s l_i l_j - K_b|; K_t.
  static bond_stiffness<S> stiffness(const state& s) {
    const S Ks = shear_spring(s), Kb = bending_spring(s), l = std::max(s.l_i, s.l_j);
    return {normal_spring(s), Ks, Ks * l, Ks * l * l + Kb, std::abs(Ks * s.l_i * s.l_j - Kb),
            D == 3 ? twisting_spring(s) : S(0)};
  }

  /// Largest tensile and shear stresses on the bond's cross-section (Pa), eq. 8 of
  /// Potyondy and Cundall: sigma = N/A + |M_b| R_b/I, tau = |F_s|/A + |M_t| R_b/J.
  static beam_stresses<S> stresses(const state& s, const deformation& d, const bond_load<Sp>&) {
    const S N = normal_spring(s) * d.delta;
    const S Mb = bending_spring(s) * d.bend().norm();
    const S Fs = shear_spring(s) * d.shear(s).norm();
    const S Mt = D == 3 ? twisting_spring(s) * std::abs(d.phi) : S(0);
    return {N / s.A + Mb * s.R_b / s.I, Fs / s.A + Mt * s.R_b / (S(2) * s.I)};
  }

private:
  S E_c_, lambda_, ratio_;
};

}  // namespace beamdem
