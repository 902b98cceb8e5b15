// beamdem/stress/halo_clip.hpp: halo_clip<Body>, the customisation point that clips a
// halo to the body it reads (docs/model-stress.md, "Clipping to the body").
//
// The halo at c is the cylinder disc(c, R_h) x [c_z - h_h/2, c_z + h_h/2] (2D: the disc);
// its volume in a body that is a prism over its cross-section (every shipped Domain is) is
//
//   V(c) = A(c) * H(c)        (2D: A(c) * t, t the body thickness)
//   A(c) = area of disc(c, R_h) /\ cross-section          (halo_clip<Body>::area)
//   H(c) = min(c_z + h_h/2, z_hi) - max(c_z - h_h/2, z_lo)  (z extent from bounds())
//
// halo_clip<Body> gives A and the area moments about c for one body type, in the manner
// of a Boost.Geometry strategy: halo_estimator<Sp, Body> picks it by the body's type. A
// specialisation has
//
//   explicit halo_clip(const Body&)                 (copies what it needs)
//   double area(double cx, double cy, double r)      A (m^2) of disc((cx, cy), r) /\ section
//   clipped_moments moments(double cx, double cy, double r)
//                                                    area, first and second area moments
//                                                    about (cx, cy) (m^2, m^3, m^4)
//
// Shipped, all exact closed forms for the area:
//   cylinder<Sp>   annulus a <= r <= R: circle-circle lenses (moments by quadrature)
//   box<Sp>        rectangle [lo, hi] in x, y: Green's theorem over its four edges
//   prism<Sp, P>   the polygon, holes included: Green's theorem over every ring's edges
#pragma once

#include <beamdem/core/space.hpp>
#include <beamdem/packing/domain.hpp>
#include <beamdem/stress/halo_geometry.hpp>

#include <vector>

namespace beamdem {

namespace detail {
template <class>
inline constexpr bool halo_clip_missing = false;
}  // namespace detail

/// Primary template: no clipping is known for Body.
template <class Body>
struct halo_clip {
  static_assert(detail::halo_clip_missing<Body>,
                "beamdem::halo_clip: no halo clipping for this body type; specialise halo_clip<Body> with "
                "area(cx, cy, r) and moments(cx, cy, r) (stress/halo_clip.hpp)");
};

/// Tablet (disc) with an optional hole: the annulus a <= r <= R.
template <Space Sp>
struct halo_clip<cylinder<Sp>> {
  explicit halo_clip(const cylinder<Sp>& b) : R(double(b.radius())), a(double(b.hole_radius())) {}
  double area(double cx, double cy, double r) const { return halo_clipped_area(cx, cy, r, R, a); }
  clipped_moments moments(double cx, double cy, double r) const { return halo_clipped_moments(cx, cy, r, R, a); }
  double R, a;
};

/// Box: the rectangle [lo_x, hi_x] x [lo_y, hi_y].
template <Space Sp>
struct halo_clip<box<Sp>> {
  explicit halo_clip(const box<Sp>& b) {
    const auto bb = b.bounds();
    const double x0 = double(bb.lo(0)), y0 = double(bb.lo(1)), x1 = double(bb.hi(0)), y1 = double(bb.hi(1));
    edges = {{x0, y0, x1, y0}, {x1, y0, x1, y1}, {x1, y1, x0, y1}, {x0, y1, x0, y0}};  // counter-clockwise
  }
  double area(double cx, double cy, double r) const { return halo_polygon_area(cx, cy, r, edges); }
  clipped_moments moments(double cx, double cy, double r) const { return halo_polygon_moments(cx, cy, r, edges); }
  std::vector<plane_edge> edges;
};

/// Prism of a Boost.Geometry polygon: the polygon with its holes.
template <Space Sp, class Polygon>
struct halo_clip<prism<Sp, Polygon>> {
  explicit halo_clip(const prism<Sp, Polygon>& b) {
    b.for_each_edge([&](auto ax, auto ay, auto bx, auto by) {
      edges.push_back({double(ax), double(ay), double(bx), double(by)});
    });
  }
  double area(double cx, double cy, double r) const { return halo_polygon_area(cx, cy, r, edges); }
  clipped_moments moments(double cx, double cy, double r) const { return halo_polygon_moments(cx, cy, r, edges); }
  std::vector<plane_edge> edges;
};

/// A(c) of the file comment for any body with a halo_clip: the area (m^2) of
/// disc((cx, cy), R_h) /\ the body's cross-section. Builds the clip on each call; an
/// estimator keeps one.
template <Domain Body>
double halo_clipped_area(const Body& body, double cx, double cy, double R_h) {
  return halo_clip<Body>(body).area(cx, cy, R_h);
}

}  // namespace beamdem
