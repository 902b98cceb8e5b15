// beamdem/effects/driven_groups.hpp: particles of chosen groups move at a prescribed
// velocity (no rotation); the reaction force and moment on each group are read out.
//
// prepare() marks the group's particles as prescribed (inverse mass and inertia 0), so
// the integrator moves them at their velocity and forces never change it. The reaction
// is the sum of the forces the rest of the scene exerts on the group, evaluated at the
// end of each step (forces at t + dt).
#pragma once

#include <beamdem/core/error.hpp>
#include <beamdem/core/space.hpp>

#include <cstdint>
#include <vector>

namespace beamdem {

template <Space Sp>
struct driven_groups {
  using space_type = Sp;
  using S = typename Sp::scalar;
  using vector = typename Sp::vector;
  using angular = typename Sp::angular;

  struct group {
    std::int32_t id;
    vector velocity;                        ///< prescribed velocity (m/s)
    std::vector<index> members;             ///< filled by prepare()
    vector reaction = vector::Zero();       ///< force on the group (N)
    angular moment = angular::Zero();       ///< moment on the group about the origin (N m)
    vector displacement = vector::Zero();   ///< accumulated displacement (m)
    S work = S(0);                          ///< work done by the group on the body (J)
  };
  std::vector<group> groups;

  /// Drives the particles whose group id is `id` at `velocity`.
  void add(std::int32_t id, const vector& velocity) {
    for (int d = 0; d < Sp::dim; ++d) require_finite("driven_groups: velocity component", velocity(d));
    for (const auto& g : groups)
      if (g.id == id) detail::fail("driven_groups: group id ", id, " is driven twice");
    groups.push_back(group{id, velocity, {}});
  }

  group& operator[](std::int32_t id) {
    for (auto& g : groups)
      if (g.id == id) return g;
    detail::fail("driven_groups: no driven group with id ", id);
  }

  void set_velocity(std::int32_t id, const vector& velocity) { (*this)[id].velocity = velocity; }

  template <class Scene>
  void prepare(Scene& s) {
    auto& p = s.p;
    for (auto& g : groups) {
      g.members.clear();
      for (index i = 0; i < p.size(); ++i)
        if (p.group[static_cast<std::size_t>(i)] == g.id) g.members.push_back(i);
      if (g.members.empty()) detail::fail("driven_groups: group id ", g.id, " has no particles");
      for (index i : g.members) {
        p.prescribe(i);
        p.v.col(i) = g.velocity;
        p.w.col(i).setZero();
      }
    }
  }

  template <class Scene>
  void before_step(Scene& s, S dt) {
    for (auto& g : groups) {
      // work over the step by the trapezoid rule: the reaction is updated in after_step
      g.work -= S(0.5) * dt * g.reaction.dot(g.velocity);
      for (index i : g.members) {
        s.p.v.col(i) = g.velocity;
        s.p.w.col(i).setZero();
      }
    }
  }

  template <class Scene>
  void after_step(Scene& s, S dt) {
    for (auto& g : groups) {
      measure(s, g);
      g.displacement += dt * g.velocity;
      g.work -= S(0.5) * dt * g.reaction.dot(g.velocity);
    }
  }

  /// Reactions at the current forces (call after compute_forces()).
  template <class Scene>
  void measure_all(const Scene& s) {
    for (auto& g : groups) measure(s, g);
  }

private:
  template <class Scene>
  static void measure(const Scene& s, group& g) {
    vector f = vector::Zero();
    angular m = angular::Zero();
    for (index i : g.members) {
      f += s.p.f.col(i);
      m += s.p.t.col(i) + cross(vector(s.p.x.col(i)), vector(s.p.f.col(i)));
    }
    g.reaction = f;
    g.moment = m;
  }
};

}  // namespace beamdem
