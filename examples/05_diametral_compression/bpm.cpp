// examples/05_diametral_compression: --law bpm, the parallel bond's parameters for the
// material (E_M, nu_M) by the elastic virtual test on a sample of the run's own packing
// (calibration/parallel_bond.hpp, docs/laws.md "Calibrating the parallel bond"): about
// 1,500 discs in 2D (seconds) or 3,000 spheres in 3D (about a minute). Its own
// translation unit: the only one that instantiates the virtual test.
#include "job.hpp"

#include <beamdem/calibration/parallel_bond.hpp>

#include <chrono>
#include <cstdio>

namespace {

template <int D>
void calibrate_in(job::args& a) {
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

}  // namespace

void job::calibrate_bpm(args& a) {
  if (a.bpm.E_c > 0 && a.bpm.kn_over_ks > 0) return;  // given
  if (a.plan.p.dim == 2) calibrate_in<2>(a);
  else calibrate_in<3>(a);
}
