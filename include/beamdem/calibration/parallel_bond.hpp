// beamdem/calibration/parallel_bond.hpp: the parallel bond's parameters (E_c, k_n / k_s)
// for a target (E_M, nu_M) by the elastic virtual test (calibration/elastic.hpp,
// elastic_test_bpm) on the user's own sample. docs/laws.md, "Calibrating the parallel
// bond", gives the measured relations.
//
// The virtual test is linear in E_c (every spring is proportional to it), so E_M / E_c and
// nu_M depend on the bond radius multiplier lambda, the stiffness ratio k_n / k_s and the
// packing only. nu_M grows with k_n / k_s (softer shear springs let the sample contract
// more) and barely depends on lambda; E_M / E_c grows about as lambda^2 (the area of the
// normal springs). So lambda is chosen (1 by default, Potyondy and Cundall's value), k_n / k_s
// is found by bisection on log(k_n / k_s) until nu_M is within nu_tolerance of the target,
// and E_c = E_M / (E_M / E_c) follows exactly from the last test.
#pragma once

#include <beamdem/calibration/elastic.hpp>
#include <beamdem/core/error.hpp>

#include <algorithm>
#include <cmath>

namespace beamdem::calibration {

struct bpm_parameters {
  double E_c = 0;         ///< bond modulus (Pa)
  double lambda = 1;      ///< bond radius multiplier
  double kn_over_ks = 0;  ///< stiffness ratio k_n / k_s
  elastic_result check;   ///< the virtual test run again at the returned parameters
  int tests = 0;          ///< virtual tests run
};

struct bpm_calibration_options {
  double lambda = 1;                  ///< bond radius multiplier, kept fixed
  double ratio_lo = 0.5, ratio_hi = 50;  ///< bracket of k_n / k_s searched
  double nu_tolerance = 1e-3;         ///< |nu_M - target| at the end
  int max_tests = 30;
  elastic_options test;               ///< the virtual test's options
};

/// (E_c, lambda, k_n / k_s) whose virtual test on smp gives (E_M, nu_M). Throws
/// beamdem::error if nu_M lies outside what the bracket of k_n / k_s reaches (naming both
/// ends), or if the bisection does not reach nu_tolerance within max_tests tests.
template <int D, class S = double>
bpm_parameters calibrate_bpm(const sample<D>& smp, double E_M, double nu_M, const bpm_calibration_options& o = {}) {
  require_positive("calibrate_bpm: target E_M (Pa)", E_M);
  require_positive("calibrate_bpm: lambda", o.lambda);
  require_positive("calibrate_bpm: nu_tolerance", o.nu_tolerance);
  if (!(o.ratio_lo > 0 && o.ratio_hi > o.ratio_lo))
    beamdem::detail::fail("calibrate_bpm: bracket [", o.ratio_lo, ", ", o.ratio_hi, "] of k_n / k_s must satisfy 0 < lo < hi");
  bpm_parameters p;
  p.lambda = o.lambda;
  auto run = [&](double ratio) {
    ++p.tests;
    return elastic_test_bpm<D, S>(smp, 1.0, o.lambda, ratio, o.test);
  };
  double lo = std::log(o.ratio_lo), hi = std::log(o.ratio_hi);
  elastic_result rlo = run(o.ratio_lo), rhi = run(o.ratio_hi);
  if (!(nu_M >= rlo.nu_M && nu_M <= rhi.nu_M))
    beamdem::detail::fail("calibrate_bpm: nu_M = ", nu_M, " lies outside [", rlo.nu_M, ", ", rhi.nu_M,
                          "], the Poisson ratios of k_n / k_s in [", o.ratio_lo, ", ", o.ratio_hi, "] at lambda = ",
                          o.lambda, " on this sample");
  elastic_result r = std::abs(rlo.nu_M - nu_M) < std::abs(rhi.nu_M - nu_M) ? rlo : rhi;
  double ratio = std::abs(rlo.nu_M - nu_M) < std::abs(rhi.nu_M - nu_M) ? o.ratio_lo : o.ratio_hi;
  while (std::abs(r.nu_M - nu_M) > o.nu_tolerance) {
    if (p.tests >= o.max_tests)
      beamdem::detail::fail("calibrate_bpm: nu_M within ", o.nu_tolerance, " of ", nu_M, " not reached in ", o.max_tests,
                            " tests (last ", r.nu_M, " at k_n / k_s = ", ratio, ")");
    // nu_M is nearly linear in log(k_n / k_s): a secant step, kept inside the bracket
    const double t = (nu_M - rlo.nu_M) / (rhi.nu_M - rlo.nu_M);
    const double mid = lo + std::clamp(t, 0.1, 0.9) * (hi - lo);
    ratio = std::exp(mid);
    r = run(ratio);
    if (r.nu_M < nu_M) lo = mid, rlo = r;
    else hi = mid, rhi = r;
  }
  p.kn_over_ks = ratio;
  p.E_c = E_M / r.E_ratio;
  ++p.tests;
  p.check = elastic_test_bpm<D, S>(smp, p.E_c, o.lambda, ratio, o.test);
  return p;
}

}  // namespace beamdem::calibration
