// beamdem/calibration/table.hpp: what a calibration depends on (packing_description),
// a calibration table of (r_mu, nu_M, E_M / E_mu) over seeds, the fitted relations
// r_mu = f(nu_M), E_mu = g(r_mu) E_M (fit_table) and their inverse calibrate(E_M, nu_M)
// -> (E_mu, r_mu) (paper, section 2.3; docs/calibration.md). The virtual test that fills
// a table is calibration/elastic.hpp.
#pragma once

#include <beamdem/core/error.hpp>
#include <beamdem/core/space.hpp>
#include <beamdem/packing/bond_network.hpp>
#include <beamdem/packing/pack_options.hpp>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace beamdem::calibration {

// ------------------------------------------------------------------ packing description

/// The statistics the calibration depends on: dimension, volume (area) fraction phi,
/// mean cardinal number Z, coefficient of variation of the radii. f and g hold for one
/// description only (paper, section 2.3).
struct packing_description {
  int dim = 3;
  double phi = 0.64;  ///< 3D reference 0.64; 2D default 0.82
  double Z = 7.5;     ///< 3D reference 7.5; 2D default 5.0
  double cv = 0.3;
  int min_bonds = 0;  ///< densification (bond_network_options::min_bonds); 0: bonds by gap only
  /// > phi: packed to this fraction, then deflated to phi (pack_options::compress_phi, the
  /// "deflated" packing); 0: packed straight to phi
  double compress_phi = 0;

  /// The reference packing of the tablet study (3D), or its 2D counterpart.
  static packing_description reference(int dim = 3) {
    if (dim == 2) return {2, default_target_phi<2>, default_target_Z<2>, 0.3, default_min_bonds};
    return {3, default_target_phi<3>, default_target_Z<3>, 0.3, default_min_bonds};
  }
  /// The 2D reference packing packed to 0.835, then deflated to phi (the main job's 2D
  /// packing; calibration/reference_table.hpp ships its table).
  static packing_description deflated_2d() {
    packing_description p = reference(2);
    p.compress_phi = 0.835;
    return p;
  }
  bool matches(const packing_description& o, double tol = 1e-6) const {
    return dim == o.dim && std::abs(phi - o.phi) <= tol && std::abs(Z - o.Z) <= tol && std::abs(cv - o.cv) <= tol &&
           min_bonds == o.min_bonds && std::abs(compress_phi - o.compress_phi) <= tol;
  }
  std::string str() const {
    std::ostringstream os;
    os << dim << "D, phi " << phi << ", Z " << Z << ", CV " << cv;
    if (min_bonds > 0) os << ", min bonds " << min_bonds;
    if (compress_phi > 0) os << ", deflated from " << compress_phi;
    return os.str();
  }
};

// --------------------------------------------------------------------- table and fits

/// One row of a calibration table: mean and standard deviation over seeds.
struct table_point {
  double r_mu;
  double nu_M, nu_M_sd;
  double E_ratio, E_ratio_sd;  ///< E_M / E_mu
};

/// A calibration table of one packing description, with its provenance.
struct table {
  packing_description packing;
  index_t particles = 0;               ///< particles per sample
  std::vector<std::uint64_t> seeds;  ///< one sample per seed
  double strain = 1e-4, nu_mu = 0.3, interior_margin = 2.0, end_layer = 1.0, tolerance = 1e-5;
  std::string command;               ///< the command that regenerates it
  std::vector<table_point> points;   ///< increasing r_mu
};

/// Least-squares polynomial sum_k c_k x^(p0 + k), k < terms; returns c.
inline std::vector<double> polyfit(const std::vector<double>& x, const std::vector<double>& y, int terms, int p0 = 0) {
  if (x.size() != y.size() || int(x.size()) < terms)
    beamdem::detail::fail("calibration::polyfit: ", x.size(), " points for ", terms, " coefficients");
  Eigen::MatrixXd A(x.size(), terms);
  Eigen::VectorXd b(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (int k = 0; k < terms; ++k) A(i, k) = std::pow(x[i], p0 + k);
    b(i) = y[i];
  }
  const Eigen::VectorXd c = A.colPivHouseholderQr().solve(b);
  return {c.data(), c.data() + c.size()};
}
inline double polyval(const std::vector<double>& c, double x, int p0 = 0) {
  double y = 0;
  for (std::size_t k = c.size(); k-- > 0;) y = y * x + c[k];
  return y * std::pow(x, p0);
}

/// The fitted relations of one table (paper eqs. 4, 5):
///   r_mu = f(nu_M)          = sum_k f_k nu_M^k             (cubic)
///   E_mu = g(r_mu) E_M,  g = 1 / h,  h(r) = E_M / E_mu = r^2 (h_0 + h_1 r + h_2 r^2)
/// h is fitted rather than g because E_M / E_mu is a polynomial in r by construction of
/// the beam: the axial stiffness grows as r^2 and the bending one as r^4; g itself spans
/// a factor of ~60 over [0.2, 1] and a polynomial in r fits it poorly. Residuals are over
/// the table points: f in r_mu, h relative, and the round trip nu_M -> f -> nu(r).
struct fit {
  std::vector<double> f, h;
  double nu_min = 0, nu_max = 0;  ///< achievable range (the table's nu_M at its r_mu ends)
  double r_min = 0, r_max = 0;
  double f_rms = 0, f_max = 0;    ///< |r_fit - r| over the points
  double h_rms = 0, h_max = 0;    ///< |h_fit / h - 1|
  packing_description packing;

  double r_of_nu(double nu) const { return polyval(f, nu); }
  double E_ratio_of_r(double r) const { return polyval(h, r, 2); }
  double g(double r) const { return 1.0 / E_ratio_of_r(r); }
};

inline fit fit_table(const table& t) {
  if (t.points.size() < 5) beamdem::detail::fail("calibration::fit_table: ", t.points.size(), " points; needs >= 5");
  std::vector<double> r, nu, h;
  for (const auto& pnt : t.points) r.push_back(pnt.r_mu), nu.push_back(pnt.nu_M), h.push_back(pnt.E_ratio);
  fit F;
  F.packing = t.packing;
  F.f = polyfit(nu, r, 4);
  F.h = polyfit(r, h, 3, 2);
  F.nu_min = *std::min_element(nu.begin(), nu.end());
  F.nu_max = *std::max_element(nu.begin(), nu.end());
  F.r_min = *std::min_element(r.begin(), r.end());
  F.r_max = *std::max_element(r.begin(), r.end());
  for (std::size_t i = 0; i < r.size(); ++i) {
    const double ef = std::abs(F.r_of_nu(nu[i]) - r[i]), eh = std::abs(F.E_ratio_of_r(r[i]) / h[i] - 1);
    F.f_rms += ef * ef, F.h_rms += eh * eh;
    F.f_max = std::max(F.f_max, ef), F.h_max = std::max(F.h_max, eh);
  }
  F.f_rms = std::sqrt(F.f_rms / r.size());
  F.h_rms = std::sqrt(F.h_rms / r.size());
  return F;
}

struct beam_parameters {
  double E_mu = 0;  ///< Pa
  double r_mu = 0;
};

/// (E_mu, r_mu) for a target (E_M, nu_M) with the fitted relations; a nu_M outside the
/// table's range is an error that states the range.
inline beam_parameters calibrate(double E_M, double nu_M, const fit& F) {
  require_positive("calibrate: E_M (Pa)", E_M);
  require_finite("calibrate: nu_M", nu_M);
  if (!(nu_M >= F.nu_min && nu_M <= F.nu_max))
    beamdem::detail::fail("calibrate: nu_M = ", nu_M, " is outside the achievable range [", F.nu_min, ", ", F.nu_max,
                          "] of the packing (", F.packing.str(), ") with r_mu in [", F.r_min, ", ", F.r_max,
                          "]; a beam lattice of this packing cannot reach it");
  beam_parameters b;
  b.r_mu = F.r_of_nu(nu_M);
  b.E_mu = F.g(b.r_mu) * E_M;
  return b;
}
inline beam_parameters calibrate(double E_M, double nu_M, const table& t) { return calibrate(E_M, nu_M, fit_table(t)); }

}  // namespace beamdem::calibration
