// beamdem/laws/failure_criterion.hpp: the contract of a bond failure criterion, the policy
// a bond law takes as its Failure parameter (cohesive_beam<Space, Failure>,
// parallel_bond<Space, Failure>). docs/model.md, "Beam failure", gives the criteria the
// library ships (laws/failure.hpp).
#pragma once

#include <beamdem/laws/failure.hpp>

#include <concepts>
#include <cstdint>

namespace beamdem {

/// A failure criterion F for bonds of scalar S. Requirements, in the order bond_forces
/// relies on them:
///
/// - `F::enabled` is a constant expression convertible to bool. false means the bonds
///   never break: bond_forces then compiles no check, no broken-flag scan and no record
///   (no_failure), and nothing else below is asked of F.
/// - If enabled, F is either a per-bond criterion or a local-stress criterion:
///   * per bond: `f.check(k, st)` with k the bond index (std::int64_t) and st the bond's
///     stresses (beam_stresses<S>: sigma, the largest tensile stress, and tau, the largest
///     shear stress, in Pa, as the law's stresses() computes them) returns a failure_mode:
///     none, or the mode in which bond k breaks. It is called once per bond and evaluation,
///     concurrently for different bonds, so it must not modify shared state (it is const).
///   * local stress: `F::local_stress` names a constant (its presence selects this
///     branch), `f.check_local(k, sigma_n)` answers for the normal stress sigma_n (Pa) of
///     the continuum across bond k, and F carries `phi` (solid fraction of the body, in
///     (0, 1]), `thickness` (2D depth, m) and `smoothing` (bond rings of the local halo),
///     which bond_forces::check_local_stress reads.
template <class F, class S>
concept per_bond_criterion = requires(const F& f, std::int64_t k, const beam_stresses<S>& st) {
  { f.check(k, st) } -> std::same_as<failure_mode>;
};
template <class F, class S>
concept local_stress_criterion = requires(const F& f, std::int64_t k, S sigma_n) {
  F::local_stress;
  { f.check_local(k, sigma_n) } -> std::same_as<failure_mode>;
  { f.phi } -> std::convertible_to<double>;
  { f.thickness } -> std::convertible_to<double>;
  { f.smoothing } -> std::convertible_to<int>;
};
template <class F, class S>
concept FailureCriterion = requires {
  { F::enabled } -> std::convertible_to<bool>;
} && (!F::enabled || per_bond_criterion<F, S> || local_stress_criterion<F, S>);

}  // namespace beamdem
