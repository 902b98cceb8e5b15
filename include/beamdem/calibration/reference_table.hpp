// beamdem/calibration/reference_table.hpp: the shipped calibration tables of the
// reference packings, with their provenance, and calibrate() by packing description.
//
//   3D: phi 0.64, Z 7.5, CV 0.3 (the tablet of the paper); 2D: phi 0.82, Z 5.0, CV 0.3
//   (plane stress, thickness one mean diameter); both with the min_bonds = 3
//   densification of bond_network.hpp. phi and Z hold in the core of each
//   sample (calibration::make_sample), the bulk of a large tablet.
//   2D deflated (deflated_table_2d): the same, packed to 0.835 and deflated to 0.82
//   (pack_options::compress_phi), the main job's 2D packing
//   (docs/packing.md, "Compress, then deflate"; docs/calibration.md, "The deflated 2D
//   packing").
//
// Each row: r_mu, then mean and standard deviation over the seeds of nu_M and E_M / E_mu,
// each sample's value being the mean of tension along every axis (3 in 3D, 2 in 2D),
// E_mu = 1 GPa, strain 1e-4, relax tolerance 1e-5, fit region 2 mean diameters from the
// faces, beam nu_mu = 0.3. Regenerate with (Release build, ~10 min on one core):
//   scripts/calibration_sweep.sh build/calib
// which runs
//   calibration --sweep --dim 3 --particles 20000 --seeds 1,2,3,4,5 --axes 3 --csv ...
//   calibration --sweep --dim 2 --particles 20000 --seeds 1,2,3,4,5 --axes 2 --csv ...
//   calibration --sweep --dim 2 --compress-phi 0.835 --particles 20000 --seeds 1,2,3,4,5 --axes 2 --csv ...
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
      {0.20, 0.311298, 0.001857, 0.0180472, 0.0000773},
      {0.30, 0.283230, 0.001541, 0.0481293, 0.0001645},
      {0.40, 0.254632, 0.001307, 0.0992636, 0.0002847},
      {0.50, 0.225812, 0.001106, 0.1767128, 0.0004510},
      {0.60, 0.196768, 0.000953, 0.2858273, 0.0006909},
      {0.70, 0.167485, 0.000804, 0.4320749, 0.0010364},
      {0.80, 0.137980, 0.000684, 0.6209823, 0.0015103},
      {0.90, 0.108287, 0.000576, 0.8580832, 0.0021356},
      {1.00, 0.078438, 0.000489, 1.1488416, 0.0029255},
    }};
  static const table t2{packing_description::reference(2), 20000, {1, 2, 3, 4, 5}, 1e-4, 0.3, 2.0, 1.0, 1e-5,
    "calibration --sweep --dim 2 --particles 20000 --seeds 1,2,3,4,5 --axes 2",
    {
      // {r_mu, nu_M, nu_M_sd, E_M/E_mu, E_M/E_mu_sd}
      {0.20, 0.448676, 0.002955, 0.0228109, 0.0003168},
      {0.30, 0.407395, 0.002419, 0.0566343, 0.0006137},
      {0.40, 0.363758, 0.002129, 0.1103184, 0.0010065},
      {0.50, 0.320003, 0.001920, 0.1872138, 0.0015158},
      {0.60, 0.277047, 0.001739, 0.2904161, 0.0021426},
      {0.70, 0.235224, 0.001758, 0.4228270, 0.0029110},
      {0.80, 0.194380, 0.001644, 0.5871918, 0.0038001},
      {0.90, 0.154610, 0.001511, 0.7860301, 0.0048335},
      {1.00, 0.116176, 0.001601, 1.0216262, 0.0060021},
    }};
  // clang-format on
  if (dim != 2 && dim != 3) beamdem::detail::fail("calibration::reference_table: dim = ", dim, " must be 2 or 3");
  return dim == 2 ? t2 : t3;
}

/// The shipped table of the deflated 2D packing: the 2D reference packing packed to
/// compress_phi = 0.835, then deflated to phi 0.82 (the main job's 2D default).
inline const table& deflated_table_2d() {
  // clang-format off
  static const table t{packing_description::deflated_2d(), 20000, {1, 2, 3, 4, 5}, 1e-4, 0.3, 2.0, 1.0, 1e-5,
    "calibration --sweep --dim 2 --compress-phi 0.835 --particles 20000 --seeds 1,2,3,4,5 --axes 2",
    {
      // {r_mu, nu_M, nu_M_sd, E_M/E_mu, E_M/E_mu_sd}
      {0.20, 0.450784, 0.002553, 0.0237983, 0.0001746},
      {0.30, 0.408497, 0.002358, 0.0586437, 0.0003354},
      {0.40, 0.363916, 0.002134, 0.1137564, 0.0005185},
      {0.50, 0.319276, 0.001906, 0.1925798, 0.0007123},
      {0.60, 0.275328, 0.001701, 0.2983107, 0.0009137},
      {0.70, 0.232755, 0.001581, 0.4339060, 0.0011314},
      {0.80, 0.190961, 0.001465, 0.6022249, 0.0013489},
      {0.90, 0.150421, 0.001332, 0.8058211, 0.0015893},
      {1.00, 0.111127, 0.001214, 1.0470444, 0.0018590},
    }};
  // clang-format on
  return t;
}

/// The shipped table of the packing `pd`, or nullptr if none is shipped for it.
inline const table* shipped_table(const packing_description& pd) {
  for (const table* t : {&reference_table(3), &reference_table(2), &deflated_table_2d()})
    if (t->packing.matches(pd, 1e-9)) return t;
  return nullptr;
}

/// (E_mu, r_mu) for a target (E_M, nu_M) from the shipped table of the packing `pd`; a
/// packing without a shipped table is an error that says how to make one.
inline beam_parameters calibrate(double E_M, double nu_M, const packing_description& pd) {
  if (const table* t = shipped_table(pd)) return calibrate(E_M, nu_M, *t);
  beamdem::detail::fail("calibrate: no shipped calibration table for the packing (", pd.str(), "); shipped: (",
                        reference_table(3).packing.str(), "), (", reference_table(2).packing.str(), ") and (",
                        deflated_table_2d().packing.str(),
                        "). Make one with `calibration --sweep` (examples/04_calibration) and pass it to calibrate()");
}

}  // namespace beamdem::calibration
