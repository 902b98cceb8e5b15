// examples/05_diametral_compression/bpm.hpp: --law bpm, the parallel bond's parameters for
// the material (E_M, nu_M) by the elastic virtual test on a sample of the run's own packing
// (calibration/parallel_bond.hpp, docs/laws.md "Calibrating the parallel bond"): 1,500
// discs in 2D, 3,000 spheres in 3D (seconds). Instantiated once per dimension in
// bpm_<D>.cpp, the only units that instantiate the virtual test (both in one unit took
// 1,490 MiB to compile).
#pragma once

#include "job.hpp"

#include <beamdem/calibration/parallel_bond.hpp>

#include <chrono>
#include <cstdio>

namespace job {

/// calibrate_bpm (job.hpp) in dimension D: prints what it did; throws beamdem::error when
/// nu_M is out of reach.
template <int D>
void calibrate_bpm_in(args& a) {
  namespace cal = beamdem::calibration;
  const auto t0 = std::chrono::steady_clock::now();
  const long long n = D == 2 ? 1500 : 3000;
  std::printf("calibrating the parallel bond for E_M = %g Pa, nu_M = %g on a sample of %lld particles of the run's "
              "packing (%s) ...\n",
              a.plan.p.beams.E_M, a.plan.p.beams.nu_M, n, a.plan.packing.str().c_str());
  std::fflush(stdout);
  const auto smp = cal::make_sample<D>(a.plan.packing, static_cast<beamdem::index_t>(n), a.o().seed);
  cal::bpm_calibration_options co;
  co.lambda = a.bpm.lambda;
  const auto r = cal::calibrate_bpm<D>(smp, a.plan.p.beams.E_M, a.plan.p.beams.nu_M, co);
  auto& b = a.bpm;
  b.E_c = r.E_c, b.kn_over_ks = r.kn_over_ks, b.calibrated = true;
  b.E_M_check = r.check.E_M, b.nu_M_check = r.check.nu_M;
  b.sample_particles = smp.p.size(), b.tests = r.tests;
  b.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("  calibration  E_c = %.6g Pa, k_n / k_s = %.4g at lambda_b = %g: the sample gives E_M = %.4g Pa, "
              "nu_M = %.4f (%d virtual tests, %.1f s)\n",
              b.E_c, b.kn_over_ks, b.lambda, b.E_M_check, b.nu_M_check, b.tests, b.seconds);
}

}  // namespace job

extern template void job::calibrate_bpm_in<2>(job::args&);
extern template void job::calibrate_bpm_in<3>(job::args&);
