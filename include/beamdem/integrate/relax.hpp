// beamdem/integrate/relax.hpp: quasi-static relaxation by FIRE (fast inertial relaxation
// engine, Bitzek et al. 2006), the quasi-static path for elastic fields.
//
// Velocity Verlet steps with the velocity mixed towards the force direction while the
// power P = sum f.v + t.w is positive, the step growing up to dt_max; on P <= 0 the
// velocities are zeroed and the step halved. Translational and rotational velocities are
// mixed separately (their units differ). Converged when the residual
//   r = sqrt(sum_free |f_i|^2 + |t_i / R_i|^2)
// drops below tolerance * scale. The scale is force_scale (N) when that is > 0 (the
// applied load, say), and by default (force_scale = 0) the residual r_0 of the starting
// state, as a Krylov solver's relative tolerance is relative to its initial residual: the
// same tolerance then means the same thing for micro-newton and kilo-newton scenes. A
// start with r_0 = 0 exactly is already in equilibrium and returns at once (0 steps). A
// caller that relaxes in chunks (several calls, each resuming the last) must fix
// force_scale: with the default each call would be relative to its own start, and the
// tolerance would tighten by that factor at every chunk.
// Stalled when the best residual has not fallen by stall_progress (1 % by default) in
// stall_steps steps: the round-off floor of the scalar type (float stalls between 1e-3
// and 1e-1 on large 3D packings) or a mechanism. A stall ends the run with a message
// instead of spending the rest of max_steps.
#pragma once

#include <beamdem/core/error.hpp>
#include <beamdem/core/space.hpp>
#include <beamdem/detail/parallel.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace beamdem {

template <class S>
struct relax_options {
  /// N: the residual is compared with tolerance * force_scale; 0 (the default): with
  /// tolerance * r_0, r_0 the residual of the starting state (see the header comment;
  /// fix it when relaxing in chunks). Finite and >= 0.
  S force_scale = S(0);
  S tolerance = S(1e-8);  ///< relative residual at convergence
  std::int64_t max_steps = 1000000;
  S dt_fraction = S(0.5);      ///< initial step as a fraction of the critical step
  S dt_max_fraction = S(0.9);  ///< largest step as a fraction of the critical step
  std::int64_t stall_steps = 20000;  ///< window of the stall test; 0: no test
  S stall_progress = S(0.01);         ///< least relative fall of the best residual per window
  bool throw_if_not_converged = true;
};

template <class S>
struct relax_result {
  std::int64_t steps = 0;
  S residual = S(0);  ///< final relative residual r / force_scale (the scale used)
  S force_scale = S(0);  ///< N: the scale used, options.force_scale or r_0; 0 if r_0 was 0
  S kinetic = S(0);   ///< kinetic energy (J, relaxation masses) at exit, before velocities are zeroed
  bool converged = false;
  bool stalled = false;  ///< stopped by the stall test (see the header comment)
  S best = S(0);         ///< smallest relative residual met
};

/// Residual force norm of the free particles (N), deterministic.
template <class Scene>
typename Scene::S residual_force(const Scene& s) {
  using S = typename Scene::S;
  const auto& p = s.p;
  return std::sqrt(detail::ordered_sum<S>(p.size(), S(0), [&](std::int64_t i) {
    if (p.inv_mass(i) == S(0)) return S(0);
    return p.f.col(i).squaredNorm() + p.t.col(i).squaredNorm() / (p.radius(i) * p.radius(i));
  }));
}

template <class Scene>
relax_result<typename Scene::S> relax(Scene& s, const relax_options<typename Scene::S>& o = {}) {
  using S = typename Scene::S;
  if (!std::isfinite(o.force_scale) || o.force_scale < S(0))  // isfinite first: NaN >= 0 raises FE_INVALID
    detail::refuse("relax: force_scale (N) = ", o.force_scale,
                   " must be finite and >= 0 (0: relative to the residual of the starting state)");
  require_positive("relax: tolerance", o.tolerance);
  if (o.stall_steps < 0) detail::fail("relax: stall_steps = ", o.stall_steps, " must be >= 0 (0: no stall test)");
  if (!(o.stall_progress > S(0) && o.stall_progress < S(1)))
    detail::fail("relax: stall_progress = ", o.stall_progress, " must lie in (0, 1)");
  constexpr S f_inc = S(1.1), f_dec = S(0.5), alpha0 = S(0.1), f_alpha = S(0.99);
  constexpr int n_min = 5;
  auto& p = s.p;
  s.prepare();
  const S dt_crit = s.critical_dt();
  if (!std::isfinite(dt_crit)) detail::fail("relax: the scene has no stiffness (critical step is infinite)");
  const S dt_max = o.dt_max_fraction * dt_crit;
  S dt = o.dt_fraction * dt_crit, alpha = alpha0;
  int n_pos = 0;
  p.v.setZero();
  p.w.setZero();
  s.compute_forces();
  relax_result<S> r;
  r.force_scale = o.force_scale > S(0) ? o.force_scale : residual_force(s);
  if (r.force_scale == S(0)) {  // the start is in equilibrium: nothing to relax to
    r.converged = true;
    return r;
  }
  S window_best = std::numeric_limits<S>::infinity();  // best residual when the window opened
  std::int64_t window_start = 0;
  r.best = window_best;
  for (; r.steps < o.max_steps; ++r.steps) {
    r.residual = residual_force(s) / r.force_scale;
    if (!std::isfinite(r.residual))
      detail::fail("relax: non-finite residual at step ", r.steps, " (dt = ", dt, " s, dt_crit = ", dt_crit, " s)");
    if (r.residual <= o.tolerance) {
      r.converged = true;
      break;
    }
    r.best = std::min(r.best, r.residual);
    if (o.stall_steps > 0 && r.steps - window_start >= o.stall_steps) {
      if (!(r.best < (S(1) - o.stall_progress) * window_best)) {
        r.stalled = true;
        break;
      }
      window_best = r.best;
      window_start = r.steps;
    }
    // FIRE mixing with the forces at the current state
    const S P = detail::ordered_sum<S>(p.size(), S(0), [&](std::int64_t i) {
      return p.inv_mass(i) == S(0) ? S(0) : p.f.col(i).dot(p.v.col(i)) + p.t.col(i).dot(p.w.col(i));
    });
    if (P > S(0)) {
      const auto norms = [&](auto&& a, auto&& b) {
        return std::sqrt(detail::ordered_sum<S>(p.size(), S(0), [&](std::int64_t i) {
          return p.inv_mass(i) == S(0) ? S(0) : S(a(i)) * S(b(i));
        }));
      };
      const S vn = norms([&](auto i) { return p.v.col(i).norm(); }, [&](auto i) { return p.v.col(i).norm(); });
      const S fn = norms([&](auto i) { return p.f.col(i).norm(); }, [&](auto i) { return p.f.col(i).norm(); });
      const S wn = norms([&](auto i) { return p.w.col(i).norm(); }, [&](auto i) { return p.w.col(i).norm(); });
      const S tn = norms([&](auto i) { return p.t.col(i).norm(); }, [&](auto i) { return p.t.col(i).norm(); });
      const S cv = fn > S(0) ? alpha * vn / fn : S(0), cw = tn > S(0) ? alpha * wn / tn : S(0);
      detail::parallel_for(p.size(), [&](std::int64_t i) {
        if (p.inv_mass(i) == S(0)) return;
        p.v.col(i) = (S(1) - alpha) * p.v.col(i) + cv * p.f.col(i);
        p.w.col(i) = (S(1) - alpha) * p.w.col(i) + cw * p.t.col(i);
      });
      if (++n_pos > n_min) {
        dt = std::min(dt * f_inc, dt_max);
        alpha *= f_alpha;
      }
    } else {
      dt *= f_dec;
      alpha = alpha0;
      n_pos = 0;
      detail::parallel_for(p.size(), [&](std::int64_t i) {
        if (p.inv_mass(i) == S(0)) return;
        p.v.col(i).setZero();
        p.w.col(i).setZero();
      });
    }
    // semi-implicit Euler step (the MD part of FIRE)
    detail::parallel_for(p.size(), [&](std::int64_t i) {
      p.kick(static_cast<index_t>(i), dt);
      p.drift(static_cast<index_t>(i), dt);
    });
    s.compute_forces();
  }
  r.kinetic = s.kinetic_energy();
  p.v.setZero();
  p.w.setZero();
  if (r.stalled && o.throw_if_not_converged)
    detail::fail("relax: stalled at step ", r.steps, ": the best relative residual ", r.best, " fell by less than ",
                 o.stall_progress, " of itself in the last stall_steps = ", o.stall_steps,
                 " steps, above the tolerance ", o.tolerance, " (force_scale ", r.force_scale,
                 " N): the round-off floor of the scalar type (use double, or a looser tolerance) or a mechanism");
  if (!r.converged && o.throw_if_not_converged)
    detail::fail("relax: no equilibrium after max_steps = ", o.max_steps, " steps: relative residual ", r.residual,
                 " is above the tolerance ", o.tolerance, " (force_scale ", r.force_scale, " N)");
  return r;
}

}  // namespace beamdem
