// examples/04_calibration/virtual_tests.hpp: what the calibration example's translation
// units share, the virtual tests main.cpp runs on its samples: measure, the elastic test
// along each axis, and tension_peak, the strength test to the peak. main.cpp reads the
// command line, packs the samples, makes the sweep's table and reports, and only declares
// the tests; virtual_tests_def.hpp defines them, and virtual_tests_2.cpp and
// virtual_tests_3.cpp instantiate both for one dimension each (the two tests share most
// of their instantiations, the scene and the relax). The split keeps each unit's compile
// under a minute and 1.5 GB (docs/build-cost.md).
#pragma once

#include <beamdem/calibration/elastic.hpp>
#include <beamdem/calibration/strength.hpp>

#include <vector>

namespace calib {

namespace cal = beamdem::calibration;

/// The elastic test of one sample averaged over the tested axes, with each axis's E_M, nu_M.
struct measured {
  double E_M = 0, nu_M = 0, E_reaction = 0, residual = 0, energy = 0, kinetic = 0, seconds = 0;
  std::vector<double> E_axes, nu_axes;
  long long steps = 0;
};

/// The virtual tension test of calibration/elastic.hpp along the first `axes` axes of s,
/// a line per axis on stdout; throws when a relax does not converge.
template <int D>
measured measure(const cal::sample<D>& s, double E_mu, double r_mu, int axes, double tol);

/// The quasi-static tension test of calibration/strength.hpp to the peak (cal::tension_strength).
template <int D>
cal::strength_result tension_peak(const cal::sample<D>& s, double E_mu, double r_mu, const std::vector<double>& factor,
                                  const cal::strength_options& o);

}  // namespace calib
