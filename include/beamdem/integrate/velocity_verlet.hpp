// beamdem/integrate/velocity_verlet.hpp: velocity Verlet for translation and rotation.
//
//   v += dt/2 f/m,  w += dt/2 t/I          (half kick; spheres: I is scalar, no gyroscopic term)
//   x += dt v,      q  = exp(dt w / 2) q    (drift; exact quaternion update, renormalised)
//   forces at (x, q, v)                     (velocity-dependent damping sees v at t + dt/2)
//   v += dt/2 f/m,  w += dt/2 t/I          (half kick)
//
// The step is checked against the scene's critical step estimate when the integrator is
// built: dt above it is an error unless the caller passes dt_check::allow_above_critical.
// Every step checks that velocities stay finite and throws a beamdem::error that names
// the step, the particle, dt and the critical step when they do not (an unstable run
// never returns silent NaN).
#pragma once

#include <beamdem/core/error.hpp>
#include <beamdem/core/space.hpp>
#include <beamdem/detail/parallel.hpp>

#include <cmath>
#include <cstdint>

namespace beamdem {

enum class dt_check {
  enforce,               ///< dt above the critical estimate is an error (default)
  allow_above_critical,  ///< caller takes responsibility (stability studies)
};

template <class Scene>
class velocity_verlet {
public:
  using S = typename Scene::S;

  velocity_verlet(Scene& s, S dt, dt_check check = dt_check::enforce) : s_(s), dt_(dt) {
    require_positive("velocity_verlet: time step dt (s)", dt);
    s_.prepare();
    dt_crit_ = s_.critical_dt();
    if (check == dt_check::enforce && dt > dt_crit_)
      detail::fail("velocity_verlet: time step dt = ", dt, " s exceeds the critical step estimate dt_crit = ", dt_crit_,
                   " s (ratio ", dt / dt_crit_, "); choose dt <= dt_crit or pass dt_check::allow_above_critical");
    s_.compute_forces();
  }

  S dt() const { return dt_; }
  S critical_dt() const { return dt_crit_; }

  /// One step of length dt.
  void step() {
    auto& p = s_.p;
    const S h = dt_ / S(2);
    s_.before_step(dt_);
    detail::parallel_for(p.size(), [&](std::int64_t i) {
      p.kick(static_cast<index>(i), h);
      p.drift(static_cast<index>(i), dt_);
    });
    s_.compute_forces();
    const bool bad = detail::parallel_any(p.size(), [&](std::int64_t i) {
      p.kick(static_cast<index>(i), h);
      return !std::isfinite(p.v.col(i).squaredNorm() + p.w.col(i).squaredNorm() + p.x.col(i).squaredNorm());
    });
    s_.time += dt_;
    ++s_.steps;
    if (bad) report_instability();
    s_.after_step(dt_);
  }

  void run(std::int64_t n) {
    for (std::int64_t k = 0; k < n; ++k) step();
  }

private:
  [[noreturn]] void report_instability() const {
    const auto& p = s_.p;
    index first = 0;
    for (index i = 0; i < p.size(); ++i)
      if (!std::isfinite(p.v.col(i).squaredNorm() + p.w.col(i).squaredNorm() + p.x.col(i).squaredNorm())) {
        first = i;
        break;
      }
    detail::fail("velocity_verlet: unstable integration: particle ", first, " has a non-finite state at step ",
                 s_.steps, " (t = ", s_.time, " s) with dt = ", dt_, " s and critical step estimate dt_crit = ",
                 dt_crit_, " s (dt / dt_crit = ", dt_ / dt_crit_, "); reduce dt");
  }

  Scene& s_;
  S dt_;
  S dt_crit_;
};

}  // namespace beamdem
