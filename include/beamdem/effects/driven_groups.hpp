// beamdem/effects/driven_groups.hpp: particles of chosen groups are driven by a platen
// that moves at a prescribed velocity; the reaction force on each group is read out.
//
// Two ways to drive a group (docs/strength.md, "Rigid and sprung platens"):
//
//   * rigid (add()): prepare() marks the group's particles as prescribed (inverse mass and
//     inertia 0), so the integrator moves them at the platen velocity, without rotation,
//     and forces never change it: a flat punch stuck to the body. The reaction is the sum
//     of the forces the rest of the scene exerts on the group at the end of each step;
//   * sprung (add_sprung()): the particles stay free. The platen pulls the group's
//     weighted mean position u = sum_i w_i x_i through a spring of stiffness k, and the
//     spring force F_s = k s, s = d_p - (u - u_0), is spread over the particles as
//     w_i F_s, with w_i proportional to the particle's projected width (R_i in 2D, R_i^2
//     in 3D): a uniform traction, with no punch corners; the particles rotate and move
//     against each other freely. The spring acts in every direction: it holds the
//     zone's mean position across the load, because loads fixed to the particles would
//     otherwise let the tablet turn away between them (two opposed loads on a turning
//     disc make a couple that turns it further). The reaction is -F_s; the spring's
//     energy 1/2 k |s|^2 is stored energy (energy()). The rest position u_0 is taken at
//     the first prepare() and kept by later ones (relax() prepares at every call, and a
//     relaxation in chunks must not move the spring's rest with the particles).
//     For integrate/direct_static.hpp a sprung group holds the body (mark_held()) and
//     adds its stiffness k w w^T on each axis to the tangent (add_stiffness()).
//
// In both, the platen displacement d_p is the integral of the velocity and the work is
// -integral of reaction . velocity dt (trapezoid rule).
#pragma once

#include <beamdem/core/error.hpp>
#include <beamdem/core/space.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace beamdem {

template <Space Sp>
struct driven_groups {
  using space_type = Sp;
  using S = typename Sp::scalar;
  using vector = typename Sp::vector;
  using angular = typename Sp::angular;

  struct group {
    std::int32_t id = 0;
    vector velocity = vector::Zero();                       ///< prescribed velocity (m/s)
    std::vector<index_t> members;             ///< filled by prepare()
    vector reaction = vector::Zero();       ///< force on the group (N)
    angular moment = angular::Zero();       ///< moment on the group about the origin (N m)
    vector displacement = vector::Zero();   ///< accumulated platen displacement (m)
    S work = S(0);                          ///< work done by the group on the body (J)
    S spring = S(0);                        ///< sprung platen: stiffness k (N/m); 0 = rigid
    std::vector<S> weight;                  ///< sprung platen: w_i, sum 1 (prepare())
    vector u0 = vector::Zero();             ///< sprung platen: sum_i w_i x_i at the first prepare()
    vector stretch = vector::Zero();        ///< sprung platen: s = d_p - (u - u_0) (m), set with the forces
    bool rest_taken = false;                ///< sprung platen: weights and u_0 set (first prepare())
  };
  std::vector<group> groups;

  /// Drives the particles whose group id is `id` at `velocity`.
  void add(std::int32_t id, const vector& velocity) {
    for (int d = 0; d < Sp::dim; ++d) require_finite("driven_groups: velocity component", velocity(d));
    for (const auto& g : groups)
      if (g.id == id) detail::fail("driven_groups: group id ", id, " is driven twice");
    group g;
    g.id = id;
    g.velocity = velocity;
    groups.push_back(std::move(g));
  }

  /// Drives the particles whose group id is `id` through a spring of stiffness `k` (N/m)
  /// pulled by a platen that moves at `velocity`.
  void add_sprung(std::int32_t id, const vector& velocity, S k) {
    require_positive("driven_groups: platen spring stiffness k (N/m)", k);
    add(id, velocity);
    groups.back().spring = k;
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
      const std::vector<index_t> before = std::move(g.members);
      g.members.clear();
      for (index_t i = 0; i < p.size(); ++i)
        if (p.group[static_cast<std::size_t>(i)] == g.id) g.members.push_back(i);
      if (g.members.empty()) detail::fail("driven_groups: group id ", g.id, " has no particles");
      if (g.spring > S(0) && g.rest_taken && g.members == before) {
        for (index_t i : g.members) p.release(i);
        continue;  // keep the rest position of the first prepare()
      }
      if (g.spring > S(0)) {
        g.weight.assign(g.members.size(), S(0));
        S sum = S(0);
        for (std::size_t k = 0; k < g.members.size(); ++k) {
          const S r = p.radius(g.members[k]);
          g.weight[k] = Sp::dim == 2 ? r : r * r;
          sum += g.weight[k];
        }
        g.u0.setZero();
        for (std::size_t k = 0; k < g.members.size(); ++k) {
          g.weight[k] /= sum;
          g.u0 += g.weight[k] * p.x.col(g.members[k]);
        }
        for (index_t i : g.members) p.release(i);  // copied from a test that held them rigid
        g.stretch = g.displacement;
        g.rest_taken = true;
        continue;
      }
      for (index_t i : g.members) {
        p.prescribe(i);
        p.v.col(i) = g.velocity;
        p.w.col(i).setZero();
      }
    }
  }

  /// Sprung platens: the spring force, spread over the group as a uniform pressure.
  template <class Scene>
  void accumulate(Scene& s) {
    for (auto& g : groups) {
      if (g.spring == S(0)) continue;
      vector u = -g.u0;
      for (std::size_t k = 0; k < g.members.size(); ++k) u += g.weight[k] * s.p.x.col(g.members[k]);
      g.stretch = g.displacement - u;
      const vector F = g.spring * g.stretch;
      for (std::size_t k = 0; k < g.members.size(); ++k) s.p.f.col(g.members[k]) += g.weight[k] * F;
      g.reaction = -F;
    }
  }

  /// Marks the members of sprung groups: their springs tie them to the ground, so a body
  /// they belong to is held without a prescribed particle (integrate/direct_static.hpp).
  template <class Scene>
  void mark_held(const Scene&, std::vector<char>& held) const {
    for (const auto& g : groups)
      if (g.spring > S(0))
        for (index_t i : g.members) held[static_cast<std::size_t>(i)] = 1;
  }

  /// Stiffness of the sprung platens for a tangent: the force w_a k s on member a depends
  /// on member b's position through -k w_a w_b on each axis, so add(i, c, j, c, k w_a w_b)
  /// for every pair of members and axis c (add(i, ci, j, cj, K) adds -d f_(i,ci) / d x_(j,cj)).
  /// A dense block over each group: m^2 D entries for m members.
  template <class Scene, class Add>
  void add_stiffness(const Scene&, Add&& add) const {
    for (const auto& g : groups) {
      if (g.spring == S(0)) continue;
      for (std::size_t a = 0; a < g.members.size(); ++a)
        for (std::size_t b = 0; b < g.members.size(); ++b)
          for (int c = 0; c < Sp::dim; ++c)
            add(g.members[a], c, g.members[b], c, double(g.spring) * double(g.weight[a]) * double(g.weight[b]));
    }
  }

  /// Energy of the platen springs, 1/2 k |s|^2 (J).
  template <class Scene>
  S energy(const Scene&) const {
    S U = S(0);
    for (const auto& g : groups) U += S(0.5) * g.spring * g.stretch.squaredNorm();
    return U;
  }

  /// A sprung platen adds at most max_i k w_i / m_i to a member's squared frequency
  /// (Gershgorin on the rank-one stiffness k w w^T): (2 / dt)^2 grows by that much.
  template <class Scene>
  S limit_dt(const Scene& s, S dt) const {
    S w2 = S(0);
    for (const auto& g : groups)
      for (std::size_t k = 0; k < g.members.size() && g.spring > S(0); ++k)
        w2 = std::max(w2, g.spring * g.weight[k] / s.p.mass(g.members[k]));
    if (w2 == S(0)) return dt;
    return S(2) / std::sqrt(S(4) / (dt * dt) + w2);
  }

  template <class Scene>
  void before_step(Scene& s, S dt) {
    for (auto& g : groups) {
      // work over the step by the trapezoid rule: the reaction is updated in after_step
      g.work -= S(0.5) * dt * g.reaction.dot(g.velocity);
      if (g.spring > S(0)) {
        g.displacement += dt * g.velocity;  // the platen is at t + dt when the forces are
        continue;
      }
      for (index_t i : g.members) {
        s.p.v.col(i) = g.velocity;
        s.p.w.col(i).setZero();
      }
    }
  }

  template <class Scene>
  void after_step(Scene& s, S dt) {
    for (auto& g : groups) {
      measure(s, g);
      if (g.spring == S(0)) g.displacement += dt * g.velocity;
      g.work -= S(0.5) * dt * g.reaction.dot(g.velocity);
    }
  }

  /// Checkpoints (io/checkpoint.hpp): each group's velocity, reaction, displacement, work
  /// and spring state; the members are found again by prepare(), and their count must
  /// agree.
  template <class Archive>
  void state(Archive& a) {
    std::uint64_t n = groups.size();
    a(n);
    if (n != groups.size()) detail::fail("driven_groups: a checkpoint of ", n, " groups, this scene drives ", groups.size());
    for (auto& g : groups) {
      std::uint64_t m = g.members.size();
      a(g.id, m, g.velocity, g.reaction, g.moment, g.displacement, g.work, g.spring, g.weight, g.u0, g.stretch, g.rest_taken);
      if (m != g.members.size())
        detail::fail("driven_groups: group ", g.id, " had ", m, " particles in the checkpoint, ", g.members.size(), " now");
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
    if (g.spring > S(0)) return;  // the spring force, set in accumulate()
    vector f = vector::Zero();
    angular m = angular::Zero();
    for (index_t i : g.members) {
      f += s.p.f.col(i);
      m += s.p.t.col(i) + cross(vector(s.p.x.col(i)), vector(s.p.f.col(i)));
    }
    g.reaction = f;
    g.moment = m;
  }
};

}  // namespace beamdem
