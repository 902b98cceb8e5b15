// beamdem/packing/sizes.hpp: particle radius distributions, reproducible from a seed.
//
// The distribution is a lognormal truncated to mu +- c sigma in log space (c = 2.5 by
// default), with (mu, sigma) solved so that the *truncated* distribution has exactly the
// requested mean radius and coefficient of variation (docs/packing.md, "Sizes"):
//   - a lognormal is positive, right-skewed and a scale family (CV independent of the
//     mean), and it is how milled and granulated pharmaceutical powders are described;
//   - truncation bounds the size ratio R_max / R_min = exp(2 c sigma) (4.7 at CV 0.3,
//     12.6 at CV 0.5), which keeps the cell grid, the neighbour lists and later the
//     critical time step efficient;
//   - truncation alone would lower the CV (at c = 2.5 a plain lognormal asked for 0.3
//     gives 0.283, asked for 0.5 gives 0.464): solving for sigma removes that bias, so
//     the realised CV differs from the request only by sampling noise ~ CV / sqrt(2 N).
//
// Sampling is by inversion: u from std::mt19937_64 (whose sequence the C++ standard
// defines) mapped to (0, 1) with 53 bits, then the normal quantile. No std::*_distribution
// is used (their algorithms differ between standard libraries), so a seed gives the same
// radii with any compiler whose libm is the same (std::exp, std::log, std::erfc).
#pragma once

#include <beamdem/core/error.hpp>

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <random>
#include <vector>

namespace beamdem {

namespace detail {

/// Uniform double in (0, 1) from 53 random bits: ((k + 0.5) / 2^53).
inline double uniform_open(std::mt19937_64& g) {
  return (double(g() >> 11) + 0.5) * 0x1.0p-53;
}

inline double normal_cdf(double x) { return 0.5 * std::erfc(-x * 0.70710678118654752440); }

/// Standard normal quantile: Acklam's rational approximation (relative error 1.2e-9)
/// polished by one Halley step on erfc, which brings it to a few ulp.
inline double normal_quantile(double p) {
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                                 1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                                 6.680131188771972e+01,  -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                                 -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                                 3.754408661907416e+00};
  double x;
  if (p < 0.02425) {
    const double q = std::sqrt(-2 * std::log(p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  } else if (p > 1 - 0.02425) {
    const double q = std::sqrt(-2 * std::log(1 - p));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  } else {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
  }
  const double e = normal_cdf(x) - p;
  const double u = e * 2.50662827463100050242 * std::exp(x * x / 2);
  return x - u / (1 + x * u / 2);
}

}  // namespace detail

/// Truncated lognormal radius distribution with exact mean radius and CV (see the file
/// comment). cv = 0 gives equal radii.
template <std::floating_point S>
class radius_distribution {
public:
  /// mean_radius (m) > 0; cv in [0, 1]; truncation c > 0.5 in log-space standard deviations.
  radius_distribution(S mean_radius, S cv, S truncation = S(2.5))
      : mean_(mean_radius), cv_(cv), c_(truncation) {
    require_positive("radius_distribution mean radius", mean_radius);
    if (!(cv >= S(0) && cv <= S(1))) detail::fail("radius_distribution coefficient of variation cv = ", cv, " must lie in [0, 1]");
    if (!(truncation > S(0.5) && truncation <= S(8)))
      detail::fail("radius_distribution truncation c = ", truncation, " must lie in (0.5, 8] standard deviations");
    solve();
  }

  S mean_radius() const { return mean_; }
  S cv() const { return cv_; }
  S truncation() const { return c_; }
  double mu() const { return mu_; }        ///< mean of ln R before truncation
  double sigma() const { return sigma_; }  ///< standard deviation of ln R before truncation
  S min_radius() const { return S(std::exp(mu_ - c_ * sigma_)); }
  S max_radius() const { return S(std::exp(mu_ + c_ * sigma_)); }

  /// E[R^k] of the truncated distribution, exact (closed form).
  double moment(double k) const {
    if (sigma_ == 0) return std::pow(double(mean_), k);
    return std::exp(k * mu_ + 0.5 * k * k * sigma_ * sigma_) * ratio(k, sigma_, c_);
  }

  /// One radius from the generator (consumes exactly one 64-bit draw).
  S operator()(std::mt19937_64& g) const {
    const double u = detail::uniform_open(g);
    if (sigma_ == 0) return mean_;
    const double z = detail::normal_quantile(p_lo_ + u * (p_hi_ - p_lo_));
    const double zc = std::clamp(z, -double(c_), double(c_));
    return S(std::exp(mu_ + sigma_ * zc));
  }

  /// n radii from std::mt19937_64(seed).
  std::vector<S> draw(std::size_t n, std::uint64_t seed) const {
    std::mt19937_64 g(seed);
    std::vector<S> r(n);
    for (auto& x : r) x = (*this)(g);
    return r;
  }

private:
  // [Phi(c - k s) - Phi(-c - k s)] / [Phi(c) - Phi(-c)]: the truncation factor of E[R^k].
  static double ratio(double k, double s, double c) {
    using detail::normal_cdf;
    return (normal_cdf(c - k * s) - normal_cdf(-c - k * s)) / (normal_cdf(c) - normal_cdf(-c));
  }
  static double truncated_cv(double s, double c) {
    const double v = std::exp(s * s) * ratio(2, s, c) / (ratio(1, s, c) * ratio(1, s, c)) - 1;
    return std::sqrt(std::max(v, 0.0));
  }
  void solve() {
    const double c = c_, cv = cv_;
    p_lo_ = detail::normal_cdf(-c);
    p_hi_ = detail::normal_cdf(c);
    if (cv == 0) {
      sigma_ = 0;
      mu_ = std::log(double(mean_));
      return;
    }
    double lo = 0, hi = std::sqrt(std::log1p(cv * cv));
    int grow = 0;
    while (truncated_cv(hi, c) < cv) {
      lo = hi;
      hi *= 2;
      if (++grow > 60) detail::fail("radius_distribution: cv = ", cv, " is not reachable with truncation c = ", c);
    }
    for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
      const double m = 0.5 * (lo + hi);
      (truncated_cv(m, c) < cv ? lo : hi) = m;
    }
    sigma_ = 0.5 * (lo + hi);
    mu_ = std::log(double(mean_)) - 0.5 * sigma_ * sigma_ - std::log(ratio(1, sigma_, c));
  }

  S mean_, cv_, c_;
  double mu_ = 0, sigma_ = 0, p_lo_ = 0, p_hi_ = 1;
};

}  // namespace beamdem
