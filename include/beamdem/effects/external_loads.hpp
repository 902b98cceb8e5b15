// beamdem/effects/external_loads.hpp: constant forces and torques on chosen particles
// (a tip load on a cantilever, a point load on a probe).
#pragma once

#include <beamdem/core/error.hpp>
#include <beamdem/core/space.hpp>

#include <vector>

namespace beamdem {

template <Space Sp>
struct external_loads {
  using space_type = Sp;
  using S = typename Sp::scalar;
  using vector = typename Sp::vector;
  using angular = typename Sp::angular;

  struct load {
    index_t particle;
    vector force;
    angular torque;
  };
  std::vector<load> loads;
  static constexpr bool stateless = true;  ///< the loads are the caller's configuration (io/checkpoint.hpp)

  void add(index_t particle, const vector& force, const angular& torque = angular::Zero()) {
    for (int d = 0; d < Sp::dim; ++d) require_finite("external_loads: force component", force(d));
    loads.push_back({particle, force, torque});
  }

  template <class Scene>
  void prepare(Scene& s) const {
    for (const auto& l : loads) require_index("external_loads: particle", l.particle, s.p.size());
  }

  template <class Scene>
  void accumulate(Scene& s) const {
    for (const auto& l : loads) {
      s.p.f.col(l.particle) += l.force;
      s.p.t.col(l.particle) += l.torque;
    }
  }

  /// Potential of the constant loads, -F . x (torques are not conservative here and are
  /// left out) (J).
  template <class Scene>
  S energy(const Scene& s) const {
    S U = S(0);
    for (const auto& l : loads) U -= l.force.dot(s.p.x.col(l.particle));
    return U;
  }
};

}  // namespace beamdem
