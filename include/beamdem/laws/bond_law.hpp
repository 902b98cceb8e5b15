// beamdem/laws/bond_law.hpp: the contract of a bond law, what bonds<>, bond_forces,
// direct_static and linear_bond_tangent ask of the law they are templated on. The library
// ships two: cohesive_beam (laws/cohesive_beam.hpp) and parallel_bond (laws/parallel_bond.hpp);
// docs/laws.md says when to choose which.
//
// A law is a small type with a per-bond state and static functions of that state: the
// generic code never looks inside the state (except its broken flag) or inside the law's
// deformation. Its own deformation measures, its own stiffness: the law says what they are.
#pragma once

#include <beamdem/core/bonds.hpp>
#include <beamdem/core/particles.hpp>
#include <beamdem/core/space.hpp>
#include <beamdem/laws/failure.hpp>
#include <beamdem/laws/failure_criterion.hpp>

#include <concepts>
#include <cstdint>

namespace beamdem {

/// Velocities of the two ends of a bond, for stiffness-proportional (Rayleigh) damping.
template <Space Sp>
struct end_rates {
  typename Sp::vector vi, vj;
  typename Sp::angular wi, wj;
};

/// A bond's linearised stiffness about its chord, as magnitudes (each >= 0), for the step
/// bound of bond_forces::stable_dt (docs/model.md, "Time step"). For any two-node element:
template <class S>
struct bond_stiffness {
  S axial;      ///< force along the chord per unit stretch (N/m)
  S shear;      ///< transverse force per unit transverse offset of the ends (N/m)
  S coupling;   ///< largest end moment per unit transverse offset, = transverse force per unit end rotation (N)
  S rot_self;   ///< largest bending moment at an end per unit rotation of that end (N m)
  S rot_other;  ///< |bending moment at one end per unit rotation of the other| (N m)
  S twist;      ///< |moment along the chord per unit twist of either end| (N m, 0 in 2D)
};

/// The beam's name for bond_stiffness, kept for code written before the second law.
template <class S>
using beam_stiffness = bond_stiffness<S>;

/// A bond law L. Requirements (Sp = L::space_type, S its scalar, st a `const L::state&`,
/// d a `const L::deformation&`, dx the chord x_j - x_i, qi and qj orientation coefficient
/// columns as particles<Sp>::q holds them):
///
/// - `L::space_type` is a Space; `L::state` the per-bond state, with a member `broken`
///   (std::uint8_t: 0 while the bond holds; bond_forces writes 1 + failure_mode into it
///   and tests it before every evaluation); `L::deformation` the law's own generalised
///   deformations of one bond, with members `n` (unit chord) and `L` (its length, m).
/// - `L::failure_type` satisfies FailureCriterion<F, S>, and `L::can_break` is
///   `failure_type::enabled` (a constant expression).
/// - `law.make_state(p, i, j)` (a const member: the law's parameters) returns the state of
///   a new bond (i, j) whose current configuration is its stress-free reference; it
///   throws beamdem::error, naming the value, for a bond it cannot make (zero length).
/// - `L::deform_chord(st, dx, qi, qj)` returns the deformation at the current chord and
///   orientations. It must be objective: a rigid rotation of both ends and the chord
///   leaves every scalar measure unchanged and turns the vector ones with it.
/// - `L::loads(st, d)` returns the bond_load<Sp> of a deformation: the force f on j (-f on
///   i) and the moments mi, mj, with mi + mj + dx x f = 0 (no net moment).
/// - `L::evaluate(st, xi, xj, qi, qj)` is loads(st, deform_chord(st, xj - xi, qi, qj)).
/// - `L::strain_energy(st, d)` the energy (J) stored by a deformation, and
///   `L::energy_chord(st, dx, qi, qj)` that of the current configuration; the loads must
///   be its negative gradient to first order, so that an undamped bonded set keeps its
///   energy.
/// - `L::linear_deformation(st, n, L, du, ti, tj)` the deformation, to first order, of
///   small end displacements du = u_j - u_i and small end rotations ti, tj (rotation
///   vectors, world frame) of a bond of chord n, length L: linear_bond_tangent builds the
///   exact rest tangent from it and loads().
/// - `L::damping(st, n, L, r, beta)` the stiffness-proportional damping loads beta K v of
///   the end velocities r (end_rates<Sp>) at chord n, length L.
/// - `L::stiffness(st)` returns bond_stiffness<S>, the magnitudes of the law's linearised
///   stiffness (for the critical time step).
/// - `L::stresses(st, d, load)` returns beam_stresses<S>: the largest tensile and shear
///   stresses (Pa) in the bond's cross-section, what a failure criterion compares.
///
/// Optional, detected where used: `L::template batch_loads<W>(...)` (SIMD loads of W bonds,
/// laws/cohesive_beam.hpp), `L::uniaxial_energy` and `L::scale_stiffness` (the surface
/// correction, packing/surface_correction.hpp), `L::template strain_energy<double>` (the
/// energy in double for float states).
template <class L>
concept BondLaw =
    requires {
      typename L::space_type;
      typename L::state;
      typename L::deformation;
      typename L::failure_type;
      { L::can_break } -> std::convertible_to<bool>;
    } && Space<typename L::space_type> &&
    FailureCriterion<typename L::failure_type, typename L::space_type::scalar> &&
    requires(const L& law, const typename L::state& st, typename L::state& mst, const typename L::deformation& d,
             const particles<typename L::space_type>& p, index_t i, const typename L::space_type::vector& x,
             const typename L::space_type::angular& th,
             const Eigen::Matrix<typename L::space_type::scalar, L::space_type::orientation_dim, 1>& q,
             const end_rates<typename L::space_type>& r, typename L::space_type::scalar s,
             const bond_load<typename L::space_type>& load) {
      mst.broken = std::uint8_t(0);
      { st.broken } -> std::convertible_to<std::uint8_t>;
      { d.n } -> std::convertible_to<typename L::space_type::vector>;
      { d.L } -> std::convertible_to<typename L::space_type::scalar>;
      { law.make_state(p, i, i) } -> std::same_as<typename L::state>;
      { L::deform_chord(st, x, q, q) } -> std::same_as<typename L::deformation>;
      { L::loads(st, d) } -> std::same_as<bond_load<typename L::space_type>>;
      { L::evaluate(st, x, x, q, q) } -> std::same_as<bond_load<typename L::space_type>>;
      { L::strain_energy(st, d) } -> std::convertible_to<typename L::space_type::scalar>;
      { L::energy_chord(st, x, q, q) } -> std::convertible_to<typename L::space_type::scalar>;
      { L::linear_deformation(st, x, s, x, th, th) } -> std::same_as<typename L::deformation>;
      { L::damping(st, x, s, r, s) } -> std::same_as<bond_load<typename L::space_type>>;
      { L::stiffness(st) } -> std::same_as<bond_stiffness<typename L::space_type::scalar>>;
      { L::stresses(st, d, load) } -> std::same_as<beam_stresses<typename L::space_type::scalar>>;
    };

}  // namespace beamdem
