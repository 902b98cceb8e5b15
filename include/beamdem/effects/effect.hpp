// beamdem/effects/effect.hpp: the contract of a scene effect, checked by scene<Space,
// Effects...> for every effect it names (scene/scene.hpp).
//
// An effect is a small type with optional hooks; the scene calls those it has and compiles
// nothing for the others. Each hook, with its exact form (Scene the scene type, S its scalar):
//
//   void prepare(Scene& s)              once before the first force evaluation (and on every
//                                       scene.prepare()): build adjacencies, take rest states
//   void accumulate(Scene& s)           add forces and torques into s.p.f, s.p.t
//   void before_step(Scene& s, S dt)    before the first half kick of a step
//   void after_step(Scene& s, S dt)     after the step (forces and velocities at t + dt)
//   S stable_dt(const Scene& s) const   an upper bound on the stable step (s), undamped
//   S limit_dt(const Scene& s, S dt) const   tightens the others' bound dt (damping)
//   S energy(const Scene& s) const      energy the effect stores (J), for balances
//
// Not a hook: `template <class Archive> void state(Archive& a)` lists the members that
// evolve, for checkpoints (io/checkpoint.hpp); an effect where nothing evolves declares
// `static constexpr bool stateless = true` instead, and a scene with an effect that does
// neither cannot be checkpointed (scene::checkpointable).
//
// The four hooks that change the scene take it by non-const reference: one declared with a
// const Scene&, or by value, could not add its forces (or would add them to a copy), so it
// is refused. The three that read it are const members taking a const Scene&: the scene
// calls them from its own const functions (critical_dt, stored_energy). Because a hook the
// scene does not find is silently not called, two mistakes are compile errors here:
//   - a member named like a hook that cannot be called in the hook's form (a wrong
//     signature, a non-const energy(), a const Scene& accumulate);
//   - an effect with no hook at all (a misspelt name, `acumulate`, leaves one without).
// The member names are found whatever their signature (templates included) by the
// ambiguity of a name in a class derived from the effect and a probe; a final effect
// class cannot be probed and is checked only for having a hook.
#pragma once

#include <array>
#include <concepts>
#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>

namespace beamdem {

namespace detail {

// names_<hook><E>: E has a member of that name, of any kind or signature.
#define BEAMDEM_EFFECT_HOOK_PROBE(hook)                                                        \
  struct hook##_probe {                                                                         \
    void hook();                                                                                \
  };                                                                                            \
  template <class E>                                                                            \
  struct hook##_mix : E, hook##_probe {};                                                       \
  template <class E>                                                                            \
  concept names_##hook = std::is_class_v<E> && !std::is_final_v<E> && !requires { &hook##_mix<E>::hook; };
BEAMDEM_EFFECT_HOOK_PROBE(prepare)
BEAMDEM_EFFECT_HOOK_PROBE(accumulate)
BEAMDEM_EFFECT_HOOK_PROBE(before_step)
BEAMDEM_EFFECT_HOOK_PROBE(after_step)
BEAMDEM_EFFECT_HOOK_PROBE(stable_dt)
BEAMDEM_EFFECT_HOOK_PROBE(limit_dt)
BEAMDEM_EFFECT_HOOK_PROBE(energy)
#undef BEAMDEM_EFFECT_HOOK_PROBE

// has_<hook><E, Scene>: the hook in its exact form. A changing hook must also refuse an
// rvalue scene: that is what tells a Scene& parameter from a const Scene& or a copy.
template <class E, class Sc>
concept has_prepare = requires(E& e, Sc& s) { e.prepare(s); } && !requires(E& e) { e.prepare(std::declval<Sc>()); };
template <class E, class Sc>
concept has_accumulate =
    requires(E& e, Sc& s) { e.accumulate(s); } && !requires(E& e) { e.accumulate(std::declval<Sc>()); };
template <class E, class Sc>
concept has_before_step = requires(E& e, Sc& s, typename Sc::S dt) { e.before_step(s, dt); } &&
                          !requires(E& e, typename Sc::S dt) { e.before_step(std::declval<Sc>(), dt); };
template <class E, class Sc>
concept has_after_step = requires(E& e, Sc& s, typename Sc::S dt) { e.after_step(s, dt); } &&
                         !requires(E& e, typename Sc::S dt) { e.after_step(std::declval<Sc>(), dt); };
template <class E, class Sc>
concept has_stable_dt = requires(const E& e, const Sc& s) {
  { e.stable_dt(s) } -> std::convertible_to<typename Sc::S>;
};
template <class E, class Sc>
concept has_limit_dt = requires(const E& e, const Sc& s, typename Sc::S dt) {
  { e.limit_dt(s, dt) } -> std::convertible_to<typename Sc::S>;
};
template <class E, class Sc>
concept has_energy = requires(const E& e, const Sc& s) {
  { e.energy(s) } -> std::convertible_to<typename Sc::S>;
};

/// E names no space_type, or the scene's.
template <class E, class Sp>
concept EffectOnSpace =
    !requires { typename E::space_type; } || requires { requires std::is_same_v<typename E::space_type, Sp>; };

template <class E, class Sc>
concept has_a_hook = has_prepare<E, Sc> || has_accumulate<E, Sc> || has_before_step<E, Sc> ||
                     has_after_step<E, Sc> || has_stable_dt<E, Sc> || has_limit_dt<E, Sc> || has_energy<E, Sc>;

// hook_<hook>_ok<E, Scene>: E either does not name the hook or has it in its exact form.
#define BEAMDEM_EFFECT_HOOK_OK(hook) \
  template <class E, class Sc>       \
  concept hook_##hook##_ok = !names_##hook<E> || has_##hook<E, Sc>;
BEAMDEM_EFFECT_HOOK_OK(prepare)
BEAMDEM_EFFECT_HOOK_OK(accumulate)
BEAMDEM_EFFECT_HOOK_OK(before_step)
BEAMDEM_EFFECT_HOOK_OK(after_step)
BEAMDEM_EFFECT_HOOK_OK(stable_dt)
BEAMDEM_EFFECT_HOOK_OK(limit_dt)
BEAMDEM_EFFECT_HOOK_OK(energy)
#undef BEAMDEM_EFFECT_HOOK_OK

}  // namespace detail

/// E is an effect of the scene type Scene: it has at least one hook, and every member
/// named like a hook is that hook in its exact form (see the header's comment).
template <class E, class Scene>
concept Effect = std::move_constructible<E> && detail::has_a_hook<E, Scene> &&
                 detail::hook_prepare_ok<E, Scene> && detail::hook_accumulate_ok<E, Scene> &&
                 detail::hook_before_step_ok<E, Scene> && detail::hook_after_step_ok<E, Scene> &&
                 detail::hook_stable_dt_ok<E, Scene> && detail::hook_limit_dt_ok<E, Scene> &&
                 detail::hook_energy_ok<E, Scene>;

namespace detail {

/// An effect that holds bonds: a law and a bond list b (bond_forces); bond_effects<tuple>
/// counts and finds them in a scene's effects (direct_static, velocity_verlet).
template <class E>
inline constexpr bool holds_bonds = requires(E& e) {
  e.law;
  e.b.ends;
};
template <class Tuple>
struct bond_effects;
template <class... E>
struct bond_effects<std::tuple<E...>> {
  static constexpr std::array<bool, sizeof...(E)> is{holds_bonds<E>...};
  static constexpr int count = (0 + ... + int(holds_bonds<E>));
  static constexpr std::size_t first = [] {
    for (std::size_t k = 0; k < sizeof...(E); ++k)
      if (is[k]) return k;
    return std::size_t(0);
  }();
};

/// Any archive (io/checkpoint.hpp), for detecting an effect's `state` member.
struct archive_probe {
  template <class... T>
  void operator()(T&&...) {}
};
/// E lists its evolving members for checkpoints (`template <class Archive> void
/// state(Archive&)`), or declares `static constexpr bool stateless = true`.
template <class E>
concept archives_state = requires(E& e, archive_probe& a) { e.state(a); } || requires { requires E::stateless; };

/// The checks of Effect<E, Scene>, one static_assert (and one sentence) each, so that the
/// compiler names the rule an effect breaks. Called by the scene's constructors.
template <class E, class Sc>
constexpr bool check_effect() {
  static_assert(has_a_hook<E, Sc>,
                "beamdem::effect: this effect has none of the scene's hooks (prepare, accumulate, before_step, "
                "after_step, stable_dt, limit_dt, energy in their exact forms, effects/effect.hpp): is a hook's "
                "name misspelt?");
  static_assert(hook_prepare_ok<E, Sc>,
                "beamdem::effect: member `prepare` is not the hook void prepare(Scene&) (the scene by non-const "
                "reference, not const Scene& and not by value)");
  static_assert(hook_accumulate_ok<E, Sc>,
                "beamdem::effect: member `accumulate` is not the hook void accumulate(Scene&) (the scene by "
                "non-const reference, not const Scene& and not by value: it adds forces into s.p.f, s.p.t)");
  static_assert(hook_before_step_ok<E, Sc>,
                "beamdem::effect: member `before_step` is not the hook void before_step(Scene&, S dt)");
  static_assert(hook_after_step_ok<E, Sc>,
                "beamdem::effect: member `after_step` is not the hook void after_step(Scene&, S dt)");
  static_assert(hook_stable_dt_ok<E, Sc>,
                "beamdem::effect: member `stable_dt` is not the hook S stable_dt(const Scene&) const");
  static_assert(hook_limit_dt_ok<E, Sc>,
                "beamdem::effect: member `limit_dt` is not the hook S limit_dt(const Scene&, S dt) const");
  static_assert(hook_energy_ok<E, Sc>,
                "beamdem::effect: member `energy` is not the hook S energy(const Scene&) const");
  static_assert(std::move_constructible<E>, "beamdem::effect: an effect must be move-constructible");
  return true;
}

}  // namespace detail

}  // namespace beamdem
