// examples/05_diametral_compression/snapshot.hpp: what the main job's .vtp files hold
// (docs/outputs.md, "The main job's files"): the particles with their displacement,
// velocity and full stress tensors (Zhou and halo) with principal values, and one line
// cell per bond with its loads. run.hpp writes the solved state (stress.vtp), fracture.hpp
// the time series of the run to failure (fracture.pvd).
#pragma once

#include "job.hpp"

#include <beamdem/io/pvd.hpp>
#include <beamdem/stress/halo.hpp>
#include <beamdem/stress/zhou.hpp>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace job {

/// The halo stress at every particle costs O(particles x halo particles); above this
/// many particles it is left out of the .vtp files unless --vtk-halo asks for it, and the
/// run says so on stderr and in summary.json (vtk_omitted).
inline constexpr long long vtk_halo_limit = 500000;

/// Whether the halo arrays go into the .vtp files of a run of n particles.
inline bool vtk_with_halo(const args& a, long long n) { return a.vtk_halo || n <= vtk_halo_limit; }

/// Per-bond loads at the current positions and orientations, from the law's elastic
/// response (zero for a broken bond): normal_force N = -f . n, the axial force (N, tension > 0; the beam's k_n (L - L0)),
/// moment_i and moment_j (N m, the moments the beam exerts on its ends; 2D: the z
/// component as a scalar) and beam_stress sigma = N / S + |M| a / I (Pa), the stress the
/// beam criterion compares with its strength. `sigma` receives beam_stress.
template <class Sp, class Law>
void bond_cells(bd::io::vtp_writer<Sp>& w, const bd::particles<Sp>& p, const bd::bonds<Sp, Law>& b, std::vector<double>& sigma) {
  const std::size_t n = static_cast<std::size_t>(b.size());
  std::vector<double> N(n, 0.0);
  sigma.assign(n, 0.0);
  std::vector<std::uint8_t> broken(n, 0);
  using moment = std::conditional_t<Sp::dim == 2, double, Eigen::Vector3d>;
  std::vector<moment> mi(n), mj(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto& st = b.state[k];
    if constexpr (Sp::dim == 2) mi[k] = mj[k] = 0.0;
    else mi[k] = mj[k] = Eigen::Vector3d::Zero();
    if (st.broken) {
      broken[k] = 1;
      continue;
    }
    const bd::index_t i = b.ends[k][0], j = b.ends[k][1];
    const auto d = Law::deform_chord(st, p.chord(i, j), p.q.col(i), p.q.col(j));
    const auto l = Law::loads(st, d);
    N[k] = -double(l.f.dot(d.n));  // f acts on j; its shear part is normal to the chord
    sigma[k] = double(Law::stresses(st, d, l).sigma);
    if constexpr (Sp::dim == 2) mi[k] = double(l.mi(0)), mj[k] = double(l.mj(0));
    else mi[k] = l.mi.template cast<double>(), mj[k] = l.mj.template cast<double>();
  }
  w.cell_scalar("normal_force", N);
  if constexpr (Sp::dim == 2) w.cell_scalar("moment_i", mi).cell_scalar("moment_j", mj);
  else w.cell_vector("moment_i", mi).cell_vector("moment_j", mj);
  w.cell_scalar("beam_stress", sigma).cell_scalar("broken", broken);
}

/// Point data of one state: positions, id, radius, group, velocity, displacement from the
/// reference (stress-free) particles, the Zhou stress of every particle and, when
/// `with_halo`, the halo stress at every particle's reference position, both as full
/// tensors with principal values, divided by `unit` (1: Pa; F / (pi R h): the normalised
/// stresses of the summary, names ending in _star).
template <class Sp, class Law>
void point_fields(bd::io::vtp_writer<Sp>& w, const bd::particles<Sp>& p, const bd::particles<Sp>& p_ref,
                  const bd::bonds<Sp, Law>& b, const bd::cylinder<Sp>& body, const snapshot_inputs& in, bool with_halo,
                  double unit, const std::string& suffix) {
  w.points(p, p_ref);
  const auto M = bd::zhou_tensors(p, b);
  auto zs = bd::particle_stress(p, M, in.phi, in.thickness);
  for (auto& s : zs) s /= unit;
  w.point_tensor("zhou_stress" + suffix, zs, bd::io::with_principal);
  if (with_halo) {
    const bd::halo_estimator<Sp> halo(body, in.halo, p_ref, M, in.thickness);
    const auto hv = halo.at_particles(p_ref);
    std::vector<bd::stress_tensor<Sp::dim>> hs(hv.size());
    for (std::size_t k = 0; k < hv.size(); ++k) hs[k] = hv[k].stress / unit;
    w.point_tensor("halo_stress" + suffix, hs, bd::io::with_principal);
  }
}

}  // namespace job
