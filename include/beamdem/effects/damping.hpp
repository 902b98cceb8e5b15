// beamdem/effects/damping.hpp: Rayleigh damping C = alpha M + beta K.
//
// The mass-proportional part -alpha m v (and -alpha I w) is applied here; the stiffness-
// proportional part beta K v is applied per bond by bond_forces, from the deformation
// rates, when the scene names this effect (docs/model.md, "Damping"). The modal damping
// ratio is zeta(omega) = alpha / (2 omega) + beta omega / 2.
#pragma once

#include <beamdem/core/error.hpp>
#include <beamdem/core/space.hpp>
#include <beamdem/detail/parallel.hpp>

#include <cmath>

namespace beamdem {

template <Space Sp>
struct rayleigh_damping {
  using space_type = Sp;
  using S = typename Sp::scalar;

  S alpha = S(0);  ///< mass-proportional coefficient (1/s)
  S beta = S(0);   ///< stiffness-proportional coefficient (s)

  rayleigh_damping() = default;
  rayleigh_damping(S alpha_, S beta_) : alpha(alpha_), beta(beta_) {
    if (!(alpha >= S(0)) || !std::isfinite(alpha)) detail::fail("rayleigh_damping: alpha = ", alpha, " must be finite and >= 0");
    if (!(beta >= S(0)) || !std::isfinite(beta)) detail::fail("rayleigh_damping: beta = ", beta, " must be finite and >= 0");
  }

  /// Damping ratio zeta at both angular frequencies omega1 < omega2 (rad/s).
  static rayleigh_damping from_ratio(S zeta, S omega1, S omega2) {
    require_zeta(zeta);
    require_positive("rayleigh_damping: omega1 (rad/s)", omega1);
    require_positive("rayleigh_damping: omega2 (rad/s)", omega2);
    return {S(2) * zeta * omega1 * omega2 / (omega1 + omega2), S(2) * zeta / (omega1 + omega2)};
  }
  /// Mass-proportional only, ratio zeta at omega (rad/s): alpha = 2 zeta omega.
  static rayleigh_damping mass_proportional(S zeta, S omega) {
    require_zeta(zeta);
    require_positive("rayleigh_damping: omega (rad/s)", omega);
    return {S(2) * zeta * omega, S(0)};
  }
  /// Stiffness-proportional only, ratio zeta at omega (rad/s): beta = 2 zeta / omega.
  static rayleigh_damping stiffness_proportional(S zeta, S omega) {
    require_zeta(zeta);
    require_positive("rayleigh_damping: omega (rad/s)", omega);
    return {S(0), S(2) * zeta / omega};
  }

  S ratio(S omega) const { return alpha / (S(2) * omega) + beta * omega / S(2); }

  /// -alpha m v and -alpha I w on the free particles. A prescribed particle (inverse mass
  /// or inertia 0) gets none: its motion is imposed, and a drag on it would only show up
  /// in the reaction that driven_groups reads.
  template <class Scene>
  void accumulate(Scene& s) const {
    if (alpha == S(0)) return;
    auto& p = s.p;
    detail::parallel_for(p.size(), [&](std::int64_t i) {
      if (p.inv_mass(i) > S(0)) p.f.col(i) -= alpha * p.mass(i) * p.v.col(i);
      if (p.inv_inertia(i) > S(0)) p.t.col(i) -= alpha * p.inertia(i) * p.w.col(i);
    });
  }

  /// Energy balance (opt in with track_dissipation): `dissipated` (J) accumulates the work
  /// of the mass-proportional forces, alpha sum (m v^2 + I w^2) over the free particles,
  /// by the trapezoid rule on the velocities at the ends of each step. The stiffness-
  /// proportional part (in bond_forces) is not counted: balances that need `dissipated`
  /// use beta = 0.
  bool track_dissipation = false;
  S dissipated = S(0);

  template <class Scene>
  void prepare(Scene& s) {
    power_ = track_dissipation ? power(s) : S(0);
  }
  /// Checkpoints (io/checkpoint.hpp): the dissipated energy and the last step's power.
  template <class Archive>
  void state(Archive& a) {
    a(dissipated, power_);
  }
  template <class Scene>
  void after_step(Scene& s, S dt) {
    if (!track_dissipation || alpha == S(0)) return;
    const S P = power(s);
    dissipated += dt * (power_ + P) / S(2);
    power_ = P;
  }
  /// Dissipated power alpha sum (m v^2 + I w^2) over the free particles (W).
  template <class Scene>
  S power(const Scene& s) const {
    const auto& p = s.p;
    return alpha * detail::ordered_sum<S>(p.size(), S(0), [&](std::int64_t i) {
      return (p.inv_mass(i) > S(0) ? p.mass(i) * p.v.col(i).squaredNorm() : S(0)) +
             (p.inv_inertia(i) > S(0) ? p.inertia(i) * p.w.col(i).squaredNorm() : S(0));
    });
  }

  /// The explicit step with viscous damping is stable for
  /// dt <= (2 / omega) (sqrt(1 + zeta^2) - zeta) at the highest frequency omega = 2 / dt_undamped.
  template <class Scene>
  S limit_dt(const Scene&, S dt_undamped) const {
    if (!std::isfinite(dt_undamped)) return dt_undamped;
    const S omega = S(2) / dt_undamped;
    const S z = ratio(omega);
    return dt_undamped * (std::sqrt(S(1) + z * z) - z);
  }

private:
  S power_ = S(0);
  static void require_zeta(S zeta) {
    if (!(zeta >= S(0) && zeta < S(1))) detail::fail("rayleigh_damping: damping ratio zeta = ", zeta, " must lie in [0, 1)");
  }
};

}  // namespace beamdem
