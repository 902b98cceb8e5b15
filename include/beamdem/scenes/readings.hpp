// beamdem/scenes/readings.hpp: the readings of a solved diametral compression test
// (scenes/diametral_compression.hpp), each beside its closed form: the stress at the centre
// of a solid tablet and the stress concentration factors K0, K1 at the edge of a hole,
// through the halo (stress/halo.hpp) and through the Michell fit (stress/michell_fit.hpp).
// Every stress is normalised, s* = s pi R h / F (docs/diametral-compression.md).
//
//   K0 = sigma_yy*(a, 0), read as the mean of the two symmetric points (+-a, 0);
//   K1 = -sigma_xx*(0, a), the mean of (0, +-a) (the loads lie along x);
//   the closed forms: Hondros with the loaded arc alpha of the test (no hole), the ring
//   with point loads (with a hole), each also seen through the same halo or the same fit,
//   which gives the estimator's own bias apart from the DEM's;
//   the trace check (no hole): each centre reading's s*_xx + s*_yy against the trace its
//   own load implies, T*_load = sum_k (f_k . n_k) / F over the platens' particles
//   (load_trace: T is harmonic in the plane, so T(0) is its mean,
//   which the average-stress theorem gives from the rim forces alone), beside the uniform
//   arc's -2 alpha / sin(alpha) (docs/diametral-compression.md, "The trace check").
//
// The halo and the fit are evaluated at the reference positions of the particles, where
// the body is defined (small strain: Lagrangian), with the Zhou tensors of the solved
// state. The main job (examples/05_diametral_compression) prints and writes these values.
#pragma once

#include <beamdem/analytic/brazilian_disc.hpp>
#include <beamdem/analytic/plane_stress.hpp>
#include <beamdem/analytic/ring.hpp>
#include <beamdem/core/space.hpp>
#include <beamdem/scenes/diametral_compression.hpp>
#include <beamdem/stress/halo.hpp>
#include <beamdem/stress/michell_fit.hpp>
#include <beamdem/stress/zhou.hpp>

#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

namespace beamdem {

/// The centre trace a solved solid tablet's load implies (load_trace),
/// normalised as the stresses (s* = s pi R h / F).
struct diametral_load_trace {
  double load = 0;   ///< T*_load = sum_k (f_k . n_k) / F: the forces moved out to the rim
  double lever = 0;  ///< sum_k (x_k . f_k) / (R F): the whole body's mean trace at equilibrium
                     ///< (average-stress theorem), below load by the driven centres' depth
};

/// How the field is read. Zeros pick the documented defaults.
struct reading_options {
  double halo = 0;           ///< R_h = halo R without a hole, halo a with one; 0: 0.08 R, 0.1 a
  double halo_height = 0.8;  ///< 3D: halo height h_h / h
  double fit_outer = 0;      ///< Michell fit region r_out / R; 0: the fit's default, a + 0.6 (R - a)
  int fit_modes = 8;         ///< Michell modes n = 2, 4, ..., 2 fit_modes
};

/// The accuracy one run's centre reading claims (relative), which the trace check holds it
/// to (docs/diametral-compression.md, "The trace check"; the figures are the same page's):
/// 2D, the halo's 7 % is the top of its one-run scatter, "2 to 7 % (sd of one run)", and the
/// fit's 2 % the acceptance it meets "on every run from 100,000 discs on" ("The 2D
/// defaults"); 3D, the halo's 10 % is the error of 10,000 to 30,000 spheres against the halo
/// theory (7.4 to 10.2 %, docs/accuracy-vs-cost.md, "3D tablet") and the fit's 5 % the 3D
/// acceptance ("The 3D reference tablet", where it reads -1.4 / -0.1 %).
struct claimed_accuracy {
  double halo, fit;
};
template <int D>
inline constexpr claimed_accuracy claimed_centre_accuracy = D == 2 ? claimed_accuracy{0.07, 0.02} : claimed_accuracy{0.10, 0.05};

/// One centre reading's trace against the load's: (s*_xx + s*_yy) - T*_load.
struct trace_error {
  double absolute = 0;   ///< s*_xx + s*_yy - T*_load
  double relative = 0;   ///< absolute / |T*_load|
  bool flagged = false;  ///< |relative| above the reading's claimed_centre_accuracy
};

/// The centre of a solid tablet through one halo, and the Hondros field through the same halo.
struct centre_halo_reading {
  analytic::plane_stress<double> dem;     ///< sigma* of the particles' halo
  analytic::plane_stress<double> theory;  ///< Hondros (arc alpha) averaged over the halo
  index_t particles = 0;                    ///< particle centres in the halo
};

/// The centre of a solid tablet, through the halo and through the Michell fit.
struct centre_reading {
  centre_halo_reading halo;
  analytic::plane_stress<double> arc;         ///< Hondros with the loaded arc, at the centre
  analytic::plane_stress<double> point{-3, 1, 0};  ///< point loads at the centre
  analytic::plane_stress<double> fit;         ///< the DEM's Michell fit, read at the centre
  analytic::plane_stress<double> fit_theory;  ///< Hondros (arc) through the same fit
  michell_field fit_field;                    ///< the DEM's fit and its diagnostics
  diametral_load_trace load;  ///< the trace the platens' load implies (load.load: T*_load)
  double trace_arc = 0;       ///< -2 alpha / sin(alpha): the uniform pressure on the arc
  trace_error trace_halo, trace_fit;  ///< each reading's trace against load.load
};

/// K0, K1 through one halo (the mean and the boundary-corrected local linear estimate),
/// with the ring through the same halo.
struct hole_halo_reading {
  double K0 = 0, K1 = 0;                      ///< means of the two symmetric points
  std::array<double, 2> K0_sides{}, K1_sides{};  ///< (+a, 0), (-a, 0); (0, +a), (0, -a)
  std::array<index_t, 4> particles{};           ///< halo counts at those four points
  double K0_theory = 0, K1_theory = 0;        ///< the ring averaged over the halo
  double K0_linear = 0, K1_linear = 0;        ///< local linear halo
  double K0_linear_theory = 0, K1_linear_theory = 0;  ///< the ring through the local linear halo
};

/// K0, K1 at the edge of the hole, through the halo and through the Michell fit.
struct hole_reading {
  hole_halo_reading halo;
  double K0_point = 0, K1_point = 0;        ///< the ring with point loads (ring::scf)
  double K0_fit = 0, K1_fit = 0;            ///< the DEM's Michell fit at the edge
  double K0_fit_theory = 0, K1_fit_theory = 0;  ///< the ring through the same fit
  michell_field fit_field;
};

/// The centre trace T* = s*_xx + s*_yy that the platens' load implies, for a solid tablet
/// (lambda = 0; refused with a hole, where the identity does not hold), read from the
/// forces the last solve() left computed (F: its load, N). Why (docs/diametral-compression.md,
/// "The trace check"): T is harmonic in a plane disc loaded on its rim, so T(0) is its
/// mean, and the average-stress theorem gives integral(T dA) h = sum_k x_k . f_k; with
/// x_k = R n_k on the rim, T*(0) = sum_k (f_k . n_k) / F. 3D: exact on the axis for a
/// load uniform in z (docs/fe-reference.md, "The axis identity"), approximate otherwise.
/// f_k is the external force on driven particle k, minus the bond force it carries (the
/// spring's share is taken out of a sprung particle's force), n_k its in-plane outward
/// normal at the reference position.
template <Space Sp, class Law>
diametral_load_trace load_trace(const diametral_compression<Sp, Law>& test, double F) {
  using S = typename Sp::scalar;
  using vector = typename Sp::vector;
  const auto& o = test.options();
  const auto& x0 = test.reference_positions();
  if (o.lambda > 0)
    detail::fail("diametral_compression: the load's centre trace needs a solid tablet, not lambda = ", o.lambda,
                 ": the hole's free face breaks the identity");
  require_positive("diametral_compression: load_trace F (N)", F);
  const auto& p = test.get_scene().p;
  const auto& dg = test.get_scene().template get<driven_groups<Sp>>();
  diametral_load_trace out;
  for (const auto& g : dg.groups)
    for (std::size_t k = 0; k < g.members.size(); ++k) {
      const index_t i = g.members[k];
      vector f = -p.f.col(i);
      if (g.spring > S(0)) f -= g.weight[k] * g.reaction;  // p.f holds the spring's share -w_k reaction too
      const double x = double(x0(0, i)), y = double(x0(1, i)), rho = std::hypot(x, y);
      const double fn = (x * double(f(0)) + y * double(f(1))) / rho;
      out.load += fn / F;
      out.lever += rho * fn / (o.R * F);
    }
  return out;
}

/// Reads a solved test: the Zhou tensors, the default halo and the closed forms, built
/// once and shared by every reading (the halo sweeps read other halos of the same state).
template <Space Sp>
class diametral_reader {
public:
  static constexpr int D = Sp::dim;
  using vector = typename Sp::vector;

  /// test: solved, on bonds of any law; F: its load (diametral_compression_result::F, N);
  /// ro: how to read.
  template <class Law>
  diametral_reader(const diametral_compression<Sp, Law>& test, double F, const reading_options& ro)
      : body_(test.body()), ro_(ro), o_(test.options()), pu_(test.stress_unit(F)), hole_(o_.lambda * o_.R),
        halo_ratio_(ro.halo > 0 ? ro.halo : (o_.lambda > 0 ? 0.1 : 0.08)),
        shape_{halo_ratio_ * (o_.lambda > 0 ? hole_ : o_.R), ro.halo_height * o_.h}, M_(test.zhou()),
        p_ref_(test.reference_particles()), halo_(body_, shape_, p_ref_, M_, o_.h),
        disc_arc_(o_.R, o_.h, F, test.alpha()), disc_point_(o_.R, o_.h, F), alpha_(test.alpha()) {
    if (with_hole()) ring_.emplace(o_.R, o_.h, F, o_.lambda);
    else load_ = beamdem::load_trace(test, F);
  }

  bool with_hole() const { return o_.lambda > 0; }
  double stress_unit() const { return pu_; }  ///< F / (pi R h), Pa
  double halo_ratio() const { return halo_ratio_; }
  halo_shape shape() const { return shape_; }  ///< the default halo (m)
  const halo_estimator<Sp>& halo() const { return halo_; }
  const particles<Sp>& reference_particles() const { return p_ref_; }
  const std::vector<stress_tensor<D>>& zhou() const { return M_; }
  const analytic::brazilian_disc<double>& disc_arc() const { return disc_arc_; }
  const analytic::brazilian_disc<double>& disc_point() const { return disc_point_; }
  const analytic::ring<double>& ring() const { return *ring_; }  ///< with a hole only
  /// The centre trace the platens' load implies (solid tablets; zero with a hole).
  const diametral_load_trace& load_trace() const { return load_; }
  /// -2 alpha / sin(alpha): the centre trace under a uniform pressure on the arc alpha.
  double trace_arc() const { return -2 * alpha_ / std::sin(alpha_); }

  /// A halo over the same state with another shape (the sweeps).
  halo_estimator<Sp> halo_with(halo_shape s) const { return {body_, s, p_ref_, M_, o_.h}; }
  /// A point of the mid-plane.
  static vector point(double x, double y) {
    vector c = vector::Zero();
    c(0) = x, c(1) = y;
    return c;
  }
  /// Normalised stress of one halo value.
  stress_tensor<D> star(const halo_value<D>& v) const { return v.stress / pu_; }
  /// The closed form (ring with a hole, Hondros arc without), normalised, at (x, y).
  analytic::plane_stress<double> theory(double x, double y) const {
    return with_hole() ? ring_->normalised_stress(x, y) : disc_arc_.normalised_stress(x, y);
  }
  /// The closed form averaged over a halo of radius R_h (0: the default), normalised.
  analytic::plane_stress<double> theory_halo(double x, double y, double radius = 0) const {
    if (radius <= 0) radius = shape_.radius;
    const auto m = with_hole() ? ring_->halo(x, y, radius, 1e-7) : disc_arc_.halo(x, y, radius, 1e-7);
    return (1 / pu_) * m.stress;
  }

  /// The centre through halo h of radius `radius` (m).
  centre_halo_reading centre_halo(const halo_estimator<Sp>& h, double radius) const {
    const auto c = h.at(point(0, 0));
    const auto s = star(c);
    return {{s(0, 0), s(1, 1), s(0, 1)}, theory_halo(0, 0, radius), c.count};
  }
  /// The centre through the default halo and the Michell fit.
  centre_reading centre() const {
    centre_reading r;
    r.halo = centre_halo(halo_, shape_.radius);
    r.arc = disc_arc_.normalised_stress(0, 0);
    const auto fo = fit_options();
    r.fit_field = fit_michell_field(body_, p_ref_, M_, fo);
    const auto fit_th = fit_michell_field(disc_arc_, o_.R, 0.0, fo);
    r.fit = (1 / pu_) * r.fit_field.stress(0, 0);
    r.fit_theory = (1 / pu_) * fit_th.stress(0, 0);
    r.load = load_;
    r.trace_arc = trace_arc();
    constexpr claimed_accuracy claim = claimed_centre_accuracy<D>;
    r.trace_halo = trace_of(r.halo.dem, claim.halo);
    r.trace_fit = trace_of(r.fit, claim.fit);
    return r;
  }

  /// K0 at (+-a, 0), K1 at (0, +-a), through halo h of radius `radius` (m).
  hole_halo_reading hole_halo(const halo_estimator<Sp>& h, double radius) const {
    hole_halo_reading r;
    const auto v = h.at_points(k_points());
    r.K0_sides = {star(v[0])(1, 1), star(v[1])(1, 1)};
    r.K1_sides = {-star(v[2])(0, 0), -star(v[3])(0, 0)};
    const auto k = k_pair(v);
    r.K0 = k[0], r.K1 = k[1];
    r.particles = {v[0].count, v[1].count, v[2].count, v[3].count};
    r.K0_theory = theory_halo(hole_, 0, radius).yy;
    r.K1_theory = -theory_halo(0, hole_, radius).xx;
    const auto kl = k_pair(h.at_points_linear(k_points()));
    r.K0_linear = kl[0], r.K1_linear = kl[1];
    r.K0_linear_theory = ring_->halo_linear(hole_, 0, radius, 1e-7).stress.yy / pu_;
    r.K1_linear_theory = -ring_->halo_linear(0, hole_, radius, 1e-7).stress.xx / pu_;
    return r;
  }
  /// K0, K1 through the default halo and the Michell fit of a traction-free hole.
  hole_reading hole() const {
    hole_reading r;
    r.halo = hole_halo(halo_, shape_.radius);
    const auto scf = ring_->scf();
    r.K0_point = scf.K0, r.K1_point = scf.K1;
    const auto fo = fit_options();
    r.fit_field = fit_michell_field(body_, p_ref_, M_, fo);
    const auto fit_ring = fit_michell_field(*ring_, o_.R, hole_, fo);
    r.K0_fit = r.fit_field.edge_hoop(0) / pu_, r.K1_fit = -r.fit_field.edge_hoop(std::numbers::pi / 2) / pu_;
    r.K0_fit_theory = fit_ring.edge_hoop(0) / pu_, r.K1_fit_theory = -fit_ring.edge_hoop(std::numbers::pi / 2) / pu_;
    return r;
  }

private:
  trace_error trace_of(const analytic::plane_stress<double>& s, double claim) const {
    trace_error e;
    e.absolute = s.xx + s.yy - load_.load;
    e.relative = e.absolute / std::abs(load_.load);
    e.flagged = !(std::abs(e.relative) <= claim);  // a NaN reading is flagged too
    return e;
  }
  michell_fit_options fit_options() const {
    michell_fit_options fo;
    fo.outer_radius = ro_.fit_outer * o_.R, fo.modes = ro_.fit_modes, fo.height = shape_.height, fo.thickness = o_.h;
    return fo;
  }
  std::vector<vector> k_points() const {
    return {point(hole_, 0), point(-hole_, 0), point(0, hole_), point(0, -hole_)};
  }
  /// K0 and K1 from the halo values at k_points(): each the mean of its two symmetric points.
  std::array<double, 2> k_pair(const std::vector<halo_value<D>>& v) const {
    return {0.5 * (star(v[0])(1, 1) + star(v[1])(1, 1)), -0.5 * (star(v[2])(0, 0) + star(v[3])(0, 0))};
  }

  cylinder<Sp> body_;
  reading_options ro_;
  diametral_compression_options o_;
  double pu_, hole_, halo_ratio_;
  halo_shape shape_;
  std::vector<stress_tensor<D>> M_;
  particles<Sp> p_ref_;
  halo_estimator<Sp> halo_;
  analytic::brazilian_disc<double> disc_arc_, disc_point_;
  double alpha_;
  diametral_load_trace load_;
  std::optional<analytic::ring<double>> ring_;
};

}  // namespace beamdem
