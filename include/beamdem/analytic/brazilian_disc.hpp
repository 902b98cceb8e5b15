// beamdem/analytic/brazilian_disc.hpp: closed-form stress in a disc under diametral
// compression (the Brazilian / diametral compression test), and its average over a halo.
//
// Geometry and loading (docs/analytic.md has the equations):
//   disc of radius R [m] and thickness h [m], centre at the origin, plane stress;
//   two equal and opposite loads of resultant F [N] pushing along the x axis at x = +-R,
//   i.e. THE LOADING AXIS IS x (the platens move along x, as in the paper, Figure 3a).
// At the centre, with the stress unit p = F / (pi R h) [Pa]:
//   sigma_xx = -3 p (compression along the loading axis), sigma_yy = +p (splitting tension).
//
// Two loadings:
//   - point loads: two Flamant half-plane solutions plus an isotropic tension p
//     (the paper's eq. 7, "Hertz solution"), closed form;
//   - uniform radial pressure q over two contact arcs |theta| <= alpha and
//     |theta - pi| <= alpha (Hondros 1959), with the exact resultant F = 2 q R h sin(alpha);
//     the Michell series of Hondros is summed here in closed form with complex logarithms.
//
// halo() and halo_linear() see the field through a halo (analytic/halo_average.hpp).
#pragma once

#include <beamdem/analytic/halo_average.hpp>
#include <beamdem/analytic/plane_stress.hpp>
#include <beamdem/core/error.hpp>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <concepts>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

namespace beamdem::analytic {

namespace detail {

/// Checked geometry and load of the disc test, shared by the disc and ring solutions.
template <class S>
void check_disc_load(const char* who, S R, S h, S F) {
  if (!std::isfinite(static_cast<double>(R)) || !(R > S(0)))
    beamdem::detail::fail(who, ": disc radius R = ", R, " must be finite and > 0");
  if (!std::isfinite(static_cast<double>(h)) || !(h > S(0)))
    beamdem::detail::fail(who, ": thickness h = ", h, " must be finite and > 0");
  if (!std::isfinite(static_cast<double>(F))) beamdem::detail::fail(who, ": load F = ", F, " must be finite");
}

/// Points a few ulps outside the rim (quadrature nodes, rounding) are accepted.
template <class S>
S rim_slack() {
  return S(64) * std::numeric_limits<S>::epsilon();
}

template <class S>
void check_inside_disc(const char* who, S R, S x, S y) {
  const S r = std::hypot(x, y);
  if (!(r <= R * (S(1) + rim_slack<S>())))
    beamdem::detail::fail(who, ": point (", x, ", ", y, ") at r = ", r, " lies outside the disc of radius R = ", R);
}

/// Flamant + Flamant + isotropic tension, normalised (R = 1, p = F/(pi R h) = 1), at (x, y)
/// with x^2 + y^2 <= 1. Loads at (+-1, 0) pushing towards the centre.
template <class S>
plane_stress<S> point_load_normalised(S x, S y) {
  // Load at (1, 0) pushing along -x: d1 = (x - 1, y), n.d1 = 1 - x;
  // Flamant: sigma = -(2 F / (pi h)) (n.d) d (x) d / |d|^4, and 2F/(pi h) = 2 p R = 2.
  const S u1 = S(1) - x, u2 = S(1) + x;
  const S b1 = u1 * u1 + y * y, b2 = u2 * u2 + y * y;  // beta_1^2, beta_2^2
  const S k1 = S(2) * u1 / (b1 * b1), k2 = S(2) * u2 / (b2 * b2);
  plane_stress<S> s;
  s.xx = -k1 * u1 * u1 - k2 * u2 * u2 + S(1);
  s.yy = -k1 * y * y - k2 * y * y + S(1);
  s.xy = k1 * u1 * y - k2 * u2 * y;  // d1x d1y = -(1-x) y, d2x d2y = (1+x) y
  return s;
}

/// Hondros arc load, normalised by q (R = 1, pressure q = 1), polar components at (rho, theta).
/// Michell series of the disc with sigma_rr(1, theta) = -f(theta), f = 1 on the two arcs,
/// summed with T1 = sum_k sin(2k alpha) rho^(2k-2) e^(2ik theta) and T2 = sum_k sin(2k alpha) w^k / k.
template <class S>
plane_stress<S> arc_load_per_pressure(S alpha, S x, S y) {
  using c = std::complex<S>;
  const S pi = std::numbers::pi_v<S>;
  const S rho2 = x * x + y * y;
  const S theta = std::atan2(y, x);
  const c u = std::polar(S(1), S(2) * theta);  // e^(2 i theta)
  const c w = rho2 * u;
  const c ep = std::polar(S(1), S(2) * alpha), em = std::conj(ep);
  const c two_i(0, 2);
  const c t1 = u * (ep / (S(1) - w * ep) - em / (S(1) - w * em)) / two_i;
  const c t2 = (-std::log(S(1) - w * ep) + std::log(S(1) - w * em)) / two_i;
  const S iso = -S(2) * alpha / pi, k = S(2) / pi, g = S(1) - rho2;
  const S rr = iso - k * (g * t1.real() + t2.real());
  const S tt = iso + k * (g * t1.real() - t2.real());
  const S rt = k * g * t1.imag();
  return from_polar(rr, tt, rt, theta);
}

}  // namespace detail

/// The diametral compression test of a full disc. `alpha` = 0: point loads (Flamant
/// superposition, paper eq. 7); 0 < alpha < pi/2: Hondros uniform radial pressure over the
/// two arcs |theta| <= alpha, |theta - pi| <= alpha, with resultant F = 2 q R h sin(alpha).
template <std::floating_point S>
class brazilian_disc {
public:
  /// R [m] radius, h [m] thickness, F [N] diametral load (F > 0 compresses), alpha [rad].
  brazilian_disc(S R, S h, S F, S alpha = S(0)) : R_(R), h_(h), F_(F), alpha_(alpha) {
    detail::check_disc_load("analytic::brazilian_disc", R, h, F);
    if (std::isnan(static_cast<double>(alpha)) || (alpha != S(0) && !(alpha > S(0) && alpha < std::numbers::pi_v<S> / S(2))))
      beamdem::detail::fail("analytic::brazilian_disc: contact half-angle alpha = ", alpha,
                            " rad must be 0 (point loads) or lie in (0, pi/2)");
  }

  S R() const { return R_; }
  S h() const { return h_; }
  S F() const { return F_; }
  S alpha() const { return alpha_; }
  /// The stress unit p = F / (pi R h) [Pa]: sigma* = sigma / p.
  S stress_unit() const { return F_ / (std::numbers::pi_v<S> * R_ * h_); }
  /// Uniform contact pressure q = F / (2 R h sin alpha) [Pa] (alpha > 0).
  S contact_pressure() const { return F_ / (S(2) * R_ * h_ * std::sin(alpha_)); }

  /// Normalised stress sigma* = sigma pi R h / F at (x, y) [m], |(x, y)| <= R.
  plane_stress<S> normalised_stress(S x, S y) const {
    require_finite("analytic::brazilian_disc: x", x);
    require_finite("analytic::brazilian_disc: y", y);
    detail::check_inside_disc("analytic::brazilian_disc", R_, x, y);
    const S xs = x / R_, ys = y / R_;
    if (alpha_ == S(0)) {
      if (ys == S(0) && std::abs(xs) == S(1))
        beamdem::detail::fail("analytic::brazilian_disc: point (", x, ", ", y,
                              ") is a load point, where the point-load stress is singular");
      return detail::point_load_normalised(xs, ys);
    }
    // sigma = q sigma_per_q, q / p = pi / (2 sin alpha)
    return (std::numbers::pi_v<S> / (S(2) * std::sin(alpha_))) * detail::arc_load_per_pressure(alpha_, xs, ys);
  }
  /// Stress [Pa] at (x, y) [m].
  plane_stress<S> stress(S x, S y) const { return stress_unit() * normalised_stress(x, y); }
  plane_stress<S> operator()(S x, S y) const { return stress(x, y); }

  /// Mean stress [Pa] over the halo (centre (cx, cy), radius R_h [m]) clipped to the disc.
  halo_mean<S> halo(S cx, S cy, S R_h, S rel_tol = S(1e-10)) const {
    const S p = std::abs(stress_unit());
    return halo_average(*this, disc_body<S>{R_, S(0)}, cx, cy, R_h, p > S(0) ? p : S(1), rel_tol);
  }
  /// Boundary-corrected (local linear) halo estimate [Pa] at (cx, cy), halo_linear().
  halo_mean<S> halo_linear(S cx, S cy, S R_h, S rel_tol = S(1e-10)) const {
    const S p = std::abs(stress_unit());
    return analytic::halo_linear(*this, disc_body<S>{R_, S(0)}, cx, cy, R_h, p > S(0) ? p : S(1), rel_tol);
  }

private:
  S R_, h_, F_, alpha_;
};

/// Stress [Pa] at (x, y) [m] of the point-load disc (paper eq. 7 plus sigma_xy).
template <std::floating_point S>
plane_stress<S> hondros_point_load(S R, S h, S F, S x, S y) {
  return brazilian_disc<S>(R, h, F).stress(x, y);
}

/// Stress [Pa] at (x, y) [m] of the Hondros disc: pressure over arcs of half-angle alpha [rad].
template <std::floating_point S>
plane_stress<S> hondros_arc_load(S R, S h, S F, S alpha, S x, S y) {
  if (!(alpha > S(0) && alpha < std::numbers::pi_v<S> / S(2)))
    beamdem::detail::fail("analytic::hondros_arc_load: contact half-angle alpha = ", alpha,
                          " rad must lie in (0, pi/2)");
  return brazilian_disc<S>(R, h, F, alpha).stress(x, y);
}

}  // namespace beamdem::analytic
