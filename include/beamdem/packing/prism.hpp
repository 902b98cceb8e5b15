// beamdem/packing/prism.hpp: a body of any polygon, the Domain prism<Sp, P> of
// packing/domain.hpp (whose comment states what a Domain provides): in 3D the polygon
// extruded over |z| <= h/2 (shaped tablets), in 2D the polygon itself. The one header
// of the library that includes Boost.Geometry (its parse costs about 0.3 GB of compiler
// memory: docs/build-cost.md), so that boxes and cylinders do not pay for it.
#pragma once

#include <beamdem/core/error.hpp>
#include <beamdem/core/space.hpp>
#include <beamdem/packing/domain.hpp>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

namespace beamdem {

/// Boost.Geometry polygon (clockwise outer ring, counter-clockwise holes, closed: the
/// Boost default; the orientation is not relied upon) in the xy plane, in m.
template <class S = double>
using polygon = boost::geometry::model::polygon<boost::geometry::model::d2::point_xy<S>>;

/// 3D: the polygon extruded over |z| <= h/2. 2D: the polygon.
/// Cost: distance() is O(number of polygon edges); the packer calls it only for
/// particles near a wall.
template <Space Sp, class Polygon = polygon<double>>
class prism {
public:
  using space_type = Sp;
  using S = typename Sp::scalar;
  using vector = typename Sp::vector;
  static constexpr int D = Sp::dim;

  prism(const Polygon& poly, S h)
    requires(D == 3)
      : h_(h) {
    require_positive("prism height h", h);
    init(poly);
  }
  explicit prism(const Polygon& poly)
    requires(D == 2)
      : h_(S(1)) {
    init(poly);
  }

  S height() const { return h_; }
  S area() const { return area_; }
  S volume() const { return D == 3 ? area_ * h_ : area_; }
  S distance(const vector& x) const { return wall(x).distance; }
  wall_point<Sp> wall(const vector& x) const {
    const S px = x(0), py = x(1);
    S best = std::numeric_limits<S>::max(), bx = 0, by = 0;
    std::size_t bk = 0;
    for (std::size_t k = 0; k < ax_.size(); ++k) {
      S cx, cy;
      const S dk = detail::segment_distance(px, py, ax_[k], ay_[k], bx_[k], by_[k], cx, cy);
      if (dk < best) best = dk, bx = cx, by = cy, bk = k;
    }
    const bool in = inside_xy(px, py);
    vector n = vector::Zero();
    if (best > S(0)) {
      n(0) = (px - bx) / best;
      n(1) = (py - by) / best;
      if (!in) n = -n;
    } else {  // on the edge: its normal, pointing to the inside side
      const S ex = bx_[bk] - ax_[bk], ey = by_[bk] - ay_[bk], l = std::hypot(ex, ey);
      n(0) = -ey / l;
      n(1) = ex / l;
      if (!inside_xy(px + n(0) * l * S(1e-6), py + n(1) * l * S(1e-6))) n = -n;
    }
    wall_point<Sp> w{in ? best : -best, n};
    if constexpr (D == 3) {
      if (x(2) + h_ / 2 < w.distance) w = {x(2) + h_ / 2, vector(S(0), S(0), S(1))};
      if (h_ / 2 - x(2) < w.distance) w = {h_ / 2 - x(2), vector(S(0), S(0), S(-1))};
    }
    return w;
  }
  /// Every edge within reach (signed by the edge's inward normal), and the z faces.
  template <class F>
  void walls(const vector& x, S reach, F&& f) const {
    for (std::size_t k = 0; k < ax_.size(); ++k) {
      S cx, cy;
      const S dk = detail::segment_distance(x(0), x(1), ax_[k], ay_[k], bx_[k], by_[k], cx, cy);
      if (dk >= reach) continue;
      vector n = vector::Zero();
      const S side = (x(0) - cx) * nx_[k] + (x(1) - cy) * ny_[k];
      if (dk > S(0) && side != S(0)) {
        n(0) = (x(0) - cx) / dk, n(1) = (x(1) - cy) / dk;
        if (side < S(0)) n = -n;  // centre beyond this edge
      } else {
        n(0) = nx_[k], n(1) = ny_[k];
      }
      f(wall_point<Sp>{side < S(0) ? -dk : dk, n});
    }
    if constexpr (D == 3) {
      if (x(2) + h_ / 2 < reach) f(wall_point<Sp>{x(2) + h_ / 2, vector(S(0), S(0), S(1))});
      if (h_ / 2 - x(2) < reach) f(wall_point<Sp>{h_ / 2 - x(2), vector(S(0), S(0), S(-1))});
    }
  }
  bool contains(const vector& x, S R) const { return distance(x) >= R; }
  aabb<Sp> bounds() const { return {lo_, hi_}; }
  /// Calls f(ax, ay, bx, by) for every edge of every ring (m), directed with the body on
  /// its left (outer ring counter-clockwise, holes clockwise) whatever the polygon's own
  /// orientation: the boundary as Green's theorem wants it (stress/halo_clip.hpp).
  template <class F>
  void for_each_edge(F&& f) const {
    for (std::size_t k = 0; k < ax_.size(); ++k) {
      // the left normal of a -> b is (-ey, ex); the inward normal decides the direction
      const S left = -(by_[k] - ay_[k]) * nx_[k] + (bx_[k] - ax_[k]) * ny_[k];
      if (left >= S(0)) f(ax_[k], ay_[k], bx_[k], by_[k]);
      else f(bx_[k], by_[k], ax_[k], ay_[k]);
    }
  }
  bool segment_inside(const vector& a, const vector& b) const {
    for (std::size_t k = 0; k < ax_.size(); ++k)
      if (detail::segments_cross(a(0), a(1), b(0), b(1), ax_[k], ay_[k], bx_[k], by_[k])) return false;
    return inside_xy((a(0) + b(0)) / 2, (a(1) + b(1)) / 2);
  }

private:
  // Even-odd crossing number over every ring: inside the outer ring and outside the holes.
  bool inside_xy(S px, S py) const {
    bool in = false;
    for (std::size_t k = 0; k < ax_.size(); ++k) {
      const S ay = ay_[k], by = by_[k];
      if ((ay > py) != (by > py)) {
        const S xc = ax_[k] + (py - ay) / (by - ay) * (bx_[k] - ax_[k]);
        if (px < xc) in = !in;
      }
    }
    return in;
  }
  template <class Ring>
  S add_ring(const Ring& ring) {
    namespace bg = boost::geometry;
    std::vector<std::pair<S, S>> pts;
    for (const auto& p : ring) pts.emplace_back(S(bg::get<0>(p)), S(bg::get<1>(p)));
    if (pts.size() >= 2 && pts.front() == pts.back()) pts.pop_back();  // closed ring
    if (pts.size() < 3) detail::fail("prism: a polygon ring has ", pts.size(), " distinct points; it needs >= 3");
    S twice_area = 0;
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const auto& p = pts[k];
      const auto& q = pts[(k + 1) % pts.size()];
      ax_.push_back(p.first), ay_.push_back(p.second), bx_.push_back(q.first), by_.push_back(q.second);
      twice_area += p.first * q.second - q.first * p.second;
    }
    return std::abs(twice_area) / 2;
  }
  void init(const Polygon& poly) {
    namespace bg = boost::geometry;
    std::string why;
    if (!bg::is_valid(poly, why)) {
      Polygon fixed = poly;
      bg::correct(fixed);
      if (!bg::is_valid(fixed, why)) detail::fail("prism: the polygon is not valid (Boost.Geometry: ", why, ")");
    }
    area_ = add_ring(bg::exterior_ring(poly));
    const std::size_t outer = ax_.size();
    for (const auto& hole : bg::interior_rings(poly)) area_ -= add_ring(hole);
    require_positive("prism polygon area", area_);
    lo_ = vector::Zero(), hi_ = vector::Zero();
    lo_(0) = *std::min_element(ax_.begin(), ax_.begin() + outer);
    hi_(0) = *std::max_element(ax_.begin(), ax_.begin() + outer);
    lo_(1) = *std::min_element(ay_.begin(), ay_.begin() + outer);
    hi_(1) = *std::max_element(ay_.begin(), ay_.begin() + outer);
    if constexpr (D == 3) lo_(2) = -h_ / 2, hi_(2) = h_ / 2;
    for (std::size_t k = 0; k < ax_.size(); ++k) {  // inward unit normals of the edges
      const S ex = bx_[k] - ax_[k], ey = by_[k] - ay_[k], l = std::hypot(ex, ey);
      S nx = -ey / l, ny = ex / l;
      const S mx = (ax_[k] + bx_[k]) / 2, my = (ay_[k] + by_[k]) / 2, eps = l * S(1e-4);
      if (!inside_xy(mx + nx * eps, my + ny * eps)) nx = -nx, ny = -ny;
      nx_.push_back(nx), ny_.push_back(ny);
    }
  }

  S h_, area_ = 0;
  std::vector<S> ax_, ay_, bx_, by_;  ///< every ring edge [a, b]
  std::vector<S> nx_, ny_;            ///< inward unit normal of each edge
  vector lo_, hi_;
};

/// Appends a closed regular n-gon inscribed in the circle (cx, cy, r) to a ring, for
/// polygons with round parts: append_circle(p.outer(), 0., 0., R, 256, true) for a
/// clockwise outer ring, append_circle(p.inners().emplace_back(), ..., false) for a hole.
template <class Ring, class S>
void append_circle(Ring& ring, S cx, S cy, S r, int n, bool clockwise) {
  using P = typename Ring::value_type;
  const std::size_t first = ring.size();
  for (int k = 0; k < n; ++k) {
    const S t = S(2) * std::numbers::pi_v<S> * S(clockwise ? n - k : k) / S(n);
    ring.push_back(P(cx + r * std::cos(t), cy + r * std::sin(t)));
  }
  ring.push_back(ring[first]);  // closed, as Boost.Geometry's default polygon expects
}

}  // namespace beamdem
