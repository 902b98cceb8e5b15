// beamdem/scenes/quasi_static_fracture.hpp: the fracture path of the diametral compression
// test as a sequence of linear solves, one event per critical bond (sequentially linear
// analysis, as in the lattice models of Schlangen & van Mier). docs/model.md,
// "Quasi-static fracture".
//
// For the current set of unbroken bonds:
//   1. solve the linear elastic equilibrium K u = g of the stress-free rest state for a
//      reference approach delta_ref of the two platen groups (group a moved by +delta_ref / 2
//      along x, group b by -delta_ref / 2; every other prescribed particle held): K is the
//      bonds' tangent at rest over the free dofs (free_dofs, integrate/direct_static.hpp),
//      g the loads the prescribed displacements put on the free dofs;
//   2. every unbroken bond's criterion ratio, c_k its strength factor (1 without):
//        max_tensile_stress    r = sigma / (c_k sigma_f), the beam stresses
//                              sigma = N / S + |M| a / I, tau = |V| / S + |T| a / J of the
//                              bond's linearised deformation (cohesive_beam::stresses);
//        tensile_shear         the larger of that and tau / (c_k tau_f) (mode shear);
//        local_tensile_stress  r = n . sigma_b . n / (c_k sigma_f), sigma_b the mean of its
//                              ends' halo stresses (Zhou tensors over `smoothing` bond rings,
//                              as bond_forces::check_local_stress; laws/failure.hpp);
//        local_tensile_shear   the larger of that and the beam's tau / (c_k tau_f);
//      every ratio is positively homogeneous of degree 1 in the displacements;
//   3. the field is proportional to delta, so the bond of the largest ratio r_max is
//      exactly critical at the load factor 1 / r_max: the event is recorded at
//      delta = delta_ref / r_max, F = F_ref / r_max; that bond breaks (and with a tolerance
//      t > 0 every bond with r >= (1 - t) r_max at once);
//   4. its element stiffness leaves K (a rank-3 change in 2D, rank 6 in 3D); the next
//      solve runs through reused_factor (CG preconditioned by the last factor,
//      solvers/linear_solver.hpp) when the backend offers update(), refactorising when
//      it pays: when the last solve took longer than the mean cost of a solve since the
//      last factorisation, that factorisation included (the rule that minimises the mean
//      cost per solve for solve costs that grow with the changes).
// It stops when the load of a step falls below stop_fraction F_max after bonds broke,
// when no chain of unbroken bonds links the two groups (the body split), at max_events
// steps, or when no bond is loaded towards its strength.
//
// Linearity: the bonds are linearised exactly about the rest state
// (integrate/linear_tangent.hpp, linear_bond_tangent), so removing a bond removes exactly
// what it added to K.
//
// Checks at every step (beamdem::error when they fail; a run never returns an unchecked
// field): the equilibrium residual ||g_free|| / F (torques over the particle radius, as
// relax.hpp) below residual_limit, and Clapeyron's identity U = F delta / 2 (the stored
// energy of the linear state and the work of the platens) to energy_limit.
//
// Fragments. A cluster that breaks loose (no chain of unbroken bonds to a prescribed
// particle; floating_particles) is tied to its place by a diagonal spring of
// floating_stiffness times the mean diagonal of K on each of its dofs, as direct_static
// ties them: its loads are self-equilibrated, so it stays at rest, unstrained, and K stays
// positive definite.
#pragma once

#include <beamdem/core/bonds.hpp>
#include <beamdem/core/error.hpp>
#include <beamdem/core/particles.hpp>
#include <beamdem/effects/bond_forces.hpp>
#include <beamdem/scenes/diametral_compression.hpp>
#include <beamdem/scenes/quasi_static_fracture_options.hpp>
#include <beamdem/scenes/quasi_static_fracture_path.hpp>
#include <beamdem/solvers/linear_solver.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace beamdem {

/// The fracture path of a diametral compression test with rigid, stuck platens: its
/// reference particles and a copy of its bonds (the test's own are untouched); the
/// reference solve moves each platen by strain * R. Fills sigma_BTS = F_max / (pi R h)
/// and the crack length along the loaded diameter. broken, if given, receives the bonds'
/// broken flags at the end (for output).
template <Space Sp, LinearSolver Solver>
quasi_static_fracture_result quasi_static_fracture(const diametral_compression<Sp>& test,
                                                   const quasi_static_fracture_options& o, Solver& solver,
                                                   std::vector<char>* broken = nullptr) {
  if (test.sprung())
    detail::refuse("quasi_static_fracture: the platens must be rigid (platens = rigid), not sprung: the path moves "
                 "prescribed particles");
  using law = typename diametral_compression<Sp>::law;
  const particles<Sp> p = test.reference_particles();
  bonds<Sp, law> b = test.get_scene().template get<bond_forces<law>>().b;
  const double R = test.options().R;
  quasi_static_fracture_options oo = o;
  if (o.criterion == "local_tensile_stress" || o.criterion == "local_tensile_shear") {  // the body's solid fraction and the tablet's height
    const double lambda = test.options().lambda;
    double v = 0;
    for (index_t i = 0; i < p.size(); ++i) {
      const double ri = double(p.radius(i));
      v += Sp::dim == 3 ? 4.0 / 3.0 * std::numbers::pi * ri * ri * ri : std::numbers::pi * ri * ri;
    }
    const double body = std::numbers::pi * R * R * (1 - lambda * lambda) * (Sp::dim == 3 ? test.options().h : 1.0);
    if (oo.phi == 0) oo.phi = v / body;
    if constexpr (Sp::dim == 2) oo.thickness = test.options().h;
  }
  quasi_static_fracture_result r = quasi_static_fracture(p, b, diametral_compression<Sp>::left_group,
                                                         diametral_compression<Sp>::right_group,
                                                         2 * test.platen_displacement(), oo, solver);
  r.sigma_BTS = test.stress_unit(r.F_max);
  constexpr int bins = 40;  // 0.05 R each over [-R, R]
  std::vector<char> hit(bins, 0);
  for (const auto& e : r.events)
    if (std::abs(e.y) <= 0.1 * R) hit[static_cast<std::size_t>(std::clamp(int(std::floor((e.x + R) / (0.05 * R))), 0, bins - 1))] = 1;
  r.crack_length = double(std::count(hit.begin(), hit.end(), 1)) / bins;
  if (broken) {
    broken->resize(static_cast<std::size_t>(b.size()));
    for (index_t k = 0; k < b.size(); ++k) (*broken)[static_cast<std::size_t>(k)] = char(b.state[static_cast<std::size_t>(k)].broken);
  }
  return r;
}

/// The same on reused_factor<eigen_ldlt>.
template <Space Sp>
quasi_static_fracture_result quasi_static_fracture(const diametral_compression<Sp>& test,
                                                   const quasi_static_fracture_options& o) {
  reused_factor<eigen_ldlt> solver;
  return quasi_static_fracture(test, o, solver);
}

}  // namespace beamdem
