// beamdem/packing/domain.hpp: the bodies particles are packed into.
//
//   box<Sp>        axis-aligned box [lo, hi]
//   cylinder<Sp>   3D: tablet of radius R, height h, axis z, centred at the origin, with an
//                  optional central hole of radius a = lambda R; 2D: disc (alias disc<S>)
//   prism<Sp, P>   3D: any Boost.Geometry polygon P (with holes) extruded over z in
//                  [-h/2, h/2] (shaped tablets); 2D: the polygon itself. Its own
//                  header, packing/prism.hpp (the one that includes Boost.Geometry)
//
// A Domain is a type with these members (x a point, R a radius, all in m):
//   volume()              volume (3D) or area (2D) of the body
//   distance(x)           clearance: signed distance to the boundary, > 0 inside. Exact
//                         inside the body, 1-Lipschitz everywhere (a point moved by s
//                         changes it by at most s), which the packer relies on.
//   wall(x)               {distance, normal}: the clearance and its gradient (unit, points
//                         into the body), i.e. the direction a wall pushes a particle
//   contains(x, R)        the sphere lies fully in the body: distance(x) >= R
//   bounds()              axis-aligned bounding box {lo, hi}
//   walls(x, reach, f)    calls f(wall_point) for every boundary surface (face, edge)
//                         closer to x than `reach`: a sphere in a corner touches several
//                         surfaces, and each pushes (the packer's wall forces)
//   segment_inside(a, b)  for a, b in the body: the straight segment stays in the body
//                         (does not cross a hole or a re-entrant notch); bonds use it
#pragma once

#include <beamdem/core/error.hpp>
#include <beamdem/core/space.hpp>


#include <algorithm>
#include <cmath>
#include <concepts>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

namespace beamdem {

template <Space Sp>
struct aabb {
  typename Sp::vector lo, hi;
};

template <Space Sp>
struct wall_point {
  typename Sp::scalar distance;  ///< clearance (m), > 0 inside
  typename Sp::vector normal;    ///< unit gradient of the clearance, into the body
};

/// The contract is written out in the file comment.
template <class T>
concept Domain = requires(const T& d, const typename T::space_type::vector& x, typename T::space_type::scalar R) {
  requires Space<typename T::space_type>;
  { d.volume() } -> std::convertible_to<typename T::space_type::scalar>;
  { d.distance(x) } -> std::convertible_to<typename T::space_type::scalar>;
  { d.wall(x) } -> std::same_as<wall_point<typename T::space_type>>;
  { d.contains(x, R) } -> std::same_as<bool>;
  { d.bounds() } -> std::same_as<aabb<typename T::space_type>>;
  { d.segment_inside(x, x) } -> std::same_as<bool>;
  d.walls(x, R, [](const wall_point<typename T::space_type>&) {});
};

namespace detail {

/// Distance from point p to segment [a, b] in the plane, and the closest point.
template <class S>
S segment_distance(S px, S py, S ax, S ay, S bx, S by, S& cx, S& cy) {
  const S ex = bx - ax, ey = by - ay;
  const S l2 = ex * ex + ey * ey;
  S t = l2 > S(0) ? ((px - ax) * ex + (py - ay) * ey) / l2 : S(0);
  t = std::clamp(t, S(0), S(1));
  cx = ax + t * ex;
  cy = ay + t * ey;
  return std::hypot(px - cx, py - cy);
}

/// Segments [p, q] and [a, b] cross (share a point other than by collinear touching).
template <class S>
bool segments_cross(S px, S py, S qx, S qy, S ax, S ay, S bx, S by) {
  auto orient = [](S ux, S uy, S vx, S vy, S wx, S wy) { return (vx - ux) * (wy - uy) - (vy - uy) * (wx - ux); };
  const S d1 = orient(ax, ay, bx, by, px, py), d2 = orient(ax, ay, bx, by, qx, qy);
  const S d3 = orient(px, py, qx, qy, ax, ay), d4 = orient(px, py, qx, qy, bx, by);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

/// Squared distance from the origin to segment [a, b] in the plane.
template <class S>
S origin_segment_distance2(S ax, S ay, S bx, S by) {
  S cx, cy;
  segment_distance(S(0), S(0), ax, ay, bx, by, cx, cy);
  return cx * cx + cy * cy;
}

}  // namespace detail

// ------------------------------------------------------------------------------ box

template <Space Sp>
class box {
public:
  using space_type = Sp;
  using S = typename Sp::scalar;
  using vector = typename Sp::vector;
  static constexpr int D = Sp::dim;

  box(const vector& lo, const vector& hi) : lo_(lo), hi_(hi) {
    for (int d = 0; d < D; ++d)
      if (!(hi(d) > lo(d)) || !std::isfinite(double(lo(d))) || !std::isfinite(double(hi(d))))
        detail::fail("box: upper corner coordinate ", d, " = ", hi(d), " must be finite and > lower corner ", lo(d));
  }

  S volume() const { return (hi_ - lo_).prod(); }
  S distance(const vector& x) const { return wall(x).distance; }
  wall_point<Sp> wall(const vector& x) const {
    wall_point<Sp> w{std::numeric_limits<S>::max(), vector::Zero()};
    int best = 0;
    S sign = S(1);
    for (int d = 0; d < D; ++d) {
      const S a = x(d) - lo_(d), b = hi_(d) - x(d);
      if (a < w.distance) w.distance = a, best = d, sign = S(1);
      if (b < w.distance) w.distance = b, best = d, sign = S(-1);
    }
    w.normal(best) = sign;
    return w;
  }
  template <class F>
  void walls(const vector& x, S reach, F&& f) const {
    for (int d = 0; d < D; ++d) {
      vector n = vector::Zero();
      n(d) = S(1);
      if (x(d) - lo_(d) < reach) f(wall_point<Sp>{x(d) - lo_(d), n});
      if (hi_(d) - x(d) < reach) f(wall_point<Sp>{hi_(d) - x(d), -n});
    }
  }
  bool contains(const vector& x, S R) const { return distance(x) >= R; }
  aabb<Sp> bounds() const { return {lo_, hi_}; }
  bool segment_inside(const vector&, const vector&) const { return true; }  // convex

private:
  vector lo_, hi_;
};

// ------------------------------------------------------------------------- cylinder

/// 3D: tablet x^2 + y^2 <= R^2, |z| <= h/2, minus the hole x^2 + y^2 < a^2 (a = lambda R).
/// 2D: the disc (annulus) of the same radii.
template <Space Sp>
class cylinder {
public:
  using space_type = Sp;
  using S = typename Sp::scalar;
  using vector = typename Sp::vector;
  static constexpr int D = Sp::dim;

  /// 3D tablet: radius R, height h, hole ratio lambda in [0, 1).
  cylinder(S R, S h, S lambda = S(0))
    requires(D == 3)
      : R_(R), h_(h), lambda_(lambda) {
    require_positive("cylinder height h", h);
    check();
  }
  /// 2D disc: radius R, hole ratio lambda in [0, 1).
  explicit cylinder(S R, S lambda = S(0))
    requires(D == 2)
      : R_(R), h_(S(1)), lambda_(lambda) {
    check();
  }

  S radius() const { return R_; }
  S height() const { return h_; }  ///< 1 in 2D
  S lambda() const { return lambda_; }
  S hole_radius() const { return a_; }

  S volume() const {
    const S area = std::numbers::pi_v<S> * (R_ * R_ - a_ * a_);
    return D == 3 ? area * h_ : area;
  }
  S distance(const vector& x) const {
    const S r = std::hypot(x(0), x(1));
    S d = R_ - r;
    if (a_ > S(0)) d = std::min(d, r - a_);
    if constexpr (D == 3) d = std::min({d, x(2) + h_ / 2, h_ / 2 - x(2)});
    return d;
  }
  wall_point<Sp> wall(const vector& x) const {
    const S r = std::hypot(x(0), x(1));
    vector e = vector::Zero();  // radial unit vector
    if (r > S(0)) {
      e(0) = x(0) / r;
      e(1) = x(1) / r;
    } else {
      e(0) = S(1);
    }
    wall_point<Sp> w{R_ - r, -e};
    if (a_ > S(0) && r - a_ < w.distance) w = {r - a_, e};
    if constexpr (D == 3) {
      if (x(2) + h_ / 2 < w.distance) w = {x(2) + h_ / 2, vector(S(0), S(0), S(1))};
      if (h_ / 2 - x(2) < w.distance) w = {h_ / 2 - x(2), vector(S(0), S(0), S(-1))};
    }
    return w;
  }
  template <class F>
  void walls(const vector& x, S reach, F&& f) const {
    const S r = std::hypot(x(0), x(1));
    vector e = vector::Zero();
    if (r > S(0)) e(0) = x(0) / r, e(1) = x(1) / r;
    else e(0) = S(1);
    if (R_ - r < reach) f(wall_point<Sp>{R_ - r, -e});
    if (a_ > S(0) && r - a_ < reach) f(wall_point<Sp>{r - a_, e});
    if constexpr (D == 3) {
      if (x(2) + h_ / 2 < reach) f(wall_point<Sp>{x(2) + h_ / 2, vector(S(0), S(0), S(1))});
      if (h_ / 2 - x(2) < reach) f(wall_point<Sp>{h_ / 2 - x(2), vector(S(0), S(0), S(-1))});
    }
  }
  bool contains(const vector& x, S R) const { return distance(x) >= R; }
  aabb<Sp> bounds() const {
    vector lo, hi;
    lo(0) = lo(1) = -R_;
    hi(0) = hi(1) = R_;
    if constexpr (D == 3) lo(2) = -h_ / 2, hi(2) = h_ / 2;
    return {lo, hi};
  }
  /// The body minus the hole is convex outside the hole: only the hole can cut a segment.
  bool segment_inside(const vector& a, const vector& b) const {
    if (a_ == S(0)) return true;
    return detail::origin_segment_distance2(a(0), a(1), b(0), b(1)) >= a_ * a_;
  }

private:
  void check() {
    require_positive("cylinder radius R", R_);
    require_in_half_open("hole ratio lambda = a / R", lambda_, S(0), S(1));
    a_ = lambda_ * R_;
  }
  S R_, h_, lambda_, a_ = S(0);
};

template <std::floating_point S>
using disc = cylinder<space<2, S>>;

/// Declared here for the bodies that name it (stress/halo_clip.hpp); defined, with its
/// default polygon type, in packing/prism.hpp.
template <Space Sp, class Polygon>
class prism;

}  // namespace beamdem
