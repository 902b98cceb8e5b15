// beamdem/stress/halo_geometry.hpp: the geometry of a halo disc clipped to an annulus
// a <= r <= R (the tablet's cross-section): its exact area (circle-circle lenses) and its
// area moments about the halo centre (docs/model-stress.md).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace beamdem {

/// Area of the intersection of two discs of radii r1, r2 whose centres are d apart
/// (exact, closed form; m^2 for lengths in m).
inline double circle_overlap_area(double d, double r1, double r2) {
  d = std::abs(d);
  if (!(r1 > 0) || !(r2 > 0)) return 0;
  if (d >= r1 + r2) return 0;
  const double rs = std::min(r1, r2), rl = std::max(r1, r2);
  if (d <= rl - rs) return std::numbers::pi * rs * rs;
  const double c1 = std::clamp((d * d + r1 * r1 - r2 * r2) / (2 * d * r1), -1.0, 1.0);
  const double c2 = std::clamp((d * d + r2 * r2 - r1 * r1) / (2 * d * r2), -1.0, 1.0);
  const double k = (-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2);
  return r1 * r1 * std::acos(c1) + r2 * r2 * std::acos(c2) - 0.5 * std::sqrt(std::max(0.0, k));
}

/// Area of the halo disc (centre (cx, cy), radius R_h) clipped to the annulus a <= r <= R
/// (a = 0: the disc of radius R). Exact.
inline double halo_clipped_area(double cx, double cy, double R_h, double R, double a) {
  const double d = std::hypot(cx, cy);
  return circle_overlap_area(d, R_h, R) - (a > 0 ? circle_overlap_area(d, R_h, a) : 0.0);
}

/// Area moments of the halo disc (centre c, radius R_h) clipped to the annulus
/// a <= r <= R, about c: area, first moment int (x - c) dA and second moment
/// int (x - c)(x - c)^T dA (m^2, m^3, m^4).
struct clipped_moments {
  double area = 0;
  Eigen::Vector2d first = Eigen::Vector2d::Zero();
  Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
};

namespace detail {

/// Nodes and weights of n-point Gauss-Legendre quadrature on [-1, 1] (Newton on P_n).
template <int n>
const std::array<std::array<double, 2>, n>& gauss_legendre() {
  static const auto rule = [] {
    std::array<std::array<double, 2>, n> r{};
    for (int i = 0; i < n; ++i) {
      double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5)), dp = 1;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1, p1 = x;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
          p0 = p1, p1 = p2;
        }
        dp = n * (x * p1 - p0) / (x * x - 1);
        const double dx = p1 / dp;
        x -= dx;
        if (std::abs(dx) < 1e-16) break;
      }
      r[static_cast<std::size_t>(i)] = {x, 2 / ((1 - x * x) * dp * dp)};
    }
    return r;
  }();
  return rule;
}

}  // namespace detail

/// clipped_moments of the halo disc (cx, cy, R_h) in the annulus a <= r <= R (a = 0: the
/// disc of radius R). Exact where the halo lies inside the body; otherwise polar
/// quadrature about c, with the radial integrals in closed form along each ray and
/// Gauss-Legendre in angle between the directions where the ray's clipping changes (the
/// halo circle's crossings with both circles, the tangents to the hole, the tangents to
/// the boundary through c): relative accuracy ~1e-9, ~1e-8 where the halo reaches past
/// the hole's tangent points (tests/stress/halo_linear.cpp checks the area against the
/// exact lens).
inline clipped_moments halo_clipped_moments(double cx, double cy, double R_h, double R, double a) {
  clipped_moments m;
  const double d = std::hypot(cx, cy);
  const double pi = std::numbers::pi;
  if (d + R_h <= R && (a <= 0 || d - R_h >= a)) {
    m.area = pi * R_h * R_h;
    m.second = Eigen::Matrix2d::Identity() * (pi * R_h * R_h * R_h * R_h / 4);
    return m;
  }
  std::vector<double> cuts{-pi, pi};
  const double phc = std::atan2(cy, cx);
  auto crossings = [&](double s) {
    if (!(d > 0) || !(s > 0)) return;
    const double k = (s * s - d * d - R_h * R_h) / (2 * R_h * d);
    if (k < -1 || k > 1) return;
    cuts.push_back(phc + std::acos(k));
    cuts.push_back(phc - std::acos(k));
  };
  crossings(R);
  if (d > 0) {  // c on the rim or the hole's edge: the clipped length has a kink along the tangent
    cuts.push_back(phc + pi / 2);
    cuts.push_back(phc - pi / 2);
  }
  if (a > 0) {
    crossings(a);
    if (d > a) {
      const double t = std::asin(a / d);
      cuts.push_back(phc + pi + t);
      cuts.push_back(phc + pi - t);
    }
  }
  for (double& c : cuts) c = std::remainder(c, 2 * pi);  // into [-pi, pi]
  cuts.push_back(-pi), cuts.push_back(pi);
  std::sort(cuts.begin(), cuts.end());
  auto ray = [&](double phi, double w) {
    const double ex = std::cos(phi), ey = std::sin(phi);
    const double ce = cx * ex + cy * ey;
    const double top = std::min(R_h, std::max(0.0, -ce + std::sqrt(std::max(0.0, ce * ce + R * R - d * d))));
    std::array<double, 4> iv{0, top, 0, 0};
    int n = 1;
    if (a > 0) {
      const double q = ce * ce - (d * d - a * a);
      if (q > 0) {
        const double sq = std::sqrt(q), r1 = std::max(0.0, -ce - sq), r2 = -ce + sq;
        if (r2 > 0 && r1 < top) {
          n = 0;
          if (r1 > 0) iv[0] = 0, iv[1] = r1, n = 1;
          if (r2 < top) iv[static_cast<std::size_t>(2 * n)] = r2, iv[static_cast<std::size_t>(2 * n + 1)] = top, ++n;
        }
      }
    }
    for (int k = 0; k < n; ++k) {
      const double lo = iv[static_cast<std::size_t>(2 * k)], hi = iv[static_cast<std::size_t>(2 * k + 1)];
      if (!(hi > lo)) continue;
      const double i1 = (hi * hi - lo * lo) / 2, i2 = (hi * hi * hi - lo * lo * lo) / 3,
                   i3 = (hi * hi * hi * hi - lo * lo * lo * lo) / 4;
      m.area += w * i1;
      m.first += w * i2 * Eigen::Vector2d(ex, ey);
      m.second += w * i3 * (Eigen::Matrix2d() << ex * ex, ex * ey, ex * ey, ey * ey).finished();
    }
  };
  const auto& gl = detail::gauss_legendre<12>();
  constexpr int sub = 16;  // sub-panels per smooth arc
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double p0 = cuts[i], p1 = cuts[i + 1];
    if (!(p1 > p0)) continue;
    const double hw = (p1 - p0) / (2 * sub);
    for (int s = 0; s < sub; ++s) {
      const double mid = p0 + (2 * s + 1) * hw;
      for (const auto& [x, w] : gl) ray(mid + hw * x, hw * w);
    }
  }
  return m;
}

}  // namespace beamdem
