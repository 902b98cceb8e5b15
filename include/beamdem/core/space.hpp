// beamdem/core/space.hpp: space<D, S>, the compile-time description of a 2D or 3D world.
//
// Generic code is written once against these names:
//   space::vector       Eigen::Matrix<S, D, 1>                position, force
//   space::angular      Eigen::Matrix<S, A, 1>, A = 1 (2D), 3 (3D)   angular velocity, torque
//   space::orientation  Eigen::Rotation2D<S> (2D), unit Eigen::Quaternion<S> (3D)
// and the free functions cross, rotate, advance, perp below, overloaded on D.
//
// Design note (docs/design.md, "Departures from the first sketch"): `angular` is a
// 1-vector in 2D, not a bare scalar. It keeps one structure-of-arrays column type
// (Matrix<S, A, Dynamic>) and one code path for the torque gather, damping and energy
// sums; `w(0)` reads it as a scalar.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <concepts>
#include <numbers>

namespace beamdem {

using index_t = std::int32_t;  ///< particle and bond indices: 2^31 is ample and halves CSR memory

template <int D, std::floating_point S>
struct space {
  static_assert(D == 2 || D == 3, "beamdem::space<D, S>: D must be 2 or 3");
};

template <std::floating_point S>
struct space<2, S> {
  using scalar = S;
  static constexpr int dim = 2;
  static constexpr int angular_dim = 1;
  static constexpr int orientation_dim = 1;  ///< stored coefficients: the angle (rad)
  using vector = Eigen::Matrix<S, 2, 1>;
  using angular = Eigen::Matrix<S, 1, 1>;
  using orientation = Eigen::Rotation2D<S>;
  using orientation_coeffs = Eigen::Matrix<S, 1, 1>;
};

template <std::floating_point S>
struct space<3, S> {
  using scalar = S;
  static constexpr int dim = 3;
  static constexpr int angular_dim = 3;
  static constexpr int orientation_dim = 4;  ///< stored coefficients: x, y, z, w (Eigen order)
  using vector = Eigen::Matrix<S, 3, 1>;
  using angular = Eigen::Matrix<S, 3, 1>;
  using orientation = Eigen::Quaternion<S>;
  using orientation_coeffs = Eigen::Matrix<S, 4, 1>;
};

/// A Space is a space<D, S>.
template <class T>
concept Space = requires {
  typename T::scalar;
  typename T::vector;
  typename T::angular;
  typename T::orientation;
  requires(T::dim == 2 || T::dim == 3);
};

// ---------------------------------------------------------------- cross products

/// 2D cross product: the z component of (a, 0) x (b, 0), as an angular 1-vector.
template <class S>
Eigen::Matrix<S, 1, 1> cross(const Eigen::Matrix<S, 2, 1>& a, const Eigen::Matrix<S, 2, 1>& b) {
  return Eigen::Matrix<S, 1, 1>(a.x() * b.y() - a.y() * b.x());
}
template <class S>
Eigen::Matrix<S, 3, 1> cross(const Eigen::Matrix<S, 3, 1>& a, const Eigen::Matrix<S, 3, 1>& b) {
  return a.cross(b);
}
/// 2D: w x r for an angular w = (0, 0, w) and an in-plane vector r.
template <class S>
Eigen::Matrix<S, 2, 1> cross(const Eigen::Matrix<S, 1, 1>& w, const Eigen::Matrix<S, 2, 1>& r) {
  return Eigen::Matrix<S, 2, 1>(-w(0) * r.y(), w(0) * r.x());
}

/// 2D: the vector turned by +90 degrees, so that cross(n, perp(n)) = |n|^2.
template <class S>
Eigen::Matrix<S, 2, 1> perp(const Eigen::Matrix<S, 2, 1>& n) {
  return Eigen::Matrix<S, 2, 1>(-n.y(), n.x());
}

// ---------------------------------------------------------------- orientations

namespace detail {
/// 2 pi split in two parts (Cody-Waite): hi has the leading bits of 2 pi in S, lo the
/// next ones, so a - hi is exact for |a| in [pi, 4 pi] and a - hi - lo rounds once.
template <class S>
struct two_pi_split {
  static constexpr S hi = S(2) * std::numbers::pi_v<S>;
  static constexpr S lo = S(2.0L * std::numbers::pi_v<long double> - static_cast<long double>(hi));
};
}  // namespace detail

/// Angle wrapped into (-pi, pi]: keeps 2D orientations exact to the scalar's precision
/// however many turns a particle makes. The common case (|a| < 3 pi, an angle advanced by
/// one step) subtracts 2 pi in two parts; a larger angle (set by a caller: 1e4 turns) is
/// reduced in long double, so that the error is that of the argument, not n times the
/// rounding of 2 pi in S (1.7e-7 rad per turn in float). A non-finite angle stays
/// non-finite (callers that take user input refuse it: particles::set_orientation).
template <class S>
S wrap_angle(S a) {
  constexpr S pi = std::numbers::pi_v<S>;
  using split = detail::two_pi_split<S>;
  if (a > pi || a <= -pi) {
    if (a < S(3) * pi && a > S(-3) * pi) {
      a = a > S(0) ? (a - split::hi) - split::lo : (a + split::hi) + split::lo;
    } else {
      constexpr long double two_pi = 2.0L * std::numbers::pi_v<long double>;
      a = static_cast<S>(std::remainder(static_cast<long double>(a), two_pi));
    }
    if (a > pi) a -= S(2) * pi;  // rounding at the boundary: keep (-pi, pi]
    if (a <= -pi) a += S(2) * pi;
  }
  return a;
}

template <class S>
Eigen::Matrix<S, 2, 1> rotate(const Eigen::Rotation2D<S>& q, const Eigen::Matrix<S, 2, 1>& v) {
  return q * v;
}
template <class S>
Eigen::Matrix<S, 3, 1> rotate(const Eigen::Quaternion<S>& q, const Eigen::Matrix<S, 3, 1>& v) {
  return q * v;
}

/// Orientation after turning at angular velocity w (world frame) for dt: exact for a
/// constant w. 2D: angle + w dt, wrapped. 3D: exponential map exp(w dt / 2) * q,
/// renormalised so round-off never accumulates into a non-unit quaternion.
template <class S>
Eigen::Rotation2D<S> advance(const Eigen::Rotation2D<S>& q, const Eigen::Matrix<S, 1, 1>& w, S dt) {
  return Eigen::Rotation2D<S>(wrap_angle(q.angle() + w(0) * dt));
}
template <class S>
Eigen::Quaternion<S> advance(const Eigen::Quaternion<S>& q, const Eigen::Matrix<S, 3, 1>& w, S dt) {
  const Eigen::Matrix<S, 3, 1> h = w * (dt / S(2));
  const S angle = h.norm();  // half rotation angle
  // sin(angle)/angle, with its Taylor series where the division would lose digits
  const S sinc = angle < S(1e-4) ? S(1) - angle * angle / S(6) : std::sin(angle) / angle;
  const Eigen::Quaternion<S> dq(std::cos(angle), sinc * h.x(), sinc * h.y(), sinc * h.z());
  Eigen::Quaternion<S> r = dq * q;
  r.normalize();
  return r;
}

template <class S>
Eigen::Matrix<S, 1, 1> to_coeffs(const Eigen::Rotation2D<S>& q) {
  return Eigen::Matrix<S, 1, 1>(q.angle());
}
template <class S>
Eigen::Matrix<S, 4, 1> to_coeffs(const Eigen::Quaternion<S>& q) {
  return q.coeffs();
}
template <class Space, class Coeffs>
typename Space::orientation from_coeffs(const Coeffs& c) {
  if constexpr (Space::dim == 2)
    return typename Space::orientation(c(0));
  else
    return typename Space::orientation(c(3), c(0), c(1), c(2));
}

/// Rotation matrix of an orientation (D x D).
template <class S>
Eigen::Matrix<S, 2, 2> matrix(const Eigen::Rotation2D<S>& q) {
  return q.toRotationMatrix();
}
template <class S>
Eigen::Matrix<S, 3, 3> matrix(const Eigen::Quaternion<S>& q) {
  return q.toRotationMatrix();
}

}  // namespace beamdem
