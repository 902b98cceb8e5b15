// beamdem/analytic/plane_stress.hpp: the in-plane stress tensor of the closed-form
// references (analytic/), with its polar components.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <concepts>

namespace beamdem::analytic {

/// In-plane stress tensor [Pa] (or normalised, dimensionless, when so documented).
template <std::floating_point S>
struct plane_stress {
  S xx{0};
  S yy{0};
  S xy{0};

  /// Symmetric 2x2 matrix [[xx, xy], [xy, yy]].
  Eigen::Matrix<S, 2, 2> matrix() const {
    Eigen::Matrix<S, 2, 2> m;
    m << xx, xy, xy, yy;
    return m;
  }
  /// Normal stress on the facet of unit normal (cos t, sin t): sigma_rr for t = theta.
  S normal(S t) const {
    const S c = std::cos(t), s = std::sin(t);
    return xx * c * c + yy * s * s + S(2) * xy * s * c;
  }
  /// Normal stress on the facet of normal (-sin t, cos t): the hoop stress sigma_tt for t = theta.
  S hoop(S t) const {
    const S c = std::cos(t), s = std::sin(t);
    return xx * s * s + yy * c * c - S(2) * xy * s * c;
  }
  /// Shear stress sigma_rt on the facets of the polar frame at angle t.
  S shear(S t) const {
    const S c = std::cos(t), s = std::sin(t);
    return (yy - xx) * s * c + xy * (c * c - s * s);
  }
  /// Largest absolute component.
  S max_abs() const { return std::max({std::abs(xx), std::abs(yy), std::abs(xy)}); }

  plane_stress& operator+=(const plane_stress& o) {
    xx += o.xx, yy += o.yy, xy += o.xy;
    return *this;
  }
  friend plane_stress operator+(plane_stress a, const plane_stress& b) { return a += b; }
  friend plane_stress operator-(const plane_stress& a, const plane_stress& b) {
    return {a.xx - b.xx, a.yy - b.yy, a.xy - b.xy};
  }
  friend plane_stress operator*(S k, const plane_stress& a) { return {k * a.xx, k * a.yy, k * a.xy}; }
  friend plane_stress operator*(const plane_stress& a, S k) { return k * a; }
};

/// Cartesian tensor from polar components (rr, tt, rt) at polar angle theta [rad].
template <std::floating_point S>
plane_stress<S> from_polar(S rr, S tt, S rt, S theta) {
  const S c = std::cos(theta), s = std::sin(theta);
  return {rr * c * c + tt * s * s - S(2) * rt * s * c, rr * s * s + tt * c * c + S(2) * rt * s * c,
          (rr - tt) * s * c + rt * (c * c - s * s)};
}

}  // namespace beamdem::analytic
