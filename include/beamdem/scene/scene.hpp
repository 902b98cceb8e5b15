// beamdem/scene/scene.hpp: scene<Space, Effects...>, particles plus a compile-time list
// of effects. An effect is a small type with optional hooks, detected with `requires`:
//
//   void prepare(Scene&)                  once, before the first force evaluation
//   void accumulate(Scene&)               add forces and torques into s.p.f, s.p.t
//   void before_step(Scene&, S dt)        before the first half kick of a step
//   void after_step(Scene&, S dt)         after the step (forces and velocities at t + dt)
//   S stable_dt(const Scene&) const       an upper bound on the stable step (undamped)
//   S limit_dt(const Scene&, S dt) const  tightens another effect's bound (damping)
//   S energy(const Scene&) const          stored energy (J), for balances
//
// The constructors check every effect against the concept Effect<E, Scene>
// (effects/effect.hpp): an effect without any hook (a misspelt name) or with a member
// named like a hook in another form (a const Scene& accumulate) does not compile.
// A hook an effect does not define costs nothing: no storage, loop, branch or virtual
// call is generated for it (bench/scene_overhead.cpp measures this).
#pragma once

#include <beamdem/core/error.hpp>
#include <beamdem/core/particles.hpp>
#include <beamdem/core/space.hpp>
#include <beamdem/detail/parallel.hpp>
#include <beamdem/effects/effect.hpp>

#include <limits>
#include <tuple>
#include <type_traits>
#include <utility>

namespace beamdem {

template <Space Sp, class... Effects>
class scene {
public:
  using space_type = Sp;
  using S = typename Sp::scalar;
  static constexpr int D = Sp::dim;

  particles<Sp> p;                ///< the particles
  std::tuple<Effects...> effects;  ///< the effects, in the order forces are accumulated
  S time = S(0);                  ///< simulated time (s)
  std::int64_t steps = 0;         ///< steps taken

  static_assert((detail::EffectOnSpace<Effects, Sp> && ...),
                "beamdem::scene<Space, Effects...>: every effect must be built on the scene's Space");

  scene() { static_assert((detail::check_effect<Effects, scene>() && ...)); }
  explicit scene(particles<Sp> parts, Effects... e) : p(std::move(parts)), effects(std::move(e)...) {
    static_assert((detail::check_effect<Effects, scene>() && ...));
  }

  /// True if every effect archives its evolving state or declares it has none: state()
  /// and the checkpoints built on it (io/checkpoint.hpp) compile.
  static constexpr bool checkpointable = (detail::archives_state<Effects> && ...);

  /// True if the scene names effect E.
  template <class E>
  static constexpr bool has = (std::is_same_v<E, Effects> || ...);

  template <class E>
  E& get() {
    static_assert(has<E>, "beamdem::scene::get<E>: the scene does not name effect E");
    return std::get<E>(effects);
  }
  template <class E>
  const E& get() const {
    static_assert(has<E>, "beamdem::scene::get<E>: the scene does not name effect E");
    return std::get<E>(effects);
  }

  void prepare() {
    for_each([&](auto& e) { if constexpr (requires { e.prepare(*this); }) e.prepare(*this); });
    prepared_ = true;
  }
  bool prepared() const { return prepared_; }

  /// Forces and torques of every effect at the current state.
  void compute_forces() {
    if (!prepared_) prepare();
    p.clear_loads();
    for_each([&](auto& e) { if constexpr (requires { e.accumulate(*this); }) e.accumulate(*this); });
  }

  void before_step(S dt) {
    for_each([&](auto& e) { if constexpr (requires { e.before_step(*this, dt); }) e.before_step(*this, dt); });
  }
  void after_step(S dt) {
    for_each([&](auto& e) { if constexpr (requires { e.after_step(*this, dt); }) e.after_step(*this, dt); });
  }

  /// Critical time step estimate: the smallest bound of the effects, then tightened by
  /// the effects that reduce it (stiffness-proportional damping). +inf if none bounds it.
  S critical_dt() const {
    S dt = std::numeric_limits<S>::infinity();
    for_each([&](const auto& e) {
      if constexpr (requires { e.stable_dt(*this); }) dt = std::min(dt, e.stable_dt(*this));
    });
    for_each([&](const auto& e) {
      if constexpr (requires { e.limit_dt(*this, dt); }) dt = e.limit_dt(*this, dt);
    });
    return dt;
  }

  /// Kinetic energy of the free (not prescribed) particles (J).
  S kinetic_energy() const {
    return detail::ordered_sum<S>(p.size(), S(0), [&](std::int64_t i) {
      return S(0.5) * (p.mass(i) * p.v.col(i).squaredNorm() + p.inertia(i) * p.w.col(i).squaredNorm()) *
             (p.inv_mass(i) > S(0) ? S(1) : S(0));
    });
  }
  /// Energy stored in the effects (elastic, potential) (J).
  S stored_energy() const {
    S U = S(0);
    for_each([&](const auto& e) { if constexpr (requires { e.energy(*this); }) U += e.energy(*this); });
    return U;
  }
  S total_energy() const { return kinetic_energy() + stored_energy(); }

  /// The evolving state, saved and restored by one list (io/checkpoint.hpp): the
  /// particles' evolving arrays, the time and the step count, then each effect's own
  /// `state(a)`. An effect with neither `state` nor `static constexpr bool stateless =
  /// true` is refused at compile time: its checkpoint would resume differently.
  template <class Archive>
  void state(Archive& a) {
    a(p.x, p.x_lo, p.v, p.f, p.q, p.w, p.t, p.inv_mass, p.inv_inertia, time, steps);
    for_each([&](auto& e) {
      using E = std::remove_cvref_t<decltype(e)>;
      if constexpr (requires { e.state(a); }) {
        e.state(a);
      } else {
        static_assert(detail::archives_state<E>,
                      "beamdem::scene::state: an effect of this scene keeps evolving state it does not archive; give it "
                      "`template <class Archive> void state(Archive&)` (io/checkpoint.hpp), or declare `static constexpr "
                      "bool stateless = true` if nothing of it evolves");
      }
    });
  }

  template <class F>
  void for_each(F&& f) {
    std::apply([&](auto&... e) { (f(e), ...); }, effects);
  }
  template <class F>
  void for_each(F&& f) const {
    std::apply([&](const auto&... e) { (f(e), ...); }, effects);
  }

private:
  bool prepared_ = false;
};

}  // namespace beamdem
