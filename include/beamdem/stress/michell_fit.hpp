// beamdem/stress/michell_fit.hpp: the stress at a point from a least-squares fit of the
// plane elastic field over a region, instead of one halo (docs/model-stress.md, "Michell
// fit"): at the edge of a circular hole (K0, K1) or at the centre of a solid disc.
//
// A halo centred on the edge of a hole averages a steep field over a half disc, so it
// reads below the point value (17 % for K0 at R_h = 0.1 a, lambda = 0.4), and what it
// holds is a few hundred particles, so one run scatters by 5-10 %. This estimator uses
// every particle of the annulus a <= r <= r_out around the hole (a = 0: the disc r <= r_out
// around the centre) instead:
//
//   1. The region (3D: the slab |z| <= h_h / 2 of it) is cut into polar bins b of about
//      `particles_per_bin` particles; S_b = sum of the Zhou tensors M_i of the particles
//      whose centres lie in b, V_b the bin's exact volume, so S_b / V_b is the halo
//      estimate of the bin (the halo estimator's premise, stress/halo.hpp).
//   2. The in-plane stress is fitted, in the least-squares sense over the bins,
//        sum_b V_b | S_b / V_b - <sigma>_b |^2  minimum,   <sigma>_b = mean of sigma over b,
//      by the general plane elastic field around a traction-free circular hole that is
//      symmetric about both axes (the diametral test: loads along x), the Michell series
//        n = 0:   sigma_rr = c_0 (1 - t^2),  sigma_tt = c_0 (1 + t^2)       (Lame)
//        n = 2, 4, ..., 2 modes: phi = (A r^n + B r^-n + C r^(n+2) + D r^(2-n)) cos(n theta)
//      with t = a / r and (B, D) eliminated by sigma_rr = sigma_rt = 0 on r = a, so that
//      every term is traction-free on the hole exactly and has two free coefficients.
//      With a = 0 the singular terms vanish and the series is the regular field of a
//      solid disc (uniform biaxial, and A r^n, C r^(n+2)).
//   3. The point value is read off the fitted field: the hoop stress sigma_tt(a, theta) at
//      the edge (K0 = sigma_tt(a, 0), K1 = -sigma_tt(a, pi / 2), over F / (pi R h)), or
//      stress(0, 0) at the centre.
//
// What the fit assumes, and what it therefore measures: that the DEM's field in the region
// is that of a plane elastic continuum (with a traction-free hole). It returns the point
// stress of the continuum that best matches the DEM over the region, not a reading of the
// particles at that point; a softer particle layer at the edge of a hole (docs/diametral-
// compression.md, "The hole in 3D") pulls it down only by its share of the annulus.
// Truncation: the bins cover full circles, uniformly in theta, so the Fourier modes
// decouple, and every mode of a regular plane elastic field in the region is exactly its
// two-term Michell form. The fit is therefore exact for the modes it holds, whatever r_out;
// what it leaves is the modes above 2 `modes` at the read-out point (at the centre, none).
// r_out sets the noise (how many particles) and how much of the field near the loads and
// the rim, where the DEM is least like the continuum, enters. `fit_michell_field(field,
// ...)` applies the same fit to a closed-form field (the ring, Hondros): its own bias.
#pragma once

#include <beamdem/analytic/plane_stress.hpp>
#include <beamdem/core/error.hpp>
#include <beamdem/core/particles.hpp>
#include <beamdem/core/space.hpp>
#include <beamdem/packing/domain.hpp>
#include <beamdem/stress/halo_geometry.hpp>
#include <beamdem/stress/zhou.hpp>

#include <Eigen/Core>
#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace beamdem {

/// Options of the Michell fit. Zeros pick the documented defaults.
struct michell_fit_options {
  double outer_radius = 0;     ///< r_out (m); 0: a + 0.6 (R - a) (0.6 R without a hole)
  int modes = 0;               ///< Michell modes n = 2, 4, ..., 2 modes; 0: 8
  double particles_per_bin = 0;  ///< target particles per polar bin; 0: 30
  double height = 0;           ///< 3D: slab height h_h (m) about the mid-plane z = 0 (required in 3D)
  double thickness = 1;        ///< 2D: body thickness t (m) that turns areas into volumes
};

/// The fitted field around the hole: the Michell coefficients and the fit's diagnostics.
class michell_field {
public:
  michell_field() = default;
  michell_field(double a, double r_out, int modes) : a_(a), r_out_(r_out), modes_(modes), c_(1 + 2 * modes, 0.0) {}

  double hole_radius() const { return a_; }
  double outer_radius() const { return r_out_; }
  int modes() const { return modes_; }
  int unknowns() const { return 1 + 2 * modes_; }
  const std::vector<double>& coefficients() const { return c_; }
  std::vector<double>& coefficients() { return c_; }

  /// Stress [Pa] of the fitted field at (x, y) [m]: meaningful for a <= r <= r_out (inside
  /// the hole, r < a, it is not finite; beyond r_out the series is extrapolated).
  analytic::plane_stress<double> stress(double x, double y) const {
    const double r = std::hypot(x, y), th = std::atan2(y, x);
    double rr = 0, tt = 0, rt = 0;
    for (int k = 0; k < unknowns(); ++k) {
      const auto b = basis(k, r, th);
      rr += c_[static_cast<std::size_t>(k)] * b[0], tt += c_[static_cast<std::size_t>(k)] * b[1],
          rt += c_[static_cast<std::size_t>(k)] * b[2];
    }
    return analytic::from_polar(rr, tt, rt, th);
  }
  /// Hoop stress sigma_tt [Pa] on the hole edge r = a at polar angle theta.
  double edge_hoop(double theta) const {
    double tt = 0;
    for (int k = 0; k < unknowns(); ++k) tt += c_[static_cast<std::size_t>(k)] * basis(k, a_, theta)[1];
    return tt;
  }

  /// Polar components (rr, tt, rt) of basis field k at (r, theta); every one is
  /// traction-free on r = a (tests/stress/michell_fit.cpp checks it).
  std::array<double, 3> basis(int k, double r, double th) const {
    const double t = a_ > 0 ? a_ / r : 0.0, t2 = t * t;  // a = 0: the solid disc, regular at r = 0
    if (k == 0) return {1 - t2, 1 + t2, 0.0};
    const int mode = (k + 1) / 2;  // 1, 1, 2, 2, ...
    const bool is_c = (k % 2) == 0;
    const double n = 2.0 * mode, rho = r / r_out_, rho0 = a_ / r_out_;
    const double ga = n * (n - 1), gb = n * (n + 1);
    // (A, C) = (1, 0) or (0, 1); B, D from sigma_rr(a) = sigma_rt(a) = 0
    const double A = is_c ? 0.0 : 1.0, C = is_c ? 1.0 : 0.0;
    const double p0n2 = std::pow(rho0, n - 2), p0n = p0n2 * rho0 * rho0;
    const double Dc = -(A * n * p0n2 + C * (n + 1) * p0n);
    const double Bc = (A * ga * p0n2 + C * gb * p0n - ga * Dc) / gb;
    const double rn2 = std::pow(rho, n - 2), rn = rn2 * rho * rho, tn = std::pow(t, n), tn2 = tn * t2;
    const double c = std::cos(n * th), s = std::sin(n * th);
    const double fa = A * ga * rn2, fb = Bc * gb * tn2;
    const double rr = -(fa + fb + C * (n + 1) * (n - 2) * rn + Dc * (n + 2) * (n - 1) * tn) * c;
    const double tt = (fa + fb + C * (n + 1) * (n + 2) * rn + Dc * (n - 1) * (n - 2) * tn) * c;
    const double rt = (fa - fb + C * n * (n + 1) * rn - Dc * n * (n - 1) * tn) * s;
    return {rr, tt, rt};
  }

  index_t particles = 0;  ///< particle centres in the fitted annulus (slab)
  int radial_bins = 0;
  int angular_bins = 0;
  double misfit = 0;  ///< sqrt(sum V_b |residual|^2 / sum V_b |S_b / V_b|^2), Frobenius norm

private:
  double a_ = 0, r_out_ = 0;
  int modes_ = 0;
  std::vector<double> c_;
};

namespace detail {

/// The polar bins of the fit: n_r x n_t over a <= r <= r_out, 0 <= theta < 2 pi.
struct michell_bins {
  double a, r_out;
  int nr, nt;
  double dr() const { return (r_out - a) / nr; }
  double dt() const { return 2 * std::numbers::pi / nt; }
  double area(int ir) const {
    const double r0 = a + ir * dr(), r1 = r0 + dr();
    return 0.5 * (r1 * r1 - r0 * r0) * dt();
  }
  /// Bin of (r, theta), or -1 outside the annulus.
  int of(double r, double th) const {
    if (!(r >= a && r < r_out)) return -1;
    if (th < 0) th += 2 * std::numbers::pi;
    const int ir = std::min(nr - 1, static_cast<int>((r - a) / dr()));
    const int it = std::min(nt - 1, static_cast<int>(th / dt()));
    return ir * nt + it;
  }
};

inline michell_bins make_michell_bins(double a, double r_out, double expected_particles, double per_bin) {
  const double area = std::numbers::pi * (r_out * r_out - a * a);
  const double nbins = std::clamp(expected_particles / per_bin, 64.0, 16384.0);
  const double side = std::sqrt(area / nbins);
  const int nr = std::max(1, static_cast<int>(std::lround((r_out - a) / side)));
  int nt = static_cast<int>(std::lround(std::numbers::pi * (a + r_out) / side));
  nt = std::max(16, (nt + 3) / 4 * 4);  // a multiple of 4: the bins respect both symmetry axes
  return {a, r_out, nr, nt};
}

/// Least-squares fit of the Michell field to bin sums S (3 in-plane components per bin:
/// xx, yy, xy) over bin volumes V (= area * depth). Returns the field with its misfit.
inline michell_field fit_michell_bins(const michell_bins& g, int modes, double depth, const std::vector<Eigen::Vector3d>& S) {
  michell_field f(g.a, g.r_out, modes);
  f.radial_bins = g.nr, f.angular_bins = g.nt;
  const int nb = g.nr * g.nt, nu = f.unknowns();
  // bin means of each basis field by 4 x 4 Gauss-Legendre in (r, theta), area weighted
  const auto& gl = gauss_legendre<4>();
  Eigen::MatrixXd Amat(3 * nb, nu);
  Eigen::VectorXd rhs(3 * nb);
  double scale = 0;
  for (int b = 0; b < nb; ++b) scale += S[static_cast<std::size_t>(b)].cwiseAbs().sum();
  scale = scale > 0 ? scale / (3.0 * nb) : 1.0;  // mean |S_b|: keeps the system O(1)
  const double s2 = std::sqrt(2.0);
  for (int ir = 0; ir < g.nr; ++ir) {
    const double r0 = g.a + ir * g.dr(), Ab = g.area(ir), Vb = Ab * depth, w = 1 / std::sqrt(Vb);
    for (int it = 0; it < g.nt; ++it) {
      const int b = ir * g.nt + it;
      const double t0 = it * g.dt();
      Eigen::Matrix<double, 3, Eigen::Dynamic> mean = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, nu);
      for (const auto& [xr, wr] : gl)
        for (const auto& [xt, wt] : gl) {
          const double r = r0 + 0.5 * (xr + 1) * g.dr(), th = t0 + 0.5 * (xt + 1) * g.dt();
          const double wq = wr * wt * 0.25 * g.dr() * g.dt() * r / Ab;
          for (int k = 0; k < nu; ++k) {
            const auto p = f.basis(k, r, th);
            const auto s = analytic::from_polar(p[0], p[1], p[2], th);
            mean(0, k) += wq * s.xx, mean(1, k) += wq * s.yy, mean(2, k) += wq * s.xy;
          }
        }
      // residual row: (S_b - V_b <sigma>_b) / sqrt(V_b), xy counted twice (Frobenius)
      for (int c = 0; c < 3; ++c) {
        const double wc = c == 2 ? s2 : 1.0;
        Amat.row(3 * b + c) = (wc * w * Vb / scale) * mean.row(c);
        rhs(3 * b + c) = wc * w * S[static_cast<std::size_t>(b)](c) / scale;
      }
    }
  }
  const Eigen::VectorXd x = Amat.colPivHouseholderQr().solve(rhs);
  for (int k = 0; k < nu; ++k) f.coefficients()[static_cast<std::size_t>(k)] = x(k);
  const double rn = rhs.squaredNorm();
  f.misfit = rn > 0 ? std::sqrt((Amat * x - rhs).squaredNorm() / rn) : 0.0;
  return f;
}

inline void check_michell_fit(const char* who, double R, double a, double r_out, int modes) {
  if (!(a >= 0)) fail(who, ": hole radius a = ", a, " m must be >= 0");
  if (!(r_out > a && r_out < R))
    fail(who, ": fit outer radius r_out = ", r_out, " m must lie in (a, R) = (", a, ", ", R, ") m");
  if (modes < 1 || modes > 64) fail(who, ": modes = ", modes, " must lie in [1, 64]");
}

}  // namespace detail

/// Default outer radius of the fit: a + 0.6 (R - a), 0.6 R around the centre of a solid
/// disc (a = 0). Chosen on the DEM's scatter (docs/diametral-compression.md, "The Michell
/// fit"): a wider region holds more particles, and beyond it the loads and the rim come in.
inline double default_michell_fit_radius(double R, double a) { return a + 0.6 * (R - a); }

/// The Michell fit of the DEM field around the body's hole (or its centre, without a hole):
/// body, particles p at their reference positions and their Zhou tensors M
/// (zhou_tensors(p, bonds)).
template <Space Sp>
michell_field fit_michell_field(const cylinder<Sp>& body, const particles<Sp>& p, const std::vector<stress_tensor<Sp::dim>>& M,
                          michell_fit_options o) {
  constexpr int D = Sp::dim;
  const double R = double(body.radius()), a = double(body.hole_radius());
  const double r_out = o.outer_radius > 0 ? o.outer_radius : default_michell_fit_radius(R, a);
  const int modes = o.modes > 0 ? o.modes : 8;
  detail::check_michell_fit("fit_michell_field", R, a, r_out, modes);
  if (M.size() != static_cast<std::size_t>(p.size()))
    detail::fail("fit_michell_field: ", M.size(), " Zhou tensors for ", p.size(), " particles");
  double depth = o.thickness;
  if constexpr (D == 3) {
    require_positive("fit_michell_field: slab height h_h (m)", o.height);
    if (o.height > double(body.height()) * (1 + 1e-12))
      detail::fail("fit_michell_field: slab height h_h = ", o.height, " m exceeds the body height h = ", double(body.height()), " m");
    depth = o.height;
  } else {
    require_positive("fit_michell_field: 2D body thickness t (m)", o.thickness);
  }
  const double per_bin = o.particles_per_bin > 0 ? o.particles_per_bin : 30.0;
  require_finite("fit_michell_field: particles per bin", per_bin);

  auto in_slab = [&](index_t i) {
    if constexpr (D == 3) return std::abs(double(p.x(2, i))) <= 0.5 * depth;
    else return true;
  };
  index_t count = 0;
  for (index_t i = 0; i < p.size(); ++i) {
    const double r = std::hypot(double(p.x(0, i)), double(p.x(1, i)));
    if (r >= a && r < r_out && in_slab(i)) ++count;
  }
  const auto g = detail::make_michell_bins(a, r_out, double(count), per_bin);
  // an empty bin reads as zero stress: fewer particles than bins would fit that zero (a
  // fit over no particle has misfit 0 and reads 0 at the centre)
  if (count < index_t(g.nr * g.nt))
    detail::fail("fit_michell_field: ", count, " particles in the fitted annulus ", a, " m <= r < ", r_out,
                 " m are fewer than its ", g.nr * g.nt, " bins: too few for a fit (more particles, or a wider annulus)");
  std::vector<Eigen::Vector3d> S(static_cast<std::size_t>(g.nr * g.nt), Eigen::Vector3d::Zero());
  for (index_t i = 0; i < p.size(); ++i) {
    if (!in_slab(i)) continue;
    const double x = double(p.x(0, i)), y = double(p.x(1, i));
    const int b = g.of(std::hypot(x, y), std::atan2(y, x));
    if (b < 0) continue;
    const auto& m = M[static_cast<std::size_t>(i)];
    S[static_cast<std::size_t>(b)] += Eigen::Vector3d(m(0, 0), m(1, 1), m(0, 1));
  }
  for (const auto& s : S)
    if (!s.allFinite()) detail::fail("fit_michell_field: a Zhou tensor in the fitted annulus is not finite (NaN or inf)");
  auto f = detail::fit_michell_bins(g, modes, depth, S);
  f.particles = count;
  return f;
}

/// The same fit applied to a closed-form plane field f(x, y) -> analytic::plane_stress
/// [Pa] (for example analytic::ring): the bin sums are its exact integrals (Gauss-Legendre,
/// 4 x 4 per bin) on an nr x nt grid. It measures the fit's own truncation bias.
template <class Field>
michell_field fit_michell_field(const Field& field, double R, double a, michell_fit_options o, int nr = 8, int nt = 128) {
  const double r_out = o.outer_radius > 0 ? o.outer_radius : default_michell_fit_radius(R, a);
  const int modes = o.modes > 0 ? o.modes : 8;
  detail::check_michell_fit("fit_michell_field", R, a, r_out, modes);
  if (nr < 1 || nt < 4) detail::fail("fit_michell_field: ", nr, " x ", nt, " bins; need at least 1 x 4");
  const detail::michell_bins g{a, r_out, nr, nt};
  std::vector<Eigen::Vector3d> S(static_cast<std::size_t>(nr * nt), Eigen::Vector3d::Zero());
  const auto& gl = detail::gauss_legendre<4>();
  for (int ir = 0; ir < nr; ++ir)
    for (int it = 0; it < nt; ++it) {
      Eigen::Vector3d s = Eigen::Vector3d::Zero();
      for (const auto& [xr, wr] : gl)
        for (const auto& [xt, wt] : gl) {
          const double r = a + (ir + 0.5 * (xr + 1)) * g.dr(), th = (it + 0.5 * (xt + 1)) * g.dt();
          const auto v = field(r * std::cos(th), r * std::sin(th));
          s += (wr * wt * 0.25 * g.dr() * g.dt() * r) * Eigen::Vector3d(double(v.xx), double(v.yy), double(v.xy));
        }
      S[static_cast<std::size_t>(ir * nt + it)] = s;
    }
  auto f = detail::fit_michell_bins(g, modes, 1.0, S);
  return f;
}

}  // namespace beamdem
