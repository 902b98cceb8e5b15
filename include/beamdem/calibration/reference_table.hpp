// beamdem/calibration/reference_table.hpp: the shipped calibration tables of the
// reference packings, with their provenance, and calibrate() by packing description.
//
//   3D: phi 0.64, Z 7.5, CV 0.3 (the tablet of the paper); 2D: phi 0.82, Z 5.0, CV 0.3
//   (plane stress, thickness one mean diameter). phi and Z hold in the core of each
//   sample (calibration::make_sample), the bulk of a large tablet.
//
// Each row: r_mu, then mean and standard deviation over the seeds of nu_M and E_M / E_mu,
// each sample's value being the mean of tension along every axis (3 in 3D, 2 in 2D),
// E_mu = 1 GPa, strain 1e-4, relax tolerance 1e-5, fit region 2 mean diameters from the
// faces, beam nu_mu = 0.3. Regenerate with (Release build, ~10 min on one core):
//   scripts/calibration_sweep.sh build/calib
// which runs
//   calibration --sweep --dim 3 --particles 20000 --seeds 1,2,3,4,5 --axes 3 --csv ...
//   calibration --sweep --dim 2 --particles 20000 --seeds 1,2,3,4,5 --axes 2 --csv ...
// and prints these rows. docs/calibration.md shows the curves, fits and convergence.
#pragma once

#include <beamdem/calibration/elastic.hpp>

#include <string>

namespace beamdem::calibration {

/// The shipped table of the reference packing of dimension dim (2 or 3).
inline const table& reference_table(int dim = 3) {
  // clang-format off
  static const table t3{packing_description::reference(3), 20000, {1, 2, 3, 4, 5}, 1e-4, 0.3, 2.0, 1.0, 1e-5,
    "calibration --sweep --dim 3 --particles 20000 --seeds 1,2,3,4,5 --axes 3",
    {
      // {r_mu, nu_M, nu_M_sd, E_M/E_mu, E_M/E_mu_sd}
      {0.20, 0.312056, 0.001085, 0.0182140, 0.0000957},
      {0.30, 0.283957, 0.000949, 0.0484755, 0.0002162},
      {0.40, 0.255274, 0.000856, 0.0998815, 0.0004018},
      {0.50, 0.226359, 0.000774, 0.1777266, 0.0006693},
      {0.60, 0.197219, 0.000709, 0.2873966, 0.0010373},
      {0.70, 0.167846, 0.000652, 0.4343876, 0.0015311},
      {0.80, 0.138242, 0.000617, 0.6242631, 0.0021628},
      {0.90, 0.108458, 0.000590, 0.8626051, 0.0029554},
      {1.00, 0.078517, 0.000560, 1.1549241, 0.0039339},
    }};
  static const table t2{packing_description::reference(2), 20000, {1, 2, 3, 4, 5}, 1e-4, 0.3, 2.0, 1.0, 1e-5,
    "calibration --sweep --dim 2 --particles 20000 --seeds 1,2,3,4,5 --axes 2",
    {
      // {r_mu, nu_M, nu_M_sd, E_M/E_mu, E_M/E_mu_sd}
      {0.20, 0.444027, 0.001809, 0.0228979, 0.0002786},
      {0.30, 0.404029, 0.001496, 0.0567631, 0.0006006},
      {0.40, 0.361457, 0.001280, 0.1104356, 0.0010690},
      {0.50, 0.318596, 0.001087, 0.1872342, 0.0017188},
      {0.60, 0.276356, 0.001060, 0.2902363, 0.0025671},
      {0.70, 0.235083, 0.001241, 0.4223393, 0.0036481},
      {0.80, 0.194751, 0.001349, 0.5862748, 0.0049495},
      {0.90, 0.155449, 0.001603, 0.7845555, 0.0065154},
      {1.00, 0.117328, 0.001949, 1.0194843, 0.0083494},
    }};
  // clang-format on
  if (dim != 2 && dim != 3) beamdem::detail::fail("calibration::reference_table: dim = ", dim, " must be 2 or 3");
  return dim == 2 ? t2 : t3;
}

/// (E_mu, r_mu) for a target (E_M, nu_M) from the shipped table of the packing `pd`; a
/// packing without a shipped table is an error that says how to make one.
inline beam_parameters calibrate(double E_M, double nu_M, const packing_description& pd) {
  if (pd.dim == 2 || pd.dim == 3) {
    const table& t = reference_table(pd.dim);
    if (t.packing.matches(pd, 1e-9)) return calibrate(E_M, nu_M, t);
  }
  beamdem::detail::fail("calibrate: no shipped calibration table for the packing (", pd.str(),
                        "); shipped: (", reference_table(3).packing.str(), ") and (", reference_table(2).packing.str(),
                        "). Make one with `calibration --sweep` (examples/04_calibration) and pass it to calibrate()");
}

}  // namespace beamdem::calibration
