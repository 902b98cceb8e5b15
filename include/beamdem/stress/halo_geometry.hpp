// beamdem/stress/halo_geometry.hpp: the geometry of a halo disc clipped to a body's
// cross-section, about the halo centre (docs/model-stress.md, "Clipping to the body"):
//   an annulus a <= r <= R (the tablet's): exact area (circle-circle lenses), area
//     moments by quadrature;
//   a polygon given by its directed edges (a box's rectangle, a prism's polygon, with
//     holes): exact area and area moments, by Green's theorem over the edges.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <utility>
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

/// A directed edge [a, b] of a polygon's boundary in the plane (m), with the polygon on its
/// left: outer rings counter-clockwise, holes clockwise.
struct plane_edge {
  double ax, ay, bx, by;
};

namespace detail {

/// Adds to m the signed area (and, if Moments, the first and second area moments) of
/// disc(c, r) /\ triangle(c, a, b), about c, for the edge a -> b: Green's theorem along
/// the triangle's boundary clipped to the disc, i.e. the pieces of the edge inside the
/// disc as they are and the pieces outside as the circular arc they subtend from c. The
/// radial sides c -> a and b -> c are left out: over a closed ring each is run once each
/// way by the two edges meeting at its vertex (with the same clipping), so they cancel,
/// and the sum over the rings' edges is exact for any simple polygon with holes, convex or
/// not. The integrands (u = x - c_x, v = y - c_y):
///   A = 1/2 oint (u dv - v du),  int u dA = oint u^2/2 dv,  int v dA = -oint v^2/2 du,
///   int u^2 dA = oint u^3/3 dv,  int v^2 dA = -oint v^3/3 du,  int u v dA = oint u^2 v/2 dv.
template <bool Moments>
void add_edge_moments(double cx, double cy, double r, const plane_edge& e, clipped_moments& m) {
  const double px = e.ax - cx, py = e.ay - cy, dx = e.bx - e.ax, dy = e.by - e.ay;
  const double a2 = dx * dx + dy * dy;
  if (!(a2 > 0)) return;
  // parameters t in (0, 1) where |p + t d| = r (stable quadratic roots)
  // (the line is inside the disc for t in (t_in, t_out); no real roots, or a double root
  // at a tangent, leave the whole edge outside)
  std::array<double, 4> ts{0, 1, 1, 1};
  int nt = 1;
  const double b = px * dx + py * dy, cq = px * px + py * py - r * r, disc = b * b - a2 * cq;
  double t_in = 0, t_out = 0;
  if (disc > 0) {
    const double q = -(b + std::copysign(std::sqrt(disc), b));
    t_in = q / a2, t_out = cq / q;
    if (t_in > t_out) std::swap(t_in, t_out);
    if (t_in > 0 && t_in < 1) ts[static_cast<std::size_t>(nt++)] = t_in;
    if (t_out > 0 && t_out < 1) ts[static_cast<std::size_t>(nt++)] = t_out;
  }
  ts[static_cast<std::size_t>(nt)] = 1;
  const double r2 = r * r;
  for (int k = 0; k < nt; ++k) {
    const double t0 = ts[static_cast<std::size_t>(k)], t1 = ts[static_cast<std::size_t>(k + 1)];
    if (!(t1 > t0)) continue;
    const double ux = px + t0 * dx, uy = py + t0 * dy, wx = px + t1 * dx, wy = py + t1 * dy;
    const double tm = (t0 + t1) / 2;
    if (tm > t_in && tm < t_out) {  // straight piece u -> w inside the disc
      const double ex = wx - ux, ey = wy - uy;
      m.area += (ux * wy - uy * wx) / 2;
      if constexpr (Moments) {
        m.first(0) += ey / 2 * (ux * ux + ux * ex + ex * ex / 3);
        m.first(1) -= ex / 2 * (uy * uy + uy * ey + ey * ey / 3);
        m.second(0, 0) += ey / 3 * (ux * ux * ux + 1.5 * ux * ux * ex + ux * ex * ex + ex * ex * ex / 4);
        m.second(1, 1) -= ex / 3 * (uy * uy * uy + 1.5 * uy * uy * ey + uy * ey * ey + ey * ey * ey / 4);
        const double xy = ux * ux * uy + (ux * ux * ey + 2 * ux * ex * uy) / 2 + (2 * ux * ex * ey + ex * ex * uy) / 3 +
                          ex * ex * ey / 4;
        m.second(0, 1) += ey / 2 * xy;
      }
    } else {  // outside: the arc of radius r from direction u to direction w
      const double lu = std::hypot(ux, uy), lw = std::hypot(wx, wy);
      const double c0 = ux / lu, s0 = uy / lu, c1 = wx / lw, s1 = wy / lw;
      const double dth = std::atan2(c0 * s1 - s0 * c1, c0 * c1 + s0 * s1);
      m.area += r2 * dth / 2;
      if constexpr (Moments) {
        const double r3 = r2 * r, r4 = r2 * r2;
        m.first(0) += r3 / 2 * ((s1 - s1 * s1 * s1 / 3) - (s0 - s0 * s0 * s0 / 3));
        m.first(1) += r3 / 2 * ((-c1 + c1 * c1 * c1 / 3) - (-c0 + c0 * c0 * c0 / 3));
        // int cos^4 = 3 th/8 + sin 2th/4 + sin 4th/32, int sin^4 = 3 th/8 - sin 2th/4 + sin 4th/32
        const double h0 = s0 * c0 / 2, h1 = s1 * c1 / 2;                                  // sin 2th / 4
        const double q0 = s0 * c0 * (c0 * c0 - s0 * s0) / 8, q1 = s1 * c1 * (c1 * c1 - s1 * s1) / 8;  // sin 4th / 32
        m.second(0, 0) += r4 / 3 * (3 * dth / 8 + (h1 - h0) + (q1 - q0));
        m.second(1, 1) += r4 / 3 * (3 * dth / 8 - (h1 - h0) + (q1 - q0));
        m.second(0, 1) -= r4 / 8 * (c1 * c1 * c1 * c1 - c0 * c0 * c0 * c0);
      }
    }
  }
}

}  // namespace detail

/// Area of disc(c, R_h) /\ the polygon bounded by edges (directed, body on the left; any
/// number of rings). Exact for convex and non-convex simple polygons with holes: O(edges).
inline double halo_polygon_area(double cx, double cy, double R_h, const std::vector<plane_edge>& edges) {
  clipped_moments m;
  for (const plane_edge& e : edges) detail::add_edge_moments<false>(cx, cy, R_h, e, m);
  return std::max(0.0, m.area);
}

/// clipped_moments of disc(c, R_h) /\ the polygon bounded by edges, about c. Exact (closed
/// forms along each edge and arc), O(edges).
inline clipped_moments halo_polygon_moments(double cx, double cy, double R_h, const std::vector<plane_edge>& edges) {
  clipped_moments m;
  for (const plane_edge& e : edges) detail::add_edge_moments<true>(cx, cy, R_h, e, m);
  m.area = std::max(0.0, m.area);
  m.second(1, 0) = m.second(0, 1);
  return m;
}

}  // namespace beamdem
