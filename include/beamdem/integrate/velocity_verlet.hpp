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
//
// Energy-growth monitor (growth_check::watch; off by default): an unstable step grows the
// highest mode's energy by a fixed factor every step, which the finiteness check above
// sees only when it overflows (at 2x dt_crit: 10x E0 by step 4, NaN at step ~150). After
// every step the monitor takes the kinetic energy K of the free particles, holds its peak
// over the last `growth_hold` steps (P, which bridges the zeros of an oscillation), and
// stops the run when P grew by at least `growth_factor` in each of the last two windows
// of `growth_window` steps: sustained exponential growth (16x per 6 steps, 2.6x per step
// in the mean) that no stable run makes. A run driven from rest grows K as a power of t;
// power laws up to t^4 (a jerk-limited start) stay below the factor in the second window,
// and damping only lowers K. Cost: one ordered sum over the particles per step
// (bench/scene_overhead.cpp). It is opt-in: a platen run started from rest
// (scenes/diametral_fracture.hpp) grows K from round-off by far more than 16x in its first
// windows, which the monitor cannot tell from an instability without a floor on K.
//
// Float dynamics: positions carry their rounding in particles::x_lo (compensated drift,
// chords with low parts), but orientations are still rounded to float every step, which
// heats an undamped bonded float run slowly (docs/model.md, "Float dynamics"). An undamped
// float integrator of a bonded scene (bond_forces, no rayleigh_damping) refuses to take more than
// float_undamped_max_steps steps, up front in run(n), unless the caller passes
// float_dynamics::accept_heating.
#pragma once

#include <beamdem/core/error.hpp>
#include <beamdem/core/space.hpp>
#include <beamdem/detail/parallel.hpp>
#include <beamdem/effects/effect.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <tuple>
#include <type_traits>

namespace beamdem {

enum class dt_check {
  enforce,               ///< dt above the critical estimate is an error (default)
  allow_above_critical,  ///< caller takes responsibility (stability studies)
};

enum class growth_check {
  watch,  ///< stop a run whose kinetic energy grows exponentially (default; see above)
  off,    ///< no monitor: only the finiteness check
};

/// Steps over which the monitor holds the kinetic energy's peak.
inline constexpr int growth_hold = 4;
/// Steps of each of the two windows the peak must grow over.
inline constexpr int growth_window = 6;
/// Growth of the held peak in each window that stops the run.
inline constexpr double growth_factor = 16;

/// What an undamped float run may do (see the file comment).
enum class float_dynamics {
  refuse_long_undamped,  ///< more than float_undamped_max_steps undamped float steps: an error (default)
  accept_heating,        ///< caller accepts the slow heating (short studies, rigid motions)
};

/// Steps an undamped float integrator takes before it refuses: at 0.5 dt_crit the energy
/// of a ringing 2D or 3D cluster drifts by less than 5 % in them (docs/model.md).
inline constexpr std::int64_t float_undamped_max_steps = 20000;

template <Space Sp>
struct rayleigh_damping;

template <class Scene>
class velocity_verlet {
public:
  using S = typename Scene::S;

  velocity_verlet(Scene& s, S dt, dt_check check = dt_check::enforce, growth_check growth = growth_check::off,
                  float_dynamics fd = float_dynamics::refuse_long_undamped)
      : s_(s), dt_(dt), watch_(growth == growth_check::watch) {
    limited_ = std::is_same_v<S, float> && (detail::bond_effects<decltype(Scene::effects)>::count > 0) &&
               !Scene::template has<rayleigh_damping<typename Scene::space_type>> &&
               fd == float_dynamics::refuse_long_undamped;
    require_positive("velocity_verlet: time step dt (s)", dt);
    s_.prepare();
    dt_crit_ = s_.critical_dt();
    if (check == dt_check::enforce && dt > dt_crit_)
      detail::fail("velocity_verlet: time step dt = ", dt, " s exceeds the critical step estimate dt_crit = ", dt_crit_,
                   " s (ratio ", dt / dt_crit_, "); choose dt <= dt_crit or pass dt_check::allow_above_critical");
    s_.compute_forces();
    if (watch_) record_kinetic();
  }

  S dt() const { return dt_; }
  S critical_dt() const { return dt_crit_; }

  /// One step of length dt.
  void step() {
    if (limited_ && taken_ >= float_undamped_max_steps) refuse_float(taken_ + 1);
    ++taken_;
    auto& p = s_.p;
    const S h = dt_ / S(2);
    s_.before_step(dt_);
    detail::parallel_for(p.size(), [&](std::int64_t i) {
      p.kick(static_cast<index_t>(i), h);
      p.drift(static_cast<index_t>(i), dt_);
    });
    s_.compute_forces();
    const bool bad = detail::parallel_any(p.size(), [&](std::int64_t i) {
      p.kick(static_cast<index_t>(i), h);
      return !std::isfinite(p.v.col(i).squaredNorm() + p.w.col(i).squaredNorm() + p.x.col(i).squaredNorm());
    });
    s_.time += dt_;
    ++s_.steps;
    if (bad) report_instability();
    if (watch_) {
      record_kinetic();
      check_growth();
    }
    s_.after_step(dt_);
  }

  /// n steps; an undamped float run that would exceed float_undamped_max_steps is refused
  /// before the first.
  void run(std::int64_t n) {
    if (limited_ && taken_ + n > float_undamped_max_steps) refuse_float(taken_ + n);
    for (std::int64_t k = 0; k < n; ++k) step();
  }

  /// Steps this integrator has taken.
  std::int64_t taken() const { return taken_; }

private:
  static constexpr int peaks_kept = 2 * growth_window + 1;

  /// Appends K (free particles, in double) and its held peak to the rings.
  void record_kinetic() {
    const auto& p = s_.p;
    const double K = detail::ordered_sum<double>(p.size(), 0.0, [&](std::int64_t i) {
      return p.inv_mass(i) > S(0) ? 0.5 * (double(p.mass(i)) * double(p.v.col(i).squaredNorm()) +
                                           double(p.inertia(i)) * double(p.w.col(i).squaredNorm()))
                                  : 0.0;
    });
    kin_[recorded_ % growth_hold] = K;
    double peak = 0;
    const int held = int(std::min<std::int64_t>(recorded_ + 1, growth_hold));
    for (int k = 0; k < held; ++k) peak = std::max(peak, kin_[k]);
    peak_[recorded_ % peaks_kept] = peak;
    ++recorded_;
  }

  void check_growth() const {
    if (recorded_ < peaks_kept) return;
    const std::int64_t now = recorded_ - 1;
    const double p0 = peak_[(now - 2 * growth_window) % peaks_kept], p1 = peak_[(now - growth_window) % peaks_kept],
                 p2 = peak_[now % peaks_kept];
    if (!(p0 > 0) || !(p1 >= growth_factor * p0) || !(p2 >= growth_factor * p1)) return;
    detail::fail("velocity_verlet: unstable integration: the kinetic energy grew ", p2 / p0, " fold in the last ",
                 2 * growth_window, " steps (", p1 / p0, " then ", p2 / p1, ", each window at least ", growth_factor,
                 ": exponential growth no stable run makes) at step ", s_.steps, " (t = ", s_.time, " s) with dt = ", dt_,
                 " s and critical step estimate dt_crit = ", dt_crit_, " s (dt / dt_crit = ", dt_ / dt_crit_,
                 "); reduce dt (growth_check::off disables this check)");
  }

  [[noreturn]] void refuse_float(std::int64_t n) const {
    detail::fail("velocity_verlet: an undamped float run of ", n, " steps exceeds float_undamped_max_steps = ",
                 float_undamped_max_steps, ": float orientations are rounded every step, which heats an undamped run "
                 "(about 5 % of its energy in that many steps at 0.5 dt_crit; docs/model.md, \"Float dynamics\"); use "
                 "double, add rayleigh_damping, or pass float_dynamics::accept_heating");
  }

  [[noreturn]] void report_instability() const {
    const auto& p = s_.p;
    // positions first: a non-finite value reaches the neighbours' velocities within the
    // step, their positions only in the next, so the first bad position names the source
    index_t first = 0;
    const char* what = nullptr;
    const char* kinds[] = {"position", "velocity", "angular velocity"};
    for (int k = 0; k < 3 && !what; ++k)
      for (index_t i = 0; i < p.size() && !what; ++i) {
        const double n = k == 0 ? double(p.x.col(i).squaredNorm())
                                : k == 1 ? double(p.v.col(i).squaredNorm()) : double(p.w.col(i).squaredNorm());
        if (!std::isfinite(n)) what = kinds[k], first = i;
      }
    if (!what) what = "state";
    // below the critical step a stable run cannot diverge: a non-finite input did it (a
    // NaN load, mass or position set by the caller), which reaches neighbours in one step
    const bool below = dt_ <= dt_crit_;
    detail::fail("velocity_verlet: ", below ? "non-finite state" : "unstable integration: non-finite state",
                 ": particle ", first, " has a non-finite ", what, " at step ", s_.steps, " (t = ", s_.time,
                 " s) with dt = ", dt_, " s and critical step estimate dt_crit = ", dt_crit_, " s (dt / dt_crit = ",
                 dt_ / dt_crit_, "); ",
                 below ? "the step is below the critical one, so look for a non-finite input (a load, mass, radius or "
                         "position set to NaN or inf) at that particle or a bonded neighbour"
                       : "reduce dt");
  }

  Scene& s_;
  S dt_;
  S dt_crit_;
  bool watch_;
  bool limited_ = false;           ///< undamped float run: float_undamped_max_steps applies
  std::int64_t taken_ = 0;         ///< steps taken by this integrator
  std::int64_t recorded_ = 0;      ///< kinetic energies recorded (construction, then every step)
  double kin_[growth_hold] = {};   ///< last kinetic energies (J), ring
  double peak_[peaks_kept] = {};   ///< held peaks (J), ring
};

}  // namespace beamdem
