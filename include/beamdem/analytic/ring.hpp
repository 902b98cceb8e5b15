// beamdem/analytic/ring.hpp: stress in a disc with a central circular hole (a "ring")
// under the diametral point loads of the Brazilian test, plane stress 2D elasticity.
//
// Geometry and loading: outer radius R [m], hole radius a = lambda R (0 < lambda < 1),
// thickness h [m], two loads of resultant F [N] pushing along x at (+-R, 0) (loading axis x,
// as in analytic/brazilian_disc.hpp). Stress unit p = F / (pi R h) [Pa].
//
// Construction (docs/analytic.md, "Ring"):
//   sigma = sigma_disc (Flamant + Flamant + p, full disc) + sigma_corr,
// where sigma_corr is a Michell series on the annulus a < r < R with
//   traction(sigma_corr) = -traction(sigma_disc) on r = a, and 0 on r = R.
// The loads are symmetric about both axes, so the disc traction on r = a holds only
// sigma_rr ~ cos(n theta), sigma_rt ~ sin(n theta) with n = 0, 2, 4, ... (no n = 1 terms):
//   n = 0:  phi = A0 ln r + B0 r^2                           (2 unknowns, 2 conditions)
//   n >= 2: phi = (A r^n + B r^-n + C r^(n+2) + D r^(2-n)) cos(n theta)   (4 x 4 system)
// The Fourier coefficients of the disc traction are taken by the trapezoidal rule on r = a
// (exponentially accurate: the traction is smooth and periodic there). Powers are scaled,
// (r/R)^(n-2), (r/R)^n, (a/r)^(n+2), (a/r)^n, so every term is <= 1 in the annulus and the
// series converges geometrically like lambda^n everywhere in a <= r <= R.
//
// Stress concentration factors (paper eq. 8), points P0 = (a, 0) and P1 = (0, a):
//   K0 = sigma_yy(a, 0) pi R h / F   (hoop stress at the hole edge on the loading axis, tension)
//   K1 = -sigma_xx(0, a) pi R h / F  (minus the hoop stress at the edge across the axis)
#pragma once

#include <beamdem/analytic/brazilian_disc.hpp>
#include <beamdem/core/error.hpp>

#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <concepts>
#include <numbers>
#include <vector>

namespace beamdem::analytic {

/// Stress concentration factors of the ring (dimensionless, paper eq. 8).
template <std::floating_point S>
struct ring_scf_values {
  S K0;  ///< sigma_yy(a, 0) pi R h / F
  S K1;  ///< -sigma_xx(0, a) pi R h / F
};

template <std::floating_point S>
class ring {
public:
  /// Number of Michell modes n = 2, 4, ..., 2 n_modes that reaches double round-off
  /// (coefficients decay like lambda^n, with a polynomial factor in n).
  static int default_modes(S lambda) {
    check_lambda(lambda);
    const double l = static_cast<double>(lambda);
    const double k = std::log(1e-20) / (2.0 * std::log(l));
    return std::clamp(static_cast<int>(std::ceil(k)) + 10, 4, 4000);
  }

  /// R [m], h [m], F [N], lambda = a / R in (0, 1); n_modes = 0 picks default_modes(lambda).
  ring(S R, S h, S F, S lambda, int n_modes = 0) : R_(R), h_(h), F_(F), lambda_(lambda) {
    detail::check_disc_load("analytic::ring", R, h, F);
    check_lambda(lambda);
    if (n_modes < 0 || n_modes > 100000)
      beamdem::detail::fail("analytic::ring: n_modes = ", n_modes, " must lie in [0, 100000]");
    modes_ = n_modes == 0 ? default_modes(lambda) : n_modes;
    solve();
  }

  S R() const { return R_; }
  S h() const { return h_; }
  S F() const { return F_; }
  S lambda() const { return lambda_; }
  S a() const { return lambda_ * R_; }  ///< hole radius [m]
  int n_modes() const { return modes_; }
  /// The stress unit p = F / (pi R h) [Pa].
  S stress_unit() const { return F_ / (std::numbers::pi_v<S> * R_ * h_); }

  /// Normalised stress sigma* = sigma pi R h / F at (x, y) [m], a <= r <= R.
  plane_stress<S> normalised_stress(S x, S y) const {
    require_finite("analytic::ring: x", x);
    require_finite("analytic::ring: y", y);
    const S xs = x / R_, ys = y / R_;
    const S r = std::hypot(xs, ys);
    const S slack = detail::rim_slack<S>();
    if (!(r <= S(1) + slack && r >= lambda_ * (S(1) - slack)))
      beamdem::detail::fail("analytic::ring: point (", x, ", ", y, ") at r = ", r * R_,
                            " lies outside the ring a = ", a(), " <= r <= R = ", R_);
    if (ys == S(0) && std::abs(xs) == S(1))
      beamdem::detail::fail("analytic::ring: point (", x, ", ", y,
                            ") is a load point, where the point-load stress is singular");
    return detail::point_load_normalised(xs, ys) + correction(r, std::atan2(ys, xs));
  }
  /// Stress [Pa] at (x, y) [m].
  plane_stress<S> stress(S x, S y) const { return stress_unit() * normalised_stress(x, y); }
  plane_stress<S> operator()(S x, S y) const { return stress(x, y); }

  /// K0, K1 of this ring (paper eq. 8).
  ring_scf_values<S> scf() const {
    return {normalised_stress(a(), S(0)).yy, -normalised_stress(S(0), a()).xx};
  }

  /// Mean stress [Pa] over the halo (centre (cx, cy), radius R_h [m]) clipped to the ring.
  halo_mean<S> halo(S cx, S cy, S R_h, S rel_tol = S(1e-10)) const {
    const S p = std::abs(stress_unit());
    return halo_average(*this, disc_body<S>{R_, a()}, cx, cy, R_h, p > S(0) ? p : S(1), rel_tol);
  }
  /// Boundary-corrected (local linear) halo estimate [Pa] at (cx, cy), analytic::halo_linear().
  halo_mean<S> halo_linear(S cx, S cy, S R_h, S rel_tol = S(1e-10)) const {
    const S p = std::abs(stress_unit());
    return analytic::halo_linear(*this, disc_body<S>{R_, a()}, cx, cy, R_h, p > S(0) ? p : S(1), rel_tol);
  }

private:
  static void check_lambda(S lambda) {
    if (std::isnan(static_cast<double>(lambda)) || !(lambda > S(0) && lambda < S(1)))
      beamdem::detail::fail("analytic::ring: hole ratio lambda = a / R = ", lambda, " must lie in (0, 1)");
  }

  // Michell coefficients (normalised units R = 1, p = 1) of mode n = 2 (k + 1), k = 0..modes-1:
  // sigma_rr = -[A n(n-1) rho^(n-2) + B n(n+1) t^(n+2) + C (n+1)(n-2) rho^n + D (n+2)(n-1) t^n] cos
  // sigma_tt =  [A n(n-1) rho^(n-2) + B n(n+1) t^(n+2) + C (n+1)(n+2) rho^n + D (n-1)(n-2) t^n] cos
  // sigma_rt =  [A n(n-1) rho^(n-2) - B n(n+1) t^(n+2) + C n(n+1)   rho^n - D n(n-1)     t^n] sin
  // with rho = r / R, t = a / r; and the n = 0 term sigma_rr = E0 (t^2 - lambda^2),
  // sigma_tt = -E0 (t^2 + lambda^2).
  void solve() {
    using cplx = std::complex<S>;
    const int nmax = 2 * modes_;
    const int m = 4 * nmax + 64;  // trapezoidal points on r = a: aliasing error ~ lambda^(3 nmax)
    std::vector<S> P(static_cast<std::size_t>(modes_), S(0)), Q(static_cast<std::size_t>(modes_), S(0));
    S P0 = S(0);
    const S two_pi = S(2) * std::numbers::pi_v<S>;
    for (int j = 0; j < m; ++j) {
      const S th = two_pi * S(j) / S(m);
      const plane_stress<S> s = detail::point_load_normalised(lambda_ * std::cos(th), lambda_ * std::sin(th));
      const S srr = s.normal(th), srt = s.shear(th);
      P0 += srr;
      const cplx e2 = std::polar(S(1), S(2) * th);
      cplx e = e2;
      for (int k = 0; k < modes_; ++k, e *= e2) {
        P[static_cast<std::size_t>(k)] += srr * e.real();
        Q[static_cast<std::size_t>(k)] += srt * e.imag();
      }
    }
    P0 /= S(m);
    for (int k = 0; k < modes_; ++k) P[static_cast<std::size_t>(k)] *= S(2) / S(m), Q[static_cast<std::size_t>(k)] *= S(2) / S(m);
    e0_ = -P0 / (S(1) - lambda_ * lambda_);

    coef_.assign(static_cast<std::size_t>(modes_), Eigen::Matrix<S, 4, 1>::Zero());
    const S l2 = lambda_ * lambda_;
    S ln2 = S(1);  // lambda^(n-2)
    for (int k = 0; k < modes_; ++k, ln2 *= l2) {
      const S n = S(2 * (k + 1));
      const S ln = ln2 * l2, ln_p2 = ln * l2;  // lambda^n, lambda^(n+2)
      const S ga = n * (n - S(1)), gb = n * (n + S(1));
      Eigen::Matrix<S, 4, 4> M;
      // rows: sigma_rr(a) = -P cos, sigma_rt(a) = -Q sin, sigma_rr(R) = 0, sigma_rt(R) = 0
      M << ga * ln2, gb, (n + S(1)) * (n - S(2)) * ln, (n + S(2)) * (n - S(1)),  //
          ga * ln2, -gb, gb * ln, -ga,                                          //
          ga, gb * ln_p2, (n + S(1)) * (n - S(2)), (n + S(2)) * (n - S(1)) * ln,  //
          ga, -gb * ln_p2, gb, -ga * ln;
      Eigen::Matrix<S, 4, 1> rhs(P[static_cast<std::size_t>(k)], -Q[static_cast<std::size_t>(k)], S(0), S(0));
      coef_[static_cast<std::size_t>(k)] = M.partialPivLu().solve(rhs);
    }
  }

  /// Michell correction, normalised (R = 1, p = 1), at polar (rho, theta).
  plane_stress<S> correction(S rho, S theta) const {
    using cplx = std::complex<S>;
    const S t = std::min(S(1), lambda_ / rho), t2 = t * t, r2 = rho * rho;
    S rr = e0_ * (t2 - lambda_ * lambda_), tt = -e0_ * (t2 + lambda_ * lambda_), rt = S(0);
    const cplx e2 = std::polar(S(1), S(2) * theta);
    cplx e = e2;
    S rn2 = S(1), tn = t2;  // rho^(n-2), t^n
    for (int k = 0; k < modes_; ++k, e *= e2, rn2 *= r2, tn *= t2) {
      const S n = S(2 * (k + 1));
      const auto& c = coef_[static_cast<std::size_t>(k)];
      const S fa = c(0) * n * (n - S(1)) * rn2, fb = c(1) * n * (n + S(1)) * tn * t2;
      const S rn = rn2 * r2;
      rr -= (fa + fb + c(2) * (n + S(1)) * (n - S(2)) * rn + c(3) * (n + S(2)) * (n - S(1)) * tn) * e.real();
      tt += (fa + fb + c(2) * (n + S(1)) * (n + S(2)) * rn + c(3) * (n - S(1)) * (n - S(2)) * tn) * e.real();
      rt += (fa - fb + c(2) * n * (n + S(1)) * rn - c(3) * n * (n - S(1)) * tn) * e.imag();
      if (rn2 == S(0) && tn == S(0)) break;  // both power sequences underflowed
    }
    return from_polar(rr, tt, rt, theta);
  }

  S R_, h_, F_, lambda_;
  int modes_ = 0;
  S e0_ = S(0);
  std::vector<Eigen::Matrix<S, 4, 1>> coef_;
};

/// K0, K1 (paper eq. 8) of a ring of hole ratio lambda = a / R in (0, 1), from the Michell
/// series with n_modes modes (0: enough for double round-off).
template <std::floating_point S = double>
ring_scf_values<S> ring_scf(S lambda, int n_modes = 0) {
  return ring<S>(S(1), S(1), std::numbers::pi_v<S>, lambda, n_modes).scf();
}

/// Stress [Pa] at (x, y) [m] of the ring R, h, F, lambda (default number of modes).
template <std::floating_point S>
plane_stress<S> ring_point_load(S R, S h, S F, S lambda, S x, S y) {
  return ring<S>(R, h, F, lambda).stress(x, y);
}

}  // namespace beamdem::analytic
