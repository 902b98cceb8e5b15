// beamdem/analytic/halo_average.hpp: a closed-form plane stress field seen through a
// halo: its mean over the intersection of a halo disc (centre c, radius R_h) with the body
// (disc of radius R minus a concentric hole of radius a >= 0), halo_average(), and the
// boundary-corrected (local linear) estimate at c, halo_linear(), by nested adaptive
// Gauss-Kronrod quadrature in polar coordinates about c. They are the "analytic solution
// seen through the same estimator" references that separate a halo's smoothing bias from
// the discreteness error of a DEM stress estimate (docs/model-stress.md).
#pragma once

#include <beamdem/analytic/plane_stress.hpp>
#include <beamdem/core/error.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <numbers>
#include <utility>
#include <vector>

namespace beamdem::analytic {

namespace detail {

// ---------------------------------------------------------------------------------------
// Adaptive Gauss-Kronrod (7, 15) quadrature for scalar or plane_stress values.

inline constexpr std::array<double, 8> gk15_x = {
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.0};
inline constexpr std::array<double, 8> gk15_w = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
inline constexpr std::array<double, 4> g7_w = {0.129484966168869693270611432679082,
                                               0.279705391489276667901467771423780,
                                               0.381830050505118944950369775488975,
                                               0.417959183673469387755102040816327};

template <class V>
auto magnitude(const V& v) {
  if constexpr (std::floating_point<V>)
    return std::abs(v);
  else
    return v.max_abs();
}

/// One Gauss-Kronrod (7, 15) panel on [a, b]: the Kronrod value and |Kronrod - Gauss|.
template <class S, class V, class F>
std::pair<V, S> gk15_panel(const F& f, S a, S b) {
  const S m = S(0.5) * (a + b), hl = S(0.5) * (b - a);
  V kron = V{}, gauss = V{};
  for (int i = 0; i < 8; ++i) {
    const S xi = static_cast<S>(gk15_x[static_cast<std::size_t>(i)]) * hl;
    const S wk = static_cast<S>(gk15_w[static_cast<std::size_t>(i)]);
    if (i == 7) {
      const V v = f(m);
      kron += wk * v;
      gauss += static_cast<S>(g7_w[3]) * v;
    } else {
      const V v = f(m - xi) + f(m + xi);
      kron += wk * v;
      if (i % 2 == 1) gauss += static_cast<S>(g7_w[static_cast<std::size_t>(i / 2)]) * v;
    }
  }
  kron = hl * kron;
  gauss = hl * gauss;
  return {kron, static_cast<S>(magnitude(kron - gauss))};
}

/// Integral of f over [a, b] to absolute accuracy ~abs_tol: globally adaptive (the panel
/// with the largest error estimate is bisected next, as QUADPACK's QAG), so integrable end
/// singularities (log, 1/sqrt) converge; at most max_panels panels.
template <class S, class V, class F>
V integrate_gk(const F& f, S a, S b, S abs_tol, int max_panels = 400) {
  struct panel {
    S a, b;
    V v;
    S err;
  };
  std::vector<panel> heap;
  auto less = [](const panel& x, const panel& y) { return x.err < y.err; };
  {
    auto [v, e] = gk15_panel<S, V>(f, a, b);
    heap.push_back({a, b, v, e});
  }
  S total_err = heap.front().err;
  while (total_err > abs_tol && static_cast<int>(heap.size()) < max_panels) {
    std::pop_heap(heap.begin(), heap.end(), less);
    const panel p = heap.back();
    heap.pop_back();
    const S m = S(0.5) * (p.a + p.b);
    if (!(m > p.a && m < p.b)) {  // cannot split further in this precision
      heap.push_back(p);
      std::push_heap(heap.begin(), heap.end(), less);
      break;
    }
    auto [v1, e1] = gk15_panel<S, V>(f, p.a, m);
    auto [v2, e2] = gk15_panel<S, V>(f, m, p.b);
    heap.push_back({p.a, m, v1, e1});
    std::push_heap(heap.begin(), heap.end(), less);
    heap.push_back({m, p.b, v2, e2});
    std::push_heap(heap.begin(), heap.end(), less);
    total_err = S(0);
    for (const panel& q : heap) total_err += q.err;
  }
  V total = V{};
  for (const panel& q : heap) total += q.v;
  return total;
}

/// Angles phi (in (-pi, pi]) where the circle (c, r1) meets the circle (0, r2).
template <class S>
void circle_crossings(S cx, S cy, S r1, S r2, std::vector<S>& out) {
  const S d = std::hypot(cx, cy);
  if (!(d > S(0)) || !(r2 > S(0))) return;
  // |c + r1 e|^2 = r2^2  <=>  c.e = (r2^2 - d^2 - r1^2) / (2 r1) = d cos(phi - phi_c)
  const S m = (r2 * r2 - d * d - r1 * r1) / (S(2) * r1 * d);
  if (m < S(-1) || m > S(1)) return;
  const S phc = std::atan2(cy, cx), da = std::acos(m);
  out.push_back(phc + da);
  out.push_back(phc - da);
}

/// Running integral of (sigma / stress_scale, 1) over part of a halo: both dimensionless
/// per unit area, so one max-norm serves the error estimate.
template <class S>
struct halo_sum {
  plane_stress<S> s;
  S area{0};
  halo_sum& operator+=(const halo_sum& o) { return s += o.s, area += o.area, *this; }
  friend halo_sum operator+(halo_sum x, const halo_sum& y) { return x += y; }
  friend halo_sum operator-(const halo_sum& x, const halo_sum& y) { return {x.s - y.s, x.area - y.area}; }
  friend halo_sum operator*(S k, const halo_sum& x) { return {k * x.s, k * x.area}; }
  S max_abs() const { return std::max(s.max_abs(), std::abs(area)); }
};

}  // namespace detail

/// Body of the reference problems: disc of radius R [m] minus a concentric hole of radius
/// a [m] (a = 0: no hole).
template <std::floating_point S>
struct disc_body {
  S R;
  S a = S(0);
};

/// Mean stress over a clipped halo and the area it was taken over.
template <std::floating_point S>
struct halo_mean {
  plane_stress<S> stress;  ///< (1 / area) * integral of sigma over the clipped halo [field units]
  S area;                  ///< area of (halo disc) /\ (body) [m^2]
};

namespace detail {

/// Running integral, over part of a halo, of what the boundary-corrected (local linear)
/// estimate needs: sigma, sigma xi, sigma eta and the area moments 1, xi, eta, xi^2,
/// xi eta, eta^2, with (xi, eta) = (x - c) / R_h and sigma in units of stress_scale.
template <class S>
struct halo_moment_sum {
  plane_stress<S> s, sx, sy;
  S m0{0}, mx{0}, my{0}, qxx{0}, qxy{0}, qyy{0};
  halo_moment_sum& operator+=(const halo_moment_sum& o) {
    s += o.s, sx += o.sx, sy += o.sy;
    m0 += o.m0, mx += o.mx, my += o.my, qxx += o.qxx, qxy += o.qxy, qyy += o.qyy;
    return *this;
  }
  friend halo_moment_sum operator+(halo_moment_sum x, const halo_moment_sum& y) { return x += y; }
  friend halo_moment_sum operator*(S k, halo_moment_sum x) {
    x.s = k * x.s, x.sx = k * x.sx, x.sy = k * x.sy;
    x.m0 *= k, x.mx *= k, x.my *= k, x.qxx *= k, x.qxy *= k, x.qyy *= k;
    return x;
  }
  friend halo_moment_sum operator-(const halo_moment_sum& x, const halo_moment_sum& y) { return x + S(-1) * y; }
  S max_abs() const {
    return std::max({s.max_abs(), sx.max_abs(), sy.max_abs(), std::abs(m0), std::abs(mx), std::abs(my), std::abs(qxx),
                     std::abs(qxy), std::abs(qyy)});
  }
};

/// Integral over the intersection of the halo disc (centre (cx, cy), radius R_h) with
/// `body` of `value(rho, ex, ey)`, which returns the accumulator of the point
/// c + rho (ex, ey) already multiplied by the polar weight rho. Quadrature: polar about
/// the centre, angles split where the halo circle meets the rim or the hole, at the
/// hole's tangent directions and at the load points (+-R, 0); adaptive Gauss-Kronrod in
/// angle and in radius, to absolute accuracy ~abs_tol on the accumulator's max-norm.
template <class S, class Acc, class Value>
Acc halo_integrate(const Value& value, disc_body<S> body, S cx, S cy, S R_h, S abs_tol, const char* who) {
  if (!(body.R > S(0)) || !std::isfinite(static_cast<double>(body.R)))
    beamdem::detail::fail(who, ": body radius R = ", body.R, " must be finite and > 0");
  if (!(body.a >= S(0) && body.a < body.R))
    beamdem::detail::fail(who, ": hole radius a = ", body.a, " must lie in [0, R = ", body.R, ")");
  if (!(R_h > S(0)) || !std::isfinite(static_cast<double>(R_h)))
    beamdem::detail::fail(who, ": halo radius R_h = ", R_h, " must be finite and > 0");
  const S dc = std::hypot(cx, cy);
  if (!(dc <= body.R)) beamdem::detail::fail(who, ": halo centre at r = ", dc, " lies outside the body radius R = ", body.R);

  const S pi = std::numbers::pi_v<S>;
  const S R = body.R, a = body.a;
  // Admissible radial intervals along the ray of direction phi.
  auto intervals = [&](S phi, std::array<S, 4>& iv) -> int {
    const S ex = std::cos(phi), ey = std::sin(phi);
    const S ce = cx * ex + cy * ey;
    const S disc_out = std::max(S(0), ce * ce + R * R - dc * dc);
    const S r_out = std::max(S(0), -ce + std::sqrt(disc_out));
    const S top = std::min(R_h, r_out);
    if (a > S(0)) {
      const S d = ce * ce - (dc * dc - a * a);
      if (d > S(0)) {
        const S sq = std::sqrt(d);
        const S r1 = std::max(S(0), -ce - sq), r2 = -ce + sq;
        if (r2 > S(0) && r1 < top) {
          int n = 0;
          if (r1 > S(0)) iv[n++] = S(0), iv[n++] = r1;
          if (r2 < top) iv[n++] = r2, iv[n++] = top;
          return n / 2;
        }
      }
    }
    iv[0] = S(0), iv[1] = top;
    return 1;
  };
  auto ray = [&](S phi) -> Acc {
    std::array<S, 4> iv{};
    const int n = intervals(phi, iv);
    const S ex = std::cos(phi), ey = std::sin(phi);
    Acc total{};
    for (int k = 0; k < n; ++k) {
      const S lo = iv[static_cast<std::size_t>(2 * k)], hi = iv[static_cast<std::size_t>(2 * k + 1)];
      if (!(hi > lo)) continue;
      auto g = [&](S rho) -> Acc { return value(rho, ex, ey); };
      total += integrate_gk<S, Acc>(g, lo, hi, S(0.05) * abs_tol / (S(2) * pi), 200);
    }
    return total;
  };

  std::vector<S> cuts;
  circle_crossings(cx, cy, R_h, R, cuts);
  if (a > S(0)) {
    circle_crossings(cx, cy, R_h, a, cuts);
    if (dc > a) {  // tangent directions to the hole
      const S phc = std::atan2(-cy, -cx), da = std::asin(a / dc);
      cuts.push_back(phc + da);
      cuts.push_back(phc - da);
    }
  }
  for (const S xl : {R, -R}) {  // load points: the inner integrand diverges (log) on that ray
    const S lx = xl - cx, ly = -cy;
    if (std::hypot(lx, ly) > S(0)) cuts.push_back(std::atan2(ly, lx));
  }
  // Map to [phi0, phi0 + 2 pi) and sort.
  const S phi0 = -pi;
  for (S& c : cuts) {
    c = std::fmod(c - phi0, S(2) * pi);
    if (c < S(0)) c += S(2) * pi;
    c += phi0;
  }
  cuts.push_back(phi0);
  cuts.push_back(phi0 + S(2) * pi);
  std::sort(cuts.begin(), cuts.end());
  Acc total{};
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
    if (cuts[i + 1] > cuts[i]) total += integrate_gk<S, Acc>(ray, cuts[i], cuts[i + 1], S(0.5) * abs_tol / S(cuts.size()), 400);
  return total;
}

inline void check_halo_scales(const char* who, double stress_scale, double rel_tol) {
  if (!(stress_scale > 0) || !std::isfinite(stress_scale))
    beamdem::detail::fail(who, ": stress_scale = ", stress_scale, " must be finite and > 0");
  if (!(rel_tol > 0) || !(rel_tol < 1)) beamdem::detail::fail(who, ": rel_tol = ", rel_tol, " must lie in (0, 1)");
}

}  // namespace detail

/// Average of `field(x, y) -> plane_stress<S>` over the intersection of the halo disc
/// (centre (cx, cy), radius R_h) with `body` (detail::halo_integrate has the quadrature).
/// `stress_scale` [field units] sets the absolute accuracy: rel_tol * stress_scale on the mean.
/// The 1/r singularity of a point load on the rim is integrable and handled (less tightly).
template <std::floating_point S, class Field>
halo_mean<S> halo_average(const Field& field, disc_body<S> body, S cx, S cy, S R_h, S stress_scale,
                          S rel_tol = S(1e-10)) {
  const char* who = "analytic::halo_average";
  detail::check_halo_scales(who, double(stress_scale), double(rel_tol));
  const S tol = rel_tol * std::numbers::pi_v<S> * std::min(R_h, body.R) * std::min(R_h, body.R);
  using acc = detail::halo_sum<S>;  // integrates sigma / stress_scale and 1
  auto value = [&](S rho, S ex, S ey) -> acc { return {(rho / stress_scale) * field(cx + rho * ex, cy + rho * ey), rho}; };
  const acc total = detail::halo_integrate<S, acc>(value, body, cx, cy, R_h, tol, who);
  if (!(total.area > S(0))) beamdem::detail::fail(who, ": the clipped halo has zero area");
  return {(stress_scale / total.area) * total.s, total.area};
}

/// The boundary-corrected (local linear) halo estimate of `field` at the halo centre c:
/// the value s0 at c of the linear field s0 + g . (x - c) whose zeroth and first moments
/// over the clipped halo equal those of `field` (docs/model-stress.md, "Boundary-corrected
/// halo"). Where the halo lies inside the body it equals halo_average(); where it is
/// clipped it removes the first-order bias of the mean, which belongs to the clipped
/// halo's centroid rather than to c. Same quadrature and accuracy as halo_average().
template <std::floating_point S, class Field>
halo_mean<S> halo_linear(const Field& field, disc_body<S> body, S cx, S cy, S R_h, S stress_scale,
                         S rel_tol = S(1e-10)) {
  const char* who = "analytic::halo_linear";
  detail::check_halo_scales(who, double(stress_scale), double(rel_tol));
  const S tol = rel_tol * std::numbers::pi_v<S>;  // moments in units of R_h^2
  using acc = detail::halo_moment_sum<S>;
  auto value = [&](S rho, S ex, S ey) -> acc {
    const S w = rho / (R_h * R_h), xi = rho * ex / R_h, eta = rho * ey / R_h;
    const plane_stress<S> s = (w / stress_scale) * field(cx + rho * ex, cy + rho * ey);
    acc r;
    r.s = s, r.sx = xi * s, r.sy = eta * s;
    r.m0 = w, r.mx = w * xi, r.my = w * eta, r.qxx = w * xi * xi, r.qxy = w * xi * eta, r.qyy = w * eta * eta;
    return r;
  };
  const acc t = detail::halo_integrate<S, acc>(value, body, cx, cy, R_h, tol, who);
  if (!(t.m0 > S(0))) beamdem::detail::fail(who, ": the clipped halo has zero area");
  Eigen::Matrix<S, 3, 3> A;
  A << t.m0, t.mx, t.my, t.mx, t.qxx, t.qxy, t.my, t.qxy, t.qyy;
  Eigen::Matrix<S, 3, 3> rhs;
  rhs << t.s.xx, t.s.yy, t.s.xy, t.sx.xx, t.sx.yy, t.sx.xy, t.sy.xx, t.sy.yy, t.sy.xy;
  const Eigen::Matrix<S, 3, 3> sol = A.ldlt().solve(rhs);
  return {plane_stress<S>{stress_scale * sol(0, 0), stress_scale * sol(0, 1), stress_scale * sol(0, 2)}, t.m0 * R_h * R_h};
}

}  // namespace beamdem::analytic
