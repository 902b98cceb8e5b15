// beamdem/laws/cohesive_beam.hpp: the Euler-Bernoulli cohesive beam between two particle
// centres, with exact (co-rotational) large-rotation kinematics. docs/model.md, "Beam
// bond", states the equations below in the same symbols.
//
// Parameters (symbols of docs/model.md):
//   E_mu   local Young's modulus of the beam material (Pa)
//   r_mu   dimensionless beam radius, a = r_mu (R_i + R_j) / 2
//   nu_mu  beam Poisson ratio, only for the torsion modulus G_mu = E_mu / (2 (1 + nu_mu))
//   S = pi a^2, I = pi a^4 / 4, J = 2 I, L0 = rest length (centre distance at creation)
// Stiffnesses stored per bond: k_n = E S / L0, k_b = E I / L0, k_t = G J / L0.
//
// Kinematics (3D). Each end carries a material frame F_i = q_i r_i whose first axis
// d_i = F_i e_x was the bond direction n0 at creation (r_i = q_i0^-1 Q0 is stored in the
// body frame). With n = (x_j - x_i)/L the current chord:
//   theta_i = angle(n -> d_i) * axis   (rotation vector carrying n onto d_i, |theta| < pi)
//   phi     = twist between the frames' second axes after both are transported onto the
//             plane normal to n by the minimal rotation d -> n
//   delta   = L - L0
// Loads on the particles (moments and the force on j; the force on i is -f):
//   m_i = -k_b (4 theta_i + 2 theta_j) + k_t phi n
//   m_j = -k_b (2 theta_i + 4 theta_j) - k_t phi n
//   f   = -k_n delta n + n x (m_i + m_j) / L
// so that m_i + m_j + (x_j - x_i) x f = 0 exactly (no net moment), and under small
// perturbations the 12 x 12 Euler-Bernoulli stiffness (E S/L, G J/L, 4EI/L, 2EI/L,
// 6EI/L^2, 12EI/L^3) is recovered. Strain energy
//   U = k_n delta^2 / 2 + k_t phi^2 / 2 + k_b (2 |theta_i|^2 + 2 |theta_j|^2 + 2 theta_i . theta_j).
// 2D is the same law restricted to the plane: theta_i = wrap(alpha_i + phi_i - beta)
// with alpha_i the stored body-frame bond angle, phi_i the particle angle and beta the
// chord angle; no torsion.
#pragma once

#include <beamdem/core/bonds.hpp>
#include <beamdem/core/error.hpp>
#include <beamdem/core/particles.hpp>
#include <beamdem/core/space.hpp>
#include <beamdem/laws/bond_frames.hpp>
#include <beamdem/laws/bond_law.hpp>
#include <beamdem/laws/failure.hpp>
#include <beamdem/laws/failure_criterion.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <utility>

namespace beamdem {

namespace detail {

/// W lanes of S in one SIMD register (GCC/Clang vector extension): arithmetic,
/// comparisons and ?: act lane by lane.
template <class S, int W>
struct lanes {
  typedef S type __attribute__((vector_size(W * sizeof(S))));
};

/// Bytes of one SIMD batch of bond loads (issue #33): 16, 32 or 64, i.e. one SSE2/NEON,
/// AVX or AVX-512 register. A macro with one value for the whole program, not derived from
/// the unit's ISA (__AVX512F__, __AVX__): units built with different -march would see
/// different definitions of batch_width and of the bond loops built on it (an ODR
/// violation; the linker keeps one copy of each). The CMake target beamdem::beamdem
/// defines it for every unit from the cache variable BEAMDEM_SIMD_BYTES (by default the
/// widest register under the project's Release flags, found at configure time); without
/// CMake the default is 16, which every x86-64 and AArch64 target has. A width above a
/// unit's ISA is still correct there (the compiler splits each vector into registers it
/// has), which is why no lane helper takes or returns a vector by value and all of them
/// are always inlined: an out-of-line vector argument wider than the ISA changes the
/// calling convention (GCC's -Wpsabi), and two units would disagree on it.
#ifndef BEAMDEM_SIMD_BYTES
#define BEAMDEM_SIMD_BYTES 16
#endif
static_assert(BEAMDEM_SIMD_BYTES == 16 || BEAMDEM_SIMD_BYTES == 32 || BEAMDEM_SIMD_BYTES == 64,
              "beamdem: BEAMDEM_SIMD_BYTES must be 16, 32 or 64 (set the CMake cache variable of that name)");
inline constexpr int simd_bytes = BEAMDEM_SIMD_BYTES;

/// Bonds per SIMD batch: simd_bytes of S (8 doubles at 64 bytes, 2 at 16).
template <class S>
inline constexpr int batch_width = int(simd_bytes / sizeof(S));

}  // namespace detail

/// Per-bond reference state of the cohesive beam (rest length, stiffnesses, reference
/// directions in each particle's body frame, broken flag).
template <Space Sp>
struct cohesive_beam_state;

template <std::floating_point S>
struct cohesive_beam_state<space<2, S>> {
  S L0, k_n, k_b;
  S alpha_i, alpha_j;  ///< bond direction in the body frames of i and j (rad)
  S a;                 ///< beam radius (m), for failure criteria and stress output
  std::uint8_t broken = 0;
};

template <std::floating_point S>
struct cohesive_beam_state<space<3, S>> {
  S L0, k_n, k_b, k_t;
  Eigen::Quaternion<S> r_i, r_j;  ///< reference frames in the body frames of i and j
  S a;
  std::uint8_t broken = 0;
  template <class Archive>
  void fields(Archive& ar) {  // io/checkpoint.hpp
    ar(L0, k_n, k_b, k_t, r_i, r_j, a, broken);
  }
};

/// The Euler-Bernoulli cohesive beam, a BondLaw (laws/bond_law.hpp).
template <Space Sp, class Failure = no_failure>
  requires FailureCriterion<Failure, typename Sp::scalar>
class cohesive_beam {
public:
  using space_type = Sp;
  using failure_type = Failure;
  static constexpr bool can_break = Failure::enabled;
  using S = typename Sp::scalar;
  using vector = typename Sp::vector;
  using angular = typename Sp::angular;
  using orientation = typename Sp::orientation;
  using state = cohesive_beam_state<Sp>;
  static constexpr int D = Sp::dim;

  /// E_mu (Pa) > 0, r_mu > 0, nu_mu in (-1, 0.5]; default nu_mu = 0.3 (docs/model.md).
  explicit cohesive_beam(S E_mu, S r_mu, S nu_mu = S(0.3), Failure f = {})
      : failure(std::move(f)), E_mu_(E_mu), r_mu_(r_mu), nu_mu_(nu_mu) {
    require_positive("cohesive_beam: E_mu (Pa)", E_mu);
    require_positive("cohesive_beam: r_mu", r_mu);
    if (!(nu_mu > S(-1) && nu_mu <= S(0.5)))
      detail::fail("cohesive_beam: nu_mu = ", nu_mu, " must lie in (-1, 0.5]");
  }

  Failure failure;  ///< failure criterion (laws/failure.hpp)

  S E_mu() const { return E_mu_; }
  S r_mu() const { return r_mu_; }
  S nu_mu() const { return nu_mu_; }
  S G_mu() const { return E_mu_ / (S(2) * (S(1) + nu_mu_)); }

  /// Reference state of the bond (i, j) in the particles' current configuration.
  state make_state(const particles<Sp>& p, index_t i, index_t j) const {
    const vector dx = p.chord(i, j);
    const S L0 = dx.norm();
    if (!(L0 > S(0)) || !std::isfinite(L0))
      detail::fail("cohesive_beam: rest length L0 = ", L0, " of bond (", i, ", ", j, ") must be finite and > 0");
    const S a = r_mu_ * (p.radius(i) + p.radius(j)) / S(2);
    constexpr S pi = std::numbers::pi_v<S>;
    const S area = pi * a * a, I = pi * a * a * a * a / S(4);
    state s{};
    s.L0 = L0;
    s.k_n = E_mu_ * area / L0;
    s.k_b = E_mu_ * I / L0;
    s.a = a;
    if constexpr (D == 3) s.k_t = G_mu() * S(2) * I / L0;
    detail::make_end_frames(s, p, i, j, dx);
    return s;
  }

  /// E S / L, 12 E I / L^3, 6 E I / L^2, 4 E I / L, 2 E I / L, G J / L (0 in 2D).
  static bond_stiffness<S> stiffness(const state& s) {
    const S L = s.L0;
    bond_stiffness<S> k{s.k_n, S(12) * s.k_b / (L * L), S(6) * s.k_b / L, S(4) * s.k_b, S(2) * s.k_b, S(0)};
    if constexpr (D == 3) k.twist = s.k_t;
    return k;
  }

  /// Energy (J) of the beam of rest direction n under the affine strain t (x) t (unit
  /// strain, unit t) with both end rotations held at zero: the ends separate by
  /// L0 (t.n) t, so delta = L0 c^2 and the chord turns by c sqrt(1 - c^2) (c = t.n),
  /// U = k_n L0^2 c^4 / 2 + 6 k_b c^2 (1 - c^2). Used by the surface correction
  /// (packing/surface_correction.hpp).
  static S uniaxial_energy(const state& s, const vector& n, const vector& t) {
    const S c = n.dot(t), c2 = c * c;
    return s.k_n * s.L0 * s.L0 * c2 * c2 / S(2) + S(6) * s.k_b * c2 * (S(1) - c2);
  }

  /// Multiplies the beam's elastic stiffnesses (k_n, k_b and, in 3D, k_t) by f > 0; the
  /// geometry (L0, a) and hence the failure stresses' relation to the loads stay.
  static void scale_stiffness(state& s, S f) {
    if (!(f > S(0)) || !std::isfinite(f)) detail::fail("cohesive_beam: stiffness factor f = ", f, " must be finite and > 0");
    s.k_n *= f;
    s.k_b *= f;
    if constexpr (D == 3) s.k_t *= f;
  }

  /// Generalised deformations of one bond: delta = L - L0, end rotations theta_i,
  /// theta_j relative to the chord, twist phi (0 in 2D), chord n and length L.
  struct deformation {
    vector n;
    S L, delta;
    angular theta_i, theta_j;
    S phi;
  };

  [[gnu::always_inline]] static deformation deform(const state& s, const vector& xi, const vector& xj, const auto& qi, const auto& qj) {
    return deform_chord(s, vector(xj - xi), qi, qj);
  }

  /// deform() from the chord dx = x_j - x_i (particles::chord, with the low parts of
  /// float positions).
  [[gnu::always_inline]] static deformation deform_chord(const state& s, const vector& dx, const auto& qi, const auto& qj) {
    deformation d;
    detail::end_frame_angles<Sp>(s, dx, qi, qj, d);
    d.delta = d.L - s.L0;
    return d;
  }

  /// The deformation, to first order, of small end displacements du = u_j - u_i and end
  /// rotations ti, tj of a bond at chord n, length L (linear_bond_tangent).
  static deformation linear_deformation(const state&, const vector& n, S L, const vector& du, const angular& ti,
                                        const angular& tj) {
    deformation d;
    d.delta = detail::linear_end_frame_angles<Sp>(n, L, du, ti, tj, d);
    return d;
  }

  /// Loads from generalised deformations (or, for damping, their rates), in the world
  /// frame. Exact moment balance by construction.
  [[gnu::always_inline]] static bond_load<Sp> loads(const state& s, const vector& n, S L, S delta, const angular& theta_i,
                             const angular& theta_j, S phi) {
    bond_load<Sp> out;
    out.mi = -s.k_b * (S(4) * theta_i + S(2) * theta_j);
    out.mj = -s.k_b * (S(2) * theta_i + S(4) * theta_j);
    if constexpr (D == 3) {
      out.mi += s.k_t * phi * n;
      out.mj -= s.k_t * phi * n;
    }
    const angular msum = out.mi + out.mj;
    const S inv_L = S(1) / L;
    if constexpr (D == 2)
      out.f = -s.k_n * delta * n - (msum(0) * inv_L) * perp(n);
    else
      out.f = -s.k_n * delta * n + n.cross(msum) * inv_L;
    return out;
  }

  /// loads() of a deformation.
  [[gnu::always_inline]] static bond_load<Sp> loads(const state& s, const deformation& d) {
    return loads(s, d.n, d.L, d.delta, d.theta_i, d.theta_j, d.phi);
  }

  /// Elastic loads of one bond at the current configuration.
  static bond_load<Sp> evaluate(const state& s, const vector& xi, const vector& xj, const auto& qi, const auto& qj) {
    const deformation d = deform(s, xi, xj, qi, qj);
    return loads(s, d.n, d.L, d.delta, d.theta_i, d.theta_j, d.phi);
  }

  /// Elastic loads of W consecutive bonds at once, the lanes of one SIMD register each
  /// holding one bond (3D). The arithmetic is that of deform() and loads() on the common
  /// path: every angle (bending at both ends, twist) inside the series range of
  /// angle_over_sine_sq. Returns the mask of the lanes it left to the scalar path (bit l
  /// for bond l): broken bonds, an angle outside that range, or a non-finite chord. For
  /// the other lanes it writes out[l], and the chord n and length L to nL[l] = (n, L)
  /// (for stiffness-proportional damping).
  template <int W>
    requires(D == 3)
  [[gnu::always_inline]] static unsigned batch_loads(const state* st, const std::array<index_t, 2>* ends, const S* x,
                                                     const S* q, bond_load<Sp>* out, S (*nL)[4], const S* x_lo = nullptr) {
    using V = typename detail::lanes<S, W>::type;
    V xi[3], xj[3], dlo[3], qi[4], qj[4], ri[4], rj[4], L0, kn, kb, kt;
    unsigned skip = 0;
    for (int l = 0; l < W; ++l) {
      const std::size_t i = static_cast<std::size_t>(ends[l][0]), j = static_cast<std::size_t>(ends[l][1]);
      for (int c = 0; c < 3; ++c) xi[c][l] = x[3 * i + c], xj[c][l] = x[3 * j + c];
      for (int c = 0; c < 3; ++c) dlo[c][l] = x_lo ? x_lo[3 * j + c] - x_lo[3 * i + c] : S(0);
      for (int c = 0; c < 4; ++c) {
        qi[c][l] = q[4 * i + c], qj[c][l] = q[4 * j + c];                // x, y, z, w
        ri[c][l] = st[l].r_i.coeffs()(c), rj[c][l] = st[l].r_j.coeffs()(c);
      }
      L0[l] = st[l].L0, kn[l] = st[l].k_n, kb[l] = st[l].k_b, kt[l] = st[l].k_t;
      if (st[l].broken) skip |= 1u << l;
    }
    // lane helpers: vectors through pointers and references only, always inlined (see
    // detail::simd_bytes)
    const auto cross = [](const V* a, const V* b, V* c) __attribute__((always_inline)) {
      c[0] = a[1] * b[2] - a[2] * b[1], c[1] = a[2] * b[0] - a[0] * b[2], c[2] = a[0] * b[1] - a[1] * b[0];
    };
    const auto dot = [](const V* a, const V* b, V& r) __attribute__((always_inline)) {
      r = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    };
    // chord
    V dx[3] = {(xj[0] - xi[0]) + dlo[0], (xj[1] - xi[1]) + dlo[1], (xj[2] - xi[2]) + dlo[2]};
    V L, L2;
    dot(dx, dx, L2);
    for (int l = 0; l < W; ++l) L[l] = std::sqrt(L2[l]);
    const V inv_L = S(1) / L, delta = L - L0;
    const V n[3] = {dx[0] * inv_L, dx[1] * inv_L, dx[2] * inv_L};
    // end frames F = q r (Hamilton product, coefficients x, y, z, w) and their axes d, e
    const auto axes = [](const V* a, const V* r, V* d, V* e) __attribute__((always_inline)) {
      const V w = a[3] * r[3] - a[0] * r[0] - a[1] * r[1] - a[2] * r[2];
      const V fx = a[3] * r[0] + a[0] * r[3] + a[1] * r[2] - a[2] * r[1];
      const V fy = a[3] * r[1] + a[1] * r[3] + a[2] * r[0] - a[0] * r[2];
      const V fz = a[3] * r[2] + a[2] * r[3] + a[0] * r[1] - a[1] * r[0];
      const V tx = S(2) * fx, ty = S(2) * fy, tz = S(2) * fz;
      d[0] = S(1) - ty * fy - tz * fz, d[1] = tx * fy + tz * w, d[2] = tx * fz - ty * w;
      e[0] = tx * fy - tz * w, e[1] = S(1) - tx * fx - tz * fz, e[2] = ty * fz + tx * w;
    };
    V di[3], ei[3], dj[3], ej[3];
    axes(qi, ri, di, ei);
    axes(qj, rj, dj, ej);
    // bending: theta = angle_over_sine(k) k with k = n x d; series only (flagged otherwise)
    V ki[3], kj[3];
    cross(n, di, ki);
    cross(n, dj, kj);
    V ci, cj, si2, sj2;
    dot(n, di, ci), dot(n, dj, cj), dot(ki, ki, si2), dot(kj, kj, sj2);
    const auto series = [](const V& s2, V& g) __attribute__((always_inline)) {
      g = S(1) + s2 * (S(1) / S(6) + s2 * (S(3) / S(40) + s2 * (S(5) / S(112) + s2 * (S(35) / S(1152)))));
    };
    V gi, gj;
    series(si2, gi), series(sj2, gj);
    // twist: e transported onto the plane normal to n, t = c e - k x e + k (k . e) / (1 + c)
    const auto transport = [&](const V* k, const V& c, const V* e, V* t) __attribute__((always_inline)) {
      V ke[3], h;
      cross(k, e, ke);
      dot(k, e, h);
      h /= S(1) + c;
      for (int a = 0; a < 3; ++a) t[a] = c * e[a] - ke[a] + k[a] * h;
    };
    V ti[3], tj[3], tt[3];
    transport(ki, ci, ei, ti);
    transport(kj, cj, ej, tj);
    cross(ti, tj, tt);
    V sphi, cphi, phi;
    dot(n, tt, sphi), dot(ti, tj, cphi);
    const V sphi2 = sphi * sphi;
    series(sphi2, phi);
    phi *= sphi;
    // all-ones lanes: every series valid (cosine positive, sine squared below 2.5e-3)
    const S lim = S(2.5e-3);
    const auto ok = (ci > S(0)) & (si2 < lim) & (cj > S(0)) & (sj2 < lim) & (cphi > S(0)) & (sphi2 < lim) & (L == L);
    // loads: m_i = -k_b (4 theta_i + 2 theta_j) + k_t phi n, m_j = ..., f = -k_n delta n + n x (m_i + m_j) / L
    V mi[3], mj[3], ms[3], f[3];
    const V ktphi = kt * phi, kndelta = kn * delta;
    for (int a = 0; a < 3; ++a) {
      const V thi = gi * ki[a], thj = gj * kj[a];
      mi[a] = -kb * (S(4) * thi + S(2) * thj) + ktphi * n[a];
      mj[a] = -kb * (S(2) * thi + S(4) * thj) - ktphi * n[a];
      ms[a] = mi[a] + mj[a];
    }
    cross(n, ms, f);
    for (int a = 0; a < 3; ++a) f[a] = -kndelta * n[a] + f[a] * inv_L;
    for (int l = 0; l < W; ++l) {
      if (!ok[l]) skip |= 1u << l;
      if (skip >> l & 1u) continue;
      for (int a = 0; a < 3; ++a) {
        out[l].f(a) = f[a][l], out[l].mi(a) = mi[a][l], out[l].mj(a) = mj[a][l];
        nL[l][a] = n[a][l];
      }
      nL[l][3] = L[l];
    }
    return skip;
  }

  /// Stiffness-proportional damping loads beta K v: the linearised beam stiffness applied
  /// to the deformation rates (delta', theta_i', theta_j', phi') of the current velocities.
  [[gnu::always_inline]] static bond_load<Sp> damping(const state& s, const vector& n, S L, const end_rates<Sp>& r, S beta) {
    const vector dv = r.vj - r.vi;
    const S ddelta = n.dot(dv);
    const angular chord_rate = cross(n, dv) / L;  // rate of rotation of the chord
    angular thi, thj;
    S dphi = S(0);
    if constexpr (D == 2) {
      thi = r.wi - chord_rate;
      thj = r.wj - chord_rate;
    } else {
      // bending rates: components of (w - chord rate) normal to n; twist rate: along n
      const vector ai = r.wi - chord_rate, aj = r.wj - chord_rate;
      thi = ai - n * n.dot(ai);
      thj = aj - n * n.dot(aj);
      dphi = n.dot(r.wj - r.wi);
    }
    return loads(s, n, L, beta * ddelta, beta * thi, beta * thj, beta * dphi);
  }

  /// Strain energy of one bond (J).
  static S energy(const state& s, const vector& xi, const vector& xj, const auto& qi, const auto& qj) {
    return energy_chord(s, vector(xj - xi), qi, qj);
  }
  /// energy() from the chord dx = x_j - x_i.
  static S energy_chord(const state& s, const vector& dx, const auto& qi, const auto& qj) {
    return strain_energy(s, deform_chord(s, dx, qi, qj));
  }
  /// Strain energy of a deformation (J), computed in R (double for float states where a
  /// caller sums many).
  template <class R = S>
  static R strain_energy(const state& s, const deformation& d) {
    R U = R(0.5) * R(s.k_n) * R(d.delta) * R(d.delta) +
          R(s.k_b) * (R(2) * R(d.theta_i.squaredNorm()) + R(2) * R(d.theta_j.squaredNorm()) +
                      R(2) * R(d.theta_i.dot(d.theta_j)));
    if constexpr (D == 3) U += R(0.5) * R(s.k_t) * R(d.phi) * R(d.phi);
    return U;
  }

  /// Maximum tensile and shear stresses in the beam from its elastic loads (Pa):
  /// sigma = N/S + |M| a/I with the larger end bending moment, tau = |V|/S + |T| a/J.
  static beam_stresses<S> stresses(const state& s, const deformation& d, const bond_load<Sp>& l) {
    constexpr S pi = std::numbers::pi_v<S>;
    const S a = s.a, area = pi * a * a, I = pi * a * a * a * a / S(4);
    const S N = s.k_n * d.delta;  // tension > 0
    const angular bi = -s.k_b * (S(4) * d.theta_i + S(2) * d.theta_j);
    const angular bj = -s.k_b * (S(2) * d.theta_i + S(4) * d.theta_j);
    const S M = std::sqrt(std::max(bi.squaredNorm(), bj.squaredNorm()));
    const S V = (bi + bj).norm() / d.L;
    S T = S(0);
    if constexpr (D == 3) T = s.k_t * std::abs(d.phi);
    (void)l;
    return {N / area + M * a / I, V / area + T * a / (S(2) * I)};
  }

  /// Torsion asked of a 2D beam is a misuse caught at compile time.
  template <int Dim = D>
  static S torsion_stiffness(const state& s) {
    static_assert(Dim == 3, "beamdem::cohesive_beam: torsion needs D == 3 (a 2D beam has no twist)");
    if constexpr (Dim == 3) return s.k_t;
    else return S(0);
  }

private:
  S E_mu_, r_mu_, nu_mu_;
};

}  // namespace beamdem
