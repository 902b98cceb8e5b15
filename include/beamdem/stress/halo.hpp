// beamdem/stress/halo.hpp: the halo stress estimator (Moukadiri et al.; the paper's eq. 6)
// in any body with a halo_clip (stress/halo_clip.hpp): the tablet (cylinder<Sp>, the
// default; disc or annulus in 2D), a box, a polygon prism; docs/model-stress.md.
//
// The stress at a point c (a particle centre or any probe point in the body) is
//
//   sigma(c) = (1 / V(c)) sum_{i in H(c)} M_i,        M_i from stress/zhou.hpp
//
// with H(c) the particles whose centres lie in the halo: the cylinder of radius R_h and
// height h_h centred on c, axis z (2D: the disc of radius R_h), and V(c) the volume of
// the halo clipped to the body, computed exactly:
//
//   V = A(c) * H(c)                                  (2D: times the body thickness t)
//   A(c) = area of disc(c, R_h) /\ the body's cross-section    (halo_clip<Body>::area)
//   H(c) = min(c_z + h_h/2, z_hi) - max(c_z - h_h/2, z_lo)      ([z_lo, z_hi] from bounds())
//
// For the tablet A is the difference of two circle-circle lenses (the hole lies inside
// the disc); for a box or a polygon prism, Green's theorem over the polygon's edges.
//
// Cost, O(N) for N evaluations: particles are bucketed in a grid of square columns of
// edge ~R_h/4 in the xy plane (columns span the full height), sorted by z inside each
// column, with prefix sums of M along that order. A column entirely inside the halo
// disc contributes a prefix-sum difference over its z-range (two binary searches); a
// column cut by the halo circle is scanned over its z-range. Sums run in a fixed order
// (columns lexicographic, z inside), so results do not depend on the thread count.
#pragma once

#include <beamdem/core/error.hpp>
#include <beamdem/core/particles.hpp>
#include <beamdem/core/space.hpp>
#include <beamdem/detail/parallel.hpp>
#include <beamdem/packing/domain.hpp>
#include <beamdem/stress/halo_clip.hpp>
#include <beamdem/stress/halo_geometry.hpp>
#include <beamdem/stress/zhou.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>
#include <numbers>
#include <numeric>
#include <vector>

namespace beamdem {

/// Halo dimensions: radius R_h (m) and, in 3D, height h_h (m) (ignored in 2D).
struct halo_shape {
  double radius = 0;
  double height = 0;
};

/// One halo evaluation: mean stress [Pa], clipped volume [m^3] (2D: area times the body
/// thickness), and the number of particle centres in the halo.
template <int D>
struct halo_value {
  stress_tensor<D> stress = stress_tensor<D>::Zero();
  double volume = 0;
  index_t count = 0;
};

/// Body: any Domain of space Sp with a halo_clip<Body> (stress/halo_clip.hpp); the tablet
/// cylinder<Sp> by default.
template <Space Sp, class Body = cylinder<Sp>>
class halo_estimator {
  static_assert(Domain<Body>, "beamdem::halo_estimator: Body must be a Domain (packing/domain.hpp)");
  static_assert(std::same_as<typename Body::space_type, Sp>,
                "beamdem::halo_estimator: the body's space_type must be the particles' space Sp");

public:
  static constexpr int D = Sp::dim;
  using vector = typename Sp::vector;
  using tensor = stress_tensor<D>;
  using body_type = Body;

  /// body: the tablet (3D) or disc (2D) with its hole, a box, a prism; shape: R_h, h_h;
  /// p, M: positions and Zhou tensors (zhou_tensors(p, bonds)); thickness: the body
  /// thickness t (m) that turns 2D areas into volumes (ignored in 3D, where the body's z
  /// extent clips the halo).
  halo_estimator(const Body& body, halo_shape shape, const particles<Sp>& p, const std::vector<tensor>& M,
                 double thickness = 1.0)
      : body_(body), clip_(body), Rh_(shape.radius), hh_(D == 3 ? shape.height : 0.0) {
    const auto bb = body.bounds();
    for (int d = 0; d < 2; ++d) {
      lo_[d] = double(bb.lo(d));
      hi_[d] = double(bb.hi(d));
    }
    if constexpr (D == 3) zlo_ = double(bb.lo(2)), zhi_ = double(bb.hi(2));
    h_ = D == 3 ? zhi_ - zlo_ : thickness;
    // the body's "radius": half its largest width in the plane (R for the tablet)
    R_ = std::max((hi_[0] - lo_[0]) / 2, (hi_[1] - lo_[1]) / 2);
    require_positive("halo_estimator: halo radius R_h (m)", Rh_);
    if (Rh_ >= R_)
      detail::fail("halo_estimator: halo radius R_h = ", Rh_, " m is not smaller than the body radius R = ", R_,
                   " m (half the body's largest width in the plane; a halo larger than the body is no local estimate)");
    if constexpr (D == 3) {
      require_positive("halo_estimator: halo height h_h (m)", hh_);
      if (hh_ > h_ * (1 + 1e-12))
        detail::fail("halo_estimator: halo height h_h = ", hh_, " m exceeds the body height h = ", h_, " m");
    } else {
      require_positive("halo_estimator: 2D body thickness t (m)", thickness);
    }
    if (M.size() != static_cast<std::size_t>(p.size()))
      detail::fail("halo_estimator: ", M.size(), " Zhou tensors for ", p.size(), " particles");
    build(p, M);
  }

  halo_shape shape() const { return {Rh_, hh_}; }

  /// Clipped halo volume at c (m^3; 2D: m^2 times the thickness).
  double clipped_volume(const vector& c) const {
    const double A = clip_.area(double(c(0)), double(c(1)), Rh_);
    return A * clipped_height(c);
  }

  /// The halo estimate at a probe point c, which must lie in the body.
  halo_value<D> at(const vector& c) const {
    check_inside(c);
    return evaluate(c);
  }

  /// The halo estimate centred on every particle of p (the particles the estimator was
  /// built from, or any set inside the body).
  std::vector<halo_value<D>> at_particles(const particles<Sp>& p) const {
    for (index_t i = 0; i < p.size(); ++i) check_inside(p.x.col(i));
    std::vector<halo_value<D>> out(static_cast<std::size_t>(p.size()));
    detail::parallel_for(p.size(), [&](std::int64_t i) { out[static_cast<std::size_t>(i)] = evaluate(p.x.col(i)); });
    return out;
  }

  /// The halo estimate at each probe point.
  std::vector<halo_value<D>> at_points(const std::vector<vector>& pts) const {
    for (const auto& c : pts) check_inside(c);
    std::vector<halo_value<D>> out(pts.size());
    detail::parallel_for(static_cast<std::int64_t>(pts.size()),
                         [&](std::int64_t k) { out[static_cast<std::size_t>(k)] = evaluate(pts[static_cast<std::size_t>(k)]); });
    return out;
  }

  /// The boundary-corrected (local linear) halo estimate at c (docs/model-stress.md,
  /// "Boundary-corrected halo"): the value s0 at c of the linear field
  /// s0 + G (x - c) whose zeroth and first moments over the clipped halo match those of
  /// the particles' Zhou tensors,
  ///
  ///   [ V    m1^T ] [ s0 ]   [ sum_i M_i           ]
  ///   [ m1   Q    ] [ G  ] = [ sum_i M_i (x_i - c) ]     (each stress component)
  ///
  /// with V, m1, Q the clipped halo's volume, first and second moments about c. Inside
  /// the body m1 = 0 and s0 is the plain halo mean (at()); where the halo is clipped
  /// (hole, rim, faces) the mean belongs to the clipped halo's centroid, not to c, and
  /// this removes that first-order bias. Cost O(particles in the halo) per point (no
  /// prefix sums), plus a quadrature of the moments where the halo is cut by a circle.
  halo_value<D> at_linear(const vector& c) const {
    check_inside(c);
    return evaluate_linear(c);
  }

  /// at_linear() at each probe point.
  std::vector<halo_value<D>> at_points_linear(const std::vector<vector>& pts) const {
    for (const auto& c : pts) check_inside(c);
    std::vector<halo_value<D>> out(pts.size());
    detail::parallel_for(static_cast<std::int64_t>(pts.size()), [&](std::int64_t k) {
      out[static_cast<std::size_t>(k)] = evaluate_linear(pts[static_cast<std::size_t>(k)]);
    });
    return out;
  }

  /// Volume, first and second moments about c of the halo at c clipped to the body
  /// (m^3, m^4, m^5; 2D: area moments times the thickness), coordinates x, y (and z).
  struct volume_moments {
    double volume = 0;
    Eigen::Matrix<double, D, 1> first = Eigen::Matrix<double, D, 1>::Zero();
    Eigen::Matrix<double, D, D> second = Eigen::Matrix<double, D, D>::Zero();
  };
  volume_moments clipped_volume_moments(const vector& c) const {
    const clipped_moments a = clip_.moments(double(c(0)), double(c(1)), Rh_);
    volume_moments v;
    if constexpr (D == 2) {
      v.volume = a.area * h_;
      v.first = a.first * h_;
      v.second = a.second * h_;
    } else {
      const double cz = double(c(2));
      const double lo = std::max(cz - hh_ / 2, zlo_) - cz, hi = std::min(cz + hh_ / 2, zhi_) - cz;
      const double H = std::max(0.0, hi - lo), z1 = (hi * hi - lo * lo) / 2, z2 = (hi * hi * hi - lo * lo * lo) / 3;
      v.volume = a.area * H;
      v.first << a.first * H, a.area * z1;
      v.second.template topLeftCorner<2, 2>() = a.second * H;
      v.second.template block<2, 1>(0, 2) = a.first * z1;
      v.second.template block<1, 2>(2, 0) = a.first.transpose() * z1;
      v.second(2, 2) = a.area * z2;
    }
    return v;
  }

private:
  static constexpr int V = D == 3 ? 6 : 3;  // independent components
  using voigt = Eigen::Matrix<double, V, 1>;

  static voigt to_voigt(const tensor& m) {
    voigt v;
    if constexpr (D == 2)
      v << m(0, 0), m(1, 1), m(0, 1);
    else
      v << m(0, 0), m(1, 1), m(2, 2), m(1, 2), m(0, 2), m(0, 1);
    return v;
  }
  static tensor from_voigt(const voigt& v) {
    tensor m;
    if constexpr (D == 2)
      m << v(0), v(2), v(2), v(1);
    else
      m << v(0), v(5), v(4), v(5), v(1), v(3), v(4), v(3), v(2);
    return m;
  }

  double clipped_height(const vector& c) const {
    if constexpr (D == 2) {
      return h_;
    } else {
      const double z = double(c(2));
      return std::max(0.0, std::min(z + hh_ / 2, zhi_) - std::max(z - hh_ / 2, zlo_));
    }
  }

  /// The Domain's clearance, with a slack of 1e-9 R (or a few ulps of the scalar type,
  /// whichever is larger) so that points on the boundary count as inside.
  void check_inside(const vector& c) const {
    const double clearance = double(body_.distance(c));
    const double slack = std::max(1e-9, 4.0 * double(std::numeric_limits<typename Sp::scalar>::epsilon())) * R_;
    bool in = std::isfinite(clearance) && clearance >= -slack;
    for (int d = 0; d < D; ++d) in = in && std::isfinite(double(c(d)));
    if (!in) {
      if constexpr (std::same_as<Body, cylinder<Sp>>) {  // the tablet's limits, as the reader knows them
        const double r = std::hypot(double(c(0)), double(c(1))), a = double(body_.hole_radius());
        if constexpr (D == 3)
          detail::fail("halo_estimator: probe point (", double(c(0)), ", ", double(c(1)), ", ", double(c(2)),
                       ") lies outside the body (a = ", a, " <= r <= R = ", R_, ", |z| <= h/2 = ", h_ / 2, "): r = ", r);
        else
          detail::fail("halo_estimator: probe point (", double(c(0)), ", ", double(c(1)), ") lies outside the body (a = ",
                       a, " <= r <= R = ", R_, "): r = ", r);
      } else if constexpr (D == 3) {
        detail::fail("halo_estimator: probe point (", double(c(0)), ", ", double(c(1)), ", ", double(c(2)),
                     ") lies outside the body (clearance ", clearance, " m)");
      } else {
        detail::fail("halo_estimator: probe point (", double(c(0)), ", ", double(c(1)),
                     ") lies outside the body (clearance ", clearance, " m)");
      }
    }
  }

  void build(const particles<Sp>& p, const std::vector<tensor>& M) {
    const index_t n = p.size();
    cell_ = Rh_ / 4;
    // columns over the body's bounding box (for the tablet: the square [-R, R]^2)
    const double ex = (hi_[0] - lo_[0]) / 2, ey = (hi_[1] - lo_[1]) / 2;
    const double mx = (lo_[0] + hi_[0]) / 2, my = (lo_[1] + hi_[1]) / 2;
    // at most ~4 N + 4096 columns: sparse particles in a big body get coarser columns
    const double span_x = 2 * ex, span_y = 2 * ey;
    while ((std::floor(span_x / cell_) + 1) * (std::floor(span_y / cell_) + 1) > 4.0 * double(n) + 4096.0) cell_ *= 1.5;
    origin_[0] = mx - ex * (1 + 1e-9);
    origin_[1] = my - ey * (1 + 1e-9);
    nc_[0] = static_cast<std::int64_t>(std::floor(2 * ex * (1 + 1e-9) / cell_)) + 1;
    nc_[1] = static_cast<std::int64_t>(std::floor(2 * ey * (1 + 1e-9) / cell_)) + 1;
    start_.assign(static_cast<std::size_t>(nc_[0] * nc_[1]) + 1, 0);
    std::vector<std::int64_t> col(static_cast<std::size_t>(n));
    for (index_t i = 0; i < n; ++i) {
      col[static_cast<std::size_t>(i)] = column_of(double(p.x(0, i)), double(p.x(1, i)));
      ++start_[static_cast<std::size_t>(col[static_cast<std::size_t>(i)]) + 1];
    }
    for (std::size_t k = 1; k < start_.size(); ++k) start_[k] += start_[k - 1];
    std::vector<index_t> order(static_cast<std::size_t>(n));
    {
      std::vector<index_t> fill(start_.begin(), start_.end() - 1);
      for (index_t i = 0; i < n; ++i) order[static_cast<std::size_t>(fill[static_cast<std::size_t>(col[static_cast<std::size_t>(i)])]++)] = i;
    }
    if constexpr (D == 3) {
      for (std::size_t c = 0; c + 1 < start_.size(); ++c)
        std::stable_sort(order.begin() + start_[c], order.begin() + start_[c + 1],
                         [&](index_t i, index_t j) { return p.x(2, i) < p.x(2, j); });
    }
    xs_.resize(static_cast<std::size_t>(n));
    ys_.resize(static_cast<std::size_t>(n));
    zs_.resize(static_cast<std::size_t>(n));
    prefix_.assign(static_cast<std::size_t>(n) + 1, voigt::Zero());
    for (std::size_t k = 0; k < order.size(); ++k) {
      const index_t i = order[k];
      xs_[k] = double(p.x(0, i));
      ys_[k] = double(p.x(1, i));
      zs_[k] = D == 3 ? double(p.x(D - 1, i)) : 0.0;
      const voigt m = to_voigt(M[static_cast<std::size_t>(i)]);
      for (int d = 0; d < V; ++d) require_finite("halo_estimator: Zhou tensor component", m(d));
      prefix_[k + 1] = prefix_[k] + m;
    }
  }

  std::int64_t column_of(double x, double y) const {
    const auto idx = [&](double u, int a) {
      return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((u - origin_[a]) / cell_)), 0, nc_[a] - 1);
    };
    return idx(y, 1) * nc_[0] + idx(x, 0);
  }

  /// The halo at c: centre (cx, cy, cz), R_h^2, and its z-range [zlo, zhi] (3D).
  std::array<double, 6> frame(const vector& c) const {
    const double cz = D == 3 ? double(c(D - 1)) : 0.0;
    return {double(c(0)), double(c(1)), cz, Rh_ * Rh_, cz - hh_ / 2, cz + hh_ / 2};
  }

  /// First and last column index along axis a (0: x, 1: y) that a halo centred at
  /// coordinate u reaches.
  std::int64_t first_column(double u, int a) const {
    return std::max<std::int64_t>(0, static_cast<std::int64_t>(std::floor((u - Rh_ - origin_[a]) / cell_)));
  }
  std::int64_t last_column(double u, int a) const {
    return std::min<std::int64_t>(nc_[a] - 1, static_cast<std::int64_t>(std::floor((u + Rh_ - origin_[a]) / cell_)));
  }

  halo_value<D> evaluate(const vector& c) const {
    const auto [cx, cy, cz, r2, zlo, zhi] = frame(c);
    const std::int64_t x0 = first_column(cx, 0), x1 = last_column(cx, 0), y0 = first_column(cy, 1),
                       y1 = last_column(cy, 1);
    voigt sum = voigt::Zero();
    index_t count = 0;
    for (std::int64_t iy = y0; iy <= y1; ++iy) {
      const double by0 = origin_[1] + double(iy) * cell_, by1 = by0 + cell_;
      const double dy_near = cy < by0 ? by0 - cy : (cy > by1 ? cy - by1 : 0.0);
      const double dy_far = std::max(std::abs(cy - by0), std::abs(cy - by1));
      for (std::int64_t ix = x0; ix <= x1; ++ix) {
        const double bx0 = origin_[0] + double(ix) * cell_, bx1 = bx0 + cell_;
        const double dx_near = cx < bx0 ? bx0 - cx : (cx > bx1 ? cx - bx1 : 0.0);
        if (dx_near * dx_near + dy_near * dy_near > r2) continue;
        const std::size_t colk = static_cast<std::size_t>(iy * nc_[0] + ix);
        std::size_t k0 = static_cast<std::size_t>(start_[colk]), k1 = static_cast<std::size_t>(start_[colk + 1]);
        if (k0 == k1) continue;
        if constexpr (D == 3) {  // z-range of the halo inside the column (sorted by z)
          k0 = static_cast<std::size_t>(std::lower_bound(zs_.begin() + k0, zs_.begin() + k1, zlo) - zs_.begin());
          k1 = static_cast<std::size_t>(std::upper_bound(zs_.begin() + k0, zs_.begin() + k1, zhi) - zs_.begin());
        }
        const double dx_far = std::max(std::abs(cx - bx0), std::abs(cx - bx1));
        if (dx_far * dx_far + dy_far * dy_far <= r2) {  // column inside the halo disc
          sum += prefix_[k1] - prefix_[k0];
          count += static_cast<index_t>(k1 - k0);
        } else {
          for (std::size_t k = k0; k < k1; ++k) {
            const double ex = xs_[k] - cx, ey = ys_[k] - cy;
            if (ex * ex + ey * ey <= r2) {
              sum += prefix_[k + 1] - prefix_[k];
              ++count;
            }
          }
        }
      }
    }
    halo_value<D> out;
    out.volume = clipped_volume(c);
    out.count = count;
    if (!(out.volume > 0))
      detail::fail("halo_estimator: the halo at (", cx, ", ", cy, ") has no volume inside the body");
    out.stress = from_voigt(sum) / out.volume;
    return out;
  }

  halo_value<D> evaluate_linear(const vector& c) const {
    const auto [cx, cy, cz, r2, zlo, zhi] = frame(c);
    // unknowns (s0, G) scaled by R_h so the system is O(1): x' = (x - c) / R_h
    Eigen::Matrix<double, 1 + D, V> rhs = Eigen::Matrix<double, 1 + D, V>::Zero();
    index_t count = 0;
    for (std::int64_t iy = first_column(cy, 1); iy <= last_column(cy, 1); ++iy) {
      for (std::int64_t ix = first_column(cx, 0); ix <= last_column(cx, 0); ++ix) {
        const std::size_t colk = static_cast<std::size_t>(iy * nc_[0] + ix);
        std::size_t k0 = static_cast<std::size_t>(start_[colk]), k1 = static_cast<std::size_t>(start_[colk + 1]);
        if constexpr (D == 3) {
          k0 = static_cast<std::size_t>(std::lower_bound(zs_.begin() + k0, zs_.begin() + k1, zlo) - zs_.begin());
          k1 = static_cast<std::size_t>(std::upper_bound(zs_.begin() + k0, zs_.begin() + k1, zhi) - zs_.begin());
        }
        for (std::size_t k = k0; k < k1; ++k) {
          const double ex = xs_[k] - cx, ey = ys_[k] - cy;
          if (ex * ex + ey * ey > r2) continue;
          const voigt m = prefix_[k + 1] - prefix_[k];
          rhs.row(0) += m.transpose();
          rhs.row(1) += (ex / Rh_) * m.transpose();
          rhs.row(2) += (ey / Rh_) * m.transpose();
          if constexpr (D == 3) rhs.row(3) += ((zs_[k] - cz) / Rh_) * m.transpose();
          ++count;
        }
      }
    }
    const volume_moments vm = clipped_volume_moments(c);
    if (!(vm.volume > 0))
      detail::fail("halo_estimator: the halo at (", cx, ", ", cy, ") has no volume inside the body");
    Eigen::Matrix<double, 1 + D, 1 + D> A;
    A(0, 0) = vm.volume;
    A.template block<D, 1>(1, 0) = vm.first / Rh_;
    A.template block<1, D>(0, 1) = vm.first.transpose() / Rh_;
    A.template block<D, D>(1, 1) = vm.second / (Rh_ * Rh_);
    const Eigen::Matrix<double, 1 + D, V> sol = A.ldlt().solve(rhs);
    halo_value<D> out;
    out.volume = vm.volume;
    out.count = count;
    out.stress = from_voigt(sol.row(0).transpose());
    return out;
  }

  Body body_;
  halo_clip<Body> clip_;
  double Rh_, hh_;
  std::array<double, 2> lo_{}, hi_{};  ///< the body's bounding box in the plane
  double zlo_ = 0, zhi_ = 0;           ///< and its z extent (3D)
  double h_ = 1;                       ///< 3D: z_hi - z_lo; 2D: the thickness t
  double R_ = 0;                       ///< half the body's largest width in the plane
  double cell_ = 1;
  std::array<double, 2> origin_{};
  std::array<std::int64_t, 2> nc_{1, 1};
  std::vector<std::int64_t> start_;  ///< CSR over columns (row-major, x fastest)
  std::vector<double> xs_, ys_, zs_;  ///< positions in column order (z sorted inside a column)
  std::vector<voigt> prefix_;         ///< prefix sums of M in column order
};

}  // namespace beamdem
