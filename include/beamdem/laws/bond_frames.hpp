// beamdem/laws/bond_frames.hpp: the end frames of a bond and the objective deformation
// measures both bond laws compute from them (docs/model.md, "Beam bond", "Frames" and
// "Generalised deformations").
//
// Each end carries a material frame F_i = q_i r_i whose first axis d_i = F_i e_x was the
// bond direction n0 at creation (r_i = q_i0^-1 Q0 is stored in the body frame; in 2D the
// body-frame bond angle alpha_i). With n = (x_j - x_i)/L the current chord:
//   theta_i = angle(n -> d_i) * axis   (rotation vector carrying n onto d_i, |theta| < pi)
//   phi     = twist between the frames' second axes after both are transported onto the
//             plane normal to n by the minimal rotation d -> n (3D; 0 in 2D)
// In 2D theta_i = wrap(alpha_i + phi_i - beta), beta the chord angle. Every measure is
// invariant under a rigid rotation of the particles and the chord (objectivity).
//
// The functions are templates on the law's state, which must have members alpha_i, alpha_j
// (2D) or the unit quaternions r_i, r_j (3D).
#pragma once

#include <beamdem/core/error.hpp>
#include <beamdem/core/particles.hpp>
#include <beamdem/core/space.hpp>

#include <cmath>
#include <numbers>

namespace beamdem {

namespace detail {

/// atan2(s, c) / s for the sine s (given as s^2) and cosine c of an angle in (-pi, pi):
/// the factor that turns a sine-weighted axis into a rotation vector. A short series of
/// asin(s)/s for the common small angles (accurate to 1e-16 for s^2 < 2.5e-3, c > 0)
/// needs neither atan2 nor a square root in the hot loop; the general branch handles any
/// angle up to (not including) pi.
template <class S>
inline S angle_over_sine_sq(S s2, S c) {
  if (c > S(0) && s2 < S(2.5e-3))
    return S(1) + s2 * (S(1) / S(6) + s2 * (S(3) / S(40) + s2 * (S(5) / S(112) + s2 * (S(35) / S(1152)))));
  const S s = std::sqrt(s2);
  return s > S(0) ? std::atan2(s, c) / s : S(1);
}

/// x wrapped into (-pi, pi] for |x| < 3 pi (sums of wrapped angles), without remainder().
template <class S>
inline S fold_angle(S x) {
  constexpr S pi = std::numbers::pi_v<S>;
  if (x > pi) x -= S(2) * pi;
  if (x > pi) x -= S(2) * pi;
  if (x <= -pi) x += S(2) * pi;
  if (x <= -pi) x += S(2) * pi;
  return x;
}

/// First two axes (images of e_x, e_y) of a unit quaternion's rotation.
template <class S>
inline void frame_axes(const Eigen::Quaternion<S>& q, Eigen::Matrix<S, 3, 1>& ex, Eigen::Matrix<S, 3, 1>& ey) {
  const S x = q.x(), y = q.y(), z = q.z(), w = q.w();
  const S tx = S(2) * x, ty = S(2) * y, tz = S(2) * z;
  ex = Eigen::Matrix<S, 3, 1>(S(1) - ty * y - tz * z, tx * y + tz * w, tx * z - ty * w);
  ey = Eigen::Matrix<S, 3, 1>(tx * y - tz * w, S(1) - tx * x - tz * z, ty * z + tx * w);
}

/// Stores the end frames of a new bond of chord dx (|dx| > 0) between particles i and j
/// in the state s (alpha_i, alpha_j in 2D; r_i, r_j in 3D).
template <Space Sp, class State>
void make_end_frames(State& s, const particles<Sp>& p, index_t i, index_t j, const typename Sp::vector& dx) {
  using S = typename Sp::scalar;
  if constexpr (Sp::dim == 2) {
    const S beta0 = std::atan2(dx.y(), dx.x());
    s.alpha_i = wrap_angle(beta0 - p.q(0, i));
    s.alpha_j = wrap_angle(beta0 - p.q(0, j));
  } else {
    // Q0 maps e_x onto the bond direction; its other axes are any orthonormal pair.
    const Eigen::Quaternion<S> Q0 = Eigen::Quaternion<S>::FromTwoVectors(Sp::vector::UnitX(), dx / dx.norm());
    s.r_i = p.orientation_of(i).conjugate() * Q0;
    s.r_j = p.orientation_of(j).conjugate() * Q0;
  }
}

/// The chord n, its length L, the end rotations theta_i, theta_j relative to the chord
/// and the twist phi (0 in 2D) of a bond of end frames s at chord dx and orientation
/// coefficients qi, qj; written into the members n, L, theta_i, theta_j, phi of d.
template <Space Sp, class State, class Deformation, class Qi, class Qj>
[[gnu::always_inline]] inline void end_frame_angles(const State& s, const typename Sp::vector& dx, const Qi& qi,
                                                    const Qj& qj, Deformation& d) {
  using S = typename Sp::scalar;
  using vector = typename Sp::vector;
  d.L = dx.norm();
  const S inv_L = S(1) / d.L;
  d.n = dx * inv_L;
  if constexpr (Sp::dim == 2) {
    const S beta = std::atan2(dx.y(), dx.x());
    d.theta_i(0) = fold_angle(fold_angle(qi(0) + s.alpha_i) - beta);
    d.theta_j(0) = fold_angle(fold_angle(qj(0) + s.alpha_j) - beta);
    d.phi = S(0);
  } else {
    // end frames F = q r: only their first two axes are needed
    const Eigen::Quaternion<S> Fi = Eigen::Quaternion<S>(qi(3), qi(0), qi(1), qi(2)) * s.r_i;
    const Eigen::Quaternion<S> Fj = Eigen::Quaternion<S>(qj(3), qj(0), qj(1), qj(2)) * s.r_j;
    vector di, ei, dj, ej;
    frame_axes(Fi, di, ei);
    frame_axes(Fj, dj, ej);
    const vector n = d.n;
    // bending: rotation vector carrying n onto d
    const vector ki = n.cross(di), kj = n.cross(dj);
    const S ci = n.dot(di), cj = n.dot(dj);
    d.theta_i = angle_over_sine_sq(ki.squaredNorm(), ci) * ki;
    d.theta_j = angle_over_sine_sq(kj.squaredNorm(), cj) * kj;
    // twist: transport e_i, e_j onto the plane normal to n by the minimal rotation d -> n,
    // R w = c w + k' x w + k' (k' . w) / (1 + c) with k' = d x n = -k
    const vector ti = ci * ei - ki.cross(ei) + ki * (ki.dot(ei) / (S(1) + ci));
    const vector tj = cj * ej - kj.cross(ej) + kj * (kj.dot(ej) / (S(1) + cj));
    const S sphi = n.dot(ti.cross(tj)), cphi = ti.dot(tj);
    d.phi = angle_over_sine_sq(sphi * sphi, cphi) * sphi;
  }
}

/// The same measures to first order for small end displacements du = u_j - u_i and small
/// end rotations ti, tj (world frame) of a bond at chord n, length L: the chord turns by
/// c = n x du / L, the ends by ti - c, tj - c (their parts normal to n, 3D), the twist is
/// n . (tj - ti), the stretch n . du (returned).
template <Space Sp, class Deformation>
typename Sp::scalar linear_end_frame_angles(const typename Sp::vector& n, typename Sp::scalar L,
                                            const typename Sp::vector& du, const typename Sp::angular& ti,
                                            const typename Sp::angular& tj, Deformation& d) {
  using S = typename Sp::scalar;
  const typename Sp::angular c = cross(n, du) / L;
  d.n = n;
  d.L = L;
  if constexpr (Sp::dim == 2) {
    d.theta_i = ti - c;
    d.theta_j = tj - c;
    d.phi = S(0);
  } else {
    d.theta_i = ti - n * n.dot(ti) - c;
    d.theta_j = tj - n * n.dot(tj) - c;
    d.phi = n.dot(tj - ti);
  }
  return n.dot(du);
}

}  // namespace detail

}  // namespace beamdem
